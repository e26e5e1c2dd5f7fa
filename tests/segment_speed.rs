//! A rough timing of the reader in the test profile, for when the
//! benchmark's release build is not at hand: `cargo test --test
//! segment_speed -- --ignored --nocapture`. benches/segment.rs is the
//! measure that counts.

use doodle_testkit::doodle;
use motion_doodle::segment::read_strokes;
use motion_doodle::sketch::Facing;
use std::time::Instant;

#[test]
#[ignore = "a timing, not a check: run it on a quiet machine"]
fn minute_doodle_read_time() {
    let strokes = [doodle::minute_doodle()];
    let n = 40;
    let start = Instant::now();
    let mut motions = 0;
    for _ in 0..n {
        motions = read_strokes(&strokes, 160.0, Facing::Right, 600.0)
            .motions
            .len();
    }
    let each = start.elapsed().as_secs_f64() / n as f64;
    println!(
        "60 s doodle: {} samples, {motions} motions, {:.3} ms a read",
        strokes[0].points.len(),
        each * 1e3
    );
}

//! Reading a 60-second doodle (7,200 samples at 120 Hz) whole, and the cost
//! of one sample fed to the reader while the pen moves.

use criterion::{BatchSize, Criterion, criterion_group, criterion_main};
use doodle_testkit::doodle;
use motion_doodle::segment::{Reader, read_strokes};
use motion_doodle::sketch::{Facing, Stroke};
use std::hint::black_box;

/// A doodle of mixed gestures, one stroke, cut at 60 s.
fn minute_doodle() -> (Stroke, f32) {
    let stroke = doodle::minute_doodle();
    assert!(
        stroke.points.len() >= 7000,
        "{} samples",
        stroke.points.len()
    );
    (stroke, 160.0)
}

fn bench(c: &mut Criterion) {
    let (stroke, h) = minute_doodle();
    let n = stroke.points.len();
    let strokes = [stroke];
    let motions = read_strokes(&strokes, h, Facing::Right, 600.0)
        .motions
        .len();
    eprintln!("60 s doodle: {n} samples, {motions} motions");
    c.bench_function("segment/read 60 s doodle whole", |b| {
        b.iter(|| read_strokes(black_box(&strokes), h, Facing::Right, 600.0))
    });
    // One more sample into a reader that has read half the doodle.
    let mut reader = Reader::new(h, Facing::Right, 600.0);
    for &s in &strokes[0].points[..n / 2] {
        reader.push(s);
    }
    let next = strokes[0].points[n / 2..n / 2 + 64].to_vec();
    c.bench_function("segment/push 64 samples mid-doodle", |b| {
        b.iter_batched(
            || reader.clone(),
            |mut r| {
                for &s in &next {
                    r.push(s);
                }
                r
            },
            BatchSize::SmallInput,
        )
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);

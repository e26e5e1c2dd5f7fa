//! Synthesizing a 60-second doodle, and one frame's pose from the clip.
//!
//! The bar (issue 14): under 5 ms, and under 0.5 µs, on the idle 2-core
//! AMD EPYC VM, measured with `cargo bench --bench synth -- --warm-up-time 1
//! --measurement-time 3`. Not met. Idle at 61a8c1b: 11.8–15.5 ms and
//! 337–414 ns. The third round (synth-speed3, against 61a8c1b), the two
//! bench binaries run in turn three times each at load average 2.5–2.8
//! (another build running): 16.8–19.5 ms → 13.7–16.8 ms (medians 18.0 →
//! 14.8 ms); a frame's pose, its code unchanged, 0.59–0.79 µs both. The load
//! moves the times from run to run; callgrind's counts it does not: a
//! synthesis and its clip 72.8 M → 59.0 M instructions (114.5 M at e776582,
//! before the first round), a frame's pose 2,967 (3,480 before the second).
//! `docs/motion.md`, "What is left", says what the third round removed
//! and where the time goes now; the earlier rounds' accounts are in this
//! file's history.

use criterion::{Criterion, criterion_group, criterion_main};
use doodle_testkit::doodle;
use motion_doodle::character::Character;
use motion_doodle::segment::read_strokes;
use motion_doodle::sketch::Facing;
use motion_doodle::synth::{Sampler, Settings, synthesize};
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    let motions = read_strokes(&[doodle::minute_doodle()], 160.0, Facing::Right, 600.0).motions;
    let character = Character::builtin();
    let settings = Settings {
        ground: 600.0,
        origin: 0.0,
        start_x: 200.0,
        speed: 1.0,
        rate: 60.0,
    };
    eprintln!("60 s doodle: {} motions", motions.len());
    c.bench_function("synth/60 s doodle", |b| {
        b.iter(|| synthesize(black_box(&character), settings, black_box(&motions)).clip())
    });
    let clip = synthesize(&character, settings, &motions).clip();
    let mut sampler = Sampler::new(&clip);
    let mut t = 0.0f32;
    c.bench_function("synth/one frame's pose (playback)", |b| {
        b.iter(|| {
            t = (t + 1.0 / 60.0) % clip.duration;
            character.skeleton.forward(&sampler.pose(black_box(t)))
        })
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);

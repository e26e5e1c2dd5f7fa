//! Synthesizing a 60-second doodle, and one frame's pose from the clip.
//!
//! The bar (issue 14): under 5 ms, and under 0.5 µs. Measured with
//! `cargo bench --bench synth -- --warm-up-time 1 --measurement-time 3`
//! on the shared 2-core AMD EPYC VM at load average 4.9–5.2, this bench's
//! binary at e776582 and after the synth-speed round run in turn (medians
//! of three runs each): 42–51 ms → 25–29 ms, and 1.26–1.56 µs →
//! 0.79–1.28 µs. Under that load the times move by half from run to run;
//! callgrind's instruction counts do not: 114.5 M → 73.5 M a synthesis and
//! its clip, 3,480 → 3,340 a frame's pose. (Idle, the start measured
//! 19–26 ms and 0.47–0.64 µs.) `docs/motion.md`, "What is left", says
//! where the time goes now.
//!
//! Round 2 (synth-speed2, against d5386f0; callgrind): a frame's pose
//! 3,343 → 2,967 instructions (`Sampler::pose` 886, `Skeleton::forward`
//! 2,458 → 2,081, of which about 870 are 19 `sincosf` calls), a synthesis
//! and its clip 73.4 M → 72.5 M. The two bench binaries run in turn at
//! load average 4.7–5.2 (under load, so only a rough guide): 0.80–0.81 µs
//! → 0.72 µs a frame (medians of two runs), 18.3 → 14.5 ms the 60 s
//! doodle (one run each; most of that gap is the load, not the 1% fewer
//! instructions).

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

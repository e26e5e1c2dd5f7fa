//! Synthesizing a 60-second doodle, and one frame's pose from the clip.
//!
//! The bar (issue 14): under 5 ms, and under 0.5 µs, on the idle 2-core
//! AMD EPYC VM, measured with `cargo bench --bench synth -- --warm-up-time 1
//! --measurement-time 3`. Not met. The fourth round (synth-speed4, against
//! c03b8e7) puts the poses and the clip's tracks on both cores, the exports
//! the same to the byte. The two bench binaries in turn, three runs each,
//! at load average 0.6–1.0: 11.0–13.9 ms → 6.8–7.1 ms (medians 12.4 →
//! 6.9 ms), and again at load 1.0–1.4: 13.9–14.9 ms → 6.6–8.5 ms
//! (medians 14.8 → 7.7 ms); a frame's pose, its code unchanged, 368–579 ns
//! and 375–555 ns.
//! On main with the stance-snap rise merged (cb3d701), alternating with
//! c03b8e7 at load 1.05–1.14: 12.0–14.6 ms → 7.1–8.1 ms (medians 12.6 →
//! 7.6 ms), a frame's pose 504–552 ns and 380–570 ns. Pinned to one core
//! (`taskset -c 0`) a synthesis takes 9–12 ms, so both cores give about
//! 1.75×.
//! At load 3.3–3.7 (another build on both cores) there is no second core
//! to use and the two are alike (13.5–16.5 ms, 14.5–15.1 ms). Callgrind's
//! count over all threads, 63.8 M → 62.1 M instructions a synthesis and
//! its clip (59.0 M by the third round's count, 72.8 M at 61a8c1b, 114.5 M
//! at e776582); a frame's pose 2,967. `docs/motion.md`, "What is left",
//! says where the time goes now; the earlier rounds' accounts are in this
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

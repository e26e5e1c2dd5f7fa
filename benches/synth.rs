//! Synthesizing a 60-second doodle, and one frame's pose from the clip.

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

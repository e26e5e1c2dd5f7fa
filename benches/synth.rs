//! Synthesizing a 60-second doodle, and one frame's pose from the clip.

use criterion::{Criterion, criterion_group, criterion_main};
use glam::Vec2;
use motion_doodle::character::Character;
use motion_doodle::segment::read_strokes;
use motion_doodle::sketch::{Facing, Sample, Stroke};
use motion_doodle::synth::{Sampler, Settings, synthesize};
use motion_doodle::testkit::Rng;
use motion_doodle::testkit::doodle::{self, Variety};
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    let mut rng = Rng::new(2024);
    let seq = doodle::random_sequence(400, &mut rng);
    let variety = Variety {
        h: (160.0, 160.0),
        speed: (2.0, 3.0),
        ..Variety::default()
    };
    let spec = doodle::spec_for(
        &seq,
        Facing::Right,
        Vec2::new(200.0, 600.0),
        0.0,
        &variety,
        &mut rng,
    );
    let drawn = doodle::draw(&spec, &mut rng);
    let points: Vec<Sample> = drawn.strokes[0]
        .points
        .iter()
        .copied()
        .take_while(|s| s.t <= 60.0)
        .collect();
    let motions = read_strokes(&[Stroke::new(points)], 160.0, Facing::Right, 600.0).motions;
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

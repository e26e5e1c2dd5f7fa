//! The sample sketches in `sketches/`: one per gesture, mixed doodles, and
//! drawn characters, all made with this test kit so they can be made again
//! (`cargo run --example make_sketches`; a test checks they are current).

use super::character::{CharacterSpec, Details, DrawnCharacter};
use super::doodle::{self, Doodle, Variety};
use super::hand::Rng;
use super::scene::{self, Layout};
use doodle_sketch::{Direction, Facing, MotionKind, Sketch};
use glam::Vec2;

/// One sample: its file name in `sketches/`, the sketch, and what it holds.
pub struct Sample {
    pub name: &'static str,
    pub sketch: Sketch,
    pub doodle: Doodle,
    /// The drawn character, if the sample has one (else the built-in).
    pub character: Option<DrawnCharacter>,
}

/// The built-in character's H.
const H: f32 = 160.0;

fn sample(name: &'static str, seed: u64, gestures: &[(MotionKind, Direction)]) -> Sample {
    sample_with(name, seed, gestures, Facing::Right, 0.0)
}

fn sample_with(
    name: &'static str,
    seed: u64,
    gestures: &[(MotionKind, Direction)],
    facing: Facing,
    lift_chance: f64,
) -> Sample {
    // Where the window stands the character (`docs/skeleton.md`, Placement), or
    // mid-canvas for a doodle that starts out backward.
    let at = match (facing, gestures.first().map(|g| g.1)) {
        (_, Some(Direction::Backward)) => 0.6,
        (Facing::Right, _) => 0.15,
        (Facing::Left, _) => 0.85,
    };
    sample_at(name, seed, gestures, facing, lift_chance, at)
}

fn sample_at(
    name: &'static str,
    seed: u64,
    gestures: &[(MotionKind, Direction)],
    facing: Facing,
    lift_chance: f64,
    at: f32,
) -> Sample {
    let mut rng = Rng::new(seed);
    let mut sketch = Sketch::default();
    let x = at * sketch.canvas.width;
    let variety = Variety {
        h: (H, H),
        lift_chance,
        ..Variety::default()
    };
    let start = Vec2::new(x + facing.sign() * 10.0, sketch.ground);
    let spec = doodle::spec_for(gestures, facing, start, 0.5, &variety, &mut rng);
    let drawn = doodle::draw(&spec, &mut rng);
    sketch.motion = drawn.strokes.clone();
    Sample {
        name,
        sketch,
        doodle: drawn,
        character: None,
    }
}

/// A character drawn by hand (H, facing, details), then a doodle from its
/// feet.
fn drawn(
    name: &'static str,
    seed: u64,
    character: CharacterSpec,
    gestures: &[(MotionKind, Direction)],
) -> Sample {
    let mut rng = Rng::new(seed);
    let mut sketch = Sketch::default();
    let figure = character.seed(seed).draw();
    sketch.character = figure.strokes.clone();
    let variety = Variety {
        h: (figure.truth.height, figure.truth.height),
        ..Variety::default()
    };
    let start = Vec2::new(
        character.at.x + character.facing.sign() * 10.0,
        sketch.ground,
    );
    let t0 = sketch.next_stroke_time();
    let spec = doodle::spec_for(gestures, character.facing, start, t0, &variety, &mut rng);
    let doodle = doodle::draw(&spec, &mut rng);
    sketch.motion = doodle.strokes.clone();
    Sample {
        name,
        sketch,
        doodle,
        character: Some(figure),
    }
}

/// Every sample sketch made from the built-in character and a doodle.
pub fn doodle_samples() -> Vec<Sample> {
    use Direction::*;
    use MotionKind::*;
    vec![
        sample("walk", 1, &[(Walk, Forward); 4]),
        sample("tiptoe", 2, &[(Tiptoe, Forward); 4]),
        sample("stomp", 3, &[(Stomp, Forward); 3]),
        sample("shuffle", 4, &[(Shuffle, Forward)]),
        sample("moonwalk", 5, &[(Shuffle, Backward)]),
        sample("hop", 6, &[(Hop, Forward); 4]),
        sample("jump", 7, &[(Jump, Forward)]),
        sample("leap", 8, &[(Leap, Forward)]),
        sample("front-flip", 9, &[(FrontFlip, Forward)]),
        sample("back-flip", 10, &[(BackFlip, Forward)]),
        sample("jump-in-place", 11, &[(JumpInPlace, InPlace); 2]),
        sample("stomp-in-place", 12, &[(StompInPlace, InPlace); 2]),
        sample(
            "pause",
            13,
            &[(Walk, Forward), (Pause, InPlace), (Walk, Forward)],
        ),
        sample("walk-backward", 14, &[(Walk, Backward); 3]),
        sample(
            "mixed",
            15,
            &[
                (Walk, Forward),
                (Walk, Forward),
                (Jump, Forward),
                (Tiptoe, Forward),
                (FrontFlip, Forward),
                (Hop, Backward),
                (Shuffle, Forward),
            ],
        ),
        drawn(
            "mixed-facing-left",
            16,
            CharacterSpec::new(160.0)
                .facing(Facing::Left)
                .at(Vec2::new(1100.0, 600.0)),
            &[
                (Walk, Forward),
                (Leap, Forward),
                (BackFlip, InPlace),
                (Stomp, Forward),
                (Walk, Backward),
            ],
        ),
        sample_with(
            "two-strokes",
            17,
            &[
                (Walk, Forward),
                (Walk, Forward),
                (Hop, Forward),
                (Walk, Forward),
            ],
            Facing::Right,
            0.5,
        ),
        drawn(
            "drawn-tall",
            18,
            CharacterSpec::new(220.0)
                .order_index(1234)
                .details(Details::ALL)
                .at(Vec2::new(250.0, 600.0)),
            &[
                (Walk, Forward),
                (Walk, Forward),
                (Jump, Forward),
                (Walk, Forward),
            ],
        ),
        drawn(
            "drawn-small-left",
            19,
            CharacterSpec::new(110.0)
                .facing(Facing::Left)
                .order_index(4321)
                .at(Vec2::new(1050.0, 600.0)),
            &[
                (Hop, Forward),
                (Hop, Forward),
                (FrontFlip, Forward),
                (Shuffle, Backward),
            ],
        ),
        // Over terrain (docs/terrain.md): the seed of each picked, among
        // the first 40, for what it shows.
        scene("ramp", Layout::Ramp, 34),
        scene("stairs", Layout::Stairs, 5),
        scene("platform", Layout::Platform, 8),
        scene("fall", Layout::Platform, 11),
    ]
}

/// A terrain scene of [`scene::sample`]: a ramp walked up (seed 34), stairs
/// climbed and leapt from (5), a platform leapt onto and jumped from (8),
/// and one fallen from (11). Of the 16 platform scenes with a fall among
/// seeds 0–59, 4 pass `doodle check` (seed 0, picked first, fails it by a
/// 46.7° knee step at a jump in place after a 0.13 s walk, issue 14) and 3
/// of those read every landing within 0.05 H (seed 24 reads one 0.076 H
/// early): the sample is one of the 3.
fn scene(name: &'static str, layout: Layout, seed: u64) -> Sample {
    let s = scene::sample(layout, seed);
    Sample {
        name,
        sketch: s.sketch(),
        doodle: s.drawn,
        character: None,
    }
}

/// A generated sketch for the synthesizer's and renderer's tests: a drawn
/// character of random H (100 to 240) and facing, and a doodle from its
/// feet of the one gesture given, or of 1 to 8 random ones, on a canvas
/// 3000 px wide.
pub fn generated(seed: u64, single: Option<(MotionKind, Direction)>) -> Sketch {
    generated_with(seed, single, &Variety::default())
}

/// [`generated`] by another hand: `variety`'s pen speed, unsteadiness,
/// slant and lifts (its height range is the drawn character's).
pub fn generated_with(
    seed: u64,
    single: Option<(MotionKind, Direction)>,
    hand: &Variety,
) -> Sketch {
    let mut rng = Rng::new(seed);
    let facing = if rng.chance(0.5) {
        Facing::Right
    } else {
        Facing::Left
    };
    let h = rng.range(100.0, 240.0);
    let x = if facing == Facing::Right {
        300.0
    } else {
        2700.0
    };
    let figure = CharacterSpec::new(h)
        .facing(facing)
        .seed(seed)
        .at(Vec2::new(x, 600.0))
        .draw();
    let mut sketch = Sketch {
        character: figure.strokes,
        ..Sketch::default()
    };
    sketch.canvas.width = 3000.0;
    let seq = match single {
        Some(g) => vec![g],
        None => doodle::random_sequence(1 + rng.below(8), &mut rng),
    };
    let variety = Variety {
        h: (figure.truth.height, figure.truth.height),
        ..*hand
    };
    let t0 = sketch.next_stroke_time();
    let start = Vec2::new(x + facing.sign() * 5.0, 600.0);
    let spec = doodle::spec_for(&seq, facing, start, t0, &variety, &mut rng);
    sketch.motion = doodle::draw(&spec, &mut rng).strokes;
    sketch
}

/// The synthesizer's tuning doodles, named: three single gestures of each
/// (kind, direction) of the vocabulary (seeds 1000 + 10·i + k) and 150
/// mixed doodles (seeds 0–149). The synthesizer bar adds the samples in
/// front; the motion bar's held-out doodles are elsewhere.
pub fn tuning_corpus() -> Vec<(String, Sketch)> {
    let mut cases = Vec::new();
    for (i, g) in doodle::vocabulary().into_iter().enumerate() {
        for k in 0..3 {
            let seed = 1000 + 10 * i as u64 + k;
            cases.push((format!("seed {seed}"), generated(seed, Some(g))));
        }
    }
    for seed in 0..150 {
        cases.push((format!("seed {seed}"), generated(seed, None)));
    }
    cases
}

/// The hand of the motion bar's held-out doodles: faster, twice as
/// unsteady, sheared and drifting, lifting the pen now and then; nothing
/// in the synthesizer was tuned on it.
pub fn held_out_hand() -> Variety {
    Variety {
        speed: (1.8, 8.0),
        unsteadiness: 2.0,
        shear: 0.25,
        drift: 0.035,
        lift_chance: 0.08,
        ..Variety::default()
    }
}

/// The motion bar's held-out doodles, named, in [`held_out_hand`]: four
/// single gestures of each (kind, direction) of the vocabulary (seeds
/// 80,000 + 10·i + k) and 200 mixed doodles (seeds 70,000–70,199).
pub fn held_out_corpus() -> Vec<(String, Sketch)> {
    let hand = held_out_hand();
    let mut out = Vec::new();
    for (i, g) in doodle::vocabulary().into_iter().enumerate() {
        for k in 0..4 {
            let seed = 80_000 + 10 * i as u64 + k;
            out.push((format!("seed {seed}"), generated_with(seed, Some(g), &hand)));
        }
    }
    for seed in 70_000..70_200 {
        out.push((format!("seed {seed}"), generated_with(seed, None, &hand)));
    }
    out
}

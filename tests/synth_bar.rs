//! The synthesizer's bar, measured on the sample sketches and on generated
//! doodles of every kind with drawn characters of many sizes: foot skate,
//! feet above the ground, landings where the doodle lands, apex heights,
//! flips through their loops, durations, determinism. Prints each figure.

use doodle_testkit::{samples, spikes};
use glam::Vec2;
use motion_doodle::character::{Character, Joint};
use motion_doodle::export::{Baked, bake};
use motion_doodle::segment::{Motion, read_sketch};
use motion_doodle::sketch::{Direction, MotionKind, Sketch};
use motion_doodle::synth::{Settings, Span, synthesize};

const FPS: f64 = 60.0;

/// The most key-to-key spikes allowed over the corpus (see
/// `no_angle_track_jumps_between_consecutive_keys`): what is measured now.
/// (190 on motion-2; 202 once merged with reading-2, whose reading gives
/// some generated doodles other motions, 200 after the toe-off fixes of
/// the merge; 102 on motion-3 after the take-offs, flips' unfolds,
/// absorbs and sit-backs; 98 before snaps were eased, 40 after:
/// `crates/synth/src/snap.rs`; 29 once a crouch rises out of its dip
/// rather than fold a straight trailing leg onto its toe:
/// `Anatomy::rise_within` in `crates/synth/src/reach.rs`; 15 once a
/// stance leg's snap may be eased with the body rising onto its toe,
/// `pitch_toward` in `crates/synth/src/snap.rs`; docs/motion.md, "What is
/// left".)
const SPIKE_RATCHET: usize = 15;

struct Case {
    name: String,
    sketch: Sketch,
}

/// The samples on level ground, then the test kit's tuning doodles. The
/// samples over terrain are synthesized over their surfaces, which this
/// bar's flat `synthesize` does not do: `tests/terrain_synth.rs` and
/// `doodle check` (motion_bar) hold them to their bar.
fn cases() -> Vec<Case> {
    let samples = samples::doodle_samples()
        .into_iter()
        .filter(|s| s.sketch.terrain.is_empty())
        .map(|s| (s.name.to_string(), s.sketch));
    samples
        .chain(samples::tuning_corpus())
        .map(|(name, sketch)| Case { name, sketch })
        .collect()
}

struct Run {
    character: Character,
    motions: Vec<Motion>,
    spans: Vec<Span>,
    baked: Baked,
    ground: f32,
    speed: f64,
}

fn run(sketch: &Sketch) -> Run {
    let character = Character::from_sketch(sketch).expect("the character reads");
    let mut motions = read_sketch(sketch, character.height, character.facing).motions;
    motion_doodle::segment::apply_edits(&mut motions, &sketch.edits);
    let settings = Settings::for_sketch(sketch, &character);
    let synth = synthesize(&character, settings, &motions);
    let clip = synth.clip();
    let baked = bake(&clip, &character.skeleton, FPS);
    Run {
        spans: synth.spans().to_vec(),
        character,
        motions,
        baked,
        ground: sketch.ground,
        speed: sketch.speed,
    }
}

fn frame_at(t: f32) -> usize {
    (t as f64 * FPS).round() as usize
}

#[derive(Default)]
struct Worst {
    skate: (f32, String),
    below: (f32, String),
    landing: (f32, String),
    apex: (f32, String),
    flip: (f32, String),
    duration: (f64, String),
}

fn worse<T: PartialOrd + Copy>(w: &mut (T, String), v: T, what: impl FnOnce() -> String) {
    if v > w.0 {
        *w = (v, what());
    }
}

fn measure(case: &Case, r: &Run, w: &mut Worst) {
    let h = r.character.height;
    let frames = r.baked.frames.len();
    let sliding = |k: usize| {
        let t = r.baked.time(k) as f32;
        r.spans
            .iter()
            .any(|s| s.kind == MotionKind::Shuffle && t >= s.start - 0.02 && t <= s.end + 0.02)
    };
    for (ankle, toe) in [
        (Joint::NearAnkle, Joint::NearToe),
        (Joint::FarAnkle, Joint::FarToe),
    ] {
        for k in 0..frames {
            for j in [ankle, toe] {
                let below = r.baked.joint(k, j).y - r.ground;
                worse(&mut w.below, below, || {
                    format!("{}: {j} frame {k}", case.name)
                });
            }
            if k + 1 < frames && !sliding(k) && !sliding(k + 1) {
                let (a, b) = (r.baked.joint(k, toe), r.baked.joint(k + 1, toe));
                let on = |p: Vec2| (p.y - r.ground).abs() <= 0.5;
                if on(a) && on(b) {
                    worse(&mut w.skate, a.distance(b), || {
                        format!("{}: {toe} frames {k}-{}", case.name, k + 1)
                    });
                }
            }
        }
    }
    let stand = r.baked.joint(0, Joint::Pelvis).y;
    for (m, span) in r.motions.iter().zip(&r.spans) {
        let end = frame_at(span.end).min(frames - 1);
        let both = matches!(
            m.kind,
            MotionKind::Jump
                | MotionKind::FrontFlip
                | MotionKind::BackFlip
                | MotionKind::JumpInPlace
        );
        let travels = m.direction != Direction::InPlace && m.kind != MotionKind::Pause;
        if travels {
            let d =
                [Joint::NearAnkle, Joint::FarAnkle].map(|j| (r.baked.joint(end, j).x - m.x1).abs());
            let off = if both { d[0].max(d[1]) } else { d[0].min(d[1]) };
            worse(&mut w.landing, off / h, || {
                format!("{}: {} ending {:.2}", case.name, m.kind, span.end)
            });
        }
        let frames_of = frame_at(span.start)..=end;
        if matches!(
            m.kind,
            MotionKind::Hop | MotionKind::Jump | MotionKind::Leap | MotionKind::JumpInPlace
        ) && m.height > 0.0
        {
            let rise = frames_of
                .clone()
                .map(|k| stand - r.baked.joint(k, Joint::Pelvis).y)
                .fold(f32::MIN, f32::max);
            worse(&mut w.apex, (rise - m.height).abs() / m.height, || {
                format!(
                    "{}: {} rose {rise:.1} for {:.1}",
                    case.name, m.kind, m.height
                )
            });
        }
        if let (MotionKind::FrontFlip | MotionKind::BackFlip, Some(c)) = (m.kind, m.loop_centre) {
            let centre = Vec2::new(c.x, r.ground - c.y);
            let near = frames_of
                .clone()
                .map(|k| r.baked.com(k).distance(centre))
                .fold(f32::MAX, f32::min);
            worse(&mut w.flip, near / h, || {
                format!(
                    "{}: {} passes {near:.1} px from the loop centre",
                    case.name, m.kind
                )
            });
        }
        let want = (m.t1 - m.t0) * r.speed;
        let got = (span.end - span.start) as f64;
        worse(&mut w.duration, (got - want).abs(), || {
            format!("{}: {} lasts {got:.3} s for {want:.3}", case.name, m.kind)
        });
    }
}

#[test]
fn the_synthesizer_meets_its_bar() {
    let mut w = Worst::default();
    let cases = cases();
    for case in &cases {
        measure(case, &run(&case.sketch), &mut w);
    }
    println!("synthesizer over {} sketches:", cases.len());
    println!(
        "  foot skate (toe on the ground) max {:.3} px  [{}]",
        w.skate.0, w.skate.1
    );
    println!(
        "  foot below the ground max {:.3} px  [{}]",
        w.below.0, w.below.1
    );
    println!(
        "  landing ankle off x1 max {:.4} H  [{}]",
        w.landing.0, w.landing.1
    );
    println!(
        "  pelvis apex off the drawn height max {:.1}%  [{}]",
        w.apex.0 * 100.0,
        w.apex.1
    );
    println!(
        "  flip centre of mass off the loop centre max {:.4} H  [{}]",
        w.flip.0, w.flip.1
    );
    println!(
        "  duration off the pen's max {:.4} s  [{}]",
        w.duration.0, w.duration.1
    );
    assert!(w.skate.0 <= 0.5, "skate");
    assert!(w.below.0 <= 1.0, "below ground");
    assert!(w.landing.0 <= 0.05, "landing");
    assert!(w.apex.0 <= 0.10, "apex");
    assert!(w.flip.0 <= 0.10, "flip");
    assert!(w.duration.0 <= 1.0 / 60.0, "duration");
}

#[test]
fn synthesis_is_deterministic_and_live_appends_agree() {
    for case in cases().iter().take(20) {
        let character = Character::from_sketch(&case.sketch).unwrap();
        let motions = read_sketch(&case.sketch, character.height, character.facing).motions;
        let settings = Settings::for_sketch(&case.sketch, &character);
        let a = synthesize(&character, settings, &motions)
            .clip()
            .to_ron()
            .unwrap();
        let b = synthesize(&character, settings, &motions)
            .clip()
            .to_ron()
            .unwrap();
        assert_eq!(a, b, "{}", case.name);
        // Live: after each append, the clip up to the previous motion's end
        // is unchanged by what comes later.
        let mut live = motion_doodle::synth::Synth::new(&character, settings);
        let whole = synthesize(&character, settings, &motions).clip();
        for m in &motions {
            live.append(m);
            let clip = live.clip();
            let until = live.spans().last().map_or(0.0, |s| s.start);
            for k in 0..=(until * 60.0) as usize {
                let t = k as f32 / 60.0;
                let (p, q) = (
                    motion_doodle::synth::pose_at(&clip, t),
                    motion_doodle::synth::pose_at(&whole, t),
                );
                assert!(p.root.distance(q.root) < 1e-3, "{}: t {t}", case.name);
                for (x, y) in p.angles.iter().zip(q.angles) {
                    assert!((x - y).abs() < 1e-4, "{}: t {t}", case.name);
                }
            }
        }
    }
}

#[test]
fn an_edited_distance_moves_this_landing_and_the_later_ones() {
    let mut sketch =
        Sketch::load(concat!(env!("CARGO_MANIFEST_DIR"), "/sketches/walk.ron")).unwrap();
    let before = run(&sketch);
    let first = before.motions[0].clone();
    sketch.edits = vec![motion_doodle::sketch::Edit {
        at: first.t0,
        distance: Some(first.distance + 40.0),
        ..Default::default()
    }];
    let after = run(&sketch);
    let h = after.character.height;
    for (m, span) in after.motions.iter().zip(&after.spans) {
        let end = frame_at(span.end).min(after.baked.frames.len() - 1);
        let d =
            [Joint::NearAnkle, Joint::FarAnkle].map(|j| (after.baked.joint(end, j).x - m.x1).abs());
        assert!(d[0].min(d[1]) <= 0.05 * h, "landing {:?} for {}", d, m.x1);
    }
    assert!((after.motions[1].x1 - before.motions[1].x1 - 40.0).abs() < 1e-3);
}

/// No joint spins the wrong way between two keys: consecutive keys of
/// every angle track are less than 180° apart, so the turn they make is the
/// turn any interpolation (Hermite on the angle, slerp on its quaternion)
/// takes. Found by the glTF export's 120° rule: a flip's landing once
/// dropped its whole turn between two keys, and a knee flipped through its
/// leg line (168° in one key). Printed, not asserted: how many cases still
/// turn some joint more than 45° in one key (1/60 s), the fast transitions
/// that remain at short motions' starts (see the export issue's note).
#[test]
fn no_angle_track_jumps_between_consecutive_keys() {
    use motion_doodle::curves::AnyTrack;
    let mut worst = (0.0f32, String::new());
    let mut bad = Vec::new();
    let mut found = Vec::new();
    let cases = cases();
    for case in &cases {
        let mut case_worst = (0.0f32, String::new());
        let character = Character::from_sketch(&case.sketch).expect("the character reads");
        let mut motions = read_sketch(&case.sketch, character.height, character.facing).motions;
        motion_doodle::segment::apply_edits(&mut motions, &case.sketch.edits);
        let settings = Settings::for_sketch(&case.sketch, &character);
        let synth = synthesize(&character, settings, &motions);
        let spans = synth.spans().to_vec();
        let clip = synth.clip();
        for spike in spikes::spikes(&clip, &spans) {
            let at = spike.span.map_or("gap".into(), |i| {
                let s = &spans[i];
                format!(
                    "{:?} u={:.1}",
                    s.kind,
                    (spike.time - s.start) / (s.end - s.start)
                )
            });
            found.push(format!(
                "{:.0}° {}: {} at t = {:.3} s ({at})",
                spike.steps[1], case.name, spike.track, spike.time
            ));
        }
        for (name, track) in &clip.tracks {
            let AnyTrack::Scalar(track) = track else {
                continue;
            };
            let keys = track.keys();
            for w in keys.windows(2) {
                let step = (w[1].value - w[0].value).abs().to_degrees();
                worse(&mut case_worst, step, || {
                    format!("{}: {name} at t = {:.3} s", case.name, w[0].time)
                });
            }
        }
        if case_worst.0 > 45.0 {
            bad.push(format!("{:.0}° {}", case_worst.0, case_worst.1));
        }
        worse(&mut worst, case_worst.0, || case_worst.1.clone());
    }
    println!(
        "{} of {} cases turn a joint more than 45° in one key (1/60 s):\n  {}",
        bad.len(),
        cases.len(),
        bad.join("\n  ")
    );
    println!(
        "{} spikes (a key step over {}° and {}× both neighbours):\n  {}",
        found.len(),
        spikes::MIN_STEP_DEG,
        spikes::RATIO,
        found.join("\n  ")
    );
    // A ratchet on the snaps that remain (1204 before the fixes of the
    // export issue; see its note): fewer is better, more is a regression.
    // Issue 14 asks at most 20 (144 on main before it; 604 after its
    // first joint limits, mostly knees at touchdowns, where a clamped free
    // foot became a planted one). This ratchet holds what the synthesizer
    // reaches now (docs/motion.md, "What is left").
    assert!(
        found.len() <= SPIKE_RATCHET,
        "{} spikes, more than the {SPIKE_RATCHET} allowed",
        found.len()
    );
    assert!(
        worst.0 < 180.0,
        "a key step of {:.1}° in {}",
        worst.0,
        worst.1
    );
    println!(
        "largest angle step between keys: {:.1}° ({})",
        worst.0, worst.1
    );
}

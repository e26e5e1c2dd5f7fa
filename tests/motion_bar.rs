//! Issue 14's bar, measured the way the issue measures it: poses baked at
//! 60 fps (what `doodle export --fps 60` writes), the hip as the thigh
//! (hip → knee) against the trunk line (neck → pelvis), + forward, the
//! knee as the shank against the thigh, each frame belonging to the motion
//! whose t0..t1 holds it.
//!
//! Two corpora, kept apart:
//! - **tuning** (what the gaits were tuned on): the synthesizer bar's
//!   generated seeds 0..150 and the single gestures from seed 1000, drawn
//!   by the test kit's default hand;
//! - **held out** (what the figures report): seeds 70_000.. and single
//!   gestures from 80_000, drawn by another hand (faster and slower pens,
//!   twice as shaky, more slant, pen lifts) that nothing was tuned on.

use doodle_testkit::samples;
use motion_doodle::export::bake;
use motion_doodle::segment::Motion;
use motion_doodle::sketch::{MotionKind, Sketch};
use motion_doodle::synth::measure::Gauge;
use motion_doodle::synth::{self, Animation};

/// The bar's thresholds, degrees: a little looser than the limits, for
/// measuring from joint positions.
const HIP_EXTENSION: f32 = 30.0;
const LEAP_BACK_HIP: f32 = 55.0;
const HIP_FLEXION: f32 = 125.0;
const KNEE_FLEXION: f32 = 150.0;
const KNEE_HYPEREXTENSION: f32 = 5.0;

/// The share of short walk steps (at most 0.6 H) that must keep the hip
/// within −20..70° and the knee at most 100°: issue 14's bar.
const WALK_ENVELOPE: f64 = 0.95;

#[derive(Default)]
struct Tally {
    frames: usize,
    outside: usize,
    /// Per kind: (frames, outside).
    kinds: std::collections::BTreeMap<MotionKind, (usize, usize)>,
    worst: Vec<String>,
    /// Walk steps of at most 0.6 H: (in the envelope, all).
    envelope: (usize, usize),
    knee_peaks: Vec<f32>,
    worst_walk_hip: (f32, f32),
}

fn kind_at(motions: &[Motion], anim: &Animation, t: f32) -> Option<(usize, MotionKind)> {
    motions.iter().enumerate().find_map(|(i, m)| {
        let (a, b) = (anim.settings.clip_time(m.t0), anim.settings.clip_time(m.t1));
        (t >= a - 1e-4 && t <= b + 1e-4).then_some((i, m.kind))
    })
}

fn measure(name: &str, sketch: &Sketch, tally: &mut Tally) {
    let anim = synth::animate(sketch).expect("the character reads");
    let baked = bake(&anim.clip, &anim.character.skeleton, 60.0);
    let gauge = Gauge::new(&anim.character.skeleton, anim.character.facing.sign());
    let motions = &anim.reading.motions;
    let h = anim.character.height;
    // Per walk step: does every frame keep hip −20..70 and knee ≤ 100?
    let mut step_ok = vec![true; motions.len()];
    let mut step_knee = vec![0.0f32; motions.len()];
    let mut step_worst = vec![(0.0f32, 0.0f32, 0.0f32, 0.0f32); motions.len()];
    for (k, joints) in baked.frames.iter().enumerate() {
        let t = baked.time(k) as f32;
        let at = kind_at(motions, &anim, t);
        let a = gauge.angles(joints);
        let (hip, knee) = (a.hip.map(f32::to_degrees), a.knee.map(f32::to_degrees));
        let leap = at.is_some_and(|(_, kind)| kind == MotionKind::Leap);
        let ext = if leap { LEAP_BACK_HIP } else { HIP_EXTENSION };
        let out = (0..2).any(|i| {
            hip[i] < -ext
                || hip[i] > HIP_FLEXION
                || knee[i] > KNEE_FLEXION
                || knee[i] < -KNEE_HYPEREXTENSION
        });
        tally.frames += 1;
        tally.outside += usize::from(out);
        if let Some((i, kind)) = at {
            let e = tally.kinds.entry(kind).or_default();
            e.0 += 1;
            e.1 += usize::from(out);
            if kind == MotionKind::Walk {
                let inside = (0..2).all(|s| (-20.0..=70.0).contains(&hip[s]) && knee[s] <= 100.0);
                step_ok[i] &= inside;
                step_knee[i] = step_knee[i].max(knee[0].max(knee[1]));
                let w = &mut step_worst[i];
                let hi = hip[0].max(hip[1]);
                if !inside && hi.max(knee[0].max(knee[1])) > w.0.max(w.1) {
                    let a0 = anim.settings.clip_time(motions[i].t0);
                    let a1 = anim.settings.clip_time(motions[i].t1);
                    *w = (
                        hi,
                        knee[0].max(knee[1]),
                        (t - a0) / (a1 - a0),
                        hip[0].min(hip[1]),
                    );
                }
                let lo = hip[0].min(hip[1]);
                tally.worst_walk_hip.0 = tally.worst_walk_hip.0.min(lo);
                tally.worst_walk_hip.1 = tally.worst_walk_hip.1.max(hip[0].max(hip[1]));
            }
        }
        let walkish = at.is_some_and(|(_, kind)| {
            matches!(
                kind,
                MotionKind::Walk | MotionKind::Pause | MotionKind::Stomp
            )
        });
        if out && (tally.worst.len() < 6 || walkish && tally.worst.len() < 16) {
            tally.worst.push(format!(
                "{name} t {t:.3} {:?}: hip {hip:.0?} knee {knee:.0?}",
                at.map(|a| a.1)
            ));
        }
    }
    for (i, m) in motions.iter().enumerate() {
        if m.kind == MotionKind::Walk && m.distance <= 0.6 * h {
            tally.envelope.1 += 1;
            tally.envelope.0 += usize::from(step_ok[i]);
            if !step_ok[i] && tally.worst.len() < 30 {
                let w = step_worst[i];
                let before = if i > 0 {
                    motions[i - 1].kind.as_str()
                } else {
                    "-"
                };
                tally.worst.push(format!(
                    "{name} step {} (after {before}, {:.2} H, height {:.2} H): hip {:.0} (min {:.0}) knee {:.0} at u {:.2}",
                    i + 1, m.distance / h, m.height / h, w.0, w.3, w.1, w.2
                ));
            }
            tally.knee_peaks.push(step_knee[i]);
        }
    }
}

fn report(label: &str, cases: &[(String, Sketch)]) -> Tally {
    let mut tally = Tally::default();
    for (name, sketch) in cases {
        measure(name, sketch, &mut tally);
    }
    println!(
        "{label}: {} sketches, {} frames at 60 fps",
        cases.len(),
        tally.frames
    );
    println!(
        "  frames outside the range of motion: {} ({:.2}%)",
        tally.outside,
        100.0 * tally.outside as f64 / tally.frames.max(1) as f64
    );
    for (kind, (n, out)) in &tally.kinds {
        println!(
            "    {kind:<15} {out:>5} of {n:>6} ({:.2}%)",
            100.0 * *out as f64 / (*n).max(1) as f64
        );
    }
    let mut peaks = tally.knee_peaks.clone();
    peaks.sort_by(f32::total_cmp);
    println!(
        "  walk steps ≤ 0.6 H inside hip −20..70°, knee ≤ 100°: {} of {}; knee peak median {:.0}°; walk hip from {:.0}° to {:.0}°",
        tally.envelope.0,
        tally.envelope.1,
        peaks.get(peaks.len() / 2).copied().unwrap_or(0.0),
        tally.worst_walk_hip.0,
        tally.worst_walk_hip.1
    );
    for w in &tally.worst {
        println!("    {w}");
    }
    tally
}

fn assert_bar(t: &Tally) {
    assert!(
        t.outside as f64 <= 0.005 * t.frames as f64,
        "{} of {} frames outside",
        t.outside,
        t.frames
    );
    for kind in [
        MotionKind::Walk,
        MotionKind::Tiptoe,
        MotionKind::Stomp,
        MotionKind::StompInPlace,
        MotionKind::Shuffle,
        MotionKind::Pause,
    ] {
        let (_, out) = t.kinds.get(&kind).copied().unwrap_or_default();
        assert_eq!(out, 0, "{kind}: {out} frames outside");
    }
    assert!(
        t.envelope.0 as f64 >= WALK_ENVELOPE * t.envelope.1 as f64,
        "walk envelope {} of {}",
        t.envelope.0,
        t.envelope.1
    );
}

#[test]
fn held_out_doodles_move_within_the_human_range() {
    let t = report("held out (another hand)", &samples::held_out_corpus());
    assert!(t.envelope.1 >= 20, "too few short walk steps to judge");
    assert_bar(&t);
}

#[test]
fn tuning_doodles_move_within_the_human_range() {
    let cases = samples::tuning_corpus();
    let t = report("tuning", &cases);
    assert_bar(&t);
}

/// `doodle check` (the library call the command makes) on every file in
/// `sketches/`: every file passes every figure (issue 14), and no joint
/// leaves its limits in any.
#[test]
fn doodle_check_passes_on_the_sketches() {
    let limits = synth::limits::Limits::builtin();
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("sketches");
    let mut files: Vec<_> = std::fs::read_dir(&dir)
        .expect("sketches/ reads")
        .map(|e| e.expect("an entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == "ron"))
        .collect();
    files.sort();
    assert!(files.len() >= 19, "{} sketches", files.len());
    let mut bad = Vec::new();
    let mut failing = Vec::new();
    for path in &files {
        let name = path.file_name().unwrap().to_string_lossy().to_string();
        let sketch = Sketch::load(path).expect("the sketch loads");
        let anim = synth::animate(&sketch).unwrap();
        let r = synth::check::check(&anim, limits);
        print!("{}", r.text(&name));
        if r.outside > 0 {
            bad.push(name.clone());
        }
        if !r.ok {
            failing.push(name);
        }
    }
    println!(
        "doodle check passes {} of {}; fails on {failing:?}",
        files.len() - failing.len(),
        files.len()
    );
    assert!(bad.is_empty(), "joints outside their limits in {bad:?}");
    assert!(failing.is_empty(), "doodle check fails on {failing:?}");
}

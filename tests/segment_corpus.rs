//! The segmenter on a corpus of hand-drawn doodles from the test kit: many
//! seeds, H from 100 to 240, both facings, slant, speed and jitter varied,
//! both directions, mixed sequences of 1 to 8 gestures. Prints the accuracy,
//! every confusion, and the height and distance errors.

use doodle_testkit::GestureTruth;
use doodle_testkit::doodle;
use doodle_testkit::score::{Step, align};
use motion_doodle::segment::{Motion, read_strokes};
use motion_doodle::sketch::{Direction, MotionKind};
use std::collections::BTreeMap;

struct Tally {
    gestures: usize,
    errors: usize,
    confusions: BTreeMap<String, usize>,
    height_err: Vec<f32>,
    distance_err: Vec<f32>,
}

fn label(kind: MotionKind, dir: Direction) -> String {
    format!("{kind}/{dir}")
}

fn score(t: &mut Tally, truth: &[GestureTruth], read: &[Motion]) {
    let tl: Vec<_> = truth.iter().map(|g| (g.kind, g.direction)).collect();
    let rl: Vec<_> = read.iter().map(|m| (m.kind, m.direction)).collect();
    let (d, steps) = align(&tl, &rl);
    t.gestures += tl.len();
    t.errors += d;
    for s in steps {
        let key = match s {
            Step::Match(i, j) => {
                let (g, m) = (&truth[i], &read[j]);
                if g.height > 0.0 {
                    t.height_err.push((m.height - g.height).abs() / g.height);
                }
                if g.distance() > 0.2 * 100.0 {
                    t.distance_err
                        .push((m.distance - g.distance()).abs() / g.distance());
                }
                continue;
            }
            Step::Substitute(i, j) => format!(
                "{} read as {}",
                label(tl[i].0, tl[i].1),
                label(rl[j].0, rl[j].1)
            ),
            Step::Miss(i) => format!("{} missed", label(tl[i].0, tl[i].1)),
            Step::Extra(j) => format!("extra {}", label(rl[j].0, rl[j].1)),
        };
        *t.confusions.entry(key).or_default() += 1;
    }
}

fn median(v: &mut [f32]) -> f32 {
    v.sort_by(f32::total_cmp);
    v.get(v.len() / 2).copied().unwrap_or(0.0)
}

fn corpus(seeds: u64, single: bool) -> Tally {
    let mut t = Tally {
        gestures: 0,
        errors: 0,
        confusions: BTreeMap::new(),
        height_err: Vec::new(),
        distance_err: Vec::new(),
    };
    for seed in 0..seeds {
        let (spec, drawn) = doodle::corpus_case(seed, single);
        let reading = read_strokes(&drawn.strokes, spec.h, spec.facing, 600.0);
        score(&mut t, &drawn.truth, &reading.motions);
    }
    t
}

fn report(name: &str, t: &mut Tally) -> f64 {
    let accuracy = 1.0 - t.errors as f64 / t.gestures as f64;
    println!(
        "{name}: {} gestures, accuracy {:.2}% (1 - edit distance / length)",
        t.gestures,
        accuracy * 100.0
    );
    let mut c: Vec<_> = t.confusions.iter().collect();
    c.sort_by(|a, b| b.1.cmp(a.1));
    for (what, n) in c {
        println!("  {n:4} × {what}");
    }
    println!(
        "  median height error {:.1}%, median distance error {:.1}%",
        median(&mut t.height_err) * 100.0,
        median(&mut t.distance_err) * 100.0
    );
    accuracy
}

#[test]
fn every_gesture_alone_reads_right() {
    let mut t = corpus(23 * 12, true);
    let accuracy = report("single gestures", &mut t);
    assert!(accuracy >= 0.97, "accuracy {accuracy}");
}

#[test]
fn mixed_doodles_read_at_97_percent() {
    let mut t = corpus(600, false);
    let accuracy = report("mixed doodles", &mut t);
    assert!(accuracy >= 0.97, "accuracy {accuracy}");
    assert!(median(&mut t.height_err) <= 0.10);
    assert!(median(&mut t.distance_err) <= 0.10);
}

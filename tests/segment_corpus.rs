//! The segmenter on doodles drawn by every hand of the test kit
//! (`testkit::hands`: clean, hasty, mouse, tablet, and the trackpad and
//! shaky hands it was never designed against), H from 100 to 230 px (the
//! shaky hand 80 to 160), both facings, every kind in every direction,
//! single gestures and mixed sequences of 1 to 8.
//!
//! Every figure here is computed on the **held-back** seeds
//! (`hands::HELD_OUT` on); the reader's thresholds were fitted on the
//! tuning seeds below it only (`docs/gestures.md`, How the reader is
//! measured). The test prints, per hand, the accuracy (1 − edit distance
//! between the drawn and read (kind, direction) sequences / gestures
//! drawn), the accuracy per kind, every confusion, the confusion table and
//! the median height and distance errors; it asserts the clean hand's
//! single gestures at 100 % per kind and every hand's floor, and (ignored
//! while it is not reached) the bar of issue 15.

use doodle_testkit::hands::{self, HELD_OUT, Style};
use doodle_testkit::tally::{Tally, side_by_side};
use motion_doodle::segment::read_strokes;
use motion_doodle::sketch::MotionKind;

/// Mixed doodles per hand, and single gestures per hand (15 of each of the
/// vocabulary's 23 (kind, direction) pairs).
const MIXED: u64 = 300;
const SINGLE: u64 = 23 * 10;

fn read_corpus(style: Style, first_seed: u64, n: u64, single: bool) -> Tally {
    let mut t = Tally::default();
    for seed in first_seed..first_seed + n {
        let (spec, drawn) = hands::case(style, seed, single);
        let reading = read_strokes(&drawn.strokes, spec.h, spec.facing, 600.0);
        t.add(&drawn.truth, &reading.motions, spec.h);
    }
    t
}

/// Issue 15's bar on mixed doodles: (accuracy, median height and distance
/// error). The trackpad and shaky hands were not designed against and have
/// none.
fn bar(style: Style) -> Option<(f64, f32)> {
    match style {
        Style::Clean | Style::Mouse | Style::Tablet => Some((0.99, 0.03)),
        Style::Hasty => Some((0.95, 0.03)),
        Style::Trackpad | Style::Shaky => None,
    }
}

/// What the reader reaches now on the held-back seeds, a little under the
/// figures printed (so that a change for the worse fails, not noise): the
/// floor below which no change may take it. Held back as of the last
/// change: clean 100.00 %, mouse 99.78 %, tablet 99.25 %, hasty 95.24 %,
/// trackpad 94.24 %, shaky 92.61 % (first measured, never tuned on);
/// median height / distance errors 1.9 / 1.3 %, 2.1 / 1.4 %, 2.0 / 1.2 %,
/// 2.6 / 2.2 %, 3.0 / 1.9 %, 2.2 / 2.2 %.
fn floor(style: Style) -> (f64, f32) {
    match style {
        Style::Clean | Style::Mouse => (0.995, 0.025),
        Style::Tablet => (0.99, 0.025),
        Style::Hasty => (0.95, 0.03),
        Style::Trackpad => (0.94, 0.035),
        Style::Shaky => (0.92, 0.025),
    }
}

fn check(t: &Tally, style: Style, (acc, size): (f64, f32), failures: &mut Vec<String>) {
    if t.accuracy() < acc {
        failures.push(format!(
            "{} accuracy {:.2}% < {:.1}%",
            style.name(),
            t.accuracy() * 100.0,
            acc * 100.0
        ));
    }
    if t.median_height_err() > size || t.median_distance_err() > size {
        failures.push(format!(
            "{} sizes {:.1}% {:.1}%",
            style.name(),
            t.median_height_err() * 100.0,
            t.median_distance_err() * 100.0
        ));
    }
}

#[test]
fn every_gesture_alone_reads_right_per_kind() {
    let mut failures = Vec::new();
    for style in Style::ALL {
        let t = read_corpus(style, HELD_OUT, SINGLE, true);
        println!(
            "{}",
            t.report(&format!("held-back single gestures, {}", style.name()))
        );
        // Every kind alone reads right, every time, on the clean hand.
        if style != Style::Clean {
            continue;
        }
        // A fall needs an edge to fall from: it is read in
        // tests/terrain_reading.rs, over terrain.
        for kind in MotionKind::ALL.into_iter().filter(|&k| k != MotionKind::Fall) {
            let acc = t.kind_accuracy(kind).unwrap_or(0.0);
            if acc < 1.0 {
                failures.push(format!("{} {kind}: {:.1}%", style.name(), acc * 100.0));
            }
        }
    }
    assert!(failures.is_empty(), "{failures:?}");
}

#[test]
fn mixed_doodles_hold_their_floor_on_every_hand() {
    let mut failures = Vec::new();
    for style in Style::ALL {
        let t = read_corpus(style, HELD_OUT, MIXED, false);
        println!(
            "{}",
            t.report(&format!("held-back mixed doodles, {}", style.name()))
        );
        println!("{}", t.table());
        check(&t, style, floor(style), &mut failures);
    }
    assert!(failures.is_empty(), "{failures:?}");
}

/// Issue 15's bar, asserted on the held-back seeds: clean, mouse and
/// tablet 99 %, hasty 95 %, median sizes within 3 % (docs/gestures.md).
#[test]
fn mixed_doodles_meet_the_bar() {
    let mut failures = Vec::new();
    for style in Style::ALL {
        let Some(bar) = bar(style) else { continue };
        let t = read_corpus(style, HELD_OUT, MIXED, false);
        println!(
            "{}",
            t.report(&format!("held-back mixed doodles, {}", style.name()))
        );
        check(&t, style, bar, &mut failures);
    }
    assert!(failures.is_empty(), "{failures:?}");
}

/// The same report on the tuning seeds, for fitting: `cargo test --test
/// segment_corpus -- --ignored --nocapture`. Never asserted.
#[test]
#[ignore]
fn tuning_report() {
    for style in Style::ALL {
        if !style.tuned_on() {
            continue; // the trackpad and shaky hands: never looked at while tuning
        }
        let t = read_corpus(style, 0, MIXED, false);
        println!("{}", t.report(&format!("TUNING mixed, {}", style.name())));
        println!("{}", t.table());
        let s = read_corpus(style, 0, SINGLE, true);
        println!("{}", s.report(&format!("TUNING single, {}", style.name())));
    }
}

/// What was drawn and what was read for one tuning case, for fitting:
/// `HAND=hasty SEED=12 SINGLE=1 cargo test --test segment_corpus show_case
/// -- --ignored --nocapture`.
#[test]
#[ignore]
fn show_case() {
    let var = |k: &str| std::env::var(k).unwrap_or_default();
    let style = Style::ALL
        .into_iter()
        .find(|s| s.name() == var("HAND"))
        .unwrap_or(Style::Clean);
    let single = !var("SINGLE").is_empty();
    for seed in var("SEED").split(',').filter_map(|s| s.parse::<u64>().ok()) {
        assert!(seed < HELD_OUT, "held-back seeds are not for looking at");
        assert!(style.tuned_on(), "{} is never looked at", style.name());
        let (spec, drawn) = hands::case(style, seed, single);
        let reading = read_strokes(&drawn.strokes, spec.h, spec.facing, 600.0);
        let mut t = Tally::default();
        t.add(&drawn.truth, &reading.motions, spec.h);
        if !var("ERRORS").is_empty() && t.errors == 0 {
            continue;
        }
        println!("seed {seed}: H {:.0}, facing {}", spec.h, spec.facing);
        print!("{}", side_by_side(&drawn.truth, &reading.motions));
    }
}

//! The reader's fitting harness, in release speed: per-hand figures and
//! confusions on the **tuning** seeds (`hands::HELD_OUT` splits them from
//! the held-back ones, `docs/gestures.md`), with the reader's `Params`
//! overridden from the environment.
//!
//! ```text
//! cargo run --release -p doodle-testkit --example tune_reader
//!   N=300          mixed doodles per hand (SINGLE=1: single gestures)
//!   HANDS=hasty    only these hands (comma-separated)
//!   P=dip=0.1      Params overrides (comma-separated name=value)
//!   ERRS=1         each misread doodle: what was confused
//!   SHOW=12        one tuning case, drawn and read side by side
//!   TABLE=1        the confusion table
//!   TIME=1         the 60 s doodle's read time instead
//!   HELD=1         the held-back seeds: for the figures reported, never
//!                  for fitting (SHOW refuses them); the trackpad and
//!                  shaky hands are only ever run with it
//! ```

use doodle_segment::{Params, Reader, Reading};
use doodle_sketch::{Facing, Stroke};
use doodle_testkit::doodle;
use doodle_testkit::hands::{self, HELD_OUT, Style};
use doodle_testkit::score::{Step, align};
use doodle_testkit::tally::{Tally, side_by_side};
use std::time::Instant;

/// The ground line the corpus is drawn on (`hands::case`).
const GROUND: f32 = 600.0;

fn var(k: &str) -> String {
    std::env::var(k).unwrap_or_default()
}

/// Reads strokes as `read_strokes` does, with the given parameters.
fn read(strokes: &[Stroke], h: f32, facing: Facing, p: Params) -> Reading {
    let mut order: Vec<&Stroke> = strokes.iter().filter(|s| s.points.len() > 1).collect();
    order.sort_by(|a, b| {
        a.start()
            .unwrap_or(0.0)
            .total_cmp(&b.start().unwrap_or(0.0))
    });
    let mut r = Reader::with_params(h, facing, GROUND, p);
    for s in order {
        for &x in &s.points {
            r.push(x);
        }
        r.lift();
    }
    r.finish()
}

/// The defaults with the overrides of `P`.
fn params() -> Params {
    let mut p = Params::default();
    for kv in var("P").split(',').filter(|x| !x.is_empty()) {
        let Some((k, v)) = kv.split_once('=') else {
            panic!("P: {kv} is not name=value");
        };
        let v: f32 = v.parse().unwrap_or_else(|_| panic!("P: {v} is no number"));
        let slot = match k {
            "air" => &mut p.air,
            "touch" => &mut p.touch,
            "settle" => &mut p.settle,
            "reland" => &mut p.reland,
            "reland_rise" => &mut p.reland_rise,
            "follow" => &mut p.follow,
            "along" => &mut p.along,
            "dip" => &mut p.dip,
            "min_arc" => &mut p.min_arc,
            "final_after" => &mut p.final_after,
            "spike" => &mut p.spike,
            "loop_area" => &mut p.loop_area,
            "loop_round" => &mut p.loop_round,
            "turn_scale" => &mut p.turn_scale,
            "pointed" => &mut p.pointed,
            "crown" => &mut p.crown,
            "pointed_whole" => &mut p.pointed_whole,
            "crown_still" => &mut p.crown_still,
            "middle" => &mut p.middle,
            "middle_ref" => &mut p.middle_ref,
            "middle_weight" => &mut p.middle_weight,
            "steep_ref" => &mut p.steep_ref,
            "steep_weight" => &mut p.steep_weight,
            "short_ref" => &mut p.short_ref,
            "short_weight" => &mut p.short_weight,
            "hold_radius" => &mut p.hold_radius,
            "hold_speed" => &mut p.hold_speed,
            "hold_pace" => &mut p.hold_pace,
            "hold_time" => {
                p.hold_time = v as f64;
                continue;
            }
            "hold_smooth" => {
                p.hold_smooth = v as f64;
                continue;
            }
            _ => panic!("P: no parameter {k}"),
        };
        *slot = v;
    }
    p
}

/// What was confused in one doodle, as `drawn>read` words.
fn confusions(
    drawn: &[(doodle_sketch::MotionKind, doodle_sketch::Direction)],
    reading: &Reading,
) -> String {
    let rl: Vec<_> = reading
        .motions
        .iter()
        .map(|m| (m.kind, m.direction))
        .collect();
    let (_, steps) = align(drawn, &rl);
    let words: Vec<String> = steps
        .iter()
        .filter_map(|s| match *s {
            Step::Match(..) => None,
            Step::Substitute(i, j) => Some(format!("{}>{}", drawn[i].0, rl[j].0)),
            Step::Miss(i) => Some(format!("{}>none", drawn[i].0)),
            Step::Extra(j) => Some(format!("none>{}", rl[j].0)),
        })
        .collect();
    words.join(" ")
}

fn time_minute_doodle(p: Params) {
    let strokes = [doodle::minute_doodle()];
    let reads = 200;
    let mut best = f64::INFINITY;
    for _ in 0..5 {
        let start = Instant::now();
        for _ in 0..reads {
            std::hint::black_box(read(&strokes, 160.0, Facing::Right, p));
        }
        best = best.min(start.elapsed().as_secs_f64() / reads as f64);
    }
    println!(
        "60 s doodle: {} samples, best {:.3} ms a read",
        strokes[0].points.len(),
        best * 1e3
    );
}

fn main() {
    let p = params();
    if !var("TIME").is_empty() {
        time_minute_doodle(p);
        return;
    }
    let n: u64 = var("N").parse().unwrap_or(300);
    let held = !var("HELD").is_empty();
    let first = if held { HELD_OUT } else { 0 };
    let single = !var("SINGLE").is_empty();
    let show: Vec<u64> = var("SHOW")
        .split(',')
        .filter_map(|s| s.parse().ok())
        .collect();
    assert!(
        !held || show.is_empty(),
        "held-back seeds are not for looking at"
    );
    let hands = Style::ALL
        .into_iter()
        .filter(|s| var("HANDS").is_empty() || var("HANDS").split(',').any(|h| h == s.name()))
        // The trackpad and shaky hands are never looked at while tuning.
        .filter(|s| held || s.tuned_on());
    for style in hands {
        let mut t = Tally::default();
        for seed in first..first + n {
            let (spec, drawn) = hands::case(style, seed, single);
            let reading = read(&drawn.strokes, spec.h, spec.facing, p);
            let errors = t.errors;
            t.add(&drawn.truth, &reading.motions, spec.h);
            if !var("ERRS").is_empty() && t.errors > errors {
                let tl: Vec<_> = drawn.truth.iter().map(|g| (g.kind, g.direction)).collect();
                let what = confusions(&tl, &reading);
                println!("ERR {} {seed} H {:.0} {what}", style.name(), spec.h);
            }
            if show.contains(&seed) {
                println!("seed {seed}: H {:.0}, facing {}", spec.h, spec.facing);
                print!("{}", side_by_side(&drawn.truth, &reading.motions));
            }
        }
        let set = if held { "HELD" } else { "TUNE" };
        println!("{}", t.report(&format!("{set} {}", style.name())));
        if !var("TABLE").is_empty() {
            println!("{}", t.table());
        }
    }
}

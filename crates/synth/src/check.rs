//! `doodle check`: whether a sketch's animation is one a body could make,
//! measured on the poses every export shows (frames at 60 fps, joints from
//! forward kinematics, as `doodle export --fps 60` writes them):
//!
//! - frames with a joint outside its limit (`assets/limits.ron`, with the
//!   measuring tolerance of [`tolerance`]), and the worst one;
//! - foot skate (a toe on the ground that moves) and ground penetration;
//! - landings against the doodle's x1 and apexes against its height;
//! - the centre of mass in flight against the best parabola through it;
//! - the largest step of any angle track from one key to the next.
//!
//! Each figure has its limit; the report passes when all are within them.

use super::limits::{Limits, Measure};
use super::measure::{Angles, Gauge};
use super::{Animation, Sampler};
use doodle_character::Joint;
use doodle_curves::AnyTrack;
use doodle_sketch::terrain::UNDER_TOLERANCE;
use doodle_sketch::{Direction, MotionKind};
use glam::Vec2;
use serde::Serialize;

/// Frames per second of the measurement (the bar's `--fps 60`).
pub const FPS: f64 = 60.0;

/// How much looser than the limits a measured angle may be, degrees, below
/// the minimum and above the maximum: issue 14's bar, which allows for
/// measuring from joint positions (hip extension 30° for the 20° limit,
/// 55° for a leap's 45°; knee hyperextension 5°; flexion of hip and knee
/// none), and 5° either way for the joints the bar does not name.
/// (Each with [`ROUNDING`] more: the CSV's joints are rounded to 0.001 px.)
pub fn tolerance(m: Measure) -> (f32, f32) {
    let (lo, hi) = match m {
        Measure::Hip => (10.0, 0.0),
        Measure::Knee => (5.0, 0.0),
        _ => (5.0, 5.0),
    };
    (lo + ROUNDING, hi + ROUNDING)
}

/// Degrees of measuring noise: a joint at exactly its limit reads within
/// this of it.
pub const ROUNDING: f32 = 0.05;

/// The limits of the other figures.
pub mod limit {
    /// px a toe on the ground may move between frames (issue 12's bar).
    pub const SKATE: f32 = 0.5;
    /// px a foot may go below the ground.
    pub const PENETRATION: f32 = 1.0;
    /// Landing ankle off the doodle's x1, in H.
    pub const LANDING: f32 = 0.05;
    /// Pelvis rise off the drawn height, as a fraction of it.
    pub const APEX: f32 = 0.10;
    /// Centre of mass off its parabola while no foot is down, in H. A
    /// body in flight cannot leave its parabola; the synthesizer flies the
    /// pelvis ballistically while the limbs move about it (a few hundredths
    /// of H), and a flip bends its centre of mass through the drawn loop's
    /// centre (issue 12's bar: within 0.1 H of it), which costs up to about
    /// 0.07 H.
    pub const PARABOLA: f32 = 0.08;
    /// Degrees any angle may turn from one key (1/60 s) to the next: 2,700
    /// °/s, twice the fastest knee of a sprint; a flip's root turns 15°.
    pub const KEY_STEP: f32 = 45.0;
}

/// A joint outside its limit at one frame.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Outside {
    /// e.g. "near hip".
    pub joint: String,
    pub time: f32,
    pub motion: Option<MotionKind>,
    /// Degrees.
    pub angle: f32,
    /// The limit it passed, degrees (without the tolerance).
    pub limit: f32,
}

/// One figure and its limit.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Figure {
    pub name: &'static str,
    pub value: f32,
    pub limit: f32,
    pub unit: &'static str,
    pub ok: bool,
    /// Where the worst of it is.
    pub at: String,
}

/// The whole report.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Report {
    pub frames: usize,
    pub fps: f64,
    /// Frames with some joint outside its limit.
    pub outside: usize,
    /// The frame whose joint is furthest outside (or, when none is, the
    /// one nearest its limit).
    pub worst: Option<Outside>,
    pub figures: Vec<Figure>,
    pub ok: bool,
}

/// One baked frame: the joints (in `Joint::ALL` order) and the centre of
/// mass.
struct Frame {
    t: f32,
    joints: Vec<Vec2>,
    com: Vec2,
}

fn frames(anim: &Animation) -> Vec<Frame> {
    let clip = &anim.clip;
    let last = (clip.duration as f64 * FPS + 1e-9).floor() as usize;
    let mut sampler = Sampler::new(clip);
    (0..=last)
        .map(|k| {
            let t = (k as f64 / FPS) as f32;
            let posed = anim.character.skeleton.forward(&sampler.pose(t));
            Frame {
                t,
                joints: posed.joints.to_vec(),
                com: posed.com,
            }
        })
        .collect()
}

/// A motion's clip-time span.
struct Span {
    kind: MotionKind,
    index: usize,
    start: f32,
    end: f32,
}

fn spans(anim: &Animation) -> Vec<Span> {
    anim.reading
        .motions
        .iter()
        .enumerate()
        .map(|(index, m)| Span {
            kind: m.kind,
            index,
            start: anim.settings.clip_time(m.t0),
            end: anim.settings.clip_time(m.t1),
        })
        .collect()
}

fn span_at(spans: &[Span], t: f32) -> Option<&Span> {
    spans
        .iter()
        .find(|s| t >= s.start - 1e-4 && t <= s.end + 1e-4)
}

/// Each joint of a frame against its limit: (joint name, angle, limit, how
/// far past it with the tolerance, degrees; negative inside).
fn joint_readings(a: &Angles, limits: &Limits, leap: bool) -> Vec<(String, f32, f32, f32)> {
    let mut out = Vec::new();
    let mut push = |name: String, v: f32, m: Measure| {
        let r = if m == Measure::Hip {
            limits.hip(leap)
        } else {
            limits.range(m)
        };
        let (v, lo, hi) = (v.to_degrees(), r.min.to_degrees(), r.max.to_degrees());
        let (tol_lo, tol_hi) = tolerance(m);
        // Round the circle: a shoulder read at −170° is 10° past 180°, so
        // the reading a turn either way counts too, the nearest one kept.
        let (past, limit) = [v - 360.0, v, v + 360.0]
            .into_iter()
            .map(|c| {
                let (below, above) = (lo - tol_lo - c, c - hi - tol_hi);
                if below > above {
                    (below, lo)
                } else {
                    (above, hi)
                }
            })
            .min_by(|a, b| a.0.total_cmp(&b.0))
            .unwrap_or((0.0, hi));
        out.push((name, v, limit, past));
    };
    for (i, side) in ["near", "far"].into_iter().enumerate() {
        push(format!("{side} hip"), a.hip[i], Measure::Hip);
        push(format!("{side} knee"), a.knee[i], Measure::Knee);
        push(format!("{side} ankle"), a.ankle[i], Measure::Ankle);
        push(format!("{side} shoulder"), a.shoulder[i], Measure::Shoulder);
        push(format!("{side} elbow"), a.elbow[i], Measure::Elbow);
    }
    push("neck".into(), a.neck, Measure::Neck);
    out
}

/// Checks `anim` against the limits.
pub fn check(anim: &Animation, limits: &Limits) -> Report {
    let frames = frames(anim);
    let spans = spans(anim);
    let h = anim.character.height;
    // The floor under a point: the surface under it over terrain
    // (terrain.md: within 0.1 H), the ground line otherwise.
    let surface = &anim.surface;
    let tolerance = UNDER_TOLERANCE * h;
    let floor = |p: Vec2| {
        if surface.is_flat() {
            anim.settings.ground
        } else {
            surface.y_under(p, tolerance)
        }
    };
    let gauge = Gauge::new(&anim.character.skeleton, anim.character.facing.sign());
    let mut outside = 0;
    let mut worst: Option<(f32, Outside)> = None;
    for f in &frames {
        let span = span_at(&spans, f.t);
        let leap = span.is_some_and(|s| s.kind == MotionKind::Leap);
        let mut out = false;
        for (joint, angle, limit, past) in joint_readings(&gauge.angles(&f.joints), limits, leap) {
            out |= past > 0.0;
            if worst.as_ref().is_none_or(|w| past > w.0) {
                let motion = span.map(|s| s.kind);
                worst = Some((
                    past,
                    Outside {
                        joint,
                        time: f.t,
                        motion,
                        angle,
                        limit,
                    },
                ));
            }
        }
        outside += usize::from(out);
    }
    let mut figures = Vec::new();
    let mut figure = |name, value: f32, limit: f32, unit, at: String| {
        figures.push(Figure {
            name,
            value,
            limit,
            unit,
            ok: value <= limit,
            at,
        });
    };
    let (skate, below) = feet(&frames, &spans, &floor);
    figure("foot skate", skate.0, limit::SKATE, "px", skate.1);
    figure(
        "ground penetration",
        below.0,
        limit::PENETRATION,
        "px",
        below.1,
    );
    let (landing, apex) = landings(anim, &frames, &spans, &floor);
    figure(
        "landing off x1",
        landing.0 / h,
        limit::LANDING,
        "H",
        landing.1,
    );
    if !surface.is_flat() {
        let height = landing_heights(anim, &frames, &spans, &floor);
        figure(
            "landing off its surface",
            height.0 / h,
            limit::LANDING,
            "H",
            height.1,
        );
    }
    figure(
        "apex off the drawn height",
        apex.0,
        limit::APEX,
        "of it",
        apex.1,
    );
    let para = parabola(&frames, &spans, &floor);
    figure(
        "centre of mass off its parabola",
        para.0 / h,
        limit::PARABOLA,
        "H",
        para.1,
    );
    let step = key_step(anim);
    figure(
        "largest key-to-key step",
        step.0,
        limit::KEY_STEP,
        "°",
        step.1,
    );
    let ok = outside == 0 && figures.iter().all(|f| f.ok);
    Report {
        frames: frames.len(),
        fps: FPS,
        outside,
        worst: worst.map(|w| w.1),
        figures,
        ok,
    }
}

type Worst = (f32, String);

fn worse(w: &mut Worst, v: f32, at: impl FnOnce() -> String) {
    if v > w.0 {
        *w = (v, at());
    }
}

const FEET: [(Joint, Joint); 2] = [
    (Joint::NearAnkle, Joint::NearToe),
    (Joint::FarAnkle, Joint::FarToe),
];

/// Skate (toes within 0.5 px of the ground in two frames, outside a
/// shuffle, which slides by design) and the deepest point below ground.
fn feet(frames: &[Frame], spans: &[Span], floor: &dyn Fn(Vec2) -> f32) -> (Worst, Worst) {
    let mut skate = (0.0, String::new());
    let mut below = (0.0, String::new());
    let sliding = |t: f32| {
        spans
            .iter()
            .any(|s| s.kind == MotionKind::Shuffle && t >= s.start - 0.02 && t <= s.end + 0.02)
    };
    for (k, f) in frames.iter().enumerate() {
        for (ankle, toe) in FEET {
            for j in [ankle, toe] {
                let p = f.joints[j as usize];
                worse(&mut below, p.y - floor(p), || {
                    format!("{j} at {:.3} s", f.t)
                });
            }
            let Some(g) = frames.get(k + 1) else { continue };
            let (a, b) = (f.joints[toe as usize], g.joints[toe as usize]);
            let on = |p: Vec2| (p.y - floor(p)).abs() <= 0.5;
            if on(a) && on(b) && !sliding(f.t) && !sliding(g.t) {
                worse(&mut skate, a.distance(b), || {
                    format!("{toe} at {:.3} s", f.t)
                });
            }
        }
    }
    (skate, below)
}

fn frame_at(t: f32, frames: &[Frame]) -> usize {
    ((t as f64 * FPS).round().max(0.0) as usize).min(frames.len().saturating_sub(1))
}

/// Landing ankles against x1 (px) and apexes against the drawn height (a
/// fraction of it).
fn landings(
    anim: &Animation,
    frames: &[Frame],
    spans: &[Span],
    floor: &dyn Fn(Vec2) -> f32,
) -> (Worst, Worst) {
    let mut landing = (0.0, String::new());
    let mut apex = (0.0, String::new());
    let stand = frames[0].joints[Joint::Pelvis as usize].y;
    // Over terrain the rise is measured from standing on the higher end
    // (terrain.md: an airborne gesture's apex is above the higher end).
    let toe = frames[0].joints[Joint::NearToe as usize];
    let stand_height = floor(toe) - stand;
    for s in spans {
        let m = &anim.reading.motions[s.index];
        let end = frame_at(s.end, frames);
        let both = matches!(
            m.kind,
            MotionKind::Jump | MotionKind::FrontFlip | MotionKind::BackFlip
        );
        if m.direction != Direction::InPlace && m.kind != MotionKind::Pause {
            let d = [Joint::NearAnkle, Joint::FarAnkle]
                .map(|j| (frames[end].joints[j as usize].x - m.x1).abs());
            let off = if both { d[0].max(d[1]) } else { d[0].min(d[1]) };
            worse(&mut landing, off, || {
                format!("motion {} ({}) ending {:.2} s", s.index + 1, m.kind, s.end)
            });
        }
        let rises = matches!(
            m.kind,
            MotionKind::Hop | MotionKind::Jump | MotionKind::Leap | MotionKind::JumpInPlace
        );
        if rises && m.height > 0.0 {
            let stand = match (anim.surface.is_flat(), m.y0, m.y1) {
                (false, Some(y0), Some(y1)) => y0.min(y1) - stand_height,
                _ => stand,
            };
            let rise = frames[frame_at(s.start, frames)..=end]
                .iter()
                .map(|f| stand - f.joints[Joint::Pelvis as usize].y)
                .fold(f32::MIN, f32::max);
            worse(&mut apex, (rise - m.height).abs() / m.height, || {
                format!(
                    "motion {} ({}) rose {rise:.1} px for {:.1}",
                    s.index + 1,
                    m.kind,
                    m.height
                )
            });
        }
    }
    (landing, apex)
}

/// Over terrain, each landing's feet against the surface it lands on
/// (terrain.md: "at the height of the landing surface"): at the motion's
/// end, the landing foot nearest its surface, its toe's px off the
/// surface under it, and the surface under its ankle against the doodle's
/// `y1` where the reader gave one.
fn landing_heights(
    anim: &Animation,
    frames: &[Frame],
    spans: &[Span],
    floor: &dyn Fn(Vec2) -> f32,
) -> Worst {
    let mut worst = (0.0, String::new());
    for s in spans {
        let m = &anim.reading.motions[s.index];
        if !m.kind.leaves_the_ground() {
            continue;
        }
        let f = &frames[frame_at(s.end, frames)];
        let off = [
            (Joint::NearAnkle, Joint::NearToe),
            (Joint::FarAnkle, Joint::FarToe),
        ]
        .map(|(a, t)| {
            let (ankle, toe) = (f.joints[a as usize], f.joints[t as usize]);
            // The toe on the surface under it, or on the edge of the
            // surface under the ankle (terrain.md: "on a step edge, the
            // toe takes the edge"); the surface under the ankle (at x1, as
            // the doodle's y1 is) at y1.
            let surface = floor(Vec2::new(ankle.x, toe.y));
            let drawn = m.y1.map_or(0.0, |y1| (surface - y1).abs());
            let on = (toe.y - floor(toe)).abs().min((toe.y - surface).abs());
            on.max(drawn)
        })
        .into_iter()
        .fold(f32::INFINITY, f32::min);
        worse(&mut worst, off, || {
            format!("motion {} ({}) ending {:.2} s", s.index + 1, m.kind, s.end)
        });
    }
    worst
}

/// The centre of mass over each airborne motion's frames with both feet
/// off the ground, against the least-squares parabola in time through it
/// (y) and the line (x): the largest distance, px.
fn parabola(frames: &[Frame], spans: &[Span], floor: &dyn Fn(Vec2) -> f32) -> Worst {
    let mut worst = (0.0, String::new());
    for s in spans.iter().filter(|s| s.kind.leaves_the_ground()) {
        let up: Vec<&Frame> = frames
            .iter()
            .filter(|f| f.t >= s.start && f.t <= s.end)
            .filter(|f| {
                FEET.iter().all(|&(a, t)| {
                    let (ankle, toe) = (f.joints[a as usize], f.joints[t as usize]);
                    // A toe that takes the edge of the surface under its
                    // ankle (terrain.md: "on a step edge, the toe takes the
                    // edge") stands, as `landing_heights` has it, though
                    // the floor under the toe itself is the lower one: a
                    // jump that landed with its toes 4 px over a
                    // platform's edge counted its absorb as flight (0.65 H
                    // off the parabola).
                    let edge = floor(Vec2::new(ankle.x, toe.y));
                    ankle.y < floor(ankle) - 1.0 && toe.y < floor(toe) - 1.0 && toe.y < edge - 1.0
                })
            })
            .collect();
        if up.len() < 4 {
            continue;
        }
        let ts: Vec<f64> = up.iter().map(|f| f.t as f64).collect();
        let fit_y = fit(
            &ts,
            &up.iter().map(|f| f.com.y as f64).collect::<Vec<_>>(),
            2,
        );
        let fit_x = fit(
            &ts,
            &up.iter().map(|f| f.com.x as f64).collect::<Vec<_>>(),
            1,
        );
        for (f, &t) in up.iter().zip(&ts) {
            let p = Vec2::new(eval(&fit_x, t) as f32, eval(&fit_y, t) as f32);
            worse(&mut worst, f.com.distance(p), || {
                format!("{} at {:.3} s", s.kind, f.t)
            });
        }
    }
    worst
}

/// Least-squares polynomial of `degree` (1 or 2) through (t, v), centred
/// at the first t; coefficients from the constant up.
fn fit(ts: &[f64], vs: &[f64], degree: usize) -> Vec<f64> {
    let n = degree + 1;
    let t0 = ts[0];
    let mut a = vec![vec![0.0; n + 1]; n];
    for (&t, &v) in ts.iter().zip(vs) {
        let x = t - t0;
        let pw: Vec<f64> = (0..n).map(|i| x.powi(i as i32)).collect();
        for r in 0..n {
            for c in 0..n {
                a[r][c] += pw[r] * pw[c];
            }
            a[r][n] += pw[r] * v;
        }
    }
    // Gaussian elimination (the normal equations are small and positive
    // definite for four or more distinct times).
    for c in 0..n {
        let p = (c..n)
            .max_by(|&i, &j| a[i][c].abs().total_cmp(&a[j][c].abs()))
            .unwrap_or(c);
        a.swap(c, p);
        let d = a[c][c];
        if d.abs() < 1e-12 {
            continue;
        }
        let pivot = a[c].clone();
        for (r, row) in a.iter_mut().enumerate() {
            if r != c {
                let k = row[c] / d;
                for (x, p) in row.iter_mut().zip(&pivot).skip(c) {
                    *x -= k * p;
                }
            }
        }
    }
    let mut coef: Vec<f64> = (0..n)
        .map(|i| {
            if a[i][i].abs() < 1e-12 {
                0.0
            } else {
                a[i][n] / a[i][i]
            }
        })
        .collect();
    coef.push(t0);
    coef
}

fn eval(coef: &[f64], t: f64) -> f64 {
    let (t0, c) = coef.split_last().expect("a fit has its origin");
    let x = t - t0;
    c.iter().rev().fold(0.0, |acc, &k| acc * x + k)
}

/// The largest step of any angle track between consecutive keys, degrees.
fn key_step(anim: &Animation) -> Worst {
    let mut worst = (0.0, String::new());
    for (name, track) in &anim.clip.tracks {
        let AnyTrack::Scalar(track) = track else {
            continue;
        };
        for w in track.keys().windows(2) {
            let step = (w[1].value - w[0].value).abs().to_degrees();
            worse(&mut worst, step, || format!("{name} at {:.3} s", w[0].time));
        }
    }
    worst
}

impl Report {
    /// The report as a person reads it, one line per figure.
    pub fn text(&self, name: &str) -> String {
        use std::fmt::Write;
        let mut out = String::new();
        let verdict = if self.ok { "ok" } else { "OUT" };
        let _ = writeln!(
            out,
            "{name}: {verdict} ({} frames at {} fps)",
            self.frames, self.fps
        );
        let mark = |ok: bool| if ok { "ok " } else { "OUT" };
        let worst = self.worst.as_ref().map_or(String::new(), |w| {
            format!(
                "; {} {}: {:.1}° at {:.3} s{} (limit {:.0}°)",
                if self.outside > 0 { "worst" } else { "nearest" },
                w.joint,
                w.angle,
                w.time,
                w.motion.map_or(String::new(), |m| format!(" in a {m}")),
                w.limit
            )
        });
        let _ = writeln!(
            out,
            "  {} joint limits: {} of {} frames outside{worst}",
            mark(self.outside == 0),
            self.outside,
            self.frames
        );
        for f in &self.figures {
            let _ = writeln!(
                out,
                "  {} {}: {:.3} {} (limit {}){}",
                mark(f.ok),
                f.name,
                f.value,
                f.unit,
                f.limit,
                if f.at.is_empty() {
                    String::new()
                } else {
                    format!(", at {}", f.at)
                }
            );
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        /// A parabola's samples fit back exactly.
        #[test]
        fn the_fit_recovers_a_parabola(a in -50.0f64..50.0, b in -50.0f64..50.0, c in -500.0f64..500.0, t0 in 0.0f64..10.0) {
            let ts: Vec<f64> = (0..20).map(|k| t0 + k as f64 / 60.0).collect();
            let vs: Vec<f64> = ts.iter().map(|t| a * t * t + b * t + c).collect();
            let coef = fit(&ts, &vs, 2);
            for (&t, &v) in ts.iter().zip(&vs) {
                prop_assert!((eval(&coef, t) - v).abs() < 1e-6 * (1.0 + v.abs()));
            }
        }
    }
}

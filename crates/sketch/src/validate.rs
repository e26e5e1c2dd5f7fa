//! The rules a valid sketch keeps (`docs/sketch-format.md`, Rules).
//!
//! The rules that concern one sample or one stroke are also checked while a
//! file is read, so that the RON reader can say on which line the broken
//! sample stands; [`check`] runs every rule again on a whole sketch, which is
//! what a sketch built in memory (by the window, by a test) goes through.

use super::bounds::{MAX_SPEED, MIN_SPEED};
use super::{Canvas, Sample, Sketch, Stroke};

/// The most samples a sketch may hold: 4 million, over nine hours of pen at
/// 120 Hz. A file at [`MAX_FILE_BYTES`](crate::MAX_FILE_BYTES) reaches it
/// with samples of 16 bytes (`(12.5,600,1.25),`), so the limit bounds the
/// work after reading for every file that loads; the app writes about 30
/// bytes a sample, so a 64 MiB file it saved (some 2 million samples) stays
/// under it.
pub const MAX_SAMPLES: usize = 4_000_000;
use serde::{Deserialize, Deserializer};
use std::fmt;

/// Which list of strokes a stroke belongs to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Layer {
    Character,
    Motion,
    Terrain,
}

impl fmt::Display for Layer {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Layer::Character => "character",
            Layer::Motion => "motion",
            Layer::Terrain => "terrain",
        })
    }
}

/// Where in a sketch a rule is broken.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Place {
    Sketch,
    Canvas,
    Ground,
    Speed,
    Links,
    Edit(usize),
    Stroke {
        layer: Layer,
        stroke: usize,
    },
    Sample {
        layer: Layer,
        stroke: usize,
        sample: usize,
    },
}

impl fmt::Display for Place {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Place::Sketch => f.write_str("sketch"),
            Place::Canvas => f.write_str("canvas"),
            Place::Ground => f.write_str("ground"),
            Place::Speed => f.write_str("speed"),
            Place::Links => f.write_str("links"),
            Place::Edit(i) => write!(f, "edits[{i}]"),
            Place::Stroke { layer, stroke } => write!(f, "{layer} stroke {stroke}"),
            Place::Sample {
                layer,
                stroke,
                sample,
            } => {
                write!(f, "{layer} stroke {stroke}, sample {sample}")
            }
        }
    }
}

/// A broken rule: where, and what is wrong.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("{place}: {problem}")]
pub struct Violation {
    pub place: Place,
    pub problem: String,
}

fn violation(place: Place, problem: impl Into<String>) -> Violation {
    Violation {
        place,
        problem: problem.into(),
    }
}

/// A number as a person reads it: `1e30`, not thirty-one digits.
struct Plain(f64);

impl fmt::Display for Plain {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let v = self.0;
        if v != 0.0 && v.is_finite() && !(1e-4..1e6).contains(&v.abs()) {
            write!(f, "{v:e}")
        } else {
            write!(f, "{v}")
        }
    }
}

/// Every number must be finite.
pub(super) fn sample_problem(s: &Sample) -> Option<String> {
    [("x", s.x as f64), ("y", s.y as f64), ("t", s.t)]
        .into_iter()
        .find(|(_, v)| !v.is_finite())
        .map(|(name, v)| format!("a sample's {name} is {v}; every number must be finite"))
}

/// A stroke has at least one sample and its time never decreases. Returns
/// the index of the offending sample with the problem.
fn stroke_problem(points: &[Sample]) -> Option<(usize, String)> {
    if points.is_empty() {
        return Some((
            0,
            "the stroke has no samples; a stroke needs at least one".into(),
        ));
    }
    points.windows(2).enumerate().find_map(|(i, w)| {
        (w[1].t < w[0].t).then(|| {
            (
                i + 1,
                format!(
                    "time runs backward: sample {} is at t = {} s, before sample {i} at t = {} s",
                    i + 1,
                    w[1].t,
                    w[0].t
                ),
            )
        })
    })
}

/// Reads a stroke's points and checks them at once, so the reader's error
/// carries the line of the stroke.
pub(super) fn deserialize_points<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<Sample>, D::Error> {
    let points = Vec::<Sample>::deserialize(d)?;
    match stroke_problem(&points) {
        Some((_, problem)) => Err(serde::de::Error::custom(problem)),
        None => Ok(points),
    }
}

/// A canvas as written, before its sides are checked.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawCanvas {
    width: f32,
    height: f32,
}

impl TryFrom<RawCanvas> for Canvas {
    type Error = String;
    fn try_from(raw: RawCanvas) -> Result<Canvas, String> {
        let canvas = Canvas {
            width: raw.width,
            height: raw.height,
        };
        canvas_problem(&canvas).map_or(Ok(canvas), Err)
    }
}

fn canvas_problem(c: &Canvas) -> Option<String> {
    let ok = |v: f32| v.is_finite() && v > 0.0;
    (!ok(c.width) || !ok(c.height)).then(|| {
        format!(
            "canvas is {} × {}; both sides must be finite and positive",
            c.width, c.height
        )
    })
}

/// Checks every rule of the format on a whole sketch.
pub(super) fn check(sketch: &Sketch) -> Result<(), Violation> {
    if let Some(p) = canvas_problem(&sketch.canvas) {
        return Err(violation(Place::Canvas, p));
    }
    let g = sketch.ground;
    if !g.is_finite() || g < 0.0 || g > sketch.canvas.height {
        return Err(violation(
            Place::Ground,
            format!(
                "ground is at y = {g}; it must lie inside the canvas (0 to {})",
                sketch.canvas.height
            ),
        ));
    }
    if !(MIN_SPEED..=MAX_SPEED).contains(&sketch.speed) {
        return Err(violation(
            Place::Speed,
            format!(
                "speed is {}; it must be from {MIN_SPEED} to {MAX_SPEED} (a factor on all durations)",
                Plain(sketch.speed)
            ),
        ));
    }
    let samples = sketch.sample_count();
    if samples > MAX_SAMPLES {
        return Err(violation(
            Place::Sketch,
            format!("{samples} samples; a sketch holds at most {}", MAX_SAMPLES),
        ));
    }
    check_strokes(sketch)?;
    check_links(sketch)?;
    check_edits(sketch)
}

fn layered(sketch: &Sketch) -> impl Iterator<Item = (Layer, usize, &Stroke)> {
    let character = sketch
        .character
        .iter()
        .enumerate()
        .map(|(i, s)| (Layer::Character, i, s));
    let motion = sketch
        .motion
        .iter()
        .enumerate()
        .map(|(i, s)| (Layer::Motion, i, s));
    let terrain = sketch
        .terrain
        .iter()
        .enumerate()
        .map(|(i, s)| (Layer::Terrain, i, s));
    character.chain(motion).chain(terrain)
}

fn check_strokes(sketch: &Sketch) -> Result<(), Violation> {
    for (layer, stroke, s) in layered(sketch) {
        for (sample, p) in s.points.iter().enumerate() {
            if let Some(problem) = sample_problem(p) {
                return Err(violation(
                    Place::Sample {
                        layer,
                        stroke,
                        sample,
                    },
                    problem,
                ));
            }
        }
        if let Some((sample, problem)) = stroke_problem(&s.points) {
            return Err(violation(
                Place::Sample {
                    layer,
                    stroke,
                    sample,
                },
                problem,
            ));
        }
    }
    // Across all strokes, character, motion and terrain together, a stroke starts no
    // earlier than the one drawn before it ended: strokes order by time.
    // The order drawn is the order of the start times, so sort by those.
    let mut by_start: Vec<_> = layered(sketch).collect();
    by_start.sort_by(|a, b| {
        a.2.start()
            .unwrap_or(0.0)
            .total_cmp(&b.2.start().unwrap_or(0.0))
    });
    for w in by_start.windows(2) {
        let (prev_layer, prev_index, prev) = w[0];
        let (layer, stroke, next) = w[1];
        let (end, start) = (prev.end().unwrap_or(0.0), next.start().unwrap_or(0.0));
        if start < end {
            return Err(violation(
                Place::Stroke { layer, stroke },
                format!(
                    "starts at t = {start} s, before {prev_layer} stroke {prev_index} ended at t = {end} s; \
                     strokes must not overlap in time"
                ),
            ));
        }
    }
    Ok(())
}

fn check_links(sketch: &Sketch) -> Result<(), Violation> {
    let Some(links) = sketch.links else {
        return Ok(());
    };
    let n = sketch.character.len();
    for link in super::Link::ALL {
        let i = links.get(link);
        if i >= n {
            return Err(violation(
                Place::Links,
                format!("{link} is stroke {i}, but the character has {n} strokes"),
            ));
        }
        if let Some(other) = super::Link::ALL
            .iter()
            .find(|&&o| o < link && links.get(o) == i)
        {
            return Err(violation(
                Place::Links,
                format!("{other} and {link} are both stroke {i}; each link is its own stroke"),
            ));
        }
    }
    Ok(())
}

fn check_edits(sketch: &Sketch) -> Result<(), Violation> {
    for (i, e) in sketch.edits.iter().enumerate() {
        let place = Place::Edit(i);
        if !e.at.is_finite() {
            return Err(violation(
                place,
                format!("at is {}; it must be finite", e.at),
            ));
        }
        let non_negative = [("height", e.height), ("distance", e.distance)];
        for (name, v) in non_negative {
            if let Some(v) = v.filter(|v| !(v.is_finite() && *v >= 0.0)) {
                return Err(violation(
                    place,
                    format!("{name} is {v}; it must be finite and not negative"),
                ));
            }
        }
        if let Some(d) = e.duration.filter(|d| !(d.is_finite() && *d > 0.0)) {
            return Err(violation(
                place,
                format!("duration is {d}; it must be finite and above 0"),
            ));
        }
        if let (Some(kind), Some(direction)) = (e.kind, e.direction)
            && !kind.allows(direction)
        {
            return Err(violation(
                place,
                format!("{kind} cannot be {direction} (gestures.md, Direction)"),
            ));
        }
    }
    Ok(())
}

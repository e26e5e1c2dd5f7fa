//! The sketch layer: what a person drew, with its timing.
//!
//! A [`Sketch`] is the whole drawing: the character's strokes, the motion
//! doodle's strokes, the canvas and ground line, and the person's
//! corrections (`links`, `edits`). It is the product's file format
//! (`docs/sketch-format.md`), read and written as RON by [`file`].
//!
//! Coordinates are canvas pixels, origin top left, **y growing downward**,
//! as window systems deliver pointer events. Times are seconds since the
//! sketch began, kept as `f64` so an hour-long session still resolves 120 Hz
//! samples exactly.

pub mod bounds;
mod fast;
mod file;
pub mod terrain;
mod validate;
mod vocab;

pub mod atomic;
pub mod written;

pub use file::{LoadError, LoadProblem, MAX_FILE_BYTES, SaveError, parse, parse_bytes, write_ron};
pub use terrain::{Surface, SurfaceKind};
pub use validate::{Layer, MAX_SAMPLES, Place, Violation};
pub use vocab::{Direction, Facing, Link, MotionKind};

use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// The newest format version this build reads and writes. Version 2 adds
/// `terrain`; a sketch without terrain is still written as version 1, so
/// every file a version-1 reader could open stays one it can open.
pub const FORMAT_VERSION: u32 = 2;

/// The version a sketch without terrain is written as.
pub const FORMAT_VERSION_FLAT: u32 = 1;

/// One pen sample: a position in canvas pixels and the time it was taken.
///
/// In a file a sample is the tuple `(x, y, t)`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "(f32, f32, f64)", into = "(f32, f32, f64)")]
pub struct Sample {
    pub x: f32,
    pub y: f32,
    /// Sketch time in seconds.
    pub t: f64,
}

impl Sample {
    pub const fn new(x: f32, y: f32, t: f64) -> Self {
        Sample { x, y, t }
    }

    /// The position as a glam vector (canvas pixels, y down).
    pub fn pos(&self) -> glam::Vec2 {
        glam::Vec2::new(self.x, self.y)
    }
}

impl TryFrom<(f32, f32, f64)> for Sample {
    type Error = String;

    /// Reading a sample checks that it is finite, so the reader can say on
    /// which line a NaN stands.
    fn try_from((x, y, t): (f32, f32, f64)) -> Result<Self, String> {
        let sample = Sample { x, y, t };
        validate::sample_problem(&sample).map_or(Ok(sample), Err)
    }
}

impl From<Sample> for (f32, f32, f64) {
    fn from(s: Sample) -> Self {
        (s.x, s.y, s.t)
    }
}

/// One continuous pen stroke, from pen-down to pen-up.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Stroke {
    #[serde(deserialize_with = "validate::deserialize_points")]
    pub points: Vec<Sample>,
}

impl Stroke {
    pub fn new(points: Vec<Sample>) -> Self {
        Stroke { points }
    }

    /// Time of the first sample (pen down), if any.
    pub fn start(&self) -> Option<f64> {
        self.points.first().map(|s| s.t)
    }

    /// Time of the last sample (pen up), if any.
    pub fn end(&self) -> Option<f64> {
        self.points.last().map(|s| s.t)
    }

    /// Length of the polyline through the samples, in canvas pixels.
    pub fn length(&self) -> f32 {
        self.points
            .windows(2)
            .map(|w| w[0].pos().distance(w[1].pos()))
            .sum()
    }

    /// The samples' bounding box as (min, max), if any.
    pub fn bounds(&self) -> Option<(glam::Vec2, glam::Vec2)> {
        let first = self.points.first()?.pos();
        Some(self.points.iter().fold((first, first), |(lo, hi), s| {
            (lo.min(s.pos()), hi.max(s.pos()))
        }))
    }
}

/// Size of the drawing area in canvas pixels.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "validate::RawCanvas")]
pub struct Canvas {
    pub width: f32,
    pub height: f32,
}

/// The person's correction of the link inference: for each of the seven
/// links, the index of the character stroke that draws it.
///
/// In a file: `Some({"head": 3, "torso": 0, ...})`, all seven keys.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Links(pub [usize; 7]);

impl Links {
    /// The stroke drawing `link`.
    pub fn get(&self, link: Link) -> usize {
        self.0[link as usize]
    }

    pub fn set(&mut self, link: Link, stroke: usize) {
        self.0[link as usize] = stroke;
    }
}

impl Serialize for Links {
    /// A map from link key to stroke, in the order of [`Link::ALL`].
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeMap;
        let mut map = s.serialize_map(Some(Link::ALL.len()))?;
        for link in Link::ALL {
            map.serialize_entry(link.as_str(), &self.get(link))?;
        }
        map.end()
    }
}

impl<'de> Deserialize<'de> for Links {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        use serde::de::Error;
        let map = BTreeMap::<String, usize>::deserialize(d)?;
        let mut out = [usize::MAX; 7];
        for (key, index) in &map {
            let link = Link::from_name(key).ok_or_else(|| {
                D::Error::custom(format!(
                    "links: unknown link \"{key}\" (the links are {})",
                    Link::names()
                ))
            })?;
            out[link as usize] = *index;
        }
        if let Some(missing) = Link::ALL.iter().find(|&&l| out[l as usize] == usize::MAX) {
            return Err(D::Error::custom(format!(
                "links: \"{}\" is missing (all seven links must be given)",
                missing.as_str()
            )));
        }
        Ok(Links(out))
    }
}

/// A correction to one motion the segmenter read. `at` is the `t0` (sketch
/// time) of the motion it corrects; every override is optional.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Edit {
    pub at: f64,
    #[serde(default)]
    pub kind: Option<MotionKind>,
    #[serde(default)]
    pub direction: Option<Direction>,
    #[serde(default)]
    pub height: Option<f32>,
    #[serde(default)]
    pub distance: Option<f32>,
    #[serde(default)]
    pub duration: Option<f64>,
}

/// Everything a person drew, with timing: one sketch file.
#[derive(Clone, Debug, PartialEq)]
pub struct Sketch {
    pub canvas: Canvas,
    /// y of the ground line in canvas pixels.
    pub ground: f32,
    /// The character's strokes in the order drawn; empty means the built-in
    /// character.
    pub character: Vec<Stroke>,
    /// The motion doodle's strokes in the order drawn.
    pub motion: Vec<Stroke>,
    /// The world's strokes (format version 2): surfaces seen from the side,
    /// each read as a height function over its x-span ([`Surface`]). Empty:
    /// the ground line is the whole floor.
    pub terrain: Vec<Stroke>,
    /// A factor on all motion durations.
    pub speed: f64,
    pub links: Option<Links>,
    pub edits: Vec<Edit>,
}

impl Default for Sketch {
    /// A new sketch as the window opens it: 1280×720, ground at 600, the
    /// built-in character, no doodle yet.
    fn default() -> Self {
        Sketch {
            canvas: Canvas {
                width: 1280.0,
                height: 720.0,
            },
            ground: 600.0,
            character: Vec::new(),
            motion: Vec::new(),
            terrain: Vec::new(),
            speed: 1.0,
            links: None,
            edits: Vec::new(),
        }
    }
}

impl Sketch {
    /// All strokes, character, motion, then terrain.
    pub fn strokes(&self) -> impl Iterator<Item = &Stroke> {
        self.character
            .iter()
            .chain(&self.motion)
            .chain(&self.terrain)
    }

    /// The floor the character stands on: the terrain's surfaces over the
    /// ground line.
    pub fn surface(&self) -> Surface {
        Surface::new(&self.terrain, self.ground)
    }

    /// Total number of samples in the sketch.
    pub fn sample_count(&self) -> usize {
        self.strokes().map(|s| s.points.len()).sum()
    }

    /// Time of the last sample of any stroke, if there is one.
    pub fn last_time(&self) -> Option<f64> {
        self.strokes().filter_map(Stroke::end).reduce(f64::max)
    }

    /// Time of the first sample of any stroke, if there is one.
    pub fn first_time(&self) -> Option<f64> {
        self.strokes().filter_map(Stroke::start).reduce(f64::min)
    }

    /// When the next stroke drawn into this sketch starts: 0.5 s after the
    /// last sample, so a file opened again days later continues its clock.
    pub fn next_stroke_time(&self) -> f64 {
        self.last_time().map_or(0.0, |t| t + 0.5)
    }

    /// The doodle's first sample: clip time 0 is its time, and the character
    /// is placed at its x.
    pub fn doodle_start(&self) -> Option<Sample> {
        self.motion.iter().find_map(|s| s.points.first().copied())
    }

    /// Converts a sketch time to clip time (0 at the doodle's first sample).
    pub fn clip_time(&self, sketch_time: f64) -> f64 {
        sketch_time - self.doodle_start().map_or(0.0, |s| s.t)
    }

    /// Whether the built-in character is used.
    pub fn uses_builtin_character(&self) -> bool {
        self.character.is_empty()
    }

    /// Checks every rule of the format; see [`validate`](Violation).
    pub fn validate(&self) -> Result<(), Violation> {
        validate::check(self)
    }
}

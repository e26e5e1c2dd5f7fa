//! Clips: named tracks with a duration — the clip file format, written as
//! `.clip.ron` or `.clip.json` and loaded back.
//!
//! The file is versioned (`version: 1`; any other version is refused with
//! [`ClipError::Version`]), tracks are ordered by name (a `BTreeMap`), and
//! every key carries the tangent playback uses, so saving is deterministic
//! and a load → save round trip is byte-identical. Key times are seconds,
//! joint angles radians (unwrapped: a flip is a 2π turn), translations in
//! canvas pixels.
//!
//! ```text
//! (
//!     version: 1,
//!     duration: 1.0,
//!     tracks: {
//!         "near_knee": Scalar((
//!             keys: [
//!                 (time: 0.0, value: 0.0, interp: Hermite, tangent: Some(2.4)),
//!                 (time: 0.5, value: 1.2, interp: Ease("quad-in-out"), tangent: Some(0.0)),
//!                 (time: 1.0, value: 0.0, interp: Linear),
//!             ],
//!         )),
//!         "root_translation": Vec2((
//!             keys: [
//!                 (time: 0.0, value: (0.0, 0.0), interp: Linear),
//!                 (time: 1.0, value: (120.0, 0.0), interp: Linear),
//!             ],
//!         )),
//!     },
//! )
//! ```
//!
//! In JSON the same is `{"version": 1, "duration": 1.0, "tracks":
//! {"near_knee": {"Scalar": {"keys": [{"time": 0.0, "value": 0.0,
//! "interp": "Hermite", "tangent": 0.0}, …]}}, …}}` (an easing is
//! `{"Ease": "quad-in-out"}`, a `Vec2` `[x, y]`, a `Quat` `[x, y, z, w]`).

use std::collections::BTreeMap;
use std::path::Path;

use glam::{Quat, Vec2};
use serde::de::Error as _;
use serde::{Deserialize, Deserializer, Serialize, Serializer};
use thiserror::Error;

use super::track::{Track, TrackValue};

/// The clip file version this build reads and writes.
pub const CLIP_VERSION: u32 = 1;

/// One named track of a clip.
///
/// ```
/// use doodle_curves::{AnyTrack, Interp, Track};
/// let t = AnyTrack::Scalar(Track::from_values(&[0.0, 1.0], &[0.0, 2.0], Interp::Linear)?);
/// assert_eq!(t.end(), 1.0);
/// # Ok::<(), doodle_curves::TrackError>(())
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum AnyTrack {
    /// A joint angle (radians about +z) or any other number.
    Scalar(Track<f32>),
    /// A 2-D position (the root translation).
    Vec2(Track<Vec2>),
    /// A rotation (the root orientation).
    Quat(Track<Quat>),
}

impl AnyTrack {
    /// Time of the last key.
    pub fn end(&self) -> f32 {
        match self {
            AnyTrack::Scalar(t) => t.end(),
            AnyTrack::Vec2(t) => t.end(),
            AnyTrack::Quat(t) => t.end(),
        }
    }
}

/// The two clip file formats.
///
/// ```
/// use std::path::Path;
/// use doodle_curves::ClipFormat;
/// assert_eq!(ClipFormat::from_path(Path::new("walk.clip.ron")), Some(ClipFormat::Ron));
/// assert_eq!(ClipFormat::from_path(Path::new("walk.gif")), None);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ClipFormat {
    /// RON (`.clip.ron`).
    Ron,
    /// JSON (`.clip.json`).
    Json,
}

impl ClipFormat {
    /// The format a file name asks for: `.ron` or `.json` (normally
    /// `.clip.ron`, `.clip.json`), case-insensitive.
    pub fn from_path(path: &Path) -> Option<Self> {
        let ext = path.extension()?.to_str()?.to_ascii_lowercase();
        match ext.as_str() {
            "ron" => Some(Self::Ron),
            "json" => Some(Self::Json),
            _ => None,
        }
    }
}

/// Why a clip could not be read or written.
///
/// ```
/// use doodle_curves::{Clip, ClipError};
/// let err = Clip::from_ron_str("(version: 2, duration: 1.0, tracks: {})").unwrap_err();
/// assert!(matches!(err, ClipError::Version { found: 2 }));
/// let err = Clip::from_json_str("{\n  \"version\": 1,\n  oops").unwrap_err();
/// assert!(matches!(err, ClipError::Parse { line: 3, .. }));
/// ```
#[derive(Debug, Error)]
pub enum ClipError {
    /// The text is not a valid clip; `line` and `column` are 1-based where
    /// the parser gives them (0 where it does not).
    #[error("{format:?} line {line}, column {column}: {message}")]
    Parse {
        /// Which parser.
        format: ClipFormat,
        /// 1-based line.
        line: usize,
        /// 1-based column.
        column: usize,
        /// What is wrong.
        message: String,
    },
    /// A clip of another version.
    #[error("unsupported clip version {found} (this build reads version {CLIP_VERSION})")]
    Version {
        /// The file's version.
        found: u32,
    },
    /// Serialisation failed (cannot happen for valid clips; kept typed).
    #[error("writing clip: {0}")]
    Write(String),
}

/// An animation clip: named tracks and a duration in seconds.
///
/// ```
/// use doodle_curves::{AnyTrack, Clip, Interp, Track};
/// let mut clip = Clip::new(1.0);
/// clip.tracks.insert(
///     "near_knee".into(),
///     AnyTrack::Scalar(Track::from_values(&[0.0, 1.0], &[0.0, 1.2], Interp::Hermite)?),
/// );
/// let text = clip.to_ron()?;
/// assert!(text.contains("version: 1"));
/// assert_eq!(Clip::from_ron_str(&text)?, clip);
/// assert_eq!(Clip::from_json_str(&clip.to_json()?)?, clip);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Clip {
    /// Length in seconds (finite, ≥ 0).
    pub duration: f32,
    /// Tracks by name, in name order.
    pub tracks: BTreeMap<String, AnyTrack>,
}

#[derive(Serialize)]
struct ClipOut<'a> {
    version: u32,
    duration: f32,
    tracks: &'a BTreeMap<String, AnyTrack>,
}

#[derive(Deserialize)]
#[serde(rename = "clip")]
struct ClipIn {
    version: u32,
    duration: f32,
    tracks: BTreeMap<String, AnyTrack>,
}

#[derive(Deserialize)]
struct VersionProbe {
    version: u32,
}

impl Serialize for Clip {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        ClipOut {
            version: CLIP_VERSION,
            duration: self.duration,
            tracks: &self.tracks,
        }
        .serialize(s)
    }
}

impl<'de> Deserialize<'de> for Clip {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let c = ClipIn::deserialize(d)?;
        if c.version != CLIP_VERSION {
            return Err(D::Error::custom(ClipError::Version { found: c.version }));
        }
        if !(c.duration.is_finite() && c.duration >= 0.0) {
            return Err(D::Error::custom("duration must be finite and not negative"));
        }
        Ok(Clip {
            duration: c.duration,
            tracks: c.tracks,
        })
    }
}

impl Clip {
    /// An empty clip.
    pub fn new(duration: f32) -> Self {
        Self {
            duration,
            tracks: BTreeMap::new(),
        }
    }

    /// A typed track by name (`None` if absent or of another type).
    pub fn scalar(&self, name: &str) -> Option<&Track<f32>> {
        match self.tracks.get(name)? {
            AnyTrack::Scalar(t) => Some(t),
            _ => None,
        }
    }

    /// Parses a RON clip.
    pub fn from_ron_str(text: &str) -> Result<Self, ClipError> {
        let ron_err = |e: ron::error::SpannedError| ClipError::Parse {
            format: ClipFormat::Ron,
            line: e.span.start.line,
            column: e.span.start.col,
            message: e.code.to_string(),
        };
        if let Ok(p) = ron::from_str::<VersionProbe>(text) {
            check_version(p.version)?;
        }
        ron::from_str(text).map_err(ron_err)
    }

    /// Parses a JSON clip.
    pub fn from_json_str(text: &str) -> Result<Self, ClipError> {
        if let Ok(p) = serde_json::from_str::<VersionProbe>(text) {
            check_version(p.version)?;
        }
        serde_json::from_str(text).map_err(|e| ClipError::Parse {
            format: ClipFormat::Json,
            line: e.line(),
            column: e.column(),
            message: strip_json_position(&e.to_string()),
        })
    }

    /// Parses text in the given format.
    pub fn from_str_as(text: &str, format: ClipFormat) -> Result<Self, ClipError> {
        match format {
            ClipFormat::Ron => Self::from_ron_str(text),
            ClipFormat::Json => Self::from_json_str(text),
        }
    }

    /// Pretty RON, one key a line, tracks in name order.
    pub fn to_ron(&self) -> Result<String, ClipError> {
        let config = ron::ser::PrettyConfig::new().depth_limit(4);
        let mut s = ron::ser::to_string_pretty(self, config)
            .map_err(|e| ClipError::Write(e.to_string()))?;
        s.push('\n');
        Ok(s)
    }

    /// Pretty JSON, tracks in name order.
    pub fn to_json(&self) -> Result<String, ClipError> {
        let mut s =
            serde_json::to_string_pretty(self).map_err(|e| ClipError::Write(e.to_string()))?;
        s.push('\n');
        Ok(s)
    }

    /// Text in the given format.
    pub fn to_string_as(&self, format: ClipFormat) -> Result<String, ClipError> {
        match format {
            ClipFormat::Ron => self.to_ron(),
            ClipFormat::Json => self.to_json(),
        }
    }
}

fn check_version(found: u32) -> Result<(), ClipError> {
    if found == CLIP_VERSION {
        Ok(())
    } else {
        Err(ClipError::Version { found })
    }
}

/// serde_json appends " at line L column C"; we report those as fields.
fn strip_json_position(msg: &str) -> String {
    match msg.rfind(" at line ") {
        Some(i) => msg[..i].to_string(),
        None => msg.to_string(),
    }
}

/// Serde for tracks: the keys (with tangents); loading rebuilds the cache
/// and validates through [`Track::new`], so a bad file is an error naming
/// its position, never a panic.
#[derive(Serialize, Deserialize)]
struct TrackFile<K> {
    keys: K,
}

impl<T: TrackValue + Serialize> Serialize for Track<T> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        TrackFile { keys: self.keys() }.serialize(s)
    }
}

impl<'de, T: TrackValue + Deserialize<'de>> Deserialize<'de> for Track<T> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let f = TrackFile::<Vec<super::track::Key<T>>>::deserialize(d)?;
        Track::new(f.keys).map_err(D::Error::custom)
    }
}

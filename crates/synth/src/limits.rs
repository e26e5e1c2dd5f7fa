//! Joint limits as data (`assets/limits.ron`): the range of motion of each
//! joint, with its source, and the one exception (a leap's back hip). The
//! synthesizer keeps every pose inside them ([`super::body`]) and `doodle
//! check` reports frames outside them ([`super::check`]).

use serde::Deserialize;
use std::collections::BTreeMap;
use std::fmt;
use std::sync::OnceLock;

/// The limits as shipped.
pub const LIMITS: &str = include_str!("../../../assets/limits.ron");

/// The angles that have limits; `assets/limits.ron` says how each is
/// measured (+ is flexion, toward the facing).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Measure {
    Hip,
    Knee,
    Ankle,
    Shoulder,
    Elbow,
    Neck,
    Lean,
}

impl Measure {
    pub const ALL: [Measure; 7] = [
        Measure::Hip,
        Measure::Knee,
        Measure::Ankle,
        Measure::Shoulder,
        Measure::Elbow,
        Measure::Neck,
        Measure::Lean,
    ];

    pub const fn as_str(self) -> &'static str {
        match self {
            Measure::Hip => "hip",
            Measure::Knee => "knee",
            Measure::Ankle => "ankle",
            Measure::Shoulder => "shoulder",
            Measure::Elbow => "elbow",
            Measure::Neck => "neck",
            Measure::Lean => "lean",
        }
    }
}

impl fmt::Display for Measure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

/// How far inside its limits the synthesizer keeps a joint, radians
/// (0.2°).
pub const MARGIN: f32 = 0.2 * std::f32::consts::PI / 180.0;

/// A range, radians.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Range {
    pub min: f32,
    pub max: f32,
}

impl Range {
    pub fn clamp(&self, a: f32) -> f32 {
        a.clamp(self.min, self.max)
    }

    /// An angle read on the circle (wrapped into (−π, π]) into the range:
    /// one outside goes to the bound nearer round the circle, so a
    /// shoulder swung past 180° stops at 180°, not at −60°.
    pub fn clamp_turn(&self, a: f32) -> f32 {
        if (self.min..=self.max).contains(&a) {
            return a;
        }
        let dist = |b: f32| super::wrap(a - b).abs();
        if dist(self.min) <= dist(self.max) {
            self.min
        } else {
            self.max
        }
    }

    fn inset(self, by: f32) -> Range {
        Range {
            min: self.min + by,
            max: self.max - by,
        }
    }

    /// How far `a` lies outside, radians (0 inside).
    pub fn excess(&self, a: f32) -> f32 {
        (self.min - a).max(a - self.max).max(0.0)
    }
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RangeFile {
    min: f32,
    max: f32,
    source: String,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ExceptionFile {
    min: f32,
    reason: String,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ExceptionsFile {
    leap_back_hip: ExceptionFile,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct LimitsFile {
    joints: BTreeMap<Measure, RangeFile>,
    exceptions: ExceptionsFile,
}

/// One joint's limit as the file gives it.
#[derive(Clone, Debug, PartialEq)]
pub struct Entry {
    pub measure: Measure,
    /// Degrees.
    pub min: f32,
    pub max: f32,
    pub source: String,
}

/// Every joint's range.
#[derive(Clone, Debug, PartialEq)]
pub struct Limits {
    ranges: [Range; 7],
    /// The hip's range for a leap's back leg in flight.
    pub split_hip: Range,
    pub split_reason: String,
    /// The file's entries, for the docs and `doodle check`.
    pub entries: Vec<Entry>,
}

/// A limits file that does not read.
#[derive(Debug, thiserror::Error)]
pub enum LimitsError {
    #[error("joint limits: {0}")]
    Parse(String),
    #[error("joint limits: no entry for the {0}")]
    Missing(Measure),
    #[error("joint limits: {measure}: min {min} is not below max {max}")]
    Empty {
        measure: Measure,
        min: f32,
        max: f32,
    },
    #[error("joint limits: the leap's back hip ({0}) must extend past the hip's own minimum")]
    Exception(f32),
}

impl Limits {
    /// The limits embedded in the binary (checked by the tests).
    pub fn builtin() -> &'static Limits {
        static LIMITS_: OnceLock<Limits> = OnceLock::new();
        LIMITS_.get_or_init(|| Limits::parse(LIMITS).expect("the shipped joint limits read"))
    }

    pub fn parse(text: &str) -> Result<Limits, LimitsError> {
        let file: LimitsFile =
            ron::from_str(text).map_err(|e| LimitsError::Parse(e.to_string()))?;
        let mut ranges = [Range { min: 0.0, max: 0.0 }; 7];
        let mut entries = Vec::new();
        for (i, m) in Measure::ALL.into_iter().enumerate() {
            let r = file.joints.get(&m).ok_or(LimitsError::Missing(m))?;
            if r.min.partial_cmp(&r.max) != Some(std::cmp::Ordering::Less) {
                return Err(LimitsError::Empty {
                    measure: m,
                    min: r.min,
                    max: r.max,
                });
            }
            ranges[i] = Range {
                min: r.min.to_radians(),
                max: r.max.to_radians(),
            };
            entries.push(Entry {
                measure: m,
                min: r.min,
                max: r.max,
                source: r.source.clone(),
            });
        }
        let split = &file.exceptions.leap_back_hip;
        let hip = ranges[0];
        if split.min.to_radians().partial_cmp(&hip.min) != Some(std::cmp::Ordering::Less) {
            return Err(LimitsError::Exception(split.min));
        }
        Ok(Limits {
            ranges,
            split_hip: Range {
                min: split.min.to_radians(),
                max: hip.max,
            },
            split_reason: split.reason.clone(),
            entries,
        })
    }

    pub fn range(&self, m: Measure) -> Range {
        self.ranges[m as usize]
    }

    /// The range the synthesizer poses within: the limit less [`MARGIN`]
    /// at each end, so a joint held at its limit still reads inside it
    /// after the exports round its joints.
    pub fn kept(&self, m: Measure) -> Range {
        self.ranges[m as usize].inset(MARGIN)
    }

    /// The hip's range, for a leg in a leap's split or not.
    pub fn hip(&self, split: bool) -> Range {
        if split {
            self.split_hip
        } else {
            self.range(Measure::Hip)
        }
    }

    /// [`Limits::hip`] less the margin, as the synthesizer keeps it.
    pub fn hip_kept(&self, split: bool) -> Range {
        self.hip(split).inset(MARGIN)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_shipped_limits_read_with_sources_and_the_leap_exception() {
        let l = Limits::parse(LIMITS).unwrap();
        assert_eq!(l.entries.len(), Measure::ALL.len());
        assert!(l.entries.iter().all(|e| !e.source.is_empty()));
        let hip = l.range(Measure::Hip);
        assert!((hip.min.to_degrees() + 20.0).abs() < 1e-3);
        assert!((hip.max.to_degrees() - 125.0).abs() < 1e-3);
        assert!((l.range(Measure::Knee).max.to_degrees() - 150.0).abs() < 1e-3);
        assert!(l.split_hip.min < hip.min && l.split_reason.contains("pelvis"));
    }

    #[test]
    fn a_turn_past_the_end_stops_at_the_nearer_bound() {
        let r = Range {
            min: (-60f32).to_radians(),
            max: 180f32.to_radians() - 1e-3,
        };
        assert_eq!(r.clamp_turn((-170f32).to_radians()), r.max);
        assert_eq!(r.clamp_turn((-80f32).to_radians()), r.min);
        assert_eq!(r.clamp_turn(0.5), 0.5);
    }

    #[test]
    fn a_broken_file_is_a_typed_error() {
        let text = LIMITS.replace("max: 150.0", "max: -150.0");
        assert!(matches!(
            Limits::parse(&text),
            Err(LimitsError::Empty {
                measure: Measure::Knee,
                ..
            })
        ));
        assert!(matches!(Limits::parse("("), Err(LimitsError::Parse(_))));
    }
}

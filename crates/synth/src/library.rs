//! The pose library (`assets/poses.ron`): how each motion kind moves the
//! body, as data, embedded in the binary and scaled to the skeleton by the
//! synthesizer. The file's comments say what each number means.

use doodle_curves::{Curve, Interp, Key, Track};
use doodle_sketch::MotionKind;
use serde::Deserialize;
use std::collections::BTreeMap;
use std::sync::OnceLock;

/// The library as shipped.
pub const POSES: &str = include_str!("../../../assets/poses.ron");

/// One key pose at normalised time `u`.
#[derive(Clone, Copy, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct KeyPose {
    u: f32,
    lean: f32,
    bob: f32,
    neck: f32,
    swing: f32,
    elbow: f32,
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct KindFile {
    keys: Vec<KeyPose>,
    #[serde(default)]
    lift: f32,
    #[serde(default)]
    heel: f32,
    #[serde(default)]
    takeoff: f32,
    #[serde(default)]
    landing: f32,
    #[serde(default)]
    crouch: f32,
    #[serde(default)]
    absorb: f32,
    #[serde(default)]
    tuck_hip: f32,
    #[serde(default)]
    tuck_knee: f32,
    #[serde(default)]
    split: f32,
    #[serde(default = "default_knee_peak")]
    knee_peak: f32,
}

/// A step's knee peak when the kind gives none, degrees: the normative
/// walk's swing peak (Winter 1991).
fn default_knee_peak() -> f32 {
    60.0
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct LibraryFile {
    kinds: BTreeMap<MotionKind, KindFile>,
}

/// The upper body and bob of a motion kind at one moment, angles in
/// radians, lengths in H.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Upper {
    pub lean: f32,
    pub bob: f32,
    pub neck: f32,
    pub swing: f32,
    pub elbow: f32,
}

impl Upper {
    pub fn lerp(self, o: Upper, t: f32) -> Upper {
        let l = |a: f32, b: f32| a + (b - a) * t;
        Upper {
            lean: l(self.lean, o.lean),
            bob: l(self.bob, o.bob),
            neck: l(self.neck, o.neck),
            swing: l(self.swing, o.swing),
            elbow: l(self.elbow, o.elbow),
        }
    }
}

/// One kind's entry, ready to sample.
#[derive(Clone, Debug)]
pub struct Gait {
    tracks: [Track<f32>; 5],
    pub lift: f32,
    /// Heel lift, radians.
    pub heel: f32,
    pub takeoff: f32,
    pub landing: f32,
    pub crouch: f32,
    pub absorb: f32,
    /// Radians.
    pub tuck_hip: f32,
    pub tuck_knee: f32,
    pub split: f32,
    /// The most a step bends its swinging knee, radians.
    pub knee_peak: f32,
}

impl Gait {
    /// The key poses interpolated at normalised time `u`.
    pub fn at(&self, u: f32) -> Upper {
        let v = |i: usize| self.tracks[i].sample(u.clamp(0.0, 1.0));
        Upper {
            lean: v(0).to_radians(),
            bob: v(1),
            neck: v(2).to_radians(),
            swing: v(3).to_radians(),
            elbow: v(4).to_radians(),
        }
    }
}

/// Every kind's gait.
#[derive(Clone, Debug)]
pub struct Library {
    gaits: BTreeMap<MotionKind, Gait>,
}

/// A library file that does not read.
#[derive(Debug, thiserror::Error)]
pub enum LibraryError {
    #[error("pose library: {0}")]
    Parse(String),
    #[error("pose library: {kind}: {problem}")]
    Kind { kind: MotionKind, problem: String },
    #[error("pose library: no entry for {0}")]
    Missing(MotionKind),
}

impl Library {
    /// The library embedded in the binary (checked by the tests).
    pub fn builtin() -> &'static Library {
        static LIB: OnceLock<Library> = OnceLock::new();
        LIB.get_or_init(|| Library::parse(POSES).expect("the shipped pose library reads"))
    }

    pub fn parse(text: &str) -> Result<Library, LibraryError> {
        let file: LibraryFile =
            ron::from_str(text).map_err(|e| LibraryError::Parse(e.to_string()))?;
        let mut gaits = BTreeMap::new();
        for kind in MotionKind::ALL {
            let k = file.kinds.get(&kind).ok_or(LibraryError::Missing(kind))?;
            let bad = |problem: String| LibraryError::Kind { kind, problem };
            let track = |f: fn(&KeyPose) -> f32| {
                let keys = k
                    .keys
                    .iter()
                    .map(|p| Key::new(p.u, f(p), Interp::Hermite))
                    .collect();
                Track::new(keys).map_err(|e| bad(e.to_string()))
            };
            let gait = Gait {
                tracks: [
                    track(|p| p.lean)?,
                    track(|p| p.bob)?,
                    track(|p| p.neck)?,
                    track(|p| p.swing)?,
                    track(|p| p.elbow)?,
                ],
                lift: k.lift,
                heel: k.heel.to_radians(),
                takeoff: k.takeoff,
                landing: k.landing,
                crouch: k.crouch,
                absorb: k.absorb,
                tuck_hip: k.tuck_hip.to_radians(),
                tuck_knee: k.tuck_knee.to_radians(),
                split: k.split,
                knee_peak: k.knee_peak.to_radians(),
            };
            if kind.is_airborne()
                && !(gait.takeoff > 0.0 && gait.landing > 0.0 && gait.takeoff + gait.landing < 0.9)
            {
                return Err(bad(
                    "take-off and landing must be above 0 and leave time to fly".into(),
                ));
            }
            gaits.insert(kind, gait);
        }
        Ok(Library { gaits })
    }

    pub fn gait(&self, kind: MotionKind) -> &Gait {
        &self.gaits[&kind]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_shipped_library_reads_and_covers_every_kind() {
        let lib = Library::parse(POSES).unwrap();
        for kind in MotionKind::ALL {
            let g = lib.gait(kind);
            assert!(g.at(0.5).lean.is_finite());
        }
        assert!(lib.gait(MotionKind::Jump).crouch > 0.0);
    }
}

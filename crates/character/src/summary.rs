//! The character as `doodle parse --json` reports it (`commands.md`).

use super::names::Joint;
use super::{Character, Detail, Facing};
use doodle_sketch::Links;
use glam::Vec2;
use serde::ser::{Serialize, SerializeMap, Serializer};

/// The `character` block of `doodle parse --json`: joints in canvas px as
/// drawn (before placement), rounded to 0.01 px.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Summary {
    pub builtin: bool,
    pub height: f32,
    pub facing: Facing,
    pub links: Links,
    pub details: Vec<Detail>,
    pub joints: JointMap,
}

/// Every joint by its name in `docs/skeleton.md` order, then `com`, beside
/// them as in the baked CSV.
#[derive(Clone, Debug, PartialEq)]
pub struct JointMap {
    pub joints: [Vec2; Joint::COUNT],
    pub com: Vec2,
}

fn round(v: f32) -> f32 {
    (v * 100.0).round() / 100.0
}

impl Serialize for JointMap {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut map = s.serialize_map(Some(Joint::COUNT + 1))?;
        let xy = |p: Vec2| [round(p.x), round(p.y)];
        for j in Joint::ALL {
            map.serialize_entry(j.as_str(), &xy(self.joints[j as usize]))?;
        }
        map.serialize_entry("com", &xy(self.com))?;
        map.end()
    }
}

impl Character {
    /// What `doodle parse --json` says of the character.
    pub fn summary(&self) -> Summary {
        Summary {
            builtin: self.builtin,
            height: round(self.height),
            facing: self.facing,
            links: self.links,
            details: self.details.clone(),
            joints: JointMap {
                joints: *self.skeleton.rest_joints(),
                com: self.skeleton.com(),
            },
        }
    }
}

//! A step's swing in joint space: the swinging leg's hip and knee follow
//! curves shaped like the normative gait's (Winter 1991; Perry & Burnfield
//! 2010) from the angles the leg leaves the ground with to those it sets
//! down with, the knee flexing to its peak early in the swing (about a
//! third of the way) and the thigh coming forward throughout. The foot is
//! placed by IK only where it touches: at toe-off and from the set-down on
//! (`plan.rs`). (Driving the ankle along a path and solving the leg by IK
//! each key threw the leg: a trailing thigh stopped at its limit folded the
//! shank up like a run's, and the knee snapped straight as the path came
//! within reach.)

use super::body::{Anatomy, FootGoal};
use super::limits::Measure;
use super::measure::side_index;
use doodle_character::{Bone, Pose, Side};
use doodle_curves::planar::wrap_angle as wrap;
use doodle_curves::smoothstep as smooth;
use doodle_sketch::Link;
use glam::Vec2;
use std::f32::consts::PI;

/// The knee's bump over the swing falls as `sin(π s^KNEE_SHAPE)`, which
/// peaks where `s^KNEE_SHAPE` = ½, at s ≈ 0.35 ([`KNEE_PEAK_AT`]): the
/// normative knee peaks at about 73% of the cycle, a third of the way
/// through a swing from 60% to 100% (Winter 1991).
const KNEE_SHAPE: f32 = 0.66;
const KNEE_PEAK_AT: f32 = 0.35;

/// The knee peak of a plain walk, degrees (Winter 1991): a swing that
/// bends the knee further marches, the thigh lifting in front too.
const WALK_KNEE_PEAK: f32 = 60.0;

/// How much of the knee's flexion past [`WALK_KNEE_PEAK`] the hip adds in
/// a marching swing, mid-swing.
const MARCH_HIP: f32 = 0.6;

/// Halvings of the search for the least extra flexion that lifts a
/// swinging toe clear of the floor, and the most it adds, radians.
const CLEAR_STEPS: usize = 10;
const CLEAR_MOST: f32 = 1.2;

/// A leg's angles as [`FootGoal::Swung`] gives them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LegAngles {
    /// The thigh's flexion from hanging straight down in the root's frame.
    pub hip: f32,
    /// The knee's flexion.
    pub knee: f32,
    /// The foot's turn toe-down from its rest angle, radians.
    pub pitch: f32,
}

impl LegAngles {
    /// The angles of `side`'s leg in `pose`, the root turned by `root`.
    pub fn of(rig: &Anatomy, pose: &Pose, root: f32, side: Side) -> LegAngles {
        let fwd = rig.fwd;
        let torso = pose.angle(Bone::Torso);
        let thigh = pose.angle(Bone::of(Link::UpperLeg, side)) + torso;
        let shin = pose.angle(Bone::of(Link::LowerLeg, side)) + thigh;
        let foot = pose.angle(Bone::of(Link::Foot, side)) + shin;
        LegAngles {
            hip: fwd * wrap(thigh - root),
            knee: -fwd * wrap(shin - thigh),
            pitch: -fwd * wrap(foot),
        }
    }
}

/// One swing, from lift-off to set-down.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Swing {
    pub from: LegAngles,
    pub to: LegAngles,
    /// The knee's peak, radians.
    pub knee_peak: f32,
}

impl Swing {
    /// The leg at swing progress `s` (0 lift-off, 1 set-down), with `clear`
    /// px the toe keeps above the floor.
    pub fn at(&self, s: f32, clear: f32) -> FootGoal {
        let (a, b) = (self.from, self.to);
        let k = smooth(s);
        let lerp = |x: f32, y: f32| x + (y - x) * k;
        let base_at_peak = a.knee + (b.knee - a.knee) * smooth(KNEE_PEAK_AT);
        let bump = (self.knee_peak - base_at_peak).max(0.0);
        let shape = knee_bump(s);
        let march = MARCH_HIP * (self.knee_peak - WALK_KNEE_PEAK.to_radians()).max(0.0);
        FootGoal::Swung {
            hip: lerp(a.hip, b.hip) + march * (PI * s).sin().powi(2),
            knee: lerp(a.knee, b.knee) + bump * shape,
            pitch: lerp(a.pitch, b.pitch),
            clear,
        }
    }
}

/// The knee's bump over the swing, 0 at lift-off and set-down, 1 at
/// [`KNEE_PEAK_AT`]: it rises eased from the toe-off (`sin(π s^0.66)`
/// rises at an unbounded rate there, and bent a straight trailing knee
/// some 60° in the swing's first key) and falls as [`KNEE_SHAPE`] has it.
fn knee_bump(s: f32) -> f32 {
    let s = s.clamp(0.0, 1.0);
    if s < KNEE_PEAK_AT {
        smooth(s / KNEE_PEAK_AT)
    } else {
        (PI * s.powf(KNEE_SHAPE)).sin()
    }
}

impl Anatomy {
    /// The knee flexion that raises an ankle under the hip by `lift` (the
    /// inverse of [`Anatomy::lift_for_knee`]).
    pub fn knee_for_lift(&self, lift: f32) -> f32 {
        let (a, b) = (self.thigh, self.shin);
        let d = (self.stand - self.ankle_h - lift).clamp((a - b).abs(), a + b);
        ((d * d - a * a - b * b) / (2.0 * a * b))
            .clamp(-1.0, 1.0)
            .acos()
    }

    /// A swung leg's hip and knee flexion and its foot's pitch, first kept
    /// within their ranges (so the clearance below is that of the leg as
    /// it will be clamped), then the leg flexed further (the knee, and the
    /// hip half as much) by the least that keeps its ankle and toe `clear`
    /// px above the floor.
    pub(super) fn swung(
        &self,
        side: Side,
        hip: Vec2,
        (root, torso): (f32, f32),
        (flex, knee, pitch): (f32, f32, f32),
        clear: f32,
    ) -> (f32, f32, f32) {
        let i = side_index(side);
        // The hip reads its rest reading plus the thigh's turn from the
        // trunk; the knee its rest reading plus its flexion.
        let read = wrap(self.rest.hip[i] + flex + self.fwd * (root - torso));
        let flex = flex + self.limits.kept(Measure::Hip).clamp_turn(read) - read;
        let read = wrap(self.rest.knee[i] + knee);
        let knee = knee + self.limits.kept(Measure::Knee).clamp_turn(read) - read;
        let ankle_range = self.limits.kept(Measure::Ankle);
        // (Over terrain, the surface under each of ankle and toe.)
        let floor = |p: Vec2| self.floor_under(p) - clear;
        let sk = &self.skeleton;
        let r_thigh = sk.rest_angle(Bone::of(Link::UpperLeg, side));
        let r_shin = sk.rest_angle(Bone::of(Link::LowerLeg, side));
        let dir = |a: f32| Vec2::new(a.cos(), -a.sin());
        // The leg flexed further by d: how far its lowest point is below
        // the floor's clearance, and its foot's pitch within the ankle's
        // range (the reading rises one for one with the pitch).
        let lowest = |d: f32| {
            let thigh = root + self.fwd * (flex + 0.5 * d);
            let shin = thigh - self.fwd * (knee + d);
            let k = hip + self.thigh * dir(r_thigh + thigh);
            let ankle = k + self.shin * dir(r_shin + shin);
            let read = self.ankle_reading(side, ankle - k, pitch);
            let pitch = pitch + ankle_range.clamp_turn(read) - read;
            let toe = ankle + doodle_character::turn(self.foot, -self.fwd * pitch);
            ((ankle.y - floor(ankle)).max(toe.y - floor(toe)), pitch)
        };
        // (The foot's pitch as the leg is flexed, so each flexion's lowest
        // point is worked out once.)
        let flexed = |d: f32, pitch: f32| (flex + 0.5 * d, knee + d, pitch);
        let (below, pitch) = lowest(0.0);
        if below <= 0.0 {
            return flexed(0.0, pitch);
        }
        let (mut lo, mut hi) = (0.0f32, CLEAR_MOST);
        let (below, mut hi_pitch) = lowest(hi);
        if below > 0.0 {
            return flexed(hi, hi_pitch);
        }
        for _ in 0..CLEAR_STEPS {
            let mid = 0.5 * (lo + hi);
            let (below, pitch) = lowest(mid);
            if below > 0.0 {
                lo = mid;
            } else {
                (hi, hi_pitch) = (mid, pitch);
            }
        }
        flexed(hi, hi_pitch)
    }
}

//! Keeping a pose within the joint limits (`assets/limits.ron`), the way a
//! body does it: when a planted leg cannot reach its foot without
//! extending the hip past its limit, the trunk leans forward (which turns
//! the trunk line toward the trailing thigh) and then the pelvis lowers
//! (the knee takes up what the hip cannot); only what remains is clamped,
//! joint by joint, so a free foot's reach falls short rather than a joint
//! bending past its limit.
//!
//! Each joint's measured angle ([`super::measure`]) is its rest reading
//! plus ±fwd times its bone's pose angle (angles are relative to the
//! parent bone, so the measure at one joint depends on that bone alone):
//! the clamp is exact, and every export shows the same clamped pose.

use super::body::{Anatomy, Body, FootGoal, Planted};
use super::limits::{Measure, Range};
use super::measure::side_index;
use super::search::least;
use doodle_character::{Bone, Pose, Side, screen_angle, turn};
use doodle_curves::planar::wrap_angle as wrap;
use doodle_sketch::Link;
use glam::Vec2;

/// How far the body adapts before a planted hip would be clamped.
#[derive(Clone, Copy, Debug)]
pub struct Adaptation {
    /// The most the trunk leans forward beyond the pose library's lean,
    /// radians: about what a person leans into a long stride or a lunge.
    pub lean: f32,
    /// The most the pelvis lowers, in legs (thigh + shin): a deep lunge.
    pub drop: f32,
    /// Halvings of the search for the least drop that suffices: 2⁻¹² of
    /// the range, far below a pixel.
    pub steps: u32,
    /// The most a crouching body sits back, in legs: in a squat the hips
    /// go back so the shins stay within the ankle's dorsiflexion, instead
    /// of the heels rising (which bends the knees further, a runaway that
    /// snapped the knees at touchdowns).
    pub sit: f32,
    /// How much more the trunk leans than the hip's excess.
    pub lean_over: f32,
    /// The most a crouching body rises out of its dip where sitting back
    /// leaves an ankle dorsiflexed past its range, in legs
    /// ([`Anatomy::rise_within`]): a tenth, about the 3–5 px a walk's
    /// trailing leg needs at a jump's first crouch keys (H 160); what is
    /// left past it raises the heels as before.
    pub rise: f32,
}

pub const ADAPT: Adaptation = Adaptation {
    lean: 0.26, // 15°
    drop: 0.35,
    steps: 12,
    sit: 0.3,
    lean_over: 1.25,
    rise: 0.1,
};

/// The excess of dorsiflexion, degrees, for which a crouching body sits
/// back the whole of [`Adaptation::sit`] at the most: an excess that
/// appears between two keys moves the pelvis back in proportion, never all
/// the way at once. Twice the ankle's 20° of dorsiflexion: the excess of
/// a jump's first crouch keys after a step (8°, 19°, 24°) then sits back
/// over four keys, not one. (Measured over the synthesizer bar's corpus:
/// 102 spikes, against 105 at 20° and 109 at 10°.)
const SIT_FULL_AT: f32 = 40.0;

impl Anatomy {
    /// What a bone's pose angle reads at its joint: the measure, the rest
    /// reading and the sign (reading = rest + sign · angle).
    fn reads(&self, bone: Bone, i: usize) -> Option<(Measure, f32, f32)> {
        let (f, r) = (self.fwd, &self.rest);
        Some(match bone.link() {
            Link::UpperLeg => (Measure::Hip, r.hip[i], f),
            Link::LowerLeg => (Measure::Knee, r.knee[i], -f),
            Link::Foot => (Measure::Ankle, r.ankle[i], -f),
            Link::UpperArm => (Measure::Shoulder, r.shoulder[i], f),
            Link::LowerArm => (Measure::Elbow, r.elbow[i], f),
            Link::Head => (Measure::Neck, r.neck, -f),
            Link::Torso => return None,
        })
    }

    fn range_of(&self, m: Measure, side: Option<Side>, split: Option<Side>) -> Range {
        if m == Measure::Hip {
            self.limits.hip_kept(side.is_some() && side == split)
        } else {
            self.limits.kept(m)
        }
    }

    /// The library's lean kept within the trunk's range (the drawn trunk's
    /// own lean counted).
    pub(super) fn lean_within(&self, lean: f32) -> f32 {
        self.limits
            .range(Measure::Lean)
            .clamp(self.rest_lean + lean)
            - self.rest_lean
    }

    /// Every joint of `pose` clamped into its range, but for the ankle of a
    /// planted foot: turning it would move the planted toe (skate, or a toe
    /// through the floor), and [`Anatomy::plant`] has already raised its heel
    /// as far as the ankle allows.
    pub(super) fn keep_within(&self, pose: &mut Pose, split: Option<Side>, planted: [bool; 2]) {
        for bone in Bone::ALL {
            let i = bone.side().map_or(0, side_index);
            if bone.link() == Link::Foot && planted[i] {
                continue;
            }
            let Some((m, rest, s)) = self.reads(bone, i) else {
                continue;
            };
            let a = pose.angle(bone);
            let read = wrap(rest + s * a);
            let within = self.range_of(m, bone.side(), split).clamp_turn(read);
            if within != read {
                pose.set_angle(bone, a + s * (within - read));
            }
        }
    }

    /// How far the hip, knee and ankle of `side` in `pose` read outside
    /// their ranges, radians (0 inside; the usual hip's range, no leg of a
    /// leap's split).
    pub(super) fn leg_excess(&self, pose: &Pose, side: Side) -> [f32; 3] {
        let i = side_index(side);
        [Link::UpperLeg, Link::LowerLeg, Link::Foot].map(|link| {
            let bone = Bone::of(link, side);
            let Some((m, rest, s)) = self.reads(bone, i) else {
                return 0.0;
            };
            let read = wrap(rest + s * pose.angle(bone));
            wrap(self.range_of(m, Some(side), None).clamp_turn(read) - read).abs()
        })
    }

    /// A free leg whose hip would leave its range: the thigh stops at the
    /// limit, and the shank aims at the target; a foot that would then
    /// hang lower than its target folds up to its height instead (the
    /// heel toward the buttock, as a runner's swing leg does), so the reach
    /// falls short and never through the ground.
    pub(super) fn free_within(
        &self,
        side: Side,
        hip: Vec2,
        target: Vec2,
        torso: f32,
        split: Option<Side>,
        leg: super::ik::Leg,
    ) -> super::ik::Leg {
        let i = side_index(side);
        let bone = Bone::of(Link::UpperLeg, side);
        let r_thigh = self.skeleton.rest_angle(bone);
        let a = wrap(screen_angle(leg.knee - hip) - r_thigh - torso);
        let read = wrap(self.rest.hip[i] + self.fwd * a);
        let range = self.range_of(Measure::Hip, Some(side), split);
        let within = range.clamp_turn(read);
        if within == read {
            return leg;
        }
        let tw = r_thigh + torso + wrap(a + self.fwd * (within - read));
        let knee = hip + self.thigh * Vec2::new(tw.cos(), -tw.sin());
        let mut sw = screen_angle(target - knee);
        let ankle = |sw: f32| knee + self.shin * Vec2::new(sw.cos(), -sw.sin());
        if ankle(sw).y > target.y {
            // Folded back: the shank's angle that puts the ankle at the
            // target's height, on the side behind the knee.
            let v = ((knee.y - target.y) / self.shin).clamp(-1.0, 1.0);
            let up = v.asin();
            sw = if self.fwd > 0.0 {
                std::f32::consts::PI - up
            } else {
                up
            };
        }
        super::ik::Leg {
            knee,
            ankle: ankle(sw),
            reached: false,
        }
    }

    /// How far the planted legs' hips are past their ranges with the
    /// pelvis at `pelvis` and the trunk leaning `lean`, radians (0:
    /// neither).
    fn overreach(&self, body: &Body, pelvis: Vec2, lean: f32, planted: &mut Planted) -> f32 {
        let torso = body.turn - self.fwd * lean;
        let hip = pelvis + turn(self.hip, torso);
        let mut worst = 0.0f32;
        for (i, side) in [Side::Near, Side::Far].into_iter().enumerate() {
            let FootGoal::Planted { toe, heel } = body.feet[i] else {
                continue;
            };
            let (leg, _) = planted.plant(self, side, hip, toe, heel);
            let bone = Bone::of(Link::UpperLeg, side);
            let a = wrap(screen_angle(leg.knee - hip) - self.skeleton.rest_angle(bone) - torso);
            let read = wrap(self.rest.hip[i] + self.fwd * a);
            worst = worst.max(
                self.range_of(Measure::Hip, Some(side), body.split)
                    .excess(read),
            );
        }
        worst
    }

    /// The pelvis and lean with which every planted hip is within its
    /// range: leaning first, then lowering as little as suffices (the
    /// reading falls as the pelvis lowers: the knee bends forward of the
    /// hip–ankle line faster than that line tilts back).
    pub(super) fn adapt(&self, body: &Body, lean: f32) -> (Vec2, f32) {
        self.adapt_with(body, lean, &mut Planted::default())
    }

    /// [`Anatomy::adapt`], the planted legs it solves kept in `planted`.
    pub(super) fn adapt_with(&self, body: &Body, lean: f32, planted: &mut Planted) -> (Vec2, f32) {
        if let Some((more, w)) = body.leaving.filter(|l| l.1 > 0.0) {
            // At least what is left of the toe-off's lean.
            let up = Body {
                leaving: None,
                ..*body
            };
            let (pelvis, l) = self.adapt_with(&up, lean, planted);
            return (pelvis, l.max(lean + more * w));
        }
        let Some((side, w)) = body.landing.filter(|l| l.1 < 1.0) else {
            return self.adapt_planted(body, lean, planted);
        };
        // As if the landing foot were still in the air, and as if it were
        // down, blended.
        let mut up = *body;
        up.feet[side_index(side)] = FootGoal::Free {
            ankle: Vec2::ZERO,
            pitch: 0.0,
        };
        let (p0, l0) = self.adapt_planted(&up, lean, planted);
        let (p1, l1) = self.adapt_planted(body, lean, planted);
        (p0.lerp(p1, w), l0 + (l1 - l0) * w)
    }

    /// [`Anatomy::adapt`] to every planted foot.
    fn adapt_planted(&self, body: &Body, lean: f32, planted: &mut Planted) -> (Vec2, f32) {
        let (pelvis, lean) = self.adapt_hips(body, lean, planted);
        if !body.sit || self.dorsiflexion(body, pelvis, lean) <= 0.0 {
            return (pelvis, lean);
        }
        // Sitting back, as little as suffices, but no further than the
        // excess asks: the whole sit-back for an excess of SIT_FULL_AT
        // (what the sit-back could not undo at once jumped the pelvis back
        // 28 px in one key at a jump's first crouch after a step).
        let excess = self.dorsiflexion(body, pelvis, lean);
        let most = ADAPT.sit * (self.thigh + self.shin);
        let cap = most * (excess / SIT_FULL_AT.to_radians()).min(1.0);
        let back = |d: f32| pelvis - Vec2::new(self.fwd * d.min(cap), 0.0);
        let sits = |d: f32| self.dorsiflexion(body, back(d), lean) <= 0.0;
        let d = if sits(most) {
            least(0.0, most, ADAPT.steps as usize, sits)
        } else {
            most
        };
        (self.rise_within(body, back(d), lean), lean)
    }

    /// What sitting back left of a crouching body's dorsiflexion, taken up
    /// by the pelvis rising out of its dip, as little as suffices, rather
    /// than by the heels (on the ground line; see [`ADAPT`]'s `rise`).
    ///
    /// A planted leg nearly straight at its ankle's dorsiflexion (a walk's
    /// trailing leg, as a jump or a flip starts to crouch) cannot come up
    /// on its toe gradually: raising the heel brings the ankle toward the
    /// hip and bends the knee, which tilts the shank forward faster than
    /// the heel lifts the foot, so the least lift within the ankle's range
    /// is far up the toe (25–35°) and the knee bends 65° more. As the dip
    /// starts, the leg switched to it in one key; sitting back barely
    /// helps there (the hip nearing the ankle bends the knee as much as it
    /// rights the leg). Kept out of the dip, the body lowers as its pelvis
    /// comes back over the foot and the heel stays down. (Over terrain
    /// the heels rise as before: there a jump's gathering foot, its swing
    /// blind to the ramp ahead, dug 10 px under its clearance in a key once
    /// the pelvis stood higher, and its knee flexed 57° in that key to
    /// clear it, `sketches/ramp.ron`.)
    fn rise_within(&self, body: &Body, pelvis: Vec2, lean: f32) -> Vec2 {
        let up = |d: f32| pelvis - Vec2::new(0.0, d);
        if self.surface.is_some() || !self.heel_dorsiflexes(body, pelvis, lean) {
            return pelvis;
        }
        let most = ADAPT.rise * (self.thigh + self.shin);
        let stands = |d: f32| !self.heel_dorsiflexes(body, up(d), lean);
        if !stands(most) {
            return up(most);
        }
        up(least(0.0, most, ADAPT.steps as usize, stands))
    }

    /// Whether a planted foot of `body`, the pelvis at `pelvis`, would
    /// dorsiflex past its range on the least heel lift at which its leg
    /// reaches (from the lift asked).
    fn heel_dorsiflexes(&self, body: &Body, pelvis: Vec2, lean: f32) -> bool {
        let torso = body.turn - self.fwd * lean;
        let hip = pelvis + turn(self.hip, torso);
        let min = self.limits.kept(Measure::Ankle).min;
        [Side::Near, Side::Far]
            .into_iter()
            .enumerate()
            .any(|(i, side)| {
                let FootGoal::Planted { toe, heel } = body.feet[i] else {
                    return false;
                };
                self.reach_lift(hip, toe, heel)
                    .is_ok_and(|lift| self.planted_reading(side, hip, toe, lift) < min)
            })
    }

    /// How far the planted ankles would dorsiflex past their range with
    /// their heels as asked, radians (0: neither).
    fn dorsiflexion(&self, body: &Body, pelvis: Vec2, lean: f32) -> f32 {
        let torso = body.turn - self.fwd * lean;
        let hip = pelvis + turn(self.hip, torso);
        let min = self.limits.kept(Measure::Ankle).min;
        let mut worst = 0.0f32;
        for (i, side) in [Side::Near, Side::Far].into_iter().enumerate() {
            let FootGoal::Planted { toe, heel } = body.feet[i] else {
                continue;
            };
            let ankle = self.ankle_for(toe, heel);
            let leg = super::ik::solve(hip, ankle, self.thigh, self.shin, self.fwd);
            worst = worst.max(
                min - self.ankle_reading(side, leg.ankle - leg.knee, self.pitch_of(toe, heel)),
            );
        }
        worst
    }

    /// [`Anatomy::adapt`] for the hips alone: leaning, then lowering.
    fn adapt_hips(&self, body: &Body, lean: f32, planted: &mut Planted) -> (Vec2, f32) {
        let pelvis = body.pelvis;
        let over = self.overreach(body, pelvis, lean, planted);
        if over <= 0.0 {
            return (pelvis, lean);
        }
        let room = (self.limits.kept(Measure::Lean).max - self.rest_lean - lean).max(0.0);
        // (A little more than the excess: leaning also moves the hip, and a
        // lean just short of enough sent the body to lower itself, which
        // may bend a trailing knee onto its toe in one key.)
        let lean = lean + (over * ADAPT.lean_over).min(ADAPT.lean).min(room);
        if self.overreach(body, pelvis, lean, planted) <= 0.0 {
            return (pelvis, lean);
        }
        let down = |d: f32| pelvis + Vec2::new(0.0, d);
        let most = ADAPT.drop * (self.thigh + self.shin);
        let mut within = |d: f32| self.overreach(body, down(d), lean, planted) <= 0.0;
        if !within(most) {
            return (down(most), lean);
        }
        (down(least(0.0, most, ADAPT.steps as usize, within)), lean)
    }
}

//! The body at one moment, and how it becomes a [`Pose`]: the pelvis, the
//! root's turn, the upper body from the pose library, and a goal for each
//! foot; the legs are solved by two-link IK so a planted foot stays put.

use super::ik;
use super::library::Upper;
use super::limits::Limits;
use super::measure::{Angles, Gauge};
use doodle_character::{Bone, Joint, Pose, Side, Skeleton, screen_angle, turn};
use doodle_curves::planar::wrap_angle as wrap;
use doodle_sketch::Surface;
use doodle_sketch::terrain::{UNDER_TOLERANCE, WALKABLE_DEG};
use glam::Vec2;
use std::f32::consts::FRAC_PI_2;

/// The soft part of a free leg's reach ([`ik::solve_soft`]).
const SOFT_REACH: f32 = 0.08;

/// Halvings of the search for the heel lift at which a planted leg
/// reaches (2⁻¹² of the ankle's range), and rounds of correcting the lift
/// by the ankle's excess.
const PLANT_BISECTIONS: usize = 12;
const PLANT_ROUNDS: usize = 4;

/// The rounds of that correction over terrain: a foot pitched up a slope
/// starts further past the ankle's dorsiflexion, and each round raising
/// the heel bends the knee and tilts the shank back over part of it.
const PLANT_ROUNDS_TERRAIN: usize = 16;

/// How far above the floor a free foot's toe stays, px: just over what
/// counts as on the ground (0.5 px), so a foot in the air never drags.
const FREE_TOE_CLEARANCE: f32 = 0.6;

/// Rounds of raising a free foot whose toe touches the floor, each by what
/// the toe is still below it, and the most it is raised, in H.
const FREE_TOE_ROUNDS: usize = 12;
const FREE_TOE_RAISE: f32 = 0.3;

/// How far above the level a foot walks at a surface it walks onto may
/// lie, in H (terrain.md: step faces of at most 0.2 H are walked up as on
/// level ground), with a margin for a hand's waver: the level under a
/// foot is looked for this far above where it was.
pub const FOLLOW: f32 = 0.25;

/// Points along a planted foot's sole checked against the surface under
/// it, so a foot over a step edge rests on the edge (terrain.md: "on a
/// step edge, the toe takes the edge") rather than through the tread.
const SOLE_POINTS: usize = 6;

/// How far behind the ankle the heel reaches, as a share of the
/// ankle-to-toe length: the sole a foot pivots on ([`Anatomy::slope_pitch`])
/// runs from the toe to there.
const SOLE_BACK: f32 = 0.3;

/// The most a planted foot is pitched toe-up to a slope climbing ahead of
/// it, degrees: well inside the ankle's 20° of dorsiflexion
/// (`assets/limits.ron`), so a foot up a steeper slope stands with its heel
/// a little off the surface rather than at the limit, where a shank
/// tilting forward over it had nothing left (terrain.md: "pitched to the
/// slope within the ankle's limits"; at the limit, a jump's landing on a
/// 20° ramp stood its knees at 77°, the walk after it on its toes, a 71°
/// knee step in one key).
const TOE_UP: f32 = 12.0;

/// What one foot is doing.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum FootGoal {
    /// On the ground: the toe stays where it is; the heel is raised by
    /// `heel` radians (more if the leg cannot reach the ankle otherwise).
    Planted { toe: Vec2, heel: f32 },
    /// In the air: the ankle goes to `ankle`, the foot pitched by `pitch`
    /// radians toe-down.
    Free { ankle: Vec2, pitch: f32 },
    /// Folded by angles (a flip's tuck): hip and knee flexion in radians,
    /// from the leg hanging straight down in the root's frame (not the
    /// leaning torso's), so that no flexion is the standing leg.
    Tucked { hip: f32, knee: f32 },
    /// Swinging, by angles ([`super::swing`]): hip and knee flexion as for
    /// `Tucked`, the foot pitched toe-down by `pitch` from its rest angle,
    /// flexed further where the toe would come within `clear` px of the
    /// floor.
    Swung {
        hip: f32,
        knee: f32,
        pitch: f32,
        clear: f32,
    },
}

/// The body at one moment.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Body {
    pub pelvis: Vec2,
    /// The root's turn from rest, radians, counter-clockwise on screen,
    /// unwrapped (a flip adds a whole turn).
    pub turn: f32,
    pub upper: Upper,
    /// The leg that swings: the arms swing against it.
    pub swing: Side,
    pub feet: [FootGoal; 2],
    /// A leap's back leg in flight, whose hip may extend past the usual
    /// limit (`assets/limits.ron`, the one exception).
    pub split: Option<Side>,
    /// Both arms swing together (a take-off's arm swing), not against the
    /// legs.
    pub together: bool,
    /// A crouch or a landing's absorb: the pelvis sits back rather than
    /// the heels rise ([`super::reach::Adaptation::sit`]).
    pub sit: bool,
    /// A swinging foot setting down (planted, toe first, before it
    /// touches) and how much of the body's adaptation to it is done, 0 to
    /// 1 at touchdown: the pelvis and trunk adapt to the landing leg over
    /// the set-down, not in the key where it starts.
    pub landing: Option<(Side, f32)>,
    /// A swinging foot just lifted off: how much further than asked the
    /// trunk leaned at the toe-off to keep that trailing hip in range
    /// ([`Anatomy::adapt`]), radians, and how much of it is left, 1 at
    /// toe-off to 0. The lean unwinds over the early swing, not in the key
    /// after the toe-off, where the thigh, following the trunk as it
    /// straightened, was clamped forward and the knee snapped up to clear
    /// the toe. (Holding the pelvis's lowering as well lowered the swinging
    /// leg into its clearance: more knee snaps, on `sketches/tiptoe.ron`.)
    pub leaving: Option<(f32, f32)>,
    /// Moved by this after the body has adapted ([`Anatomy::adapt`]): the
    /// part of a new motion's carry ([`super::Carry`]) that the adaptation
    /// itself differs by where two motions meet.
    pub shift: Vec2,
}

/// What the synthesizer needs to know of a skeleton, measured once: its
/// lengths, heights and rest offsets (the anatomy the plans are scaled by).
#[derive(Clone, Debug)]
pub struct Anatomy {
    pub skeleton: Skeleton,
    pub h: f32,
    /// +1 facing right, −1 facing left.
    pub fwd: f32,
    pub ground: f32,
    pub thigh: f32,
    pub shin: f32,
    /// Toe minus ankle at rest.
    pub foot: Vec2,
    /// Hip minus pelvis at rest.
    pub hip: Vec2,
    /// Pelvis minus ankle at rest.
    pub pelvis_over_ankle: Vec2,
    /// Heights above the ground when standing: pelvis, ankle.
    pub stand: f32,
    pub ankle_h: f32,
    /// The toe's height above the floor at rest.
    pub toe_h: f32,
    /// The terrain under the character (`docs/terrain.md`), or `None` on a
    /// sketch without terrain, where the ground line is the whole floor
    /// and every use of it is the arithmetic of before terrain, exactly.
    pub surface: Option<Surface>,
    /// The joint limits every pose keeps to.
    pub limits: &'static Limits,
    /// The rest pose's measured angles ([`Gauge`]): a pose angle `a` of a
    /// bone reads `rest + s·a` at its joint, s = ±fwd ([`Anatomy::reads`]).
    pub rest: Angles,
    /// The drawn trunk's forward lean at rest, radians.
    pub rest_lean: f32,
}

impl Anatomy {
    pub fn new(skeleton: &Skeleton, h: f32, fwd: f32, ground: f32) -> Anatomy {
        let placed = skeleton.forward(&skeleton.placement(ground, 0.0));
        let j = |joint: Joint| placed.joint(joint);
        let up = j(Joint::Neck) - j(Joint::Pelvis);
        Anatomy {
            limits: Limits::builtin(),
            rest: Gauge::new(skeleton, fwd).angles(&placed.joints),
            rest_lean: fwd * (FRAC_PI_2 - screen_angle(up)),
            skeleton: skeleton.clone(),
            h,
            fwd,
            ground,
            thigh: skeleton.length(Bone::NearUpperLeg).max(1e-3),
            shin: skeleton.length(Bone::NearLowerLeg).max(1e-3),
            foot: j(Joint::NearToe) - j(Joint::NearAnkle),
            hip: j(Joint::NearHip) - j(Joint::Pelvis),
            pelvis_over_ankle: j(Joint::Pelvis) - j(Joint::NearAnkle),
            stand: ground - j(Joint::Pelvis).y,
            ankle_h: ground - j(Joint::NearAnkle).y,
            toe_h: ground - j(Joint::NearToe).y,
            surface: None,
        }
    }

    /// The rig over `surface`: flat (no terrain) is [`Anatomy::new`]'s.
    pub fn over(mut self, surface: &Surface) -> Anatomy {
        self.surface = (!surface.is_flat()).then(|| surface.clone());
        self
    }

    /// The surface under `p` (terrain.md: the highest at p's x at or below
    /// p, within 0.1 H); the ground line without terrain.
    pub fn floor_under(&self, p: Vec2) -> f32 {
        match &self.surface {
            None => self.ground,
            Some(s) => s.y_under(p, UNDER_TOLERANCE * self.h),
        }
    }

    /// The level a foot walking at `level` finds at x: the surface under
    /// (x, level) looked for up to [`FOLLOW`] H above it, so a walkable
    /// step up is found and a platform overhead is not.
    pub fn level(&self, x: f32, level: f32) -> f32 {
        match &self.surface {
            None => self.ground,
            Some(s) => s.y_under(Vec2::new(x, level), FOLLOW * self.h),
        }
    }

    /// The heel lift that lays a foot on the surface under it, radians: a
    /// planted foot's `heel` is counted from it. The foot pivots about its
    /// toe's contact until its sole meets the surface behind (the least
    /// heel height at which no point of the surface under the sole is above
    /// it): on a ramp it lies along the ramp, in the corner at a ramp's
    /// foot it bridges the corner rather than tipping onto the ramp and
    /// hovering over the floor behind, and with its toe on a tread above a
    /// riser it stays level, its heel over the step below (terrain.md: "on
    /// a step edge, the toe takes the edge"). Steeper than walkable (its
    /// toe past an edge going down) it stays level too (0), and
    /// [`Anatomy::toe_on`] rests the sole on the edge.
    pub fn slope_pitch(&self, toe: Vec2) -> f32 {
        let Some(s) = &self.surface else {
            return 0.0;
        };
        let contact = toe + Vec2::new(0.0, self.toe_h);
        let at_toe = s.under(contact, UNDER_TOLERANCE * self.h).y;
        let length = self.foot.x.abs() * (1.0 + SOLE_BACK);
        // How far the heel must stand above the toe, per px back from it.
        let rise = (1..=SOLE_POINTS)
            .map(|k| {
                let d = length * k as f32 / SOLE_POINTS as f32;
                (at_toe - self.level(contact.x - self.fwd * d, at_toe)) / d
            })
            .fold(f32::NEG_INFINITY, f32::max);
        let lift = rise.atan();
        if lift.abs().to_degrees() <= WALKABLE_DEG {
            lift.max(-TOE_UP.to_radians())
        } else {
            0.0
        }
    }

    /// A planted foot's pitch on screen: its heel lift plus the slope's.
    pub fn pitch_of(&self, toe: Vec2, heel: f32) -> f32 {
        if self.surface.is_none() {
            heel
        } else {
            heel + self.slope_pitch(toe)
        }
    }

    /// How far an ankle rises under the hip when the knee bends by
    /// `knee` radians: the leg's length standing less the hip–ankle
    /// distance of a knee so bent (law of cosines).
    pub fn lift_for_knee(&self, knee: f32) -> f32 {
        let (a, b) = (self.thigh, self.shin);
        let d = (a * a + b * b + 2.0 * a * b * knee.cos()).max(0.0).sqrt();
        (self.stand - self.ankle_h - d).max(0.0)
    }

    /// The standing pelvis over an ankle at x on a surface at `level`.
    pub fn pelvis_on(&self, ankle_x: f32, level: f32) -> Vec2 {
        Vec2::new(ankle_x, level - self.ankle_h) + self.pelvis_over_ankle
    }

    /// The toe of a foot planted with its ankle at x, walking at `level`:
    /// on the ground line, flat as before; over terrain, laid along the
    /// slope under it (`heel` counted from the slope's pitch) with its toe
    /// on the surface, and raised where its sole would pass below the
    /// surface, so over a step edge the sole rests on the edge.
    pub fn toe_on(&self, ankle_x: f32, heel: f32, level: f32) -> Vec2 {
        if self.surface.is_none() {
            let toe_y = level - self.ankle_h + self.foot.y;
            let lifted = turn(self.foot, -self.fwd * heel);
            return Vec2::new(ankle_x + lifted.x, toe_y);
        }
        let at = |x: f32| self.level(x, level);
        // The slope under the ankle first, then under the toe it gives.
        let mut toe = Vec2::new(ankle_x + self.foot.x, at(ankle_x) - self.toe_h);
        for _ in 0..2 {
            let pitch = heel + self.slope_pitch(toe);
            let x = ankle_x + turn(self.foot, -self.fwd * pitch).x;
            toe = Vec2::new(x, at(x) - self.toe_h);
        }
        // The sole runs back from the toe along the foot as pitched by the
        // slope alone (a raised heel is off the ground anyway).
        let slope = self.slope_pitch(toe);
        // (Only as far back as the ankle: a foot set down just past a
        // riser it stepped down, its heel over the tread above, rested on
        // that edge with its heel and stood 27 px above the tread it
        // landed on; the ankle and toe are what must not go through.)
        let back = -turn(Vec2::new(self.fwd, 0.0), -self.fwd * slope);
        let length = self.foot.x.abs();
        let floor = toe + Vec2::new(0.0, self.toe_h);
        let raise = (1..=SOLE_POINTS)
            .map(|k| {
                let p = floor + back * (length * k as f32 / SOLE_POINTS as f32);
                p.y - at(p.x)
            })
            .fold(0.0f32, f32::max);
        toe - Vec2::new(0.0, raise)
    }

    /// The ankle of a planted foot, its heel raised by `heel` (from the
    /// slope under its toe, over terrain).
    pub fn ankle_for(&self, toe: Vec2, heel: f32) -> Vec2 {
        toe - turn(self.foot, -self.fwd * self.pitch_of(toe, heel))
    }

    /// The pose of `body`, every joint within its limits: a planted leg
    /// that would overextend its hip has the trunk lean and the pelvis
    /// lower first ([`Anatomy::adapt`]); whatever is still out is clamped (a
    /// free foot's reach falls short).
    pub fn pose(&self, body: &Body) -> Pose {
        let fwd = self.fwd;
        let u = &body.upper;
        let lean = self.lean_within(u.lean);
        let mut planted = Planted::default();
        let (pelvis, lean) = self.adapt_with(body, lean, &mut planted);
        let pelvis = pelvis + body.shift;
        let mut pose = Pose::at(pelvis);
        let torso = body.turn - fwd * lean;
        pose.set_angle(Bone::Torso, torso);
        pose.set_angle(Bone::Head, -fwd * u.neck);
        for side in [Side::Near, Side::Far] {
            // The arm on the swinging leg's side swings back.
            let sign = if side == body.swing && !body.together {
                -1.0
            } else {
                1.0
            };
            pose.set_angle(
                Bone::of(doodle_sketch::Link::UpperArm, side),
                fwd * sign * u.swing,
            );
            pose.set_angle(Bone::of(doodle_sketch::Link::LowerArm, side), fwd * u.elbow);
        }
        let hip = pelvis + turn(self.hip, torso);
        for (i, side) in [Side::Near, Side::Far].into_iter().enumerate() {
            self.leg(
                &mut pose,
                side,
                hip,
                torso,
                body.turn,
                body.feet[i],
                body.split,
                &mut planted,
            );
        }
        let planted = body.feet.map(|f| matches!(f, FootGoal::Planted { .. }));
        self.keep_within(&mut pose, body.split, planted);
        pose
    }

    /// The heel lift a planted foot of `body` stands on once the body has
    /// adapted ([`Anatomy::pose`]): what a swinging foot lands with, so the
    /// touchdown does not turn the foot or bend the knee in one key.
    pub(super) fn planted_lift(&self, body: &Body, side: Side) -> Option<f32> {
        let i = super::measure::side_index(side);
        let FootGoal::Planted { toe, heel } = body.feet[i] else {
            return None;
        };
        let mut planted = Planted::default();
        let (pelvis, lean) = self.adapt_with(body, self.lean_within(body.upper.lean), &mut planted);
        let hip = pelvis + body.shift + turn(self.hip, body.turn - self.fwd * lean);
        Some(planted.plant(self, side, hip, toe, heel).1)
    }

    /// A planted leg: the heel raised until the leg reaches the ankle (the
    /// toe never moves), and further while the ankle would dorsiflex past
    /// its limit (a deep crouch comes up on the toes, as people's heels do),
    /// up to the ankle's plantarflexion limit, and lowered where the foot
    /// would plantarflex past it; the leg solved and the heel lift it
    /// stands on.
    ///
    /// Every step is continuous in the hip and the toe, so the pose is: the
    /// least lift that reaches, by bisection (the ankle nears the hip as
    /// the heel rises), then [`PLANT_ROUNDS`] corrections of the lift by
    /// what the ankle reads past its range. (Taking the first lift, in 1°
    /// steps, at which the ankle read within its range jumped between two
    /// far apart lifts as the hip moved a pixel: raising the heel bends
    /// the knee, which tilts the shank and dorsiflexes the ankle again.)
    pub(super) fn plant(&self, side: Side, hip: Vec2, toe: Vec2, heel: f32) -> (ik::Leg, f32) {
        let reach = (self.thigh + self.shin) * 0.999;
        let range = self.limits.kept(super::limits::Measure::Ankle);
        // The most the heel lifts: the ankle's plantarflexion, counted
        // from the slope the lift is counted from (over terrain).
        let top = range.max - self.pitch_of(toe, 0.0);
        let solve = |lift: f32| {
            let ankle = self.ankle_for(toe, lift);
            ik::solve(hip, ankle, self.thigh, self.shin, self.fwd)
        };
        let short = |lift: f32| hip.distance(self.ankle_for(toe, lift)) > reach;
        let floor = match self.reach_lift(hip, toe, heel) {
            Ok(floor) => floor,
            Err(hi) => return (solve(hi), hi),
        };
        let mut lift = floor;
        let mut leg = solve(lift);
        let rounds = if self.surface.is_none() {
            PLANT_ROUNDS
        } else {
            PLANT_ROUNDS_TERRAIN
        };
        for _ in 0..rounds {
            let read = self.ankle_reading(side, leg.ankle - leg.knee, self.pitch_of(toe, lift));
            let want = lift + range.clamp(read) - read;
            // Within the ankle's range of lifts, and never below what
            // reaches (nor, for dorsiflexion, below what was asked: a foot
            // plantarflexed past its range lowers its heel).
            let lowest = if read > range.max { 0.0 } else { floor };
            let mut next = want.clamp(lowest.min(top), top.max(floor));
            if next < floor && short(next) {
                next = floor;
            }
            if (next - lift).abs() < 1e-5 {
                break;
            }
            lift = next;
            leg = solve(lift);
        }
        (leg, lift)
    }

    /// The least heel lift, from `heel` up, at which a leg from `hip`
    /// reaches a foot planted with its toe at `toe` (by bisection, as the
    /// ankle nears the hip while the heel rises); `Err` with the most lift
    /// (the ankle's plantarflexion) where even that does not reach.
    pub(super) fn reach_lift(&self, hip: Vec2, toe: Vec2, heel: f32) -> Result<f32, f32> {
        let reach = (self.thigh + self.shin) * 0.999;
        let top = self.limits.kept(super::limits::Measure::Ankle).max - self.pitch_of(toe, 0.0);
        let short = |lift: f32| hip.distance(self.ankle_for(toe, lift)) > reach;
        if !short(heel) {
            return Ok(heel);
        }
        let hi = top.max(heel);
        if short(hi) {
            return Err(hi);
        }
        Ok(super::search::least(heel, hi, PLANT_BISECTIONS, |l| {
            !short(l)
        }))
    }

    /// The ankle's reading of a leg from `hip` to a foot planted at `toe`
    /// with its heel raised by `lift`.
    pub(super) fn planted_reading(&self, side: Side, hip: Vec2, toe: Vec2, lift: f32) -> f32 {
        let ankle = self.ankle_for(toe, lift);
        let leg = ik::solve(hip, ankle, self.thigh, self.shin, self.fwd);
        self.ankle_reading(side, leg.ankle - leg.knee, self.pitch_of(toe, lift))
    }

    /// A free leg reaching for `target` within its limits, and the foot's
    /// pitch within the ankle's: a foot whose toe would then touch the
    /// floor (a shank tilted back turns a toe-down foot further down) is
    /// raised until its toe clears it by [`FREE_TOE_CLEARANCE`] px.
    fn free(
        &self,
        side: Side,
        hip: Vec2,
        target: Vec2,
        pitch: f32,
        torso: f32,
        split: Option<Side>,
    ) -> (ik::Leg, f32) {
        let ankle_range = self.limits.kept(super::limits::Measure::Ankle);
        let floor = |toe: Vec2| self.floor_under(toe) - FREE_TOE_CLEARANCE;
        let reach = |aim: Vec2| {
            let leg = ik::solve_soft(hip, aim, self.thigh, self.shin, self.fwd, SOFT_REACH);
            let leg = self.free_within(side, hip, aim, torso, split, leg);
            // The reading rises one for one with the pitch.
            let read = self.ankle_reading(side, leg.ankle - leg.knee, pitch);
            let pitch = pitch + ankle_range.clamp_turn(read) - read;
            let toe = leg.ankle + turn(self.foot, -self.fwd * pitch);
            // Over terrain the ankle too: rising up through a platform
            // from below (terrain.md: solid from above only), an ankle a
            // few px under the platform's line is over it (the surface
            // under a point is found within 0.1 H), and must clear it.
            let below = if self.surface.is_none() {
                toe.y - floor(toe)
            } else {
                (toe.y - floor(toe)).max(leg.ankle.y - floor(leg.ankle))
            };
            (leg, pitch, below)
        };
        let (leg, pitch_0, below) = reach(target);
        if below <= 1e-3 {
            return (leg, pitch_0);
        }
        // Raising the ankle bends the knee, which tilts the shank and the
        // clamped foot further toe-down, so the toe may rise by less than
        // the ankle: raise by growing steps until it clears (the highest
        // tried if none does).
        let mut best = (leg, pitch_0, below);
        let (mut raise, mut missing) = (0.0f32, below);
        for _ in 0..FREE_TOE_ROUNDS {
            raise = (raise + missing.max(0.25)).min(FREE_TOE_RAISE * self.h);
            let tried = reach(target - Vec2::new(0.0, raise));
            missing = tried.2;
            if tried.2 < best.2 {
                best = tried;
            }
            if tried.2 <= 1e-3 {
                break;
            }
        }
        (best.0, best.1)
    }

    /// The ankle's reading for a shank along `shank` and a foot pitched by
    /// `lift` (see [`super::measure`]).
    pub(super) fn ankle_reading(&self, side: Side, shank: Vec2, lift: f32) -> f32 {
        let b_shin = Bone::of(doodle_sketch::Link::LowerLeg, side);
        let shin_d = screen_angle(shank) - self.skeleton.rest_angle(b_shin);
        let a_foot = wrap(-self.fwd * lift - shin_d);
        let i = super::measure::side_index(side);
        wrap(self.rest.ankle[i] - self.fwd * a_foot)
    }

    /// Sets one leg's three angles for its goal.
    #[allow(clippy::too_many_arguments)]
    fn leg(
        &self,
        pose: &mut Pose,
        side: Side,
        hip: Vec2,
        torso: f32,
        root: f32,
        goal: FootGoal,
        split: Option<Side>,
        planted: &mut Planted,
    ) {
        use doodle_sketch::Link;
        let sk = &self.skeleton;
        let (b_thigh, b_shin, b_foot) = (
            Bone::of(Link::UpperLeg, side),
            Bone::of(Link::LowerLeg, side),
            Bone::of(Link::Foot, side),
        );
        let (r_thigh, r_shin, r_foot) = (
            sk.rest_angle(b_thigh),
            sk.rest_angle(b_shin),
            sk.rest_angle(b_foot),
        );
        let (thigh_d, shin_d, foot_d) = match goal {
            FootGoal::Tucked { hip: flex, knee } => {
                let thigh_d = root + self.fwd * flex;
                (
                    thigh_d,
                    thigh_d - self.fwd * knee,
                    thigh_d - self.fwd * knee,
                )
            }
            FootGoal::Swung {
                hip: flex,
                knee,
                pitch,
                clear,
            } => {
                let (flex, knee, pitch) =
                    self.swung(side, hip, (root, torso), (flex, knee, pitch), clear);
                let thigh_d = root + self.fwd * flex;
                (thigh_d, thigh_d - self.fwd * knee, -self.fwd * pitch)
            }
            FootGoal::Free { ankle, pitch } => {
                let (leg, pitch) = self.free(side, hip, ankle, pitch, torso, split);
                let (tw, sw) = (
                    screen_angle(leg.knee - hip),
                    screen_angle(leg.ankle - leg.knee),
                );
                (tw - r_thigh, sw - r_shin, -self.fwd * pitch)
            }
            FootGoal::Planted { toe, heel } => {
                let (leg, lift) = planted.plant(self, side, hip, toe, heel);
                // A hip still past its range once the body has adapted
                // ([`Anatomy::adapt`]) would be clamped with the leg below
                // it turning rigidly about the hip, which swung a trailing
                // toe through the floor (3.6 px on a stomp's pre-swing
                // after a backward shuffle). The foot can stay on its spot
                // no longer: it leaves as a free foot reaching for where it
                // stood, the thigh at its limit and the toe clear of the
                // floor ([`Anatomy::free`]), a toe-off rather than a toe
                // dragged along or through the ground.
                let clamped = self.free_within(side, hip, leg.ankle, torso, split, leg);
                // (The foot's pitch on screen: its lift plus the slope's.)
                let pitch = self.pitch_of(toe, lift);
                // Over terrain a foot the leg cannot reach even on its toe
                // (set down on a tread below the one the body stands over)
                // reaches for it as a free foot does, its toe and ankle
                // kept out of the surface, rather than hang where the leg
                // falls short: there it went 10 px into a riser.
                let short = self.surface.is_some()
                    && hip.distance(self.ankle_for(toe, lift)) > (self.thigh + self.shin) * 0.999;
                let (leg, lift) = if clamped.knee.distance(leg.knee) > 1e-4 || short {
                    self.free(side, hip, leg.ankle, pitch, torso, split)
                } else {
                    (leg, pitch)
                };
                let (tw, sw) = (
                    screen_angle(leg.knee - hip),
                    screen_angle(leg.ankle - leg.knee),
                );
                (tw - r_thigh, sw - r_shin, -self.fwd * lift)
            }
        };
        // Relative to the parent and to rest; the foot's rest angle is its
        // drawn one, so `foot_d` is its turn from rest.
        let _ = r_foot;
        pose.set_angle(b_thigh, wrap(thigh_d - torso));
        pose.set_angle(b_shin, wrap(shin_d - thigh_d));
        pose.set_angle(b_foot, wrap(foot_d - shin_d));
    }
}

/// The planted legs solved while one body is posed, the last of each side
/// kept: [`Anatomy::plant`] is a function of its side, hip, toe and heel
/// alone, and the adaptation solves each planted leg at every pelvis it
/// tries ([`Anatomy::adapt`]), after which the pose solves it once more,
/// mostly at the pelvis the adaptation started from and kept.
#[derive(Clone, Copy, Debug, Default)]
pub(super) struct Planted {
    last: [Option<PlantedLeg>; 2],
}

/// One planted leg solved: what [`Anatomy::plant`] was given, and gave.
#[derive(Clone, Copy, Debug)]
struct PlantedLeg {
    hip: Vec2,
    toe: Vec2,
    heel: f32,
    solved: (super::ik::Leg, f32),
}

impl Planted {
    /// [`Anatomy::plant`], or the leg of that side last solved here for the
    /// same hip, toe and heel (bit for bit, so the very same result).
    pub(super) fn plant(
        &mut self,
        rig: &Anatomy,
        side: Side,
        hip: Vec2,
        toe: Vec2,
        heel: f32,
    ) -> (super::ik::Leg, f32) {
        let same =
            |a: Vec2, b: Vec2| a.x.to_bits() == b.x.to_bits() && a.y.to_bits() == b.y.to_bits();
        let last = &mut self.last[super::measure::side_index(side)];
        if let Some(leg) = last
            .filter(|l| same(l.hip, hip) && same(l.toe, toe) && l.heel.to_bits() == heel.to_bits())
        {
            return leg.solved;
        }
        let solved = rig.plant(side, hip, toe, heel);
        *last = Some(PlantedLeg {
            hip,
            toe,
            heel,
            solved,
        });
        solved
    }
}

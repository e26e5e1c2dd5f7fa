//! One motion planned over its clip time: where the body is at each moment,
//! fitted to what the doodle carries (landing x, apex height, the pen's
//! timing), starting from where the last motion left the body.

use super::Carry;
use super::body::{Anatomy, Body, FootGoal};
use super::library::{Gait, Library, Upper};
use super::reach::ADAPT;
use super::swing::{LegAngles, Swing};
use doodle_character::{Bone, Joint, Pose, Posed, Side};
use doodle_curves::smoothstep as smooth;
use doodle_curves::{Curve, TimingCurve};
use doodle_segment::Motion;
use doodle_sketch::MotionKind;
use glam::Vec2;
use std::f32::consts::{PI, TAU};
use std::sync::OnceLock;

/// Where a motion leaves the body, for the next to start from.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct State {
    pub t: f32,
    pub pelvis: Vec2,
    pub turn: f32,
    pub upper: Upper,
    /// Each foot (near, far): planted, or in the air after pushing off.
    pub feet: [Foot; 2],
    /// The heel lift the last motion stood with.
    pub heel: f32,
    /// The foot that landed last: the next step swings the other.
    pub lead: Side,
}

/// Where a foot was left.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Foot {
    Planted {
        toe: Vec2,
        heel: f32,
    },
    /// In the air, the foot pitched by `pitch` (kept, so the next motion
    /// starts with the foot as this one left it).
    Air {
        ankle: Vec2,
        pitch: f32,
    },
}

impl Foot {
    pub fn ankle(&self, rig: &Anatomy) -> Vec2 {
        match *self {
            Foot::Planted { toe, heel } => rig.ankle_for(toe, heel),
            Foot::Air { ankle, .. } => ankle,
        }
    }

    /// As a goal: where it is.
    fn goal(&self) -> FootGoal {
        match *self {
            Foot::Planted { toe, heel } => FootGoal::Planted { toe, heel },
            Foot::Air { ankle, pitch } => FootGoal::Free { ankle, pitch },
        }
    }
}

/// The time a full crouch or landing absorb takes (less time, less dip).
const DIP_TIME: f32 = 0.12;

/// The part of a swing (after its pre-swing) over which the trunk's lean
/// that held the trailing hip in range while its foot was down unwinds:
/// about the swing's initial phase (a third of the swing in Perry
/// & Burnfield's phases), as a body comes up out of its stride while the
/// thigh comes forward. (At once, the trunk straightened 15° in one key on
/// `sketches/pause.ron`'s second step and the thigh, clamped forward with
/// it, snapped the knee 57°.)
const TOE_OFF_UNWIND: f32 = 0.3;

/// Seconds over which a long step's stance heel rises before push-off.
const HEEL_OFF: f32 = 0.15;

/// How much of the rig's deepest lowering a step may use before its stance
/// foot is released (the step becomes a run): none, so a step the legs
/// cannot reach standing becomes a run at once. (Lunging first kept more
/// walk steps in the hip and knee envelope, but the stance ankle then
/// dorsiflexed past its limit and the clamp pushed the toe through the
/// floor; see docs/motion.md.)
const LUNGE: f32 = 0.0;

/// The fewest seconds a released stance foot takes to lift off.
const RELEASE_LIFT: f32 = 0.1;

/// How high a released stance foot rises, in H: stepping forward it is
/// behind the body, where rising folds the heel toward the buttock (a
/// run's swing); stepping backward it is in front, where rising lifts the
/// thigh instead, so it rises about as high as a walk's swing foot (half
/// an arc of 0.12 H) and follows the pelvis back, keeping the hip inside
/// the walk's −20..70° (issue 14's envelope).
const RELEASE_RISE: f32 = 0.25;
const RELEASE_RISE_BACKWARD: f32 = 0.06;

/// How much of its distance in front of the pelvis a released foot of a
/// backward step takes back by the end of its lift (the leg swings back
/// under the body, toward the next step behind).
const RELEASE_GATHER: f32 = 0.5;

fn idx(side: Side) -> usize {
    match side {
        Side::Near => 0,
        Side::Far => 1,
    }
}

/// The heel lift, degrees, at which the stance foot of a long step pushes
/// off rather than rise further on its toe: short of the ankle's 50° of
/// plantarflexion (`assets/limits.ron`), as a push-off is.
const RELEASE_HEEL: f32 = 45.0;

/// The same for a step backward, degrees: there the stance foot is in
/// front of the body, its shank tilted forward over the toe by some 20°
/// more, which the ankle reads as plantarflexion too (45° of lift read
/// 68°, past the ankle's 50°).
const RELEASE_HEEL_BACKWARD: f32 = 20.0;

/// The least height a swinging toe keeps above the floor mid-swing, in H
/// (rising from 0 at lift-off and falling to 0 at contact): about 2 cm for
/// a body of 1.7 m, a little above walking's minimum toe clearance
/// (Winter 1991: 1–2 cm), so the toe never drags.
const TOE_CLEARANCE: f32 = 0.012;

/// The part of a step's progress in which the swinging foot, planted
/// when the step starts, rolls onto its toe before it leaves (pre-swing,
/// about a fifth of the swing in Perry & Burnfield's phases), and the
/// heel lift it leaves with, degrees: a toe-off's plantarflexion.
const PRE_SWING: f32 = 0.15;
const PRE_SWING_HEEL: f32 = 35.0;

/// The share of the pre-swing after which, over terrain, the body stops
/// adapting to the leg about to leave (see [`Plan::step`]).
const PRE_SWING_UNLOAD: f32 = 0.5;

/// The least time the pre-swing's heel rise takes, seconds: rising in one
/// key bent the knee 60° at once.
const PRE_SWING_TIME: f32 = 0.06;

/// The fastest a swinging knee bends and straightens, degrees a second:
/// about a sprint's (Mann & Hagy 1980 measure some 1,000–1,400°/s; `doodle
/// check` allows twice it between two keys).
const KNEE_RATE: f32 = 1350.0;

/// How far above the floor a swinging toe stays at the least, px: just
/// over what counts as on the ground (0.5 px).
const SWING_CLEARANCE: f32 = 0.6;

/// The part of a swing by which the foot is over its landing spot: it
/// then sets down without moving along (a foot still travelling as its toe
/// touches skates; walking backward lands toe first).
const SET_DOWN: f32 = 0.85;

/// Where the pelvis stands between the feet when a step lands, as a share
/// of the step from the trailing foot: a third, so the trailing hip
/// extends about half as far as the leading one flexes (Winter 1991: about
/// 10–15° of extension against 25–30° of flexion at double support).
const CONTACT_SHARE: f32 = 0.35;

/// The part of an airborne motion's crouch in which a foot that is not
/// beside the push-off foot gathers to it (steps there), before the push.
const GATHER: f32 = 0.6;

/// How high a planted foot lifts as it gathers, H: no higher than its
/// knee bends and straightens again in the gather's time at [`KNEE_RATE`]
/// ([`Plan::dip`]), as a quick step's swing is limited, but at least
/// [`GATHER_ARC_LEAST`]. (The trailing foot of a walk gathered to a jump
/// in 0.05 s, lifted 0.1 H, bent its knee 45–50° in a key: the first keys
/// of a jump after a walk, issue 14.) Lower, a gathering toe skidded 2.8 px
/// within half a pixel of the floor. A flip's crouch keeps the whole lift:
/// lower, a back flip's gathering knee stepped 35° in a key instead of 33°
/// (`sketches/mixed-facing-left.ron`).
const GATHER_ARC: f32 = 0.1;
const GATHER_ARC_LEAST: f32 = 0.03;

/// How much of its tuck a hop's free foot keeps when the hop lands.
const HOP_HOLD: f32 = 0.5;

/// Seconds over which a pause sets down a foot left in the air.
const PAUSE_SET_DOWN: f32 = 0.15;

/// The parts of a flip's flight in which the legs fold into the tuck and
/// after which they unfold for landing.
const FOLD: f32 = 0.15;
const UNFOLD: f32 = 0.8;

/// How far above the floor a flip's tucked feet stay, px: just over what
/// counts as on the ground (0.5 px).
const FLIP_CLEARANCE: f32 = 0.6;

/// How far a joint of a pose moved by d may lie from that joint posed at
/// the origin plus d, in f32::EPSILON times the pelvis's height plus twice
/// the furthest joint's from it ([`Plan::above_floor`]): each of the
/// additions along a chain of bones from the pelvis (fewer than
/// [`Bone::COUNT`]), and the move itself, rounds by half an ulp both ways,
/// and twice that again covers the rounding of the test that uses it.
const MOVED_ROUNDING: f32 = 2.0 * (Bone::COUNT + 1) as f32;

/// Seconds the arms and head of an airborne motion lag its pelvis: three
/// frames at 60 fps.
const LAG: f32 = 0.05;

/// The anticipation of a take-off, scaled by the drawn height: a crouch of
/// the library's depth for a rise of [`CROUCH_FOR`] H, deeper for a higher
/// one, shallower for a lower, within [`CROUCH_SCALE`].
const CROUCH_FOR: f32 = 0.6;
const CROUCH_SCALE: (f32, f32) = (0.6, 1.3);

/// Seconds at a motion's end over which its progress comes to rest at
/// the end (three frames at 60 fps).
const SETTLE: f32 = 0.05;

/// How long a new motion takes to blend from the last one's upper body.
const BLEND: f32 = 0.12;

/// A step ends no farther from the landing foot than this share of the
/// leg's reach at the lowered pelvis: the trailing knee keeps a little bend
/// (a leg at full reach locks the knee, and IK would jitter there).
const STEP_REACH: f32 = 0.9;

/// The square of how low the pelvis may sit in a long step, as a share of
/// its standing height over the ankle: √0.85 ≈ 92%, about the dip of a
/// walk's "down" position (Williams, *The Animator's Survival Kit*).
const STEP_DROP_SQ: f32 = 0.85;

/// How high a step drawn without height (a flat line) lifts its swinging
/// ankle, in H: a plain walk's lift, the least a drawn arc asks for.
const FLAT_STEP_LIFT: f32 = 0.15;

/// The share of the leg's full reach a released stance foot is held to, so
/// the foot it releases can still follow its lift (a target out of reach
/// would drag the toe).
const RELEASE_REACH: f32 = 0.98;

/// A stomp's foot arc `sin(π s^k)` with this `k < 1`: it peaks early and
/// comes down steeply, the stamp (a walk's arc is `k = 1`, symmetric).
const STOMP_ARC_SKEW: f32 = 0.6;

/// How far a released foot slides on toward the step over its lift, in H
/// per lift time squared (it starts at rest and gathers speed).
const RELEASE_SLIDE: f32 = 0.1;

/// A backward shuffle's (moonwalk's) heel lift at its peak, degrees: each
/// heel in turn, as the dance has it, well inside the ankle's 50° of
/// plantarflexion.
const MOONWALK_HEEL: f32 = 30.0;

/// A leap's trailing foot or a hop's free foot comes down this far behind
/// the landing one, in H: about half a foot's length.
const TRAILING_FOOT: f32 = 0.08;

/// A flip's tuck `smooth(sin(π w) · gain)`: above 1 the tuck is whole for
/// the middle of the flight (gain 1.6: from w ≈ 0.22 to 0.78), not only at
/// its top, so the body turns folded.
const TUCK_GAIN: f32 = 1.6;

/// Without a drawn loop centre, a flip turns about this share of its drawn
/// height (the middle of a loop sits a little above half its height, where
/// the pen's loop closes).
const LOOP_CENTRE_SHARE: f32 = 0.7;

/// The flight's share where the flip's path is bent through the loop's
/// centre is kept in this span, away from take-off and landing, so both
/// stay gentle.
const FLIP_CENTRE_SPAN: (f32, f32) = (0.3, 0.7);

/// How far a swinging toe looks ahead for a rise in the surface it must
/// clear, in H, and how steeply it rises toward it (a rise of 1 px per px
/// of approach, 45°): a step up onto a tread lifts the foot over its edge
/// before it gets there, the knee lifted (issue 17: "knee lifted going
/// up"), rather than in the key where the tread starts under it.
const RISER_LOOKAHEAD: f32 = 0.3;
const RISER_APPROACH: f32 = 1.0;
const RISER_SAMPLES: usize = 15;

/// A step whose surface rises this far above its chord, in H, has a riser
/// to clear ([`Plan::over_a_rise`]).
const RISE_BUMP: f32 = 0.02;

/// Degrees past the ankle's kept dorsiflexion at which a stance foot over
/// terrain pushes off ([`Plan::find_release`]): more than the plant's
/// corrections leave of a foot they can hold (it reads at the limit, not
/// past it; released at once there, a stance foot that a jump had just
/// set down on a ramp straightened its knee 70° in a key).
const RELEASE_DORSIFLEXION: f32 = 2.0;

/// A step landing this much lower than it leaves, in H, comes down
/// ([`Plan::descends`]): more than a hand's waver over level ground.
const DESCENT: f32 = 0.01;

/// A fall leaves its take-off surface where the surface under the ankle
/// drops more than this below it, in H: more than a walkable step down
/// (terrain.md: 0.2 H), so a fall over a stair's tread does not count it.
const FALL_EDGE: f32 = 0.1;

/// The latest share of a fall's flight at which it leaves the edge: a
/// fall drawn from right at its landing still drops over some flight.
const FALL_EDGE_LATEST: f32 = 0.8;

/// One motion, planned.
pub struct Plan<'a> {
    rig: &'a Anatomy,
    gait: &'a Gait,
    motion: &'a Motion,
    start: State,
    /// Clip times.
    pub t0: f32,
    pub t1: f32,
    /// The pen's progress over the motion, from its own timing.
    timing: Option<TimingCurve>,
    /// Ankle x where the motion lands (the doodle's x1).
    x1: f32,
    /// Travel direction, +1 or −1.
    dir: f32,
    /// The take-off and landing surfaces' y (terrain.md: the motion's y0
    /// and y1; the ground line on a sketch without terrain, or where the
    /// reader gave none, the level under the stance foot and the level at
    /// x1 from it).
    y0: f32,
    y1: f32,
    swing: Side,
    /// Pelvis x at the end of a step.
    pelvis_end: f32,
    /// For a long step: when the stance foot can no longer reach the
    /// ground and pushes off (the step becomes a run), as u.
    release: f32,
    /// A step's heel lift at touchdown, as the planted leg will stand on
    /// it (more than asked where the leg cannot reach or the ankle would
    /// dorsiflex past its limit): the swinging foot arrives so pitched.
    land_lift: Option<f32>,
    /// The heel lift a step's trailing foot stands on as its toe leaves
    /// the ground (more than the pre-swing asked where the leg could only
    /// reach it on a higher heel), once prepared: its flight leaves from
    /// there.
    off_lift: Option<f32>,
    /// The step's swing in joint space, once prepared ([`Plan::prepare`]).
    swing_path: Option<Swing>,
    /// Where the last motion left the body, faded out at the start.
    pub carry: Carry,
    /// How much further than asked the trunk leaned for a step's swinging
    /// foot as it left the ground (see `Body::leaving`), once prepared.
    toe_off: Option<f32>,
    /// An airborne motion's feet as they push off (near, far): the ankle
    /// and the heel lift the planted leg stood on at the end of the crouch
    /// (raised by [`Anatomy::plant`] where the leg could not reach the flat
    /// foot), once prepared. The flight leaves from there, so the foot does
    /// not drop flat in the first key of the flight.
    takeoff: [Option<(Vec2, f32)>; 2],
    /// An airborne motion's foot left in the air by the last motion that
    /// gathers to its push-off spot in the crouch, in joint space (near,
    /// far), once prepared.
    gather: [Option<Swing>; 2],
    /// A flip's centres of mass relative to the pelvis at the flight's
    /// ends ([`Plan::com_path`]), and its tuck placed and posed at the
    /// fold's end and at the unfold's start ([`Plan::flip`]): the same at
    /// every key of the flip, so worked out once, when first asked (each
    /// is a pose and its forward kinematics).
    flip_ends: OnceLock<[Vec2; 2]>,
    flip_tucks: OnceLock<[(Body, Posed); 2]>,
}

impl<'a> Plan<'a> {
    /// `t0`, `t1`: the motion's clip times.
    pub fn new(rig: &'a Anatomy, motion: &'a Motion, start: State, t0: f32, t1: f32) -> Plan<'a> {
        let gait = Library::builtin().gait(motion.kind);
        let timing = TimingCurve::from_samples(
            &motion
                .progress
                .iter()
                .map(|&(t, s)| (t, s as f64))
                .collect::<Vec<_>>(),
            2,
        )
        .ok();
        let x1 = motion.x1;
        let from_x = start.pelvis.x - rig.pelvis_over_ankle.x;
        let dir = if (x1 - from_x).abs() > 1e-3 {
            (x1 - from_x).signum()
        } else {
            rig.fwd
        };
        let swing = start.lead.other();
        // A step ends with the pelvis between the feet, but never farther
        // from the landing foot than the leg reaches.
        let stance_ankle = start.feet[idx(start.lead)].ankle(rig).x;
        let mid = stance_ankle + CONTACT_SHARE * (x1 - stance_ankle);
        let reach = STEP_REACH
            * ((rig.thigh + rig.shin).powi(2) - (rig.stand - rig.ankle_h).powi(2) * STEP_DROP_SQ)
                .max(0.0)
                .sqrt();
        let off = (mid - x1).clamp(-reach, reach);
        let (y0, y1) = if rig.surface.is_none() {
            (rig.ground, rig.ground)
        } else {
            // The take-off is where the stance foot stands, not the
            // reader's y0 under the pen's touch-down: the two part where a
            // motion did not take the body where the pen went (a stomp in
            // place read at a platform's edge left the body on it, and
            // the fall after it, its y0 on the floor below, dropped the
            // body through the platform).
            let foot = start.feet[idx(start.lead)];
            let ankle = foot.ankle(rig);
            let stance = match foot {
                Foot::Planted { toe, .. } => rig.level(ankle.x, toe.y + rig.toe_h),
                Foot::Air { .. } => rig.level(ankle.x, ankle.y + rig.ankle_h),
            };
            let y0 = stance;
            // (A motion in place lands where it took off, whatever the
            // pen's landing: a stomp in place read at a platform's edge
            // with its landing on the floor below set its feet on both.)
            let in_place = matches!(
                motion.kind,
                MotionKind::StompInPlace | MotionKind::JumpInPlace | MotionKind::Pause
            );
            let y1 = match motion.y1 {
                _ if in_place => y0,
                Some(y1) => y1,
                None => rig.level(x1, y0),
            };
            (y0, y1)
        };
        let mut plan = Plan {
            rig,
            gait,
            motion,
            start,
            t0,
            t1: t1.max(t0 + 1e-3),
            timing,
            x1,
            dir,
            y0,
            y1,
            swing,
            pelvis_end: x1 + off + rig.pelvis_over_ankle.x,
            release: f32::INFINITY,
            land_lift: None,
            off_lift: None,
            swing_path: None,
            carry: Carry::default(),
            toe_off: None,
            takeoff: [None; 2],
            gather: [None; 2],
            flip_ends: OnceLock::new(),
            flip_tucks: OnceLock::new(),
        };
        plan.release = plan.find_release();
        plan
    }

    /// What a step works out from its own poses, once its carry is set:
    /// the heel lift it lands on, then its swing from the leg it leaves
    /// the ground with to the leg it sets down with.
    pub fn prepare(&mut self) {
        use MotionKind::*;
        if self.motion.kind.leaves_the_ground() {
            self.prepare_takeoff();
            return;
        }
        if !matches!(self.motion.kind, Walk | Tiptoe | Stomp | StompInPlace) {
            return;
        }
        // Twice: the toe is placed for the lift (see `step`), which moves
        // it a little.
        for _ in 0..2 {
            self.land_lift = self.rig.planted_lift(&self.body(self.t1), self.swing);
        }
        let preswing = matches!(self.start.feet[idx(self.swing)], Foot::Planted { .. });
        let s_off = if preswing { PRE_SWING } else { 0.0 };
        if preswing {
            // Just before the toe leaves: how much further than asked the
            // trunk leaned to keep that leg within its range.
            let t = self.t0 + (self.u_at(s_off) - 1e-4).clamp(0.0, 1.0) * (self.t1 - self.t0);
            let body = self.body(t);
            // Over terrain, and the heel the planted leg stands on then:
            // the foot's flight leaves from it. (From the heel the
            // pre-swing asked, a trailing foot on a ramp that the leg
            // reached only on a higher heel left from an ankle 20 px out
            // of reach; the leg hung straight behind the body until the
            // path came within reach and then bent its knee 55° in a key,
            // `sketches/ramp.ron`. Kept to terrain: on the ground line it
            // moved no spike, and the flat clips stay as they were.)
            if self.rig.surface.is_some() {
                self.off_lift = self.rig.planted_lift(&body, self.swing);
            }
            let asked = self.rig.lean_within(body.upper.lean);
            self.toe_off = Some(self.rig.adapt(&body, asked).1 - asked);
        }
        // Walking backward keeps the foot path (`step`'s `free_at`): the
        // normative swing is a forward one, and a backward leg's straight
        // knee lerped behind the body scrapes its toe, which only a knee
        // snapped up by tens of degrees in a key would clear.
        if self.dir * self.rig.fwd < 0.0 || self.over_a_rise() || self.descends() {
            return;
        }
        let leg_at = |u: f32| {
            let body = self.body(self.t0 + u.clamp(0.0, 1.0) * (self.t1 - self.t0));
            LegAngles::of(self.rig, &self.rig.pose(&body), body.turn, self.swing)
        };
        // Just inside the pre-swing and the set-down, whose legs are solved
        // by IK.
        let eps = 1e-4;
        let from = if preswing {
            leg_at(self.u_at(s_off) - eps)
        } else {
            leg_at(0.0)
        };
        let to = leg_at(self.u_at(s_off + SET_DOWN * (1.0 - s_off)) + eps);
        let knee_peak = self.rig.knee_for_lift(self.swing_lift(s_off));
        self.swing_path = Some(Swing {
            from,
            to,
            knee_peak,
        });
    }

    /// Whether a step's surface rises above the straight line from where
    /// its swinging foot leaves to where it lands (a riser, up or down a
    /// stair): the swing in joint space does not see the tread it must
    /// clear, so such a step keeps the foot path, whose toe clears the
    /// surface ahead ([`Plan::swing_floor`]). Never on the ground line.
    fn over_a_rise(&self) -> bool {
        if self.rig.surface.is_none() {
            return false;
        }
        let from = self.start_ankle(self.swing).x;
        let top = self.y0.min(self.y1);
        let (l0, l1) = (self.rig.level(from, top), self.rig.level(self.x1, top));
        (0..=RISER_SAMPLES).any(|k| {
            let w = k as f32 / RISER_SAMPLES as f32;
            let x = from + (self.x1 - from) * w;
            l0 + (l1 - l0) * w - self.rig.level(x, top) > RISE_BUMP * self.rig.h
        })
    }

    /// Whether a step comes down to a lower surface (never on the ground
    /// line): it keeps the foot path too, as walking backward does. (The
    /// joint-space swing's set-down down a 20° ramp reached past its
    /// spot and the toe came back 30 px in a key: 9.5 px of skate.)
    fn descends(&self) -> bool {
        self.rig.surface.is_some() && self.y1 > self.y0 + DESCENT * self.rig.h
    }

    /// The floor a swinging toe at x clears on terrain: the surface under
    /// it, or a rise in the surface ahead of it, approached at
    /// [`RISER_APPROACH`] (see [`RISER_LOOKAHEAD`]); the ground line
    /// without terrain.
    fn swing_floor(&self, x: f32) -> f32 {
        let rig = self.rig;
        if rig.surface.is_none() {
            return rig.ground;
        }
        let top = self.y0.min(self.y1);
        let ahead = RISER_LOOKAHEAD * rig.h;
        (0..=RISER_SAMPLES)
            .map(|k| {
                let d = ahead * k as f32 / RISER_SAMPLES as f32;
                rig.level(x + self.dir * d, top) + RISER_APPROACH * d
            })
            .fold(f32::INFINITY, f32::min)
    }

    /// Where each pushing-off foot of an airborne motion leaves the ground
    /// (see [`Plan::takeoff`]): the last moment of the crouch, as the pose
    /// solves its planted legs.
    fn prepare_takeoff(&mut self) {
        let a = self.gait.takeoff;
        let duration = self.t1 - self.t0;
        for &side in self.flight_feet().0 {
            let (from, to) = (self.start_ankle(side), self.pushoff(side));
            if !matches!(self.start.feet[idx(side)], Foot::Air { .. }) || from.distance(to) <= 0.5 {
                continue;
            }
            let leg_at = |t: f32| {
                let body = self.body(t);
                LegAngles::of(self.rig, &self.rig.pose(&body), body.turn, side)
            };
            let down = self.t0 + (GATHER * a * duration + 1e-4).min(duration);
            self.gather[idx(side)] = Some(Swing {
                from: leg_at(self.t0),
                to: leg_at(down),
                // (No knee bump: the foot is already up, it only comes
                // down to its spot.)
                knee_peak: 0.0,
            });
        }
        let t = self.t0 + (a - 1e-4).max(0.0) * (self.t1 - self.t0);
        let body = self.body(t);
        for &side in self.flight_feet().0 {
            if let FootGoal::Planted { toe, .. } = body.feet[idx(side)]
                && let Some(lift) = self.rig.planted_lift(&body, side)
            {
                // (The pitch on screen: the lift plus the slope's.)
                self.takeoff[idx(side)] =
                    Some((self.rig.ankle_for(toe, lift), self.rig.pitch_of(toe, lift)));
            }
        }
    }

    /// A pushing-off foot's ankle and heel lift as it leaves the ground.
    fn leaves(&self, side: Side) -> (Vec2, f32) {
        self.takeoff[idx(side)].unwrap_or((self.pushoff(side), 0.0))
    }

    /// The u at which the motion's progress reaches `s`.
    fn u_at(&self, s: f32) -> f32 {
        super::search::least(0.0, 1.0, 20, |u| self.progress(u) >= s)
    }

    /// How high a step's swinging ankle rises under the hip, px.
    fn swing_lift(&self, s_off: f32) -> f32 {
        let rig = self.rig;
        // The toe rises with the drawn height, at most to the knee's peak.
        let drawn = if self.motion.height > 0.0 {
            self.motion.height
        } else {
            FLAT_STEP_LIFT * rig.h
        };
        // (A step drawn in less than DIP_TIME lifts its foot less: a knee
        // cannot rise and stamp in a few hundredths of a second.)
        // At most what bends the knee to the kind's `knee_peak` with the
        // foot under the hip: a higher arc marches (hip and knee up in
        // front), never past that. A quick step bends its knee less: no
        // further than it can bend and straighten again in the swing's
        // time at KNEE_RATE.
        let swing_time = (self.t1 - self.t0) * (1.0 - s_off);
        let knee_peak = self
            .gait
            .knee_peak
            .min(KNEE_RATE.to_radians() * swing_time / PI);
        (self.gait.lift * drawn * self.within(1.0))
            .min(rig.lift_for_knee(knee_peak))
            .max(0.0)
    }

    /// The first moment of a step at which the stance foot, heel raised as
    /// far as it goes, is out of the leg's reach.
    fn find_release(&self) -> f32 {
        use MotionKind::*;
        if !matches!(self.motion.kind, Walk | Tiptoe | Stomp) {
            return f32::INFINITY;
        }
        let Foot::Planted { toe, .. } = self.start.feet[idx(self.start.lead)] else {
            return 0.0;
        };
        let ankle = self.rig.ankle_for(toe, self.release_heel());
        // A little short of full reach, so the foot it releases can still
        // follow its lift (a target out of reach would drag the toe).
        let reach = (self.rig.thigh + self.rig.shin) * RELEASE_REACH;
        let ankle_max = self.rig.limits.kept(super::limits::Measure::Ankle).max;
        let ankle_min = self.rig.limits.kept(super::limits::Measure::Ankle).min;
        (0..=100)
            .map(|i| i as f32 / 100.0)
            .find(|&u| {
                let t = self.t0 + u * (self.t1 - self.t0);
                // The body lunges before it runs: the pelvis may lower
                // as far as the rig's adaptation goes.
                let lunge = Vec2::new(0.0, LUNGE * ADAPT.drop * (self.rig.thigh + self.rig.shin));
                let hip = self.pelvis_at(u, t) + self.rig.hip + lunge;
                // Or reached only on a toe pointed past the ankle's range
                // (walking backward, raising the heel moves the ankle away
                // from the hip).
                let (leg, lift) = self.rig.plant(self.start.lead, hip, toe, self.gait.heel);
                let read = self.rig.ankle_reading(
                    self.start.lead,
                    leg.ankle - leg.knee,
                    self.rig.pitch_of(toe, lift),
                );
                // Coming down over terrain, or only on a heel raised past
                // what the ankle's dorsiflexion allows: the trailing foot
                // of a step down a slope, above the body as it lowers onto
                // the landing, pushes off rather than fold its knee to 100°
                // and dorsiflex 13° past its limit (a 20° ramp).
                let dorsiflexed =
                    self.descends() && read < ankle_min - RELEASE_DORSIFLEXION.to_radians();
                hip.distance(ankle) > reach || read > ankle_max || dorsiflexed
            })
            .unwrap_or(f32::INFINITY)
    }

    /// The pelvis of a step at u.
    fn pelvis_at(&self, u: f32, t: f32) -> Vec2 {
        self.pelvis_for(self.progress(u), self.upper(u, t).bob)
    }

    /// The pelvis of a step at progress s, the upper body's bob `bob`
    /// (for a key that has worked both out already).
    fn pelvis_for(&self, s: f32, bob: f32) -> Vec2 {
        let x = if self.motion.kind == MotionKind::StompInPlace {
            self.start.pelvis.x
        } else {
            self.start.pelvis.x + (self.pelvis_end - self.start.pelvis.x) * s
        };
        // Over terrain the pelvis keeps its height above the stance foot's
        // surface, handed on to the landing foot's over the step
        // (terrain.md), so the body climbs and descends with the ground;
        // the ground line's y without terrain. (Above the surface under
        // the pelvis instead, the stance leg of a step up a 20° ramp,
        // ahead of the pelvis and higher, folded its knee to 90° to keep
        // the ankle within its dorsiflexion.)
        // (Coming down, by the set-down: the landing leg reaches its spot
        // below as on level ground, where the pelvis stands over the
        // landing's level by then; later, down a 20° ramp the straight
        // leg reached 9 px short on its toe, the ankle 5° past its
        // plantarflexion.)
        let handed = if self.descends() {
            (s / SET_DOWN).min(1.0)
        } else {
            s
        };
        let base = self.y0 + (self.y1 - self.y0) * handed;
        Vec2::new(x, base - self.rig.stand + bob * self.rig.h)
    }

    /// The motion's progress at clip time t: the pen's own where it has one.
    fn progress(&self, u: f32) -> f32 {
        let s = match &self.timing {
            Some(tc) => tc.sample(u as f64) as f32,
            None => smooth(u),
        };
        let s = if s.is_finite() {
            s.clamp(0.0, 1.0)
        } else {
            smooth(u)
        };
        // Settled in the last SETTLE seconds: a pen still moving fast as
        // it ends would leave the body a frame short of where it lands.
        let e = (SETTLE / (self.t1 - self.t0)).min(0.5);
        s + (1.0 - s) * smooth((u - 1.0 + e) / e)
    }

    /// The kind's upper body at u, before the blend from the last motion.
    fn own_upper(&self, u: f32) -> Upper {
        let mut own = self.gait.at(u);
        if self.motion.kind.leaves_the_ground() {
            // Follow-through and overlapping action (Thomas & Johnston,
            // The Illusion of Life): the arms and head arrive a few frames
            // after the pelvis.
            // (Caught up by the end: the next motion may swing the arms
            // against each other, which flips one arm's sign.)
            let lag = LAG / (self.t1 - self.t0);
            let lagged = self.gait.at(u - lag * smooth((1.0 - u) / lag));
            own.swing = lagged.swing;
            own.elbow = lagged.elbow;
            own.neck = lagged.neck;
        }
        own
    }

    /// The upper body at u, blended in from where the last motion left it.
    fn upper(&self, u: f32, t: f32) -> Upper {
        let own = self.own_upper(u);
        let blend = smooth((t - self.t0) / BLEND);
        self.start.upper.lerp(own, blend)
    }

    /// The standing pelvis's y at take-off (the ground line's without
    /// terrain).
    fn stand_y(&self) -> f32 {
        let x = self.pushoff(self.flight_feet().0[0]).x;
        self.rig.level(x, self.y0) - self.rig.stand
    }

    /// The body at clip time t, carried from where the last motion left it.
    pub fn body(&self, t: f32) -> Body {
        self.carry.apply(self.body_raw(t), t - self.t0)
    }

    /// The pose at clip time t: [`Anatomy::pose`] of [`Plan::body`], or
    /// the pose the plan already made of that body (a flip's tucked
    /// flight, once the carry has faded).
    pub fn pose(&self, t: f32) -> Pose {
        let since = t - self.t0;
        match self.body_posed(t) {
            (_, Some(pose)) if self.carry.faded(since) => pose,
            (body, _) => self.rig.pose(&self.carry.apply(body, since)),
        }
    }

    /// The body at clip time t as this motion plans it.
    pub fn body_raw(&self, t: f32) -> Body {
        self.body_posed(t).0
    }

    /// [`Plan::body_raw`], and its pose where working it out posed it.
    fn body_posed(&self, t: f32) -> (Body, Option<Pose>) {
        let u = ((t - self.t0) / (self.t1 - self.t0)).clamp(0.0, 1.0);
        use MotionKind::*;
        let body = match self.motion.kind {
            Walk | Tiptoe | Stomp | StompInPlace => self.step(u, t),
            Shuffle => self.shuffle(u, t),
            Pause => self.hold(t),
            Hop | Jump | Leap | JumpInPlace | Fall => self.flight(u, t),
            FrontFlip | BackFlip => return self.flip(u, t),
        };
        (body, None)
    }

    /// The state the motion ends in.
    pub fn end(&self) -> State {
        let b = self.body(self.t1);
        let heel = self.gait.heel;
        let feet = b.feet.map(|f| match f {
            FootGoal::Planted { toe, heel } => Foot::Planted { toe, heel },
            FootGoal::Free { ankle, pitch } => Foot::Air { ankle, pitch },
            FootGoal::Tucked { .. } | FootGoal::Swung { .. } => Foot::Planted {
                toe: self
                    .rig
                    .toe_on(self.x1, heel, self.rig.level(self.x1, self.y1)),
                heel,
            },
        });
        let lead = match self.motion.kind {
            MotionKind::Walk
            | MotionKind::Tiptoe
            | MotionKind::Stomp
            | MotionKind::StompInPlace
            | MotionKind::Leap => self.swing,
            _ => self.start.lead,
        };
        State {
            t: self.t1,
            pelvis: b.pelvis,
            turn: b.turn,
            upper: b.upper,
            feet,
            heel,
            lead,
        }
    }

    /// The heel lift at t: from the last motion's to this one's.
    fn heel(&self, t: f32) -> f32 {
        let blend = smooth((t - self.t0) / (2.0 * BLEND));
        self.start.heel + (self.gait.heel - self.start.heel) * blend
    }

    /// The body not turning (all but a flip's flight).
    fn upright(&self, pelvis: Vec2, upper: Upper, feet: [FootGoal; 2]) -> Body {
        Body {
            pelvis,
            turn: self.start.turn,
            upper,
            swing: self.swing,
            feet,
            split: None,
            together: self.motion.kind.leaves_the_ground(),
            sit: self.motion.kind.leaves_the_ground(),
            landing: None,
            leaving: None,
            shift: Vec2::ZERO,
        }
    }

    /// A foot as it started (a planted one's heel following the blend).
    fn planted(&self, side: Side, t: f32) -> FootGoal {
        match self.start.feet[idx(side)] {
            // From the heel it stood on, to this motion's.
            Foot::Planted { toe, heel } => {
                let blend = smooth((t - self.t0) / (2.0 * BLEND));
                FootGoal::Planted {
                    toe,
                    heel: heel + (self.gait.heel - heel) * blend,
                }
            }
            air => air.goal(),
        }
    }

    /// How a foot was pitched when the motion started: a planted foot by
    /// its heel lift, a foot in the air as it was left.
    fn start_pitch(&self, side: Side) -> f32 {
        match self.start.feet[idx(side)] {
            Foot::Planted { heel, .. } => heel,
            Foot::Air { pitch, .. } => pitch,
        }
    }

    fn start_ankle(&self, side: Side) -> Vec2 {
        self.start.feet[idx(side)].ankle(self.rig)
    }

    /// Standing as the last motion left the body; a foot left in the air
    /// comes down over [`PAUSE_SET_DOWN`] seconds.
    fn hold(&self, t: f32) -> Body {
        let k = smooth((t - self.t0) / PAUSE_SET_DOWN);
        let feet = self.start.feet.map(|f| match f {
            Foot::Air { ankle, pitch } if k < 1.0 => {
                let level = self.rig.level(ankle.x, self.y0);
                let ground = Vec2::new(ankle.x, level - self.rig.ankle_h);
                FootGoal::Free {
                    ankle: ankle.lerp(ground, k),
                    pitch: pitch * (1.0 - k),
                }
            }
            Foot::Air { ankle, .. } => FootGoal::Planted {
                toe: self
                    .rig
                    .toe_on(ankle.x, 0.0, self.rig.level(ankle.x, self.y0)),
                heel: 0.0,
            },
            planted => planted.goal(),
        });
        self.upright(self.start.pelvis, self.start.upper, feet)
    }

    /// A step on the ground: the stance foot stays planted, the swing foot
    /// travels to the landing x with its toe lifted, the pelvis follows the
    /// pen's progress.
    fn step(&self, u: f32, t: f32) -> Body {
        let rig = self.rig;
        let s = self.progress(u);
        let upper = self.upper(u, t);
        let kind = self.motion.kind;
        let in_place = kind == MotionKind::StompInPlace;
        let pelvis = self.pelvis_for(s, upper.bob);
        // The swing foot: from where it was to the landing. A planted one
        // first rolls onto its toe (pre-swing: the toe stays put while the
        // heel rises), then leaves pitched as it rolled.
        let heel = self.heel(t);
        let preswing = match self.start.feet[idx(self.swing)] {
            Foot::Planted { toe, heel: h0 } => Some((toe, h0)),
            Foot::Air { .. } => None,
        };
        let (s_off, toe_off_pitch) = match preswing {
            Some((_, h0)) => {
                // (Less in a quick step: the heel rises no faster than
                // PRE_SWING_HEEL in PRE_SWING_TIME.)
                let quick = (PRE_SWING * (self.t1 - self.t0) / PRE_SWING_TIME).min(1.0);
                (PRE_SWING, h0.max(PRE_SWING_HEEL.to_radians() * quick))
            }
            None => (0.0, self.start_pitch(self.swing)),
        };
        if let Some((toe, h0)) = preswing
            && s < s_off
        {
            let k = smooth(s / s_off);
            let mut feet = [self.planted(Side::Near, t), self.planted(Side::Far, t)];
            feet[idx(self.swing)] = FootGoal::Planted {
                toe,
                heel: h0 + (toe_off_pitch - h0) * k,
            };
            let body = self.stance(u, t, pelvis, upper, feet);
            if self.rig.surface.is_none() {
                return body;
            }
            // Over terrain the body stops adapting to the trailing leg
            // over the pre-swing's end, as it starts to as a foot sets
            // down (`Body::landing`): held to the end, a trailing leg just
            // out of reach on its toe lowered the pelvis 15 px in the last
            // key before the toe left (stairs 0.15 H high).
            let w = smooth((s / s_off - PRE_SWING_UNLOAD) / (1.0 - PRE_SWING_UNLOAD));
            return Body {
                landing: Some((self.swing, 1.0 - w)),
                ..body
            };
        }
        // (From the heel the planted leg stood on as the toe left.)
        let toe_off_pitch = self
            .off_lift
            .map_or(toe_off_pitch, |l| l.max(toe_off_pitch));
        let from = match preswing {
            Some((toe, _)) => rig.ankle_for(toe, toe_off_pitch),
            None => self.start_ankle(self.swing),
        };
        // (Its pitch on screen: over terrain the lift plus the slope's.)
        let from_pitch = match preswing {
            Some((toe, _)) => rig.pitch_of(toe, toe_off_pitch),
            None => toe_off_pitch,
        };
        // The swing's own progress, after the pre-swing.
        let s = ((s - s_off) / (1.0 - s_off)).clamp(0.0, 1.0);
        let to_x = if in_place { from.x } else { self.x1 };
        // The toe rises with the drawn height, at most to the knee; a stomp
        // lifts high early and strikes down late.
        let lift = self.swing_lift(s_off);
        let stomping = matches!(kind, MotionKind::Stomp | MotionKind::StompInPlace);
        // Where it lands: the heel as the planted leg will stand on it, the
        // toe where that puts the ankle at x1 (a toe-first landing's ankle
        // stands behind its toe, not over the drawn spot).
        // (The kind's own heel, not the one blending in from the last
        // motion, so the spot does not move as it blends.)
        let land_lift = self.land_lift.unwrap_or(self.gait.heel).max(self.gait.heel);
        let land_toe = rig.toe_on(to_x, land_lift, rig.level(to_x, self.y1));
        let land = rig.ankle_for(land_toe, land_lift);
        let land_pitch = rig.pitch_of(land_toe, land_lift);
        // The foot in the air at swing progress s: its ankle and pitch.
        let free_at = |s: f32| {
            let arc = if stomping {
                (PI * s.clamp(0.0, 1.0).powf(STOMP_ARC_SKEW)).sin()
            } else {
                (PI * s).sin()
            };
            let x = from.x + (land.x - from.x) * smooth((s / SET_DOWN).min(1.0));
            // Down to the ground at the end (on its toe, for a raised
            // heel): its height blends from where it took off to where it
            // lands.
            let base_y = from.y + (land.y - from.y) * smooth(s);
            // The toe clears the floor from the moment it leaves (a foot
            // pitched toe-down would drag its toe along otherwise).
            // (Pitched for landing by the set-down, so its toe is then
            // over its spot too.)
            let pitch = from_pitch + (land_pitch - from_pitch) * smooth((s / SET_DOWN).min(1.0));
            let mut ankle = Vec2::new(x, base_y - lift * arc);
            let toe_y = ankle.y + doodle_character::turn(rig.foot, -rig.fwd * pitch).y;
            let floor = self
                .swing_floor(ankle.x + doodle_character::turn(rig.foot, -rig.fwd * pitch).x)
                - TOE_CLEARANCE * rig.h * (PI * s).sin();
            ankle.y -= (toe_y - floor).max(0.0);
            (ankle, pitch)
        };
        let swing_goal = if s >= 1.0 {
            FootGoal::Planted {
                toe: land_toe,
                heel,
            }
        } else if s >= SET_DOWN {
            // Setting down: led by the toe, solved as a planted leg is (its
            // heel rising where the leg cannot reach or the ankle would
            // dorsiflex past its limit), so it touches down in the very
            // pose it then stands in, and the body adapts to the landing
            // leg before it lands instead of in one key.
            let (ankle, pitch) = free_at(SET_DOWN);
            let toe = ankle + doodle_character::turn(rig.foot, -rig.fwd * pitch);
            let k = (s - SET_DOWN) / (1.0 - SET_DOWN);
            // (The toe over its spot by half way, then straight down.)
            let (kx, ky) = (smooth(2.0 * k), smooth(k));
            let at = Vec2::new(
                toe.x + (land_toe.x - toe.x) * kx,
                toe.y + (land_toe.y - toe.y) * ky,
            );
            // (A planted heel counts from the slope under its toe.)
            let pitch = pitch - rig.slope_pitch(at);
            FootGoal::Planted {
                toe: at,
                heel: pitch + (land_lift - pitch) * ky,
            }
        } else if let Some(swing) = &self.swing_path {
            let clear = SWING_CLEARANCE + TOE_CLEARANCE * rig.h * (PI * s).sin();
            swing.at(s / SET_DOWN, clear)
        } else {
            let (ankle, pitch) = free_at(s);
            FootGoal::Free { ankle, pitch }
        };
        let mut feet = [self.planted(Side::Near, t), self.planted(Side::Far, t)];
        feet[idx(self.swing)] = swing_goal;
        let landing = (SET_DOWN..1.0)
            .contains(&s)
            .then(|| (self.swing, smooth((s - SET_DOWN) / (1.0 - SET_DOWN))));
        // A foot that rolled off its toe leaves the body's adaptation to it
        // behind gradually (see `Body::leaving`).
        let leaving = self
            .toe_off
            .filter(|_| s < TOE_OFF_UNWIND)
            .map(|lean| (lean, 1.0 - smooth(s / TOE_OFF_UNWIND)));
        Body {
            landing,
            leaving,
            ..self.stance(u, t, pelvis, upper, feet)
        }
    }

    /// The heel lift a step's stance foot pushes off with, radians.
    fn release_heel(&self) -> f32 {
        if self.dir * self.rig.fwd < 0.0 {
            RELEASE_HEEL_BACKWARD.to_radians()
        } else {
            RELEASE_HEEL.to_radians()
        }
    }

    /// A step's stance foot: planted, its heel rising before a long step's
    /// push-off, then released (the step becomes a run).
    fn stance(&self, u: f32, _t: f32, pelvis: Vec2, upper: Upper, mut feet: [FootGoal; 2]) -> Body {
        let rig = self.rig;
        if self.release.is_finite() && u < self.release {
            // Heel-off: before a long step's stance foot pushes off, its heel
            // rises to the push-off's over HEEL_OFF seconds, so the release
            // starts from where the foot already is.
            let ramp = (HEEL_OFF / (self.t1 - self.t0)).min(self.release).max(1e-3);
            let k = smooth(((u - (self.release - ramp)) / ramp).clamp(0.0, 1.0));
            if let FootGoal::Planted { heel, .. } = &mut feet[idx(self.start.lead)] {
                *heel = heel.max(self.release_heel() * k);
            }
        }
        if u >= self.release {
            // A long step: the stance foot pushes off and lifts.
            let stance = self.start.lead;
            let heel = self.release_heel();
            let ankle = match self.start.feet[idx(stance)] {
                Foot::Planted { toe, .. } => rig.ankle_for(toe, heel),
                Foot::Air { ankle, .. } => ankle,
            };
            // Straight up off the toe first, then after the body. The lift
            // takes what is left of the step but never less than
            // RELEASE_LIFT seconds: a release near the step's end must not
            // snap the foot up between two keys.
            let duration = self.t1 - self.t0;
            let lift_time = ((1.0 - self.release) * duration).max(RELEASE_LIFT);
            let since = (u - self.release) * duration / lift_time;
            // (Eased out: the toe leaves at once, then slows.)
            let v = since.min(1.0);
            let backward = self.dir * rig.fwd < 0.0;
            let rise = if backward {
                RELEASE_RISE_BACKWARD
            } else {
                RELEASE_RISE
            };
            let up = rise * rig.h * v * (2.0 - v);
            let along = if backward {
                // With the pelvis from where it was at the release, and
                // drawn back toward under it.
                let t = self.t0 + self.release * duration;
                let at_release = self.pelvis_at(self.release, t).x;
                let gather = at_release - rig.pelvis_over_ankle.x - ankle.x;
                (pelvis.x - at_release + gather * RELEASE_GATHER) * smooth(v)
            } else {
                self.dir * RELEASE_SLIDE * rig.h * since * since
            };
            // Stepping backward the foot levels as it leaves, its heel
            // coming down about the toe, rather than the leg folding up
            // under a foot left on its toe in front of the body.
            let (ankle, pitch) = match self.start.feet[idx(stance)] {
                Foot::Planted { toe, .. } if backward => {
                    let pitch = heel * (1.0 - smooth(v));
                    (rig.ankle_for(toe, pitch), rig.pitch_of(toe, pitch))
                }
                Foot::Planted { toe, .. } => (ankle, rig.pitch_of(toe, heel)),
                _ => (ankle, heel),
            };
            feet[idx(stance)] = FootGoal::Free {
                ankle: ankle + Vec2::new(along, -up),
                pitch,
            };
        }
        self.upright(pelvis, upper, feet)
    }

    /// Both feet slide along the ground with the pelvis (backward: the
    /// moonwalk, its heels lifting in turn).
    fn shuffle(&self, u: f32, t: f32) -> Body {
        let rig = self.rig;
        let s = self.progress(u);
        let upper = self.upper(u, t);
        let lead_ankle = self.start_ankle(self.start.lead).x;
        let shift = (self.x1 - lead_ankle) * s;
        let backward = self.dir * rig.fwd < 0.0;
        let mut feet = [self.planted(Side::Near, t), self.planted(Side::Far, t)];
        // A foot left in the air comes down over PAUSE_SET_DOWN seconds as
        // the shuffle starts, as a pause sets it down (planted at once, a
        // run's folded leg straightened 60° in a key), sliding with the
        // other.
        let k = smooth((t - self.t0) / PAUSE_SET_DOWN);
        // (Over terrain the pelvis goes from the take-off's level to the
        // landing's; each foot slides along the surface under it, looked
        // for from the higher of the two: a foot left behind over the
        // tread above, more than `FOLLOW` over the pelvis's level halfway
        // down a stair, found the ground line below the stair instead
        // and reached for it through the step, 11 px into the tread.)
        let level = self.y0 + (self.y1 - self.y0) * s;
        let top = self.y0.min(self.y1);
        for (i, f) in feet.iter_mut().enumerate() {
            if let FootGoal::Free { ankle, pitch } = *f {
                let down = rig.toe_on(ankle.x, 0.0, rig.level(ankle.x, top));
                if k < 1.0 {
                    let floor = rig.level(ankle.x + shift, top);
                    let spot = Vec2::new(ankle.x + shift, floor - rig.ankle_h);
                    *f = FootGoal::Free {
                        ankle: ankle.lerp(spot, k),
                        pitch: pitch * (1.0 - k),
                    };
                    continue;
                }
                *f = FootGoal::Planted {
                    toe: down,
                    heel: 0.0,
                };
            }
            if let FootGoal::Planted { toe, heel } = f {
                toe.x += shift;
                if rig.surface.is_some() {
                    // On the surface, its sole resting on an edge it
                    // slides over rather than through the step behind.
                    *toe = rig.toe_on(toe.x - rig.foot.x, 0.0, top);
                }
                if backward {
                    let phase = if i == 0 { 0.0 } else { PI };
                    *heel += MOONWALK_HEEL.to_radians()
                        * (TAU * s + phase).sin().max(0.0)
                        * (PI * s).sin();
                }
            }
        }
        let x = self.start.pelvis.x + shift;
        let base = level;
        let pelvis = Vec2::new(x, base - rig.stand + upper.bob * rig.h);
        self.upright(pelvis, upper, feet)
    }

    /// Which feet push off and land: both for a jump, the lead for a hop,
    /// the lead off and the other down for a leap.
    /// (Static lists, not vectors: this is asked several times a key.)
    fn flight_feet(&self) -> (&'static [Side], &'static [Side]) {
        const BOTH: &[Side] = &[Side::Near, Side::Far];
        let one = |side: Side| -> &'static [Side] {
            match side {
                Side::Near => &[Side::Near],
                Side::Far => &[Side::Far],
            }
        };
        match self.motion.kind {
            MotionKind::Hop => (one(self.start.lead), one(self.start.lead)),
            MotionKind::Leap => (one(self.start.lead), one(self.swing)),
            MotionKind::Fall if matches!(self.start.feet[idx(self.swing)], Foot::Air { .. }) => {
                (one(self.start.lead), BOTH)
            }
            _ => (BOTH, BOTH),
        }
    }

    /// Where each foot pushes off: for a two-footed take-off the other
    /// foot first gathers beside the lead one; a foot that does not push
    /// off stays where it was.
    fn pushoff(&self, side: Side) -> Vec2 {
        let (off, _) = self.flight_feet();
        if off.len() == 2 {
            self.start_ankle(self.start.lead)
        } else {
            self.start_ankle(side)
        }
    }

    /// Where each foot comes down: the landing feet at x1, the other a
    /// little behind it (a leap's trailing foot, a hop's free foot).
    fn touchdown(&self, side: Side) -> Vec2 {
        let (_, on) = self.flight_feet();
        let x = if on.contains(&side) {
            self.x1
        } else {
            self.x1 - self.dir * TRAILING_FOOT * self.rig.h
        };
        Vec2::new(x, self.rig.level(x, self.y1) - self.rig.ankle_h)
    }

    /// Where a foot that does not push off is tucked to: drawn up by
    /// `tuck` from where it stood, or, left in the air, from the ground
    /// under it.
    fn tucked(&self, side: Side, tuck: Vec2) -> Vec2 {
        match self.start.feet[idx(side)] {
            Foot::Planted { .. } => self.start_ankle(side) - tuck,
            Foot::Air { ankle, .. } => {
                Vec2::new(ankle.x, self.rig.level(ankle.x, self.y0) - self.rig.ankle_h) - tuck
            }
        }
    }

    /// How much of a crouch or an absorb fits a phase taking `part` of the
    /// motion: all of it in [`DIP_TIME`] seconds or more, less in a shorter
    /// one (a quickly drawn hop dips less), so the knees never fold and
    /// unfold within a key or two.
    fn within(&self, part: f32) -> f32 {
        (part * (self.t1 - self.t0) / DIP_TIME).clamp(0.0, 1.0)
    }

    /// A crouch's or an absorb's depth, px, for a phase taking `part` of
    /// the motion: `depth`, but no deeper than bends the knees (a leg
    /// under the hip, from standing) as far as they can bend and
    /// straighten again in that time at [`KNEE_RATE`], as a quick step's
    /// swing is limited. (A short landing's absorb of 11 px over four keys
    /// bent a nearly straight knee 35° in its first key.)
    fn dip(&self, depth: f32, part: f32) -> f32 {
        let rig = self.rig;
        let time = part * (self.t1 - self.t0);
        let knee = rig.knee_for_lift(0.0) + KNEE_RATE.to_radians() * time / PI;
        depth.min(rig.lift_for_knee(knee))
    }

    /// How deep a landing absorbs, px: the kind's absorb for the time it
    /// has ([`Plan::within`]), no deeper than the knees bend and
    /// straighten again in it ([`Plan::dip`]). A leap on the ground line
    /// keeps its whole absorb: its trailing foot, held by IK on a spot just
    /// behind the landing one with its thigh at the split's limit, comes
    /// down through it, and a shallower dip let the pelvis rise off the
    /// folded leg faster (`sketches/leap.ron`: the knee unfolded 48° in a
    /// key). Over terrain a leap's absorb is limited as the others' are: a
    /// leap up a stair landed with its heel at the ankle's dorsiflexion,
    /// and its whole absorb in 0.08 s bent the landing knee 80° and
    /// straightened it 49° in a key (`sketches/stairs.ron`).
    fn absorb(&self) -> f32 {
        let b = 1.0 - self.gait.landing;
        let depth = self.gait.absorb * self.within(1.0 - b) * self.rig.h;
        if self.motion.kind == MotionKind::Leap && self.rig.surface.is_none() {
            depth
        } else {
            self.dip(depth, 1.0 - b)
        }
    }

    /// How deep the crouch is for the drawn height (see [`CROUCH_FOR`]).
    fn anticipation(&self) -> f32 {
        let rise = self.motion.height / (CROUCH_FOR * self.rig.h);
        rise.clamp(CROUCH_SCALE.0, CROUCH_SCALE.1)
    }

    /// Crouch, push off, fly ballistically through the drawn apex (the
    /// pelvis rising by the drawn height, g = 8h / T²), land and absorb.
    fn flight(&self, u: f32, t: f32) -> Body {
        let rig = self.rig;
        let g = self.gait;
        let upper = self.upper(u, t);
        let (a, b) = (g.takeoff, 1.0 - g.landing);
        let (off, on) = self.flight_feet();
        let stand = self.stand_y();
        // The pelvis gathers over the push-off foot as it crouches, but no
        // faster than a body moves (2 H/s): a quickly drawn hop that starts
        // with the pelvis elsewhere takes off from nearer where it is.
        let over = self.pushoff(off[0]).x + rig.pelvis_over_ankle.x;
        let reach = 2.0 * rig.h * a * (self.t1 - self.t0);
        let lo = Vec2::new(
            self.start.pelvis.x + (over - self.start.pelvis.x).clamp(-reach, reach),
            stand,
        );
        let td = rig.pelvis_on(self.x1, rig.level(self.x1, self.y1));
        let free = |ankle: Vec2| FootGoal::Free { ankle, pitch: 0.0 };
        // A foot set down at the take-off's level (`y0`) or the landing's.
        let down_on = |ankle: Vec2, level: f32| FootGoal::Planted {
            toe: rig.toe_on(ankle.x, 0.0, rig.level(ankle.x, level)),
            heel: 0.0,
        };
        let down = |ankle: Vec2| down_on(ankle, self.y1);
        // How far a foot not on the ground is drawn up.
        let tuck = Vec2::new(0.0, (g.tuck_knee / PI) * 0.5 * (rig.stand - rig.ankle_h));
        let mut feet = [self.planted(Side::Near, t), self.planted(Side::Far, t)];
        let pelvis = if u < a {
            // Crouch and push off: the pelvis dips and rises; a foot that
            // gathers to the other steps there first; a free foot lifts.
            let v = u / a;
            for side in [Side::Near, Side::Far] {
                let (from, to) = (self.start_ankle(side), self.pushoff(side));
                if !off.contains(&side) {
                    // A foot left in the air levels out as it tucks.
                    feet[idx(side)] = FootGoal::Free {
                        ankle: from.lerp(self.tucked(side, tuck), smooth(v)),
                        pitch: self.start_pitch(side) * (1.0 - smooth(v)),
                    };
                } else if from.distance(to) > 0.5 {
                    let k = (v / GATHER).min(1.0);
                    // A quick gather lifts its foot less (see GATHER_ARC).
                    let flip = matches!(
                        self.motion.kind,
                        MotionKind::FrontFlip | MotionKind::BackFlip
                    );
                    let arc_h = if flip {
                        GATHER_ARC * rig.h
                    } else {
                        self.dip(GATHER_ARC * rig.h, GATHER * a)
                            .max(GATHER_ARC_LEAST * rig.h)
                    };
                    let arc = Vec2::new(0.0, arc_h * (PI * k).sin());
                    let gather = self.gather[idx(side)].filter(|_| k < 1.0);
                    feet[idx(side)] = if let Some(swing) = gather {
                        // A foot left in the air (a run's folded leg)
                        // comes down by its angles: solved by IK on a path
                        // from behind the body to under it, the thigh
                        // swung through 70° in a key as the ankle passed
                        // near the hip (`sketches/drawn-tall.ron`).
                        let clear = SWING_CLEARANCE + TOE_CLEARANCE * rig.h * (PI * k).sin();
                        swing.at(k, clear)
                    } else if k < 1.0 {
                        FootGoal::Free {
                            ankle: from.lerp(to, smooth(k)) - arc,
                            pitch: self.start_pitch(side) * (1.0 - smooth(k)),
                        }
                    } else {
                        down_on(to, self.y0)
                    };
                }
            }
            let p = self.start.pelvis.lerp(lo, smooth(v));
            Vec2::new(
                p.x,
                // Eased in from standing (sin², not sin: near straight the
                // knee bends fastest for the first pixels of the dip).
                p.y + self.dip(g.crouch * self.anticipation() * self.within(a) * rig.h, a)
                    * (PI * v).sin().powi(2),
            )
        } else if u <= b {
            let w = (u - a) / (b - a);
            // The pelvis's height, and how far it is above the straight
            // line the feet follow from take-off to landing.
            let (pelvis_y, rise) = if rig.surface.is_none() {
                let rise = 4.0 * self.motion.height * w * (1.0 - w);
                (stand - rise, rise)
            } else {
                let y = self.ballistic(w, lo, td);
                (y, lo.y + (td.y - lo.y) * smooth(w) - y)
            };
            for side in [Side::Near, Side::Far] {
                // A foot that pushed off leaves on its toe, the heel lift
                // it stood on unwinding over the flight.
                let (from, from_pitch) = if off.contains(&side) {
                    self.leaves(side)
                } else {
                    (self.tucked(side, tuck), 0.0)
                };
                let mut to = self.touchdown(side);
                if !on.contains(&side) {
                    to -= tuck;
                }
                let split = if self.motion.kind == MotionKind::Leap {
                    let sign = if on.contains(&side) { 1.0 } else { -1.0 };
                    sign * self.dir * g.split * rig.h * (PI * w).sin().powi(2)
                } else {
                    0.0
                };
                let lift = Vec2::new(split, -rise) - tuck * (PI * w).sin();
                // Along at no speed at the ends: off and down without sliding.
                feet[idx(side)] = FootGoal::Free {
                    ankle: from.lerp(to, smooth(w)) + lift,
                    pitch: from_pitch * (1.0 - smooth(w)),
                };
            }
            Vec2::new(lo.x + (td.x - lo.x) * w, pelvis_y)
        } else {
            // Land and absorb; the other foot comes down through it.
            let v = (u - b) / (1.0 - b);
            for side in [Side::Near, Side::Far] {
                let at = self.touchdown(side);
                let hop = self.motion.kind == MotionKind::Hop;
                feet[idx(side)] = if on.contains(&side) || (v >= 1.0 && !hop) {
                    down(at)
                } else if hop {
                    // A hop's free foot stays up, held at part of its
                    // tuck: the next hop lifts it from there (set down
                    // and lifted again, it snapped the knee at the hops'
                    // meeting), a step swings it, a pause sets it down.
                    free(at - tuck * (1.0 - (1.0 - HOP_HOLD) * smooth(v)))
                } else {
                    free(at - tuck * (1.0 - smooth(v)))
                };
            }
            Vec2::new(
                td.x,
                // sin², not sin: near straight a knee bends fastest for
                // the first pixels of the dip, and a dip that starts (and
                // ends) at speed snapped the knees in one key.
                td.y + self.absorb() * (PI * v).sin().powi(2),
            )
        };
        // A leap's trailing leg (the one that does not land) may split
        // past the hip's usual extension: the limits' one exception.
        let split = (self.motion.kind == MotionKind::Leap)
            .then(|| {
                [Side::Near, Side::Far]
                    .into_iter()
                    .find(|s| !on.contains(s))
            })
            .flatten();
        Body {
            split,
            ..self.upright(pelvis, upper, feet)
        }
    }

    /// The pelvis's y at flight time w over terrain, from `lo` (the
    /// take-off pelvis) to `td` (the landing's), the pelvis travelling
    /// along x at a constant speed between them.
    ///
    /// - A fall stays level until its ankles pass the take-off surface's
    ///   edge, then drops under g = 2Δ / T² (terrain.md), Δ the drop and T
    ///   the time from the edge to the landing: y = y₀ + Δ·τ², τ the share
    ///   of T gone.
    /// - Any other flight is ballistic through the drawn apex, `height`
    ///   above the higher end (terrain.md: an airborne gesture is sized by
    ///   its apex above the higher end): with the apex h₁ above take-off
    ///   and h₂ above landing, the rise takes r = √h₁ / (√h₁ + √h₂) of the
    ///   flight, g = 2h₁ / (rT)² = 2h₂ / ((1 − r)T)², one parabola.
    ///   Between equal heights this is the flat 4h·w(1 − w).
    fn ballistic(&self, w: f32, lo: Vec2, td: Vec2) -> f32 {
        let (p0, p1) = (lo.y, td.y);
        if self.motion.kind == MotionKind::Fall {
            let we = self.fall_edge(lo, td);
            let tau = ((w - we) / (1.0 - we)).max(0.0);
            return p0 + (p1 - p0) * tau * tau;
        }
        let apex = p0.min(p1) - self.motion.height.max(0.0);
        let (h1, h2) = ((p0 - apex).max(0.0), (p1 - apex).max(0.0));
        let (s1, s2) = (h1.sqrt(), h2.sqrt());
        let r = if s1 + s2 > 1e-6 { s1 / (s1 + s2) } else { 0.5 };
        if r > 0.0 && w <= r {
            let k = (r - w) / r;
            p0 - h1 * (1.0 - k * k)
        } else {
            let k = (w - r) / (1.0 - r).max(1e-6);
            apex + h2 * k * k
        }
    }

    /// The share of a fall's flight at which its ankles pass the edge of
    /// the surface it leaves: where the surface under them drops more than
    /// [`FALL_EDGE`] below the take-off's level.
    fn fall_edge(&self, lo: Vec2, td: Vec2) -> f32 {
        let rig = self.rig;
        let (a0, a1) = (
            lo.x - rig.pelvis_over_ankle.x,
            td.x - rig.pelvis_over_ankle.x,
        );
        let span = a1 - a0;
        let steps = span.abs().ceil().max(1.0) as usize;
        (0..=steps)
            .map(|k| k as f32 / steps as f32)
            .find(|&w| rig.level(a0 + span * w, self.y0) > self.y0 + FALL_EDGE * rig.h)
            .unwrap_or(0.0)
            .min(FALL_EDGE_LATEST)
    }

    /// A jump that turns a whole turn per loop about the centre of mass,
    /// the centre of mass passing through the drawn loop's centre; and in
    /// the tucked flight, the body's pose ([`Plan::flip_placed`]).
    fn flip(&self, u: f32, t: f32) -> (Body, Option<Pose>) {
        let g = self.gait;
        let (a, b) = (g.takeoff, 1.0 - g.landing);
        if u < a {
            return (self.flight(u, t), None);
        }
        if u > b {
            // Landed: upright, with the whole turn kept (the clip's angles
            // are unwrapped; dropping the turn here would spin the body
            // back through 2π between two keys).
            let landed = Body {
                turn: self.flip_turn(1.0),
                ..self.flight(u, t)
            };
            return (landed, None);
        }
        let w = (u - a) / (b - a);
        let (placed, pose) = self.flip_placed(w);
        if (FOLD..=UNFOLD).contains(&w) {
            return (placed, Some(pose));
        }
        // Leaving the ground the feet go from where they pushed off to the
        // tuck, and coming down from the tuck to the landing spot, starting
        // and ending at rest: they leave and touch without sliding.
        let leaving = w < FOLD;
        // (Leaving on the toe the crouch ended on, its heel lift fading
        // into the tuck's pitch.)
        let ground = |s: Side| {
            if leaving {
                self.leaves(s)
            } else {
                (self.touchdown(s), 0.0)
            }
        };
        // The tuck as the fold's end holds it, held in the body's frame
        // (turning with the body about its pelvis), not where it was left
        // in the world: an ankle held there while the body turned some 15°
        // a key about it bent the knees 30° in the unfold's first key.
        let k = if leaving {
            1.0 - smooth(w / FOLD)
        } else {
            smooth((w - UNFOLD) / (1.0 - UNFOLD))
        };
        let tucks = self.flip_tucks.get_or_init(|| {
            [FOLD, UNFOLD].map(|at| {
                let (tucked, pose) = self.flip_placed(at);
                (tucked, self.rig.skeleton.forward(&pose))
            })
        });
        let (tucked, posed) = &tucks[usize::from(!leaving)];
        // (Leaving, the tuck the feet rise to is where the fold's end will
        // hold it: held in the body's frame there, a back flip's knees
        // bent 55° in a key as its feet left.)
        let in_body = |ankle: Vec2| {
            if leaving {
                return ankle;
            }
            placed.pelvis + doodle_character::turn(ankle - tucked.pelvis, placed.turn - tucked.turn)
        };
        let mut feet = placed.feet;
        for (i, side) in [Side::Near, Side::Far].into_iter().enumerate() {
            let ankle = in_body(posed.joint(if side == Side::Near {
                Joint::NearAnkle
            } else {
                Joint::FarAnkle
            }));
            // The foot turns with it: flat on the ground (k = 1), as the
            // tuck holds it against the shin at the fold (k = 0), where the
            // tuck's foot angle, root + fwd·(hip − knee), is a pitch of
            // −fwd·turn − hip + knee (`Body` angles).
            let tuck_pitch = match tucked.feet[i] {
                // (Wrapped: after a whole turn flat is flat again.)
                FootGoal::Tucked { hip, knee } => {
                    super::wrap(-self.rig.fwd * placed.turn - hip + knee)
                }
                _ => 0.0,
            };
            let (spot, lift) = ground(side);
            feet[i] = FootGoal::Free {
                ankle: ankle.lerp(spot, k),
                pitch: tuck_pitch * (1.0 - k) + lift * k,
            };
        }
        (Body { feet, ..placed }, None)
    }

    /// A flip's tucked body at flight time w placed in the world: its
    /// centre of mass on the flight's path ([`Plan::com_path`]), raised
    /// where its feet would not clear the floor ([`Plan::above_floor`]);
    /// and its pose.
    ///
    /// The tucked body is posed by angles alone: [`Anatomy::pose`] adapts
    /// to planted feet only and a tucked leg is set by its flexions, so the
    /// pelvis only places the pose. One pose at the origin therefore gives
    /// the centre of mass, the feet and the placed pose, where three were
    /// posed a key (and a tucked key's pose once more by the synthesizer).
    fn flip_placed(&self, w: f32) -> (Body, Pose) {
        let body = self.flip_body(w);
        let pose = self.rig.pose(&body);
        let at_origin = self.rig.skeleton.forward(&pose);
        let placed_at = |pelvis: Vec2| {
            let placed = Body { pelvis, ..body };
            let mut pose = pose;
            pose.root = pelvis + body.shift;
            debug_assert_eq!(
                pose,
                self.rig.pose(&placed),
                "a tucked pose moves with its pelvis"
            );
            (placed, pose)
        };
        // Where the centre of mass is, then the pelvis that puts it there.
        let (placed, moved) = placed_at(self.com_path(w) - at_origin.com);
        placed_at(self.above_floor(placed, &moved, &at_origin).pelvis)
    }

    /// `body` raised until its feet clear the floor by
    /// [`FLIP_CLEARANCE`]: a low loop's tuck turns its feet through the
    /// bottom of the turn. `pose` is its pose, `at_origin` the forward
    /// kinematics of that pose moved to the origin.
    fn above_floor(&self, body: Body, pose: &Pose, at_origin: &Posed) -> Body {
        const FEET: [Joint; 4] = [
            Joint::NearAnkle,
            Joint::NearToe,
            Joint::FarAnkle,
            Joint::FarToe,
        ];
        let lowest_of = |posed: &Posed| {
            FEET.map(|j| posed.joint(j).y)
                .into_iter()
                .fold(f32::MIN, f32::max)
        };
        let floor = self.rig.ground - FLIP_CLEARANCE;
        if self.rig.surface.is_none() {
            // Clear of the floor by more than the rounding: posed where it
            // stands, each foot joint is the one posed at the origin moved
            // by the pelvis, but for how the additions along its leg round
            // ([`MOVED_ROUNDING`]), so these feet clear it there too, the
            // body is not raised, and its forward kinematics are not
            // needed (most of a flip's keys: feet tucked well up).
            let lowest = lowest_of(at_origin);
            let reach = at_origin
                .joints
                .iter()
                .map(|p| p.y.abs())
                .fold(0.0, f32::max);
            let margin = MOVED_ROUNDING * f32::EPSILON * (body.pelvis.y.abs() + 2.0 * reach);
            if body.pelvis.y + lowest < floor - margin {
                return body;
            }
        }
        let posed = self.rig.skeleton.forward(pose);
        let below = if self.rig.surface.is_none() {
            lowest_of(&posed) - floor
        } else {
            // Over terrain, each foot joint against the surface under it.
            FEET.map(|j| {
                let p = posed.joint(j);
                p.y - (self.rig.floor_under(p) - FLIP_CLEARANCE)
            })
            .into_iter()
            .fold(f32::MIN, f32::max)
        };
        Body {
            pelvis: body.pelvis - Vec2::new(0.0, below.max(0.0)),
            ..body
        }
    }

    /// The flip's body at flight time w, the pelvis at the origin.
    fn flip_body(&self, w: f32) -> Body {
        let g = self.gait;
        let (a, b) = (g.takeoff, 1.0 - g.landing);
        let u = a + (b - a) * w;
        let t = self.t0 + u * (self.t1 - self.t0);
        let turn = self.flip_turn(w);
        let tuck = smooth((PI * w).sin().max(0.0) * TUCK_GAIN);
        let folded = FootGoal::Tucked {
            hip: g.tuck_hip * tuck,
            knee: g.tuck_knee * tuck,
        };
        Body {
            pelvis: Vec2::ZERO,
            turn,
            upper: self.upper(u, t),
            swing: self.swing,
            feet: [folded, folded],
            split: None,
            together: self.motion.kind.leaves_the_ground(),
            sit: self.motion.kind.leaves_the_ground(),
            landing: None,
            leaving: None,
            shift: Vec2::ZERO,
        }
    }

    /// The root's turn at flight time w of a flip: a whole turn per loop,
    /// eased in and out.
    fn flip_turn(&self, w: f32) -> f32 {
        let loops = self.motion.loops.max(1) as f32;
        // Front flips turn the way the character faces (clockwise on screen
        // for one facing right: a negative angle).
        let sense = if self.motion.kind == MotionKind::FrontFlip {
            -self.rig.fwd
        } else {
            self.rig.fwd
        };
        self.start.turn + sense * TAU * loops * smooth(w.clamp(0.0, 1.0))
    }

    /// The centre of mass of `body` relative to its pelvis.
    fn com_of(&self, body: &Body) -> Vec2 {
        let at_origin = Body {
            pelvis: Vec2::ZERO,
            ..*body
        };
        self.rig.skeleton.forward(&self.rig.pose(&at_origin)).com
    }

    /// The centre of mass in a flip's flight: from standing over the
    /// take-off feet to standing over the landing, a parabola through the
    /// loop's centre (its height above the ground as drawn).
    fn com_path(&self, w: f32) -> Vec2 {
        let rig = self.rig;
        // The flight starts with the pelvis over the take-off feet and ends
        // over the landing (as `flight` has it), in the flip's own body.
        let lift_off = self.pushoff(self.flight_feet().0[0]);
        let lo = Vec2::new(lift_off.x + rig.pelvis_over_ankle.x, self.stand_y());
        let td = rig.pelvis_on(self.x1, rig.level(self.x1, self.y1));
        let [e0, e1] = *self
            .flip_ends
            .get_or_init(|| [0.0, 1.0].map(|w| self.com_of(&self.flip_body(w))));
        let (c0, c1) = (lo + e0, td + e1);
        let (xc, hc) = match self.motion.loop_centre {
            Some(c) => (c.x, c.y),
            None => (0.5 * (c0.x + c1.x), self.motion.height * LOOP_CENTRE_SHARE),
        };
        // Through the loop's centre at the moment of flight whose chord
        // point is nearest it (so the bump is mostly upward), kept away
        // from the ends so take-off and landing stay gentle.
        // (Over terrain, above the higher end.)
        let centre = Vec2::new(xc, self.y0.min(self.y1) - hc);
        let chord = |w: f32| c0.lerp(c1, w);
        let d = c1 - c0;
        let wc = if d.length_squared() > 1.0 {
            ((centre - c0).dot(d) / d.length_squared())
                .clamp(FLIP_CENTRE_SPAN.0, FLIP_CENTRE_SPAN.1)
        } else {
            0.5
        };
        let miss = centre - chord(wc);
        // Upward, a ballistic parabola; sideways (and down, for a low loop)
        // a bump that starts and ends at rest, so the feet leave and reach
        // the ground without sliding or going through it.
        let up = (miss.y / (wc * (1.0 - wc))).min(0.0) * w * (1.0 - w);
        let bump = ((PI * w).sin() / (PI * wc).sin()).powi(2);
        let side = miss.x * bump;
        // A loop drawn lower than the body stands: the tucked body sinks to
        // it in mid-flight, leaving and reaching the ground at rest.
        let dip = miss.y.max(0.0) * bump;
        chord(w) + Vec2::new(side, up + dip)
    }
}

//! The synthesizer: motions become keyframes and timing curves.
//!
//! Given the character's skeleton and the motions read from the doodle, it
//! plans each motion from where the last one left the body ([`plan`]): on
//! the ground the pelvis follows the pen's own progress, the stance foot
//! stays planted and the legs are solved by two-link IK ([`ik`]) so nothing
//! slides; airborne motions crouch, fly ballistically through the drawn
//! apex in the drawn time (g = 8h / T²) and land where the doodle lands;
//! flips turn a whole turn per loop about the centre of mass. The upper
//! body comes from the pose library ([`library`], `assets/poses.ron`).
//!
//! The result is a [`Clip`]: the root's position and rotation and one angle
//! per joint, keyed at [`Settings::rate`] with auto-clamped Hermite
//! interpolation and the tangents stored in the keys (a pause's flat),
//! constant keys for the gaps between motions, angles unwrapped so a flip keeps its whole turn. Each key's
//! tangent comes from its own motion, so [`Synth::append`] never changes
//! the clip before the end of the previous motion: the window animates
//! while the doodle is still being drawn, and appending motions one by one
//! gives the same clip as synthesizing them at once.
//!
//! Clip time is sketch time minus the doodle's first sample, times the
//! file's `speed`.

mod body;
pub mod check;
pub mod ik;
pub mod library;
pub mod limits;
pub mod measure;
mod par;
mod pipeline;
mod plan;
mod reach;
mod sampler;
mod search;
mod snap;
mod swing;

/// An angle wrapped into (−π, π] (the curves library's).
pub use doodle_curves::planar::wrap_angle as wrap;
pub use pipeline::{Animation, Pipeline, Read, animate, read};
pub use sampler::{Sampler, pose_at};

use body::{Anatomy, Body, FootGoal};
use doodle_character::{Bone, Character, Joint, Side};
use doodle_curves::monotone::Spacing;
use doodle_curves::planar::{MAX_KEY_STEP, planar_quat_keys, unwrap_angles_after};
use doodle_curves::{AnyTrack, Clip, Interp, Key, Track, smoothstep};
use doodle_segment::Motion;
use doodle_sketch::terrain::UNDER_TOLERANCE;
use doodle_sketch::{MotionKind, Sketch, Surface};
use glam::{Quat, Vec2};
use plan::{Plan, State};

/// Names of the clip's tracks.
pub mod tracks {
    /// The pelvis position, canvas px (y down): a Vec2 track.
    pub const ROOT_POSITION: &str = "root.position";
    /// The root's turn from rest, radians, counter-clockwise on screen,
    /// unwrapped: a scalar track.
    pub const ROOT_ANGLE: &str = "root.angle";
    /// The same turn as a rotation about +z, keys at most
    /// [`MAX_KEY_STEP`](doodle_curves::planar::MAX_KEY_STEP) (120°) apart.
    pub const ROOT_ROTATION: &str = "root.rotation";
}

/// The track of a bone's angle is named by the joint it turns at (the
/// torso's is the root's).
pub fn angle_track(bone: Bone) -> Option<&'static str> {
    (bone != Bone::Torso).then(|| bone.start().as_str())
}

/// How to synthesize.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Settings {
    /// The ground line's y.
    pub ground: f32,
    /// Sketch time of clip time 0 (the doodle's first sample).
    pub origin: f64,
    /// Where the character stands at clip time 0 (its ankles' x).
    pub start_x: f32,
    /// The file's `speed`: a factor on all durations.
    pub speed: f64,
    /// Keys per second.
    pub rate: f32,
}

impl Settings {
    /// The settings a sketch implies.
    pub fn for_sketch(sketch: &Sketch, character: &Character) -> Settings {
        let start = sketch.doodle_start();
        Settings {
            ground: sketch.ground,
            origin: start.map_or(0.0, |s| s.t),
            start_x: start.map_or_else(
                || {
                    let pose = character.standing(sketch.canvas, sketch.ground);
                    character.skeleton.forward(&pose).joint(Joint::NearAnkle).x
                },
                |s| s.x,
            ),
            speed: sketch.speed,
            rate: 60.0,
        }
    }

    /// A sketch time as clip time.
    pub fn clip_time(&self, t: f64) -> f32 {
        ((t - self.origin) * self.speed) as f32
    }
}

/// Seconds over which a motion's start is blended from where the last one
/// left the body ([`Carry`]).
const CARRY: f32 = 0.1;

/// Where a new motion's first body differs from the body the clip stands
/// in (a crouch that starts deeper, a pelvis a little behind), the
/// difference of pelvis and turn, added at the motion's start and faded out
/// over [`CARRY`] seconds: an inertialization-style transition, applied to
/// the body before IK, so a planted foot stays planted and nothing changes
/// where the two already agree. (Carrying a free foot's ankle as well was
/// tried: it pushed feet near the ground below it, up to 10 px.)
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct Carry {
    pelvis: Vec2,
    turn: f32,
    /// What the posed pelvis still differs by once the body has adapted
    /// to its feet (a crouch's sit-back, which the last motion did not
    /// have), faded out with the rest after the adaptation
    /// ([`Body::shift`]): the sit-back of a jump that followed a step moved
    /// the pelvis 28 px in its first key.
    adapted: Vec2,
}

impl Carry {
    fn between(last: &Body, first: &Body) -> Carry {
        Carry {
            pelvis: last.pelvis - first.pelvis,
            turn: last.turn - first.turn,
            adapted: Vec2::ZERO,
        }
    }

    /// Whether the carry has faded out `since` seconds into its motion:
    /// [`Carry::apply`] then leaves the body as it is.
    fn faded(&self, since: f32) -> bool {
        Carry::fade(since) <= 0.0
    }

    /// How much of the carry is left `since` seconds into its motion.
    fn fade(since: f32) -> f32 {
        1.0 - smoothstep(since / CARRY)
    }

    /// `body` at `since` seconds into its motion, carried.
    fn apply(&self, mut body: Body, since: f32) -> Body {
        let fade = Carry::fade(since);
        if fade <= 0.0 {
            return body;
        }
        body.pelvis += self.pelvis * fade;
        body.turn += self.turn * fade;
        body.shift += self.adapted * fade;
        body
    }
}

/// About how many keys a track is built from (`Track::new`: its checks,
/// tangents and segments) in the time of one pose ([`Plan::pose`], some
/// 10 k instructions): callgrind's counts at c03b8e7, 7.9 M for 17 tracks
/// of 3,700 keys against 35 M for 3,700 poses. The weight of a track for
/// [`par::map`].
const KEYS_PER_POSE: usize = 80;

/// Below this many keys (all the motions an [`Synth::extend`] is given,
/// some 1.5 µs of poses each) the poses are worked out on the calling
/// thread: starting and joining a thread costs some 30 µs on the 2-core VM,
/// a third of what sharing out a one-second step's 60 keys saves.
const MIN_PARALLEL_KEYS: f64 = 64.0;

/// The most keys a track reserves room for at once (more grow as they
/// come): 72 minutes at 60 keys a second.
const MAX_RESERVED_KEYS: f64 = (1 << 18) as f64;

/// One motion planned by [`Synth::extend`], and where its keys go.
struct Planned<'a> {
    plan: Plan<'a>,
    times: Vec<f32>,
    /// Whether the clip holds its last pose until the motion starts.
    gap: bool,
    span: Span,
    /// The state and body the motion ends in.
    state: State,
    body: Body,
}

/// A motion's place in the clip.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Span {
    pub kind: MotionKind,
    pub start: f32,
    pub end: f32,
}

/// Keys of one track being built.
#[derive(Clone, Debug, Default)]
struct Keys<T> {
    keys: Vec<Key<T>>,
}

/// The synthesizer; see the module docs.
#[derive(Clone, Debug)]
pub struct Synth {
    rig: Anatomy,
    settings: Settings,
    state: State,
    spans: Vec<Span>,
    position: Keys<Vec2>,
    angle: Keys<f32>,
    joints: Vec<(Bone, Keys<f32>)>,
    /// The body at the end of the clip so far.
    last_body: Body,
}

impl Synth {
    /// The synthesizer on the ground line alone (no terrain).
    pub fn new(character: &Character, settings: Settings) -> Synth {
        Synth::over(character, settings, &Surface::flat(settings.ground), None)
    }

    /// The synthesizer over `surface` (`docs/terrain.md`), the doodle's
    /// first sample at height `start_y` (canvas px): the character starts
    /// standing on the surface under it (terrain.md: "Start"; the ground
    /// line when there is no terrain, as before).
    pub fn over(
        character: &Character,
        settings: Settings,
        surface: &Surface,
        start_y: Option<f32>,
    ) -> Synth {
        let rig = Anatomy::new(
            &character.skeleton,
            character.height,
            character.facing.sign(),
            settings.ground,
        )
        .over(surface);
        let level = if rig.surface.is_none() {
            settings.ground
        } else {
            let p = Vec2::new(settings.start_x, start_y.unwrap_or(f32::NEG_INFINITY));
            surface.y_under(p, UNDER_TOLERANCE * character.height)
        };
        let pelvis = rig.pelvis_on(settings.start_x, level);
        let toe = rig.toe_on(settings.start_x, 0.0, level);
        let state = State {
            t: 0.0,
            pelvis,
            turn: 0.0,
            upper: library::Library::builtin().gait(MotionKind::Pause).at(0.0),
            feet: [plan::Foot::Planted { toe, heel: 0.0 }; 2],
            heel: 0.0,
            lead: Side::Far,
        };
        let mut synth = Synth {
            rig,
            settings,
            state,
            spans: Vec::new(),
            position: Keys::default(),
            angle: Keys::default(),
            joints: Bone::ALL
                .into_iter()
                .filter(|&b| b != Bone::Torso)
                .map(|b| (b, Keys::default()))
                .collect(),
            last_body: Body {
                pelvis,
                turn: 0.0,
                upper: state.upper,
                swing: Side::Near,
                feet: [FootGoal::Free {
                    ankle: Vec2::ZERO,
                    pitch: 0.0,
                }; 2],
                split: None,
                together: false,
                sit: false,
                landing: None,
                leaving: None,
                shift: Vec2::ZERO,
            },
        };
        // Clip time 0: standing.
        let plan_body = plan::Plan::new(&synth.rig, &STANDING, state, 0.0, 0.0);
        let body = plan_body.body(0.0);
        synth.last_body = body;
        synth.push_samples(&[(0.0, synth.rig.pose(&body))], Interp::Hermite, false);
        synth
    }

    /// The motions' places in the clip so far.
    pub fn spans(&self) -> &[Span] {
        &self.spans
    }

    /// Extends the clip by one motion (never changing it before the end of
    /// the previous one).
    pub fn append(&mut self, motion: &Motion) {
        self.extend(std::slice::from_ref(motion));
    }

    /// Extends the clip by `motions`, in order: the same clip as appending
    /// them one by one. Each motion is planned from where the last one left
    /// the body, which needs no poses but the carry's; the poses at its
    /// keys are then independent of each other and of later motions, and
    /// are worked out on all the cores while the next motions are planned
    /// and the keys of the last ones pushed ([`par::stream`]).
    pub fn extend(&mut self, motions: &[Motion]) {
        let s = self.settings;
        let rate = s.rate.max(1.0);
        // (The plans borrow their own copy of the rig: the keys are pushed
        // into `self` while later motions are still being planned.)
        let rig = self.rig.clone();
        let mut state = self.state;
        let mut last_body = self.last_body;
        let keys: f64 = motions
            .iter()
            .map(|m| (m.t1 - m.t0) * s.speed * f64::from(rate))
            .sum();
        // Room for every key at once: grown key by key, the tracks
        // reallocated and copied themselves a dozen times over a minute's
        // doodle (3 M instructions of 59 M, callgrind).
        // (Bounded: a file's times are not trusted to size an allocation.)
        let room = keys.clamp(0.0, MAX_RESERVED_KEYS) as usize + 2 * motions.len();
        self.position.keys.reserve(room);
        self.angle.keys.reserve(room);
        for (_, k) in &mut self.joints {
            k.keys.reserve(room);
        }
        let produce = |i: usize| {
            let motion = &motions[i];
            let start = s.clip_time(motion.t0).max(state.t);
            let end = s.clip_time(motion.t1).max(start + 1.0 / rate);
            // A gap (the pose is held until the motion starts).
            let gap = start > state.t + 1e-6;
            // Keys on the clip's own grid of 1 / rate (so frames at the
            // rate, or at any divisor of it, fall on keys), plus the
            // motion's ends.
            let first = (start * rate).floor() as i64 + 1;
            let last = (end * rate).ceil() as i64 - 1;
            let mut times = vec![start];
            times.extend(
                (first..=last)
                    .map(|k| k as f32 / rate)
                    .filter(|&t| t > start + 1e-4 && t < end - 1e-4),
            );
            times.push(end);
            let mut plan = Plan::new(&rig, motion, state, start, end);
            // The body carried over from where the last motion left it
            // (see `Carry`), so no joint jumps where one motion meets the
            // next.
            plan.carry = Carry::between(&last_body, &plan.body_raw(start));
            plan.carry.adapted = rig.pose(&last_body).root - rig.pose(&plan.body(start)).root;
            plan.prepare();
            last_body = plan.body(end);
            state = plan.end();
            let span = Span {
                kind: motion.kind,
                start,
                end,
            };
            Planned {
                plan,
                times,
                gap,
                span,
                state,
                body: last_body,
            }
        };
        let consume = |planned: &Planned, poses: Vec<doodle_character::Pose>| {
            if planned.gap {
                self.hold_last();
            }
            // A pose that is not finite (a degenerate skeleton) keeps the
            // last good one: the clip must always be valid. (The first
            // sample stands whatever it is: there is no good one before
            // it.)
            let mut last = None;
            let samples: Vec<(f32, doodle_character::Pose)> = planned
                .times
                .iter()
                .zip(poses)
                .map(|(&t, pose)| {
                    if last.is_none()
                        || pose.root.is_finite() && pose.angles.iter().all(|a| a.is_finite())
                    {
                        last = Some(pose);
                    }
                    (t, last.unwrap_or(pose))
                })
                .collect();
            let samples = self.eased(samples);
            // A pause too is Hermite: it holds its pose with flat
            // tangents, and what settles during it (the carried pelvis, the
            // upper body blending in) moves smoothly instead of in steps.
            self.push_samples(&samples, Interp::Hermite, true);
            self.state = planned.state;
            self.last_body = planned.body;
            self.spans.push(planned.span);
        };
        par::stream(
            motions.len(),
            keys >= MIN_PARALLEL_KEYS,
            produce,
            |planned| &planned.times,
            |planned, &t| planned.plan.pose(t),
            consume,
        );
    }

    /// The clip so far: its tracks built on all the cores ([`par::map`]),
    /// each from its own keys.
    pub fn clip(&self) -> Clip {
        enum Source<'a> {
            Position,
            Rotation,
            Angle(&'a [Key<f32>]),
        }
        let mut named = vec![
            (tracks::ROOT_POSITION, Source::Position),
            (tracks::ROOT_ANGLE, Source::Angle(&self.angle.keys)),
            (tracks::ROOT_ROTATION, Source::Rotation),
        ];
        for (bone, keys) in &self.joints {
            if let Some(name) = angle_track(*bone) {
                named.push((name, Source::Angle(&keys.keys)));
            }
        }
        let weight = self.position.keys.len() / KEYS_PER_POSE;
        let built = par::map(&named, weight, |(_, keys)| match keys {
            Source::Position => AnyTrack::Vec2(
                Track::new(self.position.keys.clone()).expect("keys are in time order"),
            ),
            Source::Rotation => AnyTrack::Quat(
                Track::new(rotation_keys(&self.angle.keys)).expect("keys are in time order"),
            ),
            Source::Angle(keys) => {
                AnyTrack::Scalar(Track::new(keys.to_vec()).expect("keys are in time order"))
            }
        });
        let mut clip = Clip::new(self.state.t);
        for ((name, _), track) in named.iter().zip(built) {
            clip.tracks.insert((*name).into(), track);
        }
        clip
    }

    /// A motion's samples with their legs' key-to-key snaps eased
    /// ([`snap::ease`]), judged against the clip's last two keys.
    fn eased(
        &self,
        mut samples: Vec<(f32, doodle_character::Pose)>,
    ) -> Vec<(f32, doodle_character::Pose)> {
        let kept = self.position.keys.len().min(2);
        let mut poses: Vec<doodle_character::Pose> = (self.position.keys.len() - kept
            ..self.position.keys.len())
            .map(|i| {
                let mut pose = doodle_character::Pose::at(self.position.keys[i].value);
                for (bone, keys) in &self.joints {
                    pose.set_angle(*bone, keys.keys[i].value);
                }
                pose
            })
            .collect();
        let skip = usize::from(
            self.position
                .keys
                .last()
                .zip(samples.first())
                .is_some_and(|(k, s)| (k.time - s.0).abs() < 1e-6),
        );
        let first = poses.len();
        poses.extend(samples[skip..].iter().map(|s| s.1));
        snap::ease(&self.rig, self.settings.rate, &mut poses, first);
        for (s, p) in samples[skip..].iter_mut().zip(&poses[first..]) {
            s.1 = *p;
        }
        samples
    }

    /// Holds the last key's values until the next key: its segment becomes
    /// constant (the segments before it are unchanged).
    fn hold_last(&mut self) {
        if let Some(k) = self.position.keys.last_mut() {
            k.interp = Interp::Constant;
        }
        if let Some(k) = self.angle.keys.last_mut() {
            k.interp = Interp::Constant;
        }
        for (_, keys) in &mut self.joints {
            if let Some(k) = keys.keys.last_mut() {
                k.interp = Interp::Constant;
            }
        }
    }

    /// Appends the samples of one motion as keys: angles unwrapped against
    /// the previous key, tangents by finite differences within the motion.
    /// The first sample is skipped when a key stands at its time already.
    fn push_samples(
        &mut self,
        samples: &[(f32, doodle_character::Pose)],
        interp: Interp,
        skip_first: bool,
    ) {
        let skip = usize::from(
            skip_first
                && self
                    .position
                    .keys
                    .last()
                    .zip(samples.first())
                    .is_some_and(|(k, s)| (k.time - s.0).abs() < 1e-6),
        );
        let times: Vec<f32> = samples.iter().map(|s| s.0).collect();
        // (The joints share their times: spans and weights once for all.)
        let spacing = Spacing::new(&times);
        let positions: Vec<Vec2> = samples.iter().map(|s| s.1.root).collect();
        append(
            &mut self.position.keys,
            &times,
            &spacing,
            &positions,
            interp,
            skip,
        );
        let root: Vec<f32> = samples.iter().map(|s| s.1.angle(Bone::Torso)).collect();
        let root = unwrap_from(&self.angle, root);
        append(&mut self.angle.keys, &times, &spacing, &root, interp, skip);
        for (bone, keys) in &mut self.joints {
            let mut values: Vec<f32> = samples.iter().map(|s| s.1.angle(*bone)).collect();
            if let Some(prev) = keys.keys.last() {
                unwrap_angles_after(prev.value, &mut values);
            }
            append(&mut keys.keys, &times, &spacing, &values, interp, skip);
        }
    }
}

/// The root's angle is already continuous (flips add whole turns); only
/// the first value is aligned with the last key.
fn unwrap_from(keys: &Keys<f32>, raw: Vec<f32>) -> Vec<f32> {
    let Some(last) = keys.keys.last().map(|k| k.value) else {
        return raw;
    };
    let Some(&first) = raw.first() else {
        return raw;
    };
    let shift = last + wrap(first - last) - first;
    raw.into_iter().map(|v| v + shift).collect()
}

/// Appends keys for `values` at `times` from index `skip`, each with its
/// tangent auto-clamped within these samples (Fritsch–Carlson: no
/// overshoot between keys; one-sided at the ends), so a key's tangent never
/// depends on a later motion.
fn append<T>(
    keys: &mut Vec<Key<T>>,
    times: &[f32],
    spacing: &Spacing<f32>,
    values: &[T],
    interp: Interp,
    skip: usize,
) where
    T: doodle_curves::TrackValue,
{
    let tangents = spacing.tangents(values);
    for i in skip..values.len() {
        keys.push(Key {
            time: times[i],
            value: values[i],
            interp,
            tangent: Some(if interp == Interp::Constant {
                T::ZERO
            } else {
                tangents[i]
            }),
        });
    }
}

/// A stand-in motion for the pose at clip time 0.
static STANDING: std::sync::LazyLock<Motion> = std::sync::LazyLock::new(|| Motion {
    kind: MotionKind::Pause,
    direction: doodle_sketch::Direction::InPlace,
    t0: 0.0,
    t1: 0.0,
    x0: 0.0,
    x1: 0.0,
    distance: 0.0,
    y0: None,
    y1: None,
    height: 0.0,
    loops: 0,
    edited: false,
    apex: (0.0, 0.0),
    loop_centre: None,
    dip: 0.0,
    progress: Vec::new(),
});

/// The root's turn as rotations about +z, one key per angle key, with keys
/// added wherever the turn between two steps more than
/// [`MAX_KEY_STEP`] (the curves library's evenly spaced keys): below 180°,
/// slerp's shortest arc between neighbours is then the turn that was meant
/// (a fast flip's included). Holds stay holds.
fn rotation_keys(angles: &[Key<f32>]) -> Vec<Key<Quat>> {
    let mut rotation: Vec<Key<Quat>> = Vec::with_capacity(angles.len());
    for (i, k) in angles.iter().enumerate() {
        let prev = i.checked_sub(1).map(|j| &angles[j]);
        // (Two keys at most MAX_KEY_STEP apart, nearly all of them, have
        // nothing between them: not split, which made both ends into
        // rotations again and a vector for none.)
        let splits = |p: &&Key<f32>| {
            p.interp != Interp::Constant && (k.value - p.value).abs() > MAX_KEY_STEP
        };
        if let Some(p) = prev.filter(splits) {
            let ends = [(p.time, p.value), (k.time, k.value)];
            let split = planar_quat_keys(&ends, MAX_KEY_STEP).expect("finite keys");
            let inner = &split[1..split.len() - 1];
            for &(t, q) in inner.iter().filter(|(t, _)| *t > p.time && *t < k.time) {
                rotation.push(Key::new(t, q, Interp::Linear));
            }
        }
        let interp = match k.interp {
            Interp::Constant => Interp::Constant,
            _ => Interp::Linear,
        };
        rotation.push(Key::new(k.time, Quat::from_rotation_z(k.value), interp));
    }
    rotation
}

/// Synthesizes every motion at once: the same as appending them one by one.
pub fn synthesize(character: &Character, settings: Settings, motions: &[Motion]) -> Synth {
    synthesize_over(
        character,
        settings,
        &Surface::flat(settings.ground),
        None,
        motions,
    )
}

/// [`synthesize`] over terrain (see [`Synth::over`]).
pub fn synthesize_over(
    character: &Character,
    settings: Settings,
    surface: &Surface,
    start_y: Option<f32>,
    motions: &[Motion],
) -> Synth {
    let mut synth = Synth::over(character, settings, surface, start_y);
    synth.extend(motions);
    synth
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f32::consts::TAU;

    #[test]
    fn a_whole_turn_between_two_keys_becomes_rotation_keys_at_most_120_degrees_apart() {
        let angles = [
            Key::new(0.0, 0.0, Interp::Hermite),
            Key::new(0.1, TAU, Interp::Constant),
            Key::new(0.5, TAU, Interp::Linear),
        ];
        let keys = rotation_keys(&angles);
        assert_eq!(keys.len(), 5, "0°, 120°, 240°, 360°, and the held key");
        for w in keys.windows(2) {
            assert!(w[0].value.angle_between(w[1].value) <= MAX_KEY_STEP + 1e-4);
            assert!(w[0].time < w[1].time);
        }
        assert_eq!(keys[3].interp, Interp::Constant, "a hold stays a hold");
    }
}

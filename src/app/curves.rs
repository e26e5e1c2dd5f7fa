//! The curves of docs/curves.md on screen: the selected joint's angle over clip time with
//! its keys marked, the pen-derived timing curve s(t) of the motion under
//! the playhead, and switches that change how the keys are interpolated
//! (a view setting: the file and exports keep the clip's own Hermite keys):
//!
//! - the joints: Hermite with the synthesizer's tangents, Catmull-Rom,
//!   linear, or a cubic B-spline with the keys as its control points (which
//!   it does not pass through: an approximating spline, docs/curves.md);
//! - the root's turn: slerp about the axis out of the screen (uniform
//!   angular speed) or nlerp (the chord, normalised: faster in the middle
//!   of a wide step);
//! - the key spacing: every key (60 per second), or every 2nd, 4th or 8th,
//!   so the differences show (at 60 keys a second they are all but gone).

use super::colours::kind_colour;
use super::live::Live;
use super::session::Session;
use crate::curves::{
    AnyTrack, BSpline, Clip, Curve, Interp, Key, Nlerp, RotationInterp, Slerp, SlerpPath, Track,
};
use crate::segment::Motion;
use egui::{Color32, Pos2, Rect, Stroke as Line, Ui, vec2};
use glam::Quat;

/// How the joints' angle keys are interpolated in the window.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Interpolation {
    /// The synthesizer's own: Hermite with its stored, auto-clamped tangents.
    #[default]
    Hermite,
    /// Hermite with Catmull–Rom tangents from the neighbouring keys.
    CatmullRom,
    /// Straight lines between keys.
    Linear,
    /// A clamped cubic B-spline whose control points are the keys.
    BSpline,
}

impl Interpolation {
    pub const ALL: [Interpolation; 4] = [
        Interpolation::Hermite,
        Interpolation::CatmullRom,
        Interpolation::Linear,
        Interpolation::BSpline,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Interpolation::Hermite => "Hermite",
            Interpolation::CatmullRom => "Catmull-Rom",
            Interpolation::Linear => "linear",
            Interpolation::BSpline => "B-spline",
        }
    }
}

/// How the root's turn is interpolated between its keys.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum RootInterp {
    #[default]
    Slerp,
    Nlerp,
}

/// Everything the curve panel's switches set.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct CurveView {
    pub joints: Interpolation,
    pub root: RootInterp,
    /// Keep every n-th key (1: all of them).
    pub every: usize,
}

impl Default for CurveView {
    fn default() -> Self {
        CurveView {
            joints: Interpolation::Hermite,
            root: RootInterp::Slerp,
            every: 1,
        }
    }
}

/// The keys kept at a spacing of `every`: every n-th, the last, and every
/// held (constant) key with the one after it, so holds stay holds.
fn thinned<T: crate::curves::TrackValue>(keys: &[Key<T>], every: usize) -> Vec<Key<T>> {
    let n = keys.len();
    keys.iter()
        .enumerate()
        .filter(|&(i, k)| {
            i % every.max(1) == 0
                || i + 1 == n
                || k.interp == Interp::Constant
                || (i > 0 && keys[i - 1].interp == Interp::Constant)
        })
        .map(|(_, k)| Key {
            tangent: if every > 1 { None } else { k.tangent },
            ..*k
        })
        .collect()
}

/// A track through the times of `like` with `value(t)`, interpolated by
/// Hermite with tangents the track computes (a dense resampling of some
/// other curve); `like`'s held keys stay held.
fn resampled(like: &[Key<f32>], value: impl Fn(f32) -> f32) -> Option<Track<f32>> {
    Track::new(
        like.iter()
            .map(|k| {
                let interp = if k.interp == Interp::Constant {
                    Interp::Constant
                } else {
                    Interp::Hermite
                };
                Key::new(k.time, value(k.time), interp)
            })
            .collect(),
    )
    .ok()
}

/// `keys` as a clamped cubic B-spline over their times: control point i is
/// key i's value, and the parameter runs with the keys' own spacing.
fn bspline_at(keys: &[Key<f32>]) -> Option<impl Fn(f32) -> f32 + '_> {
    let values: Vec<f32> = keys.iter().map(|k| k.value).collect();
    let spline = BSpline::clamped_uniform(3.min(values.len() - 1), &values).ok()?;
    let domain = spline.domain();
    let n = keys.len();
    Some(move |t: f32| {
        // The key index at time t, fractional, then the spline parameter.
        let i = keys.partition_point(|k| k.time <= t).clamp(1, n - 1);
        let (a, b) = (&keys[i - 1], &keys[i]);
        let f = (i - 1) as f32 + ((t - a.time) / (b.time - a.time).max(1e-6)).clamp(0.0, 1.0);
        spline.sample(domain.lerp(f / (n - 1) as f32))
    })
}

/// The root's turn between thinned keys, by slerp or nlerp of the
/// rotations about +z (slerp about one axis is the angle's own linear
/// interpolation; nlerp normalises the chord).
fn root_turn(keys: &[Key<f32>], how: RootInterp, t: f32) -> f32 {
    let n = keys.len();
    if t >= keys[n - 1].time {
        return keys[n - 1].value;
    }
    let i = keys.partition_point(|k| k.time <= t).clamp(1, n - 1);
    let (a, b) = (&keys[i - 1], &keys[i]);
    if a.interp == Interp::Constant {
        return a.value;
    }
    let u = ((t - a.time) / (b.time - a.time).max(1e-6)).clamp(0.0, 1.0);
    let (qa, qb) = (
        Quat::from_rotation_z(a.value),
        Quat::from_rotation_z(b.value),
    );
    let q = match how {
        RootInterp::Slerp => Slerp(SlerpPath::Shortest).interpolate(qa, qb, u),
        RootInterp::Nlerp => Nlerp(SlerpPath::Shortest).interpolate(qa, qb, u),
    };
    // Back to an angle, unwrapped against the first key's.
    a.value + crate::synth::wrap(2.0 * q.z.atan2(q.w) - a.value)
}

/// `clip` as the view asks: the joints' keys thinned and interpolated by
/// `view.joints` (held keys stay held), the root's turn by `view.root`;
/// the root's path stays as it is.
pub fn with_interpolation(clip: &Clip, view: CurveView) -> Clip {
    if view == CurveView::default() {
        return clip.clone();
    }
    let mut out = clip.clone();
    for (name, track) in &mut out.tracks {
        let AnyTrack::Scalar(t) = track else {
            continue;
        };
        let all = t.keys().to_vec();
        let keys = thinned(&all, view.every);
        if keys.len() < 2 {
            continue;
        }
        let new = if name == crate::synth::tracks::ROOT_ANGLE {
            resampled(&all, |time| root_turn(&keys, view.root, time))
        } else if name.starts_with("root.") {
            None
        } else if view.joints == Interpolation::BSpline {
            bspline_at(&keys).and_then(|b| resampled(&all, b))
        } else {
            let interp = match view.joints {
                Interpolation::CatmullRom => Interp::CatmullRom,
                Interpolation::Linear => Interp::Linear,
                _ => Interp::Hermite,
            };
            let keys: Vec<Key<f32>> = keys
                .iter()
                .map(|k| Key {
                    interp: if k.interp == Interp::Constant {
                        Interp::Constant
                    } else {
                        interp
                    },
                    ..*k
                })
                .collect();
            Track::new(keys).ok()
        };
        if let Some(new) = new {
            *t = new;
        }
    }
    out
}

/// The keys the view interpolates (thinned), to mark on the plot.
fn shown_keys(clip: &Clip, name: &str, every: usize) -> Vec<Key<f32>> {
    match clip.tracks.get(name) {
        Some(AnyTrack::Scalar(t)) => thinned(t.keys(), every),
        _ => Vec::new(),
    }
}

/// The curve panel (in the right-hand column): the joint shown and the
/// switches. Returns the joint and the switches when the person changed
/// them.
pub fn panel(
    ui: &mut Ui,
    session: &Session,
    joint: &str,
    view: CurveView,
    playhead: f32,
) -> (Option<String>, Option<CurveView>) {
    ui.heading("Curves");
    let clip = session.clip();
    let joints: Vec<&String> = clip
        .tracks
        .iter()
        .filter(|(_, t)| matches!(t, AnyTrack::Scalar(_)))
        .map(|(n, _)| n)
        .collect();
    let mut chosen = joint.to_string();
    if !joints.iter().any(|n| n.as_str() == joint)
        && let Some(first) = joints
            .iter()
            .find(|n| n.contains("knee"))
            .or(joints.first())
    {
        chosen = (*first).clone();
    }
    egui::ComboBox::from_label("joint")
        .selected_text(chosen.clone())
        .show_ui(ui, |ui| {
            for name in &joints {
                ui.selectable_value(&mut chosen, (*name).clone(), name.as_str());
            }
        });
    let mut switches = view;
    ui.horizontal_wrapped(|ui| {
        for how in Interpolation::ALL {
            ui.radio_value(&mut switches.joints, how, how.name());
        }
    });
    ui.horizontal(|ui| {
        ui.label("root");
        ui.radio_value(&mut switches.root, RootInterp::Slerp, "slerp");
        ui.radio_value(&mut switches.root, RootInterp::Nlerp, "nlerp");
    });
    ui.horizontal(|ui| {
        ui.label("keys: every");
        for n in [1, 2, 4, 8] {
            ui.radio_value(&mut switches.every, n, n.to_string());
        }
    });
    if let Some(AnyTrack::Scalar(track)) = clip.tracks.get(&chosen) {
        ui.small("angle (rad) over clip time; dots: keys");
        let keys = shown_keys(clip, &chosen, switches.every);
        let duration = clip.duration.max(1e-3);
        if switches == CurveView::default() {
            plot_track(ui, track, &keys, duration, playhead);
        } else {
            let mut one = Clip::new(clip.duration);
            one.tracks
                .insert(chosen.clone(), AnyTrack::Scalar(track.clone()));
            let shown = with_interpolation(&one, switches);
            if let Some(AnyTrack::Scalar(track)) = shown.tracks.get(&chosen) {
                plot_track(ui, track, &keys, duration, playhead);
            }
        }
    }
    let settings = session.settings();
    let under = session.motions().iter().find(|m| {
        settings.is_some_and(|s| s.clip_time(m.t0) <= playhead && playhead <= s.clip_time(m.t1))
    });
    match under.or(session.motions().last()) {
        Some(m) => {
            ui.small(format!("pen timing s(t) of this {}", m.kind));
            plot_timing(ui, m);
        }
        None => {
            ui.small("Doodle to see the pen's timing s(t).");
        }
    }
    (
        (chosen != joint).then_some(chosen),
        (switches != view).then_some(switches),
    )
}

fn plot_area(ui: &mut Ui, height: f32) -> (Rect, egui::Painter) {
    let (rect, _) =
        ui.allocate_exact_size(vec2(ui.available_width(), height), egui::Sense::hover());
    let painter = ui.painter_at(rect);
    painter.rect_filled(rect, 2.0, Color32::from_gray(30));
    (rect, painter)
}

/// The track sampled across the clip, its keys as dots, the playhead.
fn plot_track(ui: &mut Ui, track: &Track<f32>, keys: &[Key<f32>], duration: f32, playhead: f32) {
    let (rect, painter) = plot_area(ui, 90.0);
    let (lo, hi) = keys
        .iter()
        .fold((f32::INFINITY, f32::NEG_INFINITY), |(lo, hi), k| {
            (lo.min(k.value), hi.max(k.value))
        });
    let span = (hi - lo).max(1e-3);
    let at = |t: f32, v: f32| {
        Pos2::new(
            rect.left() + t / duration * rect.width(),
            rect.bottom() - 4.0 - (v - lo) / span * (rect.height() - 8.0),
        )
    };
    let n = (rect.width() as usize).max(2);
    let points: Vec<Pos2> = (0..=n)
        .map(|i| {
            let t = duration * i as f32 / n as f32;
            at(t, track.sample(t))
        })
        .collect();
    painter.add(egui::Shape::line(
        points,
        Line::new(1.5, Color32::LIGHT_BLUE),
    ));
    for k in keys {
        painter.circle_filled(at(k.time, k.value), 1.5, Color32::from_rgb(255, 200, 80));
    }
    let x = at(playhead, lo).x;
    Live::new(ui.ctx(), painter.clip_rect()).line(
        Pos2::new(x, rect.top()),
        Pos2::new(x, rect.bottom()),
        Line::new(1.0, Color32::WHITE),
    );
}

/// The fraction of the gesture's path drawn against the fraction of its
/// time: the timing the character's motion follows.
fn plot_timing(ui: &mut Ui, m: &Motion) {
    let (rect, painter) = plot_area(ui, 70.0);
    let (Some(first), Some(last)) = (m.progress.first(), m.progress.last()) else {
        return;
    };
    let dt = (last.0 - first.0).max(1e-9);
    let ds = (last.1 - first.1).max(1e-6);
    let at = |t: f64, s: f32| {
        Pos2::new(
            rect.left() + ((t - first.0) / dt) as f32 * rect.width(),
            rect.bottom() - (s - first.1) / ds * rect.height(),
        )
    };
    painter.line_segment(
        [rect.left_bottom(), rect.right_top()],
        Line::new(1.0, Color32::from_gray(70)),
    );
    let points: Vec<Pos2> = m.progress.iter().map(|&(t, s)| at(t, s)).collect();
    painter.add(egui::Shape::line(
        points,
        Line::new(1.5, kind_colour(m.kind)),
    ));
}

#[cfg(test)]
mod tests {
    use super::*;

    fn clip() -> Clip {
        let mut clip = Clip::new(3.0);
        let keys = vec![
            Key::new(0.0, 0.0, Interp::Hermite),
            Key::new(1.0, 1.0, Interp::Hermite),
            Key::new(2.0, 0.0, Interp::Constant),
            Key::new(3.0, 2.0, Interp::Hermite),
        ];
        clip.tracks.insert(
            "knee".into(),
            AnyTrack::Scalar(Track::new(keys.clone()).unwrap()),
        );
        clip.tracks.insert(
            "root.angle".into(),
            AnyTrack::Scalar(Track::new(keys).unwrap()),
        );
        clip
    }

    fn view(joints: Interpolation) -> CurveView {
        CurveView {
            joints,
            ..CurveView::default()
        }
    }

    fn sample(c: &Clip, name: &str, t: f32) -> f32 {
        match &c.tracks[name] {
            AnyTrack::Scalar(tr) => tr.sample(t),
            _ => unreachable!(),
        }
    }

    fn interps(clip: &Clip, name: &str) -> Vec<Interp> {
        match &clip.tracks[name] {
            AnyTrack::Scalar(t) => t.keys().iter().map(|k| k.interp).collect(),
            _ => unreachable!(),
        }
    }

    #[test]
    fn switching_changes_joints_not_holds_and_keeps_the_roots_keys() {
        let c = with_interpolation(&clip(), view(Interpolation::Linear));
        assert_eq!(
            interps(&c, "knee"),
            [
                Interp::Linear,
                Interp::Linear,
                Interp::Constant,
                Interp::Linear
            ]
        );
        for t in [0.0, 1.0, 2.0, 3.0] {
            assert!((sample(&c, "root.angle", t) - sample(&clip(), "root.angle", t)).abs() < 1e-5);
        }
        assert_eq!(with_interpolation(&clip(), CurveView::default()), clip());
    }

    #[test]
    fn the_motion_changes_between_keys_and_not_at_them() {
        let a = with_interpolation(&clip(), view(Interpolation::Linear));
        let b = with_interpolation(&clip(), view(Interpolation::CatmullRom));
        assert_eq!(sample(&a, "knee", 1.0), sample(&b, "knee", 1.0));
        assert!((sample(&a, "knee", 0.5) - 0.5).abs() < 1e-6);
        assert!((sample(&a, "knee", 0.5) - sample(&b, "knee", 0.5)).abs() > 1e-4);
    }

    /// A knee keyed 0, 1, 0, 1, ... every 0.1 s.
    fn zigzag() -> Clip {
        let mut clip = Clip::new(1.0);
        let keys = (0..=10)
            .map(|i| Key::new(i as f32 * 0.1, (i % 2) as f32, Interp::Hermite))
            .collect();
        clip.tracks
            .insert("knee".into(), AnyTrack::Scalar(Track::new(keys).unwrap()));
        clip
    }

    #[test]
    fn a_b_spline_starts_and_ends_on_its_keys_and_cuts_the_ones_between() {
        let c = with_interpolation(&zigzag(), view(Interpolation::BSpline));
        assert!(sample(&c, "knee", 0.0).abs() < 1e-5);
        assert!(sample(&c, "knee", 1.0).abs() < 1e-5);
        for i in 2..9 {
            let v = sample(&c, "knee", i as f32 * 0.1);
            // Inside the keys' hull, and clearly off the key itself.
            assert!((0.0..=1.0).contains(&v), "{v}");
            assert!((v - (i % 2) as f32).abs() > 0.2, "key {i}: {v}");
        }
    }

    #[test]
    fn thinning_keeps_every_nth_key_and_nlerp_differs_from_slerp_between_them() {
        // A root turning a quarter turn every 0.1 s.
        let mut clip = Clip::new(0.8);
        let keys = (0..=8)
            .map(|i| Key::new(i as f32 * 0.1, i as f32 * 0.4, Interp::Hermite))
            .collect();
        clip.tracks.insert(
            "root.angle".into(),
            AnyTrack::Scalar(Track::new(keys).unwrap()),
        );
        let at = |root, t| {
            let v = CurveView {
                root,
                every: 4,
                ..CurveView::default()
            };
            sample(&with_interpolation(&clip, v), "root.angle", t)
        };
        // At the kept keys (0, 0.4, 0.8 s) both agree with the clip.
        for t in [0.0, 0.4, 0.8] {
            assert!((at(RootInterp::Slerp, t) - t * 4.0).abs() < 1e-4);
            assert!((at(RootInterp::Nlerp, t) - t * 4.0).abs() < 1e-4);
        }
        // Between them slerp turns evenly (1.6 rad per 0.4 s) and nlerp
        // does not.
        assert!((at(RootInterp::Slerp, 0.1) - 0.4).abs() < 1e-3);
        // (nlerp's half-angle at u: atan2(u sin 0.8, 1 − u + u cos 0.8),
        // so 0.384 rad here, not 0.4.)
        assert!((at(RootInterp::Nlerp, 0.1) - 0.3837).abs() < 1e-3);
    }
}

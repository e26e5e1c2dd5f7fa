//! The lesson on screen: the selected joint's angle over clip time with
//! its keys marked, the pen-derived timing curve s(t) of the motion under
//! the playhead, and a switch of the joints' interpolation to see the
//! motion change (a view setting: the file and exports keep the clip's own
//! Hermite keys).

use super::window::App;
use crate::curves::{AnyTrack, Clip, Interp, Track};
use crate::segment::Motion;
use egui::{Color32, Pos2, Rect, Stroke as Line, Ui, vec2};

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
}

impl Interpolation {
    pub const ALL: [Interpolation; 3] = [
        Interpolation::Hermite,
        Interpolation::CatmullRom,
        Interpolation::Linear,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Interpolation::Hermite => "Hermite",
            Interpolation::CatmullRom => "Catmull-Rom",
            Interpolation::Linear => "linear",
        }
    }

    fn interp(self) -> Interp {
        match self {
            Interpolation::Hermite => Interp::Hermite,
            Interpolation::CatmullRom => Interp::CatmullRom,
            Interpolation::Linear => Interp::Linear,
        }
    }
}

/// `clip` with every joint-angle key that is not held (constant)
/// interpolated as `how`; the root's position and turn stay as they are.
pub fn with_interpolation(clip: &Clip, how: Interpolation) -> Clip {
    if how == Interpolation::Hermite {
        return clip.clone();
    }
    let mut out = clip.clone();
    for (name, track) in &mut out.tracks {
        if name.starts_with("root.") {
            continue;
        }
        if let AnyTrack::Scalar(t) = track {
            let keys = t
                .keys()
                .iter()
                .map(|k| {
                    let mut k = *k;
                    if k.interp != Interp::Constant {
                        k.interp = how.interp();
                    }
                    k
                })
                .collect();
            if let Ok(new) = Track::new(keys) {
                *t = new;
            }
        }
    }
    out
}

impl App {
    /// The curve panel (in the right-hand column).
    pub(super) fn curve_panel(&mut self, ui: &mut Ui) {
        ui.heading("Curves");
        let clip = self.session.clip().clone();
        let joints: Vec<String> = clip
            .tracks
            .iter()
            .filter(|(_, t)| matches!(t, AnyTrack::Scalar(_)))
            .map(|(n, _)| n.clone())
            .collect();
        if !joints.contains(&self.curve_joint)
            && let Some(first) = joints
                .iter()
                .find(|n| n.contains("knee"))
                .or(joints.first())
        {
            self.curve_joint = first.clone();
        }
        egui::ComboBox::from_label("joint")
            .selected_text(self.curve_joint.clone())
            .show_ui(ui, |ui| {
                for name in &joints {
                    ui.selectable_value(&mut self.curve_joint, name.clone(), name);
                }
            });
        ui.horizontal(|ui| {
            for how in Interpolation::ALL {
                ui.radio_value(&mut self.interpolation, how, how.name());
            }
        });
        let shown = with_interpolation(&clip, self.interpolation);
        if let Some(AnyTrack::Scalar(track)) = shown.tracks.get(&self.curve_joint) {
            ui.small("angle (rad) over clip time; dots: keys");
            plot_track(ui, track, shown.duration.max(1e-3), self.playhead.t);
        }
        let settings = self.session.settings();
        let t = self.playhead.t;
        let under =
            self.session.motions().iter().find(|m| {
                settings.is_some_and(|s| s.clip_time(m.t0) <= t && t <= s.clip_time(m.t1))
            });
        match under.or(self.session.motions().last()) {
            Some(m) => {
                ui.small(format!("pen timing s(t) of this {}", m.kind));
                plot_timing(ui, m);
            }
            None => {
                ui.small("Doodle to see the pen's timing s(t).");
            }
        }
    }
}

fn plot_area(ui: &mut Ui, height: f32) -> (Rect, egui::Painter) {
    let (rect, _) =
        ui.allocate_exact_size(vec2(ui.available_width(), height), egui::Sense::hover());
    let painter = ui.painter_at(rect);
    painter.rect_filled(rect, 2.0, Color32::from_gray(30));
    (rect, painter)
}

/// The track sampled across the clip, its keys as dots, the playhead.
fn plot_track(ui: &mut Ui, track: &Track<f32>, duration: f32, playhead: f32) {
    let (rect, painter) = plot_area(ui, 90.0);
    let keys = track.keys();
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
    painter.line_segment(
        [Pos2::new(x, rect.top()), Pos2::new(x, rect.bottom())],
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
        Line::new(1.5, super::ui::kind_colour(m.kind)),
    ));
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::curves::Key;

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

    fn interps(clip: &Clip, name: &str) -> Vec<Interp> {
        match &clip.tracks[name] {
            AnyTrack::Scalar(t) => t.keys().iter().map(|k| k.interp).collect(),
            _ => unreachable!(),
        }
    }

    #[test]
    fn switching_changes_joints_not_holds_or_the_root() {
        let c = with_interpolation(&clip(), Interpolation::Linear);
        assert_eq!(
            interps(&c, "knee"),
            [
                Interp::Linear,
                Interp::Linear,
                Interp::Constant,
                Interp::Linear
            ]
        );
        assert_eq!(interps(&c, "root.angle"), interps(&clip(), "root.angle"));
        assert_eq!(with_interpolation(&clip(), Interpolation::Hermite), clip());
    }

    #[test]
    fn the_motion_changes_between_keys_and_not_at_them() {
        let sample = |c: &Clip, t| match &c.tracks["knee"] {
            AnyTrack::Scalar(tr) => tr.sample(t),
            _ => unreachable!(),
        };
        let a = with_interpolation(&clip(), Interpolation::Linear);
        let b = with_interpolation(&clip(), Interpolation::CatmullRom);
        assert_eq!(sample(&a, 1.0), sample(&b, 1.0));
        assert!((sample(&a, 0.5) - 0.5).abs() < 1e-6);
        assert!((sample(&a, 0.5) - sample(&b, 0.5)).abs() > 1e-4);
    }
}

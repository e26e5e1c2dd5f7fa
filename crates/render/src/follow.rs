//! The follow camera (`doodle render --follow`): it keeps the character in
//! the middle of the picture horizontally and never moves vertically, so a
//! crouch or a jump shows as the body moving against a still ground line.
//!
//! - **Across**, the camera looks at the pelvis's x averaged over a window
//!   of ±[`SMOOTHING`] s of clip time (triangular weights), so a step's
//!   surge or a stop does not jerk the picture. It is a function of clip
//!   time alone: a PNG at `--at T` is the frame of a GIF at T.
//! - **Up and down**, the ground stays on one row, [`GROUND_ROW`] of the
//!   way down the picture.
//! - **Scale**: the picture's height spans [`FRAMED_HEIGHTS`] character
//!   heights H, or more when the clip's highest jump would leave it, one
//!   scale for the whole clip, whatever `--size` is.
//!
//! (Terrain, where a surface under the character might lift the camera,
//! is not in this format version.)

use super::view::Camera;
use doodle_curves::{AnyTrack, Clip, Curve, Track};
use doodle_synth::tracks::ROOT_POSITION;
use glam::Vec2;

/// Seconds of clip time either side that the camera's x averages over.
pub const SMOOTHING: f32 = 0.5;
/// How far down the picture the ground line lies (0 top, 1 bottom).
pub const GROUND_ROW: f32 = 0.8;
/// The picture's height in character heights H.
pub const FRAMED_HEIGHTS: f32 = 3.0;
/// How far the character reaches above its pelvis, in H, for the room a
/// jump needs (the head and raised hands, with a margin).
const REACH_ABOVE_PELVIS: f32 = 0.7;
/// Samples of the pelvis's x in the smoothing window.
const TAPS: usize = 21;

/// The camera of one clip.
#[derive(Clone, Debug, PartialEq)]
pub struct Follow {
    /// The pelvis position, as the clip keys it (None: the clip has no
    /// root; the camera then looks at the pose it is given).
    root: Option<Track<Vec2>>,
    duration: f32,
    ground: f32,
    /// Canvas px the picture's height spans.
    span: f32,
}

impl Follow {
    /// The camera for `clip`, over `ground`, for a character `height` px
    /// tall.
    pub fn new(clip: &Clip, ground: f32, height: f32) -> Follow {
        let root = match clip.tracks.get(ROOT_POSITION) {
            Some(AnyTrack::Vec2(track)) if !track.keys().is_empty() => Some(track.clone()),
            _ => None,
        };
        let height = if height.is_finite() && height > 0.0 {
            height
        } else {
            1.0
        };
        let duration = if clip.duration.is_finite() {
            clip.duration.max(0.0)
        } else {
            0.0
        };
        // The room the clip needs above the ground: its highest pelvis
        // (smallest y, sampled at 30 Hz) plus the reach above it.
        let highest = root.as_ref().map_or(ground, |track| {
            let steps = (duration * 30.0).ceil() as usize;
            (0..=steps)
                .map(|k| track.sample(k as f32 / 30.0).y)
                .filter(|y| y.is_finite())
                .fold(ground, f32::min)
        });
        let room = (ground - highest) + REACH_ABOVE_PELVIS * height;
        let span = (FRAMED_HEIGHTS * height).max(room / GROUND_ROW);
        Follow {
            root,
            duration,
            ground,
            span,
        }
    }

    /// Canvas px the picture's height spans: the same in every frame.
    pub fn span(&self) -> f32 {
        self.span
    }

    /// The camera at clip time `t`; `pelvis` is the pose's, for a clip with
    /// no root track.
    pub fn camera(&self, t: f32, pelvis: Vec2) -> Camera {
        let x = match &self.root {
            Some(track) => {
                let mut cursor = track.cursor();
                let (mut sum, mut weights) = (0.0f32, 0.0f32);
                for k in 0..TAPS {
                    // Across the window, −1 to 1 (ends excluded), weighed
                    // most at the middle.
                    let u = (2 * k + 1) as f32 / TAPS as f32 - 1.0;
                    let at = (t + u * SMOOTHING).clamp(0.0, self.duration);
                    let w = 1.0 - u.abs();
                    sum += w * cursor.sample(at).x;
                    weights += w;
                }
                sum / weights
            }
            None => pelvis.x,
        };
        let x = if x.is_finite() { x } else { pelvis.x };
        Camera::Follow {
            centre: Vec2::new(x, self.ground - (GROUND_ROW - 0.5) * self.span),
            height: self.span,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use doodle_curves::{Interp, Key};

    fn clip_of(points: &[(f32, Vec2)]) -> Clip {
        let keys = points
            .iter()
            .map(|&(t, p)| Key::new(t, p, Interp::Linear))
            .collect();
        let mut clip = Clip::new(points.last().unwrap().0);
        clip.tracks.insert(
            ROOT_POSITION.into(),
            AnyTrack::Vec2(Track::new(keys).unwrap()),
        );
        clip
    }

    fn centre(camera: Camera) -> (Vec2, f32) {
        match camera {
            Camera::Follow { centre, height } => (centre, height),
            Camera::Fit => panic!("a follow camera"),
        }
    }

    #[test]
    fn a_jump_moves_the_camera_along_but_never_up() {
        // Stand, crouch, fly 100 px up and 200 px along, land.
        let ground = 600.0;
        let clip = clip_of(&[
            (0.0, Vec2::new(100.0, 520.0)),
            (1.0, Vec2::new(100.0, 540.0)),
            (1.5, Vec2::new(200.0, 420.0)),
            (2.0, Vec2::new(300.0, 520.0)),
            (3.0, Vec2::new(300.0, 520.0)),
        ]);
        let follow = Follow::new(&clip, ground, 160.0);
        let mut xs = Vec::new();
        for k in 0..=30 {
            let (c, h) = centre(follow.camera(k as f32 * 0.1, Vec2::ZERO));
            assert_eq!(h, follow.span());
            assert_eq!(c.y, ground - 0.3 * follow.span(), "at frame {k}");
            xs.push(c.x);
        }
        assert!(xs.windows(2).all(|w| w[1] >= w[0] - 1e-3), "{xs:?}");
        assert!((xs[0] - 100.0).abs() < 1.0 && (xs[30] - 300.0).abs() < 1.0);
        // Smoothed: the camera starts to move before the take-off.
        assert!(xs[9] > 100.5, "{xs:?}");
    }

    #[test]
    fn the_picture_is_three_heights_tall_unless_a_jump_needs_more() {
        let low = clip_of(&[(0.0, Vec2::new(0.0, 520.0)), (1.0, Vec2::new(50.0, 500.0))]);
        assert_eq!(Follow::new(&low, 600.0, 160.0).span(), 480.0);
        // A pelvis 400 px up needs 400 + 80 + 0.7 H above the ground.
        let high = clip_of(&[(0.0, Vec2::new(0.0, 520.0)), (1.0, Vec2::new(0.0, 120.0))]);
        let span = Follow::new(&high, 600.0, 160.0).span();
        assert!((span - (480.0 + 112.0) / GROUND_ROW).abs() < 1e-3, "{span}");
    }

    #[test]
    fn a_clip_without_a_root_looks_at_the_pose() {
        let follow = Follow::new(&Clip::new(2.0), 600.0, f32::NAN);
        let (c, h) = centre(follow.camera(1.0, Vec2::new(321.0, 9.0)));
        assert_eq!(c.x, 321.0);
        assert!(h.is_finite() && h > 0.0);
    }
}

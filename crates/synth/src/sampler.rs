//! Reading poses back from a clip: what the renderer, the exports and the
//! tests see. A [`Sampler`] holds a cursor per track, so playback at
//! increasing times costs O(1) per track and frame.

use super::{angle_track, tracks};
use doodle_character::{Bone, Pose};
use doodle_curves::{AnyTrack, Clip, Track, TrackCursor};
use glam::Vec2;

/// Samples a clip made by the synthesizer, frame after frame.
pub struct Sampler<'a> {
    position: Option<TrackCursor<'a, Vec2>>,
    angles: Vec<(Bone, TrackCursor<'a, f32>)>,
}

impl<'a> Sampler<'a> {
    pub fn new(clip: &'a Clip) -> Sampler<'a> {
        let scalar = |name: &str| match clip.tracks.get(name) {
            Some(AnyTrack::Scalar(t)) => Some(t),
            _ => None,
        };
        let position = match clip.tracks.get(tracks::ROOT_POSITION) {
            Some(AnyTrack::Vec2(t)) => Some(t.cursor()),
            _ => None,
        };
        let angles = Bone::ALL
            .into_iter()
            .filter_map(|b| {
                let name = angle_track(b).unwrap_or(tracks::ROOT_ANGLE);
                scalar(name).map(|t: &'a Track<f32>| (b, t.cursor()))
            })
            .collect();
        Sampler { position, angles }
    }

    /// The pose at clip time t (clamped to the clip).
    pub fn pose(&mut self, t: f32) -> Pose {
        let root = self.position.as_mut().map_or(Vec2::ZERO, |c| c.sample(t));
        let mut pose = Pose::at(root);
        for (bone, cursor) in &mut self.angles {
            pose.set_angle(*bone, cursor.sample(t));
        }
        pose
    }
}

/// The pose at clip time t, for one-off lookups.
pub fn pose_at(clip: &Clip, t: f32) -> Pose {
    Sampler::new(clip).pose(t)
}

//! A sketch's animation as pictures: the character's strokes become a
//! [`Rig`], the clip's poses become [`RigPose`]s, and each frame is the paper,
//! the terrain (when the sketch has any), the ground, the doodle's trail and the character (with onion-skin ghosts
//! on request). `doodle render` and the window draw through this.

use super::follow::Follow;
use super::{
    Background, Camera, Figure, Frame, MeshHandle, RenderError, Renderer, TrailDraw, View,
};
use doodle_character::{Bone, Character, Skeleton};
use doodle_curves::Clip;
use doodle_figure::{Mesh, MeshOptions, RigPose, Skinning, pose_of, rig_of};
use doodle_sketch::{Sketch, Stroke};
use doodle_synth::Sampler;
use glam::Vec2;

/// How to picture an animation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Look {
    pub skinning: Skinning,
    /// Follow the character along the ground ([`Follow`]) instead of
    /// showing the whole canvas.
    pub follow: bool,
    /// Ghost poses before and after, each this many frames apart.
    pub onion: u32,
    /// Seconds between ghosts.
    pub onion_step: f32,
    pub transparent: bool,
}

impl Default for Look {
    fn default() -> Self {
        Look {
            skinning: Skinning::Dqs,
            follow: false,
            onion: 0,
            onion_step: 1.0 / 15.0,
            transparent: false,
        }
    }
}

/// Why an animation could not be pictured.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum FilmError {
    #[error(transparent)]
    Mesh(#[from] doodle_figure::MeshError),
    #[error(transparent)]
    Render(#[from] RenderError),
}

/// An animation ready to draw: its meshes on the GPU and its clip.
pub struct Film {
    skeleton: Skeleton,
    clip: Clip,
    canvas: Vec2,
    ground: f32,
    figure: MeshHandle,
    trail: Option<MeshHandle>,
    /// The world's strokes ([`Mesh::terrain`]), when the sketch has any.
    terrain: Option<MeshHandle>,
    follow: Follow,
}

impl Film {
    /// Uploads the character's mesh, the doodle's trail and the terrain.
    pub fn new(
        renderer: &mut Renderer,
        sketch: &Sketch,
        character: &Character,
        clip: Clip,
    ) -> Result<Film, FilmError> {
        let options = MeshOptions::default();
        let mesh = Mesh::from_rig(&rig_of(character), &options)?;
        let figure = renderer.upload_mesh(&mesh)?;
        let origin = sketch.doodle_start().map_or(0.0, |s| s.t);
        let strokes: Vec<Stroke> = sketch.motion.clone();
        let trail = if strokes.is_empty() {
            None
        } else {
            let mesh = Mesh::trail(&strokes, origin, &options)?;
            Some(renderer.upload_mesh(&mesh)?)
        };
        let terrain = if sketch.terrain.is_empty() {
            None
        } else {
            let mesh = Mesh::terrain(
                &sketch.terrain,
                sketch.ground,
                sketch.canvas.height,
                &options,
            )?;
            Some(renderer.upload_mesh(&mesh)?)
        };
        Ok(Film {
            terrain,
            skeleton: character.skeleton.clone(),
            follow: Follow::new(&clip, sketch.ground, character.height),
            clip,
            canvas: Vec2::new(sketch.canvas.width, sketch.canvas.height),
            ground: sketch.ground,
            figure,
            trail,
        })
    }

    /// Frees the film's meshes on the renderer (the window makes a new film
    /// whenever the doodle or the clip changes).
    pub fn release(self, renderer: &mut Renderer) {
        renderer.remove_mesh(self.figure);
        if let Some(trail) = self.trail {
            renderer.remove_mesh(trail);
        }
        if let Some(terrain) = self.terrain {
            renderer.remove_mesh(terrain);
        }
    }

    pub fn clip(&self) -> &Clip {
        &self.clip
    }

    /// The character's pose at clip time t.
    pub fn pose(&self, sampler: &mut Sampler, t: f32) -> RigPose {
        pose_of(&self.skeleton, &sampler.pose(t))
    }

    /// Draws clip time `t` through `draw`, the trail shown up to
    /// `trail_until` (seconds of clip time; infinite for all of it).
    pub fn frame<R>(
        &self,
        t: f32,
        trail_until: f32,
        look: &Look,
        draw: impl FnOnce(&Frame) -> R,
    ) -> R {
        let n = look.onion as usize;
        let mut sampler = Sampler::new(&self.clip);
        let mut pose_at = |t: f32| self.pose(&mut sampler, t);
        // Ghosts before, in time order, then the pose, then ghosts after (the
        // sampler's cursor only moves forward, so ask in time order).
        let before: Vec<RigPose> = (1..=n)
            .rev()
            .map(|k| pose_at(t - k as f32 * look.onion_step))
            .collect();
        let current = pose_at(t);
        let after: Vec<RigPose> = (1..=n)
            .map(|k| pose_at(t + k as f32 * look.onion_step))
            .collect();
        let figures: Vec<Figure> =
            super::gpu::onion_skin(self.figure, &before, &current, &after, look.skinning, 0.35);
        // The torso's frame starts at the pelvis.
        let centre = current.bones[Bone::Torso as usize].translation;
        let view = View {
            canvas: self.canvas,
            camera: if look.follow {
                self.follow.camera(t, centre)
            } else {
                Camera::Fit
            },
        };
        let frame = Frame {
            view,
            background: if look.transparent {
                Background::Transparent
            } else {
                Background::Paper
            },
            ground: Some(self.ground),
            terrain: self.terrain,
            trail: self.trail.map(|mesh| TrailDraw {
                mesh,
                until: trail_until,
            }),
            figures: &figures,
        };
        draw(&frame)
    }
}

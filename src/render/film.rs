//! A sketch's animation as pictures: the character's strokes become a
//! [`Rig`], the clip's poses become [`Pose`]s, and each frame is the paper,
//! the ground, the doodle's trail and the character (with onion-skin ghosts
//! on request). `doodle render` and the window draw through this.

use super::follow::Follow;
use super::{
    Background, Camera, Figure, Frame, Mesh, MeshHandle, MeshOptions, Pose, RenderError, Renderer,
    Rig, RigBone, RigStroke, Rigid2, Side, Skinning, StrokeKind, TrailDraw, View,
};
use crate::character::{self, Bone, Character, Skeleton};
use crate::curves::Clip;
use crate::sketch::{Sketch, Stroke};
use crate::synth::Sampler;
use glam::Vec2;

/// The renderer's rig of a character read from `strokes` (the sketch's
/// character strokes, or the built-in character's).
///
/// The character stage's angles turn counter-clockwise on screen, the
/// renderer's clockwise (a rotation about +z into the screen), hence the
/// sign.
pub fn rig_of(character: &Character) -> Rig {
    let skeleton = &character.skeleton;
    let bones = Bone::ALL
        .iter()
        .map(|&b| RigBone {
            name: b.as_str().into(),
            parent: b.parent().map(|p| p as usize),
            rest: rigid(skeleton.bone(b).frame),
        })
        .collect();
    let detail = |stroke: usize| character.details.iter().any(|d| d.stroke == stroke);
    let strokes = character
        .bindings
        .iter()
        .map(|binding| {
            let frame = skeleton.bone(binding.bone).frame;
            RigStroke {
                points: binding.points.iter().map(|&p| frame.to_world(p)).collect(),
                bone: binding.bone as usize,
                side: match binding.bone.side() {
                    Some(character::Side::Near) => Side::Near,
                    Some(character::Side::Far) => Side::Far,
                    None => Side::Center,
                },
                kind: if detail(binding.stroke) {
                    StrokeKind::Detail
                } else {
                    StrokeKind::Link
                },
            }
        })
        .collect();
    Rig { bones, strokes }
}

fn rigid(frame: character::BoneFrame) -> Rigid2 {
    Rigid2 {
        angle: -frame.angle,
        translation: frame.origin,
    }
}

/// The renderer's pose of a character's pose: every bone's world frame.
pub fn pose_of(skeleton: &Skeleton, pose: &character::Pose) -> Pose {
    let posed = skeleton.forward(pose);
    Pose {
        bones: posed.frames.iter().map(|&f| rigid(f)).collect(),
    }
}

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
    Mesh(#[from] super::MeshError),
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
    follow: Follow,
}

impl Film {
    /// Uploads the character's mesh and the doodle's trail.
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
        Ok(Film {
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
    }

    pub fn clip(&self) -> &Clip {
        &self.clip
    }

    /// The character's pose at clip time t.
    pub fn pose(&self, sampler: &mut Sampler, t: f32) -> Pose {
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
        let before: Vec<Pose> = (1..=n)
            .rev()
            .map(|k| pose_at(t - k as f32 * look.onion_step))
            .collect();
        let current = pose_at(t);
        let after: Vec<Pose> = (1..=n)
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
            trail: self.trail.map(|mesh| TrailDraw {
                mesh,
                until: trail_until,
            }),
            figures: &figures,
        };
        draw(&frame)
    }
}

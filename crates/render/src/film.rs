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
    /// The doodle's strokes, a mesh each (a finished stroke adds one).
    trail: Vec<MeshHandle>,
    /// The world's strokes ([`Mesh::terrain`]), when the sketch has any.
    terrain: Option<MeshHandle>,
    follow: Follow,
    /// What the meshes were made from, for [`Film::remake`].
    sources: Sources,
}

/// What a film's meshes are made from. While the pen moves, each gesture
/// that turns final changes the clip and nothing here: the window's film
/// then keeps its meshes ([`Film::remake`]), so the renderer sees the same
/// meshes and redraws only where the character moves
/// (`Offscreen::submit_changed`), not the whole canvas.
#[derive(Clone, Debug, PartialEq)]
struct Sources {
    character: Character,
    /// The finished doodle strokes (the trail's).
    motion: Vec<Stroke>,
    /// The terrain's strokes, the ground line and the canvas height it
    /// fills down to.
    terrain: (Vec<Stroke>, f32, f32),
}

impl Sources {
    fn of(sketch: &Sketch, character: &Character) -> Sources {
        Sources {
            character: character.clone(),
            motion: sketch.motion.clone(),
            terrain: (sketch.terrain.clone(), sketch.ground, sketch.canvas.height),
        }
    }
}

impl Film {
    /// Uploads the character's mesh, the doodle's trail and the terrain.
    pub fn new(
        renderer: &mut Renderer,
        sketch: &Sketch,
        character: &Character,
        clip: Clip,
    ) -> Result<Film, FilmError> {
        let sources = Sources::of(sketch, character);
        let figure = upload_figure(renderer, character)?;
        let mut trail = Vec::new();
        if let Err(e) = upload_trail(renderer, sketch, &mut trail) {
            release(renderer, [figure].into_iter().chain(trail));
            return Err(e);
        }
        let terrain = match upload_terrain(renderer, sketch) {
            Ok(terrain) => terrain,
            Err(e) => {
                release(renderer, [figure].into_iter().chain(trail));
                return Err(e);
            }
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
            sources,
        })
    }

    /// The film of `sketch`, `character` and `clip`, made from this one:
    /// each mesh whose sources are unchanged is kept on the renderer (and
    /// the renderer's generation with it), the others are uploaded anew.
    /// The window remakes its film so whenever the session changes.
    pub fn remake(
        self,
        renderer: &mut Renderer,
        sketch: &Sketch,
        character: &Character,
        clip: Clip,
    ) -> Result<Film, FilmError> {
        let sources = Sources::of(sketch, character);
        if sources.character != self.sources.character || sources.terrain != self.sources.terrain {
            // Rarely (a character or world stroke): all of it anew.
            self.release(renderer);
            return Film::new(renderer, sketch, character, clip);
        }
        let mut film = self;
        if sources.motion != film.sources.motion {
            // A finished doodle stroke adds its mesh, and the strokes before
            // keep theirs (the window then draws only where it lies); any
            // other change (an undo, a cut) makes the trail anew.
            let old = &film.sources.motion;
            if !sources.motion.starts_with(old) {
                release(renderer, film.trail.drain(..));
            }
            if let Err(e) = upload_trail(renderer, sketch, &mut film.trail) {
                film.release(renderer);
                return Err(e);
            }
        }
        film.follow = Follow::new(&clip, sketch.ground, character.height);
        film.clip = clip;
        film.canvas = Vec2::new(sketch.canvas.width, sketch.canvas.height);
        film.sources = sources;
        Ok(film)
    }

    /// Frees the film's meshes on the renderer (the window makes a new film
    /// whenever the doodle or the clip changes).
    pub fn release(self, renderer: &mut Renderer) {
        release(
            renderer,
            [self.figure]
                .into_iter()
                .chain(self.trail)
                .chain(self.terrain),
        );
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
        let trail: Vec<TrailDraw> = self
            .trail
            .iter()
            .map(|&mesh| TrailDraw {
                mesh,
                until: trail_until,
            })
            .collect();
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
            trail: &trail,
            figures: &figures,
        };
        draw(&frame)
    }
}

fn upload_figure(renderer: &mut Renderer, character: &Character) -> Result<MeshHandle, FilmError> {
    let mesh = Mesh::from_rig(&rig_of(character), &MeshOptions::default())?;
    Ok(renderer.upload_mesh(&mesh)?)
}

/// The doodle's finished strokes as a trail, when there are any.
/// Uploads a trail mesh for each of the doodle's strokes past the `trail`
/// already has.
fn upload_trail(
    renderer: &mut Renderer,
    sketch: &Sketch,
    trail: &mut Vec<MeshHandle>,
) -> Result<(), FilmError> {
    let origin = sketch.doodle_start().map_or(0.0, |s| s.t);
    for stroke in sketch.motion.iter().skip(trail.len()) {
        let mesh = Mesh::trail(
            std::slice::from_ref(stroke),
            origin,
            &MeshOptions::default(),
        )?;
        trail.push(renderer.upload_mesh(&mesh)?);
    }
    Ok(())
}

/// Frees `meshes` on the renderer.
fn release(renderer: &mut Renderer, meshes: impl IntoIterator<Item = MeshHandle>) {
    for mesh in meshes {
        renderer.remove_mesh(mesh);
    }
}

/// The world's strokes, when the sketch has any.
fn upload_terrain(
    renderer: &mut Renderer,
    sketch: &Sketch,
) -> Result<Option<MeshHandle>, FilmError> {
    if sketch.terrain.is_empty() {
        return Ok(None);
    }
    let mesh = Mesh::terrain(
        &sketch.terrain,
        sketch.ground,
        sketch.canvas.height,
        &MeshOptions::default(),
    )?;
    Ok(Some(renderer.upload_mesh(&mesh)?))
}

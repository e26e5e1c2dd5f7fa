//! Exports of the animation: the clip itself (RON, JSON), baked poses
//! (CSV), glTF 2.0 and BVH. [`write_file`] is what `doodle export` and the
//! window's export menu both call.

mod bvh;
mod clip_file;
mod csv;
pub mod gltf;
pub mod hierarchy;

pub use bvh::write_bvh;
pub use clip_file::{ClipFileError, load_clip};
pub use csv::{Baked, bake, write_csv};

use doodle_character::Joint;
use doodle_sketch::Stroke;
use doodle_sketch::bounds::{self, OutOfBounds};
use doodle_sketch::written::{Holds, Written};
use doodle_synth::Animation;
use std::path::{Path, PathBuf};

/// What an output file's name asks for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    ClipRon,
    ClipJson,
    Csv,
    /// glTF 2.0, binary.
    Glb,
    /// glTF 2.0, JSON with the buffer embedded as a data URI.
    Gltf,
    Bvh,
}

impl Format {
    /// The format of `path` by its extension, if `doodle export` writes it.
    pub fn of(path: &Path) -> Option<Format> {
        let name = path.file_name()?.to_string_lossy().to_lowercase();
        [
            (".clip.ron", Format::ClipRon),
            (".clip.json", Format::ClipJson),
            (".csv", Format::Csv),
            (".glb", Format::Glb),
            (".gltf", Format::Gltf),
            (".bvh", Format::Bvh),
        ]
        .into_iter()
        .find(|(ext, _)| name.ends_with(ext))
        .map(|(_, f)| f)
    }

    /// The extensions `doodle export` writes, for messages.
    pub const NAMES: &'static str = ".clip.ron, .clip.json, .csv, .glb, .gltf, .bvh";
}

/// How to export.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ExportOptions {
    /// Frames per second for baked poses and baked keys (CSV, glTF, BVH).
    pub fps: f64,
    /// glTF: CUBICSPLINE from the clip's own Hermite keys where a track is
    /// all Hermite (the rest is baked).
    pub cubic: bool,
}

impl Default for ExportOptions {
    fn default() -> Self {
        ExportOptions {
            fps: 30.0,
            cubic: false,
        }
    }
}

/// Why an export was not written.
#[derive(Debug, thiserror::Error)]
pub enum ExportError {
    #[error("{}: doodle export writes {}{hint}", path.display(), Format::NAMES)]
    UnknownFormat { path: PathBuf, hint: &'static str },
    /// `--fps`, or the clip's length, past its bound.
    #[error(transparent)]
    Bounds(#[from] OutOfBounds),
    #[error("{}: cannot write: {source}", path.display())]
    Write {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("the character's strokes cannot be made a mesh: {0}")]
    Mesh(String),
    #[error("{}: cannot encode: {message}", path.display())]
    Encode { path: PathBuf, message: String },
}

impl ExportError {
    /// Whether the request itself was wrong (exit 2), not the writing.
    pub fn is_bad_input(&self) -> bool {
        matches!(
            self,
            ExportError::UnknownFormat { .. } | ExportError::Bounds(_)
        )
    }
}

/// The format `output` names, or the error that says what export writes
/// (and points image names at `doodle render`).
pub fn format_of(output: &Path) -> Result<Format, ExportError> {
    Format::of(output).ok_or_else(|| {
        let name = output.to_string_lossy().to_lowercase();
        let image = [".png", ".gif", ".mp4"].iter().any(|e| name.ends_with(e));
        ExportError::UnknownFormat {
            path: output.to_owned(),
            hint: if image || name.ends_with('/') {
                "; use doodle render for images"
            } else {
                ""
            },
        }
    })
}

/// Checks a frame rate for export ([`bounds::check_fps`]).
pub fn check_fps(fps: f64) -> Result<(), ExportError> {
    Ok(bounds::check_fps(fps)?)
}

/// Writes `anim` to `output` in the format its name asks for, atomically,
/// and says what it wrote. A clip longer than [`bounds::MAX_CLIP_SECONDS`]
/// is refused before any work. Without terrain: [`write_file_with_terrain`]
/// for a sketch that has some.
pub fn write_file(
    output: &Path,
    anim: &Animation,
    options: &ExportOptions,
) -> Result<Written, ExportError> {
    write_file_with_terrain(output, anim, &[], options)
}

/// [`write_file`] for a sketch with `terrain` (its terrain strokes): glTF
/// carries them as a `terrain` node; the clip, CSV and BVH carry only the
/// skeleton, as without terrain.
pub fn write_file_with_terrain(
    output: &Path,
    anim: &Animation,
    terrain: &[Stroke],
    options: &ExportOptions,
) -> Result<Written, ExportError> {
    let format = format_of(output)?;
    check_fps(options.fps)?;
    bounds::check_clip(anim.clip.duration as f64)?;
    let encode = |message: String| ExportError::Encode {
        path: output.to_owned(),
        message,
    };
    let bytes: Vec<u8> = match format {
        Format::ClipRon => anim
            .clip
            .to_ron()
            .map_err(|e| encode(e.to_string()))?
            .into(),
        Format::ClipJson => anim
            .clip
            .to_json()
            .map_err(|e| encode(e.to_string()))?
            .into(),
        Format::Csv => write_csv(&bake(&anim.clip, &anim.character.skeleton, options.fps)).into(),
        Format::Glb => gltf::document_with_terrain(anim, terrain, options)?.to_glb(),
        Format::Gltf => gltf::document_with_terrain(anim, terrain, options)?
            .to_gltf()
            .into(),
        Format::Bvh => write_bvh(anim, options).into(),
    };
    let seconds = anim.clip.duration;
    let holds = match format {
        Format::ClipRon | Format::ClipJson => Holds::Clip {
            tracks: anim.clip.tracks.len(),
            seconds,
        },
        Format::Csv | Format::Glb | Format::Gltf | Format::Bvh => Holds::Joints {
            joints: Joint::COUNT,
            com: format == Format::Csv,
            seconds,
            fps: options.fps,
            cubic: options.cubic && matches!(format, Format::Glb | Format::Gltf),
        },
    };
    let write_error = |source| ExportError::Write {
        path: output.to_owned(),
        source,
    };
    doodle_sketch::atomic::write(output, &bytes).map_err(write_error)?;
    Ok(Written {
        path: output.to_owned(),
        holds,
        bytes: bytes.len() as u64,
    })
}

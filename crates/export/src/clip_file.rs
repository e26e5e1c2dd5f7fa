//! Clip files read back (`doodle info` of a `.clip.ron` or `.clip.json`).
//! The curves crate parses clip text; reading the file is this stage's,
//! so the maths does no I/O.

use doodle_curves::{Clip, ClipError, ClipFormat};
use std::path::{Path, PathBuf};

/// Why a clip file could not be read.
#[derive(Debug, thiserror::Error)]
pub enum ClipFileError {
    /// A file name with neither `.ron` nor `.json`.
    #[error("{}: a clip file ends in .clip.ron or .clip.json", .0.display())]
    Extension(PathBuf),
    /// Reading failed.
    #[error("{}: {source}", path.display())]
    Io {
        path: PathBuf,
        source: std::io::Error,
    },
    /// The contents are not a clip (the parse or version error).
    #[error("{}: {source}", path.display())]
    Contents { path: PathBuf, source: ClipError },
}

/// Loads a `.clip.ron` or `.clip.json` file (format by extension); errors
/// name the file.
pub fn load_clip(path: &Path) -> Result<Clip, ClipFileError> {
    let format =
        ClipFormat::from_path(path).ok_or_else(|| ClipFileError::Extension(path.into()))?;
    let text = std::fs::read_to_string(path).map_err(|source| ClipFileError::Io {
        path: path.into(),
        source,
    })?;
    Clip::from_str_as(&text, format).map_err(|source| ClipFileError::Contents {
        path: path.into(),
        source,
    })
}

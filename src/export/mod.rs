//! Exports of the animation: the clip itself (RON, JSON), baked poses
//! (CSV), and the formats other tools read.

mod csv;

pub use csv::{Baked, bake, write_csv};

use std::path::Path;

/// What an output file's name asks for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    ClipRon,
    ClipJson,
    Csv,
}

impl Format {
    /// The format of `path` by its extension, if `doodle export` writes it.
    pub fn of(path: &Path) -> Option<Format> {
        let name = path.file_name()?.to_string_lossy().to_lowercase();
        if name.ends_with(".clip.ron") {
            Some(Format::ClipRon)
        } else if name.ends_with(".clip.json") {
            Some(Format::ClipJson)
        } else if name.ends_with(".csv") {
            Some(Format::Csv)
        } else {
            None
        }
    }

    /// The extensions `doodle export` writes, for messages.
    pub const NAMES: &'static str = ".clip.ron, .clip.json, .csv";
}

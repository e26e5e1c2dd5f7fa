//! Reading and writing sketch files (RON, `docs/sketch-format.md`).
//!
//! Loading checks the size limits before the file is read whole, refuses
//! binary data and newer versions by name, and reports each broken rule with
//! the file name, the line and column where RON gives one, and what is wrong.
//! Saving is atomic ([`crate::atomic`]) and round-trips exactly: floats are
//! written in their shortest form that reads back to the same bits.

use super::{Canvas, Edit, FORMAT_VERSION, FORMAT_VERSION_FLAT, Links, Sketch, Stroke, Violation};
use serde::{Deserialize, Serialize};
use std::fmt;
use std::io::Read;
use std::path::{Path, PathBuf};

/// The largest sketch file read: 64 MiB.
pub const MAX_FILE_BYTES: u64 = 64 * 1024 * 1024;

/// The file as written: the sketch with its version.
#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields, rename = "sketch")]
struct SketchFile {
    version: u32,
    canvas: Canvas,
    ground: f32,
    character: Vec<Stroke>,
    motion: Vec<Stroke>,
    /// Version 2 only; left out of a file without terrain, which is then
    /// written as version 1 byte for byte as before.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    terrain: Vec<Stroke>,
    #[serde(default = "default_speed")]
    speed: f64,
    #[serde(default)]
    links: Option<Links>,
    #[serde(default)]
    edits: Vec<Edit>,
}

fn default_speed() -> f64 {
    1.0
}

/// Only the version, read leniently, so a newer file is refused by its
/// version rather than by the first field this build does not know.
#[derive(Deserialize)]
struct VersionOnly {
    version: u32,
}

/// What is wrong with a file that does not load.
#[derive(Debug, thiserror::Error)]
pub enum LoadProblem {
    #[error("cannot read it: {0}")]
    Io(#[from] std::io::Error),
    #[error("it is {bytes} bytes; a sketch file is at most {} MiB", MAX_FILE_BYTES >> 20)]
    TooLarge { bytes: u64 },
    #[error("it is not a text file (binary data at byte {offset}); a sketch file is RON text")]
    NotText { offset: usize },
    #[error("{0}")]
    Format(String),
    #[error(
        "it is format version {0}, written by a newer Motion Doodle; this one reads version {FORMAT_VERSION}"
    )]
    NewerVersion(u32),
    #[error("format version {0} does not exist; the first version is 1")]
    UnknownVersion(u32),
    #[error("{0}")]
    Rule(#[from] Violation),
}

/// A file that does not load: which file, where in it, and what is wrong.
#[derive(Debug, thiserror::Error)]
pub struct LoadError {
    pub path: PathBuf,
    /// Line and column (1-based), where the RON reader gives them.
    pub position: Option<(usize, usize)>,
    #[source]
    pub problem: LoadProblem,
}

impl fmt::Display for LoadError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.path.display())?;
        if let Some((line, col)) = self.position {
            write!(f, ":{line}:{col}")?;
        }
        write!(f, ": {}", self.problem)
    }
}

/// A sketch that could not be saved.
#[derive(Debug, thiserror::Error)]
#[error("{}: cannot save: {source}", path.display())]
pub struct SaveError {
    pub path: PathBuf,
    #[source]
    pub source: std::io::Error,
}

impl Sketch {
    /// Loads and checks a sketch file.
    pub fn load(path: impl AsRef<Path>) -> Result<Sketch, LoadError> {
        let path = path.as_ref();
        let fail = |problem| LoadError {
            path: path.to_owned(),
            position: None,
            problem,
        };
        let file = std::fs::File::open(path).map_err(|e| fail(e.into()))?;
        let bytes = file.metadata().map_err(|e| fail(e.into()))?.len();
        if bytes > MAX_FILE_BYTES {
            return Err(fail(LoadProblem::TooLarge { bytes }));
        }
        // Read at most one byte past the limit: a file that grows while it
        // is read, or a pipe, is still refused without being read whole.
        let mut data = Vec::with_capacity(bytes as usize);
        file.take(MAX_FILE_BYTES + 1)
            .read_to_end(&mut data)
            .map_err(|e| fail(e.into()))?;
        if data.len() as u64 > MAX_FILE_BYTES {
            return Err(fail(LoadProblem::TooLarge {
                bytes: data.len() as u64,
            }));
        }
        parse_bytes(&data, path)
    }

    /// Saves the sketch atomically (temp file beside it, then rename).
    pub fn save(&self, path: impl AsRef<Path>) -> Result<(), SaveError> {
        let path = path.as_ref();
        crate::atomic::write(path, write_ron(self).as_bytes()).map_err(|source| SaveError {
            path: path.to_owned(),
            source,
        })
    }
}

/// The file's bytes as text, refusing binary data: invalid UTF-8, or a NUL
/// or other control byte no text editor writes.
fn text_of(data: &[u8]) -> Result<&str, LoadProblem> {
    let text = std::str::from_utf8(data).map_err(|e| LoadProblem::NotText {
        offset: e.valid_up_to(),
    })?;
    match text
        .bytes()
        .position(|b| b < 0x20 && !matches!(b, b'\n' | b'\r' | b'\t'))
    {
        Some(offset) => Err(LoadProblem::NotText { offset }),
        None => Ok(text),
    }
}

/// Parses and checks a sketch file's bytes, refusing binary data; `path`
/// names it in errors.
pub fn parse_bytes(data: &[u8], path: impl AsRef<Path>) -> Result<Sketch, LoadError> {
    let path = path.as_ref();
    match text_of(data) {
        Ok(text) => parse(text, path),
        Err(problem) => Err(LoadError {
            path: path.to_owned(),
            position: None,
            problem,
        }),
    }
}

/// Parses and checks sketch text; `path` names it in errors.
pub fn parse(text: &str, path: impl AsRef<Path>) -> Result<Sketch, LoadError> {
    let path = path.as_ref();
    let error = |position, problem| LoadError {
        path: path.to_owned(),
        position,
        problem,
    };
    let parsed = fast_path(text).map_or_else(|| ron::from_str(text), Ok);
    let file: SketchFile = match parsed {
        Ok(file) => file,
        Err(strict) => {
            if let Ok(VersionOnly { version }) = ron::from_str(text)
                && version > FORMAT_VERSION
            {
                return Err(error(None, LoadProblem::NewerVersion(version)));
            }
            let at = (strict.span.start.line, strict.span.start.col);
            let mut message = ron_message(&strict.code);
            if strict.code != ron::Error::Eof && ends_open(text) {
                message += "; the file ends before its brackets close (is it truncated?)";
            }
            return Err(error(Some(at), LoadProblem::Format(message)));
        }
    };
    match file.version {
        FORMAT_VERSION_FLAT..=FORMAT_VERSION => {}
        v if v > FORMAT_VERSION => return Err(error(None, LoadProblem::NewerVersion(v))),
        v => return Err(error(None, LoadProblem::UnknownVersion(v))),
    }
    let sketch = Sketch {
        canvas: file.canvas,
        ground: file.ground,
        character: file.character,
        motion: file.motion,
        terrain: file.terrain,
        speed: file.speed,
        links: file.links,
        edits: file.edits,
    };
    sketch.validate().map_err(|v| error(None, v.into()))?;
    Ok(sketch)
}

/// The file read with its samples parsed by [`super::fast`], the rest by
/// RON; `None` where the fast path does not apply (RON then reads it all).
fn fast_path(text: &str) -> Option<SketchFile> {
    let (reduced, mut lists) = super::fast::split(text)?;
    let mut file: SketchFile = ron::from_str(&reduced).ok()?;
    let strokes = file.character.len() + file.motion.len() + file.terrain.len();
    if strokes != lists.len() {
        return None;
    }
    let all = file.character.iter_mut().chain(file.motion.iter_mut());
    for stroke in all.chain(file.terrain.iter_mut()) {
        // The placeholder (0,0,K) stands for list K; each is used once.
        let [only] = stroke.points[..] else {
            return None;
        };
        let k = only.t as usize;
        let list = lists.get_mut(k)?;
        if only.x != 0.0 || only.y != 0.0 || only.t != k as f64 || list.is_empty() {
            return None;
        }
        stroke.points = std::mem::take(list);
    }
    Some(file)
}

/// Whether the text ends inside an open bracket: the mark of a truncated
/// file. Strings and comments are skipped.
fn ends_open(text: &str) -> bool {
    let (mut depth, mut chars) = (0i64, text.chars().peekable());
    while let Some(c) = chars.next() {
        match c {
            '(' | '[' | '{' => depth += 1,
            ')' | ']' | '}' => depth -= 1,
            '"' => {
                while let Some(c) = chars.next() {
                    match c {
                        '\\' => {
                            chars.next();
                        }
                        '"' => break,
                        _ => {}
                    }
                }
            }
            '/' if chars.peek() == Some(&'/') => {
                chars.by_ref().take_while(|&c| c != '\n').for_each(drop);
            }
            _ => {}
        }
    }
    depth > 0
}

/// RON's own wording, made plainer where it is terse.
fn ron_message(code: &ron::Error) -> String {
    match code {
        ron::Error::Eof => "the file ends too early (is it truncated?)".into(),
        other => other.to_string(),
    }
}

/// The sketch as RON text, one stroke per line.
pub fn write_ron(sketch: &Sketch) -> String {
    let file = SketchFile {
        version: if sketch.terrain.is_empty() {
            FORMAT_VERSION_FLAT
        } else {
            FORMAT_VERSION
        },
        canvas: sketch.canvas,
        ground: sketch.ground,
        character: sketch.character.clone(),
        motion: sketch.motion.clone(),
        terrain: sketch.terrain.clone(),
        speed: sketch.speed,
        links: sketch.links,
        edits: sketch.edits.clone(),
    };
    // Depth 3 keeps each stroke `(points: [...])` on its own line.
    let config = ron::ser::PrettyConfig::new()
        .depth_limit(3)
        .struct_names(false)
        .indentor("    ");
    ron::ser::to_string_pretty(&file, config).expect("a sketch always serialises") + "\n"
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The strokes RON reads from `text`, the slow way.
    fn by_ron(text: &str) -> (Vec<Stroke>, Vec<Stroke>) {
        let file: SketchFile = ron::from_str(text).unwrap();
        (file.character, file.motion)
    }

    #[test]
    fn the_fast_path_reads_every_sample_as_ron_does() {
        // The samples at the top of the workspace, two folders up.
        let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../sketches");
        let mut texts: Vec<String> = std::fs::read_dir(dir)
            .unwrap()
            .map(|e| std::fs::read_to_string(e.unwrap().path()).unwrap())
            .collect();
        // Long decimals, exponents, integers, odd spacing and trailing
        // commas: every float must round as RON rounds it.
        let mut odd = String::from(
            "(version: 1, canvas: (width: 100, height: 100), ground: 50,\n character: [], motion: [(points: [",
        );
        for i in 0..20_000u64 {
            let v = (i.wrapping_mul(2_654_435_761) % 1_000_000_007) as f64 / 7.0e3;
            let x = match i % 4 {
                0 => format!("{v:.12}"),
                1 => format!("{:e}", -v),
                2 => format!("{}", i),
                _ => format!("{v}"),
            };
            odd += &format!(
                "( {x} ,{:.9}, {}.{:04},)  ,\n",
                1.0 / (i + 1) as f64,
                i,
                i % 7
            );
        }
        odd += "])],)";
        texts.push(odd);
        for text in texts {
            let fast = fast_path(&text).expect("plain text takes the fast path");
            assert_eq!((fast.character, fast.motion), by_ron(&text));
        }
    }
}

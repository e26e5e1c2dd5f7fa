//! Nothing lost: every finished stroke is written, atomically, to a
//! recovery file beside the sketch (`FILE.recovery.ron`), or for a sketch
//! with no name yet to `unnamed.recovery.ron` in the user's data folder
//! (`$XDG_DATA_HOME/motion-doodle`, else `~/.local/share/motion-doodle`).
//! A save removes it; the next start offers to restore one that is left
//! (`--restore` accepts without asking).
//!
//! The recovery file is an ordinary sketch file, so it is read back with
//! the same loader and the same checks.

use crate::sketch::{LoadError, Sketch};
use std::path::{Path, PathBuf};

/// Why the recovery file could not be written or removed.
#[derive(Debug, thiserror::Error)]
#[error("{}: {source}", path.display())]
pub struct RecoveryError {
    pub path: PathBuf,
    pub source: std::io::Error,
}

/// The recovery file of the sketch at `path` (None: an unnamed sketch).
pub fn path_for(path: Option<&Path>) -> PathBuf {
    match path {
        Some(p) => {
            let mut name = p.file_name().unwrap_or_default().to_os_string();
            name.push(".recovery.ron");
            p.with_file_name(name)
        }
        None => data_dir().join("unnamed.recovery.ron"),
    }
}

/// Where an unnamed sketch's recovery file lives.
pub fn data_dir() -> PathBuf {
    let base = std::env::var_os("XDG_DATA_HOME")
        .filter(|d| !d.is_empty())
        .map(PathBuf::from)
        .or_else(|| std::env::var_os("HOME").map(|h| PathBuf::from(h).join(".local/share")))
        .unwrap_or_else(std::env::temp_dir);
    base.join("motion-doodle")
}

/// Writes `sketch` to its recovery file, atomically.
pub fn save(sketch: &Sketch, path: Option<&Path>) -> Result<PathBuf, RecoveryError> {
    let target = path_for(path);
    let fail = |source| RecoveryError {
        path: target.clone(),
        source,
    };
    if let Some(dir) = target.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(fail)?;
    }
    crate::sketch::atomic::write(&target, crate::sketch::write_ron(sketch).as_bytes())
        .map_err(fail)?;
    Ok(target)
}

/// The recovery file left for `path`, if there is one: its path and what
/// it holds (or why it does not load).
pub fn find(path: Option<&Path>) -> Option<(PathBuf, Result<Sketch, LoadError>)> {
    let target = path_for(path);
    target
        .is_file()
        .then(|| (target.clone(), Sketch::load(&target)))
}

/// Removes the recovery file (after a save, or when the person declines
/// to restore it). A file that is not there is no error.
pub fn discard(path: Option<&Path>) -> Result<(), RecoveryError> {
    let target = path_for(path);
    match std::fs::remove_file(&target) {
        Err(e) if e.kind() != std::io::ErrorKind::NotFound => Err(RecoveryError {
            path: target,
            source: e,
        }),
        _ => Ok(()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sketch::{Sample, Stroke};

    #[test]
    fn beside_the_sketch() {
        assert_eq!(
            path_for(Some(Path::new("/a/walk.ron"))),
            Path::new("/a/walk.ron.recovery.ron")
        );
        assert!(path_for(None).ends_with("motion-doodle/unnamed.recovery.ron"));
    }

    #[test]
    fn autosave_holds_every_finished_stroke() {
        let dir = tempfile::tempdir().unwrap();
        let file = dir.path().join("s.ron");
        let mut sketch = Sketch::default();
        sketch.motion.push(Stroke::new(vec![
            Sample::new(190.0, 600.0, 0.0),
            Sample::new(250.0, 560.0, 0.1),
            Sample::new(310.0, 600.0, 0.2),
        ]));
        let written = save(&sketch, Some(&file)).unwrap();
        assert_eq!(written, dir.path().join("s.ron.recovery.ron"));
        let (found, back) = find(Some(&file)).unwrap();
        assert_eq!(found, written);
        assert_eq!(back.unwrap(), sketch);
        discard(Some(&file)).unwrap();
        assert!(find(Some(&file)).is_none());
        discard(Some(&file)).unwrap();
    }
}

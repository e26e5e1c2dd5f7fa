//! What an output wrote: the file, what it holds and its size, so that
//! `doodle export`, `doodle render` and the window's export can each say so
//! in one line (`mixed.glb: 17 joints, 4.1 s at 30 fps, 124 KB`).

use std::fmt;
use std::path::{Path, PathBuf};

/// A file (or folder of frames) written, and what is in it.
#[derive(Clone, Debug, PartialEq)]
pub struct Written {
    /// As the caller named it.
    pub path: PathBuf,
    pub holds: Holds,
    /// Bytes on disk (a folder's frames together).
    pub bytes: u64,
}

/// What a written file holds.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Holds {
    /// The clip itself (`.clip.ron`, `.clip.json`).
    Clip { tracks: usize, seconds: f32 },
    /// Joints keyed over the clip (CSV, glTF, BVH); `cubic`: glTF written
    /// from the clip's own Hermite keys where it could be.
    Joints {
        joints: usize,
        com: bool,
        seconds: f32,
        fps: f64,
        cubic: bool,
    },
    /// One picture at clip time `at`.
    Picture { size: (u32, u32), at: f32 },
    /// A contact sheet: `poses` poses evenly spaced over `seconds`, side by
    /// side on one picture of `size`.
    Strip {
        poses: usize,
        size: (u32, u32),
        seconds: f32,
    },
    /// Frames of the clip (GIF, MP4, a folder of PNGs).
    Frames {
        frames: usize,
        size: (u32, u32),
        seconds: f32,
        fps: f64,
    },
}

impl Written {
    /// The record of `path` as it is on disk now, holding `holds`; a folder
    /// counts the files directly in it.
    pub fn of(path: &Path, holds: Holds) -> std::io::Result<Written> {
        let meta = std::fs::metadata(path)?;
        let bytes = if meta.is_dir() {
            std::fs::read_dir(path)?
                .filter_map(|e| e.ok()?.metadata().ok())
                .filter(|m| m.is_file())
                .map(|m| m.len())
                .sum()
        } else {
            meta.len()
        };
        Ok(Written {
            path: path.to_owned(),
            holds,
            bytes,
        })
    }
}

impl fmt::Display for Written {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{}: {}, {}",
            self.path.display(),
            self.holds,
            Size(self.bytes)
        )
    }
}

impl fmt::Display for Holds {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Holds::Clip { tracks, seconds } => {
                write!(f, "the clip, {tracks} tracks over {seconds:.1} s")
            }
            Holds::Joints {
                joints,
                com,
                seconds,
                fps,
                cubic,
            } => {
                write!(f, "{joints} joints")?;
                if com {
                    f.write_str(" and the centre of mass")?;
                }
                write!(f, ", {seconds:.1} s at {fps} fps")?;
                if cubic {
                    f.write_str(", cubic keys where the clip has them")?;
                }
                Ok(())
            }
            Holds::Picture { size: (w, h), at } => write!(f, "{w}×{h} at {at:.2} s"),
            Holds::Frames {
                frames,
                size: (w, h),
                seconds,
                fps,
            } => write!(f, "{frames} frames of {w}×{h}, {seconds:.1} s at {fps} fps"),
            Holds::Strip {
                poses,
                size: (w, h),
                seconds,
            } => write!(f, "{poses} poses over {seconds:.1} s on one {w}×{h} sheet"),
        }
    }
}

/// A size in bytes as people read it: 512 B, 124 KB, 4.1 MB (powers of
/// 1000).
struct Size(u64);

impl fmt::Display for Size {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let b = self.0 as f64;
        if self.0 < 1000 {
            write!(f, "{} B", self.0)
        } else if b < 999_500.0 {
            write!(f, "{:.0} KB", b / 1e3)
        } else if b < 999_950_000.0 {
            write!(f, "{:.1} MB", b / 1e6)
        } else {
            write!(f, "{:.1} GB", b / 1e9)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_line_names_the_file_what_it_holds_and_its_size() {
        let glb = Written {
            path: "mixed.glb".into(),
            holds: Holds::Joints {
                joints: 17,
                com: false,
                seconds: 4.1,
                fps: 30.0,
                cubic: false,
            },
            bytes: 124_321,
        };
        assert_eq!(
            glb.to_string(),
            "mixed.glb: 17 joints, 4.1 s at 30 fps, 124 KB"
        );
        let gif = Written {
            path: "walk.gif".into(),
            holds: Holds::Frames {
                frames: 124,
                size: (640, 360),
                seconds: 4.1,
                fps: 30.0,
            },
            bytes: 1_234_567,
        };
        assert_eq!(
            gif.to_string(),
            "walk.gif: 124 frames of 640×360, 4.1 s at 30 fps, 1.2 MB"
        );
    }

    #[test]
    fn sizes_round_to_what_people_read() {
        let s = |b| Size(b).to_string();
        assert_eq!(s(0), "0 B");
        assert_eq!(s(999), "999 B");
        assert_eq!(s(1000), "1 KB");
        assert_eq!(s(999_499), "999 KB");
        assert_eq!(s(999_500), "1.0 MB");
        assert_eq!(s(52_000_000), "52.0 MB");
        assert_eq!(s(3_000_000_000), "3.0 GB");
    }
}

//! The bounds on every number that scales the work a sketch asks for
//! (`docs/sketch-format.md`, Rules; `docs/commands.md`, Bounds).
//!
//! The file's own numbers (its size, its samples, its `speed`) are rules
//! of the format: a file past them does not load, so nothing reads it and
//! nothing overwrites it. The numbers a command is given (`--fps`,
//! `--size`, `--onion`) and the length of the clip they multiply are
//! checked by the outputs before any work, with [`OutOfBounds`].
//!
//! They live in the sketch layer, beneath every stage, so that export,
//! render and the window share one set.

/// The smallest `speed`: every duration × 0.05, a second of doodle played
/// in 50 ms, under two frames at 30 fps; less would show nothing of it.
pub const MIN_SPEED: f64 = 0.05;
/// The largest `speed`: every duration × 20, a minute of doodle played over
/// 20 minutes. Clip time is sketch time × speed, so it multiplies the frames
/// and keys every render and export makes.
pub const MAX_SPEED: f64 = 20.0;

/// The longest clip an export or render takes, in seconds: one hour. Baked
/// keys and frames grow with it (an hour at 240 fps is 864 000 poses), and
/// no drawn doodle is near it.
pub const MAX_CLIP_SECONDS: f64 = 3600.0;
/// The lowest `--fps`: one frame a second.
pub const MIN_FPS: f64 = 1.0;
/// The highest `--fps`, for every command alike: twice a fast monitor's
/// 120 Hz, more than any player shows.
pub const MAX_FPS: f64 = 240.0;
/// The longest side of a picture, in pixels: 8192, an 8K frame's width; one
/// such RGBA frame is 256 MiB.
pub const MAX_SIDE: u32 = 8192;
/// The most onion-skin ghosts on each side of the pose: 32, a second of
/// ghosts at their 1/15 s step either way and beyond what stays readable.
pub const MAX_ONION: u32 = 32;

/// A number given to an output past its bound: which one, its value, and
/// the bound (the message names all three).
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
pub enum OutOfBounds {
    #[error("--fps {0}: frames per second must be from {MIN_FPS} to {MAX_FPS}")]
    Fps(f64),
    #[error("--size {0}x{1}: each side must be from 1 to {MAX_SIDE} pixels")]
    Size(u32, u32),
    #[error("--onion {0}: at most {MAX_ONION} ghosts each side")]
    Onion(u32),
    #[error(
        "the clip is {0:.0} s long; export and render take a clip of at most {MAX_CLIP_SECONDS} s (one hour): lower the file's speed or split the doodle"
    )]
    Clip(f64),
}

/// Checks a frame rate (export and render alike).
pub fn check_fps(fps: f64) -> Result<(), OutOfBounds> {
    if (MIN_FPS..=MAX_FPS).contains(&fps) {
        Ok(())
    } else {
        Err(OutOfBounds::Fps(fps))
    }
}

/// Checks a picture size.
pub fn check_size((w, h): (u32, u32)) -> Result<(), OutOfBounds> {
    if (1..=MAX_SIDE).contains(&w) && (1..=MAX_SIDE).contains(&h) {
        Ok(())
    } else {
        Err(OutOfBounds::Size(w, h))
    }
}

/// Checks a number of onion-skin ghosts each side.
pub fn check_onion(n: u32) -> Result<(), OutOfBounds> {
    if n <= MAX_ONION {
        Ok(())
    } else {
        Err(OutOfBounds::Onion(n))
    }
}

/// Checks a clip's length in seconds before it is baked or filmed.
pub fn check_clip(seconds: f64) -> Result<(), OutOfBounds> {
    if seconds <= MAX_CLIP_SECONDS {
        Ok(())
    } else {
        Err(OutOfBounds::Clip(seconds))
    }
}

/// A size that fits `width` × `height` (canvas pixels, any finite value)
/// inside [`MAX_SIDE`] keeping its aspect: a render's default size.
pub fn fitted_size(width: f32, height: f32) -> (u32, u32) {
    let side = |v: f32| if v.is_finite() { v.max(1.0) } else { 1.0 };
    let (w, h) = (side(width), side(height));
    let scale = (MAX_SIDE as f32 / w.max(h)).min(1.0);
    let px = |v: f32| ((v * scale).round() as u32).clamp(1, MAX_SIDE);
    (px(w), px(h))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_bound_is_inclusive() {
        assert!(check_fps(MIN_FPS).is_ok() && check_fps(MAX_FPS).is_ok());
        for fps in [0.5, 240.5, 1e9, f64::NAN, f64::INFINITY, -30.0] {
            assert_eq!(
                check_fps(fps).map_err(|e| e.to_string().contains("from 1 to 240")),
                Err(true)
            );
        }
        assert!(check_size((MAX_SIDE, 1)).is_ok());
        assert!(check_size((MAX_SIDE + 1, 1)).is_err() && check_size((0, 5)).is_err());
        assert!(check_onion(MAX_ONION).is_ok() && check_onion(MAX_ONION + 1).is_err());
        assert!(check_clip(MAX_CLIP_SECONDS).is_ok());
        assert!(check_clip(3600.5).is_err() && check_clip(f64::NAN).is_err());
    }

    #[test]
    fn a_huge_canvas_renders_at_the_largest_size_keeping_its_aspect() {
        assert_eq!(fitted_size(1280.0, 720.0), (1280, 720));
        assert_eq!(fitted_size(100_000.0, 50_000.0), (8192, 4096));
        assert_eq!(fitted_size(0.2, f32::NAN), (1, 1));
        assert_eq!(fitted_size(1e30, 1.0), (8192, 1));
    }
}

//! A whole render to a file: one PNG, a GIF, an MP4 (through ffmpeg) or a
//! folder of numbered frames. `doodle render` and the window's export menu
//! both call [`render_file`].

use super::RenderError;
use super::film::{Film, FilmError, Look};
use super::headless::Offscreen;
use super::output::{self, GifWriter, OutputError};
use doodle_figure::Palette;
use doodle_sketch::Sketch;
use doodle_sketch::bounds::{self, OutOfBounds};
use doodle_sketch::written::{Holds, Written};
use doodle_synth::Animation;
use image::RgbaImage;
use std::path::{Path, PathBuf};

/// What a render's output names.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Picture {
    Png,
    Gif,
    Mp4,
    /// A folder of `frame-00000.png`, ...: a name ending in `/` or an
    /// existing folder.
    Folder,
}

impl Picture {
    pub fn of(output: &Path) -> Option<Picture> {
        let name = output.to_string_lossy().to_lowercase();
        if name.ends_with('/') || output.is_dir() {
            Some(Picture::Folder)
        } else if name.ends_with(".png") {
            Some(Picture::Png)
        } else if name.ends_with(".gif") {
            Some(Picture::Gif)
        } else if name.ends_with(".mp4") {
            Some(Picture::Mp4)
        } else {
            None
        }
    }
}

/// What to render.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RenderJob {
    /// The clip time of a PNG (default the middle of the clip).
    pub at: Option<f64>,
    /// Output size (default the canvas).
    pub size: Option<(u32, u32)>,
    /// Frames per second of a GIF, MP4 or folder.
    pub fps: f64,
    /// Draw the trail only as far as the pen had drawn it.
    pub replay: bool,
    pub look: Look,
    /// A contact sheet of N poses side by side (PNG only).
    pub strip: Option<u32>,
}

impl Default for RenderJob {
    fn default() -> Self {
        RenderJob {
            at: None,
            size: None,
            fps: 30.0,
            replay: false,
            look: Look::default(),
            strip: None,
        }
    }
}

/// Why a render was not written.
#[derive(Debug, thiserror::Error)]
pub enum JobError {
    #[error(
        "{}: doodle render writes .png, .gif, .mp4 or a folder of frames (a name ending in /)",
        path.display()
    )]
    UnknownFormat { path: PathBuf },
    /// `--fps`, `--size`, `--onion` or the clip's length past its bound.
    #[error(transparent)]
    Bounds(#[from] OutOfBounds),
    #[error(
        "{}: --strip makes one PNG contact sheet; name a .png output (and give N from 1 to {})",
        .0.display(), super::strip::MOST
    )]
    Strip(PathBuf),
    #[error("--at {0}: not a time")]
    At(f64),
    #[error(
        "{}: writing .mp4 needs ffmpeg, which is not installed (apt-get install ffmpeg); .gif and frame folders need nothing",
        .0.display()
    )]
    NoFfmpeg(PathBuf),
    #[error("{}: ffmpeg could not encode the frames", .0.display())]
    Ffmpeg(PathBuf),
    #[error("{}: {source}", path.display())]
    Io {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error(transparent)]
    Film(#[from] FilmError),
    #[error(transparent)]
    Render(#[from] RenderError),
    #[error(transparent)]
    Output(#[from] OutputError),
}

impl JobError {
    /// Whether the request itself was wrong (exit 2).
    pub fn is_bad_input(&self) -> bool {
        matches!(
            self,
            JobError::UnknownFormat { .. }
                | JobError::Bounds(_)
                | JobError::At(_)
                | JobError::Strip(_)
        )
    }
}

/// The picture `output` names, or the error saying what render writes.
pub fn picture_of(output: &Path) -> Result<Picture, JobError> {
    Picture::of(output).ok_or_else(|| JobError::UnknownFormat {
        path: output.to_owned(),
    })
}

/// Checks the job before any work: the output's kind, the frame rate, the
/// size and the ghosts within their bounds, and ffmpeg for MP4.
pub fn check(output: &Path, job: &RenderJob) -> Result<Picture, JobError> {
    let picture = picture_of(output)?;
    bounds::check_fps(job.fps)?;
    if let Some(size) = job.size {
        bounds::check_size(size)?;
    }
    bounds::check_onion(job.look.onion)?;
    if let Some(n) = job.strip
        && (picture != Picture::Png || n == 0 || n > super::strip::MOST)
    {
        return Err(JobError::Strip(output.to_owned()));
    }
    if let Some(t) = job.at.filter(|t| !t.is_finite()) {
        return Err(JobError::At(t));
    }
    if picture == Picture::Mp4 && !has_ffmpeg() {
        return Err(JobError::NoFfmpeg(output.to_owned()));
    }
    Ok(picture)
}

/// Renders `anim` (the animation of `sketch`) to `output` and says what it
/// wrote; `progress` hears (frames done, frames in all) after each frame of
/// a multi-frame render. A clip longer than [`bounds::MAX_CLIP_SECONDS`] is
/// refused before any work.
pub fn render_file(
    output: &Path,
    sketch: &Sketch,
    anim: &Animation,
    job: &RenderJob,
    progress: &mut dyn FnMut(usize, usize),
) -> Result<Written, JobError> {
    let picture = check(output, job)?;
    bounds::check_clip(anim.clip.duration as f64)?;
    if let Some(n) = job.strip {
        return strip(output, sketch, anim, job, n);
    }
    let (w, h) = job
        .size
        .unwrap_or_else(|| bounds::fitted_size(sketch.canvas.width, sketch.canvas.height));
    let (mut screen, film) = stage((w, h), sketch, anim)?;
    let duration = film.clip().duration;
    let mut shot = |t: f32| -> Result<RgbaImage, JobError> {
        let until = if job.replay { t } else { f32::INFINITY };
        Ok(film.frame(t, until, &job.look, |frame| screen.render(frame))?)
    };
    let frames = (duration as f64 * job.fps + 1e-9).floor() as usize + 1;
    let frames_held = Holds::Frames {
        frames,
        size: (w, h),
        seconds: duration,
        fps: job.fps,
    };
    // Every frame of the clip in turn.
    let mut each_frame =
        |sink: &mut dyn FnMut(usize, &RgbaImage) -> Result<(), JobError>| -> Result<(), JobError> {
            for k in 0..frames {
                sink(k, &shot((k as f64 / job.fps) as f32)?)?;
                progress(k + 1, frames);
            }
            Ok(())
        };
    let io = |path: &Path| {
        let path = path.to_owned();
        move |source| JobError::Io { path, source }
    };
    let holds = match picture {
        Picture::Png => {
            let at = job.at.map_or(duration / 2.0, |t| t as f32);
            output::write_png(output, &shot(at)?)?;
            Holds::Picture { size: (w, h), at }
        }
        Picture::Folder => {
            std::fs::create_dir_all(output).map_err(io(output))?;
            each_frame(&mut |k, img| Ok(output::write_frame(output, k, img).map(drop)?))?;
            frames_held
        }
        Picture::Gif => {
            let mut gif = GifWriter::new(output, w, h, job.fps, &Palette::default())?;
            each_frame(&mut |_, img| Ok(gif.push(img)?))?;
            gif.finish()?;
            frames_held
        }
        Picture::Mp4 => {
            let dir = std::env::temp_dir().join(format!("doodle-frames-{}", std::process::id()));
            std::fs::create_dir_all(&dir).map_err(io(&dir))?;
            let written =
                each_frame(&mut |k, img| Ok(output::write_frame(&dir, k, img).map(drop)?));
            let result = written.and_then(|()| encode_mp4(&dir, job.fps, output));
            let _ = std::fs::remove_dir_all(&dir);
            result?;
            frames_held
        }
    };
    Written::of(output, holds).map_err(io(output))
}

/// An offscreen target of `size` and the animation's film on its device.
fn stage(
    (w, h): (u32, u32),
    sketch: &Sketch,
    anim: &Animation,
) -> Result<(Offscreen, Film), JobError> {
    let mut screen = Offscreen::new(w, h)?;
    let film = Film::new(
        screen.renderer(),
        sketch,
        &anim.character,
        anim.clip.clone(),
    )?;
    Ok((screen, film))
}

/// The contact sheet: each pose rendered over the whole canvas at 1 px a
/// canvas px and cut to its cell ([`super::strip`]).
fn strip(
    output: &Path,
    sketch: &Sketch,
    anim: &Animation,
    job: &RenderJob,
    n: u32,
) -> Result<Written, JobError> {
    use super::strip;
    let size = bounds::fitted_size(sketch.canvas.width, sketch.canvas.height);
    let (mut screen, film) = stage(size, sketch, anim)?;
    let times = strip::times(n, film.clip().duration);
    let look = Look {
        follow: false,
        onion: 0,
        ..job.look
    };
    let mut frames = Vec::new();
    for &t in &times {
        frames.push(film.frame(t, f32::INFINITY, &look, |frame| screen.render(frame))?);
    }
    let cuts = strip::cells(anim, &times, sketch.ground);
    let fill = if job.look.transparent {
        image::Rgba([0, 0, 0, 0])
    } else {
        image::Rgba(Palette::default().paper)
    };
    let sheet = strip::compose(&frames, &cuts, fill);
    output::write_png(output, &sheet)?;
    let holds = Holds::Strip {
        poses: times.len(),
        size: sheet.dimensions(),
        seconds: film.clip().duration,
    };
    Written::of(output, holds).map_err(|source| JobError::Io {
        path: output.to_owned(),
        source,
    })
}

/// ffmpeg turns the frame folder into `output` (through a temp file, so a
/// failed encode leaves nothing half-written).
fn encode_mp4(dir: &Path, fps: f64, output: &Path) -> Result<(), JobError> {
    let tmp = output.with_extension("tmp.mp4");
    let status = std::process::Command::new("ffmpeg")
        .args(["-loglevel", "error", "-y", "-framerate"])
        .arg(fps.to_string())
        .arg("-i")
        .arg(dir.join("frame-%05d.png"))
        .args([
            "-pix_fmt",
            "yuv420p",
            "-vf",
            "pad=ceil(iw/2)*2:ceil(ih/2)*2",
        ])
        .arg(&tmp)
        .status();
    match status {
        Ok(s) if s.success() => std::fs::rename(&tmp, output).map_err(|source| JobError::Io {
            path: output.to_owned(),
            source,
        }),
        _ => {
            let _ = std::fs::remove_file(&tmp);
            Err(JobError::Ffmpeg(output.to_owned()))
        }
    }
}

fn has_ffmpeg() -> bool {
    std::process::Command::new("ffmpeg")
        .arg("-version")
        .output()
        .is_ok_and(|r| r.status.success())
}

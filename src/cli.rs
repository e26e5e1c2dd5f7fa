//! The commands, each a thin function over the library. Errors become a
//! [`Failure`]: one message and an exit status (2 bad input, 1 otherwise).

use crate::{Cli, Command};
use motion_doodle::character::{Character, Summary};
use motion_doodle::segment::{self, Motion, Reading};
use motion_doodle::sketch::{Facing, LoadError, Sketch};
use std::fmt::Write as _;
use std::path::Path;

/// A command that did not succeed: what to print, and the exit status.
pub struct Failure {
    pub message: String,
    pub status: u8,
}

impl Failure {
    fn bad_input(message: impl ToString) -> Self {
        Failure {
            message: message.to_string(),
            status: 2,
        }
    }

    fn other(message: impl ToString) -> Self {
        Failure {
            message: message.to_string(),
            status: 1,
        }
    }
}

impl From<LoadError> for Failure {
    fn from(e: LoadError) -> Self {
        // Every load failure is bad input, a missing file included: the
        // person named a file that cannot be read as a sketch.
        Failure::bad_input(e)
    }
}

pub fn run(cli: Cli) -> Result<(), Failure> {
    match cli.command {
        None => not_built("the window (doodle [FILE])", "the app"),
        Some(Command::Play { .. }) => not_built("doodle play", "the app"),
        Some(Command::Info { file }) => info(&file),
        Some(Command::Parse { file, json }) => parse(&file, json),
        Some(Command::Export {
            file,
            output,
            fps,
            cubic: _,
        }) => export(&file, &output, fps),
        Some(Command::Render {
            file,
            output,
            at,
            size,
            fps,
            replay,
            follow,
            onion,
            transparent,
            skinning,
        }) => render(
            &file,
            &output,
            &RenderOptions {
                at,
                size,
                fps,
                replay,
                look: motion_doodle::render::film::Look {
                    skinning: match skinning {
                        crate::Skinning::Dqs => motion_doodle::render::Skinning::Dqs,
                        crate::Skinning::Lbs => motion_doodle::render::Skinning::Lbs,
                    },
                    follow,
                    onion: onion.unwrap_or(0),
                    transparent,
                    ..Default::default()
                },
            },
        ),
    }
}

fn not_built(what: &str, stage: &str) -> Result<(), Failure> {
    Err(Failure::other(format!(
        "{what} is not built yet (it arrives with {stage})"
    )))
}

/// Parses `WxH`, both sides from 1 to 16384.
pub fn parse_size(text: &str) -> Result<(u32, u32), String> {
    let (w, h) = text
        .split_once(['x', 'X'])
        .ok_or_else(|| format!("size \"{text}\" is not WxH, e.g. 1280x720"))?;
    let side = |s: &str| match s.trim().parse::<u32>() {
        Ok(v) if (1..=16384).contains(&v) => Ok(v),
        _ => Err(format!(
            "size \"{text}\": each side is a whole number from 1 to 16384"
        )),
    };
    Ok((side(w)?, side(h)?))
}

/// The sketch's character, or the refusal naming the file (exit 2).
fn character(path: &Path, sketch: &Sketch) -> Result<Character, Failure> {
    Character::from_sketch(sketch).map_err(|e| {
        Failure::bad_input(format!(
            "{}: the character cannot be read: {e}",
            path.display()
        ))
    })
}

fn info(path: &Path) -> Result<(), Failure> {
    use motion_doodle::export::Format;
    if matches!(Format::of(path), Some(Format::ClipRon | Format::ClipJson)) {
        return clip_info(path);
    }
    let sketch = Sketch::load(path)?;
    emit(&describe(path, &sketch))
}

/// A clip file (`.clip.ron`, `.clip.json`): its duration and tracks.
fn clip_info(path: &Path) -> Result<(), Failure> {
    use motion_doodle::curves::{AnyTrack, Clip};
    let clip = Clip::load(path).map_err(Failure::bad_input)?;
    let mut out = format!(
        "{}: a clip (keyframes), format version 1\n  duration   {:.3} s\n  tracks     {}\n",
        path.display(),
        clip.duration,
        clip.tracks.len()
    );
    for (name, track) in &clip.tracks {
        let (kind, keys) = match track {
            AnyTrack::Scalar(t) => ("angle", t.keys().len()),
            AnyTrack::Vec2(t) => ("position", t.keys().len()),
            AnyTrack::Quat(t) => ("rotation", t.keys().len()),
        };
        let _ = writeln!(out, "    {name:<16} {kind:<9} {keys} keys");
    }
    emit(&out)
}

fn describe(path: &Path, s: &Sketch) -> String {
    let mut out = String::new();
    let samples = |strokes: &[motion_doodle::sketch::Stroke]| -> usize {
        strokes.iter().map(|s| s.points.len()).sum()
    };
    let plural = |n: usize, word: &str| {
        if n == 1 {
            format!("{n} {word}")
        } else {
            format!("{n} {word}s")
        }
    };
    let _ = writeln!(out, "{}: sketch, format version 1", path.display());
    let _ = writeln!(
        out,
        "  canvas     {} × {} px, ground at y = {}",
        s.canvas.width, s.canvas.height, s.ground
    );
    let reading = match Character::from_sketch(s) {
        Ok(c) => format!(
            "reads as a character H = {:.1} px facing {}{}",
            c.height,
            c.facing,
            match c.details.len() {
                0 => String::new(),
                n => format!(", {}", plural(n, "detail")),
            }
        ),
        Err(e) => format!("does not read as a character: {e}"),
    };
    if s.uses_builtin_character() {
        let _ = writeln!(out, "  character  built-in; {reading}");
    } else {
        let _ = writeln!(
            out,
            "  character  drawn: {}, {}; links {}",
            plural(s.character.len(), "stroke"),
            plural(samples(&s.character), "sample"),
            if s.links.is_some() {
                "set by hand"
            } else {
                "inferred"
            }
        );
        let _ = writeln!(out, "             {reading}");
    }
    let motion_span = match (
        s.motion.first().and_then(|m| m.start()),
        s.motion.last().and_then(|m| m.end()),
    ) {
        (Some(a), Some(b)) => format!(", {:.2} s (sketch time {a:.3} to {b:.3} s)", b - a),
        _ => String::new(),
    };
    let _ = writeln!(
        out,
        "  motion     {}, {}{motion_span}",
        plural(s.motion.len(), "stroke"),
        plural(samples(&s.motion), "sample"),
    );
    let duration = match (s.first_time(), s.last_time()) {
        (Some(a), Some(b)) => format!("{:.2} s", b - a),
        _ => "empty".into(),
    };
    let _ = writeln!(
        out,
        "  in all     {}, {}, drawn over {duration}",
        plural(s.character.len() + s.motion.len(), "stroke"),
        plural(s.sample_count(), "sample"),
    );
    let _ = writeln!(out, "  speed      {}", s.speed);
    let _ = writeln!(out, "  edits      {}", s.edits.len());
    out
}

/// The character the doodle is read for: its height H, its facing, and the
/// `character` block of `doodle parse --json`.
fn character_of(path: &Path, sketch: &Sketch) -> Result<(f32, Facing, Summary), Failure> {
    let c = character(path, sketch)?;
    Ok((c.height, c.facing, c.summary()))
}

/// Reads the doodle and applies the file's edits; an edit whose motion no
/// longer exists is reported on stderr, kept and not applied.
fn read(path: &Path, sketch: &Sketch, h: f32, facing: Facing) -> Reading {
    let mut reading = segment::read_sketch(sketch, h, facing);
    let report = segment::apply_edits(&mut reading.motions, &sketch.edits);
    for i in report.orphans {
        eprintln!(
            "doodle: {}: edits[{i}] (at t = {} s): no motion starts there any more; kept, not applied",
            path.display(),
            sketch.edits[i].at
        );
    }
    reading
}

fn parse(path: &Path, json: bool) -> Result<(), Failure> {
    let sketch = Sketch::load(path)?;
    let (h, facing, character) = character_of(path, &sketch)?;
    let reading = read(path, &sketch, h, facing);
    if json {
        /// The document of `docs/commands.md`, fields in its order.
        #[derive(serde::Serialize)]
        struct Doc<'a> {
            character: Summary,
            motions: &'a [Motion],
            tokens: &'a [segment::Token],
        }
        let doc = Doc {
            character,
            motions: &reading.motions,
            tokens: &reading.tokens,
        };
        let text = serde_json::to_string_pretty(&doc).map_err(Failure::other)?;
        emit(&(text + "\n"))
    } else {
        emit(&table(path, h, facing, &reading.motions))
    }
}

/// Writes to stdout; a reader that went away (`| head`) is no error.
fn emit(text: &str) -> Result<(), Failure> {
    use std::io::Write;
    match std::io::stdout().lock().write_all(text.as_bytes()) {
        Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => {
            Err(Failure::other(format!("cannot write the output: {e}")))
        }
        _ => Ok(()),
    }
}

fn table(path: &Path, h: f32, facing: Facing, motions: &[Motion]) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "{}: {} motions read for a character {h:.1} px tall facing {facing}",
        path.display(),
        motions.len()
    );
    let _ = writeln!(
        out,
        "{:>3}  {:<15} {:<9} {:>8} {:>8} {:>8} {:>8} {:>8} {:>7} {:>5}",
        "#", "kind", "direction", "t0 s", "t1 s", "x0", "x1", "distance", "height", "loops"
    );
    for (i, m) in motions.iter().enumerate() {
        let _ = writeln!(
            out,
            "{:>3}  {:<15} {:<9} {:>8.3} {:>8.3} {:>8.1} {:>8.1} {:>8.1} {:>7.1} {:>5}{}",
            i + 1,
            m.kind.as_str(),
            m.direction.as_str(),
            m.t0,
            m.t1,
            m.x0,
            m.x1,
            m.distance,
            m.height,
            m.loops,
            if m.edited { "  (edited)" } else { "" }
        );
    }
    out
}

/// The sketch's animation: its character and the clip synthesized from its
/// motions (edits applied), as every output sees it.
pub struct Animation {
    pub character: motion_doodle::character::Character,
    pub clip: motion_doodle::curves::Clip,
}

pub fn animate(path: &Path, sketch: &Sketch) -> Result<Animation, Failure> {
    let character = character(path, sketch)?;
    let reading = read(path, sketch, character.height, character.facing);
    let settings = motion_doodle::synth::Settings::for_sketch(sketch, &character);
    let clip = motion_doodle::synth::synthesize(&character, settings, &reading.motions).clip();
    Ok(Animation { character, clip })
}

fn export(path: &Path, output: &Path, fps: f64) -> Result<(), Failure> {
    use motion_doodle::export::{self, Format};
    let lower = output.to_string_lossy().to_lowercase();
    if [".glb", ".gltf", ".bvh"].iter().any(|e| lower.ends_with(e)) {
        Sketch::load(path)?;
        return not_built("glTF and BVH export", "the export issue");
    }
    let Some(format) = Format::of(output) else {
        let images = [".png", ".gif", ".mp4"];
        let name = output.to_string_lossy().to_lowercase();
        let hint = if images.iter().any(|e| name.ends_with(e)) || name.ends_with('/') {
            "; use doodle render for images"
        } else {
            ""
        };
        return Err(Failure::bad_input(format!(
            "{}: doodle export writes {}{hint}",
            output.display(),
            Format::NAMES
        )));
    };
    if !(fps.is_finite() && fps > 0.0 && fps <= 1000.0) {
        return Err(Failure::bad_input(format!(
            "--fps {fps}: frames per second must be above 0 and at most 1000"
        )));
    }
    let sketch = Sketch::load(path)?;
    let anim = animate(path, &sketch)?;
    let text = match format {
        Format::ClipRon => anim.clip.to_ron().map_err(Failure::other)?,
        Format::ClipJson => anim.clip.to_json().map_err(Failure::other)?,
        Format::Csv => export::write_csv(&export::bake(&anim.clip, &anim.character.skeleton, fps)),
    };
    motion_doodle::atomic::write(output, text.as_bytes())
        .map_err(|e| Failure::other(format!("{}: cannot write: {e}", output.display())))
}

/// What `doodle render` was asked for.
struct RenderOptions {
    at: Option<f64>,
    size: Option<(u32, u32)>,
    fps: f64,
    replay: bool,
    look: motion_doodle::render::film::Look,
}

/// What a render's output names.
enum Picture {
    Png,
    Gif,
    Mp4,
    Folder,
}

fn picture_of(output: &Path) -> Option<Picture> {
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

fn render(path: &Path, output: &Path, o: &RenderOptions) -> Result<(), Failure> {
    use motion_doodle::render::{film::Film, headless::Offscreen, output as out};
    let Some(picture) = picture_of(output) else {
        let hint = if motion_doodle::export::Format::of(output).is_some() {
            "; use doodle export for keyframes"
        } else {
            ""
        };
        return Err(Failure::bad_input(format!(
            "{}: doodle render writes .png, .gif, .mp4 or a folder of frames (a name ending in /){hint}",
            output.display()
        )));
    };
    if !(o.fps.is_finite() && o.fps > 0.0 && o.fps <= 240.0) {
        return Err(Failure::bad_input(format!(
            "--fps {}: frames per second must be above 0 and at most 240",
            o.fps
        )));
    }
    if matches!(picture, Picture::Mp4) && !has_ffmpeg() {
        return Err(Failure::other(format!(
            "{}: writing .mp4 needs ffmpeg, which is not installed (apt-get install ffmpeg); .gif and frame folders need nothing",
            output.display()
        )));
    }
    let sketch = Sketch::load(path)?;
    let anim = animate(path, &sketch)?;
    let (w, h) = o.size.unwrap_or((
        sketch.canvas.width.round().clamp(1.0, 16384.0) as u32,
        sketch.canvas.height.round().clamp(1.0, 16384.0) as u32,
    ));
    let mut screen = Offscreen::new(w, h).map_err(Failure::other)?;
    let film = Film::new(screen.renderer(), &sketch, &anim.character, anim.clip)
        .map_err(Failure::other)?;
    let duration = film.clip().duration;
    let written = |e: out::OutputError| Failure::other(e);
    let mut shot = |t: f32| {
        let until = if o.replay { t } else { f32::INFINITY };
        film.frame(t, until, &o.look, |frame| screen.render(frame))
            .map_err(Failure::other)
    };
    let times = || {
        let n = (duration as f64 * o.fps + 1e-9).floor() as usize;
        (0..=n).map(move |k| (k as f64 / o.fps) as f32)
    };
    // Every frame of the clip in turn, with a progress bar on a terminal.
    let mut each_frame = |sink: &mut dyn FnMut(usize, &image::RgbaImage) -> Result<(), Failure>| {
        let bar = progress(times().count());
        for (k, t) in times().enumerate() {
            sink(k, &shot(t)?)?;
            bar.inc(1);
        }
        bar.finish_and_clear();
        Ok::<(), Failure>(())
    };
    match picture {
        Picture::Png => {
            let t = o.at.map_or(duration / 2.0, |t| t as f32);
            if !t.is_finite() {
                return Err(Failure::bad_input(format!("--at {t}: not a time")));
            }
            out::write_png(output, &shot(t)?).map_err(written)
        }
        Picture::Folder => {
            std::fs::create_dir_all(output)
                .map_err(|e| Failure::other(format!("{}: {e}", output.display())))?;
            each_frame(&mut |k, img| out::write_frame(output, k, img).map(drop).map_err(written))
        }
        Picture::Gif => {
            let palette = motion_doodle::render::Palette::default();
            let mut gif = out::GifWriter::new(output, w, h, o.fps, &palette).map_err(written)?;
            each_frame(&mut |_, img| gif.push(img).map_err(written))?;
            gif.finish().map_err(written)
        }
        Picture::Mp4 => {
            let dir = std::env::temp_dir().join(format!("doodle-frames-{}", std::process::id()));
            std::fs::create_dir_all(&dir)
                .map_err(|e| Failure::other(format!("{}: {e}", dir.display())))?;
            each_frame(&mut |k, img| out::write_frame(&dir, k, img).map(drop).map_err(written))?;
            let tmp = output.with_extension("tmp.mp4");
            let status = std::process::Command::new("ffmpeg")
                .args(["-loglevel", "error", "-y", "-framerate"])
                .arg(o.fps.to_string())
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
            let _ = std::fs::remove_dir_all(&dir);
            match status {
                Ok(s) if s.success() => std::fs::rename(&tmp, output)
                    .map_err(|e| Failure::other(format!("{}: {e}", output.display()))),
                _ => {
                    let _ = std::fs::remove_file(&tmp);
                    Err(Failure::other(format!(
                        "{}: ffmpeg could not encode the frames",
                        output.display()
                    )))
                }
            }
        }
    }
}

/// A progress bar on the terminal for renders of many frames (indicatif
/// draws nothing when stderr is not a terminal, as in tests and pipes).
fn progress(frames: usize) -> indicatif::ProgressBar {
    let bar = indicatif::ProgressBar::new(frames as u64);
    if frames < 30 {
        bar.set_draw_target(indicatif::ProgressDrawTarget::hidden());
    }
    bar.set_style(
        indicatif::ProgressStyle::with_template("{bar:40} {pos}/{len} frames, {eta} left")
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    bar
}

fn has_ffmpeg() -> bool {
    std::process::Command::new("ffmpeg")
        .arg("-version")
        .output()
        .is_ok_and(|r| r.status.success())
}

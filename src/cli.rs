//! The commands, each a thin function over the library. Errors become a
//! [`Failure`]: one message and an exit status (2 bad input, 1 otherwise).

use crate::{Cli, Command, Quiet};
use motion_doodle::character::Character;
use motion_doodle::export::{self, ExportOptions};
use motion_doodle::render::job::{self, RenderJob};
use motion_doodle::segment::{self, Motion};
use motion_doodle::sketch::bounds::{self, MAX_ONION, MAX_SIDE};
use motion_doodle::sketch::written::Written;
use motion_doodle::sketch::{Facing, LoadError, Sketch};
use motion_doodle::synth::{self, Animation};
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
        None => window(motion_doodle::app::Options {
            file: cli.file,
            restore: cli.restore,
            play: false,
        }),
        Some(Command::Play { file }) => window(motion_doodle::app::Options {
            file: Some(file),
            restore: false,
            play: true,
        }),
        Some(Command::Info { file }) => info(&file),
        Some(Command::Parse { file, json }) => parse(&file, json),
        Some(Command::Check { file, json }) => check(&file, json),
        Some(Command::Export {
            file,
            output,
            fps,
            cubic,
            quiet: Quiet { quiet },
        }) => export(&file, &output, &ExportOptions { fps, cubic }).and_then(|w| wrote(&w, quiet)),
        Some(Command::Render {
            file,
            output,
            at,
            size,
            fps,
            replay,
            follow,
            onion,
            strip,
            transparent,
            skinning,
            quiet: Quiet { quiet },
        }) => render(
            &file,
            &output,
            &RenderJob {
                at,
                size,
                fps,
                replay,
                strip,
                look: motion_doodle::render::film::Look {
                    skinning: match skinning {
                        crate::Skinning::Dqs => motion_doodle::figure::Skinning::Dqs,
                        crate::Skinning::Lbs => motion_doodle::figure::Skinning::Lbs,
                    },
                    follow,
                    onion: onion.unwrap_or(0),
                    transparent,
                    ..Default::default()
                },
            },
            quiet,
        )
        .and_then(|w| wrote(&w, quiet)),
    }
}

/// The one line on stdout that says what a command wrote, unless `-q`.
fn wrote(written: &Written, quiet: bool) -> Result<(), Failure> {
    if quiet {
        Ok(())
    } else {
        emit(&format!("wrote {written}\n"))
    }
}

/// The window (`doodle [FILE]`, `doodle play FILE`).
fn window(options: motion_doodle::app::Options) -> Result<(), Failure> {
    motion_doodle::app::run(options).map_err(|e| Failure {
        status: if e.is_bad_input() { 2 } else { 1 },
        message: e.to_string(),
    })
}

/// Parses `WxH`, both sides from 1 to [`MAX_SIDE`].
pub fn parse_size(text: &str) -> Result<(u32, u32), String> {
    let (w, h) = text
        .split_once(['x', 'X'])
        .ok_or_else(|| format!("size \"{text}\" is not WxH, e.g. 1280x720"))?;
    let side = |s: &str| match s.trim().parse::<u32>() {
        Ok(v) if (1..=MAX_SIDE).contains(&v) => Ok(v),
        _ => Err(format!(
            "size \"{text}\": each side is a whole number from 1 to {MAX_SIDE}"
        )),
    };
    Ok((side(w)?, side(h)?))
}

/// Parses `--onion N`, N at most [`MAX_ONION`].
pub fn parse_onion(text: &str) -> Result<u32, String> {
    let n: u32 = text
        .trim()
        .parse()
        .map_err(|_| format!("\"{text}\" is not a whole number of ghosts"))?;
    bounds::check_onion(n).map_err(|_| format!("at most {MAX_ONION} ghosts each side"))?;
    Ok(n)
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
    use motion_doodle::curves::AnyTrack;
    let clip = export::load_clip(path).map_err(Failure::bad_input)?;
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
    // A sketch is written as version 2 only when it has terrain.
    let version = if s.terrain.is_empty() {
        motion_doodle::sketch::FORMAT_VERSION_FLAT
    } else {
        motion_doodle::sketch::FORMAT_VERSION
    };
    let _ = writeln!(out, "{}: sketch, format version {version}", path.display());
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
    // Only a sketch with terrain says so: the lines of one without stay
    // as they were.
    if !s.terrain.is_empty() {
        let _ = writeln!(
            out,
            "  terrain    {}, {}",
            plural(s.terrain.len(), "stroke"),
            plural(samples(&s.terrain), "sample"),
        );
    }
    let duration = match (s.first_time(), s.last_time()) {
        (Some(a), Some(b)) => format!("{:.2} s", b - a),
        _ => "empty".into(),
    };
    let _ = writeln!(
        out,
        "  in all     {}, {}, drawn over {duration}",
        plural(
            s.character.len() + s.motion.len() + s.terrain.len(),
            "stroke"
        ),
        plural(s.sample_count(), "sample"),
    );
    let _ = writeln!(out, "  speed      {}", s.speed);
    let _ = writeln!(out, "  edits      {}", s.edits.len());
    out
}

/// The sketch read (edits applied); an edit whose motion no longer exists
/// is reported on stderr, kept and not applied.
fn read(path: &Path, sketch: &Sketch) -> Result<synth::Read, Failure> {
    let read = synth::read(sketch).map_err(|e| {
        Failure::bad_input(format!(
            "{}: the character cannot be read: {e}",
            path.display()
        ))
    })?;
    for &i in &read.orphans {
        eprintln!(
            "doodle: {}: edits[{i}] (at t = {} s): no motion starts there any more; kept, not applied",
            path.display(),
            sketch.edits[i].at
        );
    }
    Ok(read)
}

/// The sketch's animation, for an output: read, its clip's length checked
/// against its bound before the synthesizer's work, synthesized.
fn animate(path: &Path, sketch: &Sketch) -> Result<Animation, Failure> {
    let read = read(path, sketch)?;
    bounds::check_clip(read.clip_seconds())
        .map_err(|e| Failure::bad_input(format!("{}: {e}", path.display())))?;
    Ok(read.synthesize())
}

fn parse(path: &Path, json: bool) -> Result<(), Failure> {
    let sketch = Sketch::load(path)?;
    // The reading only: the clip is not needed for the table or the JSON.
    let read = read(path, &sketch)?;
    let reading = &read.reading;
    let (h, facing) = (read.character.height, read.character.facing);
    if json {
        /// The document of `docs/commands.md`, fields in its order.
        #[derive(serde::Serialize)]
        struct Doc<'a> {
            character: motion_doodle::character::Summary,
            motions: &'a [Motion],
            tokens: &'a [segment::Token],
        }
        let doc = Doc {
            character: read.character.summary(),
            motions: &reading.motions,
            tokens: &reading.tokens,
        };
        let text = serde_json::to_string_pretty(&doc).map_err(Failure::other)?;
        emit(&(text + "\n"))
    } else {
        emit(&table(path, h, facing, &reading.motions))
    }
}

/// `doodle check`: the report on stdout; exit 1 naming what is out.
fn check(path: &Path, json: bool) -> Result<(), Failure> {
    let sketch = Sketch::load(path)?;
    let anim = animate(path, &sketch)?;
    let report = synth::check::check(&anim, synth::limits::Limits::builtin());
    if json {
        let text = serde_json::to_string_pretty(&report).map_err(Failure::other)?;
        emit(&(text + "\n"))?;
    } else {
        emit(&report.text(&path.display().to_string()))?;
    }
    if report.ok {
        return Ok(());
    }
    let mut out: Vec<&str> = Vec::new();
    if report.outside > 0 {
        out.push("joint limits");
    }
    out.extend(report.figures.iter().filter(|f| !f.ok).map(|f| f.name));
    Err(Failure::other(format!(
        "{}: not within its limits: {}",
        path.display(),
        out.join(", ")
    )))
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

fn export(path: &Path, output: &Path, options: &ExportOptions) -> Result<Written, Failure> {
    // The request is checked before the sketch is read.
    export::format_of(output).map_err(Failure::bad_input)?;
    export::check_fps(options.fps).map_err(Failure::bad_input)?;
    let sketch = Sketch::load(path)?;
    let anim = animate(path, &sketch)?;
    export::write_file_with_terrain(output, &anim, &sketch.terrain, options).map_err(|e| Failure {
        status: if e.is_bad_input() { 2 } else { 1 },
        message: e.to_string(),
    })
}

fn render(path: &Path, output: &Path, job: &RenderJob, quiet: bool) -> Result<Written, Failure> {
    let failure = |e: job::JobError| Failure {
        status: if e.is_bad_input() { 2 } else { 1 },
        message: match &e {
            // A keyframe name is pointed at the command that writes it.
            job::JobError::UnknownFormat { path } if export::Format::of(path).is_some() => {
                format!("{e}; use doodle export for keyframes")
            }
            _ => e.to_string(),
        },
    };
    job::check(output, job).map_err(failure)?;
    let sketch = Sketch::load(path)?;
    let anim = animate(path, &sketch)?;
    let mut bar: Option<indicatif::ProgressBar> = None;
    let result = job::render_file(output, &sketch, &anim, job, &mut |done, all| {
        bar.get_or_insert_with(|| progress(all, quiet))
            .set_position(done as u64);
    });
    if let Some(bar) = bar {
        bar.finish_and_clear();
    }
    result.map_err(failure)
}

/// A progress bar on the terminal for renders of many frames (indicatif
/// draws nothing when stderr is not a terminal, as in tests and pipes), and
/// none with `-q`.
fn progress(frames: usize, quiet: bool) -> indicatif::ProgressBar {
    let bar = indicatif::ProgressBar::new(frames as u64);
    if frames < 30 || quiet {
        bar.set_draw_target(indicatif::ProgressDrawTarget::hidden());
    }
    bar.set_style(
        indicatif::ProgressStyle::with_template("{bar:40} {pos}/{len} frames, {eta} left")
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    bar
}

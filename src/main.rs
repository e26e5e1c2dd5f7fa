//! The `doodle` command: the window, and every headless command over the
//! same library calls (`docs/commands.md`).
//!
//! This file only parses the command line and turns the library's typed
//! errors into one message on stderr and an exit status: 0 success, 2 bad
//! input, 1 anything else.

mod cli;

use clap::{Parser, Subcommand, ValueEnum};
use std::path::PathBuf;
use std::process::ExitCode;

/// Sketch a character, doodle its motion, watch it move.
///
/// With no command, opens the window on FILE (created on first save) or on
/// a new sketch. A FILE named like a command is opened with `doodle ./play`.
#[derive(Parser, Debug)]
#[command(name = "doodle", version, args_conflicts_with_subcommands = true)]
pub struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
    /// Sketch file to open in the window.
    file: Option<PathBuf>,
    /// Restore the autosaved recovery file without asking.
    #[arg(long)]
    restore: bool,
}

/// `-q`: what export and render print on success.
#[derive(clap::Args, Debug, Clone, Copy)]
pub struct Quiet {
    /// Print nothing on success: no line saying what was written, no
    /// progress bar (errors and warnings still go to stderr).
    #[arg(short, long)]
    quiet: bool,
}

#[derive(Subcommand, Debug)]
pub enum Command {
    /// Replay the drawing at its recorded speed in the window, then loop the
    /// animation.
    Play { file: PathBuf },
    /// What the file holds: strokes, samples, duration, canvas, character.
    Info { file: PathBuf },
    /// The motions read from the doodle, and the character.
    Parse {
        file: PathBuf,
        /// Print the JSON document of docs/commands.md instead of a table.
        #[arg(long)]
        json: bool,
    },
    /// Whether the animation is one a body could make: joint limits, foot
    /// skate and ground penetration, landings and apexes against the
    /// doodle, the centre of mass in flight, the largest key-to-key step.
    /// Exit 0 when all are within their limits, 1 when something is not.
    Check {
        file: PathBuf,
        /// Print the report as JSON.
        #[arg(long)]
        json: bool,
    },
    /// Keyframes, in the format of OUT's extension: .clip.ron, .clip.json,
    /// .csv, .glb, .gltf, .bvh.
    Export {
        file: PathBuf,
        /// Output file; its extension picks the format.
        #[arg(short, long)]
        output: PathBuf,
        /// Frames per second of baked keys, from 1 to 240.
        #[arg(long, default_value_t = 30.0)]
        fps: f64,
        /// glTF: write CUBICSPLINE keys from the clip's own Hermite tracks.
        #[arg(long)]
        cubic: bool,
        #[command(flatten)]
        quiet: Quiet,
    },
    /// Pictures, in the format of OUT's extension: .png (one frame), .gif,
    /// .mp4 (through ffmpeg), or a folder of numbered PNG frames.
    ///
    /// GIF frame delays are rounded to hundredths of a second, so 30 fps
    /// plays at 33⅓ ms a frame.
    Render {
        file: PathBuf,
        /// Output file or folder; its extension picks the format.
        #[arg(short, long)]
        output: PathBuf,
        /// Clip time in seconds of a PNG frame (default: the middle).
        #[arg(long)]
        at: Option<f64>,
        /// Picture size, WxH, each side at most 8192 (default: the canvas
        /// size).
        #[arg(long, value_parser = cli::parse_size)]
        size: Option<(u32, u32)>,
        /// Frames per second of animated output, from 1 to 240.
        #[arg(long, default_value_t = 30.0)]
        fps: f64,
        /// Render the drawing as it was made, the pen redrawn.
        #[arg(long)]
        replay: bool,
        /// Follow the character along the ground, framed about 3 times its
        /// height; the ground stays put so a jump's height shows.
        #[arg(long)]
        follow: bool,
        /// Ghost poses before and after, N each side (at most 32).
        #[arg(long, value_name = "N", value_parser = cli::parse_onion)]
        onion: Option<u32>,
        /// A contact sheet: N poses evenly spaced over the clip, side by side
        /// on one PNG (OUT must be a .png).
        #[arg(long, value_name = "N")]
        strip: Option<u32>,
        /// Leave the background clear in PNG output.
        #[arg(long)]
        transparent: bool,
        /// Skinning: dual quaternions (keeps a bent elbow's volume) or linear
        /// blend.
        #[arg(long, value_enum, default_value_t = Skinning::Dqs)]
        skinning: Skinning,
        #[command(flatten)]
        quiet: Quiet,
    },
}

#[derive(Clone, Copy, Debug, ValueEnum)]
pub enum Skinning {
    Dqs,
    Lbs,
}

fn main() -> ExitCode {
    if let Some((name, value)) = motion_doodle::render::headless::quiet_probe_setting() {
        // SAFETY: no other thread exists yet, so nothing reads the
        // environment while it changes.
        unsafe { std::env::set_var(name, value) };
    }
    let cli = Cli::parse();
    match cli::run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(failure) => {
            eprintln!("doodle: {}", failure.message);
            ExitCode::from(failure.status)
        }
    }
}

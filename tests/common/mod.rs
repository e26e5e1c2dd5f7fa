//! What the integration tests share: running the `doodle` binary.

#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::Command;

pub mod window;

/// Runs `doodle` with `args`: (exit code, stdout, stderr). Whatever the
/// input, it must not panic.
pub fn doodle(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_doodle"))
        .args(args)
        .output()
        .expect("doodle runs");
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    assert!(!err.contains("panicked"), "doodle {args:?} panicked: {err}");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        err,
    )
}

/// A sample sketch by name.
pub fn sample(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("sketches")
        .join(format!("{name}.ron"))
}

/// Every sample sketch, by name, sorted.
pub fn samples() -> Vec<String> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("sketches");
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .expect("sketches/ lists")
        .filter_map(|e| {
            let name = e.ok()?.file_name().into_string().ok()?;
            name.strip_suffix(".ron").map(str::to_owned)
        })
        .collect();
    names.sort();
    names
}

/// One frame of a baked CSV: its time and each joint's (name, x, y), in
/// file order.
pub type CsvFrame = (f64, Vec<(String, f32, f32)>);

/// A baked CSV (`frame,time,joint,x,y`), frame by frame.
pub fn read_csv(path: &Path) -> Vec<CsvFrame> {
    let text = std::fs::read_to_string(path).expect("the CSV reads");
    let mut frames: Vec<CsvFrame> = Vec::new();
    for line in text.lines().skip(1) {
        let f: Vec<&str> = line.split(',').collect();
        assert_eq!(f.len(), 5, "CSV line {line:?}");
        let frame: usize = f[0].parse().expect("frame number");
        if frame == frames.len() {
            frames.push((f[1].parse().expect("time"), Vec::new()));
        }
        frames[frame].1.push((
            f[2].to_owned(),
            f[3].parse().expect("x"),
            f[4].parse().expect("y"),
        ));
    }
    frames
}

/// A line on the test run's own stderr: libtest captures `eprintln!` of a
/// passing test, so this writes past the capture and the line shows in
/// CI's log beside the `ok`.
pub fn say(line: &str) {
    use std::io::Write;
    let _ = writeln!(std::io::stderr().lock(), "{line}");
}

/// Says, past the capture, that a test did not run, and why.
pub fn say_skipped(test: &str, why: &str) {
    say(&format!("SKIPPED {test}: {why}"));
}

/// Whether the GPU tests are switched off (`DOODLE_SKIP_GPU`, for a machine
/// with no Vulkan or GL driver); says so when they are.
pub fn gpu_skipped(test: &str) -> bool {
    let skip = std::env::var_os("DOODLE_SKIP_GPU").is_some();
    if skip {
        say_skipped(
            test,
            "DOODLE_SKIP_GPU is set (no GPU driver on this machine)",
        );
    }
    skip
}

/// A sketch with terrain (format version 2): a ramp from the ground up to
/// a ledge, a staircase of four steps and a platform, drawn before a short
/// doodle of two steps from the built-in character's feet (which stays
/// clear of the terrain, so every terrain stroke's ink shows).
pub fn terrain_sketch() -> motion_doodle::sketch::Sketch {
    use motion_doodle::sketch::{Sample, Sketch, Stroke};
    let stroke = |points: &[(f32, f32)], t0: f64| {
        Stroke::new(
            points
                .iter()
                .enumerate()
                .map(|(i, &(x, y))| Sample::new(x, y, t0 + 0.1 * i as f64))
                .collect(),
        )
    };
    let ramp = stroke(&[(520.0, 600.0), (700.0, 480.0), (780.0, 480.0)], 1.0);
    let stairs = stroke(
        &[
            (820.0, 600.0),
            (820.0, 570.0),
            (860.0, 570.0),
            (860.0, 540.0),
            (900.0, 540.0),
            (900.0, 510.0),
            (940.0, 510.0),
            (940.0, 480.0),
            (980.0, 480.0),
        ],
        2.0,
    );
    let platform = stroke(&[(1020.0, 380.0), (1200.0, 380.0)], 3.5);
    // Two steps forward from x = 192: arcs 20 px high, 120 Hz.
    let doodle = Stroke::new(
        (0..=240)
            .map(|i| {
                let u = i as f32 / 240.0;
                let x = 192.0 + 200.0 * u;
                let y = 600.0 - 20.0 * (std::f32::consts::PI * 2.0 * u).sin().abs();
                Sample::new(x, y, 5.0 + i as f64 / 120.0)
            })
            .collect(),
    );
    let sketch = Sketch {
        motion: vec![doodle],
        terrain: vec![ramp, stairs, platform],
        ..Sketch::default()
    };
    sketch.validate().expect("the terrain sketch is valid");
    sketch
}

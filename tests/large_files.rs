//! Large sketch files read in linear time and small memory
//! (`docs/sketch-format.md`, Bounds): the 1.7 M-sample file of issue 16 in
//! under 2 s and 300 MB, a file at the 64 MiB limit in under 3 s, and under
//! 150 bytes a sample above a fixed base.
//!
//! They take seconds and measure the machine, so they are ignored by
//! default; run them on a quiet machine with
//!
//!     cargo test --release --test large_files -- --ignored --nocapture
//!
//! Each measures `doodle parse` (reading, the character, the segmenter,
//! the synthesizer and the table) as a child process, its peak memory
//! from the kernel's high-water mark (Linux).

use motion_doodle::sketch::{MAX_FILE_BYTES, Sample, Sketch, Stroke};
use std::path::Path;
use std::process::Command;
use std::time::{Duration, Instant};

/// The doodle of issue 16: one stroke, x = 100 + 0.01 i, y = 600 − 50
/// |sin(i / 300)|, t = i / 120, for i below `n`.
fn issue_doodle(n: usize) -> Sketch {
    let points = (0..n)
        .map(|i| {
            let i = i as f64;
            Sample::new(
                (100.0 + 0.01 * i) as f32,
                (600.0 - 50.0 * (i / 300.0).sin().abs()) as f32,
                i / 120.0,
            )
        })
        .collect();
    let mut sketch = Sketch::default();
    sketch.motion.push(Stroke::new(points));
    sketch
}

/// Runs `doodle parse` on `path`: its wall time and peak resident memory
/// (VmHWM, sampled until it exits) in bytes.
fn parse_measured(path: &Path) -> (Duration, u64) {
    let start = Instant::now();
    let mut child = Command::new(env!("CARGO_BIN_EXE_doodle"))
        .arg("parse")
        .arg(path)
        .stdout(std::process::Stdio::null())
        .spawn()
        .expect("doodle runs");
    let status_file = format!("/proc/{}/status", child.id());
    let mut peak = 0u64;
    loop {
        if let Ok(status) = std::fs::read_to_string(&status_file)
            && let Some(kb) = status
                .lines()
                .find_map(|l| l.strip_prefix("VmHWM:"))
                .and_then(|v| v.trim().trim_end_matches("kB").trim().parse::<u64>().ok())
        {
            peak = peak.max(kb * 1024);
        }
        if let Some(status) = child.try_wait().expect("doodle is waited for") {
            assert!(status.success(), "doodle parse {} failed", path.display());
            break;
        }
        std::thread::sleep(Duration::from_millis(2));
    }
    (start.elapsed(), peak)
}

/// The fixed base of memory the bound allows above 150 bytes a sample:
/// the binary, its libraries and the built-in character take under 10 MB.
const BASE: u64 = 32_000_000;

fn report(name: &str, samples: usize, bytes: u64, time: Duration, peak: u64) {
    println!(
        "{name}: {samples} samples, {:.1} MB: parse {:.2} s, peak {:.0} MB ({:.0} bytes a sample)",
        bytes as f64 / 1e6,
        time.as_secs_f64(),
        peak as f64 / 1e6,
        peak as f64 / samples as f64
    );
}

#[test]
#[ignore = "seconds of work; measures the machine"]
fn the_issue_file_of_1_7_million_samples_parses_in_2_s_and_300_mb() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("large.ron");
    let n = 1_700_000;
    issue_doodle(n).save(&path).unwrap();
    let bytes = std::fs::metadata(&path).unwrap().len();
    let (time, peak) = parse_measured(&path);
    report("issue file", n, bytes, time, peak);
    assert!(time < Duration::from_secs(2), "{time:?}");
    assert!(peak < 300_000_000, "peak {peak} bytes");
    assert!(peak < BASE + 150 * n as u64, "peak {peak} bytes");
}

#[test]
#[ignore = "seconds of work; measures the machine"]
fn a_file_at_the_64_mib_limit_parses_in_3_s_at_150_bytes_a_sample() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("limit.ron");
    // The issue's doodle, as long as fits the limit: scale from the text of
    // the 1.7 M samples, then shorten until it fits.
    let probe = motion_doodle::sketch::write_ron(&issue_doodle(1_700_000)).len() as f64;
    let mut n = (MAX_FILE_BYTES as f64 / probe * 1.7e6) as usize;
    let text = loop {
        let text = motion_doodle::sketch::write_ron(&issue_doodle(n));
        if text.len() as u64 <= MAX_FILE_BYTES {
            break text;
        }
        n -= n / 200;
    };
    std::fs::write(&path, text).unwrap();
    let bytes = std::fs::metadata(&path).unwrap().len();
    assert!(bytes <= MAX_FILE_BYTES && bytes > MAX_FILE_BYTES * 98 / 100);
    let (time, peak) = parse_measured(&path);
    report("64 MiB file", n, bytes, time, peak);
    assert!(time < Duration::from_secs(3), "{time:?}");
    assert!(peak < BASE + 150 * n as u64, "peak {peak} bytes");
}

//! What the integration tests share: running the `doodle` binary.

#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::Command;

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

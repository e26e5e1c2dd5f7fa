//! The window tests' fixture: an X server of the test's own (Xvfb), a
//! temporary folder, the `doodle` window started in it and driven with
//! xdotool, and the app's `DOODLE_LOG` to wait on.
//!
//! A test that cannot run here says so on stderr, with the reason, past
//! the test harness's capture (so `cargo test` shows it even when the test
//! passes); on CI (`CI` set) a missing tool fails the test instead.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

/// What one window test works in: its X server and its folder.
pub struct Fixture {
    pub x: Xvfb,
    pub dir: tempfile::TempDir,
}

impl Fixture {
    /// The X server and folder for `test`, or `None` when the window
    /// tests cannot run here (said on stderr, with why).
    pub fn new(test: &str) -> Option<Fixture> {
        if let Some(reason) = cannot_run() {
            super::say_skipped(test, &reason);
            return None;
        }
        Some(Fixture {
            x: Xvfb::start(),
            dir: tempfile::tempdir().expect("a temporary folder"),
        })
    }

    /// A path in the test's folder.
    pub fn path(&self, name: &str) -> PathBuf {
        self.dir.path().join(name)
    }

    /// Starts `doodle ARGS` in the folder, with `env`.
    pub fn start(&self, args: &[&str], env: &[(&str, &Path)]) -> App {
        App::start(&self.x, self.dir.path(), args, env)
    }
}

/// Why the window tests cannot run here, if they cannot.
fn cannot_run() -> Option<String> {
    if std::env::var_os("DOODLE_SKIP_GPU").is_some() {
        return Some("DOODLE_SKIP_GPU is set".into());
    }
    for (tool, package) in [("Xvfb", "xvfb"), ("xdotool", "xdotool")] {
        let found = std::env::var_os("PATH")
            .is_some_and(|p| std::env::split_paths(&p).any(|d| d.join(tool).is_file()));
        if !found {
            let reason = format!("{tool} is not installed (apt-get install {package})");
            assert!(std::env::var_os("CI").is_none(), "on CI: {reason}");
            return Some(reason);
        }
    }
    None
}

/// How long any one condition may take to come true.
pub const PATIENCE: Duration = Duration::from_secs(60);

/// An X server of the test's own; killed when dropped.
pub struct Xvfb {
    child: Child,
    display: String,
}

impl Xvfb {
    /// A server on a display it picks itself (`-displayfd`: it tries
    /// displays until one is free and then writes its number), so tests in
    /// parallel never share one.
    pub fn start() -> Xvfb {
        let mut child = Command::new("Xvfb")
            .args([
                "-displayfd",
                "1",
                "-screen",
                "0",
                "1920x1080x24",
                "-nolisten",
                "tcp",
            ])
            .stdout(Stdio::piped())
            .stderr(Stdio::null())
            .spawn()
            .expect("Xvfb is installed (apt-get install xvfb)");
        let stdout = child.stdout.take().unwrap();
        let (send, receive) = std::sync::mpsc::channel();
        std::thread::spawn(move || {
            let mut reader = std::io::BufReader::new(stdout);
            let mut line = String::new();
            let _ = std::io::BufRead::read_line(&mut reader, &mut line);
            let _ = send.send(line);
            // Keep the pipe open for as long as the server runs.
            let _ = std::io::copy(&mut reader, &mut std::io::sink());
        });
        let line = receive
            .recv_timeout(Duration::from_secs(30))
            .expect("Xvfb starts and names its display");
        let n: u32 = line.trim().parse().expect("a display number");
        Xvfb {
            child,
            display: format!(":{n}"),
        }
    }
}

impl Drop for Xvfb {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

/// The window running on an X server, with its log.
pub struct App {
    pub child: Child,
    pub log: PathBuf,
    display: String,
    window: String,
    /// The canvas origin in window px.
    pub origin: (f32, f32),
    /// Window px per canvas px.
    pub zoom: f32,
}

impl App {
    /// Starts `doodle ARGS` in `dir` with `env` and waits until its window
    /// is mapped and its canvas placed.
    pub fn start(x: &Xvfb, dir: &Path, args: &[&str], env: &[(&str, &Path)]) -> App {
        let log = dir.join(format!("log-{}.txt", unique()));
        let mut cmd = Command::new(env!("CARGO_BIN_EXE_doodle"));
        cmd.args(args)
            .current_dir(dir)
            .env("DISPLAY", &x.display)
            .env("DOODLE_LOG", &log)
            .env("XDG_DATA_HOME", dir.join("data"))
            .env("XDG_RUNTIME_DIR", dir)
            .stdout(Stdio::null())
            .stderr(Stdio::piped());
        for (k, v) in env {
            cmd.env(k, v);
        }
        let child = cmd.spawn().expect("doodle starts");
        let mut app = App {
            child,
            log,
            display: x.display.clone(),
            window: String::new(),
            origin: (0.0, 0.0),
            zoom: 1.0,
        };
        let line = app.wait_line("canvas ");
        let field = |name: &str| -> f32 {
            line.split_whitespace()
                .find_map(|w| w.strip_prefix(name))
                .and_then(|v| v.parse().ok())
                .unwrap_or_else(|| panic!("no {name} in {line}"))
        };
        app.origin = (field("x="), field("y="));
        assert_eq!(field("zoom="), 1.0, "a new window shows the canvas 1:1");
        // By process id: a window of a process killed a moment ago may
        // still be known to the server by the same name.
        let pid = app.child.id().to_string();
        let out = app.xdotool(&["search", "--sync", "--pid", &pid, "--name", "Motion Doodle"]);
        app.window = out.lines().next().expect("a window id").trim().to_string();
        app.xdotool(&["windowfocus", "--sync", &app.window.clone()]);
        app
    }

    pub fn xdotool(&self, args: &[&str]) -> String {
        let out = Command::new("timeout")
            .arg("30")
            .arg("xdotool")
            .args(args)
            .env("DISPLAY", &self.display)
            .output()
            .expect("xdotool is installed (apt-get install xdotool)");
        assert!(out.status.success(), "xdotool {args:?} failed: {out:?}");
        String::from_utf8_lossy(&out.stdout).into_owned()
    }

    /// Runs an xdotool script (one command a line) from stdin.
    pub fn script(&self, script: &str) {
        let mut child = Command::new("xdotool")
            .arg("-")
            .env("DISPLAY", &self.display)
            .stdin(Stdio::piped())
            .spawn()
            .expect("xdotool runs");
        child
            .stdin
            .take()
            .unwrap()
            .write_all(script.as_bytes())
            .unwrap();
        assert!(child.wait().unwrap().success());
    }

    pub fn key(&self, key: &str) {
        self.xdotool(&["key", key]);
    }

    pub fn lines(&self) -> Vec<String> {
        std::fs::read_to_string(&self.log)
            .unwrap_or_default()
            .lines()
            .map(str::to_owned)
            .collect()
    }

    /// Waits for the `n`th log line starting with `prefix` and returns it.
    pub fn wait_nth(&mut self, prefix: &str, n: usize) -> String {
        let start = Instant::now();
        loop {
            let found: Vec<String> = self
                .lines()
                .into_iter()
                .filter(|l| l.starts_with(prefix))
                .collect();
            if found.len() >= n {
                return found[n - 1].clone();
            }
            if let Some(status) = self.child.try_wait().unwrap() {
                let mut err = String::new();
                if let Some(mut e) = self.child.stderr.take() {
                    let _ = std::io::Read::read_to_string(&mut e, &mut err);
                }
                panic!("doodle exited ({status}) before logging {prefix:?}: {err}");
            }
            assert!(
                start.elapsed() < PATIENCE,
                "no {prefix:?} line in the log: {:?}",
                self.lines().iter().rev().take(5).collect::<Vec<_>>()
            );
            std::thread::sleep(Duration::from_millis(20));
        }
    }

    pub fn wait_line(&mut self, prefix: &str) -> String {
        self.wait_nth(prefix, 1)
    }

    /// Waits for the app to exit by itself; its status.
    pub fn wait_exit(&mut self) -> std::process::ExitStatus {
        let start = Instant::now();
        loop {
            if let Some(status) = self.child.try_wait().unwrap() {
                return status;
            }
            assert!(start.elapsed() < PATIENCE, "doodle did not quit");
            std::thread::sleep(Duration::from_millis(20));
        }
    }

    /// An xdotool script drawing `stroke` (canvas px, sketch-time gaps
    /// kept as sleeps), the pen going down first and up at the end as asked.
    pub fn stroke_script(
        &self,
        points: &[motion_doodle::sketch::Sample],
        down: bool,
        up: bool,
    ) -> String {
        let mut s = String::new();
        let mut last_t: Option<f64> = None;
        for (i, p) in points.iter().enumerate() {
            if let Some(t) = last_t {
                s += &format!("sleep {:.4}\n", (p.t - t).max(0.0));
            }
            last_t = Some(p.t);
            s += &format!(
                "mousemove --window {} {} {}\n",
                self.window,
                (p.x * self.zoom + self.origin.0).round(),
                (p.y * self.zoom + self.origin.1).round()
            );
            if i == 0 && down {
                s += "mousedown 1\n";
            }
        }
        if up {
            s += "mouseup 1\n";
        }
        s
    }
}

impl App {
    /// Waits for a frame presented after the first log line starting
    /// with `prefix` (what that line's frame showed is on screen).
    pub fn wait_frame_after(&mut self, prefix: &str) {
        self.wait_line(prefix);
        let start = Instant::now();
        loop {
            let lines = self.lines();
            let at = lines.iter().position(|l| l.starts_with(prefix));
            if at.is_some_and(|i| lines[i..].iter().any(|l| l.starts_with("frame "))) {
                return;
            }
            assert!(start.elapsed() < PATIENCE, "no frame after {prefix:?}");
            std::thread::sleep(Duration::from_millis(20));
        }
    }

    /// Whether a line starting with `prefix` is in the log.
    pub fn logged(&self, prefix: &str) -> bool {
        self.lines().iter().any(|l| l.starts_with(prefix))
    }

    /// `Ctrl+S` (the file has a name), then `Ctrl+Q`: saved and gone.
    pub fn save_and_quit(&mut self) {
        let saves = self
            .lines()
            .iter()
            .filter(|l| l.starts_with("saved "))
            .count();
        self.key("ctrl+s");
        self.wait_nth("saved ", saves + 1);
        self.quit();
    }

    /// `Ctrl+Q` with nothing unsaved: the window closes, exit 0.
    pub fn quit(&mut self) {
        self.key("ctrl+q");
        assert!(self.wait_exit().success(), "doodle quits cleanly");
    }
}

impl Drop for App {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

fn unique() -> u64 {
    use std::sync::atomic::{AtomicU64, Ordering};
    static N: AtomicU64 = AtomicU64::new(0);
    N.fetch_add(1, Ordering::Relaxed)
}

//! The window end to end: the real `doodle` window under Xvfb, driven with
//! synthetic pointer and key events from xdotool.
//!
//! Each test takes a [`Fixture`] (`tests/common/window.rs`): its own X
//! server on a free display, so the tests run in parallel, and its own
//! folder. They wait on conditions (the window mapped, a line in the app's
//! `DOODLE_LOG`, a file written, the process gone), never on fixed sleeps,
//! except the pen's own timing between samples. `DOODLE_SKIP_GPU` skips
//! them, as it skips the other GPU tests, and each skipped test says so on
//! stderr; CI runs them on lavapipe.

mod common;

use common::window::Fixture;
use common::{doodle, sample, say};
use doodle_testkit::doodle::{DoodleSpec, Gesture, draw};
use doodle_testkit::hand::{Hand, Rng};
use motion_doodle::sketch::{MotionKind, Sketch, Stroke};
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::{Duration, Instant};

/// A doodle of walk, jump, walk, hop from the built-in character's feet
/// (at 15% of 1280 px, on the ground at 600), drawn by the test kit's hand
/// at 60 Hz, as one stroke.
fn doodle_from_the_feet() -> (Stroke, Vec<MotionKind>) {
    let h = 160.0;
    let kinds = [
        MotionKind::Walk,
        MotionKind::Jump,
        MotionKind::Walk,
        MotionKind::Hop,
    ];
    let mut sizes = Rng::new(5);
    let gestures = kinds
        .iter()
        .map(|&k| Gesture::random(k, motion_doodle::sketch::Direction::Forward, h, &mut sizes))
        .collect();
    let spec = DoodleSpec {
        h,
        facing: motion_doodle::sketch::Facing::Right,
        start: glam::Vec2::new(192.0, 600.0),
        t0: 0.0,
        gestures,
        hand: Hand {
            rate: 60.0,
            speed: 500.0,
            ..Hand::default()
        },
        shear: 0.0,
        drift: 0.0,
        lifts: Vec::new(),
        lift_time: 0.0,
    };
    let doodle = draw(&spec, &mut Rng::new(9));
    assert_eq!(doodle.strokes.len(), 1);
    (
        doodle.strokes[0].clone(),
        doodle.truth.iter().map(|t| t.kind).collect(),
    )
}

fn kinds_of(json: &str) -> Vec<String> {
    let doc: serde_json::Value = serde_json::from_str(json).unwrap();
    doc["motions"]
        .as_array()
        .unwrap()
        .iter()
        .map(|m| m["kind"].as_str().unwrap().to_string())
        .collect()
}

fn percentile(mut v: Vec<f64>, p: f64) -> f64 {
    v.sort_by(f64::total_cmp);
    v[((v.len() as f64 - 1.0) * p).round() as usize]
}

/// Draws a doodle of several gestures from the character's feet with a
/// screenshot mid-way, saves, quits; the file reads as those gestures, and
/// what the window read live is what `doodle export` reads from the file.
#[test]
fn draw_save_quit_reads_as_the_gestures() {
    let started = Instant::now();
    let Some(fx) = Fixture::new("draw_save_quit_reads_as_the_gestures") else {
        return;
    };
    let file = fx.path("doodle.ron");
    let live = fx.path("live.clip.ron");
    let mut app = fx.start(
        &[file.to_str().unwrap()],
        &[
            ("DOODLE_LIVE_CLIP", &live),
            ("DOODLE_SCREENSHOTS", fx.dir.path()),
        ],
    );
    let (stroke, truth) = doodle_from_the_feet();
    let half = stroke.points.len() / 2;
    // Mid-way, the pen still moving, the window's own screenshot (F12):
    // waiting for it with the pen held still would draw a pause.
    let script = app.stroke_script(&stroke.points[..half], true, false)
        + "key F12\n"
        + &app.stroke_script(&stroke.points[half - 1..], false, true);
    app.script(&script);
    let shot = app.wait_line("screenshot ");
    let shot = PathBuf::from(shot.trim_start_matches("screenshot "));
    app.wait_line("autosaved ");
    app.save_and_quit();

    // The saved file reads as the gestures drawn.
    let (code, json, err) = doodle(&["parse", "--json", file.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    let read = kinds_of(&json);
    let want: Vec<String> = truth.iter().map(|k| k.as_str().to_string()).collect();
    assert_eq!(read, want, "the saved doodle reads as drawn");
    let saved = Sketch::load(&file).unwrap();
    assert_eq!(saved.motion.len(), 1);
    assert!(saved.uses_builtin_character());

    // The live reading and clip are the file's.
    let exported = fx.path("export.clip.ron");
    let (code, _, err) = doodle(&[
        "export",
        file.to_str().unwrap(),
        "-o",
        exported.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    assert_eq!(
        std::fs::read_to_string(&live).unwrap(),
        std::fs::read_to_string(&exported).unwrap(),
        "the window's live clip is the one exported from the saved file"
    );

    // The screenshot: the character (ink) near its feet and a walk label
    // (the walk colour) above the doodle.
    let img = image::open(&shot).unwrap().to_rgba8();
    let has = |rgb: [u8; 3], x0: f32, x1: f32, y0: f32, y1: f32| {
        let (ox, oy) = app.origin;
        (((x0 + ox) as u32)..((x1 + ox) as u32)).any(|x| {
            (((y0 + oy) as u32)..((y1 + oy) as u32)).any(|y| {
                let p = img
                    .get_pixel(x.min(img.width() - 1), y.min(img.height() - 1))
                    .0;
                p[..3].iter().zip(rgb).all(|(a, b)| a.abs_diff(b) <= 8)
            })
        })
    };
    assert!(
        has([38, 38, 46], 100.0, 700.0, 400.0, 600.0),
        "the character is drawn"
    );
    assert!(
        has([31, 119, 180], 150.0, 900.0, 300.0, 600.0),
        "a walk is labelled"
    );

    // Kept for a person to look at: the screenshot and the app's log.
    let keep = Path::new(env!("CARGO_TARGET_TMPDIR")).join("app_window");
    std::fs::create_dir_all(&keep).unwrap();
    std::fs::copy(&shot, keep.join("mid-doodle.png")).unwrap();
    std::fs::copy(&app.log, keep.join("draw-log.txt")).unwrap();

    // Frame times while drawing, and pen-up to the character moving.
    let lines = app.lines();
    let drawing: Vec<f64> = lines
        .iter()
        .filter(|l| l.starts_with("frame ") && l.contains("drawing=1"))
        .filter_map(|l| l.split_whitespace().find_map(|w| w.strip_prefix("ms=")))
        .filter_map(|v| v.parse().ok())
        .collect();
    assert!(drawing.len() >= 3, "frames are drawn while the pen moves");
    let latency: Vec<f64> = lines
        .iter()
        .filter_map(|l| l.strip_prefix("lift latency_ms="))
        .filter_map(|v| v.parse().ok())
        .collect();
    say(&format!(
        "frames while drawing: {} frames, median {:.1} ms, p95 {:.1} ms; pen-up to moving {:?} ms; test took {:.1} s",
        drawing.len(),
        percentile(drawing.clone(), 0.5),
        percentile(drawing, 0.95),
        latency,
        started.elapsed().as_secs_f64()
    ));
}

/// SIGKILL after some strokes; `--restore` brings back every finished one.
#[test]
fn killed_and_restored_keeps_every_finished_stroke() {
    let Some(fx) = Fixture::new("killed_and_restored_keeps_every_finished_stroke") else {
        return;
    };
    let file = fx.path("kept.ron");
    let mut app = fx.start(&[file.to_str().unwrap()], &[]);
    let strokes = 3;
    for k in 0..strokes {
        let points = hop_at(250.0 + 200.0 * k as f32);
        app.script(&app.stroke_script(&points, true, true));
        app.wait_nth("autosaved ", k + 1);
    }
    // A stroke still under the pen when the app dies is not finished.
    app.script(&app.stroke_script(
        &[
            motion_doodle::sketch::Sample::new(900.0, 600.0, 0.0),
            motion_doodle::sketch::Sample::new(950.0, 560.0, 0.05),
        ],
        true,
        false,
    ));
    // Quitting with unsaved work asks first.
    app.key("ctrl+q");
    app.wait_frame_after("quit asked");
    assert!(
        app.child.try_wait().unwrap().is_none(),
        "the window stays open"
    );
    let recovery = fx.path("kept.ron.recovery.ron");
    let before = Sketch::load(&recovery).unwrap();
    assert_eq!(before.motion.len(), strokes);
    app.child.kill().unwrap(); // SIGKILL
    app.child.wait().unwrap();
    app.xdotool(&["mouseup", "1"]);
    assert!(!file.exists(), "nothing was saved");

    let mut again = fx.start(&[file.to_str().unwrap(), "--restore"], &[]);
    again.save_and_quit();
    let saved = Sketch::load(&file).unwrap();
    assert_eq!(saved.motion, before.motion, "every finished stroke is back");
    assert!(saved.motion.iter().all(|s| s.points.len() >= 10));
    assert!(!recovery.exists(), "a save removes the recovery file");
}

/// `doodle play` shows what `doodle render --replay` renders, frame for
/// frame, and reads the motions and keyframes `parse` and `export` do.
#[test]
fn play_shows_what_render_replay_renders() {
    let Some(fx) = Fixture::new("play_shows_what_render_replay_renders") else {
        return;
    };
    play_matches_the_command_line(&fx, &sample("jump"));
}

/// The same over terrain: the window draws the world as `doodle render`
/// does, pixel for pixel.
#[test]
fn play_over_terrain_shows_what_render_replay_renders() {
    let Some(fx) = Fixture::new("play_over_terrain_shows_what_render_replay_renders") else {
        return;
    };
    let file = fx.path("terrain.ron");
    common::terrain_sketch().save(&file).unwrap();
    play_matches_the_command_line(&fx, &file);
}

/// `doodle play FILE`'s frames are `doodle render FILE --replay`'s, its
/// motions `doodle parse`'s and its live clip `doodle export`'s.
fn play_matches_the_command_line(fx: &Fixture, file: &Path) {
    let played = fx.path("played");
    let live = fx.path("live.clip.ron");
    let mut app = fx.start(
        &["play", file.to_str().unwrap()],
        &[("DOODLE_FRAMES", &played), ("DOODLE_LIVE_CLIP", &live)],
    );
    let done = app.wait_line("frames done ");
    assert!(app.wait_exit().success());
    let window_motions: Vec<String> = app
        .lines()
        .into_iter()
        .filter(|l| l.starts_with("motion "))
        .collect();

    let rendered = fx.path("rendered/");
    let (code, _, err) = doodle(&[
        "render",
        file.to_str().unwrap(),
        "--replay",
        "-o",
        rendered.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    let frames = |d: &Path| {
        let mut v: Vec<PathBuf> = std::fs::read_dir(d)
            .unwrap()
            .map(|e| e.unwrap().path())
            .collect();
        v.sort();
        v
    };
    let (a, b) = (frames(&played), frames(&rendered));
    assert!(a.len() > 10);
    assert_eq!(a.len(), b.len(), "as many frames");
    assert_eq!(done, format!("frames done {}", a.len()));
    for (pa, pb) in a.iter().zip(&b) {
        assert_eq!(pa.file_name(), pb.file_name());
        let (ia, ib) = (
            image::open(pa).unwrap().to_rgba8(),
            image::open(pb).unwrap().to_rgba8(),
        );
        assert_eq!(ia.dimensions(), ib.dimensions());
        let differ = ia
            .pixels()
            .zip(ib.pixels())
            .filter(|(p, q)| p.0.iter().zip(q.0).any(|(a, b)| a.abs_diff(b) > 2))
            .count();
        assert_eq!(differ, 0, "{} differs from doodle render", pa.display());
    }

    // The same motions as `doodle parse`, the same keys as `doodle export`.
    let (code, json, _) = doodle(&["parse", "--json", file.to_str().unwrap()]);
    assert_eq!(code, 0);
    let doc: serde_json::Value = serde_json::from_str(&json).unwrap();
    let parsed: Vec<String> = doc["motions"]
        .as_array()
        .unwrap()
        .iter()
        .map(|m| {
            format!(
                "motion kind={} t0={:.6} t1={:.6}",
                m["kind"].as_str().unwrap(),
                m["t0"].as_f64().unwrap(),
                m["t1"].as_f64().unwrap()
            )
        })
        .collect();
    assert_eq!(window_motions, parsed);
    let exported = fx.path("export.clip.ron");
    let (code, _, _) = doodle(&[
        "export",
        file.to_str().unwrap(),
        "-o",
        exported.to_str().unwrap(),
    ]);
    assert_eq!(code, 0);
    assert_eq!(
        std::fs::read_to_string(&live).unwrap(),
        std::fs::read_to_string(&exported).unwrap()
    );
}

/// World mode (`W`): the strokes drawn are the file's terrain, where they
/// were drawn, and undo takes one back like any stroke.
#[test]
fn world_strokes_drawn_in_the_window_are_the_files_terrain() {
    let Some(fx) = Fixture::new("world_strokes_drawn_in_the_window_are_the_files_terrain") else {
        return;
    };
    let file = fx.path("world.ron");
    let mut app = fx.start(&[file.to_str().unwrap()], &[]);
    let line = |a: (f32, f32), b: (f32, f32)| -> Vec<motion_doodle::sketch::Sample> {
        (0..=20)
            .map(|i| {
                let u = i as f32 / 20.0;
                motion_doodle::sketch::Sample::new(
                    a.0 + (b.0 - a.0) * u,
                    a.1 + (b.1 - a.1) * u,
                    i as f64 / 60.0,
                )
            })
            .collect()
    };
    let strokes = [
        line((700.0, 450.0), (950.0, 450.0)),
        line((300.0, 600.0), (550.0, 500.0)),
        line((1000.0, 320.0), (1200.0, 320.0)),
    ];
    // One character stroke first: a character that cannot be read yet,
    // so the canvas has no film and still shows the world.
    app.key("c");
    app.wait_line("mode character");
    app.script(&app.stroke_script(&line((100.0, 150.0), (160.0, 150.0)), true, true));
    app.wait_nth("autosaved ", 1);
    app.key("w");
    app.wait_line("mode world");
    for (k, stroke) in strokes.iter().enumerate() {
        app.script(&app.stroke_script(stroke, true, true));
        app.wait_nth("autosaved ", k + 2);
    }
    app.key("F12");
    let shot = app.wait_line("screenshot ");
    // Written in the app's folder, the fixture's, unless the path says.
    let shot = fx.path(shot.trim_start_matches("screenshot "));
    app.key("ctrl+z");
    app.wait_nth("autosaved ", strokes.len() + 2);
    app.save_and_quit();

    // On screen: ink along every terrain stroke, the fill under the first.
    let img = image::open(&shot).unwrap().to_rgba8();
    let (ox, oy) = app.origin;
    let near = |x: f32, y: f32, rgb: [u8; 3], tolerance: u8| {
        (-2..=2).any(|dy| {
            (-2..=2).any(|dx| {
                let px = ((x * app.zoom + ox).round() as i64 + dx).clamp(0, img.width() as i64 - 1);
                let py =
                    ((y * app.zoom + oy).round() as i64 + dy).clamp(0, img.height() as i64 - 1);
                let p = img.get_pixel(px as u32, py as u32).0;
                p[..3]
                    .iter()
                    .zip(rgb)
                    .all(|(a, b)| a.abs_diff(b) <= tolerance)
            })
        })
    };
    let ink = motion_doodle::figure::Palette::default().ink;
    let fill = motion_doodle::figure::Palette::default().fill();
    for (i, stroke) in strokes.iter().enumerate() {
        for p in stroke.iter().step_by(4) {
            assert!(
                near(p.x, p.y, [ink[0], ink[1], ink[2]], 12),
                "no ink on terrain stroke {i} at ({}, {})",
                p.x,
                p.y
            );
        }
    }
    assert!(
        near(825.0, 530.0, [fill[0], fill[1], fill[2]], 4),
        "the fill under the first stroke"
    );
    let keep = Path::new(env!("CARGO_TARGET_TMPDIR")).join("app_window");
    std::fs::create_dir_all(&keep).unwrap();
    std::fs::copy(&shot, keep.join("world.png")).unwrap();

    let text = std::fs::read_to_string(&file).unwrap();
    assert!(text.contains("version: 2"), "{text}");
    let saved = Sketch::load(&file).unwrap();
    assert!(saved.motion.is_empty());
    assert_eq!(saved.character.len(), 1);
    assert_eq!(saved.terrain.len(), 2, "the third stroke undone");
    for (drawn, kept) in strokes.iter().zip(&saved.terrain) {
        let (a, b) = (drawn[0], drawn[drawn.len() - 1]);
        let (p, q) = (kept.points[0], kept.points[kept.points.len() - 1]);
        for (want, got) in [(a, p), (b, q)] {
            assert!(
                (want.x - got.x).abs() <= 2.0 && (want.y - got.y).abs() <= 2.0,
                "drawn at ({}, {}), kept at ({}, {})",
                want.x,
                want.y,
                got.x,
                got.y
            );
        }
    }
}

/// A file that does not load is refused before any window opens.
#[test]
fn a_bad_file_is_refused_without_a_window() {
    let dir = tempfile::tempdir().unwrap();
    let bad = dir.path().join("bad.ron");
    std::fs::write(&bad, "(version: 1, canvas: oops)").unwrap();
    for args in [
        vec![bad.to_str().unwrap()],
        vec!["play", bad.to_str().unwrap()],
    ] {
        let (code, _, err) = doodle(&args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(err.contains("bad.ron"), "{err}");
    }
    let missing = dir.path().join("missing.ron");
    let (code, _, err) = doodle(&["play", missing.to_str().unwrap()]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("missing.ron"), "{err}");
}

/// Character mode (`C`): seven links drawn in the window read as the
/// character drawn, and the saved file keeps its strokes.
#[test]
fn a_character_drawn_in_the_window_reads_as_drawn() {
    let Some(fx) = Fixture::new("a_character_drawn_in_the_window_reads_as_drawn") else {
        return;
    };
    let file = fx.path("drawn.ron");
    let mut app = fx.start(&[file.to_str().unwrap()], &[]);
    app.key("c");
    app.wait_line("mode character");
    let drawn = doodle_testkit::character::CharacterSpec::new(200.0)
        .at(glam::Vec2::new(640.0, 600.0))
        .draw();
    for (k, stroke) in drawn.strokes.iter().enumerate() {
        // Every other sample at the hand's pace: the shape is what counts.
        let points: Vec<_> = stroke.points.iter().step_by(2).copied().collect();
        app.script(&app.stroke_script(&points, true, true));
        app.wait_nth("autosaved ", k + 1);
    }
    app.save_and_quit();
    let saved = Sketch::load(&file).unwrap();
    assert_eq!(saved.character.len(), drawn.strokes.len());
    assert!(saved.motion.is_empty());
    let (code, json, err) = doodle(&["parse", "--json", file.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    let doc: serde_json::Value = serde_json::from_str(&json).unwrap();
    assert_eq!(doc["character"]["builtin"], false);
    for link in motion_doodle::sketch::Link::ALL {
        assert_eq!(
            doc["character"]["links"][link.as_str()].as_u64(),
            Some(drawn.truth.links.get(link) as u64),
            "{} is read as the stroke drawn for it",
            link.as_str()
        );
    }
}

/// A recovery file left by a session that died is offered at the next
/// start; Enter restores it, Escape discards it.
#[test]
fn the_next_start_offers_to_restore() {
    let Some(fx) = Fixture::new("the_next_start_offers_to_restore") else {
        return;
    };
    let file = fx.path("offered.ron");
    let recovery = fx.path("offered.ron.recovery.ron");
    let mut left = Sketch::default();
    left.motion.push(doodle_from_the_feet().0);
    left.save(&recovery).unwrap();

    let mut app = fx.start(&[file.to_str().unwrap()], &[]);
    app.wait_line("restore offered ");
    app.key("Return");
    app.wait_line("restored ");
    app.save_and_quit();
    assert_eq!(Sketch::load(&file).unwrap().motion, left.motion);
    assert!(!recovery.exists());

    // Declined: the file stays as saved and the recovery file goes.
    left.save(&recovery).unwrap();
    let mut again = fx.start(&[file.to_str().unwrap()], &[]);
    again.wait_line("restore offered ");
    again.key("Escape");
    again.wait_line("recovery discarded ");
    again.quit();
    assert!(!recovery.exists());
}

/// Without an X server the window is a clear error, not a panic.
#[test]
fn no_display_is_a_clear_error() {
    let dir = tempfile::tempdir().unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_doodle"))
        .current_dir(dir.path())
        .env_remove("DISPLAY")
        .env_remove("WAYLAND_DISPLAY")
        .env_remove("WAYLAND_SOCKET")
        .env("XDG_DATA_HOME", dir.path())
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert!(err.contains("cannot open a window"), "{err}");
    assert!(!err.contains("panicked"), "{err}");
}

/// Zoomed in (`=`), a stroke still lands where it is drawn on the canvas.
#[test]
fn zoomed_strokes_land_on_the_canvas_where_drawn() {
    let Some(fx) = Fixture::new("zoomed_strokes_land_on_the_canvas_where_drawn") else {
        return;
    };
    let file = fx.path("zoomed.ron");
    let mut app = fx.start(&[file.to_str().unwrap()], &[]);
    app.key("equal");
    let line = app.wait_line("canvas x=");
    let line = if line.contains("zoom=1.25") {
        line
    } else {
        app.wait_nth("canvas x=", 2)
    };
    assert!(line.contains("zoom=1.25"), "{line}");
    app.zoom = 1.25;
    let points: Vec<_> = (0..10)
        .map(|i| {
            motion_doodle::sketch::Sample::new(
                200.0 + 40.0 * i as f32,
                300.0 - 8.0 * i as f32,
                i as f64 / 60.0,
            )
        })
        .collect();
    app.script(&app.stroke_script(&points, true, true));
    app.wait_line("autosaved ");
    // Down past the bottom of the view (the canvas is 900 px tall now):
    // the view scrolls with the pen.
    let down: Vec<_> = (0..12)
        .map(|i| {
            motion_doodle::sketch::Sample::new(700.0, 500.0 + 15.0 * i as f32, i as f64 / 30.0)
        })
        .collect();
    // The pen stays down past the edge until the view has followed it.
    app.script(&app.stroke_script(&down, true, false));
    let scrolled_line = |app: &common::window::App| {
        app.lines().iter().any(|l| {
            l.starts_with("canvas x=")
                && l.split_whitespace()
                    .find_map(|w| w.strip_prefix("y="))
                    .and_then(|v| v.parse::<f32>().ok())
                    .is_some_and(|y| y < app.origin.1 - 1.0)
        })
    };
    let start = Instant::now();
    while !scrolled_line(&app) && start.elapsed() < common::window::PATIENCE {
        std::thread::sleep(Duration::from_millis(20));
    }
    let scrolled = scrolled_line(&app);
    app.script("mouseup 1\n");
    app.wait_nth("autosaved ", 2);
    assert!(scrolled, "the view follows the pen past its edge");
    app.save_and_quit();
    let saved = Sketch::load(&file).unwrap();
    let drawn = &saved.motion[0].points;
    assert_eq!(drawn.len(), points.len());
    for (a, b) in drawn.iter().zip(&points) {
        assert!(
            (a.x - b.x).abs() <= 1.0 && (a.y - b.y).abs() <= 1.0,
            "{a:?} for {b:?}"
        );
    }
}

/// Export from the window (`Ctrl+E`, Enter on the offered name) writes the
/// GIF `doodle render` writes of the saved file.
#[test]
fn export_from_the_window_is_the_command_lines() {
    let Some(fx) = Fixture::new("export_from_the_window_is_the_command_lines") else {
        return;
    };
    let file = fx.path("exported.ron");
    let mut app = fx.start(&[file.to_str().unwrap()], &[]);
    // A short doodle: one walk from the feet.
    let (stroke, _) = doodle_from_the_feet();
    let step: Vec<_> = stroke.points.iter().take(20).copied().collect();
    app.script(&app.stroke_script(&step, true, true));
    app.wait_line("autosaved ");
    app.key("ctrl+s");
    app.wait_line("saved ");
    app.key("ctrl+e");
    app.wait_frame_after("dialog export");
    app.key("Return");
    let done = app.wait_line("exported ");
    let gif = fx.path("exported.gif");
    // The status says what was written, as `doodle render` does.
    assert!(
        done.starts_with(&format!("exported {}: ", gif.display()))
            && done.contains(" frames of ")
            && done.ends_with(" KB"),
        "{done}"
    );
    app.quit();
    let cli = fx.path("cli.gif");
    let (code, _, err) = doodle(&[
        "render",
        file.to_str().unwrap(),
        "-o",
        cli.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    assert_eq!(std::fs::read(&gif).unwrap(), std::fs::read(&cli).unwrap());
}

/// A short stroke from `x0` along the ground, hopping 90 px.
fn hop_at(x0: f32) -> Vec<motion_doodle::sketch::Sample> {
    (0..12)
        .map(|i| {
            let u = i as f32 / 11.0;
            motion_doodle::sketch::Sample::new(
                x0 + 120.0 * u,
                600.0 - 90.0 * (u * std::f32::consts::PI).sin(),
                i as f64 / 60.0,
            )
        })
        .collect()
}

/// New (`Ctrl+N`) and Open (`Ctrl+O`) with unsaved work ask first, and
/// Escape keeps the work; with the work saved they do not ask.
#[test]
fn new_and_open_with_unsaved_work_ask_first() {
    let Some(fx) = Fixture::new("new_and_open_with_unsaved_work_ask_first") else {
        return;
    };
    let file = fx.path("kept.ron");
    let mut app = fx.start(&[file.to_str().unwrap()], &[]);
    app.script(&app.stroke_script(&hop_at(250.0), true, true));
    app.wait_line("autosaved ");
    for (n, (key, asked)) in [("ctrl+n", "new asked"), ("ctrl+o", "open asked")]
        .into_iter()
        .enumerate()
    {
        app.key(key);
        app.wait_frame_after(asked);
        assert!(
            !app.logged("new sketch") && !app.logged("dialog open"),
            "{key} with unsaved work asks before it does anything"
        );
        app.key("Escape");
        app.wait_nth("cancelled", n + 1);
    }
    // The work is still there.
    app.key("ctrl+s");
    app.wait_line("saved ");
    assert_eq!(Sketch::load(&file).unwrap().motion.len(), 1);
    // Saved, Open goes straight to its dialog and New to a new sketch.
    app.key("ctrl+o");
    app.wait_frame_after("dialog open");
    app.key("Escape");
    app.wait_nth("cancelled", 3);
    app.key("ctrl+n");
    app.wait_line("new sketch");
    let lines = app.lines();
    let asked = lines.iter().filter(|l| l.ends_with(" asked")).count();
    assert_eq!(asked, 2, "only the two with unsaved work asked: {lines:?}");
    app.quit();
    assert_eq!(Sketch::load(&file).unwrap().motion.len(), 1);
}

/// Paused, nothing changing, the window draws no frames at all.
#[test]
fn a_still_window_draws_no_frames() {
    let Some(fx) = Fixture::new("a_still_window_draws_no_frames") else {
        return;
    };
    let mut app = fx.start(&[], &[]);
    let frames = |app: &common::window::App| {
        app.lines()
            .iter()
            .filter(|l| l.starts_with("frame "))
            .count()
    };
    // The first frames lay egui out; then it settles (a second with no
    // frame: on a loaded machine the first ones come late).
    app.wait_line("frame ");
    let start = Instant::now();
    let mut before = frames(&app);
    loop {
        std::thread::sleep(SETTLE);
        let now = frames(&app);
        if now == before || start.elapsed() > common::window::PATIENCE {
            break;
        }
        before = now;
    }
    std::thread::sleep(STILL);
    let drawn = frames(&app) - before;
    say(&format!(
        "a still window: {drawn} frames in {} s",
        STILL.as_secs()
    ));
    assert_eq!(drawn, 0, "a still window draws nothing");
    app.quit();
}

/// How long with no frame counts as settled (after egui's first layout
/// passes).
const SETTLE: Duration = Duration::from_secs(1);
/// How long a still window is watched: the measure.
const STILL: Duration = Duration::from_secs(5);

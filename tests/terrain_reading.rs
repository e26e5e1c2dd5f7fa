//! The reader over terrain (issue 17, `docs/terrain.md`): ramps of 10° to
//! 30°, stairs with risers of 0.05 to 0.2 H, platforms 0.3 to 1 H up, with
//! walks up and down them, jumps between heights and falls off edges, drawn
//! by the test kit's hands (`testkit::scene`).
//!
//! Every figure is on the **held-back** seeds (`hands::HELD_OUT` on); the
//! terrain reader's few numbers (`segment::terrain`) are the spec's, and
//! were looked at on the tuning seeds below it only.

use doodle_testkit::hands::{HELD_OUT, Style};
use doodle_testkit::scene::{self, Layout};
use doodle_testkit::tally::{Tally, side_by_side};
use motion_doodle::segment::{Reader, read_strokes_over};
use motion_doodle::sketch::Surface;

/// Scenes per layout and hand.
const SCENES: u64 = 120;

fn read(style: Style, layout: Layout, first: u64, n: u64) -> (Tally, Vec<String>) {
    let mut t = Tally::default();
    let mut shown = Vec::new();
    for seed in first..first + n {
        let s = scene::case(style, layout, seed);
        let surface = Surface::new(&s.terrain, s.ground);
        let reading = read_strokes_over(&s.drawn.strokes, s.h, s.facing, surface);
        let before = t.errors;
        t.add(&s.drawn.truth, &reading.motions, s.h);
        if t.errors > before && shown.len() < 6 {
            let surfaces: Vec<String> = reading
                .motions
                .iter()
                .map(|m| format!("{} {:?}→{:?}", m.kind, m.y0, m.y1))
                .collect();
            shown.push(format!(
                "{} seed {seed} (H {:.0}):\n{}  read surfaces: {}",
                layout.name(),
                s.h,
                side_by_side(&s.drawn.truth, &reading.motions),
                surfaces.join(", ")
            ));
        }
    }
    (t, shown)
}

#[test]
fn terrain_scenes_read_right() {
    let mut failures = Vec::new();
    for style in Style::ALL {
        let mut all = Tally::default();
        for layout in Layout::ALL {
            let (t, shown) = read(style, layout, HELD_OUT, SCENES);
            println!("{} {}", style.name(), t.report(layout.name()));
            for s in &shown {
                println!("{s}");
            }
            all.gestures += t.gestures;
            all.errors += t.errors;
        }
        let acc = all.accuracy();
        println!("{}: all layouts {:.2}%", style.name(), 100.0 * acc);
        // Issue 17's bar is the clean hand's 95 %; the other hands hold
        // a floor a little under what they read now (a change for the
        // worse fails, not noise).
        let floor = match style {
            Style::Clean => 0.95,
            Style::Tablet | Style::Mouse => 0.95,
            Style::Hasty => 0.88,
            // Never designed against: printed, held to no floor.
            Style::Trackpad | Style::Shaky => 0.0,
        };
        if acc < floor {
            failures.push(format!(
                "{} {:.2}% < {:.0}%",
                style.name(),
                100.0 * acc,
                100.0 * floor
            ));
        }
    }
    assert!(failures.is_empty(), "{failures:?}");
}

/// The tuning seeds' confusions, case by case (`--ignored --nocapture`):
/// what the terrain reader was looked at on. The figures of
/// [`terrain_scenes_read_right`] are on other seeds.
#[test]
#[ignore]
fn tuning_report() {
    let style = std::env::var("HAND")
        .ok()
        .and_then(|n| Style::ALL.into_iter().find(|s| s.name() == n))
        .unwrap_or(Style::Clean);
    for layout in Layout::ALL {
        let n = std::env::var("SCENES")
            .ok()
            .and_then(|v| v.parse().ok())
            .unwrap_or(SCENES);
        let (t, shown) = read(style, layout, 0, n);
        println!("{} {}", style.name(), t.report(layout.name()));
        for s in &shown {
            println!("{s}");
        }
    }
}

/// Fed sample by sample, as the window feeds it, the reader over terrain
/// reads what it reads from the file, and shows the gesture under the pen
/// while it is in the air (its samples wait for the touch-down).
#[test]
fn the_live_reading_is_the_file_reading() {
    for (layout, seed) in [
        (Layout::Platform, 3),
        (Layout::Stairs, 7),
        (Layout::Ramp, 11),
    ] {
        let s = scene::case(Style::Clean, layout, HELD_OUT + seed);
        let surface = Surface::new(&s.terrain, s.ground);
        let whole = read_strokes_over(&s.drawn.strokes, s.h, s.facing, surface.clone());
        let mut live = Reader::over(s.h, s.facing, surface);
        let mut shown_in_air = 0;
        for stroke in &s.drawn.strokes {
            for &p in &stroke.points {
                live.push(p);
                let now = live.reading();
                let airborne = now
                    .tentative
                    .as_ref()
                    .is_some_and(|m| m.kind.leaves_the_ground());
                shown_in_air += usize::from(airborne);
            }
            live.lift();
        }
        assert_eq!(live.finish().motions, whole.motions, "{}", layout.name());
        assert!(
            shown_in_air > 0,
            "{}: nothing shown in the air",
            layout.name()
        );
    }
}

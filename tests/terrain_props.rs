//! Property tests of the surface function (`doodle_sketch::Surface`,
//! `docs/terrain.md`): the surface under a point is the highest surface at
//! its x at or below it (within the tolerance), each terrain stroke is its
//! top-most point at each x, and slopes and step faces are what the pieces
//! say. Checked against a reference that walks every piece of every stroke.

use motion_doodle::sketch::terrain::{STEP_FACE_DEG, SurfaceKind, WALKABLE_DEG};
use motion_doodle::sketch::{Sample, Stroke, Surface};
use proptest::prelude::*;
use proptest::test_runner::FileFailurePersistence;

/// A terrain stroke: 1 to 12 samples over a 600 px wide, 400 px tall
/// stretch, moving either way (a stroke may double back).
fn stroke() -> impl Strategy<Value = Vec<(f32, f32)>> {
    (
        0.0f32..600.0,
        200.0f32..600.0,
        prop::collection::vec((-120.0f32..160.0, -80.0f32..80.0), 0..12),
    )
        .prop_map(|(x, y, steps)| {
            let mut pts = vec![(x, y)];
            for (dx, dy) in steps {
                let (px, py) = *pts.last().unwrap();
                // Now and then straight up or down: a step face.
                let dx = if dx.abs() < 15.0 { 0.0 } else { dx };
                pts.push((px + dx, (py + dy).clamp(100.0, 640.0)));
            }
            pts
        })
}

fn to_stroke(pts: &[(f32, f32)]) -> Stroke {
    Stroke::new(
        pts.iter()
            .enumerate()
            .map(|(i, &(x, y))| Sample::new(x, y, i as f64 * 0.01))
            .collect(),
    )
}

/// Stroke `pts`'s top at x by the obvious route: every piece (a single
/// point is a piece of no width) that covers x, its y there, the least.
fn top_by_pieces(pts: &[(f32, f32)], x: f32) -> Option<f32> {
    let pieces: Vec<((f32, f32), (f32, f32))> = if pts.len() == 1 {
        vec![(pts[0], pts[0])]
    } else {
        pts.windows(2).map(|w| (w[0], w[1])).collect()
    };
    pieces
        .iter()
        .filter_map(|&((ax, ay), (bx, by))| {
            let (lo, hi) = (ax.min(bx), ax.max(bx));
            if x < lo || x > hi {
                return None;
            }
            if hi - lo <= f32::EPSILON * lo.abs().max(1.0) {
                return Some(ay.min(by));
            }
            Some(ay + (by - ay) * (x - ax) / (bx - ax))
        })
        .reduce(f32::min)
}

const GROUND: f32 = 600.0;

proptest! {
    #![proptest_config(ProptestConfig {
        failure_persistence: Some(Box::new(FileFailurePersistence::WithSource("proptest-regressions"))),
        ..ProptestConfig::with_cases(512)
    })]

    #[test]
    fn each_stroke_is_its_top_most_point_at_each_x(pts in stroke(), x in -50.0f32..1500.0) {
        let surface = Surface::new(&[to_stroke(&pts)], GROUND);
        match (surface.top(0, x), top_by_pieces(&pts, x)) {
            (Some(a), Some(b)) => prop_assert!((a - b).abs() <= 1e-3 * b.abs().max(1.0), "{a} {b}"),
            (a, b) => prop_assert_eq!(a, b),
        }
    }

    #[test]
    fn the_surface_under_a_point_is_the_highest_at_or_below_it(
        strokes in prop::collection::vec(stroke(), 0..4),
        px in -50.0f32..1500.0,
        py in 50.0f32..700.0,
        tolerance in 0.0f32..30.0,
    ) {
        let terrain: Vec<Stroke> = strokes.iter().map(|s| to_stroke(s)).collect();
        let surface = Surface::new(&terrain, GROUND);
        let under = surface.under(glam::Vec2::new(px, py), tolerance);
        // Every surface at px: the ground line and each stroke's top.
        let candidates: Vec<(Option<usize>, f32)> = std::iter::once((None, GROUND))
            .chain(strokes.iter().enumerate().filter_map(|(i, s)| top_by_pieces(s, px).map(|y| (Some(i), y))))
            .collect();
        let floor = py - tolerance;
        let best = candidates
            .iter()
            .filter(|c| c.1 >= floor)
            .map(|c| c.1)
            .reduce(f32::min);
        match best {
            // The least y at or below the point: no surface lies between.
            Some(y) => prop_assert!((under.y - y).abs() <= 1e-3 * y.abs().max(1.0), "{} {y}", under.y),
            // Nothing at or below it: the ground line, the floor under all.
            None => prop_assert_eq!(under.y, GROUND),
        }
        prop_assert!(under.y >= floor - 1e-3 || best.is_none());
        // What it names is that surface.
        let named = match under.stroke {
            None => GROUND,
            Some(i) => surface.top(i, px).unwrap(),
        };
        prop_assert!((named - under.y).abs() <= 1e-3 * named.abs().max(1.0));
    }

    #[test]
    fn the_slope_under_a_point_is_its_pieces(pts in stroke(), x in 0.0f32..1200.0) {
        let surface = Surface::new(&[to_stroke(&pts)], GROUND);
        let Some(top) = surface.top(0, x) else { return Ok(()); };
        let under = surface.under(glam::Vec2::new(x, top - 1.0), 5.0);
        prop_assume!(under.stroke == Some(0));
        // Away from the stroke's corners, the slope is the top's rate of
        // change either side.
        let h = 0.05;
        let (Some(a), Some(b)) = (top_by_pieces(&pts, x - h), top_by_pieces(&pts, x + h)) else {
            return Ok(());
        };
        let near_corner = pts.iter().any(|p| (p.0 - x).abs() < 0.2);
        prop_assume!(!near_corner);
        let rate = (b - a) / (2.0 * h);
        prop_assume!(((b - top) / h - (top - a) / h).abs() < 1e-2);
        prop_assert!((under.slope - rate).abs() <= 2e-2 * rate.abs().max(1.0), "{} {rate}", under.slope);
    }

    #[test]
    fn step_faces_are_the_runs_steeper_than_walkable(pts in stroke(), a in 0.0f32..1200.0, w in 0.0f32..300.0) {
        let surface = Surface::new(&[to_stroke(&pts)], GROUND);
        let (lo, hi) = (a, a + w);
        let face = surface.face_between(0, lo, hi);
        let expected = pts
            .windows(2)
            .filter(|p| p[0].0.max(p[1].0) >= lo && p[0].0.min(p[1].0) <= hi)
            .filter(|p| SurfaceKind::of(p[1].0 - p[0].0, p[1].1 - p[0].1) != SurfaceKind::Walkable)
            .map(|p| (p[1].1 - p[0].1).abs())
            .fold(0.0f32, f32::max);
        prop_assert_eq!(face, expected);
    }
}

#[test]
fn the_kinds_of_run_split_at_35_and_60_degrees() {
    let run = |deg: f32| SurfaceKind::of(100.0, 100.0 * deg.to_radians().tan());
    assert_eq!(run(WALKABLE_DEG - 0.5), SurfaceKind::Walkable);
    assert_eq!(run(WALKABLE_DEG + 0.5), SurfaceKind::Steep);
    assert_eq!(run(STEP_FACE_DEG - 0.5), SurfaceKind::Steep);
    assert_eq!(run(STEP_FACE_DEG + 0.5), SurfaceKind::StepFace);
    // Either way up, either way along.
    assert_eq!(SurfaceKind::of(-100.0, -30.0), SurfaceKind::Walkable);
}

//! The gesture vocabulary as a picture (`docs/gestures.svg`): every kind
//! drawn forward for a right-facing character by the same pen the tests
//! use, so the picture always shows what the reader reads.

use super::doodle::{self, DoodleSpec, Gesture};
use super::hand::{Hand, Rng};
use doodle_sketch::{Direction, Facing, MotionKind};
use glam::Vec2;
use std::fmt::Write;

/// What each cell shows: a kind, how many times, and a note.
const CELLS: [(MotionKind, usize, &str); 12] = [
    (MotionKind::Walk, 3, "a low round arc per step"),
    (MotionKind::Leap, 1, "a long flat arc, L > 1.2 H"),
    (MotionKind::Tiptoe, 3, "a pointed arc per step"),
    (MotionKind::FrontFlip, 1, "a clockwise loop (facing right)"),
    (MotionKind::Stomp, 2, "a walk arc landing in a V"),
    (MotionKind::BackFlip, 1, "a counter-clockwise loop"),
    (
        MotionKind::Shuffle,
        1,
        "along the ground; backward: moonwalk",
    ),
    (MotionKind::JumpInPlace, 1, "straight up and down"),
    (MotionKind::Hop, 3, "small and tall, h ≥ 0.6 L"),
    (MotionKind::StompInPlace, 1, "a V below the ground"),
    (MotionKind::Jump, 1, "large and tall"),
    (MotionKind::Pause, 1, "the pen held still ≥ 0.25 s"),
];

/// The picture, as SVG text.
pub fn gestures_svg() -> String {
    let (cell_w, cell_h, h) = (460.0f32, 250.0f32, 80.0f32);
    let (cols, rows) = (2, CELLS.len().div_ceil(2));
    let (w, total_h) = (cell_w * cols as f32, cell_h * rows as f32 + 40.0);
    let mut svg = String::new();
    let _ = writeln!(
        svg,
        r##"<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{total_h}" viewBox="0 0 {w} {total_h}" font-family="sans-serif">"##
    );
    let _ = writeln!(
        svg,
        r##"<rect width="100%" height="100%" fill="#fbf8f1"/>"##
    );
    let _ = writeln!(
        svg,
        r##"<text x="{}" y="26" font-size="16" text-anchor="middle">Motion doodle gestures, drawn forward for a right-facing character (H = its height)</text>"##,
        w / 2.0
    );
    for (i, &(kind, times, note)) in CELLS.iter().enumerate() {
        let origin = Vec2::new(
            (i % cols) as f32 * cell_w,
            40.0 + (i / cols) as f32 * cell_h,
        );
        let ground = origin + Vec2::new(40.0, cell_h - 40.0);
        let _ = writeln!(
            svg,
            r##"<text x="{}" y="{}" font-size="15" font-weight="bold">{}</text><text x="{}" y="{}" font-size="12" fill="#555">{note}</text>"##,
            origin.x + 20.0,
            origin.y + 22.0,
            kind.as_str(),
            origin.x + 20.0,
            origin.y + 40.0
        );
        let _ = writeln!(
            svg,
            r##"<line x1="{}" y1="{}" x2="{}" y2="{}" stroke="#7a9e5a" stroke-width="1.5"/>"##,
            ground.x - 20.0,
            ground.y,
            origin.x + cell_w - 20.0,
            ground.y
        );
        let _ = writeln!(
            svg,
            r##"<line x1="{0}" y1="{1}" x2="{0}" y2="{2}" stroke="#d99" stroke-width="3"/><text x="{3}" y="{4}" font-size="11" fill="#c66">H</text>"##,
            ground.x - 8.0,
            ground.y,
            ground.y - h,
            ground.x - 2.0,
            ground.y - h / 2.0
        );
        let mut rng = Rng::new(7 + i as u64);
        let direction = if kind.allows(Direction::Forward) {
            Direction::Forward
        } else {
            Direction::InPlace
        };
        let gestures: Vec<Gesture> = (0..times)
            .map(|_| Gesture::random(kind, direction, h, &mut rng))
            .collect();
        let spec = DoodleSpec {
            h,
            facing: Facing::Right,
            start: ground + Vec2::new(12.0, 0.0),
            t0: 0.0,
            gestures,
            hand: Hand::steady(4.0 * h),
            shear: 0.0,
            drift: 0.0,
            lifts: Vec::new(),
            lift_time: 0.0,
        };
        let drawn = doodle::draw(&spec, &mut rng);
        for stroke in &drawn.strokes {
            let pts: Vec<String> = stroke
                .points
                .iter()
                .map(|p| format!("{:.1},{:.1}", p.x, p.y))
                .collect();
            if kind == MotionKind::Pause {
                let p = stroke.points[0];
                let _ = writeln!(
                    svg,
                    r##"<circle cx="{:.1}" cy="{:.1}" r="6" fill="#23234a"/>"##,
                    p.x, p.y
                );
                continue;
            }
            let _ = writeln!(
                svg,
                r##"<polyline points="{}" fill="none" stroke="#23234a" stroke-width="2.2" stroke-linejoin="round" stroke-linecap="round"/>"##,
                pts.join(" ")
            );
            arrow(&mut svg, &stroke.points);
        }
    }
    svg.push_str("</svg>\n");
    svg
}

/// An arrowhead at the end of the stroke, the way the pen went.
fn arrow(svg: &mut String, pts: &[doodle_sketch::Sample]) {
    let Some(end) = pts.last().map(|p| p.pos()) else {
        return;
    };
    let Some(back) = pts
        .iter()
        .rev()
        .map(|p| p.pos())
        .find(|p| p.distance(end) > 6.0)
    else {
        return;
    };
    let d = (end - back).normalize_or_zero();
    let n = d.perp();
    let (a, b) = (end - 9.0 * d + 4.5 * n, end - 9.0 * d - 4.5 * n);
    let _ = writeln!(
        svg,
        r##"<polygon points="{:.1},{:.1} {:.1},{:.1} {:.1},{:.1}" fill="#23234a"/>"##,
        end.x, end.y, a.x, a.y, b.x, b.y
    );
}

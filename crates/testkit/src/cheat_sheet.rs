//! The pictures of the window's gesture cheat sheet (F1): every gesture of
//! the vocabulary drawn as the test kit's hand draws it, with its name, so
//! a first user can doodle without reading the docs. They are made from the
//! same gestures the reader is tested on, and kept in
//! `assets/cheat-sheet.ron` (written by `cargo run --example
//! make_cheat_sheet`; a test checks the file is what this makes), so the
//! product ships the pictures and not the test kit.
//!
//! A fall needs an edge to fall from, so it is not in the level-ground
//! [`vocabulary`]; its picture comes last, drawn off a ledge (the picture's
//! world), down to the ground.

use crate::doodle::{DoodleSpec, Gesture, draw, vocabulary};
use crate::hand::{Hand, Rng};
use doodle_sketch::{Direction, Facing, MotionKind};

/// One picture: the gesture's name, its strokes, and the world it is drawn
/// over besides the ground line (a fall's ledge; empty on level ground),
/// normalised to 0..1 with y down and the ground at 1.
pub type Picture = (String, Vec<Vec<[f32; 2]>>, Vec<Vec<[f32; 2]>>);

/// How far below its take-off a fall's picture lands, in H.
const FALL_DROP: f32 = 0.6;

/// Coordinates kept to a thousandth of the picture: a tenth of a pixel at
/// the sheet's size, and a file a tenth as long.
fn round(p: [f32; 2]) -> [f32; 2] {
    p.map(|v| (v * 1000.0).round() / 1000.0)
}

/// Forward and in-place gestures, for a character facing right.
pub fn pictures() -> Vec<Picture> {
    let h = 160.0;
    let start = glam::Vec2::new(100.0, 600.0);
    vocabulary()
        .into_iter()
        .filter(|&(_, d)| d != Direction::Backward)
        .chain([(MotionKind::Fall, Direction::Forward)])
        .enumerate()
        .map(|(i, (kind, direction))| {
            let mut rng = Rng::new(11 + i as u64);
            let mut gesture = Gesture::random(kind, direction, h, &mut rng);
            // A fall off a ledge: the run along its top, the edge, the drop.
            let mut world = Vec::new();
            if kind == MotionKind::Fall {
                gesture.rise = -FALL_DROP * h;
                // The run along the top: under a shuffle's 0.3 H.
                gesture.lead = 0.3 * gesture.length;
                let edge = start.x + gesture.lead;
                let landing = start.y + FALL_DROP * h;
                world.push(vec![
                    glam::Vec2::new(start.x - 0.15 * h, start.y),
                    glam::Vec2::new(edge, start.y),
                    glam::Vec2::new(edge, landing),
                ]);
            }
            let spec = DoodleSpec {
                h,
                facing: Facing::Right,
                start,
                t0: 0.0,
                gestures: vec![gesture],
                hand: Hand::default(),
                shear: 0.0,
                drift: 0.0,
                lifts: Vec::new(),
                lift_time: 0.0,
            };
            let doodle = draw(&spec, &mut rng);
            let all = doodle
                .strokes
                .iter()
                .flat_map(|s| s.points.iter().map(|p| p.pos()))
                .chain(world.iter().flatten().copied());
            let (lo, hi) = all.fold(
                (
                    glam::Vec2::splat(f32::INFINITY),
                    glam::Vec2::splat(f32::NEG_INFINITY),
                ),
                |(lo, hi), p| (lo.min(p), hi.max(p)),
            );
            // One scale for all (a gesture of H fills a picture), so sizes
            // compare and a pause's tremor stays a dot.
            let side = (hi - lo).max_element().max(h);
            let place = |p: glam::Vec2| {
                let q = (p - lo) / side;
                round([q.x, q.y + (1.0 - (hi.y - lo.y) / side)])
            };
            let strokes = doodle
                .strokes
                .iter()
                .map(|s| s.points.iter().map(|p| place(p.pos())).collect())
                .collect();
            let world = world
                .iter()
                .map(|s| s.iter().map(|&p| place(p)).collect())
                .collect();
            let name = match direction {
                Direction::InPlace
                    if !matches!(kind.as_str(), "jump_in_place" | "stomp_in_place" | "pause") =>
                {
                    format!("{kind} (in place)")
                }
                _ => kind.to_string(),
            };
            (name, strokes, world)
        })
        .collect()
}

/// The sheet as the RON text of `assets/cheat-sheet.ron`.
pub fn to_ron() -> String {
    let config = ron::ser::PrettyConfig::new().depth_limit(2);
    ron::ser::to_string_pretty(&pictures(), config).expect("pictures serialize") + "\n"
}

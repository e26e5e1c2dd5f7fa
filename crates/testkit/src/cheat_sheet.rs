//! The pictures of the window's gesture cheat sheet (F1): every gesture of
//! the vocabulary drawn as the test kit's hand draws it, with its name, so
//! a first user can doodle without reading the docs. They are made from the
//! same gestures the reader is tested on, and kept in
//! `assets/cheat-sheet.ron` (written by `cargo run --example
//! make_cheat_sheet`; a test checks the file is what this makes), so the
//! product ships the pictures and not the test kit.

use crate::doodle::{DoodleSpec, Gesture, draw, vocabulary};
use crate::hand::{Hand, Rng};
use doodle_sketch::{Direction, Facing};

/// One picture: the gesture's name and its strokes, normalised to 0..1
/// with y down and the ground at 1.
pub type Picture = (String, Vec<Vec<[f32; 2]>>);

/// Coordinates kept to a thousandth of the picture: a tenth of a pixel at
/// the sheet's size, and a file a tenth as long.
fn round(p: [f32; 2]) -> [f32; 2] {
    p.map(|v| (v * 1000.0).round() / 1000.0)
}

/// Forward and in-place gestures, for a character facing right.
pub fn pictures() -> Vec<Picture> {
    let h = 160.0;
    vocabulary()
        .into_iter()
        .filter(|&(_, d)| d != Direction::Backward)
        .enumerate()
        .map(|(i, (kind, direction))| {
            let mut rng = Rng::new(11 + i as u64);
            let gesture = Gesture::random(kind, direction, h, &mut rng);
            let spec = DoodleSpec {
                h,
                facing: Facing::Right,
                start: glam::Vec2::new(100.0, 600.0),
                t0: 0.0,
                gestures: vec![gesture],
                hand: Hand::default(),
                shear: 0.0,
                drift: 0.0,
                lifts: Vec::new(),
                lift_time: 0.0,
            };
            let doodle = draw(&spec, &mut rng);
            let all = doodle.strokes.iter().flat_map(|s| s.points.iter());
            let (lo, hi) = all.fold(
                (
                    glam::Vec2::splat(f32::INFINITY),
                    glam::Vec2::splat(f32::NEG_INFINITY),
                ),
                |(lo, hi), p| (lo.min(p.pos()), hi.max(p.pos())),
            );
            // One scale for all (a gesture of H fills a picture), so sizes
            // compare and a pause's tremor stays a dot.
            let side = (hi - lo).max_element().max(h);
            let strokes = doodle
                .strokes
                .iter()
                .map(|s| {
                    s.points
                        .iter()
                        .map(|p| {
                            let q = (p.pos() - lo) / side;
                            round([q.x, q.y + (1.0 - (hi.y - lo.y) / side)])
                        })
                        .collect()
                })
                .collect();
            let name = match direction {
                Direction::InPlace
                    if !matches!(kind.as_str(), "jump_in_place" | "stomp_in_place" | "pause") =>
                {
                    format!("{kind} (in place)")
                }
                _ => kind.to_string(),
            };
            (name, strokes)
        })
        .collect()
}

/// The sheet as the RON text of `assets/cheat-sheet.ron`.
pub fn to_ron() -> String {
    let config = ron::ser::PrettyConfig::new().depth_limit(2);
    ron::ser::to_string_pretty(&pictures(), config).expect("pictures serialize") + "\n"
}

//! The gesture cheat sheet (F1): every gesture of the vocabulary drawn as
//! the test kit's hand draws it, with its name, so a first user can doodle
//! without reading the docs. The pictures are made from the same gestures
//! the reader is tested on, so they cannot drift from what it reads.

use crate::sketch::{Direction, Facing};
use crate::testkit::doodle::{DoodleSpec, Gesture, draw, vocabulary};
use crate::testkit::hand::{Hand, Rng};
use egui::{Color32, Pos2, Stroke, Ui, vec2};
use std::sync::LazyLock;

/// One picture: the gesture's name and its path, normalised to 0..1.
struct Picture {
    name: String,
    strokes: Vec<Vec<Pos2>>,
}

/// Built once: forward and in-place gestures, for a character facing right.
static PICTURES: LazyLock<Vec<Picture>> = LazyLock::new(|| {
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
                            Pos2::new(q.x, q.y + (1.0 - (hi.y - lo.y) / side))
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
            Picture { name, strokes }
        })
        .collect()
});

/// Shows the sheet: a grid of pictures, four a row.
pub fn show(ui: &mut Ui) {
    ui.label("Doodle from the character's feet, left to right; each gesture is read as you draw. Drawn right to left it goes backward.");
    egui::Grid::new("gestures")
        .spacing(vec2(12.0, 8.0))
        .show(ui, |ui| {
            for (i, picture) in PICTURES.iter().enumerate() {
                ui.vertical(|ui| {
                    let (rect, _) = ui.allocate_exact_size(vec2(120.0, 96.0), egui::Sense::hover());
                    let painter = ui.painter_at(rect);
                    painter.rect_filled(rect, 3.0, Color32::from_rgb(247, 243, 232));
                    let inner = rect.shrink(6.0);
                    let size = inner.width().min(inner.height());
                    for stroke in &picture.strokes {
                        let points: Vec<Pos2> = stroke
                            .iter()
                            .map(|p| inner.left_bottom() + vec2(p.x * size, (p.y - 1.0) * size))
                            .collect();
                        painter.add(egui::Shape::line(
                            points,
                            Stroke::new(1.5, Color32::from_rgb(31, 119, 180)),
                        ));
                    }
                    painter.line_segment(
                        [inner.left_bottom(), inner.right_bottom()],
                        Stroke::new(1.0, Color32::from_rgb(112, 101, 86)),
                    );
                    ui.label(&picture.name);
                });
                if i % 4 == 3 {
                    ui.end_row();
                }
            }
        });
}

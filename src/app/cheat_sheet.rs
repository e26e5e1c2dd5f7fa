//! The gesture cheat sheet (F1): every gesture of the vocabulary with its
//! name, so a first user can doodle without reading the docs. The pictures
//! are an asset drawn by the test kit's hand from the same gestures the
//! reader is tested on (`doodle_testkit::cheat_sheet`), checked by a test,
//! so they cannot drift from what it reads. A fall is drawn off a ledge,
//! the picture's world, in the ground's colour.

use egui::{Color32, Pos2, Stroke, Ui, vec2};
use std::sync::LazyLock;

/// One picture of `assets/cheat-sheet.ron`: a gesture's name, its strokes
/// and the world it is drawn over (a fall's ledge), normalised to 0..1
/// with y down and the ground at 1.
type Picture = (String, Vec<Vec<[f32; 2]>>, Vec<Vec<[f32; 2]>>);

static PICTURES: LazyLock<Vec<Picture>> = LazyLock::new(|| {
    ron::from_str(include_str!("../../assets/cheat-sheet.ron"))
        .expect("assets/cheat-sheet.ron is written by the make_cheat_sheet example")
});

/// Shows the sheet: a grid of pictures, four a row.
pub fn show(ui: &mut Ui) {
    ui.label("Doodle from the character's feet, left to right; each gesture is read as you draw. Drawn right to left it goes backward.");
    egui::Grid::new("gestures")
        .spacing(vec2(12.0, 8.0))
        .show(ui, |ui| {
            for (i, (name, strokes, world)) in PICTURES.iter().enumerate() {
                ui.vertical(|ui| {
                    let (rect, _) = ui.allocate_exact_size(vec2(120.0, 96.0), egui::Sense::hover());
                    let painter = ui.painter_at(rect);
                    painter.rect_filled(rect, 3.0, Color32::from_rgb(247, 243, 232));
                    let inner = rect.shrink(6.0);
                    let size = inner.width().min(inner.height());
                    let line = |stroke: &Vec<[f32; 2]>, pen: Stroke| {
                        let points: Vec<Pos2> = stroke
                            .iter()
                            .map(|&[x, y]| inner.left_bottom() + vec2(x * size, (y - 1.0) * size))
                            .collect();
                        painter.add(egui::Shape::line(points, pen));
                    };
                    for surface in world {
                        line(surface, Stroke::new(1.5, Color32::from_rgb(112, 101, 86)));
                    }
                    for stroke in strokes {
                        line(stroke, Stroke::new(1.5, Color32::from_rgb(31, 119, 180)));
                    }
                    painter.line_segment(
                        [inner.left_bottom(), inner.right_bottom()],
                        Stroke::new(1.0, Color32::from_rgb(112, 101, 86)),
                    );
                    ui.label(name);
                });
                if i % 4 == 3 {
                    ui.end_row();
                }
            }
        });
}

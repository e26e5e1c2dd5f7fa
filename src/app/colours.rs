//! The colours the panels and the canvas labels share.

use crate::sketch::MotionKind;
use egui::Color32;

/// A colour for each motion kind (by its place in [`MotionKind::ALL`]).
pub fn kind_colour(kind: MotionKind) -> Color32 {
    const COLOURS: [Color32; MotionKind::ALL.len()] = [
        Color32::from_rgb(31, 119, 180),
        Color32::from_rgb(23, 190, 207),
        Color32::from_rgb(140, 86, 75),
        Color32::from_rgb(127, 127, 127),
        Color32::from_rgb(44, 160, 44),
        Color32::from_rgb(214, 39, 40),
        Color32::from_rgb(255, 127, 14),
        Color32::from_rgb(148, 103, 189),
        Color32::from_rgb(227, 119, 194),
        Color32::from_rgb(188, 189, 34),
        Color32::from_rgb(100, 60, 40),
        Color32::from_rgb(80, 80, 80),
        // fall
        Color32::from_rgb(0, 128, 128),
    ];
    let i = MotionKind::ALL.iter().position(|&k| k == kind).unwrap_or(0);
    COLOURS[i]
}

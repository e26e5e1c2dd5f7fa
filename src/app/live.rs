//! What moves with the playhead, painted in a layer of its own.
//!
//! While the character plays, the playhead's line on the timeline and on
//! the curve panel, and the time beside them, change every frame. Painted
//! with the panels, they would make the panels' cache (`gpu.rs`) miss on
//! every playing frame, and a software rasterizer would draw the panels
//! again with the canvas. Painted here instead, they come after everything
//! else egui draws that frame (a `Foreground` layer, before tooltips), so
//! the window draws them on top of the cached panels, as it draws the
//! canvas overlay.
//!
//! Each shape painted here records its clip rectangle; the window finds the
//! shapes again as the last ones of the frame with those rectangles, and
//! draws everything in one pass as before when it does not (a tooltip or
//! menu painted after them).

use egui::{Align2, Color32, Context, FontId, Id, LayerId, Order, Painter, Pos2, Rect, Stroke};

/// The layer's id, and the key of the frame's recorded clip rectangles.
const LAYER: &str = "doodle playhead";

fn layer() -> LayerId {
    LayerId::new(Order::Foreground, Id::unique(LAYER))
}

fn rects_id() -> Id {
    Id::unique(LAYER).with("rects")
}

/// A painter into the playhead's layer, clipped to `clip`.
pub struct Live {
    painter: Painter,
}

impl Live {
    pub fn new(ctx: &Context, clip: Rect) -> Live {
        Live {
            painter: ctx.layer_painter(layer()).with_clip_rect(clip),
        }
    }

    /// A line from `a` to `b`.
    pub fn line(&self, a: Pos2, b: Pos2, stroke: impl Into<Stroke>) {
        self.painter.line_segment([a, b], stroke);
        self.record();
    }

    /// One line of text anchored at `at`.
    pub fn text(&self, at: Pos2, anchor: Align2, text: String, font: FontId, colour: Color32) {
        self.painter.text(at, anchor, text, font, colour);
        self.record();
    }

    fn record(&self) {
        let clip = self.painter.clip_rect();
        self.painter.ctx().data_mut(|d| {
            d.get_temp_mut_or_default::<Vec<Rect>>(rects_id())
                .push(clip)
        });
    }
}

/// Forgets the last frame's shapes: call before each egui pass.
pub fn begin_frame(ctx: &Context) {
    ctx.data_mut(|d| d.remove::<Vec<Rect>>(rects_id()));
}

/// The clip rectangles of the shapes painted here this frame, in order.
pub fn painted(ctx: &Context) -> Vec<Rect> {
    ctx.data(|d| d.get_temp::<Vec<Rect>>(rects_id()))
        .unwrap_or_default()
}

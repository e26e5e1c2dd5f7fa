//! egui's glyphs, rasterized once at start instead of while a person draws.
//!
//! egui rasterizes a glyph into its font atlas the first time a text
//! needs it, and sends the changed atlas to the GPU with that frame. On a
//! software rasterizer (lavapipe) a frame that uploads glyphs and draws the
//! panels with them costs about three normal frames (22.5 against 7.6 ms,
//! median of ten, `docs/window.md`), and while drawing about one frame in
//! ten did: each new figure of the timeline, the time or a gesture's label
//! brought a glyph at a new size or a new sub-pixel offset. So the first
//! frame lays out every character the window shows, in every font it uses,
//! and sub-pixel binning is off: one bitmap per glyph instead of up to
//! four (egui's `TextOptions::subpixel_binning`), so that one layout covers
//! every position, at the cost of kerning to the pixel rather than to a
//! quarter of one.

use egui::{Color32, Context, FontFamily, FontId, Id};

/// Every character the window's own texts use: printable ASCII and the
/// symbols in `src/app`'s strings (a test checks that none is missing).
/// A file's name may bring others; those are rasterized when shown.
pub const WARM: &str = concat!(
    " !\"#$%&'()*+,-./0123456789:;<=>?@ABCDEFGHIJKLMNOPQRSTUVWXYZ[\\]^_`",
    "abcdefghijklmnopqrstuvwxyz{|}~",
    "…−→←—×°·"
);

/// The sizes the panels draw at outside egui's text styles (`ui.rs`: the
/// timeline's labels and the curve panel's).
const EXTRA_SIZES: [f32; 2] = [11.0, 14.0];

/// Turns sub-pixel binning off (once, when the window is made).
pub fn configure(ctx: &Context) {
    ctx.global_style_mut(|s| s.visuals.text_options.subpixel_binning = false);
}

/// Lays out [`WARM`] in every font the window uses, once for each scale
/// (pixels per point) the window is shown at, so that its glyphs reach the
/// atlas in one upload. Call at the start of each egui pass.
pub fn warm(ctx: &Context) {
    let id = Id::unique("doodle fonts warmed at");
    let ppp = ctx.pixels_per_point();
    if ctx.data(|d| d.get_temp::<f32>(id)) == Some(ppp) {
        return;
    }
    let style = ctx.global_style();
    let fonts: Vec<FontId> = style
        .text_styles
        .values()
        .cloned()
        .chain(EXTRA_SIZES.map(|size| FontId::new(size, FontFamily::Proportional)))
        .collect();
    ctx.fonts_mut(|f| {
        for font in fonts {
            f.layout_no_wrap(WARM.to_owned(), font, Color32::WHITE);
        }
    });
    ctx.data_mut(|d| d.insert_temp(id, ppp));
}

#[cfg(test)]
mod tests {
    use super::WARM;

    /// Every non-ASCII character in the window's source strings is warmed.
    #[test]
    fn every_symbol_the_window_shows_is_warmed() {
        let sources = [
            include_str!("commands.rs"),
            include_str!("curves.rs"),
            include_str!("dialogs.rs"),
            include_str!("live.rs"),
            include_str!("ui.rs"),
            include_str!("window.rs"),
        ];
        for source in sources {
            for line in source.lines() {
                let code = line.trim_start();
                if code.starts_with("//") {
                    continue;
                }
                // The parts of the line inside string quotes.
                for (k, text) in code.split('"').enumerate() {
                    if k % 2 == 1 {
                        for c in text.chars().filter(|c| !c.is_ascii()) {
                            assert!(WARM.contains(c), "{c:?} in {line:?} is not warmed");
                        }
                    }
                }
            }
        }
    }
}

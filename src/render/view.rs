//! From canvas pixels to the target: fit (letterboxed) or follow.
//!
//! The canvas (w × h, y down) goes into a target of W × H pixels at the
//! scale that fits it whole, `s = min(W/w, H/h)`, so a character is the
//! same size on screen in both cameras:
//!
//! ```text
//! target px = s · canvas px + o
//! Fit:     o = ((W − s w)/2, (H − s h)/2)      bars outside the canvas stay paper
//! Follow:  o = (W/2, H/2) − s c                the point c at the centre
//! ```
//!
//! and then to normalised device coordinates (y up):
//! `ndc.x = 2 px.x / W − 1`, `ndc.y = 1 − 2 px.y / H`.

use glam::Vec2;

/// What part of the canvas the picture shows.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Camera {
    /// The whole canvas, letterboxed to keep its aspect.
    Fit,
    /// The canvas point `centre` (e.g. the pelvis) at the middle of the
    /// picture, at the fit scale; nothing is clipped.
    Follow { centre: Vec2 },
}

/// The canvas and the camera on it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct View {
    /// Canvas width and height in px; each side at least 1 px is assumed
    /// (a smaller one is taken as 1).
    pub canvas: Vec2,
    pub camera: Camera,
}

impl View {
    /// The whole canvas of `width` × `height`.
    pub fn fit(width: f32, height: f32) -> Self {
        View {
            canvas: Vec2::new(width, height),
            camera: Camera::Fit,
        }
    }

    /// The transform into a target of `size` pixels.
    pub fn transform(&self, size: (u32, u32)) -> ViewTransform {
        let target = Vec2::new(size.0.max(1) as f32, size.1.max(1) as f32);
        // NaN and tiny canvases become 1 px, so the scale stays finite.
        let canvas = Vec2::new(sanitise(self.canvas.x), sanitise(self.canvas.y));
        let scale = (target.x / canvas.x).min(target.y / canvas.y);
        let (offset, clip) = match self.camera {
            Camera::Fit => {
                let offset = (target - canvas * scale) * 0.5;
                (offset, Some(pixel_rect(offset, canvas * scale, size)))
            }
            Camera::Follow { centre } => {
                let centre = if centre.is_finite() {
                    centre
                } else {
                    canvas * 0.5
                };
                (target * 0.5 - centre * scale, None)
            }
        };
        ViewTransform {
            scale,
            offset,
            target,
            clip,
        }
    }
}

fn sanitise(side: f32) -> f32 {
    if side.is_finite() && side >= 1.0 {
        side
    } else {
        1.0
    }
}

/// A rectangle of whole target pixels: x, y, width, height.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PixelRect {
    pub x: u32,
    pub y: u32,
    pub width: u32,
    pub height: u32,
}

/// The pixels covered by `origin .. origin + extent`, rounded to the
/// nearest pixel edges and kept inside the target (at least 1×1).
fn pixel_rect(origin: Vec2, extent: Vec2, size: (u32, u32)) -> PixelRect {
    let (w, h) = (size.0.max(1), size.1.max(1));
    let x0 = (origin.x.round().max(0.0) as u32).min(w - 1);
    let y0 = (origin.y.round().max(0.0) as u32).min(h - 1);
    let x1 = ((origin.x + extent.x).round().max(0.0) as u32).clamp(x0 + 1, w);
    let y1 = ((origin.y + extent.y).round().max(0.0) as u32).clamp(y0 + 1, h);
    PixelRect {
        x: x0,
        y: y0,
        width: x1 - x0,
        height: y1 - y0,
    }
}

/// Canvas px → target px → NDC, for one target size.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ViewTransform {
    /// Target pixels per canvas pixel.
    pub scale: f32,
    /// Target px of the canvas origin.
    pub offset: Vec2,
    /// The target size in px.
    pub target: Vec2,
    /// Where drawing is allowed (the canvas, for [`Camera::Fit`]).
    pub clip: Option<PixelRect>,
}

impl ViewTransform {
    /// A canvas point in target pixels (y down).
    pub fn to_target(&self, p: Vec2) -> Vec2 {
        p * self.scale + self.offset
    }

    /// A target pixel position back in canvas px.
    pub fn to_canvas(&self, px: Vec2) -> Vec2 {
        (px - self.offset) / self.scale
    }

    /// `(sx, sy, tx, ty)` with `ndc = (x sx + tx, y sy + ty)`: the shader's
    /// `globals.view`.
    pub fn ndc_coefficients(&self) -> [f32; 4] {
        let sx = 2.0 * self.scale / self.target.x;
        let sy = -2.0 * self.scale / self.target.y;
        let tx = 2.0 * self.offset.x / self.target.x - 1.0;
        let ty = 1.0 - 2.0 * self.offset.y / self.target.y;
        [sx, sy, tx, ty]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fit_letterboxes_a_wide_target() {
        // 800×600 canvas into 1600×600: scale 1, 400 px bars left and right.
        let t = View::fit(800.0, 600.0).transform((1600, 600));
        assert_eq!(t.scale, 1.0);
        assert_eq!(t.to_target(Vec2::ZERO), Vec2::new(400.0, 0.0));
        assert_eq!(
            t.clip,
            Some(PixelRect {
                x: 400,
                y: 0,
                width: 800,
                height: 600
            })
        );
        let [sx, sy, tx, ty] = t.ndc_coefficients();
        // The canvas corners land on NDC (−0.5, 1) and (0.5, −1).
        assert_eq!((0.0 * sx + tx, 0.0 * sy + ty), (-0.5, 1.0));
        assert_eq!((800.0 * sx + tx, 600.0 * sy + ty), (0.5, -1.0));
    }

    #[test]
    fn fit_letterboxes_a_tall_target() {
        let t = View::fit(800.0, 600.0).transform((400, 400));
        assert_eq!(t.scale, 0.5);
        assert_eq!(t.to_target(Vec2::new(800.0, 600.0)), Vec2::new(400.0, 350.0));
        assert_eq!(t.clip.unwrap().y, 50);
        assert_eq!(t.to_canvas(t.to_target(Vec2::new(12.0, 34.0))), Vec2::new(12.0, 34.0));
    }

    #[test]
    fn follow_centres_the_point() {
        let view = View {
            canvas: Vec2::new(800.0, 600.0),
            camera: Camera::Follow {
                centre: Vec2::new(700.0, 100.0),
            },
        };
        let t = view.transform((400, 300));
        assert_eq!(t.to_target(Vec2::new(700.0, 100.0)), Vec2::new(200.0, 150.0));
        assert_eq!(t.clip, None);
    }

    #[test]
    fn bad_sizes_stay_finite() {
        let view = View::fit(f32::NAN, 0.0);
        let t = view.transform((0, 0));
        assert!(t.scale.is_finite() && t.offset.is_finite());
        assert!(t.ndc_coefficients().iter().all(|c| c.is_finite()));
    }
}

//! From canvas pixels to the target: fit (letterboxed) or follow.
//!
//! The canvas (w × h, y down) goes into a target of W × H pixels. Fit
//! shows it whole at the scale `s = min(W/w, H/h)`; Follow shows a span of
//! `v` canvas px top to bottom around a point c, at `s = H/v` whatever the
//! canvas (`follow.rs` picks c and v):
//!
//! ```text
//! target px = s · canvas px + o
//! Fit:     o = ((W − s w)/2, (H − s h)/2)      bars outside the canvas stay paper
//! Follow:  o = (W/2, H/2) − s c                the point c at the centre
//! ```
//!
//! and then to normalised device coordinates (y up) over the *viewport*
//! (vx, vy, vw, vh): `ndc.x = 2 (px.x − vx)/vw − 1`,
//! `ndc.y = 1 − 2 (px.y − vy)/vh`. For Fit the viewport is the canvas's
//! rectangle, so the GPU's clipping keeps everything (a ground line that
//! runs on, a figure walking off) out of the bars. A scissor rectangle
//! would do it too, but wgpu's GL backend resolves multisampled targets
//! through the scissor, which leaves the bars unresolved.

use glam::Vec2;

/// What part of the canvas the picture shows.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Camera {
    /// The whole canvas, letterboxed to keep its aspect.
    Fit,
    /// The canvas point `centre` at the middle of the picture, which spans
    /// `height` canvas px top to bottom; nothing is clipped. A height that
    /// is not finite and positive takes the fit scale.
    Follow { centre: Vec2, height: f32 },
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
        let fit = (target.x / canvas.x).min(target.y / canvas.y);
        let scale = match self.camera {
            Camera::Follow { height, .. } if height.is_finite() && height > 0.0 => {
                target.y / height
            }
            _ => fit,
        };
        let (offset, viewport) = match self.camera {
            Camera::Fit => {
                let offset = (target - canvas * scale) * 0.5;
                // wgpu rejects a viewport past the target by a rounding
                // error: keep it inside.
                let origin = offset.clamp(Vec2::ZERO, target - 1.0);
                let extent = (canvas * scale).min(target - origin).max(Vec2::ONE);
                (offset, [origin.x, origin.y, extent.x, extent.y])
            }
            Camera::Follow { centre, .. } => {
                let centre = if centre.is_finite() {
                    centre
                } else {
                    canvas * 0.5
                };
                (
                    target * 0.5 - centre * scale,
                    [0.0, 0.0, target.x, target.y],
                )
            }
        };
        ViewTransform {
            scale,
            offset,
            target,
            viewport,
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

/// Canvas px → target px → NDC, for one target size.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ViewTransform {
    /// Target pixels per canvas pixel.
    pub scale: f32,
    /// Target px of the canvas origin.
    pub offset: Vec2,
    /// The target size in px.
    pub target: Vec2,
    /// The GPU viewport in target px, `[x, y, width, height]`: the
    /// canvas's rectangle for [`Camera::Fit`], the whole target otherwise.
    pub viewport: [f32; 4],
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

    /// `(sx, sy, tx, ty)` with `ndc = (x sx + tx, y sy + ty)` over the
    /// viewport: the shader's `globals.view`.
    pub fn ndc_coefficients(&self) -> [f32; 4] {
        let [vx, vy, vw, vh] = self.viewport;
        let sx = 2.0 * self.scale / vw;
        let sy = -2.0 * self.scale / vh;
        let tx = 2.0 * (self.offset.x - vx) / vw - 1.0;
        let ty = 1.0 - 2.0 * (self.offset.y - vy) / vh;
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
        assert_eq!(t.viewport, [400.0, 0.0, 800.0, 600.0]);
        let [sx, sy, tx, ty] = t.ndc_coefficients();
        // The canvas corners are the viewport's corners.
        assert_eq!((0.0 * sx + tx, 0.0 * sy + ty), (-1.0, 1.0));
        assert_eq!((800.0 * sx + tx, 600.0 * sy + ty), (1.0, -1.0));
    }

    #[test]
    fn fit_letterboxes_a_tall_target() {
        let t = View::fit(800.0, 600.0).transform((400, 400));
        assert_eq!(t.scale, 0.5);
        assert_eq!(
            t.to_target(Vec2::new(800.0, 600.0)),
            Vec2::new(400.0, 350.0)
        );
        assert_eq!(t.viewport, [0.0, 50.0, 400.0, 300.0]);
        assert_eq!(
            t.to_canvas(t.to_target(Vec2::new(12.0, 34.0))),
            Vec2::new(12.0, 34.0)
        );
    }

    #[test]
    fn follow_centres_the_point() {
        let view = View {
            canvas: Vec2::new(800.0, 600.0),
            camera: Camera::Follow {
                centre: Vec2::new(700.0, 100.0),
                height: 150.0,
            },
        };
        let t = view.transform((400, 300));
        assert_eq!(
            t.to_target(Vec2::new(700.0, 100.0)),
            Vec2::new(200.0, 150.0)
        );
        // 150 canvas px fill the 300 px of the target, whatever the canvas.
        assert_eq!(t.scale, 2.0);
        assert_eq!(t.viewport, [0.0, 0.0, 400.0, 300.0]);
        let [sx, sy, tx, ty] = t.ndc_coefficients();
        assert!((700.0 * sx + tx).abs() < 1e-6 && (100.0 * sy + ty).abs() < 1e-6);
    }

    #[test]
    fn the_viewport_stays_inside_the_target() {
        for (w, h) in [(1, 1), (333, 97), (1280, 721), (7, 3000)] {
            for canvas in [(800.0, 600.0), (1.0, 1000.0), (3.3, 7.7)] {
                let t = View::fit(canvas.0, canvas.1).transform((w, h));
                let [x, y, vw, vh] = t.viewport;
                assert!(x >= 0.0 && y >= 0.0 && vw >= 1.0 && vh >= 1.0);
                assert!(
                    x + vw <= w as f32 && y + vh <= h as f32,
                    "{w}x{h} {canvas:?}: {:?}",
                    t.viewport
                );
            }
        }
    }

    #[test]
    fn bad_sizes_stay_finite() {
        for camera in [
            Camera::Fit,
            Camera::Follow {
                centre: Vec2::NAN,
                height: f32::NAN,
            },
            Camera::Follow {
                centre: Vec2::ZERO,
                height: 0.0,
            },
        ] {
            let view = View {
                canvas: Vec2::new(f32::NAN, 0.0),
                camera,
            };
            let t = view.transform((0, 0));
            assert!(t.scale.is_finite() && t.offset.is_finite());
            assert!(t.ndc_coefficients().iter().all(|c| c.is_finite()));
            assert!(t.viewport.iter().all(|c| c.is_finite()));
        }
    }
}

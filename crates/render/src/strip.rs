//! `doodle render FILE -o strip.png --strip N`: a contact sheet of the
//! motion, N poses evenly spaced over the clip side by side on one PNG.
//! Each pose is rendered over the whole canvas at 1 px per canvas px and
//! cut to a cell around the character: every cell the same size and scale,
//! its ground line at the same height, so the poses compare at a glance.

use doodle_synth::Animation;
use image::RgbaImage;

/// How much of the canvas a cell shows, in multiples of the character's
/// height H: wide enough for a stride, tall enough for the highest pose of
/// the clip (measured), with a margin below the ground line.
#[derive(Clone, Copy, Debug)]
pub struct Cell {
    pub width: f32,
    pub margin_top: f32,
    pub below_ground: f32,
}

pub const CELL: Cell = Cell {
    width: 1.2,
    margin_top: 0.15,
    below_ground: 0.12,
};

/// The most poses a strip holds.
pub const MOST: u32 = 64;

/// The clip times of N poses evenly spaced over `duration`, both ends
/// included.
pub fn times(n: u32, duration: f32) -> Vec<f32> {
    let n = n.max(1);
    if n == 1 {
        return vec![duration / 2.0];
    }
    (0..n)
        .map(|k| duration * k as f32 / (n - 1) as f32)
        .collect()
}

/// Where each cell is cut from its frame: left, top, width, height in
/// canvas px (the frames are rendered at canvas size).
pub fn cells(anim: &Animation, times: &[f32], ground: f32) -> Vec<(i64, i64, u32, u32)> {
    let h = anim.character.height;
    let skeleton = &anim.character.skeleton;
    let mut sampler = doodle_synth::Sampler::new(&anim.clip);
    let posed: Vec<_> = times
        .iter()
        .map(|&t| skeleton.forward(&sampler.pose(t)))
        .collect();
    // The highest point of any pose shown, so no cell cuts a head off.
    let top = posed
        .iter()
        .flat_map(|p| p.joints.iter().map(|j| j.y))
        .fold(ground - h, f32::min)
        - CELL.margin_top * h;
    let bottom = ground + CELL.below_ground * h;
    let w = (CELL.width * h).round().max(1.0) as u32;
    posed
        .iter()
        .map(|p| {
            let x = p.com.x - 0.5 * w as f32;
            (
                x.round() as i64,
                top.floor() as i64,
                w,
                (bottom - top).ceil().max(1.0) as u32,
            )
        })
        .collect()
}

/// The cells side by side: each cut from its frame (paper-coloured
/// `fill` where the cut runs past the frame).
pub fn compose(
    frames: &[RgbaImage],
    cuts: &[(i64, i64, u32, u32)],
    fill: image::Rgba<u8>,
) -> RgbaImage {
    let (cw, ch) = cuts.first().map_or((1, 1), |c| (c.2, c.3));
    let mut out = RgbaImage::from_pixel(cw * frames.len().max(1) as u32, ch, fill);
    for (i, (frame, &(x0, y0, _, _))) in frames.iter().zip(cuts).enumerate() {
        for y in 0..ch {
            for x in 0..cw {
                let (sx, sy) = (x0 + x as i64, y0 + y as i64);
                if sx >= 0 && sy >= 0 && (sx as u32) < frame.width() && (sy as u32) < frame.height()
                {
                    out.put_pixel(i as u32 * cw + x, y, *frame.get_pixel(sx as u32, sy as u32));
                }
            }
        }
        // A thin rule between cells.
        if i > 0 {
            for y in 0..ch {
                out.put_pixel(i as u32 * cw, y, image::Rgba([160, 160, 160, 255]));
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn times_span_the_clip_evenly() {
        assert_eq!(times(3, 2.0), vec![0.0, 1.0, 2.0]);
        assert_eq!(times(1, 2.0), vec![1.0]);
    }

    #[test]
    fn cells_are_cut_side_by_side() {
        let a = RgbaImage::from_pixel(10, 10, image::Rgba([255, 0, 0, 255]));
        let b = RgbaImage::from_pixel(10, 10, image::Rgba([0, 0, 255, 255]));
        let out = compose(
            &[a, b],
            &[(2, 2, 4, 5), (-2, 0, 4, 5)],
            image::Rgba([0, 0, 0, 0]),
        );
        assert_eq!(out.dimensions(), (8, 5));
        assert_eq!(out.get_pixel(1, 1), &image::Rgba([255, 0, 0, 255]));
        // The second cut runs 2 px past the frame's left edge: fill there.
        assert_eq!(out.get_pixel(5, 1), &image::Rgba([0, 0, 0, 0]));
        assert_eq!(out.get_pixel(7, 1), &image::Rgba([0, 0, 255, 255]));
    }
}

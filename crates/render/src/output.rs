//! Pictures to files: PNG, animated GIF with a fixed palette, and folders
//! of numbered PNG frames. Every file is written atomically
//! ([`doodle_sketch::atomic::write`]): a failed run leaves no half picture.

use doodle_figure::Palette;
use image::RgbaImage;
use std::path::{Path, PathBuf};

/// Why a picture could not be written.
#[derive(Debug, thiserror::Error)]
pub enum OutputError {
    #[error("{}: {source}", path.display())]
    Io {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("{}: cannot encode the PNG: {message}", path.display())]
    Png { path: PathBuf, message: String },
    #[error("{}: cannot encode the GIF: {message}", path.display())]
    Gif { path: PathBuf, message: String },
    #[error("{}: a frame of {got:?} px in a GIF of {expected:?} px", path.display())]
    FrameSize {
        path: PathBuf,
        expected: (u32, u32),
        got: (u32, u32),
    },
    #[error("{}: a GIF is at most 65535 px a side, not {width}×{height}", path.display())]
    GifTooLarge {
        path: PathBuf,
        width: u32,
        height: u32,
    },
    #[error("frames per second must be a positive number, not {0}")]
    Fps(f64),
}

/// Writes one picture as PNG.
pub fn write_png(path: &Path, image: &RgbaImage) -> Result<(), OutputError> {
    let mut bytes = Vec::new();
    image
        .write_to(
            &mut std::io::Cursor::new(&mut bytes),
            image::ImageFormat::Png,
        )
        .map_err(|e| OutputError::Png {
            path: path.to_owned(),
            message: e.to_string(),
        })?;
    doodle_sketch::atomic::write(path, &bytes).map_err(|source| OutputError::Io {
        path: path.to_owned(),
        source,
    })
}

/// `dir/frame-00042.png` for frame 42.
pub fn frame_path(dir: &Path, index: usize) -> PathBuf {
    dir.join(format!("frame-{index:05}.png"))
}

/// Writes frame `index` into the folder `dir`, making the folder if
/// needed.
pub fn write_frame(dir: &Path, index: usize, image: &RgbaImage) -> Result<PathBuf, OutputError> {
    std::fs::create_dir_all(dir).map_err(|source| OutputError::Io {
        path: dir.to_owned(),
        source,
    })?;
    let path = frame_path(dir, index);
    write_png(&path, image)?;
    Ok(path)
}

/// Delay of frame `k` in hundredths of a second at `fps`: the frame
/// *times* are rounded to hundredths, so 30 fps plays 3, 4, 3, 3, 4, 3 …
/// hundredths, 33⅓ ms on average, and the clip keeps its length.
pub fn gif_delay(k: u64, fps: f64) -> u16 {
    let at = |i: u64| (i as f64 * 100.0 / fps).round();
    (at(k + 1) - at(k)).clamp(0.0, f64::from(u16::MAX)) as u16
}

/// The GIF palette: every colour of `palette` and seven blends between
/// each pair (for anti-aliased edges and translucent ghosts).
pub fn gif_palette(palette: &Palette) -> Vec<[u8; 3]> {
    let colours: Vec<[u8; 3]> = palette.all().iter().map(|c| [c[0], c[1], c[2]]).collect();
    let mut out = colours.clone();
    for (i, a) in colours.iter().enumerate() {
        for b in &colours[i + 1..] {
            for step in 1..8 {
                let t = step as f32 / 8.0;
                let mix =
                    |x: u8, y: u8| (f32::from(x) * (1.0 - t) + f32::from(y) * t).round() as u8;
                out.push([mix(a[0], b[0]), mix(a[1], b[1]), mix(a[2], b[2])]);
            }
        }
    }
    out.dedup();
    out
}

/// Nearest palette entry of every colour, on a 32 × 32 × 32 grid: one table
/// lookup a pixel.
struct NearestTable {
    cells: Vec<u8>,
}

impl NearestTable {
    fn new(palette: &[[u8; 3]]) -> Self {
        let mut cells = Vec::with_capacity(32 * 32 * 32);
        for r in 0..32u32 {
            for g in 0..32u32 {
                for b in 0..32u32 {
                    // The centre of the cell, in 0..=255.
                    let c = [r * 8 + 4, g * 8 + 4, b * 8 + 4];
                    let d = |p: &[u8; 3]| -> u32 {
                        (0..3)
                            .map(|i| {
                                let e = c[i].abs_diff(u32::from(p[i]));
                                e * e
                            })
                            .sum()
                    };
                    let best = (0..palette.len())
                        .min_by_key(|&i| d(&palette[i]))
                        .unwrap_or(0);
                    cells.push(best as u8);
                }
            }
        }
        NearestTable { cells }
    }

    fn index(&self, rgb: [u8; 3]) -> u8 {
        let cell = (usize::from(rgb[0] >> 3) << 10)
            | (usize::from(rgb[1] >> 3) << 5)
            | usize::from(rgb[2] >> 3);
        self.cells[cell]
    }
}

/// An animated GIF, frame by frame, looping; written when finished.
pub struct GifWriter {
    path: PathBuf,
    encoder: gif::Encoder<Vec<u8>>,
    table: NearestTable,
    paper: [u8; 3],
    size: (u32, u32),
    fps: f64,
    frames: u64,
    indexed: Vec<u8>,
}

impl GifWriter {
    /// A GIF of `width` × `height` at `fps`, in the colours of `palette`.
    pub fn new(
        path: &Path,
        width: u32,
        height: u32,
        fps: f64,
        palette: &Palette,
    ) -> Result<Self, OutputError> {
        if !(fps.is_finite() && fps > 0.0) {
            return Err(OutputError::Fps(fps));
        }
        let (Ok(w), Ok(h)) = (u16::try_from(width), u16::try_from(height)) else {
            return Err(OutputError::GifTooLarge {
                path: path.to_owned(),
                width,
                height,
            });
        };
        let colours = gif_palette(palette);
        let flat: Vec<u8> = colours.iter().flatten().copied().collect();
        let gif_error = |e: gif::EncodingError| OutputError::Gif {
            path: path.to_owned(),
            message: e.to_string(),
        };
        let mut encoder = gif::Encoder::new(Vec::new(), w, h, &flat).map_err(gif_error)?;
        encoder
            .set_repeat(gif::Repeat::Infinite)
            .map_err(gif_error)?;
        let p = palette.paper;
        Ok(GifWriter {
            path: path.to_owned(),
            encoder,
            table: NearestTable::new(&colours),
            paper: [p[0], p[1], p[2]],
            size: (width, height),
            fps,
            frames: 0,
            indexed: Vec::new(),
        })
    }

    /// Adds a frame; a pixel that is not opaque is laid over paper first.
    pub fn push(&mut self, image: &RgbaImage) -> Result<(), OutputError> {
        if image.dimensions() != self.size {
            return Err(OutputError::FrameSize {
                path: self.path.clone(),
                expected: self.size,
                got: image.dimensions(),
            });
        }
        self.indexed.clear();
        self.indexed.extend(image.pixels().map(|p| {
            let [r, g, b, a] = p.0;
            let rgb = if a == 255 {
                [r, g, b]
            } else {
                let over = |c: u8, paper: u8| {
                    ((u32::from(c) * u32::from(a) + u32::from(paper) * (255 - u32::from(a)) + 127)
                        / 255) as u8
                };
                [
                    over(r, self.paper[0]),
                    over(g, self.paper[1]),
                    over(b, self.paper[2]),
                ]
            };
            self.table.index(rgb)
        }));
        let frame = gif::Frame {
            width: self.size.0 as u16,
            height: self.size.1 as u16,
            delay: gif_delay(self.frames, self.fps),
            buffer: std::borrow::Cow::Borrowed(&self.indexed),
            ..gif::Frame::default()
        };
        self.encoder
            .write_frame(&frame)
            .map_err(|e| OutputError::Gif {
                path: self.path.clone(),
                message: e.to_string(),
            })?;
        self.frames += 1;
        Ok(())
    }

    /// Ends the GIF and writes the file.
    pub fn finish(self) -> Result<(), OutputError> {
        let path = self.path;
        let bytes = self
            .encoder
            .into_inner()
            .map_err(|source| OutputError::Io {
                path: path.clone(),
                source,
            })?;
        doodle_sketch::atomic::write(&path, &bytes)
            .map_err(|source| OutputError::Io { path, source })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn thirty_fps_averages_a_third_of_a_hundredth() {
        let delays: Vec<u16> = (0..6).map(|k| gif_delay(k, 30.0)).collect();
        assert_eq!(delays, vec![3, 4, 3, 3, 4, 3]);
        assert_eq!(
            (0..30).map(|k| u32::from(gif_delay(k, 30.0))).sum::<u32>(),
            100
        );
        assert_eq!(gif_delay(0, 25.0), 4);
        assert_eq!(gif_delay(7, 10.0), 10);
    }

    #[test]
    fn palette_colours_map_to_themselves() {
        let palette = Palette::default();
        let colours = gif_palette(&palette);
        assert!(colours.len() <= 256);
        let table = NearestTable::new(&colours);
        for c in palette.all() {
            let rgb = [c[0], c[1], c[2]];
            let got = colours[usize::from(table.index(rgb))];
            let err: u32 = (0..3).map(|i| u32::from(got[i].abs_diff(rgb[i]))).sum();
            assert!(err <= 12, "{rgb:?} became {got:?}");
        }
    }

    #[test]
    fn gif_and_png_round_trip() {
        let dir = tempfile::tempdir().unwrap();
        let palette = Palette::default();
        let ink = palette.ink;
        let mut img = RgbaImage::from_pixel(8, 4, image::Rgba(palette.paper));
        img.put_pixel(2, 1, image::Rgba(ink));
        let gif_path = dir.path().join("a.gif");
        let mut gif = GifWriter::new(&gif_path, 8, 4, 30.0, &palette).unwrap();
        gif.push(&img).unwrap();
        gif.push(&img).unwrap();
        assert!(matches!(
            gif.push(&RgbaImage::new(3, 3)),
            Err(OutputError::FrameSize { .. })
        ));
        gif.finish().unwrap();
        let bytes = std::fs::read(&gif_path).unwrap();
        assert_eq!(&bytes[..6], b"GIF89a");
        let frame = write_frame(&dir.path().join("frames"), 3, &img).unwrap();
        assert!(frame.ends_with("frames/frame-00003.png"));
        let back = image::open(&frame).unwrap().to_rgba8();
        assert_eq!(back, img);
        assert!(matches!(
            GifWriter::new(&gif_path, 8, 4, 0.0, &palette),
            Err(OutputError::Fps(_))
        ));
    }
}

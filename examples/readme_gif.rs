//! The README's first picture, `docs/readme.gif`: a sample's doodle drawn
//! at the pen's own pace while the character waits, then the character
//! performing it, made by the renderer itself. Needs a GPU adapter
//! (lavapipe will do).
//!
//!     cargo run --release --example readme_gif [-- SKETCH OUT.gif]

use motion_doodle::figure::Palette;
use motion_doodle::render::film::{Film, Look};
use motion_doodle::render::headless::Offscreen;
use motion_doodle::render::output::GifWriter;
use motion_doodle::sketch::Sketch;
use std::path::PathBuf;

/// Frames per second: smooth enough, and the GIF stays under 1 MB.
const FPS: f64 = 15.0;
/// The picture: readable at GitHub's README width.
const SIZE: (u32, u32) = (800, 450);
/// Seconds held between the drawing and the performance, and at the end.
const HOLD: f64 = 0.6;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let mut args = std::env::args().skip(1);
    let sketch_path = args
        .next()
        .map_or(root.join("sketches/mixed.ron"), PathBuf::from);
    let out = args
        .next()
        .map_or(root.join("docs/readme.gif"), PathBuf::from);
    let sketch = Sketch::load(&sketch_path)?;
    let anim = motion_doodle::synth::animate(&sketch)?;
    let mut screen = Offscreen::new(SIZE.0, SIZE.1)?;
    let film = Film::new(
        screen.renderer(),
        &sketch,
        &anim.character,
        anim.clip.clone(),
    )?;
    let look = Look::default();
    let mut gif = GifWriter::new(&out, SIZE.0, SIZE.1, FPS, &Palette::default())?;
    // The drawing: the trail up to the pen (seconds since the doodle's
    // first sample), the character standing as at clip time 0.
    let start = sketch.doodle_start().map_or(0.0, |s| s.t);
    let drawn = sketch.last_time().map_or(0.0, |t| t - start);
    let frames = |seconds: f64| (seconds * FPS).ceil() as usize;
    for k in 0..=frames(drawn + HOLD) {
        let until = (k as f64 / FPS).min(drawn) as f32;
        gif.push(&film.frame(0.0, until, &look, |f| screen.render(f))?)?;
    }
    // The performance, the whole doodle shown, then a hold on the end.
    let duration = f64::from(film.clip().duration);
    for k in 0..=frames(duration + HOLD) {
        let t = (k as f64 / FPS).min(duration) as f32;
        gif.push(&film.frame(t, f32::INFINITY, &look, |f| screen.render(f))?)?;
    }
    gif.finish()?;
    println!(
        "wrote {}: {} KB",
        out.display(),
        std::fs::metadata(&out)?.len() / 1000
    );
    Ok(())
}

//! Writes the benchmarks' 60-second doodle as a sketch, for looking at:
//! `cargo run --example minute_doodle -- OUT.ron`.

use doodle_testkit::doodle;
use motion_doodle::sketch::Sketch;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let out = std::env::args()
        .nth(1)
        .ok_or("usage: minute_doodle OUT.ron")?;
    let mut sketch = Sketch::default();
    sketch.motion.push(doodle::minute_doodle());
    sketch.save(&out)?;
    Ok(())
}

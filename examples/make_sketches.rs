//! Writes the sample sketches into `sketches/` and the gesture picture to
//! `docs/gestures.svg` (a test checks that the files there are what this
//! writes).

use doodle_testkit::samples;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("sketches");
    std::fs::create_dir_all(&dir)?;
    for s in samples::doodle_samples() {
        let path = dir.join(format!("{}.ron", s.name));
        s.sketch.save(&path)?;
        println!("{}", path.display());
    }
    let picture = dir.with_file_name("docs").join("gestures.svg");
    motion_doodle::sketch::atomic::write(
        &picture,
        doodle_testkit::picture::gestures_svg().as_bytes(),
    )?;
    println!("{}", picture.display());
    Ok(())
}

//! Draws the window's gesture cheat sheet again into
//! `assets/cheat-sheet.ron` (a test checks that the file there is what this
//! writes).

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/cheat-sheet.ron");
    std::fs::write(&path, doodle_testkit::cheat_sheet::to_ron())?;
    println!("{}", path.display());
    Ok(())
}

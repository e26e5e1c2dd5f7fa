//! Draws the built-in character again into `assets/builtin-character.ron`
//! (a test checks that the file there is what this writes).

use doodle_testkit::character::draw_builtin;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let path =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/builtin-character.ron");
    draw_builtin().save(&path)?;
    println!("{}", path.display());
    Ok(())
}

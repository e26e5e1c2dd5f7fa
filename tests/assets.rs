//! The assets the product ships are what the test kit draws: the gesture
//! cheat sheet the window shows on F1 cannot drift from the gestures the
//! reader is tested on.

#[test]
fn the_cheat_sheet_file_is_what_the_test_kit_draws() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/cheat-sheet.ron");
    let file = std::fs::read_to_string(&path).unwrap();
    assert!(
        file == doodle_testkit::cheat_sheet::to_ron(),
        "{} is stale: run `cargo run --example make_cheat_sheet`",
        path.display()
    );
    // And it reads back as the window reads it: every gesture, with ink.
    let pictures: Vec<(String, Vec<Vec<[f32; 2]>>)> = ron::from_str(&file).unwrap();
    assert!(pictures.len() >= 12, "{} pictures", pictures.len());
    for (name, strokes) in &pictures {
        let points: usize = strokes.iter().map(Vec::len).sum();
        assert!(points > 10, "{name}: {points} points");
        assert!(
            strokes
                .iter()
                .flatten()
                .all(|p| p.iter().all(|v| (-0.01..=1.01).contains(v))),
            "{name} leaves its picture"
        );
    }
}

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
    // And it reads back as the window reads it: every gesture, with ink,
    // a fall over its ledge.
    type Picture = (String, Vec<Vec<[f32; 2]>>, Vec<Vec<[f32; 2]>>);
    let pictures: Vec<Picture> = ron::from_str(&file).unwrap();
    assert!(pictures.len() >= 13, "{} pictures", pictures.len());
    for kind in motion_doodle::sketch::MotionKind::ALL {
        assert!(
            pictures.iter().any(|(name, _, _)| name == kind.as_str()),
            "no picture of {kind}"
        );
    }
    let (_, _, ledge) = pictures.iter().find(|p| p.0 == "fall").unwrap();
    assert_eq!(ledge.len(), 1, "a fall is drawn off a ledge");
    for (name, strokes, world) in &pictures {
        assert!(
            world
                .iter()
                .flatten()
                .all(|p| p.iter().all(|v| (-0.01..=1.01).contains(v))),
            "{name}'s world leaves its picture"
        );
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

/// The README's first picture is in the repository, an animated GIF, and
/// small enough to load at once on a project page (under 1 MB).
#[test]
fn the_readme_opens_with_an_animated_gif_under_a_megabyte() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let readme = std::fs::read_to_string(root.join("README.md")).unwrap();
    let start = readme.find("![").expect("the README has a picture");
    let link = &readme[start..];
    let open = link.find("](").expect("a markdown image link") + 2;
    let close = open + link[open..].find(')').expect("the link closes");
    let path = root.join(&link[open..close]);
    let bytes = std::fs::read(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    assert!(
        bytes.len() < 1_000_000,
        "{} is {} bytes",
        path.display(),
        bytes.len()
    );
    let mut options = gif::DecodeOptions::new();
    options.set_color_output(gif::ColorOutput::Indexed);
    let mut decoder = options
        .read_info(bytes.as_slice())
        .unwrap_or_else(|e| panic!("{} is not a GIF: {e}", path.display()));
    let mut frames = 0;
    while decoder.read_next_frame().unwrap().is_some() {
        frames += 1;
    }
    assert!(frames > 1, "{} has {frames} frame(s)", path.display());
}

//! `doodle render --follow` in pictures (`docs/commands.md`, Rendering): on
//! flat ground the ground line stays on one row in every frame, even
//! through a jump's crouch and flight; the character is the same size in
//! every frame, about a third of the picture tall whatever `--size`; and it
//! stays near the middle as it travels. Needs a GPU adapter (lavapipe).

use glam::Vec2;
use motion_doodle::figure::Palette;
use std::path::Path;

mod common;
use common::{doodle, sample};

fn close(p: &image::Rgba<u8>, colour: [u8; 4]) -> bool {
    (0..3)
        .map(|i| u32::from(p.0[i].abs_diff(colour[i])))
        .sum::<u32>()
        < 40
}

/// The first row that is not paper across most of the picture: the ground
/// line (the trail and the character are narrower).
fn ground_row(img: &image::RgbaImage) -> u32 {
    let paper = Palette::default().paper;
    (0..img.height())
        .find(|&y| {
            let marked = (0..img.width())
                .filter(|&x| !close(img.get_pixel(x, y), paper))
                .count();
            marked * 10 > img.width() as usize * 6
        })
        .expect("a ground line")
}

/// The box of the character's ink (its near side and body).
fn ink_box(img: &image::RgbaImage) -> (Vec2, Vec2) {
    let ink = Palette::default().ink;
    let mut lo = Vec2::splat(f32::INFINITY);
    let mut hi = Vec2::splat(f32::NEG_INFINITY);
    for (x, y, p) in img.enumerate_pixels() {
        if close(p, ink) {
            lo = lo.min(Vec2::new(x as f32, y as f32));
            hi = hi.max(Vec2::new(x as f32 + 1.0, y as f32 + 1.0));
        }
    }
    (lo, hi)
}

/// The frames of a followed render of `name` at `size`.
fn followed(dir: &Path, name: &str, size: &str) -> Vec<image::RgbaImage> {
    let folder = dir.join(format!("{name}-{size}/"));
    let (code, _, err) = doodle(&[
        "render",
        sample(name).to_str().unwrap(),
        "-o",
        folder.to_str().unwrap(),
        "--follow",
        "--size",
        size,
        "--fps",
        "30",
        "-q",
    ]);
    assert_eq!(code, 0, "{err}");
    let mut paths: Vec<_> = std::fs::read_dir(&folder)
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    paths.sort();
    paths
        .iter()
        .map(|p| image::open(p).unwrap().to_rgba8())
        .collect()
}

#[test]
fn the_ground_stays_on_one_row_and_the_character_keeps_its_size() {
    if std::env::var_os("DOODLE_SKIP_GPU").is_some() {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    for (name, size, (w, h)) in [
        ("jump", "320x320", (320.0, 320.0)),
        ("walk", "640x360", (640.0, 360.0)),
        ("leap", "320x320", (320.0, 320.0)),
    ] {
        let frames = followed(dir.path(), name, size);
        assert!(frames.len() > 5, "{name}: {} frames", frames.len());
        let rows: Vec<u32> = frames.iter().map(ground_row).collect();
        assert!(
            rows.iter().all(|&r| r == rows[0]),
            "{name} {size}: the ground moved: {rows:?}"
        );
        // 80% of the way down the picture.
        assert!(
            (rows[0] as f32 - 0.8 * h).abs() <= 2.0,
            "{name}: ground at {}",
            rows[0]
        );
        let boxes: Vec<(Vec2, Vec2)> = frames.iter().map(ink_box).collect();
        // Standing at the start and the end: the same size (within what
        // soft knees at the end of a motion take off its height, 4%), a
        // third of the picture tall (3 H, or more for a high jump). A camera
        // that zoomed would change it by far more.
        let tall = |b: &(Vec2, Vec2)| b.1.y - b.0.y;
        let (first, last) = (tall(&boxes[0]), tall(boxes.last().unwrap()));
        assert!(
            (first - last).abs() <= 0.04 * first,
            "{name}: {first} then {last}"
        );
        assert!(
            (0.22 * h..=0.36 * h).contains(&first),
            "{name} {size}: the character is {first} px of {h}"
        );
        for (k, b) in boxes.iter().enumerate() {
            let middle = (b.0.x + b.1.x) / 2.0;
            assert!(
                (0.2 * w..=0.8 * w).contains(&middle),
                "{name} frame {k}: the character at x = {middle} of {w}"
            );
            // Its feet never sink below the ground line.
            assert!(b.1.y <= rows[0] as f32 + 3.0, "{name} frame {k}: {b:?}");
        }
    }
}

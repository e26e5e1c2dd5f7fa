//! Terrain in pictures (issue 17, output): `doodle render` of a sketch with
//! a ramp, a staircase and a platform, on real wgpu (lavapipe in CI), shows
//! ink along every terrain stroke and the light fill under each.

mod common;

use glam::Vec2;
use image::RgbaImage;
use motion_doodle::figure::Palette;
use motion_doodle::sketch::Sketch;

/// Whether the pixel at `p`, or one beside it, is within `tolerance`
/// (summed over the channels) of `colour`.
fn near(img: &RgbaImage, p: Vec2, colour: [u8; 4], tolerance: u32) -> bool {
    let (w, h) = img.dimensions();
    (-1..=1).any(|dy| {
        (-1..=1).any(|dx| {
            let (x, y) = (p.x.floor() as i64 + dx, p.y.floor() as i64 + dy);
            if x < 0 || y < 0 || x >= i64::from(w) || y >= i64::from(h) {
                return false;
            }
            let c = img.get_pixel(x as u32, y as u32).0;
            let d: u32 = (0..3).map(|i| u32::from(c[i].abs_diff(colour[i]))).sum();
            d <= tolerance
        })
    })
}

/// Renders `sketch` at clip time `at` at its canvas size.
fn render(sketch: &Sketch, at: &str) -> RgbaImage {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("terrain.ron");
    sketch.save(&file).unwrap();
    let out = dir.path().join("terrain.png");
    let (code, _, err) = common::doodle(&[
        "render",
        file.to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
        "--at",
        at,
    ]);
    assert_eq!(code, 0, "{err}");
    image::open(&out).unwrap().to_rgba8()
}

#[test]
fn a_rendered_frame_shows_ink_along_every_terrain_stroke() {
    if common::gpu_skipped("a_rendered_frame_shows_ink_along_every_terrain_stroke") {
        return;
    }
    let sketch = common::terrain_sketch();
    let palette = Palette::default();
    for at in ["0", "1"] {
        let img = render(&sketch, at);
        assert_eq!(img.dimensions(), (1280, 720));
        for (i, stroke) in sketch.terrain.iter().enumerate() {
            let mut checked = 0;
            for w in stroke.points.windows(2) {
                let (a, b) = (w[0].pos(), w[1].pos());
                let steps = (a.distance(b) / 2.0).ceil().max(1.0) as usize;
                for k in 0..=steps {
                    let p = a.lerp(b, k as f32 / steps as f32);
                    assert!(
                        near(&img, p, palette.ink, 24),
                        "at {at} s: no ink on terrain stroke {i} at {p}"
                    );
                    checked += 1;
                }
            }
            assert!(checked > 10, "stroke {i}: {checked} points");
        }
        // The fill: under the platform, under a tread, under the ramp's
        // ledge; none above the terrain, nor under the ground line.
        for p in [(1110.0, 480.0), (960.0, 540.0), (740.0, 540.0)] {
            let p = Vec2::new(p.0, p.1);
            assert!(
                near(&img, p, palette.fill(), 3),
                "at {at} s: no fill at {p}"
            );
        }
        for p in [(1110.0, 300.0), (1110.0, 660.0), (760.0, 420.0)] {
            let p = Vec2::new(p.0, p.1);
            assert!(
                near(&img, p, palette.paper, 3),
                "at {at} s: not paper at {p}"
            );
        }
    }
}

#[test]
fn terrain_makes_a_version_two_file_and_info_counts_it() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("terrain.ron");
    common::terrain_sketch().save(&file).unwrap();
    let text = std::fs::read_to_string(&file).unwrap();
    assert!(text.contains("version: 2"), "{text}");
    let (code, out, err) = common::doodle(&["info", file.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("format version 2"), "{out}");
    assert!(
        out.contains("  terrain    3 strokes, 14 samples\n"),
        "{out}"
    );
    assert!(out.contains("  in all     4 strokes,"), "{out}");
    // A sketch without terrain says nothing of it.
    let (_, flat, _) = common::doodle(&["info", common::sample("walk").to_str().unwrap()]);
    assert!(
        flat.contains("format version 1") && !flat.contains("terrain"),
        "{flat}"
    );
}

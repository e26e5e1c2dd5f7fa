//! `doodle render` on the samples, on lavapipe in CI: every sample to PNG,
//! some to GIF and frame folders; the character's ink where the baked pose
//! says it is; frames that differ over time; clear errors.

use glam::Vec2;
use motion_doodle::character::Character;
use motion_doodle::figure::skin::skin_point;
use motion_doodle::figure::{DualQuat, Mesh, MeshOptions, Palette, Skinning};
use motion_doodle::figure::{pose_of, rig_of};
use motion_doodle::render::View;
use motion_doodle::segment::read_sketch;
use motion_doodle::sketch::Sketch;
use motion_doodle::synth::{Settings, pose_at, synthesize};
use std::path::Path;
use std::process::Command;

mod common;
use common::sample;

/// `doodle` with its exit code and stderr.
fn doodle(args: &[&str]) -> (i32, String) {
    let (code, _, err) = common::doodle(args);
    (code, err)
}

#[test]
fn every_sample_renders_to_png() {
    if common::gpu_skipped("every_sample_renders_to_png") {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    for entry in std::fs::read_dir(Path::new(env!("CARGO_MANIFEST_DIR")).join("sketches")).unwrap()
    {
        let path = entry.unwrap().path();
        let out = dir
            .path()
            .join(path.with_extension("png").file_name().unwrap());
        let (code, err) = doodle(&[
            "render",
            path.to_str().unwrap(),
            "-o",
            out.to_str().unwrap(),
            "--size",
            "640x360",
        ]);
        assert_eq!(code, 0, "{}: {err}", path.display());
        let img = image::open(&out).unwrap().to_rgba8();
        assert_eq!(img.dimensions(), (640, 360));
        // And the whole clip as a small GIF.
        let gif = out.with_extension("gif");
        let (code, err) = doodle(&[
            "render",
            path.to_str().unwrap(),
            "-o",
            gif.to_str().unwrap(),
            "--size",
            "320x180",
            "--fps",
            "10",
        ]);
        assert_eq!(code, 0, "{}: {err}", gif.display());
        let frames = gif::DecodeOptions::new()
            .read_info(std::fs::File::open(&gif).unwrap())
            .unwrap()
            .into_iter()
            .count();
        assert!(frames >= 2, "{}: {frames} frames", gif.display());
    }
}

#[test]
fn mp4_without_ffmpeg_is_a_clear_error() {
    let has_ffmpeg = Command::new("ffmpeg")
        .arg("-version")
        .output()
        .is_ok_and(|o| o.status.success());
    if has_ffmpeg {
        common::say_skipped(
            "mp4_without_ffmpeg_is_a_clear_error",
            "ffmpeg is installed here",
        );
        return;
    }
    if common::gpu_skipped("mp4_without_ffmpeg_is_a_clear_error") {
        return;
    }
    let (code, err) = doodle(&[
        "render",
        sample("walk").to_str().unwrap(),
        "-o",
        "/tmp/walk.mp4",
    ]);
    assert_eq!(code, 1);
    assert!(
        err.contains("needs ffmpeg") && err.contains("apt-get install ffmpeg"),
        "{err}"
    );
}

#[test]
fn gifs_and_frame_folders_hold_the_whole_clip() {
    if common::gpu_skipped("gifs_and_frame_folders_hold_the_whole_clip") {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let gif = dir.path().join("hop.gif");
    let (code, err) = doodle(&[
        "render",
        sample("hop").to_str().unwrap(),
        "-o",
        gif.to_str().unwrap(),
        "--size",
        "320x180",
        "--fps",
        "20",
    ]);
    assert_eq!(code, 0, "{err}");
    let decoder = gif::DecodeOptions::new()
        .read_info(std::fs::File::open(&gif).unwrap())
        .unwrap();
    let frames = decoder.into_iter().count();
    let folder = dir.path().join("frames/");
    let (code, err) = doodle(&[
        "render",
        sample("hop").to_str().unwrap(),
        "-o",
        folder.to_str().unwrap(),
        "--size",
        "320x180",
        "--fps",
        "20",
    ]);
    assert_eq!(code, 0, "{err}");
    let pngs = std::fs::read_dir(&folder).unwrap().count();
    assert_eq!(frames, pngs, "the GIF and the folder hold the same frames");
    assert!(
        folder.join("frame-00000.png").exists() && pngs > 10,
        "{pngs} frames"
    );
}

/// The box of pixels in the ink colour (the near side and the body).
fn ink_box(img: &image::RgbaImage) -> (Vec2, Vec2) {
    let ink = Palette::default().ink;
    let mut lo = Vec2::splat(f32::INFINITY);
    let mut hi = Vec2::splat(f32::NEG_INFINITY);
    for (x, y, p) in img.enumerate_pixels() {
        let d: u32 = (0..3).map(|i| u32::from(p.0[i].abs_diff(ink[i]))).sum();
        if d < 60 {
            lo = lo.min(Vec2::new(x as f32, y as f32));
            hi = hi.max(Vec2::new(x as f32 + 1.0, y as f32 + 1.0));
        }
    }
    (lo, hi)
}

#[test]
fn the_character_is_drawn_where_the_baked_pose_says() {
    if common::gpu_skipped("the_character_is_drawn_where_the_baked_pose_says") {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    for (name, times) in [
        ("walk", [0.2f32, 0.6, 1.0]),
        ("jump", [0.1, 0.35, 0.6]),
        ("drawn-tall", [0.3, 0.9, 1.4]),
    ] {
        let sketch = Sketch::load(sample(name)).unwrap();
        let character = Character::from_sketch(&sketch).unwrap();
        let motions = read_sketch(&sketch, character.height, character.facing).motions;
        let clip = synthesize(
            &character,
            Settings::for_sketch(&sketch, &character),
            &motions,
        )
        .clip();
        let mesh = Mesh::from_rig(&rig_of(&character), &MeshOptions::default()).unwrap();
        let view = View::fit(sketch.canvas.width, sketch.canvas.height);
        let size = (sketch.canvas.width as u32, sketch.canvas.height as u32);
        let mut previous: Option<image::RgbaImage> = None;
        for t in times {
            let out = dir.path().join(format!("{name}-{t}.png"));
            let (code, err) = doodle(&[
                "render",
                sample(name).to_str().unwrap(),
                "-o",
                out.to_str().unwrap(),
                "--at",
                &t.to_string(),
            ]);
            assert_eq!(code, 0, "{err}");
            let img = image::open(&out).unwrap().to_rgba8();
            // Where the pose puts the near side and the body, skinned on the CPU.
            let pose = pose_of(&character.skeleton, &pose_at(&clip, t));
            let transforms: Vec<DualQuat> = pose
                .skinning_transforms(&mesh.rest_inverse)
                .map(|m| m.dual_quat())
                .collect();
            let tr = view.transform(size);
            let mut lo = Vec2::splat(f32::INFINITY);
            let mut hi = Vec2::splat(f32::NEG_INFINITY);
            for &i in &mesh.indices[mesh.front.start as usize..mesh.front.end as usize] {
                let v = &mesh.vertices[i as usize];
                let p = tr.to_target(skin_point(
                    Skinning::Dqs,
                    &transforms,
                    v.bones,
                    v.weights,
                    Vec2::from(v.position),
                ));
                lo = lo.min(p);
                hi = hi.max(p);
            }
            let (glo, ghi) = ink_box(&img);
            let off = (glo - lo)
                .abs()
                .max_element()
                .max((ghi - hi).abs().max_element());
            println!("{name} at {t}: ink box {glo}..{ghi}, pose says {lo}..{hi}: {off:.1} px");
            assert!(off <= 3.0, "{name} at {t}: {off} px off");
            if let Some(prev) = &previous {
                assert_ne!(
                    prev.as_raw(),
                    img.as_raw(),
                    "{name}: frames at different times differ"
                );
            }
            previous = Some(img);
        }
    }
}

#[test]
fn the_ground_line_is_where_the_file_says_and_the_far_side_is_lighter() {
    if common::gpu_skipped("the_ground_line_is_where_the_file_says_and_the_far_side_is_lighter") {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("walk.png");
    let (code, err) = doodle(&[
        "render",
        sample("walk").to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
        "--at",
        "0.5",
    ]);
    assert_eq!(code, 0, "{err}");
    let img = image::open(&out).unwrap().to_rgba8();
    let p = Palette::default();
    let dist = |a: [u8; 4], b: [u8; 4]| (0..3).map(|i| u32::from(a[i].abs_diff(b[i]))).sum::<u32>();
    let near = |a: [u8; 4], b: [u8; 4]| dist(a, b) < 30;
    // The ground line is anti-aliased over the rows it straddles: count the
    // pixels nearer its colour than the paper's.
    let row = |y: u32| {
        (0..img.width())
            .filter(|&x| {
                let c = img.get_pixel(x, y).0;
                dist(c, p.ground) < dist(c, p.paper)
            })
            .count()
    };
    assert!(row(599) + row(600) > 1000, "the ground line at y = 600");
    // Off the line only the character and its trail are drawn.
    assert!(
        row(590) < 100 && row(610) < 100,
        "{} {}",
        row(590),
        row(610)
    );
    assert!(
        img.pixels().any(|px| near(px.0, p.far)),
        "the far limbs in their lighter shade"
    );
}

#[test]
fn an_extension_render_does_not_write_is_a_clear_error() {
    let (code, err) = doodle(&[
        "render",
        sample("walk").to_str().unwrap(),
        "-o",
        "/tmp/x.csv",
    ]);
    assert_eq!(code, 2);
    assert!(err.contains("use doodle export for keyframes"), "{err}");
}

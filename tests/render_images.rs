//! The renderer seen from outside: rigs in, pixels out, on whatever GPU
//! adapter there is (in CI, Mesa's lavapipe).
//!
//! Without any adapter these tests FAIL, since CI installs lavapipe
//! (`.ci/packages`); set `DOODLE_SKIP_GPU=1` to skip them on a machine
//! without a Vulkan or GL driver. `DOODLE_BLESS=1` rewrites the reference
//! pictures in `tests/reference/`; a mismatch saves the picture and its
//! difference under `target/render-diff/`.

mod common;

use glam::Vec2;
use image::{Rgba, RgbaImage};
use motion_doodle::figure::sample::{outlined_arm, stick_figure, walk_pose};
use motion_doodle::figure::skin::skin_point;
use motion_doodle::figure::{DualQuat, Mesh, MeshOptions, Palette, Rig, RigPose, Rigid2, Skinning};
use motion_doodle::render::headless::Offscreen;
use motion_doodle::render::{
    Background, Camera, Figure, Frame, MeshHandle, RenderError, TrailDraw, View, gpu::onion_skin,
    output,
};
use motion_doodle::sketch::{Sample, Stroke};
use std::path::PathBuf;

const GROUND: f32 = 220.0;

fn gpu(width: u32, height: u32) -> Option<Offscreen> {
    match Offscreen::new(width, height) {
        Ok(o) => Some(o),
        Err(e) if std::env::var_os("DOODLE_SKIP_GPU").is_some() => {
            common::say_skipped("a GPU test", &format!("DOODLE_SKIP_GPU is set ({e})"));
            None
        }
        Err(e) => panic!(
            "{e}\n(set DOODLE_SKIP_GPU=1 to skip the GPU tests on a machine without a driver)"
        ),
    }
}

fn frame<'a>(view: View, figures: &'a [Figure<'a>]) -> Frame<'a> {
    Frame {
        view,
        background: Background::Paper,
        ground: None,
        terrain: None,
        trail: &[],
        figures,
    }
}

fn figure(mesh: MeshHandle, pose: &RigPose) -> Figure<'_> {
    Figure {
        mesh,
        pose,
        alpha: 1.0,
        skinning: Skinning::Dqs,
    }
}

fn paper() -> [u8; 4] {
    Palette::default().paper
}

fn differs(a: [u8; 4], b: [u8; 4], by: u32) -> bool {
    (0..4).map(|i| u32::from(a[i].abs_diff(b[i]))).sum::<u32>() > by
}

/// The box of pixels visibly not paper: (min x, min y, max x, max y).
fn drawn_box(img: &RgbaImage) -> Option<(u32, u32, u32, u32)> {
    let mut b: Option<(u32, u32, u32, u32)> = None;
    for (x, y, p) in img.enumerate_pixels() {
        if differs(p.0, paper(), 60) {
            b = Some(match b {
                None => (x, y, x, y),
                Some((x0, y0, x1, y1)) => (x0.min(x), y0.min(y), x1.max(x), y1.max(y)),
            });
        }
    }
    b
}

/// Where the mesh's vertices go under `pose`, skinned on the CPU, in
/// target pixels: (min, max).
fn expected_box(
    mesh: &Mesh,
    pose: &RigPose,
    skinning: Skinning,
    view: &View,
    size: (u32, u32),
) -> (Vec2, Vec2) {
    let transforms: Vec<DualQuat> = pose
        .skinning_transforms(&mesh.rest_inverse)
        .map(|m| m.dual_quat())
        .collect();
    let t = view.transform(size);
    let mut lo = Vec2::splat(f32::INFINITY);
    let mut hi = Vec2::splat(f32::NEG_INFINITY);
    for v in &mesh.vertices {
        let p = skin_point(
            skinning,
            &transforms,
            v.bones,
            v.weights,
            Vec2::from(v.position),
        );
        let px = t.to_target(p);
        lo = lo.min(px);
        hi = hi.max(px);
    }
    (lo, hi)
}

fn assert_box_near(img: &RgbaImage, expect: (Vec2, Vec2), what: &str) {
    let (x0, y0, x1, y1) = drawn_box(img).unwrap_or_else(|| panic!("{what}: nothing drawn"));
    // Pixel x covers [x, x+1): the drawn box spans floor(lo) to ceil(hi) − 1,
    // give or take an anti-aliased pixel.
    let got = [x0 as f32, y0 as f32, x1 as f32 + 1.0, y1 as f32 + 1.0];
    let want = [expect.0.x, expect.0.y, expect.1.x, expect.1.y];
    for (g, w) in got.iter().zip(&want) {
        assert!(
            (g - w).abs() <= 2.0,
            "{what}: drawn box {got:?}, pose says {want:?}"
        );
    }
}

/// The stick figure standing at x = 120 on the ground, its mesh, and the
/// mesh uploaded to `off`.
fn stick(off: &mut Offscreen) -> (Rig, Mesh, MeshHandle) {
    let rig = stick_figure(120.0, GROUND);
    let mesh = Mesh::from_rig(&rig, &MeshOptions::default()).unwrap();
    let handle = off.renderer().upload_mesh(&mesh).unwrap();
    (rig, mesh, handle)
}

#[test]
fn the_figure_lands_where_the_pose_says() {
    let Some(mut off) = gpu(320, 240) else { return };
    let (rig, mesh, handle) = stick(&mut off);
    let pose = walk_pose(&rig, 0.8, Rigid2::from_translation(Vec2::new(40.0, -10.0)));
    let figures = [figure(handle, &pose)];
    let view = View::fit(320.0, 240.0);
    let img = off.render(&frame(view, &figures)).unwrap();
    assert_box_near(
        &img,
        expected_box(&mesh, &pose, Skinning::Dqs, &view, (320, 240)),
        "fit",
    );

    // Another size and a follow camera: the same pose, scaled and moved.
    off.resize(200, 300).unwrap();
    let view = View {
        canvas: Vec2::new(320.0, 240.0),
        camera: Camera::Follow {
            centre: pose.bones[0].translation,
            height: 480.0,
        },
    };
    let img = off.render(&frame(view, &figures)).unwrap();
    assert_box_near(
        &img,
        expected_box(&mesh, &pose, Skinning::Dqs, &view, (200, 300)),
        "follow",
    );
}

#[test]
fn a_positive_turn_is_clockwise_on_screen() {
    let Some(mut off) = gpu(320, 240) else { return };
    let (rig, _, handle) = stick(&mut off);
    // Turn the near upper arm +90° about the shoulder: it hung down and
    // forward (+x); clockwise on a y-down screen it now points back (−x).
    let mut turns = vec![0.0; rig.bones.len()];
    turns[rig.bone("near_upper_arm").unwrap()] = std::f32::consts::FRAC_PI_2;
    let pose = RigPose::from_turns(&rig, Rigid2::IDENTITY, &turns).unwrap();
    let figures = [figure(handle, &pose)];
    let img = off
        .render(&frame(View::fit(320.0, 240.0), &figures))
        .unwrap();
    let arm = rig.bone("near_upper_arm").unwrap();
    let shoulder = rig.bones[arm].rest.translation;
    let elbow = rig.bones[arm + 1].rest.translation;
    // R(+90°) (x, y) = (−y, x): the arm's direction (8, 26) becomes
    // (−26, 8), behind the shoulder; the other sign would put it in front.
    let d = elbow - shoulder;
    let turned = shoulder + Vec2::new(-d.y, d.x) * 0.6;
    let mirrored = shoulder + Vec2::new(d.y, -d.x) * 0.6;
    let behind = img.get_pixel(turned.x as u32, turned.y as u32).0;
    assert!(turned.x < shoulder.x - 10.0);
    assert_eq!(behind, Palette::default().ink, "behind the shoulder");
    let front = img.get_pixel(mirrored.x as u32, mirrored.y as u32).0;
    assert_eq!(front, paper(), "in front of the shoulder");
}

#[test]
fn poses_differ_and_a_pose_repeats_exactly() {
    let Some(mut off) = gpu(160, 120) else { return };
    let (rig, _, handle) = stick(&mut off);
    let view = View::fit(320.0, 240.0);
    let a = walk_pose(&rig, 0.0, Rigid2::IDENTITY);
    let b = walk_pose(&rig, 1.5, Rigid2::IDENTITY);
    let fa = [figure(handle, &a)];
    let fb = [figure(handle, &b)];
    let ia = off.render(&frame(view, &fa)).unwrap();
    let ib = off.render(&frame(view, &fb)).unwrap();
    let ia2 = off.render(&frame(view, &fa)).unwrap();
    assert_eq!(ia, ia2, "the same frame renders the same");
    let changed = ia
        .pixels()
        .zip(ib.pixels())
        .filter(|(p, q)| differs(p.0, q.0, 60))
        .count();
    assert!(changed > 40, "only {changed} pixels changed between poses");
}

#[test]
fn the_far_side_is_lighter_and_behind() {
    let Some(mut off) = gpu(320, 240) else { return };
    let (rig, _, handle) = stick(&mut off);
    let palette = Palette::default();
    let view = View::fit(320.0, 240.0);
    let lum = |p: [u8; 4]| 0.3 * f32::from(p[0]) + 0.59 * f32::from(p[1]) + 0.11 * f32::from(p[2]);

    // At rest the far limbs lie under the near ones: all ink.
    let rest = RigPose::rest(&rig);
    let figures = [figure(handle, &rest)];
    let img = off.render(&frame(view, &figures)).unwrap();
    let bone_mid = |pose: &RigPose, name: &str| {
        let i = rig.bone(name).unwrap();
        let child = rig.bones.iter().position(|b| b.parent == Some(i)).unwrap();
        let m = (pose.bones[i].translation + pose.bones[child].translation) * 0.5;
        img_px(m)
    };
    let at = bone_mid(&rest, "near_upper_arm");
    assert_eq!(
        img.get_pixel(at.0, at.1).0,
        palette.ink,
        "near over far at rest"
    );

    // Swing the far arm forward, the near one back.
    let mut turns = vec![0.0; rig.bones.len()];
    turns[rig.bone("far_upper_arm").unwrap()] = -1.0;
    turns[rig.bone("near_upper_arm").unwrap()] = 1.0;
    let pose = RigPose::from_turns(&rig, Rigid2::IDENTITY, &turns).unwrap();
    let figures = [figure(handle, &pose)];
    let img = off.render(&frame(view, &figures)).unwrap();
    let far = bone_mid(&pose, "far_upper_arm");
    let near = bone_mid(&pose, "near_upper_arm");
    let (far, near) = (
        img.get_pixel(far.0, far.1).0,
        img.get_pixel(near.0, near.1).0,
    );
    assert_eq!(far, palette.far);
    assert_eq!(near, palette.ink);
    assert!(lum(far) > lum(near) + 60.0, "far {far:?} near {near:?}");
}

/// Canvas px → pixel of a 320×240 picture of a 320×240 canvas.
fn img_px(p: Vec2) -> (u32, u32) {
    (p.x as u32, p.y as u32)
}

#[test]
fn the_ground_line_is_at_its_y() {
    let Some(mut off) = gpu(320, 240) else { return };
    let palette = Palette::default();
    for (canvas, ground, row) in [
        // Scale 1: y = 100.5 covers row 100 (99.75 to 101.25).
        (Vec2::new(320.0, 240.0), 100.5, 100),
        // Scale 2: y = 50 is target y 100, 3 px thick: rows 98.5 to 101.5.
        (Vec2::new(160.0, 120.0), 50.0, 100),
    ] {
        let f = Frame {
            ground: Some(ground),
            terrain: None,
            ..frame(
                View {
                    canvas,
                    camera: Camera::Fit,
                },
                &[],
            )
        };
        let img = off.render(&f).unwrap();
        for x in [0, 57, 160, 319] {
            assert_eq!(
                img.get_pixel(x, row).0,
                palette.ground,
                "x {x}, ground {ground}"
            );
            assert_eq!(img.get_pixel(x, row - 4).0, palette.paper);
            assert_eq!(img.get_pixel(x, row + 4).0, palette.paper);
        }
    }
}

#[test]
fn letterbox_bars_stay_paper() {
    // A 320×240 canvas in 320×120: scale ½, the canvas in x 80..240.
    let Some(mut off) = gpu(320, 120) else { return };
    let f = Frame {
        ground: Some(120.0),
        terrain: None,
        ..frame(View::fit(320.0, 240.0), &[])
    };
    let img = off.render(&f).unwrap();
    let palette = Palette::default();
    // The line is 0.75 px thick at this scale: darker than paper, not
    // solid ground colour.
    assert!(differs(img.get_pixel(100, 60).0, palette.paper, 60));
    assert!(differs(img.get_pixel(230, 60).0, palette.paper, 60));
    assert_eq!(img.get_pixel(70, 60).0, palette.paper, "left bar");
    assert_eq!(img.get_pixel(250, 60).0, palette.paper, "right bar");
}

#[test]
fn dqs_and_lbs_on_the_gpu_match_the_cpu() {
    let Some(mut off) = gpu(240, 160) else { return };
    let arm = outlined_arm(Vec2::new(30.0, 30.0), 70.0, 36.0);
    let options = MeshOptions {
        blend_zone: 26.0,
        ..MeshOptions::default()
    };
    let mesh = Mesh::from_rig(&arm, &options).unwrap();
    let handle = off.renderer().upload_mesh(&mesh).unwrap();
    let pose = RigPose::from_turns(&arm, Rigid2::IDENTITY, &[0.2, 135f32.to_radians()]).unwrap();
    let view = View::fit(240.0, 160.0);
    let mut images = Vec::new();
    for skinning in [Skinning::Dqs, Skinning::Lbs] {
        let figures = [Figure {
            skinning,
            ..figure(handle, &pose)
        }];
        let img = off.render(&frame(view, &figures)).unwrap();
        let expect = expected_box(&mesh, &pose, skinning, &view, (240, 160));
        assert_box_near(&img, expect, &format!("{skinning:?}"));
        images.push(img);
    }
    let ink = |img: &RgbaImage| img.pixels().filter(|p| differs(p.0, paper(), 60)).count();
    // LBS pulls the elbow in: less of the outline is left on the paper.
    assert!(
        ink(&images[1]) < ink(&images[0]),
        "LBS {} vs DQS {}",
        ink(&images[1]),
        ink(&images[0])
    );
}

fn doodle() -> Stroke {
    Stroke::new(
        (0..=120)
            .map(|i| {
                let x = 40.0 + i as f32 * 2.0;
                let y =
                    GROUND - 1.0 - 30.0 * (std::f32::consts::PI * (x - 40.0) / 80.0).sin().abs();
                Sample::new(x, y, 3.0 + i as f64 / 60.0)
            })
            .collect(),
    )
}

#[test]
fn the_trail_shows_what_was_drawn_by_then() {
    let Some(mut off) = gpu(320, 240) else { return };
    let trail_mesh = Mesh::trail(&[doodle()], 3.0, &MeshOptions::default()).unwrap();
    let trail = off.renderer().upload_mesh(&trail_mesh).unwrap();
    let palette = Palette::default();
    let trail_px = |img: &RgbaImage, x0: u32, x1: u32| {
        (x0..x1)
            .flat_map(|x| (150..240).map(move |y| (x, y)))
            .filter(|&(x, y)| img.get_pixel(x, y).0 == palette.trail)
            .count()
    };
    // Until 1 s: the pen had reached x = 40 + 60·2 = 160.
    let f = Frame {
        trail: &[TrailDraw {
            mesh: trail,
            until: 1.0,
        }],
        ..frame(View::fit(320.0, 240.0), &[])
    };
    let img = off.render(&f).unwrap();
    assert!(trail_px(&img, 40, 150) > 100);
    assert_eq!(trail_px(&img, 165, 320), 0);
    let all = Frame {
        trail: &[TrailDraw {
            mesh: trail,
            until: f32::INFINITY,
        }],
        ..f
    };
    let img = off.render(&all).unwrap();
    assert!(trail_px(&img, 165, 280) > 100);
}

#[test]
fn ghosts_are_fainter_and_transparent_is_clear() {
    let Some(mut off) = gpu(320, 240) else { return };
    let (rig, _, handle) = stick(&mut off);
    let now = RigPose::rest(&rig);
    let before = [RigPose::from_turns(
        &rig,
        Rigid2::from_translation(Vec2::new(-60.0, 0.0)),
        &[0.0; 12],
    )
    .unwrap()];
    let figures = onion_skin(handle, &before, &now, &[], Skinning::Dqs, 0.4);
    let f = frame(View::fit(320.0, 240.0), &figures);
    let img = off.render(&f).unwrap();
    let torso_mid = (rig.bones[0].rest.translation + rig.bones[1].rest.translation) * 0.5;
    let ghost = img.get_pixel(torso_mid.x as u32 - 60, torso_mid.y as u32).0;
    let palette = Palette::default();
    // 40 % ink over paper.
    for c in 0..3 {
        let want = 0.4 * f32::from(palette.ink[c]) + 0.6 * f32::from(palette.paper[c]);
        assert!((f32::from(ghost[c]) - want).abs() <= 3.0, "ghost {ghost:?}");
    }
    assert_eq!(
        img.get_pixel(torso_mid.x as u32, torso_mid.y as u32).0,
        palette.ink
    );

    let clear = off
        .render(&Frame {
            background: Background::Transparent,
            ..f
        })
        .unwrap();
    assert_eq!(clear.get_pixel(0, 0).0, [0, 0, 0, 0]);
    assert_eq!(
        clear.get_pixel(torso_mid.x as u32, torso_mid.y as u32).0,
        palette.ink
    );
    let g = clear
        .get_pixel(torso_mid.x as u32 - 60, torso_mid.y as u32)
        .0;
    // 40 % alpha, the ink's colour (straight alpha, give or take rounding).
    assert!(g[3].abs_diff(102) <= 2, "ghost on clear {g:?}");
    assert!(
        (0..3).all(|c| g[c].abs_diff(palette.ink[c]) <= 2),
        "ghost on clear {g:?}"
    );
}

#[test]
fn bad_frames_are_errors_not_panics() {
    let Some(mut off) = gpu(64, 64) else { return };
    let (rig, mesh, handle) = stick(&mut off);
    let view = View::fit(320.0, 240.0);
    let short = RigPose {
        bones: vec![Rigid2::IDENTITY; 3],
    };
    let figures = [figure(handle, &short)];
    assert!(matches!(
        off.render(&frame(view, &figures)),
        Err(RenderError::PoseTooShort { needed: 12, got: 3 })
    ));
    let mut nan = RigPose::rest(&rig);
    nan.bones[4].angle = f32::NAN;
    let figures = [figure(handle, &nan)];
    assert!(matches!(
        off.render(&frame(view, &figures)),
        Err(RenderError::PoseNotFinite)
    ));
    off.renderer().remove_mesh(handle);
    let rest = RigPose::rest(&rig);
    let figures = [figure(handle, &rest)];
    assert!(matches!(
        off.render(&frame(view, &figures)),
        Err(RenderError::UnknownMesh(_))
    ));
    assert!(matches!(off.resize(0, 10), Err(RenderError::Size { .. })));
    // A NaN view or alpha still renders something sane.
    let mesh2 = off.renderer().upload_mesh(&mesh).unwrap();
    let figures = [Figure {
        alpha: f32::NAN,
        ..figure(mesh2, &rest)
    }];
    let odd = Frame {
        ground: Some(f32::NAN),
        terrain: None,
        ..frame(View::fit(f32::NAN, -1.0), &figures)
    };
    off.render(&odd).unwrap();
}

/// The reference picture: a walk with trail, ground, onion skin, MSAA.
#[test]
fn matches_the_reference_picture() {
    let Some(mut off) = gpu(240, 180) else { return };
    let (rig, _, handle) = stick(&mut off);
    let trail = off
        .renderer()
        .upload_mesh(&Mesh::trail(&[doodle()], 3.0, &MeshOptions::default()).unwrap())
        .unwrap();
    let at = |t: f32| {
        walk_pose(
            &rig,
            t * 4.0,
            Rigid2::from_translation(Vec2::new(110.0 * t - 90.0, 0.0)),
        )
    };
    let before = [at(0.6), at(0.8)];
    let after = [at(1.2), at(1.4)];
    let now = at(1.0);
    let figures = onion_skin(handle, &before, &now, &after, Skinning::Dqs, 0.35);
    let f = Frame {
        ground: Some(GROUND),
        terrain: None,
        trail: &[TrailDraw {
            mesh: trail,
            until: 1.5,
        }],
        ..frame(View::fit(320.0, 240.0), &figures)
    };
    let img = off.render(&f).unwrap();
    compare_with_reference(&img, "stick-walk");
}

fn compare_with_reference(img: &RgbaImage, name: &str) {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let reference = root.join("tests/reference").join(format!("{name}.png"));
    if std::env::var_os("DOODLE_BLESS").is_some() {
        output::write_png(&reference, img).unwrap();
        eprintln!("note: wrote {}", reference.display());
        return;
    }
    let want = image::open(&reference)
        .unwrap_or_else(|e| panic!("{}: {e} (DOODLE_BLESS=1 writes it)", reference.display()))
        .to_rgba8();
    assert_eq!(want.dimensions(), img.dimensions());
    // Drivers may anti-alias an edge pixel differently: allow a few pixels
    // off by much, and no drift in the rest.
    let mut diff = RgbaImage::from_pixel(img.width(), img.height(), Rgba([255, 255, 255, 255]));
    let mut bad = 0;
    for (x, y, p) in img.enumerate_pixels() {
        let q = want.get_pixel(x, y);
        let d = (0..4).map(|i| p[i].abs_diff(q[i])).max().unwrap_or(0);
        if d > 24 {
            bad += 1;
            diff.put_pixel(x, y, Rgba([220, 0, 0, 255]));
        } else if d > 0 {
            diff.put_pixel(x, y, Rgba([255, 200, 200, 255]));
        }
    }
    let allowed = (img.width() * img.height()) as usize / 200;
    if bad > allowed {
        let dir = root.join("target/render-diff");
        std::fs::create_dir_all(&dir).unwrap();
        output::write_png(&dir.join(format!("{name}-actual.png")), img).unwrap();
        output::write_png(&dir.join(format!("{name}-diff.png")), &diff).unwrap();
        panic!(
            "{name}: {bad} pixels differ from {} (allowed {allowed}); see {}",
            reference.display(),
            dir.display()
        );
    }
}

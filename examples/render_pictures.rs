//! Renders the renderer's pictures in `docs/`: the bent elbow under
//! dual-quaternion and linear blend skinning, and the stick figure walking
//! with onion skin. Needs a GPU adapter (lavapipe will do).
//!
//!     cargo run --release --example render_pictures

use glam::Vec2;
use motion_doodle::figure::sample::{outlined_arm, stick_figure, walk_pose};
use motion_doodle::figure::{Mesh, MeshOptions, RigPose, Rigid2, Skinning};
use motion_doodle::render::headless::Offscreen;
use motion_doodle::render::{Background, Figure, Frame, TrailDraw, View, gpu::onion_skin, output};
use motion_doodle::sketch::{Sample, Stroke};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let docs = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("docs");

    // The elbow: one arm, bent 120°, twice: DQS left, LBS right.
    let arm = outlined_arm(Vec2::new(30.0, 30.0), 70.0, 36.0);
    let options = MeshOptions {
        blend_zone: 26.0,
        ..MeshOptions::default()
    };
    let mesh = Mesh::from_rig(&arm, &options)?;
    let mut off = Offscreen::new(880, 280)?;
    println!(
        "adapter: {:?}, {} samples",
        off.adapter_info(),
        off.sample_count()
    );
    let handle = off.renderer().upload_mesh(&mesh)?;
    let bend = 135f32.to_radians();
    let dqs = RigPose::from_turns(&arm, Rigid2::IDENTITY, &[0.0, bend])?;
    let lbs = RigPose::from_turns(
        &arm,
        Rigid2::from_translation(Vec2::new(220.0, 0.0)),
        &[0.0, bend],
    )?;
    let figures = [
        Figure {
            mesh: handle,
            pose: &dqs,
            alpha: 1.0,
            skinning: Skinning::Dqs,
        },
        Figure {
            mesh: handle,
            pose: &lbs,
            alpha: 1.0,
            skinning: Skinning::Lbs,
        },
    ];
    let frame = Frame {
        view: View::fit(440.0, 140.0),
        background: Background::Paper,
        ground: None,
        terrain: None,
        trail: &[],
        figures: &figures,
    };
    save(&mut off, &frame, &docs.join("skinning-dqs-vs-lbs.png"))?;

    // The walk: a trail drawn so far, four ghosts each side.
    let ground = 220.0;
    let rig = stick_figure(60.0, ground);
    let figure = off
        .renderer()
        .upload_mesh(&Mesh::from_rig(&rig, &MeshOptions::default())?)?;
    let doodle = Stroke::new(
        (0..=200)
            .map(|i| {
                let x = 60.0 + i as f32 * 1.3;
                let y =
                    ground - 1.0 - 25.0 * (std::f32::consts::PI * (x - 60.0) / 65.0).sin().abs();
                Sample::new(x, y, i as f64 / 100.0)
            })
            .collect(),
    );
    let trail =
        off.renderer()
            .upload_mesh(&Mesh::trail(&[doodle], 0.0, &MeshOptions::default())?)?;
    let pose_at = |t: f32| {
        walk_pose(
            &rig,
            t * std::f32::consts::TAU / 1.3,
            Rigid2::from_translation(Vec2::new(130.0 * t, 0.0)),
        )
    };
    let now = 1.2;
    let before: Vec<RigPose> = (1..=3)
        .rev()
        .map(|k| pose_at(now - 0.12 * k as f32))
        .collect();
    let after: Vec<RigPose> = (1..=3).map(|k| pose_at(now + 0.12 * k as f32)).collect();
    let current = pose_at(now);
    let figures = onion_skin(figure, &before, &current, &after, Skinning::Dqs, 0.35);
    off.resize(640, 480)?;
    let frame = Frame {
        view: View::fit(480.0, 260.0),
        background: Background::Paper,
        ground: Some(ground),
        terrain: None,
        trail: &[TrailDraw {
            mesh: trail,
            until: now,
        }],
        figures: &figures,
    };
    save(&mut off, &frame, &docs.join("render-walk-onion.png"))
}

fn save(
    off: &mut Offscreen,
    frame: &Frame,
    path: &std::path::Path,
) -> Result<(), Box<dyn std::error::Error>> {
    output::write_png(path, &off.render(frame)?)?;
    println!("{}", path.display());
    Ok(())
}

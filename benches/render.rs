//! What a frame costs.
//!
//! - CPU, per frame: poses from joint turns (forward kinematics) → skinning
//!   dual quaternions → draw slots → `queue.write_buffer` and a submit, for
//!   one character and for a crowd of 100 (no drawing: a tiny target, the
//!   command buffer dropped).
//! - GPU on whatever adapter there is (lavapipe in CI): a 1280×720 frame
//!   with the character, six onion ghosts, the trail and the ground, next
//!   to a frame that only clears, each submitted and waited for.

use criterion::{Criterion, criterion_group, criterion_main};
use glam::Vec2;
use motion_doodle::figure::sample::{stick_figure, walk_pose};
use motion_doodle::figure::{Mesh, MeshOptions, RigPose, Rigid2, Skinning};
use motion_doodle::render::headless::Offscreen;
use motion_doodle::render::{Background, Figure, Frame, TrailDraw, View, gpu::onion_skin};
use motion_doodle::sketch::{Sample, Stroke};
use std::hint::black_box;
use std::time::{Duration, Instant};

fn cpu(c: &mut Criterion) {
    let rig = stick_figure(100.0, 600.0);
    let mesh = Mesh::from_rig(&rig, &MeshOptions::default()).expect("mesh");
    let mut off = Offscreen::new(64, 64).expect("a GPU adapter (lavapipe will do)");
    let handle = off.renderer().upload_mesh(&mesh).expect("upload");
    let view = View::fit(1280.0, 720.0);
    let mut group = c.benchmark_group("render/cpu");
    for count in [1usize, 100] {
        let mut phase = 0.0f32;
        // Only the CPU work is timed; the submit that hands the writes to
        // the GPU (and lets wgpu free its staging memory) is not.
        group.bench_function(format!("pose_to_upload/{count}"), |b| {
            b.iter_custom(|iters| {
                let mut spent = Duration::ZERO;
                for _ in 0..iters {
                    let start = Instant::now();
                    phase += 0.01;
                    let poses: Vec<RigPose> = (0..count)
                        .map(|i| {
                            let moved = Rigid2::from_translation(Vec2::new(i as f32 * 10.0, 0.0));
                            walk_pose(&rig, phase + i as f32 * 0.1, moved)
                        })
                        .collect();
                    let figures: Vec<Figure> = poses
                        .iter()
                        .map(|pose| Figure {
                            mesh: handle,
                            pose,
                            alpha: 1.0,
                            skinning: Skinning::Dqs,
                        })
                        .collect();
                    let frame = Frame {
                        view,
                        background: Background::Paper,
                        ground: Some(600.0),
                        terrain: None,
                        trail: &[],
                        figures: &figures,
                    };
                    off.renderer()
                        .prepare(&frame, (1280, 720))
                        .expect("prepare");
                    black_box(&poses);
                    spent += start.elapsed();
                    off.queue().submit([]);
                    let _ = off.device().poll(wgpu::PollType::Poll);
                }
                spent
            })
        });
    }
    // The fixed cost a frame pays to hand its writes over.
    group.bench_function("submit_and_poll", |b| {
        b.iter(|| {
            off.queue().submit([]);
            let _ = off.device().poll(wgpu::PollType::Poll);
        })
    });
    group.finish();
}

fn gpu(c: &mut Criterion) {
    let ground = 600.0;
    let rig = stick_figure(300.0, ground);
    let mesh = Mesh::from_rig(&rig, &MeshOptions::default()).expect("mesh");
    let mut off = Offscreen::new(1280, 720).expect("a GPU adapter (lavapipe will do)");
    eprintln!(
        "adapter: {} ({:?}), {} samples",
        off.adapter_info().name,
        off.adapter_info().backend,
        off.sample_count()
    );
    let handle = off.renderer().upload_mesh(&mesh).expect("upload");
    let doodle = Stroke::new(
        (0..=600)
            .map(|i| {
                let x = 300.0 + i as f32 * 1.5;
                let y = ground - 1.0 - 40.0 * (x / 90.0).sin().abs();
                Sample::new(x, y, i as f64 / 120.0)
            })
            .collect(),
    );
    let trail = off
        .renderer()
        .upload_mesh(&Mesh::trail(&[doodle], 0.0, &MeshOptions::default()).expect("trail"))
        .expect("upload");
    let at = |t: f32| {
        walk_pose(
            &rig,
            t * 5.0,
            Rigid2::from_translation(Vec2::new(150.0 * t, 0.0)),
        )
    };
    let before: Vec<RigPose> = (1..=3).rev().map(|k| at(1.0 - 0.1 * k as f32)).collect();
    let after: Vec<RigPose> = (1..=3).map(|k| at(1.0 + 0.1 * k as f32)).collect();
    let now = at(1.0);
    let figures = onion_skin(handle, &before, &now, &after, Skinning::Dqs, 0.35);
    let view = View::fit(1280.0, 720.0);
    let full = Frame {
        view,
        background: Background::Paper,
        ground: Some(ground),
        terrain: None,
        trail: &[TrailDraw {
            mesh: trail,
            until: f32::INFINITY,
        }],
        figures: &figures,
    };
    let clear = Frame {
        ground: None,
        terrain: None,
        trail: &[],
        figures: &[],
        ..full
    };
    let mut group = c.benchmark_group("render/gpu_1280x720");
    group.sample_size(20);
    group.measurement_time(Duration::from_secs(4));
    group.bench_function("clear_only", |b| b.iter(|| off.draw(&clear).expect("draw")));
    group.bench_function("character_onion_trail_ground", |b| {
        b.iter(|| off.draw(&full).expect("draw"))
    });
    group.bench_function("character_onion_trail_ground_readback", |b| {
        b.iter(|| black_box(off.render(&full).expect("render")))
    });
    group.finish();
}

criterion_group!(benches, cpu, gpu);
criterion_main!(benches);

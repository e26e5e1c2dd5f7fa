//! Baked poses: every joint (and the centre of mass) at every frame, as
//! `docs/commands.md` specifies the CSV.

use doodle_character::{Joint, Skeleton};
use doodle_curves::Clip;
use doodle_synth::Sampler;
use glam::Vec2;
use std::fmt::Write;

/// The joints of every frame: frames 0 to floor(duration × fps) inclusive,
/// frame k at clip time k / fps.
#[derive(Clone, Debug, PartialEq)]
pub struct Baked {
    pub fps: f64,
    /// Per frame: each joint in `Joint::ALL` order, then the centre of mass.
    pub frames: Vec<Vec<Vec2>>,
}

impl Baked {
    pub fn time(&self, frame: usize) -> f64 {
        frame as f64 / self.fps
    }

    pub fn joint(&self, frame: usize, joint: Joint) -> Vec2 {
        self.frames[frame][joint as usize]
    }

    pub fn com(&self, frame: usize) -> Vec2 {
        self.frames[frame][Joint::COUNT]
    }
}

/// Bakes the clip at `fps` frames per second.
pub fn bake(clip: &Clip, skeleton: &Skeleton, fps: f64) -> Baked {
    let fps = if fps.is_finite() && fps > 0.0 {
        fps
    } else {
        30.0
    };
    let last = (clip.duration as f64 * fps + 1e-9).floor() as usize;
    let mut sampler = Sampler::new(clip);
    let frames = (0..=last)
        .map(|k| {
            let posed = skeleton.forward(&sampler.pose((k as f64 / fps) as f32));
            let mut joints = posed.joints.to_vec();
            joints.push(posed.com);
            joints
        })
        .collect();
    Baked { fps, frames }
}

/// The CSV text: `frame,time,joint,x,y`, x and y in canvas px (y down) to
/// 3 decimals.
pub fn write_csv(baked: &Baked) -> String {
    let mut out = String::from("frame,time,joint,x,y\n");
    for (k, joints) in baked.frames.iter().enumerate() {
        let t = baked.time(k);
        for (i, p) in joints.iter().enumerate() {
            let name = Joint::ALL.get(i).map_or("com", |j| j.as_str());
            let _ = writeln!(out, "{k},{t:.6},{name},{:.3},{:.3}", p.x, p.y);
        }
    }
    out
}

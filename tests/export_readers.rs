//! The glTF and BVH exports read back by readers this project did not
//! write (the `gltf` crate, `bvh_anim`), posed at every frame of the baked
//! CSV: every joint must land within 0.5 px of where the CSV puts it.
//!
//! The readers parse; the little forward kinematics here is each format's
//! own rule (glTF: T·R·S down the node tree, animation samplers LINEAR or
//! CUBICSPLINE as the spec defines them; BVH: offset, then the channels in
//! their listed order), written from the format specs, not from our
//! exporter.

mod common;

use common::{doodle, read_csv, sample, samples};
use glam::{Mat4, Quat, Vec3, Vec4};
use gltf::animation::{Interpolation, Property, util::ReadOutputs};
use motion_doodle::sketch::Sketch;
use std::collections::HashMap;
use std::path::Path;

/// The bar: joints within half a pixel of the CSV.
const TOLERANCE: f32 = 0.5;

/// Exports `name` to `dir` as `ext` with `extra` arguments.
fn export(name: &str, dir: &Path, ext: &str, extra: &[&str]) -> std::path::PathBuf {
    let out = dir.join(format!("{name}{ext}"));
    let (code, _, err) = doodle(&[
        "export",
        sample(name).to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
        extra.first().copied().unwrap_or("--fps=30"),
    ]);
    assert_eq!(code, 0, "export {name} to {ext}: {err}");
    out
}

/// The canvas point of an export point in metres (`docs/commands.md`).
struct Space {
    x0: f32,
    ground: f32,
}

impl Space {
    fn of(name: &str) -> Space {
        let sketch = Sketch::load(sample(name)).expect("sample loads");
        Space {
            x0: sketch.doodle_start().expect("a doodle").x,
            ground: sketch.ground,
        }
    }

    fn canvas_m(&self, p: Vec3) -> (f32, f32) {
        (p.x * 100.0 + self.x0, self.ground - p.y * 100.0)
    }
}

/// One animation sampler, read out.
struct Channel {
    node: usize,
    property: Property,
    interpolation: Interpolation,
    times: Vec<f32>,
    values: Vec<Vec4>,
}

impl Channel {
    /// The value at time t (glTF 2.0 spec, Appendix C).
    fn at(&self, t: f32) -> Vec4 {
        let n = self.times.len();
        let cubic = self.interpolation == Interpolation::CubicSpline;
        let value = |k: usize| {
            if cubic {
                self.values[3 * k + 1]
            } else {
                self.values[k]
            }
        };
        if t <= self.times[0] {
            return value(0);
        }
        if t >= self.times[n - 1] {
            return value(n - 1);
        }
        let k = self.times.partition_point(|&x| x <= t) - 1;
        let (t0, t1) = (self.times[k], self.times[k + 1]);
        let td = t1 - t0;
        let u = (t - t0) / td;
        let rotation = self.property == Property::Rotation;
        match self.interpolation {
            Interpolation::Step => value(k),
            Interpolation::Linear if rotation => {
                let q0 = Quat::from_vec4(value(k));
                let q1 = Quat::from_vec4(value(k + 1));
                Vec4::from(q0.slerp(q1, u))
            }
            Interpolation::Linear => value(k).lerp(value(k + 1), u),
            Interpolation::CubicSpline => {
                let (u2, u3) = (u * u, u * u * u);
                let b = self.values[3 * k + 2]; // out-tangent of k
                let a = self.values[3 * (k + 1)]; // in-tangent of k + 1
                let v = (2.0 * u3 - 3.0 * u2 + 1.0) * value(k)
                    + td * (u3 - 2.0 * u2 + u) * b
                    + (-2.0 * u3 + 3.0 * u2) * value(k + 1)
                    + td * (u3 - u2) * a;
                if rotation { v.normalize() } else { v }
            }
        }
    }
}

/// A glTF file's node tree and animation, ready to pose.
struct Scene {
    names: Vec<String>,
    parents: Vec<Option<usize>>,
    rest: Vec<(Vec3, Quat, Vec3)>,
    channels: Vec<Channel>,
}

impl Scene {
    fn read(path: &Path) -> Scene {
        let (doc, buffers, _) = gltf::import(path).unwrap_or_else(|e| panic!("{path:?}: {e}"));
        let n = doc.nodes().count();
        let mut parents = vec![None; n];
        for node in doc.nodes() {
            for c in node.children() {
                parents[c.index()] = Some(node.index());
            }
        }
        let names = doc
            .nodes()
            .map(|n| n.name().unwrap_or("").to_owned())
            .collect();
        let rest = doc
            .nodes()
            .map(|n| {
                let (t, r, s) = n.transform().decomposed();
                (Vec3::from(t), Quat::from_array(r), Vec3::from(s))
            })
            .collect();
        let animation = doc.animations().next().expect("one animation");
        let channels = animation
            .channels()
            .map(|c| {
                let reader = c.reader(|b| Some(&buffers[b.index()]));
                let times: Vec<f32> = reader.read_inputs().expect("inputs").collect();
                let values: Vec<Vec4> = match reader.read_outputs().expect("outputs") {
                    ReadOutputs::Translations(t) => t.map(|v| Vec3::from(v).extend(0.0)).collect(),
                    ReadOutputs::Rotations(r) => r.into_f32().map(Vec4::from).collect(),
                    ReadOutputs::Scales(s) => s.map(|v| Vec3::from(v).extend(0.0)).collect(),
                    ReadOutputs::MorphTargetWeights(_) => panic!("no morph targets expected"),
                };
                Channel {
                    node: c.target().node().index(),
                    property: c.target().property(),
                    interpolation: c.sampler().interpolation(),
                    times,
                    values,
                }
            })
            .collect();
        Scene {
            names,
            parents,
            rest,
            channels,
        }
    }

    /// Every node's world position at time t, by name.
    fn positions(&self, t: f32) -> HashMap<String, Vec3> {
        let mut local = self.rest.clone();
        for c in &self.channels {
            let v = c.at(t);
            match c.property {
                Property::Translation => local[c.node].0 = v.truncate(),
                Property::Rotation => local[c.node].1 = Quat::from_vec4(v),
                Property::Scale => local[c.node].2 = v.truncate(),
                Property::MorphTargetWeights => {}
            }
        }
        let mut world: Vec<Option<Mat4>> = vec![None; local.len()];
        fn resolve(
            i: usize,
            s: &Scene,
            local: &[(Vec3, Quat, Vec3)],
            w: &mut [Option<Mat4>],
        ) -> Mat4 {
            if let Some(m) = w[i] {
                return m;
            }
            let (t, r, sc) = local[i];
            let own = Mat4::from_scale_rotation_translation(sc, r, t);
            let m = match s.parents[i] {
                Some(p) => resolve(p, s, local, w) * own,
                None => own,
            };
            w[i] = Some(m);
            m
        }
        (0..local.len())
            .map(|i| {
                let m = resolve(i, self, &local, &mut world);
                (self.names[i].clone(), m.w_axis.truncate())
            })
            .collect()
    }
}

/// The worst distance between a reader's joints and the CSV's, over every
/// frame and every joint (`com` is no joint and has no node).
fn worst_against_csv(
    csv: &[common::CsvFrame],
    mut joints_at: impl FnMut(usize, f32) -> HashMap<String, (f32, f32)>,
) -> (f32, String) {
    let mut worst = (0.0f32, String::new());
    for (k, (t, joints)) in csv.iter().enumerate() {
        let found = joints_at(k, *t as f32);
        for (name, x, y) in joints.iter().filter(|(n, ..)| n != "com") {
            let (fx, fy) = *found
                .get(name)
                .unwrap_or_else(|| panic!("no joint named {name} in the export"));
            let d = ((fx - x).powi(2) + (fy - y).powi(2)).sqrt();
            if d > worst.0 {
                worst = (
                    d,
                    format!(
                        "frame {k} (t = {t:.3} s), {name}: ({fx:.2}, {fy:.2}) vs the CSV's ({x}, {y})"
                    ),
                );
            }
        }
    }
    worst
}

#[test]
fn gltf_linear_and_cubic_and_bvh_read_back_where_the_csv_says_at_every_frame() {
    let dir = tempfile::tempdir().unwrap();
    let mut report = Vec::new();
    let mut cubic_samples = 0;
    for name in samples() {
        let csv = read_csv(&export(&name, dir.path(), ".csv", &[]));
        let space = Space::of(&name);
        for (ext, extra) in [(".glb", "--fps=30"), (".gltf", "--cubic")] {
            let scene = Scene::read(&export(&name, dir.path(), ext, &[extra]));
            let (worst, at) = worst_against_csv(&csv, |_, t| {
                scene
                    .positions(t)
                    .into_iter()
                    .map(|(n, p)| (n, space.canvas_m(p)))
                    .collect()
            });
            assert!(
                worst <= TOLERANCE,
                "{name}{ext} {extra}: {worst:.3} px at {at}"
            );
            report.push(format!("{name}{ext} {extra}: {worst:.4} px"));
        }
        // Between keys too, where a cubic's tangents show: the library's
        // own pose at a quarter past every frame (no frame or key falls
        // there), against the cubic glTF, where every track is cubic (a
        // baked one is straight between its frames, and off by its baking).
        let sketch = Sketch::load(sample(&name)).unwrap();
        let anim = motion_doodle::synth::animate(&sketch).unwrap();
        let scene = Scene::read(&dir.path().join(format!("{name}.gltf")));
        bvh_against_csv(&name, dir.path(), &csv, &space, &mut report);
        if scene
            .channels
            .iter()
            .any(|c| c.interpolation != Interpolation::CubicSpline)
        {
            continue;
        }
        cubic_samples += 1;
        let mut sampler = motion_doodle::synth::Sampler::new(&anim.clip);
        let mut between = 0.0f32;
        for k in 0..csv.len() - 1 {
            let t = (k as f64 + 0.25) as f32 / 30.0;
            let posed = anim.character.skeleton.forward(&sampler.pose(t));
            let found = scene.positions(t);
            for joint in motion_doodle::character::Joint::ALL {
                let (x, y) = space.canvas_m(found[joint.as_str()]);
                let d = glam::Vec2::new(x, y).distance(posed.joint(joint));
                between = between.max(d);
                assert!(
                    d <= TOLERANCE,
                    "{name}.gltf --cubic at t = {t:.4} s: {joint:?} {d:.3} px off"
                );
            }
        }
        report.push(format!("{name}.gltf --cubic between keys: {between:.4} px"));
    }
    assert!(
        cubic_samples >= 8,
        "only {cubic_samples} samples export all cubic"
    );
    println!(
        "worst joint error against the CSV:\n  {}",
        report.join("\n  ")
    );
}

/// The BVH of `name`, read back by `bvh_anim`, against its CSV.
fn bvh_against_csv(
    name: &str,
    dir: &Path,
    csv: &[common::CsvFrame],
    space: &Space,
    report: &mut Vec<String>,
) {
    let bvh = Bvh::read(&export(name, dir, ".bvh", &[]));
    assert_eq!(bvh.frames, csv.len(), "{name}.bvh: one frame per CSV frame");
    assert!(
        (bvh.frame_time - 1.0 / 30.0).abs() < 1e-6,
        "{name}: Frame Time {}",
        bvh.frame_time
    );
    let (worst, at) = worst_against_csv(csv, |k, _| {
        bvh.positions(k)
            .into_iter()
            .map(|(n, p)| (n, (p.x + space.x0, space.ground - p.y)))
            .collect()
    });
    assert!(worst <= TOLERANCE, "{name}.bvh: {worst:.3} px at {at}");
    report.push(format!("{name}.bvh: {worst:.4} px"));
}

#[test]
fn consecutive_rotation_keys_are_never_more_than_120_degrees_apart() {
    let dir = tempfile::tempdir().unwrap();
    for name in ["front-flip", "back-flip", "mixed"] {
        for (ext, extra) in [
            (".glb", "--fps=30"),
            (".glb", "--fps=2"),
            (".gltf", "--cubic"),
        ] {
            let path = export(name, dir.path(), ext, &[extra]);
            let scene = Scene::read(&path);
            let mut turned = 0.0f32;
            for c in scene
                .channels
                .iter()
                .filter(|c| c.property == Property::Rotation)
            {
                let stride = if c.interpolation == Interpolation::CubicSpline {
                    3
                } else {
                    1
                };
                let offset = stride / 2;
                let keys: Vec<Quat> = (0..c.times.len())
                    .map(|k| Quat::from_vec4(c.values[stride * k + offset]))
                    .collect();
                for w in keys.windows(2) {
                    let angle = w[0].angle_between(w[1]).to_degrees();
                    // angle_between takes the short way; the keys must too
                    // (a positive dot product means slerp goes where we turn).
                    assert!(
                        w[0].dot(w[1]) > 0.0 && angle <= 120.0,
                        "{name}{ext} {extra}: keys {angle:.1}° apart on node {}",
                        scene.names[c.node]
                    );
                    turned += angle;
                }
            }
            // A flip's whole turn is in the keys, not lost between them.
            assert!(
                turned > 300.0,
                "{name}{ext}: only {turned:.0}° of turning in the keys"
            );
        }
    }
}

/// A BVH file as `bvh_anim` reads it.
struct Bvh {
    bvh: bvh_anim::Bvh,
    frames: usize,
    frame_time: f64,
}

impl Bvh {
    fn read(path: &Path) -> Bvh {
        let file = std::fs::File::open(path).unwrap();
        let bvh = bvh_anim::from_reader(std::io::BufReader::new(file))
            .unwrap_or_else(|e| panic!("{path:?}: {e}"));
        let frames = bvh.frames().len();
        let frame_time = bvh.frame_time().as_secs_f64();
        Bvh {
            bvh,
            frames,
            frame_time,
        }
    }

    /// Every joint's world position at frame k, cm (BVH: a joint's frame is
    /// its parent's, moved by its offset, then by its channels in order).
    fn positions(&self, k: usize) -> HashMap<String, Vec3> {
        use bvh_anim::ChannelType::*;
        let frame = self.bvh.frames().nth(k).expect("the frame");
        let mut world: Vec<Mat4> = Vec::new();
        let mut out = HashMap::new();
        for joint in self.bvh.joints() {
            let data = joint.data();
            let o = data.offset();
            let mut m = Mat4::from_translation(Vec3::new(o.x, o.y, o.z));
            for ch in data.channels() {
                let v = frame[ch];
                m *= match ch.channel_type() {
                    PositionX => Mat4::from_translation(Vec3::X * v),
                    PositionY => Mat4::from_translation(Vec3::Y * v),
                    PositionZ => Mat4::from_translation(Vec3::Z * v),
                    RotationX => Mat4::from_rotation_x(v.to_radians()),
                    RotationY => Mat4::from_rotation_y(v.to_radians()),
                    RotationZ => Mat4::from_rotation_z(v.to_radians()),
                };
            }
            let m = match data.parent_index() {
                Some(p) => world[p] * m,
                None => m,
            };
            world.push(m);
            out.insert(data.name().to_string(), m.w_axis.truncate());
        }
        out
    }
}

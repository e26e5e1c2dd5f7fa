//! BVH (`docs/commands.md`, BVH): the hierarchy of [`super::hierarchy`]
//! rooted at the pelvis (where the torso bone starts), offsets in cm, Y up;
//! the root's channels `Xposition Yposition Zposition Zrotation Xrotation
//! Yrotation`, every other joint's `Zrotation Xrotation Yrotation`, in
//! degrees. A planar joint turns only about Z, so X and Y are always 0 and
//! the Z angle is the clip's own unwrapped angle (a flip reads 360°, not
//! 0°). One frame per frame of the baked CSV, `Frame Time` = 1 / fps.
//!
//! Joints where no bone starts (head, wrists, toes) are `JOINT`s too, so a
//! reader finds every joint of `docs/skeleton.md` by name; each ends in an `End
//! Site` a tenth of its bone further on, for tools that draw leaf bones.

use super::ExportOptions;
use super::gltf::space_of;
use super::hierarchy::Hierarchy;
use doodle_character::{Bone, Joint};
use doodle_synth::{Animation, Sampler};
use std::fmt::Write;

/// The BVH text of `anim`.
pub fn write_bvh(anim: &Animation, options: &ExportOptions) -> String {
    let skeleton = &anim.character.skeleton;
    let hierarchy = Hierarchy::new(skeleton, space_of(anim));
    let mut out = String::from("HIERARCHY\n");
    joint(&mut out, &hierarchy, skeleton, Joint::Pelvis as usize, 0);

    let clip = &anim.clip;
    let last = (clip.duration as f64 * options.fps + 1e-9).floor() as usize;
    let _ = writeln!(out, "MOTION\nFrames: {}", last + 1);
    let _ = writeln!(out, "Frame Time: {:.6}", 1.0 / options.fps);
    let mut sampler = Sampler::new(clip);
    let order = depth_first(&hierarchy);
    for k in 0..=last {
        let pose = sampler.pose((k as f64 / options.fps) as f32);
        let root = hierarchy.root(&pose);
        let mut line = format!("{:.4} {:.4} {:.4}", root.x, root.y, root.z);
        for &i in &order {
            let z = hierarchy.angle(i, &pose).to_degrees();
            let _ = write!(line, " {z:.4} 0 0");
        }
        out.push_str(&line);
        out.push('\n');
    }
    out
}

/// The joints in the order their channels appear: depth first, as the
/// hierarchy is written.
fn depth_first(h: &Hierarchy) -> Vec<usize> {
    fn visit(h: &Hierarchy, i: usize, out: &mut Vec<usize>) {
        out.push(i);
        for c in h.children(i) {
            visit(h, c, out);
        }
    }
    let mut out = Vec::new();
    visit(h, Joint::Pelvis as usize, &mut out);
    out
}

fn joint(
    out: &mut String,
    h: &Hierarchy,
    skeleton: &doodle_character::Skeleton,
    i: usize,
    level: usize,
) {
    let pad = "  ".repeat(level);
    let node = &h.nodes[i];
    let name = node.joint.as_str();
    if node.parent.is_none() {
        let _ = writeln!(out, "{pad}ROOT {name}\n{pad}{{");
        let _ = writeln!(out, "{pad}  OFFSET 0.0000 0.0000 0.0000");
        let _ = writeln!(
            out,
            "{pad}  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation"
        );
    } else {
        let o = node.offset;
        let _ = writeln!(out, "{pad}JOINT {name}\n{pad}{{");
        let _ = writeln!(out, "{pad}  OFFSET {:.4} {:.4} {:.4}", o.x, o.y, o.z);
        let _ = writeln!(out, "{pad}  CHANNELS 3 Zrotation Xrotation Yrotation");
    }
    let mut children = h.children(i).peekable();
    if children.peek().is_none() {
        // A leaf: its End Site continues the bone that ends here.
        let bone = Bone::ALL.into_iter().find(|b| b.end() == node.joint);
        let tip = bone.map_or(glam::Vec3::Y, |b| {
            let d = h.nodes[b.end() as usize].rest - h.nodes[b.start() as usize].rest;
            let d = glam::Vec3::new(d.x, d.y, 0.0);
            let length = skeleton.length(b).max(1.0);
            d.normalize_or(glam::Vec3::Y) * (0.1 * length).max(1.0)
        });
        let _ = writeln!(
            out,
            "{pad}  End Site\n{pad}  {{\n{pad}    OFFSET {:.4} {:.4} {:.4}\n{pad}  }}",
            tip.x, tip.y, tip.z
        );
    }
    for c in children {
        joint(out, h, skeleton, c, level + 1);
    }
    let _ = writeln!(out, "{pad}}}");
}

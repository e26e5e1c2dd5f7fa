//! One case of the whole pipeline from arbitrary bytes: a bounded sketch is
//! made from them, saved and loaded back, read, synthesized and exported to
//! memory in every format. The fuzz target `fuzz/fuzz_targets/pipeline.rs`
//! and the soak test `tests/pipeline_soak.rs` both run [`run`]; a panic is
//! a bug.
//!
//! The bytes are bounded into a sketch whose case takes milliseconds: at
//! most 3 motion strokes of 300 samples, 25 ms apart at most, `speed` up to
//! 2, a clip of at most [`MAX_CASE_SECONDS`], 2 edits, and sometimes a
//! drawn character of 7 to 9 short random strokes (which mostly does not
//! read, and must be refused cleanly).

use doodle_export::{ExportOptions, bake, gltf, write_bvh, write_csv};
use doodle_sketch::{Direction, Edit, MotionKind, Sample, Sketch, Stroke, parse, write_ron};

/// The longest clip a case synthesizes and exports, in seconds.
pub const MAX_CASE_SECONDS: f64 = 15.0;

/// The bytes as a stream of numbers; zeros once they run out.
struct Bytes<'a>(&'a [u8]);

impl Bytes<'_> {
    fn u8(&mut self) -> u8 {
        match self.0.split_first() {
            Some((&b, rest)) => {
                self.0 = rest;
                b
            }
            None => 0,
        }
    }

    fn u16(&mut self) -> u16 {
        u16::from(self.u8()) << 8 | u16::from(self.u8())
    }

    /// A value in `lo..=hi`, in 256 steps.
    fn within(&mut self, lo: f32, hi: f32) -> f32 {
        lo + (hi - lo) * f32::from(self.u8()) / 255.0
    }
}

/// The bounded sketch `data` describes (it may break the format's rules;
/// [`run`] then checks that it is refused).
pub fn sketch_of(data: &[u8]) -> Sketch {
    let mut b = Bytes(data);
    let mut sketch = Sketch {
        speed: f64::from(b.within(0.05, 2.0)),
        ..Sketch::default()
    };
    let ground = sketch.ground;
    let mut t = 0.0f64;
    let stroke = |b: &mut Bytes, n: usize, x0: f32, y0: f32, t: &mut f64| {
        let (mut x, mut y) = (x0, y0);
        let points = (0..n)
            .map(|_| {
                x += b.within(-6.0, 12.0);
                y = (y + b.within(-14.0, 14.0)).clamp(ground - 300.0, ground + 20.0);
                *t += f64::from(b.u8() % 26) / 1000.0;
                Sample::new(x, y, *t)
            })
            .collect();
        *t += 0.3;
        Stroke::new(points)
    };
    if b.u8().is_multiple_of(4) {
        let links = 7 + usize::from(b.u8() % 3);
        for _ in 0..links {
            let (x, y) = (b.within(560.0, 720.0), b.within(420.0, 600.0));
            let n = 2 + usize::from(b.u8() % 12);
            sketch.character.push(stroke(&mut b, n, x, y, &mut t));
        }
    }
    let strokes = 1 + usize::from(b.u8() % 3);
    for _ in 0..strokes {
        let n = 1 + usize::from(b.u16() % 300);
        let x = b.within(0.0, 1200.0);
        let y = ground - b.within(-2.0, 40.0);
        sketch.motion.push(stroke(&mut b, n, x, y, &mut t));
    }
    for _ in 0..b.u8() % 3 {
        let motion = &sketch.motion[usize::from(b.u8()) % sketch.motion.len()];
        let at = motion.points[usize::from(b.u8()) % motion.points.len()].t;
        let some = |b: &mut Bytes| b.u8().is_multiple_of(2);
        let kind = MotionKind::ALL[usize::from(b.u8()) % MotionKind::ALL.len()];
        let direction =
            [Direction::Forward, Direction::Backward, Direction::InPlace][usize::from(b.u8() % 3)];
        sketch.edits.push(Edit {
            at,
            kind: some(&mut b).then_some(kind),
            direction: some(&mut b).then_some(direction),
            height: some(&mut b).then(|| b.within(0.0, 400.0)),
            distance: some(&mut b).then(|| b.within(0.0, 600.0)),
            duration: some(&mut b).then(|| f64::from(b.within(0.05, 3.0))),
        });
    }
    // The world (format version 2): none, or up to two surfaces (slopes,
    // steps, ledges) over the doodle's span, drawn after it.
    for _ in 0..b.u8() % 3 {
        let n = 2 + usize::from(b.u8() % 40);
        let (mut x, mut y) = (b.within(0.0, 900.0), ground - b.within(0.0, 200.0));
        let mut points = Vec::with_capacity(n);
        for _ in 0..n {
            x += b.within(-10.0, 40.0);
            y = (y + b.within(-30.0, 30.0)).clamp(ground - 300.0, ground);
            t += f64::from(b.u8() % 26) / 1000.0;
            points.push(Sample::new(x, y, t));
        }
        t += 0.3;
        sketch.terrain.push(Stroke::new(points));
    }
    sketch
}

/// Runs the case of `data` through the whole pipeline; panics on a bug.
pub fn run(data: &[u8]) {
    let sketch = sketch_of(data);
    let text = write_ron(&sketch);
    let loaded = parse(&text, "case.ron");
    if sketch.validate().is_err() {
        assert!(loaded.is_err(), "a sketch breaking a rule loaded");
        return;
    }
    let loaded = loaded.expect("a valid sketch loads");
    assert_eq!(loaded, sketch, "load(save(sketch)) is the sketch");
    let Ok(read) = doodle_synth::read(&loaded) else {
        return; // the character does not read: refused, as it should be
    };
    let seconds = read.clip_seconds();
    assert!(seconds.is_finite() && seconds >= 0.0, "clip of {seconds} s");
    if seconds > MAX_CASE_SECONDS {
        return;
    }
    let anim = read.synthesize();
    let clip = &anim.clip;
    assert!(clip.duration.is_finite() && clip.duration >= 0.0);
    let ron = clip.to_ron().expect("the clip writes as RON");
    assert!(
        doodle_curves::Clip::from_ron_str(&ron).is_ok(),
        "the clip reads back"
    );
    clip.to_json().expect("the clip writes as JSON");
    let csv = write_csv(&bake(clip, &anim.character.skeleton, 30.0));
    assert!(csv.starts_with("frame,time,joint,x,y\n"));
    for cubic in [false, true] {
        let options = ExportOptions { fps: 30.0, cubic };
        let doc = gltf::document_with_terrain(&anim, &loaded.terrain, &options)
            .expect("the glTF document builds");
        assert!(doc.to_glb().starts_with(b"glTF"));
        assert!(write_bvh(&anim, &options).starts_with("HIERARCHY\n"));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn no_bytes_and_some_bytes_make_sketches_that_run() {
        run(&[]);
        run(&[7; 64]);
        let bytes: Vec<u8> = (0..4000u32)
            .map(|i| (i.wrapping_mul(2_654_435_761) >> 13) as u8)
            .collect();
        run(&bytes);
        assert!(!sketch_of(&bytes).motion.is_empty());
    }
}

//! The plot in `docs/motion.md`: the sample walk's hip and knee angles
//! over one gait cycle (near leg, contact to contact), measured from the
//! exported joints as `doodle check` measures them, against the normative
//! sagittal band of adult walking (docs/motion.md gives the figures and
//! their sources).
//!
//!     cargo run --release --example gait_plot
//!
//! Writes docs/motion-gait.png: hip above, knee below, the band grey, the
//! walk's curve dark; one thin line every 10% of the cycle and every 20°.

use image::{Rgba, RgbaImage};
use motion_doodle::export::bake;
use motion_doodle::sketch::{MotionKind, Sketch};
use motion_doodle::synth::{self, measure::Gauge};

/// Normative sagittal angles, degrees, at 0, 10, ..., 100% of the cycle
/// (heel contact to heel contact): mean and half-width of the band, after
/// Winter (1991) and Perry & Burnfield (2010), digitised to 10% steps.
const HIP: [(f32, f32); 11] = [
    (30.0, 6.0),
    (27.0, 6.0),
    (20.0, 6.0),
    (10.0, 6.0),
    (2.0, 6.0),
    (-5.0, 6.0),
    (-10.0, 6.0),
    (0.0, 7.0),
    (20.0, 7.0),
    (30.0, 6.0),
    (30.0, 6.0),
];
const KNEE: [(f32, f32); 11] = [
    (5.0, 5.0),
    (17.0, 6.0),
    (15.0, 6.0),
    (8.0, 5.0),
    (5.0, 5.0),
    (10.0, 6.0),
    (38.0, 8.0),
    (60.0, 7.0),
    (50.0, 8.0),
    (20.0, 7.0),
    (5.0, 5.0),
];

const W: u32 = 720;
const PANEL: u32 = 300;
const PAD: u32 = 30;

struct Panel {
    top: u32,
    lo: f32,
    hi: f32,
}

impl Panel {
    fn y(&self, v: f32) -> i64 {
        let f = (v - self.lo) / (self.hi - self.lo);
        (self.top as f32 + PANEL as f32 * (1.0 - f)).round() as i64
    }
}

fn x(f: f32) -> i64 {
    (PAD as f32 + f * (W - 2 * PAD) as f32).round() as i64
}

fn put(img: &mut RgbaImage, x: i64, y: i64, c: Rgba<u8>) {
    if x >= 0 && y >= 0 && (x as u32) < img.width() && (y as u32) < img.height() {
        img.put_pixel(x as u32, y as u32, c);
    }
}

fn line(img: &mut RgbaImage, a: (i64, i64), b: (i64, i64), c: Rgba<u8>, thick: i64) {
    let n = (b.0 - a.0).abs().max((b.1 - a.1).abs()).max(1);
    for k in 0..=n {
        let px = a.0 + (b.0 - a.0) * k / n;
        let py = a.1 + (b.1 - a.1) * k / n;
        for dx in -thick / 2..=thick / 2 {
            for dy in -thick / 2..=thick / 2 {
                put(img, px + dx, py + dy, c);
            }
        }
    }
}

fn band_at(table: &[(f32, f32); 11], f: f32) -> (f32, f32) {
    let s = (f * 10.0).clamp(0.0, 10.0);
    let i = (s.floor() as usize).min(9);
    let w = s - i as f32;
    let (a, b) = (table[i], table[i + 1]);
    (a.0 + (b.0 - a.0) * w, a.1 + (b.1 - a.1) * w)
}

fn draw(img: &mut RgbaImage, p: &Panel, band: &[(f32, f32); 11], curve: &[(f32, f32)]) {
    let grid = Rgba([215, 215, 215, 255]);
    for k in 0..=10 {
        let gx = x(k as f32 / 10.0);
        line(img, (gx, p.y(p.hi)), (gx, p.y(p.lo)), grid, 1);
    }
    let mut v = (p.lo / 20.0).ceil() * 20.0;
    while v <= p.hi {
        let c = if v == 0.0 {
            Rgba([120, 120, 120, 255])
        } else {
            grid
        };
        line(img, (x(0.0), p.y(v)), (x(1.0), p.y(v)), c, 1);
        v += 20.0;
    }
    for px in x(0.0)..=x(1.0) {
        let f = (px - x(0.0)) as f32 / (x(1.0) - x(0.0)) as f32;
        let (m, h) = band_at(band, f);
        line(
            img,
            (px, p.y(m + h)),
            (px, p.y(m - h)),
            Rgba([190, 200, 215, 255]),
            1,
        );
    }
    for w in curve.windows(2) {
        line(
            img,
            (x(w[0].0), p.y(w[0].1)),
            (x(w[1].0), p.y(w[1].1)),
            Rgba([30, 30, 60, 255]),
            3,
        );
    }
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let sketch = Sketch::load(root.join("sketches/walk.ron"))?;
    let anim = synth::animate(&sketch)?;
    let baked = bake(&anim.clip, &anim.character.skeleton, 60.0);
    let gauge = Gauge::new(&anim.character.skeleton, anim.character.facing.sign());
    // One cycle of the near leg: from the end of the first step it lands
    // to the end of the next step it lands (two steps later).
    let walks: Vec<(f32, f32, f32)> = anim
        .reading
        .motions
        .iter()
        .filter(|m| m.kind == MotionKind::Walk)
        .map(|m| {
            let s = &anim.settings;
            (s.clip_time(m.t0), s.clip_time(m.t1), m.x1)
        })
        .collect();
    // The first step the near foot lands (its ankle at the doodle's x1).
    let lands_near = |i: usize| {
        let (_, end, x1) = walks[i];
        let k = ((end as f64 * 60.0).round() as usize).min(baked.frames.len() - 1);
        (baked.joint(k, motion_doodle::character::Joint::NearAnkle).x - x1).abs() < 1.0
    };
    let first = (0..walks.len()).find(|&i| lands_near(i)).ok_or("no walk")?;
    let (a, b) = (
        walks[first].1,
        walks.get(first + 2).ok_or("too few steps")?.1,
    );
    let mut hip = Vec::new();
    let mut knee = Vec::new();
    for (k, joints) in baked.frames.iter().enumerate() {
        let t = baked.time(k) as f32;
        if t + 1e-4 < a || t > b + 1e-4 {
            continue;
        }
        let f = (t - a) / (b - a);
        let m = gauge.angles(joints);
        hip.push((f, m.hip[0].to_degrees()));
        knee.push((f, m.knee[0].to_degrees()));
    }
    let mut img = RgbaImage::from_pixel(W, 2 * PANEL + 3 * PAD, Rgba([255, 255, 255, 255]));
    let hip_panel = Panel {
        top: PAD,
        lo: -30.0,
        hi: 80.0,
    };
    let knee_panel = Panel {
        top: 2 * PAD + PANEL,
        lo: -10.0,
        hi: 110.0,
    };
    draw(&mut img, &hip_panel, &HIP, &hip);
    draw(&mut img, &knee_panel, &KNEE, &knee);
    let out = root.join("docs/motion-gait.png");
    img.save(&out)?;
    println!("{}: {} frames of one cycle", out.display(), hip.len());
    for ((f, h), (_, k)) in hip.iter().zip(&knee).step_by(6) {
        println!("  {:>4.0}%  hip {h:>6.1}°  knee {k:>6.1}°", f * 100.0);
    }
    Ok(())
}

//! The synthesizer's bar over terrain (issue 17), measured as the issue
//! measures it: held-out terrain scenes (ramps, stairs, platforms; the
//! built-in character; a clean hand, `testkit::scene::sample`), read and
//! synthesized by the whole pipeline, the frames at 60 fps as `doodle
//! export --fps 60` writes them:
//!
//! - no toe or ankle more than 1 px below the surface it stands over, in
//!   any frame;
//! - ≥ 95% of landings within 0.05 H of the drawn x and of the drawn
//!   landing surface's height;
//! - the joint limits hold (`doodle check`'s count of frames outside).
//!
//! The figures are printed; seeds from `hands::HELD_OUT` on, never looked
//! at while tuning.

use doodle_testkit::hands::HELD_OUT;
use doodle_testkit::scene::{self, Layout};
use motion_doodle::character::Joint;
use motion_doodle::sketch::terrain::UNDER_TOLERANCE;
use motion_doodle::sketch::{Direction, MotionKind};
use motion_doodle::synth::check;
use motion_doodle::synth::limits::Limits;
use motion_doodle::synth::{Sampler, animate};

/// Scenes per layout.
const SCENES: u64 = 100;

/// The most frames outside a joint limit over the scenes: what is measured
/// now (106 of 48,994, in 18 of the 300 scenes, most where a misread
/// gesture, a stomp in place between stomps down stairs, leaves a trailing
/// ankle dorsiflexed), a ratchet until they are none. (It was 104 of
/// 48,939 in 21 scenes before the scenes changed under it: one in four
/// drawn backward, and the reader's and synthesizer's changes since.)
const OUTSIDE_RATCHET: usize = 106;

/// The bar (issue 17).
const PENETRATION: f32 = 1.0;
const LANDING: f32 = 0.05;
const LANDED: f64 = 0.95;

const FEET: [(Joint, Joint); 2] = [
    (Joint::NearAnkle, Joint::NearToe),
    (Joint::FarAnkle, Joint::FarToe),
];

#[derive(Default)]
struct Figures {
    scenes: usize,
    frames: usize,
    /// The deepest toe or ankle below its surface, px, and where.
    deepest: (f32, String),
    landings: usize,
    landed: usize,
    misses: Vec<String>,
    /// Frames with a joint outside its limit, and scenes with any.
    outside: usize,
    outside_scenes: Vec<String>,
}

fn measure(layout: Layout, seed: u64, f: &mut Figures) {
    let sketch = scene::sample(layout, seed).sketch();
    let anim = animate(&sketch).expect("the built-in character reads");
    let h = anim.character.height;
    let surface = &anim.surface;
    let under = |p: glam::Vec2| surface.y_under(p, UNDER_TOLERANCE * h);
    let name = format!("{} seed {seed}", layout.name());
    f.scenes += 1;
    // Every frame at 60 fps.
    let mut sampler = Sampler::new(&anim.clip);
    let last = (anim.clip.duration as f64 * check::FPS + 1e-9).floor() as usize;
    let joints_at = |sampler: &mut Sampler, t: f32| {
        anim.character
            .skeleton
            .forward(&sampler.pose(t))
            .joints
            .to_vec()
    };
    for k in 0..=last {
        let t = (k as f64 / check::FPS) as f32;
        let joints = joints_at(&mut sampler, t);
        f.frames += 1;
        for (a, toe) in FEET {
            for j in [a, toe] {
                let p = joints[j as usize];
                let below = p.y - under(p);
                if below > f.deepest.0 {
                    f.deepest = (below, format!("{name}: {j} at {t:.3} s"));
                }
            }
        }
    }
    // Each landing: the landing foot at the doodle's x1 and, over terrain,
    // on the surface there, at the doodle's y1.
    for (i, m) in anim.reading.motions.iter().enumerate() {
        if m.direction == Direction::InPlace || m.kind == MotionKind::Pause {
            continue;
        }
        let joints = joints_at(&mut sampler, anim.settings.clip_time(m.t1));
        let off = FEET
            .map(|(a, toe)| {
                let (ankle, toe) = (joints[a as usize], joints[toe as usize]);
                let x = (ankle.x - m.x1).abs();
                // The toe on the surface under it, or on the edge of the
                // surface under the ankle (terrain.md: "on a step edge,
                // the toe takes the edge"); that surface at y1.
                let y = m.y1.map_or(0.0, |y1| {
                    let surface = under(glam::Vec2::new(ankle.x, toe.y));
                    let on = (toe.y - under(toe)).abs().min((toe.y - surface).abs());
                    (surface - y1).abs().max(on)
                });
                x.max(y)
            })
            .into_iter()
            .fold(f32::INFINITY, f32::min);
        f.landings += 1;
        if off <= LANDING * h {
            f.landed += 1;
        } else {
            f.misses.push(format!(
                "{name}: motion {} ({}) lands {:.3} H off",
                i + 1,
                m.kind,
                off / h
            ));
        }
    }
    let report = check::check(&anim, Limits::builtin());
    f.outside += report.outside;
    if report.outside > 0 {
        let worst = report
            .worst
            .map(|w| format!("{} {:.1}° at {:.3} s", w.joint, w.angle, w.time))
            .unwrap_or_default();
        f.outside_scenes
            .push(format!("{name}: {} frames, worst {worst}", report.outside));
    }
}

#[test]
fn terrain_scenes_synthesize_within_the_bar() {
    let mut all = Figures::default();
    for layout in Layout::ALL {
        let mut f = Figures::default();
        for seed in HELD_OUT..HELD_OUT + SCENES {
            measure(layout, seed, &mut f);
        }
        println!(
            "{}: {} scenes, {} frames; deepest below a surface {:.2} px ({}); \
             landings {}/{} ({:.1}%); {} frames outside a joint limit",
            layout.name(),
            f.scenes,
            f.frames,
            f.deepest.0.max(0.0),
            f.deepest.1,
            f.landed,
            f.landings,
            100.0 * f.landed as f64 / f.landings.max(1) as f64,
            f.outside,
        );
        for m in f.misses.iter().take(5) {
            println!("  {m}");
        }
        for o in f.outside_scenes.iter().take(5) {
            println!("  {o}");
        }
        all.scenes += f.scenes;
        all.frames += f.frames;
        if f.deepest.0 > all.deepest.0 {
            all.deepest = f.deepest.clone();
        }
        all.landings += f.landings;
        all.landed += f.landed;
        all.outside += f.outside;
        all.outside_scenes.extend(f.outside_scenes);
    }
    let landed = all.landed as f64 / all.landings.max(1) as f64;
    println!(
        "all: {} scenes, {} frames, deepest {:.2} px, landings {:.1}%, \
         {} frames in {} scenes outside a joint limit",
        all.scenes,
        all.frames,
        all.deepest.0.max(0.0),
        100.0 * landed,
        all.outside,
        all.outside_scenes.len()
    );
    assert!(
        all.deepest.0 <= PENETRATION,
        "{:.2} px below a surface: {}",
        all.deepest.0,
        all.deepest.1
    );
    assert!(landed >= LANDED, "landings {:.1}%", 100.0 * landed);
    assert!(
        all.outside <= OUTSIDE_RATCHET,
        "{} frames outside a joint limit: {:?}",
        all.outside,
        all.outside_scenes
    );
}

#[test]
fn over_terrain_the_live_pipeline_is_the_file_reading() {
    // The window's pipeline appends each motion as it becomes final; a
    // file's is synthesized at once: over terrain too, the same clip (the
    // start on the surface under the first sample, each take-off from its
    // stance foot).
    for layout in Layout::ALL {
        for seed in HELD_OUT..HELD_OUT + 5 {
            let sketch = scene::sample(layout, seed).sketch();
            let live = animate(&sketch).expect("reads").clip;
            let file = motion_doodle::synth::read(&sketch)
                .expect("reads")
                .synthesize()
                .clip;
            assert_eq!(
                format!("{live:?}"),
                format!("{file:?}"),
                "{} seed {seed}",
                layout.name()
            );
        }
    }
}

#[test]
fn the_terrain_samples_keep_their_feet_landings_and_joint_limits() {
    // `sketches/`' terrain scenes through `doodle check`'s measure: no
    // joint outside its limit, no foot through a surface, every landing
    // at x1 and on its surface. (Their key-to-key steps are the
    // synthesizer's on level ground for the same motions: docs/motion.md,
    // "On terrain".)
    for name in ["ramp", "stairs", "platform", "fall"] {
        let path = format!("{}/sketches/{name}.ron", env!("CARGO_MANIFEST_DIR"));
        let text = std::fs::read_to_string(&path).expect("the sample exists");
        let sketch = motion_doodle::sketch::parse(&text, &path).expect("the sample loads");
        let anim = animate(&sketch).expect("reads");
        let report = check::check(&anim, Limits::builtin());
        assert_eq!(report.outside, 0, "{name}: {:?}", report.worst);
        for figure in [
            "ground penetration",
            "foot skate",
            "landing off x1",
            "landing off its surface",
        ] {
            let f = report
                .figures
                .iter()
                .find(|f| f.name == figure)
                .expect("a terrain figure");
            println!("{name}: {figure} {:.3} {}", f.value, f.unit);
            assert!(f.ok, "{name}: {f:?}");
        }
    }
}

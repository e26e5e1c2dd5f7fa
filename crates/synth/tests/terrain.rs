//! The synthesizer over terrain (`docs/terrain.md`, "Synthesizing over
//! terrain"; issue 17, part 4), on scenes built here with motions built by
//! hand as the reader gives them (kind, x0/x1, y0/y1, apex, timing): a
//! walk up a 20° ramp, a hop and a jump up onto a platform 0.4 H high, a
//! fall off a platform's edge. What a user sees is measured on frames at
//! 60 fps, as `doodle export --fps 60` writes them: no toe or ankle more
//! than 1 px below the surface it stands over, planted toes on it,
//! landings within 0.05 H of the drawn x at the landing surface's height,
//! a fall's pelvis on its parabola, and the joint limits (`doodle check`).

use doodle_character::{Character, Joint};
use doodle_curves::Clip;
use doodle_segment::{Motion, Reading};
use doodle_sketch::terrain::UNDER_TOLERANCE;
use doodle_sketch::{Direction, MotionKind, Sample, Stroke, Surface};
use doodle_synth::check::{self, Report};
use doodle_synth::limits::Limits;
use doodle_synth::{Animation, Sampler, Settings, synthesize_over};
use glam::Vec2;

const GROUND: f32 = 600.0;
const FPS: f64 = 60.0;

/// What the bar allows below a surface, px (issue 17).
const PENETRATION: f32 = 1.0;
/// Landings off the drawn x and the landing surface, in H (issue 17).
const LANDING: f32 = 0.05;

fn stroke(pts: &[(f32, f32)]) -> Stroke {
    Stroke::new(
        pts.iter()
            .enumerate()
            .map(|(i, &(x, y))| Sample::new(x, y, i as f64 * 0.1))
            .collect(),
    )
}

/// A motion as the reader gives it, the pen's progress easing in and out
/// (a hand slows where it touches down and takes off).
#[allow(clippy::too_many_arguments)]
fn motion(
    kind: MotionKind,
    (t0, t1): (f64, f64),
    (x0, x1): (f32, f32),
    (y0, y1): (f32, f32),
    height: f32,
) -> Motion {
    let distance = (x1 - x0).abs();
    let progress = (0..=20)
        .map(|k| {
            let w = k as f64 / 20.0;
            let eased = w * w * (3.0 - 2.0 * w);
            (t0 + (t1 - t0) * w, distance.max(1.0) * eased as f32)
        })
        .collect();
    Motion {
        kind,
        direction: Direction::Forward,
        t0,
        t1,
        x0,
        x1,
        distance,
        y0: Some(y0),
        y1: Some(y1),
        height,
        loops: 0,
        edited: false,
        apex: (0.5 * (t0 + t1), 0.5 * (x0 + x1)),
        loop_centre: None,
        dip: 0.0,
        progress,
    }
}

struct Scene {
    character: Character,
    surface: Surface,
    motions: Vec<Motion>,
    clip: Clip,
    settings: Settings,
}

impl Scene {
    fn new(terrain: &[Stroke], start: Vec2, motions: Vec<Motion>) -> Scene {
        let character = Character::builtin();
        let surface = Surface::new(terrain, GROUND);
        let settings = Settings {
            ground: GROUND,
            origin: 0.0,
            start_x: start.x,
            speed: 1.0,
            rate: 60.0,
        };
        let clip = synthesize_over(&character, settings, &surface, Some(start.y), &motions).clip();
        Scene {
            character,
            surface,
            motions,
            clip,
            settings,
        }
    }

    fn h(&self) -> f32 {
        self.character.height
    }

    /// Each frame at 60 fps: its time and joints.
    fn frames(&self) -> Vec<(f32, Vec<Vec2>)> {
        let mut sampler = Sampler::new(&self.clip);
        let last = (self.clip.duration as f64 * FPS + 1e-9).floor() as usize;
        (0..=last)
            .map(|k| {
                let t = (k as f64 / FPS) as f32;
                let posed = self.character.skeleton.forward(&sampler.pose(t));
                (t, posed.joints.to_vec())
            })
            .collect()
    }

    /// The surface under a point (terrain.md: within 0.1 H).
    fn under(&self, p: Vec2) -> f32 {
        self.surface.y_under(p, UNDER_TOLERANCE * self.h())
    }

    /// The deepest any toe or ankle goes below the surface it stands over,
    /// px, and when.
    fn deepest(&self) -> (f32, f32) {
        let mut worst = (f32::MIN, 0.0);
        for (t, joints) in self.frames() {
            for j in FOOT {
                let p = joints[j as usize];
                let below = p.y - self.under(p);
                if below > worst.0 {
                    worst = (below, t);
                }
            }
        }
        worst
    }

    fn check(&self) -> Report {
        let anim = Animation {
            character: self.character.clone(),
            reading: Reading {
                motions: self.motions.clone(),
                tokens: Vec::new(),
                tentative: None,
            },
            orphans: Vec::new(),
            settings: self.settings,
            surface: self.surface.clone(),
            clip: self.clip.clone(),
        };
        check::check(&anim, Limits::builtin())
    }

    /// The joints at the end of motion `i`.
    fn at_end(&self, i: usize) -> Vec<Vec2> {
        let t = self.motions[i].t1 as f32;
        let mut sampler = Sampler::new(&self.clip);
        self.character
            .skeleton
            .forward(&sampler.pose(t))
            .joints
            .to_vec()
    }
}

const FOOT: [Joint; 4] = [
    Joint::NearAnkle,
    Joint::NearToe,
    Joint::FarAnkle,
    Joint::FarToe,
];

fn print_report(name: &str, r: &Report) {
    println!(
        "{name}: {} frames, {} outside a joint limit",
        r.frames, r.outside
    );
    if let Some(w) = &r.worst {
        println!(
            "  worst joint: {} {:.1}° (limit {:.1}°) at {:.3} s",
            w.joint, w.angle, w.limit, w.time
        );
    }
    for f in &r.figures {
        println!(
            "  {}: {:.3} {} (limit {}) {} {}",
            f.name,
            f.value,
            f.unit,
            f.limit,
            if f.ok { "ok" } else { "OVER" },
            f.at
        );
    }
}

/// A floor, then a ramp climbing at `deg` from x = 300 on.
fn ramp(deg: f32) -> Stroke {
    let rise = 900.0 * deg.to_radians().tan();
    stroke(&[(0.0, GROUND), (300.0, GROUND), (1200.0, GROUND - rise)])
}

/// Steps of `step` px from x = `from`, each over the surface under it.
fn walk(surface: &Surface, from: f32, step: f32, n: usize, duration: f64) -> Vec<Motion> {
    let y = |x: f32| surface.highest(x);
    (0..n)
        .map(|i| {
            let (x0, x1) = (from + step * i as f32, from + step * (i + 1) as f32);
            let t0 = 0.2 + duration * i as f64;
            motion(
                MotionKind::Walk,
                (t0, t0 + duration),
                (x0, x1),
                (y(x0), y(x1)),
                0.2 * step,
            )
        })
        .collect()
}

fn ramp_scene() -> Scene {
    let terrain = [ramp(20.0)];
    let surface = Surface::new(&terrain, GROUND);
    let h = Character::builtin().height;
    let motions = walk(&surface, 200.0, 0.5 * h, 12, 0.5);
    Scene::new(&terrain, Vec2::new(200.0, GROUND), motions)
}

#[test]
fn a_walk_up_a_20_degree_ramp_keeps_its_feet_on_the_ramp() {
    let scene = ramp_scene();
    let h = scene.h();
    // The walk climbs: its last steps are well up the ramp.
    let end = scene.motions.last().unwrap();
    assert!(end.y1.unwrap() < GROUND - 0.5 * h, "{:?}", end.y1);
    let frames = scene.frames();
    let (below, at) = scene.deepest();
    println!("ramp 20°: deepest toe/ankle below the surface {below:.2} px at {at:.3} s");
    assert!(below <= PENETRATION, "{below} px below at {at} s");
    // A planted toe (still from one frame to the next) is on the ramp, not
    // hovering over it.
    let mut planted = 0;
    let mut worst: f32 = 0.0;
    for w in frames.windows(2) {
        for toe in [Joint::NearToe, Joint::FarToe] {
            let (a, b) = (w[0].1[toe as usize], w[1].1[toe as usize]);
            if a.distance(b) < 0.05 && a.x > 320.0 {
                planted += 1;
                worst = worst.max((a.y - scene.under(a)).abs());
            }
        }
    }
    println!("ramp 20°: {planted} planted toe-frames on the ramp, worst {worst:.2} px off it");
    assert!(planted > 60, "{planted}");
    assert!(
        worst <= PENETRATION,
        "a planted toe {worst} px off the ramp"
    );
    // Each step lands where it was drawn.
    for (i, m) in scene.motions.iter().enumerate() {
        let joints = scene.at_end(i);
        let off = [Joint::NearAnkle, Joint::FarAnkle]
            .map(|j| (joints[j as usize].x - m.x1).abs())
            .into_iter()
            .fold(f32::INFINITY, f32::min);
        assert!(off <= LANDING * h, "step {i} lands {off} px off x1");
    }
    let report = scene.check();
    print_report("ramp 20°", &report);
    let pen = report
        .figures
        .iter()
        .find(|f| f.name == "ground penetration")
        .unwrap();
    assert!(pen.ok, "{pen:?}");
    assert_eq!(report.outside, 0, "joint limits: {:?}", report.worst);
}

/// A floor with a platform 0.4 H up from x = 500 to x = 900.
fn platform(h: f32) -> (Stroke, f32) {
    let top = GROUND - 0.4 * h;
    (stroke(&[(500.0, top), (900.0, top)]), top)
}

fn up_scene(kind: MotionKind) -> Scene {
    let h = Character::builtin().height;
    let (p, top) = platform(h);
    let x0 = 500.0 - 0.5 * h;
    let x1 = 500.0 + 0.6 * h;
    let motions = vec![motion(kind, (0.2, 0.95), (x0, x1), (GROUND, top), 0.25 * h)];
    Scene::new(&[p], Vec2::new(x0, GROUND), motions)
}

fn lands_on_the_platform(kind: MotionKind, both: bool) {
    let scene = up_scene(kind);
    let h = scene.h();
    let (_, top) = platform(h);
    let m = &scene.motions[0];
    let joints = scene.at_end(0);
    let feet: Vec<(Vec2, Vec2)> = [
        (Joint::NearAnkle, Joint::NearToe),
        (Joint::FarAnkle, Joint::FarToe),
    ]
    .map(|(a, t)| (joints[a as usize], joints[t as usize]))
    .into_iter()
    .collect();
    // The landing foot (or both, for a jump) at x1 and on the platform.
    let off_x: Vec<f32> = feet.iter().map(|f| (f.0.x - m.x1).abs()).collect();
    let off_y: Vec<f32> = feet.iter().map(|f| (f.1.y - top).abs()).collect();
    println!("{kind} up 0.4 H: ankles off x1 {off_x:?} px, toes off the platform {off_y:?} px");
    let (x_err, y_err) = if both {
        (off_x[0].max(off_x[1]), off_y[0].max(off_y[1]))
    } else {
        let i = if off_x[0] <= off_x[1] { 0 } else { 1 };
        (off_x[i], off_y[i])
    };
    assert!(x_err <= LANDING * h, "lands {x_err} px off x1");
    assert!(y_err <= LANDING * h, "lands {y_err} px off the platform");
    assert!(
        y_err <= PENETRATION,
        "a landing toe {y_err} px off the platform"
    );
    let (below, at) = scene.deepest();
    println!("{kind} up 0.4 H: deepest toe/ankle below its surface {below:.2} px at {at:.3} s");
    assert!(below <= PENETRATION, "{below} px below at {at} s");
    let report = scene.check();
    print_report(&format!("{kind} up 0.4 H"), &report);
    for name in [
        "landing off x1",
        "landing off its surface",
        "ground penetration",
    ] {
        let f = report.figures.iter().find(|f| f.name == name).unwrap();
        assert!(f.ok, "{f:?}");
    }
    assert_eq!(report.outside, 0, "joint limits: {:?}", report.worst);
}

#[test]
fn a_hop_up_onto_a_platform_lands_on_it_where_drawn() {
    lands_on_the_platform(MotionKind::Hop, false);
}

#[test]
fn a_jump_up_onto_a_platform_lands_on_it_where_drawn() {
    lands_on_the_platform(MotionKind::Jump, true);
}

#[test]
fn a_flight_between_heights_is_ballistic_through_the_drawn_apex() {
    // terrain.md: with the apex h1 above take-off and h2 above landing,
    // one parabola: the pelvis rises h1 and comes down h2 onto the
    // platform, its apex at the drawn height above the higher end.
    let scene = up_scene(MotionKind::Jump);
    let h = scene.h();
    let (_, top) = platform(h);
    let frames = scene.frames();
    let start = frames[0].1[Joint::Pelvis as usize].y;
    let stand = GROUND - start;
    let apex = frames
        .iter()
        .map(|f| f.1[Joint::Pelvis as usize].y)
        .fold(f32::INFINITY, f32::min);
    let want = top - 0.25 * h - stand;
    println!(
        "jump up 0.4 H: pelvis apex {apex:.1}, drawn {want:.1} ({:.3} H off)",
        (apex - want).abs() / h
    );
    assert!(
        (apex - want).abs() <= 0.1 * 0.25 * h,
        "apex {apex} for {want}"
    );
    let report = scene.check();
    let para = report
        .figures
        .iter()
        .find(|f| f.name == "centre of mass off its parabola")
        .unwrap();
    assert!(para.ok, "{para:?}");
}

/// A platform 0.6 H up from x = 200 to x = 600, the floor beyond.
fn fall_scene() -> Scene {
    let h = Character::builtin().height;
    let top = GROUND - 0.6 * h;
    let p = stroke(&[(200.0, top), (600.0, top)]);
    let x0 = 600.0 - 0.3 * h;
    let x1 = 600.0 + 0.6 * h;
    let motions = vec![motion(
        MotionKind::Fall,
        (0.2, 1.0),
        (x0, x1),
        (top, GROUND),
        0.0,
    )];
    Scene::new(&[p], Vec2::new(x0, top), motions)
}

#[test]
fn a_fall_off_an_edge_drops_on_its_parabola_and_lands_on_the_floor() {
    let scene = fall_scene();
    let h = scene.h();
    let m = &scene.motions[0];
    // It starts standing on the platform (terrain.md: "Start").
    let frames = scene.frames();
    let toe0 = frames[0].1[Joint::NearToe as usize];
    assert!((toe0.y - m.y0.unwrap()).abs() <= PENETRATION, "{toe0}");
    // It lands on the floor at x1.
    let joints = scene.at_end(0);
    for (a, t) in [
        (Joint::NearAnkle, Joint::NearToe),
        (Joint::FarAnkle, Joint::FarToe),
    ] {
        let (ankle, toe) = (joints[a as usize], joints[t as usize]);
        println!(
            "fall: {a} {:.1} px off x1, {t} {:.2} px off the floor",
            (ankle.x - m.x1).abs(),
            (toe.y - GROUND).abs()
        );
        assert!((ankle.x - m.x1).abs() <= LANDING * h, "{ankle}");
        assert!((toe.y - GROUND).abs() <= PENETRATION, "{toe}");
    }
    let (below, at) = scene.deepest();
    println!("fall: deepest toe/ankle below its surface {below:.2} px at {at:.3} s");
    assert!(below <= PENETRATION, "{below} px below at {at} s");
    // In the air (every foot joint clear of the surface under it, and
    // below the take-off's standing height), the pelvis drops on one
    // parabola: fitted y = c + b t + a t², within 1 px, and its g (2a) is
    // 2Δ/T² for the drop Δ from the parabola's vertex (where it leaves the
    // edge) to the landing, T the time between (terrain.md).
    let y_stand = frames[0].1[Joint::Pelvis as usize].y;
    let air: Vec<(f64, f64)> = frames
        .iter()
        .filter(|(_, j)| {
            FOOT.iter()
                .all(|&f| j[f as usize].y < scene.under(j[f as usize]) - 1.0)
        })
        .map(|(t, j)| (*t as f64, j[Joint::Pelvis as usize].y as f64))
        .filter(|&(_, y)| y > y_stand as f64 + 2.0)
        .collect();
    assert!(air.len() >= 6, "{} frames in the air", air.len());
    let [c, b, a] = quadratic(&air);
    let residual = air
        .iter()
        .map(|&(t, y)| (c + b * t + a * t * t - y).abs())
        .fold(0.0, f64::max);
    let g = 2.0 * a;
    let te = -b / (2.0 * a);
    let y_edge = c + b * te + a * te * te;
    // The landing: where the pelvis stands over the floor.
    let stand_height = m.y0.unwrap() - y_stand;
    let y_land = (GROUND - stand_height) as f64;
    let tl = te + ((y_land - y_edge) / a).sqrt();
    let want = 2.0 * (y_land - y_edge) / ((tl - te) * (tl - te));
    println!(
        "fall: {} air frames, parabola residual {residual:.3} px, g {g:.0} px/s² \
         (2Δ/T² {want:.0}), leaves the edge at {te:.3} s",
        air.len()
    );
    assert!(residual <= 1.0, "{residual} px off the parabola");
    assert!(
        g > 0.0 && (g - want).abs() <= 0.05 * want,
        "g {g} for {want}"
    );
    let report = scene.check();
    print_report("fall", &report);
    for name in [
        "landing off x1",
        "landing off its surface",
        "ground penetration",
    ] {
        let f = report.figures.iter().find(|f| f.name == name).unwrap();
        assert!(f.ok, "{f:?}");
    }
    assert_eq!(report.outside, 0, "joint limits: {:?}", report.worst);
}

/// Least-squares y = c + b t + a t²: [c, b, a].
#[allow(clippy::needless_range_loop)]
fn quadratic(pts: &[(f64, f64)]) -> [f64; 3] {
    let mut m = [[0.0f64; 4]; 3];
    for &(t, y) in pts {
        let p = [1.0, t, t * t];
        for r in 0..3 {
            for k in 0..3 {
                m[r][k] += p[r] * p[k];
            }
            m[r][3] += p[r] * y;
        }
    }
    for c in 0..3 {
        let piv = (c..3)
            .max_by(|&i, &j| m[i][c].abs().total_cmp(&m[j][c].abs()))
            .unwrap();
        m.swap(c, piv);
        for r in 0..3 {
            if r != c {
                let f = m[r][c] / m[c][c];
                for k in c..4 {
                    m[r][k] -= f * m[c][k];
                }
            }
        }
    }
    [m[0][3] / m[0][0], m[1][3] / m[1][1], m[2][3] / m[2][2]]
}

#[test]
fn without_terrain_the_synthesizer_is_the_flat_one() {
    // The ABSOLUTE rule's unit form: over an empty terrain, `over` is
    // `new`, key for key.
    let character = Character::builtin();
    let settings = Settings {
        ground: GROUND,
        origin: 0.0,
        start_x: 200.0,
        speed: 1.0,
        rate: 60.0,
    };
    let mut m = motion(
        MotionKind::Walk,
        (0.1, 0.6),
        (200.0, 280.0),
        (GROUND, GROUND),
        20.0,
    );
    m.y0 = None;
    m.y1 = None;
    let flat = Surface::flat(GROUND);
    let a = synthesize_over(&character, settings, &flat, Some(123.0), &[m.clone()]).clip();
    let b = doodle_synth::synthesize(&character, settings, &[m]).clip();
    assert_eq!(format!("{a:?}"), format!("{b:?}"));
}

/// Stairs of `n` risers of `rise` px and treads of `tread` px from x = 300.
fn stairs(n: usize, rise: f32, tread: f32) -> Stroke {
    let mut pts = vec![(0.0, GROUND), (300.0, GROUND)];
    for i in 0..n {
        let (x, y) = (300.0 + tread * i as f32, GROUND - rise * i as f32);
        pts.push((x, y - rise));
        pts.push((x + tread, y - rise));
    }
    pts.push((1400.0, GROUND - rise * n as f32));
    stroke(&pts)
}

/// Walks over `terrain` from x = `from` by `n` steps of `step` H, and what
/// it measures: the deepest toe or ankle below its surface, px, and the
/// check's report.
fn walk_over(name: &str, terrain: &[Stroke], from: f32, step: f32, n: usize) -> (f32, Report) {
    let surface = Surface::new(terrain, GROUND);
    let h = Character::builtin().height;
    let motions = walk(&surface, from, step * h, n, 0.5);
    let start = Vec2::new(from, surface.highest(from));
    let scene = Scene::new(terrain, start, motions);
    let (below, at) = scene.deepest();
    println!("{name}: deepest toe/ankle below its surface {below:.2} px at {at:.3} s");
    let report = scene.check();
    print_report(name, &report);
    (below, report)
}

#[test]
fn a_walk_down_a_20_degree_ramp_keeps_its_feet_on_the_ramp() {
    // From the top of the ramp down to the floor: the built-in character
    // faces right, so the ramp climbs to the left here.
    let rise = 900.0 * 20f32.to_radians().tan();
    let terrain = [stroke(&[
        (100.0, GROUND - rise),
        (1000.0, GROUND),
        (1400.0, GROUND),
    ])];
    let (below, report) = walk_over("ramp 20° down", &terrain, 150.0, 0.5, 12);
    assert!(below <= PENETRATION, "{below} px below");
    assert_eq!(report.outside, 0, "joint limits: {:?}", report.worst);
    let skate = report
        .figures
        .iter()
        .find(|f| f.name == "foot skate")
        .unwrap();
    assert!(skate.ok, "{skate:?}");
}

#[test]
fn a_walk_up_and_down_stairs_keeps_its_feet_on_the_treads() {
    let h = Character::builtin().height;
    // Risers of 0.15 H (walked as on level ground, terrain.md), treads of
    // 0.5 H: a step a tread.
    let up = [stairs(4, 0.15 * h, 0.5 * h)];
    let (below, report) = walk_over("stairs up", &up, 300.0 - 0.5 * h, 0.5, 6);
    assert!(below <= PENETRATION, "{below} px below, going up");
    assert_eq!(report.outside, 0, "joint limits up: {:?}", report.worst);
    // Down: the same stairs mirrored.
    let mirrored: Vec<(f32, f32)> = up[0]
        .points
        .iter()
        .map(|p| (1400.0 - p.x, p.y))
        .rev()
        .collect();
    let down = [stroke(&mirrored)];
    let top = 1400.0 - 300.0 - 4.0 * 0.5 * h;
    let (below, report) = walk_over("stairs down", &down, top - 0.25 * h, 0.5, 6);
    assert!(below <= PENETRATION, "{below} px below, going down");
    assert_eq!(report.outside, 0, "joint limits down: {:?}", report.worst);
}

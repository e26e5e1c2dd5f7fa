use glam::Vec2;
use motion_doodle::segment::read_strokes;
use motion_doodle::sketch::Facing;
use motion_doodle::testkit::doodle::{self, Variety};
use motion_doodle::testkit::Rng;

fn main() {
    let seeds: Vec<u64> = std::env::args().skip(1).map(|a| a.parse().unwrap()).collect();
    for seed in seeds {
        let mut rng = Rng::new(seed);
        let facing = if rng.chance(0.5) { Facing::Right } else { Facing::Left };
        let n = 1 + rng.below(8);
        let seq = doodle::random_sequence(n, &mut rng);
        let variety = Variety { lift_chance: 0.05, ..Variety::default() };
        let spec = doodle::spec_for(&seq, facing, Vec2::new(2000.0, 600.0), 1.0, &variety, &mut rng);
        let drawn = doodle::draw(&spec, &mut rng);
        let r = read_strokes(&drawn.strokes, spec.h, facing, 600.0);
        println!("seed {seed} H {:.0} facing {facing} strokes {}", spec.h, drawn.strokes.len());
        for g in &drawn.truth { println!("  T {}/{} x{:.0}->{:.0} h{:.0} t{:.2}-{:.2}", g.kind, g.direction, g.x0, g.x1, g.height, g.t0, g.t1); }
        for m in &r.motions { println!("  R {}/{} x{:.0}->{:.0} h{:.0} t{:.2}-{:.2}", m.kind, m.direction, m.x0, m.x1, m.height, m.t0, m.t1); }
        if let Some(dir) = std::env::var_os("DUMP") {
            let mut s = motion_doodle::sketch::Sketch::default();
            s.motion = drawn.strokes.clone();
            s.canvas.width = 4000.0;
            s.save(std::path::Path::new(&dir).join(format!("seed{seed}.ron"))).unwrap();
        }
    }
}

use motion_doodle::segment::read_sketch;
use motion_doodle::sketch::Facing;
use motion_doodle::testkit::samples;

fn main() {
    for s in samples::doodle_samples() {
        let facing = if s.name.contains("left") { Facing::Left } else { Facing::Right };
        let r = read_sketch(&s.sketch, 160.0, facing);
        println!("== {}", s.name);
        let truth: Vec<String> = s.doodle.truth.iter().map(|g| format!("{}/{} x{:.0}->{:.0} h{:.0}", g.kind, g.direction, g.x0, g.x1, g.height)).collect();
        let read: Vec<String> = r.motions.iter().map(|g| format!("{}/{} x{:.0}->{:.0} h{:.0}", g.kind, g.direction, g.x0, g.x1, g.height)).collect();
        println!("  truth: {}", truth.join(" | "));
        println!("  read:  {}", read.join(" | "));
    }
}

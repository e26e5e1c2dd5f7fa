use motion_doodle::segment::read_sketch;
use motion_doodle::sketch::{Facing, Sketch};
fn main() {
    let path = std::env::args().nth(1).unwrap();
    let s = Sketch::load(&path).unwrap();
    let r = read_sketch(&s, 160.0, Facing::Right);
    for m in &r.motions { println!("{}/{} x{:.0}->{:.0} h{:.0} t{:.3}-{:.3}", m.kind, m.direction, m.x0, m.x1, m.height, m.t0, m.t1); }
}

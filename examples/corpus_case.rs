//! Prints what was drawn and what was read for cases of the segmenter's
//! corpus: `cargo run --example corpus_case -- 12 45` (add `--single` for
//! the one-gesture cases). With `DUMP=folder`, saves each as a sketch.

use doodle_testkit::doodle::corpus_case;
use motion_doodle::segment::read_strokes;
use motion_doodle::sketch::Sketch;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let single = args.iter().any(|a| a == "--single");
    for seed in args.iter().filter_map(|a| a.parse::<u64>().ok()) {
        let (spec, drawn) = corpus_case(seed, single);
        let reading = read_strokes(&drawn.strokes, spec.h, spec.facing, 600.0);
        println!(
            "seed {seed}: H {:.0}, facing {}, {} strokes",
            spec.h,
            spec.facing,
            drawn.strokes.len()
        );
        for g in &drawn.truth {
            println!(
                "  drawn {:<15} {:<9} x {:7.1} → {:7.1}  h {:5.1}  t {:.2}–{:.2}",
                g.kind.as_str(),
                g.direction.as_str(),
                g.x0,
                g.x1,
                g.height,
                g.t0,
                g.t1
            );
        }
        for m in &reading.motions {
            println!(
                "  read  {:<15} {:<9} x {:7.1} → {:7.1}  h {:5.1}  t {:.2}–{:.2}",
                m.kind.as_str(),
                m.direction.as_str(),
                m.x0,
                m.x1,
                m.height,
                m.t0,
                m.t1
            );
        }
        if let Some(dir) = std::env::var_os("DUMP") {
            let sketch = Sketch {
                motion: drawn.strokes.clone(),
                ..Sketch::default()
            };
            sketch.save(std::path::Path::new(&dir).join(format!("case-{seed}.ron")))?;
        }
    }
    Ok(())
}

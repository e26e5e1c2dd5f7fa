//! Prints what was drawn and what was read for cases of the segmenter's
//! corpus: `cargo run --example corpus_case -- 12 45` (add `--single` for
//! the one-gesture cases). With `DUMP=folder`, saves each as a sketch.

use doodle_testkit::doodle::corpus_case;
use doodle_testkit::tally::side_by_side;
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
        print!("{}", side_by_side(&drawn.truth, &reading.motions));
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

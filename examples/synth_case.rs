//! Writes a generated synthesizer test case as a sketch and prints its
//! motions: `cargo run --example synth_case -- SEED [INDEX] OUT.ron` (INDEX:
//! one gesture of the vocabulary; none: a mixed doodle).

use doodle_testkit::{doodle, samples};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let seed: u64 = args.first().ok_or("seed?")?.parse()?;
    let single = args
        .get(1)
        .and_then(|i| i.parse::<usize>().ok())
        .map(|i| doodle::vocabulary()[i]);
    let out = args.last().ok_or("out?")?;
    samples::generated(seed, single).save(out)?;
    Ok(())
}

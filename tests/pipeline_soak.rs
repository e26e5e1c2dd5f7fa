//! The fuzz target `pipeline` (`fuzz/fuzz_targets/pipeline.rs`) run on
//! stable without libFuzzer: random bytes of random lengths through the
//! whole pipeline (`doodle_testkit::pipeline_case`). A short run
//! is part of the suite; `DOODLE_SOAK_SECONDS=600` soaks for ten minutes
//! and says how many cases it ran.

use doodle_testkit::pipeline_case;
use std::time::{Duration, Instant};

/// xorshift64*: the same cases on every machine.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }
}

#[test]
fn random_bytes_through_the_whole_pipeline_never_panic() {
    let seconds: u64 = std::env::var("DOODLE_SOAK_SECONDS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(0);
    let until = Instant::now() + Duration::from_secs(seconds);
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    let (mut cases, mut slowest) = (0u64, Duration::ZERO);
    while cases < 100 || Instant::now() < until {
        let len = (rng.next() % 2048) as usize;
        let data: Vec<u8> = (0..len).map(|_| rng.next() as u8).collect();
        let start = Instant::now();
        pipeline_case::run(&data);
        slowest = slowest.max(start.elapsed());
        cases += 1;
    }
    println!("{cases} cases, the slowest {slowest:?}");
}

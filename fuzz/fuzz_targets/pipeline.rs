//! The whole pipeline on any bytes: a bounded sketch made from them is
//! saved and loaded, read, synthesized and exported to memory in every
//! format (`doodle_testkit::pipeline_case`). Nothing may panic,
//! hang or run out of memory; a case takes milliseconds.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    doodle_testkit::pipeline_case::run(data);
});

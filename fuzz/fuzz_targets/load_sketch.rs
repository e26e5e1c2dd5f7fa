//! The sketch loader on any bytes: it must load or refuse, never panic, and
//! whatever loads must save and load back the same.
#![no_main]

use libfuzzer_sys::fuzz_target;
use motion_doodle::sketch::{parse, parse_bytes, write_ron};

fuzz_target!(|data: &[u8]| {
    if let Ok(sketch) = parse_bytes(data, "fuzz.ron") {
        let text = write_ron(&sketch);
        let back = parse(&text, "fuzz-again.ron").expect("a saved sketch loads");
        assert_eq!(back, sketch);
    }
});

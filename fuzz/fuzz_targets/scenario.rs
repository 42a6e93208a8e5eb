//! Any bytes as a scenario file for `cargo xcheck walk`: an error message
//! or a walk, never a panic.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    match xcheck::walk::scenario::Scenario::parse(text) {
        Ok(mut s) => {
            // Keep each run short: at most 40 cycles of segments.
            let mut left = 40u32;
            for seg in &mut s.segments {
                seg.cycles = seg.cycles.min(left);
                left -= seg.cycles;
            }
            for engine in [
                xcheck::walk::EngineKind::F64,
                xcheck::walk::EngineKind::Fixed,
            ] {
                if let Err(e) = xcheck::walk::record(&s, engine) {
                    assert!(!e.to_string().is_empty());
                }
            }
        }
        Err(e) => assert!(!e.message.is_empty()),
    }
});

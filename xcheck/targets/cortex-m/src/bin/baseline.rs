//! The I/O of `embed` without the engine: the flash and RAM baseline.
#![no_std]
#![no_main]

use core::fmt::{self, Write};
use cortex_m_rt::entry;
use gait_target_cortex_m::Host;

#[entry]
fn main() -> ! {
    gait_target_cortex_m::entry(run)
}

/// The baseline: the I/O of `embed` without the engine.
fn run(host: &mut Host) -> fmt::Result {
    for k in 0..1000 {
        core::hint::black_box([k; 12]);
    }
    host.write_str(gait_golden::protocol::END)
}

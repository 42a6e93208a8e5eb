//! Only walks, as a robot's firmware would (see the crate's documentation).
#![no_std]
#![no_main]

use core::fmt::{self, Write};
use cortex_m_rt::entry;
use gait_target_cortex_m::Host;

#[entry]
fn main() -> ! {
    gait_target_cortex_m::entry(run)
}

/// Only walks, as a robot's firmware would: command, start, one tick per
/// control period, the feet to the servos. Minus the baseline, the
/// engine's flash and RAM.
fn run(host: &mut Host) -> fmt::Result {
    let feet = |f: [i32; 6]| {
        core::hint::black_box(f);
    };
    if !gait_golden::walk_forward(&gait_golden::GAIT, 1000, feet) {
        return host.write_str("# refused\n");
    }
    host.write_str(gait_golden::protocol::END)
}

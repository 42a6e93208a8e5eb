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
/// control period, the body's pose and its twelve servo positions out.
/// Minus the baseline, the engine's flash and RAM.
fn run(host: &mut Host) -> fmt::Result {
    let servos = |positions: [i32; 12]| {
        core::hint::black_box(positions);
    };
    if !gait_golden::walk_forward(&gait_golden::GAIT, 1000, servos) {
        return host.write_str("# refused\n");
    }
    host.write_str(gait_golden::protocol::END)
}

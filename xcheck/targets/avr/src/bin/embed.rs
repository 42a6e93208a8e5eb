//! Only walks, as a robot's firmware would: command, start, one tick per
//! control period, the body's pose and its twelve servo positions out.
//! Minus `baseline`, the engine's flash and RAM.
#![no_std]
#![no_main]

use core::fmt::{self, Write};
use gait_target_avr::{servos, Uart};

#[no_mangle]
pub extern "C" fn main() -> ! {
    gait_target_avr::entry(run)
}

fn run(out: &mut Uart) -> fmt::Result {
    if !gait_golden::walk_forward(&gait_golden::GAIT, 1000, servos) {
        return out.write_str("# refused\n");
    }
    out.write_str(gait_golden::protocol::END)
}

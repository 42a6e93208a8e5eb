//! The I/O of `embed` without the engine: the flash and RAM baseline.
#![no_std]
#![no_main]

use core::fmt::{self, Write};
use gait_target_avr::{servos, Uart};

#[no_mangle]
pub extern "C" fn main() -> ! {
    gait_target_avr::entry(run)
}

fn run(out: &mut Uart) -> fmt::Result {
    for k in 0..1000 {
        servos(core::hint::black_box([k; 12]));
    }
    out.write_str(gait_golden::protocol::END)
}

//! gait-fixed on the ATmega1280, beside the reference engine's `f64`
//! firmware: the golden scenarios' plan and sample lines (without the
//! poses, whose code does not fit the chip's 128 KB with the rest), then
//! each plan and tick timed between markers, as the `golden` firmware
//! times them on the ATmega2560.
#![no_std]
#![no_main]

use core::fmt;
use gait_target_avr::Uart;

#[no_mangle]
pub extern "C" fn main() -> ! {
    gait_target_avr::entry(run)
}

fn run(out: &mut Uart) -> fmt::Result {
    gait_target_avr::golden(out, false)
}

//! `Config::validate` linked for the chip, as a robot that reads its
//! configuration from storage would: the Drake configuration hidden from
//! the compiler (so that nothing is evaluated at compile time), validated
//! once, whether it was accepted written out. Minus `baseline`,
//! validation's flash.
#![no_std]
#![no_main]

use core::fmt::{self, Write};
use gait_target_avr::Uart;

#[no_mangle]
pub extern "C" fn main() -> ! {
    gait_target_avr::entry(run)
}

fn run(out: &mut Uart) -> fmt::Result {
    let config = core::hint::black_box(gait_fixed::Config::drake());
    let accepted = core::hint::black_box(config.validate()).is_ok();
    out.write_str(if accepted { "# accepted\n" } else { "# refused\n" })?;
    out.write_str(gait_golden::protocol::END)
}

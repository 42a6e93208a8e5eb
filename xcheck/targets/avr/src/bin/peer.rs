//! gait-fixed on the ATmega1280, beside the reference engine's `f64`
//! firmware: the golden scenarios' plan and sample lines (without the
//! poses, whose code does not fit the chip's 128 KB with the rest), then
//! each plan and tick timed between markers, as the `golden` firmware
//! times them on the ATmega2560.
#![no_std]
#![no_main]

use core::fmt::{self, Write};
use gait_target_avr::{mark, marker, sizes, Uart};

#[no_mangle]
pub extern "C" fn main() -> ! {
    gait_target_avr::entry(run)
}

fn run(out: &mut Uart) -> fmt::Result {
    let gait = &gait_golden::GAIT;
    for s in &gait_golden::SCENARIOS {
        gait_golden::protocol::scenario_line(out, s.name)?;
        gait_golden::replay_lines(gait, s, out, false)?;
    }
    out.write_str(gait_golden::protocol::END)?;
    sizes(
        out,
        core::mem::size_of::<gait_fixed::Walker>(),
        core::mem::size_of::<gait_fixed::Gait>(),
    )?;
    mark(marker::EMPTY_START);
    mark(marker::EMPTY_END);
    for s in &gait_golden::SCENARIOS {
        gait_target_avr::timed(gait, s.segments.iter().copied(), u32::MAX);
    }
    Ok(())
}

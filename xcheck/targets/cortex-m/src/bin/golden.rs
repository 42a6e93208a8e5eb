//! The golden scenarios on the chip, then each plan and tick counted (see
//! the crate's documentation).
#![no_std]
#![no_main]

use core::fmt::{self, Write};
use cortex_m_rt::entry;
use gait_golden::protocol::counts;
use gait_target_cortex_m::{line, Host};

#[entry]
fn main() -> ! {
    gait_target_cortex_m::entry(run)
}

fn run(host: &mut Host) -> fmt::Result {
    gait_target_cortex_m::paint_stack();
    // Validated at compile time: no validation code or stack on the chip.
    let gait = &gait_golden::GAIT;
    for s in &gait_golden::SCENARIOS {
        gait_golden::protocol::scenario_line(host, s.name)?;
        gait_golden::replay(gait, s, host)?;
    }
    host.write_str(gait_golden::protocol::END)?;
    measure(gait, host)
}

/// Counts SysTick ticks per plan and per tick over every golden scenario
/// and writes them as `C plan N` / `C tick N` lines, after a calibration
/// line `C calibrate TICKS INSTRUCTIONS` from the loop above (QEMU runs
/// with -icount, so SysTick counts instructions at a fixed ratio), then
/// the stack's high-water mark of the whole run and its room above the
/// statics, `C stack BYTES ROOM`.
fn measure(gait: &gait_fixed::Gait, host: &mut Host) -> fmt::Result {
    gait_target_cortex_m::calibrate(host)?;
    let walker = core::mem::size_of::<gait_fixed::Walker>() as u32;
    let gait_bytes = core::mem::size_of::<gait_fixed::Gait>() as u32;
    let spread = core::mem::size_of::<gait_fixed::SpreadWalker>() as u32;
    line(host, counts::SIZES, &[walker, gait_bytes, spread])?;
    for s in &gait_golden::SCENARIOS {
        gait_target_cortex_m::timed(gait, s.segments.iter().copied(), u32::MAX, host)?;
    }
    let (stack, room) = gait_target_cortex_m::stack_bytes();
    line(host, counts::STACK, &[stack, room])?;
    line(host, counts::END, &[])
}

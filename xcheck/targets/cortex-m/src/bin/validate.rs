//! `Config::validate` run on the chip, as a robot that reads its
//! configuration from storage would: the Drake configuration hidden from
//! the compiler (so that nothing is evaluated at compile time), validated
//! once, its instructions counted (`C validate N`, after the calibration
//! line), then the stack's high-water mark (`C stack BYTES ROOM`). Minus
//! `baseline`, validation's flash.
#![no_std]
#![no_main]

use core::fmt;
use cortex_m_rt::entry;
use gait_golden::protocol::counts;
use gait_target_cortex_m::{line, now, since, Host};

#[entry]
fn main() -> ! {
    gait_target_cortex_m::entry(run)
}

fn run(host: &mut Host) -> fmt::Result {
    gait_target_cortex_m::paint_stack();
    gait_target_cortex_m::calibrate(host)?;
    let config = core::hint::black_box(gait_fixed::Config::drake());
    let t = now();
    let gait = config.validate();
    let n = since(t);
    let accepted = core::hint::black_box(&gait).is_ok();
    line(host, counts::VALIDATE, &[n, u32::from(accepted)])?;
    let (stack, room) = gait_target_cortex_m::stack_bytes();
    line(host, counts::STACK, &[stack, room])?;
    line(host, counts::END, &[])
}

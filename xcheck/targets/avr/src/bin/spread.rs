//! The first `gait_golden::stream::SPREAD_SEGMENTS` segments of the
//! Drake stream walked by a `SpreadWalker`, each tick timed between
//! markers, its lines written for the host to compare with its own
//! walker's (see `gait_target_avr::spread`).
#![no_std]
#![no_main]

use core::fmt;
use gait_golden::stream::{Stream, CONFIGS, SEED, SPREAD_SEGMENTS};
use gait_target_avr::Uart;

static GAIT: gait_fixed::Gait = match CONFIGS[0].1.validate() {
    Ok(g) => g,
    Err(_) => panic!("invalid stream configuration"),
};

#[no_mangle]
pub extern "C" fn main() -> ! {
    gait_target_avr::entry(run)
}

fn run(out: &mut Uart) -> fmt::Result {
    let segments = Stream::new(GAIT.config(), SEED, 10).take(SPREAD_SEGMENTS);
    gait_target_avr::spread(&GAIT, segments, out)
}

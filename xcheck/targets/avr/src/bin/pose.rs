//! The golden scenarios with each tick's body pose, in a firmware of their
//! own: their plan, sample and pose lines, then each `Gait::pose` timed
//! between markers. (The `golden` firmware's build computes wrong poses:
//! docs/AVR-TOOLCHAIN.md.)
#![no_std]
#![no_main]

use core::fmt::{self, Write};
use gait_target_avr::{mark, marker, Uart};

#[no_mangle]
pub extern "C" fn main() -> ! {
    gait_target_avr::entry(run)
}

fn run(out: &mut Uart) -> fmt::Result {
    let gait = &gait_golden::GAIT;
    for s in &gait_golden::SCENARIOS {
        gait_golden::protocol::scenario_line(out, s.name)?;
        gait_golden::replay(gait, s, out)?;
    }
    out.write_str(gait_golden::protocol::END)?;
    mark(marker::EMPTY_START);
    mark(marker::EMPTY_END);
    for s in &gait_golden::SCENARIOS {
        let mut w = gait_fixed::Walker::new(gait);
        for seg in s.segments {
            gait_golden::begin(&mut w, seg);
            for _ in 0..seg.ticks {
                let t = w.tick();
                mark(marker::POSE_START);
                let p = gait.pose(&t.sample);
                mark(marker::POSE_END);
                core::hint::black_box(&p);
            }
        }
    }
    Ok(())
}

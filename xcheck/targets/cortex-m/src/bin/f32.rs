//! The reference built in f32 (`gait-f32`: C's `float`, in software on
//! the Cortex-M0 and M3) on the golden scenarios: its lines for the host
//! to check, then each plan and each tick that does not plan counted, as
//! the golden firmware counts gait-fixed's (`C plan N`, `C tick N`).
#![no_std]
#![no_main]

use core::fmt::{self, Write};
use cortex_m_rt::entry;
use gait_golden::protocol::counts;
use gait_golden::reference32 as reference;
use gait_target_cortex_m::{line, now, since, Host};

#[entry]
fn main() -> ! {
    gait_target_cortex_m::entry(run)
}

fn run(host: &mut Host) -> fmt::Result {
    let Ok(gait) = reference::gait() else {
        return host.write_str("# invalid\n");
    };
    reference::replay_all(&gait, host)?;
    gait_target_cortex_m::calibrate(host)?;
    for s in &gait_golden::SCENARIOS {
        timed(&gait, s, host)?;
    }
    line(host, counts::END, &[])
}

/// Replays `s`, counting SysTick ticks of each plan (`plan_cycle` alone)
/// and each tick that does not plan.
fn timed(gait: &gait_f32::Gait, s: &gait_golden::Scenario, host: &mut Host) -> fmt::Result {
    let mut w = gait_f32::Walker::new(gait);
    for seg in s.segments {
        reference::begin(&mut w, seg);
        for _ in 0..seg.ticks {
            match w.planning_input() {
                Some(from) => {
                    let (target, stopping) = (w.target(), w.is_stopping());
                    let t = now();
                    let p = gait_f32::plan_cycle(gait, &from, target, stopping);
                    let n = since(t);
                    core::hint::black_box(p);
                    line(host, counts::PLAN, &[n])?;
                    core::hint::black_box(w.tick());
                }
                None => {
                    let t = now();
                    let out = w.tick();
                    let n = since(t);
                    core::hint::black_box(out);
                    line(host, counts::TICK, &[n])?;
                }
            }
        }
    }
    Ok(())
}

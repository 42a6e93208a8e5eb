//! The reference engine gait-f64 (soft-float, libm) on the chip: the
//! golden scenarios' lines for the host to check, each plan and tick timed
//! between markers (see the crate's documentation).
#![no_std]
#![no_main]

use core::fmt::{self, Write};
use gait_target_avr::{mark, marker, sizes, Uart};

#[no_mangle]
pub extern "C" fn main() -> ! {
    gait_target_avr::entry(run)
}

fn run(out: &mut Uart) -> fmt::Result {
    use gait_golden::reference;
    let Ok(gait) = reference::gait() else {
        return out.write_str("# invalid\n");
    };
    sizes(
        out,
        core::mem::size_of::<gait_f64::Walker>(),
        core::mem::size_of::<gait_f64::Gait>(),
    )?;
    mark(marker::EMPTY_START);
    mark(marker::EMPTY_END);
    for s in &gait_golden::SCENARIOS {
        gait_golden::protocol::scenario_line(out, s.name)?;
        timed_f64(&gait, s, out)?;
    }
    out.write_str(gait_golden::protocol::END)
}

/// Replays `s` with the reference, timed as `timed_fixed`, and writes its
/// lines (outside the timed spans).
fn timed_f64(gait: &gait_f64::Gait, s: &gait_golden::Scenario, out: &mut Uart) -> fmt::Result {
    use gait_golden::reference::{begin, plan_words, sample_words, write_line};
    let mut w = gait_f64::Walker::new(gait);
    for seg in s.segments {
        if begin(&mut w, seg) {
            write_line(
                out,
                gait_golden::protocol::REFERENCE_REFUSED,
                &[u64::from(w.clock())],
            )?;
        }
        for _ in 0..seg.ticks {
            let t = match w.planning_input() {
                Some(from) => {
                    let (target, stopping) = (w.target(), w.is_stopping());
                    mark(marker::PLAN_START);
                    let p = plan_f64(gait, &from, &target, stopping);
                    mark(marker::PLAN_END);
                    core::hint::black_box(&p);
                    w.tick()
                }
                None => {
                    mark(marker::TICK_START);
                    let t = w.tick();
                    mark(marker::TICK_END);
                    t
                }
            };
            if let Some(p) = &t.plan {
                write_line(out, gait_golden::protocol::REFERENCE_PLAN, &plan_words(p))?;
            }
            write_line(
                out,
                gait_golden::protocol::REFERENCE_SAMPLE,
                &sample_words(&t.sample),
            )?;
        }
    }
    Ok(())
}

#[inline(never)]
fn plan_f64(
    gait: &gait_f64::Gait,
    from: &gait_f64::CycleStart,
    target: &gait_f64::Command,
    stopping: bool,
) -> gait_f64::Plan {
    gait_f64::plan_cycle(gait, from, *target, stopping)
}

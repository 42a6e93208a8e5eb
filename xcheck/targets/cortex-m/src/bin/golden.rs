//! The golden scenarios on the chip, then each plan and tick counted (see
//! the crate's documentation).
#![no_std]
#![no_main]

use core::fmt::{self, Write};
use cortex_m_rt::entry;
use gait_golden::protocol::counts;
use gait_target_cortex_m::{exit, Host};

#[entry]
fn main() -> ! {
    gait_target_cortex_m::entry(run)
}

fn run(host: &mut Host) -> fmt::Result {
    // Validated at compile time: no validation code or stack on the chip.
    let gait = &gait_golden::GAIT;
    for s in &gait_golden::SCENARIOS {
        gait_golden::protocol::scenario_line(host, s.name)?;
        gait_golden::replay(gait, s, host)?;
    }
    host.write_str(gait_golden::protocol::END)?;
    measure(gait, host)
}

/// SysTick, free-running down-counter over its full 24 bits.
fn systick() -> cortex_m::peripheral::SYST {
    let mut p = cortex_m::Peripherals::take().unwrap_or_else(|| exit(false));
    p.SYST
        .set_clock_source(cortex_m::peripheral::syst::SystClkSource::Core);
    p.SYST.set_reload(0x00FF_FFFF);
    p.SYST.clear_current();
    p.SYST.enable_counter();
    p.SYST
}

fn elapsed(start: u32) -> u32 {
    start.wrapping_sub(cortex_m::peripheral::SYST::get_current()) & 0x00FF_FFFF
}

/// `n` iterations of a two-instruction loop (subs, bne).
#[inline(never)]
fn spin(n: u32) {
    // SAFETY: a register-only countdown loop.
    unsafe {
        core::arch::asm!("2:", "subs {0}, #1", "bne 2b", inout(reg) n => _, options(nomem, nostack));
    }
}

/// Counts SysTick ticks per plan and per tick over every golden scenario
/// and writes them as `C plan N` / `C tick N` lines, after a calibration
/// line `C calibrate TICKS INSTRUCTIONS` from the loop above (QEMU runs
/// with -icount, so SysTick counts instructions at a fixed ratio).
fn measure(gait: &gait_fixed::Gait, host: &mut Host) -> fmt::Result {
    use fixed::types::I16F16;
    let _syst = systick();
    let t = cortex_m::peripheral::SYST::get_current();
    spin(2000);
    let a = elapsed(t);
    let t = cortex_m::peripheral::SYST::get_current();
    spin(4000);
    let b = elapsed(t);
    line(host, counts::CALIBRATE, &[b.wrapping_sub(a), 4000])?;
    let walker = core::mem::size_of::<gait_fixed::Walker>() as u32;
    let gait_bytes = core::mem::size_of::<gait_fixed::Gait>() as u32;
    line(host, counts::SIZES, &[walker, gait_bytes])?;
    for s in &gait_golden::SCENARIOS {
        let mut w = gait_fixed::Walker::new(gait);
        for seg in s.segments {
            let [f, sd, tt] = seg.command.map(I16F16::from_bits);
            let _ = w.command(gait_fixed::Command::new(f, sd, tt));
            let _ = match seg.action {
                gait_golden::Action::Walk => Ok(()),
                gait_golden::Action::Start => w.start(),
                gait_golden::Action::Stop => w.stop(),
            };
            for _ in 0..seg.ticks {
                let planning = w.planning_input();
                if let Some(from) = planning {
                    let (target, stopping) = (w.target(), w.is_stopping());
                    let t = cortex_m::peripheral::SYST::get_current();
                    let p = gait_fixed::plan_cycle(gait, &from, target, stopping);
                    let n = elapsed(t);
                    core::hint::black_box(p);
                    line(host, counts::PLAN, &[n])?;
                }
                let t = cortex_m::peripheral::SYST::get_current();
                let out = w.tick();
                let n = elapsed(t);
                core::hint::black_box(out);
                if planning.is_none() {
                    line(host, counts::TICK, &[n])?;
                } else {
                    line(host, counts::PLANNING_TICK, &[n])?;
                }
            }
        }
    }
    line(host, counts::END, &[])
}

fn line(host: &mut Host, what: &str, numbers: &[u32]) -> fmt::Result {
    host.write_char(gait_golden::protocol::COUNTS)?;
    host.write_char(' ')?;
    host.write_str(what)?;
    for &v in numbers {
        host.write_char(' ')?;
        let mut buf = [0u8; 10];
        let mut i = buf.len();
        let mut v = v;
        loop {
            i -= 1;
            buf[i] = b'0' + (v % 10) as u8;
            v /= 10;
            if v == 0 {
                break;
            }
        }
        for &c in &buf[i..] {
            host.write_char(char::from(c))?;
        }
    }
    host.write_char('\n')
}

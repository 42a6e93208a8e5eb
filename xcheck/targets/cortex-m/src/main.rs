//! gait-fixed on a Cortex-M: validates the Drake configuration on the chip,
//! replays every golden scenario and writes its lines to the host over
//! semihosting, where `cargo xcheck ci` compares them with the committed
//! vectors. This is also the embedding example: a firmware needs only
//! `Config::validate`, `Walker::command/start/stop` and `Walker::tick`.
#![no_std]
#![no_main]

use core::fmt::{self, Write};
use cortex_m_rt::entry;
use cortex_m_semihosting::{debug, hio};

/// Line-buffered semihosting output (one host call per line).
struct Host {
    out: hio::HostStream,
    buf: [u8; 320],
    len: usize,
}

impl Write for Host {
    fn write_str(&mut self, s: &str) -> fmt::Result {
        for &b in s.as_bytes() {
            if self.len == self.buf.len() {
                self.flush()?;
            }
            self.buf[self.len] = b;
            self.len += 1;
            if b == b'\n' {
                self.flush()?;
            }
        }
        Ok(())
    }
}

impl Host {
    fn flush(&mut self) -> fmt::Result {
        let r = self
            .out
            .write_all(&self.buf[..self.len])
            .map_err(|_| fmt::Error);
        self.len = 0;
        r
    }
}

fn exit(ok: bool) -> ! {
    debug::exit(if ok {
        debug::EXIT_SUCCESS
    } else {
        debug::EXIT_FAILURE
    });
    loop {
        cortex_m::asm::nop();
    }
}

#[entry]
fn main() -> ! {
    let Ok(out) = hio::hstdout() else { exit(false) };
    let mut host = Host {
        out,
        buf: [0; 320],
        len: 0,
    };
    let ok = run(&mut host).is_ok();
    let _ = host.flush();
    exit(ok)
}

#[cfg(not(any(feature = "baseline", feature = "embed")))]
fn run(host: &mut Host) -> fmt::Result {
    // Validated at compile time: no validation code or stack on the chip.
    let gait = &gait_golden::GAIT;
    for s in &gait_golden::SCENARIOS {
        host.write_str("# ")?;
        host.write_str(s.name)?;
        host.write_char('\n')?;
        gait_golden::replay(gait, s, host)?;
    }
    host.write_str("# end\n")?;
    measure(gait, host)
}

#[cfg(not(any(feature = "baseline", feature = "embed")))]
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

#[cfg(not(any(feature = "baseline", feature = "embed")))]
fn elapsed(start: u32) -> u32 {
    start.wrapping_sub(cortex_m::peripheral::SYST::get_current()) & 0x00FF_FFFF
}

#[cfg(not(any(feature = "baseline", feature = "embed")))]
/// `n` iterations of a two-instruction loop (subs, bne).
#[inline(never)]
fn spin(n: u32) {
    // SAFETY: a register-only countdown loop.
    unsafe {
        core::arch::asm!("2:", "subs {0}, #1", "bne 2b", inout(reg) n => _, options(nomem, nostack));
    }
}

#[cfg(not(any(feature = "baseline", feature = "embed")))]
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
    line(host, "calibrate", b.wrapping_sub(a), Some(4000))?;
    let walker = core::mem::size_of::<gait_fixed::Walker>() as u32;
    line(
        host,
        "sizes",
        walker,
        Some(core::mem::size_of::<gait_fixed::Gait>() as u32),
    )?;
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
                    line(host, "plan", n, None)?;
                }
                let t = cortex_m::peripheral::SYST::get_current();
                let out = w.tick();
                let n = elapsed(t);
                core::hint::black_box(out);
                if planning.is_none() {
                    line(host, "tick", n, None)?;
                } else {
                    line(host, "planning-tick", n, None)?;
                }
            }
        }
    }
    host.write_str("C end\n")
}

#[cfg(not(any(feature = "baseline", feature = "embed")))]
fn line(host: &mut Host, what: &str, n: u32, extra: Option<u32>) -> fmt::Result {
    host.write_str("C ")?;
    host.write_str(what)?;
    for v in core::iter::once(n).chain(extra) {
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

/// The baseline: the I/O of `embed` without the engine.
#[cfg(feature = "baseline")]
fn run(host: &mut Host) -> fmt::Result {
    for k in 0..1000 {
        core::hint::black_box([k; 6]);
    }
    host.write_str("# end\n")
}

/// Only walks, as a robot's firmware would: command, start, one tick per
/// control period, the feet to the servos. Minus the baseline, the
/// engine's flash and RAM.
#[cfg(feature = "embed")]
fn run(host: &mut Host) -> fmt::Result {
    let feet = |f: [i32; 6]| {
        core::hint::black_box(f);
    };
    if !gait_golden::walk_forward(&gait_golden::GAIT, 1000, feet) {
        return host.write_str("# refused\n");
    }
    host.write_str("# end\n")
}

#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    exit(false)
}

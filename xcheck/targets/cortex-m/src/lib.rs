//! What the Cortex-M firmwares share: line-buffered semihosting output,
//! the exit QEMU ends on, and the entry that runs a firmware's body. Each
//! firmware is a binary in `src/bin/`, built for one board (feature
//! `microbit`: Cortex-M0, or `lm3s6965`: Cortex-M3):
//!
//! - `golden`: gait-fixed replays every golden scenario and writes its
//!   lines to the host over semihosting, where `cargo xcheck report
//!   --targets` compares them with the committed vectors, then counts
//!   SysTick ticks per plan and per tick (QEMU runs with -icount, so they
//!   count instructions). This is also the embedding example: a firmware
//!   needs only the `Gait` (validated at compile time), `Walker::command/
//!   start/stop` and `Walker::tick`;
//! - `embed`: only walks, as a robot's firmware would, and `baseline` has
//!   the same I/O without the engine: their difference is the engine's
//!   flash and RAM.
#![no_std]

use core::fmt::{self, Write};
use core::sync::atomic::{AtomicU32, Ordering};
use cortex_m_semihosting::{debug, hio};
use gait_golden::protocol::counts;

/// Line-buffered semihosting output (one host call per line).
pub struct Host {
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
    /// Sends the buffered line.
    pub fn flush(&mut self) -> fmt::Result {
        let r = self
            .out
            .write_all(&self.buf[..self.len])
            .map_err(|_| fmt::Error);
        self.len = 0;
        r
    }
}

/// Ends the run in QEMU, with success or failure.
pub fn exit(ok: bool) -> ! {
    debug::exit(if ok {
        debug::EXIT_SUCCESS
    } else {
        debug::EXIT_FAILURE
    });
    loop {
        cortex_m::asm::nop();
    }
}

/// Opens the host's output, runs `run`, flushes and exits.
pub fn entry(run: fn(&mut Host) -> fmt::Result) -> ! {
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

/// What a painted stack word holds until the stack reaches it.
const PAINT: u32 = 0x5AFE_C0DE;

/// The free RAM, word-aligned: from the statics' end (cortex-m-rt's
/// `__sheap`) to 256 bytes below the stack pointer, and the stack's top
/// (`_stack_start`).
fn free_ram() -> (usize, usize, usize) {
    extern "C" {
        static __sheap: u32;
        static _stack_start: u32;
    }
    // Only the symbols' addresses are taken (no read, so no unsafe);
    // cortex-m-rt's link.x defines both.
    let (statics_end, top) = (
        core::ptr::addr_of!(__sheap) as usize,
        core::ptr::addr_of!(_stack_start) as usize,
    );
    let below_sp = (cortex_m::register::msp::read() as usize).saturating_sub(256);
    ((statics_end + 3) & !3, below_sp & !3, top)
}

/// Paints the free RAM below the stack for [`stack_bytes`]. Called first
/// in a firmware's run, with nothing on the stack below this call's
/// frame.
pub fn paint_stack() {
    let (low, high, _) = free_ram();
    let mut p = low;
    while p < high {
        // SAFETY: [low, high) holds no static (it is above `__sheap`) and
        // no live frame (it is 256 B below this call's stack pointer, and
        // this call calls nothing while it writes); no interrupt is
        // enabled.
        unsafe { core::ptr::write_volatile(p as *mut u32, PAINT) };
        p += 4;
    }
}

/// The stack's high-water mark since [`paint_stack`] (bytes below its
/// top: the lowest word that no longer holds the paint), and the room
/// the stack has above the statics. A mark as large as the room means
/// the stack reached the statics.
pub fn stack_bytes() -> (u32, u32) {
    let (low, _, top) = free_ram();
    let mut p = low;
    // SAFETY: reads of RAM between the statics and the stack's top.
    while p < top && unsafe { core::ptr::read_volatile(p as *const u32) } == PAINT {
        p += 4;
    }
    ((top - p) as u32, (top - low) as u32)
}

/// SysTick, free-running down-counter over its full 24 bits, its
/// exception counting the wraps ([`now`]).
pub fn systick() -> cortex_m::peripheral::SYST {
    let mut p = cortex_m::Peripherals::take().unwrap_or_else(|| exit(false));
    p.SYST
        .set_clock_source(cortex_m::peripheral::syst::SystClkSource::Core);
    p.SYST.set_reload(0x00FF_FFFF);
    p.SYST.clear_current();
    p.SYST.enable_interrupt();
    p.SYST.enable_counter();
    p.SYST
}

/// SysTick's wraps, each 2^24 ticks: a span longer than that (about 8
/// million instructions on the micro:bit, 5 on the M4F board, as QEMU
/// clocks them) would otherwise read as its remainder. Written only by
/// the exception; a load and a store, which the M0 has.
static WRAPS: AtomicU32 = AtomicU32::new(0);

#[cortex_m_rt::exception]
fn SysTick() {
    WRAPS.store(WRAPS.load(Ordering::Relaxed).wrapping_add(1), Ordering::Relaxed);
}

/// A moment on SysTick: its wraps and its down-counter.
#[derive(Clone, Copy)]
pub struct Stamp {
    wraps: u32,
    current: u32,
}

/// Now. A wrap between the two reads shows as a changed count or as the
/// exception still pending, and the reads are taken again.
#[inline(always)]
pub fn now() -> Stamp {
    loop {
        let wraps = WRAPS.load(Ordering::Relaxed);
        let current = cortex_m::peripheral::SYST::get_current();
        if !cortex_m::peripheral::SCB::is_pendst_pending()
            && WRAPS.load(Ordering::Relaxed) == wraps
        {
            return Stamp { wraps, current };
        }
    }
}

/// SysTick ticks since `start` (exact below 2^32).
#[inline(always)]
pub fn since(start: Stamp) -> u32 {
    let end = now();
    (end.wraps.wrapping_sub(start.wraps) << 24)
        .wrapping_add(start.current)
        .wrapping_sub(end.current)
}

/// `n` iterations of a two-instruction loop (subs, bne).
#[inline(never)]
fn spin(n: u32) {
    // SAFETY: a register-only countdown loop.
    unsafe {
        core::arch::asm!("2:", "subs {0}, #1", "bne 2b", inout(reg) n => _, options(nomem, nostack));
    }
}

/// Starts SysTick and writes `C calibrate TICKS INSTRUCTIONS` from the
/// loop above (QEMU runs with -icount, so SysTick counts instructions at
/// a fixed ratio).
pub fn calibrate(host: &mut Host) -> fmt::Result {
    let _syst = systick();
    let t = now();
    spin(2000);
    let a = since(t);
    let t = now();
    spin(4000);
    let b = since(t);
    line(host, counts::CALIBRATE, &[b.wrapping_sub(a), 4000])
}

/// Walks `segments` on `gait` until `plans` plans are made (or the
/// segments end), writing the SysTick ticks of each plan (`plan_cycle`
/// alone), each tick, each whole tick that plans, each tick of a
/// `SpreadWalker` given the same calls (and whether its sample is the
/// walker's) and each tick's `Gait::pose` as `C plan N`, `C tick N`, `C
/// planning-tick N`, `C spread-tick N SAME` and `C pose N`.
pub fn timed(
    gait: &gait_fixed::Gait,
    segments: impl Iterator<Item = gait_golden::Segment>,
    plans: u32,
    host: &mut Host,
) -> fmt::Result {
    let mut w = gait_fixed::Walker::new(gait);
    let mut spread = gait_fixed::SpreadWalker::new(gait);
    let mut made = 0;
    for seg in segments {
        if made >= plans {
            break;
        }
        gait_golden::begin(&mut w, &seg);
        gait_golden::begin(&mut spread, &seg);
        for _ in 0..seg.ticks {
            let planning = w.planning_input();
            if let Some(from) = planning {
                let (target, stopping) = (w.target(), w.is_stopping());
                let t = now();
                let p = gait_fixed::plan_cycle(gait, &from, target, stopping);
                let n = since(t);
                core::hint::black_box(p);
                line(host, counts::PLAN, &[n])?;
                made += 1;
            }
            let t = now();
            let out = w.tick();
            let n = since(t);
            core::hint::black_box(&out);
            if planning.is_none() {
                line(host, counts::TICK, &[n])?;
            } else {
                line(host, counts::PLANNING_TICK, &[n])?;
            }
            let t = now();
            let spread_out = spread.tick();
            let n = since(t);
            core::hint::black_box(&spread_out);
            let same = spread_out.sample == out.sample;
            line(host, counts::SPREAD_TICK, &[n, u32::from(same)])?;
            let t = now();
            let pose = gait.pose(&out.sample);
            let n = since(t);
            core::hint::black_box(pose);
            line(host, counts::POSE, &[n])?;
        }
    }
    Ok(())
}

/// Writes `C <what> <numbers>` in decimal.
pub fn line(host: &mut Host, what: &str, numbers: &[u32]) -> fmt::Result {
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

#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    exit(false)
}

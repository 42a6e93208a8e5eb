//! What the AVR firmwares share: the USART0 writer, the GPIOR0 cycle
//! markers (`gait_golden::protocol::marker`), the servo outputs, the entry
//! and the halt simavr ends on. Each firmware is a binary in `src/bin/`:
//!
//! - `golden`: every golden scenario's lines on USART0, which the host
//!   compares bit for bit with the committed vectors, then the scenarios
//!   again with each plan and each tick between two markers (the runner
//!   logs each marker write with simavr's cycle counter, so the spans are
//!   exact cycle counts), each tick's `Gait::pose` between markers and
//!   the product check;
//! - `blocks`: the building blocks a straightforward engine would use
//!   (the `fixed` crate's multiplies, `cordic::sin_cos`) timed beside the
//!   engine's sine and cosine; apart, so that their tables stay out of
//!   the golden firmware's RAM;
//! - `peer`, on the ATmega1280 (128 KB): the same without the pose lines
//!   and timing, beside `f64` (feature `f64`): the same with the
//!   reference engine gait-f64 (soft-float, libm), the peer to beat;
//! - `stream-*`: the random command stream on each stream configuration,
//!   each plan and tick timed;
//! - `embed`: only walks, as a robot's firmware would (command, start, one
//!   tick per control period, the body's pose, the twelve servo positions
//!   out to GPIOR1), and `baseline` does
//!   the same I/O without the engine: their difference is the engine's
//!   flash and RAM.
#![no_std]
#![feature(asm_experimental_arch)]

use core::fmt::{self, Write};
pub use gait_golden::protocol::marker;

const UCSR0A: *mut u8 = 0xC0 as *mut u8;
const UCSR0B: *mut u8 = 0xC1 as *mut u8;
const UDR0: *mut u8 = 0xC6 as *mut u8;
/// General-purpose I/O register 0 (data address 0x3E): the cycle markers.
const GPIOR0: *mut u8 = 0x3E as *mut u8;
/// General-purpose I/O register 1 (0x4A): where the servo targets go.
const GPIOR1: *mut u8 = 0x4A as *mut u8;

/// USART0, polled.
pub struct Uart;

impl Write for Uart {
    fn write_str(&mut self, s: &str) -> fmt::Result {
        for &b in s.as_bytes() {
            // SAFETY: memory-mapped USART0 registers of the ATmega2560.
            unsafe {
                while core::ptr::read_volatile(UCSR0A) & (1 << 5) == 0 {}
                core::ptr::write_volatile(UDR0, b);
            }
        }
        Ok(())
    }
}

/// Writes marker `v` to GPIOR0, with nothing moved across it.
pub fn mark(v: u8) {
    core::sync::atomic::compiler_fence(core::sync::atomic::Ordering::SeqCst);
    // SAFETY: GPIOR0 is a plain register with no side effect on the chip.
    unsafe { core::ptr::write_volatile(GPIOR0, v) };
    core::sync::atomic::compiler_fence(core::sync::atomic::Ordering::SeqCst);
}

/// Where a firmware sends the twelve servo targets (a robot's would go
/// to its servo bus or PWM timers).
pub fn servos(words: [i32; 12]) {
    for w in words {
        for b in w.to_le_bytes() {
            // SAFETY: GPIOR1, a plain register.
            unsafe { core::ptr::write_volatile(GPIOR1, b) };
        }
    }
}

/// Enables the transmitter, runs `run`, then halts (simavr ends there).
pub fn entry(run: fn(&mut Uart) -> fmt::Result) -> ! {
    // SAFETY: enable the transmitter.
    unsafe { core::ptr::write_volatile(UCSR0B, 1 << 3) };
    let mut uart = Uart;
    if run(&mut uart).is_err() {
        let _ = uart.write_str("# error\n");
    }
    halt()
}

/// Sleeps with interrupts off: simavr ends the simulation there.
pub fn halt() -> ! {
    // SAFETY: disables interrupts and sleeps; nothing runs after.
    unsafe { core::arch::asm!("cli", "sleep") };
    loop {}
}

/// Writes `C sizes WALKER GAIT` (bytes on the chip).
pub fn sizes(out: &mut Uart, walker: usize, gait: usize) -> fmt::Result {
    out.write_char(gait_golden::protocol::COUNTS)?;
    out.write_char(' ')?;
    out.write_str(gait_golden::protocol::counts::SIZES)?;
    for v in [walker, gait] {
        out.write_char(' ')?;
        let mut digits = [0u8; 5];
        let mut n = v;
        let mut k = digits.len();
        loop {
            k -= 1;
            digits[k] = b'0' + (n % 10) as u8;
            n /= 10;
            if n == 0 || k == 0 {
                break;
            }
        }
        for &d in &digits[k..] {
            out.write_char(char::from(d))?;
        }
    }
    out.write_char('\n')
}

#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    loop {}
}

/// Walks `segments` on `gait` until `plans` plans are made (or the
/// segments end), each plan (`plan_cycle` alone), each tick that does not
/// plan and each whole tick that plans between markers.
// Not inlined: its walker would share the caller's frame with the
// replay's, and the stack shares the chip's 8 KB with the statics.
#[inline(never)]
pub fn timed(
    gait: &gait_fixed::Gait,
    segments: impl Iterator<Item = gait_golden::Segment>,
    plans: u32,
) {
    use gait_fixed::Walker;
    let mut w = Walker::new(gait);
    let mut made = 0;
    for seg in segments {
        if made >= plans {
            break;
        }
        // Not gait_golden::begin: with it, the golden planning ticks
        // measured 2.6 % more cycles (cargo xcheck report --targets, the
        // baseline gate), though the span times only Walker::tick; the
        // firmware's code around the span must not move the figures.
        let _ = w.command(seg.command());
        let _ = match seg.action {
            gait_golden::Action::Walk => Ok(()),
            gait_golden::Action::Start => w.start(),
            gait_golden::Action::Stop => w.stop(),
        };
        for _ in 0..seg.ticks {
            match w.planning_input() {
                Some(from) => {
                    time_plan(gait, &w, &from);
                    mark(marker::PLANNING_TICK_START);
                    let t = w.tick();
                    mark(marker::PLANNING_TICK_END);
                    core::hint::black_box(&t);
                    made += 1;
                }
                None => {
                    mark(marker::TICK_START);
                    let t = w.tick();
                    mark(marker::TICK_END);
                    core::hint::black_box(&t);
                }
            }
        }
    }
}

/// Every golden scenario's lines (with their pose lines when `poses`),
/// the end line and the sizes line, then an empty span and each scenario
/// walked again by [`timed`].
pub fn golden(out: &mut Uart, poses: bool) -> fmt::Result {
    let gait = &gait_golden::GAIT;
    for s in &gait_golden::SCENARIOS {
        gait_golden::protocol::scenario_line(out, s.name)?;
        gait_golden::replay_lines(gait, s, out, poses)?;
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
        timed(gait, s.segments.iter().copied(), u32::MAX);
    }
    Ok(())
}

/// The plan `w` would make from `from`, alone, between markers. Not
/// inlined: the plan stays out of the frame that waits for the walker's
/// tick.
#[inline(never)]
fn time_plan(gait: &gait_fixed::Gait, w: &gait_fixed::Walker<'_>, from: &gait_fixed::CycleStart) {
    let (target, stopping) = (w.target(), w.is_stopping());
    mark(marker::PLAN_START);
    let p = plan(gait, from, &target, stopping);
    mark(marker::PLAN_END);
    core::hint::black_box(&p);
}

/// Each `Gait::pose` of the golden scenarios' ticks between markers.
/// Not inlined, for the reason of [`timed`].
#[inline(never)]
pub fn timed_poses(gait: &gait_fixed::Gait) {
    for s in &gait_golden::SCENARIOS {
        let mut w = gait_fixed::Walker::new(gait);
        for seg in s.segments {
            gait_golden::begin(&mut w, seg);
            for _ in 0..seg.ticks {
                time_pose(gait, &w.tick().sample);
            }
        }
    }
}

/// `gait.pose(sample)` between markers, its pose in this frame.
#[inline(never)]
fn time_pose(gait: &gait_fixed::Gait, sample: &gait_fixed::Sample) {
    mark(marker::POSE_START);
    let p = gait.pose(sample);
    mark(marker::POSE_END);
    core::hint::black_box(&p);
}

/// The random stream (`gait_golden::stream`) of seed `seed` on `gait`
/// until `plans` plans are made, timed by [`timed`] after an empty span.
pub fn stream(gait: &gait_fixed::Gait, seed: u32, plans: u32, out: &mut Uart) -> fmt::Result {
    mark(marker::EMPTY_START);
    mark(marker::EMPTY_END);
    timed(
        gait,
        gait_golden::stream::Stream::new(gait.config(), seed, 10),
        plans,
    );
    out.write_str(gait_golden::protocol::END)
}

/// `segments` walked by a `SpreadWalker`, each tick between markers after
/// an empty span, with the lines a golden replay writes but the poses
/// (each plan's where the tick that finishes it hands it out), then the
/// end line and the sizes line (the spread walker's bytes, the gait's).
/// No `Walker` beside it: the ATmega2560's stack and statics share 8 KB,
/// and the host compares the lines with its own walker's.
pub fn spread(
    gait: &gait_fixed::Gait,
    segments: impl Iterator<Item = gait_golden::Segment>,
    out: &mut Uart,
) -> fmt::Result {
    mark(marker::EMPTY_START);
    mark(marker::EMPTY_END);
    spread_walk(gait, segments, out)?;
    out.write_str(gait_golden::protocol::END)?;
    sizes(
        out,
        core::mem::size_of::<gait_fixed::SpreadWalker>(),
        core::mem::size_of::<gait_fixed::Gait>(),
    )
}

/// The walk of [`spread`]. Not inlined, for the reason of [`timed`].
#[inline(never)]
fn spread_walk(
    gait: &gait_fixed::Gait,
    segments: impl Iterator<Item = gait_golden::Segment>,
    out: &mut Uart,
) -> fmt::Result {
    let mut w = gait_fixed::SpreadWalker::new(gait);
    for seg in segments {
        if gait_golden::begin(&mut w, &seg) {
            gait_golden::write_line(out, gait_golden::protocol::REFUSED, &[w.clock()])?;
        }
        for _ in 0..seg.ticks {
            spread_tick(&mut w, out)?;
        }
    }
    Ok(())
}

/// One spread tick between markers, and its lines: the tick stays out of
/// the frame that holds the walker. Not inlined.
#[inline(never)]
fn spread_tick(w: &mut gait_fixed::SpreadWalker<'_>, out: &mut Uart) -> fmt::Result {
    mark(marker::SPREAD_TICK_START);
    let t = w.tick();
    mark(marker::SPREAD_TICK_END);
    if let Some(p) = &t.plan {
        gait_golden::write_line(out, gait_golden::protocol::PLAN, &gait_golden::plan_words(p))?;
    }
    let words = gait_golden::sample_words(&t.sample);
    gait_golden::write_line(out, gait_golden::protocol::SAMPLE, &words)
}

/// `plan_cycle`, kept a call so that its span is the plan alone.
#[inline(never)]
pub fn plan(
    gait: &gait_fixed::Gait,
    from: &gait_fixed::CycleStart,
    target: &gait_fixed::Command,
    stopping: bool,
) -> gait_fixed::Plan {
    gait_fixed::plan_cycle(gait, from, *target, stopping)
}

/// A stream firmware for `gait_golden::stream::CONFIGS[$k]`, validated
/// when it is compiled: `$plans` plans of the stream of `$seed`.
#[macro_export]
macro_rules! stream_firmware {
    ($k:expr, $seed:expr, $plans:expr) => {
        // A gait of 32 ticks a step validates in more steps than the
        // compiler's default count (the joints' speeds over its steady
        // walks): the lint says it may be allowed.
        #[allow(long_running_const_eval)]
        static GAIT: gait_fixed::Gait = match gait_golden::stream::CONFIGS[$k].1.validate() {
            Ok(g) => g,
            Err(_) => panic!("invalid stream configuration"),
        };

        #[no_mangle]
        pub extern "C" fn main() -> ! {
            $crate::entry(|out| $crate::stream(&GAIT, $seed, $plans, out))
        }
    };
}

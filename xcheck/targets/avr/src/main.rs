//! gait-fixed on an ATmega2560, as a robot's firmware embeds it: the
//! configuration validated at compile time (`static GAIT`), then
//! `Walker::command/start/stop` and one `Walker::tick` per control tick.
//!
//! Run in simavr by `cargo xcheck report --targets` (runner.c beside this
//! crate), it writes on USART0 every golden scenario's lines, which the
//! host compares bit for bit with the committed vectors, then replays the
//! scenarios again with each plan and each tick that does not plan between
//! two writes to GPIOR0: the runner logs each write with simavr's cycle
//! counter, so the spans are exact cycle counts.
//!
//! Features: `f64` runs the reference engine gait-f64 (soft-float, libm)
//! instead, the peer to beat, and writes its lines for the host to check;
//! `embed` only walks, as a robot's firmware would (command, start, one
//! tick per control period, the sample to the servos), and `baseline` does
//! the same I/O without the engine: their difference is the engine's flash
//! and RAM.
#![no_std]
#![no_main]
#![feature(asm_experimental_arch)]

use core::fmt::{self, Write};

const UCSR0A: *mut u8 = 0xC0 as *mut u8;
const UCSR0B: *mut u8 = 0xC1 as *mut u8;
const UDR0: *mut u8 = 0xC6 as *mut u8;
#[cfg(not(any(feature = "baseline", feature = "embed")))]
/// General-purpose I/O register 0 (data address 0x3E): the cycle markers.
const GPIOR0: *mut u8 = 0x3E as *mut u8;

#[cfg(not(any(feature = "baseline", feature = "embed")))]
/// Marker values, as runner.c logs them and `xcheck::avr` reads them.
mod marker {
    /// An empty span: its length is the markers' own cost.
    pub const EMPTY_START: u8 = 5;
    /// End of the empty span.
    pub const EMPTY_END: u8 = 6;
    /// Before a plan.
    pub const PLAN_START: u8 = 1;
    /// After a plan.
    pub const PLAN_END: u8 = 2;
    /// Before a tick that does not plan.
    pub const TICK_START: u8 = 3;
    /// After it.
    pub const TICK_END: u8 = 4;
    #[cfg(not(any(feature = "baseline", feature = "f64", feature = "embed")))]
    /// Before a whole tick that plans (`Walker::tick`: the plan, the
    /// sample and the step on).
    pub const PLANNING_TICK_START: u8 = 9;
    #[cfg(not(any(feature = "baseline", feature = "f64", feature = "embed")))]
    /// After it.
    pub const PLANNING_TICK_END: u8 = 10;
    #[cfg(not(any(feature = "baseline", feature = "f64", feature = "embed")))]
    /// Before `gait_golden::products::TIMED` calls of the engine's Q16.16
    /// multiply.
    pub const MUL_START: u8 = 7;
    #[cfg(not(any(feature = "baseline", feature = "f64", feature = "embed")))]
    /// After them.
    pub const MUL_END: u8 = 8;
    #[cfg(not(any(feature = "baseline", feature = "f64", feature = "embed")))]
    /// Around the same multiplies with the `fixed` crate's `wrapping_mul`
    /// (the building block before this engine's own).
    pub const FIXED_MUL: (u8, u8) = (11, 12);
    #[cfg(not(any(feature = "baseline", feature = "f64", feature = "embed")))]
    /// Around them with its `saturating_mul`.
    pub const FIXED_SATURATING_MUL: (u8, u8) = (13, 14);
    #[cfg(not(any(feature = "baseline", feature = "f64", feature = "embed")))]
    /// Around `SINES` calls of `cordic::sin_cos`.
    pub const CORDIC_SIN_COS: (u8, u8) = (15, 16);
    #[cfg(not(any(feature = "baseline", feature = "f64", feature = "embed")))]
    /// Around `SINES` calls of the engine's `Angle::sin_cos`, same angles.
    pub const SIN_COS: (u8, u8) = (17, 18);
}

struct Uart;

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

#[cfg(not(any(feature = "baseline", feature = "embed")))]
fn mark(v: u8) {
    core::sync::atomic::compiler_fence(core::sync::atomic::Ordering::SeqCst);
    // SAFETY: GPIOR0 is a plain register with no side effect on the chip.
    unsafe { core::ptr::write_volatile(GPIOR0, v) };
    core::sync::atomic::compiler_fence(core::sync::atomic::Ordering::SeqCst);
}

#[no_mangle]
pub extern "C" fn main() -> ! {
    // SAFETY: enable the transmitter.
    unsafe { core::ptr::write_volatile(UCSR0B, 1 << 3) };
    let mut uart = Uart;
    if run(&mut uart).is_err() {
        let _ = uart.write_str("# error\n");
    }
    halt()
}

/// Sleeps with interrupts off: simavr ends the simulation there.
fn halt() -> ! {
    // SAFETY: disables interrupts and sleeps; nothing runs after.
    unsafe { core::arch::asm!("cli", "sleep") };
    loop {}
}

/// Where a firmware would send the servo targets.
#[cfg(any(feature = "baseline", feature = "embed"))]
fn servos(words: [i32; 6]) {
    for w in words {
        for b in w.to_le_bytes() {
            // SAFETY: GPIOR1 (0x4A), a plain register.
            unsafe { core::ptr::write_volatile(0x4A as *mut u8, b) };
        }
    }
}

#[cfg(feature = "baseline")]
fn run(out: &mut Uart) -> fmt::Result {
    for k in 0..1000 {
        servos(core::hint::black_box([k; 6]));
    }
    out.write_str("# end\n")
}

#[cfg(feature = "embed")]
fn run(out: &mut Uart) -> fmt::Result {
    if !gait_golden::walk_forward(&gait_golden::GAIT, 1000, servos) {
        return out.write_str("# refused\n");
    }
    out.write_str("# end\n")
}

#[cfg(not(any(feature = "baseline", feature = "f64", feature = "embed")))]
fn run(out: &mut Uart) -> fmt::Result {
    // Validated at compile time: no validation code or stack on the chip.
    let gait = &gait_golden::GAIT;
    for s in &gait_golden::SCENARIOS {
        out.write_str("# ")?;
        out.write_str(s.name)?;
        out.write_char('\n')?;
        gait_golden::replay(gait, s, out)?;
    }
    out.write_str("# end\n")?;
    sizes(
        out,
        core::mem::size_of::<gait_fixed::Walker>(),
        core::mem::size_of::<gait_fixed::Gait>(),
    )?;
    mark(marker::EMPTY_START);
    mark(marker::EMPTY_END);
    for s in &gait_golden::SCENARIOS {
        timed_fixed(gait, s);
    }
    products(out)
}

/// Writes `M` lines, the 64-bit sums of `mac` over the operands of
/// `gait_golden::products` (every pair of edges on its accumulator, then
/// each timed pair on 0) as two words each, then times `TIMED` Q16.16
/// multiplies (`math::mul`, rounded to nearest) between markers.
#[cfg(not(any(feature = "baseline", feature = "f64", feature = "embed")))]
fn products(out: &mut Uart) -> fmt::Result {
    use fixed::types::I16F16;
    use gait_golden::products::{edge_accumulator, timed_operands, EDGES};
    let edges = core::hint::black_box(EDGES);
    for &a in &edges {
        for &b in &edges {
            let p = gait_fixed::mac::mac(edge_accumulator(a, b), a, b);
            gait_golden::write_line(out, 'M', &[(p >> 32) as u32, p as u32])?;
        }
    }
    let v = core::hint::black_box(timed_operands());
    for pair in v.windows(2) {
        let p = gait_fixed::mac::mac(0, pair[0], pair[1]);
        gait_golden::write_line(out, 'M', &[(p >> 32) as u32, p as u32])?;
    }
    let mut sum = I16F16::ZERO;
    mark(marker::MUL_START);
    for pair in v.windows(2) {
        let p = gait_fixed::math::mul(I16F16::from_bits(pair[0]), I16F16::from_bits(pair[1]));
        sum = sum.wrapping_add(p);
    }
    mark(marker::MUL_END);
    core::hint::black_box(sum);
    before_and_after(&v);
    Ok(())
}

/// Sines timed: the angles are the first `SINES` timed operands read as
/// radians in [-1, 1).
#[cfg(not(any(feature = "baseline", feature = "f64", feature = "embed")))]
const SINES: usize = 16;

/// Times the building blocks a straightforward engine would use (the
/// `fixed` crate's multiplies, `cordic::sin_cos`) beside the engine's own
/// sine and cosine, on the same operands: the before and after of the
/// engine's arithmetic.
#[cfg(not(any(feature = "baseline", feature = "f64", feature = "embed")))]
#[inline(never)]
fn before_and_after(v: &[i32]) {
    use fixed::types::I16F16;
    let q = I16F16::from_bits;
    for ((start, end), saturating) in [
        (marker::FIXED_MUL, false),
        (marker::FIXED_SATURATING_MUL, true),
    ] {
        let mut sum = I16F16::ZERO;
        mark(start);
        for pair in v.windows(2) {
            let (a, b) = (q(pair[0]), q(pair[1]));
            let p = if saturating {
                a.saturating_mul(b)
            } else {
                a.wrapping_mul(b)
            };
            sum = sum.wrapping_add(p);
        }
        mark(end);
        core::hint::black_box(sum);
    }
    let mut radians = [I16F16::ZERO; SINES];
    let mut angles = [gait_fixed::Angle::ZERO; SINES];
    for k in 0..SINES {
        radians[k] = q(v[k] >> 15);
        angles[k] = gait_fixed::Angle::from_radians(radians[k]);
    }
    let (radians, angles) = core::hint::black_box((radians, angles));
    let mut sum = I16F16::ZERO;
    mark(marker::CORDIC_SIN_COS.0);
    for &r in &radians {
        let (s, c) = cordic::sin_cos(r);
        sum = sum.wrapping_add(s).wrapping_add(c);
    }
    mark(marker::CORDIC_SIN_COS.1);
    core::hint::black_box(sum);
    let mut sum = 0i32;
    mark(marker::SIN_COS.0);
    for a in &angles {
        let (s, c) = a.sin_cos();
        sum = sum.wrapping_add(s.to_bits()).wrapping_add(c.to_bits());
    }
    mark(marker::SIN_COS.1);
    core::hint::black_box(sum);
}

/// Writes `C sizes WALKER GAIT` (bytes on the chip).
#[cfg(not(any(feature = "baseline", feature = "embed")))]
fn sizes(out: &mut Uart, walker: usize, gait: usize) -> fmt::Result {
    out.write_str("C sizes")?;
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

/// Replays `s`, each plan and each tick that does not plan between markers.
#[cfg(not(any(feature = "baseline", feature = "f64", feature = "embed")))]
fn timed_fixed(gait: &gait_fixed::Gait, s: &gait_golden::Scenario) {
    use fixed::types::I16F16;
    use gait_fixed::{Command, Walker};
    let mut w = Walker::new(gait);
    for seg in s.segments {
        let [f, sd, t] = seg.command.map(I16F16::from_bits);
        let _ = w.command(Command::new(f, sd, t));
        let _ = match seg.action {
            gait_golden::Action::Walk => Ok(()),
            gait_golden::Action::Start => w.start(),
            gait_golden::Action::Stop => w.stop(),
        };
        for _ in 0..seg.ticks {
            match w.planning_input() {
                Some(from) => {
                    let (target, stopping) = (w.target(), w.is_stopping());
                    mark(marker::PLAN_START);
                    let p = plan_fixed(gait, &from, &target, stopping);
                    mark(marker::PLAN_END);
                    core::hint::black_box(&p);
                    mark(marker::PLANNING_TICK_START);
                    let t = w.tick();
                    mark(marker::PLANNING_TICK_END);
                    core::hint::black_box(&t);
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

#[cfg(not(any(feature = "baseline", feature = "f64", feature = "embed")))]
#[inline(never)]
fn plan_fixed(
    gait: &gait_fixed::Gait,
    from: &gait_fixed::CycleStart,
    target: &gait_fixed::Command,
    stopping: bool,
) -> gait_fixed::Plan {
    gait_fixed::plan_cycle(gait, from, *target, stopping)
}

#[cfg(feature = "f64")]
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
        out.write_str("# ")?;
        out.write_str(s.name)?;
        out.write_char('\n')?;
        timed_f64(&gait, s, out)?;
    }
    out.write_str("# end\n")
}

/// Replays `s` with the reference, timed as `timed_fixed`, and writes its
/// lines (outside the timed spans).
#[cfg(feature = "f64")]
fn timed_f64(gait: &gait_f64::Gait, s: &gait_golden::Scenario, out: &mut Uart) -> fmt::Result {
    use gait_golden::reference::{begin, plan_words, sample_words, write_line};
    let mut w = gait_f64::Walker::new(gait);
    for seg in s.segments {
        if begin(&mut w, seg) {
            write_line(out, 'e', &[u64::from(w.clock())])?;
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
                write_line(out, 'p', &plan_words(p))?;
            }
            write_line(out, 's', &sample_words(&t.sample))?;
        }
    }
    Ok(())
}

#[cfg(feature = "f64")]
#[inline(never)]
fn plan_f64(
    gait: &gait_f64::Gait,
    from: &gait_f64::CycleStart,
    target: &gait_f64::Command,
    stopping: bool,
) -> gait_f64::Plan {
    gait_f64::plan_cycle(gait, from, *target, stopping)
}

#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    loop {}
}

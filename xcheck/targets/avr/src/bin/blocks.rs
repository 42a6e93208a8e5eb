//! The building blocks a straightforward engine would use, timed between
//! markers beside the engine's own (the report's before and after): a
//! firmware of its own, so that the `cordic` crate's tables (in RAM on
//! AVR) stay out of the golden firmware, whose stack shares the 8 KB.
#![no_std]
#![no_main]

use core::fmt;
use gait_target_avr::{mark, marker, Uart};

#[no_mangle]
pub extern "C" fn main() -> ! {
    gait_target_avr::entry(run)
}

fn run(_: &mut Uart) -> fmt::Result {
    // The markers' own cost, which the host takes off every span.
    mark(marker::EMPTY_START);
    mark(marker::EMPTY_END);
    let v = core::hint::black_box(gait_golden::products::timed_operands());
    before_and_after(&v);
    Ok(())
}

/// Sines timed: the angles are the first `SINES` timed operands read as
/// radians in [-1, 1).
const SINES: usize = marker::SINES;

/// Times the building blocks a straightforward engine would use (the
/// `fixed` crate's multiplies, `cordic::sin_cos`) beside the engine's own
/// sine and cosine, on the same operands: the before and after of the
/// engine's arithmetic.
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

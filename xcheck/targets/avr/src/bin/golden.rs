//! The golden scenarios on the chip: their lines, then each plan, tick
//! and pose timed between markers, the product check and the building
//! blocks (see the crate's documentation).
#![no_std]
#![no_main]

use core::fmt;
use gait_target_avr::{mark, marker, Uart};

#[no_mangle]
pub extern "C" fn main() -> ! {
    gait_target_avr::entry(run)
}

fn run(out: &mut Uart) -> fmt::Result {
    // Validated at compile time: no validation code or stack on the chip.
    gait_target_avr::golden(out, true)?;
    gait_target_avr::timed_poses(&gait_golden::GAIT);
    products(out)
}

/// Writes `M` lines, the 64-bit sums of `mac` over the operands of
/// `gait_golden::products` (every pair of edges on its accumulator, then
/// each timed pair on 0) as two words each, then times `TIMED` Q16.16
/// multiplies (`math::mul`, rounded to nearest) between markers. Not
/// inlined: its operands would stay in the entry's frame under the
/// replay and the timed walks (the stack shares 8 KB with the statics).
#[inline(never)]
fn products(out: &mut Uart) -> fmt::Result {
    use fixed::types::I16F16;
    use gait_golden::products::{edge_accumulator, timed_operands, EDGES};
    let edges = core::hint::black_box(EDGES);
    for &a in &edges {
        for &b in &edges {
            let p = gait_fixed::mac::mac(edge_accumulator(a, b), a, b);
            gait_golden::write_line(
                out,
                gait_golden::protocol::PRODUCT,
                &[(p >> 32) as u32, p as u32],
            )?;
        }
    }
    let v = core::hint::black_box(timed_operands());
    for pair in v.windows(2) {
        let p = gait_fixed::mac::mac(0, pair[0], pair[1]);
        gait_golden::write_line(
            out,
            gait_golden::protocol::PRODUCT,
            &[(p >> 32) as u32, p as u32],
        )?;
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

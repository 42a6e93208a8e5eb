//! The golden scenarios on the chip: their lines, then each plan, tick
//! and pose timed between markers, and the product check (see the
//! crate's documentation). The building blocks are timed in `blocks`.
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
    Ok(())
}

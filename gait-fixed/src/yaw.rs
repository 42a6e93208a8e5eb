//! Yaw of the COM during a cycle (2.3.15) and of the stance feet
//! (2.3.16)-(2.3.17), as binary angles ([`crate::trig::Angle`]): exact
//! wrapping, no drift. Error: 1 angle unit (1.5e-9 rad) per operation.

use crate::config::YawSplit;
use crate::trig::Angle;

/// Left and right stance yaws from the start yaw and the cycle's turn.
pub fn stance(yaw_start: Angle, turn: i32, split: YawSplit) -> (Angle, Angle) {
    // |turn| <= 2^30 (pi/2): 3 turn fits in i64 trivially.
    let t = i64::from(turn);
    let (l, r) = match split {
        YawSplit::Quarter => ((3 * t + 2) >> 2, (t + 2) >> 2),
        YawSplit::Half => ((t + 1) >> 1, (t + 1) >> 1),
    };
    (yaw_start.offset(l as i32), yaw_start.offset(r as i32))
}

/// COM yaw at tick `j` of a cycle: a1 + turn j/(2n), with `fraction` =
/// 2^32/(2n) from validation. |turn| <= 2^30 and j fraction < 2^32: the
/// product is below 2^62.
pub fn com(yaw_start: Angle, turn: i32, j: u16, fraction: u32) -> Angle {
    // j <= 2n < 2^15 and fraction < 2^32, so f = j fraction <= 2^32 + 2n:
    // its high word is 0 or 1, and turn f = turn f_low + 2^32 turn f_high
    // needs one product (the same bits as the i64 product).
    let f = crate::mac::mul_wide(i32::from(j), i64::from(fraction));
    let (high, low) = ((f >> 32) as i32, f as u32);
    let mut p = crate::mac::mac(0, turn, low as i32);
    if low >= 1 << 31 {
        p = p.wrapping_add(i64::from(turn) << 32);
    }
    if high != 0 {
        p = p.wrapping_add(i64::from(turn.wrapping_mul(high)) << 32);
    }
    yaw_start.offset(crate::mac::round_high(p))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The COM yaw is a1 + turn j / (2n) rounded, exactly as the i128
    /// product says, for every tick of cycles of 2..=64 ticks and turns
    /// up to a quarter turn either way.
    #[test]
    fn com_yaw_is_the_exact_fraction_of_the_turn() {
        let mut lcg = gait_types::Lcg::new(0x9e37_79b9);
        for ticks in 2..=64u16 {
            let fraction = ((1u64 << 32) / u64::from(ticks)) as u32;
            for _ in 0..40 {
                let turn = (lcg.next_u32() as i32) >> 1; // |turn| <= 2^30
                for j in 0..=ticks {
                    let p = i128::from(turn) * i128::from(j) * i128::from(fraction);
                    let want = ((p + (1 << 31)) >> 32) as i32;
                    let got = com(Angle(7), turn, j, fraction).minus(Angle(7));
                    assert_eq!(got, want, "{turn} {j} {ticks}");
                }
            }
        }
    }
}

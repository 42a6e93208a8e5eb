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
    // j <= 2n < 2^15 and fraction < 2^32: f <= 2^32 fits the i64 factor.
    let f = crate::mac::mul_wide(i32::from(j), i64::from(fraction));
    let p = crate::mac::mul_wide(turn, f);
    yaw_start.offset(crate::mac::round_high(p))
}

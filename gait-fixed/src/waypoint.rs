//! The waypoint of the next cycle on the circular arc (sec. 2.1, NOTES.md):
//! p' = p + T sinc(theta/2) R(a1 + theta/2) [FS, SS], theta = TS T.
//!
//! Method: the turn in angle units ([`crate::trig`]); R(.) V summed exactly
//! in Q32.32 and kept wide; the factor T sinc(theta/2) in Q2.30 * T; one
//! rounding at the end. Error: below 1 LSB (sin/cos and sinc to 1e-8).
//! Bound: |V| <= 2.3 m/s (the speed limits) so R V in Q32.32 is below 2^34;
//! shifted to Q24 it is below 2^26, and T sinc in Q30 below 2^32: the
//! product stays below 2^58.

use crate::command::Command;
use crate::mac::{mac, mul_wide};
use crate::math::Acc;
use crate::trig::{sinc, Angle};
use crate::vec2::{Fine, Unit, Vec2};
use fixed::types::{I16F16, I2F30};

/// 2 pi in Q4.28, for angle units to radians in Q2.30.
const TWO_PI_Q28: i64 = 1_686_629_713;

/// The heading of the chord from heading `yaw` over a turn of `turn`
/// angle units: a1 + theta/2.
pub fn chord_yaw(yaw: Angle, turn: i32) -> Angle {
    yaw.offset(turn / 2)
}

/// The displacement of the COM over one cycle of `period` with `command`,
/// whose turn is `turn` angle units, along `dir`, the unit vector of
/// [`chord_yaw`], in Q16.16 and in Q8.24 (for the foot solve), each rounded
/// once from the same Q32.32 sum (|chord| below 128 m: at most 2 m/s
/// over 4 s). Always inlined (one caller): its 28 bytes of arguments
/// would not fit AVR's argument registers (docs/AVR-TOOLCHAIN.md).
#[inline(always)]
pub fn chord(period: I16F16, dir: Unit, command: Command, turn: i32) -> (Vec2, Fine) {
    let half = turn / 2;
    // half turn in radians, Q2.30: units * 2 pi / 2^32 * 2^30.
    let x = mac(0, half, TWO_PI_Q28 as i32) >> 30;
    let s = sinc(I2F30::from_bits(x as i32));
    // T sinc in Q30 (i64: up to 4 * 2^30).
    let k = mac(0, period.to_bits(), s.to_bits()) >> 16;
    let (f, sd) = (command.forward, command.side);
    let vx = Acc::ZERO.mul30(f, dir.cos).mul30(sd, -dir.sin).wide();
    let vy = Acc::ZERO.mul30(f, dir.sin).mul30(sd, dir.cos).wide();
    // |v| <= 2^34 (speeds at most 2 m/s), so v >> 8 fits 32 bits.
    let (wx, wy) = (
        mul_wide((vx >> 8) as i32, k) >> 22,
        mul_wide((vy >> 8) as i32, k) >> 22,
    );
    let coarse = |w: i64| Acc::ZERO.add_wide(w).round();
    // Q32.32 to Q8.24, ties up, from the halves (as Acc::round).
    let fine = |w: i64| ((w >> 8) as i32).wrapping_add(((w >> 7) & 1) as i32);
    (
        Vec2::new(coarse(wx), coarse(wy)),
        Fine {
            x: fine(wx),
            y: fine(wy),
        },
    )
}

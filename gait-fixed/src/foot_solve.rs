//! Stance positions from the 2x2 system (2.3.5)-(2.3.14), in the cycle's
//! local frame.
//!
//! With positions taken relative to the COM at the cycle start (x0 = 0), the
//! x0 terms of B (2.3.12)-(2.3.13) vanish and row 1 of A^-1 B is
//! L = m11 xe + m12 ve - (m11 k2 + m12 k1) v0, k1 = c^2 + s^2, k2 = 2cs/w.
//! The right stance follows from the divergent component xi = x + v/w (see
//! the reference engine's `foot_solve`): R = xi_e/(1 - e) - e L - e^2 v0 / (w(1 - e)),
//! e = c + s, for the L actually placed. A stop's L gives the COM the
//! velocity the backward start begins with at T/2 (the reference engine's
//! `foot_solve::left_stopping`): L = (c v0 + v_y n_R)/(w s).
//! Local coordinates keep every product small (the bound of
//! [`crate::math`]) and make the result independent of how far the robot
//! is from the origin.
//! The three functions are always inlined (each has one caller): promoted to
//! values, their vector arguments would not fit AVR's argument registers
//! (docs/AVR-TOOLCHAIN.md). Method: constants from validation, one exact sum of
//! products per component, one rounding. The chord, end velocity and stop
//! offset come in Q8.24 ([`Fine`]): the gains grow as 1/(wT/2)^2 when the
//! pendulum barely moves in a step (m11 = -1/(wT/2)^2 to first order, 100
//! at the smallest phase validation accepts), and would multiply a Q16.16
//! input's 1/2 LSB by that. Error: 1/2 LSB of rounding, the inputs'
//! 2^-9 LSB and each constant's 1/2 LSB times the local inputs (well
//! below 1 m), all times those gains, for L; R follows the rounded L with
//! gain e, so against the reference engine it differs by up to e/2 LSB
//! more (`cargo xcheck report`: stances 4.1 LSB at most for Drake, e =
//! 3.2; the validated class measures small phases per unit of the gain,
//! `amplification` in xcheck's cases).

use crate::gait::FootConstants;
use crate::math::Acc;
use crate::vec2::{Fine, Unit, Vec2};
use fixed::types::I16F16;
use fixed::types::I2F30;

/// Local left stance of a walking cycle: end position `xe` (local), end
/// velocity `ve` (both Q8.24), start velocity `v0`.
#[inline(always)]
pub fn left(k: &FootConstants, xe: &Fine, ve: &Fine, v0: &Vec2) -> Vec2 {
    let [a, b, c] = k.walk_l;
    let axis = |xe: i32, ve: i32, v0: I16F16| Acc::fine2(a, xe, b, ve).mul(c, v0).round();
    Vec2::new(axis(xe.x, ve.x, v0.x), axis(xe.y, ve.y, v0.y))
}

/// Local right stance of a walking cycle given the local left stance `l`.
#[inline(always)]
pub fn right(k: &FootConstants, xe: &Fine, ve: &Fine, l: &Vec2, v0: &Vec2) -> Vec2 {
    let [a, b, c, d] = k.walk_r;
    let axis = |xe: i32, ve: i32, l: I16F16, v0: I16F16| {
        Acc::fine2(a, xe, b, ve).mul(c, l).mul(d, v0).round()
    };
    Vec2::new(axis(xe.x, ve.x, l.x, v0.x), axis(xe.y, ve.y, l.y, v0.y))
}

/// Local left stance of a stop cycle: the COM, starting with velocity
/// `v0`, moves at the steady lateral speed towards the right stance (along
/// `-across`, the right stance's left axis) at T/2 (see the reference
/// engine's `foot_solve::left_stopping`).
#[inline(always)]
pub fn left_stop(k: &FootConstants, across: Unit, v0: &Vec2) -> Vec2 {
    let [a, b] = k.stop_l;
    let axis = |v0: I16F16, n: I2F30| Acc::ZERO.mul(a, v0).mul30(b, n).round();
    Vec2::new(axis(v0.x, across.cos), axis(v0.y, across.sin))
}

//! The limits a real robot needs, applied to each plan and reported in it:
//! the same continuous clamps and the same ZMP check as the reference engine's
//! `limits` module (which also derives the reachable command envelope).
//! Clamps on Q16.16 values are exact, so both engines agree on them bit
//! for bit whenever their inputs agree.

use crate::command::Command;
use crate::gait::Gait;
use crate::math::clamp;
use fixed::types::I16F16;
pub use gait_types::Limits;

/// `wanted` within `max` of zero and within `change` of `previous`, and
/// whether each of the two bounds acted.
fn axis(wanted: I16F16, previous: I16F16, max: I16F16, change: I16F16) -> (I16F16, bool, bool) {
    let (v, speed) = clamp(wanted, -max, max);
    // |previous| <= max <= 2 and change <= 4: the bounds cannot overflow.
    let lo = previous.saturating_sub(change);
    let hi = previous.saturating_add(change);
    let (v, accel) = clamp(v, lo, hi);
    (v, speed, accel)
}

/// The command a cycle uses: `wanted` within the speed limits and within
/// the change limits of the `previous` cycle's command.
pub fn command(gait: &Gait, wanted: Command, previous: Command, acted: &mut Limits) -> Command {
    let c = &gait.config;
    let (forward, fs, fa) = axis(
        wanted.forward,
        previous.forward,
        c.max_forward,
        c.max_forward_change,
    );
    let (side, ss, sa) = axis(wanted.side, previous.side, c.max_side, c.max_side_change);
    let (turn, ts, ta) = axis(wanted.turn, previous.turn, c.max_turn, c.max_turn_change);
    for (limit, hit) in [
        (Limits::FORWARD_SPEED, fs),
        (Limits::FORWARD_ACCEL, fa),
        (Limits::SIDE_SPEED, ss),
        (Limits::SIDE_ACCEL, sa),
        (Limits::TURN_SPEED, ts),
        (Limits::TURN_ACCEL, ta),
    ] {
        acted.flag(limit, hit);
    }
    Command {
        forward,
        side,
        turn,
    }
}

/// Per component, `wanted` where it is nearer zero than `previous` on the
/// same side (or zero where it crosses), else `previous`: the slowing down
/// in `wanted`, nothing else (as the reference engine's).
pub fn slowing_only(previous: Command, wanted: Command) -> Command {
    let axis = |p: I16F16, w: I16F16| {
        if p > I16F16::ZERO {
            w.max(I16F16::ZERO).min(p)
        } else if p < I16F16::ZERO {
            w.min(I16F16::ZERO).max(p)
        } else {
            I16F16::ZERO
        }
    };
    Command {
        forward: axis(previous.forward, wanted.forward),
        side: axis(previous.side, wanted.side),
        turn: axis(previous.turn, wanted.turn),
    }
}

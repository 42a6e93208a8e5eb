//! The limits a real robot needs, applied to each plan and reported in it:
//! the same continuous clamps and the same ZMP check as the reference engine's
//! `limits` module (which also derives the reachable command envelope).
//! Clamps on Q16.16 values are exact, so both engines agree on them bit
//! for bit whenever their inputs agree.

use crate::command::Command;
use crate::config::Gait;
use crate::math::clamp;
use fixed::types::I16F16;

/// The set of limits that acted on a plan (the bits of the reference engine's).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Limits(u16);

impl Limits {
    /// No limit acted.
    pub const NONE: Limits = Limits(0);
    /// |FS| was clamped to max_forward.
    pub const FORWARD_SPEED: Limits = Limits(1 << 0);
    /// |SS| was clamped to max_side.
    pub const SIDE_SPEED: Limits = Limits(1 << 1);
    /// |TS| was clamped to max_turn.
    pub const TURN_SPEED: Limits = Limits(1 << 2);
    /// The change of FS was clamped.
    pub const FORWARD_ACCEL: Limits = Limits(1 << 3);
    /// The change of SS was clamped.
    pub const SIDE_ACCEL: Limits = Limits(1 << 4);
    /// The change of TS was clamped.
    pub const TURN_ACCEL: Limits = Limits(1 << 5);
    /// A foot was moved out to keep the minimum gap.
    pub const FOOT_GAP: Limits = Limits(1 << 6);
    /// The point-mass ZMP leaves a stance foot.
    pub const ZMP: Limits = Limits(1 << 7);
    /// A value of the plan reached the end of the Q16.16 range (+-32 km,
    /// +-32 km/s) and saturated there. Only the fixed engine sets it.
    pub const RANGE: Limits = Limits(1 << 8);

    /// Every limit with its name, in reporting order.
    pub const ALL: [(Limits, &'static str); 9] = [
        (Limits::FORWARD_SPEED, "forward_speed"),
        (Limits::SIDE_SPEED, "side_speed"),
        (Limits::TURN_SPEED, "turn_speed"),
        (Limits::FORWARD_ACCEL, "forward_accel"),
        (Limits::SIDE_ACCEL, "side_accel"),
        (Limits::TURN_ACCEL, "turn_accel"),
        (Limits::FOOT_GAP, "foot_gap"),
        (Limits::ZMP, "zmp"),
        (Limits::RANGE, "range"),
    ];

    /// Whether every limit in `other` is in `self`.
    pub const fn contains(self, other: Limits) -> bool {
        self.0 & other.0 == other.0
    }

    /// Whether no limit acted.
    pub const fn is_empty(self) -> bool {
        self.0 == 0
    }

    /// Adds the limits of `other`.
    pub fn insert(&mut self, other: Limits) {
        self.0 |= other.0;
    }

    /// The raw bits (bit i = `ALL[i]`), the same in both engines.
    pub const fn bits(self) -> u16 {
        self.0
    }

    /// Adds `limit` when `acted`.
    pub fn flag(&mut self, limit: Limits, acted: bool) {
        if acted {
            self.insert(limit);
        }
    }
}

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

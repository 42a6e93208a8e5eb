//! The limits a real robot needs, applied to each plan and reported in it.
//!
//! Every limit is a continuous clamp, so that a value just inside and just
//! outside a limit give nearly the same plan (and the two engines, which
//! round differently, never disagree by more than their rounding):
//!
//! - speed: |FS| <= max_forward, |SS| <= max_side, |TS| <= max_turn;
//! - acceleration: each component changes by at most its `max_*_change`
//!   from one cycle's command to the next;
//! - foot gap: a landing foot keeps at least foot_width + min_foot_gap
//!   between its centre and the other foot's, measured across the landing
//!   foot (its left axis); a foot that would land closer, or across the
//!   other, is moved out along that axis;
//! - ZMP: a check, not a clamp. The point-mass ZMP p + (1 - f^2)(x - p) of
//!   each stance must stay on the foot rectangle. In each foot-frame axis
//!   the COM offset is A e^(wt) + B e^(-wt), whose magnitude is largest at
//!   an end of the stance, so checking the four step ends is exact.
//!
//! # The reachable envelope
//!
//! One cycle moves the COM FS T forward and SS T sideways, and turns it TS T.
//! At the steady state of NOTES.md the left stance lands F/4 and the right
//! 3F/4 ahead of the cycle start, so each foot moves F = FS T per step and
//! the stance offsets from the COM are +-F/4 forward and D/2 (+ the side
//! step) across; the COM reaches its waypoint only if the feet may go there.
//! Forward, the point-mass ZMP sits (1 - f^2) F/4 from the foot centre, so
//! FS <= 2 L / ((1 - f^2) T) keeps it on a foot of length L. Across, the
//! landing foot moves D + |SS| T from the other, which must stay at least
//! foot_width + min_foot_gap, so for side steps towards the stance foot
//! |SS| T <= D - foot_width - min_foot_gap before the gap limit acts, and
//! the lateral ZMP offset (1 - f^2) D/2 must stay below half the foot
//! width. The end velocity needs w D (c - 1) / (2 s) + SS > 0 for the COM
//! to come back to the left foot: [`crate::end_velocity::lateral`].
//! Turning, each stance yaw changes by TS T per cycle, bounded by
//! [`crate::config::MAX_TURN_PER_CYCLE`]. Speed changes take
//! |change| / max_change cycles, rounded up.

use crate::command::Command;
use crate::config::Gait;

/// The set of limits that acted on a plan.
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

    /// The set with these raw bits (unknown bits are dropped).
    pub const fn from_bits(bits: u16) -> Limits {
        Limits(bits & 0x1FF)
    }

    /// The names of the limits that acted.
    pub fn names(self) -> impl Iterator<Item = &'static str> {
        Limits::ALL
            .into_iter()
            .filter(move |(l, _)| self.contains(*l))
            .map(|(_, n)| n)
    }
}

impl core::fmt::Display for Limits {
    /// The names, `;`-separated, empty when none acted.
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        for (i, name) in self.names().enumerate() {
            if i > 0 {
                f.write_str(";")?;
            }
            f.write_str(name)?;
        }
        Ok(())
    }
}

/// Clamps `value` to [lo, hi], flagging `limit` when it acted.
fn clamp(value: f64, lo: f64, hi: f64, limit: Limits, acted: &mut Limits) -> f64 {
    if value > hi {
        acted.insert(limit);
        hi
    } else if value < lo {
        acted.insert(limit);
        lo
    } else {
        value
    }
}

/// The command a cycle uses: `wanted` within the speed limits and within the
/// change limits of the `previous` cycle's command.
///
/// ```
/// use gait_f64::{limits, Command, Config, Limits};
/// let gait = Config::drake().validate().unwrap();
/// let mut acted = Limits::NONE;
/// let c = limits::command(&gait, Command::new(1.0, 0.0, 0.0), Command::ZERO, &mut acted);
/// assert_eq!(c.forward, 0.05);
/// assert!(acted.contains(Limits::FORWARD_SPEED) && acted.contains(Limits::FORWARD_ACCEL));
/// ```
pub fn command(gait: &Gait, wanted: Command, previous: Command, acted: &mut Limits) -> Command {
    let c = gait.config();
    let axis = |w: f64,
                p: f64,
                max: f64,
                change: f64,
                speed: Limits,
                accel: Limits,
                acted: &mut Limits| {
        let v = clamp(w, -max, max, speed, acted);
        clamp(v, p - change, p + change, accel, acted)
    };
    Command {
        forward: axis(
            wanted.forward,
            previous.forward,
            c.max_forward,
            c.max_forward_change,
            Limits::FORWARD_SPEED,
            Limits::FORWARD_ACCEL,
            acted,
        ),
        side: axis(
            wanted.side,
            previous.side,
            c.max_side,
            c.max_side_change,
            Limits::SIDE_SPEED,
            Limits::SIDE_ACCEL,
            acted,
        ),
        turn: axis(
            wanted.turn,
            previous.turn,
            c.max_turn,
            c.max_turn_change,
            Limits::TURN_SPEED,
            Limits::TURN_ACCEL,
            acted,
        ),
    }
}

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
//!   each stance must stay on the foot rectangle shrunk by `zmp_margin` on
//!   every side (validation refuses a margin the nominal stance cannot
//!   keep: `gait_types::nominal_zmp_fits`). In each foot-frame axis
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
//! width less the margin. The end velocity needs w D (c - 1) / (2 s) + SS > 0 for the COM
//! to come back to the left foot: [`crate::end_velocity::lateral`].
//! Turning, each stance yaw changes by TS T per cycle, bounded by
//! [`crate::config::MAX_TURN_PER_CYCLE`]. Speed changes take
//! |change| / max_change cycles, rounded up.

use crate::command::Command;
use crate::gait::Gait;
use crate::real::Real;
pub use gait_types::Limits;

/// Clamps `value` to [lo, hi], flagging `limit` when it acted.
fn clamp(value: Real, lo: Real, hi: Real, limit: Limits, acted: &mut Limits) -> Real {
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
/// assert_eq!(c.forward, gait.config().max_forward_change);
/// assert!(acted.contains(Limits::FORWARD_SPEED) && acted.contains(Limits::FORWARD_ACCEL));
/// ```
pub fn command(gait: &Gait, wanted: Command, previous: Command, acted: &mut Limits) -> Command {
    let c = gait.config();
    // On grid values (the walker's commands and the validated limits are)
    // every sum here is exact, so a ramp lands on its target.
    let axis = |w: Real,
                p: Real,
                max: Real,
                change: Real,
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

/// Per component, `wanted` where it is nearer zero than `previous` on the
/// same side (or zero where it crosses), else `previous`: the slowing down
/// in `wanted`, nothing else.
pub fn slowing_only(previous: Command, wanted: Command) -> Command {
    let axis = |p: Real, w: Real| {
        if p > 0.0 {
            w.max(0.0).min(p)
        } else if p < 0.0 {
            w.min(0.0).max(p)
        } else {
            0.0
        }
    };
    Command {
        forward: axis(previous.forward, wanted.forward),
        side: axis(previous.side, wanted.side),
        turn: axis(previous.turn, wanted.turn),
    }
}

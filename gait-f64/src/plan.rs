//! The plan of one gait cycle: stance poses, waypoint, end velocity and the
//! limits that acted (sec. 2.1-2.3).
//!
//! The plan of cycle k+1 is made at the start of cycle k from the command in
//! effect then and the COM state predicted for the end of cycle k
//! ([`Plan::successor`]); the command therefore acts one cycle later, as in
//! the paper.

use crate::command::Command;
use crate::end_velocity;
use crate::gait::Gait;
use crate::limits::{self, Limits};
use crate::pendulum::{propagate_with, ComState};
use crate::vec2::Vec2;
use crate::waypoint::waypoint;
use crate::yaw;
pub use gait_types::CycleKind;

/// A foot's place on the ground: position and yaw.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Pose {
    /// Centre of the foot (m).
    pub position: Vec2,
    /// Yaw, wrapped to (-pi, pi] (rad).
    pub yaw: f64,
}

/// What the planner needs to know about the cycle before the one it plans.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CycleStart {
    /// Index of the cycle to plan (the first walk's first cycle is 1).
    pub cycle: u32,
    /// The COM state at the start of the cycle to plan.
    pub state: ComState,
    /// COM yaw at that moment (rad).
    pub yaw: f64,
    /// The command of the previous cycle, after limits.
    pub command: Command,
    /// The right stance of the previous cycle: the foot on the ground when
    /// the new left stance lands.
    pub right: Pose,
}

/// The plan of one cycle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Plan {
    /// Index of the cycle.
    pub cycle: u32,
    /// The command used, after limits.
    pub command: Command,
    /// COM state at the cycle's start.
    pub start: ComState,
    /// COM yaw at the start, a1 (rad).
    pub yaw_start: f64,
    /// The turn of the cycle, a2 - a1 = TS T (rad).
    pub turn: f64,
    /// The COM target at the end of the cycle.
    pub waypoint: Vec2,
    /// The COM target velocity at the end of the cycle (2.2.3.1).
    pub end_velocity: Vec2,
    /// Left stance, on the ground during the first half.
    pub left: Pose,
    /// Right stance, on the ground during the second half.
    pub right: Pose,
    /// COM state at mid-cycle, given the stances (2.3.1)-(2.3.2).
    pub mid: ComState,
    /// COM state at the end, given the stances (2.3.3)-(2.3.4): the waypoint
    /// and end velocity whenever no position limit acted. For a stop, the
    /// COM at rest where the backward start ends, a cycle after mid-cycle.
    pub end: ComState,
    /// For a stop cycle, where the left foot lands, a quarter cycle after
    /// mid-cycle.
    pub final_left: Option<Pose>,
    /// The limits that acted.
    pub limits: Limits,
}

impl Plan {
    /// Walk or stop.
    pub fn kind(&self) -> CycleKind {
        if self.final_left.is_some() {
            CycleKind::Stop
        } else {
            CycleKind::Walk
        }
    }

    /// COM yaw at the end, a2, wrapped (rad).
    pub fn yaw_end(&self) -> f64 {
        yaw::wrap(self.yaw_start + self.turn)
    }

    /// What the planner needs for the next cycle, predicted from this plan.
    pub fn successor(&self) -> CycleStart {
        CycleStart {
            cycle: self.cycle.wrapping_add(1),
            state: self.end,
            yaw: self.yaw_end(),
            command: self.command,
            right: self.right,
        }
    }
}

/// Moves `foot` along `across` (a unit vector) so that it is at least
/// `spacing` on the positive side of `other`; returns whether it moved.
fn keep_gap(foot: &mut Vec2, other: Vec2, across: Vec2, spacing: f64) -> bool {
    let gap = (*foot - other).dot(across);
    if gap < spacing {
        *foot += across * (spacing - gap);
        true
    } else {
        false
    }
}

/// Whether the point-mass ZMP of the COM `offsets` from a stance stays on a
/// foot of the configuration with `yaw`, at least `zmp_margin` inside its
/// edges (see [`crate::limits`]).
fn zmp_on_foot(gait: &Gait, yaw: f64, offsets: [Vec2; 2]) -> bool {
    let margin = gait.config().zmp_margin;
    offsets
        .iter()
        .all(|&d| crate::zmp::margin(gait, d, yaw) >= margin)
}

/// Plans the cycle that starts at `from`, heading for `target` (or for a
/// stop when `stopping`): limits, waypoint (2.1), end velocity (2.2),
/// stances (2.3.14), yaws (2.3.16)-(2.3.17), gap and ZMP checks.
///
/// A stopping walker first brings the command to zero at the change
/// limits; the first cycle whose command is zero is the stop cycle.
pub fn plan_cycle(gait: &Gait, from: &CycleStart, target: Command, stopping: bool) -> Plan {
    let c = gait.config();
    let mut acted = Limits::NONE;
    let wanted = if stopping { Command::ZERO } else { target };
    let command = limits::command(gait, wanted, from.command, &mut acted);
    let stop = stopping && command == Command::ZERO;
    let start = from.state;
    let turn = command.turn * c.cycle_time;
    let (yaw_left, yaw_right) = yaw::stance(from.yaw, turn, c.yaw_split);
    let w = gait.omega();
    let (ch, sh) = (gait.cosh(), gait.sinh());
    // A stop cycle's second half is the start step backwards (see
    // `crate::start`): it begins with the COM midway between the right
    // stance and the final left foot, D to the left of it, moving towards
    // the right stance at the steady lateral speed.
    let offset = Vec2::left_of(yaw_right) * (c.foot_separation / 2.0);
    let (waypoint, end_velocity, mut left) = if stop {
        let arrival = -Vec2::left_of(yaw_right) * gait.start().end_speed();
        let l = gait.feet().left_stopping(start, arrival);
        (Vec2::ZERO, Vec2::ZERO, l)
    } else {
        let target = waypoint(start.position, from.yaw, command, c.cycle_time);
        let velocity = end_velocity::world(gait, command, from.yaw + turn);
        let (l, _) = gait.feet().solve(start, ComState::new(target, velocity));
        (target, velocity, l)
    };
    let spacing = gait.min_foot_spacing();
    let across_left = Vec2::left_of(yaw_left);
    let across_right = Vec2::left_of(yaw_right);
    if keep_gap(&mut left, from.right.position, across_left, spacing) {
        acted.insert(Limits::FOOT_GAP);
    }
    let mid = propagate_with(start, left, w, ch, sh);
    // The right stance from the divergent component, so that a moved left
    // stance is made up for within the cycle (see `foot_solve`); a stop's
    // is D/2 to the right of the COM at mid-cycle, where the backward start
    // begins.
    let (right, end) = if stop {
        let right = mid.position - offset;
        let gap = (left - right).dot(across_right);
        acted.flag(Limits::FOOT_GAP, gap < spacing);
        (right, ComState::new(mid.position, Vec2::ZERO))
    } else {
        let right = gait
            .feet()
            .right_reaching(mid, waypoint + end_velocity * (1.0 / w));
        // The right foot must stay to the right of the left: negate the axis.
        let mut mirrored = -right;
        if keep_gap(&mut mirrored, -left, across_right, spacing) {
            acted.insert(Limits::FOOT_GAP);
        }
        let right = -mirrored;
        (right, propagate_with(mid, right, w, ch, sh))
    };
    let left_ok = zmp_on_foot(gait, yaw_left, [start.position - left, mid.position - left]);
    // A stop's right stance carries the backward start, whose ZMP
    // validation checked (`crate::start`).
    let right_ok = stop
        || zmp_on_foot(
            gait,
            yaw_right,
            [mid.position - right, end.position - right],
        );
    if !(left_ok && right_ok) {
        acted.insert(Limits::ZMP);
    }
    // A stop's target is where its COM comes to rest, beside the right stance.
    let waypoint = if stop { mid.position } else { waypoint };
    let final_left = stop.then(|| Pose {
        position: mid.position + offset,
        yaw: yaw_right,
    });
    Plan {
        cycle: from.cycle,
        command,
        start,
        yaw_start: from.yaw,
        turn,
        waypoint,
        end_velocity,
        left: Pose {
            position: left,
            yaw: yaw_left,
        },
        right: Pose {
            position: right,
            yaw: yaw_right,
        },
        mid,
        end,
        final_left,
        limits: acted,
    }
}

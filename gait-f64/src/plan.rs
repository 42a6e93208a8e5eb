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
use crate::real::Real;
use crate::vec2::Vec2;
use crate::walkability;
use crate::waypoint::waypoint;
use crate::yaw;
pub use gait_types::CycleKind;

/// A foot's place on the ground: position and yaw.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Pose {
    /// Centre of the foot (m).
    pub position: Vec2,
    /// Yaw, wrapped to (-pi, pi] (rad).
    pub yaw: Real,
}

/// What the planner needs to know about the cycle before the one it plans.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CycleStart {
    /// Index of the cycle to plan (the first walk's first cycle is 1).
    pub cycle: u32,
    /// The COM state at the start of the cycle to plan.
    pub state: ComState,
    /// COM yaw at that moment (rad).
    pub yaw: Real,
    /// The command of the previous cycle, after limits.
    pub command: Command,
    /// The left stance of the previous cycle (the standing left foot
    /// before the first): where the swing that lands the new left stance
    /// starts.
    pub left: Pose,
    /// The right stance of the previous cycle: the foot on the ground when
    /// the new left stance lands.
    pub right: Pose,
    /// Whether the previous cycle is the start step, whose left foot
    /// swings on the start curve rather than on the pendulum about the
    /// right stance.
    pub after_start: bool,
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
    pub yaw_start: Real,
    /// The turn of the cycle, a2 - a1 = TS T (rad).
    pub turn: Real,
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
    /// How far the left stance (from the right stance before it, along
    /// its across axis) and the right stance (from the left, along its)
    /// were beyond the foot spacing before the foot-gap clamp: negative
    /// when the clamp moved the stance that far (a stop's right stance is
    /// never moved, only flagged). The planner's walkability rules read
    /// them ([`crate::walkability`]).
    pub unclamped_gaps: [Real; 2],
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
    pub fn yaw_end(&self) -> Real {
        yaw::wrap(self.yaw_start + self.turn)
    }

    /// What the planner needs for the next cycle, predicted from this plan.
    pub fn successor(&self) -> CycleStart {
        CycleStart {
            cycle: self.cycle.wrapping_add(1),
            state: self.end,
            yaw: self.yaw_end(),
            command: self.command,
            left: self.left,
            right: self.right,
            after_start: false,
        }
    }
}

/// How far `foot` is beyond `spacing` on the positive side of `other`
/// along `across` (a unit vector), negative when nearer; when `clamp`,
/// moves it along `across` to the spacing if nearer.
fn keep_gap(foot: &mut Vec2, other: Vec2, across: Vec2, spacing: Real, clamp: bool) -> Real {
    let room = (*foot - other).dot(across) - spacing;
    if clamp && room < 0.0 {
        *foot += across * -room;
    }
    room
}

/// Plans the cycle that starts at `from`, heading for `target` (or for a
/// stop when `stopping`): limits, waypoint (2.1), end velocity (2.2),
/// stances (2.3.14), yaws (2.3.16)-(2.3.17), gap and ZMP checks; and only
/// a plan the robot can walk ([`crate::walkability`]) and keep walking.
///
/// A command is taken when its plan is walkable and so are the plans of
/// the two cycles after it keeping the command, none of them moved by the
/// foot-gap clamp (a clamped plan depends on the stances before it, and
/// the steady walk would not yet be reached): the walker starts each
/// cycle where the last plan ended, which is where the command's steady
/// walk passes (2.2), so the second of them is that steady walk, and
/// keeping a command once taken stays walkable in every cycle to come: a
/// command kept from the cycle before is planned once and its own margins
/// checked, which hold from the states the plans predicted; from a
/// measured state, or after a cycle flagged unwalkable, they may not, and
/// the command is then planned as a new one. A new command is tried in
/// order:
///
/// 1. the command within its speed and change limits;
/// 2. for a stop, a walking cycle with the command at zero instead (the
///    stop waits a cycle);
/// 3. the previous cycle's command with as much of the change to the
///    wanted one as keeps every margin walkable, the largest of the shares
///    1, 1/2, 1/4, ... 1/65536: between two commands of the same turn the
///    margins are linear (the reach's concave) in the command, so the
///    share follows from the margins of the previous command's plans and
///    the wanted one's ([`walkability::fraction`]); a change of turn bends
///    them a little, so the plans it gives are checked; when the cycles
///    after the scaled one fail (the wanted plan's own margins failing,
///    theirs were not known) and the change keeps the turn, the share of
///    the scaled change that keeps all three is tried once more;
/// 4. the changes of the wanted command that slow a component down, the
///    other components held: a change that is not walkable in one
///    component (a side step while turning) does not hold up slowing down
///    in the others;
/// 5. the previous command, held, which step 1, 2, 3, 4 or 5 of the cycle
///    before found walkable for good.
///
/// Should the previous command fail (it cannot while the walker starts
/// from the state the plans predict, and validation keeps stepping in
/// place walkable), the closer of 1 and 5 to walkable is walked, flagged
/// `UNWALKABLE`, planned again with the foot-gap clamp. Each step plans
/// three cycles: at most eighteen plans, six candidates (the fallback
/// follows three, and plans once more; the fixed engine's cycles:
/// `cargo xcheck report --targets`). The
/// limits that acted say which way was taken (`WALKABILITY` from 2 on). A
/// stopping walker first brings the command to zero at the change limits;
/// the first cycle whose command is zero is the stop cycle, if walkable.
pub fn plan_cycle(gait: &Gait, from: &CycleStart, target: Command, stopping: bool) -> Plan {
    let mut acted = Limits::NONE;
    let wanted = if stopping { Command::ZERO } else { target };
    let command = limits::command(gait, wanted, from.command, &mut acted);
    let stop = stopping && command == Command::ZERO;
    // A command kept was checked when it was taken, with the two cycles
    // after it, from the states those plans predicted; a walker that
    // starts elsewhere (a measured state, or after a cycle flagged
    // unwalkable) finds out here, and plans as for a new command.
    if command == from.command && !stop {
        let kept = plan_command(gait, from, command, false, true, acted);
        if walkability::margins(gait, from, &kept).keeps() {
            return kept;
        }
    }
    let (plan, margins) = candidate(gait, from, command, stop, false, acted);
    if margins.takes() {
        return plan;
    }
    acted.insert(Limits::WALKABILITY);
    let (plan, margins) = if stop {
        let walk = candidate(gait, from, Command::ZERO, false, false, acted);
        if walk.1.takes() {
            return walk.0;
        }
        walk
    } else {
        (plan, margins)
    };
    let (held, held_margins) = candidate(gait, from, from.command, false, true, acted);
    if held_margins.keeps() {
        let k = walkability::fraction(&held_margins, &margins);
        if k > 0 {
            let scaled = walkability::scale(from.command, plan.command, k);
            let (p, m) = candidate(gait, from, scaled, false, false, acted);
            if m.takes() {
                return p;
            }
            // Its own plan keeps its margins, but the two cycles after it
            // (which the wanted command's margins did not give, as its
            // plan was not walkable) may not: the next cycle's left swing
            // lands the foot the change moved. For a change of the same
            // turn, whose margins are concave in the command, once more
            // with the share of this change that keeps all three. (Not
            // for a change of turn: the turn bends the margins, and a
            // share taken there can leave the command held below the
            // reserve, from where no change is taken.)
            let k = if scaled.turn == from.command.turn {
                walkability::fraction(&held_margins, &m)
            } else {
                0
            };
            if k > 0 {
                let again = walkability::scale(from.command, scaled, k);
                let (p, m) = candidate(gait, from, again, false, false, acted);
                if m.takes() {
                    return p;
                }
            }
        }
        let slower = limits::slowing_only(from.command, plan.command);
        if slower != from.command {
            let (p, m) = candidate(gait, from, slower, false, false, acted);
            if m.takes() {
                return p;
            }
        }
        return held;
    }
    // Not reached while the walker starts each cycle where the last plan
    // ended: the previous command was taken with its next cycles walkable.
    acted.insert(Limits::UNWALKABLE);
    let (closest, m) = if margins.least_now() >= held_margins.least_now() {
        (plan, margins)
    } else {
        (held, held_margins)
    };
    acted.flag(Limits::ZMP, !m.now.zmp_keeps());
    acted.flag(Limits::REACH, !m.now.reach_keeps());
    acted.flag(Limits::JOINT_SPEED, !m.now.joint_speed_keeps());
    // The candidates were planned without the foot-gap clamp.
    let stop = closest.final_left.is_some();
    plan_command(
        gait,
        from,
        closest.command,
        stop,
        true,
        closest.limits.union(acted),
    )
}

/// The plan of `command` from `from`, and the margins of it, of the next
/// cycle keeping the command, and of the one after, which is the steady
/// walk of the command (none for a stop). Not inlined: plan_cycle calls
/// it five times, and five copies of a plan do not fit a small chip.
#[inline(never)]
fn candidate(
    gait: &Gait,
    from: &CycleStart,
    command: Command,
    stop: bool,
    clamp: bool,
    acted: Limits,
) -> (Plan, walkability::Pair) {
    let plan = plan_command(gait, from, command, stop, clamp, acted);
    let margins = walkability::pair(gait, from, &plan);
    (plan, margins)
}

/// The plan of `command` (already within its limits; a stop when `stop`)
/// from `from`, with the limits `acted` so far: one candidate of
/// [`plan_cycle`]. With `clamp`, the foot-gap clamp moves a stance nearer
/// the other foot than the spacing (a command kept, whose gaps may drift
/// by the slack); without, the plan keeps its stances and only measures
/// the gaps ([`Plan::unclamped_gaps`]): a new command must keep them
/// unclamped, and its margins then stay linear in the command, which the
/// scaling of a change relies on ([`walkability::fraction`]). Not inlined,
/// for the same reason.
#[inline(never)]
pub fn plan_command(
    gait: &Gait,
    from: &CycleStart,
    command: Command,
    stop: bool,
    clamp: bool,
    acted: Limits,
) -> Plan {
    let c = gait.config();
    let mut acted = acted;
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
    let left_gap = keep_gap(&mut left, from.right.position, across_left, spacing, clamp);
    let mid = propagate_with(start, left, w, ch, sh);
    // The right stance from the divergent component, so that a moved left
    // stance is made up for within the cycle (see `foot_solve`); a stop's
    // is D/2 to the right of the COM at mid-cycle, where the backward start
    // begins.
    let (right, end, right_gap) = if stop {
        let right = mid.position - offset;
        let gap = (left - right).dot(across_right) - spacing;
        (right, ComState::new(mid.position, Vec2::ZERO), gap)
    } else {
        let right = gait
            .feet()
            .right_reaching(mid, waypoint + end_velocity * (1.0 / w));
        // The right foot must stay to the right of the left: negate the axis.
        let mut mirrored = -right;
        let gap = keep_gap(&mut mirrored, -left, across_right, spacing, clamp);
        let right = -mirrored;
        (right, propagate_with(mid, right, w, ch, sh), gap)
    };
    acted.flag(Limits::FOOT_GAP, left_gap < 0.0 || right_gap < 0.0);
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
        unclamped_gaps: [left_gap, right_gap],
        limits: acted,
    }
}

//! The plan of one gait cycle (sec. 2.1-2.3), as in the reference engine's `plan`:
//! made at the start of cycle k for cycle k+1 from the command then and the
//! COM state predicted for the end of cycle k.
//!
//! All work is in the cycle's local frame (relative to the COM at its
//! start), then moved to the world with saturating additions.
//! Per plan: four sine/cosine pairs (one when the cycle does not turn),
//! one sinc, no division; `cargo xcheck report --targets` counts its
//! cycles and instructions on each chip.

use crate::command::Command;
use crate::gait::Gait;
use crate::limits::Limits;
use crate::pendulum::{self, ComState};
use crate::planning::Planning;
use crate::trig::{turn_units, Angle};
use crate::vec2::{Fine, Unit, Vec2};
use crate::{end_velocity, foot_solve, waypoint, yaw};
use fixed::types::I16F16;
pub use gait_types::CycleKind;

/// A foot's place on the ground: position and yaw.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Pose {
    /// Centre of the foot (m).
    pub position: Vec2,
    /// Yaw.
    pub yaw: Angle,
}

/// What the planner needs to know about the cycle before the one it plans.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct CycleStart {
    /// Index of the cycle to plan.
    pub cycle: u32,
    /// The COM state at the start of the cycle to plan.
    pub state: ComState,
    /// COM yaw at that moment.
    pub yaw: Angle,
    /// The command of the previous cycle, after limits.
    pub command: Command,
    /// The left stance of the previous cycle (the standing left foot
    /// before the first).
    pub left: Pose,
    /// The right stance of the previous cycle.
    pub right: Pose,
    /// Whether the previous cycle is the start step, whose left foot
    /// swings on the start curve rather than on the pendulum about the
    /// right stance.
    pub after_start: bool,
}

/// The plan of one cycle.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Plan {
    /// Index of the cycle.
    pub cycle: u32,
    /// The command used, after limits.
    pub command: Command,
    /// COM state at the cycle's start.
    pub start: ComState,
    /// COM yaw at the start, a1.
    pub yaw_start: Angle,
    /// The turn of the cycle, a2 - a1 = TS T, in angle units (2^32 a turn).
    pub turn: i32,
    /// The COM target at the end of the cycle.
    pub waypoint: Vec2,
    /// The COM target velocity at the end of the cycle (2.2.3.1).
    pub end_velocity: Vec2,
    /// Left stance, on the ground during the first half.
    pub left: Pose,
    /// Right stance, on the ground during the second half.
    pub right: Pose,
    /// COM state at mid-cycle, given the stances.
    pub mid: ComState,
    /// COM state at the end, given the stances.
    pub end: ComState,
    /// For a stop cycle, where the left foot lands, a quarter cycle after
    /// mid-cycle (the backward start, see the walker).
    pub final_left: Option<Pose>,
    /// How far the left and the right stance were beyond the foot spacing
    /// before the foot-gap clamp, negative when it moved them (the
    /// reference engine's `Plan::unclamped_gaps`).
    pub unclamped_gaps: [I16F16; 2],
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

    /// COM yaw at the end, a2.
    pub fn yaw_end(&self) -> Angle {
        self.yaw_start.offset(self.turn)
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
/// along `across`, negative when nearer; when `clamp`, moves it along
/// `across` to the spacing if nearer. Always inlined: its 22 bytes of
/// arguments would not fit AVR's argument registers (docs/AVR-TOOLCHAIN.md).
#[inline(always)]
fn keep_gap(foot: &mut Vec2, other: Vec2, across: Unit, spacing: I16F16, clamp: bool) -> I16F16 {
    let gap = (*foot - other).along(across);
    if clamp && gap < spacing {
        *foot = *foot + Vec2::of_unit(across, spacing.saturating_sub(gap));
    }
    gap.saturating_sub(spacing)
}

/// Plans the cycle that starts at `from`, heading for `target` (or for a
/// stop when `stopping`), as the reference engine's `plan_cycle` does:
/// only a plan that can be walked, and kept walking ([`crate::walkability`]).
/// [`Planning`]'s steps, all in this call.
pub fn plan_cycle(gait: &Gait, from: &CycleStart, target: Command, stopping: bool) -> Plan {
    let mut planning = Planning::new(gait, from, target, stopping);
    loop {
        if let Some(plan) = planning.step(gait) {
            return plan;
        }
    }
}

/// The plan of `command` (already within its limits; a stop when `stop`)
/// from `from`, with the limits `acted` so far: one candidate of
/// [`plan_cycle`] (public for the cost tests);
/// `clamp` as in the reference engine's `plan_command`: whether the
/// foot-gap clamp moves a stance or only measures the gaps.
#[inline(never)]
pub fn plan_command(
    gait: &Gait,
    from: &CycleStart,
    command: Command,
    stop: bool,
    clamp: bool,
    acted: Limits,
) -> Plan {
    let c = &gait.config;
    let mut acted = acted;
    let start = from.state;
    let origin = start.position;
    let v0 = start.velocity;
    let turn = turn_units(command.turn, gait.turn_units_per_rate);
    let (yaw_left, yaw_right) = yaw::stance(from.yaw, turn, c.yaw_split);
    let yaw_end = from.yaw.offset(turn);
    // The four headings share their sine and cosine where they are the
    // same angle (the same bits: a unit vector is a function of its
    // angle): both stances with the Half split, all four when the cycle
    // does not turn.
    let heading_left = Unit::of(yaw_left);
    let heading_right = if yaw_right == yaw_left {
        heading_left
    } else {
        Unit::of(yaw_right)
    };
    let (across_left, across_right) = (heading_left.left(), heading_right.left());
    let offset = Vec2::of_unit(across_right, c.foot_separation / 2);
    let k = &gait.feet;
    // The chord, end velocity and stop offset reach the foot solve in
    // Q8.24: its gains grow as 1/(wT/2)^2 and would multiply a Q16.16
    // rounding by that (crate::foot_solve).
    let ((chord, chord_fine), end_fine) = if stop {
        ((Vec2::ZERO, Fine::ZERO), Fine::ZERO)
    } else {
        // Without a turn, the chord and the end share the stances' heading.
        let (dir, end) = if turn == 0 {
            (heading_left, heading_left)
        } else {
            (
                Unit::of(waypoint::chord_yaw(from.yaw, turn)),
                Unit::of(yaw_end),
            )
        };
        (
            waypoint::chord(c.cycle_time, dir, command, turn),
            end_velocity::world(gait, command, end),
        )
    };
    let end_velocity = end_fine.coarse();
    let local_left = if stop {
        foot_solve::left_stop(k, across_right, &v0)
    } else {
        foot_solve::left(k, &chord_fine, &end_fine, &v0)
    };
    let mut left = origin + local_left;
    let spacing = gait.spacing;
    let left_gap = keep_gap(&mut left, from.right.position, across_left, spacing, clamp);
    let n = gait.ticks_per_step;
    // The first half depends on the left stance alone.
    let mid = pendulum::at(gait, n, &start, &left, &left);
    // A stop's right stance is D/2 to the right of the COM at mid-cycle,
    // where the backward start begins (the reference engine's `start`).
    let (right, end, right_gap) = if stop {
        let right = mid.position - offset;
        let gap = (left - right).along(across_right).saturating_sub(spacing);
        (right, ComState::new(mid.position, Vec2::ZERO), gap)
    } else {
        let local_left = left - origin;
        let local_right = foot_solve::right(k, &chord_fine, &end_fine, &local_left, &v0);
        let mut mirrored = -(origin + local_right);
        let gap = keep_gap(&mut mirrored, -left, across_right, spacing, clamp);
        let right = -mirrored;
        (right, pendulum::at(gait, 2 * n, &start, &left, &right), gap)
    };
    let clamped = left_gap < I16F16::ZERO || right_gap < I16F16::ZERO;
    acted.flag(Limits::FOOT_GAP, clamped);
    let waypoint = if stop { mid.position } else { origin + chord };
    // Saturated values sit at the ends of the range: report them.
    let ends = |v: Vec2| {
        [v.x, v.y]
            .iter()
            .any(|c| *c == I16F16::MAX || *c == I16F16::MIN)
    };
    let saturated = [
        left,
        right,
        waypoint,
        mid.position,
        mid.velocity,
        end.position,
        end.velocity,
    ]
    .into_iter()
    .any(ends);
    acted.flag(Limits::RANGE, saturated);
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

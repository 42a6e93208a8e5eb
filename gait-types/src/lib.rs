//! What the two gait engines share, word for word: the configuration's
//! fields and the ranges they are accepted in, why a configuration is
//! refused, which limits acted on a plan, what the walker is doing and why
//! it refused a request.
//!
//! `no_std`, no floats. Both `gait-fixed` and `gait-f64` re-export these
//! types, so a program that drives both compares their decisions with `==`.
//!
//! # The grid
//!
//! A configuration is judged on the Q16.16 grid (2^-16 of its unit): the
//! fixed engine holds nothing finer, and the reference engine rounds every
//! value to its nearest grid point before it checks or uses it. Both
//! engines therefore accept and refuse the same configurations, for the
//! same field and reason. Where a check compares several values (the feet's
//! spacing, the tick dividing the step), it refuses only when no values
//! that round to the given ones would pass: each grid value stands for
//! every number within half a unit of it.
#![no_std]
#![forbid(unsafe_code)]

mod body;
mod config;
mod lcg;
mod limits;
mod walk;

pub use body::{servo_position, Direction, Joint, JointSet, JOINT_COLUMNS};
pub use config::{
    nominal_zmp_fits, spacing_fits, tick_divides, tick_micros, ticks_per_step, ConfigError, Field,
    Reason, YawSplit, MAX_TICKS_PER_STEP, PHASE_RANGE,
};
pub use lcg::Lcg;
pub use limits::{Limits, LEG_REACH_RESERVE, REACH_MARGIN, WALKABLE_SLACK};
pub use walk::{Activity, Axis, CycleKind, Events, Mode, Phase, Side, Support, WalkError};

/// One unit of the grid, as a power of two: values are multiples of
/// 2^-`GRID_BITS` (15.3 µm, 15.3 µs, 15.3 µrad/s).
pub const GRID_BITS: u32 = 16;

//! The reference gait generator: the linear inverted pendulum planner of
//! "Humanoid Robot Gait Generator: Foot Steps Calculation for Trajectory
//! Following" (Garton, Bugmann et al., Plymouth University), in f64.
//!
//! It is written to read like the paper, one module per section, with the
//! paper's equation numbers in the doc comments, and is the yardstick for
//! every error figure of the fixed-point engine `gait-fixed`, which has
//! the same pipeline, module names and public names. Conventions (frames,
//! signs, the paper's typos) follow `shared/paper/NOTES.md`.
//!
//! # The pipeline
//!
//! 1. [`Config::validate`], once: each value at its Q16.16 grid point
//!    against its range, the checks between values (`gait-types`), then
//!    what depends only on the configuration ([`gait`]: omega of sec. 1.3,
//!    cosh and sinh of omega T/2, the foot matrices of [`foot_solve`]
//!    (2.3.5)-(2.3.14), the start curve of [`start`], sec. 2.5), into a
//!    [`Gait`] that cannot be invalid.
//! 2. [`plan_cycle`], once a cycle ([`plan`]): the command within its
//!    [`limits`], the [`waypoint`] on the arc (sec. 2.1), the
//!    [`end_velocity`] (sec. 2.2), the stances of the [`foot_solve`]
//!    (2.3.14), their [`yaw`]s (2.3.16)-(2.3.17), the foot gap and the
//!    [`zmp`] check, into a [`Plan`] with the [`Limits`] that acted.
//! 3. [`Walker::tick`], once a control period ([`walker`]): the COM on the
//!    [`pendulum`] (2.3.1)-(2.3.4), the [`swing`] foot (sec. 2.4), the
//!    start and stop steps, into a [`Sample`].
//!
//! ```
//! use gait_f64::{Command, Config, Phase, Walker};
//! let gait = Config::drake().validate().unwrap();
//! let mut walker = Walker::new(&gait);
//! walker.command(Command::new(0.14, 0.0, 0.0)).unwrap();
//! walker.start().unwrap();
//! let mut plans = 0;
//! for _ in 0..400 {
//!     plans += walker.tick().plan.is_some() as u32;
//! }
//! walker.stop().unwrap();
//! while walker.phase() != Phase::Standing {
//!     walker.tick();
//! }
//! assert_eq!(plans, 20);
//! ```
#![no_std]

// The unit tests are the f64 build's (their tolerances are f64's); the
// f32 build, gait-f32, is held to it by xcheck/tests/f32.rs.
#[cfg(all(test, not(feature = "f32")))]
extern crate std;

pub mod body;
pub mod command;
pub mod config;
mod derive;
pub mod end_velocity;
pub mod foot_solve;
pub mod gait;
pub mod joint_room;
pub mod joint_speed;
pub mod leg;
pub mod limits;
pub mod pendulum;
pub mod plan;
pub mod reach;
pub mod real;
pub mod start;
pub mod swing;
pub mod vec2;
pub mod walkability;
pub mod walker;
pub mod waypoint;
pub mod yaw;
pub mod zmp;

pub use body::{BodyPose, LegPose};
pub use command::{Axis, Command};
pub use config::{Body, Config, ConfigError, Field, Reason, YawSplit, MAX_TICKS_PER_STEP};
pub use gait::Gait;
pub use limits::Limits;
pub use pendulum::ComState;
pub use plan::{plan_cycle, CycleKind, CycleStart, Plan, Pose};
pub use real::Real;
pub use swing::Foot;
pub use vec2::Vec2;
pub use walker::{Events, Phase, Sample, Side, Support, Tick, WalkError, Walker};

#[cfg(all(test, not(feature = "f32")))]
mod tests;

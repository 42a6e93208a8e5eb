//! The reference gait generator: the linear inverted pendulum planner of
//! "Humanoid Robot Gait Generator: Foot Steps Calculation for Trajectory
//! Following" (Garton, Bugmann et al., Plymouth University), in f64.
//!
//! It is written to read like the paper, one module per section, with the
//! paper's equation numbers in the doc comments, and is the yardstick for
//! every error figure of the fixed-point engine `gait-fixed`. Conventions
//! (frames, signs, the paper's typos) follow `shared/paper/NOTES.md`.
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
//! assert!(plans >= 19);
//! ```
#![no_std]

#[cfg(test)]
extern crate std;

pub mod command;
pub mod config;
pub mod end_velocity;
pub mod foot_solve;
pub mod limits;
pub mod pendulum;
pub mod plan;
pub mod start;
pub mod swing;
pub mod vec2;
pub mod walker;
pub mod waypoint;
pub mod yaw;
pub mod zmp;

pub use command::{Axis, Command};
pub use config::{Config, ConfigError, Field, Gait, Reason, YawSplit};
pub use limits::Limits;
pub use pendulum::ComState;
pub use plan::{plan_cycle, CycleKind, CycleStart, Plan, Pose};
pub use swing::Foot;
pub use vec2::Vec2;
pub use walker::{Phase, Sample, Support, Tick, WalkError, Walker};

#[cfg(test)]
mod tests;

//! The gait engine for FPU-less microcontrollers: the linear inverted
//! pendulum planner of the workspace's reference engine, in Q16.16 fixed point.
//!
//! `no_std`, no allocation, no floating point, no panics, and the same
//! bits on every target: all arithmetic is on integers of fixed width
//! (never `usize`-dependent), products are exact in 64 bits and rounded
//! once to nearest ([`math`]), headings are binary angles that wrap
//! exactly ([`trig`]). Everything that depends only on the configuration is
//! computed once by [`Config::validate`] ([`wide`]); a plan then needs four
//! sine/cosine pairs and no division, a tick only products and table reads
//! (instruction counts: `cargo xcheck report --targets`).
//!
//! ```
//! use fixed::types::I16F16;
//! use gait_fixed::{Command, Config, Phase, Walker};
//! let gait = Config::drake().validate().unwrap();
//! let mut walker = Walker::new(&gait);
//! walker.command(Command::new(I16F16::lit("0.14"), I16F16::ZERO, I16F16::ZERO)).unwrap();
//! walker.start().unwrap();
//! for _ in 0..400 {
//!     walker.tick();
//! }
//! walker.stop().unwrap();
//! while walker.phase() != Phase::Standing {
//!     walker.tick();
//! }
//! ```
#![no_std]
// Unsafe only for the AVR product's inline assembly (`mac`).
#![deny(unsafe_code)]
#![cfg_attr(target_arch = "avr", feature(asm_experimental_arch))]

#[cfg(test)]
extern crate std;

pub mod avr;
pub mod command;
pub mod config;
mod derive;
pub mod end_velocity;
pub mod foot_solve;
pub mod limits;
pub mod mac;
pub mod math;
pub mod pendulum;
pub mod plan;
pub mod start;
pub mod swing;
pub mod trig;
pub mod vec2;
pub mod walker;
pub mod waypoint;
pub mod wide;
pub mod yaw;
pub mod zmp;

pub use command::{Axis, Command};
pub use config::{Config, ConfigError, Field, Gait, Reason, YawSplit};
pub use limits::Limits;
pub use pendulum::ComState;
pub use plan::{plan_cycle, CycleKind, CycleStart, Plan, Pose};
pub use swing::Foot;
pub use trig::Angle;
pub use vec2::Vec2;
pub use walker::{Phase, Sample, Support, Tick, WalkError, Walker};

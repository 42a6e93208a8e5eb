//! The gait engine for FPU-less microcontrollers: the linear inverted
//! pendulum planner of the workspace's reference engine (the paper's
//! equations as written), in Q16.16 fixed point.
//!
//! `no_std`, no allocation, no floating point, no panics, and the same
//! bits on every target: all arithmetic is on integers of fixed width
//! (never `usize`-dependent), products are exact in 64 bits and rounded
//! once to nearest, headings are binary angles that wrap exactly.
//!
//! # The pipeline
//!
//! 1. **[`Config::validate`]**, once (at compile time, for a firmware
//!    whose configuration is fixed): each value against its range, then
//!    the checks between values (the vocabulary crate `gait-types` says
//!    how each decides), then everything that depends only on the
//!    configuration, in 60-fraction-bit arithmetic rounded once to
//!    Q16.16: omega (sec. 1.3), cosh and sinh of omega T/2, the foot-solve
//!    constants (2.3.5)-(2.3.14), the pendulum and swing tables on the
//!    tick grid, the start curve (sec. 2.5). The result is a [`Gait`],
//!    which cannot be invalid; a refusal is a [`ConfigError`] naming the
//!    [`Field`] and the [`Reason`].
//! 2. **[`plan_cycle`]**, once a cycle (inside [`Walker::tick`]; or as
//!    [`Planning`]'s steps, a few walkability margins a tick, inside
//!    [`SpreadWalker::tick`], for a control period too short for a whole
//!    plan): the command within its speed and change limits, the waypoint
//!    on the arc (sec. 2.1), the end velocity (sec. 2.2), the stances from
//!    the foot solve (2.3.14), their yaws (2.3.16)-(2.3.17), the foot gap
//!    and the walkability rules. The result is a [`Plan`], with the
//!    [`Limits`] that acted. Four sine/cosine pairs and no division for
//!    each candidate plan.
//! 3. **[`Walker::tick`]**, once a control period: the COM on the pendulum
//!    of its stance (2.3.1)-(2.3.4), the swing foot (sec. 2.4), the start
//!    and stop steps (sec. 2.5), from the tables. The result is a
//!    [`Tick`]: the [`Sample`] a robot drives its legs from (COM, feet,
//!    ZMP, what the walker is doing) and the plan, when one was made.
//!
//! [`Walker::command`], [`Walker::start`] and [`Walker::stop`] steer it;
//! a refused request is a [`WalkError`] and changes nothing.
//!
//! # The whole path
//!
//! ```
//! use fixed::types::I16F16;
//! use gait_fixed::{Command, Config, Gait, Phase, Walker};
//!
//! // Validated when the firmware is compiled: neither the validation
//! // code nor its stack reach the chip.
//! static GAIT: Gait = match Config::drake().validate() {
//!     Ok(g) => g,
//!     Err(_) => panic!("invalid gait configuration"),
//! };
//!
//! let mut walker = Walker::new(&GAIT);
//! walker
//!     .command(Command::new(I16F16::lit("0.14"), I16F16::ZERO, I16F16::ZERO))
//!     .unwrap();
//! walker.start().unwrap();
//! let mut plans = 0;
//! for _ in 0..400 {
//!     // Every GAIT.tick() seconds, from a timer.
//!     let tick = walker.tick();
//!     let _servo_targets = (tick.sample.left, tick.sample.right, tick.sample.com);
//!     plans += u32::from(tick.plan.is_some());
//! }
//! walker.stop().unwrap();
//! while walker.phase() != Phase::Standing {
//!     walker.tick();
//! }
//! assert_eq!(plans, 20);
//! ```
//!
//! Everything else the crate contains (the arithmetic kernels, the
//! tables, the per-section modules) is hidden from these pages: xcheck's
//! cross-check, the benches and the firmware tests reach it, and it may
//! change without notice. Each module's source says its method and its
//! measured error; `docs/AVR-TOOLCHAIN.md` says what the AVR toolchain
//! gets wrong and where the code avoids it.
#![no_std]
// Unsafe only for the AVR product's inline assembly (`mac`).
#![deny(unsafe_code)]
#![cfg_attr(target_arch = "avr", feature(asm_experimental_arch))]

#[cfg(test)]
extern crate std;

pub mod arc;
pub mod body;
#[doc(hidden)]
pub mod command;
#[doc(hidden)]
pub mod config;
#[doc(hidden)]
pub mod count;
mod derive;
#[doc(hidden)]
pub mod end_velocity;
#[doc(hidden)]
pub mod foot_solve;
#[doc(hidden)]
pub mod gait;
mod joint_room;
pub mod joint_speed;
pub mod leg;
#[doc(hidden)]
pub mod limits;
#[doc(hidden)]
pub mod mac;
#[doc(hidden)]
pub mod math;
#[doc(hidden)]
pub mod pendulum;
#[doc(hidden)]
pub mod plan;
pub mod planning;
mod progmem;
pub mod reach;
#[doc(hidden)]
pub mod stance;
#[doc(hidden)]
pub mod start;
mod steady;
#[doc(hidden)]
pub mod swing;
#[doc(hidden)]
pub mod trig;
#[doc(hidden)]
pub mod vec2;
#[doc(hidden)]
pub mod walkability;
#[doc(hidden)]
pub mod walker;
#[doc(hidden)]
pub mod waypoint;
#[doc(hidden)]
pub mod wide;
#[doc(hidden)]
pub mod yaw;
#[doc(hidden)]
pub mod zmp;

pub use body::{BodyPose, LegPose};
pub use command::{Axis, Command};
pub use config::{Body, Config, ConfigError, Field, Reason, YawSplit, MAX_TICKS_PER_STEP};
pub use gait::Gait;
pub use limits::Limits;
pub use pendulum::ComState;
pub use plan::{plan_cycle, CycleKind, CycleStart, Plan, Pose};
pub use planning::Planning;
pub use swing::Foot;
pub use trig::Angle;
pub use vec2::Vec2;
pub use walker::{Events, Phase, Sample, Side, SpreadWalker, Support, Tick, WalkError, Walker};

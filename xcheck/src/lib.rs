//! The project's tools around the two gait engines, one unit per job:
//!
//! - [`walk`]: the main job, `cargo xcheck walk`: a scenario file in, the
//!   walk of either engine out as footsteps, trajectories and plots;
//! - [`crosscheck`]: gait-fixed measured against gait-f64 (cases,
//!   comparisons, the error budget, the report, the engines' contract);
//! - [`ci`]: the firmware on the chips (QEMU, simavr), the fuzz runs, and
//!   `cargo xcheck ci`, which runs every check.
//!
//! The binary `xcheck` (run as `cargo xcheck <command>`) has the commands
//! `walk`, `report`, `fuzz`, `profile` and `ci`.

#[cfg(feature = "tools")]
pub mod ci;
pub mod crosscheck;
pub mod walk;

/// The README's examples, run as doctests.
#[cfg(doctest)]
#[doc = include_str!("../../README.md")]
pub struct ReadmeDoctests;

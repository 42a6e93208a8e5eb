//! Cross-checks and tools for the gait engines: scenario files, the `walk`
//! tool's outputs, and the CI runner.
//!
//! The binary `xcheck` (run as `cargo xcheck <command>`) has the commands
//! `walk` and `ci`.

pub mod avr;
pub mod budget;
pub mod cases;
pub mod ci;
pub mod compare;
pub mod contract;
pub mod convert;
pub mod engine;
pub mod fuzz;
pub mod output;
pub mod plot;
pub mod record;
pub mod report;
pub mod scenario;
pub mod summary;
pub mod targets;
pub mod walk;

/// The README's examples, run as doctests.
#[cfg(doctest)]
#[doc = include_str!("../../README.md")]
pub struct ReadmeDoctests;

//! gait-fixed against gait-f64: the same inputs through both engines
//! ([`cases`]), compared per cycle and free-running ([`compare`], exact
//! conversions in [`convert`]), held to `budget.toml` ([`budget`]) and
//! written up by [`report`]; [`contract`] holds the two engines to one
//! verdict on every configuration; [`walkable`] measures a walk's ZMP
//! margin and foot gaps with geometry of its own.

#[cfg(feature = "tools")]
pub mod baseline;
pub mod budget;
pub mod cases;
pub mod compare;
pub mod contract;
pub mod convert;
#[cfg(feature = "tools")]
pub mod report;
pub mod walkable;

use gait_f64::{Axis, Config, ConfigError};
use std::fmt;

/// Why a cross-check could not run, or found the engines apart.
#[derive(Clone, Debug, PartialEq)]
pub enum Error {
    /// One engine refused a configuration the other accepted, or the
    /// configuration a case needs: which engine (`fixed`, `f64`), and why.
    Refused {
        /// The engine.
        engine: &'static str,
        /// Its verdict.
        error: ConfigError,
    },
    /// Both engines refused the configuration, alike.
    BothRefused(ConfigError),
    /// The two engines' verdicts on a configuration differ.
    Verdicts {
        /// The fixed engine's.
        fixed: Option<ConfigError>,
        /// The reference's.
        reference: Option<ConfigError>,
        /// The configuration.
        config: Box<Config>,
    },
    /// A command component is not finite.
    NotFinite(Axis),
    /// `budget.toml` is malformed or lacks a value.
    Budget(String),
    /// A walk the check needs went apart on a discrete decision.
    Desync(String),
    /// A report's file could not be written.
    Write {
        /// The file.
        path: std::path::PathBuf,
        /// The error.
        reason: String,
    },
    /// The chips' runs failed, or a firmware is not bit-exact.
    #[cfg(feature = "tools")]
    Chips(crate::ci::Error),
    /// Figures over their budget (`report.md` lists them).
    OverBudget,
    /// Figures grew past the baseline's thresholds: how many.
    Regressed(usize),
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::Refused { engine, error } => write!(f, "{engine}: {error}"),
            Error::BothRefused(e) => write!(f, "both: {e}"),
            Error::Verdicts {
                fixed,
                reference,
                config,
            } => write!(
                f,
                "verdicts differ: fixed {fixed:?}, f64 {reference:?} for {config:?}"
            ),
            Error::NotFinite(a) => write!(f, "{} is not finite", a.name()),
            Error::Budget(m) => write!(f, "budget.toml: {m}"),
            Error::Desync(m) => write!(f, "desynchronised: {m}"),
            Error::Write { path, reason } => write!(f, "{}: {reason}", path.display()),
            #[cfg(feature = "tools")]
            Error::Chips(e) => write!(f, "report: {e}"),
            Error::OverBudget => f.write_str("report: figures over budget (see report.md)"),
            Error::Regressed(n) => write!(
                f,
                "report: {n} figure(s) regressed against xcheck/baseline.json (see report.md; a change that means it updates the baseline with --update-baseline)"
            ),
        }
    }
}

impl std::error::Error for Error {}

//! `xcheck/budget.toml`: the allowed error of each quantity.

use crate::compare::{Quantity, LSB};
use serde::Deserialize;
use std::collections::BTreeMap;

/// The budget of one class and kind, in LSB by quantity key.
pub type Limits = BTreeMap<String, f64>;

/// One class of cases.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Class {
    /// Per-cycle limits.
    pub per_cycle: Limits,
    /// Free-running limits.
    pub free_running: Limits,
}

/// The drift limit.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Drift {
    /// Cycles walked.
    pub cycles: u32,
    /// Largest COM distance between the engines (m).
    pub max_m: f64,
}

/// The whole budget.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Budget {
    /// The Drake configuration.
    pub drake: Class,
    /// Configurations across the envelope.
    pub envelope: Class,
    /// Configurations across all that validation accepts.
    pub validated: Class,
    /// The long-walk drift.
    pub drift: Drift,
}

/// The committed budget file.
pub const FILE: &str = include_str!("../budget.toml");

impl Budget {
    /// Parses the committed budget; every quantity must have a value.
    pub fn load() -> Result<Budget, String> {
        let b: Budget = toml::from_str(FILE).map_err(|e| format!("budget.toml: {e}"))?;
        for (name, limits) in [
            ("drake.per_cycle", &b.drake.per_cycle),
            ("drake.free_running", &b.drake.free_running),
            ("envelope.per_cycle", &b.envelope.per_cycle),
            ("envelope.free_running", &b.envelope.free_running),
            ("validated.per_cycle", &b.validated.per_cycle),
            ("validated.free_running", &b.validated.free_running),
        ] {
            for q in Quantity::ALL {
                if !limits.contains_key(q.key()) {
                    return Err(format!("budget.toml: {name} has no {}", q.key()));
                }
            }
        }
        Ok(b)
    }
}

/// The limit of `q` in `limits`, in SI units.
pub fn si(limits: &Limits, q: Quantity) -> f64 {
    limits.get(q.key()).copied().unwrap_or(0.0) * LSB
}

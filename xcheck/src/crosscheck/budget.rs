//! `xcheck/budget.toml`: the allowed error of each quantity.

use crate::crosscheck::compare::{Errors, Quantity, LSB};
use crate::crosscheck::Error;
use serde::Deserialize;
use std::collections::BTreeMap;

/// The budget of one class and kind: the largest allowed error of each
/// quantity, in LSB, by quantity key.
pub type Maxima = BTreeMap<String, f64>;

/// One class of cases.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Class {
    /// Per-cycle limits.
    pub per_cycle: Maxima,
    /// Free-running limits.
    pub free_running: Maxima,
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

/// The most one call may cost (`gait_fixed::count`).
#[derive(Clone, Copy, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Counted {
    /// Exact 32x32->64 products.
    pub products: u32,
    /// Reads of the per-tick tables.
    pub table_reads: u32,
    /// Sine/cosine pairs.
    pub sin_cos: u32,
}

impl Counted {
    /// As the engine's counts.
    pub fn counts(&self) -> gait_fixed::count::Counts {
        gait_fixed::count::Counts {
            products: self.products,
            table_reads: self.table_reads,
            sin_cos: self.sin_cos,
        }
    }
}

/// The cost maxima of gait-fixed, for every input.
#[derive(Clone, Copy, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Cost {
    /// One candidate plan (`gait_fixed::plan::plan_command`).
    pub plan_command: Counted,
    /// The walkability margins of one plan (`gait_fixed::walkability::margins`).
    pub margins: Counted,
    /// `plan_cycle`: up to fifteen candidates and their margins.
    pub plan: Counted,
    /// A tick that does not plan.
    pub tick: Counted,
    /// A whole tick that plans.
    pub planning_tick: Counted,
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
    /// What a plan and a tick may cost.
    pub cost: Cost,
}

/// The committed budget file.
pub const FILE: &str = include_str!("../../budget.toml");

impl Budget {
    /// Parses the committed budget; every quantity must have a value.
    pub fn load() -> Result<Budget, Error> {
        let b: Budget = toml::from_str(FILE).map_err(|e| Error::Budget(e.to_string()))?;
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
                    return Err(Error::Budget(format!("{name} has no {}", q.key())));
                }
            }
        }
        Ok(b)
    }
}

/// The largest allowed error of `q` in `maxima`, in SI units.
pub fn si(maxima: &Maxima, q: Quantity) -> f64 {
    maxima.get(q.key()).copied().unwrap_or(0.0) * LSB
}

/// Whether the largest error of `q` in `errors` is within `maxima`.
pub fn within(errors: &Errors, maxima: &Maxima, q: Quantity) -> bool {
    errors.get(q).max() <= si(maxima, q) + 1e-12
}

/// A figure over its budget.
#[derive(Clone, Debug, PartialEq)]
pub struct Over {
    /// Which quantity.
    pub quantity: Quantity,
    /// Its largest error (SI units).
    pub measured: f64,
    /// Its budget (SI units).
    pub allowed: f64,
    /// Where the largest error happened.
    pub worst: String,
}

impl std::fmt::Display for Over {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{}: {:.2} LSB over the budget of {:.0} at {}",
            self.quantity.key(),
            self.measured / LSB,
            self.allowed / LSB,
            self.worst
        )
    }
}

/// Every quantity of `errors` within `maxima`, or the first that is not:
/// the one check the report, the property tests, the regressions and the
/// fuzz target make.
pub fn check(errors: &Errors, maxima: &Maxima) -> Result<(), Over> {
    for q in Quantity::ALL {
        if !within(errors, maxima, q) {
            let st = errors.get(q);
            return Err(Over {
                quantity: q,
                measured: st.max(),
                allowed: si(maxima, q),
                worst: st.worst,
            });
        }
    }
    Ok(())
}

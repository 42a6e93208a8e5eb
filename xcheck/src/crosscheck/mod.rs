//! gait-fixed against gait-f64: the same inputs through both engines
//! ([`cases`]), compared per cycle and free-running ([`compare`], exact
//! conversions in [`convert`]), held to `budget.toml` ([`budget`]) and
//! written up by [`report`]; [`contract`] holds the two engines to one
//! verdict on every configuration.

pub mod budget;
pub mod cases;
pub mod compare;
pub mod contract;
pub mod convert;
#[cfg(feature = "tools")]
pub mod report;

//! The robot's configuration in Q16.16, and its validation into a [`crate::Gait`]
//! that cannot be invalid.
//!
//! Every constant the planner and the tick use is derived here once, in the
//! 60-fractional-bit arithmetic of [`crate::wide`], and rounded to Q16.16:
//! each is within 1/2 LSB of its exact value for these inputs (the tests of
//! `xcheck` check them against the reference engine). The plan and the tick then
//! need no division, no square root and no hyperbolic function.

use fixed::types::I16F16;
pub use gait_types::{ConfigError, Field, Reason, YawSplit, MAX_TICKS_PER_STEP, PHASE_RANGE};

/// Plain configuration values, Q16.16 in SI units: one per [`Field`] (see
/// there for each value's meaning and range), and the yaw split.
///
/// ```
/// use gait_fixed::{Config, Field};
/// let mut c = Config::drake();
/// c.set(Field::CycleTime, fixed::types::I16F16::lit("0.6"));
/// assert_eq!(c.get(Field::CycleTime), c.cycle_time);
/// let gait = Config::drake().validate().unwrap();
/// assert_eq!(gait.ticks_per_step(), 10);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[allow(missing_docs)]
pub struct Config {
    pub com_height: I16F16,
    pub gravity: I16F16,
    pub omega_factor: I16F16,
    pub cycle_time: I16F16,
    pub tick: I16F16,
    pub foot_separation: I16F16,
    pub step_height: I16F16,
    pub yaw_split: YawSplit,
    pub foot_length: I16F16,
    pub foot_width: I16F16,
    pub min_foot_gap: I16F16,
    pub max_forward: I16F16,
    pub max_side: I16F16,
    pub max_turn: I16F16,
    pub max_forward_change: I16F16,
    pub max_side_change: I16F16,
    pub max_turn_change: I16F16,
    pub zmp_margin: I16F16,
}

impl Default for Config {
    fn default() -> Self {
        Config::drake()
    }
}

impl Config {
    /// The Drake robot of the paper, with a 25 ms tick (as in the reference engine).
    pub const fn drake() -> Self {
        Config {
            com_height: const { I16F16::lit("0.225") },
            gravity: const { I16F16::lit("9.81") },
            omega_factor: const { I16F16::lit("0.7") },
            cycle_time: const { I16F16::lit("0.5") },
            tick: const { I16F16::lit("0.025") },
            foot_separation: const { I16F16::lit("0.09") },
            step_height: const { I16F16::lit("0.03") },
            yaw_split: YawSplit::Quarter,
            foot_length: const { I16F16::lit("0.10") },
            foot_width: const { I16F16::lit("0.06") },
            min_foot_gap: const { I16F16::lit("0.01") },
            max_forward: const { I16F16::lit("0.3") },
            max_side: const { I16F16::lit("0.03") },
            max_turn: const { I16F16::lit("0.5") },
            max_forward_change: const { I16F16::lit("0.05") },
            max_side_change: const { I16F16::lit("0.05") },
            max_turn_change: const { I16F16::lit("0.25") },
            zmp_margin: const { I16F16::lit("0.004") },
        }
    }

    /// The value of `field`.
    pub const fn get(&self, field: Field) -> I16F16 {
        *self.slot(field)
    }

    /// Sets the value of `field` (checked by [`Config::validate`]).
    pub fn set(&mut self, field: Field, value: I16F16) {
        *self.slot_mut(field) = value;
    }

    const fn slot(&self, field: Field) -> &I16F16 {
        match field {
            Field::ComHeight => &self.com_height,
            Field::Gravity => &self.gravity,
            Field::OmegaFactor => &self.omega_factor,
            Field::CycleTime => &self.cycle_time,
            Field::Tick => &self.tick,
            Field::FootSeparation => &self.foot_separation,
            Field::StepHeight => &self.step_height,
            Field::FootLength => &self.foot_length,
            Field::FootWidth => &self.foot_width,
            Field::MinFootGap => &self.min_foot_gap,
            Field::MaxForward => &self.max_forward,
            Field::MaxSide => &self.max_side,
            Field::MaxTurn => &self.max_turn,
            Field::MaxForwardChange => &self.max_forward_change,
            Field::MaxSideChange => &self.max_side_change,
            Field::MaxTurnChange => &self.max_turn_change,
            Field::ZmpMargin => &self.zmp_margin,
        }
    }

    fn slot_mut(&mut self, field: Field) -> &mut I16F16 {
        match field {
            Field::ComHeight => &mut self.com_height,
            Field::Gravity => &mut self.gravity,
            Field::OmegaFactor => &mut self.omega_factor,
            Field::CycleTime => &mut self.cycle_time,
            Field::Tick => &mut self.tick,
            Field::FootSeparation => &mut self.foot_separation,
            Field::StepHeight => &mut self.step_height,
            Field::FootLength => &mut self.foot_length,
            Field::FootWidth => &mut self.foot_width,
            Field::MinFootGap => &mut self.min_foot_gap,
            Field::MaxForward => &mut self.max_forward,
            Field::MaxSide => &mut self.max_side,
            Field::MaxTurn => &mut self.max_turn,
            Field::MaxForwardChange => &mut self.max_forward_change,
            Field::MaxSideChange => &mut self.max_side_change,
            Field::MaxTurnChange => &mut self.max_turn_change,
            Field::ZmpMargin => &mut self.zmp_margin,
        }
    }
}

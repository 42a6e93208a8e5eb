//! The robot's configuration in Q16.16, and its validation into a [`Gait`]
//! that cannot be invalid.
//!
//! Every constant the planner and the tick use is derived here once, in the
//! 60-fractional-bit arithmetic of [`crate::wide`], and rounded to Q16.16:
//! each is within 1/2 LSB of its exact value for these inputs (the tests of
//! `xcheck` check them against the reference engine). The plan and the tick then
//! need no division, no square root and no hyperbolic function.

use crate::math::q;
use fixed::types::I16F16;
pub use gait_types::{ConfigError, Field, Reason, YawSplit, MAX_TICKS_PER_STEP, PHASE_RANGE};

/// Table length over a cycle: ticks in a cycle, plus one.
pub const TABLE: usize = 2 * MAX_TICKS_PER_STEP as usize + 1;
/// Table length over a step: ticks in a step, plus one.
pub const STEP_TABLE: usize = MAX_TICKS_PER_STEP as usize + 1;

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
            max_side: const { I16F16::lit("0.1") },
            max_turn: const { I16F16::lit("1.0") },
            max_forward_change: const { I16F16::lit("0.05") },
            max_side_change: const { I16F16::lit("0.05") },
            max_turn_change: const { I16F16::lit("0.25") },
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
        }
    }

    /// Checks every value and derives the constants and tables of the gait.
    /// The checks and their order are the reference engine's: the fields
    /// in [`Field::ALL`] order against their ranges, then the checks
    /// between fields (`gait_types` says how each decides on grid values).
    ///
    /// A `const fn`: a firmware can validate when it is compiled, and carry
    /// neither the validation code nor its stack in the chip:
    ///
    /// ```
    /// use gait_fixed::{Config, Gait};
    /// const GAIT: Gait = match Config::drake().validate() {
    ///     Ok(g) => g,
    ///     Err(_) => panic!("invalid gait configuration"),
    /// };
    /// assert_eq!(GAIT.ticks_per_cycle(), 20);
    /// ```
    pub const fn validate(self) -> Result<Gait, ConfigError> {
        let mut i = 0;
        while i < Field::ALL.len() {
            let field = Field::ALL[i];
            if !field.accepts(self.get(field).to_bits()) {
                return Err(ConfigError::new(field, Reason::OutOfRange));
            }
            i += 1;
        }
        crate::derive::derive(self)
    }
}

/// The constants of the foot solve (2.3.5)-(2.3.14) in the cycle's local
/// frame (positions relative to the COM at the cycle start), see
/// [`crate::foot_solve`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct FootConstants {
    /// `L = walk_l[0] xe + walk_l[1] ve + walk_l[2] v0` (row 1 of A^-1 B).
    pub walk_l: [I16F16; 3],
    /// `R = walk_r[0] xe + walk_r[1] ve + walk_r[2] L + walk_r[3] v0`.
    pub walk_r: [I16F16; 4],
    /// Stop: `L = stop_l[0] delta + stop_l[1] v0`.
    pub stop_l: [I16F16; 2],
    /// Stop: `R = stop_r[0] L + stop_r[1] v0 + stop_r[2] delta`.
    pub stop_r: [I16F16; 3],
}

/// Per-tick tables on the control grid, index j = 0..=2n over one cycle.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Tables {
    /// cosh(w t_j).
    pub cosh: [I16F16; TABLE],
    /// sinh(w t_j) / w.
    pub sinh_over_omega: [I16F16; TABLE],
    /// w sinh(w t_j).
    pub omega_sinh: [I16F16; TABLE],
    /// Swing cubic 3 s^2 - 2 s^3 at s = i/n, i = 0..=n.
    pub blend: [I16F16; STEP_TABLE],
    /// Swing height 16 h s^2 (1-s)^2 at s = i/n.
    pub height: [I16F16; STEP_TABLE],
    /// Start step: lateral COM offset from the midpoint (+ left).
    pub start_y: [I16F16; TABLE],
    /// Start step: lateral COM velocity.
    pub start_v: [I16F16; TABLE],
    /// Start step: lateral model ZMP (1.3.4). The point-mass ZMP is
    /// y + f^2 (zmp - y); the left foot's swing phase (2j - 3n)/n after
    /// lift-off is on the step grid, so it reads `blend` and `height`.
    pub start_zmp: [I16F16; TABLE],
}

/// A validated configuration and everything derived from it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Gait {
    pub(crate) config: Config,
    pub(crate) omega: I16F16,
    pub(crate) cosh: I16F16,
    pub(crate) sinh: I16F16,
    pub(crate) ticks_per_step: u16,
    pub(crate) tick: I16F16,
    /// 2^32 / (2n): angle-unit fraction of a tick in a cycle, Q0.32.
    pub(crate) tick_fraction: u32,
    /// T * 2^32 / (2 pi), Q16.16 bits: angle units per rad/s of turn.
    pub(crate) turn_units_per_rate: i64,
    /// w T (1 + c) / (4 s): v_f per m/s of FS (2.2.2.3), Q8.24 bits.
    pub(crate) forward_gain: i32,
    /// w D (c - 1) / (2 s): v_y at SS = 0 (2.2.1.3).
    pub(crate) lateral_speed: I16F16,
    /// The same in Q8.24 bits, for the end velocity the foot solve reads.
    pub(crate) lateral_speed_fine: i32,
    /// 1 - f^2: the point-mass ZMP's share of the COM offset.
    pub(crate) point_mass_share: I16F16,
    /// The largest |offset . heading| r (along the foot, then across), in
    /// the exact bits of a Q16.16 x Q2.30 sum, whose point-mass ZMP is on
    /// the foot, with 2r: (r, 2r) ([`crate::zmp::on_foot`]).
    pub(crate) zmp_reach: [(u64, u64); 2],
    /// foot_width + min_foot_gap.
    pub(crate) spacing: I16F16,
    /// f^2: the model ZMP's share of the start's point-mass ZMP offset.
    pub(crate) factor_sq: I16F16,
    /// Tick index at which the start step's left foot lifts.
    pub(crate) start_lift: u16,
    /// The start's merge time T_m (s).
    pub(crate) start_merge: I16F16,
    pub(crate) feet: FootConstants,
    pub(crate) tables: Tables,
}

impl Gait {
    /// The configuration values.
    pub fn config(&self) -> &Config {
        &self.config
    }
    /// omega = sqrt(g/H) * factor (1/s).
    pub fn omega(&self) -> I16F16 {
        self.omega
    }
    /// cosh(omega T/2).
    pub fn cosh(&self) -> I16F16 {
        self.cosh
    }
    /// sinh(omega T/2).
    pub fn sinh(&self) -> I16F16 {
        self.sinh
    }
    /// Ticks in one step (T/2).
    pub fn ticks_per_step(&self) -> u16 {
        self.ticks_per_step
    }
    /// Ticks in one cycle.
    pub fn ticks_per_cycle(&self) -> u16 {
        2 * self.ticks_per_step
    }
    /// The tick the tables use, T/(2n), rounded (s).
    pub fn tick(&self) -> I16F16 {
        self.tick
    }
    /// The start step's merge time T_m (s).
    pub fn start_merge(&self) -> I16F16 {
        self.start_merge
    }
    /// v_y of (2.2.1.3) at SS = 0: the lateral speed at each cycle start.
    pub fn lateral_speed(&self) -> I16F16 {
        self.lateral_speed
    }
    /// The foot-solve constants.
    pub fn feet(&self) -> &FootConstants {
        &self.feet
    }
    /// The per-tick tables.
    pub fn tables(&self) -> &Tables {
        &self.tables
    }
    /// Centre-to-centre lateral distance the feet keep: width + gap.
    pub fn min_foot_spacing(&self) -> I16F16 {
        self.spacing
    }
    /// 1 - f^2, the share of the COM offset in the point-mass ZMP.
    pub fn point_mass_share(&self) -> I16F16 {
        self.point_mass_share
    }
    /// 2^32 / (2n): one tick's fraction of a cycle, Q0.32 (for
    /// [`crate::yaw::com`]).
    pub fn tick_fraction(&self) -> u32 {
        self.tick_fraction
    }
}

/// Zero tables.
pub(crate) const ZERO_TABLE: [I16F16; TABLE] = [q(0); TABLE];
/// Zero step tables.
pub(crate) const ZERO_STEP_TABLE: [I16F16; STEP_TABLE] = [q(0); STEP_TABLE];

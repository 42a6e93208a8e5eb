//! The robot's configuration: plain values, and the Q16.16 grid both
//! engines judge and use them on. [`Config::validate`] (in `derive`) turns
//! it into a [`crate::Gait`].

pub use gait_types::{ConfigError, Field, Reason, YawSplit, MAX_TICKS_PER_STEP, PHASE_RANGE};

/// Plain configuration values, in SI units: one per [`Field`] (see there
/// for each value's meaning and range), and the yaw split.
/// [`Config::validate`] rounds each to the Q16.16 grid and checks it.
///
/// ```
/// use gait_f64::{Config, Field};
/// let mut c = Config::drake();
/// c.set(Field::CycleTime, 0.6);
/// assert_eq!(c.get(Field::CycleTime), c.cycle_time);
/// let gait = Config::drake().validate().unwrap();
/// assert!((gait.omega() - 4.6221).abs() < 1e-4);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[allow(missing_docs)]
pub struct Config {
    pub com_height: f64,
    pub gravity: f64,
    pub omega_factor: f64,
    pub cycle_time: f64,
    pub tick: f64,
    pub foot_separation: f64,
    pub step_height: f64,
    pub yaw_split: YawSplit,
    pub foot_length: f64,
    pub foot_width: f64,
    pub min_foot_gap: f64,
    pub max_forward: f64,
    pub max_side: f64,
    pub max_turn: f64,
    pub max_forward_change: f64,
    pub max_side_change: f64,
    pub max_turn_change: f64,
    pub zmp_margin: f64,
}

impl Default for Config {
    fn default() -> Self {
        Config::drake()
    }
}

/// The grid point nearest `v` (Q16.16 bits, ties to even, as the `fixed`
/// crate rounds), or why there is none: NaN and infinities are not
/// finite, and a value past +-32768 is out of every field's range.
///
/// ```
/// use gait_f64::config::grid;
/// assert_eq!(grid(0.025), Ok(1638));
/// assert_eq!(grid(f64::NAN), Err(gait_f64::Reason::NotFinite));
/// ```
pub fn grid(v: f64) -> Result<i32, Reason> {
    if !v.is_finite() {
        return Err(Reason::NotFinite);
    }
    let scaled = libm::rint(v * 65536.0);
    if scaled < f64::from(i32::MIN) || scaled > f64::from(i32::MAX) {
        return Err(Reason::OutOfRange);
    }
    Ok(scaled as i32)
}

/// The grid point nearest `v` (Q16.16 bits), clamped to the Q16.16
/// range; NaN gives 0. What [`grid`] refuses, this takes to the nearest
/// end: it is how a command is taken.
pub fn grid_saturating(v: f64) -> i32 {
    match grid(v) {
        Ok(bits) => bits,
        Err(_) if v.is_nan() => 0,
        Err(_) if v > 0.0 => i32::MAX,
        Err(_) => i32::MIN,
    }
}

/// `v` moved to its nearest grid point ([`grid_saturating`]), as f64.
pub fn on_grid(v: f64) -> f64 {
    value(grid_saturating(v))
}

/// A grid value as f64, exactly.
pub(crate) fn value(bits: i32) -> f64 {
    f64::from(bits) / 65536.0
}

impl Config {
    /// The Drake robot of the paper (NOTES.md), with a 25 ms tick: the
    /// paper's 20 ms does not divide T/2 = 250 ms.
    pub const fn drake() -> Self {
        Config {
            com_height: 0.225,
            gravity: 9.81,
            omega_factor: 0.7,
            cycle_time: 0.5,
            tick: 0.025,
            foot_separation: 0.09,
            step_height: 0.03,
            yaw_split: YawSplit::Quarter,
            foot_length: 0.10,
            foot_width: 0.06,
            min_foot_gap: 0.01,
            max_forward: 0.3,
            max_side: 0.03,
            max_turn: 0.5,
            max_forward_change: 0.05,
            max_side_change: 0.05,
            max_turn_change: 0.25,
            zmp_margin: 0.004,
        }
    }

    /// The value of `field`.
    pub fn get(&self, field: Field) -> f64 {
        match field {
            Field::ComHeight => self.com_height,
            Field::Gravity => self.gravity,
            Field::OmegaFactor => self.omega_factor,
            Field::CycleTime => self.cycle_time,
            Field::Tick => self.tick,
            Field::FootSeparation => self.foot_separation,
            Field::StepHeight => self.step_height,
            Field::FootLength => self.foot_length,
            Field::FootWidth => self.foot_width,
            Field::MinFootGap => self.min_foot_gap,
            Field::MaxForward => self.max_forward,
            Field::MaxSide => self.max_side,
            Field::MaxTurn => self.max_turn,
            Field::MaxForwardChange => self.max_forward_change,
            Field::MaxSideChange => self.max_side_change,
            Field::MaxTurnChange => self.max_turn_change,
            Field::ZmpMargin => self.zmp_margin,
        }
    }

    /// Sets the value of `field` (checked by [`Config::validate`]).
    pub fn set(&mut self, field: Field, value: f64) {
        let slot = match field {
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
        };
        *slot = value;
    }
}

/// The largest turn of one cycle, max_turn * T (rad).
pub const MAX_TURN_PER_CYCLE: f64 = core::f64::consts::FRAC_PI_2;

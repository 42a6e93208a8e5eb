//! The robot's configuration, and its validation into a [`Gait`] that cannot
//! be invalid.
//!
//! Everything that depends only on the configuration is derived once here:
//! omega (sec. 1.3), cosh and sinh of omega T/2, the inverses of the 2x2 foot
//! matrices (2.3.5)-(2.3.14), and the start curve (sec. 2.5). The planner and
//! the tick then never divide by a configuration value again.

use crate::foot_solve::FootMatrix;
use crate::start::StartCurve;

/// How the stance-foot yaws split the turn of a cycle (2.3.16)-(2.3.17).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum YawSplit {
    /// The paper's formulation: left = 1/4 a1 + 3/4 a2, right = 3/4 a1 + 1/4 a2.
    #[default]
    Quarter,
    /// Both feet at the mean yaw 1/2 a1 + 1/2 a2 ("a better looking motion").
    Half,
}

/// Plain configuration values, in SI units. [`Config::validate`] checks them.
///
/// ```
/// let gait = gait_f64::Config::drake().validate().unwrap();
/// assert!((gait.omega() - 4.6221).abs() < 1e-4);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Config {
    /// Height H of the centre of mass above the ground (m).
    pub com_height: f64,
    /// Gravitational acceleration g (m/s^2).
    pub gravity: f64,
    /// Factor applied to the point-mass sqrt(g/H) (sec. 1.3; 0.7 on Drake).
    pub omega_factor: f64,
    /// Gait cycle period T: two steps (s).
    pub cycle_time: f64,
    /// Control tick (s); it must divide T/2.
    pub tick: f64,
    /// Lateral distance D between the feet centres when walking straight (m).
    pub foot_separation: f64,
    /// Peak height of the swing foot (m).
    pub step_height: f64,
    /// Split of the turn between the stance-foot yaws.
    pub yaw_split: YawSplit,
    /// Foot sole length, along the foot (m).
    pub foot_length: f64,
    /// Foot sole width, across the foot (m).
    pub foot_width: f64,
    /// Minimum clearance between the inner edges of the feet (m).
    pub min_foot_gap: f64,
    /// Largest |forward speed| (m/s).
    pub max_forward: f64,
    /// Largest |side speed| (m/s).
    pub max_side: f64,
    /// Largest |turn speed| (rad/s).
    pub max_turn: f64,
    /// Largest change of forward speed from one cycle to the next (m/s).
    pub max_forward_change: f64,
    /// Largest change of side speed from one cycle to the next (m/s).
    pub max_side_change: f64,
    /// Largest change of turn speed from one cycle to the next (rad/s).
    pub max_turn_change: f64,
}

impl Default for Config {
    fn default() -> Self {
        Config::drake()
    }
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
            max_side: 0.1,
            max_turn: 1.0,
            max_forward_change: 0.05,
            max_side_change: 0.05,
            max_turn_change: 0.25,
        }
    }

    /// Checks every value and derives the constants of the gait.
    pub fn validate(self) -> Result<Gait, ConfigError> {
        use Field::*;
        let fields = [
            (ComHeight, self.com_height),
            (Gravity, self.gravity),
            (OmegaFactor, self.omega_factor),
            (CycleTime, self.cycle_time),
            (Tick, self.tick),
            (FootSeparation, self.foot_separation),
            (StepHeight, self.step_height),
            (FootLength, self.foot_length),
            (FootWidth, self.foot_width),
            (MinFootGap, self.min_foot_gap),
            (MaxForward, self.max_forward),
            (MaxSide, self.max_side),
            (MaxTurn, self.max_turn),
            (MaxForwardChange, self.max_forward_change),
            (MaxSideChange, self.max_side_change),
            (MaxTurnChange, self.max_turn_change),
        ];
        for (field, value) in fields {
            if !value.is_finite() {
                return Err(ConfigError::new(field, Reason::NotFinite));
            }
            let (lo, hi) = field.range();
            if !(lo..=hi).contains(&value) {
                return Err(ConfigError::new(field, Reason::OutOfRange));
            }
        }
        let omega = libm::sqrt(self.gravity / self.com_height) * self.omega_factor;
        let half = self.cycle_time / 2.0;
        let phase = omega * half;
        if !(PHASE_RANGE.0..=PHASE_RANGE.1).contains(&phase) {
            return Err(ConfigError::new(CycleTime, Reason::PendulumPhase));
        }
        let ratio = half / self.tick;
        let ticks = libm::round(ratio);
        if !(2.0..=MAX_TICKS_PER_STEP as f64).contains(&ticks) {
            return Err(ConfigError::new(Tick, Reason::TickCount));
        }
        if libm::fabs(ticks * self.tick - half) > TICK_TOLERANCE {
            return Err(ConfigError::new(Tick, Reason::TickDoesNotDivideStep));
        }
        if self.foot_width + self.min_foot_gap > self.foot_separation {
            return Err(ConfigError::new(MinFootGap, Reason::FeetTooClose));
        }
        if self.max_turn * self.cycle_time > MAX_TURN_PER_CYCLE {
            return Err(ConfigError::new(MaxTurn, Reason::TurnPerCycle));
        }
        let cosh = libm::cosh(phase);
        let sinh = libm::sinh(phase);
        let feet = FootMatrix::new(omega, cosh, sinh);
        let start = StartCurve::new(omega, self.cycle_time, self.foot_separation)
            .ok_or(ConfigError::new(CycleTime, Reason::StartCurveInfeasible))?;
        let hull = self.foot_separation / 2.0 + self.foot_width / 2.0;
        if start.max_zmp() > hull {
            return Err(ConfigError::new(FootWidth, Reason::StartZmpOutside));
        }
        Ok(Gait {
            config: self,
            omega,
            cosh,
            sinh,
            ticks_per_step: ticks as u16,
            feet,
            start,
        })
    }
}

/// The range of omega T/2 the engines accept: cosh stays below 10.07.
pub const PHASE_RANGE: (f64, f64) = (0.1, 3.0);
/// The most ticks in one step (T/2); bounds the fixed engine's tables.
pub const MAX_TICKS_PER_STEP: u16 = 64;
/// How far n * tick may be from T/2 (s) for the tick to count as dividing it.
pub const TICK_TOLERANCE: f64 = 1e-9;
/// The largest turn of one cycle, max_turn * T (rad).
pub const MAX_TURN_PER_CYCLE: f64 = core::f64::consts::FRAC_PI_2;

/// A configuration value.
#[non_exhaustive]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[allow(missing_docs)]
pub enum Field {
    ComHeight,
    Gravity,
    OmegaFactor,
    CycleTime,
    Tick,
    FootSeparation,
    StepHeight,
    FootLength,
    FootWidth,
    MinFootGap,
    MaxForward,
    MaxSide,
    MaxTurn,
    MaxForwardChange,
    MaxSideChange,
    MaxTurnChange,
}

impl Field {
    /// The accepted range of the value, inclusive (SI units). Both engines use
    /// the same ranges: they are the envelope the fixed engine's bounds assume.
    pub const fn range(self) -> (f64, f64) {
        match self {
            Field::ComHeight => (0.05, 2.0),
            Field::Gravity => (1.0, 30.0),
            Field::OmegaFactor => (0.1, 1.5),
            Field::CycleTime => (0.1, 4.0),
            Field::Tick => (0.001, 1.0),
            Field::FootSeparation => (0.02, 0.5),
            Field::StepHeight => (0.0, 0.2),
            Field::FootLength => (0.01, 0.5),
            Field::FootWidth => (0.01, 0.3),
            Field::MinFootGap => (0.0, 0.2),
            Field::MaxForward => (0.0, 2.0),
            Field::MaxSide => (0.0, 1.0),
            Field::MaxTurn => (0.0, 4.0),
            Field::MaxForwardChange => (0.001, 2.0),
            Field::MaxSideChange => (0.001, 1.0),
            Field::MaxTurnChange => (0.001, 4.0),
        }
    }

    /// The name of the field as written in configuration files.
    pub const fn name(self) -> &'static str {
        match self {
            Field::ComHeight => "com_height",
            Field::Gravity => "gravity",
            Field::OmegaFactor => "omega_factor",
            Field::CycleTime => "cycle_time",
            Field::Tick => "tick",
            Field::FootSeparation => "foot_separation",
            Field::StepHeight => "step_height",
            Field::FootLength => "foot_length",
            Field::FootWidth => "foot_width",
            Field::MinFootGap => "min_foot_gap",
            Field::MaxForward => "max_forward",
            Field::MaxSide => "max_side",
            Field::MaxTurn => "max_turn",
            Field::MaxForwardChange => "max_forward_change",
            Field::MaxSideChange => "max_side_change",
            Field::MaxTurnChange => "max_turn_change",
        }
    }
}

/// Why a configuration value was rejected.
#[non_exhaustive]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Reason {
    /// NaN or infinite.
    NotFinite,
    /// Outside [`Field::range`].
    OutOfRange,
    /// omega T/2 outside [`PHASE_RANGE`].
    PendulumPhase,
    /// T/2 / tick is not between 2 and [`MAX_TICKS_PER_STEP`].
    TickCount,
    /// The tick does not divide T/2.
    TickDoesNotDivideStep,
    /// foot_width + min_foot_gap exceeds foot_separation: standing feet collide.
    FeetTooClose,
    /// max_turn * T exceeds [`MAX_TURN_PER_CYCLE`].
    TurnPerCycle,
    /// No elliptic start curve joins the pendulum before 3T/4.
    StartCurveInfeasible,
    /// The start curve's ZMP leaves the feet.
    StartZmpOutside,
}

impl Reason {
    /// A short explanation.
    pub const fn describe(self) -> &'static str {
        match self {
            Reason::NotFinite => "is not a finite number",
            Reason::OutOfRange => "is outside its accepted range",
            Reason::PendulumPhase => "gives omega*T/2 outside [0.1, 3]",
            Reason::TickCount => "gives fewer than 2 or more than 64 ticks per step",
            Reason::TickDoesNotDivideStep => "does not divide half the cycle time",
            Reason::FeetTooClose => "plus foot_width exceeds foot_separation",
            Reason::TurnPerCycle => "times cycle_time exceeds pi/2 rad per cycle",
            Reason::StartCurveInfeasible => "admits no start curve",
            Reason::StartZmpOutside => "is too small for the start step's ZMP",
        }
    }
}

/// A rejected configuration: which field, and why.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ConfigError {
    /// The value at fault.
    pub field: Field,
    /// What is wrong with it.
    pub reason: Reason,
}

impl ConfigError {
    const fn new(field: Field, reason: Reason) -> Self {
        ConfigError { field, reason }
    }
}

impl core::fmt::Display for ConfigError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        let (lo, hi) = self.field.range();
        write!(f, "{} {}", self.field.name(), self.reason.describe())?;
        if self.reason == Reason::OutOfRange {
            write!(f, " [{lo}, {hi}]")?;
        }
        Ok(())
    }
}

/// A validated configuration and the constants derived from it.
#[derive(Clone, Debug, PartialEq)]
pub struct Gait {
    config: Config,
    omega: f64,
    cosh: f64,
    sinh: f64,
    ticks_per_step: u16,
    feet: FootMatrix,
    start: StartCurve,
}

impl Gait {
    /// The configuration values.
    pub fn config(&self) -> &Config {
        &self.config
    }
    /// omega = sqrt(g/H) * factor (1/s), sec. 1.3.
    pub fn omega(&self) -> f64 {
        self.omega
    }
    /// The point-mass sqrt(g/H) (1/s), for the point-mass ZMP.
    pub fn omega_point_mass(&self) -> f64 {
        self.omega / self.config.omega_factor
    }
    /// cosh(omega T/2).
    pub fn cosh(&self) -> f64 {
        self.cosh
    }
    /// sinh(omega T/2).
    pub fn sinh(&self) -> f64 {
        self.sinh
    }
    /// Ticks in one step (T/2).
    pub fn ticks_per_step(&self) -> u16 {
        self.ticks_per_step
    }
    /// Ticks in one cycle (T).
    pub fn ticks_per_cycle(&self) -> u16 {
        2 * self.ticks_per_step
    }
    /// The length of one tick, T / (2n) (s).
    pub fn tick(&self) -> f64 {
        self.config.cycle_time / f64::from(self.ticks_per_cycle())
    }
    /// The foot-placement matrices.
    pub fn feet(&self) -> &FootMatrix {
        &self.feet
    }
    /// The start step's curve.
    pub fn start(&self) -> &StartCurve {
        &self.start
    }
    /// Centre-to-centre lateral distance the feet keep: width + gap.
    pub fn min_foot_spacing(&self) -> f64 {
        self.config.foot_width + self.config.min_foot_gap
    }
}

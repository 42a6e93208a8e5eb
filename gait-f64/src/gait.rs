//! A validated configuration and the constants derived from it.

use crate::config::Config;
use crate::foot_solve::FootMatrix;
use crate::real::Real;
use crate::start::StartCurve;

/// A validated configuration and the constants derived from it.
#[derive(Clone, Debug, PartialEq)]
pub struct Gait {
    pub(crate) config: Config,
    pub(crate) omega: Real,
    pub(crate) cosh: Real,
    pub(crate) sinh: Real,
    pub(crate) ticks_per_step: u16,
    pub(crate) feet: FootMatrix,
    pub(crate) start: StartCurve,
    /// The legs' reach, for the planner's margins.
    pub(crate) reach: crate::reach::Reach,
    /// The joints' speed rule, for the planner's margins.
    pub(crate) joint_speed: crate::joint_speed::JointSpeed,
}

impl Gait {
    /// The configuration values, on the Q16.16 grid.
    pub fn config(&self) -> &Config {
        &self.config
    }
    /// omega = sqrt(g/H) * factor (1/s), sec. 1.3.
    pub fn omega(&self) -> Real {
        self.omega
    }
    /// 1 - f^2, the share of the COM offset in the point-mass ZMP.
    pub fn point_mass_share(&self) -> Real {
        1.0 - self.config.omega_factor * self.config.omega_factor
    }
    /// The point-mass sqrt(g/H) (1/s), for the point-mass ZMP.
    pub fn omega_point_mass(&self) -> Real {
        self.omega / self.config.omega_factor
    }
    /// cosh(omega T/2).
    pub fn cosh(&self) -> Real {
        self.cosh
    }
    /// sinh(omega T/2).
    pub fn sinh(&self) -> Real {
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
    /// The tick in whole microseconds, T/(2n) rounded to nearest, as the
    /// fixed engine's (`gait_types::tick_micros`, on the grid value of T).
    ///
    /// ```
    /// let gait = gait_f64::Config::drake().validate().unwrap();
    /// assert_eq!(gait.tick_micros(), 25_000);
    /// ```
    pub fn tick_micros(&self) -> u32 {
        let bits = crate::config::grid_saturating(self.config.cycle_time);
        gait_types::tick_micros(bits, self.ticks_per_step)
    }
    /// The length of one tick, T / (2n) (s).
    pub fn tick(&self) -> Real {
        self.config.cycle_time / Real::from(self.ticks_per_cycle())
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
    pub fn min_foot_spacing(&self) -> Real {
        self.config.foot_width + self.config.min_foot_gap
    }
}

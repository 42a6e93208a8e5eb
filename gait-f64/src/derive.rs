//! Validation, and everything derived once from a configuration: omega
//! (sec. 1.3), cosh and sinh of omega T/2, the inverses of the 2x2 foot
//! matrices (2.3.5)-(2.3.14), and the start curve (sec. 2.5). The planner
//! and the tick then never divide by a configuration value again.

use crate::config::{
    grid, value, Config, ConfigError, Field, Reason, MAX_TICKS_PER_STEP, MAX_TURN_PER_CYCLE,
    PHASE_RANGE,
};
use crate::foot_solve::FootMatrix;
use crate::gait::Gait;
use crate::real::{self, Real};
use crate::start::StartCurve;

impl Config {
    /// Rounds every value to the Q16.16 grid, checks it against its range
    /// (in [`Field::ALL`] order), then checks the values against each
    /// other and derives the constants of the gait. The gait keeps the
    /// grid values ([`Gait::config`]): the fixed engine can hold no other,
    /// and on the same values both engines accept, refuse and decide alike
    /// (`gait_types` says how each check between fields decides).
    pub fn validate(self) -> Result<Gait, ConfigError> {
        let mut bits = [0i32; Field::ALL.len()];
        let mut on = self;
        for field in Field::ALL {
            let b = grid(self.get(field)).map_err(|r| ConfigError::new(field, r))?;
            if !field.accepts(b) {
                return Err(ConfigError::new(field, Reason::OutOfRange));
            }
            bits[field.index()] = b;
            on.set(field, value(b));
        }
        let c = on;
        let bit = |f: Field| bits[f.index()];
        use Field::*;
        let omega = real::sqrt(c.gravity / c.com_height) * c.omega_factor;
        let half = c.cycle_time / 2.0;
        let phase = omega * half;
        let (lo, hi) = PHASE_RANGE;
        if phase < value(lo.to_bits()) || phase > value(hi.to_bits()) {
            return Err(ConfigError::new(CycleTime, Reason::PendulumPhase));
        }
        let n = gait_types::ticks_per_step(bit(CycleTime), bit(Tick));
        if !(2..=i64::from(MAX_TICKS_PER_STEP)).contains(&n) {
            return Err(ConfigError::new(Tick, Reason::TickCount));
        }
        if !gait_types::tick_divides(bit(CycleTime), bit(Tick), n) {
            return Err(ConfigError::new(Tick, Reason::TickDoesNotDivideStep));
        }
        if !gait_types::spacing_fits(bit(FootWidth), bit(MinFootGap), bit(FootSeparation)) {
            return Err(ConfigError::new(MinFootGap, Reason::FeetTooClose));
        }
        let nominal = gait_types::nominal_zmp_fits(
            bit(OmegaFactor),
            bit(FootSeparation),
            bit(FootWidth),
            bit(FootLength),
            bit(ZmpMargin),
        );
        if !nominal {
            return Err(ConfigError::new(ZmpMargin, Reason::ZmpOffNominalStance));
        }
        if c.max_turn * c.cycle_time > MAX_TURN_PER_CYCLE {
            return Err(ConfigError::new(MaxTurn, Reason::TurnPerCycle));
        }
        let cosh = real::cosh(phase);
        let sinh = real::sinh(phase);
        let feet = FootMatrix::new(omega, cosh, sinh);
        let start = StartCurve::new(omega, c.cycle_time, c.foot_separation)
            .ok_or(ConfigError::new(CycleTime, Reason::StartCurveInfeasible))?;
        // The start's ZMP in double support keeps the margin inside the hull
        // of both feet, whose edge is W/2 beyond each foot's centre.
        let hull = c.foot_separation / 2.0 + c.foot_width / 2.0 - c.zmp_margin;
        if start.max_zmp() > hull {
            return Err(ConfigError::new(FootWidth, Reason::StartZmpOutside));
        }
        crate::body::check(&c)?;
        let reach = crate::reach::Reach::of(&c)?;
        let rho = real::sqrt(reach.ground.max(reach.swing).max(0.0));
        let tick = c.cycle_time / (2 * n) as Real;
        let joint_speed = crate::joint_speed::JointSpeed::of(&c, rho, tick, reach.drop).ok_or({
            let field = if c.body.torso_pitch == 0.0 {
                HipPitchSpeed
            } else {
                TorsoPitch
            };
            ConfigError::new(field, Reason::NoJointSpeedBudget)
        })?;
        let gait = Gait {
            config: c,
            omega,
            cosh,
            sinh,
            ticks_per_step: n as u16,
            feet,
            start,
            reach,
            joint_speed,
        };
        if let Some(field) = crate::walkability::unwalkable_in_place(&gait) {
            return Err(ConfigError::new(field, Reason::InPlaceNotWalkable));
        }
        crate::body::check_swing_peak(&gait)?;
        match crate::walkability::unreachable_limit(&gait) {
            Some(field) => Err(ConfigError::new(field, Reason::SpeedNotWalkable)),
            None => Ok(gait),
        }
    }
}

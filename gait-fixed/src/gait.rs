//! A validated configuration and everything derived from it, which the
//! plan and the tick read: no division, no square root, no hyperbolic
//! function after validation.

use crate::config::{Config, MAX_TICKS_PER_STEP};
use crate::math::q;
use crate::reach::Reach;
use crate::stance::BodyConstants;
use fixed::types::I16F16;

/// Table length over a cycle: ticks in a cycle, plus one.
pub const TABLE: usize = 2 * MAX_TICKS_PER_STEP as usize + 1;
/// Table length over a step: ticks in a step, plus one.
pub const STEP_TABLE: usize = MAX_TICKS_PER_STEP as usize + 1;

/// The constants of the foot solve (2.3.5)-(2.3.14) in the cycle's local
/// frame (positions relative to the COM at the cycle start), see
/// [`crate::foot_solve`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct FootConstants {
    /// `L = walk_l[0] xe + walk_l[1] ve + walk_l[2] v0` (row 1 of A^-1 B).
    pub walk_l: [I16F16; 3],
    /// `R = walk_r[0] xe + walk_r[1] ve + walk_r[2] L + walk_r[3] v0`.
    pub walk_r: [I16F16; 4],
    /// Stop: `L = stop_l[0] v0 + stop_l[1] n_R` for the right stance's
    /// left axis n_R: c/(w s) and v_y/(w s), v_y the steady lateral speed.
    pub stop_l: [I16F16; 2],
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
    /// foot_width + min_foot_gap.
    pub(crate) spacing: I16F16,
    /// Half the foot's length and width less the ZMP margin: what the
    /// point-mass ZMP may come from the foot's centre along each axis.
    pub(crate) zmp_room: [I16F16; 2],
    /// Half the foot's diagonal, the farthest a turned foot reaches.
    pub(crate) half_diagonal: I16F16,
    /// f^2: the model ZMP's share of the start's point-mass ZMP offset.
    pub(crate) factor_sq: I16F16,
    /// Tick index at which the start step's left foot lifts.
    pub(crate) start_lift: u16,
    /// The start's merge time T_m (s).
    pub(crate) start_merge: I16F16,
    pub(crate) feet: FootConstants,
    pub(crate) tables: Tables,
    pub(crate) body: BodyConstants,
    /// The legs' reach, for the planner's margins.
    pub(crate) reach: Reach,
    /// The joints' speed rule, for the planner's margins.
    pub(crate) joint_speed: crate::joint_speed::Rule,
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
    /// The tick in whole microseconds, T/(2n) rounded to nearest: what a
    /// firmware sets its timer to (`gait_types::tick_micros`).
    ///
    /// ```
    /// const GAIT: gait_fixed::Gait = match gait_fixed::Config::drake().validate() {
    ///     Ok(g) => g,
    ///     Err(_) => panic!(),
    /// };
    /// const TIMER_US: u32 = GAIT.tick_micros();
    /// assert_eq!(TIMER_US, 25_000);
    /// ```
    pub const fn tick_micros(&self) -> u32 {
        gait_types::tick_micros(self.config.cycle_time.to_bits(), self.ticks_per_step)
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
    /// What the body's pose reads ([`Gait::pose`]).
    pub fn body(&self) -> &BodyConstants {
        &self.body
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

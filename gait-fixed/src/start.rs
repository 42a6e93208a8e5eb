//! The start step (sec. 2.5), on the tick grid.
//!
//! The curve is `gait-f64`'s (see its `start` module): an elliptic arc in
//! double support joining, at T_m, the free pendulum on the right foot that
//! swings back through the midpoint with the steady lateral speed at T; the
//! left foot lifts at 3T/4. Validation evaluates it at every tick in the
//! arithmetic of [`crate::wide`] (T_m by bisection to 2^-60 s) and keeps
//! the lateral offset, velocity, model and point-mass ZMP, and the left
//! swing in tables, so a start tick is a few table reads and products.
//! Error: the tables' 1/2 LSB and one rounding per product: below 1 LSB.

use crate::config::Gait;
use fixed::types::I16F16;

/// Lateral values at start tick `j`, relative to the feet's midpoint, in
/// the robot's frame (+ = left).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Lateral {
    /// COM offset (m).
    pub offset: I16F16,
    /// COM velocity (m/s).
    pub velocity: I16F16,
    /// Model ZMP (1.3.4) (m).
    pub zmp: I16F16,
    /// Point-mass ZMP (m).
    pub zmp_point_mass: I16F16,
}

/// The lateral start curve at tick `j` (0..2n; later reads as 2n).
pub fn lateral(g: &Gait, j: u16) -> Lateral {
    let t = &g.tables;
    let j = usize::from(j.min(g.ticks_per_cycle()));
    Lateral {
        offset: t.start_y[j],
        velocity: t.start_v[j],
        zmp: t.start_zmp[j],
        zmp_point_mass: t.start_zmp_point_mass[j],
    }
}

/// The left foot's (blend, height) at start tick `j`, or `None` before it
/// lifts at 3T/4.
pub fn left_swing(g: &Gait, j: u16) -> Option<(I16F16, I16F16)> {
    let k = usize::from(j.min(g.ticks_per_cycle()));
    (j >= g.start_lift).then(|| (g.tables.start_blend[k], g.tables.start_height[k]))
}

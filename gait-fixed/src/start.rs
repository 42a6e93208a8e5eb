//! The start step (sec. 2.5), on the tick grid.
//!
//! The curve is the reference engine's (see its `start` module): an elliptic arc in
//! double support joining, at T_m, the free pendulum on the right foot that
//! swings back through the midpoint with the steady lateral speed at T; the
//! left foot lifts at 3T/4. Validation evaluates it at every tick in the
//! arithmetic of [`crate::wide`] (T_m by bisection to 2^-60 s) and keeps
//! the lateral offset, velocity, model and point-mass ZMP, and the left
//! swing in tables, so a start tick is a few table reads and products.
//! Error: the tables' 1/2 LSB and one rounding per product: below 1 LSB.

use crate::count::read;
use crate::gait::Gait;
use crate::math::{add, mul, sub};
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

/// The lateral start curve at tick `j` (0..2n; later reads as 2n). The
/// point-mass ZMP is y - y''/w0^2 = y + f^2 (zmp - y).
pub fn lateral(g: &Gait, j: u16) -> Lateral {
    let t = &g.tables;
    let j = usize::from(j.min(g.ticks_per_cycle()));
    let (y, zmp) = (read(&t.start_y, j), read(&t.start_zmp, j));
    Lateral {
        offset: y,
        velocity: read(&t.start_v, j),
        zmp,
        zmp_point_mass: add(y, mul(g.factor_sq, sub(zmp, y))),
    }
}

/// The left foot's (blend, height) at start tick `j`, or `None` before it
/// lifts at 3T/4; the height a quarter of a walking step's. Its phase
/// (t - 3T/4)/(T/4) = (2j - 3n)/n is on the step grid of the swing
/// tables.
pub fn left_swing(g: &Gait, j: u16) -> Option<(I16F16, I16F16)> {
    let n = g.ticks_per_step;
    if j < g.start_lift {
        return None;
    }
    let k = usize::from((2 * j.min(2 * n)).saturating_sub(3 * n).min(n));
    Some((
        read(&g.tables.blend, k),
        swing_height(read(&g.tables.height, k)),
    ))
}

/// The start's and the stop's swing height from a walking swing's, a
/// quarter of it (the reference engine's `start::swing_height` says why):
/// a shift, rounded down.
pub fn swing_height(z: I16F16) -> I16F16 {
    z >> 2
}

//! The linear inverted pendulum on one stance foot, (1.3.1)-(1.3.3).
//!
//! Method: the closed form, evaluated with `libm::cosh`/`sinh` (correctly
//! rounded to within 1 ulp), so the error is that of f64 arithmetic:
//! below 1e-15 m over one step for the envelope of [`crate::Field::range`].

use crate::real::{self, Real};
use crate::vec2::Vec2;

/// Position and velocity of the centre of mass in the world frame.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ComState {
    /// Position (m).
    pub position: Vec2,
    /// Velocity (m/s).
    pub velocity: Vec2,
}

impl ComState {
    /// A state from position and velocity.
    pub const fn new(position: Vec2, velocity: Vec2) -> Self {
        ComState { position, velocity }
    }
}

/// The state `t` seconds after `start`, on the stance foot at `pivot`:
/// x(t) = (x0 - p) cosh(w t) + v0/w sinh(w t) + p (1.3.2) and
/// v(t) = w (x0 - p) sinh(w t) + v0 cosh(w t) (1.3.3), in each axis.
///
/// ```
/// use gait_f64::{pendulum, ComState, Vec2};
/// // Released at rest 1 cm from the foot, the mass falls away from it.
/// let s = pendulum::propagate(ComState::new(Vec2::new(0.01, 0.0), Vec2::ZERO), Vec2::ZERO, 4.6, 0.1);
/// assert!(s.position.x > 0.01 && s.velocity.x > 0.0);
/// ```
pub fn propagate(start: ComState, pivot: Vec2, omega: Real, t: Real) -> ComState {
    let c = real::cosh(omega * t);
    let s = real::sinh(omega * t);
    propagate_with(start, pivot, omega, c, s)
}

/// [`propagate`] with cosh(w t) and sinh(w t) given, as the planner does for
/// the fixed half-cycle T/2.
pub fn propagate_with(
    start: ComState,
    pivot: Vec2,
    omega: Real,
    cosh: Real,
    sinh: Real,
) -> ComState {
    let rel = start.position - pivot;
    let v = start.velocity;
    ComState {
        position: rel * cosh + v * (sinh / omega) + pivot,
        velocity: rel * (omega * sinh) + v * cosh,
    }
}

/// The acceleration the pendulum gives at `position` (1.3.1): w^2 (x - p).
pub fn acceleration(position: Vec2, pivot: Vec2, omega: Real) -> Vec2 {
    (position - pivot) * (omega * omega)
}

#[cfg(all(test, not(feature = "f32")))]
mod tests {
    use super::*;

    /// Integrates x'' = w^2 (x - p) with classical RK4 and compares with the
    /// closed form: a check against the differential equation itself.
    #[test]
    fn closed_form_matches_numerical_integration() {
        let omega = 4.6221;
        let pivot = Vec2::new(0.03, -0.045);
        let start = ComState::new(Vec2::new(0.0, 0.0), Vec2::new(0.15, 0.108));
        let steps = 10_000;
        let h = 0.25 / steps as Real;
        let (mut x, mut v) = (start.position, start.velocity);
        for _ in 0..steps {
            let a = |x: Vec2| acceleration(x, pivot, omega);
            let (k1x, k1v) = (v, a(x));
            let (k2x, k2v) = (v + k1v * (h / 2.0), a(x + k1x * (h / 2.0)));
            let (k3x, k3v) = (v + k2v * (h / 2.0), a(x + k2x * (h / 2.0)));
            let (k4x, k4v) = (v + k3v * h, a(x + k3x * h));
            x += (k1x + k2x * 2.0 + k3x * 2.0 + k4x) * (h / 6.0);
            v += (k1v + k2v * 2.0 + k3v * 2.0 + k4v) * (h / 6.0);
        }
        let closed = propagate(start, pivot, omega, 0.25);
        assert!((closed.position - x).norm() < 1e-12);
        assert!((closed.velocity - v).norm() < 1e-12);
    }

    #[test]
    fn halves_compose_into_the_whole() {
        let omega = 3.0;
        let pivot = Vec2::new(0.1, 0.2);
        let s0 = ComState::new(Vec2::new(0.05, 0.1), Vec2::new(-0.2, 0.3));
        let whole = propagate(s0, pivot, omega, 0.4);
        let halves = propagate(propagate(s0, pivot, omega, 0.2), pivot, omega, 0.2);
        assert!((whole.position - halves.position).norm() < 1e-14);
        assert!((whole.velocity - halves.velocity).norm() < 1e-14);
    }
}

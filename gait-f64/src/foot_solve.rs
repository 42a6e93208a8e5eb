//! Left and right stance positions from the 2x2 linear system (2.3.5)-(2.3.14).
//!
//! Per world axis, with c = cosh(wT/2), s = sinh(wT/2), the two pendulum
//! steps (2.3.1)-(2.3.4) give A [L R]^T = B with
//! A11 = -c^2 + c - s^2 (2.3.7), A12 = 1 - c (2.3.8),
//! A21 = -2 w c s + w s (2.3.9), A22 = -w s (2.3.10),
//! B1 = xe - x0 (c^2 + s^2) - 2 v0 c s / w (2.3.12),
//! B2 = ve - 2 x0 w c s - v0 (c^2 + s^2) (2.3.13).
//! Since T is fixed, A^-1 is computed once per configuration (2.3.14).
//!
//! A stop cycle asks instead only for the COM velocity at T/2 (the start
//! step backwards begins there, see `crate::start`): one condition per axis
//! on L alone, [`FootMatrix::left_stopping`].
//!
//! When a limit moves the left stance, the right stance that still reaches
//! the target follows from the divergent component xi = x + v/w alone: over
//! a step on R, xi_e - R = e^(wT/2) (xi_1 - R) (from (2.3.3)+(2.3.4)/w), so
//! R = (xi_e - e xi_1) / (1 - e). With the left stance unmoved this gives exactly the
//! R of (2.3.14). Keeping xi on target keeps the gait bounded after a limit
//! acts; the convergent component x - v/w decays by itself.
//! Method: direct evaluation, inverse by the adjugate. Error: a few ulp
//! times the condition number of A (below 10 in the envelope).

use crate::pendulum::ComState;
use crate::real::Real;
use crate::vec2::Vec2;

/// The inverse foot matrices of one configuration.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FootMatrix {
    /// A^-1 of (2.3.14), row-major.
    pub walk: [[Real; 2]; 2],
    /// c^2 + s^2.
    pub sum_sq: Real,
    /// e^(wT/2) = c + s.
    pub growth: Real,
    /// w.
    pub omega: Real,
    /// 2 c s / w.
    pub cross_over_omega: Real,
    /// 2 c s w.
    pub cross_times_omega: Real,
    /// c = cosh(wT/2).
    pub cosh: Real,
    /// w s = w sinh(wT/2).
    pub omega_sinh: Real,
}

fn inverse(m: [[Real; 2]; 2]) -> [[Real; 2]; 2] {
    let det = m[0][0] * m[1][1] - m[0][1] * m[1][0];
    [
        [m[1][1] / det, -m[0][1] / det],
        [-m[1][0] / det, m[0][0] / det],
    ]
}

impl FootMatrix {
    /// Builds A (2.3.7)-(2.3.10) and inverts it.
    pub fn new(omega: Real, c: Real, s: Real) -> Self {
        let a11 = -c * c + c - s * s;
        let a12 = 1.0 - c;
        let a21 = -2.0 * omega * c * s + omega * s;
        let a22 = -omega * s;
        FootMatrix {
            walk: inverse([[a11, a12], [a21, a22]]),
            sum_sq: c * c + s * s,
            growth: c + s,
            omega,
            cross_over_omega: 2.0 * c * s / omega,
            cross_times_omega: 2.0 * c * s * omega,
            cosh: c,
            omega_sinh: omega * s,
        }
    }

    /// The free motion terms of B: where the COM would be after T with the
    /// feet at 0, (position, velocity) for one axis.
    fn free(&self, x0: Real, v0: Real) -> (Real, Real) {
        (
            x0 * self.sum_sq + v0 * self.cross_over_omega,
            x0 * self.cross_times_omega + v0 * self.sum_sq,
        )
    }

    /// Stance positions (L, R) that take `start` to `end` in one cycle.
    ///
    /// ```
    /// use gait_f64::{ComState, Config, Vec2};
    /// let gait = Config::drake().validate().unwrap();
    /// // The steady straight walk of NOTES.md: 70 mm per cycle.
    /// let v = Vec2::new(0.155_24, 0.108_37);
    /// let (l, r) = gait.feet().solve(
    ///     ComState::new(Vec2::ZERO, v),
    ///     ComState::new(Vec2::new(0.07, 0.0), v),
    /// );
    /// assert!((l.y - 0.045).abs() < 1e-4 && (r.y + 0.045).abs() < 1e-4);
    /// ```
    pub fn solve(&self, start: ComState, end: ComState) -> (Vec2, Vec2) {
        let axis = |x0: Real, v0: Real, xe: Real, ve: Real| {
            let (px, pv) = self.free(x0, v0);
            let (b1, b2) = (xe - px, ve - pv);
            let m = &self.walk;
            (m[0][0] * b1 + m[0][1] * b2, m[1][0] * b1 + m[1][1] * b2)
        };
        let (s, e) = (start, end);
        let (lx, rx) = axis(s.position.x, s.velocity.x, e.position.x, e.velocity.x);
        let (ly, ry) = axis(s.position.y, s.velocity.y, e.position.y, e.velocity.y);
        (Vec2::new(lx, ly), Vec2::new(rx, ry))
    }

    /// The right stance that takes the COM from `mid` (the state at T/2) to
    /// the divergent component `target` = x_e + v_e / w at T.
    pub fn right_reaching(&self, mid: ComState, target: Vec2) -> Vec2 {
        let xi = mid.position + mid.velocity * (1.0 / self.omega);
        (target - xi * self.growth) * (1.0 / (1.0 - self.growth))
    }

    /// The left stance of a stop cycle: the one on which the COM, starting
    /// at `start`, has velocity `arrival` at T/2. From (2.3.2),
    /// v(T/2) = w s (x0 - L) + c v0, so L = x0 - (arrival - c v0)/(w s).
    pub fn left_stopping(&self, start: ComState, arrival: Vec2) -> Vec2 {
        let (c, ws) = (self.cosh, self.omega_sinh);
        start.position - (arrival - start.velocity * c) * (1.0 / ws)
    }
}

#[cfg(all(test, not(feature = "f32")))]
mod tests {
    use crate::pendulum::{propagate, ComState};
    use crate::vec2::Vec2;
    use crate::Config;
    use proptest::prelude::*;

    proptest! {
        /// Whatever start and end, walking the two solved stances with the
        /// pendulum reaches the end state (2.3.1)-(2.3.4).
        #[test]
        fn solved_stances_reach_the_end(
            x0 in -1.0..1.0f64, y0 in -1.0..1.0f64, vx in -0.5..0.5f64, vy in -0.5..0.5f64,
            xe in -1.0..1.0f64, ye in -1.0..1.0f64, wx in -0.5..0.5f64, wy in -0.5..0.5f64,
        ) {
            let gait = Config::drake().validate().unwrap();
            let s = ComState::new(Vec2::new(x0, y0), Vec2::new(vx, vy));
            let e = ComState::new(Vec2::new(xe, ye), Vec2::new(wx, wy));
            let (l, r) = gait.feet().solve(s, e);
            let w = gait.omega();
            let got = propagate(propagate(s, l, w, 0.25), r, w, 0.25);
            prop_assert!((got.position - e.position).norm() < 1e-12);
            prop_assert!((got.velocity - e.velocity).norm() < 1e-12);
        }

        /// The stop's left stance gives the COM the asked velocity at T/2,
        /// by the pendulum (2.3.1)-(2.3.2).
        #[test]
        fn stop_stance_gives_the_arrival_velocity(
            x0 in -1.0..1.0f64, vx in -0.5..0.5f64, vy in -0.5..0.5f64,
            ax in -0.3..0.3f64, ay in -0.3..0.3f64,
        ) {
            let gait = Config::drake().validate().unwrap();
            let s = ComState::new(Vec2::new(x0, 0.0), Vec2::new(vx, vy));
            let arrival = Vec2::new(ax, ay);
            let l = gait.feet().left_stopping(s, arrival);
            let mid = propagate(s, l, gait.omega(), 0.25);
            prop_assert!((mid.velocity - arrival).norm() < 1e-12);
        }

        /// With the left stance from (2.3.14), the right stance from the
        /// divergent component is the one (2.3.14) gives.
        #[test]
        fn right_from_the_divergent_component_matches_the_solve(
            x0 in -1.0..1.0f64, vx in -0.5..0.5f64, xe in -1.0..1.0f64, we in -0.5..0.5f64,
        ) {
            let gait = Config::drake().validate().unwrap();
            let s = ComState::new(Vec2::new(x0, -x0), Vec2::new(vx, 0.1));
            let e = ComState::new(Vec2::new(xe, 0.2), Vec2::new(we, -vx));
            let (l, r) = gait.feet().solve(s, e);
            let w = gait.omega();
            let mid = propagate(s, l, w, 0.25);
            let target = e.position + e.velocity * (1.0 / w);
            prop_assert!((gait.feet().right_reaching(mid, target) - r).norm() < 1e-12);
        }
    }
}

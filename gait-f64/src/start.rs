//! The start step (sec. 2.5, as NOTES.md pins it down).
//!
//! The robot stands with the COM at rest midway between the feet. In double
//! support the COM accelerates towards the right foot along an elliptic arc
//! y(t) = -B (1 - sqrt(1 - (t/a)^2)), which starts at rest and joins the free
//! pendulum on the right foot at T_m with equal position and velocity. On
//! the pendulum the COM slows, turns and swings back through the midpoint at
//! T with the lateral velocity of the steady gait, towards the left foot:
//! the first cycle starts there. The left foot lifts at 3T/4 and lands on the
//! first left stance at T. The COM does not move forward during the start.
//!
//! Choosing the arc: on the pendulum, the ratio r = y / (v t) at the merge
//! time must equal the ellipse's q / (1 + q) with q = sqrt(1 - (T_m/a)^2);
//! r grows from 0 at T/2 to infinity at 3T/4, the pendulum's apex. We fix
//! the shape, r = [`MERGE_RATIO`], and find T_m by bisection; then
//! a = T_m / sqrt(1 - q^2) and B = -y(T_m) / (1 - q). The shape keeps the
//! double-support ZMP y - y''/w^2, which is largest at t = 0 or T_m, close to
//! the midpoint (8.3 mm at most for the Drake robot); [`crate::Config::validate`]
//! rejects a configuration whose start ZMP would leave the feet.
//!
//! # The stop: the start backwards
//!
//! The pendulum is reversible (x'' = w^2 (x - p) holds with t -> -t), and
//! so is the ellipse's ZMP y - y''/w^2. A stop cycle therefore ends with the
//! start step run backwards: its first half brings the COM to the midpoint
//! of the right stance and the final left foot at T/2 with the steady
//! lateral speed towards the right foot (the start's end, velocity
//! negated); for a cycle the COM then follows y(T - t), the left foot
//! swings to its final place in the first quarter (the start's swing
//! backwards) and the COM comes to rest at the midpoint in double support.
//! Its ZMP is the start's, which validation checks; its stance spread is D
//! and its speeds are the start's, no more than walking in place.
//! Method: bisection to 1e-15 s, closed forms. Error: a few ulp.

use crate::real::{self, Real};
/// The peak height of the start's and the stop's swing, a quarter of a
/// walking step's `step_height`: they swing in T/4, half a walking
/// swing's time, and the quartic's vertical acceleration 16 h (1 - 6s +
/// 6s^2) / tau^2 grows as 1/tau^2: at h/4 it peaks no higher than a
/// walking step's. (The first and the last step are short: the foot
/// clears the ground by h/4 over a step of a few millimetres.)
pub fn swing_height(step_height: Real) -> Real {
    step_height / 4.0
}

/// The ratio y / (v t) at the merge time, which fixes the ellipse's shape.
pub const MERGE_RATIO: Real = 0.4;

/// The lateral start curve of one configuration, in the robot's frame,
/// relative to the midpoint of the feet (+ = left).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StartCurve {
    omega: Real,
    cycle_time: Real,
    half_separation: Real,
    end_speed: Real,
    merge: Real,
    a: Real,
    b: Real,
}

impl StartCurve {
    /// The curve for pendulum constant `omega`, period `cycle_time` and
    /// foot separation `separation`; `None` when the numbers are degenerate.
    pub fn new(omega: Real, cycle_time: Real, separation: Real) -> Option<Self> {
        let half = omega * cycle_time / 2.0;
        let end_speed = omega * separation * (real::cosh(half) - 1.0) / (2.0 * real::sinh(half));
        let mut curve = StartCurve {
            omega,
            cycle_time,
            half_separation: separation / 2.0,
            end_speed,
            merge: 0.0,
            a: 1.0,
            b: 0.0,
        };
        // f(t) = y - r v t: positive at T/2, negative at 3T/4.
        let f = |t: Real| {
            let (y, v, _) = curve.pendulum(t);
            y - MERGE_RATIO * v * t
        };
        let (mut lo, mut hi) = (cycle_time / 2.0, 0.75 * cycle_time);
        for _ in 0..80 {
            let mid = 0.5 * (lo + hi);
            if f(mid) > 0.0 {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let merge = 0.5 * (lo + hi);
        let (y_m, _, _) = curve.pendulum(merge);
        let q = MERGE_RATIO / (1.0 - MERGE_RATIO);
        let a = merge / real::sqrt(1.0 - q * q);
        let b = -y_m / (1.0 - q);
        curve.merge = merge;
        curve.a = a;
        curve.b = b;
        let ok =
            [merge, a, b].iter().all(|v| v.is_finite()) && b > 0.0 && merge < 0.75 * cycle_time;
        ok.then_some(curve)
    }

    /// The free pendulum on the right foot that ends at the midpoint with
    /// the steady lateral velocity at T: (y, v, acceleration) at `t`.
    fn pendulum(&self, t: Real) -> (Real, Real, Real) {
        let w = self.omega;
        let (c, s) = (
            real::cosh(w * (t - self.cycle_time)),
            real::sinh(w * (t - self.cycle_time)),
        );
        let eta = self.half_separation * c + self.end_speed / w * s;
        let v = w * self.half_separation * s + self.end_speed * c;
        (eta - self.half_separation, v, w * w * eta)
    }

    /// Lateral (position, velocity, acceleration) of the COM at `t` in
    /// [0, T], relative to the midpoint (+ = left).
    pub fn lateral(&self, t: Real) -> (Real, Real, Real) {
        if t < self.merge {
            let u = t / self.a;
            let q = real::sqrt(1.0 - u * u);
            let y = -self.b * (1.0 - q);
            let v = -self.b * u / (self.a * q);
            let acc = -self.b / (self.a * self.a * q * q * q);
            (y, v, acc)
        } else {
            self.pendulum(t)
        }
    }

    /// The merge time T_m (s).
    pub fn merge(&self) -> Real {
        self.merge
    }

    /// The time the left foot lifts, 3T/4 (s).
    pub fn lift(&self) -> Real {
        0.75 * self.cycle_time
    }

    /// Lateral velocity at the end of the start, the steady gait's v_y.
    pub fn end_speed(&self) -> Real {
        self.end_speed
    }

    /// The swing phase s in [0, 1] of the left foot at tick `step` of the
    /// start (n ticks a step), or `None` before lift-off at 3T/4:
    /// s = (t - 3T/4) / (T/4) = (2 step - 3n) / n, from the tick counts so
    /// that lift-off falls on the same tick whatever the rounding of t.
    pub fn swing_phase(&self, step: u16, ticks_per_step: u16) -> Option<Real> {
        let (j, n) = (i32::from(step), i32::from(ticks_per_step));
        (2 * j >= 3 * n).then(|| ((2 * j - 3 * n) as Real / n as Real).min(1.0))
    }

    /// The swing phase s in [0, 1] of the left foot at tick `i` of the
    /// backward start that ends a stop, or `None` once it has landed: the
    /// start's swing backwards, from lift-off at 0 to touch-down at T/4,
    /// s = 2i/n, from the tick counts as [`StartCurve::swing_phase`].
    pub fn stop_swing_phase(&self, i: u16, ticks_per_step: u16) -> Option<Real> {
        let (j, n) = (u32::from(i), u32::from(ticks_per_step));
        (2 * j < n).then(|| (2 * j) as Real / n as Real)
    }

    /// The largest lateral ZMP (1.3.4) in double support: the ellipse's ZMP
    /// y - y''/w^2 is convex in sqrt(1 - (t/a)^2), so its maximum is at 0 or
    /// T_m; after T_m it is on the right foot.
    pub fn max_zmp(&self) -> Real {
        let zmp = |t: Real| {
            let (y, _, acc) = self.lateral(t);
            y - acc / (self.omega * self.omega)
        };
        let just_before = self.merge * (1.0 - 1e-12);
        zmp(0.0).max(zmp(just_before))
    }
}

#[cfg(all(test, not(feature = "f32")))]
mod tests {
    use crate::Config;

    #[test]
    fn curve_joins_the_pendulum_smoothly() {
        let gait = Config::drake().validate().unwrap();
        let c = gait.start();
        let tm = c.merge();
        let before = c.lateral(tm * (1.0 - 1e-12));
        let after = c.pendulum(tm);
        assert!((before.0 - after.0).abs() < 1e-12);
        assert!((before.1 - after.1).abs() < 1e-11);
        assert!(tm > 0.25 && tm < 0.375);
        // Starts at rest in the middle, ends in the middle at the gait speed.
        let (y0, v0, _) = c.lateral(0.0);
        assert_eq!((y0, v0), (0.0, 0.0));
        let (y1, v1, _) = c.lateral(0.5);
        assert!(y1.abs() < 1e-15);
        assert!((v1 - crate::end_velocity::lateral(&gait, 0.0)).abs() < 1e-15);
        // The ZMP stays within 8.5 mm of the middle for the Drake robot.
        assert!(c.max_zmp() > 0.0 && c.max_zmp() < 0.0085);
    }
}

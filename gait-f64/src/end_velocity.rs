//! The COM velocity at the end of a cycle (sec. 2.2).
//!
//! Lateral (2.2.1.3, in the y-left frame of NOTES.md):
//! v_y = w D (cosh(wT/2) - 1) / (2 sinh(wT/2)) + SS;
//! forward (2.2.2.3): v_f = w F (1 + cosh(wT/2)) / (4 sinh(wT/2)), F = FS T;
//! the world vector is R(a2) [v_f, v_y] (2.2.3.1).
//! Method: direct evaluation with the configuration's cosh and sinh.
//! Error: a few ulp.

use crate::command::Command;
use crate::gait::Gait;
use crate::real::Real;
use crate::vec2::Vec2;

/// v_y of (2.2.1.3): towards the left foot, the next stance.
pub fn lateral(gait: &Gait, side: Real) -> Real {
    let d = gait.config().foot_separation;
    gait.omega() * d * (gait.cosh() - 1.0) / (2.0 * gait.sinh()) + side
}

/// v_f of (2.2.2.3).
pub fn forward(gait: &Gait, forward: Real) -> Real {
    let f = forward * gait.config().cycle_time;
    gait.omega() * f * (1.0 + gait.cosh()) / (4.0 * gait.sinh())
}

/// The end velocity in the world frame, rotated by `yaw_end` (2.2.3.1).
pub fn world(gait: &Gait, command: Command, yaw_end: Real) -> Vec2 {
    Vec2::new(forward(gait, command.forward), lateral(gait, command.side)).rotated(yaw_end)
}

#[cfg(all(test, not(feature = "f32")))]
mod tests {
    use super::*;
    use crate::pendulum::{propagate, ComState};

    /// (2.2.2.2): released at -F/4 with v_f, the pendulum reaches +F/4 after
    /// T/2 with the same speed v_f.
    #[test]
    fn forward_speed_returns_after_half_a_cycle() {
        let gait = crate::Config::drake().validate().unwrap();
        let fs = 0.2;
        let f = fs * 0.5;
        let v = forward(&gait, fs);
        let s = ComState::new(Vec2::new(-f / 4.0, 0.0), Vec2::new(v, 0.0));
        let e = propagate(s, Vec2::ZERO, gait.omega(), 0.25);
        assert!((e.position.x - f / 4.0).abs() < 1e-15);
        assert!((e.velocity.x - v).abs() < 1e-15);
    }

    /// (2.2.1.1): released at D/2 from the stance towards it with v_y, the
    /// lateral pendulum is back at D/2 on the other side after T/2.
    #[test]
    fn lateral_speed_swings_back_to_midway() {
        let gait = crate::Config::drake().validate().unwrap();
        let d = gait.config().foot_separation;
        let v = lateral(&gait, 0.0);
        // Right stance at -D/2, COM at 0 moving right (-v) at the step start.
        let s = ComState::new(Vec2::ZERO, Vec2::new(0.0, -v));
        let e = propagate(s, Vec2::new(0.0, -d / 2.0), gait.omega(), 0.25);
        assert!(e.position.y.abs() < 1e-15);
        assert!((e.velocity.y - v).abs() < 1e-15);
    }
}

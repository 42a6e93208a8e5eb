//! The waypoint of the next cycle on the circular arc (sec. 2.1, made
//! explicit in NOTES.md).
//!
//! From the pose (p, a1) and the command, V = FS h + SS n, theta = TS T, and
//! p' = p + T sinc(theta/2) R(theta/2) V, a2 = a1 + theta.
//! Method: `libm` sine and cosine; sinc by its Taylor series below 1e-4 rad,
//! where the quotient loses digits. Error: a few ulp of f64.

use crate::command::Command;
use crate::real::{self, Real};
use crate::vec2::Vec2;

/// sin(x)/x, with its limit 1 at x = 0.
pub fn sinc(x: Real) -> Real {
    if real::fabs(x) < 1e-4 {
        1.0 - x * x / 6.0
    } else {
        real::sin(x) / x
    }
}

/// The COM position one cycle of `cycle_time` after `position` at heading
/// `yaw`, moving on the arc the command defines.
///
/// ```
/// use gait_f64::{waypoint, Command, Vec2};
/// // A quarter turn in place moves nothing.
/// let p = waypoint::waypoint(Vec2::ZERO, 0.0, Command::new(0.0, 0.0, 1.0), 0.5);
/// assert_eq!(p, Vec2::ZERO);
/// // Straight ahead: p + V T.
/// let p = waypoint::waypoint(Vec2::ZERO, 0.0, Command::new(0.14, 0.0, 0.0), 0.5);
/// assert!((p.x - 0.07).abs() < 1e-15);
/// ```
pub fn waypoint(position: Vec2, yaw: Real, command: Command, cycle_time: Real) -> Vec2 {
    let half_turn = command.turn * cycle_time / 2.0;
    let velocity_body = Vec2::new(command.forward, command.side);
    let chord = velocity_body.rotated(yaw + half_turn) * (cycle_time * sinc(half_turn));
    position + chord
}

#[cfg(all(test, not(feature = "f32")))]
mod tests {
    use super::*;

    /// The arc's end is on the circle of radius |V|/TS around the centre to
    /// the left of V, and the arc length is |V| T.
    #[test]
    fn waypoint_lies_on_the_circle() {
        let cmd = Command::new(0.2, 0.05, 0.8);
        let (t, yaw) = (0.5, 0.3);
        let p0 = Vec2::new(1.0, -2.0);
        let v = Vec2::new(cmd.forward, cmd.side).rotated(yaw);
        let radius = v.norm() / cmd.turn;
        let centre = p0 + Vec2::new(-v.y, v.x) * (1.0 / cmd.turn);
        let p1 = waypoint(p0, yaw, cmd, t);
        assert!(((p1 - centre).norm() - radius).abs() < 1e-12);
        // The angle swept around the centre is theta = TS T.
        let a0 = real::atan2((p0 - centre).y, (p0 - centre).x);
        let a1 = real::atan2((p1 - centre).y, (p1 - centre).x);
        assert!((a1 - a0 - cmd.turn * t).abs() < 1e-12);
    }

    #[test]
    fn sinc_is_continuous_at_the_switch() {
        let x = 1e-4;
        assert!((sinc(x * (1.0 - 1e-12)) - real::sin(x) / x).abs() < 1e-15);
    }
}

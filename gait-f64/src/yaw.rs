//! Yaw of the COM during a cycle (2.3.15) and of the stance feet
//! (2.3.16)-(2.3.17).
//!
//! Angles are reported wrapped to (-pi, pi]; the turn of a cycle, theta =
//! TS T, is kept apart so that interpolation never crosses the wrap.
//! Method: direct evaluation. Error: a few ulp.

use crate::config::YawSplit;
use crate::real::{self, Real};
use real::consts::{PI, TAU};

/// The angle wrapped to (-pi, pi].
pub fn wrap(angle: Real) -> Real {
    let mut a = real::remainder(angle, TAU);
    if a <= -PI {
        a += TAU;
    }
    a
}

/// COM yaw at `fraction` = t/T of the cycle (2.3.15):
/// a(t) = (a2 - a1) t/T + a1, with a2 - a1 = `turn`.
pub fn com(yaw_start: Real, turn: Real, fraction: Real) -> Real {
    wrap(yaw_start + turn * fraction)
}

/// Left and right stance yaws (2.3.16)-(2.3.17).
///
/// ```
/// use gait_f64::{yaw, YawSplit};
/// let (l, r) = yaw::stance(0.0, 0.4, YawSplit::Quarter);
/// assert!((l - 0.3).abs() < 1e-15 && (r - 0.1).abs() < 1e-15);
/// ```
pub fn stance(yaw_start: Real, turn: Real, split: YawSplit) -> (Real, Real) {
    let (left, right) = match split {
        YawSplit::Quarter => (0.75, 0.25),
        YawSplit::Half => (0.5, 0.5),
    };
    (
        wrap(yaw_start + turn * left),
        wrap(yaw_start + turn * right),
    )
}

/// The signed difference `to - from`, taken the short way round.
pub fn difference(from: Real, to: Real) -> Real {
    wrap(to - from)
}

#[cfg(all(test, not(feature = "f32")))]
mod tests {
    use super::*;

    #[test]
    fn wrap_lands_in_half_open_interval() {
        for k in -20..=20 {
            let a = 0.37 + Real::from(k) * TAU;
            assert!((wrap(a) - 0.37).abs() < 1e-12);
        }
        assert_eq!(wrap(PI), PI);
        assert_eq!(wrap(-PI), PI);
    }
}

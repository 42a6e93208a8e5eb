//! Swing-foot curves (sec. 2.4, the polynomials of NOTES.md).
//!
//! With s = elapsed / (T/2) in [0, 1]:
//! height z = 16 h s^2 (1 - s)^2, the quartic with zero height and vertical
//! speed at lift-off and touch-down and its peak h at s = 1/2;
//! horizontal position and yaw q = q0 + (q1 - q0)(3 s^2 - 2 s^3), the cubic
//! with zero speed at both ends. Method: Horner form. Error: a few ulp.

use crate::plan::Pose;
use crate::real::Real;
use crate::vec2::Vec2;
use crate::yaw;

/// One foot at a tick.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Foot {
    /// Ground-plane position of the foot centre (m).
    pub position: Vec2,
    /// Height above the ground (m).
    pub z: Real,
    /// Yaw (rad).
    pub yaw: Real,
}

impl Foot {
    /// A foot on the ground at `p`.
    pub fn ground(p: &Pose) -> Foot {
        Foot {
            position: p.position,
            z: 0.0,
            yaw: p.yaw,
        }
    }
}

/// The swing foot between two poses at phase `s`, peak `height` (sec. 2.4):
/// position and yaw blended by [`blend`], height [`height`].
pub fn foot(from: &Pose, to: &Pose, s: Real, height: Real) -> Foot {
    let b = blend(s);
    Foot {
        position: from.position + (to.position - from.position) * b,
        z: self::height(s, height),
        yaw: yaw::wrap(from.yaw + yaw::difference(from.yaw, to.yaw) * b),
    }
}

/// Height of the swing foot at phase `s`, peak `height` (m).
pub fn height(s: Real, height: Real) -> Real {
    let u = s * (1.0 - s);
    16.0 * height * u * u
}

/// The cubic blend 3 s^2 - 2 s^3 from 0 to 1.
///
/// ```
/// use gait_f64::swing::blend;
/// assert_eq!(blend(0.0), 0.0);
/// assert_eq!(blend(0.5), 0.5);
/// assert_eq!(blend(1.0), 1.0);
/// ```
pub fn blend(s: Real) -> Real {
    s * s * (3.0 - 2.0 * s)
}

#[cfg(all(test, not(feature = "f32")))]
mod tests {
    use super::*;

    #[test]
    fn curves_start_and_end_at_rest() {
        let h = 1e-7;
        for s in [0.0, 1.0] {
            let dz = (height(s + h, 0.03) - height(s - h, 0.03)) / (2.0 * h);
            let dq = (blend(s + h) - blend(s - h)) / (2.0 * h);
            assert!(dz.abs() < 1e-6 && dq.abs() < 1e-6);
            assert!(height(s, 0.03).abs() < 1e-18);
        }
        assert!((height(0.5, 0.03) - 0.03).abs() < 1e-17);
        // The peak is the maximum.
        for i in 0..=100 {
            assert!(height(Real::from(i) / 100.0, 0.03) <= 0.03 + 1e-17);
        }
    }
}

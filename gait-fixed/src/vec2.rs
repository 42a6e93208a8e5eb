//! A plane vector in the world frame (x forward, y left), Q16.16.

use crate::math::{add, dot30, sub};
use fixed::types::{I16F16, I2F30};

/// A 2-D vector of Q16.16 components.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Vec2 {
    /// Forward component (world x).
    pub x: I16F16,
    /// Left component (world y).
    pub y: I16F16,
}

/// A unit vector (cos, sin) in Q2.30.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Unit {
    /// cos of the angle.
    pub cos: I2F30,
    /// sin of the angle.
    pub sin: I2F30,
}

/// A plane vector in Q8.24 bits (|components| below 128): the chord,
/// end velocity and stop offset the foot solve reads, kept 8 bits finer
/// than Q16.16 because the solve multiplies their rounding by up to
/// 1/(wT/2)^2 ([`crate::foot_solve`]).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Fine {
    /// x in 2^-24.
    pub x: i32,
    /// y in 2^-24.
    pub y: i32,
}

impl Fine {
    /// The zero vector.
    pub const ZERO: Fine = Fine { x: 0, y: 0 };

    /// `u` scaled by `k`, each component rounded once to Q8.24
    /// (Q16.16 x Q2.30 is Q18.46: 22 bits off).
    pub fn of_unit(u: Unit, k: I16F16) -> Fine {
        let c = |v: I2F30| (crate::mac::mac(1 << 21, k.to_bits(), v.to_bits()) >> 22) as i32;
        Fine {
            x: c(u.cos),
            y: c(u.sin),
        }
    }

    /// The nearest Q16.16 vector (ties up).
    pub fn coarse(self) -> Vec2 {
        let c = |v: i32| I16F16::from_bits((v >> 8) + ((v >> 7) & 1));
        Vec2::new(c(self.x), c(self.y))
    }
}

impl Unit {
    /// The heading of `angle`.
    pub fn of(angle: crate::trig::Angle) -> Unit {
        let (sin, cos) = angle.sin_cos();
        Unit { cos, sin }
    }

    /// The unit vector 90 degrees to the left.
    pub fn left(self) -> Unit {
        Unit {
            cos: -self.sin,
            sin: self.cos,
        }
    }
}

impl Vec2 {
    /// The zero vector.
    pub const ZERO: Vec2 = Vec2::new(I16F16::ZERO, I16F16::ZERO);

    /// A vector from its components.
    pub const fn new(x: I16F16, y: I16F16) -> Self {
        Vec2 { x, y }
    }

    /// Rotated counter-clockwise by the angle of `u`.
    #[must_use]
    pub fn rotated(self, u: Unit) -> Vec2 {
        Vec2::new(
            dot30(self.x, u.cos, self.y, -u.sin),
            dot30(self.x, u.sin, self.y, u.cos),
        )
    }

    /// The component along `u`.
    pub fn along(self, u: Unit) -> I16F16 {
        dot30(self.x, u.cos, self.y, u.sin)
    }

    /// `u` scaled by `k`.
    pub fn of_unit(u: Unit, k: I16F16) -> Vec2 {
        Vec2::new(crate::math::mul30(k, u.cos), crate::math::mul30(k, u.sin))
    }
}

/// Saturating sum (at +-32768 m: the plan flags `Limits::RANGE` where a
/// position could reach it).
impl core::ops::Add for Vec2 {
    type Output = Vec2;
    fn add(self, o: Vec2) -> Vec2 {
        Vec2::new(add(self.x, o.x), add(self.y, o.y))
    }
}

/// Saturating difference.
impl core::ops::Sub for Vec2 {
    type Output = Vec2;
    fn sub(self, o: Vec2) -> Vec2 {
        Vec2::new(sub(self.x, o.x), sub(self.y, o.y))
    }
}

/// Negation, saturating at the most negative value.
impl core::ops::Neg for Vec2 {
    type Output = Vec2;
    fn neg(self) -> Vec2 {
        Vec2::new(self.x.saturating_neg(), self.y.saturating_neg())
    }
}

//! A plane vector in the world frame (x forward, y left), metres or m/s.

use crate::real::{self, Real};
use core::ops::{Add, AddAssign, Mul, Neg, Sub};

/// A 2-D vector.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Vec2 {
    /// Forward component (world x).
    pub x: Real,
    /// Left component (world y).
    pub y: Real,
}

impl Vec2 {
    /// The zero vector.
    pub const ZERO: Vec2 = Vec2 { x: 0.0, y: 0.0 };

    /// A vector from its components.
    pub const fn new(x: Real, y: Real) -> Self {
        Vec2 { x, y }
    }

    /// The unit vector at heading `yaw`: `(cos yaw, sin yaw)`.
    pub fn heading(yaw: Real) -> Self {
        let (s, c) = real::sincos(yaw);
        Vec2::new(c, s)
    }

    /// The unit vector to the left of heading `yaw`: `(-sin yaw, cos yaw)`.
    pub fn left_of(yaw: Real) -> Self {
        let (s, c) = real::sincos(yaw);
        Vec2::new(-s, c)
    }

    /// Rotates counter-clockwise by `angle` (the usual rotation matrix R(angle)).
    pub fn rotated(self, angle: Real) -> Self {
        let (s, c) = real::sincos(angle);
        Vec2::new(c * self.x - s * self.y, s * self.x + c * self.y)
    }

    /// Scalar product.
    pub fn dot(self, other: Vec2) -> Real {
        self.x * other.x + self.y * other.y
    }

    /// Euclidean length.
    pub fn norm(self) -> Real {
        real::hypot(self.x, self.y)
    }

    /// True when both components are finite.
    pub fn is_finite(self) -> bool {
        self.x.is_finite() && self.y.is_finite()
    }
}

impl Add for Vec2 {
    type Output = Vec2;
    fn add(self, o: Vec2) -> Vec2 {
        Vec2::new(self.x + o.x, self.y + o.y)
    }
}

impl AddAssign for Vec2 {
    fn add_assign(&mut self, o: Vec2) {
        *self = *self + o;
    }
}

impl Sub for Vec2 {
    type Output = Vec2;
    fn sub(self, o: Vec2) -> Vec2 {
        Vec2::new(self.x - o.x, self.y - o.y)
    }
}

impl Neg for Vec2 {
    type Output = Vec2;
    fn neg(self) -> Vec2 {
        Vec2::new(-self.x, -self.y)
    }
}

impl Mul<Real> for Vec2 {
    type Output = Vec2;
    fn mul(self, k: Real) -> Vec2 {
        Vec2::new(self.x * k, self.y * k)
    }
}

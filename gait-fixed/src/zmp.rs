//! The ZMP (1.3.4) on a stance foot and the foot-rectangle check.
//!
//! On a stance the model ZMP is the foot; the point-mass ZMP is
//! p + (1 - f^2)(x - p). Method: one product per component. Error: 1/2 LSB.

use crate::math::{add, mul};
use crate::vec2::{Unit, Vec2};
use fixed::types::I16F16;

/// The point-mass ZMP for the COM at `com` on the stance at `stance`.
pub fn point_mass(share: I16F16, com: Vec2, stance: Vec2) -> Vec2 {
    let d = com.minus(stance);
    Vec2::new(
        add(stance.x, mul(share, d.x)),
        add(stance.y, mul(share, d.y)),
    )
}

/// Whether `share * offset` lies on a foot of `length` x `width` whose
/// heading is `heading`.
pub fn on_foot(share: I16F16, offset: Vec2, heading: Unit, length: I16F16, width: I16F16) -> bool {
    let along = mul(share, offset.along(heading)).saturating_abs();
    let across = mul(share, offset.along(heading.left())).saturating_abs();
    along.saturating_mul_int(2) <= length && across.saturating_mul_int(2) <= width
}

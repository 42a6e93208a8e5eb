//! The ZMP (1.3.4) on a stance foot and the foot-rectangle check.
//!
//! On a stance the model ZMP is the foot; the point-mass ZMP is
//! p + (1 - f^2)(x - p). Method: one product per component. Error: 1/2 LSB.

use crate::config::Gait;
use crate::math::{add, mul};
use crate::vec2::{Unit, Vec2};

/// The point-mass ZMP of `gait` for the COM at `com` on the stance at
/// `stance`.
pub fn point_mass(gait: &Gait, com: Vec2, stance: Vec2) -> Vec2 {
    let share = gait.point_mass_share;
    let d = com.minus(stance);
    Vec2::new(
        add(stance.x, mul(share, d.x)),
        add(stance.y, mul(share, d.y)),
    )
}

/// Whether the point-mass ZMP of a COM at `offset` from a stance foot of
/// `gait` whose heading is `heading` lies on that foot:
/// |share * offset| within half the foot's length and width.
pub fn on_foot(gait: &Gait, offset: Vec2, heading: Unit) -> bool {
    let share = gait.point_mass_share;
    let (length, width) = (gait.config.foot_length, gait.config.foot_width);
    let along = mul(share, offset.along(heading)).saturating_abs();
    let across = mul(share, offset.along(heading.left())).saturating_abs();
    along.saturating_mul_int(2) <= length && across.saturating_mul_int(2) <= width
}

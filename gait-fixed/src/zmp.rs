//! The ZMP (1.3.4) on a stance foot.
//!
//! On a stance the model ZMP is the foot; the point-mass ZMP is
//! p + (1 - f^2)(x - p). Method: one product per component. Error: 1/2 LSB.

use crate::gait::Gait;
use crate::math::{add, mul};
use crate::vec2::Vec2;

/// The point-mass ZMP of `gait` for the COM at `com` on the stance at
/// `stance`.
pub fn point_mass(gait: &Gait, com: Vec2, stance: Vec2) -> Vec2 {
    let share = gait.point_mass_share;
    let d = com - stance;
    Vec2::new(
        add(stance.x, mul(share, d.x)),
        add(stance.y, mul(share, d.y)),
    )
}

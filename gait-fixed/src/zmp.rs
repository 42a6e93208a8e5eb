//! The ZMP (1.3.4) on a stance foot and the foot-rectangle check.
//!
//! On a stance the model ZMP is the foot; the point-mass ZMP is
//! p + (1 - f^2)(x - p). Method: one product per component. Error: 1/2 LSB.
//! The foot check compares the exact offset along and across the foot
//! (two products each, not rounded) with limits from validation: no
//! rounding at all, so it errs only by the stored share and unit vectors.

use crate::gait::Gait;
use crate::math::{add, mul};
use crate::vec2::{Unit, Vec2};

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

/// Whether the point-mass ZMP of a COM at `offset` from a stance foot of
/// `gait` whose heading is `heading` lies on that foot, at least
/// `zmp_margin` inside its edges: |share * offset| within half the foot's
/// length and width less the margin, compared exactly (`Gait::zmp_reach`).
pub fn on_foot(gait: &Gait, offset: Vec2, heading: Unit) -> bool {
    // -r <= d <= r as one unsigned compare, d + r <= 2r: no negation (for
    // |d|, LLVM's AVR code picked the wrong value: the golden vectors
    // caught it), and |d| < 2^62 with r <= 2^62 cannot wrap.
    let within = |d: i64, (r, span): (u64, u64)| (d as u64).wrapping_add(r) <= span;
    let [length, width] = gait.zmp_reach;
    within(offset.along_exact(heading), length) && within(offset.along_exact(heading.left()), width)
}

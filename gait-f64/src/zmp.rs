//! The zero moment point (1.3.4) and the support polygon.
//!
//! p = x - x''/w^2 with the model's w: on a stance foot it is the foot
//! itself (the free LIPM). With the point-mass sqrt(g/H) instead it is
//! p + (1 - f^2)(x - p) for omega factor f: how far a real robot's ZMP
//! would move inside the foot. Method: direct evaluation.

use crate::gait::Gait;
use crate::real::{self, Real};
use crate::vec2::Vec2;

/// The point-mass ZMP p + (1 - f^2)(x - p) of `gait` for the COM at `com`
/// on the stance at `stance`.
pub fn point_mass(gait: &Gait, com: Vec2, stance: Vec2) -> Vec2 {
    stance + (com - stance) * gait.point_mass_share()
}

/// How far inside its foot the point-mass ZMP of a COM at `offset` from
/// the centre of a stance foot of `gait` with `yaw` is (m; negative
/// outside): the smaller of the margins along and across the foot.
pub fn margin(gait: &Gait, offset: Vec2, yaw: Real) -> Real {
    let c = gait.config();
    let d = offset * gait.point_mass_share();
    let along = c.foot_length / 2.0 - real::fabs(d.dot(Vec2::heading(yaw)));
    let across = c.foot_width / 2.0 - real::fabs(d.dot(Vec2::left_of(yaw)));
    along.min(across)
}

/// ZMP of (1.3.4) for the COM at `position` with `acceleration`.
pub fn zmp(position: Vec2, acceleration: Vec2, omega: Real) -> Vec2 {
    position - acceleration * (1.0 / (omega * omega))
}

/// The corners of a foot of `length` x `width` centred at `centre` with `yaw`.
pub fn foot_corners(centre: Vec2, yaw: Real, length: Real, width: Real) -> [Vec2; 4] {
    let h = Vec2::heading(yaw) * (length / 2.0);
    let n = Vec2::left_of(yaw) * (width / 2.0);
    [
        centre + h + n,
        centre - h + n,
        centre - h - n,
        centre + h - n,
    ]
}

/// Whether `point` lies on the foot (boundary included, `slack` metres of
/// tolerance).
pub fn on_foot(
    point: Vec2,
    centre: Vec2,
    yaw: Real,
    length: Real,
    width: Real,
    slack: Real,
) -> bool {
    let d = point - centre;
    real::fabs(d.dot(Vec2::heading(yaw))) <= length / 2.0 + slack
        && real::fabs(d.dot(Vec2::left_of(yaw))) <= width / 2.0 + slack
}

/// Whether `point` lies in the convex hull of `points` (with `slack`).
pub fn in_hull(point: Vec2, points: &[Vec2], slack: Real) -> bool {
    // Gift-wrap the hull edges: the point is inside iff it is on the inner
    // side of every edge of the hull. An edge (a, b) is a hull edge when all
    // points lie on its left; then the point must lie on its left too.
    let cross = |a: Vec2, b: Vec2, p: Vec2| (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
    for (i, &a) in points.iter().enumerate() {
        for (j, &b) in points.iter().enumerate() {
            if i == j || (b - a).norm() < 1e-12 {
                continue;
            }
            let edge = points.iter().all(|&q| cross(a, b, q) >= -1e-12);
            if edge && cross(a, b, point) < -slack * (b - a).norm() {
                return false;
            }
        }
    }
    true
}

#[cfg(all(test, not(feature = "f32")))]
mod tests {
    use super::*;

    #[test]
    fn hull_of_two_feet() {
        let mut pts = [Vec2::ZERO; 8];
        pts[..4].copy_from_slice(&foot_corners(Vec2::new(0.0, 0.045), 0.0, 0.1, 0.06));
        pts[4..].copy_from_slice(&foot_corners(Vec2::new(0.0, -0.045), 0.0, 0.1, 0.06));
        assert!(in_hull(Vec2::ZERO, &pts, 0.0));
        assert!(in_hull(Vec2::new(0.05, 0.075), &pts, 1e-12));
        assert!(!in_hull(Vec2::new(0.0, 0.08), &pts, 0.0));
        assert!(!in_hull(Vec2::new(0.06, 0.0), &pts, 0.0));
    }
}

//! Walkability measured from a walk's samples with geometry of its own,
//! independent of the planners' checks: the feet as rotated rectangles,
//! the support polygon (a foot, or the convex hull of both), the point-mass
//! ZMP's signed distance from its edge, and the distance between the two
//! footprints (negative where they overlap).
//!
//! Method: exact plane geometry in f64 (corners from the yaw, Andrew's
//! monotone-chain hull, point-to-segment distances, the separating-axis
//! test for the overlap depth). Error: a few ulp of the coordinates; the
//! tests compare with closed forms and with brute-force sampling.

use gait_f64::{Sample, Support, Vec2};

/// How far under its promises a sample may come (m): the planners'
/// slack (`gait_types::WALKABLE_SLACK`, 0.12 mm: a kept command's margins
/// may drift that far) and a micrometre of rounding. Measured: with no
/// slack the fixed engine's walks come 8 LSB under within 1,000 property
/// cases; with it, neither engine's do.
pub const TOLERANCE: f64 = gait_types::WALKABLE_SLACK as f64 / 65536.0 + 1e-6;

/// The promise sample `s` of a walk of configuration `c` breaks, described:
/// the point-mass ZMP less than `zmp_margin` inside the support polygon, or
/// the footprints nearer than `min_foot_gap`, by more than [`TOLERANCE`].
pub fn broken(s: &Sample, c: &gait_f64::Config) -> Option<String> {
    let m = measure(s, c.foot_length, c.foot_width);
    if m.zmp_margin < c.zmp_margin - TOLERANCE {
        Some(format!(
            "tick {}: ZMP {:.2} mm inside ({:?}), margin {} mm",
            s.tick,
            m.zmp_margin * 1e3,
            s.support,
            c.zmp_margin * 1e3
        ))
    } else if m.foot_gap < c.min_foot_gap - TOLERANCE {
        Some(format!(
            "tick {}: feet {:.2} mm apart ({:?}), gap {} mm",
            s.tick,
            m.foot_gap * 1e3,
            s.support,
            c.min_foot_gap * 1e3
        ))
    } else {
        None
    }
}

/// A foot's sole on the ground (or its shadow, for a swinging foot).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Footprint {
    /// Centre (m).
    pub centre: Vec2,
    /// Yaw (rad).
    pub yaw: f64,
    /// Length along the foot (m).
    pub length: f64,
    /// Width across the foot (m).
    pub width: f64,
}

impl Footprint {
    /// The four corners, counter-clockwise.
    pub fn corners(&self) -> [Vec2; 4] {
        let h = Vec2::heading(self.yaw) * (self.length / 2.0);
        let n = Vec2::left_of(self.yaw) * (self.width / 2.0);
        let c = self.centre;
        [c + h - n, c + h + n, c - h + n, c - h - n]
    }
}

fn cross(o: Vec2, a: Vec2, b: Vec2) -> f64 {
    (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x)
}

/// The convex hull of `points`, counter-clockwise, without collinear
/// points (Andrew's monotone chain).
pub fn hull(points: &[Vec2]) -> Vec<Vec2> {
    let mut p: Vec<Vec2> = points.to_vec();
    p.sort_by(|a, b| a.x.total_cmp(&b.x).then(a.y.total_cmp(&b.y)));
    p.dedup();
    if p.len() < 3 {
        return p;
    }
    let mut lower: Vec<Vec2> = Vec::new();
    for &q in &p {
        while lower.len() >= 2 && cross(lower[lower.len() - 2], lower[lower.len() - 1], q) <= 0.0 {
            lower.pop();
        }
        lower.push(q);
    }
    let mut upper: Vec<Vec2> = Vec::new();
    for &q in p.iter().rev() {
        while upper.len() >= 2 && cross(upper[upper.len() - 2], upper[upper.len() - 1], q) <= 0.0 {
            upper.pop();
        }
        upper.push(q);
    }
    lower.pop();
    upper.pop();
    lower.extend(upper);
    lower
}

/// Distance from `p` to the segment `a`-`b`.
fn segment_distance(p: Vec2, a: Vec2, b: Vec2) -> f64 {
    let ab = b - a;
    let len2 = ab.dot(ab);
    let t = if len2 > 0.0 {
        ((p - a).dot(ab) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (p - (a + ab * t)).norm()
}

fn edges(poly: &[Vec2]) -> impl Iterator<Item = (Vec2, Vec2)> + '_ {
    (0..poly.len()).map(move |i| (poly[i], poly[(i + 1) % poly.len()]))
}

/// Whether `p` is inside the convex polygon `poly` (counter-clockwise),
/// its boundary included.
pub fn inside(p: Vec2, poly: &[Vec2]) -> bool {
    edges(poly).all(|(a, b)| cross(a, b, p) >= 0.0)
}

/// The signed distance of `p` from the boundary of the convex polygon
/// `poly` (counter-clockwise): positive inside, negative outside.
pub fn signed_distance(p: Vec2, poly: &[Vec2]) -> f64 {
    let d = edges(poly)
        .map(|(a, b)| segment_distance(p, a, b))
        .fold(f64::INFINITY, f64::min);
    if inside(p, poly) {
        d
    } else {
        -d
    }
}

/// The distance between two convex polygons (counter-clockwise) when they
/// are apart, and minus the depth of their overlap (the shortest move that
/// separates them, along an edge normal) when they overlap.
pub fn gap(a: &[Vec2], b: &[Vec2]) -> f64 {
    let apart = edges(a).chain(edges(b)).any(|(p, q)| {
        let n = Vec2::new(q.y - p.y, p.x - q.x);
        let (lo_a, hi_a) = project(a, n);
        let (lo_b, hi_b) = project(b, n);
        hi_a < lo_b || hi_b < lo_a
    });
    if apart {
        let to_b = a
            .iter()
            .flat_map(|&p| edges(b).map(move |(s, t)| segment_distance(p, s, t)));
        let to_a = b
            .iter()
            .flat_map(|&p| edges(a).map(move |(s, t)| segment_distance(p, s, t)));
        to_b.chain(to_a).fold(f64::INFINITY, f64::min)
    } else {
        let depth = edges(a)
            .chain(edges(b))
            .map(|(p, q)| {
                let n = Vec2::new(q.y - p.y, p.x - q.x);
                let n = n * (1.0 / n.norm());
                let (lo_a, hi_a) = project(a, n);
                let (lo_b, hi_b) = project(b, n);
                (hi_a - lo_b).min(hi_b - lo_a)
            })
            .fold(f64::INFINITY, f64::min);
        -depth
    }
}

fn project(poly: &[Vec2], n: Vec2) -> (f64, f64) {
    poly.iter()
        .map(|p| p.dot(n))
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        })
}

/// What one sample says about walkability.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Measures {
    /// The point-mass ZMP (the real robot's, sec. 1.4).
    pub zmp_real: Vec2,
    /// Its signed distance from the edge of the support polygon (the
    /// stance foot, or the hull of both feet in double support): positive
    /// inside (m).
    pub zmp_margin: f64,
    /// The distance between the two footprints seen from above, minus
    /// the overlap depth where they overlap (m).
    pub foot_gap: f64,
    /// Whether both feet are on the ground.
    pub both_down: bool,
}

/// The measures of `s` for feet of `length` x `width`.
pub fn measure(s: &Sample, length: f64, width: f64) -> Measures {
    let print = |position, yaw| Footprint {
        centre: position,
        yaw,
        length,
        width,
    };
    let left = print(s.left.position, s.left.yaw).corners();
    let right = print(s.right.position, s.right.yaw).corners();
    let support = match s.support {
        Support::Left => left.to_vec(),
        Support::Right => right.to_vec(),
        Support::Double => {
            let mut all = left.to_vec();
            all.extend_from_slice(&right);
            hull(&all)
        }
    };
    Measures {
        zmp_real: s.zmp_point_mass,
        zmp_margin: signed_distance(s.zmp_point_mass, &support),
        foot_gap: gap(&left, &right),
        both_down: s.left.z == 0.0 && s.right.z == 0.0,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rect(x: f64, y: f64, yaw: f64) -> [Vec2; 4] {
        Footprint {
            centre: Vec2::new(x, y),
            yaw,
            length: 0.1,
            width: 0.06,
        }
        .corners()
    }

    #[test]
    fn distances_of_rectangles_in_closed_form() {
        // Side by side, 0.09 apart centre to centre: 0.03 between the soles.
        assert!((gap(&rect(0.0, 0.0, 0.0), &rect(0.0, 0.09, 0.0)) - 0.03).abs() < 1e-15);
        // Overlapping by 0.01 across.
        assert!((gap(&rect(0.0, 0.0, 0.0), &rect(0.0, 0.05, 0.0)) + 0.01).abs() < 1e-15);
        // One turned a quarter: its half-length 0.05 now runs across.
        let turned = rect(0.0, 0.09, core::f64::consts::FRAC_PI_2);
        assert!((gap(&rect(0.0, 0.0, 0.0), &turned) - 0.01).abs() < 1e-15);
        // A corner towards an edge: turned 45 degrees, the half-diagonal
        // of 0.05 x 0.03 reaches (0.05 + 0.03)/sqrt(2) towards the other.
        let corner = rect(0.0, 0.2, core::f64::consts::FRAC_PI_4);
        let reach = (0.05 + 0.03) / core::f64::consts::SQRT_2;
        assert!((gap(&rect(0.0, 0.0, 0.0), &corner) - (0.2 - 0.03 - reach)).abs() < 1e-15);
    }

    #[test]
    fn the_zmp_margin_in_closed_form() {
        let foot = rect(0.0, 0.0, 0.3);
        assert!((signed_distance(Vec2::ZERO, &foot) - 0.03).abs() < 1e-15);
        let out = Vec2::heading(0.3) * 0.07;
        assert!((signed_distance(out, &foot) + 0.02).abs() < 1e-15);
        // Double support: the hull of two feet side by side spans the gap.
        let mut both = rect(0.0, 0.045, 0.0).to_vec();
        both.extend_from_slice(&rect(0.0, -0.045, 0.0));
        let h = hull(&both);
        assert_eq!(h.len(), 4);
        assert!((signed_distance(Vec2::ZERO, &h) - 0.05).abs() < 1e-15);
        assert!((signed_distance(Vec2::new(0.0, 0.08), &h) + 0.005).abs() < 1e-15);
    }

    /// Against brute force: the distance between random rectangles is the
    /// smallest distance between points sampled on their outlines, within
    /// the sampling step; overlapping rectangles share a sampled point.
    #[test]
    fn gaps_agree_with_sampled_outlines() {
        let mut lcg = gait_types::Lcg::new(7);
        let mut u = || f64::from(lcg.next_u32()) / 4_294_967_296.0;
        for _ in 0..100 {
            let a = rect(0.0, 0.0, u() * 6.3);
            let b = rect(u() * 0.3 - 0.15, u() * 0.3 - 0.15, u() * 6.3);
            let outline = |p: &[Vec2; 4]| -> Vec<Vec2> {
                edges(p)
                    .flat_map(|(s, t)| (0..100).map(move |k| s + (t - s) * (f64::from(k) / 100.0)))
                    .collect()
            };
            let (oa, ob) = (outline(&a), outline(&b));
            let g = gap(&a, &b);
            if g > 0.0 {
                let sampled = oa
                    .iter()
                    .flat_map(|p| ob.iter().map(move |q| (*p - *q).norm()))
                    .fold(f64::INFINITY, f64::min);
                assert!(sampled >= g - 1e-12 && sampled <= g + 1e-3, "{g} {sampled}");
            } else {
                let shared = oa.iter().any(|p| inside(*p, &b)) || ob.iter().any(|p| inside(*p, &a));
                assert!(shared, "{g}");
            }
        }
    }
}

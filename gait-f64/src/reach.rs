//! How far a leg is from the end of its reach: the walkability rule that
//! keeps every planned foot where its leg can put it.
//!
//! The leg reaches farthest with the knee at the low end of its range k
//! (straight when k <= 0): hip to ankle R = sqrt(t^2 + s^2 + 2 t s cos k)
//! for thigh t and shank s (the law of cosines). The planner keeps each
//! leg [`gait_types::LEG_REACH_RESERVE`] short of it, a radius r = R less
//! the reserve. A foot on the ground at sole position a (its ankle
//! ankle_height above the sole) is within r of the hip h when
//!
//! (r^2 - dz^2 - |h - a|^2) / (2 (t + s)) >= 0,
//!
//! dz the hip's constant height above the ankle (com_height - hip_drop
//! cos p - ankle_height for torso pitch p) and |h - a| the horizontal
//! distance: the margin, in metres, which near the edge is about r less
//! the hip-to-ankle distance (times R / (t + s), 1 for a knee that may
//! straighten). The scale 1 / (2 (t + s)) needs no square root and is at
//! most 25 per metre for the shortest legs validation accepts. The hip is
//! the COM plus the hip joint's offset (-hip_drop sin p, +/- hip_width/2)
//! turned by the COM's yaw (the body frame, [`crate::body`]). For given
//! yaws the hip and the stances are affine in the command (2.3.14), so
//! this margin is concave in it: between two commands it is at least the
//! straight line between its two values, which is what the planner's
//! scaling of a change and validation's reachable-limit argument need
//! ([`crate::walkability`]).
//!
//! A leg on the ground is checked over its whole stance. Along each
//! world axis the COM's offset from the stance foot is u(t) = A e^(wt) +
//! B e^(-wt) (2.3.1): it runs between its two ends, and past one of them
//! only where its velocity turns, at the one turning point u* with u*^2 =
//! u0^2 - (v0 / w)^2 (the orbital energy v^2 - w^2 u^2 is conserved), on
//! the side of u0. The hip adds its offset, turned by the COM's yaw in the
//! middle of the stance; over the stance's turn theta the offset moves by
//! at most |offset| theta / 2 from there (an arc is longer than its chord),
//! added on both sides. The largest square of each axis's range, summed,
//! bounds |h - a|^2 at every instant of the stance. Each square is of a
//! sum affine in the command, or, through the turning point, of a square
//! root of the state: the stance's margin is concave in the command but
//! for that, and the planner checks the margins of every scaled command
//! before it takes it.
//!
//! A swinging foot is checked at every tick between lift-off and
//! touch-down ([`Reach::swing_margin`]): raised by z, its ankle is r from
//! the hip when r^2 - (dz - z)^2 is the squared horizontal distance, so
//! the lift adds z (2 dz - z) to the room. Raised, the foot is nearer the
//! hip, but the hip moves from the first tick while the swing curve leaves
//! the ground and lands at rest: on a leg near its reach the distance
//! peaks just inside the swing, not at its ends. The hip's offset turns
//! with the COM's yaw; it is taken at one heading of the swing and widened
//! by its sway on each axis, (|dx| + e)^2 + (|dy| + e)^2 >= (|d| + e)^2.
//! The COM comes from the pendulum at each tick (a walking swing), or
//! from the start curve (the start's swing, and a stop's backwards). For
//! given yaws the distance along each axis is affine in the command, so
//! each tick's margin, and their least, is concave in it, as the stance's.
//!
//! The joint ranges are a second room beside r^2 - dz^2
//! ([`crate::joint_room`]): a disc about the point below the hip within
//! which every joint is in range, one for a foot on the ground and one
//! for every height of a swing. A foot on the ground has the least of the
//! two rooms, a swinging one at each tick the least of r^2 - (dz - z)^2
//! and the swing's; the margin stays concave in the command.
//!
//! Method: direct evaluation. Error: a few ulp.

use crate::config::Config;
use crate::pendulum::ComState;
use crate::real::{self, Real};
use crate::vec2::Vec2;
use gait_types::Side;

/// A leg's reach, derived from the configuration.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Reach {
    /// The hip joints' horizontal offsets from the COM in the COM's yawed
    /// frame, left then right (m).
    pub hips: [Vec2; 2],
    /// r^2 - dz^2: the squared horizontal distance from hip to ankle at
    /// which the leg is r long (m^2).
    pub free: Real,
    /// The room of a foot on the ground: the least of `free` and the
    /// joint ranges' ([`crate::joint_room`]) (m^2).
    pub ground: Real,
    /// The joint ranges' room for a swinging foot, at every height it
    /// passes (m^2).
    pub swing: Real,
    /// 1 / (2 (t + s)), the margin's scale (1/m).
    pub inv_two_reach: Real,
    /// dz, the hip's height above the ankle of a foot on the ground (m).
    pub drop: Real,
}

/// One swing of a leg, for [`Reach::swing_margin`]: the foot from its
/// last stance to its next at the swing curve's peak `height`
/// ([`crate::swing`]), the hip's offset turned by the COM's yaw `yaw`,
/// from which the COM's yaw differs by at most `turn` / 2 over the swing.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Swing {
    /// The swinging leg.
    pub side: Side,
    /// Where the foot lifts.
    pub from: Vec2,
    /// Where it lands.
    pub to: Vec2,
    /// The swing curve's peak height (m).
    pub height: Real,
    /// The COM's yaw the hip's offset is turned by (rad).
    pub yaw: Real,
    /// Twice the most the COM's yaw differs from `yaw` over the swing
    /// (rad).
    pub turn: Real,
}

impl Reach {
    /// The reach of the configured legs, or the joint range that leaves
    /// the ankle no room ([`crate::joint_room::rooms`]).
    pub fn of(c: &Config) -> Result<Reach, gait_types::ConfigError> {
        let b = &c.body;
        let (t, s) = (b.thigh, b.shank);
        let knee = b.joint_range[gait_types::Joint::Knee.index()][0].max(0.0);
        let full = real::sqrt(t * t + s * s + 2.0 * t * s * real::cos(knee));
        let reserve = gait_types::LEG_REACH_RESERVE as Real / 65536.0;
        let r = (full - reserve).max(0.0);
        let (sp, cp) = (real::sin(b.torso_pitch), real::cos(b.torso_pitch));
        let dz = c.com_height - b.hip_drop * cp - b.ankle_height;
        let forward = -b.hip_drop * sp;
        let half = b.hip_width / 2.0;
        let free = r * r - dz * dz;
        let rooms = crate::joint_room::rooms(c, r, dz)?;
        Ok(Reach {
            hips: [Vec2::new(forward, half), Vec2::new(forward, -half)],
            free,
            ground: free.min(rooms.ground),
            swing: rooms.swing,
            inv_two_reach: 1.0 / (2.0 * (t + s)),
            drop: dz,
        })
    }

    /// The margin (m) of the leg of `side` over its foot on the ground at
    /// `sole`, with the COM at `com` and yawed by `yaw`.
    pub fn margin(&self, com: Vec2, yaw: Real, side: Side, sole: Vec2) -> Real {
        let hip = com + self.hips[side as usize].rotated(yaw);
        let d = hip - sole;
        self.of_square(d.dot(d))
    }

    /// The margin (m) of the leg of `side` over its stance foot at `sole`
    /// over the whole stance, the COM on the pendulum (`omega`) about it
    /// from `from` to `to`, its yaw from `yaw` turning by `turn` (see the
    /// module docs).
    #[allow(clippy::too_many_arguments)]
    pub fn stance_margin(
        &self,
        omega: Real,
        from: &ComState,
        to: &ComState,
        yaw: Real,
        turn: Real,
        side: Side,
        sole: Vec2,
    ) -> Real {
        let offset = self.hips[side as usize];
        let hip = offset.rotated(yaw + turn / 2.0);
        let sway = offset.norm() * real::fabs(turn) / 2.0;
        let axis = |u0: Real, u1: Real, v0: Real, v1: Real, h: Real| {
            let (mut lo, mut hi) = (u0.min(u1), u0.max(u1));
            if v0 * v1 < 0.0 {
                let turning = real::sqrt((u0 * u0 - (v0 / omega) * (v0 / omega)).max(0.0));
                let turning = if u0 < 0.0 { -turning } else { turning };
                (lo, hi) = (lo.min(turning), hi.max(turning));
            }
            let (lo, hi) = (lo + h - sway, hi + h + sway);
            (lo * lo).max(hi * hi)
        };
        let (u0, u1) = (from.position - sole, to.position - sole);
        let (v0, v1) = (from.velocity, to.velocity);
        let square = axis(u0.x, u1.x, v0.x, v1.x, hip.x) + axis(u0.y, u1.y, v0.y, v1.y, hip.y);
        self.of_square(square)
    }

    /// The margin (m) of the leg over its swinging foot at each of the
    /// swing's `ticks` strictly between lift-off and touch-down, each the
    /// COM's position and the swing's phase s in (0, 1): the smallest of
    /// (r^2 - (dz - z)^2 - (|dx| + e)^2 - (|dy| + e)^2) / (2 (t + s)), for
    /// the foot raised by z = [`crate::swing::height`] and moved by
    /// [`crate::swing::blend`], (dx, dy) from it to the hip with the
    /// offset turned by the swing's `yaw`, and e = |offset| turn / 2 the
    /// most the offset moves from there (an arc is longer than its chord).
    /// The largest value when there is no tick.
    pub fn swing_margin(&self, swing: &Swing, ticks: impl Iterator<Item = (Vec2, Real)>) -> Real {
        let offset = self.hips[swing.side as usize];
        let hip = offset.rotated(swing.yaw);
        let sway = offset.norm() * real::fabs(swing.turn) / 2.0;
        let step = swing.to - swing.from;
        let least = ticks
            .map(|(com, s)| {
                let z = crate::swing::height(s, swing.height);
                let d = com + hip - (swing.from + step * crate::swing::blend(s));
                let (dx, dy) = (real::fabs(d.x) + sway, real::fabs(d.y) + sway);
                (self.free + z * (2.0 * self.drop - z)).min(self.swing) - dx * dx - dy * dy
            })
            .fold(Real::INFINITY, Real::min);
        least * self.inv_two_reach
    }

    /// The margin for a squared horizontal hip-to-ankle distance.
    fn of_square(&self, square: Real) -> Real {
        (self.ground - square) * self.inv_two_reach
    }
}

#[cfg(all(test, not(feature = "f32")))]
mod tests {
    use super::*;
    use crate::leg::{foot_in_body, Vec3};
    use core::ops::Sub as _;
    use proptest::prelude::*;

    proptest! {
        /// The margin against the body's own geometry: the ankle seen
        /// from the hip in the body frame ([`foot_in_body`]) is within
        /// the reserved reach r exactly when the margin is not negative,
        /// the leg's inverse kinematics then reaches it with the knee in
        /// range, and the margin is (r - D)(r + D) / (2 (t + s)) for the
        /// hip-to-ankle distance D, near the edge the distance left to r.
        /// Feet around the hip out to 1.2 r, on the Drake body (whose knee
        /// may straighten) upright and pitched.
        #[test]
        fn the_margin_is_the_distance_the_leg_has_left(
            pitch in prop::sample::select(&[0.0, 0.2][..]),
            yaw in -3.2f64..3.2,
            (cx, cy) in (-1.0f64..1.0, -1.0f64..1.0),
            left in any::<bool>(),
            dir in -3.2f64..3.2,
            out in 0.0f64..1.2,
        ) {
            let mut c = Config::drake();
            c.body.torso_pitch = pitch;
            // Not the joints' speed: fast servos.
            c.body.max_joint_speed = [100.0; 6];
            let gait = c.validate().unwrap();
            let c = gait.config();
            let (body, leg) = (&c.body, c.body.leg());
            let side = if left { Side::Left } else { Side::Right };
            let reach = Reach::of(c).unwrap();
            // The reserved reach, by the law of cosines at the knee's
            // lowest angle.
            let (t, s, k) = (body.thigh, body.shank, body.joint_range[3][0]);
            let reserve = Real::from(gait_types::LEG_REACH_RESERVE) / 65536.0;
            let r = real::sqrt(t * t + s * s + 2.0 * t * s * real::cos(k)) - reserve;
            let com = Vec2::new(cx, cy);
            let hip = com + reach.hips[side as usize].rotated(yaw);
            let sole = hip + Vec2::heading(dir) * (out * r);
            let m = reach.margin(com, yaw, side, sole);
            let com3 = Vec3::new(com.x, com.y, c.com_height);
            let sole3 = Vec3::new(sole.x, sole.y, 0.0);
            // The validated pitch, on the grid, as the body holds it.
            let (at, turn) = foot_in_body(&leg, com3, yaw, body.torso_pitch, sole3, yaw);
            let distance = at.sub(body.hip(side)).norm();
            prop_assert_eq!(m >= 0.0, distance <= r, "margin {} at {} of {}", m, distance, r);
            // (r^2 - D^2) / (2 (t + s)) = (r - D) (r + D) / (2 (t + s)):
            // near the edge, the distance left.
            let want = (r - distance) * (r + distance) / (2.0 * (t + s));
            prop_assert!((m - want).abs() <= 1e-12, "{} vs {}", m, want);
            if m >= 0.0 {
                let solved = leg.inverse(body.hip(side), at, &turn);
                prop_assert!(!solved.beyond_reach && solved.joints.knee >= k - 1e-9);
            }
        }
    }

    proptest! {
        /// The stance's margin is no more than the leg's margin at any of
        /// 200 instants of the stance, the COM integrated on the pendulum
        /// and the hip turned with the COM's yaw at each; and when the COM
        /// moves along one axis only without turning, it is the least of
        /// them (the turning point is where the leg stretches most).
        #[test]
        fn the_stance_margin_bounds_every_instant(
            (ux, uy) in (-0.08f64..0.08, -0.08f64..0.08),
            (vx, vy) in (-0.8f64..0.8, -0.8f64..0.8),
            yaw in -3.2f64..3.2,
            turn in -0.4f64..0.4,
            left in any::<bool>(),
            one_axis in any::<bool>(),
        ) {
            let gait = Config::drake().validate().unwrap();
            let c = gait.config();
            let reach = Reach::of(c).unwrap();
            let side = if left { Side::Left } else { Side::Right };
            let (w, duration) = (gait.omega(), c.cycle_time / 2.0);
            let sole = Vec2::new(0.3, -0.2);
            let (ux, vx, turn) = if one_axis { (0.0, 0.0, 0.0) } else { (ux, vx, turn) };
            let from = ComState::new(sole + Vec2::new(ux, uy), Vec2::new(vx, vy));
            // The pendulum integrated (RK4), not the planner's closed form.
            let to = crate::tests::rk4(from, sole, w, duration, 400);
            let bound = reach.stance_margin(w, &from, &to, yaw, turn, side, sole);
            let mut least = Real::INFINITY;
            for k in 0..=200 {
                let f = Real::from(k) / 200.0;
                let x = crate::tests::rk4(from, sole, w, duration * f, 400).position;
                least = least.min(reach.margin(x, yaw + turn * f, side, sole));
            }
            prop_assert!(bound <= least + 1e-9, "{} above {}", bound, least);
            if one_axis {
                // The instants miss the turning point by half a sample at
                // most, 0.6 ms: by w^2 u (0.6 ms)^2 / 2 < 1 um.
                prop_assert!(least - bound <= 1e-6, "{} far below {}", bound, least);
            }
        }
    }

    proptest! {
        /// The swing's margin against the body's own geometry at each of
        /// the swing's ticks: the COM integrated on the pendulum (RK4)
        /// about the stance, the hip turned with the COM's yaw at the
        /// tick, the foot raised and moved on the swing curves, the ankle
        /// seen from the hip in the body frame ([`foot_in_body`]). The
        /// margin is no more than the leg's at any tick, or than the
        /// joint ranges' room less the squared horizontal distance, and
        /// without a turn it is the least of them.
        #[test]
        fn the_swing_margin_bounds_every_tick(
            (ux, uy) in (-0.08f64..0.08, -0.08f64..0.08),
            (vx, vy) in (-0.6f64..0.6, -0.6f64..0.6),
            (fx, fy, tx, ty) in (-0.1f64..0.1, -0.1f64..0.1, -0.1f64..0.1, -0.1f64..0.1),
            yaw in -3.2f64..3.2,
            turn in -0.3f64..0.3,
            left in any::<bool>(),
            still in any::<bool>(),
        ) {
            let gait = Config::drake().validate().unwrap();
            let c = gait.config();
            let (body, leg) = (&c.body, c.body.leg());
            let reach = Reach::of(c).unwrap();
            let side = if left { Side::Left } else { Side::Right };
            let (w, n) = (gait.omega(), gait.ticks_per_step());
            let turn = if still { 0.0 } else { turn };
            let pivot = Vec2::new(0.3, -0.2);
            let start = ComState::new(pivot + Vec2::new(ux, uy), Vec2::new(vx, vy));
            let swing = Swing {
                side,
                from: start.position + Vec2::new(fx, fy),
                to: start.position + Vec2::new(tx, ty),
                height: c.step_height,
                yaw,
                turn,
            };
            let (t, s, k) = (body.thigh, body.shank, body.joint_range[3][0]);
            let reserve = Real::from(gait_types::LEG_REACH_RESERVE) / 65536.0;
            let r = real::sqrt(t * t + s * s + 2.0 * t * s * real::cos(k)) - reserve;
            let mut ticks = std::vec::Vec::new();
            let mut least = Real::INFINITY;
            for j in 1..n {
                let phase = Real::from(j) / Real::from(n);
                let com = crate::tests::rk4(start, pivot, w, Real::from(j) * gait.tick(), 400).position;
                ticks.push((com, phase));
                let b = crate::swing::blend(phase);
                let foot = swing.from + (swing.to - swing.from) * b;
                let z = crate::swing::height(phase, swing.height);
                let com3 = Vec3::new(com.x, com.y, c.com_height);
                let sole3 = Vec3::new(foot.x, foot.y, z);
                let com_yaw = yaw + turn * (phase - 0.5);
                let (at, _) = foot_in_body(&leg, com3, com_yaw, body.torso_pitch, sole3, com_yaw);
                let gap = at.sub(body.hip(side));
                let d = gap.norm();
                // The joint ranges' room, a disc about the point below
                // the hip: its own test is in `joint_room`.
                let level = gap.x * gap.x + gap.y * gap.y;
                let joints = (reach.swing - level) / (2.0 * (t + s));
                least = least.min((r - d) * (r + d) / (2.0 * (t + s))).min(joints);
            }
            let bound = reach.swing_margin(&swing, ticks.into_iter());
            prop_assert!(bound <= least + 1e-9, "{} above {}", bound, least);
            if still {
                prop_assert!(least - bound <= 1e-9, "{} far below {}", bound, least);
            }
        }
    }
}

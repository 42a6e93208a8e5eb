//! Closed-form inverse kinematics of a 6-joint leg, and its forward
//! kinematics (the check of every inverse).
//!
//! # Conventions (the contract both engines keep)
//!
//! - The body frame: x forward, y left, z up, origin at the COM, turned by
//!   the COM yaw and pitched forward by the torso pitch:
//!   R_body = Rz(yaw) Ry(pitch). A hip joint sits at `hip` in it, (0,
//!   +/- hip_width/2, -hip_drop) for the left and right leg.
//! - From the hip down the joints are hip yaw (about z), hip roll (x), hip
//!   pitch (y), knee (y), ankle pitch (y), ankle roll (x), so the foot's
//!   rotation in the body frame is
//!   Rz(q0) Rx(q1) Ry(q2) Ry(q3) Ry(q4) Rx(q5), and the ankle is at
//!   hip + Rz(q0) Rx(q1) Ry(q2) [(0, 0, -thigh) + Ry(q3) (0, 0, -shank)].
//! - All angles zero: the leg hangs straight down, the foot flat and
//!   pointing forward. Every angle is positive by the right-hand rule about
//!   its axis as it stands in that pose: a positive hip pitch swings the
//!   leg back, a bent knee is positive, a positive ankle pitch points
//!   the toes down, a positive hip roll swings the leg to the left.
//! - The foot stays flat on the ground at its planned yaw; the ankle joint
//!   is `ankle_height` above the sole.
//!
//! # Method
//!
//! The hip seen from the ankle in the foot's frame, r = R_foot^T (hip -
//! ankle), fixes the last three joints: the knee from the law of cosines
//! on |r|, the thigh and the shank; the ankle roll from r's y and z; the
//! ankle pitch from r's x and the angle the shank makes with r. The hip's
//! rotation Rz(q0) Rx(q1) Ry(q2) is then R_foot Rx(-q5) Ry(-(q3 + q4)),
//! whose entries give its three angles (the standard solution for this
//! joint order; Kajita et al., Introduction to Humanoid Robotics, 2.5).
//! A pose beyond the leg's reach (|r| > thigh + shank, or below |thigh -
//! shank|) is met with the leg straight (or folded) towards it and
//! reported. Error: a few ulp of f64 times
//! the leg's length where the knee is bent; the tests hold the forward
//! kinematics of the inverse to 1e-9 m and 1e-9 rad.

use crate::real::{self, Real};
use core::ops::{Add as _, Sub as _};

/// A vector in the body frame (m).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Vec3 {
    /// Forward.
    pub x: Real,
    /// Left.
    pub y: Real,
    /// Up.
    pub z: Real,
}

impl Vec3 {
    /// (x, y, z).
    pub const fn new(x: Real, y: Real, z: Real) -> Self {
        Vec3 { x, y, z }
    }

    /// The length.
    pub fn norm(self) -> Real {
        real::sqrt(self.x * self.x + self.y * self.y + self.z * self.z)
    }
}

impl core::ops::Sub for Vec3 {
    type Output = Vec3;
    fn sub(self, o: Vec3) -> Vec3 {
        Vec3::new(self.x - o.x, self.y - o.y, self.z - o.z)
    }
}

impl core::ops::Add for Vec3 {
    type Output = Vec3;
    fn add(self, o: Vec3) -> Vec3 {
        Vec3::new(self.x + o.x, self.y + o.y, self.z + o.z)
    }
}

/// A rotation, row-major.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rot(pub [[Real; 3]; 3]);

impl Rot {
    /// About z by `a` (rad).
    pub fn z(a: Real) -> Rot {
        let (s, c) = (real::sin(a), real::cos(a));
        Rot([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    }

    /// About x by `a` (rad).
    pub fn x(a: Real) -> Rot {
        let (s, c) = (real::sin(a), real::cos(a));
        Rot([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])
    }

    /// About y by `a` (rad).
    pub fn y(a: Real) -> Rot {
        let (s, c) = (real::sin(a), real::cos(a));
        Rot([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])
    }

    /// `self` then `o` in the frame `self` makes: self o.
    pub fn then(&self, o: &Rot) -> Rot {
        let (a, b) = (&self.0, &o.0);
        let mut m = [[0.0; 3]; 3];
        for (i, row) in m.iter_mut().enumerate() {
            for (j, v) in row.iter_mut().enumerate() {
                *v = (0..3).map(|k| a[i][k] * b[k][j]).sum();
            }
        }
        Rot(m)
    }

    /// The inverse (the transpose).
    pub fn inverse(&self) -> Rot {
        let a = &self.0;
        Rot([
            [a[0][0], a[1][0], a[2][0]],
            [a[0][1], a[1][1], a[2][1]],
            [a[0][2], a[1][2], a[2][2]],
        ])
    }

    /// `v` turned.
    pub fn apply(&self, v: Vec3) -> Vec3 {
        let a = &self.0;
        Vec3::new(
            a[0][0] * v.x + a[0][1] * v.y + a[0][2] * v.z,
            a[1][0] * v.x + a[1][1] * v.y + a[1][2] * v.z,
            a[2][0] * v.x + a[2][1] * v.y + a[2][2] * v.z,
        )
    }
}

/// A leg's segments (m).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Leg {
    /// Hip pitch axis to knee.
    pub thigh: Real,
    /// Knee to ankle.
    pub shank: Real,
    /// Ankle joint above the sole.
    pub ankle_height: Real,
}

/// The six joint angles of a leg (rad), from the hip down.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Joints {
    /// About z.
    pub hip_yaw: Real,
    /// About x.
    pub hip_roll: Real,
    /// About y.
    pub hip_pitch: Real,
    /// About y; positive bent.
    pub knee: Real,
    /// About y.
    pub ankle_pitch: Real,
    /// About x.
    pub ankle_roll: Real,
}

impl Joints {
    /// The angles in [`gait_types::Joint::ALL`] order.
    pub fn to_array(&self) -> [Real; 6] {
        [
            self.hip_yaw,
            self.hip_roll,
            self.hip_pitch,
            self.knee,
            self.ankle_pitch,
            self.ankle_roll,
        ]
    }

    /// The joints of angles in [`gait_types::Joint::ALL`] order.
    pub fn from_array(a: [Real; 6]) -> Joints {
        let [hip_yaw, hip_roll, hip_pitch, knee, ankle_pitch, ankle_roll] = a;
        Joints {
            hip_yaw,
            hip_roll,
            hip_pitch,
            knee,
            ankle_pitch,
            ankle_roll,
        }
    }
}

/// A solved leg: the joints, and whether the pose was beyond reach (then
/// the leg is straight, or folded, pointing at it).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Solution {
    /// The joint angles.
    pub joints: Joints,
    /// Whether the ankle was farther from the hip than thigh + shank, or
    /// nearer than |thigh - shank|.
    pub beyond_reach: bool,
}

impl Leg {
    /// Where the ankle is and how the foot is turned, in the body frame,
    /// for a hip at `hip` and the `joints`.
    pub fn forward(&self, hip: Vec3, j: &Joints) -> (Vec3, Rot) {
        let upper = Rot::z(j.hip_yaw)
            .then(&Rot::x(j.hip_roll))
            .then(&Rot::y(j.hip_pitch));
        let shank = Rot::y(j.knee).apply(Vec3::new(0.0, 0.0, -self.shank));
        let ankle = hip.add(upper.apply(Vec3::new(0.0, 0.0, -self.thigh).add(shank)));
        let foot = upper
            .then(&Rot::y(j.knee))
            .then(&Rot::y(j.ankle_pitch))
            .then(&Rot::x(j.ankle_roll));
        (ankle, foot)
    }

    /// The joints that put the ankle at `ankle` with the foot turned by
    /// `foot`, both in the body frame, for a hip at `hip`.
    pub fn inverse(&self, hip: Vec3, ankle: Vec3, foot: &Rot) -> Solution {
        let (a, b) = (self.thigh, self.shank);
        // The hip seen from the ankle, in the foot's frame.
        let r = foot.inverse().apply(hip.sub(ankle));
        let c = r.norm();
        let cos_knee = (c * c - a * a - b * b) / (2.0 * a * b);
        let beyond_reach = cos_knee.abs() > 1.0;
        let knee = real::acos(cos_knee.clamp(-1.0, 1.0));
        // The angle at the ankle between the shank and r.
        let lean = if c > 0.0 {
            real::asin((a / c * real::sin(knee)).clamp(-1.0, 1.0))
        } else {
            0.0
        };
        let ankle_roll = real::atan2(r.y, r.z);
        let up = real::sqrt(r.y * r.y + r.z * r.z);
        // r leans forward of the foot's z by atan2(r.x, up); the shank
        // leans back from r by `lean`.
        let ankle_pitch = -real::atan2(r.x, up) - lean;
        let hip_turn = foot
            .then(&Rot::x(-ankle_roll))
            .then(&Rot::y(-(knee + ankle_pitch)));
        let m = &hip_turn.0;
        // Rz(q0) Rx(q1) Ry(q2): m01 = -sin q0 cos q1, m11 = cos q0 cos q1,
        // m21 = sin q1, m20 = -cos q1 sin q2, m22 = cos q1 cos q2.
        let hip_yaw = real::atan2(-m[0][1], m[1][1]);
        let (s0, c0) = (real::sin(hip_yaw), real::cos(hip_yaw));
        let hip_roll = real::atan2(m[2][1], -m[0][1] * s0 + m[1][1] * c0);
        let hip_pitch = real::atan2(-m[2][0], m[2][2]);
        let joints = [hip_yaw, hip_roll, hip_pitch, knee, ankle_pitch, ankle_roll];
        Solution {
            joints: Joints::from_array(joints),
            beyond_reach,
        }
    }
}

/// Where a foot's ankle is and how the foot is turned in the body frame:
/// the sole's centre at `sole` (world, z up) at yaw `foot_yaw`, the COM
/// at `com` with yaw `body_yaw` and the torso pitched by `pitch`.
pub fn foot_in_body(
    leg: &Leg,
    com: Vec3,
    body_yaw: Real,
    pitch: Real,
    sole: Vec3,
    foot_yaw: Real,
) -> (Vec3, Rot) {
    let body = Rot::z(body_yaw).then(&Rot::y(pitch));
    let to_body = body.inverse();
    let ankle = sole.add(Vec3::new(0.0, 0.0, leg.ankle_height));
    let at = to_body.apply(ankle.sub(com));
    let turn = to_body.then(&Rot::z(foot_yaw));
    (at, turn)
}

#[cfg(all(test, not(feature = "f32")))]
mod tests {
    use super::*;
    use proptest::prelude::*;

    const LEG: Leg = Leg {
        thigh: 0.1,
        shank: 0.1,
        ankle_height: 0.03,
    };

    fn close(a: &Rot, b: &Rot) -> Real {
        let mut worst: Real = 0.0;
        for i in 0..3 {
            for j in 0..3 {
                worst = worst.max((a.0[i][j] - b.0[i][j]).abs());
            }
        }
        worst
    }

    #[test]
    fn all_zero_is_the_leg_hanging_with_the_foot_flat() {
        let hip = Vec3::new(0.0, 0.04, -0.05);
        let (ankle, foot) = LEG.forward(hip, &Joints::default());
        assert!(ankle.sub(Vec3::new(0.0, 0.04, -0.25)).norm() < 1e-15);
        assert!(close(&foot, &Rot::z(0.0)) < 1e-15);
        let s = LEG.inverse(hip, ankle, &foot);
        assert!(!s.beyond_reach);
        let j = s.joints;
        for q in [
            j.hip_yaw,
            j.hip_roll,
            j.hip_pitch,
            j.knee,
            j.ankle_pitch,
            j.ankle_roll,
        ] {
            assert!(q.abs() < 1e-7, "{j:?}");
        }
    }

    #[test]
    fn a_crouch_bends_the_knee_positive_and_the_signs_follow_the_right_hand() {
        // The ankle 2 cm below a hip 18 cm above it, the foot flat: the
        // knee bends forward (positive), hip and ankle pitch negative.
        let hip = Vec3::default();
        let s = LEG.inverse(hip, Vec3::new(0.0, 0.0, -0.18), &Rot::z(0.0));
        let j = s.joints;
        assert!(
            j.knee > 0.5 && j.hip_pitch < 0.0 && j.ankle_pitch < 0.0,
            "{j:?}"
        );
        assert!((j.hip_pitch + j.knee + j.ankle_pitch).abs() < 1e-12);
        // A foot 5 cm forward: the hip pitches forward (negative) by the
        // leg's lean, atan(5/18), and the half knee.
        let s = LEG.inverse(hip, Vec3::new(0.05, 0.0, -0.18), &Rot::z(0.0));
        let lean = real::atan2(0.05, 0.18) + s.joints.knee / 2.0;
        assert!((s.joints.hip_pitch + lean).abs() < 1e-12, "{:?}", s.joints);
        // A foot placed to the left of the hip: a positive roll about x
        // (y towards z) swings the leg at -z to +y, and the ankle rolls
        // back to keep the foot flat.
        let s = LEG.inverse(hip, Vec3::new(0.0, 0.03, -0.18), &Rot::z(0.0));
        assert!(
            s.joints.hip_roll > 0.0 && s.joints.ankle_roll < 0.0,
            "{:?}",
            s.joints
        );
        assert!((s.joints.hip_roll + s.joints.ankle_roll).abs() < 1e-12);
    }

    #[test]
    fn beyond_reach_is_reported_and_the_leg_points_at_it() {
        let hip = Vec3::default();
        let target = Vec3::new(0.02, 0.01, -0.3);
        let s = LEG.inverse(hip, target, &Rot::z(0.1));
        assert!(s.beyond_reach && s.joints.knee == 0.0);
        let (ankle, _) = LEG.forward(hip, &s.joints);
        let dir = |v: Vec3| {
            let n = v.norm();
            Vec3::new(v.x / n, v.y / n, v.z / n)
        };
        assert!(dir(ankle.sub(hip)).sub(dir(target.sub(hip))).norm() < 1e-9);
        assert!((ankle.sub(hip).norm() - 0.2).abs() < 1e-12);
    }

    proptest! {
        /// Forward kinematics of the inverse gives back every reachable
        /// pose: the ankle anywhere within the leg's reach below the hip,
        /// the foot turned by any yaw and tilted as a pitched torso sees a
        /// flat foot.
        #[test]
        fn the_forward_kinematics_of_the_inverse_is_the_pose(
            x in -0.08..0.08f64, y in -0.06..0.06f64, z in -0.195..-0.12f64,
            yaw in -0.8..0.8f64, pitch in -0.3..0.3f64, roll in -0.2..0.2f64,
        ) {
            let hip = Vec3::new(0.0, 0.037, -0.04);
            let ankle = hip.add(Vec3::new(x, y, z));
            prop_assume!(ankle.sub(hip).norm() < 0.199);
            let foot = Rot::y(pitch).then(&Rot::z(yaw)).then(&Rot::x(roll));
            let s = LEG.inverse(hip, ankle, &foot);
            prop_assert!(!s.beyond_reach);
            let (got, turn) = LEG.forward(hip, &s.joints);
            prop_assert!(got.sub(ankle).norm() < 1e-9, "{got:?} {ankle:?}");
            prop_assert!(close(&turn, &foot) < 1e-9);
        }

        /// The body frame: a flat foot under a yawed and pitched body is
        /// flat again once the body's rotation is undone.
        #[test]
        fn feet_in_the_body_frame_are_the_world_feet_seen_from_the_body(
            bx in -1.0..1.0f64, by in -1.0..1.0f64, byaw in -3.0..3.0f64,
            pitch in -0.3..0.3f64, fyaw in -3.0..3.0f64,
            dx in -0.1..0.1f64, dy in -0.1..0.1f64,
        ) {
            let com = Vec3::new(bx, by, 0.225);
            let sole = Vec3::new(bx + dx, by + dy, 0.0);
            let (at, turn) = foot_in_body(&LEG, com, byaw, pitch, sole, fyaw);
            let body = Rot::z(byaw).then(&Rot::y(pitch));
            let back = body.apply(at).add(com);
            prop_assert!(back.sub(sole.add(Vec3::new(0.0, 0.0, LEG.ankle_height))).norm() < 1e-12);
            prop_assert!(close(&body.then(&turn), &Rot::z(fyaw)) < 1e-12);
        }
    }
}

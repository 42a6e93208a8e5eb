//! The leg's closed-form inverse kinematics in integers: the reference
//! engine's `leg` (its docs give the conventions, which are the contract:
//! the body frame, the joint order hip yaw, roll, pitch, knee, ankle
//! pitch, roll, all zero hanging straight, every angle positive by the
//! right-hand rule), with lengths in Q16.16, rotations in Q2.30 and angles
//! as binary angles ([`Angle`], 2^32 a turn).
//!
//! Method: as the reference engine's, with every angle an atan2 of exact
//! integer sides ([`crate::arc`]): r, the hip seen from the ankle in the
//! foot's frame, in Q8.24; the knee from cos k = (C^2 - A^2 - B^2)/(2AB)
//! as atan2(sqrt(den^2 - num^2), num) of the exact Q16.48 numerator and
//! denominator; the shank's lean from r as atan2(A sin k, B + A cos k)
//! over the same denominator, so no quotient is rounded. Rotations are
//! products of Q2.30 entries, each sum rounded once. Error: measured
//! against the reference engine in `gait-fixed/tests/leg.rs` (bounds
//! there).
//!
//! Overflow: segments up to 1 m and hip-to-ankle offsets up to 4 m a
//! component (farther ones are taken at 4 m) keep the Q16.48 squares
//! below 2^54 and the knee's sides below 2^31 after their common shift (the atan2 sides below 2^57); rotation sums stay
//! below 2^62.

use crate::arc::{atan2_wide, isqrt};
use crate::mac::{mac, shr30};
use crate::trig::Angle;
use core::ops::{Add as _, Sub as _};
use fixed::types::I16F16;

/// A vector in the body frame (m).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Vec3 {
    /// Forward.
    pub x: I16F16,
    /// Left.
    pub y: I16F16,
    /// Up.
    pub z: I16F16,
}

impl Vec3 {
    /// (x, y, z).
    pub const fn new(x: I16F16, y: I16F16, z: I16F16) -> Self {
        Vec3 { x, y, z }
    }
}

impl core::ops::Sub for Vec3 {
    type Output = Vec3;
    /// Each component saturating.
    fn sub(self, o: Vec3) -> Vec3 {
        Vec3::new(
            self.x.saturating_sub(o.x),
            self.y.saturating_sub(o.y),
            self.z.saturating_sub(o.z),
        )
    }
}

impl core::ops::Add for Vec3 {
    type Output = Vec3;
    /// Each component saturating.
    fn add(self, o: Vec3) -> Vec3 {
        Vec3::new(
            self.x.saturating_add(o.x),
            self.y.saturating_add(o.y),
            self.z.saturating_add(o.z),
        )
    }
}

/// A rotation, row-major, entries the bits of Q2.30 values.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Rot(pub [[i32; 3]; 3]);

const ONE_Q30: i32 = 1 << 30;

impl Rot {
    /// About z by `a`.
    pub fn z(a: Angle) -> Rot {
        let (s, c) = a.sin_cos();
        let (s, c) = (s.to_bits(), c.to_bits());
        Rot([[c, -s, 0], [s, c, 0], [0, 0, ONE_Q30]])
    }

    /// About x by `a`.
    pub fn x(a: Angle) -> Rot {
        let (s, c) = a.sin_cos();
        let (s, c) = (s.to_bits(), c.to_bits());
        Rot([[ONE_Q30, 0, 0], [0, c, -s], [0, s, c]])
    }

    /// About y by `a`.
    pub fn y(a: Angle) -> Rot {
        let (s, c) = a.sin_cos();
        let (s, c) = (s.to_bits(), c.to_bits());
        Rot([[c, 0, s], [0, ONE_Q30, 0], [-s, 0, c]])
    }

    /// `self o`, each entry's sum of three exact products rounded once.
    pub fn then(&self, o: &Rot) -> Rot {
        let (a, b) = (&self.0, &o.0);
        let mut m = [[0; 3]; 3];
        for (i, row) in m.iter_mut().enumerate() {
            for (j, v) in row.iter_mut().enumerate() {
                let mut acc = 1i64 << 29;
                for k in 0..3 {
                    acc = mac(acc, a[i][k], b[k][j]);
                }
                *v = shr30(acc);
            }
        }
        Rot(m)
    }

    /// `self Rz(a)`: only the first two columns change, each entry a sum
    /// of two exact products rounded once (12 products, not 27).
    pub fn then_z(&self, a: Angle) -> Rot {
        self.then_turn(a, 0, 1)
    }

    /// `self Rx(a)`, as [`Rot::then_z`]: the last two columns change.
    pub fn then_x(&self, a: Angle) -> Rot {
        self.then_turn(a, 1, 2)
    }

    /// `self Ry(a)`, as [`Rot::then_z`]: the first and last columns change.
    pub fn then_y(&self, a: Angle) -> Rot {
        self.then_turn(a, 2, 0)
    }

    /// `self` times the turn by `a` in the plane of columns `i` and `j`,
    /// which takes column i to cos a col i + sin a col j and column j to
    /// -sin a col i + cos a col j (Rz: i, j = 0, 1; Rx: 1, 2; Ry: 2, 0).
    fn then_turn(&self, a: Angle, i: usize, j: usize) -> Rot {
        let (s, c) = a.sin_cos();
        let (s, c) = (s.to_bits(), c.to_bits());
        let mut m = self.0;
        for row in m.iter_mut() {
            let (u, v) = (row[i], row[j]);
            row[i] = shr30(mac(mac(1 << 29, u, c), v, s));
            row[j] = shr30(mac(mac(1 << 29, v, c), -u, s));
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

    /// `v` (bits of any one scale) turned: each component's exact sum of
    /// products with the Q2.30 entries, shifted down by `shift` bits,
    /// rounded to nearest. Entries of magnitude at most 2^30 and
    /// components below 2^31 keep the sums below 2^62.6.
    fn turned_bits(&self, v: [i32; 3], shift: u32) -> [i64; 3] {
        self.0.map(|r| {
            let mut acc = 1i64 << (shift - 1);
            acc = mac(acc, r[0], v[0]);
            acc = mac(acc, r[1], v[1]);
            acc = mac(acc, r[2], v[2]);
            acc >> shift
        })
    }

    /// `v` turned, each component rounded once to Q8.24 (bits of 2^-24
    /// m; the sums are Q18.46).
    pub(crate) fn apply_fine(&self, v: Vec3) -> [i64; 3] {
        self.turned_bits([v.x, v.y, v.z].map(I16F16::to_bits), 22)
    }

    /// `v` turned, each component rounded once. For a `v` whose length
    /// fits the Q16.16 range (below 32,768 m; a turned component can be
    /// as long as the vector), so that the cast keeps every bit.
    pub fn apply(&self, v: Vec3) -> Vec3 {
        let bits = [v.x, v.y, v.z].map(I16F16::to_bits);
        let [x, y, z] = self
            .turned_bits(bits, 30)
            .map(|c| I16F16::from_bits(c as i32));
        Vec3::new(x, y, z)
    }
}

/// A leg's segments (m).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Leg {
    /// Hip pitch axis to knee.
    pub thigh: I16F16,
    /// Knee to ankle.
    pub shank: I16F16,
    /// Ankle joint above the sole.
    pub ankle_height: I16F16,
}

/// The six joint angles of a leg, from the hip down.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Joints {
    /// About z.
    pub hip_yaw: Angle,
    /// About x.
    pub hip_roll: Angle,
    /// About y.
    pub hip_pitch: Angle,
    /// About y; positive bent.
    pub knee: Angle,
    /// About y.
    pub ankle_pitch: Angle,
    /// About x.
    pub ankle_roll: Angle,
}

impl Joints {
    /// The angles in [`gait_types::Joint::ALL`] order.
    pub fn to_array(&self) -> [Angle; 6] {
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
    pub fn from_array(a: [Angle; 6]) -> Joints {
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
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Solution {
    /// The joint angles.
    pub joints: Joints,
    /// Whether the ankle was farther from the hip than thigh + shank, or
    /// nearer than |thigh - shank|.
    pub beyond_reach: bool,
}

/// `-a`.
fn negated(a: Angle) -> Angle {
    Angle(0u32.wrapping_sub(a.0))
}

impl Leg {
    /// The joints that put the ankle at `ankle` with the foot turned by
    /// `foot`, both in the body frame, for a hip at `hip` (the reference
    /// engine's `Leg::inverse`).
    pub fn inverse(&self, hip: Vec3, ankle: Vec3, foot: &Rot) -> Solution {
        let d = hip - ankle;
        self.inverse_fine([d.x, d.y, d.z].map(|c| i64::from(c.to_bits()) << 8), foot)
    }

    /// [`Leg::inverse`] of the hip seen from the ankle in the body frame,
    /// `hip_from_ankle`, in Q8.24 (bits of 2^-24 m). A component beyond
    /// +-4 m is taken at 4 m: a leg of at most 2 m is then beyond reach
    /// whichever way it points, and the bound keeps the squares below.
    pub fn inverse_fine(&self, hip_from_ankle: [i64; 3], foot: &Rot) -> Solution {
        const FOUR_METRES: i64 = 4 << 24;
        // Lengths in Q8.24 from here: the rounding of r to 2^-24 m, not
        // to Q16.16's 2^-16, is what the angles see.
        let (a, b) = (
            i64::from(self.thigh.to_bits()) << 8,
            i64::from(self.shank.to_bits()) << 8,
        );
        let d = hip_from_ankle.map(|c| c.clamp(-FOUR_METRES, FOUR_METRES) as i32);
        // The hip seen from the ankle, in the foot's frame.
        let [rx, ry, rz] = foot.inverse().turned_bits(d, 30);
        let c2 = rx * rx + ry * ry + rz * rz;
        // cos k = num / den, Q16.48, exact.
        let num = c2 - a * a - b * b;
        let den = 2 * a * b;
        let beyond_reach = num > den || num < -den;
        let num = num.max(-den).min(den);
        // The same angle with both sides below 2^31 before squaring.
        let spare = (63 - den.leading_zeros() as i32 - 30).max(0);
        let (n, d) = (num >> spare, den >> spare);
        let sin_side = isqrt((d * d - n * n) as u64) as i64;
        let knee = atan2_wide(sin_side, n);
        // The shank's lean from r: atan2(A sin k, B + A cos k), both
        // sides times d.
        let lean = atan2_wide(a * sin_side, b * d + a * n);
        let ankle_roll = atan2_wide(ry, rz);
        let up = isqrt((ry * ry + rz * rz) as u64) as i64;
        let lean_of_r = atan2_wide(rx, up);
        let ankle_pitch = negated(lean_of_r.add(lean));
        let hip_turn = foot
            .then_x(negated(ankle_roll))
            .then_y(negated(knee.add(ankle_pitch)));
        let m = &hip_turn.0;
        let hip_yaw = atan2_wide(-i64::from(m[0][1]), i64::from(m[1][1]));
        let (s0, c0) = hip_yaw.sin_cos();
        let cos_roll = mac(mac(0, -m[0][1], s0.to_bits()), m[1][1], c0.to_bits());
        let hip_roll = atan2_wide(i64::from(m[2][1]) << 30, cos_roll);
        let hip_pitch = atan2_wide(-i64::from(m[2][0]), i64::from(m[2][2]));
        let joints = [hip_yaw, hip_roll, hip_pitch, knee, ankle_pitch, ankle_roll];
        Solution {
            joints: Joints::from_array(joints),
            beyond_reach,
        }
    }

    /// Where a foot's ankle is and how the foot is turned in the body
    /// frame (the reference engine's `leg::foot_in_body`): the sole's
    /// centre at `sole` (world, z up) at yaw `foot_yaw`, the COM at `com`
    /// with yaw `body_yaw` and the torso pitched by `pitch`.
    pub fn foot_in_body(
        &self,
        com: Vec3,
        body_yaw: Angle,
        pitch: Angle,
        sole: Vec3,
        foot_yaw: Angle,
    ) -> (Vec3, Rot) {
        let unpitch = Rot::y(negated(pitch));
        let ankle = sole.add(Vec3::new(I16F16::ZERO, I16F16::ZERO, self.ankle_height));
        let to_body = unpitch.then(&Rot::z(negated(body_yaw)));
        let at = to_body.apply(ankle.sub(com));
        let turn = unpitch.then(&Rot::z(Angle(foot_yaw.0.wrapping_sub(body_yaw.0))));
        (at, turn)
    }
}

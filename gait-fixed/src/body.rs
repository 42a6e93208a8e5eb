//! The body: from a [`Sample`]'s feet to both legs' joint angles and servo
//! positions, in integers (the reference engine's `body`, whose docs give
//! the frames and signs: they are the contract).
//!
//! Method: the rotation into the body frame, Ry(-torso_pitch) Rz(-yaw),
//! is made once per call (one sine and cosine; Ry(-torso_pitch) was made
//! by validation); each foot's ankle and turn in the body frame go to
//! [`crate::leg::Leg::inverse`]. An angle beyond its joint's range is set
//! to the range's nearest end (the ends in units of 2^-32 turn, rounded
//! by validation) and reported; so is a foot beyond the leg's reach. A
//! servo's units are the angle's units times the servo scale, rounded
//! once, halves up: the reference engine's rounding of angle x units per
//! radian. Error: that of the leg's inverse (`gait-fixed/tests/leg.rs`);
//! the body's against the reference engine is in `xcheck/budget.toml`.

use crate::config::Joint;
use crate::gait::Gait;
use crate::leg::{Joints, Rot, Vec3};
use crate::mac::mac;
use crate::swing::Foot;
use crate::trig::Angle;
use crate::walker::Sample;
use fixed::types::I16F16;
use gait_types::JointSet;

/// One leg at one tick.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LegPose {
    /// The ankle joint in the body frame (m): where the foot is.
    pub ankle: Vec3,
    /// The joint angles, each within its range.
    pub joints: Joints,
    /// Whether the ankle was beyond the leg's reach; the leg then points
    /// at it, as straight as the knee's range lets it.
    pub beyond_reach: bool,
    /// The joints whose angle was beyond its range, set to its nearest end.
    pub clamped: JointSet,
}

impl LegPose {
    /// Whether the leg is where the sample put its foot: within reach and
    /// every joint within its range.
    pub fn is_exact(&self) -> bool {
        !self.beyond_reach && self.clamped.is_empty()
    }
}

/// Both legs at one tick, and the servo positions.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct BodyPose {
    /// The left leg.
    pub left: LegPose,
    /// The right leg.
    pub right: LegPose,
    /// The twelve servo positions, in [`gait_types::JOINT_COLUMNS`] order.
    pub servo: [i32; 12],
}

impl BodyPose {
    /// The twelve joint angles, in [`gait_types::JOINT_COLUMNS`] order.
    pub fn angles(&self) -> [Angle; 12] {
        let (l, r) = (self.left.joints.to_array(), self.right.joints.to_array());
        core::array::from_fn(|k| if k < 6 { l[k] } else { r[k - 6] })
    }
}

impl Gait {
    /// Both legs' joint angles and servo positions for `sample` (the
    /// reference engine's `Gait::pose`).
    ///
    /// ```
    /// use gait_fixed::{Config, Gait, Walker};
    /// const GAIT: Gait = match Config::drake().validate() {
    ///     Ok(g) => g,
    ///     Err(_) => panic!(),
    /// };
    /// let pose = GAIT.pose(&Walker::new(&GAIT).tick().sample);
    /// // Standing: both legs within reach and range, knees bent alike
    /// // (gait-fixed/tests/leg.rs checks the angle by the law of cosines).
    /// assert!(pose.left.is_exact() && pose.right.is_exact());
    /// assert_eq!(pose.right.joints.knee, pose.left.joints.knee);
    /// assert!(pose.servo[3] > 512, "a bent knee turns its AX-12 up from 512");
    /// ```
    #[inline(never)]
    pub fn pose(&self, sample: &Sample) -> BodyPose {
        let to_body = self.body.unpitch.then_z(Angle(sample.yaw.0.wrapping_neg()));
        let left = self.leg_pose(0, &sample.left, sample, &to_body);
        let right = self.leg_pose(1, &sample.right, sample, &to_body);
        let angles = [left.joints.to_array(), right.joints.to_array()];
        let (b, c) = (&self.body, &self.config.body);
        let servo = core::array::from_fn(|k| {
            // |units| < 2^31 and the scale < 2^31: the product is below
            // 2^62, and a 48-bit shift leaves it below 2^14.
            let a = angles[k / 6][k % 6].0 as i32;
            let units = (mac(1 << 47, a, b.servo_scale) >> 48) as i32;
            gait_types::servo_position(c.servo_zero[k], c.servo_direction[k], units)
        });
        BodyPose { left, right, servo }
    }

    /// Leg `k` (0 left, 1 right) of [`Gait::pose`], for `foot` of
    /// `sample`, with `to_body` the rotation into the body frame. A call
    /// of its own, with its arguments in registers (docs/AVR-TOOLCHAIN.md).
    #[inline(never)]
    fn leg_pose(&self, k: usize, foot: &Foot, sample: &Sample, to_body: &Rot) -> LegPose {
        let (b, leg) = (&self.body, self.config.body.leg());
        let com = sample.com.position;
        let drop = leg.ankle_height.saturating_sub(self.config.com_height);
        let offset = Vec3::new(
            foot.position.x.saturating_sub(com.x),
            foot.position.y.saturating_sub(com.y),
            foot.z.saturating_add(drop),
        );
        // The ankle in the body frame in Q8.24, and the hip seen from it:
        // rounded once, 256 times finer than Q16.16, so that the angles
        // near a straight knee do not see a Q16.16 rounding.
        let at = to_body.apply_fine(offset);
        let hip_from_ankle = core::array::from_fn(|i| b.hips[k][i] - at[i]);
        let turn = b
            .unpitch
            .then_z(Angle(foot.yaw.0.wrapping_sub(sample.yaw.0)));
        let s = leg.inverse_fine(hip_from_ankle, &turn);
        let mut angles = s.joints.to_array();
        let mut clamped = JointSet::EMPTY;
        for joint in Joint::ALL {
            let [mut lo, mut hi] = b.range_units[joint.index()];
            if k == 1 && joint.mirrors() {
                // Within +-2^31 x 3.14/pi: negation cannot overflow.
                (lo, hi) = (-hi, -lo);
            }
            let a = angles[joint.index()].0 as i32;
            if a < lo || a > hi {
                angles[joint.index()] = Angle(a.max(lo).min(hi) as u32);
                clamped = clamped.with(joint);
            }
        }
        // Q8.24 to Q16.16, rounded and saturating (a turned offset can be
        // longer than any one of its components).
        let [x, y, z] = at.map(|c| {
            let bits = (c + 128) >> 8;
            I16F16::from_bits(bits.max(i32::MIN.into()).min(i32::MAX.into()) as i32)
        });
        LegPose {
            ankle: Vec3::new(x, y, z),
            joints: Joints::from_array(angles),
            beyond_reach: s.beyond_reach,
            clamped,
        }
    }
}

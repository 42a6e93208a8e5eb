//! The body: from a [`Sample`]'s feet to both legs' joint angles and servo
//! positions, and the check that a body can stand as the gait plans.
//!
//! # Frames and signs (the contract both engines keep)
//!
//! - The body frame: x forward, y left, z up, origin at the COM (at
//!   com_height above the ground), turned by the COM yaw and pitched
//!   forward by torso_pitch: R_body = Rz(yaw) Ry(torso_pitch). The hip
//!   joints sit at (0, +/- hip_width/2, -hip_drop) in it, left and right.
//! - Each leg is the chain of [`crate::leg`]: hip yaw, roll, pitch, knee,
//!   ankle pitch, roll; all zero hanging straight down with the foot flat
//!   and pointing forward; each angle positive by the right-hand rule.
//! - The foot is flat on the ground at its planned yaw (a swing foot too,
//!   at its height): the sole's centre is the sample's foot, the ankle
//!   joint ankle_height above it.
//! - Joint ranges are configured for the left leg. The right leg is its
//!   mirror image in the body's x-z plane: its yaw and roll joints'
//!   ranges are the left's negated ([`gait_types::Joint::mirrors`]).
//! - Servo k (in [`gait_types::JOINT_COLUMNS`] order) stands at
//!   `servo_zero[k] +/- round(angle * servo_units_per_rad)`, minus when
//!   its direction is reversed; rounded to nearest, halves up.
//!
//! # Method
//!
//! The rotation into the body frame is made once per call; each foot's
//! ankle and turn in the body frame go to [`Leg::inverse`] (closed form).
//! A pose beyond reach is met with the leg straight towards it; an angle
//! beyond its joint's range is set to the range's nearest end. Both are
//! reported, never hidden. Error: that of [`crate::leg`].

use crate::config::{Body, Config, ConfigError, Field, Reason};
use crate::gait::Gait;
use crate::leg::{Joints, Leg, Rot, Solution, Vec3};
use crate::real::{self, Real};
use crate::walker::Sample;
use crate::Foot;
use core::ops::Sub as _;
use gait_types::{Joint, JointSet, Side};

/// One leg at one tick.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LegPose {
    /// The ankle joint in the body frame (m): where the foot is.
    pub ankle: Vec3,
    /// The joint angles (rad), each within its range.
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
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BodyPose {
    /// The left leg.
    pub left: LegPose,
    /// The right leg.
    pub right: LegPose,
    /// The twelve servo positions, in [`gait_types::JOINT_COLUMNS`] order.
    pub servo: [i32; 12],
}

impl BodyPose {
    /// The twelve joint angles (rad), in [`gait_types::JOINT_COLUMNS`]
    /// order.
    pub fn angles(&self) -> [Real; 12] {
        let (l, r) = (self.left.joints.to_array(), self.right.joints.to_array());
        core::array::from_fn(|k| if k < 6 { l[k] } else { r[k - 6] })
    }
}

impl Body {
    /// The leg's segments.
    pub fn leg(&self) -> Leg {
        Leg {
            thigh: self.thigh,
            shank: self.shank,
            ankle_height: self.ankle_height,
        }
    }

    /// The hip joint of a leg in the body frame.
    pub fn hip(&self, side: Side) -> Vec3 {
        let y = self.hip_width / 2.0;
        Vec3::new(0.0, if side == Side::Left { y } else { -y }, -self.hip_drop)
    }

    /// The range `[lowest, highest]` of `joint` on the leg of `side`.
    pub fn range(&self, side: Side, joint: Joint) -> [Real; 2] {
        let [lo, hi] = self.joint_range[joint.index()];
        if side == Side::Right && joint.mirrors() {
            [-hi, -lo]
        } else {
            [lo, hi]
        }
    }

    /// The servo positions of twelve joint angles (rad).
    pub fn servo(&self, angles: &[Real; 12]) -> [i32; 12] {
        core::array::from_fn(|k| {
            let units = real::floor(angles[k] * self.servo_units_per_rad + 0.5) as i32;
            gait_types::servo_position(self.servo_zero[k], self.servo_direction[k], units)
        })
    }

    /// A solved leg with each angle moved into its range.
    fn clamped(&self, side: Side, ankle: Vec3, s: Solution) -> LegPose {
        let mut angles = s.joints.to_array();
        let mut clamped = JointSet::EMPTY;
        for joint in Joint::ALL {
            let [lo, hi] = self.range(side, joint);
            let a = &mut angles[joint.index()];
            if *a < lo || *a > hi {
                *a = a.clamp(lo, hi);
                clamped = clamped.with(joint);
            }
        }
        LegPose {
            ankle,
            joints: Joints::from_array(angles),
            beyond_reach: s.beyond_reach,
            clamped,
        }
    }
}

impl Gait {
    /// Both legs' joint angles and servo positions for `sample`: its feet
    /// seen from the body (see the module docs for the frames), the
    /// rotation into the body frame made once.
    ///
    /// ```
    /// use gait_f64::{Config, Walker};
    /// let gait = Config::drake().validate().unwrap();
    /// let pose = gait.pose(&Walker::new(&gait).tick().sample);
    /// // Standing: each hip 4 cm out and 1 cm below the COM, its ankle 4.5
    /// // cm out and 3 cm above the ground, 22.5 cm below the COM; thigh and
    /// // shank 10 cm, so the law of cosines gives the knee.
    /// let c2: f64 = 0.005 * 0.005 + 0.185 * 0.185;
    /// let knee = ((c2 - 0.02) / 0.02).acos();
    /// // (within the rounding of the lengths to the Q16.16 grid)
    /// assert!((pose.left.joints.knee - knee).abs() < 1e-3);
    /// assert_eq!(pose.right.joints.knee, pose.left.joints.knee);
    /// // Its servo stands at 512 plus the angle in AX-12 units.
    /// assert_eq!(pose.servo[3], 512 + (knee * 195.5696).round() as i32);
    /// ```
    pub fn pose(&self, sample: &Sample) -> BodyPose {
        self.pose_of(sample.com.position, sample.yaw, &sample.left, &sample.right)
    }

    /// Both legs with the COM at `com` (over the ground, at com_height)
    /// and yawed by `yaw`, the feet at `left` and `right`.
    fn pose_of(&self, com: crate::Vec2, yaw: Real, left: &Foot, right: &Foot) -> BodyPose {
        let body = &self.config.body;
        let to_body = Rot::z(yaw).then(&Rot::y(body.torso_pitch)).inverse();
        let com = Vec3::new(com.x, com.y, self.config.com_height);
        let leg = body.leg();
        let solve = |side: Side, foot: &Foot| {
            let ankle = Vec3::new(foot.position.x, foot.position.y, foot.z + leg.ankle_height);
            let at = to_body.apply(ankle.sub(com));
            let turn = to_body.then(&Rot::z(foot.yaw));
            body.clamped(side, at, leg.inverse(body.hip(side), at, &turn))
        };
        let left = solve(Side::Left, left);
        let right = solve(Side::Right, right);
        let mut pose = BodyPose {
            left,
            right,
            servo: [0; 12],
        };
        pose.servo = body.servo(&pose.angles());
        pose
    }
}

/// The left leg at the nominal stance: the feet flat, foot_separation
/// apart, the COM midway above them at com_height, yaw zero.
pub fn nominal_stance(c: &Config) -> Solution {
    let body = &c.body;
    let leg = body.leg();
    let com = Vec3::new(0.0, 0.0, c.com_height);
    let sole = Vec3::new(0.0, c.foot_separation / 2.0, 0.0);
    let (ankle, turn) = crate::leg::foot_in_body(&leg, com, 0.0, body.torso_pitch, sole, 0.0);
    leg.inverse(body.hip(Side::Left), ankle, &turn)
}

/// The body's checks, in order: every joint range not empty, the nominal
/// stance within the leg's reach, and each of its angles within range
/// (the left leg's; the right's is its mirror image, as are its ranges).
pub fn check(c: &Config) -> Result<(), ConfigError> {
    let body = &c.body;
    for joint in Joint::ALL {
        let [lo, hi] = body.joint_range[joint.index()];
        if lo > hi {
            return Err(ConfigError::new(
                joint.range_fields().0,
                Reason::JointRangeEmpty,
            ));
        }
    }
    let stance = nominal_stance(c);
    if stance.beyond_reach {
        return Err(ConfigError::new(Field::Thigh, Reason::StanceBeyondReach));
    }
    let angles = stance.joints.to_array();
    for joint in Joint::ALL {
        let [lo, hi] = body.joint_range[joint.index()];
        let (lo_field, hi_field) = joint.range_fields();
        let a = angles[joint.index()];
        if a < lo {
            return Err(ConfigError::new(lo_field, Reason::StanceOutOfJointRange));
        }
        if a > hi {
            return Err(ConfigError::new(hi_field, Reason::StanceOutOfJointRange));
        }
    }
    Ok(())
}

/// The legs at stepping in place's swing peak, a quarter cycle in: the
/// left leg on its stance with the COM swayed towards it on the
/// pendulum, the right foot raised by step_height over its place. Below
/// the hip and within reach (else step_height is named) and every joint
/// within range (else
/// the range end it passes, as the left leg's ranges name it: the right
/// leg is their mirror image).
pub fn check_swing_peak(gait: &Gait) -> Result<(), ConfigError> {
    let c = gait.config();
    // A foot raised to the hip's height or above is past what a leg
    // hanging from it does (its angles would turn over).
    let below_hip =
        c.com_height - c.body.hip_drop * real::cos(c.body.torso_pitch) - c.body.ankle_height;
    if c.step_height >= below_hip {
        return Err(ConfigError::new(
            Field::StepHeight,
            Reason::SwingBeyondReach,
        ));
    }
    let plan = crate::walkability::steady(gait, crate::Command::ZERO).0;
    let com = crate::pendulum::propagate(
        plan.start,
        plan.left.position,
        gait.omega(),
        c.cycle_time / 4.0,
    );
    let mut raised = Foot::ground(&plan.right);
    raised.z = c.step_height;
    let pose = gait.pose_of(
        com.position,
        plan.yaw_start,
        &Foot::ground(&plan.left),
        &raised,
    );
    for (side, leg) in [(Side::Left, &pose.left), (Side::Right, &pose.right)] {
        if leg.beyond_reach {
            return Err(ConfigError::new(
                Field::StepHeight,
                Reason::SwingBeyondReach,
            ));
        }
        let angles = leg.joints.to_array();
        for joint in Joint::ALL {
            if !leg.clamped.contains(joint) {
                continue;
            }
            let [lo, _] = c.body.range(side, joint);
            let (lo_field, hi_field) = joint.range_fields();
            let low = angles[joint.index()] <= lo;
            let mirrored = side == Side::Right && joint.mirrors();
            let field = if low != mirrored { lo_field } else { hi_field };
            return Err(ConfigError::new(field, Reason::SwingOutOfJointRange));
        }
    }
    Ok(())
}

#[cfg(all(test, not(feature = "f32")))]
mod tests {
    use super::*;
    use crate::{Command, Walker};
    use core::ops::Add as _;
    use proptest::prelude::*;

    fn refusal(change: impl Fn(&mut Config)) -> Option<(Field, Reason)> {
        let mut c = Config::drake();
        change(&mut c);
        c.validate().err().map(|e| (e.field, e.reason))
    }

    /// The Drake body stands with its knee at 0.78 rad and its hip pitch
    /// near -0.39: each check refuses a body that cannot, naming the value.
    #[test]
    fn validation_names_the_body_value_at_fault() {
        assert_eq!(refusal(|_| {}), None);
        let empty = refusal(|c| c.body.joint_range[Joint::Knee.index()] = [1.0, 0.5]);
        assert_eq!(empty, Some((Field::KneeMin, Reason::JointRangeEmpty)));
        // 0.05 + 0.1 m of leg cannot span the 0.185 m from hip to ankle.
        let short = refusal(|c| c.body.thigh = 0.05);
        assert_eq!(short, Some((Field::Thigh, Reason::StanceBeyondReach)));
        // Nor can a 0.3 m thigh folded on a 0.05 m shank come that close.
        let folded = refusal(|c| (c.body.thigh, c.body.shank) = (0.3, 0.05));
        assert_eq!(folded, Some((Field::Thigh, Reason::StanceBeyondReach)));
        let stiff = refusal(|c| c.body.joint_range[Joint::Knee.index()][1] = 0.5);
        assert_eq!(stiff, Some((Field::KneeMax, Reason::StanceOutOfJointRange)));
        // Leaning forward 0.8 rad, the hip flexes by as much more.
        let hip = Joint::HipPitch.index();
        assert_eq!(refusal(|c| c.body.joint_range[hip][0] = -1.0), None);
        let lean = refusal(|c| {
            c.body.joint_range[hip][0] = -1.0;
            c.body.torso_pitch = 0.8;
        });
        assert_eq!(
            lean,
            Some((Field::HipPitchMin, Reason::StanceOutOfJointRange))
        );
        let bent = refusal(|c| c.body.joint_range[Joint::Knee.index()][0] = 0.8);
        assert_eq!(bent, Some((Field::KneeMin, Reason::StanceOutOfJointRange)));
    }

    fn standing(gait: &Gait) -> Sample {
        Walker::new(gait).tick().sample
    }

    /// The two legs of a symmetric stance mirror each other: pitch joints
    /// alike, yaw and roll joints negated, and so do their servos.
    #[test]
    fn a_symmetric_stance_gives_mirrored_legs() {
        let mut c = Config::drake();
        c.body.torso_pitch = 0.2;
        // Pitched, Drake's knee walks at most 0.19 m/s.
        c.max_forward = 0.18;
        let gait = c.validate().unwrap();
        let pose = gait.pose(&standing(&gait));
        let (l, r) = (pose.left.joints.to_array(), pose.right.joints.to_array());
        for joint in Joint::ALL {
            let k = joint.index();
            let mirrored = if joint.mirrors() { -r[k] } else { r[k] };
            assert!((l[k] - mirrored).abs() < 1e-12, "{joint:?} {l:?} {r:?}");
        }
        assert!(pose.left.is_exact() && pose.right.is_exact());
        assert!(
            pose.left.joints.hip_roll > 0.0,
            "the left foot is outward of its hip"
        );
    }

    /// A foot out of reach or turned past a joint's range is met at the
    /// boundary and reported; a reversed servo counts down.
    #[test]
    fn unreachable_feet_and_angles_beyond_range_are_clamped_and_reported() {
        let mut c = Config::drake();
        c.body.servo_direction[6] = gait_types::Direction::Reversed;
        let gait = c.validate().unwrap();
        let mut s = standing(&gait);
        s.left.position.x = 0.5;
        s.right.yaw = -1.5;
        let pose = gait.pose(&s);
        assert!(pose.left.beyond_reach && !pose.right.beyond_reach);
        // The left leg points at the far foot: its ankle is where the
        // joints put it, on the line from the hip, at full length.
        let leg = gait.config().body.leg();
        let hip = gait.config().body.hip(Side::Left);
        let (ankle, _) = leg.forward(hip, &pose.left.joints);
        let (to, want) = (ankle.sub(hip), pose.left.ankle.sub(hip));
        assert!((to.norm() - (leg.thigh + leg.shank)).abs() < 1e-9);
        let cos = (to.x * want.x + to.y * want.y + to.z * want.z) / to.norm() / want.norm();
        assert!(cos > 1.0 - 1e-9, "{cos}");
        // The right foot turned out 1.5 rad: its hip yaw stops at the
        // mirrored end of the range, -1.0, and its servo counts down.
        assert!(
            pose.right.clamped.contains(Joint::HipYaw),
            "{:?}",
            pose.right
        );
        assert_eq!(pose.right.joints.hip_yaw, -1.0);
        assert_eq!(pose.servo[6], 512 + 196);
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(32))]
        /// Along a walk of random commands, the forward kinematics of
        /// every tick's joints puts each ankle where the sample's foot is,
        /// ankle_height above the sole, and the sole flat at its yaw: seen
        /// from the world, through the body's rotation.
        #[test]
        fn the_forward_kinematics_of_every_tick_is_the_sample(
            forward in -0.3..0.3f64, side in -0.03..0.03f64, turn in -0.5..0.5f64,
            pitch in -0.3..0.3f64, hip_width in 0.05..0.09f64, cycles in 1..6u32,
        ) {
            let mut c = Config::drake();
            c.body.torso_pitch = pitch;
            c.body.hip_width = hip_width;
            // Not the joints' speed: fast servos.
            c.body.max_joint_speed = [100.0; 6];
            let gait = c.validate().unwrap();
            let body = gait.config().body;
            let leg = body.leg();
            let mut walker = Walker::new(&gait);
            walker.command(Command::new(forward, side, turn)).unwrap();
            walker.start().unwrap();
            let ticks = u32::from(gait.ticks_per_cycle()) * (cycles + 2);
            for k in 0..ticks {
                if k == ticks / 2 {
                    walker.stop().unwrap();
                }
                let s = walker.tick().sample;
                let pose = gait.pose(&s);
                let turn_body = Rot::z(s.yaw).then(&Rot::y(body.torso_pitch));
                let com = Vec3::new(s.com.position.x, s.com.position.y, gait.config().com_height);
                for (side, foot, leg_pose) in [
                    (Side::Left, &s.left, &pose.left),
                    (Side::Right, &s.right, &pose.right),
                ] {
                    prop_assert!(leg_pose.is_exact(), "{side:?} at tick {k}: {leg_pose:?}");
                    let (ankle, foot_turn) = leg.forward(body.hip(side), &leg_pose.joints);
                    let world = turn_body.apply(ankle).add(com);
                    let want = Vec3::new(foot.position.x, foot.position.y, foot.z + leg.ankle_height);
                    prop_assert!(world.sub(want).norm() < 1e-9, "{world:?} {want:?}");
                    let flat = turn_body.then(&foot_turn);
                    let yawed = Rot::z(foot.yaw);
                    for i in 0..3 {
                        for j in 0..3 {
                            prop_assert!((flat.0[i][j] - yawed.0[i][j]).abs() < 1e-9);
                        }
                    }
                }
            }
        }
    }
}

//! The robot's configuration in Q16.16, and its validation into a [`crate::Gait`]
//! that cannot be invalid.
//!
//! Every constant the planner and the tick use is derived here once, in the
//! 60-fractional-bit arithmetic of [`crate::wide`], and rounded to Q16.16:
//! each is within 1/2 LSB of its exact value for these inputs (the tests of
//! `xcheck` check them against the reference engine). The plan and the tick then
//! need no division, no square root and no hyperbolic function.

use fixed::types::I16F16;
pub use gait_types::{
    ConfigError, Direction, Field, Joint, Reason, YawSplit, MAX_TICKS_PER_STEP, PHASE_RANGE,
};

/// Plain configuration values, Q16.16 in SI units: one per [`Field`] (see
/// there for each value's meaning and range; the body's are in [`Body`]),
/// and the yaw split.
///
/// ```
/// use gait_fixed::{Config, Field};
/// let mut c = Config::drake();
/// c.set(Field::CycleTime, fixed::types::I16F16::lit("0.6"));
/// assert_eq!(c.get(Field::CycleTime), c.cycle_time);
/// let gait = Config::drake().validate().unwrap();
/// assert_eq!(gait.ticks_per_step(), 10);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[allow(missing_docs)]
pub struct Config {
    pub com_height: I16F16,
    pub gravity: I16F16,
    pub omega_factor: I16F16,
    pub cycle_time: I16F16,
    pub tick: I16F16,
    pub foot_separation: I16F16,
    pub step_height: I16F16,
    pub yaw_split: YawSplit,
    pub foot_length: I16F16,
    pub foot_width: I16F16,
    pub min_foot_gap: I16F16,
    pub max_forward: I16F16,
    pub max_side: I16F16,
    pub max_turn: I16F16,
    pub max_forward_change: I16F16,
    pub max_side_change: I16F16,
    pub max_turn_change: I16F16,
    pub zmp_margin: I16F16,
    pub body: Body,
}

/// The robot's legs and servos (the reference engine's `Body`, whose
/// docs and those of its `body` module give the frames and signs).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Body {
    /// [`Field::HipWidth`] (m).
    pub hip_width: I16F16,
    /// [`Field::HipDrop`] (m).
    pub hip_drop: I16F16,
    /// [`Field::Thigh`] (m).
    pub thigh: I16F16,
    /// [`Field::Shank`] (m).
    pub shank: I16F16,
    /// [`Field::AnkleHeight`] (m).
    pub ankle_height: I16F16,
    /// [`Field::TorsoPitch`] (rad).
    pub torso_pitch: I16F16,
    /// The left leg's `[lowest, highest]` angle of each joint, in
    /// [`Joint::ALL`] order (rad); the right leg's mirror it
    /// ([`Joint::mirrors`]).
    pub joint_range: [[I16F16; 2]; 6],
    /// The fastest each joint may turn, in [`Joint::ALL`] order (rad/s;
    /// [`Joint::speed_field`]), both legs: the walkability rule of
    /// [`crate::joint_speed`].
    pub max_joint_speed: [I16F16; 6],
    /// [`Field::ServoUnitsPerRad`].
    pub servo_units_per_rad: I16F16,
    /// Each servo's position at joint angle zero, in its units, in
    /// [`gait_types::JOINT_COLUMNS`] order.
    pub servo_zero: [i32; 12],
    /// Which way each servo turns, in the same order.
    pub servo_direction: [Direction; 12],
}

impl Body {
    /// The leg's segments.
    pub const fn leg(&self) -> crate::leg::Leg {
        crate::leg::Leg {
            thigh: self.thigh,
            shank: self.shank,
            ankle_height: self.ankle_height,
        }
    }

    /// The reference engine's Drake-sized body.
    pub const fn drake() -> Body {
        Body {
            hip_width: const { I16F16::lit("0.08") },
            hip_drop: const { I16F16::lit("0.01") },
            thigh: const { I16F16::lit("0.1") },
            shank: const { I16F16::lit("0.1") },
            ankle_height: const { I16F16::lit("0.03") },
            torso_pitch: I16F16::ZERO,
            joint_range: [
                [const { I16F16::lit("-1") }, const { I16F16::lit("1") }],
                [const { I16F16::lit("-0.6") }, const { I16F16::lit("0.8") }],
                [const { I16F16::lit("-1.8") }, const { I16F16::lit("0.6") }],
                [I16F16::ZERO, const { I16F16::lit("2.4") }],
                [const { I16F16::lit("-1.2") }, const { I16F16::lit("1") }],
                [const { I16F16::lit("-0.6") }, const { I16F16::lit("0.6") }],
            ],
            max_joint_speed: [DEFAULT_JOINT_SPEED; 6],
            servo_units_per_rad: const { I16F16::lit("195.5696") },
            servo_zero: [512; 12],
            servo_direction: [Direction::Forward; 12],
        }
    }
}

/// Drake's speed limit of every joint (rad/s): a Dynamixel AX-12 or
/// MX-28 turns at about 6 rad/s under load.
pub const DEFAULT_JOINT_SPEED: I16F16 = I16F16::lit("6");

impl Default for Config {
    fn default() -> Self {
        Config::drake()
    }
}

impl Config {
    /// The Drake robot of the paper, with a 25 ms tick (as in the reference engine).
    pub const fn drake() -> Self {
        Config {
            com_height: const { I16F16::lit("0.225") },
            gravity: const { I16F16::lit("9.81") },
            omega_factor: const { I16F16::lit("0.7") },
            cycle_time: const { I16F16::lit("0.5") },
            tick: const { I16F16::lit("0.025") },
            foot_separation: const { I16F16::lit("0.09") },
            step_height: const { I16F16::lit("0.016") },
            yaw_split: YawSplit::Quarter,
            foot_length: const { I16F16::lit("0.10") },
            foot_width: const { I16F16::lit("0.06") },
            min_foot_gap: const { I16F16::lit("0.01") },
            max_forward: const { I16F16::lit("0.2") },
            max_side: const { I16F16::lit("0.03") },
            max_turn: const { I16F16::lit("0.5") },
            max_forward_change: const { I16F16::lit("0.05") },
            max_side_change: const { I16F16::lit("0.05") },
            max_turn_change: const { I16F16::lit("0.25") },
            zmp_margin: const { I16F16::lit("0.004") },
            body: Body::drake(),
        }
    }

    /// The value of `field`.
    pub const fn get(&self, field: Field) -> I16F16 {
        *self.slot(field)
    }

    /// Sets the value of `field` (checked by [`Config::validate`]).
    pub fn set(&mut self, field: Field, value: I16F16) {
        *self.slot_mut(field) = value;
    }

    const fn slot(&self, field: Field) -> &I16F16 {
        let (joint, end) = match field {
            Field::ComHeight => return &self.com_height,
            Field::Gravity => return &self.gravity,
            Field::OmegaFactor => return &self.omega_factor,
            Field::CycleTime => return &self.cycle_time,
            Field::Tick => return &self.tick,
            Field::FootSeparation => return &self.foot_separation,
            Field::StepHeight => return &self.step_height,
            Field::FootLength => return &self.foot_length,
            Field::FootWidth => return &self.foot_width,
            Field::MinFootGap => return &self.min_foot_gap,
            Field::MaxForward => return &self.max_forward,
            Field::MaxSide => return &self.max_side,
            Field::MaxTurn => return &self.max_turn,
            Field::MaxForwardChange => return &self.max_forward_change,
            Field::MaxSideChange => return &self.max_side_change,
            Field::MaxTurnChange => return &self.max_turn_change,
            Field::ZmpMargin => return &self.zmp_margin,
            Field::HipWidth => return &self.body.hip_width,
            Field::HipDrop => return &self.body.hip_drop,
            Field::Thigh => return &self.body.thigh,
            Field::Shank => return &self.body.shank,
            Field::AnkleHeight => return &self.body.ankle_height,
            Field::TorsoPitch => return &self.body.torso_pitch,
            Field::ServoUnitsPerRad => return &self.body.servo_units_per_rad,
            Field::HipYawSpeed => return &self.body.max_joint_speed[0],
            Field::HipRollSpeed => return &self.body.max_joint_speed[1],
            Field::HipPitchSpeed => return &self.body.max_joint_speed[2],
            Field::KneeSpeed => return &self.body.max_joint_speed[3],
            Field::AnklePitchSpeed => return &self.body.max_joint_speed[4],
            Field::AnkleRollSpeed => return &self.body.max_joint_speed[5],
            Field::HipYawMin => (Joint::HipYaw, 0),
            Field::HipYawMax => (Joint::HipYaw, 1),
            Field::HipRollMin => (Joint::HipRoll, 0),
            Field::HipRollMax => (Joint::HipRoll, 1),
            Field::HipPitchMin => (Joint::HipPitch, 0),
            Field::HipPitchMax => (Joint::HipPitch, 1),
            Field::KneeMin => (Joint::Knee, 0),
            Field::KneeMax => (Joint::Knee, 1),
            Field::AnklePitchMin => (Joint::AnklePitch, 0),
            Field::AnklePitchMax => (Joint::AnklePitch, 1),
            Field::AnkleRollMin => (Joint::AnkleRoll, 0),
            Field::AnkleRollMax => (Joint::AnkleRoll, 1),
        };
        &self.body.joint_range[joint.index()][end]
    }

    fn slot_mut(&mut self, field: Field) -> &mut I16F16 {
        let (joint, end) = match field {
            Field::ComHeight => return &mut self.com_height,
            Field::Gravity => return &mut self.gravity,
            Field::OmegaFactor => return &mut self.omega_factor,
            Field::CycleTime => return &mut self.cycle_time,
            Field::Tick => return &mut self.tick,
            Field::FootSeparation => return &mut self.foot_separation,
            Field::StepHeight => return &mut self.step_height,
            Field::FootLength => return &mut self.foot_length,
            Field::FootWidth => return &mut self.foot_width,
            Field::MinFootGap => return &mut self.min_foot_gap,
            Field::MaxForward => return &mut self.max_forward,
            Field::MaxSide => return &mut self.max_side,
            Field::MaxTurn => return &mut self.max_turn,
            Field::MaxForwardChange => return &mut self.max_forward_change,
            Field::MaxSideChange => return &mut self.max_side_change,
            Field::MaxTurnChange => return &mut self.max_turn_change,
            Field::ZmpMargin => return &mut self.zmp_margin,
            Field::HipWidth => return &mut self.body.hip_width,
            Field::HipDrop => return &mut self.body.hip_drop,
            Field::Thigh => return &mut self.body.thigh,
            Field::Shank => return &mut self.body.shank,
            Field::AnkleHeight => return &mut self.body.ankle_height,
            Field::TorsoPitch => return &mut self.body.torso_pitch,
            Field::ServoUnitsPerRad => return &mut self.body.servo_units_per_rad,
            Field::HipYawSpeed => return &mut self.body.max_joint_speed[0],
            Field::HipRollSpeed => return &mut self.body.max_joint_speed[1],
            Field::HipPitchSpeed => return &mut self.body.max_joint_speed[2],
            Field::KneeSpeed => return &mut self.body.max_joint_speed[3],
            Field::AnklePitchSpeed => return &mut self.body.max_joint_speed[4],
            Field::AnkleRollSpeed => return &mut self.body.max_joint_speed[5],
            Field::HipYawMin => (Joint::HipYaw, 0),
            Field::HipYawMax => (Joint::HipYaw, 1),
            Field::HipRollMin => (Joint::HipRoll, 0),
            Field::HipRollMax => (Joint::HipRoll, 1),
            Field::HipPitchMin => (Joint::HipPitch, 0),
            Field::HipPitchMax => (Joint::HipPitch, 1),
            Field::KneeMin => (Joint::Knee, 0),
            Field::KneeMax => (Joint::Knee, 1),
            Field::AnklePitchMin => (Joint::AnklePitch, 0),
            Field::AnklePitchMax => (Joint::AnklePitch, 1),
            Field::AnkleRollMin => (Joint::AnkleRoll, 0),
            Field::AnkleRollMax => (Joint::AnkleRoll, 1),
        };
        &mut self.body.joint_range[joint.index()][end]
    }
}

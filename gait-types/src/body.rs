//! The leg's joints: their order, names and configuration fields, how the
//! right leg's ranges mirror the left's, and a servo's direction.

use crate::Field;

/// One of a leg's six joints, from the hip down. Each turns about the
/// axis named, as the axes stand at that joint with every angle zero (the
/// leg hanging straight down, the foot flat and pointing forward), and is
/// positive by the right-hand rule about it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Joint {
    /// About z: positive turns the leg's front to the left.
    HipYaw,
    /// About x: positive swings the leg to the left.
    HipRoll,
    /// About y: positive swings the leg back.
    HipPitch,
    /// About y: positive bends it (0 is straight).
    Knee,
    /// About y: positive points the toes down.
    AnklePitch,
    /// About x: positive lifts the sole's left edge.
    AnkleRoll,
}

impl Joint {
    /// The six joints, from the hip down: the order of every joint array.
    pub const ALL: [Joint; 6] = [
        Joint::HipYaw,
        Joint::HipRoll,
        Joint::HipPitch,
        Joint::Knee,
        Joint::AnklePitch,
        Joint::AnkleRoll,
    ];

    /// The joint's place in [`Joint::ALL`].
    pub const fn index(self) -> usize {
        self as usize
    }

    /// The name in files and column headers (`hip_yaw`, ..., `ankle_roll`).
    pub const fn name(self) -> &'static str {
        match self {
            Joint::HipYaw => "hip_yaw",
            Joint::HipRoll => "hip_roll",
            Joint::HipPitch => "hip_pitch",
            Joint::Knee => "knee",
            Joint::AnklePitch => "ankle_pitch",
            Joint::AnkleRoll => "ankle_roll",
        }
    }

    /// The configuration fields of its lowest and highest angle (the left
    /// leg's).
    pub const fn range_fields(self) -> (Field, Field) {
        match self {
            Joint::HipYaw => (Field::HipYawMin, Field::HipYawMax),
            Joint::HipRoll => (Field::HipRollMin, Field::HipRollMax),
            Joint::HipPitch => (Field::HipPitchMin, Field::HipPitchMax),
            Joint::Knee => (Field::KneeMin, Field::KneeMax),
            Joint::AnklePitch => (Field::AnklePitchMin, Field::AnklePitchMax),
            Joint::AnkleRoll => (Field::AnkleRollMin, Field::AnkleRollMax),
        }
    }

    /// The configuration field of its speed limit.
    pub const fn speed_field(self) -> Field {
        match self {
            Joint::HipYaw => Field::HipYawSpeed,
            Joint::HipRoll => Field::HipRollSpeed,
            Joint::HipPitch => Field::HipPitchSpeed,
            Joint::Knee => Field::KneeSpeed,
            Joint::AnklePitch => Field::AnklePitchSpeed,
            Joint::AnkleRoll => Field::AnkleRollSpeed,
        }
    }

    /// Whether the right leg's angle is the negative of the left's in the
    /// mirror-image pose: true for the joints about z and x (yaw and roll),
    /// whose axes the mirror in the body's x-z plane reverses. So the
    /// right leg's range of such a joint is the left's negated, [-max,
    /// -min], and a pitch joint's is the left's.
    pub const fn mirrors(self) -> bool {
        matches!(self, Joint::HipYaw | Joint::HipRoll | Joint::AnkleRoll)
    }
}

/// The twelve joint columns, the left leg's six then the right's, each
/// from the hip down: `left_hip_yaw`, ..., `right_ankle_roll`. Servo
/// arrays (`servo_zero`, `servo_direction`) and joint outputs follow it.
pub const JOINT_COLUMNS: [&str; 12] = [
    "left_hip_yaw",
    "left_hip_roll",
    "left_hip_pitch",
    "left_knee",
    "left_ankle_pitch",
    "left_ankle_roll",
    "right_hip_yaw",
    "right_hip_roll",
    "right_hip_pitch",
    "right_knee",
    "right_ankle_pitch",
    "right_ankle_roll",
];

/// A set of a leg's joints: bit k stands for `Joint::ALL[k]`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct JointSet(pub u8);

impl JointSet {
    /// No joint.
    pub const EMPTY: JointSet = JointSet(0);

    /// The set and `joint`.
    pub const fn with(self, joint: Joint) -> JointSet {
        JointSet(self.0 | 1 << joint.index())
    }

    /// Whether `joint` is in the set.
    pub const fn contains(self, joint: Joint) -> bool {
        self.0 & 1 << joint.index() != 0
    }

    /// Whether the set has no joint.
    pub const fn is_empty(self) -> bool {
        self.0 == 0
    }
}

/// Which way a servo turns for a positive joint angle.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum Direction {
    /// The servo's units grow with the joint angle.
    #[default]
    Forward,
    /// The servo is mounted the other way round: its units fall.
    Reversed,
}

impl Direction {
    /// +1 or -1.
    pub const fn sign(self) -> i32 {
        match self {
            Direction::Forward => 1,
            Direction::Reversed => -1,
        }
    }

    /// The direction of a sign, +1 or -1 (any other value: `None`).
    pub const fn from_sign(sign: i64) -> Option<Direction> {
        match sign {
            1 => Some(Direction::Forward),
            -1 => Some(Direction::Reversed),
            _ => None,
        }
    }
}

/// The servo position of a joint, from its angle already in servo units
/// (angle x units per radian, rounded): `zero` plus or minus it,
/// saturating at the ends of `i32`.
pub const fn servo_position(zero: i32, direction: Direction, units: i32) -> i32 {
    match direction {
        Direction::Forward => zero.saturating_add(units),
        Direction::Reversed => zero.saturating_sub(units),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn columns_follow_the_joints() {
        for (k, joint) in Joint::ALL.into_iter().enumerate() {
            assert_eq!(JOINT_COLUMNS[k].strip_prefix("left_"), Some(joint.name()));
            assert_eq!(
                JOINT_COLUMNS[k + 6].strip_prefix("right_"),
                Some(joint.name())
            );
            let (lo, hi) = joint.range_fields();
            assert_eq!(lo.name().strip_suffix("_min"), Some(joint.name()));
            assert_eq!(hi.name().strip_suffix("_max"), Some(joint.name()));
            let speed = joint.speed_field().name();
            assert_eq!(speed.strip_suffix("_speed"), Some(joint.name()));
        }
    }
}

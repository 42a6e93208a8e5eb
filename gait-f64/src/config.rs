//! The robot's configuration: plain values, and the Q16.16 grid both
//! engines judge and use them on. [`Config::validate`] (in `derive`) turns
//! it into a [`crate::Gait`].

use crate::real::{self, Real};
pub use gait_types::{
    ConfigError, Direction, Field, Joint, Reason, YawSplit, MAX_TICKS_PER_STEP, PHASE_RANGE,
};

/// Plain configuration values, in SI units: one per [`Field`] (see there
/// for each value's meaning and range; the body's are in [`Body`]), and
/// the yaw split.
/// [`Config::validate`] rounds each to the Q16.16 grid and checks it.
///
/// ```
/// use gait_f64::{Config, Field};
/// let mut c = Config::drake();
/// c.set(Field::CycleTime, 0.6);
/// assert_eq!(c.get(Field::CycleTime), c.cycle_time);
/// let gait = Config::drake().validate().unwrap();
/// assert!((gait.omega() - 4.6221).abs() < 1e-4);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[allow(missing_docs)]
pub struct Config {
    pub com_height: Real,
    pub gravity: Real,
    pub omega_factor: Real,
    pub cycle_time: Real,
    pub tick: Real,
    pub foot_separation: Real,
    pub step_height: Real,
    pub yaw_split: YawSplit,
    pub foot_length: Real,
    pub foot_width: Real,
    pub min_foot_gap: Real,
    pub max_forward: Real,
    pub max_side: Real,
    pub max_turn: Real,
    pub max_forward_change: Real,
    pub max_side_change: Real,
    pub max_turn_change: Real,
    pub zmp_margin: Real,
    pub body: Body,
}

/// The robot's legs and servos: what turns the feet of a
/// [`crate::Sample`] into joint angles ([`crate::body`], whose docs give
/// the frames and signs).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Body {
    /// [`Field::HipWidth`] (m).
    pub hip_width: Real,
    /// [`Field::HipDrop`] (m).
    pub hip_drop: Real,
    /// [`Field::Thigh`] (m).
    pub thigh: Real,
    /// [`Field::Shank`] (m).
    pub shank: Real,
    /// [`Field::AnkleHeight`] (m).
    pub ankle_height: Real,
    /// [`Field::TorsoPitch`] (rad).
    pub torso_pitch: Real,
    /// The left leg's `[lowest, highest]` angle of each joint, in
    /// [`Joint::ALL`] order (rad); the right leg's mirror it
    /// ([`Joint::mirrors`]).
    pub joint_range: [[Real; 2]; 6],
    /// The fastest each joint may turn, in [`Joint::ALL`] order (rad/s;
    /// [`Joint::speed_field`]), both legs: the walkability rule of
    /// [`crate::joint_speed`].
    pub max_joint_speed: [Real; 6],
    /// [`Field::ServoUnitsPerRad`].
    pub servo_units_per_rad: Real,
    /// Each servo's position at joint angle zero, in its units, in
    /// [`gait_types::JOINT_COLUMNS`] order.
    pub servo_zero: [i32; 12],
    /// Which way each servo turns, in the same order.
    pub servo_direction: [Direction; 12],
}

impl Body {
    /// A Drake-sized body: hips 8 cm apart and 1 cm below the COM, thigh
    /// and shank 10 cm, the ankle 3 cm above the sole, the torso upright;
    /// joint ranges of a kid-size humanoid, and Dynamixel AX-12 servos
    /// (1024 units over 300 degrees, 512 at zero).
    pub const fn drake() -> Body {
        Body {
            hip_width: 0.08,
            hip_drop: 0.01,
            thigh: 0.1,
            shank: 0.1,
            ankle_height: 0.03,
            torso_pitch: 0.0,
            joint_range: [
                [-1.0, 1.0],
                [-0.6, 0.8],
                [-1.8, 0.6],
                [0.0, 2.4],
                [-1.2, 1.0],
                [-0.6, 0.6],
            ],
            max_joint_speed: [DEFAULT_JOINT_SPEED; 6],
            servo_units_per_rad: 195.5696,
            servo_zero: [512; 12],
            servo_direction: [Direction::Forward; 12],
        }
    }
}

impl Default for Config {
    fn default() -> Self {
        Config::drake()
    }
}

/// The grid point nearest `v` (Q16.16 bits, ties to even, as the `fixed`
/// crate rounds), or why there is none: NaN and infinities are not
/// finite, and a value past +-32768 is out of every field's range.
///
/// ```
/// use gait_f64::config::grid;
/// assert_eq!(grid(0.025), Ok(1638));
/// assert_eq!(grid(f64::NAN), Err(gait_f64::Reason::NotFinite));
/// ```
pub fn grid(v: Real) -> Result<i32, Reason> {
    if !v.is_finite() {
        return Err(Reason::NotFinite);
    }
    let scaled = real::rint(v * 65536.0);
    if scaled < i32::MIN as Real || scaled > i32::MAX as Real {
        return Err(Reason::OutOfRange);
    }
    Ok(scaled as i32)
}

/// The grid point nearest `v` (Q16.16 bits), clamped to the Q16.16
/// range; NaN gives 0. What [`grid`] refuses, this takes to the nearest
/// end: it is how a command is taken.
pub fn grid_saturating(v: Real) -> i32 {
    match grid(v) {
        Ok(bits) => bits,
        Err(_) if v.is_nan() => 0,
        Err(_) if v > 0.0 => i32::MAX,
        Err(_) => i32::MIN,
    }
}

/// `v` moved to its nearest grid point ([`grid_saturating`]), as f64.
pub fn on_grid(v: Real) -> Real {
    value(grid_saturating(v))
}

/// A grid value as f64, exactly.
pub(crate) fn value(bits: i32) -> Real {
    bits as Real / 65536.0
}

impl Config {
    /// The Drake robot of the paper (NOTES.md), with a 25 ms tick: the
    /// paper's 20 ms does not divide T/2 = 250 ms.
    pub const fn drake() -> Self {
        Config {
            com_height: 0.225,
            gravity: 9.81,
            omega_factor: 0.7,
            cycle_time: 0.5,
            tick: 0.025,
            foot_separation: 0.09,
            step_height: 0.016,
            yaw_split: YawSplit::Quarter,
            foot_length: 0.10,
            foot_width: 0.06,
            min_foot_gap: 0.01,
            max_forward: 0.2,
            max_side: 0.03,
            max_turn: 0.5,
            max_forward_change: 0.05,
            max_side_change: 0.05,
            max_turn_change: 0.25,
            zmp_margin: 0.004,
            body: Body::drake(),
        }
    }

    /// The value of `field`.
    pub fn get(&self, field: Field) -> Real {
        let mut copy = *self;
        *copy.slot(field)
    }

    /// Sets the value of `field` (checked by [`Config::validate`]).
    pub fn set(&mut self, field: Field, value: Real) {
        *self.slot(field) = value;
    }

    fn slot(&mut self, field: Field) -> &mut Real {
        let range = |joint: Joint, end: usize| (joint.index(), end);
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
            Field::HipYawMin => range(Joint::HipYaw, 0),
            Field::HipYawMax => range(Joint::HipYaw, 1),
            Field::HipRollMin => range(Joint::HipRoll, 0),
            Field::HipRollMax => range(Joint::HipRoll, 1),
            Field::HipPitchMin => range(Joint::HipPitch, 0),
            Field::HipPitchMax => range(Joint::HipPitch, 1),
            Field::KneeMin => range(Joint::Knee, 0),
            Field::KneeMax => range(Joint::Knee, 1),
            Field::AnklePitchMin => range(Joint::AnklePitch, 0),
            Field::AnklePitchMax => range(Joint::AnklePitch, 1),
            Field::AnkleRollMin => range(Joint::AnkleRoll, 0),
            Field::AnkleRollMax => range(Joint::AnkleRoll, 1),
        };
        &mut self.body.joint_range[joint][end]
    }
}

/// Drake's speed limit of every joint (rad/s): a Dynamixel AX-12 or
/// MX-28 turns at about 6 rad/s under load.
pub const DEFAULT_JOINT_SPEED: Real = 6.0;

/// The largest turn of one cycle, max_turn * T (rad).
pub const MAX_TURN_PER_CYCLE: Real = real::consts::FRAC_PI_2;

//! The configuration's fields, the ranges they are accepted in, and why a
//! configuration is refused.

use fixed::types::I16F16;

/// The most ticks in one step (T/2). It sizes the fixed engine's per-tick
/// tables, so both engines refuse more.
pub const MAX_TICKS_PER_STEP: u16 = 32;

/// The range of omega T/2 both engines accept, inclusive: cosh stays below
/// 10.07, and below 0.1 the foot solve's gain (about 1/(omega T/2)^2)
/// multiplies any rounding a hundredfold.
pub const PHASE_RANGE: (I16F16, I16F16) =
    (const { I16F16::lit("0.1") }, const { I16F16::lit("3") });

/// How the stance-foot yaws split the turn of a cycle (2.3.16)-(2.3.17).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, Hash)]
pub enum YawSplit {
    /// The paper's formulation: left = 1/4 a1 + 3/4 a2, right = 3/4 a1 + 1/4 a2.
    #[default]
    Quarter,
    /// Both feet at the mean yaw 1/2 a1 + 1/2 a2 ("a better looking motion").
    Half,
}

impl YawSplit {
    /// Both splits.
    pub const ALL: [YawSplit; 2] = [YawSplit::Quarter, YawSplit::Half];

    /// The name in configuration files.
    pub const fn name(self) -> &'static str {
        match self {
            YawSplit::Quarter => "quarter",
            YawSplit::Half => "half",
        }
    }

    /// The split of that name.
    pub fn from_name(name: &str) -> Option<YawSplit> {
        YawSplit::ALL.into_iter().find(|s| s.name() == name)
    }
}

/// A numeric configuration value. The order of [`Field::ALL`] is the order
/// validation checks them in, so the first field at fault is the one named.
/// Not `non_exhaustive`: each engine's `Config` matches every field, so a
/// new field cannot be forgotten in either.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Field {
    /// Height H of the centre of mass above the ground (m).
    ComHeight,
    /// Gravitational acceleration g (m/s^2).
    Gravity,
    /// Factor applied to the point-mass sqrt(g/H) (sec. 1.3; 0.7 on Drake).
    OmegaFactor,
    /// Gait cycle period T: two steps (s).
    CycleTime,
    /// Control tick (s); it must divide T/2.
    Tick,
    /// Lateral distance D between the feet centres when walking straight (m).
    FootSeparation,
    /// Peak height of the swing foot (m).
    StepHeight,
    /// Foot sole length, along the foot (m).
    FootLength,
    /// Foot sole width, across the foot (m).
    FootWidth,
    /// Minimum clearance between the inner edges of the feet (m).
    MinFootGap,
    /// Largest |forward speed| (m/s).
    MaxForward,
    /// Largest |side speed| (m/s).
    MaxSide,
    /// Largest |turn speed| (rad/s).
    MaxTurn,
    /// Largest change of forward speed from one cycle to the next (m/s).
    MaxForwardChange,
    /// Largest change of side speed from one cycle to the next (m/s).
    MaxSideChange,
    /// Largest change of turn speed from one cycle to the next (rad/s).
    MaxTurnChange,
    /// How far inside the foot's edge the point-mass ZMP stays (m).
    ZmpMargin,
    /// Lateral distance between the two hip joints (m).
    HipWidth,
    /// Vertical distance from the COM down to the hip joints, in the
    /// torso's frame (m).
    HipDrop,
    /// Hip pitch axis to knee (m).
    Thigh,
    /// Knee to ankle (m).
    Shank,
    /// Ankle joint above the sole (m).
    AnkleHeight,
    /// Forward lean of the torso (rad, positive leans forward).
    TorsoPitch,
    /// Lowest hip yaw of the left leg (rad; the right leg's range is its
    /// mirror image, see [`crate::Joint`]).
    HipYawMin,
    /// Highest hip yaw of the left leg (rad).
    HipYawMax,
    /// Lowest hip roll of the left leg (rad).
    HipRollMin,
    /// Highest hip roll of the left leg (rad).
    HipRollMax,
    /// Lowest hip pitch (rad).
    HipPitchMin,
    /// Highest hip pitch (rad).
    HipPitchMax,
    /// Lowest knee angle (rad; 0 is straight).
    KneeMin,
    /// Highest knee angle (rad).
    KneeMax,
    /// Lowest ankle pitch (rad).
    AnklePitchMin,
    /// Highest ankle pitch (rad).
    AnklePitchMax,
    /// Lowest ankle roll of the left leg (rad).
    AnkleRollMin,
    /// Highest ankle roll of the left leg (rad).
    AnkleRollMax,
    /// Servo units per radian of joint angle (195.4 for a Dynamixel AX-12:
    /// 1024 units over 300 degrees).
    ServoUnitsPerRad,
    /// The fastest the hip yaw may turn (rad/s): the servo's speed under
    /// load (about 6 for a Dynamixel AX-12 or MX-28).
    HipYawSpeed,
    /// The fastest the hip roll may turn (rad/s).
    HipRollSpeed,
    /// The fastest the hip pitch may turn (rad/s).
    HipPitchSpeed,
    /// The fastest the knee may turn (rad/s).
    KneeSpeed,
    /// The fastest the ankle pitch may turn (rad/s).
    AnklePitchSpeed,
    /// The fastest the ankle roll may turn (rad/s).
    AnkleRollSpeed,
}

/// (name, lowest, highest) of each field, in [`Field::ALL`] order.
const TABLE: [(&str, I16F16, I16F16); 42] = [
    ("com_height", I16F16::lit("0.05"), I16F16::lit("2")),
    ("gravity", I16F16::lit("1"), I16F16::lit("30")),
    ("omega_factor", I16F16::lit("0.1"), I16F16::lit("1.5")),
    ("cycle_time", I16F16::lit("0.1"), I16F16::lit("4")),
    ("tick", I16F16::lit("0.001"), I16F16::lit("1")),
    ("foot_separation", I16F16::lit("0.02"), I16F16::lit("0.5")),
    ("step_height", I16F16::lit("0"), I16F16::lit("0.2")),
    ("foot_length", I16F16::lit("0.01"), I16F16::lit("0.5")),
    ("foot_width", I16F16::lit("0.01"), I16F16::lit("0.3")),
    ("min_foot_gap", I16F16::lit("0"), I16F16::lit("0.2")),
    ("max_forward", I16F16::lit("0"), I16F16::lit("2")),
    ("max_side", I16F16::lit("0"), I16F16::lit("1")),
    ("max_turn", I16F16::lit("0"), I16F16::lit("4")),
    ("max_forward_change", I16F16::lit("0.001"), I16F16::lit("2")),
    ("max_side_change", I16F16::lit("0.001"), I16F16::lit("1")),
    ("max_turn_change", I16F16::lit("0.001"), I16F16::lit("4")),
    ("zmp_margin", I16F16::lit("0"), I16F16::lit("0.1")),
    ("hip_width", I16F16::lit("0"), I16F16::lit("0.5")),
    ("hip_drop", I16F16::lit("0"), I16F16::lit("1")),
    ("thigh", I16F16::lit("0.01"), I16F16::lit("1")),
    ("shank", I16F16::lit("0.01"), I16F16::lit("1")),
    ("ankle_height", I16F16::lit("0"), I16F16::lit("0.5")),
    ("torso_pitch", I16F16::lit("-0.8"), I16F16::lit("0.8")),
    ("hip_yaw_min", JOINT_LOWEST, JOINT_HIGHEST),
    ("hip_yaw_max", JOINT_LOWEST, JOINT_HIGHEST),
    ("hip_roll_min", JOINT_LOWEST, JOINT_HIGHEST),
    ("hip_roll_max", JOINT_LOWEST, JOINT_HIGHEST),
    ("hip_pitch_min", JOINT_LOWEST, JOINT_HIGHEST),
    ("hip_pitch_max", JOINT_LOWEST, JOINT_HIGHEST),
    ("knee_min", JOINT_LOWEST, JOINT_HIGHEST),
    ("knee_max", JOINT_LOWEST, JOINT_HIGHEST),
    ("ankle_pitch_min", JOINT_LOWEST, JOINT_HIGHEST),
    ("ankle_pitch_max", JOINT_LOWEST, JOINT_HIGHEST),
    ("ankle_roll_min", JOINT_LOWEST, JOINT_HIGHEST),
    ("ankle_roll_max", JOINT_LOWEST, JOINT_HIGHEST),
    ("servo_units_per_rad", I16F16::lit("1"), I16F16::lit("5000")),
    ("hip_yaw_speed", JOINT_SLOWEST, JOINT_FASTEST),
    ("hip_roll_speed", JOINT_SLOWEST, JOINT_FASTEST),
    ("hip_pitch_speed", JOINT_SLOWEST, JOINT_FASTEST),
    ("knee_speed", JOINT_SLOWEST, JOINT_FASTEST),
    ("ankle_pitch_speed", JOINT_SLOWEST, JOINT_FASTEST),
    ("ankle_roll_speed", JOINT_SLOWEST, JOINT_FASTEST),
];

/// The slowest and fastest joint speed limit (rad/s): a servo slower
/// than half a radian a second cannot walk, and 100 is past any servo.
const JOINT_SLOWEST: I16F16 = I16F16::lit("0.5");
const JOINT_FASTEST: I16F16 = I16F16::lit("100");

/// The lowest and highest end of a joint range (rad): just inside half a
/// turn, so that every angle in range is a signed binary angle.
const JOINT_LOWEST: I16F16 = I16F16::lit("-3.14");
const JOINT_HIGHEST: I16F16 = I16F16::lit("3.14");

impl Field {
    /// Every field, in the order validation checks them.
    pub const ALL: [Field; 42] = [
        Field::ComHeight,
        Field::Gravity,
        Field::OmegaFactor,
        Field::CycleTime,
        Field::Tick,
        Field::FootSeparation,
        Field::StepHeight,
        Field::FootLength,
        Field::FootWidth,
        Field::MinFootGap,
        Field::MaxForward,
        Field::MaxSide,
        Field::MaxTurn,
        Field::MaxForwardChange,
        Field::MaxSideChange,
        Field::MaxTurnChange,
        Field::ZmpMargin,
        Field::HipWidth,
        Field::HipDrop,
        Field::Thigh,
        Field::Shank,
        Field::AnkleHeight,
        Field::TorsoPitch,
        Field::HipYawMin,
        Field::HipYawMax,
        Field::HipRollMin,
        Field::HipRollMax,
        Field::HipPitchMin,
        Field::HipPitchMax,
        Field::KneeMin,
        Field::KneeMax,
        Field::AnklePitchMin,
        Field::AnklePitchMax,
        Field::AnkleRollMin,
        Field::AnkleRollMax,
        Field::ServoUnitsPerRad,
        Field::HipYawSpeed,
        Field::HipRollSpeed,
        Field::HipPitchSpeed,
        Field::KneeSpeed,
        Field::AnklePitchSpeed,
        Field::AnkleRollSpeed,
    ];

    /// The field's place in [`Field::ALL`].
    pub const fn index(self) -> usize {
        self as usize
    }

    /// The accepted range, inclusive, on the grid.
    ///
    /// ```
    /// use gait_types::Field;
    /// let (lo, hi) = Field::ComHeight.range();
    /// assert_eq!((lo.to_bits(), hi.to_bits()), (3277, 2 << 16));
    /// ```
    pub const fn range(self) -> (I16F16, I16F16) {
        let (_, lo, hi) = TABLE[self.index()];
        (lo, hi)
    }

    /// The name of the field as written in configuration files.
    pub const fn name(self) -> &'static str {
        TABLE[self.index()].0
    }

    /// The field of that name.
    pub fn from_name(name: &str) -> Option<Field> {
        Field::ALL.into_iter().find(|f| f.name() == name)
    }

    /// Whether a grid value (Q16.16 bits) is inside the range.
    pub const fn accepts(self, bits: i32) -> bool {
        let (lo, hi) = self.range();
        lo.to_bits() <= bits && bits <= hi.to_bits()
    }
}

/// Why a configuration value was rejected.
#[non_exhaustive]
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Reason {
    /// NaN or infinite (only a floating-point value can be).
    NotFinite,
    /// Outside [`Field::range`].
    OutOfRange,
    /// omega T/2 outside [`PHASE_RANGE`].
    PendulumPhase,
    /// T/2 / tick rounds to fewer than 2 or more than [`MAX_TICKS_PER_STEP`].
    TickCount,
    /// The tick does not divide T/2 ([`tick_divides`]).
    TickDoesNotDivideStep,
    /// foot_width + min_foot_gap exceeds foot_separation: standing feet
    /// collide ([`spacing_fits`]).
    FeetTooClose,
    /// max_turn * T exceeds pi/2 rad per cycle.
    TurnPerCycle,
    /// No elliptic start curve joins the pendulum before 3T/4.
    StartCurveInfeasible,
    /// The start curve's ZMP leaves the feet.
    StartZmpOutside,
    /// At the nominal stance (feet foot_separation apart, the COM midway)
    /// the point-mass ZMP is nearer a foot's edge than zmp_margin, or the
    /// margin is more than half the foot's length ([`nominal_zmp_fits`]).
    ZmpOffNominalStance,
    /// The planner would never reach a speed limit (forward, side or turn
    /// on its own, either sign) from stepping in place: stepping in place,
    /// the first grid step of the speed or the last step to the limit
    /// (which ends in its steady walk) keeps a walkability rule by less
    /// than [`crate::REACH_MARGIN`].
    SpeedNotWalkable,
    /// Stepping in place, the walk every other starts from, breaks a
    /// walkability rule by more than half [`crate::WALKABLE_SLACK`]: the ZMP's (named by zmp_margin), the feet's
    /// clearance (min_foot_gap) or the legs' reach over the COM's sway
    /// (thigh).
    InPlaceNotWalkable,
    /// A joint's lowest angle is above its highest.
    JointRangeEmpty,
    /// The joint speed limits leave the pitch joints no change of angle a
    /// tick: a pitched torso (named then) gives part of the hip pitch's
    /// limit to its yaw and roll, all of it when the ankle roll's widest
    /// range end or a cycle's largest turn comes near a quarter turn.
    NoJointSpeedBudget,
    /// At the nominal stance (the feet flat, foot_separation apart, the
    /// COM midway at com_height, the torso pitched by torso_pitch) the
    /// ankle is farther from its hip than thigh + shank, or nearer than
    /// |thigh - shank|: the leg cannot stand as the gait plans.
    StanceBeyondReach,
    /// The nominal stance needs a joint angle outside the joint's range.
    StanceOutOfJointRange,
    /// At stepping in place's swing peak (a quarter cycle in, the COM
    /// swayed over the stance foot, the swing foot raised by step_height
    /// over its place) a foot is beyond its leg's reach.
    SwingBeyondReach,
    /// At stepping in place's swing peak a joint angle is outside its
    /// range.
    SwingOutOfJointRange,
    /// Leaves the ankle no room around the point below its hip, on the
    /// ground or at the swing's height, with every joint in range
    /// (`joint_room` in either engine): the range end that binds.
    NoJointRoom,
    /// With the other values, gives a derived constant past the fixed
    /// engine's range. The field ranges are chosen so that no accepted
    /// configuration does; the reference engine never gives it.
    Unrepresentable,
}

impl Reason {
    /// A short explanation, to follow the field's name.
    pub const fn describe(self) -> &'static str {
        match self {
            Reason::NotFinite => "is not a finite number",
            Reason::OutOfRange => "is outside its accepted range",
            Reason::PendulumPhase => "gives omega*T/2 outside [0.1, 3]",
            Reason::TickCount => "gives fewer than 2 or more than 32 ticks per step",
            Reason::TickDoesNotDivideStep => "does not divide half the cycle time",
            Reason::FeetTooClose => "plus foot_width exceeds foot_separation",
            Reason::TurnPerCycle => "times cycle_time exceeds pi/2 rad per cycle",
            Reason::StartCurveInfeasible => "admits no start curve",
            Reason::StartZmpOutside => "is too small for the start step's ZMP",
            Reason::ZmpOffNominalStance => {
                "leaves no room for the point-mass ZMP at the nominal stance"
            }
            Reason::SpeedNotWalkable => {
                "cannot be reached within the walkability rules from stepping in place"
            }
            Reason::InPlaceNotWalkable => "leaves stepping in place outside the walkability rules",
            Reason::SwingBeyondReach => "lifts the swing foot beyond the leg's reach",
            Reason::SwingOutOfJointRange => {
                "is passed by a joint at the swing's peak when stepping in place"
            }
            Reason::JointRangeEmpty => "is above the joint's highest angle",
            Reason::NoJointSpeedBudget => {
                "leaves the pitch joints no speed (a pitched torso gives the hip's yaw and roll their share)"
            }
            Reason::StanceBeyondReach => "does not let the leg reach the nominal stance",
            Reason::StanceOutOfJointRange => "leaves out the joint's angle at the nominal stance",
            Reason::NoJointRoom => {
                "leaves the ankle no room below the hip with every joint in range"
            }
            Reason::Unrepresentable => "gives a constant beyond the fixed engine's range",
        }
    }
}

/// A rejected configuration: which field, and why.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct ConfigError {
    /// The value at fault.
    pub field: Field,
    /// What is wrong with it.
    pub reason: Reason,
}

impl ConfigError {
    /// The error for `field` and `reason`.
    pub const fn new(field: Field, reason: Reason) -> Self {
        ConfigError { field, reason }
    }
}

impl core::fmt::Display for ConfigError {
    /// `com_height is outside its accepted range [0.05, 2]`.
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        write!(f, "{} {}", self.field.name(), self.reason.describe())?;
        if self.reason == Reason::OutOfRange {
            let (lo, hi) = self.field.range();
            write!(f, " [{lo}, {hi}]")?;
        }
        Ok(())
    }
}

/// Ticks per step: T/2 / tick rounded to nearest (halves up), from grid
/// values (Q16.16 bits, both positive). 0 when the tick is not positive.
pub const fn ticks_per_step(cycle_time: i32, tick: i32) -> i64 {
    if tick <= 0 {
        return 0;
    }
    let (t, dt) = (cycle_time as i64, tick as i64);
    (t + dt) / (2 * dt)
}

/// Whether a tick of `tick` bits divides T/2 into `n` steps: some tick and
/// cycle time that round to these grid values satisfy 2 n tick = T, i.e.
/// |2 n tick - T| <= n + 1/2 in units of the grid (each value is within
/// half a unit of the number it stands for).
///
/// ```
/// // 25 ms does not fall on the grid (1638.4 units): 20 of its grid value
/// // miss 0.5 s by 8 units, which the rounding of 25 ms explains.
/// assert!(gait_types::tick_divides(32768, 1638, 10));
/// assert!(!gait_types::tick_divides(32768, 1639, 10));
/// ```
pub const fn tick_divides(cycle_time: i32, tick: i32, n: i64) -> bool {
    let miss = 2 * n * tick as i64 - cycle_time as i64;
    miss.abs() <= n
}

/// Whether standing feet D apart keep the gap: some values that round to
/// these satisfy width + gap <= D, i.e. width + gap <= D + 3/2 units.
///
/// ```
/// # use core::str::FromStr;
/// // 0.07 + 0.02 = 0.09, though their grid values add to one unit more.
/// let q = |v: &str| fixed::types::I16F16::from_str(v).unwrap().to_bits();
/// assert!(gait_types::spacing_fits(q("0.07"), q("0.02"), q("0.09")));
/// assert!(!gait_types::spacing_fits(q("0.07"), q("0.021"), q("0.09")));
/// ```
pub const fn spacing_fits(width: i32, gap: i32, separation: i32) -> bool {
    width as i64 + gap as i64 <= separation as i64 + 1
}

/// Whether the point-mass ZMP of the nominal stance keeps the margin:
/// with the COM midway between feet D apart, its offset from a foot is
/// D/2 across, and the point-mass ZMP sits |1 - f^2| D/2 from the foot's
/// centre (sec. 1.4), which must not exceed W/2 - m; and m <= L/2. Exact
/// on grid values (Q16.16 bits of f, D, W, L, m), in 64-bit integers.
///
/// ```
/// use core::str::FromStr;
/// let q = |v: &str| fixed::types::I16F16::from_str(v).unwrap().to_bits();
/// // Drake: 0.51 * 0.045 = 0.02295 <= 0.03 - 0.004.
/// assert!(gait_types::nominal_zmp_fits(q("0.7"), q("0.09"), q("0.06"), q("0.1"), q("0.004")));
/// assert!(!gait_types::nominal_zmp_fits(q("0.7"), q("0.09"), q("0.06"), q("0.1"), q("0.008")));
/// ```
pub const fn nominal_zmp_fits(
    omega_factor: i32,
    separation: i32,
    width: i32,
    length: i32,
    margin: i32,
) -> bool {
    let f = omega_factor as i64;
    let share = ((1i64 << 32) - f * f).abs();
    let zmp = share * separation as i64;
    let room = (width as i64 - 2 * margin as i64) * (1i64 << 32);
    zmp <= room && 2 * margin as i64 <= length as i64
}

/// The tick in whole microseconds, T/(2n) rounded to nearest (halves up),
/// from the cycle time's grid value (Q16.16 bits) and the ticks per step:
/// what a firmware sets its timer to. Exact in 64-bit integers.
///
/// ```
/// // Drake: T = 0.5 s (32768 units), 10 ticks a step: 25,000 us.
/// assert_eq!(gait_types::tick_micros(32768, 10), 25_000);
/// ```
pub const fn tick_micros(cycle_time: i32, ticks_per_step: u16) -> u32 {
    let den = 2 * 65536 * ticks_per_step as i64;
    if den == 0 || cycle_time <= 0 {
        return 0;
    }
    ((cycle_time as i64 * 1_000_000 + den / 2) / den) as u32
}

//! The walker's states and requests, and why it refuses one.

/// One of the three command components.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Axis {
    /// Forward speed.
    Forward,
    /// Side speed.
    Side,
    /// Turn speed.
    Turn,
}

impl Axis {
    /// Lower-case name of the component.
    pub const fn name(self) -> &'static str {
        match self {
            Axis::Forward => "forward",
            Axis::Side => "side",
            Axis::Turn => "turn",
        }
    }
}

/// What the walker is doing.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Phase {
    /// Both feet down, COM at rest between them.
    Standing,
    /// The start step (sec. 2.5).
    Starting,
    /// Walking cycles.
    Walking,
    /// A stop was asked for: walking to a standstill, then the stop cycle.
    Stopping,
}

impl Phase {
    /// Lower-case name, as in `samples.csv`.
    pub const fn name(self) -> &'static str {
        match self {
            Phase::Standing => "standing",
            Phase::Starting => "starting",
            Phase::Walking => "walking",
            Phase::Stopping => "stopping",
        }
    }
}

/// Which feet carry the robot.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Support {
    /// Left foot only.
    Left,
    /// Right foot only.
    Right,
    /// Both feet.
    Double,
}

impl Support {
    /// Lower-case name, as in `samples.csv`.
    pub const fn name(self) -> &'static str {
        match self {
            Support::Left => "left",
            Support::Right => "right",
            Support::Double => "double",
        }
    }
}

impl Support {
    /// Whether the left foot carries the robot.
    pub const fn left(self) -> bool {
        matches!(self, Support::Left | Support::Double)
    }

    /// Whether the right foot carries the robot.
    pub const fn right(self) -> bool {
        matches!(self, Support::Right | Support::Double)
    }
}

/// A foot.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Side {
    /// The left foot.
    Left,
    /// The right foot.
    Right,
}

/// What happens at a tick for a firmware to act on: which foot leaves the
/// ground, which one comes down on it, and whether the tick made a plan.
/// A foot lifts at the first tick it no longer carries the robot and
/// lands at the first tick it carries it again, so between its landing
/// and its next lift it stands still on the ground. While walking the
/// two happen at the same tick: the swing foot lands as the stance foot
/// lifts.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Events {
    /// The foot that lifts at this tick.
    pub lifted: Option<Side>,
    /// The foot that lands at this tick.
    pub landed: Option<Side>,
    /// Whether this tick made the plan of a cycle.
    pub planned: bool,
}

impl Events {
    /// The events from the support of the tick before to this tick's.
    ///
    /// ```
    /// use gait_types::{Events, Side, Support};
    /// let e = Events::between(Support::Left, Support::Right, false);
    /// assert_eq!((e.lifted, e.landed), (Some(Side::Left), Some(Side::Right)));
    /// assert_eq!(Events::between(Support::Double, Support::Double, true).lifted, None);
    /// ```
    pub const fn between(before: Support, now: Support, planned: bool) -> Events {
        let (l0, l1, r0, r1) = (before.left(), now.left(), before.right(), now.right());
        Events {
            lifted: one_of(l0 && !l1, r0 && !r1),
            landed: one_of(!l0 && l1, !r0 && r1),
            planned,
        }
    }
}

/// The left foot if `left`, else the right if `right`. (The feet never
/// lift or land together: one of the two always carries the robot.)
const fn one_of(left: bool, right: bool) -> Option<Side> {
    if left {
        Some(Side::Left)
    } else if right {
        Some(Side::Right)
    } else {
        None
    }
}

/// What a cycle does.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum CycleKind {
    /// A walking cycle.
    Walk,
    /// The last cycle before standing.
    Stop,
}

impl CycleKind {
    /// Lower-case name, as in `cycles.csv`.
    pub const fn name(self) -> &'static str {
        match self {
            CycleKind::Walk => "walk",
            CycleKind::Stop => "stop",
        }
    }
}

/// Why the walker refused a request. The walker's state is unchanged.
#[non_exhaustive]
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum WalkError {
    /// `start` while already moving (and no stop to cancel).
    AlreadyMoving,
    /// `start` after the stop cycle was planned: it cannot be undone.
    StopCommitted,
    /// `stop` while standing.
    NotMoving,
    /// `stop` while already stopping.
    AlreadyStopping,
    /// A command component is NaN or infinite (only a floating-point
    /// command can be).
    NotFinite(Axis),
    /// A standing position that is NaN or infinite.
    PositionNotFinite,
    /// A standing position farther than [`WalkError::STANDING_LIMIT`] metres
    /// from the origin along x or y.
    PositionOutOfRange,
    /// A measured state handed in when the next tick does not start a
    /// walking cycle: standing, in the start step, in the stop cycle, or
    /// between a cycle's first and last tick.
    NotAtCycleBoundary,
    /// A measured state with a NaN or infinite value.
    MeasurementNotFinite,
    /// A measured position farther than [`WalkError::STANDING_LIMIT`] from
    /// the origin, or a velocity faster than
    /// [`WalkError::MEASURED_SPEED_LIMIT`] along x or y.
    MeasurementOutOfRange,
}

impl WalkError {
    /// How far from the origin (m, along x and along y) a walker may be
    /// made to stand: its feet, up to 0.25 m to either side, stay well
    /// inside the Q16.16 range (32,768 m). A walk that goes on past the
    /// range saturates there, and its plans say so (`Limits::RANGE`).
    pub const STANDING_LIMIT: i32 = 32_000;

    /// The fastest measured COM velocity (m/s, along x and along y) the
    /// walker takes: eight times the fastest speed validation accepts
    /// (2 m/s) leaves room for any push a robot survives.
    pub const MEASURED_SPEED_LIMIT: i32 = 16;
}

impl core::fmt::Display for WalkError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            WalkError::AlreadyMoving => f.write_str("start refused: the robot is already walking"),
            WalkError::StopCommitted => f.write_str("start refused: the stop cycle is planned"),
            WalkError::NotMoving => f.write_str("stop refused: the robot is standing"),
            WalkError::AlreadyStopping => f.write_str("stop refused: already stopping"),
            WalkError::NotFinite(a) => write!(f, "command refused: {} is not finite", a.name()),
            WalkError::PositionNotFinite => {
                f.write_str("standing position refused: it is not finite")
            }
            WalkError::PositionOutOfRange => write!(
                f,
                "standing position refused: farther than {} m from the origin",
                WalkError::STANDING_LIMIT
            ),
            WalkError::NotAtCycleBoundary => {
                f.write_str("measured state refused: the next tick does not start a walking cycle")
            }
            WalkError::MeasurementNotFinite => {
                f.write_str("measured state refused: it is not finite")
            }
            WalkError::MeasurementOutOfRange => write!(
                f,
                "measured state refused: farther than {} m from the origin or faster than {} m/s",
                WalkError::STANDING_LIMIT,
                WalkError::MEASURED_SPEED_LIMIT
            ),
        }
    }
}

/// What a walker is running: the steady stance, the start step, or
/// cycles (walking ones, then the stop cycle).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Mode {
    /// Both feet down, COM at rest.
    Standing,
    /// The start step (sec. 2.5).
    Starting,
    /// Walking cycles, and the stop cycle.
    Cycling,
}

/// The walker's state machine, which both engines share: what it runs and
/// whether a stop was asked for, and how `start` and `stop` change that.
///
/// ```
/// use gait_types::{Activity, Mode, Phase, WalkError};
/// let mut a = Activity::STANDING;
/// assert_eq!(a.stop(), Err(WalkError::NotMoving));
/// assert_eq!(a.start(false), Ok(true));
/// assert_eq!(a.phase(), Phase::Starting);
/// a.stop().unwrap();
/// assert_eq!(a.start(true), Err(WalkError::StopCommitted));
/// assert_eq!(a.start(false), Ok(false));
/// a.begin_cycling();
/// assert_eq!((a.mode(), a.phase()), (Mode::Cycling, Phase::Walking));
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Activity {
    mode: Mode,
    stopping: bool,
}

impl Activity {
    /// Standing, no stop asked for.
    pub const STANDING: Activity = Activity {
        mode: Mode::Standing,
        stopping: false,
    };

    /// What the walker runs.
    pub const fn mode(self) -> Mode {
        self.mode
    }

    /// Whether a stop was asked for (what the planner is told).
    pub const fn stopping(self) -> bool {
        self.stopping
    }

    /// Whether a stop was asked for and is under way.
    pub const fn is_stopping(self) -> bool {
        self.stopping && !matches!(self.mode, Mode::Standing)
    }

    /// What the walker is doing.
    pub const fn phase(self) -> Phase {
        match (self.mode, self.stopping) {
            (Mode::Standing, _) => Phase::Standing,
            (_, true) => Phase::Stopping,
            (Mode::Starting, false) => Phase::Starting,
            (Mode::Cycling, false) => Phase::Walking,
        }
    }

    /// A start: from standing it begins the start step (`Ok(true)`: the
    /// walker starts its step count); while stopping it cancels the stop
    /// unless the stop cycle is committed (`stop_committed`), `Ok(false)`.
    /// Refused, changing nothing, while moving without a stop.
    pub fn start(&mut self, stop_committed: bool) -> Result<bool, WalkError> {
        match self.mode {
            Mode::Standing => {
                self.mode = Mode::Starting;
                Ok(true)
            }
            _ if !self.stopping => Err(WalkError::AlreadyMoving),
            _ if stop_committed => Err(WalkError::StopCommitted),
            _ => {
                self.stopping = false;
                Ok(false)
            }
        }
    }

    /// A stop: refused, changing nothing, while standing or stopping.
    pub fn stop(&mut self) -> Result<(), WalkError> {
        match (self.mode, self.stopping) {
            (Mode::Standing, _) => Err(WalkError::NotMoving),
            (_, true) => Err(WalkError::AlreadyStopping),
            _ => {
                self.stopping = true;
                Ok(())
            }
        }
    }

    /// The start step ended: cycles from now on.
    pub fn begin_cycling(&mut self) {
        self.mode = Mode::Cycling;
    }

    /// The stop cycle ended: standing, no stop pending.
    pub fn stand(&mut self) {
        *self = Activity::STANDING;
    }
}

//! The walker: start, command, stop, and a sample at every control tick,
//! as the reference engine's `walker`. A tick is table reads and products; a plan
//! runs at the first tick of each cycle.

use crate::command::Command;
use crate::count::read;
use crate::gait::Gait;
use crate::pendulum::{self, ComState};
use crate::plan::{plan_cycle, CycleStart, Plan, Pose};
use crate::swing::{self, Foot};
use crate::trig::Angle;
use crate::vec2::{Unit, Vec2};
use crate::{start, yaw, zmp};
use fixed::types::I16F16;
use gait_types::{Activity, Mode};
pub use gait_types::{Events, Phase, Side, Support, WalkError};
pub use spread::SpreadWalker;

mod spread;

/// Everything the robot needs at one control tick.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Sample {
    /// Ticks since the walker was made.
    pub tick: u32,
    /// What the walker is doing.
    pub phase: Phase,
    /// Which feet carry the robot.
    pub support: Support,
    /// COM position and velocity.
    pub com: ComState,
    /// COM yaw (2.3.15).
    pub yaw: Angle,
    /// ZMP of the model (1.3.4).
    pub zmp: Vec2,
    /// ZMP with the point-mass sqrt(g/H), without the omega factor.
    pub zmp_point_mass: Vec2,
    /// Left foot.
    pub left: Foot,
    /// Right foot.
    pub right: Foot,
    /// Which foot lifts or lands at this tick, and whether it planned.
    pub events: Events,
}

/// The output of one tick.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Tick {
    /// The sample at the tick.
    pub sample: Sample,
    /// The plan made at this tick, if one was.
    pub plan: Option<Plan>,
}

/// What the walker keeps of a plan: what its ticks and the next plan need.
/// The plan's mid state, waypoint and end velocity are not kept, and its
/// end state only once, for the cycle the next plan starts from
/// (`Walker::end`): this keeps the walker under 256 bytes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
struct Cycle {
    command: Command,
    start: ComState,
    yaw_start: Angle,
    turn: i32,
    left: Pose,
    right: Pose,
    final_left: Option<Pose>,
}

impl Cycle {
    fn of(p: &Plan) -> Cycle {
        Cycle {
            command: p.command,
            start: p.start,
            yaw_start: p.yaw_start,
            turn: p.turn,
            left: p.left,
            right: p.right,
            final_left: p.final_left,
        }
    }

    /// As [`Plan::successor`], for cycle number `cycle` from the cycle's
    /// end state `end`.
    fn successor(&self, cycle: u32, end: &ComState) -> CycleStart {
        CycleStart {
            cycle,
            state: *end,
            yaw: self.yaw_start.offset(self.turn),
            command: self.command,
            left: self.left,
            right: self.right,
            after_start: false,
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
struct Stance {
    left: Pose,
    right: Pose,
    com: Vec2,
}

/// The gait generator of one robot.
///
/// ```
/// use fixed::types::I16F16;
/// use gait_fixed::{Command, Config, Walker};
/// let gait = Config::drake().validate().unwrap();
/// let mut walker = Walker::new(&gait);
/// walker.command(Command::new(I16F16::lit("0.1"), I16F16::ZERO, I16F16::ZERO)).unwrap();
/// walker.start().unwrap();
/// for _ in 0..200 {
///     walker.tick();
/// }
/// assert!(walker.tick().sample.com.position.x > I16F16::lit("0.2"));
/// ```
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Walker<'g> {
    gait: &'g Gait,
    tick: u32,
    step: u16,
    activity: Activity,
    stance: Stance,
    /// The cycle being walked and the one planned to follow it, as
    /// `cycles[now]` and the other: a new cycle begins by flipping `now`,
    /// not by copying a 76-byte cycle in the tick that ends one.
    cycles: [Cycle; 2],
    now: bool,
    /// The number of the cycle being walked (`cycles[now]`); the next is
    /// one more.
    cycle: u32,
    /// Left of the right foot's heading while starting (set by
    /// [`Walker::start`]) and in a stop's backward start (set when the stop
    /// is planned), so that no tick needs a sine and cosine.
    across: Unit,
    /// The end state (2.3.3)-(2.3.4) of the last cycle planned: the next
    /// plan's start, or the stance a stop ends in. Kept from the plan
    /// rather than recomputed from the cycle (12 products) in the tick
    /// that ends a stop.
    end: ComState,
    previous_right: Pose,
    target: Command,
    /// The support at the last tick, for the events of the next.
    support: Support,
}

impl<'g> Walker<'g> {
    /// A walker standing at the origin, heading along +x.
    pub fn new(gait: &'g Gait) -> Self {
        Walker::placed(gait, Vec2::ZERO, Angle::ZERO)
    }

    /// A walker standing with its COM above `position`, heading `heading`.
    /// Refused when a coordinate is farther than
    /// [`WalkError::STANDING_LIMIT`] from the origin: the feet must fit in
    /// the Q16.16 range, with room to walk.
    pub fn standing_at(gait: &'g Gait, position: Vec2, heading: Angle) -> Result<Self, WalkError> {
        let limit = (WalkError::STANDING_LIMIT as u32) << 16;
        let beyond = |v: I16F16| v.unsigned_abs().to_bits() > limit;
        if beyond(position.x) || beyond(position.y) {
            return Err(WalkError::PositionOutOfRange);
        }
        Ok(Walker::placed(gait, position, heading))
    }

    /// Standing at a checked `position`.
    fn placed(gait: &'g Gait, position: Vec2, heading: Angle) -> Self {
        let left_of = Unit::of(heading).left();
        let across = Vec2::of_unit(left_of, gait.config.foot_separation / 2);
        let left = Pose {
            position: position + across,
            yaw: heading,
        };
        let right = Pose {
            position: position - across,
            yaw: heading,
        };
        let idle = Cycle {
            command: Command::ZERO,
            start: ComState::new(position, Vec2::ZERO),
            yaw_start: heading,
            turn: 0,
            left,
            right,
            final_left: None,
        };
        Walker {
            gait,
            tick: 0,
            step: 0,
            activity: Activity::STANDING,
            stance: Stance {
                left,
                right,
                com: position,
            },
            cycles: [idle, idle],
            now: false,
            cycle: 0,
            across: left_of,
            end: idle.start,
            previous_right: right,
            target: Command::ZERO,
            support: Support::Double,
        }
    }

    /// The cycle being walked.
    fn current(&self) -> &Cycle {
        &self.cycles[usize::from(self.now)]
    }

    /// The cycle being walked, to change.
    fn current_mut(&mut self) -> &mut Cycle {
        &mut self.cycles[usize::from(self.now)]
    }

    /// Whether the next tick starts a walking cycle (one that plans the
    /// next, not the start step's nor a stop's).
    fn at_walking_boundary(&self) -> bool {
        self.activity.mode() == Mode::Cycling
            && self.step == 0
            && self.current().final_left.is_none()
    }

    /// The cycle planned to follow it (planned at the current cycle's
    /// first tick; before that, an older one).
    fn next(&self) -> &Cycle {
        &self.cycles[usize::from(!self.now)]
    }

    /// The validated configuration.
    pub fn gait(&self) -> &'g Gait {
        self.gait
    }

    /// What the walker is doing.
    pub fn phase(&self) -> Phase {
        self.activity.phase()
    }

    /// The command the walker heads for (before limits).
    pub fn target(&self) -> Command {
        self.target
    }

    /// Ticks since the walker was made (wraps after 2^32 ticks).
    pub fn clock(&self) -> u32 {
        self.tick
    }

    /// Sets the command to head for (as the reference engine's `Walker::command`).
    /// Q16.16 commands are always finite, so this never fails; it returns a
    /// `Result` to keep the two engines' interfaces alike.
    pub fn command(&mut self, command: Command) -> Result<(), WalkError> {
        self.target = command;
        Ok(())
    }

    /// Starts walking from standing, or cancels a stop that is not yet
    /// committed to its stop cycle.
    pub fn start(&mut self) -> Result<(), WalkError> {
        let committed = self.stop_committed(self.next().final_left.is_some());
        self.start_committed(committed)
    }

    /// [`Walker::start`], the stop `committed` or not.
    fn start_committed(&mut self, committed: bool) -> Result<(), WalkError> {
        if self.activity.start(committed)? {
            self.step = 0;
            self.across = Unit::of(self.stance.right.yaw).left();
        }
        Ok(())
    }

    /// Asks for a stop.
    pub fn stop(&mut self) -> Result<(), WalkError> {
        self.activity.stop()
    }

    /// Whether the walk is committed to a stop cycle, when the cycle
    /// planned next is a stop or not (`next_is_stop`, read only once this
    /// cycle has planned it).
    fn stop_committed(&self, next_is_stop: bool) -> bool {
        let next_fresh = self.step > 0;
        match self.activity.mode() {
            Mode::Standing => false,
            Mode::Starting => next_fresh && next_is_stop,
            Mode::Cycling => self.current().final_left.is_some() || (next_fresh && next_is_stop),
        }
    }

    fn start_successor(&self) -> CycleStart {
        let heading = self.stance.right.yaw;
        let across = self.across;
        CycleStart {
            cycle: self.cycle.wrapping_add(1),
            state: ComState::new(
                self.stance.com,
                Vec2::of_unit(across, self.gait.lateral_speed),
            ),
            yaw: heading,
            command: Command::ZERO,
            left: self.stance.left,
            right: self.stance.right,
            after_start: true,
        }
    }

    /// What the next [`Walker::tick`] will plan from, if it plans: the
    /// planner's input, for tools that replay or check a plan.
    pub fn planning_input(&self) -> Option<CycleStart> {
        match self.activity.mode() {
            Mode::Starting if self.step == 0 => Some(self.start_successor()),
            Mode::Cycling if self.at_walking_boundary() => Some(
                self.current()
                    .successor(self.cycle.wrapping_add(1), &self.end),
            ),
            _ => None,
        }
    }

    /// Hands the walker a measured COM state (world frame, from an IMU or
    /// the joint encoders) at a cycle boundary: when the next tick starts a
    /// walking cycle (it plans, and is not the start step's or a stop's).
    /// That cycle's COM then follows the pendulum from the measured state
    /// over the stances already down, and the next plan starts from where
    /// that ends instead of from the model's prediction: the planner's
    /// rules still hold, or its plan says it is unwalkable
    /// (`Limits::UNWALKABLE`). Refused, changing nothing, anywhere else,
    /// or with a position farther than [`WalkError::STANDING_LIMIT`] from
    /// the origin or a velocity faster than
    /// [`WalkError::MEASURED_SPEED_LIMIT`].
    pub fn measured(&mut self, state: ComState) -> Result<(), WalkError> {
        if !self.at_walking_boundary() {
            return Err(WalkError::NotAtCycleBoundary);
        }
        let (place, speed) = (
            (WalkError::STANDING_LIMIT as u32) << 16,
            (WalkError::MEASURED_SPEED_LIMIT as u32) << 16,
        );
        let beyond = |v: I16F16, limit: u32| v.unsigned_abs().to_bits() > limit;
        let (p, v) = (state.position, state.velocity);
        if beyond(p.x, place) || beyond(p.y, place) || beyond(v.x, speed) || beyond(v.y, speed) {
            return Err(WalkError::MeasurementOutOfRange);
        }
        let n = 2 * self.gait.ticks_per_step;
        let cycle = self.current();
        let (left, right) = (cycle.left.position, cycle.right.position);
        self.end = pendulum::at(self.gait, n, &state, &left, &right);
        self.current_mut().start = state;
        Ok(())
    }

    /// Whether a stop was asked for and is under way.
    pub fn is_stopping(&self) -> bool {
        self.activity.is_stopping()
    }

    /// The sample at the clock, then one tick on.
    pub fn tick(&mut self) -> Tick {
        // Two arms, so that a tick that does not plan builds no plan to
        // move (a 132-byte Option<Plan>). The sample is built in the Tick
        // returned: bound to a local first, LLVM copies it out.
        match self.planning_input() {
            Some(from) => {
                let plan = self.plan_next(&from);
                let events = self.step_events(true);
                let tick = Tick {
                    sample: self.sample(events),
                    plan: Some(plan),
                };
                self.advance();
                tick
            }
            None => {
                let events = self.step_events(false);
                let tick = Tick {
                    sample: self.sample(events),
                    plan: None,
                };
                self.advance();
                tick
            }
        }
    }

    /// Plans the cycle after the current one and keeps it as the next.
    #[inline(never)]
    fn plan_next(&mut self, from: &CycleStart) -> Plan {
        let plan = plan_cycle(self.gait, from, self.target, self.activity.stopping());
        self.install(&plan);
        plan
    }

    /// Keeps `plan` as the cycle after the current one.
    fn install(&mut self, plan: &Plan) {
        let next = Cycle::of(plan);
        self.end = plan.end;
        if plan.final_left.is_some() {
            // A stop plan does not turn: the same heading as a start from
            // here would have, so a start still under way reads it alike.
            self.across = Unit::of(plan.right.yaw).left();
        }
        self.cycles[usize::from(!self.now)] = next;
    }

    fn advance(&mut self) {
        self.tick = self.tick.wrapping_add(1);
        if self.activity.mode() == Mode::Standing {
            return;
        }
        self.step += 1;
        if self.step < self.cycle_ticks() {
            return;
        }
        self.step = 0;
        match (self.activity.mode(), self.current().final_left) {
            (Mode::Starting, _) => {
                self.previous_right = self.stance.right;
                self.now = !self.now;
                self.cycle = self.cycle.wrapping_add(1);
                self.activity.begin_cycling();
            }
            (_, Some(left)) => {
                self.stance = Stance {
                    left,
                    right: self.current().right,
                    com: self.end.position,
                };
                self.activity.stand();
                self.target = Command::ZERO;
            }
            _ => {
                self.previous_right = self.current().right;
                self.now = !self.now;
                self.cycle = self.cycle.wrapping_add(1);
            }
        }
    }

    /// Ticks in the cycle being walked: a stop cycle's second half is the
    /// backward start, a whole cycle long.
    fn cycle_ticks(&self) -> u16 {
        let n = self.gait.ticks_per_step;
        match (self.activity.mode(), self.current().final_left) {
            (Mode::Cycling, Some(_)) => 3 * n,
            _ => 2 * n,
        }
    }

    /// Which feet carry the robot at the clock: the one place the samples
    /// take their support from (through `self.support`, set from it before
    /// each sample is built). Standing, both; starting, both until the
    /// left foot lifts; walking, the left stance for the first half and
    /// the right for the second; a stop's backward start, the right until
    /// the left foot lands (a quarter cycle), then both.
    fn support_now(&self) -> Support {
        let n = self.gait.ticks_per_step;
        match self.activity.mode() {
            Mode::Standing => Support::Double,
            Mode::Starting if self.step >= self.gait.start_lift => Support::Right,
            Mode::Starting => Support::Double,
            Mode::Cycling => {
                let stopping = self.current().final_left.is_some() && self.step >= n;
                if stopping && 2 * (self.step - n) >= n {
                    Support::Double
                } else if stopping || self.step >= n {
                    Support::Right
                } else {
                    Support::Left
                }
            }
        }
    }

    /// This tick's events (the support's change since the tick before,
    /// and whether it `planned`), keeping its support for the next. Made
    /// before the sample, which is built in place with them: changing a
    /// built sample costs a copy of it on every chip.
    fn step_events(&mut self, planned: bool) -> Events {
        let now = self.support_now();
        let events = Events::between(self.support, now, planned);
        self.support = now;
        events
    }

    /// The sample at the clock, with this tick's `events`.
    fn sample(&self, events: Events) -> Sample {
        match self.activity.mode() {
            Mode::Standing => self.standing_sample(events),
            Mode::Starting => self.start_sample(events),
            Mode::Cycling => self.cycle_sample(events),
        }
    }

    fn standing_sample(&self, events: Events) -> Sample {
        let s = &self.stance;
        Sample {
            tick: self.tick,
            events,
            phase: self.phase(),
            support: self.support,
            com: ComState::new(s.com, Vec2::ZERO),
            yaw: s.right.yaw,
            zmp: s.com,
            zmp_point_mass: s.com,
            left: Foot::ground(&s.left),
            right: Foot::ground(&s.right),
        }
    }

    fn start_sample(&self, events: Events) -> Sample {
        let g = self.gait;
        let lat = start::lateral(g, self.step);
        let across = self.across;
        let com = self.stance.com;
        let mut sample = self.standing_sample(events);
        sample.com = ComState::new(
            com + Vec2::of_unit(across, lat.offset),
            Vec2::of_unit(across, lat.velocity),
        );
        sample.zmp = com + Vec2::of_unit(across, lat.zmp);
        sample.zmp_point_mass = com + Vec2::of_unit(across, lat.zmp_point_mass);
        if let Some((b, z)) = start::left_swing(g, self.step) {
            sample.left = swing::foot(&self.stance.left, &self.next().left, b, z);
        }
        sample.support = self.support;
        sample
    }

    /// The backward start at its tick `i` (0..2n), as the reference
    /// engine's: the start tables read from their end, velocities negated,
    /// about the COM's rest point (`Walker::end`), across the right
    /// stance; the left foot swings to `last` over the first quarter cycle
    /// (swing table index 2i) and then stands.
    fn stop_sample(&self, i: u16, last: &Pose, events: Events) -> Sample {
        let g = self.gait;
        let n = g.ticks_per_step;
        let p = self.current();
        let lat = start::lateral(g, 2 * n - i);
        let across = self.across;
        let middle = self.end.position;
        let k = 2 * i;
        let left = if k < n {
            let k = usize::from(k);
            let (b, z) = (
                read(&g.tables.blend, k),
                start::swing_height(read(&g.tables.height, k)),
            );
            swing::foot(&p.left, last, b, z)
        } else {
            Foot::ground(last)
        };
        let support = self.support;
        Sample {
            tick: self.tick,
            events,
            phase: self.phase(),
            support,
            com: ComState::new(
                middle + Vec2::of_unit(across, lat.offset),
                Vec2::of_unit(across, lat.velocity.saturating_neg()),
            ),
            yaw: p.right.yaw,
            zmp: middle + Vec2::of_unit(across, lat.zmp),
            zmp_point_mass: middle + Vec2::of_unit(across, lat.zmp_point_mass),
            left,
            right: Foot::ground(&p.right),
        }
    }

    fn cycle_sample(&self, events: Events) -> Sample {
        let g = self.gait;
        let n = g.ticks_per_step;
        let p = self.current();
        if let (Some(last), true) = (&p.final_left, self.step >= n) {
            return self.stop_sample(self.step - n, last, events);
        }
        let first_half = self.step < n;
        let i = usize::from(if first_half { self.step } else { self.step - n });
        let (b, z) = (read(&g.tables.blend, i), read(&g.tables.height, i));
        let com = pendulum::at(g, self.step, &p.start, &p.left.position, &p.right.position);
        let stance = if first_half { &p.left } else { &p.right };
        // Built in place, field by field: on AVR, moving whole feet and
        // poses through temporaries cost a memcpy call each.
        let support = self.support;
        let mut s = Sample {
            tick: self.tick,
            events,
            phase: self.phase(),
            support,
            com,
            yaw: yaw::com(p.yaw_start, p.turn, self.step, g.tick_fraction),
            zmp: stance.position,
            zmp_point_mass: zmp::point_mass(g, com.position, stance.position),
            left: Foot::ground(&p.left),
            right: Foot::ground(&p.right),
        };
        if first_half {
            s.right = swing::foot(&self.previous_right, &p.right, b, z);
        } else {
            s.left = swing::foot(&p.left, &self.next().left, b, z);
        }
        s
    }
}

// The walker's state fits 256 bytes on every target, for a chip with a few
// KB of RAM (`cargo xcheck report --targets` gives its size on each chip).
const _: () = assert!(core::mem::size_of::<Walker<'static>>() <= 256);

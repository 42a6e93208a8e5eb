//! The walker: start, command, stop, and a sample at every control tick.
//!
//! Between ticks nothing runs. [`Walker::tick`] returns the sample at the
//! walker's clock, then advances the clock by one tick; at the first tick of
//! the start step and of every walking cycle it also plans the next cycle.

use crate::command::Command;
use crate::config::on_grid;
use crate::gait::Gait;
use crate::pendulum::{propagate, ComState};
use crate::plan::{plan_cycle, CycleStart, Plan, Pose};
use crate::real::Real;
use crate::swing::{self, Foot};
use crate::vec2::Vec2;
use crate::yaw;
use gait_types::{Activity, Mode};
pub use gait_types::{Events, Phase, Side, Support, WalkError};

/// Everything the robot needs at one control tick.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sample {
    /// Ticks since the walker was made.
    pub tick: u32,
    /// What the walker is doing.
    pub phase: Phase,
    /// Which feet carry the robot.
    pub support: Support,
    /// COM position and velocity.
    pub com: ComState,
    /// COM yaw (2.3.15), wrapped (rad).
    pub yaw: Real,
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
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tick {
    /// The sample at the tick.
    pub sample: Sample,
    /// The plan made at this tick, if one was.
    pub plan: Option<Plan>,
}

/// Both feet down, COM at rest midway.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Stance {
    left: Pose,
    right: Pose,
    com: Vec2,
}

/// The gait generator of one robot.
///
/// ```
/// use gait_f64::{Command, Config, Walker};
/// let gait = Config::drake().validate().unwrap();
/// let mut walker = Walker::new(&gait);
/// walker.command(Command::new(0.1, 0.0, 0.0)).unwrap();
/// walker.start().unwrap();
/// for _ in 0..200 {
///     walker.tick();
/// }
/// assert!(walker.tick().sample.com.position.x > 0.2);
/// ```
#[derive(Clone, Debug)]
pub struct Walker<'g> {
    gait: &'g Gait,
    tick: u32,
    step: u16,
    activity: Activity,
    stance: Stance,
    current: Plan,
    next: Plan,
    previous_right: Pose,
    target: Command,
    /// The support at the last tick, for the events of the next.
    support: Support,
}

impl<'g> Walker<'g> {
    /// A walker standing at the origin, heading along +x.
    pub fn new(gait: &'g Gait) -> Self {
        Walker::placed(gait, Vec2::ZERO, 0.0)
    }

    /// A walker standing with its COM above `position` (rounded to the
    /// Q16.16 grid, as the fixed engine holds it), heading `heading`.
    /// Refused when a coordinate or the heading is not finite, or a
    /// coordinate is farther than [`WalkError::STANDING_LIMIT`] from the
    /// origin.
    pub fn standing_at(gait: &'g Gait, position: Vec2, heading: Real) -> Result<Self, WalkError> {
        if !(position.x.is_finite() && position.y.is_finite() && heading.is_finite()) {
            return Err(WalkError::PositionNotFinite);
        }
        let limit = WalkError::STANDING_LIMIT as Real;
        if position.x.abs() > limit || position.y.abs() > limit {
            return Err(WalkError::PositionOutOfRange);
        }
        let position = Vec2::new(on_grid(position.x), on_grid(position.y));
        Ok(Walker::placed(gait, position, heading))
    }

    /// Standing at a checked `position`.
    fn placed(gait: &'g Gait, position: Vec2, heading: Real) -> Self {
        let heading = yaw::wrap(heading);
        let across = Vec2::left_of(heading) * (gait.config().foot_separation / 2.0);
        let left = Pose {
            position: position + across,
            yaw: heading,
        };
        let right = Pose {
            position: position - across,
            yaw: heading,
        };
        let idle = Plan {
            cycle: 0,
            command: Command::ZERO,
            start: ComState::new(position, Vec2::ZERO),
            yaw_start: heading,
            turn: 0.0,
            waypoint: position,
            end_velocity: Vec2::ZERO,
            left,
            right,
            mid: ComState::new(position, Vec2::ZERO),
            end: ComState::new(position, Vec2::ZERO),
            final_left: None,
            unclamped_gaps: [0.0; 2],
            limits: crate::Limits::NONE,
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
            current: idle,
            next: idle,
            previous_right: right,
            target: Command::ZERO,
            support: Support::Double,
        }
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

    /// Sets the command to head for. Limits apply when it is planned, one
    /// cycle ahead. While stopping it is kept but not used; a stop that
    /// completes resets it to zero.
    pub fn command(&mut self, command: Command) -> Result<(), WalkError> {
        if let Some(axis) = command.non_finite() {
            return Err(WalkError::NotFinite(axis));
        }
        self.target = command.on_grid();
        Ok(())
    }

    /// Starts walking from standing, or cancels a stop that is not yet
    /// committed to its stop cycle.
    pub fn start(&mut self) -> Result<(), WalkError> {
        let committed = self.stop_committed();
        if self.activity.start(committed)? {
            self.step = 0;
        }
        Ok(())
    }

    /// Asks for a stop: the command ramps to zero, then a stop cycle brings
    /// the COM to rest and both feet down.
    pub fn stop(&mut self) -> Result<(), WalkError> {
        self.activity.stop()
    }

    /// Whether the stop cycle is under way or planned.
    fn stop_committed(&self) -> bool {
        let next_fresh = self.step > 0;
        match self.activity.mode() {
            Mode::Standing => false,
            Mode::Starting => next_fresh && self.next.final_left.is_some(),
            Mode::Cycling => {
                self.current.final_left.is_some() || (next_fresh && self.next.final_left.is_some())
            }
        }
    }

    /// The state the first cycle starts from: midway, with the steady
    /// lateral speed towards the left foot. Cycles are numbered on from the
    /// last walk.
    fn start_successor(&self) -> CycleStart {
        let heading = self.stance.right.yaw;
        let speed = self.gait.start().end_speed();
        CycleStart {
            cycle: self.current.cycle.wrapping_add(1),
            state: ComState::new(self.stance.com, Vec2::left_of(heading) * speed),
            yaw: heading,
            command: Command::ZERO,
            left: self.stance.left,
            right: self.stance.right,
            after_start: true,
        }
    }

    /// Whether the next tick starts a walking cycle (one that plans the
    /// next, not the start step's nor a stop's).
    fn at_walking_boundary(&self) -> bool {
        self.activity.mode() == Mode::Cycling && self.step == 0 && self.current.final_left.is_none()
    }

    /// What the next [`Walker::tick`] will plan from, if it plans: the
    /// planner's input, for tools that replay or check a plan.
    pub fn planning_input(&self) -> Option<CycleStart> {
        match self.activity.mode() {
            Mode::Starting if self.step == 0 => Some(self.start_successor()),
            Mode::Cycling if self.at_walking_boundary() => Some(self.current.successor()),
            _ => None,
        }
    }

    /// Hands the walker a measured COM state (world frame, from an IMU or
    /// the joint encoders) at a cycle boundary: when the next tick starts a
    /// walking cycle (it plans, and is not the start step's or a stop's).
    /// That cycle's COM then follows the pendulum from the measured state
    /// (rounded to the Q16.16 grid, as the fixed engine holds it) over the
    /// stances already down, and the next plan starts from where that
    /// ends instead of from the model's prediction: the planner's rules
    /// still hold, or its plan says it is unwalkable (`Limits::UNWALKABLE`).
    /// Refused, changing nothing, anywhere else, with a value that is not
    /// finite, or with a position farther than
    /// [`WalkError::STANDING_LIMIT`] from the origin or a velocity faster
    /// than [`WalkError::MEASURED_SPEED_LIMIT`].
    pub fn measured(&mut self, state: ComState) -> Result<(), WalkError> {
        if !self.at_walking_boundary() {
            return Err(WalkError::NotAtCycleBoundary);
        }
        let (p, v) = (state.position, state.velocity);
        let values = [p.x, p.y, v.x, v.y];
        if !values.iter().all(|x| x.is_finite()) {
            return Err(WalkError::MeasurementNotFinite);
        }
        let (place, speed) = (
            WalkError::STANDING_LIMIT as Real,
            WalkError::MEASURED_SPEED_LIMIT as Real,
        );
        if p.x.abs() > place || p.y.abs() > place || v.x.abs() > speed || v.y.abs() > speed {
            return Err(WalkError::MeasurementOutOfRange);
        }
        let grid = |u: Vec2| Vec2::new(on_grid(u.x), on_grid(u.y));
        let start = ComState::new(grid(p), grid(v));
        let g = self.gait;
        let (w, ch, sh) = (g.omega(), g.cosh(), g.sinh());
        let c = &mut self.current;
        c.start = start;
        c.mid = crate::pendulum::propagate_with(start, c.left.position, w, ch, sh);
        c.end = crate::pendulum::propagate_with(c.mid, c.right.position, w, ch, sh);
        Ok(())
    }

    /// Whether a stop was asked for and is under way.
    pub fn is_stopping(&self) -> bool {
        self.activity.is_stopping()
    }

    /// The sample at the clock, then one tick on.
    pub fn tick(&mut self) -> Tick {
        let from = self.planning_input();
        let plan = from.map(|from| {
            self.next = plan_cycle(self.gait, &from, self.target, self.activity.stopping());
            self.next
        });
        let events = self.step_events(plan.is_some());
        let sample = self.sample(events);
        self.advance();
        Tick { sample, plan }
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
        match (self.activity.mode(), self.current.final_left) {
            (Mode::Starting, _) => {
                self.previous_right = self.stance.right;
                self.current = self.next;
                self.activity.begin_cycling();
            }
            (_, Some(left)) => {
                self.stance = Stance {
                    left,
                    right: self.current.right,
                    com: self.current.end.position,
                };
                self.activity.stand();
                self.target = Command::ZERO;
            }
            _ => {
                self.previous_right = self.current.right;
                self.current = self.next;
            }
        }
    }

    /// Ticks in the cycle being walked: a stop cycle's second half is the
    /// backward start, a whole cycle long.
    fn cycle_ticks(&self) -> u16 {
        let n = self.gait.ticks_per_step();
        match (self.activity.mode(), self.current.final_left) {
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
        let g = self.gait;
        let n = g.ticks_per_step();
        match self.activity.mode() {
            Mode::Standing => Support::Double,
            Mode::Starting => match g.start().swing_phase(self.step, n) {
                Some(_) => Support::Right,
                None => Support::Double,
            },
            Mode::Cycling => {
                let stopping = self.current.final_left.is_some() && self.step >= n;
                if stopping && g.start().stop_swing_phase(self.step - n, n).is_none() {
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
    /// and whether it `planned`), keeping its support for the next.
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
        let foot = Foot::ground;
        Sample {
            tick: self.tick,
            events,
            phase: self.phase(),
            support: self.support,
            com: ComState::new(s.com, Vec2::ZERO),
            yaw: s.right.yaw,
            zmp: s.com,
            zmp_point_mass: s.com,
            left: foot(&s.left),
            right: foot(&s.right),
        }
    }

    fn start_sample(&self, events: Events) -> Sample {
        let g = self.gait;
        let t = Real::from(self.step) * g.tick();
        let (y, v, acc) = g.start().lateral(t);
        let across = Vec2::left_of(self.stance.right.yaw);
        let com = ComState::new(self.stance.com + across * y, across * v);
        let accel = across * acc;
        let mut sample = self.standing_sample(events);
        sample.phase = self.phase();
        sample.com = com;
        sample.zmp = crate::zmp::zmp(com.position, accel, g.omega());
        sample.zmp_point_mass = crate::zmp::zmp(com.position, accel, g.omega_point_mass());
        if let Some(s) = g.start().swing_phase(self.step, g.ticks_per_step()) {
            sample.left = swing::foot(
                &self.stance.left,
                &self.next.left,
                s,
                crate::start::swing_height(g.config().step_height),
            );
        }
        sample.support = self.support;
        sample
    }

    /// The backward start at its tick `i` (0..2n): the start curve read
    /// from its end, velocities negated, about the midpoint of the right
    /// stance and the final left foot; the left foot swings to the final
    /// foot over the first quarter cycle and then stands.
    fn stop_sample(&self, i: u16, final_left: &Pose, events: Events) -> Sample {
        let g = self.gait;
        let p = &self.current;
        let t = g.config().cycle_time - Real::from(i) * g.tick();
        let (y, v, acc) = g.start().lateral(t);
        let across = Vec2::left_of(p.right.yaw);
        let middle = p.end.position;
        let com = ComState::new(middle + across * y, across * -v);
        let accel = across * acc;
        let left = match g.start().stop_swing_phase(i, g.ticks_per_step()) {
            Some(s) => swing::foot(
                &p.left,
                final_left,
                s,
                crate::start::swing_height(g.config().step_height),
            ),
            None => Foot::ground(final_left),
        };
        let support = self.support;
        Sample {
            tick: self.tick,
            events,
            phase: self.phase(),
            support,
            com,
            yaw: p.right.yaw,
            zmp: crate::zmp::zmp(com.position, accel, g.omega()),
            zmp_point_mass: crate::zmp::zmp(com.position, accel, g.omega_point_mass()),
            left,
            right: Foot::ground(&p.right),
        }
    }

    fn cycle_sample(&self, events: Events) -> Sample {
        let g = self.gait;
        let n = g.ticks_per_step();
        let p = &self.current;
        if let (Some(last), true) = (&p.final_left, self.step >= n) {
            return self.stop_sample(self.step - n, last, events);
        }
        let first_half = self.step < n;
        let i = if first_half { self.step } else { self.step - n };
        let s = Real::from(i) / Real::from(n);
        let t = Real::from(i) * g.tick();
        let h = g.config().step_height;
        let (stance, base, left, right) = if first_half {
            let swing = swing::foot(&self.previous_right, &p.right, s, h);
            (p.left, p.start, Foot::ground(&p.left), swing)
        } else {
            let swing = swing::foot(&p.left, &self.next.left, s, h);
            (p.right, p.mid, swing, Foot::ground(&p.right))
        };
        let support = self.support;
        let com = propagate(base, stance.position, g.omega(), t);
        let fraction = Real::from(self.step) / Real::from(g.ticks_per_cycle());
        Sample {
            tick: self.tick,
            events,
            phase: self.phase(),
            support,
            com,
            yaw: yaw::com(p.yaw_start, p.turn, fraction),
            zmp: stance.position,
            zmp_point_mass: crate::zmp::point_mass(g, com.position, stance.position),
            left,
            right,
        }
    }
}

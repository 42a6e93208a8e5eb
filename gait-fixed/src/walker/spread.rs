//! A walker whose plans are made over several ticks: the same samples and
//! the same plans as [`Walker`]'s, bit for bit, with no tick carrying a
//! whole plan's walkability margins.
//!
//! A plan is begun at its cycle's first tick, as [`Walker::tick`] makes it,
//! from the same input (the command and the stop asked for then), and
//! first read n ticks later, where the left foot lifts towards its left
//! stance (the start step's lifts later still, at 3n/2). Each tick makes
//! [`SpreadWalker::margins_per_tick`] of its margins ([`Planning::step`]),
//! enough that the largest plan ([`MAX_MARGINS`]) is made within those n
//! ticks; the n-th would make whatever is left, so a sample never reads a
//! plan not yet made. [`SpreadWalker::start`], whose answer depends on
//! whether the plan is a stop, reads that from the plan in progress.

use super::{Tick, Walker};
use crate::gait::Gait;
use crate::planning::{Planning, MAX_MARGINS};
use crate::trig::Angle;
use crate::vec2::Vec2;
use crate::{ComState, Command, WalkError};

/// The walker of [`Walker`] with each plan spread over the ticks before it
/// is needed. Larger than a [`Walker`] by the plan in progress (the
/// candidate in hand with its margins, the margins it is compared with,
/// the held plan: `cargo xcheck report --targets` gives its size on each
/// chip, `spread_walker_bytes`); read-only calls reach the walker through
/// `Deref`.
///
/// ```
/// use fixed::types::I16F16;
/// use gait_fixed::{Command, Config, SpreadWalker, Walker};
/// let gait = Config::drake().validate().unwrap();
/// let (mut at_once, mut spread) = (Walker::new(&gait), SpreadWalker::new(&gait));
/// let forward = Command::new(I16F16::lit("0.2"), I16F16::ZERO, I16F16::ZERO);
/// at_once.command(forward).unwrap();
/// spread.command(forward).unwrap();
/// at_once.start().unwrap();
/// spread.start().unwrap();
/// let (mut made, mut arrived) = (Vec::new(), Vec::new());
/// for _ in 0..100 {
///     let (a, b) = (at_once.tick(), spread.tick());
///     assert_eq!(a.sample, b.sample);
///     made.extend(a.plan);
///     arrived.extend(b.plan);
/// }
/// assert_eq!(made, arrived);
/// ```
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SpreadWalker<'g> {
    walker: Walker<'g>,
    /// The plan in progress, from its cycle's first tick until a tick
    /// hands it out (`in_progress`), made in place: on a chip a planning
    /// built and moved in would be a copy of it on the stack.
    planning: Planning,
    in_progress: bool,
    margins_per_tick: u16,
}

impl<'g> SpreadWalker<'g> {
    /// A walker standing at the origin, heading along +x.
    pub fn new(gait: &'g Gait) -> Self {
        SpreadWalker::from(Walker::new(gait))
    }

    /// As [`Walker::standing_at`].
    pub fn standing_at(gait: &'g Gait, position: Vec2, heading: Angle) -> Result<Self, WalkError> {
        Walker::standing_at(gait, position, heading).map(SpreadWalker::from)
    }

    /// The margins each tick makes of a plan in progress: the most a plan
    /// makes over the ticks per step, rounded up.
    pub fn margins_per_tick(&self) -> u16 {
        self.margins_per_tick
    }

    /// As [`Walker::command`].
    pub fn command(&mut self, command: Command) -> Result<(), WalkError> {
        self.walker.command(command)
    }

    /// As [`Walker::start`]: a stop planned at this cycle's first tick
    /// may no longer be cancelled, and whether the plan in progress is a
    /// stop is known from its first step, which that tick makes
    /// ([`Planning::is_stop`]).
    pub fn start(&mut self) -> Result<(), WalkError> {
        let w = &mut self.walker;
        let next_is_stop = match (self.in_progress, self.planning.is_stop()) {
            (false, _) => w.next().final_left.is_some(),
            (true, Some(stop)) => stop,
            // Not reached: every tick makes at least one margins. Made
            // whole, the plan is the one the ticks would have made.
            (true, None) => {
                let plan = loop {
                    if let Some(plan) = self.planning.step(w.gait) {
                        break plan;
                    }
                };
                w.install(&plan);
                plan.final_left.is_some()
            }
        };
        let committed = w.stop_committed(next_is_stop);
        w.start_committed(committed)
    }

    /// As [`Walker::stop`].
    pub fn stop(&mut self) -> Result<(), WalkError> {
        self.walker.stop()
    }

    /// As [`Walker::measured`] (at a cycle boundary, where no plan is in
    /// progress).
    pub fn measured(&mut self, state: ComState) -> Result<(), WalkError> {
        self.walker.measured(state)
    }

    /// The sample at the clock, then one tick on: the same sample as
    /// [`Walker::tick`]'s (its `events.planned` too, at the cycle's first
    /// tick, where the plan is begun); the plan comes out in the `Tick`
    /// that finishes it, before the n-th of its cycle.
    pub fn tick(&mut self) -> Tick {
        let w = &mut self.walker;
        let planned = match w.planning_input() {
            Some(from) => {
                let (target, stopping) = (w.target, w.activity.stopping());
                self.planning.restart(w.gait, &from, target, stopping);
                self.in_progress = true;
                true
            }
            None => false,
        };
        let mut plan = None;
        if self.in_progress {
            // From the n-th tick of its cycle the samples read the plan.
            let due = w.step >= w.gait.ticks_per_step;
            let mut budget = self.margins_per_tick;
            loop {
                if let Some(done) = self.planning.step(w.gait) {
                    w.install(&done);
                    plan = Some(done);
                    self.in_progress = false;
                    break;
                }
                budget = budget.saturating_sub(1);
                if budget == 0 && !due {
                    break;
                }
            }
        }
        let events = w.step_events(planned);
        let tick = Tick {
            sample: w.sample(events),
            plan,
        };
        w.advance();
        tick
    }
}

impl<'g> From<Walker<'g>> for SpreadWalker<'g> {
    /// The walker, its plans spread from its next cycle on: a [`Walker`]
    /// between ticks has no plan in progress. A call: inlined, the
    /// planning it begins and moves would be copies in the caller's
    /// frame, which holds the walker while it ticks (on the ATmega2560
    /// they took the stack into the statics).
    #[inline(never)]
    fn from(walker: Walker<'g>) -> Self {
        let gait = walker.gait;
        let n = gait.ticks_per_step.max(1);
        // Room for the plans to come, begun from the walker's current
        // cycle and not in progress: never stepped, never handed out.
        let from = walker.current().successor(walker.cycle, &walker.end);
        SpreadWalker {
            planning: Planning::new(gait, &from, Command::ZERO, false),
            in_progress: false,
            margins_per_tick: MAX_MARGINS.div_ceil(n),
            walker,
        }
    }
}

impl<'g> core::ops::Deref for SpreadWalker<'g> {
    type Target = Walker<'g>;

    fn deref(&self) -> &Walker<'g> {
        &self.walker
    }
}

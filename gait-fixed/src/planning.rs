//! The planner of one cycle as steps: the reference engine's `plan_cycle`
//! (its docs give the rules), one walkability margins at a time, so that
//! a firmware can spread a plan over the ticks before its swing needs it
//! ([`crate::SpreadWalker`]). [`crate::plan::plan_cycle`] runs
//! the steps to the end in one call: both ways make the same plan, bit
//! for bit, because they are the same code.
//!
//! A command is tried as a candidate: its plan, then the margins of the
//! plan, of the next cycle keeping the command and of the one after (a
//! [`Pair`], made one margins a step). The candidates, in
//! order: the command kept, when it is the previous one (its own margins
//! only); the command wanted; for a stop that cannot be taken, stepping in
//! place; the command held; the change scaled back, twice at most; the
//! change kept to its slowing axes. A plan ends the search as soon as it
//! may be taken, so a plan is at most [`MAX_MARGINS`] margins (the kept
//! command's check and the stop's retry never both happen: a stop is
//! never the previous command kept).
//!
//! Method and error: those of [`crate::walkability`] and [`crate::plan`];
//! the steps add no arithmetic.

use crate::command::Command;
use crate::gait::Gait;
use crate::limits::{self, Limits};
use crate::plan::{plan_command, CycleStart, Plan};
use crate::walkability::{self, Margins, Pair};

/// The most walkability margins one plan makes, one a [`Planning::step`]:
/// the wanted command's three, the stop's retry's three, the held
/// command's three, two scaled changes' and a slower one's three each.
pub const MAX_MARGINS: u16 = 18;

/// A candidate: its plan and the margins of its [`Pair`] as far as they
/// are made.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct PairWork {
    plan: Plan,
    pair: Pair,
    /// The start of the cycle whose margins come next (after the plan's
    /// own: its successor, then the successor of that cycle kept).
    then: CycleStart,
    /// How many of the pair's margins are made, 0 to 3.
    made: u8,
    /// Whether the plan's own margins are all that is wanted.
    only_now: bool,
}

/// Sets every margin of `pair` to none, one [`Margins::NONE`] at a time:
/// on AVR a constant pair would be 396 B more of SRAM (constants are
/// copied there), where the three copies read the one `Margins::NONE`
/// the margins start from.
#[inline(never)]
fn clear(pair: &mut Pair) {
    pair.now = Margins::NONE;
    pair.next = Margins::NONE;
    pair.steady = Margins::NONE;
}

/// A pair of no margins, made by [`clear`].
fn none() -> Pair {
    let mut pair = Pair {
        now: Margins::NONE,
        next: Margins::NONE,
        steady: Margins::NONE,
    };
    clear(&mut pair);
    pair
}

impl PairWork {
    fn new(plan: Plan, from: &CycleStart, only_now: bool) -> PairWork {
        PairWork {
            plan,
            pair: none(),
            then: *from,
            made: 0,
            only_now,
        }
    }

    /// Begins the candidate `tried` in place: on the ATmega2560 a work
    /// built and moved here is a copy on a stack shared with the statics
    /// in 8 KB.
    fn restart(&mut self, gait: &Gait, from: &CycleStart, tried: Tried, only_now: bool) {
        self.plan = tried.plan(gait, from);
        clear(&mut self.pair);
        self.then = *from;
        self.made = 0;
        self.only_now = only_now;
    }
    /// Whether every margin wanted is made: the plan's own; the two
    /// cycles after it too unless it is a stop or its own do not keep (as
    /// the reference engine's `walkability::pair`, whose margins of those
    /// read as none).
    fn done(&self) -> bool {
        match self.made {
            0 => false,
            1 => self.only_now || self.plan.final_left.is_some() || !self.pair.now.keeps(),
            2 => false,
            _ => true,
        }
    }

    /// Makes the next margins of the pair, planned from `from`.
    fn step(&mut self, gait: &Gait, from: &CycleStart) {
        let keep = |start: &CycleStart| {
            plan_command(gait, start, self.plan.command, false, false, Limits::NONE)
        };
        match self.made {
            0 => {
                self.pair.now = walkability::margins(gait, from, &self.plan);
                self.then = self.plan.successor();
            }
            1 => {
                let kept = keep(&self.then);
                self.pair.next = walkability::margins(gait, &self.then, &kept);
                self.then = kept.successor();
            }
            _ => {
                let kept = keep(&self.then);
                self.pair.steady = walkability::margins(gait, &self.then, &kept);
            }
        }
        self.made += 1;
    }
}

/// The margins of `plan`, planned from `from`, and of the two cycles after
/// it keeping its command; only the plan's own when it is not walkable or
/// a stop (the reference engine's `walkability::pair`).
pub fn pair(gait: &Gait, from: &CycleStart, plan: &Plan) -> Pair {
    let mut work = PairWork::new(*plan, from, false);
    while !work.done() {
        work.step(gait, from);
    }
    work.pair
}

/// Which candidate the work in hand is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Stage {
    /// The previous command, kept: its plan's own margins.
    Kept,
    /// The command wanted.
    Wanted,
    /// Stepping in place, after a stop that could not be taken.
    InPlace,
    /// The command held.
    Held,
    /// A change `command` tried, `scaled` back already or not; `by_held`
    /// when it may be scaled back by the held command's margins.
    Taken {
        command: Command,
        by_held: bool,
        scaled: bool,
    },
    /// The plan is made (in `work.plan`).
    Done,
}

/// One cycle's plan being made: [`Planning::new`] at the cycle's first
/// tick, then [`Planning::step`] until it gives the plan.
///
/// ```
/// use gait_fixed::{plan_cycle, Command, Config, Planning, Walker};
/// use fixed::types::I16F16;
/// let gait = Config::drake().validate().unwrap();
/// let mut walker = Walker::new(&gait);
/// walker.start().unwrap();
/// let from = walker.planning_input().unwrap();
/// let fast = Command::new(I16F16::lit("0.3"), I16F16::ZERO, I16F16::ZERO);
/// let mut planning = Planning::new(&gait, &from, fast, false);
/// let mut steps = 1;
/// let plan = loop {
///     match planning.step(&gait) {
///         Some(plan) => break plan,
///         None => steps += 1,
///     }
/// };
/// assert!(steps <= gait_fixed::planning::MAX_MARGINS);
/// assert_eq!(plan, plan_cycle(&gait, &from, fast, false));
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Planning {
    from: CycleStart,
    /// The command within its limits, and whether it is a stop.
    command: Command,
    stop: bool,
    /// The limits that acted so far.
    acted: Limits,
    stage: Stage,
    /// The candidate in hand.
    work: PairWork,
    /// What is kept of the wanted command's candidate once its margins
    /// are made.
    wanted: Wanted,
    /// The margins the search compares with the work's: the wanted
    /// command's until the held command's are made, then the held
    /// command's (the wanted one's are not read after that). One pair,
    /// not two: on the ATmega2560 the planner's stack shares 8 KB with
    /// the statics.
    other: Pair,
    /// The held command's plan, once made.
    held: Plan,
}

/// What the search reads of the wanted command's candidate after it: its
/// command and what its plan needs to be planned again, clamped, as the
/// closest.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Wanted {
    command: Command,
    stop: bool,
    limits: Limits,
}

/// What a candidate's plan is made of ([`plan_command`]'s arguments):
/// its command, whether a stop, whether the foot-gap clamp moves a
/// stance, the limits that acted so far.
#[derive(Clone, Copy)]
struct Tried {
    command: Command,
    stop: bool,
    clamp: bool,
    acted: Limits,
}

impl Tried {
    fn plan(&self, gait: &Gait, from: &CycleStart) -> Plan {
        plan_command(gait, from, self.command, self.stop, self.clamp, self.acted)
    }
}

/// The first candidate: its stage (the kept command's plan is made with
/// the foot-gap clamp), its command, whether it is a stop, the limits
/// that acted.
struct First {
    stage: Stage,
    command: Command,
    stop: bool,
    acted: Limits,
}

impl First {
    fn of(gait: &Gait, from: &CycleStart, target: Command, stopping: bool) -> First {
        let mut acted = Limits::NONE;
        let wanted = if stopping { Command::ZERO } else { target };
        let command = limits::command(gait, wanted, from.command, &mut acted);
        let stop = stopping && command == Command::ZERO;
        // A command kept was checked when it was taken, with the two
        // cycles after it, from the states those plans predicted; a
        // walker that starts elsewhere (a measured state, or after a
        // cycle flagged unwalkable) finds out here, and plans as for a
        // new command.
        let stage = if command == from.command && !stop {
            Stage::Kept
        } else {
            Stage::Wanted
        };
        First {
            stage,
            command,
            stop,
            acted,
        }
    }

    /// Its plan's arguments: the kept command's with the foot-gap clamp,
    /// the wanted one's without.
    fn tried(&self) -> Tried {
        Tried {
            command: self.command,
            stop: self.stop,
            clamp: self.stage == Stage::Kept,
            acted: self.acted,
        }
    }
}

impl Planning {
    /// The plan of the cycle that starts at `from`, heading for `target`
    /// (or for a stop when `stopping`), begun: the command within its
    /// limits and the first candidate's plan, no margins yet.
    pub fn new(gait: &Gait, from: &CycleStart, target: Command, stopping: bool) -> Planning {
        let first = First::of(gait, from, target, stopping);
        let plan = first.tried().plan(gait, from);
        Planning {
            from: *from,
            command: first.command,
            stop: first.stop,
            acted: first.acted,
            stage: first.stage,
            work: PairWork::new(plan, from, first.stage == Stage::Kept),
            wanted: Wanted {
                command: first.command,
                stop: first.stop,
                limits: first.acted,
            },
            other: none(),
            held: plan,
        }
    }

    /// [`Planning::new`] in place of this one.
    pub fn restart(&mut self, gait: &Gait, from: &CycleStart, target: Command, stopping: bool) {
        let first = First::of(gait, from, target, stopping);
        self.from = *from;
        self.command = first.command;
        self.stop = first.stop;
        self.acted = first.acted;
        self.stage = first.stage;
        let kept = first.stage == Stage::Kept;
        self.work.restart(gait, from, first.tried(), kept);
    }

    /// One margins more; the plan once it is made (and at every call
    /// after).
    pub fn step(&mut self, gait: &Gait) -> Option<Plan> {
        if self.stage == Stage::Done {
            return Some(self.work.plan);
        }
        self.work.step(gait, &self.from);
        if !self.work.done() {
            return None;
        }
        let plan = self.decide(gait);
        if plan.is_some() {
            self.stage = Stage::Done;
        }
        plan
    }

    /// Whether the plan is a stop, once that is known (after the first
    /// step): only the first candidate is a stop, and a stop that can be
    /// taken ends the search at its first margins (one that cannot is
    /// tried again as stepping in place, and the closest of the
    /// candidates is then that or the held command).
    pub fn is_stop(&self) -> Option<bool> {
        match self.stage {
            Stage::Done => Some(self.work.plan.final_left.is_some()),
            _ if !self.stop => Some(false),
            Stage::Wanted if self.work.made == 0 => None,
            _ => Some(false),
        }
    }

    /// Tries `command` next, without the foot-gap clamp unless `clamp`.
    fn begin(&mut self, gait: &Gait, stage: Stage, command: Command, stop: bool, clamp: bool) {
        let from = self.from;
        let tried = Tried {
            command,
            stop,
            clamp,
            acted: self.acted,
        };
        self.work.restart(gait, &from, tried, false);
        self.stage = stage;
    }

    /// The plan of the work in hand, kept as the plan made.
    fn made(&self) -> Option<Plan> {
        Some(self.work.plan)
    }

    /// The held plan, kept as the plan made.
    fn held(&mut self) -> Option<Plan> {
        self.work.plan = self.held;
        Some(self.held)
    }

    /// With the candidate in hand complete: the plan, or the next
    /// candidate begun. A call: its temporaries stay out of the frame
    /// that makes the margins, the deepest the planner's stack goes.
    #[inline(never)]
    fn decide(&mut self, gait: &Gait) -> Option<Plan> {
        let from = self.from;
        let takes = self.work.pair.takes();
        match self.stage {
            Stage::Kept => {
                if self.work.pair.now.keeps() {
                    return self.made();
                }
                self.begin(gait, Stage::Wanted, self.command, self.stop, false);
                None
            }
            Stage::Wanted | Stage::InPlace => {
                if takes {
                    return self.made();
                }
                let p = &self.work.plan;
                self.wanted = Wanted {
                    command: p.command,
                    stop: p.final_left.is_some(),
                    limits: p.limits,
                };
                self.other = self.work.pair;
                self.acted.insert(Limits::WALKABILITY);
                if self.stage == Stage::Wanted && self.stop {
                    self.begin(gait, Stage::InPlace, Command::ZERO, false, false);
                } else {
                    // Held, with the foot-gap clamp: the plan the walk
                    // keeps when no change can be taken.
                    self.begin(gait, Stage::Held, from.command, false, true);
                }
                None
            }
            Stage::Held => {
                if !self.work.pair.keeps() {
                    self.work.plan = self.closest(gait);
                    return self.made();
                }
                let k = walkability::fraction(&self.work.pair, &self.other);
                self.held = self.work.plan;
                self.other = self.work.pair;
                if k > 0 {
                    let scaled = walkability::scale(from.command, self.wanted.command, k);
                    let stage = Stage::Taken {
                        command: scaled,
                        by_held: true,
                        scaled: false,
                    };
                    self.begin(gait, stage, scaled, false, false);
                    return None;
                }
                self.slower(gait)
            }
            Stage::Taken {
                command,
                by_held,
                scaled,
            } => {
                if takes {
                    return self.made();
                }
                if by_held && !scaled && command.turn == from.command.turn {
                    let k = walkability::fraction(&self.other, &self.work.pair);
                    if k != 0 {
                        let trying = walkability::scale(from.command, command, k);
                        let stage = Stage::Taken {
                            command,
                            by_held,
                            scaled: true,
                        };
                        self.begin(gait, stage, trying, false, false);
                        return None;
                    }
                }
                if by_held {
                    self.slower(gait)
                } else {
                    self.held()
                }
            }
            Stage::Done => self.made(),
        }
    }

    /// The change kept to the axes that slow down, when that is a change;
    /// else the held plan.
    fn slower(&mut self, gait: &Gait) -> Option<Plan> {
        let slower = limits::slowing_only(self.from.command, self.wanted.command);
        if slower == self.from.command {
            return self.held();
        }
        let stage = Stage::Taken {
            command: slower,
            by_held: false,
            scaled: false,
        };
        self.begin(gait, stage, slower, false, false);
        None
    }

    /// Neither the wanted nor the held command keeps its margins: the one
    /// whose own plan is nearer to walkable, flagged. Not reached while
    /// the walker starts each cycle where the last plan ended (see the
    /// reference engine's `plan_cycle`).
    /// The held command's candidate is the work in hand; the wanted one's
    /// margins are `other`.
    fn closest(&self, gait: &Gait) -> Plan {
        let mut acted = self.acted;
        acted.insert(Limits::UNWALKABLE);
        let (held, wanted) = (&self.work, &self.wanted);
        let (command, stop, limits, m) = if self.other.least_now() >= held.pair.least_now() {
            (wanted.command, wanted.stop, wanted.limits, &self.other)
        } else {
            let p = &held.plan;
            (p.command, p.final_left.is_some(), p.limits, &held.pair)
        };
        acted.flag(Limits::ZMP, !m.now.zmp_keeps());
        acted.flag(Limits::REACH, !m.now.reach_keeps());
        acted.flag(Limits::JOINT_SPEED, !m.now.joint_speed_keeps());
        // The candidates were planned without the foot-gap clamp.
        plan_command(gait, &self.from, command, stop, true, limits.union(acted))
    }
}

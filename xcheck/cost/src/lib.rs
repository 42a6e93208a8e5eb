//! The cost of gait-fixed's plans and ticks, counted on the host
//! (`gait_fixed::count`): walks a case and gives the most products, table
//! reads and sine/cosine pairs that one plan, one tick that does not plan
//! and one tick that plans took. `tests/cost.rs` holds every case to the
//! maxima of `xcheck/budget.toml` (`[cost]`).

use gait_fixed::count::{take, Counts};
use gait_fixed::{Command, Limits, Walker};
use xcheck::crosscheck::cases::Case;

/// The largest counts of one kind of call.
#[derive(Clone, Debug, Default)]
pub struct Most {
    /// The largest counts.
    pub counts: Counts,
}

impl Most {
    fn add(&mut self, c: Counts) {
        let m = &mut self.counts;
        m.products = m.products.max(c.products);
        m.table_reads = m.table_reads.max(c.table_reads);
        m.sin_cos = m.sin_cos.max(c.sin_cos);
    }
}

/// The most one call of each kind cost in a walk.
#[derive(Clone, Debug, Default)]
pub struct Cost {
    /// The plan of the command within its limits (the first candidate of
    /// `plan_cycle`), made alone.
    pub plan_command: Most,
    /// The margins of each plan taken, alone.
    pub margins: Most,
    /// `plan_cycle` alone.
    pub plan: Most,
    /// A `Walker::tick` that does not plan.
    pub tick: Most,
    /// A whole `Walker::tick` that plans.
    pub planning_tick: Most,
}

/// The counters are global: one walk at a time, whatever thread asks.
static ONE_AT_A_TIME: std::sync::Mutex<()> = std::sync::Mutex::new(());

/// Walks `case` on gait-fixed and counts every call. `Err` when the
/// configuration is refused.
pub fn walk(case: &Case) -> Result<Cost, gait_fixed::ConfigError> {
    let _alone = ONE_AT_A_TIME
        .lock()
        .unwrap_or_else(std::sync::PoisonError::into_inner);
    let gait = case.config.validate()?;
    let mut w = Walker::new(&gait);
    let mut cost = Cost::default();
    for seg in &case.steps {
        gait_golden::begin(&mut w, seg);
        for _ in 0..seg.ticks {
            // What the tick will plan from, outside the counts (the tick
            // works it out again, inside).
            let planning = w.planning_input();
            take();
            match planning {
                Some(from) => {
                    let p = gait_fixed::plan_cycle(&gait, &from, w.target(), w.is_stopping());
                    core::hint::black_box(p);
                    cost.plan.add(take());
                    // The pieces, each counted alone: the first candidate
                    // (the command within its limits), planned with the
                    // foot-gap clamp as a kept command is, whose longest
                    // path it is, and the margins of the plan taken.
                    let stopping = w.is_stopping();
                    let wanted = if stopping { Command::ZERO } else { w.target() };
                    let mut acted = Limits::NONE;
                    let c = gait_fixed::limits::command(&gait, wanted, from.command, &mut acted);
                    let stop = stopping && c == Command::ZERO;
                    take();
                    let first = gait_fixed::plan::plan_command(&gait, &from, c, stop, true, acted);
                    cost.plan_command.add(take());
                    core::hint::black_box(gait_fixed::walkability::margins(&gait, &from, &p));
                    cost.margins.add(take());
                    core::hint::black_box(first);
                    core::hint::black_box(w.tick());
                    cost.planning_tick.add(take());
                }
                None => {
                    core::hint::black_box(w.tick());
                    cost.tick.add(take());
                }
            }
        }
    }
    Ok(cost)
}

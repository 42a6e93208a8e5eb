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

/// The counts of each plan a timed walk of `segments` on `gait` makes, in
/// the order the chips' firmware times them (`timed` of
/// `xcheck/targets/avr`, the Cortex-M firmware's equivalent, and the
/// labels of `xcheck::ci::avr::schedule`): `plan_cycle` alone, until
/// `plans` plans.
pub fn plans(
    gait: &gait_fixed::Gait,
    segments: impl Iterator<Item = gait_golden::Segment>,
    plans: usize,
) -> Vec<Counts> {
    let _alone = ONE_AT_A_TIME
        .lock()
        .unwrap_or_else(std::sync::PoisonError::into_inner);
    let mut w = Walker::new(gait);
    let mut out = Vec::new();
    for seg in segments {
        if out.len() >= plans {
            break;
        }
        gait_golden::begin(&mut w, &seg);
        for _ in 0..seg.ticks {
            if let Some(from) = w.planning_input() {
                take();
                let p = gait_fixed::plan_cycle(gait, &from, w.target(), w.is_stopping());
                core::hint::black_box(p);
                out.push(take());
            }
            core::hint::black_box(w.tick());
        }
    }
    out
}

/// The counts of each plan of the golden scenarios' timed pass, then of
/// each of the chips' random streams (`gait_golden::stream::CONFIGS`),
/// each list in its firmware's order.
pub fn chip_plans() -> Vec<(String, Vec<Counts>)> {
    let mut all = Vec::new();
    let mut golden = Vec::new();
    for sc in &gait_golden::SCENARIOS {
        golden.extend(plans(
            &gait_golden::GAIT,
            sc.segments.iter().copied(),
            usize::MAX,
        ));
    }
    all.push(("golden".to_string(), golden));
    for (k, (name, config)) in gait_golden::stream::CONFIGS.iter().enumerate() {
        let Ok(gait) = config.validate() else {
            continue;
        };
        let stream = gait_golden::stream::Stream::new(config, gait_golden::stream::SEED, 10);
        let limit = gait_golden::stream::PLANS[k] as usize;
        all.push((format!("stream {name}"), plans(&gait, stream, limit)));
    }
    all
}

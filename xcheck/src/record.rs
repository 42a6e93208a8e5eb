//! Running a scenario on an engine and keeping everything it produced.

use crate::engine::Engine;
use crate::scenario::{Action, Scenario, ScenarioError};
use gait_f64::{Gait, Phase, Plan, Sample};

/// The outputs of one run.
#[derive(Clone, Debug, Default)]
pub struct Record {
    /// One sample per tick.
    pub samples: Vec<Sample>,
    /// Each plan with the tick it was made at.
    pub plans: Vec<(u32, Plan)>,
    /// Tick length (s).
    pub tick: f64,
    /// Cycle time (s).
    pub cycle_time: f64,
}

impl Record {
    /// Time of a tick index (s).
    pub fn time(&self, tick: u32) -> f64 {
        f64::from(tick) * self.tick
    }
}

/// Runs `scenario` on `engine`; a request the engine refuses is an error
/// naming the segment's line.
pub fn run(
    scenario: &Scenario,
    gait: &Gait,
    engine: &mut dyn Engine,
) -> Result<Record, ScenarioError> {
    let per = u32::from(gait.ticks_per_cycle());
    let mut rec = Record {
        tick: gait.tick(),
        cycle_time: gait.config().cycle_time,
        ..Record::default()
    };
    let tick = |engine: &mut dyn Engine, rec: &mut Record| {
        let (s, p) = engine.tick();
        if let Some(p) = p {
            rec.plans.push((s.tick, p));
        }
        rec.samples.push(s);
    };
    for (i, seg) in scenario.segments.iter().enumerate() {
        let err = |m: String| ScenarioError {
            line: Some(seg.line),
            message: format!("segment {}: {m}", i + 1),
        };
        engine.command(seg.command).map_err(err)?;
        match seg.action {
            Action::Start => engine.start().map_err(err)?,
            Action::Stop => engine.stop().map_err(err)?,
            Action::Walk | Action::Stand => {}
        }
        match seg.action {
            Action::Stop => {
                // The ramp down takes at most max|speed| / change cycles.
                let limit = 10_000 * per;
                let mut n = 0;
                while engine.phase() != Phase::Standing && n < limit {
                    tick(engine, &mut rec);
                    n += 1;
                }
            }
            _ => {
                for _ in 0..seg.cycles * per {
                    tick(engine, &mut rec);
                }
            }
        }
    }
    // One last sample, standing if the scenario stopped.
    tick(engine, &mut rec);
    Ok(rec)
}

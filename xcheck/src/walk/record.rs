//! Running a scenario on an engine and keeping everything it produced.

use crate::walk::engine::Engine;
use crate::walk::scenario::{Action, Scenario, ScenarioError, MAX_CYCLES};
use gait_f64::{BodyPose, Gait, Phase, Plan, Sample};

/// The outputs of one run.
#[derive(Clone, Debug, Default)]
pub struct Record {
    /// One sample per tick.
    pub samples: Vec<Sample>,
    /// The body's pose at each sample.
    pub poses: Vec<BodyPose>,
    /// Each plan with the tick it was made at.
    pub plans: Vec<(u32, Plan)>,
    /// Tick length (s).
    pub tick: f64,
    /// Cycle time (s).
    pub cycle_time: f64,
    /// Foot length and width (m).
    pub foot: (f64, f64),
    /// How far inside the support polygon the point-mass ZMP is to stay (m).
    pub zmp_margin: f64,
    /// Each joint's speed limit, in `gait_types::Joint::ALL` order (rad/s).
    pub joint_limits: [f64; 6],
}

impl Record {
    /// What sample `s` says about walkability.
    pub fn walkability(&self, s: &gait_f64::Sample) -> crate::crosscheck::walkable::Measures {
        crate::crosscheck::walkable::measure(s, self.foot.0, self.foot.1)
    }

    /// The body's pose at sample `s` (one of [`Record::samples`]).
    pub fn pose(&self, s: &Sample) -> &BodyPose {
        let first = self.samples.first().map_or(0, |f| f.tick);
        &self.poses[(s.tick - first) as usize]
    }

    /// The speed of joint column `k` (`gait_types::JOINT_COLUMNS`) from
    /// the sample before `s` to `s`, over its limit: the change of its
    /// angle over the tick (0 at the first sample).
    pub fn speed_share(&self, s: &Sample, k: usize) -> f64 {
        let first = self.samples.first().map_or(0, |f| f.tick);
        let i = (s.tick - first) as usize;
        if i == 0 {
            return 0.0;
        }
        let (a, b) = (self.poses[i - 1].angles()[k], self.poses[i].angles()[k]);
        gait_f64::yaw::difference(a, b).abs() / self.tick / self.joint_limits[k % 6]
    }

    /// Time of a tick index (s).
    pub fn time(&self, tick: u32) -> f64 {
        f64::from(tick) * self.tick
    }
}

/// Runs `scenario` on `engine`; a request the engine refuses is an error
/// naming the segment's line, and so is a walk that would run over
/// [`MAX_CYCLES`] cycles, the stops' ramps included.
pub fn run(
    scenario: &Scenario,
    gait: &Gait,
    engine: &mut dyn Engine,
) -> Result<Record, ScenarioError> {
    let per = u64::from(gait.ticks_per_cycle());
    let budget = MAX_CYCLES * per;
    let mut rec = Record {
        tick: gait.tick(),
        cycle_time: gait.config().cycle_time,
        foot: (gait.config().foot_length, gait.config().foot_width),
        zmp_margin: gait.config().zmp_margin,
        joint_limits: gait.config().body.max_joint_speed,
        ..Record::default()
    };
    let tick = |engine: &mut dyn Engine, rec: &mut Record| {
        let (s, p, pose) = engine.tick();
        if let Some(p) = p {
            rec.plans.push((s.tick, p));
        }
        rec.samples.push(s);
        rec.poses.push(pose);
    };
    for (i, seg) in scenario.segments.iter().enumerate() {
        let err = |m: String| ScenarioError {
            line: Some(seg.line),
            message: format!("segment {}: {m}", i + 1),
        };
        let over = || {
            err(format!(
                "the walk runs over {MAX_CYCLES} cycles, its stops included"
            ))
        };
        engine
            .command(seg.command)
            .map_err(|e| err(e.to_string()))?;
        match seg.action {
            Action::Start => engine.start().map_err(|e| err(e.to_string()))?,
            Action::Stop => engine.stop().map_err(|e| err(e.to_string()))?,
            Action::Walk => {}
        }
        match seg.action {
            Action::Stop => {
                while engine.phase() != Phase::Standing {
                    if rec.samples.len() as u64 >= budget {
                        return Err(over());
                    }
                    tick(engine, &mut rec);
                }
            }
            _ => {
                let ticks = u64::from(seg.cycles) * per;
                if rec.samples.len() as u64 + ticks > budget {
                    return Err(over());
                }
                for _ in 0..ticks {
                    tick(engine, &mut rec);
                }
            }
        }
    }
    // One last sample, standing if the scenario stopped.
    tick(engine, &mut rec);
    Ok(rec)
}

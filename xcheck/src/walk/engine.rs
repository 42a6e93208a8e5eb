//! One interface to both gait engines, in the reference's units and types,
//! so that every tool and check drives them alike.

use gait_f64::{BodyPose, Command, Phase, Plan, Sample, WalkError};

/// A walker of either engine, seen in f64.
pub trait Engine {
    /// `f64` or `fixed`.
    fn name(&self) -> &'static str;
    /// Sets the command; the engine's refusal.
    fn command(&mut self, command: Command) -> Result<(), WalkError>;
    /// Starts walking (or cancels a stop).
    fn start(&mut self) -> Result<(), WalkError>;
    /// Asks for a stop.
    fn stop(&mut self) -> Result<(), WalkError>;
    /// One tick: the sample, the plan made at it if any, and the body's
    /// pose for the sample (the engine's own `Gait::pose`).
    fn tick(&mut self) -> (Sample, Option<Plan>, BodyPose);
    /// What the walker is doing.
    fn phase(&self) -> Phase;
}

impl Engine for gait_f64::Walker<'_> {
    fn name(&self) -> &'static str {
        "f64"
    }
    fn command(&mut self, command: Command) -> Result<(), WalkError> {
        gait_f64::Walker::command(self, command)
    }
    fn start(&mut self) -> Result<(), WalkError> {
        gait_f64::Walker::start(self)
    }
    fn stop(&mut self) -> Result<(), WalkError> {
        gait_f64::Walker::stop(self)
    }
    fn tick(&mut self) -> (Sample, Option<Plan>, BodyPose) {
        let t = gait_f64::Walker::tick(self);
        (t.sample, t.plan, self.gait().pose(&t.sample))
    }
    fn phase(&self) -> Phase {
        gait_f64::Walker::phase(self)
    }
}

impl Engine for gait_fixed::Walker<'_> {
    fn name(&self) -> &'static str {
        "fixed"
    }
    fn command(&mut self, command: Command) -> Result<(), WalkError> {
        let c = crate::crosscheck::convert::command_q(command).map_err(WalkError::NotFinite)?;
        gait_fixed::Walker::command(self, c)
    }
    fn start(&mut self) -> Result<(), WalkError> {
        gait_fixed::Walker::start(self)
    }
    fn stop(&mut self) -> Result<(), WalkError> {
        gait_fixed::Walker::stop(self)
    }
    fn tick(&mut self) -> (Sample, Option<Plan>, BodyPose) {
        let t = gait_fixed::Walker::tick(self);
        let pose = self.gait().pose(&t.sample);
        (
            crate::crosscheck::convert::sample(t.sample),
            t.plan.map(crate::crosscheck::convert::plan),
            crate::crosscheck::convert::body_pose(&pose),
        )
    }
    fn phase(&self) -> Phase {
        crate::crosscheck::convert::phase(gait_fixed::Walker::phase(self))
    }
}

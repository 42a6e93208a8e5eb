//! Exact conversions between the engines' types: fixed-point values become
//! the f64 numbers they are (every Q16.16 value is a dyadic rational that f64
//! holds exactly), and f64 configurations and commands round to Q16.16.

use fixed::types::I16F16;
use gait_f64 as r;
use gait_fixed as x;
use std::f64::consts::TAU;

/// A Q16.16 value as f64, exactly.
pub fn f(v: I16F16) -> f64 {
    v.to_num()
}

/// f64 to Q16.16: the grid point the reference engine takes it at
/// ([`r::config::grid_saturating`]: to nearest, ties to even, saturating;
/// NaN gives 0).
pub fn q(v: f64) -> I16F16 {
    I16F16::from_bits(r::config::grid_saturating(v))
}

/// An angle as radians in (-pi, pi].
pub fn angle(a: x::Angle) -> f64 {
    let rad = f64::from(a.0 as i32) * (TAU / 4_294_967_296.0);
    if rad <= -std::f64::consts::PI {
        rad + TAU
    } else {
        rad
    }
}

/// Angle units (2^32 a turn) as radians.
pub fn units(u: i32) -> f64 {
    f64::from(u) * (TAU / 4_294_967_296.0)
}

/// Vector.
pub fn vec2(v: x::Vec2) -> r::Vec2 {
    r::Vec2::new(f(v.x), f(v.y))
}

/// Vector to Q16.16.
pub fn vec2_q(v: r::Vec2) -> x::Vec2 {
    x::Vec2::new(q(v.x), q(v.y))
}

/// COM state.
pub fn com(s: x::ComState) -> r::ComState {
    r::ComState::new(vec2(s.position), vec2(s.velocity))
}

/// Pose.
pub fn pose(p: x::Pose) -> r::Pose {
    r::Pose {
        position: vec2(p.position),
        yaw: angle(p.yaw),
    }
}

/// Command.
pub fn command(c: x::Command) -> r::Command {
    r::Command::new(f(c.forward), f(c.side), f(c.turn))
}

/// Command to Q16.16; `Err` names a non-finite component.
pub fn command_q(c: r::Command) -> Result<x::Command, r::Axis> {
    match c.non_finite() {
        Some(a) => Err(a),
        None => Ok(x::Command::new(q(c.forward), q(c.side), q(c.turn))),
    }
}

/// Foot.
pub fn foot(ft: x::Foot) -> r::Foot {
    r::Foot {
        position: vec2(ft.position),
        z: f(ft.z),
        yaw: angle(ft.yaw),
    }
}

/// Phase.
pub fn phase(p: x::Phase) -> r::Phase {
    match p {
        x::Phase::Standing => r::Phase::Standing,
        x::Phase::Starting => r::Phase::Starting,
        x::Phase::Walking => r::Phase::Walking,
        x::Phase::Stopping => r::Phase::Stopping,
    }
}

/// Sample.
pub fn sample(s: x::Sample) -> r::Sample {
    r::Sample {
        tick: s.tick,
        phase: phase(s.phase),
        support: match s.support {
            x::Support::Left => r::Support::Left,
            x::Support::Right => r::Support::Right,
            x::Support::Double => r::Support::Double,
        },
        com: com(s.com),
        yaw: angle(s.yaw),
        zmp: vec2(s.zmp),
        zmp_point_mass: vec2(s.zmp_point_mass),
        left: foot(s.left),
        right: foot(s.right),
        events: s.events,
    }
}

/// Plan.
pub fn plan(p: x::Plan) -> r::Plan {
    r::Plan {
        cycle: p.cycle,
        command: command(p.command),
        start: com(p.start),
        yaw_start: angle(p.yaw_start),
        turn: units(p.turn),
        waypoint: vec2(p.waypoint),
        end_velocity: vec2(p.end_velocity),
        left: pose(p.left),
        right: pose(p.right),
        mid: com(p.mid),
        end: com(p.end),
        final_left: p.final_left.map(pose),
        unclamped_gaps: p.unclamped_gaps.map(|g| g.to_num()),
        limits: r::Limits::from_bits(p.limits.bits()),
    }
}

/// The planner's input.
pub fn cycle_start(c: &x::CycleStart) -> r::CycleStart {
    r::CycleStart {
        cycle: c.cycle,
        state: com(c.state),
        yaw: angle(c.yaw),
        command: command(c.command),
        left: pose(c.left),
        right: pose(c.right),
        after_start: c.after_start,
    }
}

/// A fixed body pose in f64: the ankles exactly, the angles by [`angle`].
pub fn body_pose(p: &x::BodyPose) -> r::BodyPose {
    let leg = |l: &x::LegPose| r::LegPose {
        ankle: gait_f64::leg::Vec3::new(f(l.ankle.x), f(l.ankle.y), f(l.ankle.z)),
        joints: gait_f64::leg::Joints::from_array(l.joints.to_array().map(angle)),
        beyond_reach: l.beyond_reach,
        clamped: l.clamped,
    };
    r::BodyPose {
        left: leg(&p.left),
        right: leg(&p.right),
        servo: p.servo,
    }
}

/// An f64 configuration rounded to Q16.16 ([`q`]: saturating, NaN to 0).
pub fn config_q(c: &r::Config) -> x::Config {
    let mut out = x::Config::drake();
    for f in r::Field::ALL {
        out.set(f, q(c.get(f)));
    }
    out.yaw_split = c.yaw_split;
    out.body.servo_zero = c.body.servo_zero;
    out.body.servo_direction = c.body.servo_direction;
    out
}

/// The f64 configuration with exactly the values of a validated fixed
/// one; the tick is the one the fixed tables use, T / (2n).
pub fn config(g: &x::Gait) -> r::Config {
    gait_golden::reference::config(g)
}

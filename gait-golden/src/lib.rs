//! The golden scenarios of `gait-fixed` and the text format of their
//! outputs, `no_std` so that the firmware under `xcheck/targets/` replays
//! exactly what the host test replays.
//!
//! A scenario is a configuration and a list of segments (set a command,
//! optionally start or stop, then tick). Replaying it emits one line per
//! plan (`P` and 33 words) and two per tick (`S` and 20 words, the
//! sample; `J` and 25, the body's pose for it: joint angles, servo
//! positions, clamps), each word one quantity: the raw bits of a Q16.16
//! value, an angle, a counter, a code or a flag set, in 8 lower-case hex
//! digits ([`protocol`] names each
//! word's place and decodes a line). The committed files
//! `vectors/<name>.txt` hold these lines; equal text means equal bits.
#![no_std]

#[cfg(any(feature = "f64", feature = "f32"))]
mod peer;
pub mod products;
pub mod protocol;
#[cfg(feature = "f64")]
pub mod reference;
#[cfg(feature = "f32")]
pub mod reference32;
pub mod stream;

use core::fmt::{self, Write};
use fixed::types::I16F16;
use gait_fixed::{
    BodyPose, Command, Config, LegPose, Phase, Plan, Sample, SpreadWalker, Support, WalkError,
    Walker,
};

/// What a segment does before its ticks.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Action {
    /// Only set the command.
    Walk,
    /// Set the command and start.
    Start,
    /// Set the command and ask for a stop.
    Stop,
}

/// One segment: a command, an action, and how many ticks to run.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Segment {
    /// The action.
    pub action: Action,
    /// Forward, side, turn, as Q16.16 bits.
    pub command: [i32; 3],
    /// Ticks to run after it.
    pub ticks: u16,
}

impl Segment {
    /// The segment's command.
    pub fn command(&self) -> Command {
        let [f, s, t] = self.command.map(I16F16::from_bits);
        Command::new(f, s, t)
    }
}

/// What a segment asks of a walker: the calls `Walker` and `SpreadWalker`
/// both answer.
pub trait Steer {
    /// `command`.
    fn command(&mut self, command: Command) -> Result<(), WalkError>;
    /// `start`.
    fn start(&mut self) -> Result<(), WalkError>;
    /// `stop`.
    fn stop(&mut self) -> Result<(), WalkError>;
}

impl Steer for Walker<'_> {
    fn command(&mut self, command: Command) -> Result<(), WalkError> {
        Walker::command(self, command)
    }
    fn start(&mut self) -> Result<(), WalkError> {
        Walker::start(self)
    }
    fn stop(&mut self) -> Result<(), WalkError> {
        Walker::stop(self)
    }
}

impl Steer for SpreadWalker<'_> {
    fn command(&mut self, command: Command) -> Result<(), WalkError> {
        SpreadWalker::command(self, command)
    }
    fn start(&mut self) -> Result<(), WalkError> {
        SpreadWalker::start(self)
    }
    fn stop(&mut self) -> Result<(), WalkError> {
        SpreadWalker::stop(self)
    }
}

/// Applies a segment's command and action to `w`; `true` when the walker
/// refused the action (a refusal changes nothing).
pub fn begin(w: &mut impl Steer, seg: &Segment) -> bool {
    let _ = w.command(seg.command());
    match seg.action {
        Action::Walk => false,
        Action::Start => w.start().is_err(),
        Action::Stop => w.stop().is_err(),
    }
}

/// A golden scenario.
#[derive(Clone, Copy, Debug)]
pub struct Scenario {
    /// Its name: the vector file is `vectors/<name>.txt`.
    pub name: &'static str,
    /// What it exercises.
    pub about: &'static str,
    /// The segments.
    pub segments: &'static [Segment],
}

const fn s(action: Action, f: &str, sd: &str, t: &str, ticks: u16) -> Segment {
    Segment {
        action,
        command: [
            I16F16::lit(f).to_bits(),
            I16F16::lit(sd).to_bits(),
            I16F16::lit(t).to_bits(),
        ],
        ticks,
    }
}

use Action::{Start, Stop, Walk};

/// Cycles of the Drake configuration in ticks (20 ticks a cycle).
const C: u16 = 20;

/// The scenarios, all on the Drake configuration.
pub const SCENARIOS: [Scenario; 4] = [
    Scenario {
        name: "demo",
        about: "the walk tool's demo: start, forward, S-curve, side step, stop, backwards, stop",
        segments: &[
            s(Start, "0.15", "0", "0", 7 * C),
            s(Walk, "0.15", "0", "0.6", 8 * C),
            s(Walk, "0.15", "0", "-0.6", 8 * C),
            s(Walk, "0", "0.04", "0", 6 * C),
            s(Stop, "0", "0", "0", 8 * C),
            s(Start, "-0.1", "0", "0", 9 * C),
            s(Stop, "0", "0", "0", 8 * C),
        ],
    },
    Scenario {
        name: "long-turn",
        about: "a long turning walk: 60 cycles on a circle of 0.375 m radius, past a full turn",
        segments: &[
            s(Start, "0.15", "0", "0.4", 60 * C),
            s(Stop, "0", "0", "0", 8 * C),
        ],
    },
    Scenario {
        name: "start-stop-reverse",
        about: "stop during the start, start again, reverse at speed, cancel a stop, turn in place",
        segments: &[
            s(Start, "0.2", "0", "0", 5),
            s(Stop, "0.2", "0", "0", 4 * C),
            s(Start, "0.2", "0", "0", 8 * C),
            s(Walk, "-0.2", "0", "0", 10 * C),
            s(Stop, "-0.2", "0", "0", C),
            s(Start, "0", "0", "-0.8", 8 * C),
            s(Stop, "0", "0", "0", 8 * C),
        ],
    },
    Scenario {
        name: "limits",
        about: "commands far beyond every limit, abrupt changes, side steps into the stance foot",
        segments: &[
            s(Start, "5", "-3", "10", 8 * C),
            s(Walk, "-5", "3", "-10", 8 * C),
            s(Walk, "0", "-1", "0", 4 * C),
            s(Walk, "0", "1", "4", 4 * C),
            s(Walk, "2", "-1", "-4", 4 * C),
            s(Stop, "0", "0", "0", 10 * C),
        ],
    },
];

fn phase_code(p: Phase) -> u32 {
    match p {
        Phase::Standing => 0,
        Phase::Starting => 1,
        Phase::Walking => 2,
        Phase::Stopping => 3,
    }
}

fn support_code(s: Support) -> u32 {
    match s {
        Support::Left => 0,
        Support::Right => 1,
        Support::Double => 2,
    }
}

fn b(x: I16F16) -> u32 {
    x.to_bits() as u32
}

/// The words of a sample line, in the order of [`protocol::sample`].
pub fn sample_words(s: &Sample) -> [u32; protocol::sample::WORDS] {
    [
        s.tick,
        phase_code(s.phase),
        support_code(s.support),
        b(s.com.position.x),
        b(s.com.position.y),
        b(s.com.velocity.x),
        b(s.com.velocity.y),
        s.yaw.0,
        b(s.zmp.x),
        b(s.zmp.y),
        b(s.zmp_point_mass.x),
        b(s.zmp_point_mass.y),
        b(s.left.position.x),
        b(s.left.position.y),
        b(s.left.z),
        s.left.yaw.0,
        b(s.right.position.x),
        b(s.right.position.y),
        b(s.right.z),
        s.right.yaw.0,
    ]
}

/// The words of a pose line, in the order of [`protocol::pose`].
pub fn pose_words(p: &BodyPose) -> [u32; protocol::pose::WORDS] {
    let angles = p.angles();
    let flags = |l: &LegPose| u32::from(l.clamped.0) | u32::from(l.beyond_reach) << 6;
    core::array::from_fn(|k| match k {
        0..12 => angles[k].0,
        12..24 => p.servo[k - 12] as u32,
        _ => flags(&p.left) | flags(&p.right) << 8,
    })
}

/// The words of a plan line, in the order of [`protocol::plan`].
pub fn plan_words(p: &Plan) -> [u32; protocol::plan::WORDS] {
    let (fl, stop) = match p.final_left {
        Some(f) => (f, 1),
        None => (Default::default(), 0),
    };
    [
        p.cycle,
        b(p.command.forward),
        b(p.command.side),
        b(p.command.turn),
        b(p.start.position.x),
        b(p.start.position.y),
        b(p.start.velocity.x),
        b(p.start.velocity.y),
        p.yaw_start.0,
        p.turn as u32,
        b(p.waypoint.x),
        b(p.waypoint.y),
        b(p.end_velocity.x),
        b(p.end_velocity.y),
        b(p.left.position.x),
        b(p.left.position.y),
        p.left.yaw.0,
        b(p.right.position.x),
        b(p.right.position.y),
        p.right.yaw.0,
        b(p.mid.position.x),
        b(p.mid.position.y),
        b(p.mid.velocity.x),
        b(p.mid.velocity.y),
        b(p.end.position.x),
        b(p.end.position.y),
        b(p.end.velocity.x),
        b(p.end.velocity.y),
        b(fl.position.x),
        b(fl.position.y),
        fl.yaw.0,
        u32::from(p.limits.bits()),
        stop,
    ]
}

/// Writes one line: a tag and hex words. Only `write_char` is used, no
/// `core::fmt` formatting: that machinery misbehaves on the ATmega2560
/// (rust-lang/rust#149223).
pub fn write_line(out: &mut impl Write, tag: char, words: &[u32]) -> fmt::Result {
    write_hex(out, tag, words.iter().map(|&w| u64::from(w)), 8)
}

/// A tag and words of `digits` hex digits each, with `write_char` only.
pub fn write_hex(
    out: &mut impl Write,
    tag: char,
    words: impl IntoIterator<Item = u64>,
    digits: u32,
) -> fmt::Result {
    out.write_char(tag)?;
    for w in words {
        out.write_char(' ')?;
        for k in (0..digits).rev() {
            let d = (w >> (4 * k)) & 0xF;
            out.write_char(char::from(b"0123456789abcdef"[d as usize]))?;
        }
    }
    out.write_char('\n')
}

/// Replays `scenario` on the Drake configuration, writing every plan,
/// sample and pose line to `out`. Requests the walker refuses are part of
/// the scenario (they must change nothing) and are written as `E` lines.
pub fn replay(gait: &gait_fixed::Gait, scenario: &Scenario, out: &mut impl Write) -> fmt::Result {
    replay_lines(gait, scenario, out, true)
}

/// [`replay`], with the pose lines only when `poses`: the ATmega1280's
/// 128 KB of flash, where the chips' firmware compares the two engines'
/// cycles, cannot hold the pose's code beside the rest.
// Not inlined: a firmware's entry would keep this walker in its frame
// while it runs others (the ATmega2560's stack shares 8 KB with the
// statics).
#[inline(never)]
pub fn replay_lines(
    gait: &gait_fixed::Gait,
    scenario: &Scenario,
    out: &mut impl Write,
    poses: bool,
) -> fmt::Result {
    let mut w = Walker::new(gait);
    for seg in scenario.segments {
        if begin(&mut w, seg) {
            write_line(out, protocol::REFUSED, &[w.clock()])?;
        }
        for _ in 0..seg.ticks {
            tick_lines(gait, &mut w, out, poses)?;
        }
    }
    Ok(())
}

/// One tick of [`replay_lines`] and its lines. Not inlined: the tick's
/// plan, sample, pose and line words stay out of the frame that holds the
/// walker while the walker plans.
#[inline(never)]
fn tick_lines(
    gait: &gait_fixed::Gait,
    w: &mut Walker<'_>,
    out: &mut impl Write,
    poses: bool,
) -> fmt::Result {
    tick_write(gait, &w.tick(), out, poses)
}

/// The lines of one tick: the words and the pose live in this frame, not
/// in the one that waits for the walker.
#[inline(never)]
fn tick_write(
    gait: &gait_fixed::Gait,
    t: &gait_fixed::Tick,
    out: &mut impl Write,
    poses: bool,
) -> fmt::Result {
    if let Some(p) = &t.plan {
        write_line(out, protocol::PLAN, &plan_words(p))?;
    }
    write_line(out, protocol::SAMPLE, &sample_words(&t.sample))?;
    if poses {
        write_line(out, protocol::POSE, &pose_words(&gait.pose(&t.sample)))?;
    }
    Ok(())
}

/// What the firmware's `embed` build does, as a robot's firmware would:
/// commands 0.125 m/s forward, starts, then ticks `ticks` times handing
/// each tick's twelve servo positions (`Gait::pose`, in
/// `gait_types::JOINT_COLUMNS` order) to `servos`. False if the walker
/// refused the command or the start. Its flash minus a baseline with the
/// same output is the engine's flash on each chip.
pub fn walk_forward(
    gait: &gait_fixed::Gait,
    ticks: u32,
    mut servos: impl FnMut([i32; 12]),
) -> bool {
    let mut w = Walker::new(gait);
    let forward = core::hint::black_box(I16F16::from_bits(0x2000));
    if w.command(Command::new(forward, I16F16::ZERO, I16F16::ZERO))
        .is_err()
        || w.start().is_err()
    {
        return false;
    }
    for _ in 0..ticks {
        let s = w.tick().sample;
        servos(gait.pose(&s).servo);
    }
    true
}

/// The configuration every golden scenario runs.
pub const fn config() -> Config {
    Config::drake()
}

/// The golden configuration validated when the firmware is compiled.
pub static GAIT: gait_fixed::Gait = match config().validate() {
    Ok(g) => g,
    Err(_) => panic!("the golden configuration is invalid"),
};

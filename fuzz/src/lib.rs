//! What the fuzz targets share: the event type the command targets decode
//! with `arbitrary`, the checks they make, and the encoding the seed
//! corpora use.

use arbitrary::{Arbitrary, Unstructured};
use fixed::types::I16F16;
use gait_fixed::{Command, Gait, Limits, SpreadWalker, Walker};

/// One thing that can happen to a walker.
#[derive(Arbitrary, Clone, Copy, Debug)]
pub enum Event {
    /// A command of any bits.
    Command(I16F16, I16F16, I16F16),
    /// A start request.
    Start,
    /// A stop request.
    Stop,
    /// Some ticks.
    Ticks(u8),
}

/// Decodes events until the input runs out (at most 4,096).
pub fn events(data: &[u8]) -> Vec<Event> {
    let mut u = Unstructured::new(data);
    let mut out = Vec::new();
    while !u.is_empty() && out.len() < 4096 {
        match u.arbitrary() {
            Ok(e) => out.push(e),
            Err(_) => break,
        }
    }
    out
}

/// The bytes `events` decodes back into `e` (for seed corpora): the
/// variant as a little-endian u32, then the fields.
pub fn encode(e: &Event, out: &mut Vec<u8>) {
    match e {
        Event::Command(f, s, t) => {
            out.extend_from_slice(&0u32.to_le_bytes());
            for v in [f, s, t] {
                out.extend_from_slice(&v.to_bits().to_le_bytes());
            }
        }
        Event::Start => out.extend_from_slice(&1u32.to_le_bytes()),
        Event::Stop => out.extend_from_slice(&2u32.to_le_bytes()),
        Event::Ticks(n) => {
            out.extend_from_slice(&3u32.to_le_bytes());
            out.push(*n);
        }
    }
}

/// Whether a sample is walkable, by the cross-check's own geometry
/// (`xcheck::crosscheck::walkable::broken`, which xcheck/tests/walkable.rs
/// holds every walk to).
fn walkable(gait: &Gait, sample: &gait_fixed::Sample) {
    let c = xcheck::crosscheck::convert::config(gait);
    let s = xcheck::crosscheck::convert::sample(*sample);
    if let Some(b) = xcheck::crosscheck::walkable::broken(&s, &c) {
        panic!("{b}");
    }
}

/// Drives a walker through `events`, checking after every step what the
/// configuration promises (walkable samples among them), and a
/// [`SpreadWalker`] beside it given the same calls: the same answers and
/// samples; panics (a fuzz finding) when a promise breaks.
pub fn drive(gait: &Gait, events: &[Event]) {
    let mut w = Walker::new(gait);
    let mut spread = SpreadWalker::new(gait);
    let c = gait.config();
    let slack = I16F16::from_bits(4);
    for e in events {
        match *e {
            Event::Command(f, s, t) => {
                let command = Command::new(f, s, t);
                w.command(command).expect("Q16.16 commands are accepted");
                spread
                    .command(command)
                    .expect("Q16.16 commands are accepted");
            }
            Event::Start | Event::Stop => {
                let (before, spread_before) = (w.clone(), spread.clone());
                let (r, rs) = if matches!(e, Event::Start) {
                    (w.start(), spread.start())
                } else {
                    (w.stop(), spread.stop())
                };
                assert_eq!(r, rs, "the spread walker answered otherwise");
                if r.is_err() {
                    assert_eq!(w, before, "a refused request changed the walker");
                    assert_eq!(
                        spread, spread_before,
                        "a refused request changed the spread walker"
                    );
                }
            }
            Event::Ticks(n) => {
                for _ in 0..n {
                    let t = w.tick();
                    assert_eq!(t.sample, spread.tick().sample, "the spread walker's sample");
                    if let Some(p) = t.plan {
                        assert!(p.command.forward.abs() <= c.max_forward);
                        assert!(p.command.side.abs() <= c.max_side);
                        assert!(p.command.turn.abs() <= c.max_turn);
                        let across = gait_fixed::vec2::Unit::of(p.right.yaw).left();
                        let gap = (p.left.position - p.right.position).along(across);
                        assert!(gap >= gait.min_foot_spacing() - slack, "feet {gap} apart");
                        assert!(
                            !p.limits.contains(Limits::RANGE),
                            "saturated near the origin"
                        );
                    }
                    if let Some(p) = t.plan {
                        assert!(!p.limits.contains(Limits::UNWALKABLE), "no walkable plan");
                    }
                    walkable(gait, &t.sample);
                    let s = t.sample;
                    assert!(s.left.z >= I16F16::ZERO && s.right.z >= I16F16::ZERO);
                    assert!(
                        s.left.z <= c.step_height + slack && s.right.z <= c.step_height + slack
                    );
                }
            }
        }
    }
}

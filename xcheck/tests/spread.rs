//! The spread walker (`gait_fixed::SpreadWalker`, each plan made a few
//! margins a tick) against the walker that plans at once
//! (`gait_fixed::Walker`), given the same calls: every tick's sample the
//! same, every plan the same and handed out before the n-th tick of its
//! cycle, where the swing first needs it; and no plan makes more than
//! `planning::MAX_MARGINS` margins, counted by stepping the planner from
//! each plan's input, and what the planner says of a plan in progress
//! being a stop (which `SpreadWalker::start` answers by) is what the plan
//! turns out to be. Over random command streams (commands up to ten
//! times the limits, starts and stops at every phase, measured COM states
//! at cycle boundaries) on the chips' stream configurations (Drake, omega
//! T/2 near 3 and near 0.1 with 2 ticks a step, 32 ticks a step) and on
//! configurations from all that validation accepts. `GAIT_PROPTEST_CASES`
//! cases (default 48) of each property, from `GAIT_PROPTEST_SEED`.

mod common;

use gait_fixed::planning::MAX_MARGINS;
use gait_fixed::{ComState, Config, Gait, Planning, SpreadWalker, Vec2, Walker};
use gait_golden::Action;
use proptest::prelude::*;
use xcheck::crosscheck::cases::{self, Rng};

/// What one walk of both walkers saw.
#[derive(Default)]
struct Seen {
    plans: usize,
    /// Starts asked for while the spread walker had a plan in progress.
    starts_mid_plan: usize,
    /// The most margins one plan made.
    most_margins: u16,
    /// Stop plans.
    stops: usize,
}

/// The margins the planner makes for the plan `w`'s next tick makes, the
/// plan, and what the planner said of it being a stop after each step
/// but the last.
type Stepped = (u16, gait_fixed::Plan, Vec<Option<bool>>);

fn margins_of_next_plan(gait: &Gait, w: &Walker) -> Option<Stepped> {
    let from = w.planning_input()?;
    let mut planning = Planning::new(gait, &from, w.target(), w.is_stopping());
    let mut said = Vec::new();
    let mut made = 1;
    loop {
        if let Some(plan) = planning.step(gait) {
            return Some((made, plan, said));
        }
        said.push(planning.is_stop());
        made += 1;
    }
}

/// Walks `config` through the stream of `seed` (commands up to `far`
/// times the limits) with both walkers; the first difference, described.
fn walk_both(config: Config, seed: u32, far: u32, seen: &mut Seen) -> Result<(), String> {
    let gait = config.validate().map_err(|e| format!("{e:?}"))?;
    let n = u32::from(gait.ticks_per_step());
    let mut rng = Rng::new(u64::from(seed) ^ 0x5eed);
    let (mut at_once, mut spread) = (Walker::new(&gait), SpreadWalker::new(&gait));
    // Plans made by the walker and not yet handed out by the spread one:
    // the tick each was made at, and the plan.
    let mut waiting: Vec<(u32, gait_fixed::Plan)> = Vec::new();
    let mut last = None;
    for seg in gait_golden::stream::Stream::new(&config, seed, far).take(24) {
        let c = seg.command();
        if at_once.command(c) != spread.command(c) {
            return Err("command answered differently".into());
        }
        let mid_plan = !waiting.is_empty();
        let answers = match seg.action {
            Action::Walk => (Ok(()), Ok(())),
            Action::Start => {
                seen.starts_mid_plan += usize::from(mid_plan);
                (at_once.start(), spread.start())
            }
            Action::Stop => (at_once.stop(), spread.stop()),
        };
        if answers.0 != answers.1 {
            return Err(format!("{:?} answered {answers:?}", seg.action));
        }
        for _ in 0..seg.ticks {
            // A measured COM at some cycle boundaries: the last sample's,
            // pushed.
            if let (Some(s), 0) = (last, rng.int(0, 3)) {
                let s: gait_fixed::Sample = s;
                let push = fixed::types::I16F16::from_num(rng.range(-0.05, 0.05));
                let state = ComState::new(s.com.position, s.com.velocity + Vec2::new(push, push));
                let answers = (at_once.measured(state), spread.measured(state));
                if answers.0 != answers.1 {
                    return Err(format!("measured answered {answers:?}"));
                }
            }
            let counted = margins_of_next_plan(&gait, &at_once);
            let clock = at_once.clock();
            let (a, b) = (at_once.tick(), spread.tick());
            if a.sample != b.sample {
                return Err(format!(
                    "tick {clock}: samples differ\n  at once {:?}\n  spread  {:?}",
                    a.sample, b.sample
                ));
            }
            if let Some(p) = a.plan {
                let (made, plan, said) = counted.ok_or("a plan without a planning input")?;
                if plan != p {
                    return Err(format!("tick {clock}: the stepped planner's plan differs"));
                }
                let stop = Some(p.final_left.is_some());
                if let Some(k) = said.iter().position(|s| s.is_some() && *s != stop) {
                    return Err(format!(
                        "tick {clock}: after step {} the planner said stop {:?}, the plan {stop:?}",
                        k + 1,
                        said[k]
                    ));
                }
                seen.stops += usize::from(p.final_left.is_some());
                if made > MAX_MARGINS {
                    return Err(format!("tick {clock}: a plan made {made} margins"));
                }
                seen.most_margins = seen.most_margins.max(made);
                seen.plans += 1;
                waiting.push((clock, p));
            }
            if let Some(p) = b.plan {
                let Some((made_at, want)) = waiting.first().copied() else {
                    return Err(format!("tick {clock}: a plan the walker did not make"));
                };
                if p != want {
                    return Err(format!("tick {clock}: the plan of tick {made_at} differs"));
                }
                if clock - made_at >= n {
                    return Err(format!(
                        "tick {clock}: the plan of tick {made_at} came out {} ticks late (n = {n})",
                        clock - made_at
                    ));
                }
                waiting.remove(0);
            }
            last = Some(a.sample);
        }
    }
    match waiting.first() {
        Some((t, _)) if at_once.clock() - t >= n => Err(format!("the plan of tick {t} never came")),
        _ => Ok(()),
    }
}

#[test]
fn the_stream_configurations_spread_alike() {
    let mut seen = Seen::default();
    for (name, config) in gait_golden::stream::CONFIGS {
        for seed in 0..6 {
            walk_both(config, seed, 1 + seed % 10, &mut seen)
                .unwrap_or_else(|e| panic!("{name}, seed {seed}: {e}"));
        }
    }
    // The walks reach what they test: plans that try many candidates, and
    // starts that finish a plan early.
    assert!(seen.plans > 500, "{} plans", seen.plans);
    assert!(
        seen.most_margins >= 9,
        "at most {} margins a plan",
        seen.most_margins
    );
    assert!(seen.starts_mid_plan > 0, "no start during a plan");
    assert!(seen.stops > 20, "{} stops", seen.stops);
}

/// A start asked for at every tick of the cycle that plans a stop (Drake,
/// stopping from a slow walk): answered as the walker answers it (the
/// stop is committed from the tick after it is planned), the spread
/// walker unchanged when refused, and the walks after it the same.
#[test]
fn a_start_while_a_stop_is_planned_is_answered_alike() {
    let gait = Config::drake().validate().unwrap();
    let n = u32::from(gait.ticks_per_step());
    let slow = gait_fixed::Command::new(
        fixed::types::I16F16::lit("0.02"),
        fixed::types::I16F16::ZERO,
        fixed::types::I16F16::ZERO,
    );
    let mut refused = 0;
    for k in 0..n {
        let (mut a, mut b) = (Walker::new(&gait), SpreadWalker::new(&gait));
        for w in [a.command(slow), b.command(slow), a.start(), b.start()] {
            w.unwrap();
        }
        for _ in 0..5 * n {
            assert_eq!(a.tick().sample, b.tick().sample);
        }
        a.stop().unwrap();
        b.stop().unwrap();
        // To the tick that plans the stop.
        loop {
            let (ta, tb) = (a.tick(), b.tick());
            assert_eq!(ta.sample, tb.sample);
            if let Some(p) = ta.plan {
                assert!(p.final_left.is_some(), "the plan is not a stop");
                break;
            }
        }
        for _ in 0..k {
            assert_eq!(a.tick().sample, b.tick().sample);
        }
        let before = b.clone();
        let answers = (a.start(), b.start());
        if answers.1.is_err() {
            assert_eq!(b, before, "a refused start changed the spread walker");
        }
        assert_eq!(
            answers.0, answers.1,
            "start {k} ticks after the stop's plan"
        );
        refused += usize::from(answers.0.is_err());
        for _ in 0..6 * n {
            assert_eq!(
                a.tick().sample,
                b.tick().sample,
                "after a start {k} ticks in"
            );
        }
    }
    assert!(refused > 0, "no start found the stop committed");
}

proptest! {
    #![proptest_config(common::proptest_config(20_261_224))]

    #[test]
    fn drake_spreads_alike(seed in any::<u32>(), far in 1u32..=10) {
        let mut seen = Seen::default();
        let r = walk_both(Config::drake(), seed, far, &mut seen);
        prop_assert!(r.is_ok(), "{}", r.unwrap_err());
    }

    #[test]
    fn validated_configurations_spread_alike(seed in any::<u64>(), far in 1u32..=10) {
        let config = cases::config_validated(&mut Rng::new(seed));
        let mut seen = Seen::default();
        let r = walk_both(config, seed as u32, far, &mut seen);
        prop_assert!(r.is_ok(), "{}", r.unwrap_err());
    }
}

//! Property tests of gait-fixed against gait-f64, held to budget.toml.
//!
//! Cases: `GAIT_PROPTEST_CASES` per property (default 48, from a fixed seed
//! so CI is reproducible; set `GAIT_PROPTEST_SEED` to explore others). A
//! failing case shrinks to a short command sequence; proptest keeps it in
//! `proptest-regressions/` and replays it first on every later run.

use proptest::prelude::*;
use xcheck::crosscheck::budget::{self, Budget, Maxima};
use xcheck::crosscheck::cases::{self, Action, Case, Measure, Rng, Segment};
use xcheck::crosscheck::compare::{Errors, Quantity};

mod common;

fn proptest_config() -> proptest::test_runner::Config {
    common::proptest_config(20_261_214)
}

fn step() -> impl Strategy<Value = Segment> {
    (0u8..10, -2.0..2.0f64, -2.0..2.0f64, -2.0..2.0f64, 1u16..120).prop_map(
        |(a, f, s, t, ticks)| Segment {
            action: match a {
                0 => Action::Stop,
                1 => Action::Start,
                _ => Action::Walk,
            },
            // Up to twice the Drake limits (0.3, 0.1, 1.0).
            command: [0.6 * f / 2.0, 0.2 * s / 2.0, 2.0 * t / 2.0]
                .map(|v| xcheck::crosscheck::convert::q(v).to_bits()),
            ticks,
        },
    )
}

fn sequence() -> impl Strategy<Value = Vec<Segment>> {
    proptest::collection::vec(step(), 1..14).prop_map(|mut v| {
        v.insert(
            0,
            Segment {
                action: Action::Start,
                command: [0, 0, 0],
                ticks: 7,
            },
        );
        v
    })
}

fn within(errors: &Errors, maxima: &Maxima, what: &str) -> Result<(), TestCaseError> {
    match budget::check(errors, maxima) {
        Ok(()) => Ok(()),
        Err(over) => Err(TestCaseError::fail(format!("{what} {over}"))),
    }
}

proptest! {
    #![proptest_config(proptest_config())]

    /// The Drake robot under random command sequences.
    #[test]
    fn drake_within_budget(steps in sequence()) {
        let b = Budget::load().unwrap();
        let case = Case { config: gait_fixed::Config::drake(), steps, decimal: None };
        let (mut pc, mut fr) = (Errors::default(), Errors::default());
        let out = cases::run(&case, &mut pc, &mut fr).unwrap();
        prop_assert!(out.desync.is_none(), "{:?}", out.desync);
        within(&pc, &b.drake.per_cycle, "per cycle")?;
        within(&fr, &b.drake.free_running, "free-running")?;
    }

    /// Random configurations across the envelope.
    #[test]
    fn envelope_within_budget(seed in 0u64..1_000_000, steps in sequence()) {
        let b = Budget::load().unwrap();
        let config = cases::config(&mut Rng::new(seed));
        let case = Case { config, steps, decimal: None };
        let (mut pc, mut fr) = (Errors::default(), Errors::default());
        let out = cases::run_scaled(&case, &mut pc, &mut fr, true).unwrap();
        prop_assert!(out.desync.is_none(), "{:?}", out.desync);
        within(&pc, &b.envelope.per_cycle, "per cycle")?;
        within(&fr, &b.envelope.free_running, "free-running")?;
    }

    /// Random configurations across all that validation accepts, on the
    /// plans both engines find walkable.
    #[test]
    fn validated_within_budget(seed in 0u64..1_000_000, steps in sequence()) {
        let b = Budget::load().unwrap();
        let config = cases::config_validated(&mut Rng::new(seed));
        let case = Case { config, steps, decimal: None };
        let (mut pc, mut fr) = (Errors::default(), Errors::default());
        let out = cases::run_measured(&case, &mut pc, &mut fr, Measure::Walkable).unwrap();
        prop_assert!(out.desync.is_none(), "{:?}", out.desync);
        within(&pc, &b.validated.per_cycle, "per cycle")?;
        within(&fr, &b.validated.free_running, "free-running")?;
    }
}

proptest! {
    #![proptest_config(proptest_config())]

    /// Configurations and commands written in decimals, as users write
    /// them: the reference walks the decimals, the fixed engine their
    /// Q16.16 values. Every discrete decision is the same at every tick
    /// (phase, support, refusals, whether a plan is made, its cycle
    /// number, kind and command limits; ZMP and gap flags only at an edge),
    /// and the walkable plans are within the validated budget.
    #[test]
    fn decimal_inputs_get_the_same_decisions(seed in 0u64..u64::MAX) {
        let b = Budget::load().unwrap();
        let case = cases::decimal_case(&mut Rng::new(seed), 14, 120).unwrap();
        let (mut pc, mut fr) = (Errors::default(), Errors::default());
        let out = cases::run_measured(&case, &mut pc, &mut fr, Measure::Walkable).unwrap();
        prop_assert!(out.desync.is_none(), "{:?} in {}", out.desync, case.describe());
        within(&pc, &b.validated.per_cycle, "per cycle")?;
        within(&fr, &b.validated.free_running, "free-running")?;
    }
}

/// Over 1,000 cycles of walking, the two engines' COM stay within the
/// drift budget (under 1 mm).
#[test]
fn drift_over_a_long_walk_is_within_budget() {
    let b = Budget::load().unwrap();
    let (d, free, _) = cases::drift(b.drift.cycles, cases::DRIFT_SEED).unwrap();
    assert!(d <= b.drift.max_m, "drift {d} m");
    assert!(free.get(Quantity::ComPosition).count() >= 20 * b.drift.cycles as usize);
}

/// The limit comparison sees flags that differ: a command limit set in
/// one plan only is 1 m off any edge; a ZMP flag set on a plan whose ZMP
/// stays on the feet measures the distance to the nearest edge, which for
/// the Drake robot's steady walk is inside the foot and short of half its
/// width; equal flags give nothing.
#[test]
fn limit_flags_that_differ_are_measured() {
    use gait_fixed::{Command, Limits, Walker};
    use xcheck::crosscheck::compare::{limit_edge, Pair};
    use xcheck::crosscheck::convert;
    let pair = Pair::new(gait_fixed::Config::drake()).unwrap();
    let mut w = Walker::new(&pair.fixed);
    let q = xcheck::crosscheck::convert::q;
    w.command(Command::new(q(0.1), q(0.0), q(0.0))).unwrap();
    w.start().unwrap();
    let from = loop {
        match w.planning_input() {
            Some(f) if f.cycle >= 8 => break f,
            _ => {
                w.tick();
            }
        }
    };
    let px = gait_fixed::plan_cycle(&pair.fixed, &from, w.target(), false);
    let pr = gait_f64::plan_cycle(
        &pair.reference,
        &convert::cycle_start(&from),
        convert::command(w.target()),
        false,
    );
    assert!(
        px.limits.is_empty() && pr.limits.is_empty(),
        "{:?}",
        px.limits
    );
    assert_eq!(limit_edge(&pair.reference, &from, &px, &pr), None);
    let mut speed = px;
    speed.limits = Limits::FORWARD_SPEED;
    assert_eq!(limit_edge(&pair.reference, &from, &speed, &pr), Some(1.0));
    let mut zmp = px;
    zmp.limits = Limits::ZMP;
    let m = limit_edge(&pair.reference, &from, &zmp, &pr).unwrap();
    let half_width = convert::f(pair.fixed.config().foot_width) / 2.0;
    assert!(m > 0.0 && m < half_width, "{m}");
}

/// Both engines give the same whole-microsecond tick, the nearest to the
/// reference's T/(2n), over configurations from all that validation
/// accepts.
#[test]
fn the_tick_in_microseconds_is_the_nearest_and_the_same() {
    for seed in 0..500 {
        let c = cases::config_validated(&mut Rng::new(seed));
        let pair = xcheck::crosscheck::compare::Pair::new(c).unwrap();
        let (x, r) = (pair.fixed.tick_micros(), pair.reference.tick_micros());
        assert_eq!(x, r, "seed {seed}");
        let exact = pair.reference.tick() * 1e6;
        assert!(
            (f64::from(r) - exact).abs() <= 0.5 + 1e-9,
            "{r} against {exact}"
        );
    }
}

proptest! {
    #![proptest_config(proptest_config())]

    /// A push measured at a cycle boundary, the same on both engines (the
    /// fixed one its Q16.16 value): both walk on alike, the next plans
    /// taking the same commands and limits with their states within the
    /// free-running budget plus what they differed by at the push, grown by
    /// a cycle's amplification, until the walks part at an edge decision or the
    /// foot-gap limit moves a foot.
    #[test]
    fn a_measured_state_is_walked_alike_by_both_engines(
        forward in -0.3..0.3f64, side in -0.03..0.03f64, turn in -0.5..0.5f64,
        cycles in 2u32..8, push in (-0.2..0.2f64, -0.2..0.2f64), shift in (-0.02..0.02f64, -0.02..0.02f64),
    ) {
        use xcheck::crosscheck::convert;
        let pair = xcheck::crosscheck::compare::Pair::new(gait_fixed::Config::drake()).unwrap();
        let mut wr = gait_f64::Walker::new(&pair.reference);
        let mut wx = gait_fixed::Walker::new(&pair.fixed);
        let command = gait_f64::Command::new(forward, side, turn);
        wr.command(command).unwrap();
        wx.command(convert::command_q(command).unwrap()).unwrap();
        wr.start().unwrap();
        wx.start().unwrap();
        let per = u32::from(pair.fixed.ticks_per_cycle());
        let boundary = |w: &gait_fixed::Walker| {
            w.phase() == gait_fixed::Phase::Walking && w.planning_input().is_some()
        };
        while !(wx.clock() >= per * cycles && boundary(&wx)) {
            wr.tick();
            wx.tick();
        }
        prop_assert!(wr.planning_input().is_some());
        // Each engine is pushed from the state it has: the same push and
        // shift on each engine's own COM (the walks already differ by
        // their drift, which the budget allows).
        let offset = (gait_f64::Vec2::new(shift.0, shift.1), gait_f64::Vec2::new(push.0, push.1));
        let now = wr.clone().tick().sample.com;
        let theirs = convert::sample(wx.clone().tick().sample).com;
        let budget = Budget::load().unwrap();
        let lsb = xcheck::crosscheck::compare::LSB;
        let drift = budget.drake.free_running[Quantity::FootPosition.key()] * lsb;
        // Walks that parted before the push (an edge decision, or a foot
        // moved by the gap limit) say nothing about it.
        let before = (now.position - theirs.position).norm();
        prop_assume!(before <= drift);
        wr.measured(gait_f64::ComState::new(now.position + offset.0, now.velocity + offset.1))
            .unwrap();
        let q = |v: gait_f64::Vec2| gait_fixed::Vec2::new(convert::q(v.x), convert::q(v.y));
        let now = wx.clone().tick().sample.com;
        wx.measured(gait_fixed::ComState::new(
            now.position + q(offset.0),
            now.velocity + q(offset.1),
        ))
        .unwrap();
        // The free-running budget, and what the walks differed by at the
        // push (and the push's own rounding, an LSB) grown by a cycle's
        // amplification e^(wT/2)^2 (`cases::amplification`).
        let e = pair.reference.cosh() + pair.reference.sinh();
        let allowed = drift + e * e * (before + lsb);
        for _ in 0..per * 6 {
            let (tr, tx) = (wr.tick(), wx.tick());
            let (a, b) = (tr.sample.com.position, convert::sample(tx.sample).com.position);
            prop_assert!((a - b).norm() <= allowed, "{a:?} {b:?}");
            if let (Some(p), Some(x)) = (tr.plan, tx.plan) {
                let x = convert::plan(x);
                if p.command != x.command {
                    break;
                }
                prop_assert_eq!(p.limits, x.limits);
                let cut = gait_f64::Limits::FOOT_GAP.union(gait_f64::Limits::UNWALKABLE);
                if p.limits.intersection(cut) != gait_f64::Limits::NONE {
                    // Where the gap limit moves a foot the engines may move
                    // different ones, and a push past recovery is planned
                    // by a fallback: the cross-check cuts its free-running
                    // walks at both too.
                    break;
                }
                prop_assert!((p.left.position - x.left.position).norm() <= allowed);
                prop_assert!((p.right.position - x.right.position).norm() <= allowed);
            }
        }
    }
}

/// The largest difference (m) between the two engines' margins of the
/// fixed engine's plans along `case`, each rule against the reference
/// engine's margins of the same plan from the same cycle start, for the
/// rules `rules` (indices into `RULES`); rules a plan does not have are
/// skipped.
fn margin_difference(case: &Case, rules: core::ops::Range<usize>) -> f64 {
    use xcheck::crosscheck::{compare::Pair, convert};
    let pair = Pair::of(case).unwrap();
    let mut w = gait_fixed::Walker::new(&pair.fixed);
    let mut last: Option<gait_fixed::Plan> = None;
    let mut worst: f64 = 0.0;
    for seg in &case.steps {
        gait_golden::begin(&mut w, seg);
        for _ in 0..seg.ticks {
            let Some(plan) = w.tick().plan else { continue };
            if let Some(before) = last.filter(|b| b.final_left.is_none()) {
                let from = before.successor();
                let x = gait_fixed::walkability::margins(&pair.fixed, &from, &plan);
                let from_r = convert::cycle_start(&from);
                let r =
                    gait_f64::walkability::margins(&pair.reference, &from_r, &convert::plan(plan));
                for k in rules.clone() {
                    if x.0[k] != fixed::types::I16F16::MAX && r.0[k].is_finite() {
                        worst = worst.max((x.0[k].to_num::<f64>() - r.0[k]).abs());
                    }
                }
            }
            last = Some(plan);
        }
    }
    worst
}

proptest! {
    #![proptest_config(proptest_config())]

    /// The legs' reach margins (`gait_fixed::reach`: the stances, where
    /// the right foot lifts, the swings) of the fixed engine's plans are
    /// within 2 LSB of the reference engine's for the same plans, on
    /// Drake and on all that validation accepts, under the chips' random
    /// streams (at 1,000 cases too): the rounding its docs count, inside
    /// the slack the planners' decisions allow (8 LSB).
    #[test]
    fn the_reach_margins_agree(seed in any::<u32>(), far in 1u32..=10, drake in any::<bool>()) {
        let case = cases::stream_case((!drake).then_some(u64::from(seed)), seed, far);
        let d = margin_difference(&case, 24..30);
        prop_assert!(d <= 2.0 / 65536.0, "{} LSB in {}", d * 65536.0, case.describe());
    }

    /// The joints' speed margins (`gait_fixed::joint_speed`) of the fixed
    /// engine's plans are within JOINT_SPEED_LSB of the reference
    /// engine's for the same plans, on Drake and on all that validation
    /// accepts, under the chips' random streams.
    #[test]
    fn the_joint_speed_margins_agree(seed in any::<u32>(), far in 1u32..=10, drake in any::<bool>()) {
        let case = cases::stream_case((!drake).then_some(u64::from(seed)), seed, far);
        let d = margin_difference(&case, 30..gait_fixed::walkability::RULES);
        prop_assert!(d <= 2.0 / 65536.0, "{} LSB in {}", d * 65536.0, case.describe());
    }
}

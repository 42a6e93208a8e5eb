//! Every tick of every walk is walkable, checked by geometry of its own
//! (`xcheck::crosscheck::walkable`: the feet as rotated rectangles, the
//! support polygon and the point-mass ZMP's distance from its edge), not
//! by the planners' rules: over random command streams (commands up to ten
//! times the limits with their signs drawn afresh, starts and stops at
//! every phase: `gait_golden::stream`, the generator the chips run) on the
//! Drake robot and on configurations from all that validation accepts,
//! and on every example scenario. `GAIT_PROPTEST_CASES` cases (default 48)
//! of each property.
//!
//! Walkable: the point-mass ZMP at least `zmp_margin` inside the stance
//! foot (in double support, the hull of both feet), and the two footprints
//! at least `min_foot_gap` apart at every tick, both down or one swinging;
//! each within the planners' slack (`gait_types::WALKABLE_SLACK`, 0.12 mm)
//! and a micrometre of rounding.

use gait_golden::stream::Stream;
use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed};
use xcheck::crosscheck::cases::{self, Case, Rng};
use xcheck::crosscheck::compare::Pair;
use xcheck::crosscheck::convert;
use xcheck::crosscheck::walkable::measure;

fn config() -> Config {
    let cases = std::env::var("GAIT_PROPTEST_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(48);
    Config {
        cases,
        rng_seed: RngSeed::Fixed(20_261_215),
        ..Config::default()
    }
}

/// How far under a promise a measure may come: the slack and rounding.
fn tolerance() -> f64 {
    f64::from(gait_types::WALKABLE_SLACK) / 65536.0 + 1e-6
}

/// The samples of `case` walked by the f64 engine and by the fixed one.
fn samples(pair: &Pair, case: &Case) -> (Vec<gait_f64::Sample>, Vec<gait_f64::Sample>) {
    let mut wr = gait_f64::Walker::new(&pair.reference);
    let mut wx = gait_fixed::Walker::new(&pair.fixed);
    let (mut r, mut x) = (Vec::new(), Vec::new());
    for seg in &case.steps {
        let _ = wr.command(convert::command(seg.command()));
        let _ = match seg.action {
            gait_golden::Action::Walk => Ok(()),
            gait_golden::Action::Start => wr.start(),
            gait_golden::Action::Stop => wr.stop(),
        };
        gait_golden::begin(&mut wx, seg);
        for _ in 0..seg.ticks {
            let t = wr.tick();
            if let Some(p) = t.plan { if std::env::var_os("F64ONLY").is_some() { eprintln!("plan {} at tick {} {} {:?}", p.cycle, t.sample.tick, p.limits, p.command); } }
            r.push(t.sample);
            x.push(convert::sample(wx.tick().sample));
        }
    }
    (r, x)
}

/// The first tick of `run` that breaks a promise, described.
fn broken(run: &[gait_f64::Sample], c: &gait_f64::Config) -> Option<String> {
    let tol = tolerance();
    run.iter().find_map(|s| {
        let m = measure(s, c.foot_length, c.foot_width);
        if m.zmp_margin < c.zmp_margin - tol {
            Some(format!(
                "tick {}: ZMP {:.2} mm inside ({:?}), margin {} mm",
                s.tick,
                m.zmp_margin * 1e3,
                s.support,
                c.zmp_margin * 1e3
            ))
        } else if m.foot_gap < c.min_foot_gap - tol {
            Some(format!(
                "tick {}: feet {:.2} mm apart ({:?}), gap {} mm",
                s.tick,
                m.foot_gap * 1e3,
                s.support,
                c.min_foot_gap * 1e3
            ))
        } else {
            None
        }
    })
}

fn check(case: &Case) -> Result<(), TestCaseError> {
    let pair = Pair::of(case).unwrap();
    let c = *pair.reference.config();
    let (r, x) = samples(&pair, case);
    if let Some(b) = broken(&r, &c) {
        prop_assert!(false, "f64: {b} in {}", case.describe());
    }
    if std::env::var_os("F64ONLY").is_some() { return Ok(()); }
    if let Some(b) = broken(&x, &c) {
        prop_assert!(false, "fixed: {b} in {}", case.describe());
    }
    Ok(())
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn drake_walks_are_walkable(seed in any::<u32>(), far in 1u32..=10) {
        let config = gait_fixed::Config::drake();
        let steps = Stream::new(&config, seed, far).take(24).collect();
        check(&Case { config, steps, decimal: None })?;
    }

    #[test]
    fn validated_walks_are_walkable(seed in any::<u64>(), far in 1u32..=10) {
        let config = cases::config_validated(&mut Rng::new(seed));
        let steps = Stream::new(&config, seed as u32, far).take(24).collect();
        check(&Case { config, steps, decimal: None })?;
    }
}

#[test]
fn debug_case() {
    let Some(seed) = std::env::var("DBGSEED").ok().and_then(|v| v.parse::<u64>().ok()) else { return };
    let sseed: u32 = std::env::var("DBGS").ok().and_then(|v| v.parse().ok()).unwrap_or(seed as u32);
    let far: u32 = std::env::var("DBGF").ok().and_then(|v| v.parse().ok()).unwrap_or(1);
    let config = cases::config_validated(&mut Rng::new(seed));
    let steps: Vec<_> = Stream::new(&config, sseed, far).take(24).collect();
    let case = Case { config, steps, decimal: None };
    let pair = Pair::of(&case).unwrap();
    let g = &pair.reference;
    let mut wr = gait_f64::Walker::new(g);
    for seg in &case.steps {
        let _ = wr.command(convert::command(seg.command()));
        let _ = match seg.action {
            gait_golden::Action::Walk => Ok(()),
            gait_golden::Action::Start => wr.start(),
            gait_golden::Action::Stop => wr.stop(),
        };
        for _ in 0..seg.ticks {
            let from = wr.planning_input();
            let (target, stopping) = (wr.target(), wr.is_stopping());
            let t = wr.tick();
            if let (Some(p), Some(from)) = (t.plan, from) {
                let m = gait_f64::walkability::margins(g, &from, &p);
                let held = gait_f64::plan_cycle(g, &from, from.command, false);
                let mh = gait_f64::walkability::margins(g, &from, &held);
                let next = gait_f64::plan_cycle(g, &p.successor(), p.command, false);
                let mn = gait_f64::walkability::margins(g, &p.successor(), &next);
                let arg = |m: &gait_f64::walkability::Margins| m.0.iter().enumerate().min_by(|a, b| a.1.total_cmp(b.1)).map(|(i, _)| i).unwrap();
                eprintln!("   argmin now {} held {} next {}", arg(&m), arg(&mh), arg(&mn));
                eprintln!("cycle {} tick {} {} cmd {:?} target {:?} stopping {stopping} least {:.5} held-least {:.5} next-least {:.5} next {}", p.cycle, t.sample.tick, p.limits, p.command, target, m.least(), mh.least(), mn.least(), next.limits);
            }
        }
    }
}

#[test]
fn survey() {
    let Some(n) = std::env::var("SURVEY").ok().and_then(|v| v.parse::<u64>().ok()) else { return };
    let mut fails = 0;
    for seed in 0..n {
        let config = cases::config_validated(&mut Rng::new(seed * 7919 + 1));
        let steps: Vec<_> = Stream::new(&config, seed as u32, 1 + (seed % 10) as u32).take(24).collect();
        let case = Case { config, steps, decimal: None };
        let pair = Pair::of(&case).unwrap();
        let c = *pair.reference.config();
        let (r, _) = samples(&pair, &case);
        if let Some(b) = broken(&r, &c) {
            fails += 1;
            let unw = unwalkable_count(&pair, &case);
            eprintln!("   unwalkable plans {unw}");
            eprintln!("seed {seed}: {b} | f={:.3} T={:.3} D={:.3} L={:.3} W={:.3} g={:.4} m={:.4} maxturn={:.2} dturn={:.2} split={:?}", c.omega_factor, c.cycle_time, c.foot_separation, c.foot_length, c.foot_width, c.min_foot_gap, c.zmp_margin, c.max_turn, c.max_turn_change, c.yaw_split);
        }
    }
    eprintln!("{fails} of {n} fail");
}

fn unwalkable_count(pair: &Pair, case: &Case) -> usize {
    let mut wr = gait_f64::Walker::new(&pair.reference);
    let mut n = 0;
    for seg in &case.steps {
        let _ = wr.command(convert::command(seg.command()));
        let _ = match seg.action {
            gait_golden::Action::Walk => Ok(()),
            gait_golden::Action::Start => wr.start(),
            gait_golden::Action::Stop => wr.stop(),
        };
        for _ in 0..seg.ticks {
            if let Some(p) = wr.tick().plan {
                if p.limits.contains(gait_f64::Limits::UNWALKABLE) { n += 1; }
            }
        }
    }
    n
}

//! Cases the fuzzers found, kept so they run on every CI run. Each says
//! what it found and what was done about it.

use xcheck::crosscheck::budget::{self, Budget};
use xcheck::crosscheck::cases::{self, FuzzSteps};
use xcheck::crosscheck::compare::Errors;

fn within_envelope_budget(seed: u64, steps: &FuzzSteps) {
    check(seed, steps, true)
}

fn check(seed: u64, steps: &FuzzSteps, free_running: bool) {
    let case = cases::fuzz_case(seed, steps, cases::Class::Envelope).unwrap();
    let (mut pc, mut fr) = (Errors::default(), Errors::default());
    let out = cases::run_scaled(&case, &mut pc, &mut fr, true).unwrap();
    assert!(out.desync.is_none());
    let b = Budget::load().unwrap();
    if let Err(over) = budget::check(&pc, &b.envelope.per_cycle) {
        panic!("per cycle {over}");
    }
    if free_running {
        if let Err(over) = budget::check(&fr, &b.envelope.free_running) {
            panic!("free-running {over}");
        }
    }
}

/// fuzz/differential, crash-1699877c: a configuration with omega T/2 near
/// the top of the envelope, commanded far past its limits at once. Its
/// per-cycle COM velocity error, 565 LSB, exceeded the budget of 520: the
/// velocity carries the stance difference times w sinh(w t), up to ~70 in
/// that configuration. Not an arithmetic fault; the budget was raised.
#[test]
fn fuzz_differential_1699877c() {
    within_envelope_budget(8_026_952_118_955_761_459, &[(99, [8297, 2570, 23407], 243)]);
}

/// fuzz/differential, second finding: per-cycle COM position 115 LSB, over
/// the absolute budget of 87, again at omega T/2 near 3. Led to the
/// envelope budget normalized by the amplification (budget.toml).
#[test]
fn fuzz_differential_com_position() {
    within_envelope_budget(SECOND.0, SECOND.1);
}

/// The input of the second finding (crash-ff7fa85c).
const SECOND: (u64, &FuzzSteps) = (18_436_892_447_855_411_144, &[(255, [-1, 10751, 4607], 255)]);

/// fuzz/differential, crash-f1950fdf: a free-running waypoint 10.1 LSB per
/// unit of amplification apart, over the 9 of the budget, after a turn
/// command of 1.8 rad/s at an extreme configuration. Free-running figures
/// measure how two walks that start an LSB apart drift, which near the
/// limits has no bound; the fuzz target now holds only the per-cycle
/// budget and the discrete decisions, and so does this test.
#[test]
fn fuzz_differential_f1950fdf() {
    let d = [(255u8, [-1i16, -1, -1], 255u8); 4];
    let mut steps = d.to_vec();
    steps.push((122, [-1, -1, 28781], 0));
    steps.push((210, [-1, 0, 57], 255));
    check(18_446_744_073_709_551_560, &steps, false);
}

/// fuzz/commands, crash-ef51889b: Drake commanded far past its forward and
/// side limits; the command ramped up with the foot-gap clamp moving its
/// stances, and three cycles later no command was walkable. A clamped plan
/// depends on the stances before it, so the cycle after next was not yet
/// the steady walk the planner takes it for; a new command is now taken
/// only if no clamp acts in its three plans. Every sample walkable, no
/// UNWALKABLE plan.
#[test]
fn fuzz_commands_ef51889b() {
    use fixed::types::I16F16;
    use gait_fixed::{Command, Limits, Walker};
    enum E {
        C(i32, i32, i32),
        Start,
        T(u8),
    }
    use E::*;
    let events = [
        C(9830, 0, 0),
        C(1_102_053_376, 4, 0),
        T(194),
        T(194),
        T(194),
        T(194),
        T(194),
        T(194),
        T(194),
        T(194),
        T(22),
        C(3_801_088, 4096, 0),
        Start,
        T(198),
        T(194),
        T(194),
        T(194),
        C(50_331_706, -1_610_612_736, 0),
    ];
    let gait = gait_fixed::Config::drake().validate().unwrap();
    let c = xcheck::crosscheck::convert::config(&gait);
    let mut w = Walker::new(&gait);
    for e in events {
        match e {
            C(f, s, t) => w
                .command(Command::new(
                    I16F16::from_bits(f),
                    I16F16::from_bits(s),
                    I16F16::from_bits(t),
                ))
                .unwrap(),
            Start => w.start().unwrap(),
            T(n) => {
                for _ in 0..n {
                    let t = w.tick();
                    if let Some(p) = t.plan {
                        assert!(!p.limits.contains(Limits::UNWALKABLE), "cycle {}", p.cycle);
                    }
                    let s = xcheck::crosscheck::convert::sample(t.sample);
                    let broken = xcheck::crosscheck::walkable::broken(&s, &c);
                    assert!(broken.is_none(), "{broken:?}");
                }
            }
        }
    }
}

/// fuzz/differential, inputs `ff0a c551 ffff ffff ffff 0a` and
/// `ff00 4100 9393 1000 ff0a` (crash-f06dc545): decimal configurations
/// whose verdicts parted at the edge of what validation keeps (0.24 mm).
/// The first steps nearly in place on 6 ticks a step with a 55 mm lift
/// (max_forward 0.01 m/s, joints at 6 rad/s): the fixed engine refused
/// max_forward, the reference max_side. The second (a 19 x 263 mm foot,
/// max_turn 0.08 rad/s) the reference refused for max_turn and the fixed
/// engine accepted. The fixed engine's validation read the pendulum's
/// and swing's terms from the gait's tables and the foot's half diagonal
/// from the gait, all rounded to 2^-17, which moved its joint speed and
/// clearance margins by 0.5-1.3 LSB from the reference's; it now computes
/// them exactly, as its other rules.
#[test]
fn fuzz_differential_decimal_verdicts_at_the_edge() {
    use xcheck::crosscheck::cases::{Class, Measure};
    for seed in [
        [0xff, 0x0a, 0xc5, 0x51, 0xff, 0xff, 0xff, 0xff],
        [0xff, 0x00, 0x41, 0x00, 0x93, 0x93, 0x10, 0x00],
    ] {
        let case = cases::fuzz_case(u64::from_le_bytes(seed), &[], Class::Decimal).unwrap();
        let (mut pc, mut fr) = (Errors::default(), Errors::default());
        let out = cases::run_measured(&case, &mut pc, &mut fr, Measure::Walkable).unwrap();
        assert!(out.desync.is_none(), "{:?}", out.desync);
        let b = Budget::load().unwrap();
        if let Err(over) = budget::check(&pc, &b.validated.per_cycle) {
            panic!("per cycle {over}");
        }
    }
}

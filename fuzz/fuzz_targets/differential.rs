//! Valid inputs through both engines: a configuration (chosen by a seed)
//! from the envelope, from all that validation accepts, or written in
//! decimals (which the reference walks as written, the fixed engine at
//! their Q16.16 values), and a command sequence. The engines take every discrete
//! decision alike (phase, support, plans, refusals) and each plan adds no
//! more than xcheck/budget.toml's per-cycle budget of its class (the
//! validated class counts the plans both engines find walkable,
//! `Measure::Walkable`). Free-running figures are not held to a budget
//! here: near the limits two walks that differ by an LSB drift apart by
//! design (the report measures them; crash-f1950fdf in
//! xcheck/tests/regressions.rs is such a case).
#![no_main]
use arbitrary::Arbitrary;
use libfuzzer_sys::fuzz_target;
use xcheck::crosscheck::budget::{self, Budget};
use xcheck::crosscheck::cases::{self, Class, Measure};
use xcheck::crosscheck::compare::Errors;

#[derive(Arbitrary, Debug)]
struct Input {
    seed: u64,
    class: u8,
    steps: Vec<(u8, [i16; 3], u8)>,
}

fuzz_target!(|input: Input| {
    let class = match input.class % 4 {
        0 | 1 => Class::Envelope,
        2 => Class::Validated,
        _ => Class::Decimal,
    };
    let case = cases::fuzz_case(input.seed, &input.steps, class).unwrap();
    let validated = class != Class::Envelope;
    let measure = if validated {
        Measure::Walkable
    } else {
        Measure::Scaled
    };
    let (mut pc, mut fr) = (Errors::default(), Errors::default());
    // fr collects the free-running figures, which are not held to a budget.
    let out = cases::run_measured(&case, &mut pc, &mut fr, measure).expect("a valid configuration");
    assert!(out.desync.is_none(), "{:?}", out.desync);
    let b = Budget::load().unwrap();
    let limits = if validated {
        &b.validated.per_cycle
    } else {
        &b.envelope.per_cycle
    };
    if let Err(over) = budget::check(&pc, limits) {
        panic!("{class:?} per cycle {over}");
    }
});

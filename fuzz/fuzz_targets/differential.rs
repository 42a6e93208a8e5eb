//! Valid inputs through both engines: a configuration (chosen by a seed)
//! from the envelope or, when `validated`, from all that validation
//! accepts, and a command sequence. The engines take every discrete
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
use xcheck::budget::{self, Budget};
use xcheck::cases::{self, Measure};
use xcheck::compare::{Errors, Quantity, LSB};

#[derive(Arbitrary, Debug)]
struct Input {
    seed: u64,
    validated: bool,
    steps: Vec<(u8, [i16; 3], u8)>,
}

fuzz_target!(|input: Input| {
    let case = cases::fuzz_case(input.seed, &input.steps, input.validated);
    let (measure, class) = if input.validated {
        (Measure::Walkable, "validated")
    } else {
        (Measure::Scaled, "envelope")
    };
    let (mut pc, mut fr) = (Errors::default(), Errors::default());
    // fr collects the free-running figures, which are not held to a budget.
    let out = cases::run_measured(&case, &mut pc, &mut fr, measure).expect("a valid configuration");
    assert!(out.desync.is_none(), "{:?}", out.desync);
    let b = Budget::load().unwrap();
    let limits = if input.validated {
        &b.validated.per_cycle
    } else {
        &b.envelope.per_cycle
    };
    for q in Quantity::ALL {
        let p = pc.get(q).max();
        assert!(
            p <= budget::si(limits, q) + 1e-12,
            "{class} per cycle {} {} LSB",
            q.key(),
            p / LSB
        );
    }
});

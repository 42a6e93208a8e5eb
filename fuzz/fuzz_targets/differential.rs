//! Valid inputs through both engines: a configuration from the envelope
//! (chosen by a seed) and a command sequence; the difference stays within
//! xcheck/budget.toml's envelope class.
#![no_main]
use arbitrary::Arbitrary;
use libfuzzer_sys::fuzz_target;
use xcheck::budget::{self, Budget};
use xcheck::cases::{self, Action, Case, Rng, Step};
use xcheck::compare::{Errors, Quantity, LSB};

#[derive(Arbitrary, Debug)]
struct Input {
    seed: u64,
    steps: Vec<(u8, [i16; 3], u8)>,
}

fuzz_target!(|input: Input| {
    let config = cases::config(&mut Rng::new(input.seed));
    let mut steps = vec![Step { action: Action::Start, command: [0, 0, 0], ticks: 7 }];
    for (a, c, t) in input.steps.iter().take(16) {
        steps.push(Step {
            action: match a % 8 {
                0 => Action::Stop,
                1 => Action::Start,
                _ => Action::None,
            },
            // Up to 2 m/s, 2 rad/s: beyond every limit of the envelope.
            command: c.map(|v| i32::from(v) * 4),
            ticks: u16::from(*t),
        });
    }
    let case = Case { config, steps };
    let (mut pc, mut fr) = (Errors::default(), Errors::default());
    let out = cases::run_scaled(&case, &mut pc, &mut fr, true).expect("a valid configuration");
    assert!(out.desync.is_none(), "{:?}", out.desync);
    let b = Budget::load().unwrap();
    for q in Quantity::ALL {
        let (p, f) = (pc.get(q).max(), fr.get(q).max());
        assert!(p <= budget::si(&b.envelope.per_cycle, q) + 1e-12, "per cycle {} {} LSB", q.key(), p / LSB);
        assert!(f <= budget::si(&b.envelope.free_running, q) + 1e-12, "free {} {} LSB", q.key(), f / LSB);
    }
});

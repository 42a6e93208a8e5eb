//! Every plan and tick of gait-fixed within the cost maxima of
//! `xcheck/budget.toml` (`[cost]`, which says how each is derived from the
//! code), over random command streams (`gait_golden::stream`, the
//! generator the chips' stream firmware uses: commands up to ten times
//! the limits with their signs drawn afresh, starts and stops at every
//! phase) on the Drake robot, on configurations from all that validation
//! accepts, and on the chips' own streams. `GAIT_PROPTEST_CASES` cases
//! (default 48) of each.

use gait_fixed::count::Counts;
use gait_golden::stream::Stream;
use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed};
use xcheck::crosscheck::budget::Budget;
use xcheck::crosscheck::cases::{self, Case, Rng};

fn config() -> Config {
    let cases = std::env::var("GAIT_PROPTEST_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(48);
    Config {
        cases,
        rng_seed: RngSeed::Fixed(20_261_216),
        ..Config::default()
    }
}

fn within(what: &str, got: Counts, max: Counts) -> Result<(), TestCaseError> {
    prop_assert!(
        got.products <= max.products
            && got.table_reads <= max.table_reads
            && got.sin_cos <= max.sin_cos,
        "{what}: {got:?} over the budget's {max:?}"
    );
    Ok(())
}

fn check(case: &Case) -> Result<(), TestCaseError> {
    let b = Budget::load().unwrap().cost;
    let cost = xcheck_cost::walk(case).unwrap();
    within(
        "plan_command",
        cost.plan_command.counts,
        b.plan_command.counts(),
    )?;
    within("margins", cost.margins.counts, b.margins.counts())?;
    within("plan", cost.plan.counts, b.plan.counts())?;
    within("tick", cost.tick.counts, b.tick.counts())?;
    within(
        "planning tick",
        cost.planning_tick.counts,
        b.planning_tick.counts(),
    )?;
    Ok(())
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn drake_plans_and_ticks_within_the_cost_maxima(seed in any::<u32>(), far in 1u32..=10) {
        check(&cases::stream_case(None, seed, far))?;
    }

    #[test]
    fn validated_plans_and_ticks_within_the_cost_maxima(seed in any::<u64>(), far in 1u32..=10) {
        check(&cases::stream_case(Some(seed), seed as u32, far))?;
    }
}

/// The streams the chips time (`xcheck/targets/avr/src/bin/stream-*.rs`):
/// the same segments, each held to the maxima.
#[test]
fn the_chips_streams_within_the_cost_maxima() {
    for (name, config) in gait_golden::stream::CONFIGS {
        let steps = Stream::new(&config, gait_golden::stream::SEED, 10)
            .take(6000)
            .collect();
        let case = Case {
            config,
            steps,
            decimal: None,
        };
        if let Err(e) = check(&case) {
            panic!("{name}: {e}");
        }
    }
}

/// The walks that reach each piece's maximum: the chips' Drake stream a
/// candidate plan's and the walk of seed 0 drawn as here the tick's, each
/// exactly, so a product added on their longest path fails here (and one
/// taken off it says the maxima can come down), whatever the random cases
/// above happen to draw. The margins' maximum is an upper bound derived
/// piece by piece (budget.toml; the joints' speeds' longest plan, a stop
/// right after the start step turning at 32 ticks a step, is not one the
/// streams draw): the chips' fine stream (32 ticks a step) reaches 66 %
/// of its products (70 % when the bound was written). A plan's maximum is eighteen of each piece,
/// checked below.
#[test]
fn the_longest_paths_reach_the_maxima_exactly() {
    let b = Budget::load().unwrap().cost;
    let stream = |k: usize| {
        let (_, config) = gait_golden::stream::CONFIGS[k];
        let steps = Stream::new(&config, gait_golden::stream::SEED, 10)
            .take(3000)
            .collect();
        xcheck_cost::walk(&Case {
            config,
            steps,
            decimal: None,
        })
        .unwrap()
    };
    assert_eq!(stream(0).plan_command.counts, b.plan_command.counts());
    let fine = stream(3).margins.counts;
    let most = b.margins.counts();
    assert!(
        fine.products <= most.products
            && 20 * fine.products >= 13 * most.products
            && fine.table_reads <= most.table_reads
            && fine.sin_cos <= most.sin_cos,
        "{fine:?} of {most:?}"
    );
    let mut rng = Rng::new(0);
    let config = gait_fixed::Config::drake();
    let steps = cases::steps_beyond(&mut rng, &config, 16, 60, 1.0);
    let walk = xcheck_cost::walk(&Case {
        config,
        steps,
        decimal: None,
    })
    .unwrap();
    assert_eq!(walk.tick.counts, b.tick.counts());
}

/// The plan's maxima are what eighteen candidates and their margins may
/// take, and a planning tick adds the first sample's 15 products and 10
/// table reads to them: budget.toml's figures follow from its pieces.
#[test]
fn the_plan_maxima_follow_from_the_pieces() {
    let b = Budget::load().unwrap().cost;
    let (c, m, p, t) = (b.plan_command, b.margins, b.plan, b.planning_tick);
    assert_eq!(p.products, 18 * (c.products + m.products));
    assert_eq!(p.table_reads, 18 * (c.table_reads + m.table_reads));
    assert_eq!(p.sin_cos, 18 * (c.sin_cos + m.sin_cos));
    assert_eq!(
        (t.products, t.table_reads, t.sin_cos),
        (p.products + 15, p.table_reads + 10, p.sin_cos)
    );
}

/// The golden scenarios never take a candidate's longest path: their
/// first candidates stay under the 106 products of [cost] (a walking
/// cycle turning, both feet moved by the gap limit), which is why the
/// chips also run the random stream.
#[test]
fn the_golden_scenarios_stop_short_of_the_longest_path() {
    let b = Budget::load().unwrap().cost;
    let most = gait_golden::SCENARIOS
        .iter()
        .map(|sc| {
            let case = Case {
                config: gait_golden::config(),
                steps: sc.segments.to_vec(),
                decimal: None,
            };
            xcheck_cost::walk(&case)
                .unwrap()
                .plan_command
                .counts
                .products
        })
        .max()
        .unwrap();
    assert!(most < b.plan_command.products, "{most}");
}

/// The counts `cargo xcheck report --targets` turns into the chips' bound
/// per plan (`xcheck::ci::bound`) are of the plans the firmware times: as
/// many golden plans as the golden vectors print, and each stream's
/// planned length, within the plan maxima.
#[test]
fn the_chip_plans_are_the_firmware_plans() {
    let all = xcheck_cost::chip_plans();
    let printed: usize = gait_golden::SCENARIOS
        .iter()
        .map(|sc| {
            let path = format!(
                "{}/../../gait-golden/vectors/{}.txt",
                env!("CARGO_MANIFEST_DIR"),
                sc.name
            );
            let text = std::fs::read_to_string(path).unwrap();
            text.lines()
                .filter(|l| l.starts_with(gait_golden::protocol::PLAN))
                .count()
        })
        .sum();
    assert_eq!(all[0].0, "golden");
    assert_eq!(all[0].1.len(), printed);
    let most = Budget::load().unwrap().cost.plan.products;
    for (k, (name, _)) in gait_golden::stream::CONFIGS.iter().enumerate() {
        let (walk, counted) = &all[k + 1];
        assert_eq!(walk, &format!("stream {name}"));
        assert!(counted.len() >= gait_golden::stream::PLANS[k] as usize);
        assert!(counted.iter().all(|c| c.products <= most));
    }
}

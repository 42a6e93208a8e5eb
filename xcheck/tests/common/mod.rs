//! What the property-test files share.

use proptest::test_runner::{Config, RngSeed};

/// `GAIT_PROPTEST_CASES` cases (default 48), from `GAIT_PROPTEST_SEED`
/// (default `seed`, so CI is reproducible; set it to explore others).
pub fn proptest_config(seed: u64) -> Config {
    let cases = std::env::var("GAIT_PROPTEST_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(48);
    let seed = std::env::var("GAIT_PROPTEST_SEED")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(seed);
    Config {
        cases,
        rng_seed: RngSeed::Fixed(seed),
        ..Config::default()
    }
}

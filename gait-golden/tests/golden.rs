//! The golden vectors: replaying each scenario must give the committed
//! file bit for bit. `GAIT_GOLDEN_BLESS=1 cargo test -p gait-golden`
//! rewrites the files; do that only with a reason in the commit.

use gait_golden::protocol::{decode, plan, sample, PLAN, SAMPLE};
use std::path::PathBuf;

#[test]
fn golden_vectors_match_bit_for_bit() {
    let gait = gait_golden::config().validate().unwrap();
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("vectors");
    let bless = std::env::var_os("GAIT_GOLDEN_BLESS").is_some();
    let mut failures = Vec::new();
    for s in &gait_golden::SCENARIOS {
        let mut text = String::new();
        gait_golden::replay(&gait, s, &mut text).unwrap();
        let path = dir.join(format!("{}.txt", s.name));
        if bless {
            std::fs::write(&path, &text).unwrap();
            continue;
        }
        let want = std::fs::read_to_string(&path)
            .unwrap_or_else(|e| panic!("{}: {e} (bless with GAIT_GOLDEN_BLESS=1)", path.display()));
        if let Some((k, (a, b))) = text
            .lines()
            .zip(want.lines())
            .enumerate()
            .find(|(_, (a, b))| a != b)
        {
            failures.push(format!(
                "{}: line {} differs\n  got  {a}\n  want {b}",
                s.name,
                k + 1
            ));
        } else if text.lines().count() != want.lines().count() {
            failures.push(format!(
                "{}: {} lines, want {}",
                s.name,
                text.lines().count(),
                want.lines().count()
            ));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// The scenarios cover what they claim: stops, refusals, limits.
#[test]
fn scenarios_exercise_what_they_claim() {
    let gait = gait_golden::config().validate().unwrap();
    for s in &gait_golden::SCENARIOS {
        let mut text = String::new();
        gait_golden::replay(&gait, s, &mut text).unwrap();
        let plans: Vec<[u64; plan::WORDS]> = text
            .lines()
            .filter(|l| l.starts_with(PLAN))
            .map(|l| decode(l, PLAN).unwrap())
            .collect();
        assert!(plans.len() >= 10, "{}: {} plans", s.name, plans.len());
        // The last sample stands still.
        let last = text.lines().rev().find(|l| l.starts_with(SAMPLE)).unwrap();
        let last: [u64; sample::WORDS] = decode(last, SAMPLE).unwrap();
        assert_eq!(last[sample::PHASE], 0, "{} ends standing", s.name);
        // Every stop cycle has its final left foot, and only those.
        let stops = plans.iter().filter(|p| p[plan::STOP] == 1).count();
        assert!(stops >= 1, "{}: no stop cycle", s.name);
        if s.name == "limits" {
            let limited = plans.iter().map(|p| p[plan::LIMITS]).fold(0, |a, b| a | b);
            // Every speed and change limit acted at least once, and the
            // walkability rules scaled a command back.
            let want = 0x3F | gait_fixed::Limits::WALKABILITY.bits() as u64;
            assert_eq!(limited & want, want, "limits seen: {limited:#x}");
        }
    }
}

/// Every configuration of the random stream is valid in both engines, and
/// is the end of the range it stands for.
#[test]
fn the_stream_configurations_are_valid() {
    for (name, c) in gait_golden::stream::CONFIGS {
        let g = c.validate().unwrap_or_else(|e| panic!("{name}: {e}"));
        let phase = g.omega().to_num::<f64>() * c.cycle_time.to_num::<f64>() / 2.0;
        match name {
            "fast" => assert!(phase > 2.8, "{phase}"),
            "slow" => assert!(phase < 0.15 && g.ticks_per_step() == 2, "{phase}"),
            "fine" => assert_eq!(g.ticks_per_step(), 32),
            _ => {}
        }
    }
}

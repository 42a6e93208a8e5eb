//! The golden vectors: replaying each scenario must give the committed
//! file bit for bit. `GAIT_GOLDEN_BLESS=1 cargo test -p gait-golden`
//! rewrites the files; do that only with a reason in the commit.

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
        let plans = text.lines().filter(|l| l.starts_with('P')).count();
        assert!(plans >= 10, "{}: {plans} plans", s.name);
        // The last sample stands still.
        let last = text.lines().rev().find(|l| l.starts_with('S')).unwrap();
        let flags = u32::from_str_radix(last.split(' ').nth(2).unwrap(), 16).unwrap();
        assert_eq!(flags & 0xF, 0, "{} ends standing", s.name);
        if s.name == "limits" {
            let limited = text
                .lines()
                .filter(|l| l.starts_with('P'))
                .map(|l| u32::from_str_radix(l.rsplit(' ').next().unwrap(), 16).unwrap() & 0xFF)
                .fold(0, |a, b| a | b);
            // Every speed, change and gap limit acted at least once.
            assert_eq!(limited & 0x7F, 0x7F, "limits seen: {limited:#x}");
        }
    }
}

//! The `walk` tool end to end: scenario errors name their line, every
//! example scenario runs, and the output files carry the promised headers.

use xcheck::output::{CYCLES_HEADER, FOOTSTEPS_HEADER, SAMPLES_HEADER};
use xcheck::scenario::Scenario;
use xcheck::walk::{load, walk, EngineKind};

fn line_of_error(text: &str) -> (Option<usize>, String) {
    let e = Scenario::parse(text).unwrap_err();
    (e.line, e.to_string())
}

#[test]
fn malformed_scenarios_name_the_line_and_the_problem() {
    let (line, msg) = line_of_error("name = \"x\"\n[[segment]]\ncycles = \"ten\"\n");
    assert_eq!(line, Some(3), "{msg}");
    let (line, msg) =
        line_of_error("[[segment]]\naction = \"start\"\n[[segment]]\nforward = 0.1\n");
    assert_eq!(line, Some(3), "{msg}");
    assert!(msg.contains("cycles"), "{msg}");
    let (line, msg) = line_of_error("[[segment]]\ncycles = 2\nforwrd = 0.1\n");
    assert_eq!(line, Some(3), "{msg}");
    assert!(msg.contains("forwrd"), "{msg}");
    let (_, msg) = line_of_error("[[segment]]\ncycles = 2\nforward = nan\n");
    assert!(msg.contains("forward is not a finite number"), "{msg}");
    let (line, msg) = line_of_error("\n[config]\ntick = 0.02\n");
    assert_eq!(line, Some(2), "{msg}");
    assert!(msg.contains("tick"), "{msg}");
    let (_, msg) = line_of_error("[[segment]]\naction = \"dance\"\n");
    assert!(msg.contains("dance"), "{msg}");
    let (_, msg) = line_of_error("[[segment]\n");
    assert!(msg.starts_with("line 1"), "{msg}");
    let (_, msg) = line_of_error("[[segment]]\ncycles = 4000000000\n");
    assert!(msg.contains("cycles"), "{msg}");
}

#[test]
fn refused_requests_name_the_segment() {
    let text = "[[segment]]\naction = \"stop\"\n";
    let s = Scenario::parse(text).unwrap();
    let err = xcheck::walk::record(&s, EngineKind::F64).unwrap_err();
    assert!(err.starts_with("line 1: segment 1"), "{err}");
    assert!(err.contains("standing"), "{err}");
}

#[test]
fn example_scenarios_all_walk_and_return_to_standing() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios");
    let mut n = 0;
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        let s = load(Some(&path)).unwrap();
        let rec = xcheck::walk::record(&s, EngineKind::F64).unwrap();
        let last = rec.samples.last().unwrap();
        assert_eq!(last.phase, gait_f64::Phase::Standing, "{}", path.display());
        assert_eq!(last.com.velocity, gait_f64::Vec2::ZERO);
        n += 1;
    }
    assert!(n >= 4);
}

#[test]
fn fira_sprint_reaches_three_metres_and_comes_back() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/fira-sprint.toml");
    let rec = xcheck::walk::record(&load(Some(&path)).unwrap(), EngineKind::F64).unwrap();
    let far = rec
        .samples
        .iter()
        .map(|s| s.com.position.x)
        .fold(f64::MIN, f64::max);
    let end = rec.samples.last().unwrap().com.position.x;
    assert!(far > 2.95 && far < 3.2, "{far}");
    assert!(end.abs() < 0.15, "{end}");
}

#[test]
fn walk_writes_the_five_files_with_their_headers() {
    let out = std::env::temp_dir().join(format!("xcheck-walk-{}", std::process::id()));
    let summary = walk(None, EngineKind::F64, &out).unwrap();
    let read = |n: &str| std::fs::read_to_string(out.join(n)).unwrap();
    let samples = read("samples.csv");
    let footsteps = read("footsteps.csv");
    let cycles = read("cycles.csv");
    assert_eq!(samples.lines().next(), Some(SAMPLES_HEADER));
    assert_eq!(footsteps.lines().next(), Some(FOOTSTEPS_HEADER));
    assert_eq!(cycles.lines().next(), Some(CYCLES_HEADER));
    assert_eq!(cycles.lines().count() - 1, summary.cycles);
    // Two standing feet, two stances a cycle, one final left foot a stop.
    let stops = cycles.lines().filter(|l| l.contains(",stop,")).count();
    assert_eq!(stops, 2);
    assert_eq!(
        footsteps.lines().count() - 1,
        2 + 2 * summary.cycles + stops
    );
    let ticks = samples.lines().count() - 1;
    assert!((ticks as f64 * 0.025 - summary.duration).abs() < 1e-9);
    for n in ["walk.svg", "timeline.svg"] {
        let svg = read(n);
        assert!(svg.starts_with("<svg") && svg.contains("polyline"), "{n}");
    }
    std::fs::remove_dir_all(out).unwrap();
}

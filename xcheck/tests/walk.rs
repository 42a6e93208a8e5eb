//! The `walk` tool end to end: scenario errors name their line, every
//! example scenario runs, and the output files carry the promised headers.

use xcheck::crosscheck::walkable;
use xcheck::walk::output::{CYCLES_HEADER, FOOTSTEPS_HEADER, SAMPLES_HEADER};
use xcheck::walk::scenario::Scenario;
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
    let (line, msg) = line_of_error("\n[config]\ncycle_time = 0.5\ntick = 0.02\n");
    assert_eq!(line, Some(4), "{msg}");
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
    let err = xcheck::walk::record(&s, EngineKind::F64)
        .unwrap_err()
        .to_string();
    assert!(err.starts_with("line 2: segment 1"), "{err}");
    assert!(err.contains("standing"), "{err}");
    // The walk tool names the file too.
    let dir = scratch("refusal");
    let file = dir.join("stop-first.toml");
    std::fs::write(&file, text).unwrap();
    let err = walk(Some(file.clone()), EngineKind::F64, &dir.join("out"))
        .unwrap_err()
        .to_string();
    assert!(
        err.starts_with(&format!("{}: line 2: segment 1", file.display())),
        "{err}"
    );
    std::fs::remove_dir_all(dir).unwrap();
}

/// A fresh folder under the system's temporary folder.
fn scratch(what: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("xcheck-{what}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Each message names the line of the field at fault, not its table's
/// header; an empty scenario, no cycles and a control character in the
/// name are refused with a message.
#[test]
fn messages_name_the_field_line_and_say_what_is_missing() {
    let (line, msg) = line_of_error(
        "[config]\ncycle_time = 0.5\n\ncom_height = 9\n[[segment]]\naction = \"start\"\n",
    );
    assert_eq!(line, Some(4), "{msg}");
    assert!(msg.contains("com_height is outside"), "{msg}");
    let (line, msg) = line_of_error(
        "[[segment]]\naction = \"start\"\n[[segment]]\nforward = 0.1\ncycles = 2\nside = inf\n",
    );
    assert_eq!(line, Some(6), "{msg}");
    let (line, msg) = line_of_error("[[segment]]\naction = \"start\"\n\ncycles = 3\n");
    assert_eq!(line, Some(4), "{msg}");
    assert!(msg.contains("take no `cycles`"), "{msg}");
    let (line, msg) = line_of_error("[config]\nyaw_split = \"third\"\n");
    assert_eq!(line, Some(2), "{msg}");
    let (line, msg) = line_of_error("[config]\nfoot_size = 0.1\n");
    assert_eq!(line, Some(2), "{msg}");
    assert!(msg.contains("foot_size"), "{msg}");
    let (line, msg) = line_of_error("name = \"x\"\n");
    assert_eq!(line, None);
    assert!(msg.contains("no [[segment]]"), "{msg}");
    let (line, msg) = line_of_error("[[segment]]\naction = \"start\"\n[[segment]]\ncycles = 0\n");
    assert_eq!(line, Some(4), "{msg}");
    assert!(msg.contains("cycles must be from 1"), "{msg}");
    let (line, msg) = line_of_error("name = \"a\\u0000b\"\n[[segment]]\naction = \"start\"\n");
    assert_eq!(line, Some(1), "{msg}");
    assert!(msg.contains("control character"), "{msg}");
}

/// MAX_CYCLES bounds the whole walk: a stop's ramp counts. Walking 9,999
/// cycles at full speed with a change limit of 0.001 m/s a cycle leaves
/// a ramp of 300 cycles, which goes over.
#[test]
fn the_cycle_limit_counts_the_stops() {
    let text = "[config]\nmax_forward_change = 0.001\n[[segment]]\naction = \"start\"\nforward = 0.3\n[[segment]]\ncycles = 9998\nforward = 0.3\n[[segment]]\naction = \"stop\"\n";
    let s = Scenario::parse(text).unwrap();
    let err = xcheck::walk::record(&s, EngineKind::Fixed)
        .unwrap_err()
        .to_string();
    assert!(err.contains("runs over 10000 cycles"), "{err}");
    assert!(err.starts_with("line 10: segment 3"), "{err}");
}

/// Parsing is linear: 20,000 segments (about 0.6 MB) parse in well under a
/// second's worth of work, and a file over the size limit, a FIFO or a
/// device is refused without blocking.
#[test]
fn large_and_special_files_are_refused_quickly() {
    let mut text = String::from("[[segment]]\naction = \"start\"\n");
    for _ in 0..20_000 {
        text.push_str("[[segment]]\ncycles = 1\nforward = 0.1\n");
    }
    let err = Scenario::parse(&text).unwrap_err();
    assert!(err.to_string().contains("runs over 10000 cycles"), "{err}");
    // The 10,000th walking segment is the one over: its `cycles` line.
    assert_eq!(err.line, Some(4 + 3 * 9_999));
    let dir = scratch("large");
    let big = dir.join("big.toml");
    std::fs::write(
        &big,
        " ".repeat(xcheck::walk::scenario::MAX_BYTES as usize + 1),
    )
    .unwrap();
    let err = load(Some(&big)).unwrap_err().to_string();
    assert!(
        err.contains("big.toml") && err.contains("longer than"),
        "{err}"
    );
    let err = load(Some(std::path::Path::new("/dev/zero")))
        .unwrap_err()
        .to_string();
    assert!(err.contains("not a regular file"), "{err}");
    let fifo = dir.join("fifo");
    if std::process::Command::new("mkfifo")
        .arg(&fifo)
        .status()
        .map(|s| s.success())
        .unwrap_or(false)
    {
        let err = load(Some(&fifo)).unwrap_err().to_string();
        assert!(err.contains("not a regular file"), "{err}");
    }
    let err = load(Some(&dir.join("missing.toml")))
        .unwrap_err()
        .to_string();
    assert!(err.contains("missing.toml"), "{err}");
    std::fs::remove_dir_all(dir).unwrap();
}

/// A run writes all its files or none: with a folder where one output
/// goes, the error names it, the earlier outputs stay as they were and no
/// temporary file is left; an --out that is a file is refused by name.
#[test]
fn outputs_are_all_written_or_none() {
    let dir = scratch("atomic");
    std::fs::write(dir.join("samples.csv"), "previous").unwrap();
    std::fs::create_dir(dir.join("walk.svg")).unwrap();
    let err = walk(None, EngineKind::F64, &dir).unwrap_err().to_string();
    assert!(
        err.contains("walk.svg") && err.contains("is a folder"),
        "{err}"
    );
    assert_eq!(
        std::fs::read_to_string(dir.join("samples.csv")).unwrap(),
        "previous"
    );
    let left: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(left.len(), 2, "{left:?}");
    std::fs::remove_dir(dir.join("walk.svg")).unwrap();
    walk(None, EngineKind::F64, &dir).unwrap();
    assert!(std::fs::read_to_string(dir.join("samples.csv"))
        .unwrap()
        .starts_with(SAMPLES_HEADER));
    let left = std::fs::read_dir(&dir).unwrap().count();
    assert_eq!(left, xcheck::walk::OUTPUTS.len());
    let file = dir.join("samples.csv");
    let err = walk(None, EngineKind::F64, &file).unwrap_err().to_string();
    assert!(
        err.contains("samples.csv: exists and is not a folder"),
        "{err}"
    );
    std::fs::remove_dir_all(dir).unwrap();
}

/// The command line: a closed pipe ends it quietly with success; stdout on
/// a full device is an error with a message, never a panic.
#[test]
fn the_command_exits_cleanly_on_closed_and_full_outputs() {
    use std::process::{Command, Stdio};
    let dir = scratch("cli");
    let exe = env!("CARGO_BIN_EXE_xcheck");
    let mut child = Command::new(exe)
        .args(["walk", "--out"])
        .arg(&dir)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take());
    let out = child.wait_with_output().unwrap();
    assert!(out.status.success(), "{out:?}");
    assert!(
        out.stderr.is_empty(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    if let Ok(full) = std::fs::OpenOptions::new().write(true).open("/dev/full") {
        let out = Command::new(exe)
            .args(["walk", "--out"])
            .arg(&dir)
            .stdout(full)
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(1), "{out:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.starts_with("error: stdout:"), "{err}");
    }
    std::fs::remove_dir_all(dir).unwrap();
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
fn walk_writes_its_files_with_their_headers() {
    let out = std::env::temp_dir().join(format!("xcheck-walk-{}", std::process::id()));
    let (summary, _) = walk(None, EngineKind::F64, &out).unwrap();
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
    // joints.csv: the header the issue gives, one row per sample, at the
    // same times, each of the twelve angles a number within half a turn.
    let joints = read("joints.csv");
    assert_eq!(
        joints.lines().next(),
        Some(
            "t,left_hip_yaw,left_hip_roll,left_hip_pitch,left_knee,left_ankle_pitch,left_ankle_roll,\
             right_hip_yaw,right_hip_roll,right_hip_pitch,right_knee,right_ankle_pitch,right_ankle_roll"
        )
    );
    assert_eq!(joints.lines().count(), samples.lines().count());
    for (j, s) in joints.lines().zip(samples.lines()).skip(1) {
        let cells: Vec<&str> = j.split(',').collect();
        assert_eq!(cells.len(), 13);
        assert_eq!(Some(cells[0]), s.split(',').next());
        for c in &cells[1..] {
            let a: f64 = c.parse().unwrap();
            assert!(a.abs() <= std::f64::consts::PI, "{j}");
        }
    }
    // The summary's fastest joint, from joints.csv's rows: the largest
    // change of an angle between two rows over the tick.
    let rows: Vec<Vec<f64>> = joints
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|c| c.parse().unwrap()).collect())
        .collect();
    let mut fastest = (0.0f64, 0usize, 0.0f64);
    for pair in rows.windows(2) {
        for j in 1..13 {
            let v = (pair[1][j] - pair[0][j]).abs() / (pair[1][0] - pair[0][0]);
            if v > fastest.0 {
                fastest = (v, j, pair[1][0]);
            }
        }
    }
    let (speed, joint, at) = summary.fastest_joint.unwrap();
    let header: Vec<&str> = joints.lines().next().unwrap().split(',').collect();
    // joints.csv's angles have 9 decimals: 1e-9 rad a tick is 4e-8 rad/s.
    assert!((speed - fastest.0).abs() < 1e-6, "{speed} vs {fastest:?}");
    assert_eq!(joint, header[fastest.1]);
    assert!((at - fastest.2).abs() < 1e-9, "{at} vs {}", fastest.2);
    // Over Drake's joint speed limit (6 rad/s every joint), which the
    // planner keeps: the same fastest speed as a share of it, at most 1.
    let limit = gait_f64::config::DEFAULT_JOINT_SPEED;
    assert!((summary.fastest_share - fastest.0 / limit).abs() < 1e-6);
    assert!(summary.fastest_share <= 1.0, "{}", summary.fastest_share);
    for n in ["walk.svg", "timeline.svg", "joints.svg"] {
        let svg = read(n);
        assert!(svg.starts_with("<svg") && svg.contains("polyline"), "{n}");
    }
    std::fs::remove_dir_all(out).unwrap();
}

/// Every example scenario walks the same on both engines: tick by tick
/// the same phase and support, plan by plan the same cycle, kind and
/// limits (fira-sprint walked 54 cycles on f64 and 52 on fixed when the
/// reference took its decimals off the grid), to the end or to where the
/// engines' walkability rules take different commands; that must be at an
/// edge (the fixed engine's plan, under the reference engine's rules,
/// walkable within `walkable::TOLERANCE`), and the walks part there, as
/// the cross-check parts them.
#[test]
fn example_scenarios_walk_alike_on_both_engines() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios");
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        let s = load(Some(&path)).unwrap();
        let r = xcheck::walk::record(&s, EngineKind::F64).unwrap();
        let x = xcheck::walk::record(&s, EngineKind::Fixed).unwrap();
        let gait = s.config.validate().unwrap();
        let parting = r
            .plans
            .iter()
            .zip(&x.plans)
            .position(|((_, a), (_, b))| a.command != b.command || a.kind() != b.kind());
        if let Some(i) = parting {
            assert!(i > 0, "{}: the first plans differ", path.display());
            let before = &r.plans[i - 1].1;
            let from = before.successor();
            let least = gait_f64::walkability::pair(&gait, &from, &x.plans[i].1).least();
            assert!(
                least >= -walkable::TOLERANCE,
                "{}: cycle {} parts {least} m from walkable",
                path.display(),
                x.plans[i].1.cycle
            );
        } else {
            assert_eq!(r.plans.len(), x.plans.len(), "{}", path.display());
            assert_eq!(r.samples.len(), x.samples.len(), "{}", path.display());
        }
        let upto = parting.map_or(u32::MAX, |i| r.plans[i].0);
        for (a, b) in r.samples.iter().zip(&x.samples) {
            if a.tick >= upto {
                break;
            }
            assert_eq!(
                (a.phase, a.support),
                (b.phase, b.support),
                "{} tick {}",
                path.display(),
                a.tick
            );
        }
        let plans = parting.unwrap_or(r.plans.len());
        for ((_, a), (_, b)) in r.plans.iter().zip(&x.plans).take(plans) {
            assert_eq!(
                (a.cycle, a.kind(), a.limits),
                (b.cycle, b.kind(), b.limits),
                "{}",
                path.display()
            );
        }
    }
}

/// With the default body, every example scenario's legs reach every foot
/// the walk plans, within every joint's range, on both engines: the
/// forward kinematics of each tick's angles (f64 engine) puts the ankle
/// ankle_height above the sample's foot.
#[test]
fn example_scenarios_keep_every_leg_within_reach_and_range() {
    use gait_f64::leg::{Rot, Vec3};
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios");
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        let s = load(Some(&path)).unwrap();
        let gait = s.config.validate().unwrap();
        let body = gait.config().body;
        let leg = body.leg();
        let x = xcheck::walk::record(&s, EngineKind::Fixed).unwrap();
        let clamped = x
            .poses
            .iter()
            .filter(|p| !(p.left.is_exact() && p.right.is_exact()));
        assert_eq!(clamped.count(), 0, "{}", path.display());
        let r = xcheck::walk::record(&s, EngineKind::F64).unwrap();
        for (sample, pose) in r.samples.iter().zip(&r.poses) {
            let com = Vec3::new(
                sample.com.position.x,
                sample.com.position.y,
                gait.config().com_height,
            );
            let to_world = Rot::z(sample.yaw).then(&Rot::y(body.torso_pitch));
            for (side, foot, leg_pose) in [
                (gait_f64::Side::Left, &sample.left, &pose.left),
                (gait_f64::Side::Right, &sample.right, &pose.right),
            ] {
                assert!(leg_pose.is_exact(), "{}: {leg_pose:?}", path.display());
                let (ankle, _) = leg.forward(body.hip(side), &leg_pose.joints);
                let world = to_world.apply(ankle);
                let want = [
                    foot.position.x - com.x,
                    foot.position.y - com.y,
                    foot.z + leg.ankle_height - com.z,
                ];
                let miss = (world.x - want[0])
                    .hypot(world.y - want[1])
                    .hypot(world.z - want[2]);
                assert!(
                    miss < 1e-9,
                    "{}: {miss} m at tick {}",
                    path.display(),
                    sample.tick
                );
            }
        }
    }
}

/// The scenario's `[config]` takes the body's values under their names,
/// and a body that cannot stand is refused at the line of the value named.
#[test]
fn scenario_configs_take_the_body() {
    use xcheck::walk::scenario::Scenario;
    let s = Scenario::parse("[config]\nthigh = 0.11\nknee_max = 2.0\ntorso_pitch = 0.1\n[[segment]]\naction = \"start\"\n").unwrap();
    assert_eq!(s.config.body.thigh, 0.11);
    assert_eq!(
        s.config.body.joint_range[gait_f64::config::Joint::Knee.index()][1],
        2.0
    );
    assert_eq!(s.config.body.torso_pitch, 0.1);
    let e = Scenario::parse(
        "[config]\ncycle_time = 0.5\nknee_max = 0.5\n[[segment]]\naction = \"start\"\n",
    )
    .unwrap_err();
    assert_eq!(e.line, Some(3), "{e}");
    assert!(
        e.message
            .contains("knee_max leaves out the joint's angle at the nominal stance"),
        "{e}"
    );
}

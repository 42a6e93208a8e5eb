//! Every tick of every walk is walkable, checked by geometry of its own
//! (`xcheck::crosscheck::walkable`: the feet as rotated rectangles, the
//! support polygon and the point-mass ZMP's distance from its edge), not
//! by the planners' rules: over random command streams (commands up to ten
//! times the limits with their signs drawn afresh, starts and stops at
//! every phase: `gait_golden::stream`, the generator the chips run) on the
//! Drake robot and on configurations from all that validation accepts,
//! and on every example scenario. `GAIT_PROPTEST_CASES` cases (default 48)
//! of each property.
//!
//! Every tick's pose is one the legs can take, by each engine's inverse
//! kinematics of its own samples: every foot, on the ground and swinging,
//! within reach and every joint within range, on Drake, on the chips'
//! stream configurations and on configurations from all that validation
//! accepts (what the planner's reach and joint-range rules promise); and
//! from each tick to the next no joint turns faster than its speed limit
//! (`too_fast`, what the joint speed rule promises), the bodies' limits
//! drawn at random with the configurations.
//!
//! The step events of every tick follow the feet (`events_off_the_feet`),
//! in both engines (the cross-check compares their supports, from which
//! the events follow), and no foot's yaw is farther from the COM's than a
//! cycle's largest turn (`feet_turned_past_a_cycle`, what the joint
//! ranges' room assumes).
//!
//! Walkable: the point-mass ZMP at least `zmp_margin` inside the stance
//! foot (in double support, the hull of both feet), and the two footprints
//! at least `min_foot_gap` apart at every tick, both down or one swinging;
//! each within `walkable::TOLERANCE` (the planners' slack, 0.12 mm, and a
//! micrometre of rounding).

use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed};
use xcheck::crosscheck::cases::{self, Case};
use xcheck::crosscheck::compare::Pair;
use xcheck::crosscheck::convert;
use xcheck::crosscheck::walkable;

fn config() -> Config {
    let cases = std::env::var("GAIT_PROPTEST_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(48);
    Config {
        cases,
        rng_seed: RngSeed::Fixed(20_261_215),
        ..Config::default()
    }
}

/// The samples of `case` walked by the f64 engine and by the fixed one.
fn samples(pair: &Pair, case: &Case) -> (Vec<gait_f64::Sample>, Vec<gait_f64::Sample>) {
    let (r, x, _) = walked(pair, case);
    (r, x)
}

/// The samples of `case` walked by both engines, and the fixed engine's
/// poses of its samples.
fn walked(
    pair: &Pair,
    case: &Case,
) -> (
    Vec<gait_f64::Sample>,
    Vec<gait_f64::Sample>,
    Vec<gait_fixed::BodyPose>,
) {
    let mut wr = gait_f64::Walker::new(&pair.reference);
    let mut wx = gait_fixed::Walker::new(&pair.fixed);
    let (mut r, mut x, mut poses) = (Vec::new(), Vec::new(), Vec::new());
    for seg in &case.steps {
        let _ = wr.command(convert::command(seg.command()));
        let _ = match seg.action {
            gait_golden::Action::Walk => Ok(()),
            gait_golden::Action::Start => wr.start(),
            gait_golden::Action::Stop => wr.stop(),
        };
        gait_golden::begin(&mut wx, seg);
        for _ in 0..seg.ticks {
            r.push(wr.tick().sample);
            let s = wx.tick().sample;
            poses.push(pair.fixed.pose(&s));
            x.push(convert::sample(s));
        }
    }
    (r, x, poses)
}

/// The first tick at which a leg cannot take its pose, its foot beyond
/// reach or a joint out of range, on either engine (each engine's own
/// inverse kinematics of its own samples), described.
fn beyond_the_legs(
    pair: &Pair,
    r: &[gait_f64::Sample],
    fixed: &[gait_fixed::BodyPose],
) -> Option<String> {
    for (k, s) in r.iter().enumerate() {
        let p = pair.reference.pose(s);
        let x = &fixed[k];
        let legs = [
            ("f64 left", p.left.is_exact()),
            ("f64 right", p.right.is_exact()),
            ("fixed left", x.left.is_exact()),
            ("fixed right", x.right.is_exact()),
        ];
        for (leg, exact) in legs {
            if !exact {
                return Some(format!("tick {}: the {leg} leg: {p:?} / {x:?}", s.tick));
            }
        }
    }
    None
}

/// The first tick at which a joint turns faster than its speed limit
/// since the tick before, on either engine: the change of each engine's
/// own inverse kinematics of its own samples over the tick (joints.csv's
/// finite difference), against the configured limit, with no tolerance
/// (the planners keep 1/64 of each limit back for rounding).
fn too_fast(pair: &Pair, r: &[gait_f64::Sample], fixed: &[gait_fixed::BodyPose]) -> Option<String> {
    let c = pair.reference.config();
    let tick = pair.reference.tick();
    let names = gait_types::JOINT_COLUMNS;
    let limit = |k: usize| c.body.max_joint_speed[k % 6];
    let f64_angles: Vec<[f64; 12]> = r.iter().map(|s| pair.reference.pose(s).angles()).collect();
    let fixed_angles: Vec<[f64; 12]> = fixed
        .iter()
        .map(|p| p.angles().map(|a| a.to_radians().to_num::<f64>()))
        .collect();
    for (engine, run) in [("f64", &f64_angles), ("fixed", &fixed_angles)] {
        for (k, pair) in run.windows(2).enumerate() {
            for j in 0..12 {
                let speed = gait_f64::yaw::difference(pair[0][j], pair[1][j]).abs() / tick;
                if speed > limit(j) {
                    return Some(format!(
                        "{engine}: tick {}: {} turns at {speed} rad/s, over its {}",
                        r[k + 1].tick,
                        names[j],
                        limit(j)
                    ));
                }
            }
        }
    }
    None
}

/// The first tick of `run` that breaks a promise, described.
fn broken(run: &[gait_f64::Sample], c: &gait_f64::Config) -> Option<String> {
    run.iter().find_map(|s| walkable::broken(s, c))
}

/// The first tick at which `run`'s step events disagree with its feet:
/// a foot lifts only from the ground and lands only from the air; from
/// the tick it lands to the tick before it lifts it stands still with its
/// sole at height 0; and a swing of two ticks or more, with a step height,
/// leaves the ground. (The first tick's feet stand.)
fn events_off_the_feet(run: &[gait_f64::Sample], c: &gait_f64::Config) -> Option<String> {
    use gait_f64::Side;
    let foot = |s: &gait_f64::Sample, side: Side| match side {
        Side::Left => s.left,
        Side::Right => s.right,
    };
    for side in [Side::Left, Side::Right] {
        // (down since, tick it lifted and whether it rose since)
        let mut down: Option<usize> = Some(0);
        let mut up: Option<(usize, bool)> = None;
        for (k, s) in run.iter().enumerate() {
            let e = s.events;
            if e.lifted == Some(side) {
                if down.is_none() {
                    return Some(format!("tick {}: {side:?} lifts in the air", s.tick));
                }
                (down, up) = (None, Some((k, false)));
            }
            if e.landed == Some(side) {
                let Some((lift, rose)) = up else {
                    return Some(format!("tick {}: {side:?} lands on the ground", s.tick));
                };
                if k - lift >= 2 && c.step_height > 0.0 && !rose {
                    return Some(format!("tick {}: {side:?} swung without rising", s.tick));
                }
                (down, up) = (Some(k), None);
            }
            match (down, &mut up) {
                (Some(since), _) => {
                    let (f, then) = (foot(s, side), foot(&run[since], side));
                    if f.z != 0.0 || f.position != then.position {
                        return Some(format!("tick {}: {side:?} moves while down", s.tick));
                    }
                }
                (None, Some((_, rose))) => *rose |= foot(s, side).z > 0.0,
                (None, None) => {}
            }
        }
    }
    None
}

fn check(case: &Case) -> Result<(), TestCaseError> {
    let pair = Pair::of(case).unwrap();
    let c = *pair.reference.config();
    let (r, x, poses) = walked(&pair, case);
    if let Some(b) = beyond_the_legs(&pair, &r, &poses) {
        prop_assert!(false, "{b} in {}", case.describe());
    }
    if let Some(b) = broken(&r, &c) {
        prop_assert!(false, "f64: {b} in {}", case.describe());
    }
    if let Some(b) = broken(&x, &c) {
        prop_assert!(false, "fixed: {b} in {}", case.describe());
    }
    if let Some(b) = too_fast(&pair, &r, &poses) {
        prop_assert!(false, "{b} in {}", case.describe());
    }
    for (engine, run) in [("f64", &r), ("fixed", &x)] {
        if let Some(b) = events_off_the_feet(run, &c) {
            prop_assert!(false, "{engine}: {b} in {}", case.describe());
        }
        if let Some(b) = feet_turned_past_a_cycle(run, &c) {
            prop_assert!(false, "{engine}: {b} in {}", case.describe());
        }
    }
    Ok(())
}

/// The first tick at which a foot's yaw is farther from the COM's than a
/// cycle's largest turn, max_turn T: the joint ranges' room
/// (`joint_room` in either engine) holds the hip's joints to that
/// difference, and the plans do not check it.
fn feet_turned_past_a_cycle(run: &[gait_f64::Sample], c: &gait_f64::Config) -> Option<String> {
    // Two Q16.16 angle roundings of slack.
    let most = c.max_turn * c.cycle_time + 1e-4;
    run.iter().find_map(|s| {
        [s.left, s.right].iter().find_map(|f| {
            let d = gait_f64::yaw::difference(s.yaw, f.yaw).abs();
            (d > most).then(|| format!("tick {}: a foot {d} rad from the COM's yaw", s.tick))
        })
    })
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn drake_walks_are_walkable(seed in any::<u32>(), far in 1u32..=10) {
        check(&cases::stream_case(None, seed, far))?;
    }

    /// The chips' stream configurations, the ends of the envelope with
    /// the Drake body scaled to them, walk within reach too.
    #[test]
    fn stream_configuration_walks_are_walkable(
        which in 1usize..gait_golden::stream::CONFIGS.len(),
        seed in any::<u32>(),
        far in 1u32..=10,
    ) {
        let config = gait_golden::stream::CONFIGS[which].1;
        let steps = gait_golden::stream::Stream::new(&config, seed, far).take(24).collect();
        check(&Case { config, steps, decimal: None })?;
    }

    #[test]
    fn validated_walks_are_walkable(seed in any::<u64>(), far in 1u32..=10) {
        check(&cases::stream_case(Some(seed), seed as u32, far))?;
    }

    /// Bodies of other proportions: a validated configuration's legs
    /// split unevenly between thigh and shank (the same length in all)
    /// and its torso pitched, walked over a random stream; every tick
    /// within reach, range and each joint's speed (what `check` holds),
    /// where validation accepts the body.
    #[test]
    fn other_bodies_walk_within_their_joints(
        seed in any::<u64>(),
        far in 1u32..=10,
        thigh_share in 0.4f64..0.6,
        pitch in prop::sample::select(&[0.0, 0.1, -0.1, 0.2][..]),
    ) {
        let mut case = cases::stream_case(Some(seed), seed as u32, far);
        let c = &mut case.config;
        let leg = c.body.thigh.to_num::<f64>() + c.body.shank.to_num::<f64>();
        c.body.thigh = convert::q(leg * thigh_share);
        c.body.shank = convert::q(leg * (1.0 - thigh_share));
        c.body.torso_pitch = convert::q(pitch);
        prop_assume!(Pair::new(case.config).is_ok());
        check(&case)?;
    }
}

/// Each speed limit validation accepts, forward, side and turn, at either
/// sign and the other two at zero, is reached by both engines' walkers
/// commanded from standing: when `exact`, exactly within the cycles of
/// its change limit's ramp and 400 more; else the f64 engine's command
/// comes within 1 % of the limit or keeps rising (a grid step in every
/// ten cycles) for as long, never stuck below it, and the fixed engine's
/// within 10 %. A robot whose ZMP room is small accelerates slowly (a
/// margin-limited share of the change a cycle); the fixed engine's
/// rounding of the margins, amplified by the foot solve's gains where
/// omega T/2 nears its largest, can hold it a few percent short. Validation's walks (`gait_fixed` `steady`, a closed
/// form of its own in Q67.60) and the planners agree on what the robot
/// can reach. Limits whose ramp alone takes more than 200 cycles are left
/// out (the ramp would be tested).
fn check_limits_reached(c: gait_fixed::Config, exact: bool) -> Result<(), TestCaseError> {
    use gait_fixed::Field;
    let pair = Pair::new(c).unwrap();
    let axes = [
        (Field::MaxForward, Field::MaxForwardChange),
        (Field::MaxSide, Field::MaxSideChange),
        (Field::MaxTurn, Field::MaxTurnChange),
    ];
    for (i, (limit, change)) in axes.into_iter().enumerate() {
        let (l, d) = (c.get(limit).to_bits(), c.get(change).to_bits());
        if l == 0 || l / d.max(1) > 200 {
            continue;
        }
        // Within 1 % (the f64 engine) and 10 % (the fixed one).
        let (short_r, short_x) = if exact { (0, 0) } else { (l / 100, l / 10) };
        for sign in [1, -1] {
            let mut bits = [0; 3];
            bits[i] = sign * l;
            let q = fixed::types::I16F16::from_bits;
            let command = gait_fixed::Command::new(q(bits[0]), q(bits[1]), q(bits[2]));
            let along = |c: [i32; 3]| c[i] * sign;
            let mut wr = gait_f64::Walker::new(&pair.reference);
            let mut wx = gait_fixed::Walker::new(&pair.fixed);
            wr.command(convert::command(command)).unwrap();
            wx.command(command).unwrap();
            wr.start().unwrap();
            wx.start().unwrap();
            let cycles = (l / d.max(1)) as u32 + 400;
            // Per engine: the best command so far and the cycle it came.
            let (mut r, mut x) = ((0, 0), (0, 0));
            let near_r = |best: (i32, u32)| best.0 >= l - short_r;
            let near_x = |best: (i32, u32)| best.0 >= l - short_x;
            let mut n = 0;
            while n < cycles && !(near_r(r) && near_x(x)) {
                if let Some(p) = wr.tick().plan {
                    let p = p.command;
                    let g = |v: f64| convert::q(v).to_bits();
                    let now = along([g(p.forward), g(p.side), g(p.turn)]);
                    if now > r.0 {
                        r = (now, n);
                    }
                    n += 1;
                }
                if let Some(p) = wx.tick().plan {
                    let p = p.command;
                    let now = along([p.forward, p.side, p.turn].map(|v| v.to_bits()));
                    if now > x.0 {
                        x = (now, n);
                    }
                }
                let stuck = |near: bool, best: (i32, u32)| !near && n > best.1 + 10;
                prop_assert!(
                    !(stuck(near_r(r), r) || stuck(near_x(x), x)),
                    "{} {} stuck at {} (f64), {} (fixed) of {} LSB at cycle {n}: {:?}",
                    limit.name(),
                    sign,
                    r.0,
                    x.0,
                    l,
                    c
                );
            }
            if exact {
                prop_assert!(
                    near_r(r) && near_x(x),
                    "{} {} reached {} (f64), {} (fixed) of {} LSB in {n} cycles: {:?}",
                    limit.name(),
                    sign,
                    r.0,
                    x.0,
                    l,
                    c
                );
            }
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn validated_limits_are_reached(seed in any::<u64>()) {
        let mut rng = cases::Rng::new(seed);
        check_limits_reached(cases::config_validated(&mut rng), false)?;
    }
}

proptest! {
    #![proptest_config(config())]

    /// Starting from standing and stopping after stepping in place, at any
    /// tick of the first cycles, plans no step the planner could not make
    /// walkable, in either engine, on all that validation accepts.
    /// Validation proves stepping in place walkable, not the start's swing
    /// nor a stop's from it: this holds them (3,000 configurations, none
    /// unwalkable, when the joint ranges became rules).
    #[test]
    fn starting_and_stopping_in_place_is_walkable(seed in any::<u64>(), at in 0u32..4) {
        let config = cases::config_validated(&mut cases::Rng::new(seed));
        let fixed = config.validate().unwrap();
        let reference = convert::config(&fixed).validate().unwrap();
        let n = 2 * u32::from(reference.ticks_per_step());
        let mut wr = gait_f64::Walker::new(&reference);
        let mut wx = gait_fixed::Walker::new(&fixed);
        wr.start().unwrap();
        wx.start().unwrap();
        let stop = n + at * n / 2 + seed as u32 % n;
        for k in 0..stop + 4 * n {
            if k == stop {
                let _ = (wr.stop(), wx.stop());
            }
            if let Some(p) = wr.tick().plan {
                prop_assert!(!p.limits.contains(gait_f64::Limits::UNWALKABLE), "f64 tick {}", k);
            }
            if let Some(p) = wx.tick().plan {
                prop_assert!(!p.limits.contains(gait_fixed::Limits::UNWALKABLE), "fixed tick {}", k);
            }
        }
    }
}

/// Drake's and the chips' stream configurations reach their limits
/// exactly.
#[test]
fn the_stream_configurations_reach_their_limits() {
    for (name, c) in gait_golden::stream::CONFIGS {
        check_limits_reached(c, true)
            .map_err(|e| format!("{name}: {e}"))
            .unwrap();
    }
}

/// Every example scenario and the built-in demo, on both engines: the
/// walk tool's own records, measured tick by tick.
#[test]
fn the_example_scenarios_are_walkable() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios");
    let mut files: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    files.sort();
    assert!(files.len() >= 8, "{files:?}");
    let mut scenarios: Vec<_> = files
        .iter()
        .map(|f| {
            (
                f.display().to_string(),
                xcheck::walk::load(Some(f)).unwrap(),
            )
        })
        .collect();
    scenarios.push(("the demo".into(), xcheck::walk::load(None).unwrap()));
    for (name, scenario) in scenarios {
        let c = scenario.config.validate().unwrap().config().to_owned();
        for engine in [
            xcheck::walk::EngineKind::F64,
            xcheck::walk::EngineKind::Fixed,
        ] {
            let rec = xcheck::walk::record(&scenario, engine).unwrap();
            if let Some(b) = broken(&rec.samples, &c) {
                panic!("{name}, {engine:?}: {b}");
            }
            let stops = rec
                .plans
                .iter()
                .filter(|(_, p)| p.final_left.is_some())
                .count();
            assert!(stops >= 1, "{name}: no stop");
        }
    }
}

/// How hard a stretch of a walk is: the largest swing-foot acceleration
/// (second differences of the sampled foot, all three axes, over a swing),
/// the largest COM speed, and the largest distance between the two feet
/// while both are down.
#[derive(Debug, Default, Clone, Copy)]
struct Violence {
    swing_accel: f64,
    com_speed: f64,
    spread: f64,
}

impl Violence {
    fn of(run: &[gait_f64::Sample], dt: f64, keep: impl Fn(&gait_f64::Sample) -> bool) -> Violence {
        let mut v = Violence::default();
        for w in run.windows(3) {
            if !w.iter().all(&keep) {
                continue;
            }
            for foot in [
                |s: &gait_f64::Sample| s.left,
                |s: &gait_f64::Sample| s.right,
            ] {
                let (a, b, c) = (foot(&w[0]), foot(&w[1]), foot(&w[2]));
                if b.z > 0.0 {
                    let d2 = |p: f64, q: f64, r: f64| (p - 2.0 * q + r) / (dt * dt);
                    let acc = (d2(a.position.x, b.position.x, c.position.x).powi(2)
                        + d2(a.position.y, b.position.y, c.position.y).powi(2)
                        + d2(a.z, b.z, c.z).powi(2))
                    .sqrt();
                    v.swing_accel = v.swing_accel.max(acc);
                }
            }
            let s = &w[1];
            v.com_speed = v.com_speed.max(s.com.velocity.norm());
            if s.left.z == 0.0 && s.right.z == 0.0 {
                v.spread = v.spread.max((s.left.position - s.right.position).norm());
            }
        }
        v
    }
}

/// The start and the stop are no more violent than walking at the speed
/// limits (item 4 of the walkability issue): on Drake, walking steadily at
/// each speed limit (forward, side, turn, and all three), the start step
/// and the stop (the stop cycle and the start backwards, from full speed
/// forward) reach no higher swing-foot acceleration, COM speed or spread
/// of the feet than the walk, on both engines.
#[test]
fn start_and_stop_are_gentler_than_walking_at_the_limits() {
    let config = gait_fixed::Config::drake();
    let c = config;
    let bits = |v: fixed::types::I16F16| v.to_bits();
    let walk = |command: [i32; 3]| {
        let per = 20u16;
        let steps = vec![
            gait_golden::Segment {
                action: gait_golden::Action::Start,
                command,
                ticks: per,
            },
            gait_golden::Segment {
                action: gait_golden::Action::Walk,
                command,
                ticks: 30 * per,
            },
            gait_golden::Segment {
                action: gait_golden::Action::Stop,
                command,
                ticks: 20 * per,
            },
        ];
        let case = Case {
            config,
            steps,
            decimal: None,
        };
        let pair = Pair::of(&case).unwrap();
        samples(&pair, &case)
    };
    let dt = 0.025;
    let limits = [
        [bits(c.max_forward), 0, 0],
        [0, bits(c.max_side), 0],
        [0, 0, bits(c.max_turn)],
        [bits(c.max_forward), bits(c.max_side), bits(c.max_turn)],
    ];
    for engine in [false, true] {
        let pick = |runs: (Vec<gait_f64::Sample>, Vec<gait_f64::Sample>)| {
            if engine {
                runs.1
            } else {
                runs.0
            }
        };
        let mut walking = Violence::default();
        for command in limits {
            let run = pick(walk(command));
            // Cycles 12-24 of the walk: steady at whatever the rules allow.
            let steady = Violence::of(&run[20 + 12 * 20..20 + 24 * 20], dt, |s| {
                s.phase == gait_f64::Phase::Walking
            });
            walking.swing_accel = walking.swing_accel.max(steady.swing_accel);
            walking.com_speed = walking.com_speed.max(steady.com_speed);
            walking.spread = walking.spread.max(steady.spread);
        }
        let full = pick(walk([bits(c.max_forward), 0, 0]));
        let start = Violence::of(&full, dt, |s| s.phase == gait_f64::Phase::Starting);
        // The stop cycle and the start backwards: the last 2.5 cycles before
        // standing (the ramp down before them is walking, at lower speeds).
        let standing = full
            .iter()
            .rposition(|s| s.phase != gait_f64::Phase::Standing)
            .unwrap();
        let stop = Violence::of(&full[standing - 50..=standing + 1], dt, |_| true);
        for (what, v) in [("start", start), ("stop", stop)] {
            assert!(
                v.swing_accel <= walking.swing_accel
                    && v.com_speed <= walking.com_speed
                    && v.spread <= walking.spread,
                "{what} (fixed: {engine}) {v:?} against walking {walking:?}"
            );
            assert!(
                v.swing_accel > 0.0 && v.com_speed > 0.0 && v.spread > 0.0,
                "{what} {v:?}"
            );
        }
    }
}

//! Physics tests of the whole walker: each compares with the differential
//! equation, a closed form, or a geometric fact, never with the walker's
//! own arithmetic.

use crate::*;
use proptest::prelude::*;
use std::vec::Vec;

struct Run {
    samples: Vec<Sample>,
    plans: Vec<Plan>,
}

/// Drives a walker: `script` is (ticks to run, command, action) segments.
fn drive(gait: &Gait, script: &[(u32, Command, Option<bool>)]) -> Run {
    let mut w = Walker::new(gait);
    let mut run = Run {
        samples: Vec::new(),
        plans: Vec::new(),
    };
    for &(ticks, cmd, action) in script {
        w.command(cmd).unwrap();
        match action {
            Some(true) => w.start().unwrap(),
            Some(false) => w.stop().unwrap(),
            None => {}
        }
        for _ in 0..ticks {
            let t = w.tick();
            run.samples.push(t.sample);
            run.plans.extend(t.plan);
        }
    }
    // Let any stop finish, and record one standing sample.
    while run.samples.last().map(|s| s.phase) != Some(Phase::Standing)
        && run.samples.len() < 100_000
    {
        let t = w.tick();
        run.samples.push(t.sample);
        run.plans.extend(t.plan);
    }
    run
}

fn demo(gait: &Gait) -> Run {
    let c = |f, s, t| Command::new(f, s, t);
    let per = u32::from(gait.ticks_per_cycle());
    drive(
        gait,
        &[
            (5, c(0.0, 0.0, 0.0), None),
            (per * 8, c(0.2, 0.0, 0.0), Some(true)),
            (per * 6, c(0.15, 0.0, 0.6), None),
            (per * 6, c(0.15, 0.0, -0.6), None),
            (per * 6, c(0.0, 0.05, 0.0), None),
            (per * 10, c(0.0, 0.0, 0.0), Some(false)),
            (per * 8, c(-0.15, -0.03, 0.3), Some(true)),
            (per, c(-0.15, 0.0, 0.0), Some(false)),
        ],
    )
}

/// RK4 of x'' = w^2 (x - p) for a fixed pivot p over `h`, in `steps`
/// steps: the physics the engine's closed forms must follow.
pub(crate) fn rk4(s: ComState, pivot: Vec2, omega: f64, h: f64, steps: u32) -> ComState {
    let (mut x, mut v) = (s.position, s.velocity);
    let dt = h / f64::from(steps);
    let a = |x: Vec2| (x - pivot) * (omega * omega);
    for _ in 0..steps {
        let (k1x, k1v) = (v, a(x));
        let (k2x, k2v) = (v + k1v * (dt / 2.0), a(x + k1x * (dt / 2.0)));
        let (k3x, k3v) = (v + k2v * (dt / 2.0), a(x + k2x * (dt / 2.0)));
        let (k4x, k4v) = (v + k3v * dt, a(x + k3x * dt));
        x += (k1x + k2x * 2.0 + k3x * 2.0 + k4x) * (dt / 6.0);
        v += (k1v + k2v * 2.0 + k3v * 2.0 + k4v) * (dt / 6.0);
    }
    ComState::new(x, v)
}

fn is_on(zmp: Vec2, foot: &Foot) -> bool {
    (zmp - foot.position).norm() < 1e-12 && foot.z == 0.0
}

#[test]
fn sanity_figures_of_the_notes() {
    let gait = Config::drake().validate().unwrap();
    // The figures are for the decimal values; the gait has their grid
    // points, H 6.1 µm higher (2.7e-5 of it) and f 3.1e-6 lower, which
    // lowers omega by 1.8e-5 of it (8.2e-5 1/s), omega T/2 by 2.1e-5,
    // cosh by 3.0e-5 and sinh by 3.6e-5.
    assert!((gait.omega() - 4.6221).abs() < 1.4e-4);
    assert!((gait.omega() * 0.25 - 1.15553).abs() < 2.5e-5);
    assert!((gait.cosh() - 1.745299).abs() < 3.5e-5);
    assert!((gait.sinh() - 1.430408).abs() < 4e-5);
    // Straight walk at 0.14 m/s from the steady state.
    let v = Vec2::new(
        end_velocity::forward(&gait, 0.14),
        end_velocity::lateral(&gait, 0.0),
    );
    let cmd = Command::new(0.14, 0.0, 0.0);
    let from = CycleStart {
        cycle: 7,
        state: ComState::new(Vec2::ZERO, v),
        yaw: 0.0,
        command: cmd,
        left: Pose {
            position: Vec2::new(-0.0525, 0.045),
            yaw: 0.0,
        },
        right: Pose {
            position: Vec2::new(-0.0175, -0.045),
            yaw: 0.0,
        },
        after_start: false,
    };
    let p = plan_cycle(&gait, &from, cmd, false);
    assert!(p.limits.is_empty(), "{}", p.limits);
    assert!((p.waypoint.x - 0.07).abs() < 1e-12 && p.waypoint.y.abs() < 1e-12);
    let f = 0.07;
    assert!((p.left.position.x - f / 4.0).abs() < 1e-12);
    assert!((p.right.position.x - 3.0 * f / 4.0).abs() < 1e-12);
    let half = gait.config().foot_separation / 2.0;
    assert!((p.left.position.y - half).abs() < 1e-12);
    assert!((p.right.position.y + half).abs() < 1e-12);
    // NOTES.md rounds these to (0.15520, 0.10840); the closed forms give
    // 0.155242 and 0.108374.
    assert!((p.end_velocity.x - 0.15520).abs() < 1e-4);
    assert!((p.end_velocity.y - 0.10840).abs() < 1e-4);
    assert!((p.end.velocity - p.end_velocity).norm() < 1e-12);
}

#[test]
fn every_cycle_ends_at_its_waypoint_with_its_end_velocity() {
    let gait = Config::drake().validate().unwrap();
    let run = demo(&gait);
    assert!(run.plans.len() > 30, "{}", run.plans.len());
    for p in &run.plans {
        if p.limits.contains(Limits::FOOT_GAP) {
            continue;
        }
        assert!(
            (p.end.position - p.waypoint).norm() < 1e-9,
            "cycle {}",
            p.cycle
        );
        assert!(
            (p.end.velocity - p.end_velocity).norm() < 1e-9,
            "cycle {}",
            p.cycle
        );
    }
    // Consecutive plans chain: each starts where the last ends.
    for w in run.plans.windows(2) {
        if w[0].kind() == CycleKind::Walk && w[1].cycle == w[0].cycle + 1 {
            assert_eq!(w[1].start, w[0].end);
        }
    }
}

/// Between ticks on a stance, the COM obeys x'' = w^2 (x - stance): an RK4
/// integration from each sample reaches the next. This also checks that
/// position and velocity are continuous across every step and cycle
/// boundary, the start's merge and the stop.
#[test]
fn com_follows_the_pendulum_between_ticks() {
    let gait = Config::drake().validate().unwrap();
    let run = demo(&gait);
    let dt = gait.tick();
    let mut checked = 0;
    for w in run.samples.windows(2) {
        let (a, b) = (&w[0], &w[1]);
        let pivot_foot = is_on(a.zmp, &a.left) || is_on(a.zmp, &a.right);
        // The stop's backward start leaves the pendulum for the ellipse
        // between two ticks: no fixed pivot covers that interval.
        let to_ellipse =
            b.phase != Phase::Standing && !(is_on(b.zmp, &b.left) || is_on(b.zmp, &b.right));
        if a.phase == Phase::Standing || !pivot_foot || to_ellipse {
            continue;
        }
        let got = rk4(a.com, a.zmp, gait.omega(), dt, 200);
        assert!(
            (got.position - b.com.position).norm() < 1e-10,
            "tick {}",
            a.tick
        );
        assert!(
            (got.velocity - b.com.velocity).norm() < 1e-9,
            "tick {}",
            a.tick
        );
        checked += 1;
    }
    assert!(checked > 600, "{checked}");
}

/// In double support of the start the COM acceleration is w^2 (x - zmp):
/// the second difference of the positions agrees, and the ZMP stays in the
/// convex hull of both feet.
#[test]
fn start_step_is_smooth_and_its_zmp_is_supported() {
    let gait = Config::drake().validate().unwrap();
    let run = demo(&gait);
    let c = gait.config();
    let dt = gait.tick();
    let mut seen = 0;
    for w in run.samples.windows(3) {
        let b = &w[1];
        if b.support != Support::Double || w.iter().any(|s| s.phase == Phase::Standing) {
            continue;
        }
        // The acceleration jumps where the arc joins the pendulum: compare
        // second differences only within one piece.
        let on_foot = |s: &Sample| is_on(s.zmp, &s.left) || is_on(s.zmp, &s.right);
        if on_foot(&w[0]) != on_foot(&w[2]) {
            continue;
        }
        let second =
            (w[2].com.position - b.com.position * 2.0 + w[0].com.position) * (1.0 / (dt * dt));
        let model = (b.com.position - b.zmp) * (gait.omega() * gait.omega());
        let err = (second - model).norm();
        assert!(
            err < 0.02 * model.norm().max(0.05),
            "tick {} err {err} model {}",
            b.tick,
            model.norm()
        );
        let mut hull = [Vec2::ZERO; 8];
        hull[..4].copy_from_slice(&zmp::foot_corners(
            b.left.position,
            b.left.yaw,
            c.foot_length,
            c.foot_width,
        ));
        hull[4..].copy_from_slice(&zmp::foot_corners(
            b.right.position,
            b.right.yaw,
            c.foot_length,
            c.foot_width,
        ));
        assert!(zmp::in_hull(b.zmp, &hull, 1e-12));
        seen += 1;
    }
    assert!(seen >= 20);
}

/// A swing foot leaves and lands with zero speed and height: one tick away
/// from the ground it has moved only blend(1/n) = 3/n^2 - 2/n^3 of its step
/// and risen only 16 h (1/n)^2 (1 - 1/n)^2, both O(dt^2); it peaks at h.
#[test]
fn swing_feet_lift_and_land_at_rest_and_peak_at_step_height() {
    let gait = Config::drake().validate().unwrap();
    let run = demo(&gait);
    let h = gait.config().step_height;
    let mut swings = 0;
    for side in [0, 1] {
        let foot = |s: &Sample| if side == 0 { s.left } else { s.right };
        let mut peak: f64 = 0.0;
        let mut air: Vec<(Foot, Phase)> = Vec::new();
        let mut lift_from = foot(&run.samples[0]);
        for s in &run.samples {
            let f = foot(s);
            peak = peak.max(f.z);
            assert!(f.z <= h + 1e-15 && f.z >= 0.0);
            if f.z > 0.0 {
                air.push((f, s.phase));
                continue;
            }
            if let (Some(first), Some(last)) = (air.first(), air.last()) {
                // Walking steps swing in T/2, n ticks; the start and the
                // stop in T/4, n/2: either is one more than the ticks in
                // the air.
                let n = (air.len() + 1) as f64;
                let expected = [gait.ticks_per_step(), gait.ticks_per_step() / 2];
                assert!(
                    expected.contains(&(air.len() as u16 + 1)),
                    "{} {:?}",
                    air.len(),
                    first.1
                );
                let s1 = 1.0 / n;
                let step = (f.position - lift_from.position).norm();
                let moved = swing::blend(s1) * step + 1e-12;
                assert!((first.0.position - lift_from.position).norm() <= moved);
                assert!((last.0.position - f.position).norm() <= moved);
                let rise = swing::height(s1, h) + 1e-15;
                assert!(first.0.z <= rise && last.0.z <= rise);
                swings += 1;
            }
            air.clear();
            lift_from = f;
        }
        assert!((peak - h).abs() < 1e-12, "peak {peak}");
    }
    assert!(swings > 60, "{swings}");
}

fn check_gaps(gait: &Gait, plans: &[Plan], previous_right: Pose) {
    let spacing = gait.min_foot_spacing();
    let mut right = previous_right;
    for p in plans {
        let across = Vec2::left_of(p.left.yaw);
        assert!((p.left.position - right.position).dot(across) >= spacing - 1e-12);
        let across = Vec2::left_of(p.right.yaw);
        assert!((p.left.position - p.right.position).dot(across) >= spacing - 1e-12);
        if let Some(fl) = p.final_left {
            let gap = (fl.position - p.right.position).dot(Vec2::left_of(p.right.yaw));
            assert!((gap - gait.config().foot_separation).abs() < 1e-12);
        }
        right = p.right;
    }
}

#[test]
fn feet_keep_the_minimum_gap_in_hard_side_steps_and_turns() {
    let gait = Config::drake().validate().unwrap();
    let per = u32::from(gait.ticks_per_cycle());
    let c = Command::new;
    let run = drive(
        &gait,
        &[
            (per * 6, c(0.0, -0.1, 0.0), Some(true)),
            (per * 6, c(0.0, 0.0, -1.0), None),
            (per * 6, c(0.3, -0.1, 1.0), None),
            (per * 6, c(-0.3, 0.1, -1.0), None),
        ],
    );
    // The planner scales these commands back to what keeps the feet apart.
    assert!(run
        .plans
        .iter()
        .any(|p| p.limits.contains(Limits::WALKABILITY)));
    check_gaps(
        &gait,
        &run.plans,
        Walker::new(&gait).tick().sample.right_pose(),
    );
}

impl Sample {
    fn right_pose(&self) -> Pose {
        Pose {
            position: self.right.position,
            yaw: self.right.yaw,
        }
    }
}

#[test]
fn reversal_takes_the_cycles_the_acceleration_limit_implies() {
    let gait = Config::drake().validate().unwrap();
    let per = u32::from(gait.ticks_per_cycle());
    let c = Command::new;
    let run = drive(
        &gait,
        &[
            (per * 10, c(0.15, 0.0, 0.0), Some(true)),
            (per * 12, c(-0.15, 0.0, 0.0), None),
        ],
    );
    let first_back = run
        .plans
        .iter()
        .position(|p| {
            p.command.forward < crate::config::on_grid(0.15)
                && run.plans[0].command.forward > 0.0
                && p.cycle > 5
        })
        .unwrap();
    let reached = run
        .plans
        .iter()
        .position(|p| p.command.forward <= crate::config::on_grid(-0.15))
        .unwrap();
    let change = gait.config().max_forward_change;
    let needed = libm::ceil(2.0 * crate::config::on_grid(0.15) / change) as usize;
    assert_eq!(reached - first_back + 1, needed);
    // And the COM really walks backwards at the commanded speed afterwards.
    let last = run.plans.last().unwrap();
    let per_cycle = (last.end.position - last.start.position).x;
    assert!((per_cycle + crate::config::on_grid(0.15) * gait.config().cycle_time).abs() < 1e-9);
}

#[test]
fn stop_ends_at_rest_between_the_feet() {
    let gait = Config::drake().validate().unwrap();
    let run = demo(&gait);
    let stops: Vec<_> = run
        .plans
        .iter()
        .filter(|p| p.kind() == CycleKind::Stop)
        .collect();
    assert_eq!(stops.len(), 2);
    for p in stops {
        assert!(p.end.velocity.norm() < 1e-12);
        let fl = p.final_left.unwrap();
        let mid = (fl.position + p.right.position) * 0.5;
        assert!((p.end.position - mid).norm() < 1e-12);
    }
    let last = run.samples.last().unwrap();
    assert_eq!(last.phase, Phase::Standing);
    assert_eq!(last.com.velocity, Vec2::ZERO);
}

#[test]
fn turning_in_place_keeps_the_com_still_at_cycle_ends() {
    let gait = Config::drake().validate().unwrap();
    let per = u32::from(gait.ticks_per_cycle());
    let run = drive(
        &gait,
        &[(per * 12, Command::new(0.0, 0.0, 0.8), Some(true))],
    );
    // The turn the feet allow (walkability scales 0.8 back), once steady.
    let steady: Vec<_> = run
        .plans
        .windows(2)
        .filter(|w| w[0].command == w[1].command && w[1].command.turn > 0.3)
        .map(|w| w[1])
        .collect();
    assert!(steady.len() > 4);
    for p in steady {
        assert!((p.end.position - p.start.position).norm() < 1e-9);
        assert!((p.turn - p.command.turn * gait.config().cycle_time).abs() < 1e-15);
    }
}

#[test]
fn bad_configurations_name_their_field() {
    let bad = |f: fn(&mut Config)| {
        let mut c = Config::drake();
        f(&mut c);
        c.validate().unwrap_err()
    };
    assert_eq!(bad(|c| c.com_height = f64::NAN).field, Field::ComHeight);
    assert_eq!(bad(|c| c.com_height = f64::NAN).reason, Reason::NotFinite);
    assert_eq!(bad(|c| c.cycle_time = -0.5).reason, Reason::OutOfRange);
    assert_eq!(bad(|c| c.tick = 0.02).reason, Reason::TickDoesNotDivideStep);
    assert_eq!(bad(|c| c.tick = 0.02).field, Field::Tick);
    assert_eq!(bad(|c| c.min_foot_gap = 0.05).reason, Reason::FeetTooClose);
    assert_eq!(bad(|c| c.max_turn = 3.5).reason, Reason::TurnPerCycle);
    assert_eq!(bad(|c| c.zmp_margin = 0.008).field, Field::ZmpMargin);
    let msg = std::format!("{}", bad(|c| c.gravity = 0.0));
    assert!(msg.contains("gravity"), "{msg}");
}

/// The nominal stance's point-mass ZMP, |1 - f^2| D/2 from the foot's
/// centre (sec. 1.4), must keep the margin: validation accepts a margin up
/// to W/2 minus that offset and refuses one a tenth of a millimetre more,
/// for omega factors below and above 1. Stepping in place only: a margin
/// so near the edge leaves no room to walk.
#[test]
fn the_zmp_margin_must_fit_the_nominal_stance() {
    for f in [0.5, 0.7, 0.9, 1.0, 1.1, 1.2] {
        let mut c = Config::drake();
        (c.max_forward, c.max_side, c.max_turn) = (0.0, 0.0, 0.0);
        c.omega_factor = f;
        c.foot_separation = 0.07;
        let offset = libm::fabs(1.0 - f * f) * c.foot_separation / 2.0;
        let room = c.foot_width / 2.0 - offset;
        c.zmp_margin = room - 1e-4;
        assert!(c.validate().is_ok(), "f {f} margin {}", c.zmp_margin);
        c.zmp_margin = room + 1e-4;
        let e = c.validate().unwrap_err();
        assert_eq!(
            (e.field, e.reason),
            (Field::ZmpMargin, Reason::ZmpOffNominalStance)
        );
    }
    // No margin keeps the ZMP on the foot when |1 - f^2| D/2 > W/2.
    let mut c = Config::drake();
    c.omega_factor = 1.3;
    c.zmp_margin = 0.0;
    assert_eq!(
        c.validate().unwrap_err().reason,
        Reason::ZmpOffNominalStance
    );
}

#[test]
fn rejected_requests_change_nothing() {
    let gait = Config::drake().validate().unwrap();
    let mut w = Walker::new(&gait);
    assert_eq!(w.stop(), Err(WalkError::NotMoving));
    w.command(Command::new(0.1, 0.0, 0.0)).unwrap();
    w.start().unwrap();
    for _ in 0..37 {
        w.tick();
    }
    let before = w.clone();
    assert_eq!(
        w.command(Command::new(f64::NAN, 0.0, 0.0)),
        Err(WalkError::NotFinite(Axis::Forward))
    );
    assert_eq!(
        w.command(Command::new(0.0, 0.0, f64::INFINITY)),
        Err(WalkError::NotFinite(Axis::Turn))
    );
    assert_eq!(w.start(), Err(WalkError::AlreadyMoving));
    let mut a = before.clone();
    let mut b = w.clone();
    for _ in 0..300 {
        assert_eq!(a.tick(), b.tick());
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]
    /// Random command sequences with starts and stops: gaps hold, every
    /// unclamped cycle hits its waypoint, nothing is non-finite.
    #[test]
    fn random_walks_keep_their_promises(
        events in proptest::collection::vec((0u32..60, -0.5..0.5f64, -0.2..0.2f64, -1.5..1.5f64, 0u8..6), 1..30)
    ) {
        let gait = Config::drake().validate().unwrap();
        let mut w = Walker::new(&gait);
        let mut plans = Vec::new();
        for (ticks, f, s, t, act) in events {
            w.command(Command::new(f, s, t)).unwrap();
            match act { 0 => { let _ = w.start(); } 1 => { let _ = w.stop(); } _ => {} }
            for _ in 0..ticks {
                let tk = w.tick();
                let s = tk.sample;
                prop_assert!(s.com.position.is_finite() && s.com.velocity.is_finite() && s.zmp.is_finite());
                if let Some(p) = tk.plan {
                    let c = gait.config();
                    prop_assert!(libm::fabs(p.command.forward) <= c.max_forward);
                    prop_assert!(libm::fabs(p.command.side) <= c.max_side);
                    prop_assert!(libm::fabs(p.command.turn) <= c.max_turn);
                    if !p.limits.contains(Limits::FOOT_GAP) {
                        prop_assert!((p.end.position - p.waypoint).norm() < 1e-9);
                    }
                    plans.push(p);
                }
            }
        }
        let spacing = gait.min_foot_spacing();
        for p in &plans {
            let across = Vec2::left_of(p.right.yaw);
            prop_assert!((p.left.position - p.right.position).dot(across) >= spacing - 1e-12);
        }
    }
}

/// Fig. 10: seen from the hip, the swing foot moves back just before it
/// lands, because the hip keeps moving forward while the foot slows to rest;
/// and the hip frame is the body frame (rotating the world by the yaw).
#[test]
fn swing_foot_seen_from_the_body_moves_back_before_landing() {
    let gait = Config::drake().validate().unwrap();
    let per = u32::from(gait.ticks_per_cycle());
    let run = drive(
        &gait,
        &[(per * 10, Command::new(0.2, 0.0, 0.0), Some(true))],
    );
    let n = usize::from(gait.ticks_per_step());
    // A steady second half: the left foot swings; the samples just before
    // landing at the next cycle's first tick.
    let land = run.samples.len() - 1 - (run.samples.len() - 1) % (2 * n);
    let (a, b) = (&run.samples[land - 1], &run.samples[land]);
    assert!(a.left.z > 0.0 && b.left.z == 0.0);
    let (pa, pb) = (gait.pose(a), gait.pose(b));
    assert!(
        pb.left.ankle.x < pa.left.ankle.x,
        "{:?} {:?}",
        pa.left,
        pb.left
    );
    let ankle_height = gait.config().body.ankle_height;
    let above = a.left.z + ankle_height - gait.config().com_height;
    assert!((pa.left.ankle.z - above).abs() < 1e-12);
    // Rotating the walker's frame: the same sample with the world turned.
    let turned = drive(&gait, &[(per * 6, Command::new(0.1, 0.0, 0.5), Some(true))]);
    let s = turned.samples.last().unwrap();
    let h = gait.pose(s).right.ankle;
    let d = s.right.position - s.com.position;
    assert!((Vec2::new(h.x, h.y).norm() - d.norm()).abs() < 1e-12);
    assert!((h.x - d.dot(Vec2::heading(s.yaw))).abs() < 1e-12);
}

/// With the Drake limits written as decimals, a stop from 0.3 m/s plans
/// 0.25, 0.2, 0.15, 0.1, 0.05, then the stop cycle at exactly 0: six
/// cycles, as 0.3 / 0.05 says (off the grid, the ramp left 1.39e-17 m/s
/// and walked one cycle more).
#[test]
fn a_decimal_stop_ramp_lands_on_zero() {
    // Drake's feet at 0.3 m/s (six changes of 0.05), on servos that walk
    // it.
    let mut c = Config::drake();
    c.max_forward = 0.3;
    c.body.max_joint_speed = [12.0; 6];
    let gait = c.validate().unwrap();
    let per = u32::from(gait.ticks_per_cycle());
    let run = drive(
        &gait,
        &[
            (per * 10, Command::new(0.3, 0.0, 0.0), Some(true)),
            (1, Command::new(0.3, 0.0, 0.0), Some(false)),
        ],
    );
    let cruise = gait.config().max_forward;
    let last_cruise = run
        .plans
        .iter()
        .rposition(|p| p.command.forward == cruise)
        .unwrap();
    let ramp: Vec<_> = run.plans[last_cruise + 1..].iter().collect();
    assert_eq!(ramp.len(), 6, "{ramp:?}");
    assert!(ramp[..5].iter().all(|p| p.kind() == CycleKind::Walk));
    assert_eq!(ramp[5].kind(), CycleKind::Stop);
    assert_eq!(ramp[5].command, Command::ZERO);
}

/// A standing position that is not finite, or beyond the range the fixed
/// engine holds, is refused; the walker is never made.
#[test]
fn bad_standing_positions_are_refused() {
    let gait = Config::drake().validate().unwrap();
    let at = |x: f64, y: f64, h: f64| Walker::standing_at(&gait, Vec2::new(x, y), h).err();
    assert_eq!(at(f64::NAN, 0.0, 0.0), Some(WalkError::PositionNotFinite));
    assert_eq!(
        at(0.0, f64::INFINITY, 0.0),
        Some(WalkError::PositionNotFinite)
    );
    assert_eq!(at(0.0, 0.0, f64::NAN), Some(WalkError::PositionNotFinite));
    assert_eq!(at(32_767.9, 0.0, 0.0), Some(WalkError::PositionOutOfRange));
    assert_eq!(at(0.0, -1e300, 0.0), Some(WalkError::PositionOutOfRange));
    let w = Walker::standing_at(&gait, Vec2::new(1000.25, -3.5), 1.0).unwrap();
    let s = w.clone().tick().sample;
    let gap = (s.left.position - s.right.position).norm();
    assert!((gap - gait.config().foot_separation).abs() < 1e-12, "{gap}");
}

/// A push, measured at a cycle boundary: the cycle's COM follows the
/// pendulum from the measured state over the stances already down (RK4
/// against the samples), the next plan starts where that ends, every
/// plan after it keeps the walkability rules or says it cannot, and the
/// walk settles back to its command.
#[test]
fn a_measured_push_is_walked_from_and_recovered() {
    let gait = Config::drake().validate().unwrap();
    let n = u32::from(gait.ticks_per_step());
    let mut w = Walker::new(&gait);
    w.command(Command::new(0.1, 0.0, 0.0)).unwrap();
    w.start().unwrap();
    while !(w.phase() == Phase::Walking && w.planning_input().is_some() && w.clock() > 200) {
        w.tick();
    }
    let predicted = w.planning_input().unwrap().state;
    // A shove forward and to the left at the boundary.
    let push = Vec2::new(0.12, 0.08);
    let start_now = {
        // The state the model has for this tick: the sample's.
        let mut probe = w.clone();
        probe.tick().sample.com
    };
    let measured = ComState::new(start_now.position, start_now.velocity + push);
    w.measured(measured).unwrap();
    let first = w.tick();
    assert_eq!(
        first.sample.com,
        ComState::new(
            Vec2::new(
                config::on_grid(measured.position.x),
                config::on_grid(measured.position.y)
            ),
            Vec2::new(
                config::on_grid(measured.velocity.x),
                config::on_grid(measured.velocity.y)
            ),
        )
    );
    let plan = first.plan.unwrap();
    let left = first.sample.left.position;
    let mut samples = std::vec![first.sample];
    for _ in 1..2 * n {
        samples.push(w.tick().sample);
    }
    let w0 = gait.omega();
    for (i, s) in samples.iter().enumerate().take(n as usize + 1) {
        let t = i as f64 * gait.tick();
        let want = rk4(first.sample.com, left, w0, t, 400);
        assert!((s.com.position - want.position).norm() < 1e-9, "tick {i}");
        assert!((s.com.velocity - want.velocity).norm() < 1e-9, "tick {i}");
    }
    // The plan made at that tick (the next cycle's) starts from where the
    // measured cycle ends, not where the model predicted it would.
    let half = f64::from(n) * gait.tick();
    let mid = rk4(first.sample.com, left, w0, half, 400);
    let end = rk4(mid, samples[n as usize].right.position, w0, half, 400);
    assert!((plan.start.position - end.position).norm() < 1e-9);
    assert!((plan.start.velocity - end.velocity).norm() < 1e-9);
    assert!((end.velocity - predicted.velocity).norm() > 0.05);
    // Walked on: each plan walkable or flagged, and back to 0.1 m/s.
    let mut last = plan;
    for _ in 0..20 * 2 * n {
        let input = w.planning_input();
        if let Some(p) = w.tick().plan {
            let from = last.successor();
            assert_eq!(Some(from), input, "cycle {}", p.cycle);
            let least = crate::walkability::pair(&gait, &from, &p).least();
            assert!(
                least >= -1e-9 || p.limits.contains(Limits::UNWALKABLE),
                "cycle {}: {least}",
                p.cycle
            );
            last = p;
        }
    }
    assert!((last.command.forward - 0.1).abs() < 1e-4 && last.command.side == 0.0);
    // Each cycle starts again at the steady speed it had before the push.
    assert!((last.start.velocity - predicted.velocity).norm() < 1e-9);
}

/// A measured state is taken only at the first tick of a walking cycle,
/// and only finite and in range; a refusal changes nothing.
#[test]
fn measured_states_are_refused_off_the_boundary_and_out_of_range() {
    let gait = Config::drake().validate().unwrap();
    let s = ComState::new(Vec2::ZERO, Vec2::ZERO);
    let mut w = Walker::new(&gait);
    assert_eq!(w.measured(s), Err(WalkError::NotAtCycleBoundary));
    w.command(Command::new(0.1, 0.0, 0.0)).unwrap();
    w.start().unwrap();
    assert_eq!(
        w.measured(s),
        Err(WalkError::NotAtCycleBoundary),
        "the start step"
    );
    while !(w.phase() == Phase::Walking && w.planning_input().is_some()) {
        w.tick();
    }
    let before = w.clone();
    let bad = [
        (
            ComState::new(Vec2::new(f64::NAN, 0.0), Vec2::ZERO),
            WalkError::MeasurementNotFinite,
        ),
        (
            ComState::new(Vec2::ZERO, Vec2::new(0.0, f64::INFINITY)),
            WalkError::MeasurementNotFinite,
        ),
        (
            ComState::new(Vec2::new(4e4, 0.0), Vec2::ZERO),
            WalkError::MeasurementOutOfRange,
        ),
        (
            ComState::new(Vec2::ZERO, Vec2::new(-17.0, 0.0)),
            WalkError::MeasurementOutOfRange,
        ),
    ];
    for (state, e) in bad {
        assert_eq!(w.measured(state), Err(e));
        assert_eq!(std::format!("{w:?}"), std::format!("{before:?}"));
    }
    w.tick();
    assert_eq!(
        w.measured(s),
        Err(WalkError::NotAtCycleBoundary),
        "mid-cycle"
    );
}

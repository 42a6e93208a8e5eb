//! Each module of gait-fixed held to a named bound in LSB against the f64
//! reference (or exact values), and the Q16.16 counterparts of the
//! reference's physics properties.

use fixed::types::I16F16;
use gait_fixed as x;
use proptest::prelude::*;

const LSB: f64 = 1.0 / 65536.0;

fn f(v: I16F16) -> f64 {
    v.to_num()
}

fn pair() -> (x::Gait, gait_f64::Gait) {
    let g = x::Config::drake().validate().unwrap();
    let c = g.config();
    let mut r = gait_f64::Config::drake();
    r.com_height = f(c.com_height);
    r.gravity = f(c.gravity);
    r.omega_factor = f(c.omega_factor);
    r.cycle_time = f(c.cycle_time);
    r.tick = f(c.cycle_time) / f64::from(g.ticks_per_cycle());
    r.foot_separation = f(c.foot_separation);
    r.step_height = f(c.step_height);
    r.foot_length = f(c.foot_length);
    r.foot_width = f(c.foot_width);
    r.min_foot_gap = f(c.min_foot_gap);
    (g, r.validate().unwrap())
}

/// Validation's constants are within 1/2 LSB (plus f64 noise) of the
/// reference's: omega, cosh, sinh and every table entry.
#[test]
fn constants_and_tables_are_within_half_an_lsb() {
    let (g, r) = pair();
    let half = 0.5 * LSB + 1e-12;
    assert!((f(g.omega()) - r.omega()).abs() <= half);
    assert!((f(g.cosh()) - r.cosh()).abs() <= half);
    assert!((f(g.sinh()) - r.sinh()).abs() <= half);
    let t = g.tables();
    let w = r.omega();
    let n = usize::from(g.ticks_per_step());
    for j in 0..=2 * n {
        let tau = j as f64 * r.tick();
        assert!(
            (f(t.cosh[j]) - libm::cosh(w * tau)).abs() <= half,
            "cosh {j}"
        );
        assert!(
            (f(t.sinh_over_omega[j]) - libm::sinh(w * tau) / w).abs() <= half,
            "sinh/w {j}"
        );
        assert!(
            (f(t.omega_sinh[j]) - w * libm::sinh(w * tau)).abs() <= half,
            "w sinh {j}"
        );
        let (y, v, acc) = r.start().lateral(tau);
        assert!((f(t.start_y[j]) - y).abs() <= half, "start y {j}");
        assert!((f(t.start_v[j]) - v).abs() <= half, "start v {j}");
        assert!(
            (f(t.start_zmp[j]) - (y - acc / (w * w))).abs() <= half,
            "start zmp {j}"
        );
    }
    let h = f(g.config().step_height);
    for i in 0..=n {
        let s = i as f64 / n as f64;
        assert!((f(t.blend[i]) - gait_f64::swing::blend(s)).abs() <= half);
        assert!((f(t.height[i]) - gait_f64::swing::height(s, h)).abs() <= half);
    }
    assert!((f(g.start_merge()) - r.start().merge()).abs() <= half);
    assert!((f(g.lateral_speed()) - gait_f64::end_velocity::lateral(&r, 0.0)).abs() <= half);
}

/// sin and cos of binary angles within 1e-8 of libm.
#[test]
fn trig_is_within_1e8() {
    let mut lcg = gait_types::Lcg::new(12345);
    for _ in 0..20_000 {
        let a = lcg.next_u32();
        let (s, c) = x::Angle(a).sin_cos();
        let rad = f64::from(a) * std::f64::consts::TAU / 4_294_967_296.0;
        assert!((s.to_num::<f64>() - libm::sin(rad)).abs() < 1e-8);
        assert!((c.to_num::<f64>() - libm::cos(rad)).abs() < 1e-8);
    }
}

proptest! {
    /// The waypoint and the end velocity within 1 LSB (1.5 for the rotated
    /// velocity) of the reference's, and each cycle ends at its waypoint
    /// to 3 LSB when no position limit acted.
    #[test]
    fn waypoint_and_end_velocity_within_one_lsb(
        fs in -0.3..0.3f64, ss in -0.1..0.1f64, ts in -1.0..1.0f64, yaw in 0u32..u32::MAX,
    ) {
        let (g, r) = pair();
        let q = I16F16::from_num;
        let cmd = x::Command::new(q(fs), q(ss), q(ts));
        let cr = gait_f64::Command::new(f(cmd.forward), f(cmd.side), f(cmd.turn));
        let yr = f64::from(yaw) * std::f64::consts::TAU / 4_294_967_296.0;
        let from = x::CycleStart {
            cycle: 1,
            state: x::ComState::default(),
            yaw: x::Angle(yaw),
            command: cmd,
            left: x::Pose { position: x::Vec2::new(q(-0.05), q(0.045)), yaw: x::Angle(yaw) },
            right: x::Pose { position: x::Vec2::new(q(0.0), q(-0.045)), yaw: x::Angle(yaw) },
            after_start: false,
        };
        // The plan of the command itself, before the walkability rules
        // choose among candidates.
        let p = x::plan::plan_command(&g, &from, cmd, false, true, x::Limits::NONE);
        let wr = gait_f64::waypoint::waypoint(gait_f64::Vec2::ZERO, yr, cr, 0.5);
        prop_assert!((f(p.waypoint.x) - wr.x).abs() <= LSB && (f(p.waypoint.y) - wr.y).abs() <= LSB);
        let vr = gait_f64::end_velocity::world(&r, cr, yr + cr.turn * 0.5);
        prop_assert!((f(p.end_velocity.x) - vr.x).abs() <= 1.5 * LSB);
        prop_assert!((f(p.end_velocity.y) - vr.y).abs() <= 1.5 * LSB);
        if !p.limits.contains(x::Limits::FOOT_GAP) {
            prop_assert!((f(p.end.position.x) - f(p.waypoint.x)).abs() <= 3.0 * LSB);
            prop_assert!((f(p.end.position.y) - f(p.waypoint.y)).abs() <= 3.0 * LSB);
        }
    }
}

fn walk(origin: x::Vec2) -> Vec<x::Sample> {
    let g = x::Config::drake().validate().unwrap();
    let mut w = x::Walker::standing_at(&g, origin, x::Angle(0x1234_5678)).unwrap();
    let q = I16F16::from_num;
    let mut out = Vec::new();
    for (k, cmd) in [(0.2, 0.0, 0.5), (-0.1, 0.05, -1.0), (0.3, -0.1, 0.2)]
        .iter()
        .enumerate()
    {
        w.command(x::Command::new(q(cmd.0), q(cmd.1), q(cmd.2)))
            .unwrap();
        if k == 0 {
            w.start().unwrap();
        }
        for _ in 0..300 {
            out.push(w.tick().sample);
        }
    }
    w.stop().unwrap();
    while w.phase() != x::Phase::Standing {
        out.push(w.tick().sample);
    }
    out
}

/// Everything is computed relative to the cycle start, so a walk 1 km
/// (and 20 km) from the origin is the same walk, bit for bit, shifted.
#[test]
fn a_walk_far_from_the_origin_is_the_same_walk_shifted() {
    let here = walk(x::Vec2::ZERO);
    for km in [1000, -20_000] {
        let off = x::Vec2::new(I16F16::from_num(km), I16F16::from_num(-km / 2));
        let there = walk(off);
        assert_eq!(here.len(), there.len());
        for (a, b) in here.iter().zip(&there) {
            assert_eq!(b.com.position, a.com.position + off);
            assert_eq!(b.com.velocity, a.com.velocity);
            assert_eq!(b.left.position, a.left.position + off);
            assert_eq!(b.right.position, a.right.position + off);
            assert_eq!(b.zmp_point_mass, a.zmp_point_mass + off);
            assert_eq!((b.yaw, b.left.z), (a.yaw, a.left.z));
        }
    }
}

/// The heading accumulates without drift: after 2,000 cycles turning at
/// 1 rad/s the yaw equals the f64 reference's to within 1 LSB.
#[test]
fn yaw_accumulates_without_drift() {
    let (g, r) = pair();
    let mut wx = x::Walker::new(&g);
    let mut wr = gait_f64::Walker::new(&r);
    wx.command(x::Command::new(I16F16::ZERO, I16F16::ZERO, I16F16::ONE))
        .unwrap();
    wr.command(gait_f64::Command::new(0.0, 0.0, 1.0)).unwrap();
    wx.start().unwrap();
    wr.start().unwrap();
    let mut worst: f64 = 0.0;
    for _ in 0..2000 * 20 {
        let (a, b) = (wx.tick().sample, wr.tick().sample);
        let ya = f64::from(a.yaw.0 as i32) * std::f64::consts::TAU / 4_294_967_296.0;
        worst = worst.max(gait_f64::yaw::difference(ya, b.yaw).abs());
    }
    assert!(worst < LSB, "{} LSB", worst / LSB);
}

/// Refused requests change nothing; commands of any bits never panic and
/// keep the feet apart and the commands within the limits.
#[test]
fn refusals_change_nothing_and_wild_commands_are_safe() {
    let g = x::Config::drake().validate().unwrap();
    let mut w = x::Walker::new(&g);
    assert_eq!(w.stop(), Err(x::WalkError::NotMoving));
    w.start().unwrap();
    let before = w.clone();
    assert_eq!(w.start(), Err(x::WalkError::AlreadyMoving));
    assert_eq!(w, before);
    let mut lcg = gait_types::Lcg::new(99);
    for _ in 0..400 {
        let seed = lcg.next_u32();
        let b = |k: u32| I16F16::from_bits(seed.rotate_left(k) as i32);
        w.command(x::Command::new(b(0), b(11), b(22))).unwrap();
        for _ in 0..7 {
            if let Some(p) = w.tick().plan {
                let across = x::vec2::Unit::of(p.right.yaw).left();
                let gap = (p.left.position - p.right.position).along(across);
                assert!(gap >= g.min_foot_spacing() - I16F16::from_bits(4), "{gap}");
                assert!(p.command.forward.abs() <= g.config().max_forward);
            }
        }
    }
}

/// Bad configurations name their field and reason, as in the reference.
#[test]
fn bad_configurations_name_their_field() {
    let bad = |f: fn(&mut x::Config)| {
        let mut c = x::Config::drake();
        f(&mut c);
        c.validate().unwrap_err()
    };
    let e = bad(|c| c.com_height = I16F16::from_num(-1));
    assert_eq!(
        (e.field, e.reason),
        (x::Field::ComHeight, x::Reason::OutOfRange)
    );
    let e = bad(|c| c.tick = I16F16::from_num(0.02));
    assert_eq!(
        (e.field, e.reason),
        (x::Field::Tick, x::Reason::TickDoesNotDivideStep)
    );
    let e = bad(|c| c.min_foot_gap = I16F16::from_num(0.05));
    assert_eq!(
        (e.field, e.reason),
        (x::Field::MinFootGap, x::Reason::FeetTooClose)
    );
    let e = bad(|c| c.zmp_margin = I16F16::from_num(0.008));
    assert_eq!(
        (e.field, e.reason),
        (x::Field::ZmpMargin, x::Reason::ZmpOffNominalStance)
    );
    let e = bad(|c| c.max_turn = I16F16::from_num(3.5));
    assert_eq!(
        (e.field, e.reason),
        (x::Field::MaxTurn, x::Reason::TurnPerCycle)
    );
    let e = bad(|c| c.tick = I16F16::from_num(0.001));
    assert_eq!((e.field, e.reason), (x::Field::Tick, x::Reason::TickCount));
    assert!(e.to_string().contains("tick"));
}

/// A walker cannot be made to stand where its feet would not fit in the
/// Q16.16 range; one that walks there saturates, and the plan says so.
#[test]
fn saturation_at_the_edge_of_the_range_is_refused_or_reported() {
    let mut c = x::Config::drake();
    c.max_forward = I16F16::from_num(2);
    c.max_forward_change = I16F16::from_num(2);
    // Feet long enough to walk 2 m/s: the point-mass ZMP runs 0.51 F/4
    // ahead and behind a foot's centre, F = 1 m a step.
    c.foot_length = I16F16::from_num(0.5);
    // Feet that long hit each other turning: walk straight only.
    c.max_turn = I16F16::ZERO;
    // Legs that reach them: 0.5 m thigh and shank, bent deep to stand
    // (knee 2.69 rad, hip and ankle pitch -1.34 rad), their joints free
    // to swing the leg 0.5 m either way (the joint ranges' room is a
    // disc, its radius bounded by the rolls' ranges too).
    c.body.thigh = I16F16::from_num(0.5);
    c.body.shank = I16F16::from_num(0.5);
    c.body.joint_range[2] = [I16F16::from_num(-3), I16F16::from_num(3)];
    c.body.joint_range[3][1] = I16F16::from_num(3);
    c.body.joint_range[4] = [I16F16::from_num(-3), I16F16::from_num(3)];
    for roll in [1, 5] {
        c.body.joint_range[roll] = [I16F16::from_num(-1.4), I16F16::from_num(1.4)];
    }
    // Servos fast enough for it.
    c.body.max_joint_speed = [I16F16::from_num(100); 6];
    let g = c.validate().unwrap();
    let edge = x::Vec2::new(I16F16::MAX - I16F16::from_num(0.2), I16F16::ZERO);
    let refused = x::Walker::standing_at(&g, edge, x::Angle(0)).unwrap_err();
    assert_eq!(refused, x::WalkError::PositionOutOfRange);
    let low = x::Vec2::new(I16F16::ZERO, I16F16::MIN);
    assert!(x::Walker::standing_at(&g, low, x::Angle(0)).is_err());
    let limit = I16F16::from_num(x::WalkError::STANDING_LIMIT);
    let mut w = x::Walker::standing_at(&g, x::Vec2::new(limit, I16F16::ZERO), x::Angle(0)).unwrap();
    w.command(x::Command::new(
        I16F16::from_num(2),
        I16F16::ZERO,
        I16F16::ZERO,
    ))
    .unwrap();
    w.start().unwrap();
    let mut flagged = false;
    // 768 m to the end of the range at 2 m/s: about 400 s of 25 ms ticks.
    for _ in 0..20_000 {
        if let Some(p) = w.tick().plan {
            flagged |= p.limits.contains(x::Limits::RANGE);
        }
    }
    assert!(flagged);
}

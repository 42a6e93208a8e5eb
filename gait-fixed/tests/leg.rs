//! The fixed engine's leg inverse kinematics against the reference
//! engine's, and against the reference's forward kinematics: the same
//! poses (grid values, angles as binary angles) in both.

use fixed::types::I16F16;
use gait_f64::leg as r;
use gait_fixed::leg as x;
use gait_fixed::Angle;
use proptest::prelude::*;

/// A binary angle in radians on (-pi, pi], exactly.
fn rad(a: Angle) -> f64 {
    f64::from(a.0 as i32) * core::f64::consts::PI / f64::from(1u32 << 31)
}

fn q(v: f64) -> I16F16 {
    I16F16::from_num(v)
}

fn angle(v: f64) -> Angle {
    Angle::from_radians(q(v))
}

fn v3(v: x::Vec3) -> r::Vec3 {
    r::Vec3::new(v.x.to_num(), v.y.to_num(), v.z.to_num())
}

fn joints(j: &x::Joints) -> r::Joints {
    r::Joints {
        hip_yaw: rad(j.hip_yaw),
        hip_roll: rad(j.hip_roll),
        hip_pitch: rad(j.hip_pitch),
        knee: rad(j.knee),
        ankle_pitch: rad(j.ankle_pitch),
        ankle_roll: rad(j.ankle_roll),
    }
}

fn worst_angle(a: &r::Joints, b: &r::Joints) -> f64 {
    [
        a.hip_yaw - b.hip_yaw,
        a.hip_roll - b.hip_roll,
        a.hip_pitch - b.hip_pitch,
        a.knee - b.knee,
        a.ankle_pitch - b.ankle_pitch,
        a.ankle_roll - b.ankle_roll,
    ]
    .iter()
    .map(|d| libm::remainder(*d, core::f64::consts::TAU).abs())
    .fold(0.0, f64::max)
}

fn worst_rot(a: &r::Rot, b: &r::Rot) -> f64 {
    let mut w: f64 = 0.0;
    for i in 0..3 {
        for j in 0..3 {
            w = w.max((a.0[i][j] - b.0[i][j]).abs());
        }
    }
    w
}

const THIGH: f64 = 0.1;
const SHANK: f64 = 0.1;

proptest! {
    /// Over random reachable poses (the ankle up to 0.199 m from the hip
    /// of a 0.1 + 0.1 m leg, so the knee bends 0.2 rad or more), the
    /// fixed engine's joints are within 1e-5 rad of the reference
    /// engine's for the same inputs, and the reference's forward
    /// kinematics of them puts the ankle within 1 um of the target and
    /// turns the foot within 1e-5.
    #[test]
    fn the_fixed_inverse_follows_the_reference(
        dx in -0.08..0.08f64, dy in -0.06..0.06f64, dz in -0.195..-0.12f64,
        yaw in -0.8..0.8f64, pitch in -0.3..0.3f64, roll in -0.2..0.2f64,
    ) {
        let leg_x = x::Leg { thigh: q(THIGH), shank: q(SHANK), ankle_height: q(0.03) };
        let leg_r = r::Leg { thigh: leg_x.thigh.to_num(), shank: leg_x.shank.to_num(), ankle_height: 0.03 };
        let hip = x::Vec3::new(q(0.0), q(0.037), q(-0.04));
        let ankle = x::Vec3::new(hip.x + q(dx), hip.y + q(dy), hip.z + q(dz));
        let reach = {
            let d = [dx, dy, dz].map(|v| q(v).to_num::<f64>());
            (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt()
        };
        prop_assume!(reach < 0.199);
        let (ap, ay, ar) = (angle(pitch), angle(yaw), angle(roll));
        let foot_x = x::Rot::y(ap).then(&x::Rot::z(ay)).then(&x::Rot::x(ar));
        let foot_r = r::Rot::y(rad(ap)).then(&r::Rot::z(rad(ay))).then(&r::Rot::x(rad(ar)));
        let sx = leg_x.inverse(hip, ankle, &foot_x);
        let sr = leg_r.inverse(v3(hip), v3(ankle), &foot_r);
        prop_assert!(!sx.beyond_reach && !sr.beyond_reach);
        let jx = joints(&sx.joints);
        let d = worst_angle(&jx, &sr.joints);
        prop_assert!(d < 1e-5, "{d} rad: {jx:?} vs {:?}", sr.joints);
        let (got, turn) = leg_r.forward(v3(hip), &jx);
        let miss = r::Vec3::new(got.x - v3(ankle).x, got.y - v3(ankle).y, got.z - v3(ankle).z).norm();
        prop_assert!(miss < 1e-6, "{miss} m");
        prop_assert!(worst_rot(&turn, &foot_r) < 1e-5);
    }

    /// The body frame: the fixed engine's ankle and foot rotation in it
    /// are the reference engine's within 2 LSB and 1e-8.
    #[test]
    fn feet_in_the_body_frame_follow_the_reference(
        bx in -1.0..1.0f64, by in -1.0..1.0f64, byaw in -3.0..3.0f64,
        pitch in -0.3..0.3f64, fyaw in -3.0..3.0f64,
        dx in -0.1..0.1f64, dy in -0.1..0.1f64, h in 0.0..0.04f64,
    ) {
        let leg_x = x::Leg { thigh: q(THIGH), shank: q(SHANK), ankle_height: q(0.03) };
        let leg_r = r::Leg { thigh: THIGH, shank: SHANK, ankle_height: leg_x.ankle_height.to_num() };
        let com = x::Vec3::new(q(bx), q(by), q(0.225));
        let sole = x::Vec3::new(q(bx + dx), q(by + dy), q(h));
        let (by_a, p_a, f_a) = (angle(byaw), angle(pitch), angle(fyaw));
        let (at_x, turn_x) = leg_x.foot_in_body(com, by_a, p_a, sole, f_a);
        let (at_r, turn_r) = r::foot_in_body(&leg_r, v3(com), rad(by_a), rad(p_a), v3(sole), rad(f_a));
        let at = v3(at_x);
        let lsb = 1.0 / 65536.0;
        prop_assert!((at.x - at_r.x).abs() <= 2.0 * lsb && (at.y - at_r.y).abs() <= 2.0 * lsb && (at.z - at_r.z).abs() <= 2.0 * lsb);
        let turn = r::Rot(turn_x.0.map(|row| row.map(|v| f64::from(v) / f64::from(1u32 << 30))));
        prop_assert!(worst_rot(&turn, &turn_r) < 1e-8);
    }
}

/// Beyond reach: reported, and the leg straight (knee 0).
#[test]
fn beyond_reach_is_reported() {
    let leg = x::Leg {
        thigh: q(THIGH),
        shank: q(SHANK),
        ankle_height: q(0.03),
    };
    let hip = x::Vec3::default();
    let s = leg.inverse(
        hip,
        x::Vec3::new(q(0.02), q(0.01), q(-0.3)),
        &x::Rot::z(Angle::ZERO),
    );
    assert!(s.beyond_reach);
    assert_eq!(s.joints.knee, Angle::ZERO);
}

/// The standing pose of the Drake body: each hip 4 cm out and 1 cm below
/// the COM, its ankle 4.5 cm out and 22.5 cm below it, thigh and shank 10
/// cm, so the law of cosines gives the knee (to the rounding of the
/// lengths to Q16.16), and the knee's AX-12 servo stands at 512 plus the
/// angle in units.
#[test]
fn the_standing_knee_is_the_law_of_cosines() {
    const GAIT: gait_fixed::Gait = match gait_fixed::Config::drake().validate() {
        Ok(g) => g,
        Err(_) => panic!(),
    };
    let pose = GAIT.pose(&gait_fixed::Walker::new(&GAIT).tick().sample);
    let c2: f64 = 0.005 * 0.005 + 0.185 * 0.185;
    let knee = ((c2 - 0.02) / 0.02).acos();
    assert!((rad(pose.left.joints.knee) - knee).abs() < 1e-3);
    assert_eq!(pose.right.joints.knee, pose.left.joints.knee);
    assert_eq!(pose.servo[3], 512 + (knee * 195.5696).round() as i32);
}

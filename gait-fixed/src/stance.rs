//! The body's checks at validation, and the constants the body's pose
//! reads: whether the leg reaches the nominal stance (the feet flat,
//! foot_separation apart, the COM midway at com_height, yaw zero, the
//! torso pitched by torso_pitch) with every joint in range.
//!
//! Method: the nominal stance in closed form in the Q67.60 arithmetic of
//! [`crate::wide`], written out for that pose rather than through
//! [`crate::leg`] (so the reference engine, which solves it with its
//! general inverse, checks it): the hip seen from the ankle in the foot's
//! frame is r = (-d sin p, (w - D)/2, H - a - d cos p) for hip drop d,
//! hip width w, pitch p and ankle height a; the knee, the ankle's angles
//! and the hip's rotation Ry(-p) Rx(-q5) Ry(-(q3 + q4)) follow as in
//! the reference engine's `leg`, each angle the CORDIC atan2 of [`crate::arc`] (within
//! 8 units of 2^-32 turn). The angles are compared with the ranges in
//! those units, each range end rounded to the nearest unit: the engines'
//! verdicts can differ only for an angle within 9 units (1.4e-8 rad) of
//! an end. A `const fn`, like the rest of validation.

use crate::arc::atan2_wide;
use crate::config::{Config, ConfigError, Field, Joint, Reason};
use crate::leg::Rot;
use crate::trig::{Angle, UNITS_PER_RAD_Q32};
use crate::wide::{q, PI, W};
use fixed::types::I16F16;

/// What the body's pose reads, derived once.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct BodyConstants {
    /// The hip joints in the body frame, left then right, in Q8.24 (bits
    /// of 2^-24 m: half the hip width exactly).
    pub hips: [[i64; 3]; 2],
    /// Ry(-torso_pitch): from the level, yawed frame to the body's.
    pub unpitch: Rot,
    /// Each joint's `[lowest, highest]` angle of the left leg in signed
    /// units of 2^-32 turn, in [`Joint::ALL`] order.
    pub range_units: [[i32; 2]; 6],
    /// Servo units per 2^-48 turn, the bits of units-per-turn x 2^16:
    /// units = angle units x this / 2^48 (below 2^31: 5,000 units/rad
    /// x 2 pi x 2^16 = 2.06e9).
    pub servo_scale: i32,
}

const fn w(x: I16F16) -> W {
    W::from_q16(x)
}

/// `rad` (Q16.16, |rad| < pi) in signed units of 2^-32 turn, rounded.
const fn units(rad: I16F16) -> i32 {
    let p = rad.to_bits() as i128 * UNITS_PER_RAD_Q32 as i128;
    ((p + (1 << 47)) >> 48) as i32
}

/// A signed angle in radians.
pub(crate) const fn radians(a: Angle) -> W {
    W((a.0 as i32 as i128 * PI.0) >> 31)
}

/// atan2 of two Q67.60 values, shifted together below 2^61.
pub(crate) const fn atan2(y: W, x: W) -> Angle {
    let larger = if y.0.abs() > x.0.abs() {
        y.0.abs()
    } else {
        x.0.abs()
    };
    let spare = larger.leading_zeros() as i32;
    let shift = if spare >= 67 { 0 } else { 67 - spare };
    atan2_wide((y.0 >> shift) as i64, (x.0 >> shift) as i64)
}

/// Q2.30 bits of a value in [-1, 1].
const fn q30(x: W) -> i32 {
    ((x.0 + (1 << 29)) >> 30) as i32
}

/// The hip seen from the ankle of a left leg in the foot's frame (yaw
/// zero), with the COM at `com` (over the ground) and the sole at `sole`
/// raised by `lift`: (com_x - d sin p - sole_x, com_y + w/2 - sole_y, H -
/// a - d cos p - lift).
const fn hip_from_ankle(c: &Config, com: [W; 2], sole: [W; 2], lift: W) -> Option<[W; 3]> {
    let b = &c.body;
    let (sp, cp) = q!(w(b.torso_pitch).sin_cos());
    let drop = w(b.hip_drop);
    let rx = q!(q!(com[0].sub(q!(drop.mul(sp)))).sub(sole[0]));
    let ry = q!(q!(com[1].add(w(b.hip_width).half())).sub(sole[1]));
    let rz = q!(q!(q!(w(c.com_height).sub(w(b.ankle_height))).sub(q!(drop.mul(cp)))).sub(lift));
    Some([rx, ry, rz])
}

/// The left leg's six angles for the hip at `r` from the ankle
/// ([`hip_from_ankle`]) in signed units, or `Err(())` beyond the leg's
/// reach; `None` past the arithmetic's range.
const fn leg_angles(c: &Config, r: [W; 3]) -> Option<Result<[i32; 6], ()>> {
    let b = &c.body;
    let (sp, cp) = q!(w(b.torso_pitch).sin_cos());
    let [rx, ry, rz] = r;
    let (a, l) = (w(b.thigh), w(b.shank));
    let c2 = q!(q!(q!(rx.mul(rx)).add(q!(ry.mul(ry)))).add(q!(rz.mul(rz))));
    let num = q!(q!(c2.sub(q!(a.mul(a)))).sub(q!(l.mul(l))));
    let den = q!(W::int(2).mul(q!(a.mul(l))));
    if den.lt(num) || num.lt(den.neg()) {
        return Some(Err(()));
    }
    let sin_side = q!(q!(q!(den.mul(den)).sub(q!(num.mul(num)))).sqrt());
    let knee = atan2(sin_side, num);
    let lean = atan2(q!(a.mul(sin_side)), q!(q!(l.mul(den)).add(q!(a.mul(num)))));
    let ankle_roll = atan2(ry, rz);
    let up = q!(q!(q!(ry.mul(ry)).add(q!(rz.mul(rz)))).sqrt());
    let ankle_pitch = Angle(0u32.wrapping_sub(atan2(rx, up).add(lean).0));
    let (s5, c5) = q!(radians(ankle_roll).sin_cos());
    let (st, ct) = q!(radians(knee.add(ankle_pitch)).sin_cos());
    // The hip's rotation Ry(-p) Rx(-q5) Ry(-t), t = q3 + q4: the entries
    // its three angles are read from, as in the reference engine's leg.
    let m01 = q!(sp.mul(s5));
    let m11 = c5;
    let m21 = q!(cp.mul(s5)).neg();
    let cp_c5 = q!(cp.mul(c5));
    let m20 = q!(q!(sp.mul(ct)).add(q!(cp_c5.mul(st))));
    let m22 = q!(q!(cp_c5.mul(ct)).sub(q!(sp.mul(st))));
    let hip_yaw = atan2(m01.neg(), m11);
    let (s0, c0) = q!(radians(hip_yaw).sin_cos());
    let cos_roll = q!(q!(m11.mul(c0)).sub(q!(m01.mul(s0))));
    let hip_roll = atan2(m21, cos_roll);
    let hip_pitch = atan2(m20.neg(), m22);
    let all = [hip_yaw, hip_roll, hip_pitch, knee, ankle_pitch, ankle_roll];
    let mut out = [0i32; 6];
    let mut k = 0;
    while k < 6 {
        out[k] = all[k].0 as i32;
        k += 1;
    }
    Some(Ok(out))
}

/// The reference engine's `body::check_swing_peak` for stepping in place
/// with the COM at `com` a quarter cycle in, the stances at `left` and
/// `right`: the right leg checked as its mirror image, a left leg (its
/// ranges are the left's mirrored), the hip's lateral offset negated.
pub(crate) const fn check_swing_peak(
    c: &Config,
    com: [W; 2],
    left: [W; 2],
    right: [W; 2],
) -> Result<(), ConfigError> {
    let unrepresentable = ConfigError::new(Field::StepHeight, Reason::Unrepresentable);
    let Some(stance) = hip_from_ankle(c, com, left, W::ZERO) else {
        return Err(unrepresentable);
    };
    // The right leg mirrored in the x-z plane (y negated): a left leg.
    let (mirrored_com, mirrored_sole) = ([com[0], com[1].neg()], [right[0], right[1].neg()]);
    let lift = W::from_q16(c.step_height);
    let Some(swing) = hip_from_ankle(c, mirrored_com, mirrored_sole, lift) else {
        return Err(unrepresentable);
    };
    // A foot raised to the hip's height or above: see the reference engine.
    if !W::ZERO.lt(swing[2]) {
        return Err(ConfigError::new(
            Field::StepHeight,
            Reason::SwingBeyondReach,
        ));
    }
    let legs = [stance, swing];
    let mut k = 0;
    while k < 2 {
        let angles = match leg_angles(c, legs[k]) {
            Some(Ok(angles)) => angles,
            Some(Err(())) => {
                return Err(ConfigError::new(
                    Field::StepHeight,
                    Reason::SwingBeyondReach,
                ))
            }
            None => return Err(unrepresentable),
        };
        let mut j = 0;
        while j < 6 {
            let [lo, hi] = c.body.joint_range[j];
            let (lo_field, hi_field) = Joint::ALL[j].range_fields();
            if angles[j] < units(lo) {
                return Err(ConfigError::new(lo_field, Reason::SwingOutOfJointRange));
            }
            if angles[j] > units(hi) {
                return Err(ConfigError::new(hi_field, Reason::SwingOutOfJointRange));
            }
            j += 1;
        }
        k += 1;
    }
    Ok(())
}

/// The body's checks, in the reference engine's order (every joint range
/// not empty, the nominal stance within reach, each of its angles within
/// range), and the constants of the body's pose.
pub(crate) const fn body_constants(c: &Config) -> Result<BodyConstants, ConfigError> {
    let b = &c.body;
    let mut range_units = [[0i32; 2]; 6];
    let mut k = 0;
    while k < 6 {
        let [lo, hi] = b.joint_range[k];
        if lo.to_bits() > hi.to_bits() {
            let field = Joint::ALL[k].range_fields().0;
            return Err(ConfigError::new(field, Reason::JointRangeEmpty));
        }
        range_units[k] = [units(lo), units(hi)];
        k += 1;
    }
    let half = w(c.foot_separation).half();
    let nominal = match hip_from_ankle(c, [W::ZERO; 2], [W::ZERO, half], W::ZERO) {
        Some(r) => leg_angles(c, r),
        None => None,
    };
    let angles = match nominal {
        Some(Ok(angles)) => angles,
        Some(Err(())) => return Err(ConfigError::new(Field::Thigh, Reason::StanceBeyondReach)),
        None => return Err(ConfigError::new(Field::Thigh, Reason::Unrepresentable)),
    };
    let mut k = 0;
    while k < 6 {
        let (lo_field, hi_field) = Joint::ALL[k].range_fields();
        if angles[k] < range_units[k][0] {
            return Err(ConfigError::new(lo_field, Reason::StanceOutOfJointRange));
        }
        if angles[k] > range_units[k][1] {
            return Err(ConfigError::new(hi_field, Reason::StanceOutOfJointRange));
        }
        k += 1;
    }
    let (sp, cp) = match w(b.torso_pitch).sin_cos() {
        Some(sc) => sc,
        None => return Err(ConfigError::new(Field::TorsoPitch, Reason::Unrepresentable)),
    };
    let (s, c_) = (q30(sp), q30(cp));
    let half_width = (b.hip_width.to_bits() as i64) << 7;
    let drop = -((b.hip_drop.to_bits() as i64) << 8);
    // units per rad x 2 pi x 2^16, from Q16.16 bits: bits x 2 pi, rounded.
    let scale = (b.servo_units_per_rad.to_bits() as i128 * 2 * PI.0 + (1 << 59)) >> 60;
    Ok(BodyConstants {
        hips: [[0, half_width, drop], [0, -half_width, drop]],
        unpitch: Rot([[c_, 0, -s], [0, 1 << 30, 0], [s, 0, c_]]),
        range_units,
        servo_scale: scale as i32,
    })
}

//! How far the ankle may stray horizontally from the point below its hip
//! with every joint of the leg in range: the joint ranges as a
//! walkability rule, the same rule as the leg's reach ([`crate::reach`])
//! with a second room beside r^2 - dz^2.
//!
//! The foot is flat at its planned yaw, so in the foot's frame the hip
//! seen from the ankle is r = (rx, ry, rz) with rz the hip's height above
//! the ankle (world vertical: dz on the ground, less the swing's lift in
//! the air) and |(rx, ry)| the horizontal distance d the reach rules
//! already bound. Let h be the lowest height of a band [h, dz] and
//! theta = atan(rho / h) for a horizontal distance at most rho. The leg's
//! inverse kinematics ([`crate::leg`]) gives, for every such r:
//!
//! - the ankle roll atan2(ry, rz), within +-theta;
//! - the ankle pitch -atan2(rx, |(ry, rz)|) - lean(c), within -theta -
//!   lean and theta - lean, lean the triangle's angle at the ankle
//!   (opposite the thigh) for the hip-to-ankle distance c in [h, r], r
//!   the leg's reserved reach (the reach rules keep c below it);
//! - the knee, bent most at c = h (its other end is the reach's);
//! - the hip's rotation Ry(-p) Rz(D) Rx(a) Ry(b) for torso pitch p, the
//!   foot's yaw less the body's D, a = -ankle roll and b = atan2(rx, |(ry,
//!   rz)|) - mu(c), mu the triangle's angle at the hip: its entries give
//!   sin(hip roll) = cos p sin a - sin p sin D cos a, tan(hip yaw) = cos p
//!   tan D + sin p tan a / cos D, and hip pitch = b - phi with phi =
//!   atan2(sin p cos D, cos p cos a + sin p sin D sin a) (upright, phi =
//!   0, the hip roll is -a and the hip yaw D).
//!
//! |D| is at most a cycle's largest turn, max_turn T: each foot's yaw is
//! a stance yaw of the cycle, or a blend of two, and the COM's yaw runs
//! across the cycle (`xcheck/tests/walkable.rs` holds every tick of its
//! walks to it, `feet_turned_past_a_cycle`). So each
//! range end bounds theta, and the least of those bounds, theta*, gives
//! the room rho^2 = (h tan theta*)^2: a foot whose horizontal distance
//! from its hip is within rho at a height in the band has every joint in
//! range. The rule is conservative (a disc, where the ranges allow more
//! ahead than aside) and costs the planner no product: it is a
//! comparison beside the reach's room at each tick.
//!
//! Two bands: on the ground (h = dz, the stances and every foot's
//! landing), and in the air (h = dz - step_height, every swing tick; a
//! start's or stop's swing rises a quarter as high). Validation refuses a
//! configuration whose knee folds past its range at the band's top (the
//! foot raised below the hip) or that leaves no room at all
//! ([`gait_types::Reason::NoJointRoom`]), naming the range end.
//!
//! Method: closed form; the lean and mu over c in [h, r] from their ends
//! and their one turning point (where c^2 = |shank^2 - thigh^2|). Error:
//! a few ulp.

use crate::config::Config;
use crate::real::{self, Real};
use gait_types::{ConfigError, Field, Joint, Reason};

/// The two rooms (m^2): the largest squared horizontal hip-to-ankle
/// distance with every joint in range, for a foot on the ground and for
/// a swinging one.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rooms {
    /// At the hip's height above a foot on the ground.
    pub ground: Real,
    /// At every height a swinging foot passes.
    pub swing: Real,
}

/// The rooms of the configured legs, `reach` the leg's reserved reach
/// and `drop` the hip's height above the ankle of a foot on the ground,
/// or the range end that leaves none.
///
/// Drake's: a disc of 12.7 cm on the ground; 11.6 cm in the air, where
/// the ankle's pitch binds with the knee bent at the swing's peak.
///
/// ```
/// use gait_f64::{joint_room::rooms, Config};
/// let c = Config::drake();
/// // The knee may straighten: reach 0.2 m less the reserve.
/// let reach = 0.2 - f64::from(gait_types::LEG_REACH_RESERVE) / 65536.0;
/// let drop = c.com_height - c.body.hip_drop - c.body.ankle_height;
/// let r = rooms(&c, reach, drop).unwrap();
/// assert!((libm::sqrt(r.ground) - 0.127).abs() < 5e-4);
/// assert!((libm::sqrt(r.swing) - 0.1156).abs() < 5e-4);
/// ```
pub fn rooms(c: &Config, reach: Real, drop: Real) -> Result<Rooms, ConfigError> {
    if drop - c.step_height <= 0.0 {
        // Raised to the hip's height or above: see `body::check_swing_peak`.
        return Err(ConfigError::new(
            Field::StepHeight,
            Reason::SwingBeyondReach,
        ));
    }
    let ground = radius(c, drop, reach)?;
    let swing = radius(c, drop - c.step_height, reach)?;
    Ok(Rooms {
        ground: ground * ground,
        swing: swing * swing,
    })
}

/// The largest angle theta a range end allows, at most this (tan theta
/// stays finite).
const OPEN: Real = 1.5;

/// The smaller magnitude of a range's ends about zero, and its field: a
/// mirrored joint's bound for both legs.
fn symmetric(c: &Config, joint: Joint) -> (Real, Field) {
    let [lo, hi] = c.body.joint_range[joint.index()];
    let (lo_field, hi_field) = joint.range_fields();
    if -lo < hi {
        (-lo, lo_field)
    } else {
        (hi, hi_field)
    }
}

/// The triangle's angle opposite side `a`, beside sides `b` and `c`.
fn opposite(a: Real, b: Real, c: Real) -> Real {
    real::acos(((b * b + c * c - a * a) / (2.0 * b * c)).clamp(-1.0, 1.0))
}

/// The least and most of the angle opposite `a` (beside `b` and the
/// hip-to-ankle distance c) over c in [lo, hi]: at the ends, or at c^2 =
/// b^2 - a^2 where it peaks (sin = a / b).
fn angle_range(a: Real, b: Real, lo: Real, hi: Real) -> (Real, Real) {
    let (x, y) = (opposite(a, b, lo), opposite(a, b, hi));
    let (least, mut most) = (x.min(y), x.max(y));
    let turning = b * b - a * a;
    if turning > 0.0 && lo * lo < turning && turning < hi * hi {
        most = most.max(real::asin(a / b));
    }
    (least, most)
}

/// rho for the band of heights from `low` up (see the module docs).
fn radius(c: &Config, low: Real, reach: Real) -> Result<Real, ConfigError> {
    let b = &c.body;
    let (t, s) = (b.thigh, b.shank);
    let range = |joint: Joint| b.joint_range[joint.index()];
    let fields = |joint: Joint| joint.range_fields();
    let no_room = |field: Field| ConfigError::new(field, Reason::NoJointRoom);
    // The knee at the band's top, the foot below the hip.
    let cos_knee = (low * low - t * t - s * s) / (2.0 * t * s);
    if cos_knee < -1.0 || real::acos(cos_knee.max(-1.0)) > range(Joint::Knee)[1] {
        return Err(no_room(fields(Joint::Knee).1));
    }
    let far = if reach < low {
        low
    } else if t + s < reach {
        t + s
    } else {
        reach
    };
    let (lean_lo, lean_hi) = angle_range(t, s, low, far);
    let (mu_lo, mu_hi) = angle_range(s, t, low, far);
    let (sp_signed, cp) = (real::sin(b.torso_pitch), real::cos(b.torso_pitch));
    let sp = real::fabs(sp_signed);
    let turn = c.max_turn * c.cycle_time;
    let (sd, cd) = (real::sin(turn), real::cos(turn));
    let mut bounds: [(Real, Field); 7] = [(OPEN, Field::KneeMax); 7];
    bounds[0] = symmetric(c, Joint::AnkleRoll);
    let [pitch_lo, pitch_hi] = range(Joint::AnklePitch);
    let (pitch_lo_field, pitch_hi_field) = fields(Joint::AnklePitch);
    bounds[1] = (-pitch_lo - lean_hi, pitch_lo_field);
    bounds[2] = (pitch_hi + lean_lo, pitch_hi_field);
    // The hip roll: cos p sin theta + sin p sin D within sin of its end.
    let (roll, roll_field) = symmetric(c, Joint::HipRoll);
    let room = (real::sin(roll.min(real::consts::FRAC_PI_2)) - sp * sd) / cp;
    bounds[3] = (
        if room >= 1.0 {
            OPEN
        } else {
            real::asin(room.max(-1.0))
        },
        roll_field,
    );
    // The hip yaw: cos p tan D + sin p tan theta / cos D within tan of
    // its end.
    let (yaw, yaw_field) = symmetric(c, Joint::HipYaw);
    let slack = if yaw >= real::consts::FRAC_PI_2 {
        Real::INFINITY
    } else {
        real::tan(yaw) - cp * real::tan(turn)
    };
    bounds[4] = (
        if slack < 0.0 {
            -1.0
        } else if sp == 0.0 {
            OPEN
        } else {
            real::atan(slack * cd / sp)
        },
        yaw_field,
    );
    // The hip pitch: b - phi, phi's range over |a| up to the ankle
    // roll's bound.
    let a = bounds[0].0.clamp(0.0, OPEN);
    let across = sp * sd * real::sin(a);
    let (den_lo, den_hi) = (cp * real::cos(a) - across, cp + across);
    let (num_lo, num_hi) = if sp_signed >= 0.0 {
        (sp_signed * cd, sp_signed)
    } else {
        (sp_signed, sp_signed * cd)
    };
    let phi_hi = real::atan2(num_hi, if num_hi >= 0.0 { den_lo } else { den_hi });
    let phi_lo = real::atan2(num_lo, if num_lo >= 0.0 { den_hi } else { den_lo });
    let [hip_lo, hip_hi] = range(Joint::HipPitch);
    let (hip_lo_field, hip_hi_field) = fields(Joint::HipPitch);
    let upright = den_lo > 0.0;
    bounds[5] = (
        if upright {
            hip_hi + mu_lo + phi_lo
        } else {
            -1.0
        },
        hip_hi_field,
    );
    bounds[6] = (
        if upright {
            -hip_lo - mu_hi - phi_hi
        } else {
            -1.0
        },
        hip_lo_field,
    );
    let mut least = (OPEN, Field::KneeMax);
    for bound in bounds {
        if bound.0 < least.0 {
            least = bound;
        }
    }
    if least.0 < 0.0 {
        return Err(no_room(least.1));
    }
    Ok(low * real::tan(least.0))
}

#[cfg(all(test, not(feature = "f32")))]
mod tests {
    use super::*;
    use crate::leg::{foot_in_body, Rot, Vec3};
    use crate::vec2::Vec2;
    use core::ops::Add as _;
    use gait_types::Side;
    use proptest::prelude::*;

    proptest! {
        // About half the bodies drawn are refused.
        #![proptest_config(ProptestConfig { max_global_rejects: 1 << 16, ..ProptestConfig::default() })]

        /// The rooms against the leg's own inverse kinematics: on bodies
        /// around Drake's (torso pitched either way, turns up to what
        /// validation accepts, other legs, ranges and step heights), a
        /// foot at any yaw within a cycle's turn of the body's, at any
        /// height a swing passes (the hip yaw's range drawn apart, down
        /// to 0.1 rad), whose horizontal distance from its hip
        /// is within the planner's room there (the least of the reach's
        /// and the joint ranges'), is solved within reach with every
        /// joint of either leg in range.
        #[test]
        fn a_foot_within_the_room_has_every_joint_in_range(
            pitch in -0.3f64..0.3,
            turn in 0.0f64..0.9,
            (thigh, shank) in (0.08f64..0.12, 0.08f64..0.12),
            step in 0.0f64..0.06,
            widen in 0.7f64..1.3,
            hip_yaw in 0.1f64..1.0,
            (yaw, spread) in (-3.2f64..3.2, -1.0f64..=1.0),
            (dir, out, rise) in (-3.2f64..3.2, 0.0f64..=1.0, 0.0f64..=1.0),
            left in any::<bool>(),
        ) {
            let mut c = Config::drake();
            c.body.torso_pitch = pitch;
            c.max_turn = turn;
            // Not the joints' speed: fast servos.
            c.body.max_joint_speed = [100.0; 6];
            c.body.thigh = thigh;
            c.body.shank = shank;
            c.step_height = step;
            for range in c.body.joint_range.iter_mut() {
                *range = [range[0] * widen, range[1] * widen];
            }
            c.body.joint_range[Joint::HipYaw.index()] = [-hip_yaw, hip_yaw];
            let Ok(gait) = c.validate() else {
                return Err(TestCaseError::reject("refused"));
            };
            let c = gait.config();
            let (body, leg, reach) = (&c.body, c.body.leg(), &gait.reach);
            let side = if left { Side::Left } else { Side::Right };
            let z = rise * c.step_height;
            let room = if z == 0.0 {
                reach.ground
            } else {
                (reach.free + z * (2.0 * reach.drop - z)).min(reach.swing)
            };
            prop_assume!(room >= 0.0);
            let body_yaw = yaw;
            let foot_yaw = yaw + spread * c.max_turn * c.cycle_time;
            let com = Vec3::new(0.0, 0.0, c.com_height);
            // The hip in the world, and the sole below it moved out.
            let to_world = Rot::z(body_yaw).then(&Rot::y(body.torso_pitch));
            let hip = com.add(to_world.apply(body.hip(side)));
            let away = Vec2::heading(dir) * (out * real::sqrt(room) * (1.0 - 1e-12));
            let sole = Vec3::new(hip.x + away.x, hip.y + away.y, z);
            let (at, foot) = foot_in_body(&leg, com, body_yaw, body.torso_pitch, sole, foot_yaw);
            let solved = leg.inverse(body.hip(side), at, &foot);
            prop_assert!(!solved.beyond_reach, "{:?}", solved);
            let angles = solved.joints.to_array();
            for joint in Joint::ALL {
                let [lo, hi] = body.range(side, joint);
                let a = angles[joint.index()];
                prop_assert!(
                    lo - 1e-9 <= a && a <= hi + 1e-9,
                    "{:?} at {} outside [{}, {}]: {:?}", joint, a, lo, hi, solved
                );
            }
        }
    }
}

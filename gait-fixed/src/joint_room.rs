//! How far the ankle may stray horizontally from the point below its hip
//! with every joint of the leg in range: the reference engine's
//! `joint_room` (its docs give the reasoning), derived at validation. The
//! planner compares each tick's squared distance with the room beside the
//! reach's, with no product ([`crate::reach`]).
//!
//! Method: the reference engine's closed form in the Q67.60 arithmetic of
//! [`crate::wide`], each arc the CORDIC atan2 of [`crate::arc`] (within 8
//! units of 2^-32 turn, 1.2e-8 rad), acos and asin through it and a
//! square root, rounded once to the planner's Q32.32. Error: a few units
//! of 2^-32 m^2 beyond that rounding; where the joint ranges' room binds
//! the planner's reach margins stay within 2 LSB of the reference
//! engine's (`the_reach_margins_agree` in `xcheck/tests/crosscheck.rs`),
//! and the engines' verdicts can differ only where a bound is within
//! 1e-8 rad of zero.

use crate::config::{Config, ConfigError, Field, Joint, Reason};
use crate::stance::{atan2, radians};
use crate::wide::{q, W};
use fixed::types::I16F16;

/// The two rooms (m^2), as the reference engine's `joint_room::Rooms`.
#[derive(Clone, Copy)]
pub(crate) struct Rooms {
    /// At the hip's height above a foot on the ground.
    pub ground: W,
    /// At every height a swinging foot passes.
    pub swing: W,
}

const fn w(x: I16F16) -> W {
    W::from_q16(x)
}

/// The largest angle a range end allows, 1.5 rad (tan stays finite).
const OPEN: W = W(3 << 59);

/// Half pi.
const HALF_PI: W = W(crate::wide::PI.0 / 2);

/// The angle of (x, y) in radians.
const fn angle(y: W, x: W) -> W {
    radians(atan2(y, x))
}

/// acos of `x`, clamped to [-1, 1].
const fn acos(x: W) -> Option<W> {
    let x = if W::ONE.lt(x) {
        W::ONE
    } else if x.lt(W::ONE.neg()) {
        W::ONE.neg()
    } else {
        x
    };
    let side = q!(q!(W::ONE.sub(q!(x.mul(x)))).sqrt());
    Some(angle(side, x))
}

/// asin of `x` in [-1, 1].
const fn asin(x: W) -> Option<W> {
    let side = q!(q!(W::ONE.sub(q!(x.mul(x)))).sqrt());
    Some(angle(x, side))
}

/// The smaller magnitude of a range's ends about zero, and its field.
const fn symmetric(c: &Config, joint: Joint) -> (W, Field) {
    let [lo, hi] = c.body.joint_range[joint.index()];
    let (lo_field, hi_field) = joint.range_fields();
    let (lo, hi) = (w(lo).neg(), w(hi));
    if lo.lt(hi) {
        (lo, lo_field)
    } else {
        (hi, hi_field)
    }
}

/// The triangle's angle opposite side `a`, beside sides `b` and `c`.
const fn opposite(a: W, b: W, c: W) -> Option<W> {
    let num = q!(q!(q!(b.mul(b)).add(q!(c.mul(c)))).sub(q!(a.mul(a))));
    let den = q!(q!(b.mul(c)).mul(W::int(2)));
    acos(q!(num.div(den)))
}

/// The least and most of the angle opposite `a` over c in [lo, hi]
/// (see the reference engine).
const fn angle_range(a: W, b: W, lo: W, hi: W) -> Option<(W, W)> {
    let (x, y) = (q!(opposite(a, b, lo)), q!(opposite(a, b, hi)));
    let (least, mut most) = (W::min(x, y), W::max(x, y));
    let turning = q!(q!(b.mul(b)).sub(q!(a.mul(a))));
    if W::ZERO.lt(turning) && q!(lo.mul(lo)).lt(turning) && turning.lt(q!(hi.mul(hi))) {
        most = W::max(most, q!(asin(q!(a.div(b)))));
    }
    Some((least, most))
}

/// The rooms of the configured legs, `reach` the leg's reserved reach and
/// `drop` the hip's height above the ankle of a foot on the ground, or
/// the range end that leaves none; `None` past the arithmetic's range.
pub(crate) const fn rooms(c: &Config, reach: W, drop: W) -> Option<Result<Rooms, ConfigError>> {
    let low = q!(drop.sub(w(c.step_height)));
    if !W::ZERO.lt(low) {
        return Some(Err(ConfigError::new(
            Field::StepHeight,
            Reason::SwingBeyondReach,
        )));
    }
    let ground = match q!(radius(c, drop, reach)) {
        Ok(r) => r,
        Err(e) => return Some(Err(e)),
    };
    let swing = match q!(radius(c, low, reach)) {
        Ok(r) => r,
        Err(e) => return Some(Err(e)),
    };
    Some(Ok(Rooms {
        ground: q!(ground.mul(ground)),
        swing: q!(swing.mul(swing)),
    }))
}

/// rho for the band of heights from `low` up.
const fn radius(c: &Config, low: W, reach: W) -> Option<Result<W, ConfigError>> {
    let b = &c.body;
    let (t, s) = (w(b.thigh), w(b.shank));
    let knee = Joint::Knee;
    // The knee at the band's top, the foot below the hip.
    let ts2 = q!(q!(t.mul(s)).mul(W::int(2)));
    let cos_knee = q!(q!(q!(q!(low.mul(low)).sub(q!(t.mul(t)))).sub(q!(s.mul(s)))).div(ts2));
    if cos_knee.lt(W::ONE.neg()) || w(b.joint_range[knee.index()][1]).lt(q!(acos(cos_knee))) {
        let field = knee.range_fields().1;
        return Some(Err(ConfigError::new(field, Reason::NoJointRoom)));
    }
    let legs = q!(t.add(s));
    let far = if reach.lt(low) {
        low
    } else if legs.lt(reach) {
        legs
    } else {
        reach
    };
    let (lean_lo, lean_hi) = q!(angle_range(t, s, low, far));
    let (mu_lo, mu_hi) = q!(angle_range(s, t, low, far));
    let (sp_signed, cp) = q!(w(b.torso_pitch).sin_cos());
    let sp = sp_signed.abs();
    let turn = q!(w(c.max_turn).mul(w(c.cycle_time)));
    let (sd, cd) = q!(turn.sin_cos());
    let mut bounds = [(OPEN, Field::KneeMax); 7];
    bounds[0] = symmetric(c, Joint::AnkleRoll);
    let pitch = b.joint_range[Joint::AnklePitch.index()];
    let (pitch_lo_field, pitch_hi_field) = Joint::AnklePitch.range_fields();
    bounds[1] = (q!(w(pitch[0]).neg().sub(lean_hi)), pitch_lo_field);
    bounds[2] = (q!(w(pitch[1]).add(lean_lo)), pitch_hi_field);
    // The hip roll: cos p sin theta + sin p sin D within sin of its end.
    let (roll, roll_field) = symmetric(c, Joint::HipRoll);
    let (roll_sin, _) = q!(W::min(roll, HALF_PI).sin_cos());
    let room = q!(q!(roll_sin.sub(q!(sp.mul(sd)))).div(cp));
    let roll_bound = if room.lt(W::ONE) {
        q!(asin(W::max(room, W::ONE.neg())))
    } else {
        OPEN
    };
    bounds[3] = (roll_bound, roll_field);
    // The hip yaw: cos p tan D + sin p tan theta / cos D within tan of
    // its end.
    let (yaw, yaw_field) = symmetric(c, Joint::HipYaw);
    let yaw_bound = if HALF_PI.lt(yaw) || yaw.0 == HALF_PI.0 {
        OPEN
    } else {
        let (sy, cy) = q!(yaw.sin_cos());
        // tan y - cos p tan D, over cos y cos D > 0.
        let slack = q!(q!(sy.mul(cd)).sub(q!(q!(cp.mul(sd)).mul(cy))));
        if slack.lt(W::ZERO) {
            W::ONE.neg()
        } else if sp.0 == 0 {
            OPEN
        } else {
            // atan(slack cos D / sin p) with slack over cos y cos D.
            angle(slack, q!(cy.mul(sp)))
        }
    };
    bounds[4] = (yaw_bound, yaw_field);
    // The hip pitch: b - phi, phi's range over |a| up to the ankle roll's
    // bound.
    let a = if bounds[0].0.lt(W::ZERO) {
        W::ZERO
    } else {
        W::min(bounds[0].0, OPEN)
    };
    let (sa, ca) = q!(a.sin_cos());
    let across = q!(q!(sp.mul(sd)).mul(sa));
    let (den_lo, den_hi) = (q!(q!(cp.mul(ca)).sub(across)), q!(cp.add(across)));
    let (num_lo, num_hi) = if !sp_signed.lt(W::ZERO) {
        (q!(sp_signed.mul(cd)), sp_signed)
    } else {
        (sp_signed, q!(sp_signed.mul(cd)))
    };
    let phi_hi = angle(num_hi, if !num_hi.lt(W::ZERO) { den_lo } else { den_hi });
    let phi_lo = angle(num_lo, if !num_lo.lt(W::ZERO) { den_hi } else { den_lo });
    let hip = b.joint_range[Joint::HipPitch.index()];
    let (hip_lo_field, hip_hi_field) = Joint::HipPitch.range_fields();
    let upright = W::ZERO.lt(den_lo);
    bounds[5] = (
        if upright {
            q!(q!(w(hip[1]).add(mu_lo)).add(phi_lo))
        } else {
            W::ONE.neg()
        },
        hip_hi_field,
    );
    bounds[6] = (
        if upright {
            q!(q!(w(hip[0]).neg().sub(mu_hi)).sub(phi_hi))
        } else {
            W::ONE.neg()
        },
        hip_lo_field,
    );
    let mut least = (OPEN, Field::KneeMax);
    let mut k = 0;
    while k < 7 {
        if bounds[k].0.lt(least.0) {
            least = bounds[k];
        }
        k += 1;
    }
    if least.0.lt(W::ZERO) {
        return Some(Err(ConfigError::new(least.1, Reason::NoJointRoom)));
    }
    let (st, ct) = q!(least.0.sin_cos());
    Some(Ok(q!(q!(low.mul(st)).div(ct))))
}

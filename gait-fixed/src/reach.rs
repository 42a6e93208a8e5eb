//! How far a leg is from the end of its reach, the walkability rule that
//! keeps every planned foot where its leg can put it: the reference
//! engine's `reach` (its docs give the reasoning), in Q16.16. A leg whose
//! hip is at h (horizontally) reaches its foot's sole at a with the
//! margin (r^2 - dz^2 - |h - a|^2) / (2 (t + s)), for r the leg's reach
//! with the knee at the low end of its range less
//! [`gait_types::LEG_REACH_RESERVE`], dz the hip's height above the
//! ankle, t and s the thigh and the shank; over a stance, |h - a|^2 is
//! bounded axis by axis from the stance's ends and the COM's turning
//! point u* (u*^2 = u0^2 - (v0 / w)^2), the hip's offset turned by the
//! yaw in the middle of the stance and widened by its sway |offset|
//! theta / 2.
//!
//! The methods taking vectors are inlined, as their vectors would not fit
//! AVR's argument registers (docs/AVR-TOOLCHAIN.md); a stance comes by
//! reference.
//!
//! Method: the constants r^2 - dz^2 (Q32.32), 1 / (2 (t + s)), 1 / w and
//! pi |offset| (Q16.16) derived at validation in the Q67.60 arithmetic of
//! [`crate::wide`], rounded once; the hip offsets turned by the COM's
//! heading with one rounded product per component; v0 / w rounded, the
//! turning point's root floored ([`crate::arc`]); squares exact in
//! Q32.32 and the scale applied in one rounding. Error: each rounding of
//! a distance, times |h - a| / (t + s) <= 1, and the result's: within 2
//! LSB of the reference engine's margins of the same plans (1.5 LSB at
//! most over 1,000 random walks: `the_reach_margins_agree` in
//! `xcheck/tests/crosscheck.rs`).

use crate::config::Config;
use crate::mac::mac;
use crate::math::{add, mul, narrow, sub};
use crate::pendulum::ComState;
use crate::vec2::{Unit, Vec2};
use crate::wide::{q, W};
use fixed::types::I16F16;

/// The leg's reach in Q67.60, for validation's steady walks
/// ([`crate::steady`]) and to derive [`Reach`] from.
#[derive(Clone, Copy)]
pub(crate) struct Wide {
    /// The hip joints' forward offset from the COM in the COM's yawed
    /// frame: -hip_drop sin(torso_pitch).
    pub forward: W,
    /// Their lateral offset, hip_width / 2 (left; the right's negated).
    pub half_width: W,
    /// r^2 - dz^2 (m^2).
    pub free: W,
    /// 1 / (2 (t + s)) (1/m).
    pub scale: W,
    /// 1 / omega (s).
    pub inv_omega: W,
    /// |offset|, the hip joint's horizontal distance from the COM.
    pub offset: W,
}

impl Wide {
    /// The reach of the configured legs, whose pendulum has `omega`;
    /// `None` past the arithmetic's range.
    pub(crate) const fn of(c: &Config, omega: W) -> Option<Wide> {
        let b = &c.body;
        let (t, s) = (W::from_q16(b.thigh), W::from_q16(b.shank));
        let low = b.joint_range[gait_types::Joint::Knee.index()][0];
        let knee = if low.to_bits() > 0 {
            W::from_q16(low)
        } else {
            W::ZERO
        };
        let (_, cos) = q!(knee.sin_cos());
        let ts = q!(t.mul(s));
        let sq = q!(q!(q!(t.mul(t)).add(q!(s.mul(s)))).add(q!(q!(ts.add(ts)).mul(cos))));
        let reserve = W::from_q16(I16F16::from_bits(gait_types::LEG_REACH_RESERVE));
        let r = q!(q!(sq.sqrt()).sub(reserve));
        let r = if r.lt(W::ZERO) { W::ZERO } else { r };
        let (sp, cp) = q!(W::from_q16(b.torso_pitch).sin_cos());
        let drop = W::from_q16(b.hip_drop);
        let dz =
            q!(q!(W::from_q16(c.com_height).sub(q!(drop.mul(cp))))
                .sub(W::from_q16(b.ankle_height)));
        let legs = q!(t.add(s));
        let forward = q!(drop.mul(sp)).neg();
        let half_width = W::from_q16(b.hip_width).half();
        let offset = q!(q!(q!(forward.mul(forward)).add(q!(half_width.mul(half_width)))).sqrt());
        Some(Wide {
            forward,
            half_width,
            free: q!(q!(r.mul(r)).sub(q!(dz.mul(dz)))),
            scale: q!(W::ONE.div(q!(legs.add(legs)))),
            inv_omega: q!(W::ONE.div(omega)),
            offset,
        })
    }
}

/// The leg's reach, as the planner's margins read it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Reach {
    /// The hips' forward offset in the COM's yawed frame.
    forward: I16F16,
    /// Their lateral offset (left).
    half_width: I16F16,
    /// r^2 - dz^2 in Q32.32 bits: below 4 m^2 (2^34) for legs of at
    /// most 1 m each.
    free: i64,
    /// 1 / (2 (t + s)) in Q16.16 bits: at most 25 (2^21 bits) for legs of
    /// at least 1 cm each.
    scale: i32,
    /// 1 / omega.
    inv_omega: I16F16,
    /// pi |offset| in Q16.16 bits: the sway of a stance's turn of u
    /// units (2^32 a turn) is this times |u| / 2^32.
    sway: i32,
}

impl Reach {
    /// `wide` rounded for the planner; `None` past its range.
    pub(crate) const fn of(wide: &Wide) -> Option<Reach> {
        let free = (wide.free.0 + (1 << 27)) >> 28;
        Some(Reach {
            forward: q!(wide.forward.to_q16()),
            half_width: q!(wide.half_width.to_q16()),
            free: free as i64,
            scale: q!(wide.scale.to_q16()).to_bits(),
            inv_omega: q!(wide.inv_omega.to_q16()),
            sway: q!(q!(crate::wide::PI.mul(wide.offset)).to_q16()).to_bits(),
        })
    }

    /// The hips' positions, left then right, with the COM at `com` and
    /// heading `heading` (its yaw's unit vector).
    #[inline(always)]
    pub fn hips(&self, com: Vec2, heading: Unit) -> [Vec2; 2] {
        let ahead = com + Vec2::of_unit(heading, self.forward);
        let side = Vec2::of_unit(heading.left(), self.half_width);
        [ahead + side, ahead - side]
    }

    /// The margin (m) of a leg whose hip is at `hip` over its foot's sole
    /// on the ground at `sole`.
    #[inline(always)]
    pub fn margin(&self, hip: Vec2, sole: Vec2) -> I16F16 {
        let d = hip - sole;
        self.of_square(square(d.x) + square(d.y))
    }

    /// The margin (m) of a leg over its stance foot over the whole
    /// stance ([`Stance`]). A call, not inlined: a plan has two stances,
    /// and the AVR's code for one is kilobytes; its one argument is a
    /// reference, within AVR's argument registers.
    #[inline(never)]
    pub fn stance_margin(&self, s: &Stance) -> I16F16 {
        let sway = crate::math::q((mac(0, self.sway, s.turn.unsigned_abs() as i32) >> 32) as i32);
        let (u0, u1) = (s.from.position - s.sole, s.to.position - s.sole);
        let (v0, v1) = (s.from.velocity, s.to.velocity);
        let x = self.axis([u0.x, u1.x], [v0.x, v1.x], s.hip.x, sway);
        let y = self.axis([u0.y, u1.y], [v0.y, v1.y], s.hip.y, sway);
        self.of_square(x + y)
    }

    /// The largest square of the hip's offset from the sole along one
    /// axis over the stance: the COM's offsets `u` and velocities `v` at
    /// its ends, the hip's offset `h` and its `sway`.
    #[inline(always)]
    fn axis(&self, u: [I16F16; 2], v: [I16F16; 2], h: I16F16, sway: I16F16) -> u64 {
        let (mut lo, mut hi) = (u[0].min(u[1]), u[0].max(u[1]));
        if (v[0] < 0 && v[1] > 0) || (v[0] > 0 && v[1] < 0) {
            // The turning point, on the side of u0.
            let k = mul(v[0], self.inv_omega);
            let gap = square(u[0]) as i64 - square(k) as i64;
            let root = if gap > 0 { root(gap as u64) } else { 0 };
            let turning = crate::math::q(if u[0] < 0 { -root } else { root });
            (lo, hi) = (lo.min(turning), hi.max(turning));
        }
        let (lo, hi) = (sub(add(lo, h), sway), add(add(hi, h), sway));
        square(lo).max(square(hi))
    }

    /// The margin for a squared horizontal hip-to-sole distance (Q32.32
    /// bits); the most negative value for 181 m or more (2^15 m^2).
    #[inline(always)]
    fn of_square(&self, sq: u64) -> I16F16 {
        if sq >= 1 << 47 {
            return I16F16::MIN;
        }
        // |free - sq| < 2^47: split at bit 16, so that each part times
        // the scale (below 2^21) fits: diff scale / 2^32 =
        // (hi scale + lo scale / 2^16) / 2^16, rounded once.
        let diff = self.free - sq as i64;
        let (hi, lo) = ((diff >> 16) as i32, (diff & 0xFFFF) as i32);
        let low = mac(0, lo, self.scale) >> 16;
        narrow::<16>(mac(low + (1 << 15), hi, self.scale))
    }
}

/// The floored square root of the Q32.32 bits `gap`, in Q16.16 bits (a
/// call: the AVR's code for it is long).
#[inline(never)]
fn root(gap: u64) -> i32 {
    crate::arc::isqrt(gap) as i32
}

/// One stance of a plan, for [`Reach::stance_margin`].
#[derive(Clone, Copy, Debug)]
pub struct Stance {
    /// The COM at the stance's start.
    pub from: ComState,
    /// The COM at its end.
    pub to: ComState,
    /// The leg's hip offset turned by the COM's heading in the middle of
    /// the stance ([`Reach::hips`] of the origin).
    pub hip: Vec2,
    /// The COM's turn over the stance, in units of 2^-32 turn (below 2^29
    /// in magnitude: validation keeps a cycle's turn within a quarter
    /// turn).
    pub turn: i32,
    /// The stance foot.
    pub sole: Vec2,
}

/// x^2 in Q32.32 bits, exact: at most 2^62.
#[inline(always)]
fn square(x: I16F16) -> u64 {
    mac(0, x.to_bits(), x.to_bits()) as u64
}

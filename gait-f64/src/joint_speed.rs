//! How fast the joints turn from one tick to the next: the servos' speed
//! limits as a walkability rule, from the legs' geometry at two ticks,
//! with products only (and one square root a test a plan).
//!
//! A joint's speed is the change of its angle from one tick to the next
//! over the tick (the finite difference of the inverse kinematics,
//! [`crate::leg`]). Each leg at a tick is its gap d (the hip seen from
//! the ankle, world axes: the hip's height above the ankle, and the
//! horizontal distance the reach rules bound), its foot's yaw f and the
//! COM's yaw y. In the foot's frame the hip is r = Rz(-f) d, and the
//! leg's joints are:
//!
//! - the knee k, from c^2 = |d|^2: cos k = x = (c^2 - t^2 - s^2) / (2 t
//!   s) for thigh t and shank s. Between two ticks x runs between its two
//!   values and |dk/dx| = 1 / sqrt(1 - x^2) is largest at the end of
//!   larger |x|, so |dk| <= K when (dx)^2 <= K^2 (1 - X^2), X the larger
//!   |x|.
//! - the ankle roll, the angle of u = (ry, rz) in the foot's y-z plane,
//!   ry = d . l(f) for the foot's left l(f) and rz d's height. Two
//!   vectors are at most B apart when their cross product's square is at
//!   most sin^2 B times their squared lengths and their dot product is
//!   positive. Both ticks' u read across the later tick's left l(f1): the
//!   earlier one's moves from its own by at most rho |df| / |rz0| in angle
//!   (rho the rooms' radius, which bounds d's horizontal length), so the
//!   roll moves by at most R when |u0' x u1| <= sin R |rz0 rz1| - rho |df|
//!   max |rz| (sin(R - x) >= sin R - x, and |u| >= |rz|): exact on a
//!   stance but for |u| >= |rz|. Upright (torso pitch 0) the hip roll is
//!   minus the ankle roll.
//! - the leg's lean phi = atan2(rx, |(ry, rz)|), r's angle from the foot's
//!   y-z plane: it moves no more than r turns, the angle between the d's
//!   and the foot's turn |df|, so by at most F when |d0 x d1|^2 <= (sin F
//!   - |df|)^2 |d0|^2 |d1|^2.
//! - the ankle pitch -phi - mu_a and, upright, the hip pitch phi - mu_h,
//!   mu_a and mu_h the triangle's angles at ankle and hip (they sum to
//!   k). mu_a = atan2(t sin k, s + t cos k) has dmu_a/dk = t (t + s cos k)
//!   / c^2, a Moebius function of cos k, so its largest magnitude over
//!   the knee's range, lambda_a, is at an end of it (so lambda_h for
//!   mu_h, with t and s swapped): the pitches move by at most F +
//!   lambda K.
//! - upright, the hip yaw is f - y, whose change is known.
//!
//! A pitched torso turns the hip's rotation Ry(-p) Rz(f - y) Rx(a) Ry(b)
//! (a the hip roll and b the hip pitch upright) by Ry(-p), which mixes
//! the yaw and the roll into all three hip joints; their rates are
//! bounded by those of f - y and a ([`Budget::of`]).
//!
//! The tests ([`JointSpeed::tests`]), lengths over L = t + s: the pitch
//! joints' S^2 - X^2, the knee's (K^2 ((2ts)^2 - (c^2 - t^2 - s^2)^2) -
//! (dc^2)^2) / 4 and the lean's S |S| - |cross|^2 (S its bound's right
//! side), in the split that leaves the most; the roll's S |S| - |cross|^2;
//! both at most the gaps' dot products (a quarter turn); and the yaw's
//! margin (Y - |d(f - y)|) L. A plan keeps the least of each over its
//! ticks and turns the squared ones into margins (m), L (S - sqrt(S^2 -
//! V)) for the test's reference S ([`JointSpeed::margins`]): L (S - X)
//! where the bound's side is S, linear in the displacement as the
//! planner's scaling of a change reads its margins (squares would make
//! a change far over the limit look farther than it is, and the planner
//! creep towards it), and near the edge about the distance the leg's
//! end has left, as the other rules' margins.
//!
//! Each margin keeps [`gait_types::REACH_MARGIN`] (0.24 mm) back, twice
//! the slack a kept plan may lose: a tick's budget is a leg's end moving
//! a few millimetres (Drake's 7.5 mm; a 3 ms tick's a fraction of one), so
//! the slack of the other rules (0.12 mm) would be a share of it, and the
//! margin kept covers the fixed engine's rounding of its samples too.
//!
//! The cost (products a plan) is in `xcheck/budget.toml`'s `[cost]`: the
//! rule is most of a plan's products.
//!
//! Method: direct evaluation. Error: a few ulp.

use crate::config::Config;
use crate::gait::Gait;
use crate::leg::Vec3;
use crate::pendulum::propagate;
use crate::plan::{CycleStart, Plan};
use crate::real::{self, Real};
use crate::swing::{self, Foot};
use crate::vec2::Vec2;
use crate::yaw;
use gait_types::{Joint, Side};

/// The share of every joint's speed limit the rule keeps back, so that
/// the fixed engine's rounding of positions and of its inverse
/// kinematics (a few units of 2^-16 rad a tick) stays within the limit.
pub const RESERVE: Real = 1.0 / 64.0;

/// The ways the pitch joints' limits are split between the knee's
/// triangle angles and the leg's lean: the knee's share of the most it
/// may turn (its own limit, or what the triangle's angles leave the pitch
/// joints with no lean) in each, and the lean takes what is left.
pub const SPLITS: [Real; 3] = [1.0, 0.75, 0.5];

/// The tests' budgets, in radians a tick.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Budget {
    /// K: the knee's change, in each of the [`SPLITS`].
    pub knee: [Real; 3],
    /// F: the change of the leg's lean, the pitch joints' share beside the
    /// triangle's angles, in each of the [`SPLITS`] (0 when the knee's
    /// share leaves none).
    pub lean: [Real; 3],
    /// R: the ankle roll's change (and the hip roll's, upright).
    pub roll: Real,
    /// Y: the change of the foot's yaw less the COM's (the hip yaw's,
    /// upright).
    pub yaw: Real,
}

impl Budget {
    /// The budgets for the configured limits, each limit times the
    /// `tick` the walker ticks at, T / (2n), less [`RESERVE`]: in each of the [`SPLITS`], the knee takes its
    /// share and the lean what the triangle's angles leave of the pitch
    /// joints' (lambda K + F within each). Upright, the
    /// yaw and roll take their joints' limits; pitched, each takes half of
    /// what the hip's yaw and roll allow their sum (less, if they would
    /// move the hip pitch by more than a quarter of its limit), and the
    /// hip pitch gives up what they move it by (`Pitched`). Each at most a radian.
    /// None when a budget is not positive.
    pub fn of(c: &Config, tick: Real) -> Option<Budget> {
        let b = &c.body;
        let per_tick = |j: Joint| b.max_joint_speed[j.index()] * tick * (1.0 - RESERVE);
        let [hy, hr, hp, kn, ap, ar] = Joint::ALL.map(per_tick);
        let (la, lh) = lambdas(c);
        // Upright the hip's yaw and roll are the foot's turn and minus the
        // ankle roll; pitched, they and the hip pitch's part beside b
        // move with both (see `Pitched`).
        let (yaw, roll, hp) = if b.torso_pitch == 0.0 {
            (hy, ar.min(hr), hp)
        } else {
            let k = Pitched::of(c)?;
            // Half each of what the hip's roll and yaw allow their sum,
            // and at most a quarter of the hip pitch's limit moved.
            let mixing = k.from_yaw + k.from_roll;
            let share = (0.5 * hr.min(k.yaw_scale * hy))
                .min(hp / (4.0 * mixing))
                .min(PITCHED_MOST);
            let (yaw, roll) = (share, share.min(ar));
            (yaw, roll, hp - k.from_yaw * yaw - k.from_roll * roll)
        };
        // Each at most a radian, below a quarter turn where the tests'
        // sines hold (a smaller budget only asks less).
        let most = kn.min(ap / la).min(hp / lh);
        let knee = SPLITS.map(|share| (share * most).min(1.0));
        let lean = knee.map(|k| (ap - la * k).min(hp - lh * k).clamp(0.0, 1.0));
        let (roll, yaw) = (roll.min(1.0), yaw.min(1.0));
        let some_split = lean.iter().any(|&f| f > 0.0);
        (some_split && roll > 0.0 && yaw > 0.0).then_some(Budget {
            knee,
            lean,
            roll,
            yaw,
        })
    }
}

/// The most a pitched hip's yaw and roll parts may move in a tick (rad):
/// a and psi stay within this of their ranges between two ticks.
const PITCHED_MOST: Real = 0.1;

/// How a pitched torso's hip rotation Ry(-p) Rz(psi) Rx(a) Ry(b) turns
/// its three joints with psi (the foot's yaw less the COM's) and a (minus
/// the ankle roll). Its right factor Ry(b) only adds to the last of the
/// `Rz Rx Ry` angles, so hip yaw and roll are those of G = Ry(-p) Rz(psi)
/// Rx(a) and the hip pitch is b plus G's third angle g2. With |a| <= A
/// (the ankle roll's widest range end and [`PITCHED_MOST`], the most its
/// budget lets it move in a tick) and |psi| <= P (a cycle's largest
/// turn, [`crate::joint_room`], and as much):
///
/// - G's angular speed is at most |psi'| + |a'|; the hip roll's rate is
///   at most that (its axis is orthogonal to the other two), the hip
///   yaw's that over cos(hip roll), and sin(hip roll) = cos p sin a - sin
///   p sin psi cos a <= U = cos p sin A + |sin p| sin P;
/// - g2 = -atan2(v) for v = (sin p cos psi, cos p cos a + sin p sin psi
///   sin a): its rate is the cross product of v with v's rate over
///   |v|^2, |v| >= V = cos p cos A - |sin p| sin P sin A, which gives
///   |dg2| <= |sin p| ((|sin p| sin A + cos p sin P) |dpsi| + (cos p sin
///   A + |sin p| sin P) |da|) / V^2 (zero upright).
#[derive(Clone, Copy, Debug, PartialEq)]
struct Pitched {
    /// cos(hip roll) at least, sqrt(1 - U^2).
    yaw_scale: Real,
    /// |dg2| per |dpsi|.
    from_yaw: Real,
    /// |dg2| per |da|.
    from_roll: Real,
}

impl Pitched {
    /// None when U or V leaves a quarter turn's room.
    fn of(c: &Config) -> Option<Pitched> {
        let b = &c.body;
        let [lo, hi] = b.joint_range[Joint::AnkleRoll.index()];
        let widest = real::fabs(lo).max(real::fabs(hi)) + PITCHED_MOST;
        let turn = c.max_turn * c.cycle_time + PITCHED_MOST;
        let quarter = real::consts::FRAC_PI_2;
        if widest >= quarter || turn >= quarter {
            return None;
        }
        let (sp, cp) = (
            real::fabs(real::sin(b.torso_pitch)),
            real::cos(b.torso_pitch),
        );
        let (sa, ca, st) = (real::sin(widest), real::cos(widest), real::sin(turn));
        let u = cp * sa + sp * st;
        let v = cp * ca - sp * st * sa;
        if u >= 1.0 || v <= 0.0 {
            return None;
        }
        Some(Pitched {
            yaw_scale: real::sqrt(1.0 - u * u),
            from_yaw: sp * (sp * sa + cp * st) / (v * v),
            from_roll: sp * (cp * sa + sp * st) / (v * v),
        })
    }
}

/// lambda_a and lambda_h: the largest |dmu/dk| of the triangle's angles
/// at ankle and hip over the knee's range (see the module docs).
fn lambdas(c: &Config) -> (Real, Real) {
    let b = &c.body;
    let (t, s) = (b.thigh, b.shank);
    let [lo, hi] = b.joint_range[Joint::Knee.index()];
    let ends = [real::cos(lo.max(0.0)), real::cos(hi.min(real::consts::PI))];
    let rate = |near: Real, far: Real, u: Real| {
        real::fabs(near * (near + far * u)) / (t * t + s * s + 2.0 * t * s * u)
    };
    let most = |near: Real, far: Real| {
        ends.map(|u| rate(near, far, u))
            .into_iter()
            .fold(0.0, Real::max)
    };
    (most(t, s), most(s, t))
}

/// One leg at one tick.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LegTick {
    /// The hip seen from the ankle, world axes (m).
    pub gap: Vec3,
    /// The foot's yaw (rad).
    pub foot_yaw: Real,
    /// The COM's yaw (rad).
    pub com_yaw: Real,
    /// The foot's left, `Vec2::left_of(foot_yaw)`: the roll's test reads
    /// both ticks' gaps across the later one's.
    pub across: Vec2,
}

/// The number of tests: the pitch joints' (the knee's and the lean's,
/// in the split that leaves most), the roll's and the yaw's.
pub const TESTS: usize = 3;

/// The rule for one configuration.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointSpeed {
    budget: Budget,
    /// t^2 + s^2 (m^2).
    legs: Real,
    /// 2 t s (m^2).
    two_ts: Real,
    /// rho: the most the ankle strays horizontally from below the hip
    /// (m).
    rho: Real,
    /// t + s (m).
    length: Real,
    /// dz, the hip's height above the ankle of a foot on the ground (m).
    drop: Real,
}

impl JointSpeed {
    /// The rule for `c` ticking at `tick`, whose walkable feet stray at
    /// most `rho` from below their hips, which stand `drop` above the
    /// ankles; None when a budget is not positive.
    pub fn of(c: &Config, rho: Real, tick: Real, drop: Real) -> Option<JointSpeed> {
        let (t, s) = (c.body.thigh, c.body.shank);
        Some(JointSpeed {
            budget: Budget::of(c, tick)?,
            legs: t * t + s * s,
            two_ts: 2.0 * t * s,
            rho,
            length: t + s,
            drop,
        })
    }

    /// The budgets.
    pub fn budget(&self) -> Budget {
        self.budget
    }

    /// The tests from leg pose `a` to `b` a tick later, each positive
    /// when it holds: the pitch joints' and the roll's as S^2 - X^2 in
    /// lengths over L (each at most its [`JointSpeed::reference`]
    /// squared), the yaw's as a margin (m).
    pub fn tests(&self, a: &LegTick, b: &LegTick) -> [Real; TESTS] {
        let l = self.length;
        let n = |v: Vec3| Vec3::new(v.x / l, v.y / l, v.z / l);
        let (g, h) = (n(a.gap), n(b.gap));
        let sq = |v: Vec3| v.x * v.x + v.y * v.y + v.z * v.z;
        let (ca, cb) = (sq(g), sq(h));
        let df = real::fabs(yaw::difference(a.foot_yaw, b.foot_yaw));
        let dy = yaw::difference(a.com_yaw, b.com_yaw);
        let dpsi = real::fabs(yaw::difference(a.foot_yaw, b.foot_yaw) - dy);
        let Budget {
            knee,
            lean,
            roll,
            yaw,
        } = self.budget;
        let (legs, two_ts) = (self.legs / (l * l), self.two_ts / (l * l));
        let (xa, xb) = (ca - legs, cb - legs);
        let bent = two_ts * two_ts - (xa * xa).max(xb * xb);
        let stretch = (cb - ca) * (cb - ca);
        // The lean: the angle between the gaps, from their cross product.
        let cross = Vec3::new(
            g.y * h.z - g.z * h.y,
            g.z * h.x - g.x * h.z,
            g.x * h.y - g.y * h.x,
        );
        let (turned_sq, lengths) = (sq(cross), ca * cb);
        let dot = g.x * h.x + g.y * h.y + g.z * h.z;
        // The pitch joints: the split that leaves the most.
        let mut pitch = Real::NEG_INFINITY;
        for (k, f) in knee.into_iter().zip(lean) {
            if f <= 0.0 {
                continue;
            }
            let knee_v = (k * k * bent - stretch) / 4.0;
            let s_lean = real::sin(f) - df;
            let lean_v = s_lean * real::fabs(s_lean) * lengths - turned_sq;
            pitch = pitch.max(knee_v.min(lean_v));
        }
        // The roll: the angle between (gap . left, height) at each end,
        // both read across the later tick's left.
        let (ua, ub) = (
            g.x * b.across.x + g.y * b.across.y,
            h.x * b.across.x + h.y * b.across.y,
        );
        let turned = ua * h.z - g.z * ub;
        let (za, zb) = (real::fabs(g.z), real::fabs(h.z));
        let s_roll = real::sin(roll) * za * zb - self.rho / l * df * za.max(zb);
        let roll_v = s_roll * real::fabs(s_roll) - turned * turned;
        // Either angle past a quarter turn fails.
        let ahead = dot.min(ua * ub + g.z * h.z);
        [pitch.min(ahead), roll_v.min(ahead), (yaw - dpsi) * l]
    }

    /// The reference S of the pitch joints' and the roll's tests, their
    /// S with a foot on the ground below its hip (dz below it): the
    /// knee's K t s sin k / L^2 in the widest split there, and sin R (dz /
    /// L)^2. Where a test's S exceeds it, its margin is capped at L S
    /// ([`JointSpeed::margins`]), far from the edge.
    pub fn reference(&self) -> [Real; 2] {
        let l2 = self.length * self.length;
        let x = (self.drop * self.drop - self.legs) / self.two_ts;
        let sin_k = real::sqrt((1.0 - x * x).max(0.0));
        [
            self.budget.knee[0] * self.two_ts * sin_k / (2.0 * l2),
            real::sin(self.budget.roll) * self.drop * self.drop / l2,
        ]
    }

    /// The margins (m) of the least of each test over a plan's ticks
    /// ([`JointSpeed::tests`]): L (S - sqrt(S^2 - V)) for the pitch
    /// joints' and the roll's squared tests V = S'^2 - X^2 (S their
    /// reference), which is L (S - X) where S' = S: linear in the
    /// displacement, as the planner's scaling of a change reads its
    /// margins; the yaw's as it is; each less [`gait_types::REACH_MARGIN`]
    /// (see the module docs).
    pub fn margins(&self, least: [Real; TESTS]) -> [Real; TESTS] {
        let l = self.length;
        let keep = gait_types::REACH_MARGIN as Real / 65536.0;
        let linear = |v: Real, s: Real| {
            if v == Real::INFINITY {
                v
            } else {
                l * (s - real::sqrt((s * s - v).max(0.0))) - keep
            }
        };
        let [pitch, roll] = self.reference();
        let yaw = if least[2] == Real::INFINITY {
            least[2]
        } else {
            least[2] - keep
        };
        [linear(least[0], pitch), linear(least[1], roll), yaw]
    }
}

/// The body at one tick, as the walker samples it: the COM and its yaw,
/// and both feet.
#[derive(Clone, Copy, Debug)]
struct Tick {
    com: Vec2,
    yaw: Real,
    feet: [Foot; 2],
}

/// The legs of `gait` at a tick, for the sides in `legs`.
fn legs(gait: &Gait, t: &Tick, side: Side) -> LegTick {
    let reach = &gait.reach;
    let foot = &t.feet[side as usize];
    let hip = t.com + reach.hips[side as usize].rotated(t.yaw);
    let d = hip - foot.position;
    LegTick {
        gap: Vec3::new(d.x, d.y, reach.drop - foot.z),
        foot_yaw: foot.yaw,
        com_yaw: t.yaw,
        across: Vec2::left_of(foot.yaw),
    }
}

/// The least of each test ([`JointSpeed::tests`]) over the ticks
/// `0..=count` (`at`) of the legs `sides`, from each tick to the next.
fn over(
    gait: &Gait,
    rule: &JointSpeed,
    sides: &[Side],
    count: u16,
    at: impl Fn(u16) -> Tick,
    least: &mut [Real; TESTS],
) {
    let mut before = at(0);
    for k in 1..=count {
        let now = at(k);
        for &side in sides {
            let m = rule.tests(&legs(gait, &before, side), &legs(gait, &now, side));
            for (l, v) in least.iter_mut().zip(m) {
                *l = l.min(v);
            }
        }
        before = now;
    }
}

/// The joint speed margins (knee, lean, roll, yaw) of `plan`, planned
/// from `from`, over the ticks it owns, as the walker samples them
/// ([`crate::walker`]): the left leg's swing to the new left stance in
/// the second half of the cycle before (or, after the start step, both
/// legs over the whole start step), both legs over the first half, and
/// the right leg over the second half (for a stop, both legs over the
/// backward start that ends it). The left leg's swing of the second half
/// lands the next plan's stance, whose margins it is.
pub fn plan_margins(gait: &Gait, from: &CycleStart, plan: &Plan) -> [Real; TESTS] {
    let ground = Foot::ground;
    let mut least = [Real::INFINITY; TESTS];
    let rule = gait.joint_speed;
    let c = gait.config();
    let (n, tick, w) = (gait.ticks_per_step(), gait.tick(), gait.omega());
    let h = c.step_height;
    let low = crate::start::swing_height(h);
    let phase = |i: u16| Real::from(i) / Real::from(n);
    if from.after_start {
        let across = Vec2::left_of(from.right.yaw);
        let at = |j: u16| {
            let (y, _, _) = gait.start().lateral(Real::from(j) * tick);
            let left = match gait.start().swing_phase(j, n) {
                Some(s) => swing::foot(&from.left, &plan.left, s, low),
                None => ground(&from.left),
            };
            Tick {
                com: from.state.position + across * y,
                yaw: from.right.yaw,
                feet: [left, ground(&from.right)],
            }
        };
        over(
            gait,
            &rule,
            &[Side::Left, Side::Right],
            2 * n,
            at,
            &mut least,
        );
    } else {
        let turn = from.command.turn * c.cycle_time;
        let at = |i: u16| {
            let back = -Real::from(n - i) * tick;
            Tick {
                com: propagate(from.state, from.right.position, w, back).position,
                yaw: from.yaw - turn * Real::from(n - i) / Real::from(2 * n),
                feet: [
                    swing::foot(&from.left, &plan.left, phase(i), h),
                    ground(&from.right),
                ],
            }
        };
        over(gait, &rule, &[Side::Left], n, at, &mut least);
    }
    let first = |i: u16| Tick {
        com: propagate(plan.start, plan.left.position, w, Real::from(i) * tick).position,
        yaw: plan.yaw_start + plan.turn * Real::from(i) / Real::from(2 * n),
        feet: [
            ground(&plan.left),
            swing::foot(&from.right, &plan.right, phase(i), h),
        ],
    };
    over(
        gait,
        &rule,
        &[Side::Left, Side::Right],
        n,
        first,
        &mut least,
    );
    match &plan.final_left {
        None => {
            let second = |i: u16| Tick {
                com: propagate(plan.mid, plan.right.position, w, Real::from(i) * tick).position,
                yaw: plan.yaw_start + plan.turn * Real::from(n + i) / Real::from(2 * n),
                // The left foot swings on: the next plan's.
                feet: [ground(&plan.left), ground(&plan.right)],
            };
            over(gait, &rule, &[Side::Right], n, second, &mut least);
        }
        Some(last) => {
            let across = Vec2::left_of(plan.right.yaw);
            let back = |i: u16| {
                let (y, _, _) = gait.start().lateral(c.cycle_time - Real::from(i) * tick);
                let left = match gait.start().stop_swing_phase(i, n) {
                    Some(s) => swing::foot(&plan.left, last, s, low),
                    None => ground(last),
                };
                Tick {
                    com: plan.end.position + across * y,
                    yaw: plan.right.yaw,
                    feet: [left, ground(&plan.right)],
                }
            };
            // The first tick of the backward start follows the first
            // half's last.
            let join = |i: u16| if i == 0 { first(n) } else { back(i - 1) };
            over(
                gait,
                &rule,
                &[Side::Left, Side::Right],
                2 * n + 1,
                join,
                &mut least,
            );
        }
    }
    rule.margins(least)
}

#[cfg(all(test, not(feature = "f32")))]
mod tests {
    use super::*;
    use crate::leg::{foot_in_body, Rot};
    use crate::vec2::Vec2;
    use core::ops::Sub as _;
    use proptest::prelude::*;
    use std::{format, string::String};

    /// The joint angles' changes from one pose to the next against the
    /// limits, for every joint of the leg.
    fn within(c: &Config, a: [Real; 6], b: [Real; 6]) -> Result<(), String> {
        for j in Joint::ALL {
            let i = j.index();
            let speed = real::fabs(b[i] - a[i]) / c.tick;
            let limit = c.body.max_joint_speed[i];
            if speed > limit {
                return Err(format!("{j:?} at {speed} rad/s over {limit}"));
            }
        }
        Ok(())
    }

    /// The largest k in [0, 1] for which `holds` (bisected; `holds(0)`
    /// is taken to hold).
    fn edge(holds: impl Fn(Real) -> bool) -> Real {
        if holds(1.0) {
            return 1.0;
        }
        let (mut lo, mut hi) = (0.0, 1.0);
        for _ in 0..40 {
            let mid = (lo + hi) / 2.0;
            if holds(mid) {
                lo = mid
            } else {
                hi = mid
            }
        }
        lo
    }

    /// A leg's pose a tick apart from another, as the property tests draw
    /// them: the body, the first gap and foot and COM yaws, and the move
    /// (the gap's change, the foot's turn and the COM's).
    struct Case {
        c: Config,
        side: gait_types::Side,
        gap: Vec3,
        foot_yaw: Real,
        com_yaw: Real,
        shift: Vec3,
        turn: Real,
        com_turn: Real,
    }

    /// Drake's body with other legs, limits and torso pitch, and joint
    /// ranges the poses keep within (the ankle roll's range and a cycle's
    /// turn bound a pitched hip's mixing).
    fn body(thigh: Real, shank: Real, pitch: Real, limits: [Real; 6]) -> Config {
        let mut c = Config::drake();
        c.body.thigh = thigh;
        c.body.shank = shank;
        c.body.torso_pitch = pitch;
        c.body.max_joint_speed = limits;
        c.body.joint_range = [[-3.0, 3.0]; 6];
        c.body.joint_range[Joint::Knee.index()] = [0.0, 2.6];
        c.body.joint_range[Joint::AnkleRoll.index()] = [-0.7, 0.7];
        c
    }

    /// The move of `case` scaled to the edge of the rule's tests, where
    /// the rule is put to the test: all of it at once (bisected), or
    /// (`staged`) the turns first and then the gap's shift with the turns
    /// at their edge, so that the yaw and the pitch joints bind together
    /// (such poses reach over 90 % of a limit about twice as often). Then
    /// the leg's own inverse kinematics of both poses: every joint within
    /// its speed limit.
    fn within_at_the_edge(case: &Case, staged: bool) -> Result<(), TestCaseError> {
        let c = &case.c;
        let leg = c.body.leg();
        let reach = c.body.thigh + c.body.shank;
        let d0 = case.gap;
        let d1 = d0 + case.shift;
        prop_assume!(d0.norm() < 0.99 * reach);
        let rho = real::sqrt(d0.x * d0.x + d0.y * d0.y).max(real::sqrt(d1.x * d1.x + d1.y * d1.y));
        // Limits far apart may leave a pitched hip none: validation's
        // error, nothing to test.
        let Some(rule) = JointSpeed::of(c, rho, c.tick, d0.z) else {
            return Ok(());
        };
        let at = |gap: Vec3, foot: Real, com: Real| LegTick {
            gap,
            foot_yaw: foot,
            com_yaw: com,
            across: Vec2::left_of(foot),
        };
        let pa = at(d0, case.foot_yaw, case.foot_yaw + case.com_yaw);
        let moved = |shift: Real, turn: Real| {
            let s = case.shift;
            let d = d0 + Vec3::new(s.x * shift, s.y * shift, s.z * shift);
            at(
                d,
                pa.foot_yaw + case.turn * turn,
                pa.com_yaw + case.com_turn * turn,
            )
        };
        let holds = |b: LegTick| {
            b.gap.norm() < 0.99 * reach && rule.tests(&pa, &b).iter().all(|&v| v >= 0.0)
        };
        let pb = if staged {
            let turn = edge(|k| holds(moved(0.0, k)));
            moved(edge(|k| holds(moved(k, turn))), turn)
        } else {
            let k = edge(|k| holds(moved(k, k)));
            moved(k, k)
        };
        let m = rule.tests(&pa, &pb);
        prop_assert!(m.iter().all(|&v| v >= 0.0));
        // The ankle below the hip by the gap, the COM above the hip.
        let solve = |p: &LegTick| {
            let com = Vec3::new(0.0, 0.0, 1.0);
            let hip_body = c.body.hip(case.side);
            let r_body = Rot::z(p.com_yaw).then(&Rot::y(c.body.torso_pitch));
            let hip = com + r_body.apply(hip_body);
            let ankle = hip.sub(p.gap);
            let sole = Vec3::new(ankle.x, ankle.y, ankle.z - leg.ankle_height);
            let (ankle_b, turn_b) =
                foot_in_body(&leg, com, p.com_yaw, c.body.torso_pitch, sole, p.foot_yaw);
            let s = leg.inverse(hip_body, ankle_b, &turn_b);
            prop_assert!(!s.beyond_reach);
            Ok(s.joints.to_array())
        };
        let (qa, qb) = (solve(&pa)?, solve(&pb)?);
        prop_assert!(
            within(c, qa, qb).is_ok(),
            "{:?} {:?} {:?}",
            within(c, qa, qb),
            m,
            rule.budget()
        );
        Ok(())
    }

    proptest! {
        /// Against the leg's own inverse kinematics: two poses of a leg a
        /// tick apart whose margins hold turn every joint within its speed
        /// limit, on bodies of other proportions, limits and torso
        /// pitches; the poses anywhere within the rooms, moved by up to
        /// the speed a limit allows.
        #[test]
        fn poses_whose_margins_hold_keep_every_joint_within_its_speed(
            thigh in 0.06f64..0.14, shank in 0.06f64..0.14,
            pitch in prop::sample::select(&[0.0, 0.0, 0.15, -0.1, 0.4, -0.4][..]),
            limits in prop::array::uniform6(2.0f64..12.0),
            (ax, ay, drop) in (-0.06f64..0.06, -0.06f64..0.06, 0.6f64..0.95),
            (mx, my, mz) in (-0.03f64..0.03, -0.03f64..0.03, -0.03f64..0.03),
            foot_yaw in -3.0f64..3.0,
            // The COM may turn under a foot that does not (the hip's yaw
            // alone, where a pitched hip mixes it into its pitch most).
            turn in prop_oneof![Just(0.0), -0.3f64..0.3],
            com_turn in -0.3f64..0.3,
            com_yaw in -0.24f64..0.24,
            left in any::<bool>(),
            staged in any::<bool>(),
        ) {
            let case = Case {
                c: body(thigh, shank, pitch, limits),
                side: if left { gait_types::Side::Left } else { gait_types::Side::Right },
                gap: Vec3::new(ax, ay, drop * (thigh + shank)),
                foot_yaw,
                com_yaw,
                shift: Vec3::new(mx, my, mz),
                turn,
                com_turn,
            };
            within_at_the_edge(&case, staged)?;
        }
    }

    /// The angles of R = Rz(yaw) Rx(roll) Ry(pitch), read from its
    /// entries (R21 = sin roll, R01 / R11 = -tan yaw, R20 / R22 = -tan
    /// pitch).
    fn zxy(r: &Rot) -> [Real; 3] {
        let m = &r.0;
        [
            real::atan2(-m[0][1], m[1][1]),
            real::asin(m[2][1]),
            real::atan2(-m[2][0], m[2][2]),
        ]
    }

    proptest! {
        /// A pitched hip's mixing (`Pitched`) against the hip's rotation
        /// G = Ry(-p) Rz(psi) Rx(a) itself: a small move of psi and a
        /// anywhere within the bounds it assumes turns G's third angle
        /// (what the hip pitch gains), its roll and its yaw by no more
        /// than the rates it gives. Dropping the mixing fails here: a
        /// pitched G's third angle moves with psi and a.
        #[test]
        fn a_pitched_hips_angles_move_within_the_mixing_rates(
            pitch in prop_oneof![-0.4f64..-0.02, 0.02f64..0.4],
            roll_end in 0.1f64..0.7,
            (psi, a) in (-1.0f64..1.0, -1.0f64..1.0),
            (dpsi, da) in (-1.0f64..1.0, -1.0f64..1.0),
        ) {
            let mut c = Config::drake();
            c.body.torso_pitch = pitch;
            c.body.joint_range[Joint::AnkleRoll.index()] = [-roll_end, 0.5 * roll_end];
            let k = Pitched::of(&c).expect("Drake's turn and these rolls leave room");
            let (turn, widest) = (c.max_turn * c.cycle_time + PITCHED_MOST, roll_end + PITCHED_MOST);
            let h = 1e-7;
            let (psi, a) = (psi * (turn - h), a * (widest - h));
            let g = |psi: Real, a: Real| zxy(&Rot::y(-pitch).then(&Rot::z(psi)).then(&Rot::x(a)));
            let (g0, g1) = (g(psi, a), g(psi + h * dpsi, a + h * da));
            let (dpsi, da) = (real::fabs(h * dpsi), real::fabs(h * da));
            let slack = 1.0 + 1e-5;
            let moved = |i: usize| real::fabs(g1[i] - g0[i]);
            prop_assert!(moved(2) <= (k.from_yaw * dpsi + k.from_roll * da) * slack + 1e-15,
                "third angle {} over {}", moved(2), k.from_yaw * dpsi + k.from_roll * da);
            prop_assert!(moved(1) <= (dpsi + da) * slack + 1e-15, "roll {}", moved(1));
            prop_assert!(moved(0) <= (dpsi + da) / k.yaw_scale * slack + 1e-15, "yaw {}", moved(0));
        }
    }

    /// The rule is near exact where it binds on Drake's upright legs: the
    /// ankle raised straight towards the hip, bisected to the edge of the
    /// knee's margin, turns the knee at more than 93 % of its limit (the
    /// reserve, and the sine the bound takes at the straighter end of a
    /// 0.15 rad step).
    #[test]
    fn a_lift_to_the_edge_turns_the_knee_near_its_limit() {
        let c = *Config::drake().validate().unwrap().config();
        let rule = JointSpeed::of(&c, 0.1, c.tick, 0.185).unwrap();
        let leg = c.body.leg();
        let hip = Vec3::new(0.0, 0.04, -0.01);
        let at = |z: Real| LegTick {
            gap: Vec3::new(0.02, 0.0, z),
            foot_yaw: 0.0,
            com_yaw: 0.0,
            across: Vec2::new(0.0, 1.0),
        };
        let knee = |z: Real| {
            let s = leg.inverse(hip, hip.sub(Vec3::new(0.02, 0.0, z)), &Rot::z(0.0));
            s.joints.knee
        };
        let from = 0.175;
        let (mut lo, mut hi) = (0.0, 0.05);
        for _ in 0..50 {
            let mid = (lo + hi) / 2.0;
            if rule.tests(&at(from), &at(from - mid))[0] >= 0.0 {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let speed = (knee(from - lo) - knee(from)) / c.tick;
        let limit = c.body.max_joint_speed[Joint::Knee.index()];
        assert!(speed <= limit && speed > 0.93 * limit, "{speed} of {limit}");
    }
}

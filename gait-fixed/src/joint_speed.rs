//! How fast the joints turn from one tick to the next: the reference
//! engine's `joint_speed` (its docs give the reasoning), in fixed point.
//! Per tick and leg the hip seen from the ankle (the gap) is normalised
//! by the leg's length L = thigh + shank to Q2.30, so that the tests'
//! products of four lengths stay exact in 64 bits: the knee's from the
//! gaps' squared lengths, the lean's from their cross product, the roll's
//! from the cross product of (gap . left of the foot, height) at the two
//! ticks, the yaw's from the binary angles. The budgets (radians a tick,
//! their sines and squares, and the scales that turn each test into
//! metres) are derived at validation in the Q67.60 arithmetic of
//! [`crate::wide`] (`Wide`), rounded once.
//!
//! The planner's ticks are the walker's: the COM from the pendulum's
//! tables ([`crate::pendulum::at`]) or the start curve's, the COM's yaw
//! from [`crate::yaw::com`], the feet from the swing tables
//! ([`crate::swing::foot`]); the swing before a plan (the cycle before's
//! second half) back from the plan's start, as the reach's
//! ([`crate::reach`]).
//!
//! Overflow: a normalised component saturates at 1.5 (a walkable leg's
//! gap is at most its length, 1.0), so squares are below 2^62 and every
//! sum of them is added saturating; a pose so far from its hip is refused
//! by the reach's rules, so a saturated test decides nothing.
//!
//! Method: the walker's tables and products; one rounding per
//! normalised component and per narrowed product. Error: the margins are
//! within a few LSB of the reference engine's for the same plans
//! (`the_joint_speed_margins_agree` in `xcheck/tests/crosscheck.rs`).

use crate::config::{Config, ConfigError, Field, Reason};
use crate::gait::Gait;
use crate::mac::mac;
use crate::math::{narrow, q};
use crate::plan::{CycleStart, Plan};
use crate::swing::{self, Foot};
use crate::trig::Angle;
use crate::vec2::{Unit, Vec2};
use crate::wide::{q, W};
use fixed::types::I16F16;
use gait_types::Joint;

/// The knee's shares of the most it may turn (the reference engine's
/// `SPLITS`), in quarters.
const SPLITS: [i128; 3] = [4, 3, 2];

/// The most a pitched hip's yaw and roll parts move in a tick, 0.1 rad
/// (the reference engine's `PITCHED_MOST`).
const fn pitched_most() -> Option<W> {
    W::ONE.div(W::int(10))
}

/// The number of tests: the pitch joints', the roll's, the yaw's.
pub const TESTS: usize = 3;

/// The rule's budgets and constants in Q67.60, for validation's steady
/// walks ([`crate::steady`]) and to derive [`Rule`] from.
#[derive(Clone, Copy)]
pub(crate) struct Wide {
    /// The knee's budget in each split (rad a tick).
    pub knee: [W; 3],
    /// The lean's in each split (0: none).
    pub lean: [W; 3],
    /// The yaw's.
    pub yaw: W,
    /// t^2 + s^2.
    pub legs: W,
    /// 2 t s.
    pub two_ts: W,
    /// The rooms' radius.
    pub rho: W,
    /// t + s.
    pub length: W,
    /// sin F in each split.
    pub sin_lean: [W; 3],
    /// sin R, the roll's budget's sine.
    pub sin_roll: W,
    /// 1 / L.
    pub inv_length: W,
    /// The tests' references S (the reference engine's
    /// `JointSpeed::reference`).
    pub reference: [W; 2],
}

impl Wide {
    /// The rule of `c` ticking at `tick` (T / (2n)), whose walkable feet
    /// stray at most `rho` from below their hips: the reference engine's
    /// `Budget::of`. The error when a
    /// budget is not positive; `None` past the arithmetic's range.
    pub(crate) const fn of(
        c: &Config,
        rho: W,
        tick: W,
        drop: W,
    ) -> Option<Result<Wide, ConfigError>> {
        let b = &c.body;
        let keep = q!(W::int(63).div(W::int(64)));
        let mut per = [W::ZERO; 6];
        let mut i = 0;
        while i < 6 {
            per[i] = q!(q!(W::from_q16(b.max_joint_speed[i]).mul(tick)).mul(keep));
            i += 1;
        }
        let [hy, hr, hp, kn, ap, ar] = per;
        let (t, s) = (W::from_q16(b.thigh), W::from_q16(b.shank));
        let (la, lh) = q!(lambdas(c, t, s));
        let none = Some(Err(ConfigError::new(
            if b.torso_pitch.to_bits() == 0 {
                Field::HipPitchSpeed
            } else {
                Field::TorsoPitch
            },
            Reason::NoJointSpeedBudget,
        )));
        let (yaw, roll, hp) = if b.torso_pitch.to_bits() == 0 {
            (hy, W::min(ar, hr), hp)
        } else {
            let Some((yaw_scale, from_yaw, from_roll)) = q!(pitched(c)) else {
                return none;
            };
            let mixing = q!(from_yaw.add(from_roll));
            let share = W::min(
                W::min(
                    W::min(hr, q!(yaw_scale.mul(hy))).half(),
                    q!(hp.div(q!(W::int(4).mul(mixing)))),
                ),
                q!(pitched_most()),
            );
            let (yaw, roll) = (share, W::min(share, ar));
            let moved = q!(q!(from_yaw.mul(yaw)).add(q!(from_roll.mul(roll))));
            (yaw, roll, q!(hp.sub(moved)))
        };
        let most = W::min(W::min(kn, q!(ap.div(la))), q!(hp.div(lh)));
        let mut knee = [W::ZERO; 3];
        let mut lean = [W::ZERO; 3];
        let mut some = false;
        let mut k = 0;
        while k < 3 {
            let share = q!(W::int(SPLITS[k] as i64).div(W::int(4)));
            knee[k] = W::min(q!(share.mul(most)), W::ONE);
            let f = W::min(
                q!(ap.sub(q!(la.mul(knee[k])))),
                q!(hp.sub(q!(lh.mul(knee[k])))),
            );
            lean[k] = W::min(W::max(f, W::ZERO), W::ONE);
            if W::ZERO.lt(lean[k]) {
                some = true;
            }
            k += 1;
        }
        let (roll, yaw) = (W::min(roll, W::ONE), W::min(yaw, W::ONE));
        if !some || !W::ZERO.lt(roll) || !W::ZERO.lt(yaw) {
            return none;
        }
        let two_ts = q!(q!(t.mul(s)).add(q!(t.mul(s))));
        let length = q!(t.add(s));
        let mut sin_lean = [W::ZERO; 3];
        let mut k = 0;
        while k < 3 {
            if W::ZERO.lt(lean[k]) {
                let (sf, _) = q!(lean[k].sin_cos());
                sin_lean[k] = sf;
            }
            k += 1;
        }
        let (sin_roll, _) = q!(roll.sin_cos());
        let legs = q!(q!(t.mul(t)).add(q!(s.mul(s))));
        let l2 = q!(length.mul(length));
        let x = q!(q!(q!(drop.mul(drop)).sub(legs)).div(two_ts));
        let rest = q!(W::ONE.sub(q!(x.mul(x))));
        let sin_k = q!(W::max(rest, W::ZERO).sqrt());
        let drop_sq = q!(q!(drop.mul(drop)).div(l2));
        let pitch = q!(q!(q!(knee[0].mul(two_ts)).mul(sin_k)).div(q!(l2.add(l2))));
        let reference = [pitch, q!(sin_roll.mul(drop_sq))];
        Some(Ok(Wide {
            knee,
            lean,
            yaw,
            legs: q!(q!(t.mul(t)).add(q!(s.mul(s)))),
            two_ts,
            rho,
            length,
            sin_lean,
            sin_roll,
            inv_length: q!(W::ONE.div(length)),
            reference,
        }))
    }
}

/// lambda_a and lambda_h (the reference engine's `lambdas`).
const fn lambdas(c: &Config, t: W, s: W) -> Option<(W, W)> {
    let [lo, hi] = c.body.joint_range[Joint::Knee.index()];
    let lo = if lo.to_bits() > 0 {
        W::from_q16(lo)
    } else {
        W::ZERO
    };
    let hi = W::min(W::from_q16(hi), crate::wide::PI);
    let (_, u0) = q!(lo.sin_cos());
    let (_, u1) = q!(hi.sin_cos());
    let la = W::max(q!(rate(t, s, u0)), q!(rate(t, s, u1)));
    let lh = W::max(q!(rate(s, t, u0)), q!(rate(s, t, u1)));
    Some((la, lh))
}

/// |dmu/dk| = |near (near + far u)| / (near^2 + far^2 + 2 near far u) at
/// u = cos k, for the triangle's angle opposite `near`'s neighbour.
const fn rate(near: W, far: W, u: W) -> Option<W> {
    let num = q!(near.mul(q!(near.add(q!(far.mul(u)))))).abs();
    let nf = q!(near.mul(far));
    let den = q!(q!(q!(near.mul(near)).add(q!(far.mul(far)))).add(q!(q!(nf.add(nf)).mul(u))));
    num.div(den)
}

/// A pitched hip's mixing (the reference engine's `Pitched::of`):
/// (cos(hip roll) at least, |dg2| per |dpsi|, |dg2| per |da|), or `None`
/// inside when U or V leaves no room.
const fn pitched(c: &Config) -> Option<Option<(W, W, W)>> {
    let b = &c.body;
    let most = q!(pitched_most());
    let [lo, hi] = b.joint_range[Joint::AnkleRoll.index()];
    let widest = q!(W::max(W::from_q16(lo).abs(), W::from_q16(hi).abs()).add(most));
    let turn = q!(q!(W::from_q16(c.max_turn).mul(W::from_q16(c.cycle_time))).add(most));
    let quarter = crate::wide::PI.half();
    if !widest.lt(quarter) || !turn.lt(quarter) {
        return Some(None);
    }
    let (sp, cp) = q!(W::from_q16(b.torso_pitch).sin_cos());
    let sp = sp.abs();
    let (sa, ca) = q!(widest.sin_cos());
    let (st, _) = q!(turn.sin_cos());
    let u = q!(q!(cp.mul(sa)).add(q!(sp.mul(st))));
    let v = q!(q!(cp.mul(ca)).sub(q!(q!(sp.mul(st)).mul(sa))));
    if !u.lt(W::ONE) || !W::ZERO.lt(v) {
        return Some(None);
    }
    let v2 = q!(v.mul(v));
    let yaw_scale = q!(q!(W::ONE.sub(q!(u.mul(u)))).sqrt());
    let from_yaw = q!(q!(sp.mul(q!(q!(sp.mul(sa)).add(q!(cp.mul(st)))))).div(v2));
    let from_roll = q!(q!(sp.mul(q!(q!(cp.mul(sa)).add(q!(sp.mul(st)))))).div(v2));
    Some(Some((yaw_scale, from_yaw, from_roll)))
}

/// Q2.30 bits of a Q67.60 value, rounded; `None` past the range.
const fn q30(x: W) -> Option<i32> {
    let r = (x.0 + (1 << 29)) >> 30;
    if r > i32::MAX as i128 || r < i32::MIN as i128 {
        None
    } else {
        Some(r as i32)
    }
}

/// The nearest integer to a Q67.60 value; `None` past `i32`.
const fn int(x: W) -> Option<i32> {
    let r = (x.0 + (1 << 59)) >> 60;
    if r > i32::MAX as i128 || r < i32::MIN as i128 {
        None
    } else {
        Some(r as i32)
    }
}

/// Q16.16 bits of a Q67.60 value, rounded.
const fn q16(x: W) -> Option<i32> {
    match x.to_q16() {
        Some(v) => Some(v.to_bits()),
        None => None,
    }
}

/// The rule as the planner reads it: every length in units of the leg's
/// length L, Q2.30.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Rule {
    /// 1 / L in Q8.24 bits: a Q16.16 length times it is Q24.40, 10 bits
    /// above Q2.30.
    inv_length: i32,
    /// (t^2 + s^2) / L^2, Q2.30.
    legs: i32,
    /// (2 t s / L^2)^2, Q4.60.
    two_ts_sq: i64,
    /// K^2 in each split, Q2.30 (0: no split).
    knee_sq: [i32; 3],
    /// sin F in each split, Q2.30 (0: no split).
    sin_lean: [i32; 3],
    /// (sin F)^2 in each split, Q2.30: the lean's budget of a foot that
    /// does not turn, rounded as [`Rule::tests`] rounds it.
    sin_lean_sq: [i32; 3],
    /// sin R, Q2.30.
    sin_roll: i32,
    /// rho / L, Q2.30.
    rho: i32,
    /// Y in angle units (2^32 a turn).
    yaw_units: i32,
    /// L 2 pi 2^16: angle units times it, over 2^32, are Q16.16 metres
    /// of arc at the leg's length.
    arc: i32,
    /// L, Q16.16.
    length: i32,
    /// The references S of the pitch joints' and the roll's tests, Q2.30
    /// (the reference engine's `JointSpeed::reference`).
    reference: [i32; 2],
}

impl Rule {
    /// `wide` rounded for the planner; `None` past its range.
    pub(crate) const fn of(wide: &Wide) -> Option<Rule> {
        let l = wide.length;
        let l2 = q!(l.mul(l));
        let two_ts = q!(wide.two_ts.div(l2));
        let mut knee_sq = [0; 3];
        let mut sin_lean = [0; 3];
        let mut sin_lean_sq = [0; 3];
        let mut k = 0;
        while k < 3 {
            if W::ZERO.lt(wide.lean[k]) {
                let kk = wide.knee[k];
                knee_sq[k] = q!(q30(q!(kk.mul(kk))));
                let sin = q!(q30(wide.sin_lean[k]));
                sin_lean[k] = sin;
                // n30 of sin |sin| (sin F in (0, 1]: below 2^60, so the
                // shift is n30's rounding without its saturation).
                let s = sin as i64;
                sin_lean_sq[k] = ((s * s.abs() + (1 << 29)) >> 30) as i32;
            }
            k += 1;
        }
        let units = q!(q!(wide.yaw.mul(W::int(1 << 31))).div(crate::wide::PI));
        let arc =
            q!(q!(q!(l.mul(crate::wide::PI)).add(q!(l.mul(crate::wide::PI)))).mul(W::int(1 << 16)));
        let inv = q!(W::ONE.div(l));
        let two_ts_sq = q!(two_ts.mul(two_ts));

        Some(Rule {
            inv_length: q!(inv.to_q24()),
            legs: q!(q30(q!(wide.legs.div(l2)))),
            // Below 1 (2 t s <= t^2 + s^2 < L^2): 2^60 in Q4.60.
            two_ts_sq: two_ts_sq.0 as i64,
            knee_sq,
            sin_lean,
            sin_lean_sq,
            sin_roll: q!(q30(wide.sin_roll)),
            rho: q!(q30(q!(wide.rho.div(l)))),
            yaw_units: q!(int(units)),
            arc: q!(int(arc)),
            length: q!(q16(l)),
            reference: [q!(q30(wide.reference[0])), q!(q30(wide.reference[1]))],
        })
    }
}

/// pi / 2 in Q2.30 bits: angle units (2^32 a turn) times it, over 2^30,
/// are Q2.30 radians.
const HALF_PI_Q30: i32 = 1_686_629_713;

/// The largest normalised component, 1.5 in Q2.30 (see the module docs).
const MOST: i32 = 3 << 29;

/// Q4.60 to Q2.30, rounded and saturated.
#[inline(always)]
fn n30(x: i64) -> i32 {
    narrow::<30>(x.saturating_add(1 << 29)).to_bits()
}

/// x^2, Q2.30 to Q4.60 (below 2^62 for |x| < 2).
#[inline(always)]
fn sq(x: i32) -> i64 {
    mac(0, x, x)
}

/// The horizontal part of the normalised gap `g` along `left`, Q2.30.
#[inline(always)]
fn along(g: [i32; 3], left: Unit) -> i32 {
    n30(mac(
        mac(0, g[0], left.cos.to_bits()),
        g[1],
        left.sin.to_bits(),
    ))
}

/// One leg at one tick, normalised.
#[derive(Clone, Copy, Debug)]
pub struct LegTick {
    /// The hip seen from the ankle over L, Q2.30 (saturated at 1.5).
    g: [i32; 3],
    /// Its squared length, Q2.30.
    c2: i32,
    /// The foot's yaw.
    foot_yaw: Angle,
    /// The COM's yaw.
    com_yaw: Angle,
    /// The foot's left.
    left: Unit,
}

impl Rule {
    /// A leg whose hip is `gap` from its ankle (horizontal, and the height),
    /// its foot turned to `foot_yaw` (whose left is `left`) and the COM to
    /// `com_yaw`.
    #[inline(always)]
    pub fn leg(
        &self,
        gap: Vec2,
        height: I16F16,
        foot_yaw: Angle,
        com_yaw: Angle,
        left: Unit,
    ) -> LegTick {
        // Q16.16 times Q8.24 is Q24.40: 10 bits above Q2.30.
        let norm = |v: I16F16| {
            let p = mac(1 << 9, v.to_bits(), self.inv_length) >> 10;
            p.clamp(-i64::from(MOST), i64::from(MOST)) as i32
        };
        let g = [norm(gap.x), norm(gap.y), norm(height)];
        let c2 = n30(sq(g[0]).saturating_add(sq(g[1])).saturating_add(sq(g[2])));
        LegTick {
            g,
            c2,
            foot_yaw,
            com_yaw,
            left,
        }
    }

    /// The tests from `a` to `b` a tick later (the reference engine's
    /// `JointSpeed::tests`): the pitch joints' and the roll's S^2 - X^2
    /// in Q4.60, the yaw's margin in Q16.16 bits.
    pub fn tests(&self, a: &LegTick, b: &LegTick) -> [i64; TESTS] {
        let (ca, cb) = (a.c2, b.c2);
        let turn = b.foot_yaw.minus(a.foot_yaw);
        let df = n30(mac(0, turn.saturating_abs(), HALF_PI_Q30));
        let dpsi = turn
            .wrapping_sub(b.com_yaw.minus(a.com_yaw))
            .saturating_abs();
        // The knee.
        let (xa, xb) = (ca.saturating_sub(self.legs), cb.saturating_sub(self.legs));
        let bent = n30(self.two_ts_sq - sq(xa).max(sq(xb)));
        let stretch = sq(cb.saturating_sub(ca));
        // The lean: the cross product of the gaps.
        let ([ax, ay, az], [bx, by, bz]) = (a.g, b.g);
        let cross = |p: i32, q: i32, r: i32, s: i32| n30(mac(0, p, q).saturating_sub(mac(0, r, s)));
        let (cx, cy, cz) = (
            cross(ay, bz, az, by),
            cross(az, bx, ax, bz),
            cross(ax, by, ay, bx),
        );
        let turned_sq = sq(cx).saturating_add(sq(cy)).saturating_add(sq(cz));
        let lengths = n30(mac(0, ca, cb));
        let dot = mac(mac(mac(0, ax, bx), ay, by), az, bz);
        let mut pitch = i64::MIN;
        for k in 0..3 {
            let sin = self.sin_lean[k];
            if sin == 0 {
                continue;
            }
            let knee = mac(0, self.knee_sq[k], bent).saturating_sub(stretch) >> 2;
            let s2 = if df == 0 {
                self.sin_lean_sq[k]
            } else {
                let s = sin.saturating_sub(df);
                n30(mac(0, s, s.saturating_abs()))
            };
            let lean = mac(0, s2, lengths).saturating_sub(turned_sq);
            pitch = pitch.max(knee.min(lean));
        }
        // The roll: (gap . left, height) at both ticks, across b's left
        // (a's own when the foot did not turn).
        let ua = along(a.g, b.left);
        let ub = along(b.g, b.left);
        let turned = n30(mac(0, ua, bz).saturating_sub(mac(0, az, ub)));
        let (za, zb) = (az.saturating_abs(), bz.saturating_abs());
        let both = n30(mac(0, za, zb));
        // n30 of a zero product is zero: a foot that does not turn
        // swings nothing.
        let swing = if df == 0 {
            0
        } else {
            n30(mac(0, self.rho, n30(mac(0, df, za.max(zb)))))
        };
        let s_roll = n30(mac(0, self.sin_roll, both)).saturating_sub(swing);
        let roll = mac(0, s_roll, s_roll.saturating_abs()).saturating_sub(sq(turned));
        // Either angle past a quarter turn fails.
        let ahead = dot.min(mac(mac(0, ua, ub), az, bz));
        let yaw = crate::mac::round_high(mac(0, self.yaw_units.saturating_sub(dpsi), self.arc));
        [pitch.min(ahead), roll.min(ahead), i64::from(yaw)]
    }

    /// The margins (m) of the least of each test over a plan's ticks (the
    /// reference engine's `JointSpeed::margins`): L (S - sqrt(S^2 - V))
    /// for the squared tests, the root floored (`arc::isqrt`), each less
    /// [`gait_types::REACH_MARGIN`].
    pub fn margins(&self, least: [i64; TESTS]) -> [I16F16; TESTS] {
        let keep = gait_types::REACH_MARGIN;
        // By index, not by value: a closure of an i64 and an i32 reads
        // some of them from the stack on AVR (docs/AVR-TOOLCHAIN.md).
        let linear = |k: usize| {
            let (v, s) = (least[k], self.reference[k]);
            if v == i64::MAX {
                return I16F16::MAX;
            }
            let room = sq(s).saturating_sub(v).max(0);
            let root = crate::arc::isqrt(room as u64) as i32;
            let m = narrow::<30>(mac(1 << 29, s.saturating_sub(root), self.length)).to_bits();
            q(m.saturating_sub(keep))
        };
        let yaw = match least[2] {
            i64::MAX => i32::MAX,
            v => (v.clamp(i64::from(i32::MIN), i64::from(i32::MAX)) as i32).saturating_sub(keep),
        };
        [linear(0), linear(1), q(yaw)]
    }
}

/// The body at one tick as the walker samples it: the COM, its yaw, both
/// feet.
#[derive(Clone, Copy, Debug)]
struct Tick {
    com: Vec2,
    yaw: Angle,
    feet: [Foot; 2],
}

/// Heading units, cached across ticks: a stance foot keeps its yaw, and
/// a walk that does not turn keeps the COM's. A turning COM's heading is
/// turned tick by tick by the first tick's turn (its yaw moves by the
/// same units each tick, give or take the one its rounding takes), four
/// products for a sine and cosine: the headings drift by a unit of 2^-30
/// a tick at most, below 2^-24 over a cycle.
#[derive(Clone, Copy)]
struct Headings {
    cached: [(Angle, Unit); 3],
    /// The COM's turn a tick, and its unit vector, once known.
    step: Option<(i32, Unit)>,
}

/// `a` turned by `b`, in Q2.30 rounded.
#[inline(always)]
fn rotate(a: Unit, b: Unit) -> Unit {
    let (ac, as_, bc, bs) = (
        a.cos.to_bits(),
        a.sin.to_bits(),
        b.cos.to_bits(),
        b.sin.to_bits(),
    );
    let r = |p: i64| fixed::types::I2F30::from_bits(n30(p));
    Unit {
        cos: r(mac(0, ac, bc).saturating_sub(mac(0, as_, bs))),
        sin: r(mac(0, as_, bc).saturating_add(mac(0, ac, bs))),
    }
}

impl Headings {
    fn new() -> Headings {
        let none = (Angle(0), Unit::of(Angle(0)));
        Headings {
            cached: [none; 3],
            step: None,
        }
    }

    /// The heading of `angle`, in slot `k` (0 the COM's, 1 and 2 the
    /// feet's).
    fn of(&mut self, k: usize, angle: Angle) -> Unit {
        let (was, unit) = self.cached[k];
        if was == angle {
            return unit;
        }
        let turn = angle.minus(was);
        let next = match self.step {
            Some((units, by)) if k == 0 && turn.abs_diff(units) <= 1 => rotate(unit, by),
            _ => Unit::of(angle),
        };
        self.cached[k] = (angle, next);
        next
    }

    /// Turns the COM's heading by `turn` units a tick from here on.
    fn turning(&mut self, turn: i32) {
        self.step = (turn != 0).then(|| (turn, Unit::of(Angle(turn as u32))));
    }
}

/// The legs `sides` (left, right) at tick `t`.
fn legs(g: &Gait, t: &Tick, sides: [bool; 2], headings: &mut Headings) -> [Option<LegTick>; 2] {
    let heading = headings.of(0, t.yaw);
    let hips = g.reach.hips(t.com, heading);
    let mut out = [None, None];
    for side in 0..2 {
        if !sides[side] {
            continue;
        }
        let foot = &t.feet[side];
        let left = headings.of(1 + side, foot.yaw).left();
        let gap = hips[side] - foot.position;
        let height = crate::math::sub(g.reach.drop(), foot.z);
        out[side] = Some(g.joint_speed.leg(gap, height, foot.yaw, t.yaw, left));
    }
    out
}

/// The least of each test's margin over the ticks `0..=count` (`at`) of
/// the legs `sides`, from each tick to the next.
fn over(
    g: &Gait,
    sides: [bool; 2],
    count: u16,
    at: impl Fn(u16) -> Tick,
    least: &mut [i64; TESTS],
) {
    // One tick at a time: on AVR the planner's stack and the statics
    // share 8 KB.
    let mut headings = Headings::new();
    let mut then = at(0);
    let yaw = then.yaw;
    let mut before = legs(g, &then, sides, &mut headings);
    then = at(1.min(count));
    headings.turning(then.yaw.minus(yaw));
    for k in 1..=count {
        let now = legs(g, &then, sides, &mut headings);
        if k < count {
            then = at(k + 1);
        }
        for side in 0..2 {
            if let (Some(a), Some(b)) = (&before[side], &now[side]) {
                let m = g.joint_speed.tests(a, b);
                for (l, v) in least.iter_mut().zip(m) {
                    *l = (*l).min(v);
                }
            }
        }
        before = now;
    }
}

/// The joint speed margins (pitch joints, roll, yaw) of `plan`, planned
/// from `from`, over the ticks it owns (the reference engine's
/// `joint_speed::plan_margins`). A call: the AVR's code for it is long.
#[inline(never)]
pub fn plan_margins(g: &Gait, from: &CycleStart, plan: &Plan) -> [I16F16; TESTS] {
    let mut least = [i64::MAX; TESTS];
    let n = g.ticks_per_step;
    let t = &g.tables;
    let (both, left, right) = ([true, true], [true, false], [false, true]);
    if from.after_start {
        let across = Unit::of(plan.yaw_start).left();
        let at = |j: u16| {
            let y = crate::start::lateral(g, j).offset;
            let foot = match crate::start::left_swing(g, j) {
                Some((b, z)) => swing::foot(&from.left, &plan.left, b, z),
                None => Foot::ground(&from.left),
            };
            Tick {
                com: from.state.position + Vec2::of_unit(across, y),
                yaw: plan.yaw_start,
                feet: [foot, Foot::ground(&from.right)],
            }
        };
        over(g, both, 2 * n, at, &mut least);
    } else {
        // The cycle before's second half, back from this one's start.
        let before = crate::trig::turn_units(from.command.turn, g.turn_units_per_rate);
        let yaw_start = from.yaw.offset(before.wrapping_neg());
        let offset = from.state.position - from.right.position;
        let velocity = from.state.velocity;
        let at = |i: u16| {
            let k = usize::from(n - i);
            let (c, w) = (
                crate::count::read(&t.cosh, k),
                crate::count::read(&t.sinh_over_omega, k),
            );
            // Two arguments, the pivot added outside: a closure of three
            // read one from the stack on AVR (docs/AVR-TOOLCHAIN.md).
            let along = |o: I16F16, v: I16F16| {
                crate::math::Acc::ZERO
                    .mul(o, c)
                    .mul(v.saturating_neg(), w)
                    .round()
            };
            let p = from.right.position;
            let com = Vec2::new(
                crate::math::add(p.x, along(offset.x, velocity.x)),
                crate::math::add(p.y, along(offset.y, velocity.y)),
            );
            let i = usize::from(i);
            let (b, z) = (
                crate::count::read(&t.blend, i),
                crate::count::read(&t.height, i),
            );
            Tick {
                com,
                yaw: crate::yaw::com(yaw_start, before, n + i as u16, g.tick_fraction),
                feet: [
                    swing::foot(&from.left, &plan.left, b, z),
                    Foot::ground(&from.right),
                ],
            }
        };
        over(g, left, n, at, &mut least);
    }
    let cycle = |j: u16| {
        let com = crate::pendulum::at(g, j, &plan.start, &plan.left.position, &plan.right.position);
        let yaw = crate::yaw::com(plan.yaw_start, plan.turn, j, g.tick_fraction);
        let right = if j <= n {
            let i = usize::from(j);
            let (b, z) = (
                crate::count::read(&t.blend, i),
                crate::count::read(&t.height, i),
            );
            swing::foot(&from.right, &plan.right, b, z)
        } else {
            Foot::ground(&plan.right)
        };
        Tick {
            com: com.position,
            yaw,
            feet: [Foot::ground(&plan.left), right],
        }
    };
    over(g, both, n, cycle, &mut least);
    match &plan.final_left {
        None => over(g, right, n, |i| cycle(n + i), &mut least),
        Some(last) => {
            let across = Unit::of(plan.right.yaw).left();
            let back = |i: u16| {
                let y = crate::start::lateral(g, 2 * n - i).offset;
                let k = 2 * i;
                let foot = if k < n {
                    let k = usize::from(k);
                    let (b, z) = (
                        crate::count::read(&t.blend, k),
                        crate::start::swing_height(crate::count::read(&t.height, k)),
                    );
                    swing::foot(&plan.left, last, b, z)
                } else {
                    Foot::ground(last)
                };
                Tick {
                    com: plan.end.position + Vec2::of_unit(across, y),
                    yaw: plan.right.yaw,
                    feet: [foot, Foot::ground(&plan.right)],
                }
            };
            // The first tick of the backward start follows the first
            // half's last.
            let join = |i: u16| if i == 0 { cycle(n) } else { back(i - 1) };
            over(g, both, 2 * n + 1, join, &mut least);
        }
    }
    g.joint_speed.margins(least)
}

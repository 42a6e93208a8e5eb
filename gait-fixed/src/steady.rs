//! Whether each speed limit can be reached: the steady walk at the limit
//! and the first and last changes of the way there, in the Q67.60
//! arithmetic of [`crate::wide`], as `const fn`s for
//! [`crate::Config::validate`]. The same walks and rules as the reference
//! engine's `walkability::steady`, `walkability::change` and
//! `walkability::unreachable_limit` (whose docs give the reasoning).
//!
//! A walking cycle here is the planner's: from the COM state, yaw and the
//! stances before, the stances solve (2.3.14) to the chord of (2.1) and
//! the end velocity (2.2.3.1), the right one from the divergent component
//! ([`crate::foot_solve`]), the COM follows the pendulum (2.3.1)-(2.3.4),
//! and the margins are the planner's ([`crate::walkability`]): the ZMP at
//! the four step ends, the five clearances, the two gaps before the
//! foot-gap clamps and the legs' reach over their stances, where the
//! right foot lifts and over both swings ([`crate::reach`]). Each cycle
//! of a steady walk is the cycle before moved
//! by one cycle's rigid motion, so its stances before are its own moved
//! back.
//!
//! Method: direct evaluation; sine and cosine by their series
//! ([`W::sin_cos`]); the pendulum's cosh and sinh at each tick stepped
//! from the last by the addition theorems, the swing curves evaluated at
//! each tick. Nothing is read from the gait's Q16.16 tables or rounded
//! values, which the walker uses: validation's verdict is the
//! reference's, and the walker's rounding is what
//! [`gait_types::REACH_MARGIN`] keeps room for. Error: a few hundred
//! units of 2^-60, against a margin of 2^-12 m (the change margins of the
//! two configurations in xcheck/tests/regressions.rs agree with the
//! reference's to 6e-16 m).

use crate::config::{Config, ConfigError, Field, Reason, YawSplit};
use crate::wide::{q, W};
use fixed::types::I16F16;

/// A point or vector in the plane.
#[derive(Clone, Copy)]
struct P {
    x: W,
    y: W,
}

impl P {
    const ZERO: P = P {
        x: W::ZERO,
        y: W::ZERO,
    };
    const fn add(self, o: P) -> Option<P> {
        Some(P {
            x: q!(self.x.add(o.x)),
            y: q!(self.y.add(o.y)),
        })
    }
    const fn sub(self, o: P) -> Option<P> {
        Some(P {
            x: q!(self.x.sub(o.x)),
            y: q!(self.y.sub(o.y)),
        })
    }
    const fn scale(self, k: W) -> Option<P> {
        Some(P {
            x: q!(self.x.mul(k)),
            y: q!(self.y.mul(k)),
        })
    }
    const fn dot(self, o: P) -> Option<W> {
        q!(self.x.mul(o.x)).add(q!(self.y.mul(o.y)))
    }
    /// Turned by the angle of (sin, cos).
    const fn turned(self, (s, c): (W, W)) -> Option<P> {
        Some(P {
            x: q!(q!(self.x.mul(c)).sub(q!(self.y.mul(s)))),
            y: q!(q!(self.x.mul(s)).add(q!(self.y.mul(c)))),
        })
    }
}

/// The unit vectors along and across (to the left of) a foot at `yaw`.
const fn axes(yaw: W) -> Option<(P, P)> {
    let (s, c) = q!(yaw.sin_cos());
    Some((P { x: c, y: s }, P { x: s.neg(), y: c }))
}

/// What the steady walk needs of the derived gait, in Q60.
#[derive(Clone, Copy)]
pub(crate) struct Pendulum {
    /// omega.
    pub omega: W,
    /// cosh and sinh of omega T/2.
    pub ch: W,
    /// See `ch`.
    pub sh: W,
    /// Row 1 of A^-1 (2.3.14).
    pub m11: W,
    /// See `m11`.
    pub m12: W,
    /// The end velocity's lateral term and forward gain (2.2.1.3),
    /// (2.2.2.3).
    pub lateral_speed: W,
    /// See `lateral_speed`.
    pub forward_gain: W,
    /// 1 - f^2, the point-mass share of the COM offset (sec. 1.4).
    pub share: W,
}

/// The products and quotients of [`Pendulum`] every cycle uses, once.
#[derive(Clone, Copy)]
struct Terms {
    /// 2 c s / w and 2 c s w, c^2 + s^2 (2.3.12)-(2.3.13).
    cross_over_w: W,
    cross_w: W,
    sum_sq: W,
    /// s / w and w s (2.3.1)-(2.3.2).
    s_over_w: W,
    w_s: W,
    /// 1 / w, e = c + s and 1 / (1 - e) (crate::foot_solve).
    inv_w: W,
    growth: W,
    inv_one_minus_growth: W,
    /// The stances' shares of the turn (2.3.16)-(2.3.17).
    left_share: W,
    right_share: W,
}

impl Terms {
    const fn of(p: &Pendulum, split: YawSplit) -> Option<Terms> {
        let (ch, sh, w) = (p.ch, p.sh, p.omega);
        let two_cs = q!(W::int(2).mul(q!(ch.mul(sh))));
        let growth = q!(ch.add(sh));
        let (left_share, right_share) = q!(shares(split));
        Some(Terms {
            cross_over_w: q!(two_cs.div(w)),
            cross_w: q!(two_cs.mul(w)),
            sum_sq: q!(q!(ch.mul(ch)).add(q!(sh.mul(sh)))),
            s_over_w: q!(sh.div(w)),
            w_s: q!(w.mul(sh)),
            inv_w: q!(W::ONE.div(w)),
            growth,
            inv_one_minus_growth: q!(W::ONE.div(q!(W::ONE.sub(growth)))),
            left_share,
            right_share,
        })
    }
}

/// The margins of one stance's ZMP: |share d . a| within the half side
/// less the zmp margin along each foot axis a; the smallest.
const fn zmp_room(p: &Pendulum, c: &Config, offset: P, (along, across): (P, P)) -> Option<W> {
    let d = q!(offset.scale(p.share));
    let m = W::from_q16(c.zmp_margin);
    let l = q!(q!(W::from_q16(c.foot_length).half().sub(m)).sub(q!(d.dot(along)).abs()));
    let w = q!(q!(W::from_q16(c.foot_width).half().sub(m)).sub(q!(d.dot(across)).abs()));
    Some(if l.lt(w) { l } else { w })
}

/// S of the clearance rule for a foot turned by up to `delta`.
const fn clearance(c: &Config, delta: W, half_diagonal: W) -> Option<W> {
    let (s, cos) = q!(delta.sin_cos());
    let s = s.abs();
    let (l, w) = (W::from_q16(c.foot_length), W::from_q16(c.foot_width));
    let reach = if q!(cos.mul(l)).lt(q!(s.mul(w))) {
        half_diagonal
    } else {
        q!(q!(w.half().mul(cos)).add(q!(l.half().mul(s))))
    };
    q!(w.half().add(W::from_q16(c.min_foot_gap))).add(reach)
}

/// The larger of |a - stance| and |b - stance|.
const fn turned(stance: W, a: W, b: W) -> Option<W> {
    let (da, db) = (q!(a.sub(stance)).abs(), q!(b.sub(stance)).abs());
    Some(if da.lt(db) { db } else { da })
}

/// The reach margin ([`crate::reach`]) of the leg on `side` (1 left, -1
/// right) over the sole at `sole`, the COM at `com` with `yaw`.
const fn reach(r: &crate::reach::Wide, com: P, yaw: W, side: i128, sole: P) -> Option<W> {
    let hip = q!(com.add(q!(hip_offset(r, yaw, side))));
    let d = q!(hip.sub(sole));
    q!(r.ground.sub(q!(d.dot(d)))).mul(r.scale)
}

/// The leg's hip offset on `side` (1 left, -1 right) turned by `yaw`.
const fn hip_offset(r: &crate::reach::Wide, yaw: W, side: i128) -> Option<P> {
    let offset = P {
        x: r.forward,
        y: W(r.half_width.0 * side),
    };
    offset.turned(q!(yaw.sin_cos()))
}

/// The largest square along one axis of the hip's offset from the sole
/// over a stance (the COM's offsets `u` and velocities `v` at its ends,
/// the hip's offset `h` and its `sway`), as [`crate::reach`] bounds it.
const fn axis(r: &crate::reach::Wide, u: [W; 2], v: [W; 2], h: W, sway: W) -> Option<W> {
    let (mut lo, mut hi) = if u[0].lt(u[1]) {
        (u[0], u[1])
    } else {
        (u[1], u[0])
    };
    let reverses = (v[0].0 < 0 && v[1].0 > 0) || (v[0].0 > 0 && v[1].0 < 0);
    if reverses {
        let k = q!(v[0].mul(r.inv_omega));
        let gap = q!(q!(u[0].mul(u[0])).sub(q!(k.mul(k))));
        let root = if gap.0 > 0 { q!(gap.sqrt()) } else { W::ZERO };
        let turning = if u[0].0 < 0 { root.neg() } else { root };
        if turning.lt(lo) {
            lo = turning;
        }
        if hi.lt(turning) {
            hi = turning;
        }
    }
    let lo = q!(q!(lo.add(h)).sub(sway));
    let hi = q!(q!(hi.add(h)).add(sway));
    let (a, b) = (q!(lo.mul(lo)), q!(hi.mul(hi)));
    Some(if a.lt(b) { b } else { a })
}

/// The reach margin of the leg on `side` over its stance foot at `sole`
/// for the whole stance: the COM at `x` and `v` at its ends, its yaw
/// `mid_yaw` in the middle, turning by `turn` (rad).
const fn stance_reach(
    r: &crate::reach::Wide,
    x: [P; 2],
    v: [P; 2],
    mid_yaw: W,
    turn: W,
    side: i128,
    sole: P,
) -> Option<W> {
    let h = q!(hip_offset(r, mid_yaw, side));
    let sway = q!(r.offset.mul(turn.abs())).half();
    let (u0, u1) = (q!(x[0].sub(sole)), q!(x[1].sub(sole)));
    let ax = q!(axis(r, [u0.x, u1.x], [v[0].x, v[1].x], h.x, sway));
    let ay = q!(axis(r, [u0.y, u1.y], [v[0].y, v[1].y], h.y, sway));
    q!(r.ground.sub(q!(ax.add(ay)))).mul(r.scale)
}

/// What the rules read beyond the configuration and the pendulum. The
/// reach and the speed rule by reference: validation's stack holds them
/// once (at run time on a Cortex-M0 it is most of the RAM).
pub(crate) struct Rules<'a> {
    /// Half the foot's diagonal (the clearance's farthest reach).
    half_diagonal: W,
    /// The legs' reach.
    reach: &'a crate::reach::Wide,
    /// The joints' speed rule.
    speed: &'a crate::joint_speed::Wide,
    /// The pendulum's terms one tick on ([`CoshSinh::later`]).
    tick: TickStep,
    /// The swing's peak height.
    step_height: W,
    /// Ticks a step.
    n: usize,
}

/// cosh, omega sinh and sinh / omega of omega times one tick.
#[derive(Clone, Copy)]
struct TickStep {
    cosh: W,
    omega_sinh: W,
    sinh_over_omega: W,
}

/// The pendulum's hyperbolic terms at a tick: cosh(omega t) and
/// sinh(omega t) / omega, the factors of the COM's start position and
/// velocity in (2.3.1)-(2.3.4).
#[derive(Clone, Copy)]
struct CoshSinh {
    cosh: W,
    sinh_over_omega: W,
}

impl CoshSinh {
    /// At t = 0.
    const START: CoshSinh = CoshSinh {
        cosh: W::ONE,
        sinh_over_omega: W::ZERO,
    };

    /// One tick later, by the addition theorems of cosh and sinh.
    const fn later(self, k: &TickStep) -> Option<CoshSinh> {
        Some(CoshSinh {
            cosh: q!(q!(self.cosh.mul(k.cosh)).add(q!(self.sinh_over_omega.mul(k.omega_sinh)))),
            sinh_over_omega: q!(
                q!(self.sinh_over_omega.mul(k.cosh)).add(q!(self.cosh.mul(k.sinh_over_omega)))
            ),
        })
    }

    /// One tick earlier.
    const fn earlier(self, k: &TickStep) -> Option<CoshSinh> {
        Some(CoshSinh {
            cosh: q!(q!(self.cosh.mul(k.cosh)).sub(q!(self.sinh_over_omega.mul(k.omega_sinh)))),
            sinh_over_omega: q!(
                q!(self.sinh_over_omega.mul(k.cosh)).sub(q!(self.cosh.mul(k.sinh_over_omega)))
            ),
        })
    }
}

impl<'a> Rules<'a> {
    /// The rules of a gait whose feet reach `half_diagonal`, whose legs
    /// reach as `reach`, whose joints' speed rule is `speed`, with
    /// `omega`, a cycle of `period` in `2 n` ticks and swings
    /// `step_height` high; `None` past the Q67.60 range.
    pub(crate) const fn new(
        half_diagonal: W,
        reach: &'a crate::reach::Wide,
        speed: &'a crate::joint_speed::Wide,
        omega: W,
        period: W,
        n: usize,
        step_height: W,
    ) -> Option<Rules<'a>> {
        let tick = q!(period.div(W::int(2 * n as i64)));
        let (c, s) = q!(q!(omega.mul(tick)).cosh_sinh());
        Some(Rules {
            half_diagonal,
            reach,
            speed,
            tick: TickStep {
                cosh: c,
                omega_sinh: q!(omega.mul(s)),
                sinh_over_omega: q!(s.div(omega)),
            },
            step_height,
            n,
        })
    }

    /// The pendulum's terms at tick `k` of a cycle.
    const fn terms_at(&self, k: usize) -> Option<CoshSinh> {
        let mut t = CoshSinh::START;
        let mut i = 0;
        while i < k {
            t = q!(t.later(&self.tick));
            i += 1;
        }
        Some(t)
    }

    /// The swing's blend and height at tick `i` of a step
    /// ([`crate::derive::swing`]).
    const fn swing_at(&self, i: usize) -> Option<(W, W)> {
        crate::derive::swing(
            q!(W::int(i as i64).div(W::int(self.n as i64))),
            self.step_height,
        )
    }
}

/// One swing for [`swing_reach`]: the COM on the pendulum about `pivot`
/// from `x`, `v` over the half cycle (ending there when `back`), the foot
/// from `from` to `to`, the hip's offset on `side` turned by `yaw`, from
/// which the COM's yaw differs by at most `turn` / 2.
#[derive(Clone, Copy)]
struct Swing {
    x: P,
    v: P,
    pivot: P,
    back: bool,
    from: P,
    to: P,
    yaw: W,
    turn: W,
    side: i128,
}

/// The reach margin of a leg over its swinging foot at every tick
/// between lift-off and touch-down, as [`crate::reach::Reach::swing_margin`]
/// bounds it.
const fn swing_reach(rules: &Rules<'_>, s: &Swing) -> Option<W> {
    let (r, n) = (rules.reach, rules.n);
    let h = q!(hip_offset(r, s.yaw, s.side));
    let sway = q!(r.offset.mul(s.turn.abs())).half();
    let step = q!(s.to.sub(s.from));
    let rel = q!(s.x.sub(s.pivot));
    let two_drop = q!(r.drop.add(r.drop));
    let mut least = W(i128::MAX);
    // The pendulum's terms at tick j of the swing, or n - j back.
    let mut terms = q!(rules.terms_at(if s.back { n - 1 } else { 1 }));
    let mut j = 1;
    while j < n {
        let (c, w) = (terms.cosh, terms.sinh_over_omega);
        let w = if s.back { w.neg() } else { w };
        let com = q!(q!(q!(rel.scale(c)).add(q!(s.v.scale(w)))).add(s.pivot));
        let (b, z) = q!(rules.swing_at(j));
        let foot = q!(s.from.add(q!(step.scale(b))));
        let d = q!(q!(com.add(h)).sub(foot));
        let (ax, ay) = (q!(d.x.abs().add(sway)), q!(d.y.abs().add(sway)));
        let lift = q!(z.mul(q!(two_drop.sub(z))));
        let room = q!(r.free.add(lift));
        let room = if r.swing.lt(room) { r.swing } else { room };
        let slack = q!(q!(room.sub(q!(ax.mul(ax)))).sub(q!(ay.mul(ay))));
        if slack.lt(least) {
            least = slack;
        }
        terms = if s.back {
            q!(terms.earlier(&rules.tick))
        } else {
            q!(terms.later(&rules.tick))
        };
        j += 1;
    }
    if least.0 == i128::MAX {
        return Some(least);
    }
    least.mul(r.scale)
}

/// One leg at one tick for the joint speed rule: the hip seen from the
/// ankle, the foot's yaw and its left, the COM's yaw.
#[derive(Clone, Copy)]
struct Leg {
    gap: [W; 3],
    foot_yaw: W,
    left: P,
    com_yaw: W,
}

/// The unit vector of `base` (sin, cos) turned by a small `x`.
const fn turned_by(base: (W, W), x: W) -> Option<(W, W)> {
    if x.0 == 0 {
        return Some(base);
    }
    let (s0, c0) = base;
    // A swing's share of a foot's turn, below a quarter turn: eight
    // terms of each series (the next below 3e-15).
    let (s, c) = q!(x.sin_cos_series(8));
    Some((
        q!(q!(s0.mul(c)).add(q!(c0.mul(s)))),
        q!(q!(c0.mul(c)).sub(q!(s0.mul(s)))),
    ))
}

/// The leg on `side` (1 left, -1 right) with the COM at `com`, its yaw
/// `yaw` with (sin, cos) `heading`, over its foot at `foot` (yaw
/// `foot_yaw` with (sin, cos) `turn`, raised by `z`).
#[allow(clippy::too_many_arguments)]
const fn leg(
    rules: &Rules<'_>,
    com: P,
    yaw: W,
    heading: (W, W),
    side: i128,
    foot: P,
    foot_yaw: W,
    turn: (W, W),
    z: W,
) -> Option<Leg> {
    let r = rules.reach;
    let offset = P {
        x: r.forward,
        y: W(r.half_width.0 * side),
    };
    let hip = q!(com.add(q!(offset.turned(heading))));
    let d = q!(hip.sub(foot));
    let (s, c) = turn;
    Some(Leg {
        gap: [d.x, d.y, q!(r.drop.sub(z))],
        foot_yaw,
        left: P { x: s.neg(), y: c },
        com_yaw: yaw,
    })
}

/// The joint speed tests from `a` to `b` a tick later (the reference
/// engine's `JointSpeed::tests`): the pitch joints' and the roll's S^2 -
/// X^2 in lengths over L, the yaw's margin (m).
const fn speed_pair(rules: &Rules<'_>, a: &Leg, b: &Leg) -> Option<[W; 3]> {
    let s = rules.speed;
    let il = s.inv_length;
    let [ax, ay, az] = [
        q!(a.gap[0].mul(il)),
        q!(a.gap[1].mul(il)),
        q!(a.gap[2].mul(il)),
    ];
    let [bx, by, bz] = [
        q!(b.gap[0].mul(il)),
        q!(b.gap[1].mul(il)),
        q!(b.gap[2].mul(il)),
    ];
    let ca = q!(q!(q!(ax.mul(ax)).add(q!(ay.mul(ay)))).add(q!(az.mul(az))));
    let cb = q!(q!(q!(bx.mul(bx)).add(q!(by.mul(by)))).add(q!(bz.mul(bz))));
    let df = q!(b.foot_yaw.sub(a.foot_yaw)).abs();
    let dy = q!(b.com_yaw.sub(a.com_yaw));
    let dpsi = q!(q!(b.foot_yaw.sub(a.foot_yaw)).sub(dy)).abs();
    let l2_inv = q!(il.mul(il));
    let legs = q!(s.legs.mul(l2_inv));
    let two_ts = q!(s.two_ts.mul(l2_inv));
    let (xa, xb) = (q!(ca.sub(legs)), q!(cb.sub(legs)));
    let (xa2, xb2) = (q!(xa.mul(xa)), q!(xb.mul(xb)));
    let widest = if xa2.lt(xb2) { xb2 } else { xa2 };
    let bent = q!(q!(two_ts.mul(two_ts)).sub(widest));
    let dc = q!(cb.sub(ca));
    let stretch = q!(dc.mul(dc));
    let cx = q!(q!(ay.mul(bz)).sub(q!(az.mul(by))));
    let cy = q!(q!(az.mul(bx)).sub(q!(ax.mul(bz))));
    let cz = q!(q!(ax.mul(by)).sub(q!(ay.mul(bx))));
    let turned_sq = q!(q!(q!(cx.mul(cx)).add(q!(cy.mul(cy)))).add(q!(cz.mul(cz))));
    let lengths = q!(ca.mul(cb));
    let dot = q!(q!(q!(ax.mul(bx)).add(q!(ay.mul(by)))).add(q!(az.mul(bz))));
    let mut pitch = W(i128::MIN);
    let mut k = 0;
    while k < 3 {
        if W::ZERO.lt(s.lean[k]) {
            let kk = s.knee[k];
            let knee_v = W(q!(q!(q!(kk.mul(kk)).mul(bent)).sub(stretch)).0 / 4);
            let sl = q!(s.sin_lean[k].sub(df));
            let lean_v = q!(q!(q!(sl.mul(sl.abs())).mul(lengths)).sub(turned_sq));
            let m = if knee_v.lt(lean_v) { knee_v } else { lean_v };
            if pitch.lt(m) {
                pitch = m;
            }
        }
        k += 1;
    }
    let (lx, ly) = (b.left.x, b.left.y);
    let ua = q!(q!(ax.mul(lx)).add(q!(ay.mul(ly))));
    let ub = q!(q!(bx.mul(lx)).add(q!(by.mul(ly))));
    let turned = q!(q!(ua.mul(bz)).sub(q!(az.mul(ub))));
    let (za, zb) = (az.abs(), bz.abs());
    let high = if za.lt(zb) { zb } else { za };
    let rho = q!(s.rho.mul(il));
    let s_roll = q!(q!(q!(s.sin_roll.mul(za)).mul(zb)).sub(q!(q!(rho.mul(df)).mul(high))));
    let roll_v = q!(q!(s_roll.mul(s_roll.abs())).sub(q!(turned.mul(turned))));
    let level = q!(q!(ua.mul(ub)).add(q!(az.mul(bz))));
    let ahead = if dot.lt(level) { dot } else { level };
    let yaw_m = q!(q!(s.yaw.sub(dpsi)).mul(s.length));
    Some([
        if pitch.lt(ahead) { pitch } else { ahead },
        if roll_v.lt(ahead) { roll_v } else { ahead },
        yaw_m,
    ])
}

/// L (S - sqrt(S^2 - V)), the reference engine's `JointSpeed::margins` of
/// a squared test's least `v` with reference `s`.
const fn linear(length: W, v: W, s: W) -> Option<W> {
    let room = q!(q!(s.mul(s)).sub(v));
    let room = if room.lt(W::ZERO) { W::ZERO } else { room };
    length.mul(q!(s.sub(q!(room.sqrt()))))
}

/// `least` lowered to each of `m`.
const fn lower(least: &mut [W; 3], m: [W; 3]) {
    let mut k = 0;
    while k < 3 {
        if m[k].lt(least[k]) {
            least[k] = m[k];
        }
        k += 1;
    }
}

/// (sin, cos) of `x` turned by the angle of (sin, cos) `by`.
const fn rotate((s, c): (W, W), (bs, bc): (W, W)) -> Option<(W, W)> {
    Some((
        q!(q!(s.mul(bc)).add(q!(c.mul(bs)))),
        q!(q!(c.mul(bc)).sub(q!(s.mul(bs)))),
    ))
}

/// The joint speed margins of a walking `cycle` over the ticks its plan
/// owns (the reference engine's `joint_speed::plan_margins`): the left
/// leg's swing to the new left stance in the cycle before's second half,
/// both legs over the first half, the right leg over the second. The
/// COM's heading turns tick by tick by a rotation, and a swinging foot's
/// from its lift-off yaw by the small angle of its blend. A call of its
/// own, beside [`placement_groups`].
#[inline(never)]
const fn speed_margins(rules: &Rules<'_>, cycle: &Cycle) -> Option<[W; 3]> {
    let n = rules.n;
    let f = &cycle.from;
    let per_tick = q!(W::ONE.div(W::int(2 * n as i64)));
    let mut least = [W(i128::MAX); 3];
    // The cycle before's second half: the COM back from this start.
    let rel = q!(f.x.sub(f.right));
    let step_before = q!(q!(f.turn.mul(per_tick)).sin_cos());
    let mut heading = q!(q!(f.yaw.sub(f.turn.half())).sin_cos());
    let lift = q!(f.left_yaw.sin_cos());
    let left_turn = q!(cycle.yl.sub(f.left_yaw));
    let mut before: Option<Leg> = None;
    // The pendulum's terms n - i ticks back.
    let mut terms = q!(rules.terms_at(n));
    let mut i = 0;
    while i <= n {
        let k = n - i;
        let (c, w) = (terms.cosh, terms.sinh_over_omega);
        let com = q!(q!(q!(rel.scale(c)).add(q!(f.v.scale(w.neg())))).add(f.right));
        let yaw = q!(f
            .yaw
            .sub(q!(q!(f.turn.mul(W::int(k as i64))).mul(per_tick))));
        let (b, z) = q!(rules.swing_at(i));
        let foot = q!(f.left.add(q!(q!(cycle.left.sub(f.left)).scale(b))));
        let share = q!(left_turn.mul(b));
        let foot_yaw = q!(f.left_yaw.add(share));
        let now = q!(leg(
            rules,
            com,
            yaw,
            heading,
            1,
            foot,
            foot_yaw,
            q!(turned_by(lift, share)),
            z
        ));
        if let Some(a) = &before {
            lower(&mut least, q!(speed_pair(rules, a, &now)));
        }
        before = Some(now);
        heading = q!(rotate(heading, step_before));
        terms = q!(terms.earlier(&rules.tick));
        i += 1;
    }
    // This cycle: both legs over the first half, the right over the second.
    let step = q!(q!(cycle.theta.mul(per_tick)).sin_cos());
    let mut heading = q!(f.yaw.sin_cos());
    let (on_left, on_right) = (q!(cycle.yl.sin_cos()), q!(cycle.yr.sin_cos()));
    let lift = q!(f.right_yaw.sin_cos());
    let right_turn = q!(cycle.yr.sub(f.right_yaw));
    let (mut l0, mut r0): (Option<Leg>, Option<Leg>) = (None, None);
    // The pendulum's terms j ticks into the first half, j - n into the
    // second.
    let mut terms = CoshSinh::START;
    let mut j = 0;
    while j <= 2 * n {
        let (x, v, pivot) = if j <= n {
            (f.x, f.v, cycle.left)
        } else {
            (cycle.mid, cycle.mid_v, cycle.right)
        };
        let (c, w) = (terms.cosh, terms.sinh_over_omega);
        let com = q!(q!(q!(q!(x.sub(pivot)).scale(c)).add(q!(v.scale(w)))).add(pivot));
        let yaw = q!(f
            .yaw
            .add(q!(q!(cycle.theta.mul(W::int(j as i64))).mul(per_tick))));
        let right = if j <= n {
            let (b, z) = q!(rules.swing_at(j));
            let foot = q!(f.right.add(q!(q!(cycle.right.sub(f.right)).scale(b))));
            let share = q!(right_turn.mul(b));
            let foot_yaw = q!(f.right_yaw.add(share));
            let turn = q!(turned_by(lift, share));
            q!(leg(rules, com, yaw, heading, -1, foot, foot_yaw, turn, z))
        } else {
            q!(leg(
                rules,
                com,
                yaw,
                heading,
                -1,
                cycle.right,
                cycle.yr,
                on_right,
                W::ZERO
            ))
        };
        if let Some(a) = &r0 {
            lower(&mut least, q!(speed_pair(rules, a, &right)));
        }
        r0 = Some(right);
        if j <= n {
            let left = q!(leg(
                rules,
                com,
                yaw,
                heading,
                1,
                cycle.left,
                cycle.yl,
                on_left,
                W::ZERO
            ));
            if let Some(a) = &l0 {
                lower(&mut least, q!(speed_pair(rules, a, &left)));
            }
            l0 = Some(left);
        }
        heading = q!(rotate(heading, step));
        // The second half starts again from the mid-cycle state.
        let from = if j == n { CoshSinh::START } else { terms };
        terms = q!(from.later(&rules.tick));
        j += 1;
    }
    let sp = rules.speed;
    let keep = W::from_q16(I16F16::from_bits(gait_types::REACH_MARGIN));
    Some([
        q!(q!(linear(sp.length, least[0], sp.reference[0])).sub(keep)),
        q!(q!(linear(sp.length, least[1], sp.reference[1])).sub(keep)),
        q!(least[2].sub(keep)),
    ])
}

/// The cycle terms and stepping in place's steady cycle, which every
/// check of validation starts from; `None` past the Q67.60 range.
const fn in_place(p: &Pendulum, c: &Config) -> Option<(Terms, Cycle)> {
    let t = q!(Terms::of(p, c.yaw_split));
    let cycle = q!(steady(p, &t, c, [W::ZERO; 3]));
    Some((t, cycle))
}

/// (left - right) . across - spacing, with `across` of a stance's axes.
const fn apart(left: P, right: P, (_, across): (P, P), spacing: W) -> Option<W> {
    q!(q!(left.sub(right)).dot(across)).sub(spacing)
}

/// What a cycle starts from: the COM state and yaw, and the stances of
/// the cycle before.
#[derive(Clone, Copy)]
struct From {
    x: P,
    v: P,
    yaw: W,
    /// The cycle before's turn (rad).
    turn: W,
    left: P,
    left_yaw: W,
    right: P,
    right_yaw: W,
}

/// A planned walking cycle.
#[derive(Clone, Copy)]
struct Cycle {
    from: From,
    theta: W,
    yl: W,
    yr: W,
    left: P,
    right: P,
    mid: P,
    mid_v: P,
    end: P,
    end_v: P,
}

impl Cycle {
    /// Where the next cycle starts.
    const fn successor(&self) -> Option<From> {
        Some(From {
            x: self.end,
            v: self.end_v,
            yaw: q!(self.from.yaw.add(self.theta)),
            turn: self.theta,
            left: self.left,
            left_yaw: self.yl,
            right: self.right,
            right_yaw: self.yr,
        })
    }
}

/// The speeds of a command, in Q60: forward, side, turn.
type Speeds = [W; 3];

/// The stance shares of the turn (2.3.16)-(2.3.17).
const fn shares(split: YawSplit) -> Option<(W, W)> {
    Some(match split {
        YawSplit::Quarter => (q!(W::int(3).div(W::int(4))), q!(W::ONE.div(W::int(4)))),
        YawSplit::Half => (W::ONE.half(), W::ONE.half()),
    })
}

/// One step on the pendulum about `pivot` for T/2 from (x, v) (2.3.1)-(2.3.2).
const fn step(p: &Pendulum, t: &Terms, x: P, v: P, pivot: P) -> Option<(P, P)> {
    let rel = q!(x.sub(pivot));
    let x1 = q!(q!(q!(rel.scale(p.ch)).add(q!(v.scale(t.s_over_w)))).add(pivot));
    let v1 = q!(q!(rel.scale(t.w_s)).add(q!(v.scale(p.ch))));
    Some((x1, v1))
}

/// The walking cycle of `speeds` from `from`, as the planner plans it
/// without the foot-gap clamp.
const fn plan(p: &Pendulum, t: &Terms, c: &Config, from: &From, speeds: Speeds) -> Option<Cycle> {
    let period = W::from_q16(c.cycle_time);
    let theta = q!(speeds[2].mul(period));
    let yl = q!(from.yaw.add(q!(theta.mul(t.left_share))));
    let yr = q!(from.yaw.add(q!(theta.mul(t.right_share))));
    // The chord: T sinc(theta/2) R(a1 + theta/2) V (2.1).
    let half = theta.half();
    let (hs, _) = q!(half.sin_cos());
    let sinc = if half.0 == 0 {
        W::ONE
    } else {
        q!(hs.div(half))
    };
    let v = P {
        x: speeds[0],
        y: speeds[1],
    };
    let chord = q!(q!(v.turned(q!(q!(from.yaw.add(half)).sin_cos()))).scale(q!(period.mul(sinc))));
    // The end velocity R(a2) [v_f, v_y] (2.2.3.1).
    let body = P {
        x: q!(p.forward_gain.mul(speeds[0])),
        y: q!(p.lateral_speed.add(speeds[1])),
    };
    let ve = q!(body.turned(q!(q!(from.yaw.add(theta)).sin_cos())));
    // (2.3.12)-(2.3.14): b1 = xe - x0 (c^2+s^2) - v0 2cs/w,
    // b2 = ve - x0 2csw - v0 (c^2+s^2), L = m11 b1 + m12 b2.
    let (x0, v0) = (from.x, from.v);
    let xe = q!(x0.add(chord));
    let px = q!(q!(x0.scale(t.sum_sq)).add(q!(v0.scale(t.cross_over_w))));
    let pv = q!(q!(x0.scale(t.cross_w)).add(q!(v0.scale(t.sum_sq))));
    let (b1, b2) = (q!(xe.sub(px)), q!(ve.sub(pv)));
    let left = q!(q!(b1.scale(p.m11)).add(q!(b2.scale(p.m12))));
    let (mid, mid_v) = q!(step(p, t, x0, v0, left));
    // The right stance from the divergent component (crate::foot_solve).
    let xi = q!(mid.add(q!(mid_v.scale(t.inv_w))));
    let target = q!(xe.add(q!(ve.scale(t.inv_w))));
    let right = q!(q!(target.sub(q!(xi.scale(t.growth)))).scale(t.inv_one_minus_growth));
    let (end, end_v) = q!(step(p, t, mid, mid_v, right));
    Some(Cycle {
        from: *from,
        theta,
        yl,
        yr,
        left,
        right,
        mid,
        mid_v,
        end,
        end_v,
    })
}

/// The smallest margin of `cycle`, the planner's rules
/// ([`crate::walkability::margins`]) of a walking cycle.
const fn least(p: &Pendulum, t: &Terms, c: &Config, cycle: &Cycle, rules: &Rules<'_>) -> Option<W> {
    let m = q!(groups(p, t, c, cycle, rules));
    let mut least = m[0];
    let mut g = 1;
    while g < GROUPS {
        if m[g].lt(least) {
            least = m[g];
        }
        g += 1;
    }
    Some(least)
}

/// The groups of the planner's rules (the reference engine's
/// `walkability::GROUPS`).
const GROUPS: usize = 6;

/// The smallest margin of each group of the planner's rules
/// (the reference engine's `walkability::GROUPS`): the ZMP's, the
/// clearances and gaps, the legs' reach, and the joints' speeds (the
/// pitch joints', the rolls', the hip yaw's).
const fn groups(
    p: &Pendulum,
    t: &Terms,
    c: &Config,
    cycle: &Cycle,
    rules: &Rules<'_>,
) -> Option<[W; GROUPS]> {
    let [zmp, apart, reach] = q!(placement_groups(p, t, c, cycle, rules));
    let speeds = q!(speed_margins(rules, cycle));
    Some([zmp, apart, reach, speeds[0], speeds[1], speeds[2]])
}

/// The groups of the rules on where the feet and the COM are: the ZMP's,
/// the clearances and gaps, the legs' reach. A call of its own, so that
/// its margins are off the stack when the joints' speeds are tested (the
/// deepest the stack goes at run time).
#[inline(never)]
const fn placement_groups(
    p: &Pendulum,
    t: &Terms,
    c: &Config,
    cycle: &Cycle,
    rules: &Rules<'_>,
) -> Option<[W; 3]> {
    let half_diagonal = rules.half_diagonal;
    let f = &cycle.from;
    let (left, right, yl, yr) = (cycle.left, cycle.right, cycle.yl, cycle.yr);
    let end_yaw = q!(f.yaw.add(cycle.theta));
    let half = cycle.theta.half();
    let quarter = half.half();
    let next_yl = q!(end_yaw.add(q!(cycle.theta.mul(t.left_share))));
    let around_left = q!(clearance(c, q!(turned(yl, f.right_yaw, yr)), half_diagonal));
    let around_old = q!(clearance(
        c,
        q!(turned(f.right_yaw, f.left_yaw, yl)),
        half_diagonal
    ));
    let around_right = q!(clearance(c, q!(turned(yr, yl, next_yl)), half_diagonal));
    let spacing = q!(W::from_q16(c.foot_width).add(W::from_q16(c.min_foot_gap)));
    let (on_left, on_right, on_old) = (q!(axes(yl)), q!(axes(yr)), q!(axes(f.right_yaw)));
    let margins = [
        q!(zmp_room(p, c, q!(f.x.sub(left)), on_left)),
        q!(zmp_room(p, c, q!(cycle.mid.sub(left)), on_left)),
        q!(zmp_room(p, c, q!(cycle.mid.sub(right)), on_right)),
        q!(zmp_room(p, c, q!(cycle.end.sub(right)), on_right)),
        q!(apart(left, f.right, on_left, around_left)),
        q!(apart(left, right, on_left, around_left)),
        q!(apart(f.left, f.right, on_old, around_old)),
        q!(apart(left, f.right, on_old, around_old)),
        q!(apart(left, right, on_right, around_right)),
        // The gaps before the planner's foot-gap clamps, left then right.
        q!(apart(left, f.right, on_left, spacing)),
        q!(apart(left, right, on_right, spacing)),
        // The legs' reach over each stance and where the right foot lifts.
        q!(stance_reach(
            rules.reach,
            [f.x, cycle.mid],
            [f.v, cycle.mid_v],
            q!(f.yaw.add(quarter)),
            half,
            1,
            left
        )),
        q!(reach(rules.reach, f.x, f.yaw, -1, f.right)),
        q!(stance_reach(
            rules.reach,
            [cycle.mid, cycle.end],
            [cycle.mid_v, cycle.end_v],
            q!(end_yaw.sub(quarter)),
            half,
            -1,
            right
        )),
        // The legs over their swinging feet: the left foot's swing to the
        // new left stance in the cycle before, the right foot's to the new
        // right stance.
        q!(swing_reach(
            rules,
            &Swing {
                x: f.x,
                v: f.v,
                pivot: f.right,
                back: true,
                from: f.left,
                to: left,
                yaw: f.yaw,
                turn: f.turn,
                side: 1,
            }
        )),
        q!(swing_reach(
            rules,
            &Swing {
                x: f.x,
                v: f.v,
                pivot: left,
                back: false,
                from: f.right,
                to: right,
                yaw: q!(f.yaw.add(quarter)),
                turn: half,
                side: -1,
            }
        )),
    ];
    // The ZMP's four, the clearances' seven, the reach's five.
    let ends = [4, 11, 16];
    let mut out = [W::ZERO; 3];
    let (mut i, mut g) = (0, 0);
    while g < 3 {
        let mut m = margins[i];
        while i < ends[g] {
            if margins[i].lt(m) {
                m = margins[i];
            }
            i += 1;
        }
        out[g] = m;
        g += 1;
    }
    Some(out)
}

/// The steady walk of `speeds`: its cycle from the COM at the origin at
/// yaw 0, moving at the end velocity, with its own stances moved back as
/// the stances before.
const fn steady(p: &Pendulum, t: &Terms, c: &Config, speeds: Speeds) -> Option<Cycle> {
    let body = P {
        x: q!(p.forward_gain.mul(speeds[0])),
        y: q!(p.lateral_speed.add(speeds[1])),
    };
    // Stances far to the right first, to find the steady stances.
    let far = P {
        x: W::ZERO,
        y: W::int(-1_000_000),
    };
    let mut from = From {
        x: P::ZERO,
        v: body,
        yaw: W::ZERO,
        turn: W::ZERO,
        left: far,
        left_yaw: W::ZERO,
        right: far,
        right_yaw: W::ZERO,
    };
    let first = q!(plan(p, t, c, &from, speeds));
    let (s, co) = q!(first.theta.sin_cos());
    let back = (s.neg(), co);
    from.left = q!(q!(first.left.sub(first.end)).turned(back));
    from.right = q!(q!(first.right.sub(first.end)).turned(back));
    from.left_yaw = q!(first.yl.sub(first.theta));
    from.right_yaw = q!(first.yr.sub(first.theta));
    from.turn = first.theta;
    plan(p, t, c, &from, speeds)
}

/// The smallest margin of the change from the steady walk whose cycle is
/// `base` ([`steady`]) to `wanted`: of the cycle that takes it and of the
/// two after, as the planner checks a new command
/// ([`crate::planning::pair`]).
const fn change(
    p: &Pendulum,
    t: &Terms,
    c: &Config,
    base: &Cycle,
    wanted: Speeds,
    rules: &Rules<'_>,
) -> Option<W> {
    // One cycle at a time: at run time on a Cortex-M0 validation's
    // stack is most of the RAM.
    let mut cycle = q!(plan(p, t, c, &q!(base.successor()), wanted));
    let mut m = q!(least(p, t, c, &cycle, rules));
    let mut k = 1;
    while k < 3 {
        cycle = q!(plan(p, t, c, &q!(cycle.successor()), wanted));
        let l = q!(least(p, t, c, &cycle, rules));
        if l.lt(m) {
            m = l;
        }
        k += 1;
    }
    Some(m)
}

/// The field naming the first group of rules that stepping in place
/// breaks by more than half the slack (the reference engine's
/// `walkability::unwalkable_in_place`, whose docs say why), if any;
/// `Err(())` past the Q67.60 range.
pub(crate) const fn unwalkable_in_place(
    p: &Pendulum,
    c: &Config,
    rules: &Rules<'_>,
) -> Result<Option<Field>, ()> {
    let Some((t, cycle)) = in_place(p, c) else {
        return Err(());
    };
    let Some(m) = groups(p, &t, c, &cycle, rules) else {
        return Err(());
    };
    let fields = [
        Field::ZmpMargin,
        Field::MinFootGap,
        Field::Thigh,
        Field::KneeSpeed,
        Field::AnkleRollSpeed,
        Field::HipYawSpeed,
    ];
    let edge = W::from_q16(I16F16::from_bits(-gait_types::WALKABLE_SLACK / 2));
    let mut g = 0;
    while g < GROUPS {
        if m[g].lt(edge) {
            return Ok(Some(fields[g]));
        }
        g += 1;
    }
    Ok(None)
}

/// Stepping in place a quarter cycle in: the COM on the pendulum about
/// the left stance, the left and the right stance; `None` past the
/// Q67.60 range.
const fn in_place_quarter(p: &Pendulum, c: &Config) -> Option<[[W; 2]; 3]> {
    let (t, cycle) = q!(in_place(p, c));
    let quarter = q!(W::from_q16(c.cycle_time).div(W::int(4)));
    let (ch, sh) = q!(q!(p.omega.mul(quarter)).cosh_sinh());
    let f = &cycle.from;
    let rel = q!(f.x.sub(cycle.left));
    let com = q!(q!(q!(rel.scale(ch)).add(q!(f.v.scale(q!(sh.mul(t.inv_w)))))).add(cycle.left));
    let (l, r) = (cycle.left, cycle.right);
    Some([[com.x, com.y], [l.x, l.y], [r.x, r.y]])
}

/// The legs at stepping in place's swing peak
/// ([`crate::stance::check_swing_peak`]).
pub(crate) const fn swing_peak(p: &Pendulum, c: &Config) -> Result<(), ConfigError> {
    match in_place_quarter(p, c) {
        Some([com, left, right]) => crate::stance::check_swing_peak(c, com, left, right),
        None => Err(ConfigError::new(Field::StepHeight, Reason::Unrepresentable)),
    }
}

/// `v` along axis `i`, the others zero.
const fn along(i: usize, v: W) -> Speeds {
    let mut s = [W::ZERO; 3];
    s[i] = v;
    s
}

/// The first speed limit, in the order forward, side, turn, not reached
/// by the rules of the reference engine's `unreachable_limit`: for each
/// sign the change from stepping in place to one grid step and the change
/// from one step below the limit to the limit keep every margin by
/// [`gait_types::REACH_MARGIN`]. None for a limit of zero
/// (stepping in place). `Err(())` past the Q67.60 range.
pub(crate) const fn unreachable_limit(
    p: &Pendulum,
    c: &Config,
    rules: &Rules<'_>,
) -> Result<Option<Field>, ()> {
    let keep = W::from_q16(I16F16::from_bits(gait_types::REACH_MARGIN));
    let Some((t, in_place)) = in_place(p, c) else {
        return Err(());
    };
    let limits = [
        (Field::MaxForward, c.max_forward),
        (Field::MaxSide, c.max_side),
        (Field::MaxTurn, c.max_turn),
    ];
    let grid = W::from_q16(I16F16::DELTA);
    let mut i = 0;
    while i < limits.len() {
        let (field, limit) = limits[i];
        let mut sign = 0;
        while sign < 2 && limit.to_bits() != 0 {
            let (l, g) = if sign == 0 {
                (W::from_q16(limit), grid)
            } else {
                (W::from_q16(limit).neg(), grid.neg())
            };
            let step_below = match l.sub(g) {
                Some(b) => b,
                None => return Err(()),
            };
            let Some(below) = steady(p, &t, c, along(i, step_below)) else {
                return Err(());
            };
            let first = change(p, &t, c, &in_place, along(i, g), rules);
            let last = change(p, &t, c, &below, along(i, l), rules);
            match (first, last) {
                (Some(a), Some(b)) if a.lt(keep) || b.lt(keep) => return Ok(Some(field)),
                (Some(_), Some(_)) => {}
                _ => return Err(()),
            }
            sign += 1;
        }
        i += 1;
    }
    Ok(None)
}

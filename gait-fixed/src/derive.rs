//! Everything [`crate::Config::validate`] derives, in the Q67.60 arithmetic
//! of [`crate::wide`]: the same formulas as the reference engine's `config`,
//! `foot_solve`, `end_velocity` and `start` modules, evaluated once, as
//! `const fn`s so that a firmware can validate at compile time.

use crate::config::{Config, ConfigError, Field, Reason, MAX_TICKS_PER_STEP, PHASE_RANGE};
use crate::gait::{FootConstants, Gait, Tables, ZERO_STEP_TABLE, ZERO_TABLE};
use crate::steady;
use crate::wide::{q, PI, W};
use fixed::types::I16F16;

/// An `Option` into the result: `None` (past the i128 range, or a
/// constant past the Q16.16 range) refuses the configuration, naming `$f`
/// with [`Reason::Unrepresentable`]. The field ranges rule it out: the
/// cross-check holds both engines to the same verdict on every
/// configuration, and the reference engine never gives that reason.
macro_rules! t {
    ($e:expr, $f:expr) => {
        match $e {
            Some(v) => v,
            None => return Err(ConfigError::new($f, Reason::Unrepresentable)),
        }
    };
}

const fn w(x: I16F16) -> W {
    W::from_q16(x)
}

const fn q16(x: W) -> Option<I16F16> {
    x.to_q16()
}

/// Row 1 of A^-1 (2.3.7)-(2.3.10), (2.3.14).
const fn walk_row(omega: W, ch: W, sh: W) -> Option<(W, W)> {
    let one = W::ONE;
    let two = W::int(2);
    let c2 = q!(ch.mul(ch));
    let s2 = q!(sh.mul(sh));
    let a11 = q!(q!(c2.neg().add(ch)).sub(s2));
    let a12 = q!(one.sub(ch));
    let a21 = q!(q!(omega.mul(sh)).mul(q!(one.sub(q!(two.mul(ch))))));
    let a22 = q!(omega.mul(sh)).neg();
    // Row 1 of the inverse of [[a11, b], [a21, a22]]: (a22, -b) / det.
    let det = q!(q!(a11.mul(a22)).sub(q!(a12.mul(a21))));
    Some((q!(a22.div(det)), q!(a12.neg().div(det))))
}

/// The foot-solve constants (2.3.5)-(2.3.14) in the local frame, see
/// [`crate::foot_solve`].
/// `(m11, m12)` is [`walk_row`]'s.
const fn foot_constants(
    omega: W,
    ch: W,
    sh: W,
    (m11, m12): (W, W),
    lateral_speed: W,
) -> Option<FootConstants> {
    let one = W::ONE;
    let two = W::int(2);
    let k1 = q!(q!(ch.mul(ch)).add(q!(sh.mul(sh))));
    let k2 = q!(q!(q!(two.mul(ch)).mul(sh)).div(omega));
    let free_m = q!(q!(m11.mul(k2)).add(q!(m12.mul(k1)))).neg();
    let ws = q!(omega.mul(sh));
    let e = q!(ch.add(sh));
    let one_minus_e = q!(one.sub(e));
    let k_xi = q!(one.div(one_minus_e));
    let k_v = q!(q!(e.mul(e)).div(q!(omega.mul(one_minus_e))));
    Some(FootConstants {
        walk_l: [q!(q16(m11)), q!(q16(m12)), q!(q16(free_m))],
        walk_r: [
            q!(q16(k_xi)),
            q!(q16(q!(k_xi.div(omega)))),
            q!(q16(e.neg())),
            q!(q16(k_v.neg())),
        ],
        stop_l: [q!(q16(q!(ch.div(ws)))), q!(q16(q!(lateral_speed.div(ws))))],
    })
}

/// Time of tick j of a cycle of `ticks`.
const fn time(period: W, j: i64, ticks: i64) -> Option<W> {
    q!(period.mul(W::int(j))).div(W::int(ticks))
}

/// The swing curves at phase s: (3 s^2 - 2 s^3, 16 h s^2 (1 - s)^2).
pub(crate) const fn swing(s: W, h: W) -> Option<(W, W)> {
    let s2 = q!(s.mul(s));
    let blend = q!(s2.mul(q!(W::int(3).sub(q!(W::int(2).mul(s))))));
    let u = q!(s.mul(q!(W::ONE.sub(s))));
    Some((blend, q!(q!(W::int(16).mul(h)).mul(q!(u.mul(u))))))
}

/// The pendulum and swing tables on the tick grid.
const fn fill_tables(t: &mut Tables, omega: W, period: W, n: i64, h: W) -> Option<()> {
    let mut j = 0;
    while j <= 2 * n {
        let (c, s) = q!(q!(omega.mul(q!(time(period, j, 2 * n)))).cosh_sinh());
        let k = j as usize;
        t.cosh[k] = q!(q16(c));
        t.sinh_over_omega[k] = q!(q16(q!(s.div(omega))));
        t.omega_sinh[k] = q!(q16(q!(omega.mul(s))));
        j += 1;
    }
    let mut i = 0;
    while i <= n {
        let (b, z) = q!(swing(q!(W::int(i).div(W::int(n))), h));
        t.blend[i as usize] = q!(q16(b));
        t.height[i as usize] = q!(q16(z));
        i += 1;
    }
    Some(())
}

/// The lateral start curve (see the reference engine's `start` module): the free
/// pendulum on the right foot reaching the midpoint with the steady speed
/// at T, and the elliptic arc joining it at T_m.
#[derive(Clone, Copy)]
struct Start {
    omega: W,
    period: W,
    half_sep: W,
    speed: W,
    merge: W,
    a: W,
    b: W,
}

impl Start {
    /// (y, v, y'') on the pendulum.
    const fn pendulum(&self, t: W) -> Option<(W, W, W)> {
        let tau = q!(t.sub(self.period));
        let (c, s) = q!(q!(self.omega.mul(tau)).cosh_sinh());
        let eta = q!(q!(self.half_sep.mul(c)).add(q!(q!(self.speed.div(self.omega)).mul(s))));
        let v = q!(q!(q!(self.omega.mul(self.half_sep)).mul(s)).add(q!(self.speed.mul(c))));
        let acc = q!(q!(self.omega.mul(self.omega)).mul(eta));
        Some((q!(eta.sub(self.half_sep)), v, acc))
    }

    /// (y, v, y'') on the ellipse y = -B (1 - sqrt(1 - (t/a)^2)).
    const fn ellipse(&self, t: W) -> Option<(W, W, W)> {
        let u = q!(t.div(self.a));
        let qq = q!(q!(W::ONE.sub(q!(u.mul(u)))).sqrt());
        let y = q!(self.b.neg().mul(q!(W::ONE.sub(qq))));
        let v = q!(q!(self.b.neg().mul(u)).div(q!(self.a.mul(qq))));
        let q3 = q!(q!(qq.mul(qq)).mul(qq));
        let acc = q!(self.b.neg().div(q!(q!(self.a.mul(self.a)).mul(q3))));
        Some((y, v, acc))
    }

    const fn lateral(&self, t: W) -> Option<(W, W, W)> {
        if t.lt(self.merge) {
            self.ellipse(t)
        } else {
            self.pendulum(t)
        }
    }

    /// Finds T_m where y / (v t) = 2/5 on the pendulum, by bisection on
    /// [T/2, 3T/4], and sets the ellipse through it.
    const fn fit(&mut self) -> Option<()> {
        let ratio = q!(W::int(2).div(W::int(5)));
        let mut lo = self.period.half();
        let mut hi = q!(q!(W::int(3).mul(self.period)).div(W::int(4)));
        let mut k = 0;
        while k < 64 {
            let mid = W((lo.0 + hi.0) / 2);
            let (y, v, _) = q!(self.pendulum(mid));
            if W::ZERO.lt(q!(y.sub(q!(q!(ratio.mul(v)).mul(mid))))) {
                lo = mid;
            } else {
                hi = mid;
            }
            k += 1;
        }
        let merge = W((lo.0 + hi.0) / 2);
        let (y_m, _, _) = q!(self.pendulum(merge));
        let qq = q!(ratio.div(q!(W::ONE.sub(ratio))));
        let root = q!(q!(W::ONE.sub(q!(qq.mul(qq)))).sqrt());
        self.merge = merge;
        self.a = q!(merge.div(root));
        self.b = q!(y_m.neg().div(q!(W::ONE.sub(qq))));
        Some(())
    }
}

/// The model ZMP y - y''/w^2.
const fn zmp(y: W, acc: W, w2: W) -> Option<W> {
    y.sub(q!(acc.div(w2)))
}

/// The start tables; `None` past the i128 range.
const fn fill_start(t: &mut Tables, s: &Start, n: i64) -> Option<()> {
    let w2 = q!(s.omega.mul(s.omega));
    let mut j = 0;
    while j <= 2 * n {
        let (y, v, acc) = q!(s.lateral(q!(time(s.period, j, 2 * n))));
        let k = j as usize;
        t.start_y[k] = q!(q16(y));
        t.start_v[k] = q!(q16(v));
        t.start_zmp[k] = q!(q16(q!(zmp(y, acc, w2))));
        j += 1;
    }
    Some(())
}

impl Config {
    /// Checks every value and derives the constants and tables of the gait.
    /// The checks and their order are the reference engine's: the fields
    /// in [`Field::ALL`] order against their ranges, then the checks
    /// between fields (`gait_types` says how each decides on grid values).
    ///
    /// A `const fn`: a firmware can validate when it is compiled, and carry
    /// neither the validation code nor its stack in the chip:
    ///
    /// ```
    /// use gait_fixed::{Config, Gait};
    /// const GAIT: Gait = match Config::drake().validate() {
    ///     Ok(g) => g,
    ///     Err(_) => panic!("invalid gait configuration"),
    /// };
    /// assert_eq!(GAIT.ticks_per_cycle(), 20);
    /// ```
    pub const fn validate(self) -> Result<Gait, ConfigError> {
        let mut i = 0;
        while i < Field::ALL.len() {
            let field = Field::ALL[i];
            if !field.accepts(self.get(field).to_bits()) {
                return Err(ConfigError::new(field, Reason::OutOfRange));
            }
            i += 1;
        }
        derive(self)
    }
}

/// Derives the gait of a configuration whose fields are in range: the
/// checks, then the tables and the gait, each a call of its own so that
/// the checks' deep steady walks ([`steady`]) run on a stack that holds
/// neither the tables nor the gait (at run time on a Cortex-M0 with 16 KB
/// of RAM they did not fit beside them).
const fn derive(c: Config) -> Result<Gait, ConfigError> {
    match checked(&c) {
        Ok(d) => gait(&c, &d),
        Err(e) => Err(e),
    }
}

/// What the checks derive that the gait is made of.
#[derive(Clone, Copy)]
struct Checked {
    omega: W,
    ch: W,
    sh: W,
    /// Ticks per step.
    n: i64,
    forward_gain: W,
    lateral_speed: W,
    feet: FootConstants,
    start: Start,
    /// f^2.
    f2: W,
    share: I16F16,
    half_diagonal: I16F16,
    body: crate::stance::BodyConstants,
    reach: crate::reach::Reach,
    joint_speed: crate::joint_speed::Rule,
    /// foot_width + min_foot_gap, Q16.16 bits.
    spacing: i32,
}

/// Every check of a configuration whose fields are in range, in the
/// reference engine's order, and what they derive.
#[inline(never)]
const fn checked(c: &Config) -> Result<Checked, ConfigError> {
    use Field::*;
    let omega0 = t!(
        t!(w(c.gravity).div(w(c.com_height)), ComHeight).sqrt(),
        ComHeight
    );
    let omega = t!(omega0.mul(w(c.omega_factor)), OmegaFactor);
    let period = w(c.cycle_time);
    let half = period.half();
    let phase = t!(omega.mul(half), CycleTime);
    if phase.lt(w(PHASE_RANGE.0)) || w(PHASE_RANGE.1).lt(phase) {
        return Err(ConfigError::new(CycleTime, Reason::PendulumPhase));
    }
    let n = gait_types::ticks_per_step(c.cycle_time.to_bits(), c.tick.to_bits());
    if n < 2 || n > MAX_TICKS_PER_STEP as i64 {
        return Err(ConfigError::new(Tick, Reason::TickCount));
    }
    if !gait_types::tick_divides(c.cycle_time.to_bits(), c.tick.to_bits(), n) {
        return Err(ConfigError::new(Tick, Reason::TickDoesNotDivideStep));
    }
    let spacing = c
        .foot_width
        .to_bits()
        .saturating_add(c.min_foot_gap.to_bits());
    if !gait_types::spacing_fits(
        c.foot_width.to_bits(),
        c.min_foot_gap.to_bits(),
        c.foot_separation.to_bits(),
    ) {
        return Err(ConfigError::new(MinFootGap, Reason::FeetTooClose));
    }
    if !gait_types::nominal_zmp_fits(
        c.omega_factor.to_bits(),
        c.foot_separation.to_bits(),
        c.foot_width.to_bits(),
        c.foot_length.to_bits(),
        c.zmp_margin.to_bits(),
    ) {
        return Err(ConfigError::new(ZmpMargin, Reason::ZmpOffNominalStance));
    }
    if PI.half().lt(t!(w(c.max_turn).mul(period), MaxTurn)) {
        return Err(ConfigError::new(MaxTurn, Reason::TurnPerCycle));
    }
    let (ch, sh) = t!(phase.cosh_sinh(), CycleTime);

    // End velocity (2.2.1.3), (2.2.2.3).
    let one = W::ONE;
    let d = w(c.foot_separation);
    let fg = t!(omega.mul(period), CycleTime);
    let fg = t!(fg.mul(t!(one.add(ch), CycleTime)), CycleTime);
    let forward_gain = t!(fg.div(t!(W::int(4).mul(sh), CycleTime)), CycleTime);
    let ls = t!(
        t!(omega.mul(d), FootSeparation).mul(t!(ch.sub(one), CycleTime)),
        CycleTime
    );
    let lateral_speed = t!(ls.div(t!(W::int(2).mul(sh), CycleTime)), CycleTime);
    let row = t!(walk_row(omega, ch, sh), CycleTime);
    let feet = t!(foot_constants(omega, ch, sh, row, lateral_speed), CycleTime);

    let mut start = Start {
        omega,
        period,
        half_sep: d.half(),
        speed: lateral_speed,
        merge: W::ZERO,
        a: one,
        b: W::ZERO,
    };
    t!(start.fit(), CycleTime);
    let lift = t!(
        t!(W::int(3).mul(period), CycleTime).div(W::int(4)),
        CycleTime
    );
    if !W::ZERO.lt(start.b) || !start.merge.lt(lift) {
        return Err(ConfigError::new(CycleTime, Reason::StartCurveInfeasible));
    }
    // The ellipse's ZMP is largest at 0 or T_m (see the reference engine's start).
    let w2 = t!(omega.mul(omega), CycleTime);
    // Less the margin: the ZMP keeps it inside the hull of both feet.
    let hull = t!(
        t!(d.half().add(w(c.foot_width).half()), FootWidth).sub(w(c.zmp_margin)),
        FootWidth
    );
    let (y0, _, a0) = t!(start.ellipse(W::ZERO), CycleTime);
    let (ym, _, am) = t!(start.ellipse(start.merge), CycleTime);
    if hull.lt(t!(zmp(y0, a0, w2), CycleTime)) || hull.lt(t!(zmp(ym, am, w2), CycleTime)) {
        return Err(ConfigError::new(FootWidth, Reason::StartZmpOutside));
    }
    let f = w(c.omega_factor);
    let f2 = t!(f.mul(f), OmegaFactor);
    let share = t!(q16(t!(one.sub(f2), OmegaFactor)), OmegaFactor);
    // Exact for validation's rules, rounded for the walker's.
    let half_diagonal_wide = t!(
        t!(
            t!(w(c.foot_length).mul(w(c.foot_length)), FootLength)
                .add(t!(w(c.foot_width).mul(w(c.foot_width)), FootWidth)),
            FootWidth
        )
        .sqrt(),
        FootWidth
    )
    .half();
    let half_diagonal = t!(q16(half_diagonal_wide), FootWidth);
    let body = match crate::stance::body_constants(c) {
        Ok(b) => b,
        Err(e) => return Err(e),
    };
    let (m11, m12) = row;
    let pendulum = steady::Pendulum {
        omega,
        ch,
        sh,
        m11,
        m12,
        lateral_speed,
        forward_gain,
        share: t!(one.sub(f2), OmegaFactor),
    };
    let reach_wide = match crate::reach::Wide::of(c, omega) {
        Some(Ok(wide)) => wide,
        Some(Err(e)) => return Err(e),
        None => return Err(ConfigError::new(Thigh, Reason::Unrepresentable)),
    };
    let Some(reach) = crate::reach::Reach::of(&reach_wide) else {
        return Err(ConfigError::new(Thigh, Reason::Unrepresentable));
    };
    let rho = t!(max_w(reach_wide.ground, reach_wide.swing).sqrt(), Thigh);
    let tick = t!(time(period, 1, 2 * n), Tick);
    let speed_wide = match crate::joint_speed::Wide::of(c, rho, tick, reach_wide.drop) {
        Some(Ok(wide)) => wide,
        Some(Err(e)) => return Err(e),
        None => return Err(ConfigError::new(KneeSpeed, Reason::Unrepresentable)),
    };
    let Some(joint_speed) = crate::joint_speed::Rule::of(&speed_wide) else {
        return Err(ConfigError::new(KneeSpeed, Reason::Unrepresentable));
    };
    let Some(rules) = steady::Rules::new(
        half_diagonal_wide,
        &reach_wide,
        &speed_wide,
        omega,
        period,
        n as usize,
        w(c.step_height),
    ) else {
        return Err(ConfigError::new(Tick, Reason::Unrepresentable));
    };
    match steady::unwalkable_in_place(&pendulum, c, &rules) {
        Ok(None) => {}
        Ok(Some(field)) => return Err(ConfigError::new(field, Reason::InPlaceNotWalkable)),
        Err(()) => return Err(ConfigError::new(MaxForward, Reason::Unrepresentable)),
    }
    if let Err(e) = steady::swing_peak(&pendulum, c) {
        return Err(e);
    }
    match steady::unreachable_limit(&pendulum, c, &rules) {
        Ok(None) => {}
        Ok(Some(field)) => return Err(ConfigError::new(field, Reason::SpeedNotWalkable)),
        Err(()) => return Err(ConfigError::new(MaxForward, Reason::Unrepresentable)),
    }
    Ok(Checked {
        omega,
        ch,
        sh,
        n,
        forward_gain,
        lateral_speed,
        feet,
        start,
        f2,
        share,
        half_diagonal,
        body,
        reach,
        joint_speed,
        spacing,
    })
}

/// The gait of a configuration that passed the checks: its tables filled
/// and its constants rounded. The tables' representability is checked
/// here, after the checks (the field ranges rule it out, see `t!`).
#[inline(never)]
const fn gait(c: &Config, d: &Checked) -> Result<Gait, ConfigError> {
    use Field::*;
    let (omega, ch, sh, n, start) = (d.omega, d.ch, d.sh, d.n, d.start);
    let (forward_gain, lateral_speed, f2) = (d.forward_gain, d.lateral_speed, d.f2);
    let period = w(c.cycle_time);
    let mut tables = Tables {
        cosh: ZERO_TABLE,
        sinh_over_omega: ZERO_TABLE,
        omega_sinh: ZERO_TABLE,
        blend: ZERO_STEP_TABLE,
        height: ZERO_STEP_TABLE,
        start_y: ZERO_TABLE,
        start_v: ZERO_TABLE,
        start_zmp: ZERO_TABLE,
    };
    t!(
        fill_tables(&mut tables, omega, period, n, w(c.step_height)),
        StepHeight
    );
    t!(fill_start(&mut tables, &start, n), CycleTime);
    let units_per_rate =
        (c.cycle_time.to_bits() as i128 * crate::trig::UNITS_PER_RAD_Q32 as i128 + (1 << 31)) >> 32;
    Ok(Gait {
        config: *c,
        omega: t!(q16(omega), ComHeight),
        cosh: t!(q16(ch), CycleTime),
        sinh: t!(q16(sh), CycleTime),
        ticks_per_step: n as u16,
        tick: t!(q16(t!(time(period, 1, 2 * n), Tick)), Tick),
        tick_fraction: ((1u64 << 32) / (2 * n as u64)) as u32,
        turn_units_per_rate: units_per_rate as i64,
        forward_gain: t!(forward_gain.to_q24(), CycleTime),
        lateral_speed: t!(q16(lateral_speed), FootSeparation),
        lateral_speed_fine: t!(lateral_speed.to_q24(), FootSeparation),
        point_mass_share: d.share,
        factor_sq: t!(q16(f2), OmegaFactor),
        spacing: I16F16::from_bits(d.spacing),
        zmp_room: [
            t!(
                q16(t!(w(c.foot_length).half().sub(w(c.zmp_margin)), ZmpMargin)),
                ZmpMargin
            ),
            t!(
                q16(t!(w(c.foot_width).half().sub(w(c.zmp_margin)), ZmpMargin)),
                ZmpMargin
            ),
        ],
        half_diagonal: d.half_diagonal,
        start_lift: ((3 * n + 1) / 2) as u16,
        start_merge: t!(q16(start.merge), CycleTime),
        feet: d.feet,
        tables,
        body: d.body,
        reach: d.reach,
        joint_speed: d.joint_speed,
    })
}

/// The larger of two, at least zero.
const fn max_w(a: W, b: W) -> W {
    let m = if a.lt(b) { b } else { a };
    if m.lt(W::ZERO) {
        W::ZERO
    } else {
        m
    }
}

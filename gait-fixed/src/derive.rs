//! Everything [`crate::Config::validate`] derives, in the Q67.60 arithmetic
//! of [`crate::wide`]: the same formulas as `gait-f64`'s `config`,
//! `foot_solve`, `end_velocity` and `start` modules, evaluated once.

use crate::config::{
    narrow, Config, ConfigError, Field, FootConstants, Gait, Reason, Tables, MAX_TICKS_PER_STEP,
    PHASE_RANGE, ZERO_TABLE,
};
use crate::wide::W;
use fixed::types::I16F16;

/// pi in Q60.
const PI: W = W(3_622_009_729_038_561_421);

fn w(x: I16F16) -> W {
    W::from_q16(x)
}

/// The operations of this module fail only past the i128 range, which the
/// field ranges rule out; should one fail, the configuration is refused
/// with the field most likely at fault.
struct Ctx {
    field: Field,
}

impl Ctx {
    fn err(&self) -> ConfigError {
        ConfigError::new(self.field, Reason::OutOfRange)
    }
    fn mul(&self, a: W, b: W) -> Result<W, ConfigError> {
        a.checked_mul(b).ok_or(self.err())
    }
    fn div(&self, a: W, b: W) -> Result<W, ConfigError> {
        a.checked_div(b).ok_or(self.err())
    }
    fn add(&self, a: W, b: W) -> Result<W, ConfigError> {
        a.add(b).ok_or(self.err())
    }
    fn sub(&self, a: W, b: W) -> Result<W, ConfigError> {
        a.sub(b).ok_or(self.err())
    }
    fn q16(&self, a: W) -> Result<I16F16, ConfigError> {
        narrow(Some(a), self.field, Reason::OutOfRange)
    }
    fn cosh_sinh(&self, x: W) -> Result<(W, W), ConfigError> {
        x.cosh_sinh().ok_or(self.err())
    }
    fn sqrt(&self, x: W) -> Result<W, ConfigError> {
        x.sqrt().ok_or(self.err())
    }
}

/// The lateral start curve in W: the free pendulum on the right foot that
/// reaches the midpoint with the steady speed at T, and the elliptic arc
/// that joins it at T_m (see `gait-f64`'s `start` module).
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
    fn pendulum(&self, x: &Ctx, t: W) -> Result<(W, W, W), ConfigError> {
        let tau = x.sub(t, self.period)?;
        let (c, s) = x.cosh_sinh(x.mul(self.omega, tau)?)?;
        let eta = x.add(x.mul(self.half_sep, c)?, x.mul(x.div(self.speed, self.omega)?, s)?)?;
        let v = x.add(x.mul(x.mul(self.omega, self.half_sep)?, s)?, x.mul(self.speed, c)?)?;
        let acc = x.mul(x.mul(self.omega, self.omega)?, eta)?;
        Ok((x.sub(eta, self.half_sep)?, v, acc))
    }

    fn ellipse(&self, x: &Ctx, t: W) -> Result<(W, W, W), ConfigError> {
        let u = x.div(t, self.a)?;
        let qq = x.sqrt(x.sub(W::ONE, x.mul(u, u)?)?)?;
        let y = x.mul(self.b.neg(), x.sub(W::ONE, qq)?)?;
        let v = x.div(x.mul(self.b.neg(), u)?, x.mul(self.a, qq)?)?;
        let q3 = x.mul(x.mul(qq, qq)?, qq)?;
        let acc = x.div(self.b.neg(), x.mul(x.mul(self.a, self.a)?, q3)?)?;
        Ok((y, v, acc))
    }

    fn lateral(&self, x: &Ctx, t: W) -> Result<(W, W, W), ConfigError> {
        if t < self.merge {
            self.ellipse(x, t)
        } else {
            self.pendulum(x, t)
        }
    }
}

/// Derives the gait of a configuration whose fields are in range.
pub(crate) fn derive(c: Config) -> Result<Gait, ConfigError> {
    let mut x = Ctx {
        field: Field::ComHeight,
    };
    let omega0 = x.sqrt(x.div(w(c.gravity), w(c.com_height))?)?;
    let omega = x.mul(omega0, w(c.omega_factor))?;
    x.field = Field::CycleTime;
    let period = w(c.cycle_time);
    let half = W(period.0 / 2);
    let phase = x.mul(omega, half)?;
    if phase < w(PHASE_RANGE.0) || phase > w(PHASE_RANGE.1) {
        return Err(ConfigError::new(Field::CycleTime, Reason::PendulumPhase));
    }
    x.field = Field::Tick;
    let ratio = x.div(half, w(c.tick))?;
    let n = (ratio.0 + (1 << 59)) >> 60;
    if n < 2 || n > i128::from(MAX_TICKS_PER_STEP) {
        return Err(ConfigError::new(Field::Tick, Reason::TickCount));
    }
    let n = n as i64;
    let slack = x.sub(x.mul(W::int(n), w(c.tick))?, half)?;
    if slack.0.abs() > i128::from(n) << 44 {
        return Err(ConfigError::new(Field::Tick, Reason::TickDoesNotDivideStep));
    }
    if c.foot_width.saturating_add(c.min_foot_gap) > c.foot_separation {
        return Err(ConfigError::new(Field::MinFootGap, Reason::FeetTooClose));
    }
    if x.mul(w(c.max_turn), period)? > W(PI.0 / 2) {
        return Err(ConfigError::new(Field::MaxTurn, Reason::TurnPerCycle));
    }
    x.field = Field::CycleTime;
    let (ch, sh) = x.cosh_sinh(phase)?;
    let e = x.add(ch, sh)?;
    let one = W::ONE;
    let two = W::int(2);

    // The foot matrix (2.3.7)-(2.3.10) and the constants of the local solve.
    let c2 = x.mul(ch, ch)?;
    let s2 = x.mul(sh, sh)?;
    let a11 = x.sub(x.add(c2.neg(), ch)?, s2)?;
    let a12 = x.sub(one, ch)?;
    let a21 = x.mul(x.mul(omega, sh)?, x.sub(one, x.mul(two, ch)?)?)?;
    let a22 = x.mul(omega, sh)?.neg();
    let k1 = x.add(c2, s2)?;
    let k2 = x.div(x.mul(x.mul(two, ch)?, sh)?, omega)?;
    let inv_row1 = |a12: W| -> Result<(W, W), ConfigError> {
        let det = x.sub(x.mul(a11, a22)?, x.mul(a12, a21)?)?;
        Ok((x.div(a22, det)?, x.div(a12.neg(), det)?))
    };
    let (m11, m12) = inv_row1(a12)?;
    let (n11, n12) = inv_row1(x.sub(a12, one)?)?;
    let free = |p: W, r: W| -> Result<W, ConfigError> {
        Ok(x.add(x.mul(p, k2)?, x.mul(r, k1)?)?.neg())
    };
    let one_minus_e = x.sub(one, e)?;
    let k_xi = x.div(one, one_minus_e)?;
    let k_v = x.div(x.mul(e, e)?, x.mul(omega, one_minus_e)?)?;
    let feet = FootConstants {
        walk_l: [x.q16(m11)?, x.q16(m12)?, x.q16(free(m11, m12)?)?],
        walk_r: [
            x.q16(k_xi)?,
            x.q16(x.div(k_xi, omega)?)?,
            x.q16(e.neg())?,
            x.q16(k_v.neg())?,
        ],
        stop_l: [x.q16(n11)?, x.q16(free(n11, n12)?)?],
        stop_r: [
            x.q16(one_minus_e)?,
            x.q16(x.div(e, omega)?)?,
            x.q16(x.div(one, e)?.neg())?,
        ],
    };

    // End velocity (2.2.1.3), (2.2.2.3).
    let d = w(c.foot_separation);
    let forward_gain = x.div(
        x.mul(x.mul(omega, period)?, x.add(one, ch)?)?,
        x.mul(W::int(4), sh)?,
    )?;
    let lateral_speed = x.div(x.mul(x.mul(omega, d)?, x.sub(ch, one)?)?, x.mul(two, sh)?)?;

    // Tables on the tick grid.
    let mut tables = Tables {
        cosh: ZERO_TABLE,
        sinh_over_omega: ZERO_TABLE,
        omega_sinh: ZERO_TABLE,
        blend: ZERO_TABLE,
        height: ZERO_TABLE,
        start_y: ZERO_TABLE,
        start_v: ZERO_TABLE,
        start_zmp: ZERO_TABLE,
        start_zmp_point_mass: ZERO_TABLE,
        start_blend: ZERO_TABLE,
        start_height: ZERO_TABLE,
    };
    let cycle_ticks = 2 * n;
    let time = |j: i64| x.div(x.mul(period, W::int(j))?, W::int(cycle_ticks));
    let h = w(c.step_height);
    let sixteen = W::int(16);
    let three = W::int(3);
    let swing = |s: W| -> Result<(W, W), ConfigError> {
        let s2 = x.mul(s, s)?;
        let blend = x.mul(s2, x.sub(three, x.mul(two, s)?)?)?;
        let u = x.mul(s, x.sub(one, s)?)?;
        Ok((blend, x.mul(x.mul(sixteen, h)?, x.mul(u, u)?)?))
    };
    for j in 0..=cycle_ticks {
        let (cj, sj) = x.cosh_sinh(x.mul(omega, time(j)?)?)?;
        let k = j as usize;
        tables.cosh[k] = x.q16(cj)?;
        tables.sinh_over_omega[k] = x.q16(x.div(sj, omega)?)?;
        tables.omega_sinh[k] = x.q16(x.mul(omega, sj)?)?;
    }
    for i in 0..=n {
        let (b, z) = swing(x.div(W::int(i), W::int(n))?)?;
        tables.blend[i as usize] = x.q16(b)?;
        tables.height[i as usize] = x.q16(z)?;
    }

    // The start curve.
    let mut start = Start {
        omega,
        period,
        half_sep: W(d.0 / 2),
        speed: lateral_speed,
        merge: W::ZERO,
        a: one,
        b: W::ZERO,
    };
    // The ratio y / (v t) at the merge time that fixes the arc's shape: 2/5.
    let ratio = x.div(W::int(2), W::int(5))?;
    let (mut lo, mut hi) = (half, x.div(x.mul(three, period)?, W::int(4))?);
    let lift = hi;
    for _ in 0..64 {
        let mid = W((lo.0 + hi.0) / 2);
        let (y, v, _) = start.pendulum(&x, mid)?;
        if x.sub(y, x.mul(x.mul(ratio, v)?, mid)?)? > W::ZERO {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let merge = W((lo.0 + hi.0) / 2);
    let (y_m, _, _) = start.pendulum(&x, merge)?;
    let qq = x.div(ratio, x.sub(one, ratio)?)?;
    let root = x.sqrt(x.sub(one, x.mul(qq, qq)?)?)?;
    start.merge = merge;
    start.a = x.div(merge, root)?;
    start.b = x.div(y_m.neg(), x.sub(one, qq)?)?;
    if start.b <= W::ZERO || merge >= lift {
        return Err(ConfigError::new(Field::CycleTime, Reason::StartCurveInfeasible));
    }
    let w2 = x.mul(omega, omega)?;
    let w02 = x.mul(omega0, omega0)?;
    let zmp = |y: W, acc: W, w2: W| x.sub(y, x.div(acc, w2)?);
    let hull = x.add(W(d.0 / 2), W(w(c.foot_width).0 / 2))?;
    for t in [W::ZERO, merge] {
        let (y, _, acc) = start.ellipse(&x, t)?;
        if zmp(y, acc, w2)? > hull {
            return Err(ConfigError::new(Field::FootWidth, Reason::StartZmpOutside));
        }
    }
    let lift_tick = (3 * n + 1) / 2;
    for j in 0..=cycle_ticks {
        let (y, v, acc) = start.lateral(&x, time(j)?)?;
        let k = j as usize;
        tables.start_y[k] = x.q16(y)?;
        tables.start_v[k] = x.q16(v)?;
        tables.start_zmp[k] = x.q16(zmp(y, acc, w2)?)?;
        tables.start_zmp_point_mass[k] = x.q16(zmp(y, acc, w02)?)?;
        if j >= lift_tick {
            // s = (t - 3T/4) / (T/4) = (2j - 3n) / n.
            let (b, z) = swing(x.div(W::int(2 * j - 3 * n), W::int(n))?)?;
            tables.start_blend[k] = x.q16(b)?;
            tables.start_height[k] = x.q16(z)?;
        }
    }

    let f = w(c.omega_factor);
    let units_per_rate = (i128::from(c.cycle_time.to_bits()) * i128::from(crate::trig::UNITS_PER_RAD_Q32) + (1 << 31)) >> 32;
    Ok(Gait {
        config: c,
        omega: x.q16(omega)?,
        cosh: x.q16(ch)?,
        sinh: x.q16(sh)?,
        ticks_per_step: n as u16,
        tick: x.q16(time(1)?)?,
        tick_fraction: ((1u64 << 32) / (cycle_ticks as u64)) as u32,
        turn_units_per_rate: units_per_rate as i64,
        forward_gain: x.q16(forward_gain)?,
        lateral_speed: x.q16(lateral_speed)?,
        point_mass_share: x.q16(x.sub(one, x.mul(f, f)?)?)?,
        spacing: c.foot_width.saturating_add(c.min_foot_gap),
        start_lift: lift_tick as u16,
        start_merge: x.q16(merge)?,
        feet,
        tables,
    })
}

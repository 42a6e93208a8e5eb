//! Driving both engines on the same inputs and measuring how far the
//! Q16.16 engine is from the f64 reference.
//!
//! Two kinds of figure:
//! - per cycle: both engines plan one cycle from the same start (the fixed
//!   engine's state, converted exactly) and sample its ticks; the error is
//!   what one plan and its ticks add;
//! - free-running: both walk the same command sequence from the start; the
//!   error is the drift a user sees.

use crate::crosscheck::{convert, Error};
use gait_f64 as r;
use gait_fixed as x;
use std::collections::BTreeMap;

/// 1 LSB of Q16.16.
pub const LSB: f64 = 1.0 / 65536.0;

/// The quantities compared, with their report keys.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Quantity {
    /// Stance positions (m).
    FootPosition,
    /// Stance yaws (rad).
    FootYaw,
    /// COM position at the ticks (m).
    ComPosition,
    /// COM velocity at the ticks (m/s).
    ComVelocity,
    /// Swing-foot position and height (m).
    SwingFoot,
    /// Model and point-mass ZMP (m).
    Zmp,
    /// Waypoint (m).
    Waypoint,
    /// End velocity (m/s).
    EndVelocity,
    /// COM yaw at the ticks (rad).
    ComYaw,
    /// Where the engines' limit flags differ: how far the deciding
    /// quantity was from its limit (m), computed in f64 ([`limit_edge`]).
    /// Flags that differ away from an edge count as 1 m.
    LimitEdge,
    /// The twelve joint angles of [`x::Gait::pose`] (rad): per cycle, both
    /// engines' inverse kinematics of the same sample (the fixed
    /// engine's); free-running, each engine's of its own sample.
    JointAngle,
}

impl Quantity {
    /// Every quantity.
    pub const ALL: [Quantity; 11] = [
        Quantity::FootPosition,
        Quantity::FootYaw,
        Quantity::ComPosition,
        Quantity::ComVelocity,
        Quantity::SwingFoot,
        Quantity::Zmp,
        Quantity::Waypoint,
        Quantity::EndVelocity,
        Quantity::ComYaw,
        Quantity::LimitEdge,
        Quantity::JointAngle,
    ];

    /// The key in `report.json` and `budget.toml`.
    pub const fn key(self) -> &'static str {
        match self {
            Quantity::FootPosition => "foot_position",
            Quantity::FootYaw => "foot_yaw",
            Quantity::ComPosition => "com_position",
            Quantity::ComVelocity => "com_velocity",
            Quantity::SwingFoot => "swing_foot",
            Quantity::Zmp => "zmp",
            Quantity::Waypoint => "waypoint",
            Quantity::EndVelocity => "end_velocity",
            Quantity::ComYaw => "com_yaw",
            Quantity::LimitEdge => "limit_edge",
            Quantity::JointAngle => "joint_angle",
        }
    }

    /// The SI unit suffix of the report keys.
    pub const fn unit(self) -> &'static str {
        match self {
            Quantity::FootYaw | Quantity::ComYaw | Quantity::JointAngle => "rad",
            Quantity::ComVelocity | Quantity::EndVelocity => "mps",
            _ => "m",
        }
    }
}

/// Error figures of one quantity.
#[derive(Clone, Debug, Default)]
pub struct Stat {
    values: Vec<f64>,
    max: f64,
    /// Where the maximum happened.
    pub worst: String,
}

impl Stat {
    /// Adds one error, with a description of where it happened.
    pub fn add(&mut self, e: f64, at: impl FnOnce() -> String) {
        if e > self.max || self.values.is_empty() {
            self.max = e;
            self.worst = at();
        }
        self.values.push(e);
    }

    /// Largest error.
    pub fn max(&self) -> f64 {
        self.max
    }

    /// Mean error.
    pub fn mean(&self) -> f64 {
        if self.values.is_empty() {
            0.0
        } else {
            self.values.iter().sum::<f64>() / self.values.len() as f64
        }
    }

    /// 99th percentile.
    pub fn p99(&self) -> f64 {
        if self.values.is_empty() {
            return 0.0;
        }
        let mut v = self.values.clone();
        v.sort_by(f64::total_cmp);
        v[((v.len() - 1) as f64 * 0.99).round() as usize]
    }

    /// Number of values.
    pub fn count(&self) -> usize {
        self.values.len()
    }

    /// Merges another stat into this one.
    pub fn merge(&mut self, o: &Stat) {
        if o.max > self.max || self.values.is_empty() {
            self.max = o.max;
            self.worst = o.worst.clone();
        }
        self.values.extend_from_slice(&o.values);
    }
}

/// Errors by quantity.
#[derive(Clone, Debug, Default)]
pub struct Errors(pub BTreeMap<Quantity, Stat>);

impl Errors {
    /// Adds an error of `q`.
    pub fn add(&mut self, q: Quantity, e: f64, at: impl FnOnce() -> String) {
        self.0.entry(q).or_default().add(e, at);
    }

    /// The stat of `q` (empty if none was added).
    pub fn get(&self, q: Quantity) -> Stat {
        self.0.get(&q).cloned().unwrap_or_default()
    }

    /// The same errors divided by `scale(q)`.
    pub fn scaled(&self, scale: impl Fn(Quantity) -> f64) -> Errors {
        let mut out = Errors::default();
        for (q, s) in &self.0 {
            let k = scale(*q);
            let mut t = s.clone();
            t.max /= k;
            for v in &mut t.values {
                *v /= k;
            }
            out.0.insert(*q, t);
        }
        out
    }

    /// Merges another set.
    pub fn merge(&mut self, o: &Errors) {
        for (q, s) in &o.0 {
            self.0.entry(*q).or_default().merge(s);
        }
    }
}

fn d(a: r::Vec2, b: r::Vec2) -> f64 {
    (a - b).norm()
}

fn dyaw(a: f64, b: f64) -> f64 {
    r::yaw::difference(a, b).abs()
}

/// The two engines' gaits for one fixed configuration.
pub struct Pair {
    /// The fixed engine's.
    pub fixed: x::Gait,
    /// The reference, with exactly the same values.
    pub reference: r::Gait,
}

impl Pair {
    /// Both gaits of a fixed configuration.
    pub fn new(c: x::Config) -> Result<Pair, Error> {
        let fixed = c.validate().map_err(|error| Error::Refused {
            engine: "fixed",
            error,
        })?;
        let reference = convert::config(&fixed)
            .validate()
            .map_err(|error| Error::Refused {
                engine: "f64",
                error,
            })?;
        Ok(Pair { fixed, reference })
    }

    /// Both gaits of a decimal configuration: the reference validates it
    /// as given, the fixed engine its nearest Q16.16 values. The two
    /// verdicts must be the same.
    pub fn decimal(c: &r::Config) -> Result<Pair, Error> {
        let fixed = convert::config_q(c).validate();
        let reference = c.validate();
        match (fixed, reference) {
            (Ok(fixed), Ok(reference)) => Ok(Pair { fixed, reference }),
            (Err(a), Err(b)) if a == b => Err(Error::BothRefused(a)),
            (a, b) => Err(Error::Verdicts {
                fixed: a.err(),
                reference: b.err(),
                config: Box::new(*c),
            }),
        }
    }

    /// The gaits a case runs with.
    pub fn of(case: &crate::crosscheck::cases::Case) -> Result<Pair, Error> {
        match &case.decimal {
            Some(d) => Pair::decimal(&d.config),
            None => Pair::new(case.config),
        }
    }
}

/// Compares one plan made by both engines from the fixed engine's start
/// `from`, and every tick of the cycle (the swing of its second half heads
/// for `next_left`, `previous_right` is where the first half's swing
/// starts). With `walkable_only`, a plan either engine found no walkable
/// way for adds no errors.
#[allow(clippy::too_many_arguments)]
pub fn cycle(
    pair: &Pair,
    from: &x::CycleStart,
    target: x::Command,
    stopping: bool,
    next_left: x::Pose,
    walkable_only: bool,
    errors: &mut Errors,
    at: &dyn Fn() -> String,
) -> x::Plan {
    let g = &pair.fixed;
    let px = x::plan_cycle(g, from, target, stopping);
    let pr = r::plan_cycle(
        &pair.reference,
        &convert::cycle_start(from),
        convert::command(target),
        stopping,
    );
    let cx = convert::plan(px);
    if let Some(m) = limit_edge(&pair.reference, from, &px, &pr) {
        errors.add(Quantity::LimitEdge, m, || {
            format!(
                "limits {:?} vs {} ({}), {}",
                px.limits,
                pr.limits,
                if m >= 1.0 {
                    "not at an edge"
                } else {
                    "at an edge"
                },
                at()
            )
        });
    }
    // Different commands taken: an edge decision, measured above, whose
    // plans are not comparable.
    if convert::command(px.command) != pr.command || px.kind() != pr.kind() {
        return px;
    }
    let unwalkable = x::Limits::UNWALKABLE;
    if walkable_only
        && (px.limits.contains(unwalkable) || pr.limits.contains(r::Limits::UNWALKABLE))
    {
        return px;
    }
    let e = errors;
    e.add(
        Quantity::FootPosition,
        d(cx.left.position, pr.left.position),
        at,
    );
    e.add(
        Quantity::FootPosition,
        d(cx.right.position, pr.right.position),
        at,
    );
    e.add(Quantity::FootYaw, dyaw(cx.left.yaw, pr.left.yaw), at);
    e.add(Quantity::FootYaw, dyaw(cx.right.yaw, pr.right.yaw), at);
    e.add(Quantity::Waypoint, d(cx.waypoint, pr.waypoint), at);
    e.add(
        Quantity::EndVelocity,
        d(cx.end_velocity, pr.end_velocity),
        at,
    );
    if let (Some(a), Some(b)) = (cx.final_left, pr.final_left) {
        e.add(Quantity::FootPosition, d(a.position, b.position), at);
    }
    // The ticks of the cycle: a stop's first half only, its backward start
    // being the start's tables read backwards, which the free-running
    // comparison of the samples covers.
    let n = g.ticks_per_step();
    let ticks = if px.final_left.is_some() { n } else { 2 * n };
    let rg = &pair.reference;
    let h = rg.config().step_height;
    let landing_x = next_left;
    let landing_r = convert::pose(next_left);
    for j in 0..ticks {
        let first = j < n;
        let i = if first { j } else { j - n };
        let comx = convert::com(x::pendulum::at(
            g,
            j,
            &px.start,
            &px.left.position,
            &px.right.position,
        ));
        let t = f64::from(i) * rg.tick();
        let (base, stance) = if first {
            (pr.start, pr.left)
        } else {
            (pr.mid, pr.right)
        };
        let comr = r::pendulum::propagate(base, stance.position, rg.omega(), t);
        e.add(Quantity::ComPosition, d(comx.position, comr.position), at);
        e.add(Quantity::ComVelocity, d(comx.velocity, comr.velocity), at);
        let stance_x = convert::vec2(if first {
            px.left.position
        } else {
            px.right.position
        });
        let zx = x::zmp::point_mass(g, convert::vec2_q(comx.position), convert::vec2_q(stance_x));
        let zr = r::zmp::point_mass(rg, comr.position, stance.position);
        e.add(Quantity::Zmp, d(stance_x, stance.position), at);
        e.add(Quantity::Zmp, d(convert::vec2(zx), zr), at);
        let tables = g.tables();
        let (b, z) = (tables.blend[usize::from(i)], tables.height[usize::from(i)]);
        let (sx, sr) = if first {
            (
                x::swing::foot(&from.right, &px.right, b, z),
                r::swing::foot(
                    &convert::pose(from.right),
                    &pr.right,
                    f64::from(i) / f64::from(n),
                    h,
                ),
            )
        } else {
            (
                x::swing::foot(&px.left, &landing_x, b, z),
                r::swing::foot(&pr.left, &landing_r, f64::from(i) / f64::from(n), h),
            )
        };
        let sx = convert::foot(sx);
        e.add(
            Quantity::SwingFoot,
            d(sx.position, sr.position).max((sx.z - sr.z).abs()),
            at,
        );
        let yx = convert::angle(x::yaw::com(px.yaw_start, px.turn, j, g.tick_fraction()));
        let yr = r::yaw::com(pr.yaw_start, pr.turn, f64::from(j) / f64::from(2 * n));
        e.add(Quantity::ComYaw, dyaw(yx, yr), at);
    }
    px
}

/// When the two plans' limit flags differ, how close to its limit the
/// decision was (m, in f64), else `None`. The command limits clamp the
/// same Q16.16 values in both engines, so they must agree: a difference
/// there is 1 m. The foot-gap flag: the smaller margin gap - spacing of
/// the two stances of the plan that did not move a foot (its stances are
/// the unclamped ones). The ZMP flag: how far the reference plan's
/// point-mass ZMP comes to the foot shrunk by the margin, inside or out.
pub fn limit_edge(g: &r::Gait, from: &x::CycleStart, px: &x::Plan, pr: &r::Plan) -> Option<f64> {
    let command = r::Limits::COMMAND.bits();
    let (bx, br) = (px.limits.bits(), pr.limits.bits());
    let differ = |flag: u16| (bx & flag) != (br & flag);
    let mut edge: Option<f64> = None;
    let mut worst = |m: f64| edge = Some(edge.map_or(m, |e| e.max(m)));
    if differ(command) {
        worst(1.0);
    }
    // A plan that took a walkability step is one candidate of several,
    // each with its own gap and ZMP flags: the walkability measure above
    // covers it.
    let stepped = |l: u16| l & (r::Limits::WALKABILITY.bits() | r::Limits::UNWALKABLE.bits()) != 0;
    if stepped(bx) || stepped(br) {
        return edge;
    }
    if differ(r::Limits::FOOT_GAP.bits()) {
        let p = if px.limits.contains(x::Limits::FOOT_GAP) {
            *pr
        } else {
            convert::plan(*px)
        };
        let spacing = g.min_foot_spacing();
        let behind = convert::vec2(from.right.position);
        let gap_left = (p.left.position - behind).dot(r::Vec2::left_of(p.left.yaw));
        let gap_right = (p.left.position - p.right.position).dot(r::Vec2::left_of(p.right.yaw));
        worst((gap_left.min(gap_right) - spacing).abs());
    }
    if convert::command(px.command) != pr.command || px.kind() != pr.kind() {
        // The engines took different commands: the fixed engine's plan,
        // under the reference engine's rules, is walkable or misses by
        // its rounding (at an edge); a plan either found unwalkable, 1 m.
        let from = convert::cycle_start(from);
        let pair = r::walkability::pair(g, &from, &convert::plan(*px));
        let least = [pair.now.least(), pair.next.least(), pair.steady.least()]
            .into_iter()
            .fold(f64::INFINITY, f64::min);
        let unwalkable =
            px.limits.contains(x::Limits::UNWALKABLE) || pr.limits.contains(r::Limits::UNWALKABLE);
        worst(if unwalkable { 1.0 } else { (-least).max(0.0) });
        return edge;
    }
    if differ(r::Limits::WALKABILITY.bits() | r::Limits::UNWALKABLE.bits()) {
        // One engine took the command within its limits, the other did
        // not: the margins of the first's plan, in the reference engine,
        // say how near the edge of walkable it was.
        let took = if px.limits.contains(x::Limits::WALKABILITY) {
            *pr
        } else {
            convert::plan(*px)
        };
        let from = convert::cycle_start(from);
        let pair = r::walkability::pair(g, &from, &took);
        let least = [pair.now.least(), pair.next.least(), pair.steady.least()]
            .into_iter()
            .fold(f64::INFINITY, f64::min);
        worst(least.abs());
    }
    if differ(r::Limits::ZMP.bits()) {
        let margin = |d: r::Vec2, yaw: f64| r::zmp::margin(g, d, yaw);
        let (l, rt) = (pr.left, pr.right);
        let m = margin(pr.start.position - l.position, l.yaw)
            .min(margin(pr.mid.position - l.position, l.yaw))
            .min(margin(pr.mid.position - rt.position, rt.yaw))
            .min(margin(pr.end.position - rt.position, rt.yaw));
        worst((m - g.config().zmp_margin).abs());
    }
    edge
}

/// The largest difference between two sets of twelve joint angles (rad,
/// the fixed engine's first), each the short way round; `None` unless
/// both poses are exact (every foot within reach, every angle within
/// range): a clamped pose is the nearest the leg can do, not a solution
/// to compare, and near the edge of reach the angles' sensitivity to
/// the foot grows without bound.
pub fn joints(fixed: &x::BodyPose, reference: &r::BodyPose) -> Option<f64> {
    let exact = fixed.left.is_exact()
        && fixed.right.is_exact()
        && reference.left.is_exact()
        && reference.right.is_exact();
    let a = fixed.angles().map(convert::angle);
    exact.then(|| {
        a.iter()
            .zip(reference.angles())
            .fold(0.0f64, |m, (a, b)| m.max(dyaw(*a, b)))
    })
}

/// Compares two runs tick by tick and plan by plan (free-running).
pub fn runs(
    a: &[r::Sample],
    b: &[r::Sample],
    pa: &[r::Plan],
    pb: &[r::Plan],
    errors: &mut Errors,
    at: &dyn Fn(usize) -> String,
) {
    for (k, (x, y)) in a.iter().zip(b).enumerate() {
        let at = || at(k);
        errors.add(Quantity::ComPosition, d(x.com.position, y.com.position), at);
        errors.add(Quantity::ComVelocity, d(x.com.velocity, y.com.velocity), at);
        errors.add(Quantity::ComYaw, dyaw(x.yaw, y.yaw), at);
        errors.add(
            Quantity::Zmp,
            d(x.zmp, y.zmp).max(d(x.zmp_point_mass, y.zmp_point_mass)),
            at,
        );
        for (fx, fy) in [(x.left, y.left), (x.right, y.right)] {
            errors.add(
                Quantity::SwingFoot,
                d(fx.position, fy.position).max((fx.z - fy.z).abs()),
                at,
            );
        }
    }
    for (k, (x, y)) in pa.iter().zip(pb).enumerate() {
        let at = || at(k);
        errors.add(
            Quantity::FootPosition,
            d(x.left.position, y.left.position).max(d(x.right.position, y.right.position)),
            at,
        );
        errors.add(
            Quantity::FootYaw,
            dyaw(x.left.yaw, y.left.yaw).max(dyaw(x.right.yaw, y.right.yaw)),
            at,
        );
        errors.add(Quantity::Waypoint, d(x.waypoint, y.waypoint), at);
        errors.add(Quantity::EndVelocity, d(x.end_velocity, y.end_velocity), at);
    }
}

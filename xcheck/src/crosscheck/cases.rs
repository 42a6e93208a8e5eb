//! Cross-check cases: a configuration and a command sequence, run on both
//! engines, compared per cycle and free-running ([`crate::crosscheck::compare`]).

use crate::crosscheck::compare::{self, Errors, Pair, Quantity};
use crate::crosscheck::{convert, Error};
use fixed::types::I16F16;
use gait_f64 as r;
use gait_fixed as x;

pub use gait_golden::{Action, Segment};

/// A segment's command.
fn command(segment: &Segment) -> x::Command {
    let [f, s, t] = segment.command.map(I16F16::from_bits);
    x::Command::new(f, s, t)
}

/// A configuration and a command sequence.
#[derive(Clone, Debug)]
pub struct Case {
    /// The fixed configuration (the reference gets the same values).
    pub config: x::Config,
    /// The sequence.
    pub steps: Vec<Segment>,
    /// The values as a user writes them, when the reference walker is
    /// given those instead of the fixed engine's grid values.
    pub decimal: Option<Decimal>,
}

/// A case's configuration and commands in decimals (0.05 m/s, 0.225 m):
/// the reference engine gets these, the fixed engine their nearest
/// Q16.16 values ([`convert::config_q`], [`convert::command_q`]).
#[derive(Clone, Debug)]
pub struct Decimal {
    /// The configuration.
    pub config: r::Config,
    /// Each step's command.
    pub commands: Vec<r::Command>,
}

impl Case {
    /// A compact description: the configuration's non-default values and
    /// the steps.
    pub fn describe(&self) -> String {
        let c = &self.config;
        let mut s = String::new();
        for f in x::Field::ALL {
            s.push_str(&format!("{}={} ", f.name(), c.get(f)));
        }
        s.push_str(&format!("yaw_split={};", c.yaw_split.name()));
        if let Some(d) = &self.decimal {
            s.push_str(&format!(" decimal {:?};", d.config));
        }
        for st in &self.steps {
            let [f, sd, t] = st.command.map(I16F16::from_bits);
            let a = match st.action {
                Action::Walk => "",
                Action::Start => "start ",
                Action::Stop => "stop ",
            };
            s.push_str(&format!(" {a}({f},{sd},{t})x{}", st.ticks));
        }
        s
    }
}

/// What a case produced, besides its errors.
#[derive(Clone, Debug, Default)]
pub struct Outcome {
    /// Ticks run.
    pub ticks: usize,
    /// Plans made.
    pub plans: usize,
    /// Plans in which the foot-gap limit acted (in either engine).
    pub gap_plans: usize,
    /// Plans for which either engine found no walkable way: plans the
    /// robot cannot walk. [`Measure::Walkable`] compares none of them.
    pub unwalkable_plans: usize,
    /// The first tick at which the engines disagreed on a discrete fact
    /// (phase, support, whether a plan was made or a request refused).
    pub desync: Option<String>,
    /// The tick at which the engines' walkability rules first took
    /// different commands, or one stopped where the other waited: an edge
    /// decision. Neither the discrete decisions nor the walks are compared
    /// after it.
    pub parted: Option<usize>,
    /// The tick from which the free-running comparison was cut off: the
    /// first plan in which the foot-gap limit moved a stance (in either
    /// engine), or with [`Measure::Walkable`] the first the robot cannot
    /// walk, or the first for which the engines' walkability rules took
    /// different commands (an edge decision). The gap limit is a clamp: a plan that hits it no longer
    /// corrects the COM's divergent component, and the two engines' small
    /// differences leave it amplified (in a case found among 2,000: 2 LSB of end state
    /// became 12 after one gap plan and 30 LSB of stance in the next).
    /// Past it the figure measures how the clamp amplifies any difference
    /// between two walks, not the arithmetic: cut there, 20,000 Drake
    /// cases stayed within 11 LSB of stance; cut only where the limit acted
    /// in two consecutive plans, 1,000 cases reached 35 LSB and 20,000
    /// reached 44. Walks without a cut: [`drift`].
    pub cut: Option<usize>,
}

/// How much a configuration amplifies the rounding of a stance: the
/// larger of two gains, for positions (w times it for velocities; yaws
/// are not amplified):
/// - e^(wT/2)^2: a stance rounds by 1/2 LSB, the next stance moves by
///   e = e^(wT/2) times that, the COM by up to e^2/2 times it between them;
///   it rules when the pendulum diverges fast (Drake: e^2 = 10);
/// - the foot solve's conditioning: the stances' gains on the rounded
///   inputs the fixed engine solves from, |m11| + |m12| for the left
///   stance (on the chord and the end velocity, (2.3.14)) and
///   1/|1 - e| (1 + 1/w) + e times that for the right
///   (`gait_f64::foot_solve`). It grows as 1/(wT/2)^2 when the pendulum
///   barely moves in a step (about 120 at wT/2 = 0.1, the smallest
///   validation accepts), where a tenth of an LSB of waypoint moves a
///   foot by 10 LSB in either engine.
///
/// The envelope's and validated configurations' figures are these errors
/// divided by the gain ("LSB per unit of amplification"), so one budget
/// holds across configurations whose pendulum grows 1.1 or 20 times a
/// step.
pub fn amplification(pair: &Pair, q: Quantity) -> f64 {
    let g = &pair.reference;
    let e = g.cosh() + g.sinh();
    let w = g.omega();
    let m = &g.feet().walk;
    let left = m[0][0].abs() + m[0][1].abs();
    let right = (1.0 + 1.0 / w) / (1.0 - e).abs() + e * left;
    let gain = (e * e).max(right);
    match q {
        // The joint angles' error is the inverse kinematics' own, and a
        // position error over the leg's length: unscaled, in LSB of rad.
        Quantity::FootYaw | Quantity::ComYaw | Quantity::JointAngle => 1.0,
        Quantity::ComVelocity | Quantity::EndVelocity => gain * w,
        _ => gain,
    }
}

/// How a case's errors are measured.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Measure {
    /// In LSB, over every plan (the Drake class).
    Absolute,
    /// Divided by the configuration's [`amplification`], over every plan
    /// (the envelope class).
    Scaled,
    /// Divided by the [`amplification`], over the plans both engines
    /// find walkable (the point-mass ZMP on the feet), the free-running
    /// comparison cut at the first that is not (the validated class). A
    /// configuration at the edge of what validation accepts mostly plans
    /// cycles it cannot walk: stances metres from the COM, where each
    /// table's 1/2 LSB multiplies the offset (the commit that added this
    /// class gives a case); their figures say nothing about a walk.
    Walkable,
}

/// Runs `case` on both engines, adding per-cycle errors to `per_cycle`
/// and free-running errors to `free`, measured as `measure` says.
pub fn run_measured(
    case: &Case,
    per_cycle: &mut Errors,
    free: &mut Errors,
    measure: Measure,
) -> Result<Outcome, Error> {
    let pair = Pair::of(case)?;
    let (mut pc, mut fr) = (Errors::default(), Errors::default());
    let walkable = measure == Measure::Walkable;
    let out = run_pair(&pair, case, &mut pc, &mut fr, true, walkable)?;
    let k = |q| {
        if measure == Measure::Absolute {
            1.0
        } else {
            amplification(&pair, q)
        }
    };
    per_cycle.merge(&pc.scaled(k));
    free.merge(&fr.scaled(k));
    Ok(out)
}

/// [`run_measured`] with [`Measure::Scaled`] when `normalize`, else
/// [`Measure::Absolute`].
pub fn run_scaled(
    case: &Case,
    per_cycle: &mut Errors,
    free: &mut Errors,
    normalize: bool,
) -> Result<Outcome, Error> {
    let measure = if normalize {
        Measure::Scaled
    } else {
        Measure::Absolute
    };
    run_measured(case, per_cycle, free, measure)
}

/// Runs `case` on both engines, adding per-cycle errors to `per_cycle`
/// and free-running errors to `free`.
pub fn run(case: &Case, per_cycle: &mut Errors, free: &mut Errors) -> Result<Outcome, Error> {
    run_scaled(case, per_cycle, free, false)
}

fn run_pair(
    pair: &Pair,
    case: &Case,
    per_cycle: &mut Errors,
    free: &mut Errors,
    cut_at_gap: bool,
    walkable_only: bool,
) -> Result<Outcome, Error> {
    let mut wx = x::Walker::new(&pair.fixed);
    let mut wr = r::Walker::new(&pair.reference);
    let mut out = Outcome::default();
    let mut inputs = Vec::new();
    let (mut sx, mut sr, mut px, mut pr) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    let desc = case.describe();
    let mut cut_plans = 0;
    let mut joint_errors = Vec::new();
    for (k, st) in case.steps.iter().enumerate() {
        let cx = command(st);
        let cr = match &case.decimal {
            Some(d) => d.commands[k],
            None => convert::command(cx),
        };
        let (a, b) = (wx.command(cx), wr.command(cr));
        if a != b && out.desync.is_none() {
            out.desync = Some(format!("step {k}: command fixed {a:?}, f64 {b:?}"));
        }
        let (a, b) = match st.action {
            Action::Walk => (Ok(()), Ok(())),
            Action::Start => (wx.start(), wr.start()),
            Action::Stop => (wx.stop(), wr.stop()),
        };
        if a != b && out.desync.is_none() && out.parted.is_none() {
            out.desync = Some(format!("step {k}: fixed {a:?}, f64 {b:?}"));
        }
        for _ in 0..st.ticks {
            let input = wx
                .planning_input()
                .map(|cs| (cs, wx.target(), wx.is_stopping()));
            let tx = wx.tick();
            let tr = wr.tick();
            let (a, b) = (convert::sample(tx.sample), tr.sample);
            // Where the walkability rules of the two engines took different
            // commands, or one stopped and the other waited a cycle (an
            // edge decision, which compare::limit_edge measures), the walks
            // part: nothing after it is compared.
            if let (Some(p), Some(q)) = (&tx.plan, &tr.plan) {
                let took = convert::command(p.command) != q.command || p.kind() != q.kind();
                if took && out.parted.is_none() {
                    out.parted = Some(sx.len());
                }
            }
            let plans_differ = match (&tx.plan, &tr.plan) {
                (Some(p), Some(q)) => {
                    p.cycle != q.cycle
                        || p.limits.intersection(x::Limits::COMMAND)
                            != q.limits.intersection(x::Limits::COMMAND)
                }
                (None, None) => false,
                _ => true,
            };
            let differ = a.phase != b.phase || a.support != b.support || plans_differ;
            if differ && out.desync.is_none() && out.parted.is_none() {
                out.desync = Some(format!(
                    "tick {}: {:?}/{:?} vs {:?}/{:?}",
                    a.tick, a.phase, a.support, b.phase, b.support
                ));
            }
            let pose = pair.fixed.pose(&tx.sample);
            let at = || format!("tick {} of: {desc}", a.tick);
            if let Some(e) = compare::joints(&pose, &pair.reference.pose(&a)) {
                per_cycle.add(Quantity::JointAngle, e, at);
            }
            joint_errors.push(compare::joints(&pose, &pair.reference.pose(&b)));
            sx.push(a);
            sr.push(b);
            if let (Some(p), Some(q)) = (tx.plan, tr.plan) {
                let gap = p.limits.contains(x::Limits::FOOT_GAP)
                    || q.limits.contains(r::Limits::FOOT_GAP);
                out.gap_plans += usize::from(gap);
                let unwalkable = p.limits.contains(x::Limits::UNWALKABLE)
                    || q.limits.contains(r::Limits::UNWALKABLE);
                out.unwalkable_plans += usize::from(unwalkable);
                let parted = out.parted.is_some();
                let cut = (gap && cut_at_gap) || (unwalkable && walkable_only) || parted;
                if cut && out.cut.is_none() {
                    out.cut = Some(sx.len());
                    cut_plans = px.len();
                }
                if let Some(i) = input {
                    inputs.push((i, p));
                }
                px.push(convert::plan(p));
                pr.push(q);
            }
        }
    }
    out.ticks = sx.len();
    out.plans = px.len();
    for k in 0..inputs.len() {
        let ((cs, target, stopping), p) = &inputs[k];
        let next_left = inputs
            .get(k + 1)
            .filter(|n| n.1.cycle == p.cycle.wrapping_add(1))
            .map(|n| n.1.left)
            .unwrap_or(p.left);
        let at = || format!("cycle {} of: {desc}", p.cycle);
        compare::cycle(
            pair,
            cs,
            *target,
            *stopping,
            next_left,
            walkable_only,
            per_cycle,
            &at,
        );
    }
    if out.desync.is_none() {
        let ticks = out.cut.unwrap_or(sx.len());
        let plans = if out.cut.is_some() {
            cut_plans
        } else {
            px.len()
        };
        compare::runs(
            &sx[..ticks],
            &sr[..ticks],
            &px[..plans],
            &pr[..plans],
            free,
            &|k| format!("at {k} of: {desc}"),
        );
        for (k, e) in joint_errors[..ticks].iter().enumerate() {
            if let Some(e) = e {
                free.add(Quantity::JointAngle, *e, || format!("at {k} of: {desc}"));
            }
        }
    }
    Ok(out)
}

/// A fuzz input's steps: (action byte, command, ticks).
pub type FuzzSteps = [(u8, [i16; 3], u8)];

/// Where a `fuzz/differential` case draws its configuration from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Class {
    /// The documented envelope ([`config`]).
    Envelope,
    /// All that validation accepts ([`config_validated`]).
    Validated,
    /// Decimal values across all that validation accepts, walked by the
    /// reference as written ([`config_decimal`]).
    Decimal,
}

/// The case a `fuzz/differential` input describes: a configuration of
/// `class` chosen by `seed`, a start, then up to 16 steps, whose action
/// byte is a stop (0 mod 8), a start (1) or neither, and whose command is
/// in units of 4 LSB (in hundredths for [`Class::Decimal`]): up to 2 m/s
/// and 2 rad/s, beyond every limit of the envelope. `Err` when the two
/// engines' verdicts on the drawn decimal configuration differ.
pub fn fuzz_case(seed: u64, steps: &FuzzSteps, class: Class) -> Result<Case, Error> {
    let mut rng = Rng::new(seed);
    let (config, decimal) = match class {
        Class::Envelope => (config(&mut rng), None),
        Class::Validated => (config_validated(&mut rng), None),
        Class::Decimal => {
            let c = config_decimal(&mut rng)?;
            (convert::config_q(&c), Some(c))
        }
    };
    let mut all = vec![Segment {
        action: Action::Start,
        command: [0, 0, 0],
        ticks: 7,
    }];
    let mut commands = vec![r::Command::ZERO];
    for (a, c, t) in steps.iter().take(16) {
        let (bits, command) = if decimal.is_some() {
            let cr = r::Command::new(
                f64::from(c[0]) / 100.0,
                f64::from(c[1]) / 100.0,
                f64::from(c[2]) / 100.0,
            );
            let cx = convert::command_q(cr).map_err(Error::NotFinite)?;
            ([cx.forward, cx.side, cx.turn].map(I16F16::to_bits), cr)
        } else {
            let bits = c.map(|v| i32::from(v) * 4);
            let [f, s, t] = bits.map(|b| f64::from(b) / 65536.0);
            (bits, r::Command::new(f, s, t))
        };
        all.push(Segment {
            action: match a % 8 {
                0 => Action::Stop,
                1 => Action::Start,
                _ => Action::Walk,
            },
            command: bits,
            ticks: u16::from(*t),
        });
        commands.push(command);
    }
    Ok(Case {
        config,
        steps: all,
        decimal: decimal.map(|config| Decimal { config, commands }),
    })
}

/// A small deterministic generator (SplitMix64) for the report's cases.
#[derive(Clone, Debug)]
pub struct Rng(u64);

impl Rng {
    /// Seeded.
    pub fn new(seed: u64) -> Self {
        Rng(seed)
    }
    /// Next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform in [lo, hi).
    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * ((self.next_u64() >> 11) as f64 / (1u64 << 53) as f64)
    }
    /// Uniform integer in [lo, hi].
    pub fn int(&mut self, lo: u64, hi: u64) -> u64 {
        lo + self.next_u64() % (hi - lo + 1)
    }
}

/// `c` with each speed limit the planner could never reach
/// ([`x::Reason::SpeedNotWalkable`]) lowered to the largest it reaches, a
/// multiple of `grid` LSB, found by halving on the fixed engine's
/// validation; the other values as they were. The walkable speeds of a
/// steady walk from zero up form an interval (the margins are concave in
/// the speed for a given turn), so halving finds its end.
pub fn reachable(mut c: x::Config, grid: i32) -> x::Config {
    for field in [x::Field::MaxForward, x::Field::MaxSide, x::Field::MaxTurn] {
        let refused = |c: &x::Config| {
            c.validate().err() == Some(x::ConfigError::new(field, x::Reason::SpeedNotWalkable))
        };
        if !refused(&c) {
            continue;
        }
        let (mut lo, mut hi) = (0, c.get(field).to_bits() / grid);
        while hi - lo > 1 {
            let mid = (lo + hi) / 2;
            c.set(field, I16F16::from_bits(mid * grid));
            if refused(&c) {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        c.set(field, I16F16::from_bits(lo * grid));
    }
    c
}

/// The Drake body scaled to a COM height, its hips as far apart as the
/// feet: the values of the body fields for a body that stands as the
/// configuration plans (the knee bent 0.78 rad at the nominal stance,
/// the legs upright across). The generators set it after drawing the
/// other values and draw nothing for it, so the seeds of the regressions
/// still name the same configurations.
pub fn body_for(com_height: f64, foot_separation: f64) -> [(x::Field, f64); 5] {
    use x::Field::*;
    let scale = com_height / 0.225;
    [
        (HipWidth, foot_separation),
        (HipDrop, 0.01 * scale),
        (Thigh, 0.1 * scale),
        (Shank, 0.1 * scale),
        (AnkleHeight, 0.03 * scale),
    ]
}

/// `c` with the body of [`body_for`] its COM height and feet.
fn with_body(mut c: x::Config) -> x::Config {
    let (h, d) = (c.com_height.to_num(), c.foot_separation.to_num());
    for (field, value) in body_for(h, d) {
        c.set(field, convert::q(value));
    }
    c
}

/// A random valid configuration across the documented envelope: COM
/// height 0.12-0.6 m, omega factor 0.5-1.0, T 0.3-1.2 s, 4-20 ticks a
/// step, feet 0.05-0.2 m apart, both yaw splits, limits from gentle to
/// the configuration's reach. Retries until both engines accept it.
pub fn config(rng: &mut Rng) -> x::Config {
    loop {
        let q = convert::q;
        let t = rng.range(0.3, 1.2);
        let n = rng.int(4, 20) as f64;
        let d = rng.range(0.05, 0.2);
        let width = rng.range(0.02, d * 0.6);
        use x::Field::*;
        let mut c = x::Config::drake();
        for (field, value) in [
            (ComHeight, rng.range(0.12, 0.6)),
            (Gravity, 9.81),
            (OmegaFactor, rng.range(0.5, 1.0)),
            (CycleTime, t),
            (Tick, t / 2.0 / n),
            (FootSeparation, d),
            (StepHeight, rng.range(0.0, 0.06)),
        ] {
            c.set(field, q(value));
        }
        // Drawn here, where it always was: the seeds of the regressions
        // name the same configurations.
        c.yaw_split = split(rng);
        for (field, value) in [
            (FootLength, rng.range(0.05, 0.2)),
            (FootWidth, width),
            (MinFootGap, rng.range(0.0, (d - width) * 0.8)),
            (MaxForward, rng.range(0.05, 0.6)),
            (MaxSide, rng.range(0.02, 0.2)),
            (MaxTurn, rng.range(0.2, 1.2)),
            (MaxForwardChange, rng.range(0.01, 0.2)),
            (MaxSideChange, rng.range(0.01, 0.1)),
            (MaxTurnChange, rng.range(0.05, 0.6)),
        ] {
            c.set(field, q(value));
        }
        let c = reachable(with_body(c), 1);
        if Pair::new(c).is_ok() {
            return c;
        }
    }
}

/// A random configuration across everything validation accepts
/// (`gait_fixed::Field::range` and the checks between fields): COM height
/// 0.05-2 m and cycle time 0.1-4 s drawn log-uniformly, gravity 1-30
/// m/s^2, omega factor 0.1-1.5, 2-32 ticks a step, feet 0.02-0.5 m apart,
/// both yaw splits, speed and change limits from nothing to the largest
/// accepted, joint speed limits 2-30 rad/s (log-uniform, each joint its
/// own). Retries until both engines accept it.
pub fn config_validated(rng: &mut Rng) -> x::Config {
    let log = |rng: &mut Rng, lo: f64, hi: f64| rng.range(f64::ln(lo), f64::ln(hi)).exp();
    loop {
        let q = convert::q;
        let t = log(rng, 0.1, 4.0);
        let n = rng.int(2, u64::from(x::config::MAX_TICKS_PER_STEP)) as f64;
        let d = rng.range(0.02, 0.5);
        let width = rng.range(0.01, d.min(0.3));
        use x::Field::*;
        let mut c = x::Config::drake();
        for (field, value) in [
            (ComHeight, log(rng, 0.05, 2.0)),
            (Gravity, rng.range(1.0, 30.0)),
            (OmegaFactor, rng.range(0.1, 1.5)),
            (CycleTime, t),
            (Tick, t / 2.0 / n),
            (FootSeparation, d),
            (StepHeight, rng.range(0.0, 0.2)),
        ] {
            c.set(field, q(value));
        }
        // Drawn here, where it always was: the seeds of the regressions
        // name the same configurations.
        c.yaw_split = split(rng);
        for (field, value) in [
            (FootLength, rng.range(0.01, 0.5)),
            (FootWidth, width),
            (MinFootGap, rng.range(0.0, (d - width).min(0.2))),
            (MaxForward, rng.range(0.0, 2.0)),
            (MaxSide, rng.range(0.0, 1.0)),
            (
                MaxTurn,
                rng.range(0.0, (std::f64::consts::FRAC_PI_2 / t).min(4.0)),
            ),
            (MaxForwardChange, rng.range(0.001, 2.0)),
            (MaxSideChange, rng.range(0.001, 1.0)),
            (MaxTurnChange, rng.range(0.001, 4.0)),
            (ZmpMargin, rng.range(0.0, 0.01)),
        ] {
            c.set(field, q(value));
        }
        // Servos from slow to fast, each joint its own: drawn last, so the
        // seeds of the regressions name the same walks but for them.
        for joint in gait_types::Joint::ALL {
            c.set(joint.speed_field(), q(log(rng, 2.0, 30.0)));
        }
        let c = reachable(with_body(c), 1);
        if Pair::new(c).is_ok() {
            return c;
        }
    }
}

/// Either yaw split, at random.
fn split(rng: &mut Rng) -> x::YawSplit {
    x::YawSplit::ALL[rng.int(0, 1) as usize]
}

/// `v` rounded to `places` decimals, as a user would write it.
fn decimals(v: f64, places: i32) -> f64 {
    let scale = 10f64.powi(places);
    (v * scale).round() / scale
}

/// A random configuration written in decimals, across everything
/// validation accepts: lengths in millimetres, speeds and factors in
/// hundredths, the tick a whole number of half milliseconds that divides
/// T/2 (so T is a decimal too), gravity mostly 9.81. Limits are often
/// whole multiples of their change limits (0.3 and 0.05), where a ramp
/// that misses its target by a rounding walks one cycle more. `Err` when
/// the two engines' verdicts on a drawn configuration differ.
pub fn config_decimal(rng: &mut Rng) -> Result<r::Config, Error> {
    let log = |rng: &mut Rng, lo: f64, hi: f64| rng.range(f64::ln(lo), f64::ln(hi)).exp();
    loop {
        let n = rng.int(2, u64::from(x::config::MAX_TICKS_PER_STEP));
        let half_ms = rng.int(2, 400);
        let t = (2 * n * half_ms) as f64 / 2000.0;
        if !(0.1..=4.0).contains(&t) {
            continue;
        }
        let d = decimals(rng.range(0.02, 0.5), 3);
        let width = decimals(rng.range(0.01, d.min(0.3)), 3);
        let gap = if rng.int(0, 3) == 0 {
            decimals(d - width, 3)
        } else {
            decimals(rng.range(0.0, (d - width).clamp(0.0, 0.2)), 3)
        };
        let limit = |rng: &mut Rng, hi: f64| {
            let max = decimals(rng.range(0.0, hi), 2);
            let change = if rng.int(0, 1) == 0 {
                decimals(max / rng.int(1, 12) as f64, 3)
            } else {
                decimals(rng.range(0.001, hi), 3)
            };
            (max, change.max(0.001))
        };
        let (max_forward, max_forward_change) = limit(rng, 2.0);
        let (max_side, max_side_change) = limit(rng, 1.0);
        let (max_turn, max_turn_change) = limit(rng, (std::f64::consts::FRAC_PI_2 / t).min(4.0));
        use r::Field::*;
        let gravity = if rng.int(0, 3) == 0 {
            decimals(rng.range(1.0, 30.0), 2)
        } else {
            9.81
        };
        let mut c = r::Config::drake();
        for (field, value) in [
            (ComHeight, decimals(log(rng, 0.05, 2.0), 3)),
            (Gravity, gravity),
            (OmegaFactor, decimals(rng.range(0.1, 1.5), 2)),
            (CycleTime, t),
            (Tick, half_ms as f64 / 2000.0),
            (FootSeparation, d),
            (StepHeight, decimals(rng.range(0.0, 0.2), 3)),
            (FootLength, decimals(rng.range(0.01, 0.5), 3)),
            (FootWidth, width),
            (MinFootGap, gap),
            (MaxForward, max_forward),
            (MaxSide, max_side),
            (MaxTurn, max_turn),
            (MaxForwardChange, max_forward_change),
            (MaxSideChange, max_side_change),
            (MaxTurnChange, max_turn_change),
        ] {
            c.set(field, value);
        }
        c.yaw_split = split(rng);
        c.zmp_margin = decimals(rng.range(0.0, 0.01), 3);
        for (field, value) in body_for(c.com_height, c.foot_separation) {
            c.set(field, decimals(value, 3));
        }
        // A speed limit the robot cannot reach is halved, in hundredths,
        // until it can: as a user would lower it after the error.
        loop {
            match Pair::decimal(&c) {
                Ok(_) => return Ok(c),
                Err(Error::BothRefused(e))
                    if e.reason == r::Reason::SpeedNotWalkable && c.get(e.field) > 0.0 =>
                {
                    // Halved and floored to hundredths: 0.01 becomes 0.
                    let halved = (c.get(e.field) * 50.0).floor() / 100.0;
                    c.set(e.field, halved);
                }
                Err(Error::BothRefused(_)) => break,
                Err(e) => return Err(e),
            }
        }
    }
}

/// A random case in decimals: [`config_decimal`] and `len` steps of
/// commands in hundredths up to twice the limits, with starts and stops
/// at random ticks, as [`steps`] draws them.
pub fn decimal_case(rng: &mut Rng, len: usize, max_ticks: u16) -> Result<Case, Error> {
    let config = config_decimal(rng)?;
    let mut steps = Vec::with_capacity(len);
    let mut commands = Vec::with_capacity(len);
    for k in 0..len {
        let action = match (k, rng.int(0, 9)) {
            (0, _) | (_, 1) => Action::Start,
            (_, 0) => Action::Stop,
            _ => Action::Walk,
        };
        let mut c = |m: f64| decimals(rng.range(-2.0 * m, 2.0 * m), 2);
        let command = r::Command::new(
            c(config.max_forward),
            c(config.max_side),
            c(config.max_turn),
        );
        let q = convert::command_q(command).map_err(Error::NotFinite)?;
        steps.push(Segment {
            action,
            command: [q.forward, q.side, q.turn].map(I16F16::to_bits),
            ticks: rng.int(1, u64::from(max_ticks)) as u16,
        });
        commands.push(command);
    }
    Ok(Case {
        config: convert::config_q(&config),
        steps,
        decimal: Some(Decimal { config, commands }),
    })
}

/// A random command sequence of `len` steps: commands up to twice the
/// limits, starts and stops at random ticks (mid-start and mid-stop too).
pub fn steps(rng: &mut Rng, config: &x::Config, len: usize, max_ticks: u16) -> Vec<Segment> {
    steps_beyond(rng, config, len, max_ticks, 2.0)
}

/// The random stream the chips time and the property tests walk
/// (`gait_golden::stream`): 24 segments of commands up to `far` times the
/// limits of `config`, from `seed`; on Drake when `seed_config` is `None`,
/// else on [`config_validated`] of that seed.
pub fn stream_case(seed_config: Option<u64>, seed: u32, far: u32) -> Case {
    let config = match seed_config {
        None => x::Config::drake(),
        Some(k) => config_validated(&mut Rng::new(k)),
    };
    let steps = gait_golden::stream::Stream::new(&config, seed, far)
        .take(24)
        .collect();
    Case {
        config,
        steps,
        decimal: None,
    }
}

/// [`steps`] with commands up to `factor` times the limits, each
/// component's sign drawn afresh every step.
pub fn steps_beyond(
    rng: &mut Rng,
    config: &x::Config,
    len: usize,
    max_ticks: u16,
    factor: f64,
) -> Vec<Segment> {
    let f = |v: I16F16| convert::f(v);
    let mut out = vec![Segment {
        action: Action::Start,
        command: [0, 0, 0],
        ticks: rng.int(1, u64::from(max_ticks)) as u16,
    }];
    for _ in 1..len {
        let action = match rng.int(0, 9) {
            0 => Action::Stop,
            1 => Action::Start,
            _ => Action::Walk,
        };
        let c = |rng: &mut Rng, m: f64| convert::q(rng.range(-factor * m, factor * m)).to_bits();
        let command = [
            c(rng, f(config.max_forward)),
            c(rng, f(config.max_side)),
            c(rng, f(config.max_turn)),
        ];
        out.push(Segment {
            action,
            command,
            ticks: rng.int(1, u64::from(max_ticks)) as u16,
        });
    }
    out
}

/// The seed of the drift walk the report and the tests measure.
pub const DRIFT_SEED: u64 = 0;

/// The free-running drift over a long walk: the largest distance between
/// the two engines' COM over `cycles` cycles of the Drake robot walking
/// random commands that change every few cycles (forward up to 0.1 m/s,
/// side 0.01 m/s, turn 0.2 rad/s: mostly inside what its feet and its
/// joints' speeds can walk),
/// compared over the whole walk, the plans in which the foot-gap limit
/// acts included (unlike [`run`]'s cases; the count is the third value),
/// up to the first edge decision of the walkability rules, where the two
/// engines take different commands and the walks part ([`Outcome::parted`]:
/// in 1 of seeds 0-3, at tick 16,580 of seed 1; [`DRIFT_SEED`] has
/// none).
pub fn drift(cycles: u32, seed: u64) -> Result<(f64, Errors, usize), Error> {
    let config = x::Config::drake();
    let mut rng = Rng::new(seed);
    let per = u32::from(
        config
            .validate()
            .map_err(|error| Error::Refused {
                engine: "fixed",
                error,
            })?
            .ticks_per_cycle(),
    );
    let mut steps = vec![Segment {
        action: Action::Start,
        command: [0, 0, 0],
        ticks: per as u16,
    }];
    let mut left = cycles;
    while left > 0 {
        let n = (rng.int(2, 8) as u32).min(left);
        let c = |rng: &mut Rng, m: f64| convert::q(rng.range(-m, m)).to_bits();
        steps.push(Segment {
            action: Action::Walk,
            command: [c(&mut rng, 0.1), c(&mut rng, 0.01), c(&mut rng, 0.2)],
            ticks: (n * per) as u16,
        });
        left -= n;
    }
    let case = Case {
        config,
        steps,
        decimal: None,
    };
    let pair = Pair::new(case.config)?;
    let mut per_cycle = Errors::default();
    let mut free = Errors::default();
    let out = run_pair(&pair, &case, &mut per_cycle, &mut free, false, false)?;
    if let Some(d) = out.desync {
        return Err(Error::Desync(format!("the drift walk: {d}")));
    }
    Ok((free.get(Quantity::ComPosition).max(), free, out.gap_plans))
}

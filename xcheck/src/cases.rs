//! Cross-check cases: a configuration and a command sequence, run on both
//! engines, compared per cycle and free-running ([`crate::compare`]).

use crate::compare::{self, Errors, Pair, Quantity};
use crate::convert;
use fixed::types::I16F16;
use gait_f64 as r;
use gait_fixed as x;

/// What a step does before its ticks.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Action {
    /// Only the command.
    None,
    /// Start (or cancel a stop).
    Start,
    /// Ask for a stop.
    Stop,
}

/// One step of a command sequence.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Step {
    /// The action.
    pub action: Action,
    /// The command, Q16.16 bits of forward, side, turn.
    pub command: [i32; 3],
    /// Ticks to run after it.
    pub ticks: u16,
}

impl Step {
    fn command(&self) -> x::Command {
        let [f, s, t] = self.command.map(I16F16::from_bits);
        x::Command::new(f, s, t)
    }
}

/// A configuration and a command sequence.
#[derive(Clone, Debug)]
pub struct Case {
    /// The fixed configuration (the reference gets the same values).
    pub config: x::Config,
    /// The sequence.
    pub steps: Vec<Step>,
}

impl Case {
    /// A compact description: the configuration's non-default values and
    /// the steps.
    pub fn describe(&self) -> String {
        let c = &self.config;
        let mut s = format!(
            "H={} g={} f={} T={} tick={} D={} split={:?} foot={}x{} gap={} max=({},{},{}) change=({},{},{});",
            c.com_height,
            c.gravity,
            c.omega_factor,
            c.cycle_time,
            c.tick,
            c.foot_separation,
            c.yaw_split,
            c.foot_length,
            c.foot_width,
            c.min_foot_gap,
            c.max_forward,
            c.max_side,
            c.max_turn,
            c.max_forward_change,
            c.max_side_change,
            c.max_turn_change
        );
        for st in &self.steps {
            let [f, sd, t] = st.command.map(I16F16::from_bits);
            let a = match st.action {
                Action::None => "",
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
    /// Plans whose point-mass ZMP left a foot (in either engine): plans
    /// the robot cannot walk. [`Measure::Walkable`] compares none of them.
    pub unwalkable_plans: usize,
    /// The first tick at which the engines disagreed on a discrete fact
    /// (phase, support, whether a plan was made or a request refused).
    pub desync: Option<String>,
    /// The tick from which the free-running comparison was cut off: the
    /// first plan in which the foot-gap limit moved a stance (in either
    /// engine), or with [`Measure::Walkable`] the first the robot cannot
    /// walk. The limit is a clamp: a plan that hits it no longer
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
        Quantity::FootYaw | Quantity::ComYaw => 1.0,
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
) -> Result<Outcome, String> {
    let pair = Pair::new(case.config)?;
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
) -> Result<Outcome, String> {
    let measure = if normalize {
        Measure::Scaled
    } else {
        Measure::Absolute
    };
    run_measured(case, per_cycle, free, measure)
}

/// Runs `case` on both engines, adding per-cycle errors to `per_cycle`
/// and free-running errors to `free`.
pub fn run(case: &Case, per_cycle: &mut Errors, free: &mut Errors) -> Result<Outcome, String> {
    run_scaled(case, per_cycle, free, false)
}

fn run_pair(
    pair: &Pair,
    case: &Case,
    per_cycle: &mut Errors,
    free: &mut Errors,
    cut_at_gap: bool,
    walkable_only: bool,
) -> Result<Outcome, String> {
    let mut wx = x::Walker::new(&pair.fixed);
    let mut wr = r::Walker::new(&pair.reference);
    let mut out = Outcome::default();
    let mut inputs = Vec::new();
    let (mut sx, mut sr, mut px, mut pr) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    let desc = case.describe();
    let mut cut_plans = 0;
    for (k, st) in case.steps.iter().enumerate() {
        let cx = st.command();
        let _ = wx.command(cx);
        let _ = wr.command(convert::command(cx));
        let (a, b) = match st.action {
            Action::None => (true, true),
            Action::Start => (wx.start().is_ok(), wr.start().is_ok()),
            Action::Stop => (wx.stop().is_ok(), wr.stop().is_ok()),
        };
        if a != b && out.desync.is_none() {
            out.desync = Some(format!("step {k}: fixed accepted={a}, f64 accepted={b}"));
        }
        for _ in 0..st.ticks {
            let input = wx
                .planning_input()
                .map(|cs| (cs, wx.target(), wx.is_stopping()));
            let tx = wx.tick();
            let tr = wr.tick();
            let (a, b) = (convert::sample(tx.sample), tr.sample);
            if (a.phase != b.phase
                || a.support != b.support
                || tx.plan.is_some() != tr.plan.is_some())
                && out.desync.is_none()
            {
                out.desync = Some(format!(
                    "tick {}: {:?}/{:?} vs {:?}/{:?}",
                    a.tick, a.phase, a.support, b.phase, b.support
                ));
            }
            sx.push(a);
            sr.push(b);
            if let (Some(p), Some(q)) = (tx.plan, tr.plan) {
                let gap = p.limits.contains(x::Limits::FOOT_GAP)
                    || q.limits.contains(r::Limits::FOOT_GAP);
                out.gap_plans += usize::from(gap);
                let unwalkable =
                    p.limits.contains(x::Limits::ZMP) || q.limits.contains(r::Limits::ZMP);
                out.unwalkable_plans += usize::from(unwalkable);
                let cut = (gap && cut_at_gap) || (unwalkable && walkable_only);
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
    }
    Ok(out)
}

/// A fuzz input's steps: (action byte, command, ticks).
pub type FuzzSteps = [(u8, [i16; 3], u8)];

/// The case a `fuzz/differential` input describes: a configuration from
/// the envelope chosen by `seed` (with `validated`, from all that
/// validation accepts: [`config_validated`]), a start, then up to 16
/// steps, whose action byte is a stop (0 mod 8), a start (1) or neither,
/// and whose command is in units of 4 LSB: up to 2 m/s and 2 rad/s,
/// beyond every limit of the envelope.
pub fn fuzz_case(seed: u64, steps: &FuzzSteps, validated: bool) -> Case {
    let mut rng = Rng::new(seed);
    let config = if validated {
        config_validated(&mut rng)
    } else {
        config(&mut rng)
    };
    let mut all = vec![Step {
        action: Action::Start,
        command: [0, 0, 0],
        ticks: 7,
    }];
    for (a, c, t) in steps.iter().take(16) {
        all.push(Step {
            action: match a % 8 {
                0 => Action::Stop,
                1 => Action::Start,
                _ => Action::None,
            },
            command: c.map(|v| i32::from(v) * 4),
            ticks: u16::from(*t),
        });
    }
    Case { config, steps: all }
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
        let c = x::Config {
            com_height: q(rng.range(0.12, 0.6)),
            gravity: q(9.81),
            omega_factor: q(rng.range(0.5, 1.0)),
            cycle_time: q(t),
            tick: q(t / 2.0 / n),
            foot_separation: q(d),
            step_height: q(rng.range(0.0, 0.06)),
            yaw_split: if rng.int(0, 1) == 0 {
                x::YawSplit::Quarter
            } else {
                x::YawSplit::Half
            },
            foot_length: q(rng.range(0.05, 0.2)),
            foot_width: q(width),
            min_foot_gap: q(rng.range(0.0, (d - width) * 0.8)),
            max_forward: q(rng.range(0.05, 0.6)),
            max_side: q(rng.range(0.02, 0.2)),
            max_turn: q(rng.range(0.2, 1.2)),
            max_forward_change: q(rng.range(0.01, 0.2)),
            max_side_change: q(rng.range(0.01, 0.1)),
            max_turn_change: q(rng.range(0.05, 0.6)),
        };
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
/// accepted. Retries until both engines accept it.
pub fn config_validated(rng: &mut Rng) -> x::Config {
    let log = |rng: &mut Rng, lo: f64, hi: f64| rng.range(f64::ln(lo), f64::ln(hi)).exp();
    loop {
        let q = convert::q;
        let t = log(rng, 0.1, 4.0);
        let n = rng.int(2, u64::from(x::config::MAX_TICKS_PER_STEP)) as f64;
        let d = rng.range(0.02, 0.5);
        let width = rng.range(0.01, d.min(0.3));
        let c = x::Config {
            com_height: q(log(rng, 0.05, 2.0)),
            gravity: q(rng.range(1.0, 30.0)),
            omega_factor: q(rng.range(0.1, 1.5)),
            cycle_time: q(t),
            tick: q(t / 2.0 / n),
            foot_separation: q(d),
            step_height: q(rng.range(0.0, 0.2)),
            yaw_split: if rng.int(0, 1) == 0 {
                x::YawSplit::Quarter
            } else {
                x::YawSplit::Half
            },
            foot_length: q(rng.range(0.01, 0.5)),
            foot_width: q(width),
            min_foot_gap: q(rng.range(0.0, (d - width).min(0.2))),
            max_forward: q(rng.range(0.0, 2.0)),
            max_side: q(rng.range(0.0, 1.0)),
            max_turn: q(rng.range(0.0, (std::f64::consts::FRAC_PI_2 / t).min(4.0))),
            max_forward_change: q(rng.range(0.001, 2.0)),
            max_side_change: q(rng.range(0.001, 1.0)),
            max_turn_change: q(rng.range(0.001, 4.0)),
        };
        if Pair::new(c).is_ok() {
            return c;
        }
    }
}

/// A random command sequence of `len` steps: commands up to twice the
/// limits, starts and stops at random ticks (mid-start and mid-stop too).
pub fn steps(rng: &mut Rng, config: &x::Config, len: usize, max_ticks: u16) -> Vec<Step> {
    let f = |v: I16F16| convert::f(v);
    let mut out = vec![Step {
        action: Action::Start,
        command: [0, 0, 0],
        ticks: rng.int(1, u64::from(max_ticks)) as u16,
    }];
    for _ in 1..len {
        let action = match rng.int(0, 9) {
            0 => Action::Stop,
            1 => Action::Start,
            _ => Action::None,
        };
        let c = |rng: &mut Rng, m: f64| convert::q(rng.range(-2.0 * m, 2.0 * m)).to_bits();
        let command = [
            c(rng, f(config.max_forward)),
            c(rng, f(config.max_side)),
            c(rng, f(config.max_turn)),
        ];
        out.push(Step {
            action,
            command,
            ticks: rng.int(1, u64::from(max_ticks)) as u16,
        });
    }
    out
}

/// The free-running drift over a long walk: the largest distance between
/// the two engines' COM over `cycles` cycles of the Drake robot walking
/// random commands that change every few cycles (forward up to 0.25 m/s,
/// side 0.02 m/s, turn 0.3 rad/s), compared over the whole walk, the
/// plans in which the foot-gap limit acts included (unlike [`run`]'s
/// cases): it acts now and then in such a walk (returned as the third
/// value), and the drift says what that does to a long walk.
pub fn drift(cycles: u32, seed: u64) -> Result<(f64, Errors, usize), String> {
    let config = x::Config::drake();
    let mut rng = Rng::new(seed);
    let per = u32::from(
        config
            .validate()
            .map_err(|e| e.to_string())?
            .ticks_per_cycle(),
    );
    let mut steps = vec![Step {
        action: Action::Start,
        command: [0, 0, 0],
        ticks: per as u16,
    }];
    let mut left = cycles;
    while left > 0 {
        let n = (rng.int(2, 8) as u32).min(left);
        let c = |rng: &mut Rng, m: f64| convert::q(rng.range(-m, m)).to_bits();
        steps.push(Step {
            action: Action::None,
            command: [c(&mut rng, 0.25), c(&mut rng, 0.02), c(&mut rng, 0.3)],
            ticks: (n * per) as u16,
        });
        left -= n;
    }
    let case = Case { config, steps };
    let pair = Pair::new(case.config)?;
    let mut per_cycle = Errors::default();
    let mut free = Errors::default();
    let out = run_pair(&pair, &case, &mut per_cycle, &mut free, false, false)?;
    if let Some(d) = out.desync {
        return Err(format!("drift walk desynchronised: {d}"));
    }
    Ok((free.get(Quantity::ComPosition).max(), free, out.gap_plans))
}

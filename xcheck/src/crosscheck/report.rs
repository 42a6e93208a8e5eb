//! `cargo xcheck report`: the error figures of the Q16.16 engine against
//! the f64 reference, gated by `budget.toml`, as `target/xcheck/report.md`
//! (a table for a CI job summary) and `target/xcheck/report.json`.
//!
//! Cases: `GAIT_REPORT_CASES` per class (default 300), from fixed seeds,
//! so a run is reproducible; the drift walk is 1,000 cycles.

use crate::crosscheck::budget::{self, Budget, Maxima};
use crate::crosscheck::cases::{self, Case, Measure, Rng};
use crate::crosscheck::compare::{Errors, Quantity, LSB};
use crate::crosscheck::Error;
use indicatif::{ProgressBar, ProgressStyle};
use serde_json::{json, Map, Value};
use std::fmt::Write as _;
use std::path::Path;

/// The figures of one class of cases.
#[derive(Debug, Default)]
pub struct ClassFigures {
    /// Per-cycle errors.
    pub per_cycle: Errors,
    /// Free-running errors.
    pub free_running: Errors,
    /// Cases run.
    pub cases: usize,
    /// Cases whose free-running comparison was cut.
    pub cut: usize,
    /// Plans made, and those of them the robot cannot walk (the ZMP off a
    /// foot in either engine).
    pub plans: (usize, usize),
    /// Disagreements on discrete facts (must be none).
    pub desyncs: Vec<String>,
}

/// The classes of cases.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Class {
    /// The Drake configuration, every plan, in LSB.
    Drake,
    /// Random configurations across the documented envelope
    /// ([`cases::config`]), every plan, per unit of amplification.
    Envelope,
    /// Random configurations across all that validation accepts, every
    /// other case written in decimals and walked by the reference as
    /// written ([`cases::config_validated`], [`cases::decimal_case`]), the
    /// walkable plans, per unit of amplification
    /// ([`cases::Measure::Walkable`]).
    Validated,
}

/// Runs `n` cases of one class.
pub fn class(n: usize, seed: u64, which: Class, bar: &ProgressBar) -> Result<ClassFigures, Error> {
    let mut f = ClassFigures::default();
    for i in 0..n {
        let mut rng = Rng::new(seed + i as u64);
        let (config, measure) = match which {
            Class::Drake => (gait_fixed::Config::drake(), Measure::Absolute),
            Class::Envelope => (cases::config(&mut rng), Measure::Scaled),
            Class::Validated => (cases::config_validated(&mut rng), Measure::Walkable),
        };
        let case = if which == Class::Validated && i % 2 == 1 {
            cases::decimal_case(&mut rng, 12, 120)?
        } else {
            let steps = cases::steps(&mut rng, &config, 12, 120);
            Case {
                config,
                steps,
                decimal: None,
            }
        };
        let out = cases::run_measured(&case, &mut f.per_cycle, &mut f.free_running, measure)?;
        f.plans.0 += out.plans;
        f.plans.1 += out.unwalkable_plans;
        if let Some(d) = out.desync {
            f.desyncs.push(format!("{d} in {}", case.describe()));
        }
        f.cut += usize::from(out.cut.is_some());
        f.cases += 1;
        bar.inc(1);
    }
    Ok(f)
}

/// The report: every figure, and whether each is within budget.
pub struct Report {
    /// Drake cases.
    pub drake: ClassFigures,
    /// Envelope cases.
    pub envelope: ClassFigures,
    /// Cases across every validated configuration.
    pub validated: ClassFigures,
    /// Drift (m), its cycles and the plans among them in which the
    /// foot-gap limit acted.
    pub drift: (f64, u32, usize),
    /// The budget it was held to.
    pub budget: Budget,
}

fn check(errors: &Errors, maxima: &Maxima) -> Vec<(Quantity, bool)> {
    Quantity::ALL
        .iter()
        .map(|&q| (q, budget::within(errors, maxima, q)))
        .collect()
}

impl Report {
    /// Runs it.
    pub fn run(cases_per_class: usize) -> Result<Report, Error> {
        let budget = Budget::load()?;
        let bar = ProgressBar::new(3 * cases_per_class as u64 + 1);
        // A constant template: it parses, or the bar keeps its default look.
        if let Ok(style) =
            ProgressStyle::with_template("{msg:>10} [{bar:40}] {pos}/{len} {elapsed}")
        {
            bar.set_style(style.progress_chars("=> "));
        }
        bar.set_message("drake");
        let drake = class(cases_per_class, 1_000, Class::Drake, &bar)?;
        bar.set_message("envelope");
        let envelope = class(cases_per_class, 2_000_000, Class::Envelope, &bar)?;
        bar.set_message("validated");
        let validated = class(cases_per_class, 3_000_000, Class::Validated, &bar)?;
        bar.set_message("drift");
        let cycles = budget.drift.cycles;
        let (drift, _, gaps) = cases::drift(cycles, cases::DRIFT_SEED)?;
        bar.inc(1);
        bar.finish_and_clear();
        Ok(Report {
            drake,
            envelope,
            validated,
            drift: (drift, cycles, gaps),
            budget,
        })
    }

    /// Every figure within budget, and no desynchronisation.
    pub fn passes(&self) -> bool {
        let b = &self.budget;
        let all = [
            check(&self.drake.per_cycle, &b.drake.per_cycle),
            check(&self.drake.free_running, &b.drake.free_running),
            check(&self.envelope.per_cycle, &b.envelope.per_cycle),
            check(&self.envelope.free_running, &b.envelope.free_running),
            check(&self.validated.per_cycle, &b.validated.per_cycle),
            check(&self.validated.free_running, &b.validated.free_running),
        ];
        all.iter().flatten().all(|(_, ok)| *ok)
            && self.drake.desyncs.is_empty()
            && self.envelope.desyncs.is_empty()
            && self.validated.desyncs.is_empty()
            && self.drift.0 <= b.drift.max_m
    }

    fn rows(&self) -> Vec<(&'static str, &'static str, &Errors, &Maxima)> {
        let b = &self.budget;
        vec![
            (
                "drake",
                "per cycle",
                &self.drake.per_cycle,
                &b.drake.per_cycle,
            ),
            (
                "drake",
                "free-running",
                &self.drake.free_running,
                &b.drake.free_running,
            ),
            (
                "envelope",
                "per cycle",
                &self.envelope.per_cycle,
                &b.envelope.per_cycle,
            ),
            (
                "envelope",
                "free-running",
                &self.envelope.free_running,
                &b.envelope.free_running,
            ),
            (
                "validated",
                "per cycle",
                &self.validated.per_cycle,
                &b.validated.per_cycle,
            ),
            (
                "validated",
                "free-running",
                &self.validated.free_running,
                &b.validated.free_running,
            ),
        ]
    }

    /// The Markdown table.
    pub fn markdown(&self) -> String {
        let mut s = String::new();
        let _ = writeln!(s, "# gait-fixed against gait-f64\n");
        let _ = writeln!(
            s,
            "{} cases per class ({}, {} and {} free-running comparisons cut at the first foot-gap plan or edge decision); 1 LSB = 2^-16 (15.3 µm, µrad, µm/s). The envelope's and validated figures are divided by each configuration's amplification g, the larger of e^(wT/2)^2 and the foot solve's conditioning (w g for velocities; see `amplification` in xcheck/src/crosscheck/cases.rs): they are LSB per unit of g. The validated class draws configurations across everything validation accepts and compares only the plans both engines find a walkable way for (free-running cut at the first that is not): {} of its {} plans were, the rest not. Where the two engines' walkability rules take different commands (an edge decision, measured as limit_edge) their walks part and are compared no further.\n",
            self.drake.cases,
            self.drake.cut,
            self.envelope.cut,
            self.validated.cut,
            self.validated.plans.0 - self.validated.plans.1,
            self.validated.plans.0
        );
        let _ = writeln!(s, "| class | kind | quantity | max | max LSB | p99 LSB | mean LSB | budget LSB | result | worst case |");
        let _ = writeln!(
            s,
            "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"
        );
        for (class, kind, e, limits) in self.rows() {
            for q in Quantity::ALL {
                let st = e.get(q);
                let ok = budget::within(e, limits, q);
                let worst: String = st.worst.chars().take(160).collect();
                let _ = writeln!(
                    s,
                    "| {class} | {kind} | {} | {:.3e} {} | {:.2} | {:.2} | {:.3} | {} | {} | `{}` |",
                    q.key(),
                    st.max(),
                    q.unit(),
                    st.max() / LSB,
                    st.p99() / LSB,
                    st.mean() / LSB,
                    limits.get(q.key()).copied().unwrap_or(0.0),
                    if ok { "pass" } else { "FAIL" },
                    worst
                );
            }
        }
        let (d, c, gaps) = self.drift;
        let ok = d <= self.budget.drift.max_m;
        let _ = writeln!(
            s,
            "\nDrift: the Drake robot's COM in the two engines differs by at most {:.4} mm over {c} cycles, {gaps} of them foot-gap plans (budget {:.3} mm): {}.",
            d * 1000.0,
            self.budget.drift.max_m * 1000.0,
            if ok { "pass" } else { "FAIL" }
        );
        for d in self
            .drake
            .desyncs
            .iter()
            .chain(&self.envelope.desyncs)
            .chain(&self.validated.desyncs)
        {
            let _ = writeln!(s, "\nDESYNC: {d}");
        }
        s
    }

    /// The JSON document: `errors.*` are the Drake per-cycle figures (the
    /// product's configuration), `classes.*` all four sets.
    pub fn json(&self) -> Value {
        let stat = |e: &Errors| {
            let mut m = Map::new();
            for q in Quantity::ALL {
                let st = e.get(q);
                let u = q.unit();
                let mut o = Map::new();
                o.insert(format!("max_{u}"), json!(st.max()));
                o.insert(format!("p99_{u}"), json!(st.p99()));
                o.insert(format!("mean_{u}"), json!(st.mean()));
                o.insert("max_lsb".into(), json!(st.max() / LSB));
                o.insert("count".into(), json!(st.count()));
                o.insert("worst".into(), json!(st.worst));
                m.insert(q.key().into(), Value::Object(o));
            }
            Value::Object(m)
        };
        json!({
            "cases": self.drake.cases + self.envelope.cases + self.validated.cases,
            "errors": stat(&self.drake.per_cycle),
            "classes": {
                "drake": { "per_cycle": stat(&self.drake.per_cycle), "free_running": stat(&self.drake.free_running), "cases": self.drake.cases },
                "envelope": { "per_cycle": stat(&self.envelope.per_cycle), "free_running": stat(&self.envelope.free_running), "cases": self.envelope.cases },
                "validated": { "per_cycle": stat(&self.validated.per_cycle), "free_running": stat(&self.validated.free_running), "cases": self.validated.cases, "plans": self.validated.plans.0, "unwalkable_plans": self.validated.plans.1 },
            },
            "drift": { "cycles": self.drift.1, "gap_plans": self.drift.2, "max_m": self.drift.0, "budget_m": self.budget.drift.max_m },
            "pass": self.passes(),
        })
    }
}

/// The cases per class: `GAIT_REPORT_CASES`, default 300.
pub fn cases_from_env() -> usize {
    std::env::var("GAIT_REPORT_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(300)
}

/// `plan_bound` of a chip's section in report.json.
fn plan_bound_json(b: &crate::ci::bound::PlanBound) -> Value {
    json!({
        "per_product": b.per_product,
        "max_products": b.max_products,
        "bound": b.bound,
        "golden_max": b.golden_max,
        "stream_max": b.stream_max,
        "stream_per_product": b.stream_per_product,
        "stream_products": b.stream_products,
        "holds": b.holds(),
    })
}

/// The Markdown line of a chip's bound per plan.
fn plan_bound_markdown(chip: &str, unit: &str, b: &crate::ci::bound::PlanBound) -> String {
    format!(
        "\nThe bound on one plan for every input on the {chip} (`xcheck::ci::bound`): the most {unit} a golden plan spent per counted product, {:.1}, times the {} products of budget.toml's `[cost.plan]`: {} {unit}. Slowest golden plan {}, slowest stream plan {} ({:.1} per product at most, {} products at most): {}.\n",
        b.per_product,
        b.max_products,
        b.bound,
        b.golden_max,
        b.stream_max,
        b.stream_per_product,
        b.stream_products,
        if b.holds() { "within the bound" } else { "FAIL: over the bound, or the spans do not line up with the host's counts" }
    )
}

fn spread(s: &crate::ci::targets::Spread) -> Value {
    json!({ "min": s.min, "median": s.median, "max": s.max })
}

/// `targets.*` of report.json and its table.
fn targets_section(all: &[crate::ci::targets::Outcome]) -> (Value, String) {
    let mut m = Map::new();
    let mut md = String::from("\n## On the chips\n\nCortex-M in QEMU (`-icount shift=7`, SysTick calibrated against a loop of known length, so the counts are instructions, not cycles); flash and RAM (here and for AVR) are those of a firmware that only walks, as a robot's would (`embed`: command, start, a tick per period, the body's pose, the twelve servo positions out), minus a baseline with the same I/O and no engine (`size`). With `-icount shift=0` (1 ns per instruction) QEMU's SysTick on the micro:bit counts 64 ticks over the 4,000-instruction calibration loop, one per 62.5 instructions, too coarse for a tick; so the runs use shift=7 (8,191 ticks for the same loop) and the calibration turns ticks back into instructions.\n\nA plan is `plan_cycle` alone; a tick is a `Walker::tick` that does not plan; a planning tick is a whole `Walker::tick` that plans (planning input, plan, sample, step on: the longest call a robot's control loop makes); a pose is `Gait::pose` of a tick's sample (both legs' inverse kinematics and the servo positions), which a firmware calls after each tick.\n\n| target | bit-exact | vectors | plan instructions min / median / max | tick instructions min / median / max | planning tick instructions min / median / max | pose instructions min / median / max | engine flash B | engine static RAM B | walker B | gait B | golden stack B |\n| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n");
    for o in all {
        let (f32_plan, f32_tick) = o.f32.ratio(o);
        m.insert(
            o.key.into(),
            json!({
                "bit_exact": o.bit_exact,
                "vectors": o.vectors,
                "plan_instructions": spread(&o.plan_instructions),
                "tick_instructions": spread(&o.tick_instructions),
                "planning_tick_instructions": spread(&o.planning_tick_instructions),
                "pose_instructions": spread(&o.pose_instructions),
                "spread_tick_instructions": spread(&o.spread_tick_instructions),
                "spread_matches": o.spread_matches,
                "spread_walker_bytes": o.spread_walker_bytes,
                "flash_bytes": o.flash_bytes,
                "ram_bytes": o.ram_bytes,
                "walker_bytes": o.walker_bytes,
                "gait_bytes": o.gait_bytes,
                "stack_bytes": o.stack_bytes,
                "float_symbols": o.float_symbols,
                "stream": stream_json(&o.streams),
                "plan_bound": plan_bound_json(&o.plan_bound),
                "f32_matches_host": o.f32.matches_host,
                "f32_plan_instructions": spread(&o.f32.plan_instructions),
                "f32_tick_instructions": spread(&o.f32.tick_instructions),
                "f32_ratio": { "plan": f32_plan, "tick": f32_tick },
                "validate_flash_bytes": o.validate.flash_bytes,
                "validate_stack_bytes": o.validate.run.1,
                "validate_instructions": json!({ "min": o.validate.run.0, "median": o.validate.run.0, "max": o.validate.run.0 }),
            }),
        );
        let (p, t, pt) = (
            &o.plan_instructions,
            &o.tick_instructions,
            &o.planning_tick_instructions,
        );
        let _ = writeln!(
            md,
            "| {} | {} | {} | {} / {} / {} | {} / {} / {} | {} / {} / {} | {} / {} / {} | {} | {} | {} | {} | {} |",
            o.key,
            o.bit_exact,
            o.vectors,
            p.min,
            p.median,
            p.max,
            t.min,
            t.median,
            t.max,
            pt.min,
            pt.median,
            pt.max,
            o.pose_instructions.min,
            o.pose_instructions.median,
            o.pose_instructions.max,
            o.flash_bytes,
            o.ram_bytes,
            o.walker_bytes,
            o.gait_bytes,
            o.stack_bytes
        );
    }
    md.push_str("\nThe same golden scenarios walked by a `SpreadWalker` given the same calls (each plan made a few margins a tick over the ticks before its swing needs it; its samples checked against the walker's on the chip, golden and stream):\n\n| target | samples the walker's | spread tick instructions min / median / max | spread walker B |\n| --- | --- | --- | --- |\n");
    for o in all {
        let s = &o.spread_tick_instructions;
        let _ = writeln!(
            md,
            "| {} | {} | {} / {} / {} | {} |",
            o.key, o.spread_matches, s.min, s.median, s.max, o.spread_walker_bytes
        );
    }
    md.push_str("\nThe reference built in f32 (`gait-f32`: C's `float`, soft-float on the M0 and M3, on the M4F's FPU) on the same golden scenarios, its output checked against the host's bit for bit; the ratio is its worst case over gait-fixed's:\n\n| target | f32 output checked | f32 plan instructions min / median / max | f32 tick instructions min / median / max | f32 / fixed plan | f32 / fixed tick |\n| --- | --- | --- | --- | --- | --- |\n");
    for o in all {
        let (p, t) = (&o.f32.plan_instructions, &o.f32.tick_instructions);
        let (rp, rt) = o.f32.ratio(o);
        let _ = writeln!(
            md,
            "| {} | {} | {} / {} / {} | {} / {} / {} | {rp:.1}x | {rt:.1}x |",
            o.key, o.f32.matches_host, p.min, p.median, p.max, t.min, t.median, t.max
        );
    }
    md.push_str("\n`Config::validate` linked and run on the chip (the `validate` firmware: Drake hidden from the compiler, validated once; flash minus the baseline):\n\n| target | validation flash B | instructions | stack B |\n| --- | --- | --- | --- |\n");
    for o in all {
        let (n, stack) = o.validate.run;
        let _ = writeln!(
            md,
            "| {} | {} | {n} | {stack} |",
            o.key, o.validate.flash_bytes
        );
    }
    for o in all {
        md.push_str(&stream_markdown(o.key, "instructions", &o.streams));
        md.push_str(&plan_bound_markdown(o.key, "instructions", &o.plan_bound));
    }
    (Value::Object(m), md)
}

/// `targets.avr` of report.json and its table.
fn percentiles(p: &crate::ci::avr::Percentiles) -> Value {
    json!({ "min": p.spread.min, "median": p.spread.median, "p99": p.p99, "max": p.spread.max, "count": p.count })
}

/// The random streams' figures, by configuration and over all.
fn stream_json(runs: &[crate::ci::avr::StreamRun]) -> Value {
    let mut m = Map::new();
    for r in runs {
        m.insert(
            r.name.into(),
            json!({
                "stream_plan_cycles": percentiles(&r.plan_cycles),
                "stream_tick_cycles": percentiles(&r.tick_cycles),
                "stream_planning_tick_cycles": percentiles(&r.planning_tick_cycles),
                "worst_plan": r.worst_plan,
                "worst_tick": r.worst_tick,
            }),
        );
        if r.spread_tick_cycles.count > 0 {
            if let Some(Value::Object(o)) = m.get_mut(r.name) {
                o.insert(
                    "stream_spread_tick_cycles".into(),
                    percentiles(&r.spread_tick_cycles),
                );
            }
        }
    }
    Value::Object(m)
}

/// The Markdown table of the random streams.
fn stream_markdown(chip: &str, unit: &str, runs: &[crate::ci::avr::StreamRun]) -> String {
    let mut md = format!(
        "\nThe random command stream (`gait_golden::stream`, commands up to ten times the limits, random starts and stops) on the {chip}, per configuration of `gait_golden::stream::CONFIGS` ({unit}; a spread tick is a `SpreadWalker::tick` given the same calls, its plans made over the ticks before they are needed; on AVR its own firmware runs it, above):\n\n| configuration | plans | plan min / median / p99 / max | ticks | tick min / median / p99 / max | planning tick max | spread tick median / p99 / max | slowest plan | slowest tick |\n| --- | --- | --- | --- | --- | --- | --- | --- | --- |\n"
    );
    for r in runs {
        let (p, t, sp) = (&r.plan_cycles, &r.tick_cycles, &r.spread_tick_cycles);
        let spread = match sp.count {
            0 => "not run".to_string(),
            _ => format!("{} / {} / {}", sp.spread.median, sp.p99, sp.spread.max),
        };
        let _ = writeln!(
            md,
            "| {} | {} | {} / {} / {} / {} | {} | {} / {} / {} / {} | {} | {spread} | {} | {} |",
            r.name,
            p.count,
            p.spread.min,
            p.spread.median,
            p.p99,
            p.spread.max,
            t.count,
            t.spread.min,
            t.spread.median,
            t.p99,
            t.spread.max,
            r.planning_tick_cycles.spread.max,
            r.worst_plan,
            r.worst_tick
        );
    }
    md
}

/// The ATmega328P's figures: what the engine needs of it, linked with
/// room to spare ([`crate::ci::avr::UnoFit`]).
fn uno_section(u: &crate::ci::avr::UnoFit) -> (Value, String) {
    use crate::ci::avr::{UNO_CHIP, UNO_FLASH, UNO_RAM};
    let v = json!({
        "fits": u.fits(),
        "flash_bytes": u.flash_bytes,
        "ram_bytes": u.ram_bytes,
        "firmware_flash_bytes": u.firmware_flash_bytes,
        "firmware_ram_bytes": u.firmware_ram_bytes,
        "validate_flash_bytes": u.validate_flash_bytes,
        "flash_available": UNO_FLASH,
        "ram_available": UNO_RAM,
        "code_by_module": u.modules.iter().map(|(m, b)| (m.clone(), json!(b))).collect::<serde_json::Map<String, Value>>(),
    });
    let mut md = format!(
        "\nThe {UNO_CHIP} (Arduino Uno, Nano): the `embed` firmware linked for it with its flash and SRAM regions widened, so that it links whatever its size: engine flash {} B and static RAM {} B; the whole firmware {} B of the {UNO_FLASH} B a sketch may fill and {} B of statics in its {UNO_RAM} B of SRAM: {}. `Config::validate` linked for run time (the `validate` firmware, the same way): {} B of flash.\n",
        u.flash_bytes,
        u.ram_bytes,
        u.firmware_flash_bytes,
        u.firmware_ram_bytes,
        if u.fits() {
            "it fits (before any stack)"
        } else {
            "it does not fit, and is not run"
        },
        u.validate_flash_bytes
    );
    let group = |names: &[&str]| -> i64 {
        u.modules
            .iter()
            .filter(|(m, _)| names.contains(&m.as_str()))
            .map(|(_, b)| b)
            .sum()
    };
    let (rules, ik) = (
        group(&["walkability", "joint_speed", "reach"]),
        group(&["body", "leg", "arc"]),
    );
    let all: i64 = u.modules.iter().map(|(_, b)| b).sum();
    let _ = writeln!(
        md,
        "\nIts engine code by module: the walkability rules (walkability, joint_speed, reach) {rules} B, the body's inverse kinematics (body, leg, arc) {ik} B, the rest (planning, stepping, trigonometry) {} B:\n\n| module | bytes |\n| --- | --- |",
        all - rules - ik
    );
    for (m, b) in &u.modules {
        let _ = writeln!(md, "| {m} | {b} |");
    }
    (v, md)
}

fn avr_section(o: &crate::ci::avr::Outcome) -> (Value, String) {
    let p = &o.peer;
    let (plan_ratio, tick_ratio) = p.ratio();
    let v = json!({
        "chip": crate::ci::avr::CHIP,
        "bit_exact": o.bit_exact,
        "vectors": o.vectors,
        "plan_cycles": spread(&o.plan_cycles),
        "tick_cycles": spread(&o.tick_cycles),
        "planning_tick_cycles": spread(&o.planning_tick_cycles),
        "stack_bytes": o.stack_bytes,
        "pose_cycles": spread(&o.pose_cycles),
        "mul_cycles": o.mul_cycles,
        "before_after": {
            "fixed_wrapping_mul_cycles": o.blocks.fixed_mul,
            "fixed_saturating_mul_cycles": o.blocks.fixed_saturating_mul,
            "engine_mul_cycles": o.mul_cycles,
            "cordic_sin_cos_cycles": o.blocks.cordic_sin_cos,
            "engine_sin_cos_cycles": o.blocks.sin_cos,
        },
        "worst_plan": o.worst_plan,
        "worst_tick": o.worst_tick,
        "flash_bytes": o.flash_bytes,
        "ram_bytes": o.ram_bytes,
        "walker_bytes": o.walker_bytes,
        "gait_bytes": o.gait_bytes,
        "stack_argument_functions": o.stack_args,
        "f64_chip": crate::ci::avr::PEER_CHIP,
        "f64_plan_cycles": spread(&p.f64_plan_cycles),
        "f64_tick_cycles": spread(&p.f64_tick_cycles),
        "f64_ratio": { "plan": plan_ratio, "tick": tick_ratio },
        "f64_matches_host": p.f64_matches_host,
        "f64_does_not_fit": p.f64_does_not_fit,
        "f64_walker_bytes": p.f64_walker_bytes,
        "fixed_on_f64_chip": {
            "does_not_fit": p.fixed_does_not_fit,
            "bit_exact": p.fixed_bit_exact,
            "plan_cycles": spread(&p.fixed_plan_cycles),
            "tick_cycles": spread(&p.fixed_tick_cycles),
        },
        "stream": stream_json(&o.streams),
        "plan_bound": plan_bound_json(&o.plan_bound),
        "spread_matches": o.spread.matches,
        "spread_plans": o.spread.plans,
        "spread_tick_cycles": spread(&o.spread.tick_cycles),
        "spread_walker_bytes": o.spread.walker_bytes,
        "spread_stack_bytes": o.spread.stack_bytes,
    });
    let row = |chip: &str,
               engine: &str,
               exact: bool,
               a: &crate::ci::targets::Spread,
               b: &crate::ci::targets::Spread| {
        format!(
            "| {chip} | {engine} | {exact} | {} / {} / {} | {} / {} / {} |\n",
            a.min, a.median, a.max, b.min, b.median, b.max
        )
    };
    let mut md = format!(
        "\nAVR in simavr: exact cycles from the simulator's cycle counter (GPIOR0 markers around each plan and each tick that does not plan, minus an empty span). gait-fixed runs the golden vectors on the {chip}; the f64 reference (soft-float, libm) cannot run correctly there (LLVM reads stack arguments one byte off on a 3-byte-PC chip, see docs/AVR-TOOLCHAIN.md), so both engines are also timed on the {peer}, the same core with a 2-byte PC, for the ratio.\n\n| chip | engine | output checked | plan cycles min / median / max | tick cycles min / median / max |\n| --- | --- | --- | --- | --- |\n",
        chip = crate::ci::avr::CHIP,
        peer = crate::ci::avr::PEER_CHIP
    );
    md.push_str(&row(
        crate::ci::avr::CHIP,
        "gait-fixed",
        o.bit_exact,
        &o.plan_cycles,
        &o.tick_cycles,
    ));
    match &p.fixed_does_not_fit {
        None => md.push_str(&row(
            crate::ci::avr::PEER_CHIP,
            "gait-fixed",
            p.fixed_bit_exact,
            &p.fixed_plan_cycles,
            &p.fixed_tick_cycles,
        )),
        Some(why) => {
            let _ = writeln!(
                md,
                "| {} | gait-fixed | does not fit: {why} | | |",
                crate::ci::avr::PEER_CHIP
            );
        }
    }
    match &p.f64_does_not_fit {
        None => md.push_str(&row(
            crate::ci::avr::PEER_CHIP,
            "gait-f64",
            p.f64_matches_host,
            &p.f64_plan_cycles,
            &p.f64_tick_cycles,
        )),
        Some(why) => {
            let _ = writeln!(
                md,
                "| {} | gait-f64 | does not fit: {why} | | |",
                crate::ci::avr::PEER_CHIP
            );
        }
    }
    let _ = write!(
        md,
        "\nA whole tick that plans (`Walker::tick`: planning input, plan, sample, step on) on the {}: {} / {} / {} cycles (min / median / max). The body's pose (`Gait::pose`: both legs' inverse kinematics and the twelve servo positions): {} / {} / {} cycles. The golden firmware's stack at its deepest: {} B.\n\nf64 / fixed, worst case: plan {plan_ratio:.1}x, tick {tick_ratio:.1}x. Q16.16 multiply (`math::mul`, in a loop of {}): {:.0} cycles. Slowest plan: {}. Slowest tick: {}. Engine flash {} B, static RAM {} B (the {} B gait, a static, is copied to RAM at start), walker {} B (f64 walker {} B). Functions reading stack arguments: {}.\n",
        crate::ci::avr::CHIP,
        o.planning_tick_cycles.min,
        o.planning_tick_cycles.median,
        o.planning_tick_cycles.max,
        o.pose_cycles.min,
        o.pose_cycles.median,
        o.pose_cycles.max,
        o.stack_bytes,
        crate::ci::avr::PRODUCTS,
        o.mul_cycles,
        o.worst_plan,
        o.worst_tick,
        o.flash_bytes,
        o.ram_bytes,
        o.gait_bytes,
        o.walker_bytes,
        p.f64_walker_bytes,
        if o.stack_args.is_empty() { "none".to_string() } else { o.stack_args.join(", ") }
    );
    let b = &o.blocks;
    let _ = write!(
        md,
        "\nBefore and after, the building blocks in the same loops on the {} (cycles per call): a Q16.16 multiply with the `fixed` crate {:.0} (`wrapping_mul`) or {:.0} (`saturating_mul`), the engine's `math::mul` {:.0}; a sine and cosine with `cordic::sin_cos` {:.0}, the engine's `Angle::sin_cos` {:.0} (over {} angles in [-1, 1) rad).\n",
        crate::ci::avr::CHIP,
        b.fixed_mul,
        b.fixed_saturating_mul,
        o.mul_cycles,
        b.cordic_sin_cos,
        b.sin_cos,
        crate::ci::avr::SINES,
    );
    let sp = &o.spread;
    let _ = write!(
        md,
        "\nA `SpreadWalker` on the {} (the `spread` firmware: the first {} segments of the Drake stream, {} plans, its lines checked against the host walker's: {}): {} / {} / {} cycles a tick (min / median / max, every tick), {} B of walker, a {} B stack at its deepest.\n",
        crate::ci::avr::CHIP,
        gait_golden::stream::SPREAD_SEGMENTS,
        sp.plans,
        sp.matches,
        sp.tick_cycles.min,
        sp.tick_cycles.median,
        sp.tick_cycles.max,
        sp.walker_bytes,
        sp.stack_bytes,
    );
    md.push_str(&stream_markdown(crate::ci::avr::CHIP, "cycles", &o.streams));
    md.push_str(&plan_bound_markdown(
        crate::ci::avr::CHIP,
        "cycles",
        &o.plan_bound,
    ));
    (v, md)
}

/// The `report` command: writes both files into `dir`, prints the table's
/// failures, and fails if any figure is over budget or regressed against
/// `xcheck/baseline.json` ([`crate::crosscheck::baseline`]; with
/// `update_baseline` the file takes this run's figures instead) or, with
/// `targets`, if a firmware is not bit-exact. With `GITHUB_STEP_SUMMARY`
/// set, the Markdown report is appended to that file too.
pub fn command(dir: &Path, targets: bool, update_baseline: bool) -> Result<(), Error> {
    let r = Report::run(cases_from_env())?;
    let write = |path: &Path, e: &dyn std::fmt::Display| Error::Write {
        path: path.to_path_buf(),
        reason: e.to_string(),
    };
    std::fs::create_dir_all(dir).map_err(|e| write(dir, &e))?;
    let mut md = r.markdown();
    let mut doc = r.json();
    let mut chips_ok = true;
    if targets {
        // What each plan the firmware times counts on the host, and the
        // most a plan may count: the chips' bound per plan.
        let counts = crate::ci::bound::plan_counts().map_err(Error::Chips)?;
        let most = crate::crosscheck::budget::Budget::load()
            .map_err(|e| Error::Chips(crate::ci::Error::Parse(e.to_string())))?
            .cost
            .plan
            .products;
        // The Cortex-M firmwares run beside the AVR ones (QEMU and simavr
        // each keep one core busy; the AVR streams are the long pole).
        let (all, avr) = std::thread::scope(|scope| {
            let cortex_m = scope.spawn(|| crate::ci::targets::cortex_m_all(&counts, most));
            let avr = crate::ci::avr::all(&counts, most);
            let cortex_m = cortex_m.join().unwrap_or_else(|_| {
                Err(crate::ci::Error::Check("the Cortex-M runs panicked".into()))
            });
            (cortex_m, avr)
        });
        let all = all.map_err(Error::Chips)?;
        chips_ok = all.iter().all(|o| {
            o.bit_exact && o.spread_matches && o.float_symbols.is_empty() && o.plan_bound.holds()
        });
        let (v, table) = targets_section(&all);
        doc["targets"] = v;
        md.push_str(&table);
        let avr = avr.map_err(Error::Chips)?;
        println!(
            "targets: avr bit_exact={} plan {:?} tick {:?} planning tick {:?} cycles; pose {:?} cycles; stack {} B; f64 on {} plan {:?} tick {:?} (matches host: {}); stack-argument functions: {:?}",
            avr.bit_exact,
            avr.plan_cycles,
            avr.tick_cycles,
            avr.planning_tick_cycles,
            avr.pose_cycles,
            avr.stack_bytes,
            crate::ci::avr::PEER_CHIP,
            avr.peer.f64_plan_cycles,
            avr.peer.f64_tick_cycles,
            avr.peer.f64_matches_host,
            avr.stack_args
        );
        chips_ok &= avr.bit_exact
            && avr.spread.matches
            && avr.plan_bound.holds()
            && avr.stack_args.is_empty()
            && (avr.peer.fixed_bit_exact || avr.peer.fixed_does_not_fit.is_some())
            && (avr.peer.f64_matches_host || avr.peer.f64_does_not_fit.is_some());
        let (v, table) = avr_section(&avr);
        doc["targets"]["avr"] = v;
        md.push_str(&table);
        let (v, text) = uno_section(&avr.uno);
        doc["targets"][crate::ci::avr::UNO_CHIP] = v;
        md.push_str(&text);
    }
    // The last `cargo xcheck fuzz` run, if any.
    if let Ok(text) = std::fs::read_to_string(dir.join("fuzz.json")) {
        if let Ok(v) = serde_json::from_str::<Value>(&text) {
            md.push_str("\n## Fuzzing (last `cargo xcheck fuzz`)\n\n| target | executions | seconds | clean |\n| --- | --- | --- | --- |\n");
            if let Some(m) = v.as_object() {
                for (k, t) in m {
                    let _ = writeln!(
                        md,
                        "| {k} | {} | {} | {} |",
                        t["execs"], t["seconds"], t["clean"]
                    );
                }
            }
            doc["fuzz"] = v;
        }
    }
    let baseline_path = crate::crosscheck::baseline::path();
    let old: Value = std::fs::read_to_string(&baseline_path)
        .ok()
        .and_then(|t| serde_json::from_str(&t).ok())
        .unwrap_or(Value::Null);
    let rows = crate::crosscheck::baseline::compare(&doc, &old);
    md.push_str(&crate::crosscheck::baseline::markdown(&rows));
    let regressions: Vec<&crate::crosscheck::baseline::Row> =
        rows.iter().filter(|r| r.regressed()).collect();
    if update_baseline {
        let new = crate::crosscheck::baseline::updated(&doc, &old);
        let text =
            serde_json::to_string_pretty(&new).map_err(|e| write(&baseline_path, &e))? + "\n";
        std::fs::write(&baseline_path, text).map_err(|e| write(&baseline_path, &e))?;
        println!("report: wrote {}", baseline_path.display());
    }
    std::fs::write(dir.join("report.md"), &md).map_err(|e| write(&dir.join("report.md"), &e))?;
    if let Some(summary) = std::env::var_os("GITHUB_STEP_SUMMARY") {
        use std::io::Write as _;
        let appended = std::fs::OpenOptions::new()
            .create(true)
            .append(true)
            .open(&summary)
            .and_then(|mut f| f.write_all(md.as_bytes()));
        if let Err(e) = appended {
            return Err(write(Path::new(&summary), &e));
        }
    }
    let json_path = dir.join("report.json");
    let json = serde_json::to_string_pretty(&doc).map_err(|e| write(&json_path, &e))?;
    std::fs::write(&json_path, json).map_err(|e| write(&json_path, &e))?;
    for line in md
        .lines()
        .filter(|l| l.contains("FAIL") || l.starts_with("Drift") || l.contains("DESYNC"))
    {
        println!("{line}");
    }
    println!("wrote {} and report.json", dir.join("report.md").display());
    if !chips_ok {
        return Err(Error::Chips(crate::ci::Error::Check(
            "a firmware differs from the golden vectors (or the AVR reference from the host), links float routines, reads stack arguments on the ATmega2560, or a stream plan is over the chip's bound per plan".into(),
        )));
    }
    if !regressions.is_empty() && !update_baseline {
        for r in &regressions {
            println!(
                "report: {} regressed: {:.6} against {:.6} ({:+.2} %, {:.0} % allowed)",
                r.key,
                r.now,
                r.baseline.unwrap_or(0.0),
                100.0 * r.change().unwrap_or(0.0),
                100.0 * r.kind.allowed()
            );
        }
        return Err(Error::Regressed(regressions.len()));
    }
    if r.passes() {
        println!("report: every figure within budget and baseline");
        Ok(())
    } else {
        Err(Error::OverBudget)
    }
}

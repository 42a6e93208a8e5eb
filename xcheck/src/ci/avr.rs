//! The AVR runs: build `xcheck/targets/avr` with `cargo +nightly`, run it in
//! simavr (Debian's libsimavr, through `runner.c`), compare its lines with
//! the golden vectors and count cycles.
//!
//! Cycles come from the simulator's own cycle counter: the firmware writes
//! GPIOR0 before and after each plan and each tick that does not plan, the
//! runner logs each write with the cycle it happened at, and a span's
//! cycles are the difference minus that of an empty span (the marker's own
//! store). So a plan's figure includes the call into `plan_cycle` and
//! the copy of its result.
//!
//! gait-fixed runs on the ATmega2560. The f64 reference cannot: LLVM reads
//! stack-passed arguments one byte off on a 3-byte-PC chip (see
//! docs/AVR-TOOLCHAIN.md), and gait-f64 and libm have such functions. So the
//! peer comparison runs both engines on the ATmega1280, the same AVR core
//! with a 2-byte PC (calls and returns take one cycle less), where the
//! reference's output is checked bit for bit against the host's.

use crate::ci::targets::Spread;
use crate::ci::Error;
use gait_golden::protocol::{COUNTS, FIXED_LINES, PLAN, PRODUCT, REFERENCE_LINES, SAMPLE};
use std::path::{Path, PathBuf};
use std::process::Command;

/// The chip of the golden-vector run and its cycle counts.
pub const CHIP: &str = "atmega2560";
/// The chip of the peer comparison (2-byte PC).
pub const PEER_CHIP: &str = "atmega1280";
/// The Arduino Uno's and Nano's chip, which the engine is sized for
/// ([`UnoFit`]): linked, not run.
pub const UNO_CHIP: &str = "atmega328p";
/// The ATmega328P's flash a sketch may fill: 32 KiB less the Arduino
/// bootloader's 512 B.
pub const UNO_FLASH: i64 = 32 * 1024 - 512;
/// The ATmega328P's SRAM.
pub const UNO_RAM: i64 = 2 * 1024;

/// The firmware's markers (`gait_golden::protocol::marker`), as the
/// runner logs them.
mod marker {
    use gait_golden::protocol::marker as m;
    pub const PLAN_START: u64 = m::PLAN_START as u64;
    pub const PLAN_END: u64 = m::PLAN_END as u64;
    pub const TICK_START: u64 = m::TICK_START as u64;
    pub const TICK_END: u64 = m::TICK_END as u64;
    pub const EMPTY_START: u64 = m::EMPTY_START as u64;
    pub const EMPTY_END: u64 = m::EMPTY_END as u64;
    pub const MUL_START: u64 = m::MUL_START as u64;
    pub const MUL_END: u64 = m::MUL_END as u64;
    pub const PLANNING_TICK_START: u64 = m::PLANNING_TICK_START as u64;
    pub const PLANNING_TICK_END: u64 = m::PLANNING_TICK_END as u64;
    pub const POSE_START: u64 = m::POSE_START as u64;
    pub const POSE_END: u64 = m::POSE_END as u64;
    pub const SPREAD_TICK_START: u64 = m::SPREAD_TICK_START as u64;
    pub const SPREAD_TICK_END: u64 = m::SPREAD_TICK_END as u64;
    /// Start markers of the building blocks, each ended by its value + 1:
    /// the `fixed` crate's wrapping and saturating multiplies,
    /// `cordic::sin_cos`, the engine's `Angle::sin_cos`.
    pub const BLOCKS: [u64; 4] = [
        m::BLOCKS[0].0 as u64,
        m::BLOCKS[1].0 as u64,
        m::BLOCKS[2].0 as u64,
        m::BLOCKS[3].0 as u64,
    ];
}

/// Sines and cosines per building-block span.
pub const SINES: usize = gait_golden::protocol::marker::SINES;

/// Q16.16 multiplies the firmware times.
pub const PRODUCTS: usize = gait_golden::products::TIMED;

/// The `M` lines the firmware must print: each sum of
/// `gait_golden::products`, computed here with the `i64` product.
pub fn product_lines() -> String {
    use gait_golden::products::{edge_accumulator, timed_operands, EDGES};
    let line = |p: i64| format!("M {:08x} {:08x}\n", (p >> 32) as u32, p as u32);
    let edges = EDGES.iter().flat_map(|&a| {
        EDGES
            .iter()
            .map(move |&b| edge_accumulator(a, b).wrapping_add(i64::from(a) * i64::from(b)))
    });
    let timed = timed_operands();
    let timed: Vec<i64> = timed
        .windows(2)
        .map(|w| i64::from(w[0]) * i64::from(w[1]))
        .collect();
    edges.chain(timed).map(line).collect()
}

/// Cycle counts of one run.
#[derive(Debug, Clone, Default)]
pub struct Cycles {
    /// Per plan, in the firmware's order.
    pub plans: Vec<u64>,
    /// Per tick that does not plan, in order.
    pub ticks: Vec<u64>,
    /// Per whole tick that plans (`Walker::tick`), in order; the fixed
    /// firmware only.
    pub planning_ticks: Vec<u64>,
    /// Per `Gait::pose` (the golden firmware), in order.
    pub poses: Vec<u64>,
    /// Per `SpreadWalker::tick` (the spread firmware), in order.
    pub spread_ticks: Vec<u64>,
    /// The span of `PRODUCTS` Q16.16 multiplies, if timed.
    pub products: Option<u64>,
    /// The building-block spans, by start marker (`marker::BLOCKS`).
    pub blocks: Vec<(u64, u64)>,
    /// The stack pointer at the stack's deepest write over the run (one
    /// below the lowest byte of runner.c's paint that the firmware
    /// overwrote: its `sp` line): the stack used is [`RAM_END`] less this.
    pub lowest_sp: i64,
}

impl Cycles {
    /// Reads the runner's marker log (`<value> <cycle>` per line).
    pub fn parse(log: &str) -> Result<Cycles, Error> {
        let mut c = Cycles::default();
        let (mut open, mut empty) = (None::<(u64, u64)>, None::<u64>);
        let mut spans = Vec::new();
        for line in log.lines() {
            if let Some(sp) = line.strip_prefix("sp ") {
                c.lowest_sp = sp
                    .trim()
                    .parse()
                    .map_err(|_| Error::Parse(format!("marker log: bad line {line:?}")))?;
                continue;
            }
            let mut f = line.split_whitespace().map(str::parse::<u64>);
            let (Some(Ok(v)), Some(Ok(at))) = (f.next(), f.next()) else {
                return Err(Error::Parse(format!("marker log: bad line {line:?}")));
            };
            match (v, open) {
                (
                    marker::PLAN_START
                    | marker::TICK_START
                    | marker::EMPTY_START
                    | marker::MUL_START
                    | marker::PLANNING_TICK_START
                    | marker::POSE_START
                    | marker::SPREAD_TICK_START,
                    None,
                ) => {
                    open = Some((v, at));
                }
                (v, None) if marker::BLOCKS.contains(&v) => open = Some((v, at)),
                (v, Some((s, t0))) if marker::BLOCKS.contains(&s) && v == s + 1 => {
                    spans.push((v, at - t0));
                    open = None;
                }
                (marker::PLAN_END, Some((marker::PLAN_START, t0)))
                | (marker::TICK_END, Some((marker::TICK_START, t0)))
                | (marker::MUL_END, Some((marker::MUL_START, t0)))
                | (marker::PLANNING_TICK_END, Some((marker::PLANNING_TICK_START, t0)))
                | (marker::POSE_END, Some((marker::POSE_START, t0)))
                | (marker::SPREAD_TICK_END, Some((marker::SPREAD_TICK_START, t0)))
                | (marker::EMPTY_END, Some((marker::EMPTY_START, t0))) => {
                    if v == marker::EMPTY_END {
                        empty = Some(at - t0);
                    } else {
                        spans.push((v, at - t0));
                    }
                    open = None;
                }
                _ => {
                    return Err(Error::Parse(format!(
                        "marker log: {v} at cycle {at} out of order"
                    )))
                }
            }
        }
        let overhead = empty.ok_or(Error::Parse("marker log: no empty span".into()))?;
        for (v, n) in spans {
            let n = n.saturating_sub(overhead);
            match v {
                marker::PLAN_END => c.plans.push(n),
                marker::MUL_END => c.products = Some(n),
                marker::PLANNING_TICK_END => c.planning_ticks.push(n),
                marker::POSE_END => c.poses.push(n),
                marker::SPREAD_TICK_END => c.spread_ticks.push(n),
                v if marker::BLOCKS.contains(&(v - 1)) => c.blocks.push((v - 1, n)),
                _ => c.ticks.push(n),
            }
        }
        Ok(c)
    }
}

/// What each timed span was: the scenario, the tick and the command, in
/// the firmware's order (replayed on the host: the chip is bit-exact).
#[derive(Debug, Clone, Default)]
pub struct Schedule {
    /// One label per plan.
    pub plans: Vec<String>,
    /// One label per tick that does not plan.
    pub ticks: Vec<String>,
}

fn show(c: gait_fixed::Command) -> String {
    format!(
        "forward {} m/s, side {} m/s, turn {} rad/s",
        c.forward, c.side, c.turn
    )
}

/// Labels every span a timed walk of `segments` on `gait` makes (as
/// the firmware's `timed`: until `plans` plans), each prefixed `what`
/// and its tick, into `s`.
fn label(
    gait: &gait_fixed::Gait,
    segments: impl Iterator<Item = gait_golden::Segment>,
    plans: usize,
    what: &dyn Fn(usize) -> String,
    s: &mut Schedule,
) {
    let mut w = gait_fixed::Walker::new(gait);
    let first = s.plans.len();
    for (n, seg) in segments.enumerate() {
        if s.plans.len() - first >= plans {
            break;
        }
        gait_golden::begin(&mut w, &seg);
        for _ in 0..seg.ticks {
            let clock = w.clock();
            let planning = w.planning_input().is_some();
            let out = w.tick();
            match out.plan {
                Some(p) if planning => s.plans.push(format!(
                    "{} tick {clock}: cycle {}, {}, limits {}",
                    what(n),
                    p.cycle,
                    show(p.command),
                    p.limits
                )),
                _ => s.ticks.push(format!(
                    "{} tick {clock}: {:?}, target {}",
                    what(n),
                    out.sample.phase,
                    show(w.target())
                )),
            }
        }
    }
}

/// The timed pass of the fixed firmware, replayed on the host.
pub fn schedule() -> Schedule {
    let mut s = Schedule::default();
    for sc in &gait_golden::SCENARIOS {
        let name = |_| sc.name.to_string();
        label(
            &gait_golden::GAIT,
            sc.segments.iter().copied(),
            usize::MAX,
            &name,
            &mut s,
        );
    }
    s
}

/// The stream firmware's walk of configuration `k` until `plans` plans,
/// replayed on the host: what each timed span was.
pub fn stream_schedule(k: usize, plans: u32) -> Schedule {
    let (name, config) = gait_golden::stream::CONFIGS[k];
    let mut s = Schedule::default();
    if let Ok(gait) = config.validate() {
        let stream = gait_golden::stream::Stream::new(&config, gait_golden::stream::SEED, 10);
        let what = |n| format!("stream {name} segment {n}");
        label(&gait, stream, plans as usize, &what, &mut s);
    }
    s
}

/// A spread with its 99th percentile.
#[derive(Debug, Clone, Default)]
pub struct Percentiles {
    /// Smallest, median, largest.
    pub spread: Spread,
    /// 99th percentile.
    pub p99: u64,
    /// Values.
    pub count: usize,
}

impl Percentiles {
    /// Of a list of values.
    pub fn of(v: &[u64]) -> Percentiles {
        let mut sorted = v.to_vec();
        sorted.sort_unstable();
        let p99 = sorted
            .get((sorted.len() * 99 / 100).min(sorted.len().saturating_sub(1)))
            .copied()
            .unwrap_or(0);
        Percentiles {
            spread: Spread::of(sorted),
            p99,
            count: v.len(),
        }
    }
}

/// The random stream on one configuration: cycles on the ATmega2560,
/// instructions on Cortex-M.
#[derive(Debug, Clone, Default)]
pub struct StreamRun {
    /// The configuration's name (`gait_golden::stream::CONFIGS`).
    pub name: &'static str,
    /// Cycles per plan.
    pub plan_cycles: Percentiles,
    /// Cycles of each plan, in the firmware's order.
    pub plans: Vec<u64>,
    /// The plans the firmware should have timed: those of the host's
    /// replay of its walk ([`stream_schedule`]).
    pub planned: usize,
    /// Cycles per tick that does not plan.
    pub tick_cycles: Percentiles,
    /// Cycles per whole tick that plans.
    pub planning_tick_cycles: Percentiles,
    /// Cycles per `SpreadWalker::tick`, every tick (Cortex-M only: empty
    /// on the ATmega2560).
    pub spread_tick_cycles: Percentiles,
    /// Whether every spread tick's sample was the walker's (Cortex-M).
    pub spread_same: bool,
    /// The slowest plan's input.
    pub worst_plan: String,
    /// The slowest tick's input.
    pub worst_tick: String,
}

/// The stream firmwares, the longest run first (fine, Drake, fast, slow),
/// as indices into `gait_golden::stream::CONFIGS`: two lanes take them in
/// this order, so that each ends with about the same share of
/// `gait_golden::stream::AVR_PLANS`' simulated cycles.
const STREAM_ORDER: [usize; 4] = [3, 0, 1, 2];

/// Builds and runs the stream firmwares, two at a time.
pub fn streams() -> Result<Vec<StreamRun>, Error> {
    let configs = &gait_golden::stream::CONFIGS;
    let elfs = STREAM_ORDER
        .iter()
        .map(|&k| build(CHIP, &format!("stream-{}", configs[k].0)))
        .collect::<Result<Vec<_>, _>>()?;
    let mut runs: Vec<Option<(String, Cycles)>> = configs.iter().map(|_| None).collect();
    let simulated = each_in_parallel(&elfs, |elf| simulate(elf, CHIP))?;
    for (&k, run) in STREAM_ORDER.iter().zip(simulated) {
        if let Some(slot) = runs.get_mut(k) {
            *slot = Some(run);
        }
    }
    let mut out = Vec::new();
    for (k, ((name, _), run)) in configs.iter().zip(runs).enumerate() {
        let Some((text, cycles)) = run else {
            return Err(Error::Check(format!(
                "stream-{name}: the firmware did not run"
            )));
        };
        if !text.contains(gait_golden::protocol::END) {
            return Err(Error::Check(format!(
                "stream-{name}: the firmware did not finish"
            )));
        }
        let labels = stream_schedule(k, gait_golden::stream::AVR_PLANS[k]);
        out.push(StreamRun {
            name,
            worst_plan: worst(&cycles.plans, &labels.plans),
            worst_tick: worst(&cycles.ticks, &labels.ticks),
            plan_cycles: Percentiles::of(&cycles.plans),
            tick_cycles: Percentiles::of(&cycles.ticks),
            planning_tick_cycles: Percentiles::of(&cycles.planning_ticks),
            spread_tick_cycles: Percentiles::default(),
            spread_same: false,
            plans: cycles.plans,
            planned: labels.plans.len(),
        });
    }
    Ok(out)
}

/// The label of the largest value, if the lists line up.
pub(crate) fn worst(values: &[u64], labels: &[String]) -> String {
    let i = values
        .iter()
        .enumerate()
        .max_by_key(|(_, v)| **v)
        .map(|(i, _)| i);
    match i {
        Some(i) if values.len() == labels.len() => labels[i].clone(),
        _ => format!("({} spans timed, {} expected)", values.len(), labels.len()),
    }
}

/// Cycles per call of the building blocks (0 where not timed).
#[derive(Debug, Clone, Copy, Default)]
pub struct Blocks {
    /// The `fixed` crate's `I16F16::wrapping_mul`.
    pub fixed_mul: f64,
    /// Its `saturating_mul`.
    pub fixed_saturating_mul: f64,
    /// `cordic::sin_cos` on I16F16 radians.
    pub cordic_sin_cos: f64,
    /// The engine's `Angle::sin_cos` on the same angles.
    pub sin_cos: f64,
}

impl Blocks {
    fn of(spans: &[(u64, u64)]) -> Blocks {
        let per = |marker: u64, calls: usize| {
            spans
                .iter()
                .find(|(m, _)| *m == marker)
                .map_or(0.0, |(_, n)| *n as f64 / calls as f64)
        };
        let [mul, saturating, cordic, ours] = marker::BLOCKS;
        Blocks {
            fixed_mul: per(mul, PRODUCTS),
            fixed_saturating_mul: per(saturating, PRODUCTS),
            cordic_sin_cos: per(cordic, SINES),
            sin_cos: per(ours, SINES),
        }
    }
}

/// The AVR figures.
#[derive(Debug)]
pub struct Outcome {
    /// Every golden vector and every checked product matched on the
    /// ATmega2560.
    pub bit_exact: bool,
    /// Cycles per Q16.16 multiply (`math::mul`, rounded), averaged over
    /// `PRODUCTS` calls in a loop (the loop's loads and adds included).
    pub mul_cycles: f64,
    /// The building blocks a straightforward engine would use, before
    /// this engine's own, in the same loops: cycles per `fixed` crate
    /// multiply (wrapping, saturating), per `cordic::sin_cos`, and per
    /// engine `Angle::sin_cos`.
    pub blocks: Blocks,
    /// Scenarios compared.
    pub vectors: usize,
    /// Cycles per plan on the ATmega2560.
    pub plan_cycles: Spread,
    /// Cycles per tick that does not plan on the ATmega2560.
    pub tick_cycles: Spread,
    /// Cycles per whole tick that plans (`Walker::tick`: planning input,
    /// plan, sample, step on) on the ATmega2560.
    pub planning_tick_cycles: Spread,
    /// The golden firmware's stack at its deepest (bytes below the top of
    /// SRAM; a run whose stack reaches the statics fails).
    pub stack_bytes: i64,
    /// Cycles per `Gait::pose` (both legs' inverse kinematics and the
    /// twelve servo positions) of a golden tick's sample on the
    /// ATmega2560.
    pub pose_cycles: Spread,
    /// The slowest plan: scenario, tick, command.
    pub worst_plan: String,
    /// The slowest tick.
    pub worst_tick: String,
    /// Flash of the engine: the `embed` firmware (walks as a robot's
    /// would) minus the baseline (the same I/O, no engine), text + data.
    pub flash_bytes: i64,
    /// Static RAM of the engine, the same difference of data + bss. On AVR
    /// the validated gait (a static) is copied to RAM at start.
    pub ram_bytes: i64,
    /// size_of the walker on the chip.
    pub walker_bytes: u64,
    /// size_of the validated gait on the chip.
    pub gait_bytes: u64,
    /// Functions of the ATmega2560 firmware that read stack arguments.
    pub stack_args: Vec<String>,
    /// The `spread` firmware: a `SpreadWalker` on the first
    /// `gait_golden::stream::SPREAD_SEGMENTS` segments of the Drake
    /// stream.
    pub spread: SpreadRun,
    /// The peer comparison on the ATmega1280.
    pub peer: Peer,
    /// The random stream on each of `gait_golden::stream::CONFIGS`.
    pub streams: Vec<StreamRun>,
    /// The bound on a plan's cycles for every input, and how the streams
    /// met it.
    pub plan_bound: crate::ci::bound::PlanBound,
    /// What the `embed` firmware needs of an ATmega328P.
    pub uno: UnoFit,
}

/// The `embed` firmware and its baseline linked for the ATmega328P with
/// the linker's flash and SRAM regions widened (`__TEXT_REGION_LENGTH__`,
/// `__DATA_REGION_LENGTH__`), so that a firmware that does not fit still
/// links and is measured (`avr-size`) instead of failing with "region
/// overflowed". Too large for the chip, it is not run.
#[derive(Debug, Default)]
pub struct UnoFit {
    /// Flash of the engine (embed minus baseline, text + data), bytes.
    pub flash_bytes: i64,
    /// Static RAM of the engine (data + bss), bytes.
    pub ram_bytes: i64,
    /// The whole embed firmware's flash (text + data), bytes.
    pub firmware_flash_bytes: i64,
    /// The whole embed firmware's static RAM (data + bss), bytes.
    pub firmware_ram_bytes: i64,
    /// The engine's code by module of gait-fixed (`avr-nm` sizes of its
    /// functions), largest first.
    pub modules: Vec<(String, i64)>,
    /// Flash of `Config::validate` linked for run-time use (the
    /// `validate` firmware minus baseline, text + data), bytes.
    pub validate_flash_bytes: i64,
}

impl UnoFit {
    /// Whether the firmware fits the chip's flash ([`UNO_FLASH`]) and its
    /// statics its SRAM ([`UNO_RAM`]), before any stack.
    pub fn fits(&self) -> bool {
        self.firmware_flash_bytes <= UNO_FLASH && self.firmware_ram_bytes <= UNO_RAM
    }
}

/// Both engines on the peer chip.
#[derive(Debug, Default)]
pub struct Peer {
    /// gait-fixed matched every golden vector there too.
    pub fixed_bit_exact: bool,
    /// The reference's lines matched the host's, bit for bit.
    pub f64_matches_host: bool,
    /// gait-fixed cycles per plan.
    pub fixed_plan_cycles: Spread,
    /// gait-fixed cycles per tick.
    pub fixed_tick_cycles: Spread,
    /// gait-f64 cycles per plan.
    pub f64_plan_cycles: Spread,
    /// gait-f64 cycles per tick.
    pub f64_tick_cycles: Spread,
    /// size_of the reference walker on the chip.
    pub f64_walker_bytes: u64,
    /// Why the reference firmware was not run: it does not fit the chip's
    /// flash (the linker's words), or `None` when it ran.
    pub f64_does_not_fit: Option<String>,
    /// Why gait-fixed's firmware was not run there, as for the reference
    /// (since the joints' speeds it outgrows 128 KB too).
    pub fixed_does_not_fit: Option<String>,
}

impl Peer {
    /// Worst-case f64 cycles over worst-case fixed cycles: (plan, tick).
    pub fn ratio(&self) -> (f64, f64) {
        let r = |a: &Spread, b: &Spread| a.max as f64 / b.max.max(1) as f64;
        (
            r(&self.f64_plan_cycles, &self.fixed_plan_cycles),
            r(&self.f64_tick_cycles, &self.fixed_tick_cycles),
        )
    }
}

fn dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("targets/avr")
}

fn run(cmd: &mut Command) -> Result<std::process::Output, Error> {
    cmd.output().map_err(|e| Error::Run {
        program: cmd.get_program().to_string_lossy().into_owned(),
        reason: e.to_string(),
    })
}

/// Builds firmware `bin` (`src/bin/<bin>.rs`) for `cpu`; each chip has
/// its own target directory (and the f64 peer, with its feature, another);
/// returns the ELF.
fn build(cpu: &str, bin: &str) -> Result<PathBuf, Error> {
    build_linked(cpu, bin, &[])
}

/// [`build`] with `link_args` for the linker (each passed as `-C
/// link-arg=`), in a target directory of their own when there are any.
fn build_linked(cpu: &str, bin: &str, link_args: &[&str]) -> Result<PathBuf, Error> {
    let peer = bin == "f64";
    let name = match (peer, link_args.is_empty()) {
        (true, _) => format!("{cpu}-f64"),
        (false, true) => cpu.to_string(),
        (false, false) => format!("{cpu}-sized"),
    };
    let mut flags = vec![format!("\"-C\", \"target-cpu={cpu}\"")];
    flags.extend(
        link_args
            .iter()
            .map(|a| format!("\"-C\", \"link-arg={a}\"")),
    );
    let target_dir = dir().join("target").join(&name);
    let mut cmd = Command::new("cargo");
    cmd.current_dir(dir())
        .env_remove("RUSTFLAGS")
        .args(["+nightly", "build", "--release", "--bin", bin])
        .args(if peer {
            &["--features", "f64"][..]
        } else {
            &[]
        })
        .arg("--target-dir")
        .arg(&target_dir)
        .arg("--config")
        .arg(format!("build.rustflags=[{}]", flags.join(", ")));
    let out = run(&mut cmd)?;
    if !out.status.success() {
        return Err(Error::Build {
            what: format!("avr {name} {bin}"),
            output: String::from_utf8_lossy(&out.stderr).into_owned(),
        });
    }
    Ok(target_dir.join(format!("avr-none/release/{bin}.elf")))
}

/// The `embed` firmware's and its baseline's sizes on the ATmega328P
/// ([`UnoFit`]).
fn uno_fit() -> Result<UnoFit, Error> {
    // Regions far past any AVR's: 1 MiB of flash, SRAM up to the top of
    // the data address space.
    let wide = [
        "-Wl,--defsym=__TEXT_REGION_LENGTH__=0x100000",
        "-Wl,--defsym=__DATA_REGION_LENGTH__=0xff00",
    ];
    let embed = build_linked(UNO_CHIP, "embed", &wide)?;
    let baseline = build_linked(UNO_CHIP, "baseline", &wide)?;
    let validate = build_linked(UNO_CHIP, "validate", &wide)?;
    let (t, d, b) = crate::ci::targets::sizes("avr-size", &embed)?;
    let (bt, bd, bb) = crate::ci::targets::sizes("avr-size", &baseline)?;
    let (vt, vd, _) = crate::ci::targets::sizes("avr-size", &validate)?;
    let nm = run(Command::new("avr-nm")
        .args(["--size-sort", "-S", "--radix=d"])
        .arg(&embed))?;
    Ok(UnoFit {
        flash_bytes: (t + d) - (bt + bd),
        ram_bytes: (d + b) - (bd + bb),
        firmware_flash_bytes: t + d,
        firmware_ram_bytes: d + b,
        modules: code_by_module(&String::from_utf8_lossy(&nm.stdout)),
        validate_flash_bytes: (vt + vd) - (bt + bd),
    })
}

/// The code of gait-fixed by module, from `avr-nm --size-sort -S
/// --radix=d` lines (`address size type name`), largest first. A
/// function's module is the path segment after the crate's in its
/// mangled name (v0: `..._10gait_fixed11walkability7margins`; legacy:
/// `_ZN10gait_fixed11walkability7margins...`), whose length prefixes it.
pub fn code_by_module(nm: &str) -> Vec<(String, i64)> {
    const CRATE: &str = "10gait_fixed";
    let mut by: std::collections::BTreeMap<String, i64> = Default::default();
    for line in nm.lines() {
        let w: Vec<&str> = line.split_whitespace().collect();
        let [_, size, kind, name] = w[..] else {
            continue;
        };
        let (Ok(size), true) = (size.parse::<i64>(), kind.eq_ignore_ascii_case("t")) else {
            continue;
        };
        let Some(at) = name.find(CRATE) else {
            continue;
        };
        let rest = &name[at + CRATE.len()..];
        let digits = rest.bytes().take_while(u8::is_ascii_digit).count();
        let module = rest[..digits]
            .parse::<usize>()
            .ok()
            .and_then(|n| rest.get(digits..digits + n))
            .unwrap_or("(crate root)");
        *by.entry(module.to_string()).or_default() += size;
    }
    let mut v: Vec<(String, i64)> = by.into_iter().collect();
    v.sort_by(|a, b| b.1.cmp(&a.1).then_with(|| a.0.cmp(&b.0)));
    v
}

/// Builds runner.c against Debian's libsimavr (once per change).
fn runner() -> Result<PathBuf, Error> {
    let src = dir().join("runner.c");
    let bin = dir().join("target/avr-runner");
    let fresh = |p: &Path| std::fs::metadata(p).and_then(|m| m.modified()).ok();
    if fresh(&bin).is_none() || fresh(&bin) < fresh(&src) {
        std::fs::create_dir_all(dir().join("target"))
            .map_err(|e| Error::io(dir().join("target"), e))?;
        let out = run(Command::new("gcc")
            .args(["-O2", "-Wall", "-o"])
            .arg(&bin)
            .arg(&src)
            .args(["-I/usr/include/simavr", "-l:libsimavr.so.2"]))?;
        if !out.status.success() {
            return Err(Error::Build {
                what: "runner.c".into(),
                output: String::from_utf8_lossy(&out.stderr).into_owned(),
            });
        }
    }
    Ok(bin)
}

/// Runs `elf` on `mcu`: (UART text without simavr's own lines, markers),
/// within half an hour (the longest, the fine stream's 600 plans, most of
/// their cycles the joints' speeds tick by tick, took 6.3 minutes at 56
/// million simulated cycles a second, 20 at 18 million).
fn simulate(elf: &Path, mcu: &str) -> Result<(String, Cycles), Error> {
    let log = elf.with_extension("markers.txt");
    // The stack grows down from the top of SRAM towards the statics
    // (.data, with the gait a static copied there, then .bss), and the
    // runner paints what lies between: a run whose stack wrote over
    // them overwrote them, and its lines and cycles say nothing.
    let statics_end = statics_end(elf)?;
    let out = run(Command::new("timeout")
        .arg("1800")
        .arg(runner()?)
        .arg(elf)
        .arg(&log)
        .arg(mcu)
        .arg(statics_end.to_string()))?;
    if !out.status.success() {
        return Err(Error::Run {
            program: format!("simavr {mcu} {}", elf.display()),
            reason: format!("{}\n{}", out.status, String::from_utf8_lossy(&out.stderr)),
        });
    }
    let text: String = String::from_utf8_lossy(&out.stdout)
        .lines()
        .filter(|l| {
            l.starts_with(FIXED_LINES)
                || l.starts_with(REFERENCE_LINES)
                || l.starts_with([PRODUCT, COUNTS])
        })
        .flat_map(|l| [l, "\n"])
        .collect();
    let markers = std::fs::read_to_string(&log).map_err(|e| Error::io(&log, e))?;
    let cycles = Cycles::parse(&markers)?;
    if cycles.lowest_sp < statics_end {
        return Err(Error::Check(format!(
            "{}: the stack reached the statics on the {mcu} (lowest SP {:#x}, statics end at {statics_end:#x})",
            elf.display(),
            cycles.lowest_sp
        )));
    }
    Ok((text, cycles))
}

/// The first SRAM address after `elf`'s statics (.data, then .bss).
fn statics_end(elf: &Path) -> Result<i64, Error> {
    let (_, data, bss) = crate::ci::targets::sizes("avr-size", elf)?;
    Ok(RAM_START + data + bss)
}

/// `run` of each of `jobs`, as many at a time as the machine has cores
/// (a simavr run keeps one busy); the results in `jobs`' order.
fn each_in_parallel<J: Sync, T: Send>(
    jobs: &[J],
    run: impl Fn(&J) -> Result<T, Error> + Sync,
) -> Result<Vec<T>, Error> {
    use std::sync::atomic::{AtomicUsize, Ordering};
    use std::sync::Mutex;
    let next = AtomicUsize::new(0);
    let done: Vec<Mutex<Option<Result<T, Error>>>> =
        jobs.iter().map(|_| Mutex::new(None)).collect();
    let lanes = std::thread::available_parallelism().map_or(1, |n| n.get());
    std::thread::scope(|scope| {
        for _ in 0..lanes.min(jobs.len()) {
            scope.spawn(|| loop {
                let i = next.fetch_add(1, Ordering::Relaxed);
                let (Some(job), Some(slot)) = (jobs.get(i), done.get(i)) else {
                    break;
                };
                let result = run(job);
                if let Ok(mut slot) = slot.lock() {
                    *slot = Some(result);
                }
            });
        }
    });
    done.into_iter()
        .enumerate()
        .map(|(i, slot)| {
            slot.into_inner().ok().flatten().unwrap_or_else(|| {
                Err(Error::Check(format!(
                    "job {i} of {} did not finish",
                    jobs.len()
                )))
            })
        })
        .collect()
}

/// The first SRAM address of the ATmega2560 and ATmega1280 (after the
/// register file and the I/O space).
const RAM_START: i64 = 0x200;
/// Their last SRAM address, where the stack starts.
pub const RAM_END: i64 = 0x21FF;

/// One function's share of the golden scenarios' runs on the ATmega2560.
#[derive(Clone, Debug, Default)]
pub struct Profiled {
    /// The function, demangled (or the address outside every symbol).
    pub name: String,
    /// Its cycles inside plans, ticks and planning ticks.
    pub cycles: [u64; 3],
    /// How often it was entered inside plans: the runs of its first
    /// instruction (a loop that jumps back to a function's first
    /// instruction would count too; rustc's prologues make that rare).
    pub plan_calls: u64,
}

/// Cycles per function inside plans, ticks and planning ticks of the
/// ATmega2560 firmware, largest first, with each function's calls inside
/// plans, from runner.c's per-address counts and the ELF's symbols
/// (`avr-nm`).
pub fn profile() -> Result<Vec<Profiled>, Error> {
    let elf = build(CHIP, "golden")?;
    let path = elf.with_extension("profile.txt");
    let out = run(Command::new(runner()?)
        .env("AVR_PROFILE", &path)
        .arg(&elf)
        .arg(elf.with_extension("markers.txt"))
        .arg(CHIP)
        .arg(statics_end(&elf)?.to_string()))?;
    if !out.status.success() {
        return Err(Error::Run {
            program: "simavr".into(),
            reason: out.status.to_string(),
        });
    }
    let nm = run(Command::new("avr-nm").args(["-C", "-S"]).arg(&elf))?;
    let mut symbols: Vec<(u64, u64, String)> = String::from_utf8_lossy(&nm.stdout)
        .lines()
        .filter_map(|l| {
            let mut f = l.splitn(4, ' ');
            let (a, s, t, n) = (f.next()?, f.next()?, f.next()?, f.next()?);
            let a = u64::from_str_radix(a, 16).ok()?;
            let s = u64::from_str_radix(s, 16).ok()?;
            let name = format!("{:#}", rustc_demangle::demangle(n));
            matches!(t, "t" | "T" | "w" | "W").then_some((a, s, name))
        })
        .collect();
    symbols.sort();
    let counts = std::fs::read_to_string(&path).map_err(|e| Error::io(&path, e))?;
    let mut per: std::collections::BTreeMap<String, Profiled> = Default::default();
    for line in counts.lines() {
        let mut f = line.split(' ');
        let Some(a) = f.next().and_then(|a| u64::from_str_radix(a, 16).ok()) else {
            continue;
        };
        let mut n = [0u64; 4];
        for slot in &mut n {
            *slot = f.next().and_then(|v| v.parse().ok()).unwrap_or(0);
        }
        let i = symbols.partition_point(|s| s.0 <= a);
        let (name, entry) = match i.checked_sub(1).map(|i| &symbols[i]) {
            Some((start, size, n)) if a < start + size => (n.clone(), a == *start),
            _ => (format!("{a:#x}"), false),
        };
        let e = per.entry(name.clone()).or_default();
        e.name = name;
        for (e, n) in e.cycles.iter_mut().zip(n) {
            *e += n;
        }
        if entry {
            e.plan_calls += n[3];
        }
    }
    let mut v: Vec<Profiled> = per.into_values().collect();
    v.sort_by_key(|r| std::cmp::Reverse(r.cycles.iter().sum::<u64>()));
    Ok(v)
}

/// The `profile` command: prints the functions that take the most cycles
/// in plans (`plan_cycle` alone), ticks that do not plan and whole ticks
/// that plan, with their share; for plans also each function's calls
/// and its cycles per call (its own, not its callees').
pub fn profile_command(rows: usize) -> Result<(), Error> {
    let v = profile()?;
    for (k, label) in ["plans", "ticks", "planning ticks"].iter().enumerate() {
        let total: u64 = v.iter().map(|r| r.cycles[k]).sum();
        println!("{label}: {total} cycles over the golden scenarios' timed {label} on the {CHIP}");
        if k == 0 {
            println!("  share   calls      cycles/call  function");
        }
        let mut sorted: Vec<&Profiled> = v.iter().collect();
        sorted.sort_by_key(|r| std::cmp::Reverse(r.cycles[k]));
        for r in sorted.iter().take(rows) {
            let share = 100.0 * r.cycles[k] as f64 / total.max(1) as f64;
            if k == 0 {
                let per_call = r.cycles[0].checked_div(r.plan_calls);
                let per_call = per_call.map_or("-".to_string(), |c| c.to_string());
                println!(
                    "  {share:5.1}%  {:9}  {per_call:>11}  {}",
                    r.plan_calls, r.name
                );
            } else {
                println!("  {share:5.1}%  {}", r.name);
            }
        }
    }
    Ok(())
}

/// Lines of `text` with `tag` first letters, and the `C sizes` figures.
fn split(text: &str, tags: &[char]) -> (String, (u64, u64)) {
    let mut kept = String::new();
    let mut sizes = (0, 0);
    for l in text.lines() {
        let sizes_line = l
            .strip_prefix(COUNTS)
            .and_then(|r| r.strip_prefix(' '))
            .and_then(|r| r.strip_prefix(gait_golden::protocol::counts::SIZES))
            .and_then(|r| r.strip_prefix(' '));
        if let Some(rest) = sizes_line {
            let v: Vec<u64> = rest.split(' ').filter_map(|x| x.parse().ok()).collect();
            if let [w, g] = v[..] {
                sizes = (w, g);
            }
        } else if l.starts_with(tags) {
            kept.push_str(l);
            kept.push('\n');
        }
    }
    (kept, sizes)
}

/// The reference's lines as the host computes them.
fn reference_expected() -> Result<String, Error> {
    let gait = gait_golden::reference::gait().map_err(|e| {
        Error::Check(format!(
            "the reference refuses the golden configuration: {e}"
        ))
    })?;
    let mut out = String::new();
    gait_golden::reference::replay_all(&gait, &mut out).map_err(|e| Error::Parse(e.to_string()))?;
    Ok(out)
}

/// The `avr-lint` command: disassembles a user's AVR firmware (`elf`,
/// with `avr-objdump`) and lists the functions that read stack-passed
/// arguments ([`stack_arg_readers`]), which rustc's AVR backend reads one
/// byte off on chips with a 3-byte program counter (ATmega2560 and 2561:
/// docs/AVR-TOOLCHAIN.md). `Err` when there is one, so a firmware's CI can
/// run it as a gate.
pub fn lint_command(elf: &Path) -> Result<(), Error> {
    let dis = run(Command::new("avr-objdump")
        .args(["-d", "--no-show-raw-insn"])
        .arg(elf))?;
    if !dis.status.success() {
        return Err(Error::Run {
            program: format!("avr-objdump -d {}", elf.display()),
            reason: String::from_utf8_lossy(&dis.stderr).into_owned(),
        });
    }
    let found = stack_arg_readers(&String::from_utf8_lossy(&dis.stdout));
    if found.is_empty() {
        println!(
            "avr-lint: {}: no function reads stack-passed arguments",
            elf.display()
        );
        return Ok(());
    }
    for f in &found {
        println!("{:#}", rustc_demangle::demangle(f));
    }
    Err(Error::Check(format!(
        "{}: {} function(s) above read stack-passed arguments, which rustc reads one byte off on 3-byte-PC AVRs (ATmega2560/2561): pass fewer or smaller arguments (a reference to a struct), see docs/AVR-TOOLCHAIN.md",
        elf.display(),
        found.len()
    )))
}

/// Functions in `disassembly` (avr-objdump -d) that read above their own
/// frame and saved registers' base, that is, read stack-passed arguments.
///
/// A function's frame is what its prologue reserves below the frame
/// pointer Y (`in r28, 0x3d` / `in r29, 0x3e`, then `sbiw` or `subi/sbci`);
/// a load `ldd r, Y+k` with k, plus any `adiw`/`subi-sbci` moving Y, above
/// that frame reads the caller's outgoing arguments. Adjustment pairs split
/// by a tail-merged jump are ignored and Y taken back to its base after an
/// unconditional jump, so the check can miss a read (the golden vectors
/// remain the gate); it found every one of the nine such functions of the
/// f64 firmware and none in the fixed one.
pub fn stack_arg_readers(disassembly: &str) -> Vec<String> {
    let mut found = Vec::new();
    let mut name = String::new();
    let mut body: Vec<(String, String)> = Vec::new();
    let mut flush = |name: &str, body: &[(String, String)]| {
        if !name.is_empty() && reads_stack_args(body) {
            found.push(name.to_string());
        }
    };
    for line in disassembly.lines() {
        if let Some(label) = line
            .split_once(" <")
            .filter(|(addr, rest)| {
                !addr.is_empty()
                    && addr.chars().all(|c| c.is_ascii_hexdigit())
                    && rest.ends_with(">:")
            })
            .map(|(_, rest)| rest.trim_end_matches(">:").to_string())
        {
            flush(&name, &body);
            name = label;
            body.clear();
            continue;
        }
        let mut f = line.split('\t');
        let (Some(_), Some(op)) = (f.next(), f.next()) else {
            continue;
        };
        let args = f.next().unwrap_or("");
        let args = args.split(';').next().unwrap_or("").trim();
        body.push((op.trim().to_string(), args.to_string()));
    }
    flush(&name, &body);
    found
}

fn imm(s: &str) -> Option<i64> {
    let s = s.trim();
    s.strip_prefix("0x")
        .and_then(|h| i64::from_str_radix(h, 16).ok())
        .or_else(|| s.parse().ok())
}

fn operand(args: &str, reg: &str) -> Option<i64> {
    args.strip_prefix(reg)
        .and_then(|r| r.strip_prefix(", "))
        .and_then(imm)
}

fn reads_stack_args(body: &[(String, String)]) -> bool {
    let mut k = body.iter().take_while(|(op, _)| op == "push").count();
    let is = |i: usize, op: &str, args: &str| {
        body.get(i)
            .is_some_and(|(o, a)| o == op && a.as_str() == args)
    };
    if !(is(k, "in", "r28, 0x3d") && is(k + 1, "in", "r29, 0x3e")) {
        return false;
    }
    k += 2;
    let mut frame = 0;
    if let Some((op, a)) = body.get(k) {
        if op == "sbiw" {
            frame = operand(a, "r28").unwrap_or(0);
            k += 1;
        } else if op == "subi" {
            if let (Some(lo), Some((_, hi))) = (operand(a, "r28"), body.get(k + 1)) {
                frame = operand(hi, "r29").map_or(0, |hi| hi << 8 | lo);
                k += 2;
            }
        }
    }
    let mut delta = 0i64;
    let mut i = k;
    while i < body.len() {
        let (op, a) = &body[i];
        match op.as_str() {
            // Each access far from Y is wrapped in `in r0, 0x3f` .. `out
            // 0x3f, r0` (SREG saved around the adjustment), and the
            // epilogue writes Y back to SP: Y is at its base after either.
            "out" if a == "0x3d, r28" || a == "0x3f, r0" => delta = 0,
            // What follows an unconditional jump is reached by jumps, each
            // from code whose Y is back at its base: an adjustment pair
            // split by a tail-merged jump (`subi` here, `sbci` there)
            // restores Y at the jump's target.
            "rjmp" | "jmp" | "ret" => delta = 0,
            "adiw" => delta += operand(a, "r28").unwrap_or(0),
            "sbiw" => delta -= operand(a, "r28").unwrap_or(0),
            "subi" => {
                if let (Some(lo), Some(hi)) = (
                    operand(a, "r28"),
                    body.get(i + 1)
                        .and_then(|(o, h)| (o == "sbci").then(|| operand(h, "r29")).flatten()),
                ) {
                    let d = hi << 8 | lo;
                    delta -= if d >= 0x8000 { d - 0x10000 } else { d };
                    i += 1;
                }
            }
            "ldd" => {
                let off = a
                    .split_once("Y+")
                    .and_then(|(_, k)| k.trim().parse::<i64>().ok());
                if off.is_some_and(|off| delta + off > frame) {
                    return true;
                }
            }
            _ => {}
        }
        i += 1;
    }
    false
}

/// The `spread` firmware's run (see [`Outcome::spread`]).
#[derive(Debug, Default)]
pub struct SpreadRun {
    /// Its lines are the host walker's: the plan lines in order, and every
    /// other line in order (a spread plan comes out later than the
    /// walker's).
    pub matches: bool,
    /// Cycles per `SpreadWalker::tick`, every tick.
    pub tick_cycles: Spread,
    /// The plans of the walk.
    pub plans: usize,
    /// size_of a `SpreadWalker` on the chip.
    pub walker_bytes: u64,
    /// The firmware's stack at its deepest (bytes below the top of SRAM).
    pub stack_bytes: i64,
}

/// The lines the `spread` firmware must write, from the host's `Walker`
/// on the same segments: (plan lines, every other line).
fn spread_expected() -> Result<(Vec<String>, Vec<String>), Error> {
    use gait_golden::stream::{Stream, CONFIGS, SEED, SPREAD_SEGMENTS};
    let config = CONFIGS[0].1;
    let gait = config
        .validate()
        .map_err(|e| Error::Check(format!("the Drake stream's configuration: {e:?}")))?;
    let mut w = gait_fixed::Walker::new(&gait);
    let mut text = String::new();
    let io = |e: std::fmt::Error| Error::Parse(e.to_string());
    for seg in Stream::new(&config, SEED, 10).take(SPREAD_SEGMENTS) {
        if gait_golden::begin(&mut w, &seg) {
            gait_golden::write_line(&mut text, gait_golden::protocol::REFUSED, &[w.clock()])
                .map_err(io)?;
        }
        for _ in 0..seg.ticks {
            let t = w.tick();
            if let Some(p) = &t.plan {
                gait_golden::write_line(&mut text, PLAN, &gait_golden::plan_words(p))
                    .map_err(io)?;
            }
            gait_golden::write_line(&mut text, SAMPLE, &gait_golden::sample_words(&t.sample))
                .map_err(io)?;
        }
    }
    text.push_str(gait_golden::protocol::END);
    Ok(plans_apart(&text))
}

/// (plan lines, every other line) of `text`.
fn plans_apart(text: &str) -> (Vec<String>, Vec<String>) {
    let (plans, rest): (Vec<&str>, Vec<&str>) = text.lines().partition(|l| l.starts_with(PLAN));
    let own = |v: Vec<&str>| v.into_iter().map(String::from).collect();
    (own(plans), own(rest))
}

/// Builds and runs the `spread` firmware and checks its lines.
fn spread_run() -> Result<SpreadRun, Error> {
    let elf = build(CHIP, "spread")?;
    let (text, cycles) = simulate(&elf, CHIP)?;
    let (got, (walker_bytes, _)) = split(&text, &FIXED_LINES);
    let got = plans_apart(&got);
    let want = spread_expected()?;
    Ok(SpreadRun {
        matches: got == want && !cycles.spread_ticks.is_empty(),
        plans: want.0.len(),
        tick_cycles: Spread::of(cycles.spread_ticks),
        walker_bytes,
        stack_bytes: RAM_END - cycles.lowest_sp,
    })
}

/// Builds and runs everything: the golden run on the ATmega2560 (with its
/// baseline for sizes) and both engines on the ATmega1280.
pub fn all(counts: &crate::ci::bound::PlanCounts, max_products: u32) -> Result<Outcome, Error> {
    let (want, vectors) = crate::ci::targets::expected()?;
    // The peer firmware leaves out the pose lines (gait_golden::replay_lines).
    let without_poses: String = want
        .lines()
        .filter(|l| !l.starts_with(gait_golden::protocol::POSE))
        .flat_map(|l| [l, "\n"])
        .collect();
    let fixed = build(CHIP, "golden")?;
    let baseline = build(CHIP, "baseline")?;
    let embed = build(CHIP, "embed")?;
    let (text, cycles) = simulate(&fixed, CHIP)?;
    // The building blocks run in a firmware of their own (their crates'
    // tables stay out of the golden firmware's RAM).
    let (_, block_cycles) = simulate(&build(CHIP, "blocks")?, CHIP)?;
    let (got, (walker_bytes, gait_bytes)) = split(&text, &FIXED_LINES);
    let (products, _) = split(&text, &[PRODUCT]);
    let (bt, bd, bb) = crate::ci::targets::sizes("avr-size", &baseline)?;
    let (t, d, b) = crate::ci::targets::sizes("avr-size", &embed)?;
    let dis = run(Command::new("avr-objdump")
        .args(["-d", "--no-show-raw-insn"])
        .arg(&fixed))?;
    let stack_args = stack_arg_readers(&String::from_utf8_lossy(&dis.stdout));
    let labels = schedule();
    // Either engine (the reference soft-float and libm, both a plan of up
    // to eighteen candidates with their walkability rules) may outgrow
    // the chip's 128 KB, the most a 2-byte-PC AVR has: then it is
    // reported, not run.
    let on_peer = |bin: &str| -> Result<(String, Cycles, Option<String>), Error> {
        match build(PEER_CHIP, bin) {
            Ok(elf) => {
                let (text, cycles) = simulate(&elf, PEER_CHIP)?;
                Ok((text, cycles, None))
            }
            Err(Error::Build { output, .. }) if output.contains("overflowed by") => {
                let line = output
                    .lines()
                    .find(|l| l.contains("overflowed by"))
                    .map(|l| l.rsplit("ld: ").next().unwrap_or(l).trim().to_string())
                    .unwrap_or_default();
                Ok((String::new(), Cycles::default(), Some(line)))
            }
            Err(e) => Err(e),
        }
    };
    let (peer_text, peer_cycles, fixed_does_not_fit) = on_peer("peer")?;
    let (ref_text, ref_cycles, f64_does_not_fit) = on_peer("f64")?;
    let (ref_got, (f64_walker_bytes, _)) = split(&ref_text, &REFERENCE_LINES);
    let uno = uno_fit()?;
    let streams = streams()?;
    let spread = spread_run()?;
    let plan_bound = crate::ci::bound::of_chip(counts, &cycles.plans, &streams, max_products);
    let f64_matches_host = match f64_does_not_fit {
        None => ref_got == reference_expected()?,
        Some(_) => false,
    };
    Ok(Outcome {
        bit_exact: got == want && products == product_lines(),
        mul_cycles: cycles.products.unwrap_or(0) as f64 / PRODUCTS as f64,
        blocks: Blocks::of(&block_cycles.blocks),
        vectors,
        worst_plan: worst(&cycles.plans, &labels.plans),
        worst_tick: worst(&cycles.ticks, &labels.ticks),
        plan_cycles: Spread::of(cycles.plans),
        tick_cycles: Spread::of(cycles.ticks),
        planning_tick_cycles: Spread::of(cycles.planning_ticks),
        stack_bytes: RAM_END - cycles.lowest_sp,
        pose_cycles: Spread::of(cycles.poses),
        flash_bytes: (t + d) - (bt + bd),
        ram_bytes: (d + b) - (bd + bb),
        walker_bytes,
        gait_bytes,
        stack_args,
        spread,
        peer: Peer {
            fixed_bit_exact: split(&peer_text, &FIXED_LINES).0 == without_poses,
            f64_matches_host,
            fixed_plan_cycles: Spread::of(peer_cycles.plans),
            fixed_tick_cycles: Spread::of(peer_cycles.ticks),
            f64_plan_cycles: Spread::of(ref_cycles.plans),
            f64_tick_cycles: Spread::of(ref_cycles.ticks),
            f64_walker_bytes,
            f64_does_not_fit,
            fixed_does_not_fit,
        },
        streams,
        plan_bound,
        uno,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Functions fall in their module whichever mangling names them, a
    /// method's and a closure's too; data and other crates' code do not.
    #[test]
    fn code_is_summed_by_the_module_its_name_holds() {
        let nm = "\
00000100 00000010 t _RNvNtCsiULgjuz0R8K_10gait_fixed11walkability7margins
00000200 00000020 T _RNCNvNtCsiULgjuz0R8K_10gait_fixed11walkability4pair0B5_
00000300 00000300 t _RNvMs_NtCsiULgjuz0R8K_10gait_fixed6walkerNtB4_6Walker4tick
00000400 00000004 t _ZN10gait_fixed6walker4tick17h0123456789abcdefE
00000500 00002413 d _RNvCsbvZbQJ2xPmd_11gait_golden4GAIT
00000600 00000500 t _RNvNtCs7zOTETicVha_4core9panicking9panic_fmt
";
        assert_eq!(
            code_by_module(nm),
            vec![("walker".to_string(), 304), ("walkability".to_string(), 30)]
        );
    }

    /// Every stream is run once, and the parallel runs come back in the
    /// jobs' order with their errors, whichever finishes first.
    #[test]
    fn each_stream_runs_once_and_in_parallel_runs_keep_their_order() {
        let mut order = STREAM_ORDER.to_vec();
        order.sort_unstable();
        assert_eq!(
            order,
            (0..gait_golden::stream::CONFIGS.len()).collect::<Vec<_>>()
        );
        let jobs: Vec<u64> = (0..7).collect();
        let slow_first = |&j: &u64| {
            std::thread::sleep(std::time::Duration::from_millis(30 * (7 - j)));
            if j == 4 {
                Err(Error::Check("four".into()))
            } else {
                Ok(j * 10)
            }
        };
        assert!(matches!(each_in_parallel(&jobs, slow_first), Err(Error::Check(m)) if m == "four"));
        let ok = each_in_parallel(&jobs, |&j| slow_first(&(j + u64::from(j >= 4)))).unwrap();
        assert_eq!(ok, [0, 10, 20, 30, 50, 60, 70]);
    }

    /// The peer walks the same scenarios: its plans fall on the same ticks
    /// as the fixed engine's golden plans, so the two are timed on the
    /// same work.
    #[test]
    fn the_reference_plans_when_the_fixed_engine_does() {
        let plan_ticks = |text: &str, plan: char, sample: char| {
            let (mut ticks, mut t) = (Vec::new(), 0);
            for l in text.lines() {
                if l.starts_with(gait_golden::protocol::COMMENT) {
                    t = 0;
                    ticks.push(u32::MAX);
                } else if l.starts_with(plan) {
                    ticks.push(t);
                } else if l.starts_with(sample) {
                    t += 1;
                }
            }
            ticks
        };
        let (fixed, _) = crate::ci::targets::expected().unwrap();
        let reference = reference_expected().unwrap();
        use gait_golden::protocol::{REFERENCE_PLAN, REFERENCE_SAMPLE};
        let a = plan_ticks(&fixed, PLAN, SAMPLE);
        assert!(a.len() > 100);
        assert_eq!(a, plan_ticks(&reference, REFERENCE_PLAN, REFERENCE_SAMPLE));
    }

    #[test]
    fn markers_pair_up_and_lose_the_marker_cost() {
        let c = Cycles::parse(
            "5 100\n6 102\n1 200\n2 1202\n9 1210\n10 2412\n3 3000\n4 3052\n19 3060\n20 3362\n7 3100\n8 3202\n",
        )
        .unwrap();
        assert_eq!(
            (c.plans, c.ticks, c.planning_ticks, c.poses, c.products),
            (vec![1000], vec![50], vec![1200], vec![300], Some(100))
        );
        assert!(Cycles::parse("5 1\n6 3\n2 9\n").is_err());
        assert!(Cycles::parse("1 1\n2 3\n").is_err());
        // A spread tick's span.
        let c = Cycles::parse("5 0\n6 2\n21 10\n22 412\n").unwrap();
        assert_eq!((c.spread_ticks, c.ticks), (vec![400], vec![]));
        assert!(Cycles::parse("5 0\n6 2\n21 10\n4 412\n").is_err());
        // Building blocks: each start marker closed by the next value.
        let c = Cycles::parse("5 0\n6 2\n11 10\n12 652\n17 700\n18 1342\n").unwrap();
        assert_eq!(c.blocks, vec![(11, 640), (17, 640)]);
        assert!(c.plans.is_empty() && c.ticks.is_empty());
        let b = Blocks::of(&c.blocks);
        assert_eq!(b.fixed_mul, 640.0 / PRODUCTS as f64);
        assert_eq!(b.sin_cos, 640.0 / SINES as f64);
        assert_eq!(b.cordic_sin_cos, 0.0);
        assert!(Cycles::parse("5 0\n6 2\n11 10\n14 20\n").is_err());
    }

    /// The spread firmware's lines are compared as the host walker's with
    /// each plan line anywhere later among the others, in the same order.
    #[test]
    fn plans_are_taken_apart_in_order() {
        let (plans, rest) = plans_apart("# a\nP 1\nS 1\nS 2\nP 2\nE 3\nS 3\n");
        assert_eq!(plans, vec!["P 1", "P 2"]);
        assert_eq!(rest, vec!["# a", "S 1", "S 2", "E 3", "S 3"]);
        assert_eq!(
            plans_apart("# a\nS 1\nP 1\nS 2\nE 3\nP 2\nS 3\n"),
            (plans, rest)
        );
    }

    #[test]
    fn a_read_above_the_frame_is_a_stack_argument() {
        // Two pushes and a 4-byte frame: Y+1..Y+4 are locals, Y+5.. saved
        // registers and the return address, then the caller's arguments.
        let reader = "00000100 <f>:\n 100:\tpush\tr28\n 102:\tpush\tr29\n 104:\tin\tr28, 0x3d\t; 61\n 106:\tin\tr29, 0x3e\t; 62\n 108:\tsbiw\tr28, 0x04\t; 4\n 10a:\tldd\tr24, Y+9\t; 0x09\n 10c:\tret\n";
        let local = reader.replace("Y+9", "Y+3");
        let moved = "00000200 <g>:\n 200:\tpush\tr28\n 202:\tin\tr28, 0x3d\t; 61\n 204:\tin\tr29, 0x3e\t; 62\n 206:\tsubi\tr28, 0x80\t; 128\n 208:\tsbci\tr29, 0x00\t; 0\n 20a:\tsubi\tr28, 0xC0\t; 192\n 20c:\tsbci\tr29, 0xFF\t; 255\n 20e:\tldd\tr24, Y+63\t; 0x3f\n 210:\tret\n";
        assert_eq!(stack_arg_readers(reader), vec!["f".to_string()]);
        assert!(stack_arg_readers(&local).is_empty());
        // Frame 128, Y moved up by 64: Y+63 reads offset 127, a local.
        assert!(stack_arg_readers(moved).is_empty());
        assert_eq!(
            stack_arg_readers(&moved.replace(
                "Y+63",
                "Y+63\n 212:\tadiw\tr28, 0x02\n 214:\tldd\tr25, Y+63"
            )),
            vec!["g".to_string()]
        );
        // An adjustment split by a tail-merged jump: Y is back at its
        // base where the jump lands, so the read after the next move up
        // by 64 (offset 127) is a local.
        let split = "00000300 <h>:\n 300:\tpush\tr28\n 302:\tin\tr28, 0x3d\t; 61\n 304:\tin\tr29, 0x3e\t; 62\n 306:\tsubi\tr28, 0x80\t; 128\n 308:\tsbci\tr29, 0x00\t; 0\n 30a:\tsubi\tr28, 0xC0\t; 192\n 30c:\tsbci\tr29, 0xFF\t; 255\n 30e:\tldd\tr24, Y+63\t; 0x3f\n 310:\tsubi\tr28, 0x40\t; 64\n 312:\trjmp\t.+4\n 314:\tsubi\tr28, 0xC0\n 316:\tsbci\tr29, 0xFF\n 318:\tldd\tr25, Y+63\n 31a:\tret\n";
        assert!(stack_arg_readers(split).is_empty());
    }

    /// The runner's lowest stack pointer is read from its `sp` line.
    #[test]
    fn the_marker_log_gives_the_lowest_stack_pointer() {
        let c = Cycles::parse("5 0\n6 2\nsp 4636\n").unwrap();
        assert_eq!(c.lowest_sp, 4636);
        assert!(Cycles::parse("5 0\n6 2\nsp low\n").is_err());
    }
}

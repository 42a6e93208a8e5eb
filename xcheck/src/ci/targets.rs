//! The firmware runs: build `xcheck/targets/cortex-m` for the Cortex-M0
//! (QEMU `microbit`), Cortex-M3 (QEMU `lm3s6965evb`) and Cortex-M4F (QEMU
//! `mps2-an386`, where the f32 reference runs on the FPU), run them, and
//! compare what they print with the committed golden vectors, byte for
//! byte; check the ELF for soft-float routines.

use crate::ci::Error;
use gait_golden::protocol::{counts, COUNTS};
use std::path::{Path, PathBuf};
use std::process::Command;

/// One Cortex-M board.
pub struct Board {
    /// Report key.
    pub key: &'static str,
    /// Rust target.
    pub target: &'static str,
    /// Cargo feature selecting the memory map.
    pub feature: &'static str,
    /// QEMU machine and CPU.
    pub machine: &'static str,
    /// QEMU CPU.
    pub cpu: &'static str,
}

/// The boards.
pub const BOARDS: [Board; 3] = [
    Board {
        key: "thumbv6m",
        target: "thumbv6m-none-eabi",
        feature: "microbit",
        machine: "microbit",
        cpu: "cortex-m0",
    },
    Board {
        key: "thumbv7m",
        target: "thumbv7m-none-eabi",
        feature: "lm3s6965",
        machine: "lm3s6965evb",
        cpu: "cortex-m3",
    },
    Board {
        key: "thumbv7em",
        target: "thumbv7em-none-eabihf",
        feature: "mps2-an386",
        machine: "mps2-an386",
        cpu: "cortex-m4",
    },
];

/// min, median, max.
#[derive(Debug, Clone, Copy, Default)]
pub struct Spread {
    /// Smallest.
    pub min: u64,
    /// Median.
    pub median: u64,
    /// Largest.
    pub max: u64,
}

impl Spread {
    /// Of a list of values (zeros when empty).
    pub fn of(mut v: Vec<u64>) -> Spread {
        v.sort_unstable();
        match (v.first(), v.last()) {
            (Some(&min), Some(&max)) => Spread {
                min,
                median: v[v.len() / 2],
                max,
            },
            _ => Spread::default(),
        }
    }
}

/// The result of one board.
#[derive(Debug)]
pub struct Outcome {
    /// Board key.
    pub key: &'static str,
    /// Whether every vector matched.
    pub bit_exact: bool,
    /// Scenarios compared.
    pub vectors: usize,
    /// Soft-float symbols found in the ELF (must be none).
    pub float_symbols: Vec<String>,
    /// Instructions per plan (QEMU -icount, SysTick calibrated).
    pub plan_instructions: Spread,
    /// Instructions per tick that does not plan.
    pub tick_instructions: Spread,
    /// Instructions per whole tick that plans (`Walker::tick`: planning
    /// input, plan, sample, step on).
    pub planning_tick_instructions: Spread,
    /// Instructions per `Gait::pose` of a golden tick's sample.
    pub pose_instructions: Spread,
    /// Instructions per `SpreadWalker::tick`, every tick of the golden
    /// scenarios (its plans made over the ticks before they are needed).
    pub spread_tick_instructions: Spread,
    /// Whether every spread tick's sample, golden and stream, was the
    /// walker's.
    pub spread_matches: bool,
    /// size_of a `SpreadWalker` on the chip.
    pub spread_walker_bytes: u64,
    /// Flash of the engine: the `embed` firmware (walks as a robot's
    /// would) minus the baseline (the same I/O, no engine), text + data.
    pub flash_bytes: i64,
    /// RAM of the engine: the same difference of data + bss.
    pub ram_bytes: i64,
    /// size_of the walker state and the validated gait on the chip.
    pub walker_bytes: u64,
    /// size_of the validated gait (its tables) on the chip.
    pub gait_bytes: u64,
    /// The golden firmware's stack high-water mark over its whole run
    /// (the free RAM painted at its start, `C stack`).
    pub stack_bytes: u64,
    /// The room between the statics and the stack's top: a mark as
    /// large means the stack reached the statics.
    pub stack_room: u64,
    /// The random stream on each of `gait_golden::stream::CONFIGS`
    /// (instructions).
    pub streams: Vec<crate::ci::avr::StreamRun>,
    /// The bound on a plan's instructions for every input, and how the
    /// streams met it.
    pub plan_bound: crate::ci::bound::PlanBound,
    /// The reference built in f32 on the same golden scenarios.
    pub f32: F32Peer,
    /// `Config::validate` run on the chip.
    pub validate: Validation,
}

/// `Config::validate` linked and run on the chip (the `validate`
/// firmware: Drake, hidden from the compiler, validated once), for a
/// robot that reads its configuration at run time.
#[derive(Debug, Default)]
pub struct Validation {
    /// Its flash: the firmware minus the baseline, text + data.
    pub flash_bytes: i64,
    /// Its instructions and the stack's high-water mark over the run.
    pub run: (u64, u64),
}

/// The reference in f32 (`gait-f32`: C's `float`, what a user of the
/// chip would write instead; soft-float on the M0 and M3, the FPU's on
/// the M4F) on the golden scenarios, from the `f32` firmware.
#[derive(Debug, Default)]
pub struct F32Peer {
    /// Its plan and sample lines are the host's f32 replay's, bit for bit.
    pub matches_host: bool,
    /// Instructions per plan (`plan_cycle` alone).
    pub plan_instructions: Spread,
    /// Instructions per tick that does not plan.
    pub tick_instructions: Spread,
}

impl F32Peer {
    /// Its worst case over gait-fixed's on the same chip: (plan, tick).
    pub fn ratio(&self, fixed: &Outcome) -> (f64, f64) {
        let r = |a: &Spread, b: &Spread| a.max as f64 / b.max.max(1) as f64;
        (
            r(&self.plan_instructions, &fixed.plan_instructions),
            r(&self.tick_instructions, &fixed.tick_instructions),
        )
    }
}

/// A firmware's output taken apart: its other lines, and its counts (`C
/// ...` lines) turned from SysTick ticks into instructions by its
/// calibration line.
#[derive(Debug, Default)]
struct Run {
    text: String,
    plans: Vec<u64>,
    ticks: Vec<u64>,
    planning: Vec<u64>,
    poses: Vec<u64>,
    /// Each `SpreadWalker::tick`.
    spread: Vec<u64>,
    /// Whether every spread tick's sample was the walker's.
    spread_same: bool,
    /// `C validate N ACCEPTED`: instructions, and whether it accepted.
    validate: Option<(u64, bool)>,
    sizes: (u64, u64, u64),
    stack: (u64, u64),
}

impl Run {
    fn of(output: &str) -> Run {
        let mut r = Run {
            spread_same: true,
            ..Run::default()
        };
        let mut calibration = (0u64, 1u64);
        for l in output.lines() {
            let f: Vec<&str> = l.split(' ').collect();
            let num = |i: usize| f.get(i).and_then(|v| v.parse::<u64>().ok()).unwrap_or(0);
            let counted = f
                .first()
                .is_some_and(|t| t.len() == 1 && t.starts_with(COUNTS));
            match (counted, f.get(1).copied()) {
                (true, Some(counts::CALIBRATE)) => calibration = (num(2), num(3).max(1)),
                (true, Some(counts::SIZES)) => r.sizes = (num(2), num(3), num(4)),
                (true, Some(counts::SPREAD_TICK)) => {
                    r.spread.push(num(2));
                    r.spread_same &= num(3) == 1;
                }
                (true, Some(counts::PLAN)) => r.plans.push(num(2)),
                (true, Some(counts::TICK)) => r.ticks.push(num(2)),
                (true, Some(counts::PLANNING_TICK)) => r.planning.push(num(2)),
                (true, Some(counts::POSE)) => r.poses.push(num(2)),
                (true, Some(counts::STACK)) => r.stack = (num(2), num(3)),
                (true, Some(counts::VALIDATE)) => r.validate = Some((num(2), num(3) == 1)),
                (true, _) => {}
                _ => {
                    r.text.push_str(l);
                    r.text.push('\n');
                }
            }
        }
        for v in [
            &mut r.plans,
            &mut r.ticks,
            &mut r.planning,
            &mut r.poses,
            &mut r.spread,
        ] {
            for n in v.iter_mut() {
                *n = instructions(*n, calibration);
            }
        }
        if let Some((n, _)) = &mut r.validate {
            *n = instructions(*n, calibration);
        }
        r
    }
}

/// SysTick ticks to instructions, rounded: the calibration line says
/// how many ticks (`ct`) a loop of a known number of instructions (`ci`)
/// took.
fn instructions(ticks: u64, (ct, ci): (u64, u64)) -> u64 {
    (ticks * ci + ct / 2) / ct.max(1)
}

/// What the host's f32 reference writes for the golden scenarios, as the
/// `f32` firmware prints it.
fn f32_expected() -> Result<String, Error> {
    use gait_golden::reference32 as reference;
    let gait = reference::gait()
        .map_err(|e| Error::Check(format!("gait-f32 refuses the golden configuration: {e}")))?;
    let mut s = String::new();
    reference::replay_all(&gait, &mut s).map_err(|e| Error::Parse(e.to_string()))?;
    Ok(s)
}

/// (text, data, bss) of an ELF from a binutils `size` (`size` or
/// `avr-size`).
pub fn sizes(tool: &str, elf: &Path) -> Result<(i64, i64, i64), Error> {
    let out = run(Command::new(tool).arg(elf))?;
    let text = String::from_utf8_lossy(&out.stdout);
    let row: Vec<i64> = text
        .lines()
        .nth(1)
        .unwrap_or("")
        .split_whitespace()
        .take(3)
        .filter_map(|v| v.parse().ok())
        .collect();
    match row[..] {
        [t, d, b] => Ok((t, d, b)),
        _ => Err(Error::Parse(format!("{tool} {}: {text}", elf.display()))),
    }
}

/// Builds the board's firmwares (`src/bin/`: golden, embed, stream,
/// baseline, and f32 with its feature).
fn build(dir: &Path, b: &Board) -> Result<(), Error> {
    let out = run(Command::new("cargo").current_dir(dir).args([
        "build",
        "--release",
        "--bins",
        "--target",
        b.target,
        "--features",
        &format!("{},f32", b.feature),
    ]))?;
    if out.status.success() {
        Ok(())
    } else {
        Err(Error::Build {
            what: b.key.to_string(),
            output: String::from_utf8_lossy(&out.stderr).into_owned(),
        })
    }
}

pub(crate) fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// The expected output: every golden file, as the firmware prints them.
pub fn expected() -> Result<(String, usize), Error> {
    let dir = root().join("gait-golden/vectors");
    let mut s = String::new();
    for n in gait_golden::SCENARIOS.iter().map(|sc| sc.name) {
        gait_golden::protocol::scenario_line(&mut s, n).map_err(|e| Error::Parse(e.to_string()))?;
        s.push_str(
            &std::fs::read_to_string(dir.join(format!("{n}.txt")))
                .map_err(|e| Error::io(dir.join(format!("{n}.txt")), e))?,
        );
    }
    s.push_str(gait_golden::protocol::END);
    Ok((s, gait_golden::SCENARIOS.len()))
}

/// Soft-float routine names (ARM EABI and libgcc).
pub fn is_float_symbol(name: &str) -> bool {
    let name = name.trim_start_matches('_');
    name.starts_with("aeabi_f")
        || name.starts_with("aeabi_d")
        || name.starts_with("aeabi_i2f")
        || name.starts_with("aeabi_i2d")
        || name.starts_with("aeabi_ui2f")
        || name.starts_with("aeabi_ui2d")
        || name.starts_with("aeabi_l2f")
        || name.starts_with("aeabi_l2d")
        || [
            "adddf3", "subdf3", "muldf3", "divdf3", "addsf3", "subsf3", "mulsf3", "divsf3",
        ]
        .iter()
        .any(|f| name.starts_with(f))
        || name.starts_with("fix") && (name.contains("sf") || name.contains("df"))
        || name.starts_with("float") && (name.contains("sf") || name.contains("df"))
}

fn run(cmd: &mut Command) -> Result<std::process::Output, Error> {
    cmd.output().map_err(|e| Error::Run {
        program: cmd.get_program().to_string_lossy().into_owned(),
        reason: e.to_string(),
    })
}

fn qemu(b: &Board, elf: &Path) -> Result<String, Error> {
    let q = run(Command::new("timeout")
        .arg("600")
        .arg("qemu-system-arm")
        .args([
            "-machine",
            b.machine,
            "-cpu",
            b.cpu,
            "-nographic",
            "-icount",
            "shift=7",
        ])
        .args(["-semihosting-config", "enable=on,target=native", "-kernel"])
        .arg(elf))?;
    if !q.status.success() {
        return Err(Error::Run {
            program: format!("qemu-system-arm ({})", b.key),
            reason: q.status.to_string(),
        });
    }
    Ok(String::from_utf8_lossy(&q.stdout).into_owned())
}

/// The stream firmware's counts, per configuration, in instructions, with
/// the input of each maximum (the stream replayed on the host).
fn stream_runs(b: &Board, elf: &Path) -> Result<Vec<crate::ci::avr::StreamRun>, Error> {
    use crate::ci::avr::{Percentiles, StreamRun};
    let text = qemu(b, elf)?;
    if !text.contains(gait_golden::protocol::END) {
        return Err(Error::Check(format!(
            "{} stream: the firmware did not finish",
            b.key
        )));
    }
    let mut calibration = (0u64, 1u64);
    let mut sections: Vec<[Vec<u64>; 4]> = Vec::new();
    let mut same = Vec::new();
    for l in text.lines() {
        let f: Vec<&str> = l.split(' ').collect();
        let num = |i: usize| f.get(i).and_then(|v| v.parse::<u64>().ok()).unwrap_or(0);
        if l.starts_with("# stream ") {
            sections.push(Default::default());
            same.push(true);
            continue;
        }
        let counted = f
            .first()
            .is_some_and(|t| t.len() == 1 && t.starts_with(COUNTS));
        let slot = match (counted, f.get(1).copied()) {
            (true, Some(counts::CALIBRATE)) => {
                calibration = (num(2), num(3).max(1));
                None
            }
            (true, Some(counts::PLAN)) => Some(0),
            (true, Some(counts::TICK)) => Some(1),
            (true, Some(counts::PLANNING_TICK)) => Some(2),
            (true, Some(counts::SPREAD_TICK)) => {
                if let Some(s) = same.last_mut() {
                    *s &= num(3) == 1;
                }
                Some(3)
            }
            _ => None,
        };
        if let (Some(k), Some(s)) = (slot, sections.last_mut()) {
            s[k].push(num(2));
        }
    }
    let counted =
        |v: &[u64]| -> Vec<u64> { v.iter().map(|n| instructions(*n, calibration)).collect() };
    let mut out = Vec::new();
    for (k, s) in sections.iter().enumerate() {
        let name = gait_golden::stream::CONFIGS.get(k).map_or("?", |c| c.0);
        let labels = crate::ci::avr::stream_schedule(k, gait_golden::stream::PLANS[k]);
        let (plans, ticks, planning) = (counted(&s[0]), counted(&s[1]), counted(&s[2]));
        out.push(StreamRun {
            name,
            worst_plan: crate::ci::avr::worst(&plans, &labels.plans),
            worst_tick: crate::ci::avr::worst(&ticks, &labels.ticks),
            plan_cycles: Percentiles::of(&plans),
            plans: plans.clone(),
            tick_cycles: Percentiles::of(&ticks),
            planning_tick_cycles: Percentiles::of(&planning),
            spread_tick_cycles: Percentiles::of(&counted(&s[3])),
            spread_same: same[k] && !s[3].is_empty(),
            planned: labels.plans.len(),
        });
    }
    Ok(out)
}

/// Builds and runs one board.
pub fn board(
    b: &Board,
    counts: &crate::ci::bound::PlanCounts,
    max_products: u32,
) -> Result<Outcome, Error> {
    let dir = root().join("xcheck/targets/cortex-m");
    let bin = |name: &str| dir.join(format!("target/{}/release/{name}", b.target));
    build(&dir, b)?;
    let (bt, bd, bb) = sizes("size", &bin("baseline"))?;
    let (t, d, bss) = sizes("size", &bin("embed"))?;
    let elf = bin("golden");
    let nm = run(Command::new("nm").arg(&elf))?;
    let float_symbols = String::from_utf8_lossy(&nm.stdout)
        .lines()
        .filter_map(|l| l.split_whitespace().nth(2))
        .filter(|s| is_float_symbol(s))
        .map(String::from)
        .collect();
    let run = Run::of(&qemu(b, &elf)?);
    let (want, vectors) = expected()?;
    let streams = stream_runs(b, &bin("stream"))?;
    let peer = Run::of(&qemu(b, &bin("f32"))?);
    let f32 = F32Peer {
        matches_host: peer.text == f32_expected()?,
        plan_instructions: Spread::of(peer.plans),
        tick_instructions: Spread::of(peer.ticks),
    };
    let (vt, vd, _) = sizes("size", &bin("validate"))?;
    let validate = Validation {
        flash_bytes: (vt + vd) - (bt + bd),
        run: {
            let v = Run::of(&qemu(b, &bin("validate"))?);
            match v.validate {
                Some((n, true)) => (n, v.stack.0),
                _ => {
                    return Err(Error::Check(format!(
                        "{}: the validate firmware did not accept Drake",
                        b.key
                    )))
                }
            }
        },
    };
    let plan_bound = crate::ci::bound::of_chip(counts, &run.plans, &streams, max_products);
    Ok(Outcome {
        key: b.key,
        bit_exact: run.text == want,
        vectors,
        float_symbols,
        plan_instructions: Spread::of(run.plans),
        tick_instructions: Spread::of(run.ticks),
        planning_tick_instructions: Spread::of(run.planning),
        pose_instructions: Spread::of(run.poses),
        spread_matches: run.spread_same
            && !run.spread.is_empty()
            && streams.iter().all(|s| s.spread_same),
        spread_tick_instructions: Spread::of(run.spread),
        spread_walker_bytes: run.sizes.2,
        flash_bytes: (t + d) - (bt + bd),
        ram_bytes: (d + bss) - (bd + bb),
        walker_bytes: run.sizes.0,
        gait_bytes: run.sizes.1,
        stack_bytes: run.stack.0,
        stack_room: run.stack.1,
        streams,
        plan_bound,
        f32,
        validate,
    })
}

/// Runs every board; `Err` only when one cannot be built or run.
pub fn cortex_m_all(
    counts: &crate::ci::bound::PlanCounts,
    max_products: u32,
) -> Result<Vec<Outcome>, Error> {
    let mut all = Vec::new();
    for b in &BOARDS {
        let o = board(b, counts, max_products)?;
        println!(
            "targets: {} bit_exact={} vectors={} float symbols={} plan {:?} tick {:?} planning tick {:?} pose {:?} instructions, engine flash {} B, RAM {} B, walker {} B, golden stack {} B; f32 reference matches host={} plan {:?} tick {:?}",
            o.key,
            o.bit_exact,
            o.vectors,
            o.float_symbols.len(),
            o.plan_instructions,
            o.tick_instructions,
            o.planning_tick_instructions,
            o.pose_instructions,
            o.flash_bytes,
            o.ram_bytes,
            o.walker_bytes,
            o.stack_bytes,
            o.f32.matches_host,
            o.f32.plan_instructions,
            o.f32.tick_instructions
        );
        all.push(o);
    }
    if let Some(o) = all.iter().find(|o| o.stack_bytes >= o.stack_room) {
        return Err(Error::Check(format!(
            "{}: the golden firmware's stack reached its statics ({} B of {} B)",
            o.key, o.stack_bytes, o.stack_room
        )));
    }
    if all.iter().all(|o| {
        o.bit_exact && o.spread_matches && o.float_symbols.is_empty() && o.f32.matches_host
    }) {
        Ok(all)
    } else {
        Err(Error::Check(
            "a Cortex-M firmware differs from the golden vectors or links float routines, or the f32 reference's from the host's".into(),
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Counts become instructions by the calibration loop's ratio (here 2
    /// SysTick ticks per 1,000 instructions, rounded to nearest), and the
    /// other lines are kept as printed.
    #[test]
    fn a_runs_counts_are_calibrated_and_its_lines_kept() {
        let r = Run::of(
            "# demo\nC calibrate 2 1000\nC plan 7\nC tick 1\np 00\nC stack 40 80\nC validate 4 1\n",
        );
        assert_eq!(r.text, "# demo\np 00\n");
        assert_eq!((r.plans, r.ticks), (vec![3500], vec![500]));
        assert_eq!(r.stack, (40, 80));
        assert_eq!(r.validate, Some((2000, true)));
    }
}

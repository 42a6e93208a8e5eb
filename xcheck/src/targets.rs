//! The firmware runs: build `xcheck/targets/cortex-m` for the Cortex-M0
//! (QEMU `microbit`) and Cortex-M3 (QEMU `lm3s6965evb`), run them, and
//! compare what they print with the committed golden vectors, byte for
//! byte; check the ELF for soft-float routines.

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
pub const BOARDS: [Board; 2] = [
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
];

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
}

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// The expected output: every golden file, as the firmware prints them.
pub fn expected() -> Result<(String, usize), String> {
    let dir = root().join("gait-golden/vectors");
    let mut s = String::new();
    let names = ["demo", "long-turn", "start-stop-reverse", "limits"];
    for n in names {
        s.push_str(&format!("# {n}\n"));
        s.push_str(
            &std::fs::read_to_string(dir.join(format!("{n}.txt")))
                .map_err(|e| format!("{n}: {e}"))?,
        );
    }
    s.push_str("# end\n");
    Ok((s, names.len()))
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

fn run(cmd: &mut Command) -> Result<std::process::Output, String> {
    cmd.output()
        .map_err(|e| format!("{:?}: {e}", cmd.get_program()))
}

/// Builds and runs one board.
pub fn board(b: &Board) -> Result<Outcome, String> {
    let dir = root().join("xcheck/targets/cortex-m");
    let out = run(Command::new("cargo").current_dir(&dir).args([
        "build",
        "--release",
        "--target",
        b.target,
        "--features",
        b.feature,
    ]))?;
    if !out.status.success() {
        return Err(format!(
            "{}: build failed\n{}",
            b.key,
            String::from_utf8_lossy(&out.stderr)
        ));
    }
    let elf = dir.join(format!("target/{}/release/gait-target-cortex-m", b.target));
    let nm = run(Command::new("nm").arg(&elf))?;
    let float_symbols = String::from_utf8_lossy(&nm.stdout)
        .lines()
        .filter_map(|l| l.split_whitespace().nth(2))
        .filter(|s| is_float_symbol(s))
        .map(String::from)
        .collect();
    let q = run(Command::new("timeout")
        .arg("600")
        .arg("qemu-system-arm")
        .args(["-machine", b.machine, "-cpu", b.cpu, "-nographic"])
        .args(["-semihosting-config", "enable=on,target=native", "-kernel"])
        .arg(&elf))?;
    if !q.status.success() {
        return Err(format!("{}: qemu exited with {}", b.key, q.status));
    }
    let (want, vectors) = expected()?;
    let got = String::from_utf8_lossy(&q.stdout);
    Ok(Outcome {
        key: b.key,
        bit_exact: got == want,
        vectors,
        float_symbols,
    })
}

/// Runs every board; `Err` when one does not match or links float code.
pub fn cortex_m() -> Result<Vec<Outcome>, String> {
    let mut all = Vec::new();
    for b in &BOARDS {
        let o = board(b)?;
        println!(
            "targets: {} bit_exact={} vectors={} float symbols={}",
            o.key,
            o.bit_exact,
            o.vectors,
            o.float_symbols.len()
        );
        all.push(o);
    }
    if all
        .iter()
        .all(|o| o.bit_exact && o.float_symbols.is_empty())
    {
        Ok(all)
    } else {
        Err("a Cortex-M firmware differs from the golden vectors or links float routines".into())
    }
}

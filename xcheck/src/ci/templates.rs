//! The template firmwares a user copies (`xcheck/targets/templates`):
//! each builds for its chip (RP2040, Cortex-M0+; STM32F4, Cortex-M4F), and
//! the STM32F4 one, linked for QEMU's `mps2-an386` (a Cortex-M4), walks
//! there: the servo positions it prints at every tick are the host's, bit
//! for bit.

use crate::ci::Error;
use gait_fixed::{Command, Phase, Walker};
use std::path::{Path, PathBuf};
use std::process::Command as Process;

/// The templates, each a directory under `xcheck/targets/templates` with
/// its target in `.cargo/config.toml`, and where its release ELF lands.
const TEMPLATES: [(&str, &str); 2] = [
    (
        "rp2040",
        "target/thumbv6m-none-eabi/release/gait-template-rp2040",
    ),
    (
        "stm32f4",
        "target/thumbv7em-none-eabihf/release/gait-template-stm32f4",
    ),
];

/// The Rust targets the templates build for.
pub const TARGETS: [&str; 2] = ["thumbv6m-none-eabi", "thumbv7em-none-eabihf"];

fn dir(name: &str) -> PathBuf {
    crate::ci::targets::root()
        .join("xcheck/targets/templates")
        .join(name)
}

fn cargo_build(dir: &Path, features: &[&str]) -> Result<(), Error> {
    let out = Process::new("cargo")
        .current_dir(dir)
        .args(["build", "--release"])
        .args(features)
        .output()
        .map_err(|e| Error::Run {
            program: "cargo".into(),
            reason: e.to_string(),
        })?;
    if out.status.success() {
        Ok(())
    } else {
        Err(Error::Build {
            what: dir.display().to_string(),
            output: String::from_utf8_lossy(&out.stderr).into_owned(),
        })
    }
}

/// The lines the STM32F4 template prints, replayed on the host: its walk
/// (0.1 m/s forward from standing for 120 ticks, then a stop until the
/// robot stands, as its `main` does), one `S` line of the twelve servo
/// positions a tick.
pub fn expected() -> String {
    let Ok(gait) = gait_fixed::Config::drake().validate() else {
        return String::new();
    };
    let gait = &gait;
    let mut walker = Walker::new(gait);
    let forward = fixed::types::I16F16::from_bits(6554);
    let zero = fixed::types::I16F16::ZERO;
    let mut out = String::new();
    if walker.command(Command::new(forward, zero, zero)).is_err() || walker.start().is_err() {
        return out;
    }
    let mut ticks = 0u32;
    loop {
        let tick = walker.tick();
        out.push('S');
        for p in gait.pose(&tick.sample).servo {
            out.push_str(&format!(" {p}"));
        }
        out.push('\n');
        ticks += 1;
        if ticks == 120 && walker.stop().is_err() {
            return out;
        }
        if ticks > 120 && walker.phase() == Phase::Standing {
            return out;
        }
    }
}

/// Builds every template (printing its flash and static RAM), then the
/// STM32F4 one for QEMU, runs it and compares its lines with
/// [`expected`].
pub fn command() -> Result<(), Error> {
    for (name, elf) in TEMPLATES {
        cargo_build(&dir(name), &[])?;
        let (text, data, bss) = crate::ci::targets::sizes("size", &dir(name).join(elf))?;
        println!(
            "ci: template {name} builds: {text} B of flash, {} B of static RAM",
            data + bss
        );
    }
    let stm32 = dir("stm32f4");
    cargo_build(&stm32, &["--features", "qemu"])?;
    let elf = stm32.join(TEMPLATES[1].1);
    let q = Process::new("timeout")
        .arg("120")
        .arg("qemu-system-arm")
        .args(["-machine", "mps2-an386", "-nographic"])
        .args(["-semihosting-config", "enable=on,target=native", "-kernel"])
        .arg(&elf)
        .output()
        .map_err(|e| Error::Run {
            program: "qemu-system-arm (mps2-an386)".into(),
            reason: e.to_string(),
        })?;
    if !q.status.success() {
        return Err(Error::Run {
            program: "qemu-system-arm (mps2-an386)".into(),
            reason: q.status.to_string(),
        });
    }
    let got = String::from_utf8_lossy(&q.stdout);
    let want = expected();
    if got != want {
        let first = got
            .lines()
            .zip(want.lines())
            .position(|(a, b)| a != b)
            .unwrap_or(got.lines().count().min(want.lines().count()));
        return Err(Error::Check(format!(
            "the STM32F4 template in QEMU differs from the host at tick {first} ({} lines, {} expected)",
            got.lines().count(),
            want.lines().count()
        )));
    }
    println!(
        "ci: template stm32f4 walks in QEMU mps2-an386, {} ticks bit-exact",
        want.lines().count()
    );
    Ok(())
}

#[cfg(test)]
mod tests {
    /// The replayed walk is the template's: 120 ticks walking, then the
    /// stop's, twelve positions a line.
    #[test]
    fn the_replayed_walk_walks_then_stands() {
        let lines: Vec<_> = super::expected().lines().map(str::to_owned).collect();
        assert!(lines.len() > 120 && lines.len() < 400, "{}", lines.len());
        assert!(lines.iter().all(|l| l.split(' ').count() == 13));
        assert_ne!(lines[0], lines[60]);
    }

    /// `cargo xcheck ci`'s templates step alone (it builds three
    /// firmwares and runs QEMU): `cargo test -p xcheck --lib templates --
    /// --ignored`.
    #[test]
    #[ignore]
    fn the_templates_build_and_walk_in_qemu() {
        super::command().unwrap();
    }
}

//! `cargo xcheck <command>`: the project's tools.

use clap::{Parser, Subcommand};
use std::path::PathBuf;
use std::process::ExitCode;
use xcheck::walk::EngineKind;

#[derive(Parser)]
#[command(name = "xcheck", about = "Tools and checks of the gait engines")]
struct Cli {
    #[command(subcommand)]
    command: Cmd,
}

#[derive(Subcommand)]
enum Cmd {
    /// Walk a scenario and write footsteps, trajectories and plots.
    Walk {
        /// Scenario file (TOML); the built-in demo when absent.
        scenario: Option<PathBuf>,
        /// Which engine walks.
        #[arg(long, value_enum, default_value = "f64")]
        engine: EngineKind,
        /// Output folder.
        #[arg(long, default_value = "target/walk")]
        out: PathBuf,
    },
    /// Measure gait-fixed against gait-f64 and check the error budget.
    Report {
        /// Output folder.
        #[arg(long, default_value = "target/xcheck")]
        out: PathBuf,
        /// Also build and run the firmware on the chips: Cortex-M0 and M3 in
        /// QEMU, the ATmega2560 in simavr (`cargo xcheck ci` installs what
        /// they need).
        #[arg(long)]
        targets: bool,
        /// Write this run's figures into xcheck/baseline.json instead of
        /// failing on a regression (for a change that means it).
        #[arg(long)]
        update_baseline: bool,
    },
    /// Run every cargo-fuzz target for a bounded time.
    Fuzz {
        /// Seconds per target (default: GAIT_FUZZ_SECONDS or 60).
        #[arg(long)]
        seconds: Option<u64>,
    },
    /// Where the AVR firmware's cycles go: per function, inside plans,
    /// ticks and planning ticks (simavr, counted per program address).
    Profile {
        /// Functions to list per kind.
        #[arg(long, default_value_t = 15)]
        rows: usize,
    },
    /// Check an AVR firmware for functions that read stack-passed
    /// arguments, which rustc reads one byte off on 3-byte-PC chips
    /// (ATmega2560/2561). Fails when it finds one.
    AvrLint {
        /// The firmware's ELF.
        elf: PathBuf,
    },
    /// Run every check CI runs: format, lints, tests, fuzz, report, targets.
    Ci,
}

/// Writes `text` to stdout. A closed pipe (`| head`) is the reader's
/// choice and ends the program quietly; any other failure is an error.
fn print(text: &str) -> Result<(), String> {
    use std::io::Write;
    let mut out = std::io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
        Ok(()) => Ok(()),
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => std::process::exit(0),
        Err(e) => Err(format!("stdout: {e}")),
    }
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Cmd::Walk {
            scenario,
            engine,
            out,
        } => xcheck::walk::walk(scenario, engine, &out)
            .map_err(|e| e.to_string())
            .and_then(|(_, text)| print(&text)),
        Cmd::Report {
            out,
            targets,
            update_baseline,
        } => xcheck::crosscheck::report::command(&out, targets, update_baseline)
            .map_err(|e| e.to_string()),
        Cmd::Fuzz { seconds } => {
            xcheck::ci::fuzz::command(seconds.unwrap_or_else(xcheck::ci::fuzz::seconds_from_env))
                .map_err(|e| e.to_string())
        }
        Cmd::Profile { rows } => xcheck::ci::avr::profile_command(rows).map_err(|e| e.to_string()),
        Cmd::AvrLint { elf } => xcheck::ci::avr::lint_command(&elf).map_err(|e| e.to_string()),
        Cmd::Ci => xcheck::ci::run().map_err(|e| e.to_string()),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}

//! `cargo xcheck ci`: the one test command. It installs what is missing
//! (rustup components and targets, Debian packages when run as root), then
//! runs each step with a line before and after and a summary at the end.
//! A failing step fails the run, but later steps still run, so one run
//! shows every problem.
//!
//! Property-test cases: `GAIT_PROPTEST_CASES` (default 48 per property);
//! report cases: `GAIT_REPORT_CASES` (default 300 per class); fuzzing:
//! `GAIT_FUZZ_SECONDS` per target (default 60).

pub mod avr;
pub mod bound;
pub mod fuzz;
pub mod targets;
pub mod templates;

use std::fmt;
use std::path::PathBuf;

/// Why a step of the chips' runs or of CI failed.
#[derive(Clone, Debug, PartialEq)]
pub enum Error {
    /// A tool is missing and could not be installed: the command to run.
    Missing(String),
    /// A build failed: what, and the compiler's output.
    Build {
        /// What was built.
        what: String,
        /// What the compiler said.
        output: String,
    },
    /// A program could not be started, or failed: which, and why.
    Run {
        /// The program.
        program: String,
        /// Its status or error, and output.
        reason: String,
    },
    /// A file could not be read or written.
    Io {
        /// The file.
        path: PathBuf,
        /// The error.
        reason: String,
    },
    /// A program's output could not be read (a marker log, a size table).
    Parse(String),
    /// A check failed: a firmware differs from the vectors, a fuzz target
    /// found a crash, a step of the run failed.
    Check(String),
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::Missing(run) => write!(f, "missing: run `{run}`"),
            Error::Build { what, output } => write!(f, "{what}: build failed\n{output}"),
            Error::Run { program, reason } => write!(f, "{program}: {reason}"),
            Error::Io { path, reason } => write!(f, "{}: {reason}", path.display()),
            Error::Parse(m) | Error::Check(m) => f.write_str(m),
        }
    }
}

impl std::error::Error for Error {}

impl Error {
    /// The error of a file operation on `path`.
    pub fn io(path: impl Into<PathBuf>, e: impl fmt::Display) -> Error {
        Error::Io {
            path: path.into(),
            reason: e.to_string(),
        }
    }
}

use std::process::Command;
use std::time::Instant;

enum Work {
    Run(&'static str, Vec<&'static str>),
    Call(fn() -> Result<(), Error>),
}

struct Step {
    name: &'static str,
    work: Work,
}

fn succeeds(program: &str, args: &[&str]) -> bool {
    Command::new(program)
        .args(args)
        .output()
        .map(|o| o.status.success())
        .unwrap_or(false)
}

fn is_root() -> bool {
    Command::new("id")
        .arg("-u")
        .output()
        .map(|o| String::from_utf8_lossy(&o.stdout).trim() == "0")
        .unwrap_or(false)
}

/// Installs what the steps need, saying what it installed.
fn ensure_tools() -> Result<(), Error> {
    for (probe, component) in [("fmt", "rustfmt"), ("clippy", "clippy")] {
        if !succeeds("cargo", &[probe, "--version"]) {
            println!("ci: installing rustup component {component}");
            if !succeeds("rustup", &["component", "add", component]) {
                return Err(Error::Missing(format!("rustup component add {component}")));
            }
        }
    }
    let installed = Command::new("rustup")
        .args(["target", "list", "--installed"])
        .output()
        .map(|o| String::from_utf8_lossy(&o.stdout).into_owned())
        .unwrap_or_default();
    let mut targets: Vec<&str> = crate::ci::targets::BOARDS
        .iter()
        .map(|b| b.target)
        .collect();
    targets.extend(crate::ci::templates::TARGETS);
    targets.sort_unstable();
    targets.dedup();
    for target in targets {
        if !installed.lines().any(|l| l.trim() == target) {
            println!("ci: installing rustup target {target}");
            if !succeeds("rustup", &["target", "add", target]) {
                return Err(Error::Missing(format!("rustup target add {target}")));
            }
        }
    }
    // The AVR firmware builds core from source with nightly.
    let nightly_src = Command::new("rustup")
        .args(["component", "list", "--toolchain", "nightly", "--installed"])
        .output()
        .map(|o| String::from_utf8_lossy(&o.stdout).contains("rust-src"))
        .unwrap_or(false);
    if !nightly_src {
        println!("ci: installing rustup component rust-src for nightly");
        if !succeeds(
            "rustup",
            &["component", "add", "rust-src", "--toolchain", "nightly"],
        ) {
            return Err(Error::Missing(
                "rustup component add rust-src --toolchain nightly".into(),
            ));
        }
    }
    // (shell probe, Debian package): QEMU and binutils for Cortex-M; the
    // AVR linker and libc, and libsimavr for the AVR runner.
    let missing: Vec<&str> = [
        ("command -v qemu-system-arm", "qemu-system-arm"),
        ("command -v nm", "binutils"),
        ("command -v avr-gcc && command -v avr-objdump", "gcc-avr"),
        ("test -f /usr/lib/avr/include/avr/io.h", "avr-libc"),
        ("test -f /usr/include/simavr/sim_avr.h", "libsimavr-dev"),
        ("command -v gcc", "gcc"),
    ]
    .iter()
    .filter(|(probe, _)| !succeeds("sh", &["-c", probe]))
    .map(|(_, pkg)| *pkg)
    .collect();
    if !missing.is_empty() {
        if !is_root() {
            return Err(Error::Missing(format!(
                "sudo apt-get install -y {}",
                missing.join(" ")
            )));
        }
        println!("ci: installing Debian packages {}", missing.join(" "));
        let _ = Command::new("apt-get").arg("update").output();
        let ok = Command::new("apt-get")
            .args(["install", "-y"])
            .args(&missing)
            .env("DEBIAN_FRONTEND", "noninteractive")
            .status()
            .map(|s| s.success())
            .unwrap_or(false);
        if !ok {
            return Err(Error::Run {
                program: "apt-get".into(),
                reason: format!("install -y {} failed", missing.join(" ")),
            });
        }
    }
    Ok(())
}

fn fuzz() -> Result<(), Error> {
    crate::ci::fuzz::command(crate::ci::fuzz::seconds_from_env())
}

fn templates() -> Result<(), Error> {
    crate::ci::templates::command()
}

fn report() -> Result<(), Error> {
    crate::crosscheck::report::command(std::path::Path::new("target/xcheck"), true, false)
        .map_err(|e| Error::Check(e.to_string()))
}

/// Runs every step.
pub fn run() -> Result<(), Error> {
    ensure_tools()?;
    let steps = vec![
        Step {
            name: "format",
            work: Work::Run("cargo", vec!["fmt", "--all", "--", "--check"]),
        },
        Step {
            name: "clippy",
            work: Work::Run(
                "cargo",
                vec![
                    "clippy",
                    "--workspace",
                    "--all-targets",
                    "--",
                    "-D",
                    "warnings",
                ],
            ),
        },
        Step {
            name: "tests",
            work: Work::Run("cargo", vec!["test", "--workspace", "--release"]),
        },
        Step {
            name: "fuzz",
            work: Work::Call(fuzz),
        },
        Step {
            name: "templates",
            work: Work::Call(templates),
        },
        Step {
            name: "report",
            work: Work::Call(report),
        },
    ];
    let mut results = Vec::new();
    for s in &steps {
        println!("ci: {} ...", s.name);
        let t = Instant::now();
        let ok = match &s.work {
            Work::Run(p, args) => Command::new(p)
                .args(args)
                .status()
                .map(|st| st.success())
                .unwrap_or(false),
            Work::Call(f) => match f() {
                Ok(()) => true,
                Err(e) => {
                    println!("ci: {}: {e}", s.name);
                    false
                }
            },
        };
        let secs = t.elapsed().as_secs_f64();
        println!(
            "ci: {} {} in {:.0} s",
            s.name,
            if ok { "passed" } else { "FAILED" },
            secs
        );
        results.push((s.name, ok, secs));
    }
    println!("ci: summary");
    for (name, ok, secs) in &results {
        println!(
            "ci:   {:<10} {:<6} {:>6.0} s",
            name,
            if *ok { "ok" } else { "FAILED" },
            secs
        );
    }
    let failed = results.iter().filter(|r| !r.1).count();
    println!("ci: {} passed, {} failed", results.len() - failed, failed);
    if failed == 0 {
        Ok(())
    } else {
        Err(Error::Check(format!("{failed} step(s) failed")))
    }
}

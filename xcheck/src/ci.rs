//! `cargo xcheck ci`: the one test command. Each step prints a line; a
//! summary closes the run; the first failing step fails it (later steps
//! still run, so one run shows every problem).

use std::process::Command;
use std::time::Instant;

/// A step: a name and the command line it runs.
struct Step {
    name: &'static str,
    program: &'static str,
    args: Vec<&'static str>,
    env: Vec<(&'static str, String)>,
}

fn step(name: &'static str, program: &'static str, args: &[&'static str]) -> Step {
    Step {
        name,
        program,
        args: args.to_vec(),
        env: Vec::new(),
    }
}

fn succeeds(program: &str, args: &[&str]) -> bool {
    Command::new(program)
        .args(args)
        .output()
        .map(|o| o.status.success())
        .unwrap_or(false)
}

/// Installs the rustup components the steps need when they are missing.
fn ensure_components() -> Result<(), String> {
    for (probe, component) in [("fmt", "rustfmt"), ("clippy", "clippy")] {
        if succeeds("cargo", &[probe, "--version"]) {
            continue;
        }
        println!("ci: installing rustup component {component}");
        if !succeeds("rustup", &["component", "add", component]) {
            return Err(format!(
                "could not install {component}: run `rustup component add {component}`"
            ));
        }
    }
    Ok(())
}

/// Runs every step.
pub fn run() -> Result<(), String> {
    ensure_components()?;
    let steps = vec![
        step("format", "cargo", &["fmt", "--all", "--", "--check"]),
        step(
            "clippy",
            "cargo",
            &[
                "clippy",
                "--workspace",
                "--all-targets",
                "--",
                "-D",
                "warnings",
            ],
        ),
        step("tests", "cargo", &["test", "--workspace"]),
    ];
    let mut results = Vec::new();
    for s in &steps {
        println!("ci: {} ...", s.name);
        let t = Instant::now();
        let ok = Command::new(s.program)
            .args(&s.args)
            .envs(s.env.iter().map(|(k, v)| (*k, v.as_str())))
            .status()
            .map(|st| st.success())
            .unwrap_or(false);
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
        Err(format!("{failed} step(s) failed"))
    }
}

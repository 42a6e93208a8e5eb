//! `cargo xcheck fuzz`: a bounded run of every cargo-fuzz target (see
//! `fuzz/`), for CI. Each target runs `GAIT_FUZZ_SECONDS` seconds (default
//! 60) from the seed corpora (the golden scenarios and the example scenario
//! files, written by `fuzz/src/seeds.rs`); the executions and seconds go to
//! `target/xcheck/fuzz.json`, which `cargo xcheck report` adds to
//! `report.json` as `fuzz.<target>.execs` and `.seconds`.
//!
//! A long campaign: `cd fuzz && cargo +nightly fuzz run <target> -- -max_total_time=36000 -jobs=2`.

use crate::ci::Error;
use serde_json::{json, Map, Value};
use std::path::{Path, PathBuf};
use std::process::Command;

/// The targets: one per file in `fuzz/fuzz_targets/`, in name order (the
/// ClusterFuzzLite build, `.clusterfuzzlite/build.sh`, builds the same).
pub fn targets() -> Result<Vec<String>, Error> {
    let dir = fuzz_dir().join("fuzz_targets");
    let mut names: Vec<String> = std::fs::read_dir(&dir)
        .map_err(|e| Error::io(&dir, e))?
        .filter_map(|e| {
            let p = e.ok()?.path();
            (p.extension()? == "rs").then(|| p.file_stem()?.to_str().map(String::from))?
        })
        .collect();
    names.sort();
    Ok(names)
}

fn fuzz_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../fuzz")
}

fn ok(cmd: &mut Command) -> bool {
    cmd.status().map(|s| s.success()).unwrap_or(false)
}

/// Installs cargo-fuzz when missing.
pub fn ensure_cargo_fuzz() -> Result<(), Error> {
    if Command::new("cargo")
        .args(["fuzz", "--version"])
        .output()
        .map(|o| o.status.success())
        .unwrap_or(false)
    {
        return Ok(());
    }
    println!("fuzz: installing cargo-fuzz (cargo install cargo-fuzz --locked)");
    if ok(Command::new("cargo").args(["install", "cargo-fuzz", "--locked"])) {
        Ok(())
    } else {
        Err(Error::Missing("cargo install cargo-fuzz --locked".into()))
    }
}

/// Runs every target for `seconds`; returns the JSON of the figures and
/// whether all ran clean.
pub fn run(seconds: u64) -> Result<(Value, bool), Error> {
    ensure_cargo_fuzz()?;
    let dir = fuzz_dir();
    if !ok(Command::new("cargo").current_dir(&dir).args([
        "+nightly",
        "run",
        "-q",
        "--release",
        "--bin",
        "seeds",
    ])) {
        return Err(Error::Run {
            program: "cargo run --bin seeds".into(),
            reason: "could not write the seed corpora".into(),
        });
    }
    let mut all = Map::new();
    let mut clean = true;
    for t in targets()? {
        let t = t.as_str();
        let out = Command::new("cargo")
            .current_dir(&dir)
            .args([
                "+nightly",
                "fuzz",
                "run",
                t,
                "--",
                &format!("-max_total_time={seconds}"),
            ])
            .output()
            .map_err(|e| Error::Run {
                program: "cargo fuzz".into(),
                reason: e.to_string(),
            })?;
        let err = String::from_utf8_lossy(&out.stderr);
        // libFuzzer's closing line: "Done 110983 runs in 61 second(s)".
        let done = err.lines().rev().find(|l| l.starts_with("Done "));
        let (execs, secs) = done
            .and_then(|l| {
                let w: Vec<&str> = l.split_whitespace().collect();
                Some((
                    w.get(1)?.parse::<u64>().ok()?,
                    w.get(4)?.parse::<u64>().ok()?,
                ))
            })
            .unwrap_or((0, 0));
        let passed = out.status.success();
        clean &= passed;
        println!(
            "fuzz: {t}: {execs} executions in {secs} s, {}",
            if passed {
                "clean"
            } else {
                "FOUND A CRASH (see fuzz/artifacts)"
            }
        );
        if !passed {
            for l in err
                .lines()
                .filter(|l| l.contains("panicked") || l.contains("Test unit written"))
            {
                println!("fuzz:   {l}");
            }
        }
        all.insert(
            t.into(),
            json!({ "execs": execs, "seconds": secs, "clean": passed }),
        );
    }
    Ok((Value::Object(all), clean))
}

/// `GAIT_FUZZ_SECONDS`, default 60.
pub fn seconds_from_env() -> u64 {
    std::env::var("GAIT_FUZZ_SECONDS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(60)
}

/// The `fuzz` command: runs, writes `target/xcheck/fuzz.json`.
pub fn command(seconds: u64) -> Result<(), Error> {
    let (v, clean) = run(seconds)?;
    let dir = Path::new("target/xcheck");
    std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
    let path = dir.join("fuzz.json");
    let text = serde_json::to_string_pretty(&v).map_err(|e| Error::io(&path, e))?;
    std::fs::write(&path, text).map_err(|e| Error::io(&path, e))?;
    if clean {
        Ok(())
    } else {
        Err(Error::Check("a fuzz target found a crash".into()))
    }
}

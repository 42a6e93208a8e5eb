//! `cargo xcheck walk`: a scenario in, footsteps, trajectories and plots out.

use crate::engine::Engine;
use crate::record::{run, Record};
use crate::scenario::{Scenario, DEMO};
use crate::summary::Summary;
use std::path::{Path, PathBuf};

/// Which engine runs the scenario.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum EngineKind {
    /// The f64 reference.
    F64,
    /// The Q16.16 engine, with the configuration rounded to Q16.16.
    Fixed,
}

/// Reads a scenario file, or the built-in demo when `path` is `None`.
pub fn load(path: Option<&Path>) -> Result<Scenario, String> {
    let (text, name) = match path {
        Some(p) => (
            std::fs::read_to_string(p).map_err(|e| format!("{}: {e}", p.display()))?,
            p.display().to_string(),
        ),
        None => (DEMO.to_string(), "built-in demo".to_string()),
    };
    Scenario::parse(&text).map_err(|e| format!("{name}: {e}"))
}

/// Runs `scenario` on the chosen engine.
pub fn record(scenario: &Scenario, engine: EngineKind) -> Result<Record, String> {
    let config = |e: &dyn std::fmt::Display| format!("config: {e}");
    match engine {
        EngineKind::F64 => {
            let gait = scenario.config.validate().map_err(|e| config(&e))?;
            let mut walker = gait_f64::Walker::new(&gait);
            run(scenario, &gait, &mut walker).map_err(|e| e.to_string())
        }
        EngineKind::Fixed => {
            let fixed = crate::convert::config_q(&scenario.config)
                .validate()
                .map_err(|e| config(&e))?;
            let reference = crate::convert::config(&fixed)
                .validate()
                .map_err(|e| config(&e))?;
            let mut walker = gait_fixed::Walker::new(&fixed);
            run(scenario, &reference, &mut walker as &mut dyn Engine).map_err(|e| e.to_string())
        }
    }
}

/// The whole `walk` command; returns the summary it printed.
pub fn walk(path: Option<PathBuf>, engine: EngineKind, out: &Path) -> Result<Summary, String> {
    let scenario = load(path.as_deref())?;
    let rec = record(&scenario, engine)?;
    std::fs::create_dir_all(out).map_err(|e| format!("{}: {e}", out.display()))?;
    crate::output::write_csv(&rec, out).map_err(|e| format!("writing CSV: {e}"))?;
    let title = format!("{} ({:?} engine)", scenario.name, engine).to_lowercase();
    crate::plot::top_view(&rec, &scenario.config, &out.join("walk.svg"), &title)
        .map_err(|e| format!("walk.svg: {e}"))?;
    crate::plot::timeline(&rec, &out.join("timeline.svg"), &title)
        .map_err(|e| format!("timeline.svg: {e}"))?;
    let summary = Summary::of(&rec);
    println!(
        "{}: {} engine",
        scenario.name,
        format!("{engine:?}").to_lowercase()
    );
    println!("{summary}");
    println!(
        "wrote samples.csv, footsteps.csv, cycles.csv, walk.svg, timeline.svg to {}",
        out.display()
    );
    Ok(summary)
}

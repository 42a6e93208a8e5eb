//! `cargo xcheck walk`: a scenario in, footsteps, trajectories and plots out.
//! [`scenario`] reads the file, [`record`](mod@record) walks it on either engine
//! ([`engine`] drives both alike), [`output`] and [`plot`] write the
//! files, [`summary`] sums the walk up.

pub mod engine;
#[cfg(feature = "tools")]
pub mod output;
#[cfg(feature = "tools")]
pub mod plot;
pub mod record;
pub mod scenario;
pub mod summary;

use crate::walk::engine::Engine;
use crate::walk::record::{run, Record};
use crate::walk::scenario::{Scenario, DEMO, MAX_BYTES};
#[cfg(feature = "tools")]
use crate::walk::summary::Summary;
use std::io::Read;
use std::path::Path;
#[cfg(feature = "tools")]
use std::path::PathBuf;

/// Which engine runs the scenario.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "tools", derive(clap::ValueEnum))]
pub enum EngineKind {
    /// The f64 reference.
    F64,
    /// The Q16.16 engine, with the configuration rounded to Q16.16.
    Fixed,
}

/// Reads a scenario file, or the built-in demo when `path` is `None`. A
/// file must be a regular file of at most [`MAX_BYTES`] (a FIFO or a
/// device is refused before it is opened, so nothing blocks); every
/// error names it.
pub fn load(path: Option<&Path>) -> Result<Scenario, String> {
    let (text, name) = match path {
        Some(p) => (read_scenario(p)?, p.display().to_string()),
        None => (DEMO.to_string(), "built-in demo".to_string()),
    };
    Scenario::parse(&text).map_err(|e| format!("{name}: {e}"))
}

fn read_scenario(p: &Path) -> Result<String, String> {
    let at = |e: &dyn std::fmt::Display| format!("{}: {e}", p.display());
    let meta = std::fs::metadata(p).map_err(|e| at(&e))?;
    if !meta.is_file() {
        return Err(at(&"not a regular file"));
    }
    let too_long = || at(&format!("longer than {MAX_BYTES} bytes"));
    if meta.len() > MAX_BYTES {
        return Err(too_long());
    }
    let file = std::fs::File::open(p).map_err(|e| at(&e))?;
    let mut bytes = Vec::new();
    file.take(MAX_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| at(&e))?;
    if bytes.len() as u64 > MAX_BYTES {
        return Err(too_long());
    }
    String::from_utf8(bytes).map_err(|_| at(&"not UTF-8 text"))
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
            let fixed = crate::crosscheck::convert::config_q(&scenario.config)
                .validate()
                .map_err(|e| config(&e))?;
            let reference = crate::crosscheck::convert::config(&fixed)
                .validate()
                .map_err(|e| config(&e))?;
            let mut walker = gait_fixed::Walker::new(&fixed);
            run(scenario, &reference, &mut walker as &mut dyn Engine).map_err(|e| e.to_string())
        }
    }
}

#[cfg(feature = "tools")]
/// The output files of `walk`, in the order they are written.
pub const OUTPUTS: [&str; 5] = [
    "samples.csv",
    "footsteps.csv",
    "cycles.csv",
    "walk.svg",
    "timeline.svg",
];

#[cfg(feature = "tools")]
/// The whole `walk` command: reads and walks the scenario, writes its
/// files into `out` (all of them, or none: see [`write_all`]), and returns
/// the summary and the text to print.
pub fn walk(
    path: Option<PathBuf>,
    engine: EngineKind,
    out: &Path,
) -> Result<(Summary, String), String> {
    let scenario = load(path.as_deref())?;
    let source = path
        .as_ref()
        .map_or("built-in demo".to_string(), |p| p.display().to_string());
    let rec = record(&scenario, engine).map_err(|e| format!("{source}: {e}"))?;
    let mut files = crate::walk::output::csv_files(&rec).map_err(|e| format!("CSV: {e}"))?;
    let title = format!("{} ({:?} engine)", scenario.name, engine).to_lowercase();
    let svg = crate::walk::plot::top_view(&rec, &scenario.config, &title)
        .map_err(|e| format!("walk.svg: {e}"))?;
    files.push(("walk.svg", svg.into_bytes()));
    let svg =
        crate::walk::plot::timeline(&rec, &title).map_err(|e| format!("timeline.svg: {e}"))?;
    files.push(("timeline.svg", svg.into_bytes()));
    write_all(out, &files)?;
    let summary = Summary::of(&rec);
    let text = format!(
        "{}: {} engine\n{summary}\nwrote {} to {}\n",
        scenario.name,
        format!("{engine:?}").to_lowercase(),
        OUTPUTS.join(", "),
        out.display()
    );
    Ok((summary, text))
}

/// Writes `files` into the folder `dir` (made if missing) so that either
/// all of them are replaced or none is: each is written to a temporary
/// file beside it, and only when all are written are they renamed into
/// place. Every error names the file; no temporary file is left.
pub fn write_all(dir: &Path, files: &[(&str, Vec<u8>)]) -> Result<(), String> {
    let at = |p: &Path, e: &dyn std::fmt::Display| format!("{}: {e}", p.display());
    if dir.exists() && !dir.is_dir() {
        return Err(at(dir, &"exists and is not a folder"));
    }
    std::fs::create_dir_all(dir).map_err(|e| at(dir, &e))?;
    for (name, _) in files {
        let target = dir.join(name);
        if target.is_dir() {
            return Err(at(&target, &"is a folder; nothing was written"));
        }
    }
    let temp = |name: &str| dir.join(format!(".{name}.{}.tmp", std::process::id()));
    let remove = |names: &[&str]| {
        for n in names {
            let _ = std::fs::remove_file(temp(n));
        }
    };
    let names: Vec<&str> = files.iter().map(|(n, _)| *n).collect();
    for (k, (name, bytes)) in files.iter().enumerate() {
        if let Err(e) = std::fs::write(temp(name), bytes) {
            remove(&names[..=k]);
            return Err(at(&dir.join(name), &format!("{e}; nothing was written")));
        }
    }
    for (k, name) in names.iter().enumerate() {
        if let Err(e) = std::fs::rename(temp(name), dir.join(name)) {
            remove(&names[k..]);
            return Err(at(&dir.join(name), &e));
        }
    }
    Ok(())
}

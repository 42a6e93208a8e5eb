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
use crate::walk::scenario::ScenarioError;
use crate::walk::scenario::{Scenario, DEMO, MAX_BYTES};
#[cfg(feature = "tools")]
use crate::walk::summary::Summary;
use gait_f64::ConfigError;
use std::fmt;
use std::io::Read;
use std::path::Path;
use std::path::PathBuf;

/// Why the walk tool stopped: each names the file or the value at fault.
#[derive(Clone, Debug, PartialEq)]
pub enum Error {
    /// A scenario file could not be read, or is not one (not a regular
    /// file, longer than [`MAX_BYTES`], not UTF-8).
    Read {
        /// The file.
        path: PathBuf,
        /// What went wrong.
        reason: String,
    },
    /// A scenario is malformed, or asks for what the walker refuses.
    Scenario {
        /// The file, or "built-in demo".
        source: String,
        /// Where and why.
        error: ScenarioError,
    },
    /// The scenario's configuration was refused.
    Config(ConfigError),
    /// An output could not be written; nothing was replaced.
    Write {
        /// The file or folder.
        path: PathBuf,
        /// What went wrong.
        reason: String,
    },
    /// An output could not be rendered.
    Render {
        /// The file.
        name: &'static str,
        /// What went wrong.
        reason: String,
    },
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::Read { path, reason } | Error::Write { path, reason } => {
                write!(f, "{}: {reason}", path.display())
            }
            Error::Scenario { source, error } => write!(f, "{source}: {error}"),
            Error::Config(e) => write!(f, "config: {e}"),
            Error::Render { name, reason } => write!(f, "{name}: {reason}"),
        }
    }
}

impl std::error::Error for Error {}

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
pub fn load(path: Option<&Path>) -> Result<Scenario, Error> {
    let (text, source) = match path {
        Some(p) => (read_scenario(p)?, p.display().to_string()),
        None => (DEMO.to_string(), "built-in demo".to_string()),
    };
    Scenario::parse(&text).map_err(|error| Error::Scenario { source, error })
}

fn read_scenario(p: &Path) -> Result<String, Error> {
    let at = |reason: String| Error::Read {
        path: p.to_path_buf(),
        reason,
    };
    let meta = std::fs::metadata(p).map_err(|e| at(e.to_string()))?;
    if !meta.is_file() {
        return Err(at("not a regular file".into()));
    }
    let too_long = || at(format!("longer than {MAX_BYTES} bytes"));
    if meta.len() > MAX_BYTES {
        return Err(too_long());
    }
    let file = std::fs::File::open(p).map_err(|e| at(e.to_string()))?;
    let mut bytes = Vec::new();
    file.take(MAX_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| at(e.to_string()))?;
    if bytes.len() as u64 > MAX_BYTES {
        return Err(too_long());
    }
    String::from_utf8(bytes).map_err(|_| at("not UTF-8 text".into()))
}

/// Runs `scenario` on the chosen engine.
pub fn record(scenario: &Scenario, engine: EngineKind) -> Result<Record, ScenarioRunError> {
    match engine {
        EngineKind::F64 => {
            let gait = scenario
                .config
                .validate()
                .map_err(ScenarioRunError::Config)?;
            let mut walker = gait_f64::Walker::new(&gait);
            run(scenario, &gait, &mut walker).map_err(ScenarioRunError::Scenario)
        }
        EngineKind::Fixed => {
            let fixed = crate::crosscheck::convert::config_q(&scenario.config)
                .validate()
                .map_err(ScenarioRunError::Config)?;
            let reference = crate::crosscheck::convert::config(&fixed)
                .validate()
                .map_err(ScenarioRunError::Config)?;
            let mut walker = gait_fixed::Walker::new(&fixed);
            run(scenario, &reference, &mut walker as &mut dyn Engine)
                .map_err(ScenarioRunError::Scenario)
        }
    }
}

/// Why a scenario could not be walked: its configuration, or a request
/// the walker refused (with the segment's line).
#[derive(Clone, Debug, PartialEq)]
pub enum ScenarioRunError {
    /// The configuration was refused.
    Config(ConfigError),
    /// A request was refused, or the walk runs too long.
    Scenario(ScenarioError),
}

impl fmt::Display for ScenarioRunError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ScenarioRunError::Config(e) => write!(f, "config: {e}"),
            ScenarioRunError::Scenario(e) => e.fmt(f),
        }
    }
}

impl std::error::Error for ScenarioRunError {}

#[cfg(feature = "tools")]
/// The output files of `walk`, in the order they are written.
pub const OUTPUTS: [&str; 7] = [
    "samples.csv",
    "joints.csv",
    "footsteps.csv",
    "cycles.csv",
    "walk.svg",
    "timeline.svg",
    "joints.svg",
];

#[cfg(feature = "tools")]
/// The whole `walk` command: reads and walks the scenario, writes its
/// files into `out` (all of them, or none: see [`write_all`]), and returns
/// the summary and the text to print.
pub fn walk(
    path: Option<PathBuf>,
    engine: EngineKind,
    out: &Path,
) -> Result<(Summary, String), Error> {
    let scenario = load(path.as_deref())?;
    let source = path
        .as_ref()
        .map_or("built-in demo".to_string(), |p| p.display().to_string());
    let rec = record(&scenario, engine).map_err(|e| match e {
        ScenarioRunError::Config(e) => Error::Config(e),
        ScenarioRunError::Scenario(error) => Error::Scenario { source, error },
    })?;
    let render = |name, e: &dyn fmt::Display| Error::Render {
        name,
        reason: e.to_string(),
    };
    let mut files = crate::walk::output::csv_files(&rec).map_err(|e| render("CSV", &e))?;
    let title = format!("{} ({:?} engine)", scenario.name, engine).to_lowercase();
    let svg = crate::walk::plot::top_view(&rec, &scenario.config, &title)
        .map_err(|e| render("walk.svg", &*e))?;
    files.push(("walk.svg", svg.into_bytes()));
    let svg = crate::walk::plot::timeline(&rec, &title).map_err(|e| render("timeline.svg", &*e))?;
    files.push(("timeline.svg", svg.into_bytes()));
    let svg = crate::walk::plot::joints(&rec, &title).map_err(|e| render("joints.svg", &*e))?;
    files.push(("joints.svg", svg.into_bytes()));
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
pub fn write_all(dir: &Path, files: &[(&str, Vec<u8>)]) -> Result<(), Error> {
    let at = |p: &Path, reason: String| Error::Write {
        path: p.to_path_buf(),
        reason,
    };
    if dir.exists() && !dir.is_dir() {
        return Err(at(dir, "exists and is not a folder".into()));
    }
    std::fs::create_dir_all(dir).map_err(|e| at(dir, e.to_string()))?;
    for (name, _) in files {
        let target = dir.join(name);
        if target.is_dir() {
            return Err(at(&target, "is a folder; nothing was written".into()));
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
            return Err(at(&dir.join(name), format!("{e}; nothing was written")));
        }
    }
    for (k, name) in names.iter().enumerate() {
        if let Err(e) = std::fs::rename(temp(name), dir.join(name)) {
            remove(&names[k..]);
            return Err(at(&dir.join(name), e.to_string()));
        }
    }
    Ok(())
}

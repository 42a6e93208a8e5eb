//! Scenario files: a list of segments, each an action and a command.
//!
//! ```toml
//! name = "straight"
//! [config]            # optional: any configuration value
//! cycle_time = 0.5
//! [[segment]]
//! action = "start"    # start, walk (the default), stop or stand
//! forward = 0.1       # m/s; side (m/s) and turn (rad/s) likewise, default 0
//! [[segment]]
//! cycles = 10         # walk and stand need a number of cycles
//! forward = 0.2
//! [[segment]]
//! action = "stop"     # ramps down, stops and runs until standing
//! ```

use gait_f64::{Command, Config, YawSplit};
use serde::Deserialize;
use std::fmt;
use toml::Spanned;

/// The longest a scenario may run, in cycles (bounds the output files).
pub const MAX_CYCLES: u64 = 10_000;

/// A parsed and checked scenario.
#[derive(Clone, Debug)]
pub struct Scenario {
    /// Its name.
    pub name: String,
    /// The configuration it runs with.
    pub config: Config,
    /// The segments, in order.
    pub segments: Vec<Segment>,
}

/// What a segment does.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Action {
    /// Set the command and walk for `cycles`.
    #[default]
    Walk,
    /// Set the command, start, and run the one-cycle start step.
    Start,
    /// Set the command, ask for a stop and run until standing.
    Stop,
    /// Run `cycles` with the command set (standing, if stopped).
    Stand,
}

/// One segment of a scenario.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Segment {
    /// What it does.
    pub action: Action,
    /// How many cycles it runs (walk, stand).
    pub cycles: u32,
    /// The command it sets.
    pub command: Command,
    /// Line of the segment in the file (1-based), for messages.
    pub line: usize,
}

/// A scenario file that could not be used: where and why.
#[derive(Clone, Debug, PartialEq)]
pub struct ScenarioError {
    /// 1-based line, when known.
    pub line: Option<usize>,
    /// What is wrong.
    pub message: String,
}

impl fmt::Display for ScenarioError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.line {
            Some(l) => write!(f, "line {l}: {}", self.message),
            None => f.write_str(&self.message),
        }
    }
}

impl std::error::Error for ScenarioError {}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct File {
    name: Option<String>,
    #[allow(dead_code)]
    description: Option<String>,
    config: Option<Spanned<Overrides>>,
    #[serde(default)]
    segment: Vec<Spanned<RawSegment>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawSegment {
    #[serde(default)]
    action: Action,
    cycles: Option<u32>,
    #[serde(default)]
    forward: f64,
    #[serde(default)]
    side: f64,
    #[serde(default)]
    turn: f64,
}

#[derive(Clone, Copy, Debug, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "lowercase")]
enum Split {
    Quarter,
    Half,
}

macro_rules! overrides {
    ($($field:ident),*) => {
        #[derive(Deserialize, Default)]
        #[serde(deny_unknown_fields)]
        struct Overrides {
            $($field: Option<f64>,)*
            yaw_split: Option<Split>,
        }
        impl Overrides {
            fn apply(&self, c: &mut Config) {
                $(if let Some(v) = self.$field { c.$field = v; })*
                if let Some(s) = self.yaw_split {
                    c.yaw_split = match s { Split::Quarter => YawSplit::Quarter, Split::Half => YawSplit::Half };
                }
            }
        }
    };
}

overrides!(
    com_height,
    gravity,
    omega_factor,
    cycle_time,
    tick,
    foot_separation,
    step_height,
    foot_length,
    foot_width,
    min_foot_gap,
    max_forward,
    max_side,
    max_turn,
    max_forward_change,
    max_side_change,
    max_turn_change
);

fn line_of(text: &str, offset: usize) -> usize {
    text.as_bytes()[..offset.min(text.len())]
        .iter()
        .filter(|&&b| b == b'\n')
        .count()
        + 1
}

impl Scenario {
    /// Parses and checks a scenario file's text.
    ///
    /// ```
    /// let s = xcheck::scenario::Scenario::parse("[[segment]]\naction = \"start\"\n").unwrap();
    /// assert_eq!(s.segments.len(), 1);
    /// let e = xcheck::scenario::Scenario::parse("[[segment]]\ncycles = -1\n").unwrap_err();
    /// assert_eq!(e.line, Some(2));
    /// ```
    pub fn parse(text: &str) -> Result<Scenario, ScenarioError> {
        let file: File = toml::from_str(text).map_err(|e| ScenarioError {
            line: e.span().map(|s| line_of(text, s.start)),
            message: e.message().trim().to_string(),
        })?;
        let mut config = Config::drake();
        if let Some(o) = &file.config {
            o.get_ref().apply(&mut config);
            config.validate().map_err(|e| ScenarioError {
                line: Some(line_of(text, o.span().start)),
                message: format!("config: {e}"),
            })?;
        }
        let mut segments = Vec::with_capacity(file.segment.len());
        let mut total: u64 = 0;
        for (i, raw) in file.segment.iter().enumerate() {
            let line = line_of(text, raw.span().start);
            let r = raw.get_ref();
            let err = |message: String| ScenarioError {
                line: Some(line),
                message: format!("segment {}: {message}", i + 1),
            };
            let command = Command::new(r.forward, r.side, r.turn);
            if let Some(axis) = command.non_finite() {
                return Err(err(format!("{} is not a finite number", axis.name())));
            }
            let cycles = match (r.action, r.cycles) {
                (Action::Walk | Action::Stand, None) => {
                    return Err(err("needs `cycles`".into()));
                }
                (Action::Walk | Action::Stand, Some(n)) => n,
                (Action::Start | Action::Stop, Some(_)) => {
                    return Err(err("start and stop take no `cycles`".into()));
                }
                (Action::Start | Action::Stop, None) => 1,
            };
            total += u64::from(cycles);
            if total > MAX_CYCLES {
                return Err(err(format!("the scenario runs over {MAX_CYCLES} cycles")));
            }
            segments.push(Segment {
                action: r.action,
                cycles,
                command,
                line,
            });
        }
        Ok(Scenario {
            name: file.name.unwrap_or_else(|| "scenario".into()),
            config,
            segments,
        })
    }
}

/// The built-in scenario: the paper's demonstration. Start, walk forward,
/// an S-shaped curve (left then right, Figs. 11-12), a side step, stop,
/// walk backwards, stop.
pub const DEMO: &str = include_str!("../scenarios/demo.toml");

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

use gait_f64::{Command, Config, Field, YawSplit};
use serde::Deserialize;
use std::collections::BTreeMap;
use std::fmt;
use toml::Spanned;

/// The longest a scenario may run, in cycles, its stops' ramps included
/// (bounds the run and the output files).
pub const MAX_CYCLES: u64 = 10_000;

/// The largest scenario file read (bytes): a list of segments that long
/// already runs far past [`MAX_CYCLES`].
pub const MAX_BYTES: u64 = 1 << 20;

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

/// What a segment does: the walker's requests, as the golden scenarios
/// and the cross-check name them. In a file, `action` is `start` (start,
/// then the one-cycle start step), `walk` (the default: walk `cycles`
/// with the command set), `stand` (the same words for a robot that has
/// stopped: the command waits for the next start) or `stop` (ramp down,
/// stop and run until standing).
pub use gait_golden::Action;

/// The action a file names.
fn action(name: &str) -> Option<Action> {
    match name {
        "walk" | "stand" => Some(Action::Walk),
        "start" => Some(Action::Start),
        "stop" => Some(Action::Stop),
        _ => None,
    }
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
    /// Line of the segment's action in the file (1-based; its header when
    /// it has no `action`), for messages.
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
    name: Option<Spanned<String>>,
    #[allow(dead_code)]
    description: Option<String>,
    config: Option<BTreeMap<String, Spanned<Value>>>,
    #[serde(default)]
    segment: Vec<Spanned<RawSegment>>,
}

/// A `[config]` value: a number, or the yaw split's name.
#[derive(Deserialize)]
#[serde(untagged)]
enum Value {
    Number(f64),
    Text(String),
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawSegment {
    action: Option<Spanned<String>>,
    cycles: Option<Spanned<i64>>,
    forward: Option<Spanned<f64>>,
    side: Option<Spanned<f64>>,
    turn: Option<Spanned<f64>>,
}

/// Line numbers of byte offsets, from the line starts found once.
struct Lines(Vec<usize>);

impl Lines {
    fn new(text: &str) -> Lines {
        Lines(
            text.bytes()
                .enumerate()
                .filter(|(_, b)| *b == b'\n')
                .map(|(i, _)| i)
                .collect(),
        )
    }

    /// The 1-based line of `offset`.
    fn of(&self, offset: usize) -> usize {
        self.0.partition_point(|&nl| nl < offset) + 1
    }
}

/// The configuration a `[config]` table gives: Drake's values with its
/// entries in their place; `Err` names the entry's line.
fn configure(
    table: &BTreeMap<String, Spanned<Value>>,
    lines: &Lines,
) -> Result<Config, ScenarioError> {
    let mut config = Config::drake();
    let at = |v: &Spanned<Value>, message: String| ScenarioError {
        line: Some(lines.of(v.span().start)),
        message: format!("config: {message}"),
    };
    for (key, v) in table {
        match (Field::from_name(key), v.get_ref()) {
            (Some(f), Value::Number(n)) => config.set(f, *n),
            (Some(f), Value::Text(_)) => {
                return Err(at(v, format!("{} must be a number", f.name())));
            }
            (None, Value::Text(t)) if key == "yaw_split" => {
                config.yaw_split = YawSplit::from_name(t).ok_or_else(|| {
                    at(
                        v,
                        format!("yaw_split must be \"quarter\" or \"half\", not {t:?}"),
                    )
                })?;
            }
            (None, _) if key == "yaw_split" => {
                return Err(at(v, "yaw_split must be \"quarter\" or \"half\"".into()));
            }
            (None, _) => {
                let names: Vec<_> = Field::ALL.iter().map(|f| f.name()).collect();
                return Err(at(
                    v,
                    format!(
                        "unknown field `{key}`, expected one of {}, yaw_split",
                        names.join(", ")
                    ),
                ));
            }
        }
    }
    if let Err(e) = config.validate() {
        let line = table.get(e.field.name()).map(|v| lines.of(v.span().start));
        return Err(ScenarioError {
            line,
            message: format!("config: {e}"),
        });
    }
    Ok(config)
}

impl Scenario {
    /// Parses and checks a scenario file's text, in time linear in its
    /// length.
    ///
    /// ```
    /// let s = xcheck::walk::scenario::Scenario::parse("[[segment]]\naction = \"start\"\n").unwrap();
    /// assert_eq!(s.segments.len(), 1);
    /// let e = xcheck::walk::scenario::Scenario::parse("[[segment]]\ncycles = -1\n").unwrap_err();
    /// assert_eq!(e.line, Some(2));
    /// ```
    pub fn parse(text: &str) -> Result<Scenario, ScenarioError> {
        let lines = Lines::new(text);
        let file: File = toml::from_str(text).map_err(|e| ScenarioError {
            line: e.span().map(|s| lines.of(s.start)),
            message: e.message().trim().to_string(),
        })?;
        let name = match &file.name {
            Some(n) => {
                // Control characters and U+FFFE/U+FFFF cannot be written in
                // the SVG files' XML.
                let bad = |c: &char| c.is_control() || matches!(c, '\u{FFFE}' | '\u{FFFF}');
                if let Some(c) = n.get_ref().chars().find(bad) {
                    return Err(ScenarioError {
                        line: Some(lines.of(n.span().start)),
                        message: format!("name has a control character ({:?})", c),
                    });
                }
                n.get_ref().clone()
            }
            None => "scenario".into(),
        };
        let config = match &file.config {
            Some(table) => configure(table, &lines)?,
            None => Config::drake(),
        };
        if file.segment.is_empty() {
            return Err(ScenarioError {
                line: None,
                message: "the scenario has no [[segment]]: nothing to walk".into(),
            });
        }
        let mut segments = Vec::with_capacity(file.segment.len());
        let mut total: u64 = 0;
        for (i, raw) in file.segment.iter().enumerate() {
            let r = raw.get_ref();
            let header = lines.of(raw.span().start);
            let line_of =
                |s: Option<std::ops::Range<usize>>| s.map_or(header, |s| lines.of(s.start));
            let err = |line: usize, message: String| ScenarioError {
                line: Some(line),
                message: format!("segment {}: {message}", i + 1),
            };
            let action_line = line_of(r.action.as_ref().map(|a| a.span()));
            let action = match &r.action {
                None => Action::Walk,
                Some(a) => self::action(a.get_ref()).ok_or_else(|| {
                    err(
                        action_line,
                        format!(
                            "action must be start, walk, stand or stop, not {:?}",
                            a.get_ref()
                        ),
                    )
                })?,
            };
            let mut command = [0.0; 3];
            for (k, (name, v)) in [
                ("forward", &r.forward),
                ("side", &r.side),
                ("turn", &r.turn),
            ]
            .into_iter()
            .enumerate()
            {
                if let Some(v) = v {
                    if !v.get_ref().is_finite() {
                        let line = lines.of(v.span().start);
                        return Err(err(line, format!("{name} is not a finite number")));
                    }
                    command[k] = *v.get_ref();
                }
            }
            let cycles = match (action, &r.cycles) {
                (Action::Walk, None) => {
                    return Err(err(action_line, "needs `cycles`".into()));
                }
                (Action::Walk, Some(n)) => {
                    let line = lines.of(n.span().start);
                    match u32::try_from(*n.get_ref()) {
                        Ok(c) if c >= 1 && u64::from(c) <= MAX_CYCLES => c,
                        _ => {
                            return Err(err(
                                line,
                                format!(
                                    "cycles must be from 1 to {MAX_CYCLES}, not {}",
                                    n.get_ref()
                                ),
                            ))
                        }
                    }
                }
                (Action::Start | Action::Stop, Some(n)) => {
                    let line = lines.of(n.span().start);
                    return Err(err(line, "start and stop take no `cycles`".into()));
                }
                (Action::Start | Action::Stop, None) => 1,
            };
            total += u64::from(cycles);
            if total > MAX_CYCLES {
                return Err(err(
                    line_of(r.cycles.as_ref().map(|c| c.span())),
                    format!("the scenario runs over {MAX_CYCLES} cycles"),
                ));
            }
            segments.push(Segment {
                action,
                cycles,
                command: Command::new(command[0], command[1], command[2]),
                line: action_line,
            });
        }
        Ok(Scenario {
            name,
            config,
            segments,
        })
    }
}

/// The built-in scenario: the paper's demonstration. Start, walk forward,
/// an S-shaped curve (left then right, Figs. 11-12), a side step, stop,
/// walk backwards, stop.
pub const DEMO: &str = include_str!("../../scenarios/demo.toml");

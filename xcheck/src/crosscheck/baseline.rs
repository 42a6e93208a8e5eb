//! `xcheck/baseline.json`: the report's figures as last committed, and the
//! regression gate. `cargo xcheck report` compares each figure it measured
//! with its baseline and fails when a cycle, instruction or size figure
//! grew by more than 2 % or an error maximum by more than 10 %; a figure
//! it did not measure (the chips without `--targets`, the errors at
//! another `GAIT_REPORT_CASES`) is not compared. A change that makes a
//! figure worse on purpose updates the file in the same commit
//! (`cargo xcheck report --targets --update-baseline`) and says why.

use serde_json::{json, Map, Value};
use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// The committed baseline.
pub fn path() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("baseline.json")
}

/// What a figure measures, and how much it may grow.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// Cycles, instructions or bytes: 2 %.
    Cost,
    /// An error maximum: 10 %.
    Error,
}

impl Kind {
    /// The growth allowed, as a fraction.
    pub const fn allowed(self) -> f64 {
        match self {
            Kind::Cost => 0.02,
            Kind::Error => 0.10,
        }
    }
}

/// The figures of a report's JSON that the gate compares, by key.
pub fn figures(report: &Value) -> BTreeMap<String, (Kind, f64)> {
    let mut out = BTreeMap::new();
    let cases = report["cases"].as_f64().unwrap_or(0.0);
    if let Some(classes) = report["classes"].as_object() {
        for (class, c) in classes {
            for kind in ["per_cycle", "free_running"] {
                if let Some(qs) = c[kind].as_object() {
                    for (q, v) in qs {
                        if let Some(x) = v["max_lsb"].as_f64() {
                            out.insert(
                                format!("errors.{cases}.{class}.{kind}.{q}_lsb"),
                                (Kind::Error, x),
                            );
                        }
                    }
                }
            }
        }
    }
    if let Some(x) = report["drift"]["max_m"].as_f64() {
        out.insert(format!("errors.{cases}.drift_m"), (Kind::Error, x));
    }
    if let Some(targets) = report["targets"].as_object() {
        for (target, t) in targets {
            if let Some(m) = t.as_object() {
                for (k, v) in m {
                    let spread = k.ends_with("_cycles") || k.ends_with("_instructions");
                    if spread && !k.starts_with("f64_") {
                        for stat in ["median", "max"] {
                            if let Some(x) = v[stat].as_f64() {
                                out.insert(format!("targets.{target}.{k}.{stat}"), (Kind::Cost, x));
                            }
                        }
                    } else if k == "stream" {
                        for (config, runs) in v.as_object().into_iter().flatten() {
                            for (what, p) in runs.as_object().into_iter().flatten() {
                                for stat in ["median", "p99", "max"] {
                                    if let Some(x) = p[stat].as_f64() {
                                        out.insert(
                                            format!(
                                                "targets.{target}.stream.{config}.{what}.{stat}"
                                            ),
                                            (Kind::Cost, x),
                                        );
                                    }
                                }
                            }
                        }
                    } else if k.ends_with("_bytes") && !k.starts_with("f64_") {
                        if let Some(x) = v.as_f64() {
                            out.insert(format!("targets.{target}.{k}"), (Kind::Cost, x));
                        }
                    }
                }
            }
        }
    }
    out
}

/// One figure against its baseline.
#[derive(Clone, Debug, PartialEq)]
pub struct Row {
    /// Its key.
    pub key: String,
    /// What it measures.
    pub kind: Kind,
    /// The committed value, if any.
    pub baseline: Option<f64>,
    /// The value now.
    pub now: f64,
}

impl Row {
    /// The change, as a fraction of the baseline.
    pub fn change(&self) -> Option<f64> {
        self.baseline
            .filter(|b| *b != 0.0)
            .map(|b| (self.now - b) / b)
    }

    /// Whether it grew past what its kind allows.
    pub fn regressed(&self) -> bool {
        match self.baseline {
            Some(b) => self.now > b * (1.0 + self.kind.allowed()) + 1e-12,
            None => false,
        }
    }
}

/// The figures of `report` against those of `baseline` (a baseline
/// file's JSON).
pub fn compare(report: &Value, baseline: &Value) -> Vec<Row> {
    figures(report)
        .into_iter()
        .map(|(key, (kind, now))| Row {
            baseline: baseline["figures"][&key].as_f64(),
            key,
            kind,
            now,
        })
        .collect()
}

/// The baseline file with the figures of `report`, keeping those of
/// `old` that `report` did not measure.
pub fn updated(report: &Value, old: &Value) -> Value {
    let mut m: Map<String, Value> = old["figures"].as_object().cloned().unwrap_or_default();
    for (k, (_, v)) in figures(report) {
        m.insert(k, json!(v));
    }
    json!({
        "about": "The report's figures as last committed; cargo xcheck report fails when a cycle, instruction or size figure grows by more than 2 % or an error maximum by more than 10 %. Update with `cargo xcheck report --targets --update-baseline`, in the commit that changes them, saying why.",
        "figures": Value::Object(m),
    })
}

/// The Markdown table of `rows`: every figure with its baseline and the
/// change, regressions marked.
pub fn markdown(rows: &[Row]) -> String {
    let mut s = String::from(
        "\n## Against the baseline (`xcheck/baseline.json`)\n\nCycles, instructions and bytes may grow by 2 %, error maxima by 10 %.\n\n| figure | baseline | now | change | result |\n| --- | --- | --- | --- | --- |\n",
    );
    for r in rows {
        let base = r
            .baseline
            .map_or("(new)".to_string(), |b| format!("{b:.6}"));
        let change = r
            .change()
            .map_or(String::new(), |c| format!("{:+.2} %", 100.0 * c));
        let result = if r.regressed() {
            "FAIL regression"
        } else {
            "ok"
        };
        let _ = writeln!(
            s,
            "| {} | {base} | {:.6} | {change} | {result} |",
            r.key, r.now
        );
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn growth_past_the_threshold_fails_and_within_it_passes() {
        let report = |plan: f64, err: f64| {
            json!({
                "cases": 900,
                "classes": { "drake": { "per_cycle": { "foot_position": { "max_lsb": err } } } },
                "targets": { "avr": { "plan_cycles": { "min": 1, "median": plan, "max": plan }, "flash_bytes": 1000 } },
            })
        };
        let base = updated(&report(1000.0, 4.0), &Value::Null);
        let rows = compare(&report(1019.0, 4.39), &base);
        assert!(rows.iter().all(|r| !r.regressed()), "{rows:?}");
        let rows = compare(&report(1021.0, 4.0), &base);
        assert_eq!(rows.iter().filter(|r| r.regressed()).count(), 2);
        let rows = compare(&report(1000.0, 4.41), &base);
        assert_eq!(rows.iter().filter(|r| r.regressed()).count(), 1);
        // Better is never a failure, and a figure not in the baseline is new.
        let rows = compare(&report(500.0, 1.0), &json!({ "figures": {} }));
        assert!(rows.iter().all(|r| !r.regressed() && r.baseline.is_none()));
    }
}

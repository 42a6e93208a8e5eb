//! A bound on one plan's cycles (instructions on Cortex-M) for every
//! input, predicted from the host's cost maxima and held against the
//! chips' random streams.
//!
//! The host bounds what a plan counts (`xcheck/budget.toml`, `[cost.plan]`:
//! products, table reads, sine/cosine pairs, for every input). What a
//! chip spends besides them (copies of plans, compares, saturating sums,
//! the reach's square roots) comes with them: each candidate plan and its
//! margins bring their own. So a chip's figure is calibrated on the golden
//! scenarios alone, as the most cycles any golden plan spent per counted
//! product (all its work, over its products), and the bound of every plan
//! is that rate times the most products a plan may count. The random
//! stream (other configurations, commands far over the limits, starts and
//! stops at every phase: inputs the calibration never saw) then tests the
//! prediction: its slowest plan must stay within the bound, or
//! `cargo xcheck report --targets` fails. A plan whose uncounted work grows
//! faster than its products (a new branch the counters do not see) shows
//! there first.
//!
//! The counts per plan come from `xcheck/cost`'s `plan-counts`, which
//! builds gait-fixed with its counters (`gait_fixed::count`), in the
//! firmware's order.

use crate::ci::Error;
use gait_fixed::count::Counts;
use std::process::Command;

/// The counts of every plan the firmware times, by walk: `golden`, then
/// `stream <name>` for each of `gait_golden::stream::CONFIGS`.
pub type PlanCounts = Vec<(String, Vec<Counts>)>;

/// Runs `xcheck/cost`'s `plan-counts` and reads what it prints.
pub fn plan_counts() -> Result<PlanCounts, Error> {
    let out = Command::new("cargo")
        .args([
            "run",
            "--release",
            "-q",
            "-p",
            "xcheck-cost",
            "--bin",
            "plan-counts",
        ])
        .current_dir(crate::ci::targets::root())
        .output()
        .map_err(|e| Error::Run {
            program: "cargo run -p xcheck-cost --bin plan-counts".into(),
            reason: e.to_string(),
        })?;
    if !out.status.success() {
        return Err(Error::Build {
            what: "xcheck-cost plan-counts".into(),
            output: String::from_utf8_lossy(&out.stderr).into_owned(),
        });
    }
    parse(&String::from_utf8_lossy(&out.stdout))
}

/// Reads `plan-counts`' output.
pub fn parse(text: &str) -> Result<PlanCounts, Error> {
    let mut all: PlanCounts = Vec::new();
    for line in text.lines() {
        if let Some(walk) = line.strip_prefix("# ") {
            all.push((walk.to_string(), Vec::new()));
            continue;
        }
        let n: Vec<u32> = line
            .split_whitespace()
            .map(str::parse)
            .collect::<Result<_, _>>()
            .map_err(|_| Error::Parse(format!("plan-counts: bad line {line:?}")))?;
        match (n.as_slice(), all.last_mut()) {
            (&[products, table_reads, sin_cos], Some((_, v))) => v.push(Counts {
                products,
                table_reads,
                sin_cos,
            }),
            _ => return Err(Error::Parse(format!("plan-counts: bad line {line:?}"))),
        }
    }
    Ok(all)
}

/// The plans of `walk`.
pub fn of_walk<'a>(all: &'a PlanCounts, walk: &str) -> &'a [Counts] {
    all.iter()
        .find(|(w, _)| w == walk)
        .map_or(&[], |(_, v)| v.as_slice())
}

/// The bound of a chip whose golden plans took `golden` (cycles or
/// instructions, in the firmware's order) and whose streams are `streams`
/// (each the first [`StreamRun::planned`] plans of its configuration's),
/// for plans of at most `max_products` products.
///
/// [`StreamRun::planned`]: crate::ci::avr::StreamRun::planned
pub fn of_chip(
    counts: &PlanCounts,
    golden: &[u64],
    streams: &[crate::ci::avr::StreamRun],
    max_products: u32,
) -> PlanBound {
    let walks: Vec<(&[u64], &[Counts])> = streams
        .iter()
        .map(|s| {
            let counted = of_walk(counts, &format!("stream {}", s.name));
            (s.plans.as_slice(), &counted[..s.planned.min(counted.len())])
        })
        .collect();
    PlanBound::of((golden, of_walk(counts, "golden")), &walks, max_products)
}

/// A chip's bound on one plan, and how the random streams met it.
#[derive(Debug, Clone, Default)]
pub struct PlanBound {
    /// The most cycles (instructions) a golden plan spent per counted
    /// product.
    pub per_product: f64,
    /// The products of the most a plan may count (budget.toml).
    pub max_products: u32,
    /// The bound: `per_product` times `max_products`, rounded up.
    pub bound: u64,
    /// The slowest golden plan.
    pub golden_max: u64,
    /// The slowest plan of all the streams.
    pub stream_max: u64,
    /// The most cycles per product of a stream plan (the calibration's
    /// figure on inputs it did not see).
    pub stream_per_product: f64,
    /// The most products a stream plan counted.
    pub stream_products: u32,
    /// Whether the spans lined up with the host's counts (the same number
    /// of plans in each walk).
    pub lined_up: bool,
}

impl PlanBound {
    /// Calibrates on `golden` (cycles per plan, with its counts) and holds
    /// `streams` (the same, per walk) to the bound for `max` products.
    pub fn of(
        golden: (&[u64], &[Counts]),
        streams: &[(&[u64], &[Counts])],
        max_products: u32,
    ) -> PlanBound {
        let rate = |(cycles, counts): (&[u64], &[Counts])| {
            cycles
                .iter()
                .zip(counts)
                .map(|(&c, n)| c as f64 / f64::from(n.products.max(1)))
                .fold(0.0, f64::max)
        };
        let per_product = rate(golden);
        let slowest = |v: &[u64]| v.iter().copied().max().unwrap_or(0);
        PlanBound {
            per_product,
            max_products,
            bound: (per_product * f64::from(max_products)).ceil() as u64,
            golden_max: slowest(golden.0),
            stream_max: streams.iter().map(|s| slowest(s.0)).max().unwrap_or(0),
            stream_per_product: streams.iter().map(|&s| rate(s)).fold(0.0, f64::max),
            stream_products: streams
                .iter()
                .flat_map(|s| s.1.iter().map(|c| c.products))
                .max()
                .unwrap_or(0),
            lined_up: golden.0.len() == golden.1.len()
                && !golden.0.is_empty()
                && streams.iter().all(|s| s.0.len() == s.1.len()),
        }
    }

    /// Whether the streams' slowest plan is within the bound, measured on
    /// as many plans as the host counted.
    pub fn holds(&self) -> bool {
        self.lined_up && self.stream_max <= self.bound
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn n(products: u32) -> Counts {
        Counts {
            products,
            table_reads: 0,
            sin_cos: 0,
        }
    }

    #[test]
    fn the_bound_is_the_golden_rate_times_the_most_products() {
        let (gc, gn) = ([1_000, 3_000], [n(10), n(20)]);
        let (sc, sn) = ([4_000, 1_400], [n(30), n(10)]);
        let b = PlanBound::of((&gc, &gn), &[(&sc, &sn)], 100);
        assert_eq!(b.per_product, 150.0);
        assert_eq!(
            (b.bound, b.golden_max, b.stream_max),
            (15_000, 3_000, 4_000)
        );
        assert_eq!((b.stream_per_product, b.stream_products), (140.0, 30));
        assert!(b.holds());
        // A stream plan over the bound, or spans that do not line up with
        // the counts, fail.
        let over = [15_001, 1_400];
        assert!(!PlanBound::of((&gc, &gn), &[(&over, &sn)], 100).holds());
        assert!(!PlanBound::of((&gc, &gn), &[(&sc[..1], &sn)], 100).holds());
    }

    #[test]
    fn a_chip_that_times_fewer_plans_is_held_to_their_counts() {
        let counts = parse("# golden\n10 0 0\n# stream slow\n10 0 0\n90 0 0\n").unwrap();
        let run = |plans: Vec<u64>, planned: usize| crate::ci::avr::StreamRun {
            name: "slow",
            plans,
            planned,
            ..Default::default()
        };
        // One plan timed of two counted: its 1,000 cycles over 10
        // products are the golden rate, within the bound of 100 products.
        let b = of_chip(&counts, &[1_000], &[run(vec![1_000], 1)], 100);
        assert!(b.holds());
        assert_eq!((b.stream_max, b.stream_products), (1_000, 10));
        // A firmware that should have timed both but timed one does not
        // line up; a second plan over the bound fails.
        assert!(!of_chip(&counts, &[1_000], &[run(vec![1_000], 2)], 100).holds());
        let over = run(vec![1_000, 10_001], 2);
        assert!(!of_chip(&counts, &[1_000], &[over], 100).holds());
    }

    #[test]
    fn plan_counts_are_read_by_walk() {
        let all = parse("# golden\n1 2 3\n4 5 6\n# stream fast\n7 8 9\n").unwrap();
        assert_eq!(of_walk(&all, "golden").len(), 2);
        assert_eq!(of_walk(&all, "stream fast")[0].sin_cos, 9);
        assert!(of_walk(&all, "stream slow").is_empty());
        assert!(parse("1 2 3\n").is_err());
        assert!(parse("# golden\n1 2\n").is_err());
    }
}

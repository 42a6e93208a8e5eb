//! The short summary `walk` prints.

use crate::walk::record::Record;
use gait_f64::{Limits, Phase, Support};
use std::collections::BTreeMap;
use std::fmt;

/// Figures of one run.
#[derive(Clone, Debug, PartialEq)]
pub struct Summary {
    /// Cycles planned.
    pub cycles: usize,
    /// Duration (s).
    pub duration: f64,
    /// Length of the COM path through the cycle ends (m).
    pub distance: f64,
    /// Largest distance from the start (m).
    pub farthest: f64,
    /// Straight-line distance from start to end (m).
    pub displacement: f64,
    /// Sum of the cycles' turns (rad).
    pub turn: f64,
    /// How many plans each limit acted in.
    pub limits: BTreeMap<&'static str, usize>,
    /// Largest distance of the point-mass ZMP from the stance foot centre in
    /// single support (m).
    pub max_zmp_excursion: f64,
    /// Time spent walking (not standing) (s).
    pub moving: f64,
}

impl Summary {
    /// The figures of `rec`.
    pub fn of(rec: &Record) -> Summary {
        let mut limits: BTreeMap<_, _> = Limits::ALL.iter().map(|(_, n)| (*n, 0)).collect();
        let mut distance = 0.0;
        let mut turn = 0.0;
        for (_, p) in &rec.plans {
            distance += (p.end.position - p.start.position).norm();
            turn += p.turn;
            for n in p.limits.names() {
                *limits.entry(n).or_default() += 1;
            }
        }
        let origin = rec
            .samples
            .first()
            .map(|s| s.com.position)
            .unwrap_or_default();
        let mut farthest: f64 = 0.0;
        let mut excursion: f64 = 0.0;
        let mut moving = 0usize;
        for s in &rec.samples {
            farthest = farthest.max((s.com.position - origin).norm());
            let stance = match s.support {
                Support::Left => Some(s.left.position),
                Support::Right => Some(s.right.position),
                Support::Double => None,
            };
            if let Some(p) = stance {
                excursion = excursion.max((s.zmp_point_mass - p).norm());
            }
            moving += usize::from(s.phase != Phase::Standing);
        }
        let end = rec
            .samples
            .last()
            .map(|s| s.com.position)
            .unwrap_or_default();
        Summary {
            cycles: rec.plans.len(),
            duration: rec.samples.len() as f64 * rec.tick,
            distance,
            farthest,
            displacement: (end - origin).norm(),
            turn,
            limits,
            max_zmp_excursion: excursion,
            moving: moving as f64 * rec.tick,
        }
    }
}

impl fmt::Display for Summary {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(f, "cycles        {}", self.cycles)?;
        writeln!(
            f,
            "duration      {:.2} s ({:.2} s moving)",
            self.duration, self.moving
        )?;
        writeln!(
            f,
            "distance      {:.3} m along the path, farthest {:.3} m, net {:.3} m",
            self.distance, self.farthest, self.displacement
        )?;
        writeln!(
            f,
            "turn          {:.3} rad ({:.1} deg)",
            self.turn,
            self.turn.to_degrees()
        )?;
        let acted: Vec<String> = self
            .limits
            .iter()
            .filter(|(_, n)| **n > 0)
            .map(|(k, n)| format!("{k} x{n}"))
            .collect();
        writeln!(
            f,
            "limits        {}",
            if acted.is_empty() {
                "none".into()
            } else {
                acted.join(", ")
            }
        )?;
        write!(
            f,
            "max ZMP       {:.1} mm from the stance foot centre (point-mass omega)",
            self.max_zmp_excursion * 1000.0
        )
    }
}

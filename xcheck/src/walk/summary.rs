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
    /// The smallest margin of the point-mass ZMP inside the support
    /// polygon, and the time it happened (m, s; negative: outside).
    pub worst_zmp_margin: (f64, f64),
    /// The smallest gap between the footprints with both feet down, and
    /// when (m, s; negative: overlapping).
    pub smallest_foot_gap: (f64, f64),
    /// The smallest gap between the footprints while a foot swings, and
    /// when (m, s; negative: overlapping).
    pub smallest_swing_gap: (f64, f64),
    /// The longest stop: the time and the COM's distance from the stop
    /// request to standing (s, m), and how many stops there were.
    pub longest_stop: Option<(f64, f64, usize)>,
    /// The ticks at which a leg's pose was not exact (a foot beyond
    /// reach or an angle beyond its range, clamped), and the first (s).
    pub clamped_poses: (usize, Option<f64>),
    /// The largest knee angle (rad) and when (s).
    pub deepest_knee: (f64, f64),
    /// The fastest joint: the largest change of a joint's angle from one
    /// tick to the next over the tick (rad/s), the joint (its
    /// `joints.csv` column) and the later tick's time (s); none for a
    /// single tick.
    pub fastest_joint: Option<(f64, &'static str, f64)>,
    /// The largest speed of any joint over its limit, tick to tick.
    pub fastest_share: f64,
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
        let lowest = (f64::INFINITY, 0.0);
        let (mut zmp, mut gap, mut swing) = (lowest, lowest, lowest);
        let lower = |worst: &mut (f64, f64), v: f64, t: f64| {
            if v < worst.0 {
                *worst = (v, t);
            }
        };
        for s in &rec.samples {
            let m = rec.walkability(s);
            let t = rec.time(s.tick);
            lower(&mut zmp, m.zmp_margin, t);
            if m.both_down {
                lower(&mut gap, m.foot_gap, t);
            } else {
                lower(&mut swing, m.foot_gap, t);
            }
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
        // Each stop: from its first stopping sample to the first standing one.
        let mut stops: Vec<(f64, f64)> = Vec::new();
        let mut asked = None;
        for s in &rec.samples {
            match (s.phase, asked) {
                (Phase::Stopping, None) => asked = Some(s),
                (Phase::Standing, Some(a)) => {
                    let t = rec.time(s.tick) - rec.time(a.tick);
                    stops.push((t, (s.com.position - a.com.position).norm()));
                    asked = None;
                }
                (Phase::Starting | Phase::Walking, Some(_)) => asked = None,
                _ => {}
            }
        }
        let longest_stop = stops
            .iter()
            .copied()
            .fold(None::<(f64, f64)>, |best, s| match best {
                Some(b) if b.0 >= s.0 => Some(b),
                _ => Some(s),
            })
            .map(|(t, d)| (t, d, stops.len()));
        let mut fastest_joint: Option<(f64, &'static str, f64)> = None;
        let fastest_share = rec
            .samples
            .iter()
            .flat_map(|s| (0..12).map(move |k| rec.speed_share(s, k)))
            .fold(0.0, f64::max);
        for (k, pair) in rec.poses.windows(2).enumerate() {
            let (before, after) = (pair[0].angles(), pair[1].angles());
            let t = rec.time(rec.samples[k + 1].tick);
            for (j, name) in gait_types::JOINT_COLUMNS.iter().enumerate() {
                let speed = (after[j] - before[j]).abs() / rec.tick;
                if fastest_joint.is_none_or(|(v, _, _)| speed > v) {
                    fastest_joint = Some((speed, name, t));
                }
            }
        }
        let mut clamped_poses = (0, None);
        let mut deepest_knee = (f64::MIN, 0.0);
        for (s, pose) in rec.samples.iter().zip(&rec.poses) {
            let t = rec.time(s.tick);
            if !(pose.left.is_exact() && pose.right.is_exact()) {
                clamped_poses.0 += 1;
                clamped_poses.1 = clamped_poses.1.or(Some(t));
            }
            let knee = pose.left.joints.knee.max(pose.right.joints.knee);
            if knee > deepest_knee.0 {
                deepest_knee = (knee, t);
            }
        }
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
            worst_zmp_margin: zmp,
            smallest_foot_gap: gap,
            smallest_swing_gap: swing,
            longest_stop,
            clamped_poses,
            deepest_knee,
            fastest_joint,
            fastest_share,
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
        writeln!(
            f,
            "max ZMP       {:.1} mm from the stance foot centre (point-mass omega)",
            self.max_zmp_excursion * 1000.0
        )?;
        let mm = |(v, t): (f64, f64)| {
            if v.is_finite() {
                format!("{:.1} mm at {t:.3} s", v * 1000.0)
            } else {
                "none".into()
            }
        };
        writeln!(
            f,
            "ZMP margin    {} (smallest; negative: outside the support polygon)",
            mm(self.worst_zmp_margin)
        )?;
        write!(
            f,
            "foot gap      {} with both feet down, {} while one swings (smallest)",
            mm(self.smallest_foot_gap),
            mm(self.smallest_swing_gap)
        )?;
        let (knee, at) = self.deepest_knee;
        let clamped = match self.clamped_poses {
            (0, _) => "every pose within reach and range".to_string(),
            (n, first) => format!(
                "{n} ticks clamped to reach or range, the first at {:.3} s",
                first.unwrap_or_default()
            ),
        };
        write!(
            f,
            "\njoints        {clamped}; deepest knee {knee:.3} rad at {at:.3} s"
        )?;
        if let Some((speed, joint, at)) = self.fastest_joint {
            write!(
                f,
                "\njoint speed   {speed:.2} rad/s at most ({joint} at {at:.3} s, tick to tick); \
                 {:.0} % of its limit at most",
                100.0 * self.fastest_share
            )?;
        }
        if let Some((t, d, n)) = self.longest_stop {
            write!(
                f,
                "\nstop          {t:.2} s and {d:.3} m from the request to standing (the longest of {n})"
            )?;
        }
        Ok(())
    }
}

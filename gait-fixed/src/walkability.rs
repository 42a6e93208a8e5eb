//! Whether a plan can be walked, and how far each rule is from failing:
//! the reference engine's `walkability` (its docs give the reasoning), in
//! Q16.16. The point-mass ZMP inside the foot by the margin at the four
//! step ends; every swing at least the clearance S(delta) = W/2 + g +
//! e(delta) from its stance foot along the stance's across axis, with
//! e(delta) = W/2 cos delta + L/2 |sin delta| while tan |delta| <= L/W and
//! the half diagonal beyond.
//!
//! The legs' reach over the stances and the swings as [`crate::reach`]
//! gives it.
//!
//! Method: the yaw differences' sine and cosine from [`crate::trig`], one
//! rounded product per ZMP offset and per reach, one rounded dot product
//! per distance; the margins differ from the reference engine's by a few
//! LSB, which [`gait_types::WALKABLE_SLACK`] covers where a plan is scaled
//! to an edge. `cargo xcheck report` compares the two engines' decisions.

use crate::gait::Gait;
use crate::math::{add, dot30, mul, mul30, sub};
use crate::plan::{CycleStart, Plan};
use crate::reach::{Path, Stance, Swing};
use crate::trig::turn_units;
use crate::trig::Angle;
use crate::vec2::{Unit, Vec2};
use crate::yaw;
use fixed::types::I16F16;

/// The number of margins of a plan, in the reference engine's order: the
/// ZMP's 16, the clearances' 6, the gaps before the foot-gap clamp, the
/// legs' reach over each stance and where the right foot lifts, and over
/// the swings ([`crate::reach`]), and the joints' speeds
/// ([`crate::joint_speed`]).
pub const RULES: usize = 33;

/// Every rule's margin (m); a rule a plan does not have reads as the
/// largest value.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Margins(pub [I16F16; RULES]);

impl Margins {
    /// No rule: every margin the largest value.
    pub const NONE: Margins = Margins([I16F16::MAX; RULES]);

    /// The smallest margin.
    pub fn least(&self) -> I16F16 {
        self.0.iter().copied().fold(I16F16::MAX, I16F16::min)
    }

    /// Whether every rule holds: a new command must meet its margins.
    pub fn takes(&self) -> bool {
        self.least() >= I16F16::ZERO
    }

    /// Whether the ZMP rules (the first 16) hold within the slack.
    pub fn zmp_keeps(&self) -> bool {
        self.0[..16]
            .iter()
            .all(|m| m.to_bits() >= -gait_types::WALKABLE_SLACK)
    }

    /// Whether the legs' reach rules (the 25th to the 30th) hold within
    /// the slack.
    pub fn reach_keeps(&self) -> bool {
        self.0[24..30]
            .iter()
            .all(|m| m.to_bits() >= -gait_types::WALKABLE_SLACK)
    }

    /// Whether the joint speed rules (from the 31st on) hold within the
    /// slack.
    pub fn joint_speed_keeps(&self) -> bool {
        self.0[30..]
            .iter()
            .all(|m| m.to_bits() >= -gait_types::WALKABLE_SLACK)
    }

    /// Whether every rule holds within [`gait_types::WALKABLE_SLACK`]: a
    /// command kept may lose a few LSB of its margins to rounding from
    /// cycle to cycle.
    pub fn keeps(&self) -> bool {
        self.least().to_bits() >= -gait_types::WALKABLE_SLACK
    }
}

/// The ZMP margins of a stance with `heading` for the COM `offset` from
/// it: along the foot, then across, each on both sides. Always inlined:
/// its 16 bytes of vectors and the array it returns would not fit AVR's
/// argument registers (docs/AVR-TOOLCHAIN.md).
#[inline(always)]
fn zmp(gait: &Gait, offset: Vec2, heading: Unit) -> [I16F16; 4] {
    let share = gait.point_mass_share;
    let along = mul(share, offset.along(heading));
    let across = mul(share, offset.along(heading.left()));
    let [l, w] = gait.zmp_room;
    [sub(l, along), add(l, along), sub(w, across), add(w, across)]
}

/// The heading of the larger yaw difference from `stance` of a foot
/// swinging between yaws `a` and `b`.
fn turned(stance: Angle, a: Angle, b: Angle) -> Unit {
    let (da, db) = (a.minus(stance), b.minus(stance));
    let d = if da.unsigned_abs() >= db.unsigned_abs() {
        da
    } else {
        db
    };
    Unit::of(Angle(d as u32))
}

/// S: the distance along a stance foot's across axis at which a foot
/// turned from it by the angle of `turn` (or less) keeps the gap.
pub fn clearance(gait: &Gait, turn: Unit) -> I16F16 {
    let c = &gait.config;
    let (l, w) = (c.foot_length, c.foot_width);
    let sin = turn.sin.saturating_abs();
    let reach = if mul30(w, sin) <= mul30(l, turn.cos) {
        dot30(w / 2, turn.cos, l / 2, sin)
    } else {
        gait.half_diagonal
    };
    add(add(w / 2, c.min_foot_gap), reach)
}

/// How far `left` is beyond `right` along `across`, less `spacing`.
/// Always inlined, for the same reason as [`zmp`].
#[inline(always)]
fn apart(left: Vec2, right: Vec2, across: Unit, spacing: I16F16) -> I16F16 {
    sub((left - right).along(across), spacing)
}

/// The margins of `plan`, planned from `from`.
pub fn margins(gait: &Gait, from: &CycleStart, plan: &Plan) -> Margins {
    let mut m = Margins::NONE.0;
    let (l, r) = (&plan.left, &plan.right);
    let heading_left = Unit::of(l.yaw);
    let heading_right = if r.yaw == l.yaw {
        heading_left
    } else {
        Unit::of(r.yaw)
    };
    m[0..4].copy_from_slice(&zmp(gait, plan.start.position - l.position, heading_left));
    m[4..8].copy_from_slice(&zmp(gait, plan.mid.position - l.position, heading_left));
    if plan.final_left.is_none() {
        m[8..12].copy_from_slice(&zmp(gait, plan.mid.position - r.position, heading_right));
        m[12..16].copy_from_slice(&zmp(gait, plan.end.position - r.position, heading_right));
    }
    // The right foot swings around the new left stance.
    let across = heading_left.left();
    let around_left = clearance(gait, turned(l.yaw, from.right.yaw, r.yaw));
    m[16] = apart(l.position, from.right.position, across, around_left);
    m[17] = apart(l.position, r.position, across, around_left);
    // The left foot swung around the old right stance.
    let (old_left, old_right) = (&from.left, &from.right);
    let across = Unit::of(old_right.yaw).left();
    let around_old = clearance(gait, turned(old_right.yaw, old_left.yaw, l.yaw));
    m[18] = apart(old_left.position, old_right.position, across, around_old);
    m[19] = apart(l.position, old_right.position, across, around_old);
    // The left foot swings around the new right stance.
    let next_yaw = match &plan.final_left {
        Some(last) => last.yaw,
        None => {
            let end = plan.yaw_start.offset(plan.turn);
            yaw::stance(end, plan.turn, gait.config.yaw_split).0
        }
    };
    let across = heading_right.left();
    let around_right = clearance(gait, turned(r.yaw, l.yaw, next_yaw));
    m[20] = apart(l.position, r.position, across, around_right);
    if let Some(last) = &plan.final_left {
        m[21] = apart(last.position, r.position, across, around_right);
    }
    m[22..24].copy_from_slice(&plan.unclamped_gaps);
    // Each leg over its stance foot, and the right leg where it lifts
    // from the old right stance, the body yawed as the COM (2.3.15).
    let reach = &gait.reach;
    let (quarter, half) = (plan.turn / 4, plan.turn / 2);
    let heading = |units: i32| Unit::of(plan.yaw_start.offset(units));
    let hips = |units: i32| reach.hips(Vec2::ZERO, heading(units));
    let (start, mid) = (&plan.start, &plan.mid);
    let at_quarter = hips(quarter);
    m[24] = reach.stance_margin(&Stance {
        from: *start,
        to: *mid,
        hip: at_quarter[0],
        turn: half,
        sole: l.position,
    });
    let starting = heading(0);
    let at_start = reach.hips(Vec2::ZERO, starting);
    m[25] = reach.margin(start.position + at_start[1], from.right.position);
    m[26] = if plan.final_left.is_none() {
        reach.stance_margin(&Stance {
            from: *mid,
            to: plan.end,
            hip: hips(plan.turn - quarter)[1],
            turn: half,
            sole: r.position,
        })
    } else {
        let [_, right_hip] = reach.hips(mid.position, heading(half));
        reach.margin(right_hip, r.position)
    };
    // Each leg over its swinging foot between lift-off and touch-down
    // (the reference engine's `walkability::swings`).
    let left_path = if from.after_start {
        Path::Start {
            base: from.state.position,
            across: starting.left(),
        }
    } else {
        Path::Pendulum {
            start: from.state,
            pivot: from.right.position,
            back: true,
        }
    };
    // The start step does not turn; a walking cycle before turned by its
    // command's turn.
    let before = if from.after_start {
        0
    } else {
        turn_units(from.command.turn, gait.turn_units_per_rate)
    };
    m[27] = reach.swing_margin(
        gait,
        &Swing {
            from: from.left.position,
            step: l.position - from.left.position,
            hip: at_start[0],
            turn: before,
            path: left_path,
        },
    );
    m[28] = reach.swing_margin(
        gait,
        &Swing {
            from: from.right.position,
            step: r.position - from.right.position,
            hip: at_quarter[1],
            turn: half,
            path: Path::Pendulum {
                start: *start,
                pivot: l.position,
                back: false,
            },
        },
    );
    if let Some(last) = &plan.final_left {
        m[29] = reach.swing_margin(
            gait,
            &Swing {
                from: l.position,
                step: last.position - l.position,
                hip: reach.hips(Vec2::ZERO, heading_right)[0],
                turn: 0,
                path: Path::Stop {
                    base: plan.end.position,
                    across: heading_right.left(),
                },
            },
        );
    }
    m[30..33].copy_from_slice(&crate::joint_speed::plan_margins(gait, from, plan));
    Margins(m)
}

/// The margins of a plan, of the next cycle keeping its command, and of
/// the cycle after that, the command's steady walk (the reference
/// engine's `walkability::Pair`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Pair {
    /// The plan's.
    pub now: Margins,
    /// The next cycle's, keeping the command (none after a stop).
    pub next: Margins,
    /// The cycle's after, the steady walk (none after a stop).
    pub steady: Margins,
}

impl Pair {
    /// Whether a new command may be taken: all three plans meet their
    /// margins.
    pub fn takes(&self) -> bool {
        self.now.takes() && self.next.takes() && self.steady.takes()
    }

    /// Whether the command may be kept: all three within the slack.
    pub fn keeps(&self) -> bool {
        self.now.keeps() && self.next.keeps() && self.steady.keeps()
    }

    /// The plan's own smallest margin.
    pub fn least_now(&self) -> I16F16 {
        self.now.least()
    }

    fn all(&self) -> impl Iterator<Item = I16F16> + '_ {
        self.now
            .0
            .iter()
            .chain(&self.next.0)
            .chain(&self.steady.0)
            .copied()
    }
}

/// The steps of a change of command [`fraction`] counts in (the
/// reference engine's `STEPS`).
pub const STEPS: u32 = 1 << 16;

/// What a scaled change keeps of every margin, in bits: the slack (the
/// reference engine's `reserve`).
const RESERVE: i64 = gait_types::WALKABLE_SLACK as i64;

/// The largest power of two k in 1..=[`STEPS`] (or 0) for which every
/// margin of the three plans, moved linearly from `held` (k = 0) towards
/// `wanted` (k = STEPS), keeps at least the reserve (the reference
/// engine's `fraction`): the rule of least (b - r)/(b - a) by crosswise
/// compares, then the largest rung with STEPS (b - r) >= k (b - a), in
/// 64-bit integers (b - r and b - a below 2^32 in bits, k at most 2^16,
/// so each product is below 2^63); a rule below the reserve at `held`
/// allows no change.
pub fn fraction(held: &Pair, wanted: &Pair) -> u32 {
    let mut worst: Option<(i64, i64)> = None;
    for (b, a) in held.all().zip(wanted.all()) {
        let (b, a) = (i64::from(b.to_bits()), i64::from(a.to_bits()));
        if a >= 0 || b == i64::from(i32::MAX) {
            continue;
        }
        if b < RESERVE {
            return 0;
        }
        let (room, d) = (b - RESERVE, b - a);
        worst = match worst {
            Some((wr, wd)) if wr * d <= room * wd => Some((wr, wd)),
            _ => Some((room, d)),
        };
    }
    let Some((room, d)) = worst else {
        return STEPS;
    };
    // The rungs of the ladder, from the whole change down.
    let mut k = STEPS;
    while k > 0 && i64::from(STEPS) * room < i64::from(k) * d {
        k /= 2;
    }
    k
}

/// `from` moved `k` [`STEPS`] of the way to `to`, per component: bits
/// p + (t - p) k / STEPS, truncated towards p.
pub fn scale(from: crate::Command, to: crate::Command, k: u32) -> crate::Command {
    let axis = |p: I16F16, t: I16F16| {
        let (p, t) = (i64::from(p.to_bits()), i64::from(t.to_bits()));
        let step = (t - p) * i64::from(k);
        let step = if step < 0 { -(-step >> 16) } else { step >> 16 };
        I16F16::from_bits((p + step) as i32)
    };
    crate::Command::new(
        axis(from.forward, to.forward),
        axis(from.side, to.side),
        axis(from.turn, to.turn),
    )
}

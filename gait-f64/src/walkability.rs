//! Whether a plan can be walked: the point-mass ZMP inside its foot by the
//! margin over every stance, and the feet clear of each other, landed and
//! swinging past; and how far each rule is from failing.
//!
//! # The ZMP
//!
//! On a stance p the COM offset d(t) = x(t) - p is, along each axis of the
//! foot, d0 cosh(wt) + (v0/w) sinh(wt) (2.3.1): a sum A e^(wt) + B e^(-wt),
//! whose magnitude is largest at an end of the stance. The point-mass ZMP
//! is p + k d with k = 1 - f^2 (sec. 1.4), so it stays within the foot
//! shrunk by the margin m over the whole stance exactly when, at both
//! ends, |k d . a| <= h - m along each foot axis a of half-size h. The
//! four step ends of a walking cycle give eight margins; a stop cycle's
//! second half is the start backwards, which validation checks, so it
//! gives four.
//!
//! # Clearance
//!
//! Two rectangles are apart by at least g when their shadows on one axis
//! are. On the across axis n of a stance foot, a foot of length L and
//! width W turned by delta from it reaches e(delta) = W/2 |cos delta| +
//! L/2 |sin delta| from its centre; e grows with |delta| up to
//! atan(L/W) and never exceeds the half diagonal. A swinging foot moves on
//! a straight line and turns by the same cubic blend (sec. 2.4), so along
//! the stance's n its offset is linear in the blend and its |delta| is at
//! most the larger of its two ends': with both ends at least
//! S = W/2 + g + e(max |delta|) from the stance along its n, the whole
//! swing keeps the gap g, and so do the two feet down at either end. Each
//! swing of a cycle is checked so: the right foot's around the new left
//! stance (from the old right stance to the new), the left foot's of the
//! cycle before around the old right stance (from the old left stance to
//! the new), and for a stop the left foot's to its final place around the
//! right stance.
//!
//! A rule's margin is how far it is from failing (m): positive when it
//! holds. Every margin is a linear function of the stance positions for
//! given yaws, and the stances are linear in the command for a given turn
//! (2.3.14): between two commands of the same turn the margins move
//! linearly, which is how the planner scales a change of command back to
//! the edge of what is walkable ([`crate::plan`]).
//!
//! # Limits the planner can reach
//!
//! Each cycle of a command's steady walk is the cycle before moved by the
//! rigid motion of one cycle: turned by TS T and carried along the chord
//! of (2.1). So the steady walk's plan is the plan from the COM at the
//! origin at yaw 0 moving at the end velocity (2.2.3.1), with the stances
//! before it that plan's stances moved back ([`steady`]).
//!
//! The planner takes of a change of command the share that keeps every
//! margin of the three plans it checks ([`fraction`]), so a limit is
//! reached from stepping in place when every change of one grid step on
//! the way keeps the margins. For a given turn every margin of such a
//! change is linear in the speed it starts from (the stances are), so the
//! smallest is concave along the way and least at one of its ends: the
//! change from stepping in place to one step, or the change from one step
//! below the limit to the limit (whose last plan is the limit's steady
//! walk). Validation refuses a configuration whose stepping in place
//! breaks a rule ([`unwalkable_in_place`]), and a speed limit, that speed
//! alone and either sign, for which one of these two keeps a rule by less
//! than [`gait_types::REACH_MARGIN`], twice the reserve a scaled change
//! keeps ([`unreachable_limit`]). The commands then
//! approach the limit by at least a step a cycle, in larger shares where
//! the margins leave room; a turn bends the margins a little, which the
//! property tests measure.
//!
//! Method: direct evaluation. Error: a few ulp.

use crate::command::Command;
use crate::config::Field;
use crate::end_velocity;
use crate::gait::Gait;
use crate::pendulum::ComState;
use crate::plan::{CycleStart, Plan, Pose};
use crate::real::{self, Real};
use crate::vec2::Vec2;
use crate::yaw;
use gait_types::Side;

/// The number of margins of a plan: the ZMP at the four step ends, four
/// each (along the foot, then across, each on both sides; a stop's second
/// half has none), then the clearances: the new left stance from the old
/// right stance and the new right stance along the left's across axis,
/// the old and the new left stance from the old right stance along its
/// across axis, the new left stance from the new right stance along its
/// across axis, and for a stop the final left foot from it; then the
/// two stances' gaps before the foot-gap clamp ([`Plan::unclamped_gaps`]):
/// a clamped plan depends on the stances before it, so the steady walk
/// would not be reached, and a new command is not taken; last, the legs'
/// reach ([`crate::reach`]): the left leg over the left stance from the
/// start to mid-cycle, the right leg over the old right stance at the
/// start (where it lifts), and the right leg over the right stance from
/// mid-cycle to the end (for a stop, whose second half is the start
/// backwards that validation checks, where it lands); then the legs over
/// their swinging feet (`swings`): the left foot's swing to the new left
/// stance, the right foot's to the new right stance, and a stop's left
/// foot's to its final place; last, the joints' speeds over the ticks the
/// plan owns ([`crate::joint_speed::plan_margins`]): the pitch joints'
/// (the knee's and the leg's lean), the rolls' and the hip yaw's.
pub const RULES: usize = 33;

/// Every rule's margin (m), [`RULES`] of them; a rule a plan does not have
/// has an infinite margin.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Margins(pub [Real; RULES]);

impl Margins {
    /// The smallest margin.
    pub fn least(&self) -> Real {
        self.0.iter().copied().fold(Real::INFINITY, Real::min)
    }

    /// Whether every rule holds: a new command must meet its margins.
    pub fn takes(&self) -> bool {
        self.least() >= 0.0
    }

    /// Whether the ZMP rules (the first 16) hold within the slack.
    pub fn zmp_keeps(&self) -> bool {
        self.0[..16].iter().all(|&m| m >= -slack())
    }

    /// Whether the legs' reach rules (the 25th to the 30th) hold within
    /// the slack.
    pub fn reach_keeps(&self) -> bool {
        self.0[24..30].iter().all(|&m| m >= -slack())
    }

    /// Whether the joint speed rules (from the 31st on) hold within the
    /// slack.
    pub fn joint_speed_keeps(&self) -> bool {
        self.0[30..].iter().all(|&m| m >= -slack())
    }

    /// Whether every rule holds within [`gait_types::WALKABLE_SLACK`]: a
    /// command kept may lose a few LSB of its margins to the fixed
    /// engine's rounding from cycle to cycle.
    pub fn keeps(&self) -> bool {
        self.least() >= -slack()
    }
}

/// [`gait_types::WALKABLE_SLACK`] in metres.
pub fn slack() -> Real {
    gait_types::WALKABLE_SLACK as Real / 65536.0
}

/// The ZMP margins of a stance with `yaw` for the COM `offset` from it:
/// along the foot, then across, each on both sides.
fn zmp(gait: &Gait, offset: Vec2, yaw: Real) -> [Real; 4] {
    let c = gait.config();
    let d = offset * gait.point_mass_share();
    let along = d.dot(Vec2::heading(yaw));
    let across = d.dot(Vec2::left_of(yaw));
    let (l, w) = (
        c.foot_length / 2.0 - c.zmp_margin,
        c.foot_width / 2.0 - c.zmp_margin,
    );
    [l - along, l + along, w - across, w + across]
}

/// The larger |yaw difference| from `stance` of a foot swinging between
/// yaws `a` and `b`.
fn turned(stance: Real, a: Real, b: Real) -> Real {
    let d = |y: Real| real::fabs(yaw::difference(stance, y));
    d(a).max(d(b))
}

/// S: the distance along a stance foot's across axis at which a foot
/// turned by up to `delta` from it keeps the gap (see the module docs).
pub fn clearance(gait: &Gait, delta: Real) -> Real {
    let c = gait.config();
    let (l, w) = (c.foot_length, c.foot_width);
    let (cos, sin) = (real::cos(delta), real::fabs(real::sin(delta)));
    // e grows with |delta| while tan |delta| <= L/W, with cos > 0.
    let reach = if sin * w <= cos * l {
        w / 2.0 * cos + l / 2.0 * sin
    } else {
        real::sqrt(l * l + w * w) / 2.0
    };
    w / 2.0 + c.min_foot_gap + reach
}

/// How far `left` is beyond `right` along the across axis of `stance`
/// (its left), less `spacing`.
fn apart(left: Vec2, right: Vec2, stance: &Pose, spacing: Real) -> Real {
    (left - right).dot(Vec2::left_of(stance.yaw)) - spacing
}

/// The margins of `plan`, planned from `from`, in the order of [`RULES`].
pub fn margins(gait: &Gait, from: &CycleStart, plan: &Plan) -> Margins {
    let mut m = [Real::INFINITY; RULES];
    let (l, r) = (&plan.left, &plan.right);
    m[0..4].copy_from_slice(&zmp(gait, plan.start.position - l.position, l.yaw));
    m[4..8].copy_from_slice(&zmp(gait, plan.mid.position - l.position, l.yaw));
    if plan.final_left.is_none() {
        m[8..12].copy_from_slice(&zmp(gait, plan.mid.position - r.position, r.yaw));
        m[12..16].copy_from_slice(&zmp(gait, plan.end.position - r.position, r.yaw));
    }
    // The right foot swings around the new left stance.
    let around_left = clearance(gait, turned(l.yaw, from.right.yaw, r.yaw));
    m[16] = apart(l.position, from.right.position, l, around_left);
    m[17] = apart(l.position, r.position, l, around_left);
    // The left foot swung around the old right stance.
    let (old_left, old_right) = (&from.left, &from.right);
    let around_old = clearance(gait, turned(old_right.yaw, old_left.yaw, l.yaw));
    m[18] = apart(old_left.position, old_right.position, old_right, around_old);
    m[19] = apart(l.position, old_right.position, old_right, around_old);
    // The left foot swings around the new right stance: to the final
    // place of a stop, or to where the next cycle puts it if it keeps
    // this cycle's turn (a cycle that turns more must then be walkable in
    // its own right, by the rules above).
    let next_yaw = match &plan.final_left {
        Some(last) => last.yaw,
        None => {
            let split = gait.config().yaw_split;
            yaw::stance(plan.yaw_start + plan.turn, plan.turn, split).0
        }
    };
    let around_right = clearance(gait, turned(r.yaw, l.yaw, next_yaw));
    m[20] = apart(l.position, r.position, r, around_right);
    if let Some(last) = &plan.final_left {
        m[21] = apart(last.position, r.position, r, around_right);
    }
    m[22..24].copy_from_slice(&plan.unclamped_gaps);
    // Each leg over its stance foot, and the right leg where it lifts
    // from the old right stance, the body yawed as the COM (2.3.15).
    let reach = &gait.reach;
    let (w, half) = (gait.omega(), plan.turn / 2.0);
    m[24] = reach.stance_margin(
        w,
        &plan.start,
        &plan.mid,
        plan.yaw_start,
        half,
        Side::Left,
        l.position,
    );
    m[25] = reach.margin(
        plan.start.position,
        plan.yaw_start,
        Side::Right,
        from.right.position,
    );
    let mid = plan.yaw_start + half;
    m[26] = if plan.final_left.is_none() {
        reach.stance_margin(w, &plan.mid, &plan.end, mid, half, Side::Right, r.position)
    } else {
        reach.margin(plan.mid.position, mid, Side::Right, r.position)
    };
    m[27..30].copy_from_slice(&swings(gait, from, plan));
    m[30..33].copy_from_slice(&crate::joint_speed::plan_margins(gait, from, plan));
    Margins(m)
}

/// The legs' reach over their swinging feet at every tick between
/// lift-off and touch-down ([`crate::reach::Reach::swing_margin`]): the
/// left foot's swing to the new left stance, in the second half of the
/// cycle before (on the pendulum about the old right stance, which ends
/// at the plan's start, or on the start curve after the start step), the
/// right foot's to the new right stance in the first half, and for a
/// stop the left foot's to its final place, on the start curve backwards.
fn swings(gait: &Gait, from: &CycleStart, plan: &Plan) -> [Real; 3] {
    use crate::reach::Swing;
    let (c, reach) = (gait.config(), &gait.reach);
    let (n, tick, w) = (gait.ticks_per_step(), gait.tick(), gait.omega());
    let low = crate::start::swing_height(c.step_height);
    let at = |k: u16| Real::from(k) / Real::from(n);
    // The COM k ticks into a half cycle about `pivot` from `start`, or
    // k ticks before it reaches `start` when `back`.
    let pendulum = |start: &ComState, pivot: Vec2, k: u16, back: bool| {
        let t = Real::from(k) * tick;
        let t = if back { -t } else { t };
        crate::pendulum::propagate(*start, pivot, w, t).position
    };
    let left_swing = Swing {
        side: Side::Left,
        from: from.left.position,
        to: plan.left.position,
        height: c.step_height,
        yaw: from.yaw,
        turn: from.command.turn * c.cycle_time,
    };
    let left = if from.after_start {
        // Lifts at 3T/4 of the start, phase (2j - 3n)/n at its tick j.
        let across = Vec2::left_of(from.right.yaw);
        let swing = Swing {
            height: low,
            turn: 0.0,
            ..left_swing
        };
        let ticks = (0..2 * n).filter(|&j| 2 * j > 3 * n).map(|j| {
            let (y, _, _) = gait.start().lateral(Real::from(j) * tick);
            let s = Real::from(2 * j - 3 * n) / Real::from(n);
            (from.state.position + across * y, s)
        });
        reach.swing_margin(&swing, ticks)
    } else {
        let ticks = (1..n).map(|k| {
            (
                pendulum(&from.state, from.right.position, n - k, true),
                at(k),
            )
        });
        reach.swing_margin(&left_swing, ticks)
    };
    let right_swing = Swing {
        side: Side::Right,
        from: from.right.position,
        to: plan.right.position,
        height: c.step_height,
        yaw: plan.yaw_start + plan.turn / 4.0,
        turn: plan.turn / 2.0,
    };
    let ticks = (1..n).map(|k| (pendulum(&plan.start, plan.left.position, k, false), at(k)));
    let right = reach.swing_margin(&right_swing, ticks);
    let stop = match &plan.final_left {
        Some(last) => {
            // The backward start's tick i: the start curve at T - i ticks,
            // the foot at phase 2i/n until it lands at T/4.
            let across = Vec2::left_of(plan.right.yaw);
            let swing = Swing {
                side: Side::Left,
                from: plan.left.position,
                to: last.position,
                height: low,
                yaw: plan.right.yaw,
                turn: 0.0,
            };
            let ticks = (1..n).filter(|&i| 2 * i < n).map(|i| {
                let (y, _, _) = gait.start().lateral(c.cycle_time - Real::from(i) * tick);
                (
                    plan.end.position + across * y,
                    Real::from(2 * i) / Real::from(n),
                )
            });
            reach.swing_margin(&swing, ticks)
        }
        None => Real::INFINITY,
    };
    [left, right, stop]
}

/// The steady walk of `command` (within the speed limits): its plan,
/// starting at the origin at yaw 0, and the plan's margins (see the
/// module docs).
pub fn steady(gait: &Gait, command: Command) -> (Plan, Margins) {
    let state = ComState::new(Vec2::ZERO, end_velocity::world(gait, command, 0.0));
    // Stances far to the right first, which no clamp moves towards, to
    // find the steady stances; then the plan from the stances before it.
    let far = Pose {
        position: Vec2::new(0.0, -1e6),
        yaw: 0.0,
    };
    let mut from = CycleStart {
        cycle: 1,
        state,
        yaw: 0.0,
        command,
        left: far,
        right: far,
        after_start: false,
    };
    let none = crate::Limits::NONE;
    let first = crate::plan::plan_command(gait, &from, command, false, false, none);
    let back = |p: &Pose| Pose {
        position: (p.position - first.end.position).rotated(-first.turn),
        yaw: p.yaw - first.turn,
    };
    from.left = back(&first.left);
    from.right = back(&first.right);
    let plan = crate::plan::plan_command(gait, &from, command, false, false, none);
    let m = margins(gait, &from, &plan);
    (plan, m)
}

/// The smallest margin of the change from the steady walk whose plan is
/// `base` ([`steady`]) to `wanted`: of the cycle that takes it and of the
/// two after ([`pair`]), as the planner checks a new command.
pub fn change(gait: &Gait, base: &Plan, wanted: Command) -> Real {
    let from = base.successor();
    let plan = crate::plan::plan_command(gait, &from, wanted, false, false, crate::Limits::NONE);
    pair(gait, &from, &plan).least()
}

/// The first speed limit, in the order forward, side, turn, that the
/// planner would not reach from stepping in place (see the module docs),
/// itself walkable ([`unwalkable_in_place`]): for either sign the change
/// from it to one grid step (2^-16) or the change from one step below the
/// limit to the limit keeps a rule by less than
/// [`gait_types::REACH_MARGIN`]. None for a limit of zero, which is
/// stepping in place.
///
/// ```
/// use gait_f64::{Config, Field, Reason};
/// // Drake's feet reach 0.0323 m/s sideways and 0.5418 rad/s turning
/// // (the defaults are 0.03 and 0.5), not a grid step of 1e-4 more.
/// let mut c = Config::drake();
/// (c.max_side, c.max_turn) = (0.0323, 0.5418);
/// assert!(c.validate().is_ok());
/// c.max_side = 0.0324;
/// let e = c.validate().unwrap_err();
/// assert_eq!((e.field, e.reason), (Field::MaxSide, Reason::SpeedNotWalkable));
/// (c.max_side, c.max_turn) = (0.0323, 0.5419);
/// assert_eq!(c.validate().unwrap_err().field, Field::MaxTurn);
/// ```
pub fn unreachable_limit(gait: &Gait) -> Option<Field> {
    let c = gait.config();
    let axes = [
        (
            Field::MaxForward,
            Command::new(1.0, 0.0, 0.0),
            c.max_forward,
        ),
        (Field::MaxSide, Command::new(0.0, 1.0, 0.0), c.max_side),
        (Field::MaxTurn, Command::new(0.0, 0.0, 1.0), c.max_turn),
    ];
    let keep = reach_margin();
    let in_place = steady(gait, Command::ZERO).0;
    let grid = 1.0 / 65536.0;
    axes.into_iter().find_map(|(field, unit, limit)| {
        let at = |v: Real| Command::new(unit.forward * v, unit.side * v, unit.turn * v);
        let fails = |s: Real| {
            let below = steady(gait, at(s * (limit - grid))).0;
            change(gait, &in_place, at(s * grid)) < keep
                || change(gait, &below, at(s * limit)) < keep
        };
        (limit != 0.0 && (fails(1.0) || fails(-1.0))).then_some(field)
    })
}

/// The rules' groups in [`RULES`] order, each with the field that names
/// it: the ZMP's, the feet's clearances and gaps, the legs' reach, and
/// the joints' speeds: the pitch joints' (named by the knee), the rolls'
/// and the hip yaw's.
pub const GROUPS: [(core::ops::Range<usize>, Field); 6] = [
    (0..16, Field::ZmpMargin),
    (16..24, Field::MinFootGap),
    (24..30, Field::Thigh),
    (30..31, Field::KneeSpeed),
    (31..32, Field::AnkleRollSpeed),
    (32..33, Field::HipYawSpeed),
];

/// The field naming the first group of rules ([`GROUPS`]) that stepping
/// in place breaks by more than half the slack, if any: every walk
/// starts from stepping in place and every speed limit is reached from
/// it. Half the slack, not zero: natural configurations sit at zero (feet
/// foot_width + min_foot_gap apart), where the engines' verdicts would
/// part by the rounding of their inputs, and the fixed engine's margins
/// round a few LSB from there, within the slack a kept plan may lose.
pub fn unwalkable_in_place(gait: &Gait) -> Option<Field> {
    let m = steady(gait, Command::ZERO).1;
    let edge = -slack() / 2.0;
    GROUPS
        .into_iter()
        .find(|(rules, _)| m.0[rules.clone()].iter().any(|&v| v < edge))
        .map(|(_, field)| field)
}

/// The margins of a plan, of the next cycle keeping its command, and of
/// the cycle after that. The walker starts each cycle where its plan ends,
/// and a plan ends where its command's steady walk passes (2.2): so the
/// cycle after next is the command's steady walk, whatever came before,
/// and with all three walkable, keeping the command is walkable in every
/// cycle to come.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pair {
    /// The plan's.
    pub now: Margins,
    /// The next cycle's, keeping the command (none after a stop).
    pub next: Margins,
    /// The cycle's after, the steady walk (none after a stop).
    pub steady: Margins,
}

impl Pair {
    /// The margins; a stop has no cycles after it, whose margins are
    /// infinite.
    pub fn new(now: Margins, later: Option<(Margins, Margins)>) -> Pair {
        let none = Margins([Real::INFINITY; RULES]);
        let (next, steady) = later.unwrap_or((none, none));
        Pair { now, next, steady }
    }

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
    pub fn least_now(&self) -> Real {
        self.now.least()
    }

    /// The smallest margin of the three.
    pub fn least(&self) -> Real {
        self.all().fold(Real::INFINITY, Real::min)
    }

    fn all(&self) -> impl Iterator<Item = Real> + '_ {
        self.now
            .0
            .iter()
            .chain(&self.next.0)
            .chain(&self.steady.0)
            .copied()
    }
}

/// The margins of `plan`, planned from `from`, and of the two cycles after
/// it keeping its command ([`Pair`]); only the plan's own when it is not
/// walkable (the others are then infinite, which only [`fraction`]
/// reads) or a stop.
pub fn pair(gait: &Gait, from: &CycleStart, plan: &Plan) -> Pair {
    let now = margins(gait, from, plan);
    let later = if plan.final_left.is_some() || !now.keeps() {
        None
    } else {
        let keep = |from: &CycleStart| {
            crate::plan::plan_command(gait, from, plan.command, false, false, crate::Limits::NONE)
        };
        let then = plan.successor();
        let kept = keep(&then);
        let after = kept.successor();
        let steady = keep(&after);
        Some((margins(gait, &then, &kept), margins(gait, &after, &steady)))
    };
    Pair::new(now, later)
}

/// The steps of a change of command [`fraction`] counts in: fine enough
/// that some step is walkable whenever the previous command keeps its
/// margins by more than [`reserve`].
pub const STEPS: u32 = 1 << 16;

/// What a scaled change keeps of every margin, the slack: the fixed
/// engine's margins of the scaled plan round a few LSB away from the
/// linear ones.
pub fn reserve() -> Real {
    slack()
}

/// [`gait_types::REACH_MARGIN`] in metres.
pub fn reach_margin() -> Real {
    gait_types::REACH_MARGIN as Real / 65536.0
}

/// The largest power of two k in 1..=[`STEPS`] (or 0) for which every
/// margin of the three plans, moved linearly from `held` (k = 0) towards
/// `wanted` (k = STEPS), keeps at least [`reserve`]: of the rules at b >=
/// 0 at `held` and a < 0 at `wanted`, the one of least (b - r)/(b - a)
/// (compared crosswise), and for it the largest rung k with
/// STEPS (b - r) >= k (b - a), from STEPS down, as the fixed engine does.
/// The ladder of powers of two keeps the two engines' choices the same
/// unless a share lies at a rung (their margins differ by a few LSB), and
/// is fine enough to take a grid step of the change whenever the margins
/// allow two. A rule below the reserve at `held` allows no change.
pub fn fraction(held: &Pair, wanted: &Pair) -> u32 {
    let r = reserve();
    let mut worst: Option<(Real, Real)> = None;
    for (b, a) in held.all().zip(wanted.all()) {
        if a >= 0.0 || !b.is_finite() {
            continue;
        }
        if b < r {
            return 0;
        }
        let (room, d) = (b - r, b - a);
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
    while k > 0 && STEPS as Real * room < k as Real * d {
        k /= 2;
    }
    k
}

/// `from` moved `k` [`STEPS`] of the way to `to`, per component on the
/// Q16.16 grid: bits p + (t - p) k / STEPS, truncated towards p (never
/// past the fraction, whose margins are kept), as the fixed engine does.
pub fn scale(from: crate::Command, to: crate::Command, k: u32) -> crate::Command {
    let axis = |p: Real, t: Real| {
        let (p, t) = (
            crate::config::grid_saturating(p),
            crate::config::grid_saturating(t),
        );
        let step = (i64::from(t) - i64::from(p)) * i64::from(k);
        let step = if step < 0 { -(-step >> 16) } else { step >> 16 };
        (i64::from(p) + step) as Real / 65536.0
    };
    crate::Command::new(
        axis(from.forward, to.forward),
        axis(from.side, to.side),
        axis(from.turn, to.turn),
    )
}

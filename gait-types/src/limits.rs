//! The limits that acted on a plan, as a set of flags.

/// How far below zero a walkability margin may come and still pass, in
/// grid units (8 = 0.12 mm): a command scaled to the edge of what is
/// walkable lands within this of it after the fixed engine's rounding.
pub const WALKABLE_SLACK: i32 = 8;

/// What validation asks every margin of the ways to a speed limit to keep,
/// in grid units (16 = 0.24 mm): the planner keeps [`WALKABLE_SLACK`] of
/// every margin when it scales a change, and the fixed engine's margins
/// round up to that again away from the exact ones, so that a grid step
/// of the change is always taken.
pub const REACH_MARGIN: i32 = 2 * WALKABLE_SLACK;

/// How much shorter than its full reach (the knee at the low end of its
/// range) the planner keeps each leg on the ground, in grid units (64 =
/// 0.98 mm): room for the slack a kept plan may lose and the fixed
/// engine's rounding of the legs' geometry, so that every stance tick's
/// pose is within reach. A knee that must never straighten is kept bent
/// by its range, not by this.
pub const LEG_REACH_RESERVE: i32 = 64;

/// The set of limits that acted on a plan.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Limits(u16);

impl Limits {
    /// No limit acted.
    pub const NONE: Limits = Limits(0);
    /// |FS| was clamped to max_forward.
    pub const FORWARD_SPEED: Limits = Limits(1 << 0);
    /// |SS| was clamped to max_side.
    pub const SIDE_SPEED: Limits = Limits(1 << 1);
    /// |TS| was clamped to max_turn.
    pub const TURN_SPEED: Limits = Limits(1 << 2);
    /// The change of FS was clamped.
    pub const FORWARD_ACCEL: Limits = Limits(1 << 3);
    /// The change of SS was clamped.
    pub const SIDE_ACCEL: Limits = Limits(1 << 4);
    /// The change of TS was clamped.
    pub const TURN_ACCEL: Limits = Limits(1 << 5);
    /// A landing foot was moved out to keep foot_width + min_foot_gap from
    /// the other foot's centre across its own axis (a clamp in the plan of
    /// a command; the walkability rules then judge the plan as moved).
    pub const FOOT_GAP: Limits = Limits(1 << 6);
    /// The point-mass ZMP leaves the foot shrunk by the margin, by more
    /// than [`WALKABLE_SLACK`]: only in an [`Limits::UNWALKABLE`] plan.
    pub const ZMP: Limits = Limits(1 << 7);
    /// A value of the plan reached the end of the Q16.16 range (+-32 km,
    /// +-32 km/s) and saturated there. Only the fixed engine sets it.
    pub const RANGE: Limits = Limits(1 << 8);
    /// The plan does less than the command asked, to stay walkable: the
    /// change of command scaled back or held, or the stop cycle deferred.
    pub const WALKABILITY: Limits = Limits(1 << 9);
    /// No plan the planner tried is walkable: it walks the one that comes
    /// closest.
    pub const UNWALKABLE: Limits = Limits(1 << 10);
    /// A leg cannot reach its stance foot, the foot it lifts or its
    /// swinging foot, by more than [`WALKABLE_SLACK`] (the knee would
    /// straighten past the low end of its range, less
    /// [`LEG_REACH_RESERVE`], or the foot is outside the disc below the
    /// hip within which every joint is in range): only in an
    /// [`Limits::UNWALKABLE`] plan.
    pub const REACH: Limits = Limits(1 << 11);
    /// A joint would turn faster than its speed limit from one tick to
    /// the next, by more than [`WALKABLE_SLACK`]: only in an
    /// [`Limits::UNWALKABLE`] plan.
    pub const JOINT_SPEED: Limits = Limits(1 << 12);

    /// Every limit with its name, in reporting order (bit i is `ALL[i]`).
    pub const ALL: [(Limits, &'static str); 13] = [
        (Limits::FORWARD_SPEED, "forward_speed"),
        (Limits::SIDE_SPEED, "side_speed"),
        (Limits::TURN_SPEED, "turn_speed"),
        (Limits::FORWARD_ACCEL, "forward_accel"),
        (Limits::SIDE_ACCEL, "side_accel"),
        (Limits::TURN_ACCEL, "turn_accel"),
        (Limits::FOOT_GAP, "foot_gap"),
        (Limits::ZMP, "zmp"),
        (Limits::RANGE, "range"),
        (Limits::WALKABILITY, "walkability"),
        (Limits::UNWALKABLE, "unwalkable"),
        (Limits::REACH, "reach"),
        (Limits::JOINT_SPEED, "joint_speed"),
    ];

    /// The limits on the command: speeds and their changes.
    pub const COMMAND: Limits = Limits(0x3F);

    /// Whether every limit in `other` is in `self`.
    pub const fn contains(self, other: Limits) -> bool {
        self.0 & other.0 == other.0
    }

    /// Whether no limit acted.
    pub const fn is_empty(self) -> bool {
        self.0 == 0
    }

    /// The limits in either set.
    pub const fn union(self, other: Limits) -> Limits {
        Limits(self.0 | other.0)
    }

    /// Adds the limits of `other`.
    pub fn insert(&mut self, other: Limits) {
        self.0 |= other.0;
    }

    /// Adds `limit` when `acted`.
    pub fn flag(&mut self, limit: Limits, acted: bool) {
        if acted {
            self.insert(limit);
        }
    }

    /// The limits in both sets.
    pub const fn intersection(self, other: Limits) -> Limits {
        Limits(self.0 & other.0)
    }

    /// The raw bits (bit i = `ALL[i]`).
    pub const fn bits(self) -> u16 {
        self.0
    }

    /// The set with these raw bits (unknown bits are dropped).
    pub const fn from_bits(bits: u16) -> Limits {
        Limits(bits & ((1 << Limits::ALL.len()) - 1))
    }

    /// The names of the limits that acted.
    pub fn names(self) -> impl Iterator<Item = &'static str> {
        Limits::ALL
            .into_iter()
            .filter(move |(l, _)| self.contains(*l))
            .map(|(_, n)| n)
    }
}

impl core::fmt::Display for Limits {
    /// The names, `;`-separated, empty when none acted.
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        for (i, name) in self.names().enumerate() {
            if i > 0 {
                f.write_str(";")?;
            }
            f.write_str(name)?;
        }
        Ok(())
    }
}

//! How far a leg is from the end of its reach, the walkability rule that
//! keeps every planned foot where its leg can put it: the reference
//! engine's `reach` (its docs give the reasoning), in Q16.16. A leg whose
//! hip is at h (horizontally) reaches its foot's sole at a with the
//! margin (r^2 - dz^2 - |h - a|^2) / (2 (t + s)), for r the leg's reach
//! with the knee at the low end of its range less
//! [`gait_types::LEG_REACH_RESERVE`], dz the hip's height above the
//! ankle, t and s the thigh and the shank; over a stance, |h - a|^2 is
//! bounded axis by axis from the stance's ends and the COM's turning
//! point u* (u*^2 = u0^2 - (v0 / w)^2), the hip's offset turned by the
//! yaw in the middle of the stance and widened by its sway |offset|
//! theta / 2; over a swing, at every tick between lift-off and
//! touch-down, the foot raised by z adding z (2 dz - z) to the room. The
//! joint ranges' rooms (the private `joint_room` module) cap the room of
//! a foot on the ground and each swing tick's, with a comparison and no
//! product.
//!
//! The methods taking vectors are inlined, as their vectors would not fit
//! AVR's argument registers (docs/AVR-TOOLCHAIN.md); a stance comes by
//! reference.
//!
//! Method: the constants r^2 - dz^2 (Q32.32), 1 / (2 (t + s)), 1 / w and
//! pi |offset| (Q16.16) derived at validation in the Q67.60 arithmetic of
//! [`crate::wide`], rounded once; the hip offsets turned by the COM's
//! heading with one rounded product per component; v0 / w rounded, the
//! turning point's root floored ([`crate::arc`]); a swing's COM and
//! foot from the tables with one rounding per component; squares exact
//! in Q32.32 and the scale applied in one rounding. Error: each rounding
//! of a distance, times |h - a| / (t + s) <= 1, and the result's: within
//! 2 LSB of the reference engine's margins of the same plans over 1,000
//! random walks (`the_reach_margins_agree` in
//! `xcheck/tests/crosscheck.rs`; the stances' at most 1.5 LSB).

use crate::config::{Config, ConfigError};
use crate::count::read;
use crate::gait::Gait;
use crate::mac::mac;
use crate::math::{add, mul, narrow, sub, Acc};
use crate::pendulum::ComState;
use crate::vec2::{Unit, Vec2};
use crate::wide::{q, W};
use fixed::types::I16F16;

/// The leg's reach in Q67.60, for validation's steady walks
/// ([`crate::steady`]) and to derive [`Reach`] from.
#[derive(Clone, Copy)]
pub(crate) struct Wide {
    /// The hip joints' forward offset from the COM in the COM's yawed
    /// frame: -hip_drop sin(torso_pitch).
    pub forward: W,
    /// Their lateral offset, hip_width / 2 (left; the right's negated).
    pub half_width: W,
    /// r^2 - dz^2 (m^2).
    pub free: W,
    /// The room of a foot on the ground: the least of `free` and the
    /// joint ranges' ([`crate::joint_room`]) (m^2).
    pub ground: W,
    /// The joint ranges' room for a swinging foot (m^2).
    pub swing: W,
    /// 1 / (2 (t + s)) (1/m).
    pub scale: W,
    /// 1 / omega (s).
    pub inv_omega: W,
    /// |offset|, the hip joint's horizontal distance from the COM.
    pub offset: W,
    /// dz, the hip's height above the ankle of a foot on the ground.
    pub drop: W,
}

impl Wide {
    /// The reach of the configured legs, whose pendulum has `omega`, or
    /// the joint range that leaves the ankle no room; `None` past the
    /// arithmetic's range.
    pub(crate) const fn of(c: &Config, omega: W) -> Option<Result<Wide, ConfigError>> {
        let b = &c.body;
        let (t, s) = (W::from_q16(b.thigh), W::from_q16(b.shank));
        let low = b.joint_range[gait_types::Joint::Knee.index()][0];
        let knee = if low.to_bits() > 0 {
            W::from_q16(low)
        } else {
            W::ZERO
        };
        let (_, cos) = q!(knee.sin_cos());
        let ts = q!(t.mul(s));
        let sq = q!(q!(q!(t.mul(t)).add(q!(s.mul(s)))).add(q!(q!(ts.add(ts)).mul(cos))));
        let reserve = W::from_q16(I16F16::from_bits(gait_types::LEG_REACH_RESERVE));
        let r = q!(q!(sq.sqrt()).sub(reserve));
        let r = if r.lt(W::ZERO) { W::ZERO } else { r };
        let (sp, cp) = q!(W::from_q16(b.torso_pitch).sin_cos());
        let drop = W::from_q16(b.hip_drop);
        let dz =
            q!(q!(W::from_q16(c.com_height).sub(q!(drop.mul(cp))))
                .sub(W::from_q16(b.ankle_height)));
        let legs = q!(t.add(s));
        let forward = q!(drop.mul(sp)).neg();
        let half_width = W::from_q16(b.hip_width).half();
        let offset = q!(q!(q!(forward.mul(forward)).add(q!(half_width.mul(half_width)))).sqrt());
        let free = q!(q!(r.mul(r)).sub(q!(dz.mul(dz))));
        let rooms = match q!(crate::joint_room::rooms(c, r, dz)) {
            Ok(rooms) => rooms,
            Err(e) => return Some(Err(e)),
        };
        Some(Ok(Wide {
            forward,
            half_width,
            free,
            ground: if rooms.ground.lt(free) {
                rooms.ground
            } else {
                free
            },
            swing: rooms.swing,
            scale: q!(W::ONE.div(q!(legs.add(legs)))),
            inv_omega: q!(W::ONE.div(omega)),
            offset,
            drop: dz,
        }))
    }
}

/// The leg's reach, as the planner's margins read it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Reach {
    /// The hips' forward offset in the COM's yawed frame.
    forward: I16F16,
    /// Their lateral offset (left).
    half_width: I16F16,
    /// r^2 - dz^2 in Q32.32 bits: below 4 m^2 (2^34) for legs of at
    /// most 1 m each.
    free: i64,
    /// free less the room of a foot on the ground (Q32.32 bits, in [0,
    /// free]): what a square on the ground adds to its excess.
    ground_cut: i64,
    /// The joint ranges' room for a swinging foot less free (Q32.32
    /// bits, in [-free, 2^36]): the most a raised foot's lift may add.
    swing_cap: i64,
    /// 1 / (2 (t + s)) in Q16.16 bits: at most 25 (2^21 bits) for legs of
    /// at least 1 cm each.
    scale: i32,
    /// 1 / omega.
    inv_omega: I16F16,
    /// pi |offset| in Q16.16 bits: the sway of a stance's turn of u
    /// units (2^32 a turn) is this times |u| / 2^32.
    sway: i32,
    /// 2 dz, twice the hip's height above the ankle of a foot on the
    /// ground: a swing foot raised by z is r^2 - (dz - z)^2 = free +
    /// z (2 dz - z) from reach.
    two_drop: I16F16,
}

impl Reach {
    /// `wide` rounded for the planner; `None` past its range.
    pub(crate) const fn of(wide: &Wide) -> Option<Reach> {
        let free = q32(wide.free);
        let ground = q32(wide.ground);
        // Rooms past free plus 2^36 (16 m^2 of lift) change nothing.
        let swing = q32(wide.swing);
        let swing_cap = if swing - free > 1 << 36 {
            1 << 36
        } else {
            swing - free
        };
        Some(Reach {
            forward: q!(wide.forward.to_q16()),
            half_width: q!(wide.half_width.to_q16()),
            free: free as i64,
            ground_cut: (free - ground) as i64,
            swing_cap: swing_cap as i64,
            scale: q!(wide.scale.to_q16()).to_bits(),
            inv_omega: q!(wide.inv_omega.to_q16()),
            sway: q!(q!(crate::wide::PI.mul(wide.offset)).to_q16()).to_bits(),
            two_drop: q!(q!(wide.drop.add(wide.drop)).to_q16()),
        })
    }

    /// dz, the hip's height above the ankle of a foot on the ground.
    #[inline(always)]
    pub fn drop(&self) -> I16F16 {
        // 2 dz rounded, halved: within an LSB of dz.
        self.two_drop >> 1
    }

    /// The hips' positions, left then right, with the COM at `com` and
    /// heading `heading` (its yaw's unit vector).
    #[inline(always)]
    pub fn hips(&self, com: Vec2, heading: Unit) -> [Vec2; 2] {
        let ahead = com + Vec2::of_unit(heading, self.forward);
        let side = Vec2::of_unit(heading.left(), self.half_width);
        [ahead + side, ahead - side]
    }

    /// The margin (m) of a leg whose hip is at `hip` over its foot's sole
    /// on the ground at `sole`.
    #[inline(always)]
    pub fn margin(&self, hip: Vec2, sole: Vec2) -> I16F16 {
        let d = hip - sole;
        self.of_square(square(d.x) + square(d.y))
    }

    /// The margin (m) of a leg over its stance foot over the whole
    /// stance ([`Stance`]). A call, not inlined: a plan has two stances,
    /// and the AVR's code for one is kilobytes; its one argument is a
    /// reference, within AVR's argument registers.
    #[inline(never)]
    pub fn stance_margin(&self, s: &Stance) -> I16F16 {
        let sway = self.sway(s.turn);
        let (u0, u1) = (s.from.position - s.sole, s.to.position - s.sole);
        let (v0, v1) = (s.from.velocity, s.to.velocity);
        let x = self.axis([u0.x, u1.x], [v0.x, v1.x], s.hip.x, sway);
        let y = self.axis([u0.y, u1.y], [v0.y, v1.y], s.hip.y, sway);
        self.of_square(x + y)
    }

    /// |offset| theta / 2, how far the hip's offset moves from its
    /// heading's over a turn theta of `turn` units (2^32 a turn; below
    /// 2^31 in magnitude).
    #[inline(always)]
    fn sway(&self, turn: i32) -> I16F16 {
        crate::math::q((mac(0, self.sway, turn.unsigned_abs() as i32) >> 32) as i32)
    }

    /// The margin (m) of a leg over its swinging foot at every tick
    /// strictly between lift-off and touch-down (the reference engine's
    /// `Reach::swing_margin`): the smallest over the swing's ticks of
    /// (free + z (2 dz - z) - (|dx| + e)^2 - (|dy| + e)^2) / (2 (t + s)),
    /// z the foot's height, (dx, dy) from the foot to the hip and e the
    /// sway of [`Swing::turn`]; the largest value when there is no tick.
    /// A call, for the reason of [`Reach::stance_margin`].
    #[inline(never)]
    pub fn swing_margin(&self, g: &Gait, s: &Swing) -> I16F16 {
        let n = g.ticks_per_step;
        let sway = self.sway(s.turn);
        // Pendulum phase j from 1 to n - 1; start tick j from 3n/2
        // (exclusive) to 2n (exclusive), phase 2j - 3n; stop tick i from 0
        // (exclusive) while 2i < n, phase 2i.
        let (first, ticks) = match s.path {
            Path::Pendulum { .. } => (1, n.saturating_sub(1)),
            Path::Start { .. } => (3 * n / 2 + 1, 2 * n - (3 * n / 2 + 1)),
            Path::Stop { .. } => (1, (n.saturating_sub(1)) / 2),
        };
        // The pendulum's offset from its pivot and its velocity, negated
        // for the half cycle that ends at the state: the same every tick.
        let (offset, velocity) = match &s.path {
            Path::Pendulum { start, pivot, back } => (
                start.position - *pivot,
                if *back {
                    -start.velocity
                } else {
                    start.velocity
                },
            ),
            Path::Start { .. } | Path::Stop { .. } => (Vec2::ZERO, Vec2::ZERO),
        };
        // The largest of sq - z (2 dz - z), Q32.32 bits.
        let mut most = i64::MIN;
        for j in first..first + ticks {
            let (com, phase, low) = swing_com(g, &s.path, offset, velocity, j);
            let b = read(&g.tables.blend, phase);
            let z = read(&g.tables.height, phase);
            let z = if low {
                crate::start::swing_height(z)
            } else {
                z
            };
            let foot = s.from + Vec2::new(mul(s.step.x, b), mul(s.step.y, b));
            let d = com + s.hip - foot;
            let (ax, ay) = (
                add(d.x.saturating_abs(), sway),
                add(d.y.saturating_abs(), sway),
            );
            // Each square is at most 2^62: their sum is capped where the
            // margin is the most negative anyway (181 m). The lift's
            // room is below 2^36 (the step height and 2 dz validated
            // below 2 m each).
            let sq = square(ax).saturating_add(square(ay)).min(1 << 47) as i64;
            let lift = mac(0, z.to_bits(), sub(self.two_drop, z).to_bits());
            most = most.max(sq - lift.min(self.swing_cap));
        }
        if most == i64::MIN {
            return I16F16::MAX;
        }
        self.of_excess(most)
    }

    /// The largest square of the hip's offset from the sole along one
    /// axis over the stance: the COM's offsets `u` and velocities `v` at
    /// its ends, the hip's offset `h` and its `sway`.
    #[inline(always)]
    fn axis(&self, u: [I16F16; 2], v: [I16F16; 2], h: I16F16, sway: I16F16) -> u64 {
        let (mut lo, mut hi) = (u[0].min(u[1]), u[0].max(u[1]));
        if (v[0] < 0 && v[1] > 0) || (v[0] > 0 && v[1] < 0) {
            // The turning point, on the side of u0.
            let k = mul(v[0], self.inv_omega);
            let gap = square(u[0]) as i64 - square(k) as i64;
            let root = if gap > 0 { root(gap as u64) } else { 0 };
            let turning = crate::math::q(if u[0] < 0 { -root } else { root });
            (lo, hi) = (lo.min(turning), hi.max(turning));
        }
        let (lo, hi) = (sub(add(lo, h), sway), add(add(hi, h), sway));
        square(lo).max(square(hi))
    }

    /// The margin for a squared horizontal hip-to-sole distance (Q32.32
    /// bits); the most negative value for 181 m or more (2^15 m^2).
    #[inline(always)]
    fn of_square(&self, sq: u64) -> I16F16 {
        if sq >= 1 << 47 {
            return I16F16::MIN;
        }
        self.of_excess(sq as i64 + self.ground_cut)
    }

    /// The margin for `excess`, a squared hip-to-sole distance less any
    /// room a raised foot gains (Q32.32 bits, below 2^47; the most
    /// negative value from there).
    #[inline(always)]
    fn of_excess(&self, excess: i64) -> I16F16 {
        if excess >= 1 << 47 {
            return I16F16::MIN;
        }
        // excess > -2^36 (a lift's room) and free < 2^34, so |free -
        // excess| < 2^47: split at bit 16, so that each part times the
        // scale (below 2^21) fits: diff scale / 2^32 =
        // (hi scale + lo scale / 2^16) / 2^16, rounded once.
        let diff = self.free - excess;
        let (hi, lo) = ((diff >> 16) as i32, (diff & 0xFFFF) as i32);
        let low = mac(0, lo, self.scale) >> 16;
        narrow::<16>(mac(low + (1 << 15), hi, self.scale))
    }
}

/// Q32.32 bits of a Q67.60 value, rounded.
const fn q32(x: W) -> i128 {
    (x.0 + (1 << 27)) >> 28
}

/// The floored square root of the Q32.32 bits `gap`, in Q16.16 bits (a
/// call: the AVR's code for it is long).
#[inline(never)]
fn root(gap: u64) -> i32 {
    crate::arc::isqrt(gap) as i32
}

/// One stance of a plan, for [`Reach::stance_margin`].
#[derive(Clone, Copy, Debug)]
pub struct Stance {
    /// The COM at the stance's start.
    pub from: ComState,
    /// The COM at its end.
    pub to: ComState,
    /// The leg's hip offset turned by the COM's heading in the middle of
    /// the stance ([`Reach::hips`] of the origin).
    pub hip: Vec2,
    /// The COM's turn over the stance, in units of 2^-32 turn (below 2^29
    /// in magnitude: validation keeps a cycle's turn within a quarter
    /// turn).
    pub turn: i32,
    /// The stance foot.
    pub sole: Vec2,
}

/// One swing of a leg, for [`Reach::swing_margin`].
#[derive(Clone, Copy, Debug)]
pub struct Swing {
    /// Where the foot lifts.
    pub from: Vec2,
    /// Where it lands less where it lifts.
    pub step: Vec2,
    /// The leg's hip offset turned by the COM's heading of the swing
    /// ([`Reach::hips`] of the origin).
    pub hip: Vec2,
    /// Twice the most the COM's yaw differs from that heading over the
    /// swing, in units of 2^-32 turn (below 2^30 in magnitude: a cycle's
    /// turn).
    pub turn: i32,
    /// How the COM moves.
    pub path: Path,
}

/// How the COM moves while a foot swings.
#[derive(Clone, Copy, Debug)]
pub enum Path {
    /// On the pendulum about `pivot` through `start` (2.3.1): the half
    /// cycle from it, or when `back` the half cycle that ends there.
    Pendulum {
        /// The COM at the half cycle's start (its end when `back`).
        start: ComState,
        /// The stance foot.
        pivot: Vec2,
        /// Whether the half cycle ends at `start`.
        back: bool,
    },
    /// On the start curve from `base` along `across` (the start step's
    /// left swing, from 3T/4).
    Start {
        /// The COM standing.
        base: Vec2,
        /// The right stance's left axis.
        across: Unit,
    },
    /// On the start curve backwards from `base` along `across` (a stop's
    /// left swing, over its first quarter cycle).
    Stop {
        /// The COM's rest point.
        base: Vec2,
        /// The right stance's left axis.
        across: Unit,
    },
}

/// The COM at tick `j` of a swing on `path` (the pendulum's `offset` from
/// its pivot and `velocity` as [`Reach::swing_margin`] takes them), the
/// swing tables' index of its phase there, and whether the swing is the
/// start's or the stop's (a quarter of a walking swing's height).
#[inline(always)]
fn swing_com(g: &Gait, path: &Path, offset: Vec2, velocity: Vec2, j: u16) -> (Vec2, usize, bool) {
    let (n, t) = (g.ticks_per_step, &g.tables);
    match path {
        Path::Pendulum { pivot, back, .. } => {
            let k = usize::from(if *back { n - j } else { j });
            let (c, w) = (read(&t.cosh, k), read(&t.sinh_over_omega, k));
            let at =
                |o: I16F16, v: I16F16, p: I16F16| add(p, Acc::ZERO.mul(o, c).mul(v, w).round());
            let com = Vec2::new(
                at(offset.x, velocity.x, pivot.x),
                at(offset.y, velocity.y, pivot.y),
            );
            (com, usize::from(j), false)
        }
        Path::Start { base, across } => {
            let y = read(&t.start_y, usize::from(j));
            (
                *base + Vec2::of_unit(*across, y),
                usize::from(2 * j - 3 * n),
                true,
            )
        }
        Path::Stop { base, across } => {
            let y = read(&t.start_y, usize::from(2 * n - j));
            (*base + Vec2::of_unit(*across, y), usize::from(2 * j), true)
        }
    }
}

/// x^2 in Q32.32 bits, exact: at most 2^62.
#[inline(always)]
fn square(x: I16F16) -> u64 {
    mac(0, x.to_bits(), x.to_bits()) as u64
}

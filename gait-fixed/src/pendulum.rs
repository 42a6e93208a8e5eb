//! The COM on the stance feet of one cycle, on the tick grid (1.3.2, 1.3.3).
//!
//! With the cycle's start state (x0, v0), stances L and R, and the tables
//! C_j = cosh(w t_j), S_j/w and w S_j at t_j = j T/(2n), the closed form
//! over the first step (j <= n) is
//! x = L + (x0 - L) C_j + v0 S_j/w, v = (x0 - L) w S_j + v0 C_j,
//! and over the second (j = n + i), composing the two steps (2.3.1)-(2.3.4),
//! x = R + (L - R) C_i + (x0 - L) C_j + v0 S_j/w,
//! v = (L - R) w S_i + (x0 - L) w S_j + v0 C_j.
//! Method: three exact products per component, one rounding ([`Acc`]).
//! Error, for given stances: 1/2 LSB of rounding plus the tables' 1/2 LSB
//! times the offsets from the stances (well below 1 m on a walkable plan;
//! a plan flagged ZMP can put a stance metres away, which is why xcheck's
//! validated class does not budget such plans). Against the
//! reference, which places its stances without rounding, `cargo xcheck
//! report` measures the COM per cycle (3.9 LSB at most for Drake).

use crate::count::read;
use crate::gait::Gait;
use crate::math::{add, sub, Acc};
use crate::vec2::Vec2;
use fixed::types::I16F16;

/// Position and velocity of the centre of mass in the world frame.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct ComState {
    /// Position (m).
    pub position: Vec2,
    /// Velocity (m/s).
    pub velocity: Vec2,
}

impl ComState {
    /// A state from position and velocity.
    pub const fn new(position: Vec2, velocity: Vec2) -> Self {
        ComState { position, velocity }
    }
}

/// One axis (`y`: the y axis) of [`at`]. The state and stances come by
/// reference and the axis as a flag: no copy of them is built for the
/// call, and no argument goes on the stack (see docs/AVR-TOOLCHAIN.md).
fn axis(
    g: &Gait,
    j: usize,
    start: &ComState,
    left: &Vec2,
    right: &Vec2,
    y: bool,
) -> (I16F16, I16F16) {
    let pick = |v: &Vec2| if y { v.y } else { v.x };
    let (x0, v0) = (pick(&start.position), pick(&start.velocity));
    let (l, r) = (pick(left), pick(right));
    let t = &g.tables;
    let n = usize::from(g.ticks_per_step);
    let off = sub(x0, l);
    if j <= n {
        let x = Acc::ZERO
            .mul(off, read(&t.cosh, j))
            .mul(v0, read(&t.sinh_over_omega, j))
            .round();
        let v = Acc::ZERO
            .mul(off, read(&t.omega_sinh, j))
            .mul(v0, read(&t.cosh, j))
            .round();
        (add(l, x), v)
    } else {
        let i = j - n;
        let step = sub(l, r);
        let x = Acc::ZERO
            .mul(step, read(&t.cosh, i))
            .mul(off, read(&t.cosh, j))
            .mul(v0, read(&t.sinh_over_omega, j))
            .round();
        let v = Acc::ZERO
            .mul(step, read(&t.omega_sinh, i))
            .mul(off, read(&t.omega_sinh, j))
            .mul(v0, read(&t.cosh, j))
            .round();
        (add(r, x), v)
    }
}

/// The COM at tick `j` (0..=2n) of a cycle that starts at `start` on the
/// stances `left` (first step) and `right` (second step). `j` past 2n
/// reads as 2n. The stances come as two references, not a struct: the
/// walker keeps them inside its feet's poses, and a struct would be a copy
/// per tick.
pub fn at(g: &Gait, j: u16, start: &ComState, left: &Vec2, right: &Vec2) -> ComState {
    let j = usize::from(j.min(g.ticks_per_cycle()));
    let (px, vx) = axis(g, j, start, left, right, false);
    let (py, vy) = axis(g, j, start, left, right, true);
    ComState::new(Vec2::new(px, py), Vec2::new(vx, vy))
}

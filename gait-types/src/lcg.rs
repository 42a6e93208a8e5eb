//! The test inputs' generator.

/// A 32-bit linear congruential generator (x' = 1664525 x + 1013904223,
/// Numerical Recipes): the one source of the deterministic test inputs and
/// of the firmware's timed operand lists, the same sequence on every chip.
/// Not for anything random in the gait.
///
/// ```
/// let mut g = gait_types::Lcg::new(0);
/// assert_eq!(g.next_u32(), 1_013_904_223);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Lcg(u32);

impl Lcg {
    /// The generator after `seed`.
    pub const fn new(seed: u32) -> Lcg {
        Lcg(seed)
    }

    /// The next value.
    pub const fn step(self) -> Lcg {
        Lcg(self.0.wrapping_mul(1_664_525).wrapping_add(1_013_904_223))
    }

    /// Steps on and returns the new value.
    pub fn next_u32(&mut self) -> u32 {
        *self = self.step();
        self.0
    }

    /// The current value.
    pub const fn value(self) -> u32 {
        self.0
    }
}

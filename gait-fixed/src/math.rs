//! The arithmetic every per-cycle and per-tick computation uses.
//!
//! Quantities are Q16.16 (`I16F16`): 1 LSB = 2^-16 = 15.3 µm, 15.3 µrad.
//! Unit vectors and polynomial values are Q2.30 (`I2F30`). A sum of
//! products is accumulated exactly in Q32.32 ([`Acc`], an `i64` holding
//! `I32F32` bits) and rounded once, to nearest, so each computed quantity
//! carries at most 1/2 LSB of rounding, unbiased (the `fixed` crate's own
//! multiply truncates towards minus infinity, which drifts over long walks).
//!
//! Overflow: every [`Acc`] sum adds at most four products, each of a
//! Q16.16 value (below 2^31 in bits, whatever the walker's state) and a
//! table entry or constant that validation bounds below 2^29 in bits
//! (w sinh(w T) <= 7,400 at the edge of the envelope), so each product is
//! below 2^60 and the sum below 2^62: `wrapping_add` cannot wrap, and debug
//! and release behave the same. Products with unit-vector components
//! ([`dot30`], [`mul30`]) are summed exactly in Q2.46 (each below 2^61)
//! and rounded once from there. The narrowings saturate; a plan
//! whose values reach the end of the range says so ([`crate::Limits::RANGE`]).
//! World positions enter only through additions, which saturate
//! ([`add`]): the engine works to +-32 km from the origin.

use crate::mac::mac;
use fixed::types::{I16F16, I2F30};

/// Q16.16 from raw bits.
pub const fn q(bits: i32) -> I16F16 {
    I16F16::from_bits(bits)
}

/// Saturating Q16.16 addition (world positions).
pub fn add(a: I16F16, b: I16F16) -> I16F16 {
    a.saturating_add(b)
}

/// Saturating Q16.16 subtraction.
pub fn sub(a: I16F16, b: I16F16) -> I16F16 {
    a.saturating_sub(b)
}

/// A sum of products, exact in Q32.32.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Acc(i64);

impl Acc {
    /// Zero.
    pub const ZERO: Acc = Acc(0);

    /// Starts from a Q16.16 value.
    pub const fn from(a: I16F16) -> Acc {
        Acc((a.to_bits() as i64) << 16)
    }

    /// Adds `a * b` (Q16.16 × Q16.16), exactly ([`crate::mac`]).
    #[must_use]
    #[inline(always)]
    pub fn mul(self, a: I16F16, b: I16F16) -> Acc {
        Acc(mac(self.0, a.to_bits(), b.to_bits()))
    }

    /// Adds `a * u` (Q16.16 × Q2.30), rounded to Q32.32 (2^-32: 0.00003 LSB).
    #[must_use]
    #[inline(always)]
    pub fn mul30(self, a: I16F16, u: I2F30) -> Acc {
        let p = mac(0, a.to_bits(), u.to_bits());
        Acc(self.0.wrapping_add((p + (1 << 13)) >> 14))
    }

    /// Adds `a * x` for a Q8.24 `x` (bits), rounded to Q32.32 (the
    /// product is Q24.40; 2^-33 of rounding). Below 2^60 for the bound of
    /// this module: `x` below 128 in value (2^31 in bits).
    #[must_use]
    #[inline(always)]
    pub fn mul24(self, a: I16F16, x: i32) -> Acc {
        Acc(self.0.wrapping_add(mac(1 << 7, a.to_bits(), x) >> 8))
    }

    /// `a x + b y` for Q8.24 `x`, `y` (bits), rounded once to Q32.32: the
    /// two products summed exactly in Q24.40 and shifted once (on AVR
    /// one shift and no extra 64-bit addition per product, as
    /// [`Acc::mul24`] twice would take). Below 2^61 under the bound of
    /// [`Acc::mul24`].
    #[must_use]
    #[inline(always)]
    pub fn fine2(a: I16F16, x: i32, b: I16F16, y: i32) -> Acc {
        Acc(mac(mac(1 << 7, a.to_bits(), x), b.to_bits(), y) >> 8)
    }

    /// Adds a Q16.16 value.
    #[must_use]
    pub const fn add(self, a: I16F16) -> Acc {
        Acc(self.0.wrapping_add((a.to_bits() as i64) << 16))
    }

    /// Adds a raw Q32.32 value.
    #[must_use]
    pub const fn add_wide(self, wide: i64) -> Acc {
        Acc(self.0.wrapping_add(wide))
    }

    /// The raw Q32.32 sum.
    pub const fn wide(self) -> i64 {
        self.0
    }

    /// Rounds to the nearest Q16.16 (ties towards +infinity), saturating.
    pub fn round(self) -> I16F16 {
        let r = (self.0 >> 16) + ((self.0 >> 15) & 1);
        q(az::saturating_cast(r))
    }
}

/// `a * b`, rounded to nearest (ties up), saturating: the same bits as
/// `Acc::ZERO.mul(a, b).round()`, with the rounding constant in the
/// product's accumulator and the narrowing on the 32-bit halves.
pub fn mul(a: I16F16, b: I16F16) -> I16F16 {
    narrow::<16>(mac(1 << 15, a.to_bits(), b.to_bits()))
}

/// `a * u` for a Q2.30 factor (|u| <= 1), rounded once to nearest.
pub fn mul30(a: I16F16, u: I2F30) -> I16F16 {
    narrow::<30>(mac(1 << 29, a.to_bits(), u.to_bits()))
}

/// `a u + b v` for Q2.30 factors of at most 1 in magnitude (unit-vector
/// components), rounded once to the nearest Q16.16 (ties up), saturating.
/// The sum is exact in Q2.46 bits: |a u| <= 2^61 each, below 2^63.
#[inline(always)]
pub fn dot30(a: I16F16, u: I2F30, b: I16F16, v: I2F30) -> I16F16 {
    let s = mac(1 << 29, a.to_bits(), u.to_bits());
    narrow::<30>(mac(s, b.to_bits(), v.to_bits()))
}

/// `s >> K` (the rounding constant already in `s`) saturated to Q16.16,
/// on the 32-bit halves: it fits exactly when the high word is in
/// [-2^(K-1), 2^(K-1)), and is then (high << (32 - K)) | (low >> K).
#[inline(always)]
pub(crate) fn narrow<const K: u32>(s: i64) -> I16F16 {
    let (hi, lo) = ((s >> 32) as i32, s as u32);
    if hi >= 1 << (K - 1) {
        I16F16::MAX
    } else if hi < -(1 << (K - 1)) {
        I16F16::MIN
    } else {
        q((hi << (32 - K)) | (lo >> K) as i32)
    }
}

/// `value` clamped to `[lo, hi]`; the flag says whether it acted.
pub fn clamp(value: I16F16, lo: I16F16, hi: I16F16) -> (I16F16, bool) {
    if value > hi {
        (hi, true)
    } else if value < lo {
        (lo, true)
    } else {
        (value, false)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rounding_is_to_nearest_and_unbiased_on_halves_up() {
        // 1.5 LSB * 1.0 = 1.5 LSB -> 2 LSB; -1.5 LSB -> -1 LSB (ties up).
        let one = I16F16::ONE;
        assert_eq!(Acc::ZERO.mul(q(1), one).round(), q(1));
        let half = Acc::ZERO.add_wide(3 << 15);
        assert_eq!(half.round(), q(2));
        assert_eq!(Acc::ZERO.add_wide(-(3 << 15)).round(), q(-1));
        // 3 * 0.5 LSB exact in the accumulator, one rounding at the end.
        let h = q(1 << 15); // 0.5
        let a = Acc::ZERO.mul(q(1), h).mul(q(1), h).mul(q(1), h);
        assert_eq!(a.round(), q(2));
    }

    #[test]
    fn products_match_exact_rationals_to_half_an_lsb() {
        for (a, b) in [(12345, -67890), (1 << 20, 3), (-7, -7), (65536 * 3, 21845)] {
            // In units of 2^-32: |got * 2^16 - a b| <= 2^15.
            let exact = i64::from(a) * i64::from(b);
            let got = i64::from(mul(q(a), q(b)).to_bits()) << 16;
            assert!((got - exact).abs() <= 1 << 15, "{a} {b}");
        }
    }

    /// mul is the accumulator's product and rounding, at the edges and on
    /// a pseudo-random sample.
    #[test]
    fn mul_is_acc_round() {
        let mut lcg = gait_types::Lcg::new(0x0123_4567);
        let edges = [
            0,
            1,
            -1,
            i32::MAX,
            i32::MIN,
            1 << 16,
            -(1 << 16),
            0x8000,
            46_341 << 8,
        ];
        let mut v: std::vec::Vec<i32> = edges.to_vec();
        for _ in 0..3000 {
            let x = lcg.next_u32();
            v.push((x as i32) >> (x % 24));
        }
        for (k, &a) in v.iter().enumerate() {
            for &b in v.iter().skip(k % 5).step_by(31) {
                assert_eq!(
                    mul(q(a), q(b)),
                    Acc::ZERO.mul(q(a), q(b)).round(),
                    "{a} {b}"
                );
            }
        }
    }

    /// The Q8.24 products are the exact sum rounded once to 2^-32 (ties
    /// up), on operands near the module's bound.
    #[test]
    fn fine_products_round_once() {
        let mut lcg = gait_types::Lcg::new(0x5bd1_e995);
        for _ in 0..5000 {
            let x = lcg.next_u32();
            let (a, b) = ((x as i32) >> 3, (x.rotate_left(11) as i32) >> 4);
            let (u, v) = (
                (x.rotate_left(5) as i32) >> 1,
                (x.rotate_left(17) as i32) >> 2,
            );
            // Exact in units of 2^-40; rounded to 2^-32 by floor((s + 2^7) / 2^8).
            let s = i128::from(a) * i128::from(u) + i128::from(b) * i128::from(v);
            let want = ((s + 128) >> 8) as i64;
            assert_eq!(Acc::fine2(q(a), u, q(b), v).wide(), want, "{a} {u} {b} {v}");
            let one = ((i128::from(a) * i128::from(u) + 128) >> 8) as i64;
            assert_eq!(Acc::ZERO.mul24(q(a), u).wide(), one);
        }
    }

    #[test]
    fn narrowing_saturates() {
        assert_eq!(Acc::ZERO.mul(I16F16::MAX, I16F16::MAX).round(), I16F16::MAX);
        assert_eq!(Acc::ZERO.mul(I16F16::MAX, I16F16::MIN).round(), I16F16::MIN);
    }
}

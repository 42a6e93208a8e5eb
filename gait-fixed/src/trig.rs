//! Angles and their sines, cosines and sinc.
//!
//! An [`Angle`] is a binary angle: a `u32` where 2^32 is a full turn, so
//! adding turns wraps exactly at 2 pi and a heading accumulated over any
//! number of cycles never drifts (1 unit = 1.46e-9 rad). Radians in Q16.16
//! convert to and from it through 2 pi held to 2^-28.
//!
//! Sine and cosine: a table of sin(k pi/128), k = 0..64 (a quarter turn,
//! Q2.30, computed at compile time in Q2.60 from the Taylor series, so each
//! entry is correctly rounded), and the angle addition formula for the
//! remainder d < pi/128: sin(a + d) = sin a cos d + cos a sin d with
//! sin d = d (1 - d^2/6) and cos d = 1 - d^2/2 + d^4/24 (truncation below
//! 1e-10). Ten products in all ([`crate::mac`], exact), each sum rounded
//! once. Error: at most 2.5 units of 2^-30 (2.3e-9; 2.2 seen), 0.0002 LSB
//! of Q16.16, measured by the tests below against the exact identities, by
//! `gait-fixed/tests/trig.rs` against the host's sine, and in `xcheck`,
//! where the `cordic` crate's `sin_cos` measures 11-16 LSB at Q16.16 and is
//! not used for that reason.
//! sinc x = sin x / x on |x| <= pi/4 by its series to x^8: error below 3e-9.

use crate::mac::{mac, mul_wide, round_high, shr30};
use fixed::types::{I16F16, I2F30};

/// A binary angle: 2^32 units per turn, wrapping.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Angle(pub u32);

/// 2 pi in Q4.28.
const TWO_PI_Q28: i64 = 1_686_629_713;
/// pi/2 in Q2.30.
const HALF_PI_Q30: i32 = 1_686_629_713;
/// 2^32 / (2 pi), angle units per radian, in Q32.32.
pub const UNITS_PER_RAD_Q32: i64 = 2_935_890_503_282_001_226;

const ONE_Q30: i32 = 1 << 30;

/// Reciprocals 1/((2k)(2k+1)) and 1/((2k-1)(2k)) in Q2.30 for Horner.
const fn recip(n: i32) -> i32 {
    (ONE_Q30 + n / 2) / n
}

/// `a b` in Q2.30, rounded; all 32-bit (the sums of this module stay in
/// i32 too: an `i64` chain of constants and products is where LLVM's AVR
/// backend miscompiled once this was inlined).
#[inline(always)]
fn m30(a: i32, b: i32) -> i32 {
    shr30(mac(1 << 29, a, b))
}

/// pi/128 in Q2.60.
const STEP_Q60: i128 = 28_296_951_008_113_761;

/// sin x (or cos x) for 0 <= x <= pi/4 in Q2.60, by the Taylor series to
/// x^21 (truncation below 2^-70).
const fn series_q60(x: i128, cosine: bool) -> i128 {
    let one = 1i128 << 60;
    let x2 = (x * x) >> 60;
    let (mut term, mut n) = if cosine { (one, 0) } else { (x, 1) };
    let mut sum = 0;
    let mut sign = 1;
    while n <= 21 {
        sum += sign * term;
        term = (term * x2) >> 60;
        term /= (n + 1) * (n + 2);
        n += 2;
        sign = -sign;
    }
    sum
}

/// sin(k pi/128) for k = 0..=64 in Q2.30, rounded to nearest; read only
/// through [`crate::progmem::read`] (in program memory on AVR).
// Placing it is the unsafe part: no reference to it is made, so nothing
// loads it from the data address space (`crate::progmem`).
#[allow(unsafe_code)]
#[cfg_attr(target_arch = "avr", link_section = ".progmem.data")]
static SINES: [i32; 65] = {
    let mut t = [0i32; 65];
    let mut k = 0;
    while k <= 64 {
        let v = if k <= 32 {
            series_q60(k as i128 * STEP_Q60, false)
        } else {
            series_q60((64 - k) as i128 * STEP_Q60, true)
        };
        t[k] = ((v + (1 << 29)) >> 30) as i32;
        k += 1;
    }
    t
};

/// (sin, cos) of a fraction `f` < 2^30 of a quarter turn, Q2.30.
fn sin_cos_quarter(f: u32) -> (i32, i32) {
    let k = (f >> 24) as usize; // 0..=63: the table interval
    let sines = core::ptr::addr_of!(SINES);
    let (sa, ca) = (
        crate::progmem::read(sines, k),
        crate::progmem::read(sines, 64 - k),
    );
    // d = r (pi/2) / 2^30 for the remainder r < 2^24: below pi/128.
    let d = m30((f & 0xFF_FFFF) as i32, HALF_PI_Q30);
    let d2 = m30(d, d);
    let sin_d = d - m30(d, m30(d2, recip(6)));
    let cos_d = ONE_Q30 - (d2 >> 1) + m30(m30(d2, d2), recip(24));
    // |sa|, |ca|, |sin_d|, |cos_d| <= 2^30: each sum below 2^61.
    let s = shr30(mac(mac(1 << 29, sa, cos_d), ca, sin_d));
    let c = shr30(mac(mac(1 << 29, ca, cos_d), -sa, sin_d));
    (s, c)
}

impl Angle {
    /// Zero.
    pub const ZERO: Angle = Angle(0);

    /// The angle of `rad` radians (Q16.16), to the nearest unit.
    pub fn from_radians(rad: I16F16) -> Angle {
        // units = bits * (2^32 / 2 pi) / 2^16 = bits * INV / 2^48, with
        // bits < 2^31 and INV < 2^62: the product needs i128 (a rare call:
        // initial headings and conversions, never per tick).
        let p = i128::from(rad.to_bits()) * i128::from(UNITS_PER_RAD_Q32);
        Angle(((p + (1i128 << 47)) >> 48) as u32)
    }

    /// The angle in radians, in (-pi, pi], Q16.16 rounded to nearest.
    pub fn to_radians(self) -> I16F16 {
        // As a signed turn fraction: [-2^31, 2^31) units, -2^31 is -pi;
        // report it as +pi.
        let units = self.0 as i32;
        if units == i32::MIN {
            return I16F16::from_bits(205_887); // pi to the nearest LSB
        }
        // units * 2pi / 2^32 * 2^16 = units * TWO_PI_Q28 / 2^44.
        let p = mac(0, units, TWO_PI_Q28 as i32);
        I16F16::from_bits(((p + (1 << 43)) >> 44) as i32)
    }

    /// `self + other`, wrapping at a full turn.
    #[must_use]
    pub const fn add(self, other: Angle) -> Angle {
        Angle(self.0.wrapping_add(other.0))
    }

    /// The signed difference `self - other` in units, the short way round.
    pub const fn minus(self, other: Angle) -> i32 {
        self.0.wrapping_sub(other.0) as i32
    }

    /// Turns by a signed number of units.
    #[must_use]
    pub const fn offset(self, units: i32) -> Angle {
        Angle(self.0.wrapping_add(units as u32))
    }

    /// (sin, cos) in Q2.30.
    pub fn sin_cos(self) -> (I2F30, I2F30) {
        crate::count::sin_cos();
        let quadrant = self.0 >> 30;
        // The fraction of a quarter turn, [0, 2^30).
        let (s, c) = sin_cos_quarter(self.0 & ((1 << 30) - 1));
        let (s, c) = match quadrant {
            0 => (s, c),
            1 => (c, -s),
            2 => (-s, -c),
            _ => (-c, s),
        };
        (I2F30::from_bits(s), I2F30::from_bits(c))
    }
}

/// sin(x)/x for |x| <= pi/4 (Q2.30 in and out).
pub fn sinc(x: I2F30) -> I2F30 {
    let x = x.to_bits();
    let x2 = m30(x, x);
    // 1 - x^2/6 (1 - x^2/20 (1 - x^2/42 (1 - x^2/72)))
    let mut s = ONE_Q30 - m30(x2, recip(72));
    s = ONE_Q30 - m30(m30(x2, recip(42)), s);
    s = ONE_Q30 - m30(m30(x2, recip(20)), s);
    s = ONE_Q30 - m30(m30(x2, recip(6)), s);
    I2F30::from_bits(s)
}

/// The turn of a rate `rate` (rad/s, Q16.16) over a time whose angle units
/// per rad/s are `units_per_rate` (Q16.16 bits of T * 2^32 / (2 pi), from
/// validation): rate * units_per_rate, rounded. Validation bounds
/// |rate * T| <= pi/2, so the product stays below 2^62.
pub fn turn_units(rate: I16F16, units_per_rate: i64) -> i32 {
    round_high(mul_wide(rate.to_bits(), units_per_rate))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The module's product on i64 values that fit 32 bits.
    fn m30(a: i64, b: i64) -> i64 {
        i64::from(super::m30(a as i32, b as i32))
    }

    /// sin and cos against exact rational facts: the octant boundaries,
    /// sin^2 + cos^2 = 1, and sin(a + b) = sin a cos b + cos a sin b, each
    /// to 8 units of 2^-30.
    #[test]
    fn sine_and_cosine_identities() {
        let one = 1i64 << 30;
        let (s, c) = Angle(0).sin_cos();
        assert_eq!((s.to_bits(), c.to_bits()), (0, 1 << 30));
        let (s, c) = Angle(1 << 30).sin_cos();
        assert!((i64::from(s.to_bits()) - one).abs() <= 2 && c.to_bits().abs() <= 2);
        let (s, c) = Angle(1 << 29).sin_cos();
        assert!((s.to_bits() - c.to_bits()).abs() <= 4);
        // sqrt(2)/2 = 0.70710678118654752 in Q30: 759250124.99
        assert!((i64::from(s.to_bits()) - 759_250_125).abs() <= 4);
        assert!((i64::from(c.to_bits()) - 759_250_125).abs() <= 4);
        let mut lcg = gait_types::Lcg::new(0x1234_5678);
        for _ in 0..2000 {
            let a = lcg.next_u32();
            let b = a.rotate_left(7) >> 3;
            let (sa, ca) = Angle(a).sin_cos();
            let (sb, cb) = Angle(b).sin_cos();
            let (sab, _) = Angle(a).add(Angle(b)).sin_cos();
            let (sa, ca, sb, cb) = (
                i64::from(sa.to_bits()),
                i64::from(ca.to_bits()),
                i64::from(sb.to_bits()),
                i64::from(cb.to_bits()),
            );
            assert!((m30(sa, sa) + m30(ca, ca) - one).abs() <= 8);
            assert!((m30(sa, cb) + m30(ca, sb) - i64::from(sab.to_bits())).abs() <= 8);
        }
    }

    #[test]
    fn radians_round_trip_and_wrap() {
        for bits in [
            0, 1, -1, 102_944, -102_944, 205_887, 411_775, 1_000_000, -3_000_000,
        ] {
            let a = Angle::from_radians(I16F16::from_bits(bits));
            let back = a.to_radians().to_bits();
            // Back in (-pi, pi]: equal modulo 2 pi (411775 LSB) to 1 LSB.
            let d = (i64::from(back) - i64::from(bits)).rem_euclid(411_775);
            assert!(d <= 1 || d >= 411_774, "{bits} -> {back}");
            assert!(back.abs() <= 205_887);
        }
    }

    /// sinc x = sin x / x: x sinc(x) agrees with the sine above.
    #[test]
    fn sinc_agrees_with_sine() {
        for u in (0..=(1u32 << 29)).step_by(1 << 21) {
            let (s, _) = Angle(u).sin_cos();
            let x = m30(i64::from(u), i64::from(HALF_PI_Q30));
            let sc = i64::from(sinc(I2F30::from_bits(x as i32)).to_bits());
            assert!((m30(x, sc) - i64::from(s.to_bits())).abs() <= 4, "{u}");
        }
    }
}

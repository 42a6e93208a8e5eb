//! Square root, arctangent, arccosine and arcsine in integers, for the
//! leg's inverse kinematics.
//!
//! - [`sqrt`]: the integer square root of the Q16.16 bits shifted up by
//!   16, digit by digit (no division), rounded to nearest: exact to 1/2
//!   LSB.
//! - [`atan2`]: CORDIC vectoring. Both coordinates are shifted until the
//!   larger has its top bit at 2^60 (a shift does not change the angle),
//!   turned into the right half plane by a half turn, then turned towards
//!   the x axis by +/- atan(2^-i), i = 0..29, in 32-bit coordinates whose
//!   larger starts in [2^29, 2^30) (unrolled, constant shifts: fast on an 8-bit
//!   chip), summing those angles in units of 2^-64 turn (a table computed
//!   at compile time from the series in Q2.60) and rounding the sum to a
//!   binary angle at the end.
//!   Error: 6 units of 2^-32 turn (9e-9 rad) at most against the host's
//!   atan2 around the circle (`gait-fixed/tests/arc.rs`, which holds it
//!   to 8): the rounding of the 32-bit coordinates.
//! - [`acos`] and [`asin`]: atan2 of sqrt((1 - c)(1 + c)) and c, the root
//!   taken in Q1.31 of the exact Q32.32 product, so the angle keeps its
//!   precision near 0 and pi, where 1 - c^2 in Q16.16 would lose it
//!   (4.3 units at most).
//!
//! Overflow: sqrt works in u64 on values below 2^62; atan2's coordinates
//! stay below 2^61 in i64 (the CORDIC gain is 1.65 < 2).

use crate::trig::Angle;
use fixed::types::I16F16;

/// Integer square root of `n`, floored, digit by digit.
pub(crate) const fn isqrt(n: u64) -> u64 {
    let mut rem = n;
    let mut root = 0u64;
    let mut bit = 1u64 << 62;
    while bit > n {
        bit >>= 2;
    }
    while bit != 0 {
        if rem >= root + bit {
            rem -= root + bit;
            root = (root >> 1) + bit;
        } else {
            root >>= 1;
        }
        bit >>= 2;
    }
    root
}

/// `isqrt(n)` rounded to nearest: r + 1 where n - r^2 > r, as
/// (r + 1/2)^2 = r^2 + r + 1/4.
fn isqrt_rounded(n: u64) -> u64 {
    let r = isqrt(n);
    if n - r * r > r {
        r + 1
    } else {
        r
    }
}

/// sqrt(x), rounded to the nearest Q16.16 value; 0 for x <= 0.
///
/// ```
/// use fixed::types::I16F16;
/// // sqrt 2 = 1.41421356...: 92681.9 units of 2^-16, rounded.
/// assert_eq!(gait_fixed::arc::sqrt(I16F16::from_num(2)).to_bits(), 92682);
/// ```
pub fn sqrt(x: I16F16) -> I16F16 {
    let bits = x.to_bits();
    if bits <= 0 {
        return I16F16::ZERO;
    }
    // sqrt(b 2^-16) = sqrt(b 2^16) 2^-16; below 2^23.5 < 2^31.
    I16F16::from_bits(isqrt_rounded((bits as u64) << 16) as i32)
}

/// sqrt((1 - c)(1 + c)) for |c| <= 1 in Q1.31, rounded: the root of the
/// exact Q32.32 product shifted up by 30 (below 2^62).
fn sine_of_cosine(c: I16F16) -> i64 {
    let one = 1i64 << 16;
    let c = i64::from(c.to_bits());
    let product = ((one - c) * (one + c)) as u64;
    isqrt_rounded(product << 30) as i64
}

/// atan(2^-i) in units of 2^-64 turn, rounded, for the CORDIC rotations
/// (summed at that precision, so their roundings do not add up at 2^-32).
const ATAN: [u64; 32] = {
    // atan x by its series in Q2.60 (|x| <= 1/2: below 2^-64 after 30
    // terms), atan 1 = pi/4.
    const ONE: i128 = 1 << 60;
    const PI_Q60: i128 = 3_622_009_729_038_561_421;
    let mut t = [0u64; 32];
    t[0] = 1 << 61;
    let mut i = 1;
    while i < 32 {
        let x = ONE >> i;
        let x2 = (x * x) >> 60;
        let mut term = x;
        let mut sum = 0i128;
        let mut n = 0;
        while n < 32 {
            let v = term / (2 * n + 1);
            sum += if n % 2 == 0 { v } else { -v };
            term = (term * x2) >> 60;
            n += 1;
        }
        // units = rad 2^64 / (2 pi) = rad 2^63 / pi, rounded.
        let units = ((sum << 63) + PI_Q60 / 2) / PI_Q60;
        t[i] = units as u64;
        i += 1;
    }
    t
};

/// The angle of (x, y) from the x axis, as a binary angle; 0 for (0, 0).
///
/// ```
/// use fixed::types::I16F16;
/// use gait_fixed::arc::atan2;
/// let a = atan2(I16F16::from_num(1), I16F16::from_num(-1)); // 3 pi/4
/// assert!((a.0 as i64 - (3i64 << 29)).abs() <= 4);
/// ```
pub fn atan2(y: I16F16, x: I16F16) -> Angle {
    atan2_wide(i64::from(y.to_bits()), i64::from(x.to_bits()))
}

/// The angle of (x, y), both at any one scale, each of magnitude below
/// 2^62.
pub(crate) const fn atan2_wide(y: i64, x: i64) -> Angle {
    let (mut x, mut y) = (x, y);
    if x == 0 && y == 0 {
        return Angle::ZERO;
    }
    // Into the right half plane: (x, y) and (-x, -y) are a half turn apart.
    let mut z: u64 = 0;
    if x < 0 {
        (x, y) = (-x, -y);
        z = 1 << 63;
    }
    // Within 45 degrees of the x axis, by a quarter turn if need be:
    // (x, y) turned by -90 degrees is (y, -x).
    if y > x {
        (x, y) = (y, -x);
        z = z.wrapping_add(1 << 62);
    } else if -y > x {
        (x, y) = (-y, x);
        z = z.wrapping_sub(1 << 62);
    }
    // On an axis: exact (the rotations would end a few units off).
    if y == 0 {
        return Angle((z >> 32) as u32);
    }
    // x to [2^29, 2^30), y after it (|y| <= x), in 32 bits: the vector,
    // below 2^30.5 long, grows by the CORDIC gain, 1.65, to below 2^31.3:
    // x is unsigned, and y, which only shrinks, signed. One shift of each
    // i64, then every rotation in 32 bits with constant shifts (the loop
    // unrolled): on an 8-bit AVR a 64-bit shift by a variable count is a
    // loop.
    let top = 63 - x.leading_zeros() as i32;
    let shift = 29 - top;
    let (mut x, mut y) = if shift >= 0 {
        ((x << shift) as u32, (y << shift) as i32)
    } else {
        ((x >> -shift) as u32, (y >> -shift) as i32)
    };
    macro_rules! rotate {
        ($($i:literal)*) => {$(
            // x >> i is below 2^31 for i >= 1, and x < 2^30 at i = 0.
            let (dx, dy) = (y >> $i, (x >> $i) as i32);
            if y > 0 {
                (x, y) = (x.wrapping_add_signed(dx), y - dy);
                z = z.wrapping_add(ATAN[$i]);
            } else {
                (x, y) = (x.wrapping_add_signed(-dx), y + dy);
                z = z.wrapping_sub(ATAN[$i]);
            }
        )*};
    }
    rotate!(0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29);
    let _ = (x, y);
    // To 2^-32 turn, rounded.
    Angle((z.wrapping_add(1 << 31) >> 32) as u32)
}

/// acos c in [0, pi] as a binary angle, for c clamped to [-1, 1].
///
/// ```
/// use fixed::types::I16F16;
/// let a = gait_fixed::arc::acos(I16F16::from_num(0.5)); // pi/3
/// assert!((a.0 as i64 - (1i64 << 32) / 6).abs() <= 4);
/// ```
pub fn acos(c: I16F16) -> Angle {
    let c = c.max(-I16F16::ONE).min(I16F16::ONE);
    atan2_wide(sine_of_cosine(c), i64::from(c.to_bits()) << 15)
}

/// asin s in [-pi/2, pi/2] as a binary angle, for s clamped to [-1, 1].
pub fn asin(s: I16F16) -> Angle {
    let s = s.max(-I16F16::ONE).min(I16F16::ONE);
    atan2_wide(i64::from(s.to_bits()) << 15, sine_of_cosine(s))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exact_cases() {
        assert_eq!(sqrt(I16F16::from_num(-1)), I16F16::ZERO);
        assert_eq!(sqrt(I16F16::from_num(49)), I16F16::from_num(7));
        assert_eq!(sqrt(I16F16::from_bits(1 << 14)), I16F16::from_bits(1 << 15));
        assert_eq!(atan2(I16F16::ZERO, I16F16::ZERO), Angle::ZERO);
        let near = |a: Angle, b: u32| (a.0.wrapping_sub(b) as i32).abs() <= 4;
        assert!(near(atan2(I16F16::ZERO, -I16F16::ONE), 1 << 31));
        assert!(near(atan2(I16F16::ONE, I16F16::ZERO), 1 << 30));
        assert!(near(atan2(-I16F16::ONE, I16F16::ZERO), 3 << 30));
        assert!(near(acos(I16F16::ZERO), 1 << 30));
        assert!(near(acos(-I16F16::ONE), 1 << 31));
        assert_eq!(acos(I16F16::from_num(2)), acos(I16F16::ONE));
    }
}

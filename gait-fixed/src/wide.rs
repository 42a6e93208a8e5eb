//! High-precision arithmetic for validation only: Q67.60 in `i128`.
//!
//! Everything [`crate::Config::validate`] derives (omega, cosh and sinh on
//! the tick grid, matrix inverses, the start curve) is computed here with
//! 60 fractional bits and rounded once to Q16.16, so each stored constant is
//! within 1/2 LSB of the exact value for the configuration's Q16.16 inputs.
//!
//! Every function is a `const fn`, so a firmware validates its
//! configuration when it is compiled (`const GAIT: Gait = ...`) and carries
//! none of this code: on an 8-bit AVR, 128-bit arithmetic runs to tens of
//! kilobytes of flash. At run time it is the same computation.
//!
//! Method: exp by range reduction x = k ln 2 + r, |r| <= ln 2 / 2, and the
//! Taylor series of e^r to 25 terms (below 2^-60); square root by Newton
//! iteration on integers; division by one 128-bit division when the
//! dividend shifted by 60 bits fits, else by long division in 15-bit
//! chunks (the same quotient, truncated toward zero).
//! Error: the tests hold exp, cosh^2 - sinh^2, sqrt and division to
//! 4,096 units of 2^-60 or better; the tables built from them are within
//! 1/2 LSB of the reference engine's (`gait-fixed/tests/reference.rs`).
//! Overflow: every operation is checked and returns `None` past the `i128`
//! range; validation turns that into an error instead of wrapping.

use fixed::types::I16F16;

/// Fractional bits.
const F: u32 = 60;
/// ln 2 in Q60.
const LN2: i128 = 799_144_290_325_165_979;
/// pi in Q60.
pub const PI: W = W(3_622_009_729_038_561_421);

/// `?` for `Option` in a `const fn`.
macro_rules! q {
    ($e:expr) => {
        match $e {
            Some(v) => v,
            None => return None,
        }
    };
}
pub(crate) use q;

/// `x` as an `i64`, when it is one.
const fn half_width(x: i128) -> Option<i64> {
    if x >= i64::MIN as i128 && x <= i64::MAX as i128 {
        Some(x as i64)
    } else {
        None
    }
}

/// a 2^60 / b (b not zero) by long division, the remainder's 60
/// fractional bits in four 15-bit chunks; `None` past the range.
const fn by_chunks(a: i128, b: i128) -> Option<W> {
    let hi = q!((a / b).checked_mul(1 << F));
    let mut r = a % b;
    let mut lo: i128 = 0;
    let mut k = 0;
    while k < 4 {
        r = q!(r.checked_mul(1 << (F / 4)));
        lo = (lo << (F / 4)) + r / b;
        r %= b;
        k += 1;
    }
    match hi.checked_add(lo) {
        Some(v) => Some(W(v)),
        None => None,
    }
}

/// A Q67.60 number.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub struct W(pub i128);

impl W {
    /// 0.
    pub const ZERO: W = W(0);
    /// 1.
    pub const ONE: W = W(1 << F);

    /// From a Q16.16 value, exactly.
    pub const fn from_q16(x: I16F16) -> W {
        W((x.to_bits() as i128) << (F - 16))
    }

    /// From an integer.
    pub const fn int(n: i64) -> W {
        W((n as i128) << F)
    }

    /// To Q16.16, rounded to nearest; `None` when out of range.
    pub const fn to_q16(self) -> Option<I16F16> {
        let r = (self.0 >> (F - 16)) + ((self.0 >> (F - 17)) & 1);
        if r > i32::MAX as i128 || r < i32::MIN as i128 {
            None
        } else {
            Some(I16F16::from_bits(r as i32))
        }
    }

    /// To Q8.24 bits, rounded to nearest; `None` when out of range.
    pub const fn to_q24(self) -> Option<i32> {
        let r = (self.0 >> (F - 24)) + ((self.0 >> (F - 25)) & 1);
        if r > i32::MAX as i128 || r < i32::MIN as i128 {
            None
        } else {
            Some(r as i32)
        }
    }

    /// Whether `self < o`.
    pub const fn lt(self, o: W) -> bool {
        self.0 < o.0
    }

    /// `self + o`, `None` on overflow.
    pub const fn add(self, o: W) -> Option<W> {
        match self.0.checked_add(o.0) {
            Some(v) => Some(W(v)),
            None => None,
        }
    }

    /// `self - o`, `None` on overflow.
    pub const fn sub(self, o: W) -> Option<W> {
        match self.0.checked_sub(o.0) {
            Some(v) => Some(W(v)),
            None => None,
        }
    }

    /// `self * o`, floored to 2^-60; `None` past the range. Both factors
    /// are split into their integer and fractional parts, so every partial
    /// product fits whenever the result does. Out of line (which changes
    /// nothing at compile time): inlined at validation's call sites, the
    /// AVR build of run-time validation failed, LLVM's AVR backend
    /// reporting 6,170 fixups it could not encode ("value evaluated as
    /// 72104 is out of range"; docs/AVR-TOOLCHAIN.md), and on Cortex-M it
    /// is about 6 KB smaller within 2 % of the instructions.
    #[inline(never)]
    pub const fn mul(self, o: W) -> Option<W> {
        // Factors below 2^63 in bits (most of validation's): the whole
        // product cannot overflow (|a b| <= 2^126), the same floor
        // without the overflow check of a 128-bit multiply (a long
        // library call on 32-bit chips).
        if let (Some(a), Some(b)) = (half_width(self.0), half_width(o.0)) {
            return Some(W((a as i128 * b as i128) >> F));
        }
        if let Some(p) = self.0.checked_mul(o.0) {
            return Some(W(p >> F));
        }
        let mask = (1 << F) - 1;
        let (ah, al) = (self.0 >> F, self.0 & mask);
        let (bh, bl) = (o.0 >> F, o.0 & mask);
        let high = q!(q!(ah.checked_mul(bh)).checked_mul(1 << F));
        let cross = q!(q!(ah.checked_mul(bl)).checked_add(q!(al.checked_mul(bh))));
        // al, bl < 2^60: their product fits.
        let low = (al * bl) >> F;
        match q!(high.checked_add(cross)).checked_add(low) {
            Some(v) => Some(W(v)),
            None => None,
        }
    }

    /// `self / o`, `None` for division by zero or overflow. Out of line,
    /// as [`W::mul`].
    #[inline(never)]
    pub const fn div(self, o: W) -> Option<W> {
        let (a, b) = (self.0, o.0);
        if b == 0 {
            return None;
        }
        // |a| < 2^67: a 2^60 fits, and one division gives what the chunks
        // below give, a 2^60 / b truncated toward zero (each chunk's
        // quotient and remainder truncate the same way), in a ninth of
        // the 128-bit divisions. It cannot overflow: |a 2^60 / b| < 2^127.
        if a.unsigned_abs() < 1 << 67 {
            return Some(W((a << F) / b));
        }
        by_chunks(a, b)
    }

    /// `-self`.
    pub const fn neg(self) -> W {
        W(-self.0)
    }

    /// `self / 2`, exactly (truncating the last of 60 bits).
    pub const fn half(self) -> W {
        W(self.0 / 2)
    }

    /// e^self, for |self| <= 40.
    pub const fn exp(self) -> Option<W> {
        if self.0 > (40i128 << F) || self.0 < -(40i128 << F) {
            return None;
        }
        let k = (self.0 + (LN2 >> 1)).div_euclid(LN2);
        let r = W(self.0 - k * LN2);
        let mut term = W::ONE;
        let mut sum = W::ONE;
        let mut n = 1;
        while n <= 25 {
            term = W(q!(term.mul(r)).0 / n);
            sum = q!(sum.add(term));
            n += 1;
        }
        if k >= 0 {
            match sum.0.checked_mul(1i128 << k) {
                Some(v) => Some(W(v)),
                None => None,
            }
        } else {
            Some(W(sum.0 >> (-k)))
        }
    }

    /// (cosh self, sinh self).
    pub const fn cosh_sinh(self) -> Option<(W, W)> {
        let (p, m) = (q!(self.exp()), q!(self.neg().exp()));
        Some((q!(p.add(m)).half(), q!(p.sub(m)).half()))
    }

    /// |self|.
    pub const fn abs(self) -> W {
        W(self.0.abs())
    }

    /// (sin self, cos self), for |self| <= 64: reduced by whole turns to
    /// r in [-pi, pi), then the Taylor series to 30 terms (the last below
    /// pi^31/31! < 2^-61).
    pub const fn sin_cos(self) -> Option<(W, W)> {
        if self.0 > (64i128 << F) || self.0 < -(64i128 << F) {
            return None;
        }
        let tau = 2 * PI.0;
        let r = W((self.0 + PI.0).rem_euclid(tau) - PI.0);
        r.sin_cos_series(15)
    }

    /// (sin self, cos self) by `terms` terms of each Taylor series beyond
    /// the first, for |self| <= pi (the last term x^(2 terms + 1) / (2
    /// terms + 1)!).
    pub const fn sin_cos_series(self, terms: i128) -> Option<(W, W)> {
        let x2 = q!(self.mul(self));
        let (mut sin, mut cos) = (self, W::ONE);
        let (mut s_term, mut c_term) = (self, W::ONE);
        let mut n = 1;
        while n <= terms {
            // x^(2n+1)/(2n+1)! and x^(2n)/(2n)! from the terms before.
            s_term = W(q!(s_term.mul(x2)).0 / ((2 * n) * (2 * n + 1))).neg();
            c_term = W(q!(c_term.mul(x2)).0 / ((2 * n - 1) * (2 * n))).neg();
            sin = q!(sin.add(s_term));
            cos = q!(cos.add(c_term));
            n += 1;
        }
        Some((sin, cos))
    }

    /// The smaller of `self` and `o`.
    pub const fn min(self, o: W) -> W {
        if self.lt(o) {
            self
        } else {
            o
        }
    }

    /// The larger of `self` and `o`.
    pub const fn max(self, o: W) -> W {
        if self.lt(o) {
            o
        } else {
            self
        }
    }

    /// sqrt(self), for self >= 0, floored to 2^-60 below 2^6 and to
    /// 2^(-60+k) above 2^(6+2k-2).
    pub const fn sqrt(self) -> Option<W> {
        if self.0 < 0 {
            return None;
        }
        // sqrt(a 2^-60) = sqrt(a 2^(60-2k)) 2^(k-60): the largest 60 - 2k
        // that keeps a 2^(60-2k) inside i128.
        let spare = self.0.leading_zeros() as i32 - 2;
        let k = if spare >= F as i32 {
            0
        } else {
            (F as i32 - spare + 1) / 2
        };
        let n = self.0 << (F as i32 - 2 * k);
        Some(W(isqrt(n) << k))
    }
}

/// Integer square root of n >= 0, floor.
const fn isqrt(n: i128) -> i128 {
    if n < 2 {
        return n;
    }
    let bits = 128 - n.leading_zeros();
    let mut x: i128 = 1 << bits.div_ceil(2);
    loop {
        let y = (x + n / x) / 2;
        if y >= x {
            return x;
        }
        x = y;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: W, b: W, ulps: i128) -> bool {
        (a.0 - b.0).abs() <= ulps
    }

    /// Random i128 bits of about `bits` magnitude, either sign (an LCG,
    /// no dependency).
    fn draws(n: usize, seed: u64) -> impl Iterator<Item = (i128, i128)> {
        let mut z = seed;
        let mut next = move || {
            z = z
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            z
        };
        (0..n).map(move |_| {
            let mut one = || {
                let bits = next() % 128;
                let v = ((u128::from(next()) << 64 | u128::from(next())) >> (127 - bits)) as i128;
                if next() & 1 == 0 {
                    v
                } else {
                    -v
                }
            };
            (one(), one())
        })
    }

    /// The long division in chunks is a 2^60 / b truncated toward zero,
    /// which the one division for |a| < 2^67 gives natively.
    #[test]
    fn the_chunks_divide_as_one_division() {
        let mut tried = 0;
        for (a, b) in draws(100_000, 2) {
            let a = a >> 60;
            if b == 0 || a.unsigned_abs() >= 1 << 67 {
                continue;
            }
            tried += 1;
            assert_eq!(by_chunks(a, b), Some(W((a << F) / b)), "{a} {b}");
            assert_eq!(W(a).div(W(b)), Some(W((a << F) / b)), "{a} {b}");
        }
        assert!(tried > 50_000, "{tried}");
    }

    #[test]
    fn exp_identities() {
        assert_eq!(W::ZERO.exp(), Some(W::ONE));
        assert!(close(W(LN2).exp().unwrap(), W::int(2), 64));
        let a = W(3 * (1 << F) / 7);
        let b = W(-(11 * (1 << F)) / 5);
        let lhs = a.exp().unwrap().mul(b.exp().unwrap()).unwrap();
        let rhs = a.add(b).unwrap().exp().unwrap();
        assert!(close(lhs, rhs, 256));
        let (c, s) = W(2 * (1 << F) + 12345).cosh_sinh().unwrap();
        let one = c.mul(c).unwrap().sub(s.mul(s).unwrap()).unwrap();
        assert!(close(one, W::ONE, 4096));
    }

    #[test]
    fn sine_and_cosine_identities() {
        // sin^2 + cos^2 = 1, and the double angle, across the range used.
        for k in -60..=60 {
            let x = W(k * (1 << F) / 2 + 98_765);
            let (s, c) = x.sin_cos().unwrap();
            let one = s.mul(s).unwrap().add(c.mul(c).unwrap()).unwrap();
            assert!(close(one, W::ONE, 256), "{k}");
            let (s2, _) = W(2 * x.0).sin_cos().unwrap();
            let double = W::int(2).mul(s.mul(c).unwrap()).unwrap();
            assert!(close(s2, double, 1024), "{k}");
        }
        // sin(pi/6) = 1/2.
        let (s, _) = PI_SIXTH.sin_cos().unwrap();
        assert!(close(s, W::ONE.half(), 256));
        // Whole turns away, the same values.
        let (s7, c7) = W(PI_SIXTH.0 + 2 * PI.0).sin_cos().unwrap();
        assert!(close(s7, W::ONE.half(), 1024) && close(c7, PI_SIXTH.sin_cos().unwrap().1, 1024));
        assert_eq!(W::int(65).sin_cos(), None);
    }

    /// pi/6 in Q60.
    const PI_SIXTH: W = W(603_668_288_173_093_570);

    #[test]
    fn sqrt_and_division_invert_multiplication() {
        let x = W(43 * (1 << F) + 987_654_321);
        let r = x.sqrt().unwrap();
        assert!(close(r.mul(r).unwrap(), x, 64));
        let y = W(-(5 << F) / 3);
        let z = x.div(y).unwrap();
        assert!(close(z.mul(y).unwrap(), x, 64));
        assert_eq!(x.div(W::ZERO), None);
    }
}

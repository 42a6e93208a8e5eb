//! High-precision arithmetic for validation only: Q67.60 in `i128`.
//!
//! Everything [`crate::Config::validate`] derives (omega, cosh and sinh on
//! the tick grid, matrix inverses, the start curve) is computed here with
//! 60 fractional bits and rounded once to Q16.16, so each stored constant is
//! within 1/2 LSB of the exact value for the configuration's Q16.16 inputs.
//! It runs once per configuration; on AVR the `i128` helpers are slow
//! (thousands of cycles each) but never on the plan or tick path.
//!
//! Method: exp by range reduction x = k ln 2 + r, |r| <= ln 2 / 2, and the
//! Taylor series of e^r to 2^-60; square root by Newton iteration on
//! integers; division as `i128` division. Error: below 2^-56 relative for
//! the magnitudes validation uses (|x| <= 16 for exp).
//! Overflow: every operation is checked and returns `None` past the `i128`
//! range; `validate` turns that into an error instead of wrapping. Within
//! the configuration ranges no value comes near it (all stay below 2^20).

use fixed::types::I16F16;

/// Fractional bits.
const F: u32 = 60;
/// ln 2 in Q60.
const LN2: i128 = 799_144_290_325_165_979;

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
    pub fn to_q16(self) -> Option<I16F16> {
        let r = (self.0 >> (F - 16)) + ((self.0 >> (F - 17)) & 1);
        i32::try_from(r).ok().map(I16F16::from_bits)
    }

    /// To Q32.32 bits, rounded; `None` when out of range.
    pub fn to_q32(self) -> Option<i64> {
        let r = (self.0 >> (F - 32)) + ((self.0 >> (F - 33)) & 1);
        i64::try_from(r).ok()
    }

    /// `self + o`, `None` on overflow.
    pub fn add(self, o: W) -> Option<W> {
        self.0.checked_add(o.0).map(W)
    }

    /// `self - o`, `None` on overflow.
    pub fn sub(self, o: W) -> Option<W> {
        self.0.checked_sub(o.0).map(W)
    }

    /// `self * o`, `None` on overflow. Splits one factor so the partial
    /// products fit: exact to 2^-60.
    pub fn checked_mul(self, o: W) -> Option<W> {
        let (a, b) = (self.0, o.0);
        let (bh, bl) = (b >> F, b & ((1 << F) - 1));
        let high = a.checked_mul(bh)?;
        let low = a.checked_mul(bl)? >> F;
        high.checked_add(low).map(W)
    }

    /// `self / o`, `None` for division by zero or overflow.
    pub fn checked_div(self, o: W) -> Option<W> {
        if o.0 == 0 {
            return None;
        }
        // (a << F) / b without overflow: long division in two steps.
        let (a, b) = (self.0, o.0);
        let q1 = a / b;
        let r1 = a % b;
        let hi = q1.checked_mul(1 << F)?;
        // r1 < |b| < 2^127; r1 << F may overflow, so scale in 4 chunks.
        let mut r = r1;
        let mut lo: i128 = 0;
        for _ in 0..4 {
            r = r.checked_mul(1 << (F / 4))?;
            lo = (lo << (F / 4)) + r / b;
            r %= b;
        }
        hi.checked_add(lo).map(W)
    }

    /// `-self`.
    pub const fn neg(self) -> W {
        W(-self.0)
    }

    /// e^self, for |self| <= 40.
    pub fn exp(self) -> Option<W> {
        if self.0.abs() > (40i128 << F) {
            return None;
        }
        let k = (self.0 + (LN2 >> 1)).div_euclid(LN2);
        let r = W(self.0 - k * LN2);
        // Taylor series of e^r, |r| <= 0.35: 25 terms reach below 2^-60.
        let mut term = W::ONE;
        let mut sum = W::ONE;
        for n in 1..=25 {
            term = W(term.checked_mul(r)?.0 / n);
            sum = sum.add(term)?;
        }
        let k = i32::try_from(k).ok()?;
        if k >= 0 {
            sum.0.checked_mul(1i128 << k).map(W)
        } else {
            Some(W(sum.0 >> (-k)))
        }
    }

    /// (cosh self, sinh self).
    pub fn cosh_sinh(self) -> Option<(W, W)> {
        let (p, m) = (self.exp()?, self.neg().exp()?);
        Some((W(p.add(m)?.0 / 2), W(p.sub(m)?.0 / 2)))
    }

    /// sqrt(self), for self >= 0.
    pub fn sqrt(self) -> Option<W> {
        if self.0 < 0 {
            return None;
        }
        // sqrt(a 2^-60) = sqrt(a 2^60) 2^-60: integer sqrt of a << 60.
        // a << 60 overflows for a >= 2^67: validation's inputs stay far below.
        let n = self.0.checked_mul(1 << F)?;
        Some(W(isqrt(n)))
    }
}

/// Integer square root, floor.
fn isqrt(n: i128) -> i128 {
    if n < 2 {
        return n;
    }
    // Start above the root: 2^ceil(bits/2).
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

    #[test]
    fn exp_identities() {
        // e^a e^b = e^(a+b), e^ln2 = 2, e^0 = 1.
        assert_eq!(W::ZERO.exp(), Some(W::ONE));
        assert!(close(W(LN2).exp().unwrap(), W::int(2), 64));
        let a = W(3 * (1 << F) / 7);
        let b = W(-(11 * (1 << F)) / 5);
        let lhs = a.exp().unwrap().checked_mul(b.exp().unwrap()).unwrap();
        let rhs = a.add(b).unwrap().exp().unwrap();
        assert!(close(lhs, rhs, 256));
        // cosh^2 - sinh^2 = 1.
        let (c, s) = W(2 * (1 << F) + 12345).cosh_sinh().unwrap();
        let one = c.checked_mul(c).unwrap().sub(s.checked_mul(s).unwrap()).unwrap();
        assert!(close(one, W::ONE, 4096));
    }

    #[test]
    fn sqrt_and_division_invert_multiplication() {
        let x = W(43 * (1 << F) + 987_654_321);
        let r = x.sqrt().unwrap();
        assert!(close(r.checked_mul(r).unwrap(), x, 64));
        let y = W(-(5 << F) / 3);
        let z = x.checked_div(y).unwrap();
        assert!(close(z.checked_mul(y).unwrap(), x, 64));
        assert_eq!(x.checked_div(W::ZERO), None);
    }
}

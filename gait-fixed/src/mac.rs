//! The engine's one product: `acc + a * b` for 32-bit `a`, `b` into a 64-bit
//! sum, exact (modulo 2^64, which the sums never reach: see [`crate::math`]).
//!
//! Integer arithmetic, so every implementation gives the same bits; each
//! target gets the fastest one it has:
//! - AVR has an 8x8 multiplier and no wide product: `i64` multiplication
//!   calls a generic 64x64 routine (about 830 cycles on the ATmega2560,
//!   measured in simavr). Here 16 `mul`s accumulate the unsigned product
//!   straight into the sum's bytes, then two conditional subtractions make
//!   it signed (a = a_u - 2^32 when a < 0, so
//!   `a b = a_u b_u - 2^32 (b_u [a < 0] + a_u [b < 0])` modulo 2^64).
//! - ARMv6-M (Cortex-M0: no 32x32->64 multiply; told apart from ARMv7-M by
//!   its lack of 32-bit atomics) multiplies 16-bit halves with four 32-bit
//!   `muls` instead of calling `__aeabi_lmul`.
//! - Elsewhere (x86-64, AArch64, Cortex-M3's `smull`) the `i64` product.

/// `acc + a * b`, wrapping (never reached; see the module's bound).
#[inline(always)]
pub fn mac(acc: i64, a: i32, b: i32) -> i64 {
    crate::count::product();
    imp::mac(acc, a, b)
}

/// `a * b` for a 64-bit `b`, wrapping like `i64::wrapping_mul`: with
/// b = bh 2^32 + bl (bl unsigned), a b = a bl + 2^32 (a bh mod 2^32), and
/// a bl = a (bl as i32) + 2^32 a when bl >= 2^31.
#[inline(always)]
pub fn mul_wide(a: i32, b: i64) -> i64 {
    let (bh, bl) = ((b >> 32) as i32, b as u32);
    let mut p = mac(0, a, bl as i32);
    if bl >= 1 << 31 {
        p = p.wrapping_add(i64::from(a) << 32);
    }
    p.wrapping_add(i64::from(a.wrapping_mul(bh)) << 32)
}

/// `p / 2^32` rounded to nearest, ties up: `(p + 2^31) >> 32`, computed as
/// the high word plus bit 31 in 32-bit arithmetic. The same bits; written
/// so because LLVM's AVR backend miscompiled `(p + (1 << 31)) >> 32` after
/// a product (it added the constant with `subi`/`sbci`, whose borrow then
/// fed the upper bytes' `adc` as a carry: 0 came out as 1).
#[inline(always)]
pub fn round_high(p: i64) -> i32 {
    ((p >> 32) as i32).wrapping_add(((p as u32) >> 31) as i32)
}

/// `p >> 30` for a `p` whose result fits 32 bits (|p| < 2^61), from the
/// two 32-bit halves: the same bits as the `i64` shift, which LLVM's AVR
/// backend does one bit at a time.
#[inline(always)]
pub fn shr30(p: i64) -> i32 {
    (((p >> 32) as i32) << 2) | ((p as u32) >> 30) as i32
}

/// `acc + a * b` from four 16x16 products, for chips without a long multiply.
#[inline(always)]
pub fn mac_halves(acc: i64, a: i32, b: i32) -> i64 {
    // a = ah 2^16 + al with ah signed and al unsigned (16 bits each): each
    // partial product fits 32 bits (|ah bl| < 2^31, al bl < 2^32).
    let (ah, al) = (a >> 16, a & 0xFFFF);
    let (bh, bl) = (b >> 16, b & 0xFFFF);
    let low = (al as u32).wrapping_mul(bl as u32);
    let mid = i64::from(ah * bl) + i64::from(al * bh);
    let high = i64::from(ah * bh);
    acc.wrapping_add(high << 32)
        .wrapping_add(mid << 16)
        .wrapping_add(i64::from(low))
}

#[cfg(not(any(
    target_arch = "avr",
    all(target_arch = "arm", not(target_has_atomic = "32"))
)))]
mod imp {
    #[inline(always)]
    pub fn mac(acc: i64, a: i32, b: i32) -> i64 {
        acc.wrapping_add(i64::from(a) * i64::from(b))
    }
}

#[cfg(all(target_arch = "arm", not(target_has_atomic = "32")))]
mod imp {
    pub use super::mac_halves as mac;
}

#[cfg(target_arch = "avr")]
#[allow(unsafe_code)]
mod imp {
    #[inline(always)]
    pub fn mac(acc: i64, a: i32, b: i32) -> i64 {
        let [a0, a1, a2, a3] = a.to_le_bytes();
        let [b0, b1, b2, b3] = b.to_le_bytes();
        let [mut c0, mut c1, mut c2, mut c3, mut c4, mut c5, mut c6, mut c7] = acc.to_le_bytes();
        // SAFETY: register-only arithmetic. `mul` writes r1:r0; r0 is the
        // compiler's scratch register and r1 (its zero register) is
        // cleared again before the end; no operand is r1 (see below).
        unsafe {
            core::arch::asm!(
            "clr {z}",
            // a0 b0 into bytes 0..
            "mul {a0}, {b0}", "add {c0}, r0", "adc {c1}, r1", "adc {c2}, {z}", "adc {c3}, {z}", "adc {c4}, {z}", "adc {c5}, {z}", "adc {c6}, {z}", "adc {c7}, {z}",
            // a0 b1 into bytes 1..
            "mul {a0}, {b1}", "add {c1}, r0", "adc {c2}, r1", "adc {c3}, {z}", "adc {c4}, {z}", "adc {c5}, {z}", "adc {c6}, {z}", "adc {c7}, {z}",
            // a1 b0 into bytes 1..
            "mul {a1}, {b0}", "add {c1}, r0", "adc {c2}, r1", "adc {c3}, {z}", "adc {c4}, {z}", "adc {c5}, {z}", "adc {c6}, {z}", "adc {c7}, {z}",
            // a0 b2 into bytes 2..
            "mul {a0}, {b2}", "add {c2}, r0", "adc {c3}, r1", "adc {c4}, {z}", "adc {c5}, {z}", "adc {c6}, {z}", "adc {c7}, {z}",
            // a1 b1 into bytes 2..
            "mul {a1}, {b1}", "add {c2}, r0", "adc {c3}, r1", "adc {c4}, {z}", "adc {c5}, {z}", "adc {c6}, {z}", "adc {c7}, {z}",
            // a2 b0 into bytes 2..
            "mul {a2}, {b0}", "add {c2}, r0", "adc {c3}, r1", "adc {c4}, {z}", "adc {c5}, {z}", "adc {c6}, {z}", "adc {c7}, {z}",
            // a0 b3 into bytes 3..
            "mul {a0}, {b3}", "add {c3}, r0", "adc {c4}, r1", "adc {c5}, {z}", "adc {c6}, {z}", "adc {c7}, {z}",
            // a1 b2 into bytes 3..
            "mul {a1}, {b2}", "add {c3}, r0", "adc {c4}, r1", "adc {c5}, {z}", "adc {c6}, {z}", "adc {c7}, {z}",
            // a2 b1 into bytes 3..
            "mul {a2}, {b1}", "add {c3}, r0", "adc {c4}, r1", "adc {c5}, {z}", "adc {c6}, {z}", "adc {c7}, {z}",
            // a3 b0 into bytes 3..
            "mul {a3}, {b0}", "add {c3}, r0", "adc {c4}, r1", "adc {c5}, {z}", "adc {c6}, {z}", "adc {c7}, {z}",
            // a1 b3 into bytes 4..
            "mul {a1}, {b3}", "add {c4}, r0", "adc {c5}, r1", "adc {c6}, {z}", "adc {c7}, {z}",
            // a2 b2 into bytes 4..
            "mul {a2}, {b2}", "add {c4}, r0", "adc {c5}, r1", "adc {c6}, {z}", "adc {c7}, {z}",
            // a3 b1 into bytes 4..
            "mul {a3}, {b1}", "add {c4}, r0", "adc {c5}, r1", "adc {c6}, {z}", "adc {c7}, {z}",
            // a2 b3 into bytes 5..
            "mul {a2}, {b3}", "add {c5}, r0", "adc {c6}, r1", "adc {c7}, {z}",
            // a3 b2 into bytes 5..
            "mul {a3}, {b2}", "add {c5}, r0", "adc {c6}, r1", "adc {c7}, {z}",
            // a3 b3 into bytes 6..
            "mul {a3}, {b3}", "add {c6}, r0", "adc {c7}, r1",
            // signed: subtract b_u 2^32 if a < 0, a_u 2^32 if b < 0
            "sbrs {a3}, 7", "rjmp 1f",
            "sub {c4}, {b0}", "sbc {c5}, {b1}", "sbc {c6}, {b2}", "sbc {c7}, {b3}",
            "1:",
            "sbrs {b3}, 7", "rjmp 2f",
            "sub {c4}, {a0}", "sbc {c5}, {a1}", "sbc {c6}, {a2}", "sbc {c7}, {a3}",
            "2:",
            "clr r1",
            // inout, not in: LLVM gives an input byte it knows is zero the
            // zero register r1, which the first `mul` overwrites; an
            // operand the asm may write cannot be r1.
            a0 = inout(reg) a0 => _, a1 = inout(reg) a1 => _,
            a2 = inout(reg) a2 => _, a3 = inout(reg) a3 => _,
            b0 = inout(reg) b0 => _, b1 = inout(reg) b1 => _,
            b2 = inout(reg) b2 => _, b3 = inout(reg) b3 => _,
            c0 = inout(reg) c0, c1 = inout(reg) c1, c2 = inout(reg) c2, c3 = inout(reg) c3,
            c4 = inout(reg) c4, c5 = inout(reg) c5, c6 = inout(reg) c6, c7 = inout(reg) c7,
            z = out(reg) _,
            options(pure, nomem, nostack),
            );
        }
        i64::from_le_bytes([c0, c1, c2, c3, c4, c5, c6, c7])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The halves agree with the `i64` product at the edges and on a
    /// pseudo-random sample (the AVR routine is checked on the chip, by
    /// the golden vectors and `cargo xcheck report --targets`' product check).
    #[test]
    fn halves_are_the_exact_product() {
        let edges = [
            0,
            1,
            -1,
            0xFFFF,
            0x1_0000,
            -0x1_0000,
            0x7FFF_FFFF,
            i32::MIN,
            -0x8000,
            0x8000,
        ];
        let mut x = 0x1234_5678u32;
        let mut values: std::vec::Vec<i32> = edges.to_vec();
        for _ in 0..2000 {
            x = x.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
            values.push(x as i32 >> (x % 17));
        }
        for (k, &a) in values.iter().enumerate() {
            for &b in values.iter().skip(k % 7).step_by(97) {
                let acc = i64::from(a) << 3;
                let want = acc.wrapping_add(i64::from(a) * i64::from(b));
                assert_eq!(mac_halves(acc, a, b), want, "{a} {b}");
                assert_eq!(mac(acc, a, b), want, "{a} {b}");
                let wide = (i64::from(b) << (a as u32 % 33)) ^ i64::from(a);
                assert_eq!(
                    mul_wide(a, wide),
                    i64::from(a).wrapping_mul(wide),
                    "{a} {wide}"
                );
                let p = want >> 2;
                assert_eq!(i64::from(round_high(p)), (p + (1 << 31)) >> 32, "{p}");
                let small = want >> 3;
                assert_eq!(i64::from(shr30(small)), small >> 30, "{small}");
            }
        }
    }
}

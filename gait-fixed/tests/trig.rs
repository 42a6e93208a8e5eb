//! The sine and cosine of `gait_fixed::trig` against the host's f64 sine:
//! host-only checks, kept out of the crate's source, which has no floats.

use gait_fixed::Angle;

const UNIT: f64 = (1u64 << 30) as f64;

/// Angles k pi/128 fall on the table (no remainder), so their sines are
/// the table's entries: each is correctly rounded, within 1/2 unit of
/// 2^-30 plus f64's own error.
#[test]
fn sine_table_is_correctly_rounded() {
    for k in 0..=64u32 {
        let (s, _) = Angle(k << 24).sin_cos();
        let exact = (f64::from(k) * core::f64::consts::PI / 128.0).sin() * UNIT;
        let v = f64::from(s.to_bits());
        assert!((v - exact).abs() <= 0.5 + 1e-6, "{k}: {v} vs {exact}");
    }
}

/// sin and cos over the whole circle: within 2.5 units of 2^-30.
#[test]
fn sine_and_cosine_within_two_and_a_half_units() {
    let mut lcg = gait_types::Lcg::new(0x9e37_79b9);
    for i in 0..20_000u32 {
        let a = lcg.next_u32();
        let u = if i < 64 { i << 24 } else { a };
        let (s, c) = Angle(u).sin_cos();
        let x = f64::from(u) / 4_294_967_296.0 * 2.0 * core::f64::consts::PI;
        assert!(
            (f64::from(s.to_bits()) - x.sin() * UNIT).abs() <= 2.5,
            "sin {u:#x}"
        );
        assert!(
            (f64::from(c.to_bits()) - x.cos() * UNIT).abs() <= 2.5,
            "cos {u:#x}"
        );
    }
}

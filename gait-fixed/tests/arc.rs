//! The square root, atan2, acos and asin of `gait_fixed::arc` against the
//! host's f64: host-only checks, kept out of the crate's source, which has
//! no floats.

use fixed::types::I16F16;
use gait_fixed::arc::{acos, asin, atan2, sqrt};
use gait_fixed::Angle;

/// `a` in radians on (-pi, pi].
fn rad(a: Angle) -> f64 {
    a.0 as i32 as f64 * core::f64::consts::PI / (1u64 << 31) as f64
}

/// The difference of two angles in units of 2^-32 turn.
fn units(a: f64, b: f64) -> f64 {
    let d = libm::remainder(a - b, core::f64::consts::TAU);
    (d * (1u64 << 31) as f64 / core::f64::consts::PI).abs()
}

#[test]
fn square_roots_are_within_half_an_lsb() {
    let mut worst: f64 = 0.0;
    let mut bits: i64 = 1;
    while bits < i64::from(i32::MAX) {
        let x = I16F16::from_bits(bits as i32);
        let got = sqrt(x).to_num::<f64>();
        let want = libm::sqrt(x.to_num::<f64>());
        worst = worst.max((got - want).abs() * 65536.0);
        bits = bits * 3 / 2 + 1;
    }
    assert!(worst <= 0.5 + 1e-9, "{worst} LSB");
}

/// Within 8 units of 2^-32 turn (1.2e-8 rad): 30 rotations in 32-bit
/// coordinates (measured: 6.0).
#[test]
fn atan2_agrees_with_the_host_around_the_circle() {
    let mut worst: f64 = 0.0;
    for k in 0..720 {
        let a = f64::from(k) * core::f64::consts::PI / 360.0 + 0.001;
        for r in [1e-3, 0.05, 1.0, 300.0, 30_000.0] {
            let (x, y) = (r * libm::cos(a), r * libm::sin(a));
            let (qx, qy) = (I16F16::from_num(x), I16F16::from_num(y));
            let want = libm::atan2(qy.to_num::<f64>(), qx.to_num::<f64>());
            worst = worst.max(units(rad(atan2(qy, qx)), want));
        }
    }
    assert!(worst <= 8.0, "{worst} units");
}

/// Within 8 units of 2^-32 turn, near 0 and pi too (measured: 4.3).
#[test]
fn acos_and_asin_agree_with_the_host() {
    let mut worst: f64 = 0.0;
    let mut bits = -65536;
    while bits <= 65536 {
        let c = I16F16::from_bits(bits);
        let v = c.to_num::<f64>();
        worst = worst.max(units(rad(acos(c)), libm::acos(v)));
        worst = worst.max(units(rad(asin(c)), libm::asin(v)));
        bits += 97;
    }
    assert!(worst <= 8.0, "{worst} units");
}

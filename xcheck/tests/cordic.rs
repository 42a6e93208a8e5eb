//! Why gait-fixed has its own sine and cosine: the `cordic` crate's
//! `sin_cos` at Q16.16 against libm, next to gait-fixed's `Angle::sin_cos`.

use fixed::types::I16F16;

#[test]
fn cordic_is_several_lsb_off_and_ours_is_not() {
    let (mut cordic_worst, mut ours_worst) = (0.0f64, 0.0f64);
    for k in -1000..=1000 {
        let rad = f64::from(k) * 0.0031; // about -pi..pi
        let x = I16F16::from_num(rad);
        let exact = x.to_num::<f64>();
        let (s, c) = cordic::sin_cos(x);
        let e = (s.to_num::<f64>() - exact.sin())
            .abs()
            .max((c.to_num::<f64>() - exact.cos()).abs());
        cordic_worst = cordic_worst.max(e * 65536.0);
        let (s, c) = gait_fixed::Angle::from_radians(x).sin_cos();
        let a = f64::from(gait_fixed::Angle::from_radians(x).0 as i32) * std::f64::consts::TAU
            / 4_294_967_296.0;
        let e = (s.to_num::<f64>() - a.sin())
            .abs()
            .max((c.to_num::<f64>() - a.cos()).abs());
        ours_worst = ours_worst.max(e * 65536.0);
    }
    println!(
        "cordic::sin_cos worst {cordic_worst:.2} LSB, Angle::sin_cos worst {ours_worst:.5} LSB"
    );
    assert!(cordic_worst > 4.0, "cordic measured {cordic_worst} LSB");
    assert!(ours_worst < 0.001, "ours measured {ours_worst} LSB");
}

//! The foot check of `gait_fixed::zmp::on_foot` against the rectangle test
//! written out in other arithmetic: i128 rationals on the foot's axes, f64
//! at any heading (host-only, as the crate's source has no floats).

use fixed::types::I16F16;
use gait_fixed::vec2::Unit;
use gait_fixed::{zmp, Angle, Config, Vec2};

/// Heading 0 (unit vector exactly (1, 0)): on the foot shrunk by the
/// margin m iff 2 |share x| <= length - 2m and 2 |share y| <= width - 2m,
/// in exact integers. The offsets step across each edge one LSB at a time.
#[test]
fn on_the_axes_the_edge_is_exact() {
    // Shares 0.75, 0.51, 0.135, 0 and, above 1, -0.44 and -0.69, with
    // margins and separations whose nominal stance keeps the ZMP on the
    // foot (0.75 x 0.045 would not: the feet go 0.07 apart).
    for (f, m, d) in [
        ("0.5", "0", "0.07"),
        ("0.7", "0.004", "0.09"),
        ("0.7", "0", "0.09"),
        ("0.93", "0.02", "0.09"),
        ("1", "0.004", "0.09"),
        ("1.2", "0.01", "0.09"),
        ("1.3", "0", "0.07"),
    ] {
        let mut c = Config::drake();
        c.omega_factor = I16F16::from_str(f).unwrap();
        c.foot_separation = I16F16::from_str(d).unwrap();
        c.zmp_margin = I16F16::from_str(m).unwrap();
        let g = c.validate().unwrap();
        let share = i128::from(g.point_mass_share().to_bits()).abs();
        let margin = 2 * i128::from(c.zmp_margin.to_bits());
        let (l, w) = (
            i128::from(c.foot_length.to_bits()) - margin,
            i128::from(c.foot_width.to_bits()) - margin,
        );
        let u = Unit::of(Angle::ZERO);
        // The edge along the foot: share x = l/2, in LSB (share is Q16.16).
        let edge = |side: i128| {
            if share == 0 {
                1 << 20
            } else {
                (side << 15) / share
            }
        };
        for (side, along) in [(l, true), (w, false)] {
            let e = edge(side);
            for x in (e - 3)..=(e + 3) {
                for sign in [1, -1] {
                    let bits = I16F16::from_bits((sign * x) as i32);
                    let offset = if along {
                        Vec2::new(bits, I16F16::ZERO)
                    } else {
                        Vec2::new(I16F16::ZERO, bits)
                    };
                    let want = 2 * share * x <= side << 16;
                    assert_eq!(
                        zmp::on_foot(&g, offset, u),
                        want,
                        "f={f} along={along} x={x}"
                    );
                }
            }
        }
    }
}

/// Any heading: agrees with the f64 rectangle test (the foot shrunk by the
/// margin) on the stored share and unit vector, except within 1e-9 m of
/// an edge.
#[test]
fn at_any_heading_it_is_the_rectangle_test() {
    let c = Config::drake();
    let g = c.validate().unwrap();
    let share = g.point_mass_share().to_num::<f64>();
    let m = 2.0 * c.zmp_margin.to_num::<f64>();
    let (l, w) = (
        c.foot_length.to_num::<f64>() - m,
        c.foot_width.to_num::<f64>() - m,
    );
    let mut lcg = gait_types::Lcg::new(0x1234_5678);
    let mut next = || lcg.next_u32();
    let (mut on, mut off) = (0, 0);
    for _ in 0..20_000 {
        let heading = Angle(next());
        let u = Unit::of(heading);
        let (cos, sin) = (u.cos.to_num::<f64>(), u.sin.to_num::<f64>());
        let offset = Vec2::new(
            I16F16::from_bits((next() as i32) >> 17),
            I16F16::from_bits((next() as i32) >> 17),
        );
        let (px, py) = (offset.x.to_num::<f64>(), offset.y.to_num::<f64>());
        let along = share * (px * cos + py * sin);
        let across = share * (-px * sin + py * cos);
        let margin = (along.abs() - l / 2.0)
            .abs()
            .min((across.abs() - w / 2.0).abs());
        if margin < 1e-9 {
            continue;
        }
        let want = along.abs() <= l / 2.0 && across.abs() <= w / 2.0;
        assert_eq!(zmp::on_foot(&g, offset, u), want, "{heading:?} {offset:?}");
        if want {
            on += 1;
        } else {
            off += 1;
        }
    }
    assert!(on > 1_000 && off > 1_000, "{on} on, {off} off");
}

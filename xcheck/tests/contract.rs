//! The two engines keep one contract: for every configuration, over the
//! whole float range of every field, `validate` gives the same verdict
//! (accepted, or refused for the same field and reason). The reference
//! gets the value as drawn, the fixed engine its nearest Q16.16 value.
//!
//! Both also put each speed limit's edge (the last grid step validation
//! accepts) at the same step.
//!
//! Cases: `GAIT_PROPTEST_CASES` (default 48) times 64 configurations, and
//! as many decimal configurations for the edges.

use gait_f64 as r;
use proptest::prelude::*;
use r::Field;
use xcheck::crosscheck::cases;

mod common;

fn proptest_config() -> proptest::test_runner::Config {
    common::proptest_config(20_261_215)
}

const LSB: f64 = 1.0 / 65536.0;

/// A value for `field`: mostly inside its range (uniform, or written in
/// decimals), sometimes within a few half-units of an end, sometimes any
/// f64 at all (NaN, infinities, subnormals, huge, negative).
fn value(field: Field) -> impl Strategy<Value = f64> {
    let (lo, hi) = field.range();
    let (lo, hi) = (lo.to_num::<f64>(), hi.to_num::<f64>());
    prop_oneof![
        40 => lo..=hi,
        20 => (lo..=hi, 1i32..6).prop_map(|(v, places)| {
            let s = 10f64.powi(places);
            (v * s).round() / s
        }),
        2 => (any::<bool>(), -4i32..=4).prop_map(move |(top, k)| {
            (if top { hi } else { lo }) + f64::from(k) * LSB / 2.0
        }),
        1 => any::<f64>(),
    ]
}

/// A configuration whose values are drawn by [`value`], with the cycle
/// time often set from omega T/2 drawn around its accepted range, the tick
/// often a divisor of T/2 (exact, or off by a few half-units) and the gap
/// often what the feet leave (D - width, or off by a few half-units), and
/// the body often one that stands as the gait plans (`cases::body_for`,
/// so that the checks after the body's are reached), so that the checks
/// between fields are reached and decided both ways.
fn config() -> impl Strategy<Value = r::Config> {
    let values: Vec<_> = Field::ALL.iter().map(|&f| value(f)).collect();
    (
        values,
        (any::<bool>(), 0.05..3.1f64),
        0u32..35,
        -4i32..=4,
        0u8..3,
        -4i32..=4,
        any::<bool>(),
        any::<bool>(),
    )
        .prop_map(
            |(v, (by_phase, phase), n, dt, gap_kind, dg, split, standing)| {
                let mut c = r::Config::drake();
                for (f, v) in Field::ALL.iter().zip(v) {
                    c.set(*f, v);
                }
                let half = by_phase;
                if by_phase {
                    let omega = (c.gravity / c.com_height).sqrt() * c.omega_factor;
                    c.cycle_time = 2.0 * phase / omega;
                }
                if n > 0 {
                    c.tick = c.cycle_time / f64::from(2 * n) + f64::from(dt) * LSB / 2.0;
                }
                if gap_kind == 0 {
                    c.min_foot_gap = c.foot_separation - c.foot_width + f64::from(dg) * LSB / 2.0;
                }
                if standing {
                    for (f, v) in cases::body_for(c.com_height, c.foot_separation) {
                        c.set(f, v);
                    }
                }
                c.yaw_split = if split ^ half {
                    r::YawSplit::Half
                } else {
                    r::YawSplit::Quarter
                };
                c
            },
        )
}

/// The grid step at which the reference's verdict on `c` with `field`
/// set to `bits` grid units changes, searched by bisection between an
/// accepted `lo` and a refused `hi`, each step judged by both engines
/// ([`xcheck::crosscheck::contract::verdict`]): `Err` with what differed
/// at the first step where the two parted.
fn edge(c: &r::Config, field: Field, mut lo: i32, mut hi: i32) -> Result<i32, String> {
    let judge = |bits: i32| {
        let mut c = *c;
        c.set(field, f64::from(bits) * LSB);
        xcheck::crosscheck::contract::verdict(&c)
            .map_err(|e| format!("{field:?} = {bits} LSB: {e}"))
    };
    while hi - lo > 1 {
        let mid = lo + (hi - lo) / 2;
        match judge(mid)? {
            None => lo = mid,
            Some(_) => hi = mid,
        }
    }
    Ok(lo)
}

proptest! {
    #![proptest_config(proptest_config())]

    /// Each speed limit of a decimal configuration moved to the grid step
    /// where the reference stops accepting it: both engines give the same
    /// verdict on every step of the search, the last accepted and the
    /// first refused among them. The margins there are within a fraction
    /// of a grid step of what validation keeps, so the two engines' rules
    /// must agree far closer than the grid (two fuzz findings parted by
    /// 0.5-1.3 LSB of rounding: xcheck/tests/regressions.rs).
    #[test]
    fn both_engines_put_each_speed_limits_edge_at_the_same_step(seed in any::<u64>()) {
        let mut rng = cases::Rng::new(seed);
        let c = cases::config_decimal(&mut rng);
        prop_assume!(c.is_ok());
        let c = c.unwrap();
        prop_assume!(c.validate().is_ok());
        let c = *c.validate().unwrap().config();
        for field in [Field::MaxForward, Field::MaxSide, Field::MaxTurn] {
            let top = field.range().1.to_bits();
            let at = r::config::grid(c.get(field)).unwrap();
            let mut above = c;
            above.set(field, f64::from(top) * LSB);
            if xcheck::crosscheck::contract::verdict(&above).map_err(|e| e.to_string()).unwrap().is_none() {
                continue;
            }
            let e = edge(&c, field, at, top);
            prop_assert!(e.is_ok(), "{}", e.unwrap_err());
        }
    }

    #[test]
    fn both_engines_give_the_same_verdict(configs in proptest::collection::vec(config(), 64)) {
        for c in &configs {
            let v = xcheck::crosscheck::contract::verdict(c);
            prop_assert!(v.is_ok(), "{}", v.unwrap_err());
        }
    }
}

/// The configurations the issue found refused with a false message: small
/// robots (g/H >= 128), whose square root overflowed the derivation
/// ("com_height out of range"), and slow cycles whose products with a
/// first factor of 128 or more overflowed ("cycle_time out of range";
/// found again by the property test above with the old product).
#[test]
fn the_issues_false_refusals_are_judged_alike() {
    for (h, g, f, t) in [
        (0.0766, 9.81, 0.7, 0.2),
        (0.05, 9.81, 0.7, 0.2),
        (0.234, 30.0, 0.7, 0.2),
        (0.05, 30.0, 0.7, 0.2),
    ] {
        let mut c = r::Config::drake();
        c.com_height = h;
        c.gravity = g;
        c.omega_factor = f;
        // omega T/2 within range: a shorter cycle for a faster pendulum.
        c.cycle_time = t;
        c.tick = t / 20.0;
        let vr = c.validate().err();
        let vx = xcheck::crosscheck::convert::config_q(&c).validate().err();
        assert_eq!(vx, vr, "H={h} g={g}");
        assert_ne!(
            vx.map(|e| e.reason),
            Some(r::Reason::OutOfRange),
            "H={h} g={g}"
        );
    }
}

/// A tick whose grid value is that of a divisor of T/2 is accepted by
/// both, and both then tick at T/2n (the issue's 3 ms at T = 0.1922 s:
/// both are 197 units); one that misses by more than the rounding
/// explains (25.1 ms in 0.25 s) is refused by both, and so is one of 33
/// ticks a step or more.
#[test]
fn ticks_are_judged_on_the_grid() {
    let mut c = r::Config::drake();
    c.cycle_time = 0.1922;
    c.tick = 0.003;
    // Steps that fast need servos faster than Drake's.
    c.body.max_joint_speed = [30.0; 6];
    let gr = c.validate().unwrap();
    let gx = xcheck::crosscheck::convert::config_q(&c)
        .validate()
        .unwrap();
    assert_eq!(gr.ticks_per_step(), gx.ticks_per_step());
    assert_eq!(xcheck::crosscheck::convert::q(gr.tick()), gx.tick());
    c.cycle_time = 0.5;
    c.tick = 0.0251;
    let vr = c.validate().unwrap_err();
    assert_eq!(
        vr,
        xcheck::crosscheck::convert::config_q(&c)
            .validate()
            .unwrap_err()
    );
    assert_eq!(
        (vr.field, vr.reason),
        (Field::Tick, r::Reason::TickDoesNotDivideStep)
    );
    c.tick = 0.5 / 66.0;
    let vr = c.validate().unwrap_err();
    assert_eq!(
        vr,
        xcheck::crosscheck::convert::config_q(&c)
            .validate()
            .unwrap_err()
    );
    assert_eq!((vr.field, vr.reason), (Field::Tick, r::Reason::TickCount));
}

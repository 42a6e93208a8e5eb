//! The reference built in f32 (`gait-f32`, the same source as gait-f64
//! with `Real = f32`) walks as the f64 build does: on Drake, through
//! starts, speed changes past every limit, turns and stops, every tick's
//! phase, support and plan agree, and the COM, the feet and the joint
//! angles stay within 0.1 mm and 0.1 mrad of it (measured: 17 um and
//! 12 urad over the walk; f32's relative step is 6e-8).

use gait_f32 as s;
use gait_f64 as d;

/// (ticks, forward, side, turn, action): 0 walk, 1 start, 2 stop.
const SCRIPT: [(u32, f64, f64, f64, u8); 8] = [
    (40, 0.1, 0.0, 0.0, 1),
    (120, 0.3, 0.0, 0.0, 0),
    (120, 0.3, 0.05, 0.6, 0),
    (120, -0.2, -0.03, -0.5, 0),
    (120, 3.0, 0.3, 5.0, 0),
    (200, 0.0, 0.0, 0.0, 2),
    (60, 0.0, 0.03, 0.0, 1),
    (200, 0.0, 0.0, 0.0, 2),
];

#[test]
fn the_f32_build_walks_as_the_f64_one() {
    let gd = d::Config::drake().validate().unwrap();
    let gs = s::Config::drake().validate().unwrap();
    let (mut wd, mut ws) = (d::Walker::new(&gd), s::Walker::new(&gs));
    let (mut worst_m, mut worst_rad, mut ticks, mut plans) = (0.0f64, 0.0f64, 0, 0);
    for (n, f, side, turn, action) in SCRIPT {
        wd.command(d::Command::new(f, side, turn)).unwrap();
        ws.command(s::Command::new(f as f32, side as f32, turn as f32))
            .unwrap();
        match action {
            1 => {
                wd.start().unwrap();
                ws.start().unwrap();
            }
            2 => {
                wd.stop().unwrap();
                ws.stop().unwrap();
            }
            _ => {}
        }
        for _ in 0..n {
            let (td, ts) = (wd.tick(), ws.tick());
            let (a, b) = (&td.sample, &ts.sample);
            let at = format!("tick {}", a.tick);
            assert_eq!(format!("{:?}", a.phase), format!("{:?}", b.phase), "{at}");
            assert_eq!(
                format!("{:?}", a.support),
                format!("{:?}", b.support),
                "{at}"
            );
            assert_eq!(td.plan.is_some(), ts.plan.is_some(), "{at}");
            if let (Some(p), Some(q)) = (&td.plan, &ts.plan) {
                assert_eq!(p.limits.bits(), q.limits.bits(), "{at}");
                plans += 1;
            }
            let lengths = [
                (a.com.position.x, b.com.position.x),
                (a.com.position.y, b.com.position.y),
                (a.left.position.x, b.left.position.x),
                (a.left.position.y, b.left.position.y),
                (a.left.z, b.left.z),
                (a.right.position.x, b.right.position.x),
                (a.right.position.y, b.right.position.y),
                (a.right.z, b.right.z),
            ];
            for (x, y) in lengths {
                worst_m = worst_m.max((x - f64::from(y)).abs());
            }
            let (pd, ps) = (gd.pose(a).angles(), gs.pose(b).angles());
            for (x, y) in pd.iter().zip(ps) {
                worst_rad = worst_rad.max((x - f64::from(y)).abs());
            }
            ticks += 1;
        }
    }
    assert!(plans > 30, "{plans} plans");
    assert!(worst_m < 1e-4, "{worst_m} m apart over {ticks} ticks");
    assert!(worst_rad < 1e-4, "{worst_rad} rad apart over {ticks} ticks");
    println!(
        "f32 against f64 over {ticks} ticks, {plans} plans: {worst_m:.3e} m, {worst_rad:.3e} rad"
    );
}

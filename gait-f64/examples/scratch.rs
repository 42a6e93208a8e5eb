//! scratch
use gait_f64::*;
fn main() {
    let gait = Config::drake().validate().unwrap();
    let mut w = Walker::new(&gait);
    w.command(Command::new(0.0, 0.0, 1.0)).unwrap();
    w.start().unwrap();
    for _ in 0..200 {
        let from = w.planning_input();
        let t = w.tick();
        if let (Some(p), Some(from)) = (t.plan, from) {
            let m = walkability::margins(&gait, &from, &p);
            let held = plan_cycle(&gait, &from, from.command, false);
            let mh = walkability::margins(&gait, &from, &held);
            println!("{} turn {:.4} {} least {:.5}", p.cycle, p.command.turn, p.limits, m.least());
            println!("   m  {:?}", m.0.iter().map(|v| format!("{v:.4}")).collect::<Vec<_>>());
            println!("   mh {:?} {}", mh.0.iter().map(|v| format!("{v:.4}")).collect::<Vec<_>>(), held.limits);
        }
    }
}

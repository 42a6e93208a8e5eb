//! debug comparison
use xcheck::compare::*;
use xcheck::*;
fn main() {
    let mut s = scenario::Scenario::parse(scenario::DEMO).unwrap();
    for seg in &mut s.segments {
        seg.command = convert::command(convert::command_q(seg.command).unwrap());
    }
    let pair = Pair::new(convert::config_q(&s.config)).unwrap();
    let per = pair.fixed.ticks_per_cycle() as u32;
    let mut w = gait_fixed::Walker::new(&pair.fixed);
    let mut plans = vec![];
    for seg in &s.segments {
        w.command(convert::command_q(seg.command).unwrap()).unwrap();
        match seg.action {
            scenario::Action::Start => {
                let _ = w.start();
            }
            scenario::Action::Stop => {
                let _ = w.stop();
            }
            _ => {}
        }
        let ticks = if seg.action == scenario::Action::Stop {
            40 * per
        } else {
            seg.cycles * per
        };
        for _ in 0..ticks {
            let input = w
                .planning_input()
                .map(|cs| (cs, w.target(), w.is_stopping()));
            let t = w.tick();
            if let (Some(i), Some(p)) = (input, t.plan) {
                plans.push((i, p));
            }
            if seg.action == scenario::Action::Stop && w.phase() == gait_fixed::Phase::Standing {
                break;
            }
        }
    }
    let mut e = Errors::default();
    for k in 0..plans.len() {
        let ((cs, target, stopping), p) = &plans[k];
        let next_left = plans
            .get(k + 1)
            .filter(|n| n.1.cycle == p.cycle + 1)
            .map(|n| n.1.left)
            .unwrap_or(p.left);
        cycle(&pair, cs, *target, *stopping, next_left, &mut e, &|| {
            format!("cycle {}", p.cycle)
        });
    }
    println!("{} plans", plans.len());
    for q in Quantity::ALL {
        let st = e.get(q);
        println!(
            "{:14} max {:.3} LSB mean {:.3} at {}",
            q.key(),
            st.max() / LSB,
            st.mean() / LSB,
            st.worst
        );
    }
}

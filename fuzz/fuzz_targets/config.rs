//! Any configuration values: validation accepts (and then a short walk
//! keeps its promises) or names the field; it never panics.
#![no_main]
use arbitrary::Arbitrary;
use fixed::types::I16F16;
use libfuzzer_sys::fuzz_target;

#[derive(Arbitrary, Debug)]
struct Input {
    values: [I16F16; 16],
    half_split: bool,
    events: Vec<gait_fuzz::Event>,
}

fuzz_target!(|input: Input| {
    let v = input.values;
    let c = gait_fixed::Config {
        com_height: v[0],
        gravity: v[1],
        omega_factor: v[2],
        cycle_time: v[3],
        tick: v[4],
        foot_separation: v[5],
        step_height: v[6],
        yaw_split: if input.half_split {
            gait_fixed::YawSplit::Half
        } else {
            gait_fixed::YawSplit::Quarter
        },
        foot_length: v[7],
        foot_width: v[8],
        min_foot_gap: v[9],
        max_forward: v[10],
        max_side: v[11],
        max_turn: v[12],
        max_forward_change: v[13],
        max_side_change: v[14],
        max_turn_change: v[15],
    };
    match c.validate() {
        Ok(g) => {
            let mut events = vec![gait_fuzz::Event::Start, gait_fuzz::Event::Ticks(200)];
            events.extend(input.events.iter().take(64).copied());
            gait_fuzz::drive(&g, &events);
        }
        Err(e) => assert!(!e.to_string().is_empty() && e.to_string().contains(e.field.name())),
    }
});

//! Any sequence of commands (any bits), starts, stops and ticks, at any
//! time, on the Drake configuration: no panic, and every promise holds
//! (speed limits, foot gap, swing height, refused requests change nothing).
#![no_main]
use libfuzzer_sys::fuzz_target;

static GAIT: gait_fixed::Gait = match gait_fixed::Config::drake().validate() {
    Ok(g) => g,
    Err(_) => panic!("Drake is valid"),
};

fuzz_target!(|data: &[u8]| {
    gait_fuzz::drive(&GAIT, &gait_fuzz::events(data));
});

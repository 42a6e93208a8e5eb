//! The random command stream (`gait_golden::stream`) on each of its
//! configurations, each validated when the firmware is compiled: each
//! plan and tick counted, as the golden firmware counts them.
#![no_std]
#![no_main]

use core::fmt::{self, Write};
use cortex_m_rt::entry;
use gait_fixed::Gait;
use gait_golden::stream::{Stream, CONFIGS, PLANS, SEED};
use gait_target_cortex_m::Host;

const fn valid(k: usize) -> Gait {
    match CONFIGS[k].1.validate() {
        Ok(g) => g,
        Err(_) => panic!("invalid stream configuration"),
    }
}

// One static each: a configuration's validation is one constant
// evaluation, within the compiler's step count; four in one are not, and
// the fine one's 32 ticks a step are not either (the joints' speeds over
// its steady walks): the lint says it may be allowed.
static DRAKE: Gait = valid(0);
static FAST: Gait = valid(1);
static SLOW: Gait = valid(2);
#[allow(long_running_const_eval)]
static FINE: Gait = valid(3);
static GAITS: [&Gait; 4] = [&DRAKE, &FAST, &SLOW, &FINE];

#[entry]
fn main() -> ! {
    gait_target_cortex_m::entry(run)
}

fn run(host: &mut Host) -> fmt::Result {
    gait_target_cortex_m::calibrate(host)?;
    for (k, gait) in GAITS.iter().enumerate() {
        host.write_str("# stream ")?;
        host.write_str(CONFIGS[k].0)?;
        host.write_char('\n')?;
        let segments = Stream::new(gait.config(), SEED, 10);
        gait_target_cortex_m::timed(gait, segments, PLANS[k], host)?;
    }
    host.write_str(gait_golden::protocol::END)
}

//! The random command stream: what the chips time beyond the golden
//! scenarios, and what the host's cost property test (`xcheck/cost`)
//! walks. Integers only (`gait_types::Lcg`), so a chip draws the same
//! stream as the host.
//!
//! Each segment starts (one in ten), stops (one in ten) or only sets its
//! command, then runs 1 to 60 ticks; each command component is drawn
//! uniformly up to `factor` times the gait's limit, its sign afresh every
//! segment. The first segment starts from a zero command.

use crate::{Action, Segment};
use fixed::types::I16F16;
use gait_fixed::Config;
use gait_types::Lcg;

/// The plans the Cortex-M firmwares time on each of [`CONFIGS`]: at least
/// 10,000 in all.
pub const PLANS: [u32; 4] = [4000, 2000, 2000, 2000];

/// The plans the ATmega2560 times on each of [`CONFIGS`]: the first
/// plans of the same streams (2,602 timed, each walk ending its
/// segment). Since the joints' speed rule a plan of these streams takes
/// 2.5 (slow) to 22.6 (fine) million cycles at the median, so all of
/// [`PLANS`] are about 102 billion cycles, and simavr runs one chip on one
/// core: 95 core-minutes on a machine that simulated 18 million cycles a
/// second, and CI's report did not finish in its 90 minutes. These are
/// about 48 billion, 6 minutes in two lanes at 56 million a second (fine
/// and slow in one, Drake and fast in the other); the fine configuration,
/// whose plans are the slowest, keeps the largest share of its plans. The
/// host's cost property test and the Cortex-M firmwares still walk all
/// of [`PLANS`].
pub const AVR_PLANS: [u32; 4] = [1000, 500, 500, 600];

/// The segments of the Drake stream the ATmega2560's `spread` firmware
/// walks with a `SpreadWalker` (about a hundred plans): the golden
/// scenarios' table does not fit its SRAM beside a `SpreadWalker`'s
/// stack.
pub const SPREAD_SEGMENTS: usize = 120;

/// The seed of the stream the chips run.
pub const SEED: u32 = 0x5EED_2026;

/// The most ticks a segment runs.
pub const MAX_TICKS: u32 = 60;

/// A stream of segments for a configuration.
#[derive(Clone, Debug)]
pub struct Stream {
    lcg: Lcg,
    max: [i64; 3],
    factor: i64,
    first: bool,
}

impl Stream {
    /// The stream of `seed` for `config`, commands up to `factor` times
    /// its limits.
    pub fn new(config: &Config, seed: u32, factor: u32) -> Stream {
        let bits = |v: I16F16| i64::from(v.to_bits());
        Stream {
            lcg: Lcg::new(seed),
            max: [
                bits(config.max_forward),
                bits(config.max_side),
                bits(config.max_turn),
            ],
            factor: i64::from(factor.max(1)),
            first: true,
        }
    }

    /// A draw in [0, n), from the generator's high bits (an LCG's low
    /// bits repeat with short periods: the lowest alternates).
    fn below(&mut self, n: u64) -> u64 {
        let r = u64::from(self.lcg.next_u32()) << 32 | u64::from(self.lcg.next_u32());
        ((u128::from(r) * u128::from(n)) >> 64) as u64
    }

    /// A draw uniform in [-m, m] (m >= 0), within the Q16.16 range.
    fn component(&mut self, m: i64) -> i32 {
        let v = self.below(2 * m as u64 + 1) as i64 - m;
        v.clamp(i64::from(i32::MIN), i64::from(i32::MAX)) as i32
    }
}

impl Iterator for Stream {
    type Item = Segment;

    fn next(&mut self) -> Option<Segment> {
        let ticks = (self.below(u64::from(MAX_TICKS)) + 1) as u16;
        if self.first {
            self.first = false;
            return Some(Segment {
                action: Action::Start,
                command: [0; 3],
                ticks,
            });
        }
        let action = match self.below(10) {
            0 => Action::Stop,
            1 => Action::Start,
            _ => Action::Walk,
        };
        let [f, s, t] = self.max.map(|m| m * self.factor);
        let command = [self.component(f), self.component(s), self.component(t)];
        Some(Segment {
            action,
            command,
            ticks,
        })
    }
}

/// The configurations the chips run the stream on: the Drake robot and
/// the ends of what validation accepts, each validated when the firmware
/// is compiled.
pub const CONFIGS: [(&str, Config); 4] = [
    ("drake", Config::drake()),
    ("fast", fast()),
    ("slow", slow()),
    ("fine", fine()),
];

/// omega T/2 near its largest (2.97): H 0.1 m, omega factor 1, T 0.6 s;
/// forward, side and turn limits just under the largest validation
/// accepts (0.1446 m/s, as far as the 9 cm legs reach; 0.0444 m/s,
/// 0.4626 rad/s).
const fn fast() -> Config {
    let mut c = Config::drake();
    c.com_height = I16F16::lit("0.1");
    // The Drake body scaled to the COM height.
    c.body.hip_drop = I16F16::lit("0.0044");
    c.body.thigh = I16F16::lit("0.0444");
    c.body.shank = I16F16::lit("0.0444");
    c.body.ankle_height = I16F16::lit("0.0133");
    // And its step height: a 3 cm lift folds the 9 cm legs past the
    // ankle's range.
    c.step_height = I16F16::lit("0.0133");
    c.omega_factor = I16F16::lit("1");
    c.cycle_time = I16F16::lit("0.6");
    c.max_forward = I16F16::lit("0.14");
    c.max_side = I16F16::lit("0.04");
    c.max_turn = I16F16::lit("0.45");
    c.max_forward_change = I16F16::lit("0.15");
    c.max_side_change = I16F16::lit("1");
    c.max_turn_change = I16F16::lit("4");
    // Its 9 cm legs step these limits at 10.7 rad/s (validation refuses
    // slower servos): servos of 12.
    c.body.max_joint_speed = [I16F16::lit("12"); 6];
    c
}

/// omega T/2 near its smallest (0.12) with 2 ticks a step: H 1.5 m, omega
/// factor 0.6, T 0.15 s, tick 37.5 ms; a 0.5 mm ZMP margin, 0.7 mm less
/// than the nominal stance leaves (0.64 x 45 mm of the foot's 30 mm half
/// width), and side steps 10 mm/s.
const fn slow() -> Config {
    let mut c = Config::drake();
    c.com_height = I16F16::lit("1.5");
    // The Drake body scaled to the COM height.
    c.body.hip_drop = I16F16::lit("0.0667");
    c.body.thigh = I16F16::lit("0.6667");
    c.body.shank = I16F16::lit("0.6667");
    c.body.ankle_height = I16F16::lit("0.2");
    c.omega_factor = I16F16::lit("0.6");
    c.cycle_time = I16F16::lit("0.15");
    c.tick = I16F16::lit("0.0375");
    c.zmp_margin = I16F16::lit("0.0005");
    c.max_side = I16F16::lit("0.01");
    c
}

/// 32 ticks a step (the most), omega factor 1.25 (about the largest whose
/// nominal stance keeps the point-mass ZMP on Drake's foot: |1 - f^2| D/2
/// <= W/2 - m): H 0.6 m, T 0.8 s, tick 12.5 ms, the half yaw split; side
/// steps 2.5 mm/s and turns 0.5 rad/s (validation refuses more than 2.79
/// mm/s: a side step with so divergent a pendulum takes much of the
/// foot).
const fn fine() -> Config {
    let mut c = Config::drake();
    c.com_height = I16F16::lit("0.6");
    // The Drake body scaled to the COM height.
    c.body.hip_drop = I16F16::lit("0.0267");
    c.body.thigh = I16F16::lit("0.2667");
    c.body.shank = I16F16::lit("0.2667");
    c.body.ankle_height = I16F16::lit("0.08");
    c.omega_factor = I16F16::lit("1.25");
    c.cycle_time = I16F16::lit("0.8");
    c.tick = I16F16::lit("0.0125");
    c.yaw_split = gait_fixed::YawSplit::Half;
    c.max_side = I16F16::lit("0.0025");
    c.max_turn = I16F16::lit("0.5");
    c
}

//! The firmware's protocol with the host, in one place: the line tags the
//! firmware writes and the host reads, the markers the AVR firmware
//! writes to GPIOR0 around what it times, and a decoder for the words the
//! encoder (`crate::plan_words`, `crate::sample_words`) writes.
//!
//! A line is a tag, then words separated by single spaces. Tags:
//! [`PLAN`], [`SAMPLE`] and [`REFUSED`] for gait-fixed's replay (8 hex
//! digits a word), the lower-case [`REFERENCE_PLAN`], [`REFERENCE_SAMPLE`]
//! and [`REFERENCE_REFUSED`] for gait-f64's (16 hex digits: f64 bits),
//! [`PRODUCT`] for a 64-bit product's two halves, [`COUNTS`] for the
//! firmware's decimal figures (`C sizes WALKER GAIT`, `C plan N`, ...), and
//! [`COMMENT`] for a scenario's name ([`scenario_line`]) and the end
//! ([`END`]).

/// A plan of gait-fixed ([`crate::plan_words`]).
pub const PLAN: char = 'P';
/// A sample of gait-fixed ([`crate::sample_words`]).
pub const SAMPLE: char = 'S';
/// A request gait-fixed refused: the walker's clock.
pub const REFUSED: char = 'E';
/// The body's pose at a sample of gait-fixed ([`crate::pose_words`]).
pub const POSE: char = 'J';
/// A plan of gait-f64 (`reference::plan_words`).
pub const REFERENCE_PLAN: char = 'p';
/// A sample of gait-f64 (`reference::sample_words`).
pub const REFERENCE_SAMPLE: char = 's';
/// A request gait-f64 refused.
pub const REFERENCE_REFUSED: char = 'e';
/// A 64-bit sum of products, high word then low word.
pub const PRODUCT: char = 'M';
/// Figures the firmware counted, in decimal: `C <what> <numbers>`.
pub const COUNTS: char = 'C';
/// A comment: a scenario's name, or the end of the output.
pub const COMMENT: char = '#';
/// The last line of a replay.
pub const END: &str = "# end\n";

/// What a [`COUNTS`] line counts: its second word.
pub mod counts {
    /// `C sizes WALKER GAIT [SPREAD]`: the bytes of a `Walker`, a `Gait`
    /// and (Cortex-M) a `SpreadWalker`.
    pub const SIZES: &str = "sizes";
    /// `C calibrate TICKS INSTRUCTIONS`: SysTick ticks of a loop of known
    /// length (Cortex-M).
    pub const CALIBRATE: &str = "calibrate";
    /// `C plan N`: one plan (Cortex-M, SysTick ticks).
    pub const PLAN: &str = "plan";
    /// `C tick N`: one tick that does not plan.
    pub const TICK: &str = "tick";
    /// `C planning-tick N`: one whole tick that plans.
    pub const PLANNING_TICK: &str = "planning-tick";
    /// `C spread-tick N SAME`: one `SpreadWalker::tick` (Cortex-M,
    /// SysTick ticks), and whether its sample is the `Walker`'s (1) or
    /// not (0).
    pub const SPREAD_TICK: &str = "spread-tick";
    /// `C pose N`: one `Gait::pose`, both legs and the servos.
    pub const POSE: &str = "pose";
    /// `C stack BYTES ROOM`: the golden firmware's stack high-water mark,
    /// the free RAM painted at its start, and the room between the
    /// statics and the stack's top (Cortex-M).
    pub const STACK: &str = "stack";
    /// `C validate N ACCEPTED`: one `Config::validate` run on the chip
    /// (Cortex-M, SysTick ticks), and whether it accepted.
    pub const VALIDATE: &str = "validate";
    /// `C end`: the last count.
    pub const END: &str = "end";
}

/// The tags of gait-fixed's replay, comments included.
pub const FIXED_LINES: [char; 5] = [COMMENT, PLAN, SAMPLE, POSE, REFUSED];
/// The tags of gait-f64's replay, comments included.
pub const REFERENCE_LINES: [char; 4] =
    [COMMENT, REFERENCE_PLAN, REFERENCE_SAMPLE, REFERENCE_REFUSED];

/// Writes the line that opens scenario `name`: `# name`.
pub fn scenario_line(out: &mut impl core::fmt::Write, name: &str) -> core::fmt::Result {
    out.write_char(COMMENT)?;
    out.write_char(' ')?;
    out.write_str(name)?;
    out.write_char('\n')
}

/// The values the AVR firmware writes to GPIOR0 (data address 0x3E), which
/// `runner.c` logs with simavr's cycle counter: each span's cycles are the
/// difference of its two writes, less an empty span's.
pub mod marker {
    /// Before a plan (`plan_cycle`).
    pub const PLAN_START: u8 = 1;
    /// After it.
    pub const PLAN_END: u8 = 2;
    /// Before a tick that does not plan.
    pub const TICK_START: u8 = 3;
    /// After it.
    pub const TICK_END: u8 = 4;
    /// An empty span: its length is the markers' own cost.
    pub const EMPTY_START: u8 = 5;
    /// End of the empty span.
    pub const EMPTY_END: u8 = 6;
    /// Before `products::TIMED` calls of the engine's Q16.16 multiply.
    pub const MUL_START: u8 = 7;
    /// After them.
    pub const MUL_END: u8 = 8;
    /// Before a whole tick that plans (`Walker::tick`: the plan, the
    /// sample and the step on).
    pub const PLANNING_TICK_START: u8 = 9;
    /// After it.
    pub const PLANNING_TICK_END: u8 = 10;
    /// Around the same multiplies with the `fixed` crate's `wrapping_mul`
    /// (the building block before this engine's own).
    pub const FIXED_MUL: (u8, u8) = (11, 12);
    /// Around them with its `saturating_mul`.
    pub const FIXED_SATURATING_MUL: (u8, u8) = (13, 14);
    /// Around `SINES` calls of `cordic::sin_cos`.
    pub const CORDIC_SIN_COS: (u8, u8) = (15, 16);
    /// Around `SINES` calls of the engine's `Angle::sin_cos`, same angles.
    pub const SIN_COS: (u8, u8) = (17, 18);
    /// Before a `Gait::pose` (both legs' inverse kinematics and the
    /// servos) of a tick's sample (the AVR `golden` firmware).
    pub const POSE_START: u8 = 19;
    /// After it.
    pub const POSE_END: u8 = 20;
    /// Before a `SpreadWalker::tick` (the AVR `spread` firmware).
    pub const SPREAD_TICK_START: u8 = 21;
    /// After it.
    pub const SPREAD_TICK_END: u8 = 22;
    /// The building blocks' spans, in report order.
    pub const BLOCKS: [(u8, u8); 4] = [FIXED_MUL, FIXED_SATURATING_MUL, CORDIC_SIN_COS, SIN_COS];
    /// Sines and cosines per building-block span.
    pub const SINES: usize = 16;
}

/// The place of each word in a plan line ([`crate::plan_words`]).
pub mod plan {
    /// The cycle number.
    pub const CYCLE: usize = 0;
    /// The command: forward, side, turn.
    pub const COMMAND: usize = 1;
    /// The start state: x, y, vx, vy.
    pub const START: usize = 4;
    /// The cycle's start yaw.
    pub const YAW_START: usize = 8;
    /// The cycle's turn (angle units).
    pub const TURN: usize = 9;
    /// The waypoint: x, y.
    pub const WAYPOINT: usize = 10;
    /// The end velocity: x, y.
    pub const END_VELOCITY: usize = 12;
    /// The left stance: x, y, yaw.
    pub const LEFT: usize = 14;
    /// The right stance: x, y, yaw.
    pub const RIGHT: usize = 17;
    /// The mid state: x, y, vx, vy.
    pub const MID: usize = 20;
    /// The end state: x, y, vx, vy.
    pub const END: usize = 24;
    /// The stop cycle's final left foot: x, y, yaw (0 when it has none).
    pub const FINAL_LEFT: usize = 28;
    /// The limits that acted (`Limits::bits`).
    pub const LIMITS: usize = 31;
    /// 1 when the plan is a stop cycle (it has a final left foot), else 0.
    pub const STOP: usize = 32;
    /// Words in a plan line.
    pub const WORDS: usize = 33;
}

/// The place of each word in a sample line ([`crate::sample_words`]).
pub mod sample {
    /// The walker's clock.
    pub const TICK: usize = 0;
    /// The phase: standing 0, starting 1, walking 2, stopping 3.
    pub const PHASE: usize = 1;
    /// The support: left 0, right 1, double 2.
    pub const SUPPORT: usize = 2;
    /// The COM: x, y, vx, vy.
    pub const COM: usize = 3;
    /// The COM yaw.
    pub const YAW: usize = 7;
    /// The model ZMP: x, y.
    pub const ZMP: usize = 8;
    /// The point-mass ZMP: x, y.
    pub const ZMP_POINT_MASS: usize = 10;
    /// The left foot: x, y, z, yaw.
    pub const LEFT: usize = 12;
    /// The right foot: x, y, z, yaw.
    pub const RIGHT: usize = 16;
    /// Words in a sample line.
    pub const WORDS: usize = 20;
}

/// The place of each word in a pose line ([`crate::pose_words`]).
pub mod pose {
    /// The twelve joint angles (binary angles, 2^32 a turn), in
    /// `gait_types::JOINT_COLUMNS` order.
    pub const ANGLES: usize = 0;
    /// The twelve servo positions (`i32` bits), in the same order.
    pub const SERVO: usize = 12;
    /// The legs' flags: bits 0-5 the left leg's clamped joints, bit 6
    /// its foot beyond reach; bits 8-14 the same for the right leg.
    pub const FLAGS: usize = 24;
    /// Words in a pose line.
    pub const WORDS: usize = 25;
}

/// Why a line could not be decoded.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DecodeError {
    /// The line is empty.
    Empty,
    /// It has another tag.
    Tag(char),
    /// A word is not hexadecimal, or wider than 64 bits.
    Word(usize),
    /// It has this many words, not the number asked for.
    Count(usize),
}

/// The `N` words of a line with tag `tag`: the decoder of [`crate::write_hex`]
/// (`N` is [`plan::WORDS`] for a plan line, [`sample::WORDS`] for a
/// sample line).
///
/// ```
/// use gait_golden::protocol::{decode, DecodeError};
/// assert_eq!(decode::<2>("M 00000001 fffffffe", 'M'), Ok([1, 0xffff_fffe]));
/// assert_eq!(decode::<2>("M 1", 'M'), Err(DecodeError::Count(1)));
/// ```
pub fn decode<const N: usize>(line: &str, tag: char) -> Result<[u64; N], DecodeError> {
    let mut parts = line.trim_end().split(' ');
    let first = parts
        .next()
        .and_then(|t| t.chars().next())
        .ok_or(DecodeError::Empty)?;
    if first != tag {
        return Err(DecodeError::Tag(first));
    }
    let mut words = [0u64; N];
    let mut n = 0;
    for part in parts {
        let w = u64::from_str_radix(part, 16).map_err(|_| DecodeError::Word(n))?;
        if n < N {
            words[n] = w;
        }
        n += 1;
    }
    if n == N {
        Ok(words)
    } else {
        Err(DecodeError::Count(n))
    }
}

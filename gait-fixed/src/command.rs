//! Walking commands: forward, side and turn speed (sec. 2.1).

use fixed::types::I16F16;
pub use gait_types::Axis;

/// One walking command, in the robot's frame. Q16.16 values are always
/// finite; magnitudes beyond the configured limits are clamped and the
/// plan says so.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Command {
    /// Forward speed FS along the heading (m/s).
    pub forward: I16F16,
    /// Side speed SS, + = left (m/s).
    pub side: I16F16,
    /// Turn speed TS, + = counter-clockwise (rad/s).
    pub turn: I16F16,
}

impl Command {
    /// Standing still.
    pub const ZERO: Command = Command::new(I16F16::ZERO, I16F16::ZERO, I16F16::ZERO);

    /// A command from its components.
    pub const fn new(forward: I16F16, side: I16F16, turn: I16F16) -> Self {
        Command {
            forward,
            side,
            turn,
        }
    }
}

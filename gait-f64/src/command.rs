//! Walking commands: forward, side and turn speed (sec. 2.1).

use crate::real::Real;
pub use gait_types::Axis;

/// One walking command, in the robot's frame.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Command {
    /// Forward speed FS along the heading (m/s).
    pub forward: Real,
    /// Side speed SS, + = left (m/s).
    pub side: Real,
    /// Turn speed TS, + = counter-clockwise (rad/s).
    pub turn: Real,
}

impl Command {
    /// Standing still.
    pub const ZERO: Command = Command::new(0.0, 0.0, 0.0);

    /// A command from its components.
    pub const fn new(forward: Real, side: Real, turn: Real) -> Self {
        Command {
            forward,
            side,
            turn,
        }
    }

    /// Each component rounded to the Q16.16 grid and clamped to its range,
    /// as the walker takes a command: the fixed engine's command holds the
    /// same values, and on them both engines ramp and limit alike.
    pub fn on_grid(&self) -> Command {
        use crate::config::on_grid;
        Command::new(
            on_grid(self.forward),
            on_grid(self.side),
            on_grid(self.turn),
        )
    }

    /// The first component that is not finite, if any.
    pub fn non_finite(&self) -> Option<Axis> {
        [
            (Axis::Forward, self.forward),
            (Axis::Side, self.side),
            (Axis::Turn, self.turn),
        ]
        .into_iter()
        .find(|(_, v)| !v.is_finite())
        .map(|(a, _)| a)
    }
}

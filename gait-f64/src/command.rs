//! Walking commands: forward, side and turn speed (sec. 2.1).

/// One walking command, in the robot's frame.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Command {
    /// Forward speed FS along the heading (m/s).
    pub forward: f64,
    /// Side speed SS, + = left (m/s).
    pub side: f64,
    /// Turn speed TS, + = counter-clockwise (rad/s).
    pub turn: f64,
}

/// One of the three command components.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Axis {
    /// Forward speed.
    Forward,
    /// Side speed.
    Side,
    /// Turn speed.
    Turn,
}

impl Axis {
    /// Lower-case name of the component.
    pub const fn name(self) -> &'static str {
        match self {
            Axis::Forward => "forward",
            Axis::Side => "side",
            Axis::Turn => "turn",
        }
    }
}

impl Command {
    /// Standing still.
    pub const ZERO: Command = Command::new(0.0, 0.0, 0.0);

    /// A command from its components.
    pub const fn new(forward: f64, side: f64, turn: f64) -> Self {
        Command {
            forward,
            side,
            turn,
        }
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

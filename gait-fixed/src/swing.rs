//! Swing-foot curves (sec. 2.4): the quartic height 16 h s^2 (1-s)^2 and
//! the cubic blend 3 s^2 - 2 s^3, read from the tables at s = i/n.
//! Method: tables computed at validation to 1/2 LSB; one product for each
//! position component and one for the yaw. Error: below 1 LSB.

use crate::math::{add, mul};
use crate::plan::Pose;
use crate::vec2::Vec2;
use fixed::types::I16F16;

/// One foot at a tick.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Foot {
    /// Ground-plane position of the foot centre (m).
    pub position: Vec2,
    /// Height above the ground (m).
    pub z: I16F16,
    /// Yaw.
    pub yaw: crate::trig::Angle,
}

impl Foot {
    /// A foot on the ground at `p`.
    pub fn ground(p: &Pose) -> Foot {
        Foot {
            position: p.position,
            z: I16F16::ZERO,
            yaw: p.yaw,
        }
    }
}

/// A swing foot between two poses with blend `b` and height `z`.
pub fn foot(from: &Pose, to: &Pose, b: I16F16, z: I16F16) -> Foot {
    let d = to.position - from.position;
    let turn = to.yaw.minus(from.yaw);
    // turn (< 2^31 units) times b (<= 1.0 = 2^16): below 2^47.
    let turned = crate::mac::mac(1 << 15, turn, b.to_bits()) >> 16;
    Foot {
        position: Vec2::new(
            add(from.position.x, mul(d.x, b)),
            add(from.position.y, mul(d.y, b)),
        ),
        z,
        yaw: from.yaw.offset(turned as i32),
    }
}

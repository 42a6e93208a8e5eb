//! The COM velocity at the end of a cycle (sec. 2.2): v_f = k_f FS with
//! k_f = w T (1 + c) / (4 s) (2.2.2.3), v_y = w D (c - 1)/(2 s) + SS
//! (2.2.1.3, y-left), rotated by a2 (2.2.3.1).
//! Method: constants from validation; one product, one rotation.
//! Error: below 1 LSB (m/s).

use crate::command::Command;
use crate::config::Gait;
use crate::math::{add, mul};
use crate::vec2::{Unit, Vec2};

/// The end velocity in the world frame; `end` is the unit vector of the
/// yaw at the cycle's end.
pub fn world(gait: &Gait, command: Command, end: Unit) -> Vec2 {
    let forward = mul(gait.forward_gain, command.forward);
    let lateral = add(gait.lateral_speed, command.side);
    Vec2::new(forward, lateral).rotated(end)
}

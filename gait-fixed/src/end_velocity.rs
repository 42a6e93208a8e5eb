//! The COM velocity at the end of a cycle (sec. 2.2): v_f = k_f FS with
//! k_f = w T (1 + c) / (4 s) (2.2.2.3), v_y = w D (c - 1)/(2 s) + SS
//! (2.2.1.3, y-left), rotated by a2 (2.2.3.1).
//! Method: constants from validation in Q8.24; one product, one rotation,
//! each rounded once to Q8.24 (the foot solve reads that), then to Q16.16
//! for the plan. Error: 2^-25 m/s and the constants' 2^-25 in Q8.24;
//! 1/2 LSB more in Q16.16.

use crate::command::Command;
use crate::gait::Gait;
use crate::mac::{mac, shr30};
use crate::math::narrow;
use crate::vec2::{Fine, Unit};

/// The end velocity in the world frame, in Q8.24; `end` is the unit vector
/// of the yaw at the cycle's end ([`Fine::coarse`] gives the Q16.16).
/// Bounds: the forward gain is below 2 and |FS| below 2 m/s, the lateral
/// speed below 10 m/s and |SS| below 1 m/s (validation and the limits),
/// so every component is below 128 and each rotated product below 2^61.
pub fn world(gait: &Gait, command: Command, end: Unit) -> Fine {
    let forward =
        narrow::<16>(mac(1 << 15, gait.forward_gain, command.forward.to_bits())).to_bits();
    let lateral = gait
        .lateral_speed_fine
        .wrapping_add(command.side.to_bits().wrapping_shl(8));
    let (c, s) = (end.cos.to_bits(), end.sin.to_bits());
    Fine {
        x: shr30(mac(mac(1 << 29, forward, c), lateral, -s)),
        y: shr30(mac(mac(1 << 29, forward, s), lateral, c)),
    }
}

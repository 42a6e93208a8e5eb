//! The golden scenarios replayed by `gait-f32` (the reference built in
//! f32, C's `float`), for the firmware that times it on a chip beside
//! gait-fixed. Its lines are the f64 build's (`p` per plan, `s` per tick,
//! 16-digit hex words) with each f32's bits, so that the host can check
//! the chip computed what the host computes.

crate::peer::float_replay!(gait_f32);

//! The golden scenarios replayed by `gait-f64`, for the firmware that runs
//! the reference on a chip as the peer to beat. Its lines (`p` per plan,
//! `s` per tick, words the 16-digit hex bits of f64 values) let the host
//! check that the chip computed what the host computes: IEEE arithmetic
//! in software and libm give the same bits everywhere.

crate::peer::float_replay!(gait_f64);

//! What the AVR toolchain gets wrong, and how the engine avoids it.
//!
//! rustc nightly 1.97 (May 2026), whose LLVM AVR backend builds the
//! firmware, got four things wrong in this crate (three miscompiles and a
//! trap of inline assembly). The golden vectors
//! caught each one (`cargo xcheck report --targets` replays them on an
//! ATmega2560 in simavr and compares every line); each is now avoided, and
//! the firmware is bit-exact at every opt-level (s, z, 2, 3).
//!
//! - **Stack arguments on a 3-byte-PC chip.** The ATmega2560's `call`
//!   pushes a 3-byte return address; LLVM places a callee's incoming stack
//!   arguments as if it were 2 bytes, so every stack argument is read one
//!   byte off (a 7-argument `u32` function shows it; here it made stances
//!   256 times too large). So every function that may stay a call keeps
//!   its arguments within the 18 argument registers (r8-r25), counting a
//!   reference to a struct of one or two fields as those fields (LLVM
//!   promotes such references to values): the state and stances reach
//!   [`crate::pendulum`] by reference, single-caller helpers
//!   with wide arguments are `#[inline(always)]` ([`crate::foot_solve`]),
//!   the foot rectangle comes from the [`crate::Gait`]
//!   ([`crate::zmp::on_foot`]), and no closure takes several vectors
//!   ([`crate::plan`]). The report lists every function of the firmware
//!   that reads above its own frame and fails if there is one.
//! - **A borrow taken for a carry.** `(p + (1 << 31)) >> 32` on an `i64`
//!   just computed from a product was lowered with `subi`/`sbci` for the
//!   constant and `adc` for the upper bytes, so 0 came out as 1. Roundings
//!   of that form are [`crate::mac::round_high`], in 32-bit operations.
//! - **The zero register as an asm input.** LLVM gave an inline-asm input
//!   byte it knew to be zero the register r1, which `mul` overwrites
//!   (r1 cannot be declared clobbered).
//!   The AVR product's inputs are `inout` operands, which cannot be r1
//!   ([`crate::mac`]).
//! - **The magnitude of an i64.** In the foot check, `d.unsigned_abs() <= r`
//!   on an exact sum of two products came out false for points on the foot
//!   (110 of 169 golden plans flagged their ZMP off the foot; the host and
//!   both Cortex-M builds were right). The check is `d + r <= 2r` in `u64`
//!   ([`crate::zmp::on_foot`]): no negation, no selection.

//! A constraint from the toolchain: no function takes arguments on the
//! stack on the ATmega2560.
//!
//! The ATmega2560 has a 22-bit program counter: `call` pushes a 3-byte
//! return address. LLVM's AVR backend (rustc nightly 1.97, May 2026) places
//! a callee's incoming stack arguments as if the return address were
//! 2 bytes, so a function whose arguments do not all fit the 18 argument
//! registers (r8-r25) reads each stack argument one byte off. A 7-argument
//! `u32` function shows it; in this crate it gave stances 256 times too
//! large. gait-fixed therefore keeps every function that may stay a call
//! within the registers, counting a reference to a struct of one or two
//! fields as those fields (LLVM promotes such a reference to values):
//! per-axis inputs travel as a reference to a struct ([`crate::pendulum`]),
//! single-caller helpers with wide arguments are `#[inline(always)]`
//! ([`crate::foot_solve`]), and the foot rectangle comes from the
//! [`crate::Gait`] ([`crate::zmp::on_foot`]).
//!
//! `cargo xcheck report --targets` builds the AVR firmware, lists every
//! function that reads above its own frame (a stack argument) and fails if
//! there is one, besides comparing every golden vector bit for bit.

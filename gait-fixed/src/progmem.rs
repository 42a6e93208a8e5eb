//! Tables read from program memory on AVR, so that they are not copied to
//! SRAM at start (an ATmega328P has 2 KB of it): a `static` placed in
//! `.progmem.data`, which avr-gcc's linker script keeps in flash right
//! after the interrupt vectors, read with `lpm`. Elsewhere flash is in the
//! data address space and the table is read as any static.
//!
//! No reference to such a table is ever made: on AVR its address is a
//! flash address, and a load from it would read the SRAM or the I/O
//! register at the same number. `lpm` reads the first 64 KiB of flash,
//! where the linker script puts `.progmem.data` (below all code);
//! `cargo xcheck report --targets` replays the golden vectors on the
//! ATmega2560, whose golden firmware is 198 KB of code, through these
//! reads.

/// Entry `k` of the `N`-entry table at `table` (the last entry for a
/// `k` past the end, which no caller passes: never a panic).
#[inline(always)]
pub fn read<const N: usize>(table: *const [i32; N], k: usize) -> i32 {
    let k = if k < N { k } else { N - 1 };
    imp::read(table.cast::<i32>().wrapping_add(k))
}

#[cfg(not(target_arch = "avr"))]
#[allow(unsafe_code)]
mod imp {
    #[inline(always)]
    pub fn read(entry: *const i32) -> i32 {
        // SAFETY: `entry` points into a static table (`read` keeps the
        // index in range), in the data address space here.
        unsafe { *entry }
    }
}

#[cfg(target_arch = "avr")]
#[allow(unsafe_code)]
mod imp {
    #[inline(always)]
    pub fn read(entry: *const i32) -> i32 {
        let (b0, b1, b2, b3): (u8, u8, u8, u8);
        // SAFETY: `lpm` reads program memory, which never changes (hence
        // `pure, nomem`), at Z, the entry's byte address in flash (see the
        // module's docs for why it is below 64 KiB); Z is clobbered.
        unsafe {
            core::arch::asm!(
                "lpm {b0}, Z+",
                "lpm {b1}, Z+",
                "lpm {b2}, Z+",
                "lpm {b3}, Z",
                b0 = out(reg) b0,
                b1 = out(reg) b1,
                b2 = out(reg) b2,
                b3 = out(reg) b3,
                inout("Z") entry => _,
                options(pure, nomem, nostack, preserves_flags),
            );
        }
        i32::from_le_bytes([b0, b1, b2, b3])
    }
}

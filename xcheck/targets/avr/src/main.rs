//! gait-fixed on an ATmega2560: replays the golden scenarios and writes
//! their lines on USART0.
#![no_std]
#![no_main]
#![feature(asm_experimental_arch)]

use core::fmt::{self, Write};

const UCSR0A: *mut u8 = 0xC0 as *mut u8;
const UCSR0B: *mut u8 = 0xC1 as *mut u8;
const UDR0: *mut u8 = 0xC6 as *mut u8;

struct Uart;

impl Write for Uart {
    fn write_str(&mut self, s: &str) -> fmt::Result {
        for &b in s.as_bytes() {
            // SAFETY: memory-mapped USART0 registers of the ATmega2560.
            unsafe {
                while core::ptr::read_volatile(UCSR0A) & (1 << 5) == 0 {}
                core::ptr::write_volatile(UDR0, b);
            }
        }
        Ok(())
    }
}

#[no_mangle]
pub extern "C" fn main() -> ! {
    // SAFETY: enable the transmitter.
    unsafe { core::ptr::write_volatile(UCSR0B, 1 << 3) };
    let mut uart = Uart;
    let _ = run(&mut uart);
    halt()
}

/// Sleeps with interrupts off: simavr ends the simulation there.
fn halt() -> ! {
    // SAFETY: disables interrupts and sleeps; nothing runs after.
    unsafe { core::arch::asm!("cli", "sleep") };
    loop {}
}

fn run(out: &mut Uart) -> fmt::Result {
    // Validated at compile time: no validation code or stack on the chip.
    let gait = &gait_golden::GAIT;
    for s in &gait_golden::SCENARIOS {
        out.write_str("# ")?;
        out.write_str(s.name)?;
        out.write_char('\n')?;
        gait_golden::replay(gait, s, out)?;
    }
    out.write_str("# end\n")
}

#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    loop {}
}

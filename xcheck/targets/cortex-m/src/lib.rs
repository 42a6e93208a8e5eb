//! What the Cortex-M firmwares share: line-buffered semihosting output,
//! the exit QEMU ends on, and the entry that runs a firmware's body. Each
//! firmware is a binary in `src/bin/`, built for one board (feature
//! `microbit`: Cortex-M0, or `lm3s6965`: Cortex-M3):
//!
//! - `golden`: gait-fixed replays every golden scenario and writes its
//!   lines to the host over semihosting, where `cargo xcheck report
//!   --targets` compares them with the committed vectors, then counts
//!   SysTick ticks per plan and per tick (QEMU runs with -icount, so they
//!   count instructions). This is also the embedding example: a firmware
//!   needs only the `Gait` (validated at compile time), `Walker::command/
//!   start/stop` and `Walker::tick`;
//! - `embed`: only walks, as a robot's firmware would, and `baseline` has
//!   the same I/O without the engine: their difference is the engine's
//!   flash and RAM.
#![no_std]

use core::fmt::{self, Write};
use cortex_m_semihosting::{debug, hio};

/// Line-buffered semihosting output (one host call per line).
pub struct Host {
    out: hio::HostStream,
    buf: [u8; 320],
    len: usize,
}

impl Write for Host {
    fn write_str(&mut self, s: &str) -> fmt::Result {
        for &b in s.as_bytes() {
            if self.len == self.buf.len() {
                self.flush()?;
            }
            self.buf[self.len] = b;
            self.len += 1;
            if b == b'\n' {
                self.flush()?;
            }
        }
        Ok(())
    }
}

impl Host {
    /// Sends the buffered line.
    pub fn flush(&mut self) -> fmt::Result {
        let r = self
            .out
            .write_all(&self.buf[..self.len])
            .map_err(|_| fmt::Error);
        self.len = 0;
        r
    }
}

/// Ends the run in QEMU, with success or failure.
pub fn exit(ok: bool) -> ! {
    debug::exit(if ok {
        debug::EXIT_SUCCESS
    } else {
        debug::EXIT_FAILURE
    });
    loop {
        cortex_m::asm::nop();
    }
}

/// Opens the host's output, runs `run`, flushes and exits.
pub fn entry(run: fn(&mut Host) -> fmt::Result) -> ! {
    let Ok(out) = hio::hstdout() else { exit(false) };
    let mut host = Host {
        out,
        buf: [0; 320],
        len: 0,
    };
    let ok = run(&mut host).is_ok();
    let _ = host.flush();
    exit(ok)
}

#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    exit(false)
}

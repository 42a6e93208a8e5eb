//! gait-fixed on a Cortex-M: validates the Drake configuration on the chip,
//! replays every golden scenario and writes its lines to the host over
//! semihosting, where `cargo xcheck ci` compares them with the committed
//! vectors. This is also the embedding example: a firmware needs only
//! `Config::validate`, `Walker::command/start/stop` and `Walker::tick`.
#![no_std]
#![no_main]

use core::fmt::{self, Write};
use cortex_m_rt::entry;
use cortex_m_semihosting::{debug, hio};

/// Line-buffered semihosting output (one host call per line).
struct Host {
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
    fn flush(&mut self) -> fmt::Result {
        let r = self.out.write_all(&self.buf[..self.len]).map_err(|_| fmt::Error);
        self.len = 0;
        r
    }
}

fn exit(ok: bool) -> ! {
    debug::exit(if ok { debug::EXIT_SUCCESS } else { debug::EXIT_FAILURE });
    loop {
        cortex_m::asm::nop();
    }
}

#[entry]
fn main() -> ! {
    let Ok(out) = hio::hstdout() else { exit(false) };
    let mut host = Host { out, buf: [0; 320], len: 0 };
    let ok = run(&mut host).is_ok();
    let _ = host.flush();
    exit(ok)
}

#[cfg(not(feature = "baseline"))]
fn run(host: &mut Host) -> fmt::Result {
    // Validated at compile time: no validation code or stack on the chip.
    let gait = &gait_golden::GAIT;
    for s in &gait_golden::SCENARIOS {
        host.write_str("# ")?;
        host.write_str(s.name)?;
        host.write_char('\n')?;
        gait_golden::replay(gait, s, host)?;
    }
    host.write_str("# end\n")
}

/// The baseline: the same firmware without the engine.
#[cfg(feature = "baseline")]
fn run(host: &mut Host) -> fmt::Result {
    host.write_str("# end\n")
}

#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    exit(false)
}

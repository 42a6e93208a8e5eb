//! A firmware to copy: gait-fixed on an STM32F4 (Cortex-M4F). The gait is
//! validated when the firmware compiles; SysTick runs at the gait's tick;
//! at each tick the walker gives its sample and the body's pose, whose
//! twelve servo positions go out (`Servos::write`: your servo bus).
//!
//! Build: `cargo build --release` (the target is in `.cargo/config.toml`).
//! With `--features qemu` it links for QEMU's `mps2-an386` and prints
//! each tick's servo positions over semihosting until the robot stands
//! again: `qemu-system-arm -M mps2-an386 -nographic -semihosting-config
//! enable=on,target=native -kernel <elf>`, as CI runs it.
#![no_std]
#![no_main]

use cortex_m::peripheral::{syst::SystClkSource, Peripherals};
use cortex_m_rt::entry;
use fixed::types::I16F16;
use gait_fixed::{Command, Config, Gait, Phase, Walker};

/// Your robot's gait, validated at compile time: a configuration that
/// validation refuses does not build, and neither the validation's code
/// nor its stack reach the chip.
static GAIT: Gait = match Config::drake().validate() {
    Ok(g) => g,
    Err(_) => panic!("invalid gait configuration"),
};

/// The core clock SysTick counts: the STM32F4's 16 MHz internal
/// oscillator after reset (your PLL's frequency if you start one).
const CORE_HZ: u64 = 16_000_000;

/// SysTick's reload for one gait tick (25 ms at 16 MHz: 399,999), checked
/// at compile time against its 24 bits.
const RELOAD: u32 = {
    let cycles = GAIT.tick_micros() as u64 * CORE_HZ / 1_000_000;
    assert!(
        cycles >= 1 && cycles <= 1 << 24,
        "the tick does not fit SysTick"
    );
    (cycles - 1) as u32
};

/// Ticks walked forward before the stop is asked for.
const WALK_TICKS: u32 = 120;

#[entry]
fn main() -> ! {
    let Some(mut core) = Peripherals::take() else {
        halt()
    };
    core.SYST.set_clock_source(SystClkSource::Core);
    core.SYST.set_reload(RELOAD);
    core.SYST.clear_current();
    core.SYST.enable_counter();
    let mut walker = Walker::new(&GAIT);
    // 0.1 m/s forward: your commands come from the robot's behaviour.
    let forward = I16F16::from_bits(6554);
    if walker
        .command(Command::new(forward, I16F16::ZERO, I16F16::ZERO))
        .is_err()
        || walker.start().is_err()
    {
        halt()
    }
    let mut servos = Servos::new();
    let mut ticks = 0u32;
    loop {
        while !core.SYST.has_wrapped() {}
        let tick = walker.tick();
        servos.write(&GAIT.pose(&tick.sample).servo);
        ticks = ticks.wrapping_add(1);
        if ticks == WALK_TICKS && walker.stop().is_err() {
            halt()
        }
        if ticks > WALK_TICKS && walker.phase() == Phase::Standing {
            servos.standing();
        }
    }
}

/// Where the twelve servo positions go, in `gait_types::JOINT_COLUMNS`
/// order (left hip yaw first), in the units of the body's configuration
/// (`servo_units_per_rad`, `servo_zero`, `servo_direction`).
struct Servos;

#[cfg(not(feature = "qemu"))]
impl Servos {
    fn new() -> Servos {
        Servos
    }

    /// Your servo bus here: a Dynamixel sync-write over a USART, or
    /// twelve PWM compare registers.
    fn write(&mut self, positions: &[i32; 12]) {
        core::hint::black_box(positions);
    }

    /// The robot stands again: it keeps its pose until the next command.
    fn standing(&mut self) {}
}

#[cfg(feature = "qemu")]
impl Servos {
    fn new() -> Servos {
        Servos
    }

    /// One line per tick, `S` and the twelve positions.
    fn write(&mut self, positions: &[i32; 12]) {
        use core::fmt::Write;
        let Ok(mut out) = cortex_m_semihosting::hio::hstdout() else {
            halt()
        };
        let mut line: Line = Line::default();
        let _ = write!(line, "S");
        for p in positions {
            let _ = write!(line, " {p}");
        }
        let _ = writeln!(line);
        let _ = out.write_all(&line.buf[..line.len]);
    }

    /// Ends the run in QEMU.
    fn standing(&mut self) {
        cortex_m_semihosting::debug::exit(cortex_m_semihosting::debug::EXIT_SUCCESS);
    }
}

/// A line of text, written in one semihosting call.
#[cfg(feature = "qemu")]
struct Line {
    buf: [u8; 128],
    len: usize,
}

#[cfg(feature = "qemu")]
impl Default for Line {
    fn default() -> Line {
        Line {
            buf: [0; 128],
            len: 0,
        }
    }
}

#[cfg(feature = "qemu")]
impl core::fmt::Write for Line {
    fn write_str(&mut self, s: &str) -> core::fmt::Result {
        let end = self.len + s.len();
        if end > self.buf.len() {
            return Err(core::fmt::Error);
        }
        self.buf[self.len..end].copy_from_slice(s.as_bytes());
        self.len = end;
        Ok(())
    }
}

fn halt() -> ! {
    loop {
        cortex_m::asm::wfi();
    }
}

#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    halt()
}

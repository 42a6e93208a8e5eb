//! A firmware to copy: gait-fixed on an RP2040 (Cortex-M0+, a Raspberry
//! Pi Pico). The gait is validated when the firmware compiles; SysTick
//! runs at the gait's tick; at each tick the walker gives its sample and
//! the body's pose, whose twelve servo positions go out
//! (`Servos::write`: your servo bus).
//!
//! Build: `cargo build --release` (the target is in `.cargo/config.toml`).
//! The clocks are left as the boot ROM leaves them: set `CORE_HZ` to the
//! frequency your clock setup gives (rp2040-hal's `init_clocks_and_plls`
//! gives 125 MHz from the Pico's 12 MHz crystal).
#![no_std]
#![no_main]

use cortex_m::peripheral::{syst::SystClkSource, Peripherals};
use cortex_m_rt::entry;
use fixed::types::I16F16;
use gait_fixed::{Command, Config, Gait, Phase, Walker};

/// The second-stage bootloader, for the Pico's W25Q080 flash.
#[link_section = ".boot2"]
#[used]
static BOOT2: [u8; 256] = rp2040_boot2::BOOT_LOADER_W25Q080;

/// Your robot's gait, validated at compile time: a configuration that
/// validation refuses does not build, and neither the validation's code
/// nor its stack reach the chip.
static GAIT: Gait = match Config::drake().validate() {
    Ok(g) => g,
    Err(_) => panic!("invalid gait configuration"),
};

/// The core clock SysTick counts (see the crate's documentation).
const CORE_HZ: u64 = 125_000_000;

/// SysTick's reload for one gait tick, checked at compile time against
/// its 24 bits (25 ms at 125 MHz: 3,124,999).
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
    let mut ticks = 0u32;
    loop {
        while !core.SYST.has_wrapped() {}
        let tick = walker.tick();
        write_servos(&GAIT.pose(&tick.sample).servo);
        ticks = ticks.wrapping_add(1);
        if ticks == WALK_TICKS && walker.stop().is_err() {
            halt()
        }
        // Standing again, the robot keeps its pose until a new command.
        let _standing = ticks > WALK_TICKS && walker.phase() == Phase::Standing;
    }
}

/// The twelve servo positions, in `gait_types::JOINT_COLUMNS` order (left
/// hip yaw first), in the units of the body's configuration: your servo
/// bus here (a Dynamixel sync-write over a UART, or PIO-driven PWM).
fn write_servos(positions: &[i32; 12]) {
    core::hint::black_box(positions);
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

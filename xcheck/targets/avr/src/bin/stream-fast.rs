//! The random command stream on the `fast` configuration of
//! `gait_golden::stream::CONFIGS`: `gait_golden::stream::AVR_PLANS` plans, each plan and tick timed.
#![no_std]
#![no_main]

gait_target_avr::stream_firmware!(1, gait_golden::stream::SEED, gait_golden::stream::AVR_PLANS[1]);

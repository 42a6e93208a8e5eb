//! The random command stream on the `fine` configuration of
//! `gait_golden::stream::CONFIGS`: 2000 plans, each plan and tick timed.
#![no_std]
#![no_main]

gait_target_avr::stream_firmware!(3, gait_golden::stream::SEED, 2000);

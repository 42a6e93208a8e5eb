//! The random command stream on the `drake` configuration of
//! `gait_golden::stream::CONFIGS`: 4000 plans, each plan and tick timed.
#![no_std]
#![no_main]

gait_target_avr::stream_firmware!(0, gait_golden::stream::SEED, 4000);

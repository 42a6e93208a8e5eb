//! The random command stream on the `drake` configuration of
//! `gait_golden::stream::CONFIGS`: `gait_golden::stream::AVR_PLANS` plans, each plan and tick timed.
#![no_std]
#![no_main]

gait_target_avr::stream_firmware!(0, gait_golden::stream::SEED, gait_golden::stream::AVR_PLANS[0]);

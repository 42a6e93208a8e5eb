//! Puts the memory map where cortex-m-rt's link.x finds it: the STM32F4's,
//! or QEMU's mps2-an386 with the `qemu` feature.
use std::{env, fs, path::PathBuf};

fn main() {
    let map = if env::var_os("CARGO_FEATURE_QEMU").is_some() {
        "memory-mps2-an386.x"
    } else {
        "memory-stm32f411.x"
    };
    let out = PathBuf::from(env::var_os("OUT_DIR").unwrap());
    fs::copy(map, out.join("memory.x")).unwrap();
    println!("cargo:rustc-link-search={}", out.display());
    println!("cargo:rerun-if-changed={map}");
    println!("cargo:rerun-if-changed=build.rs");
}

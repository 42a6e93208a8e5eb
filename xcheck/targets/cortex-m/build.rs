//! Puts the chosen board's memory map where cortex-m-rt's link.x finds it.
use std::{env, fs, path::PathBuf};

fn main() {
    let board = if env::var_os("CARGO_FEATURE_LM3S6965").is_some() {
        "lm3s6965"
    } else if env::var_os("CARGO_FEATURE_MPS2_AN386").is_some() {
        "mps2-an386"
    } else {
        "microbit"
    };
    let out = PathBuf::from(env::var_os("OUT_DIR").unwrap());
    fs::copy(format!("memory-{board}.x"), out.join("memory.x")).unwrap();
    println!("cargo:rustc-link-search={}", out.display());
    println!("cargo:rerun-if-changed=memory-{board}.x");
    println!("cargo:rerun-if-changed=build.rs");
}

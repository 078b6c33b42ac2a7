// SPDX-License-Identifier: MIT OR Apache-2.0
//! Gives the shared library a SONAME on ELF platforms, so that an ABI-breaking
//! version can live beside an older one: `libshoulder_ik.so.<major>` from 1.0
//! on, `libshoulder_ik.so.0.<minor>` before (where a minor version may break
//! the ABI, as Cargo reads 0.x versions).
fn main() {
    let target_os = std::env::var("CARGO_CFG_TARGET_OS").unwrap_or_default();
    let major = std::env::var("CARGO_PKG_VERSION_MAJOR").unwrap_or_else(|_| "0".into());
    let minor = std::env::var("CARGO_PKG_VERSION_MINOR").unwrap_or_else(|_| "0".into());
    let abi = if major == "0" {
        format!("0.{minor}")
    } else {
        major
    };
    if matches!(
        target_os.as_str(),
        "linux" | "android" | "freebsd" | "netbsd" | "openbsd"
    ) {
        println!("cargo:rustc-cdylib-link-arg=-Wl,-soname,libshoulder_ik.so.{abi}");
    }
    println!("cargo:rerun-if-changed=build.rs");
}

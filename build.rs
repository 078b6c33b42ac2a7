//! Gives the shared library a SONAME on ELF platforms, so that an ABI-breaking
//! major version can live beside an older one (`libshoulder_ik.so.<major>`).
fn main() {
    let target_os = std::env::var("CARGO_CFG_TARGET_OS").unwrap_or_default();
    let major = std::env::var("CARGO_PKG_VERSION_MAJOR").unwrap_or_else(|_| "0".into());
    if matches!(
        target_os.as_str(),
        "linux" | "android" | "freebsd" | "netbsd" | "openbsd"
    ) {
        println!("cargo:rustc-cdylib-link-arg=-Wl,-soname,libshoulder_ik.so.{major}");
    }
    println!("cargo:rerun-if-changed=build.rs");
}

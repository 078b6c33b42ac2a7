# SPDX-License-Identifier: MIT OR Apache-2.0
# Cross build for Linux ARM64 (Debian: gcc-aarch64-linux-gnu,
# g++-aarch64-linux-gnu); test programs run under qemu-aarch64 (Debian:
# qemu-user) with the cross sysroot. The Rust library is built by Debian's
# cargo and rustc (rustc-web, cargo-web, rust-web-src) with -Zbuild-std.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(CMAKE_C_COMPILER aarch64-linux-gnu-gcc)
set(CMAKE_CXX_COMPILER aarch64-linux-gnu-g++)
set(CMAKE_FIND_ROOT_PATH /usr/aarch64-linux-gnu)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE BOTH)
find_program(SIK_QEMU NAMES qemu-aarch64 qemu-aarch64-static)
set(CMAKE_CROSSCOMPILING_EMULATOR "${SIK_QEMU};-L;/usr/aarch64-linux-gnu")
set(SIK_RUST_TARGET aarch64-unknown-linux-gnu CACHE STRING "")
set(SIK_BUILD_STD ON CACHE BOOL "")
set(SIK_RUSTC /usr/bin/rustc CACHE FILEPATH "")

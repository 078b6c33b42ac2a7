# SPDX-License-Identifier: MIT OR Apache-2.0
# Cross build for Windows x86-64 with mingw-w64 (Debian: gcc-mingw-w64-x86-64,
# g++-mingw-w64-x86-64); test programs run under Wine (Debian: wine64).
# The Rust library is built by Debian's cargo and rustc (rustc-web, cargo-web,
# rust-web-src) with -Zbuild-std: the project's rustup toolchain cannot add
# targets on this machine.
set(CMAKE_SYSTEM_NAME Windows)
set(CMAKE_SYSTEM_PROCESSOR x86_64)
set(CMAKE_C_COMPILER x86_64-w64-mingw32-gcc)
set(CMAKE_CXX_COMPILER x86_64-w64-mingw32-g++)
set(CMAKE_RC_COMPILER x86_64-w64-mingw32-windres)
set(CMAKE_FIND_ROOT_PATH /usr/x86_64-w64-mingw32)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
# Packages: the cross prefix a consumer names (CMAKE_PREFIX_PATH) as well.
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE BOTH)
find_program(SIK_WINE NAMES wine64 wine PATHS /usr/lib/wine)
set(CMAKE_CROSSCOMPILING_EMULATOR "${SIK_WINE}")
set(SIK_RUST_TARGET x86_64-pc-windows-gnu CACHE STRING "")
set(SIK_BUILD_STD ON CACHE BOOL "")
set(SIK_RUSTC /usr/bin/rustc CACHE FILEPATH "")

// SPDX-License-Identifier: MIT OR Apache-2.0
//! The C ABI: every `extern "C"` function and every `unsafe` block of the
//! library lives under this module (the crate root denies `unsafe` and
//! allows it here only). `include/shoulder_ik.h` is generated from these
//! files by cbindgen; their doc comments are the header's documentation.
//!
//! - [`boundary`]: what every export shares: the panic guard, the
//!   thread-local message, the checks and copies of caller memory.
//! - [`values`], [`status`], [`types`]: the C values, statuses and structs,
//!   with their conversions to the Rust types.
//! - [`solver`], [`rig`], [`axes`]: the exports, one file per group.
//!
//! Rules kept by every export: pointers are checked for NULL and alignment;
//! outputs are written only on success; panics are caught and become
//! `SIK_ERROR_INTERNAL_PANIC`; every error sets the thread-local message
//! that `sik_last_error_message` returns, and a success clears it.
#![allow(unsafe_code)]
#![deny(unsafe_op_in_unsafe_fn)]
#![allow(non_camel_case_types)]
// The C items are public to cbindgen and the linker, not to Rust callers.
#![allow(unreachable_pub)]

mod axes;
mod boundary;
mod rig;
mod solver;
mod status;
mod types;
mod values;

#[cfg(test)]
mod tests;

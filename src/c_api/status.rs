// SPDX-License-Identifier: MIT OR Apache-2.0
//! The status every fallible call returns, its names, and which status each
//! Rust error becomes.

use crate::error::Error;
use std::ffi::{c_char, CStr};

/// The result of every fallible call. Values are explicit and append-only:
/// a value, once released, never changes meaning; new errors get new values.
#[repr(i32)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SikStatus {
    /// Success; the outputs were written.
    SIK_OK = 0,
    /// A required pointer argument was NULL.
    SIK_ERROR_NULL_ARGUMENT = 1,
    /// An input number was NaN or infinite.
    SIK_ERROR_NOT_FINITE = 2,
    /// An input lay outside its range: outside the table for a solver that
    /// rejects such inputs, or a weight outside 0..1.
    SIK_ERROR_OUT_OF_RANGE = 3,
    /// The table text was rejected; the message names the line, column and problem.
    SIK_ERROR_INVALID_TABLE = 4,
    /// A `SikOptions` had an unknown `struct_size` or a field an unknown
    /// value, or an axes argument was not one of the `SIK_AXES_` values.
    SIK_ERROR_INVALID_OPTIONS = 5,
    /// A bug inside the library was caught at the boundary; please report the message.
    SIK_ERROR_INTERNAL_PANIC = 6,
    /// A quaternion or vector input was zero and has no direction.
    SIK_ERROR_ZERO_LENGTH = 7,
    /// A `SikRigDesc` cannot describe a rig; the message names the field.
    SIK_ERROR_INVALID_RIG = 8,
    /// An argument no call could accept, whatever the data: a pointer not
    /// aligned for its type, a `count` larger than any array can be, output
    /// memory that overlaps the inputs.
    SIK_ERROR_INVALID_ARGUMENT = 9,
}

impl SikStatus {
    /// Every status, in the order of their values.
    pub(crate) const ALL: [SikStatus; 10] = [
        SikStatus::SIK_OK,
        SikStatus::SIK_ERROR_NULL_ARGUMENT,
        SikStatus::SIK_ERROR_NOT_FINITE,
        SikStatus::SIK_ERROR_OUT_OF_RANGE,
        SikStatus::SIK_ERROR_INVALID_TABLE,
        SikStatus::SIK_ERROR_INVALID_OPTIONS,
        SikStatus::SIK_ERROR_INTERNAL_PANIC,
        SikStatus::SIK_ERROR_ZERO_LENGTH,
        SikStatus::SIK_ERROR_INVALID_RIG,
        SikStatus::SIK_ERROR_INVALID_ARGUMENT,
    ];

    /// The status's name as the header spells it. The match is exhaustive,
    /// so a new status does not compile without its name.
    pub(crate) fn name(self) -> &'static CStr {
        match self {
            SikStatus::SIK_OK => c"SIK_OK",
            SikStatus::SIK_ERROR_NULL_ARGUMENT => c"SIK_ERROR_NULL_ARGUMENT",
            SikStatus::SIK_ERROR_NOT_FINITE => c"SIK_ERROR_NOT_FINITE",
            SikStatus::SIK_ERROR_OUT_OF_RANGE => c"SIK_ERROR_OUT_OF_RANGE",
            SikStatus::SIK_ERROR_INVALID_TABLE => c"SIK_ERROR_INVALID_TABLE",
            SikStatus::SIK_ERROR_INVALID_OPTIONS => c"SIK_ERROR_INVALID_OPTIONS",
            SikStatus::SIK_ERROR_INTERNAL_PANIC => c"SIK_ERROR_INTERNAL_PANIC",
            SikStatus::SIK_ERROR_ZERO_LENGTH => c"SIK_ERROR_ZERO_LENGTH",
            SikStatus::SIK_ERROR_INVALID_RIG => c"SIK_ERROR_INVALID_RIG",
            SikStatus::SIK_ERROR_INVALID_ARGUMENT => c"SIK_ERROR_INVALID_ARGUMENT",
        }
    }
}

/// The status a Rust error becomes at the boundary.
pub(crate) fn status_of(error: &Error) -> SikStatus {
    match error {
        Error::NotFinite { .. } | Error::NotFiniteInput { .. } => SikStatus::SIK_ERROR_NOT_FINITE,
        Error::OutOfRange { .. } | Error::OutsideData { .. } => SikStatus::SIK_ERROR_OUT_OF_RANGE,
        Error::InvalidTable(_) => SikStatus::SIK_ERROR_INVALID_TABLE,
        Error::ZeroLength { .. } => SikStatus::SIK_ERROR_ZERO_LENGTH,
        Error::InvalidRig { .. } => SikStatus::SIK_ERROR_INVALID_RIG,
        Error::InvalidWeight { .. } => SikStatus::SIK_ERROR_OUT_OF_RANGE,
        Error::Batch { error, .. } => status_of(error),
        Error::BatchLengths { .. } => SikStatus::SIK_ERROR_INVALID_ARGUMENT,
    }
}

/// A static, NUL-terminated name for a status value, such as "SIK_OK";
/// "SIK_UNKNOWN_STATUS" for a value this version does not know. Never NULL,
/// never to be freed. Thread-safe.
#[no_mangle]
pub extern "C" fn sik_status_name(status: i32) -> *const c_char {
    SikStatus::ALL
        .iter()
        .find(|known| **known as i32 == status)
        .map_or(c"SIK_UNKNOWN_STATUS", |known| known.name())
        .as_ptr()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_status_has_its_value_and_name() {
        for (index, status) in SikStatus::ALL.into_iter().enumerate() {
            assert_eq!(status as i32, index as i32);
            // SAFETY: sik_status_name returns a static NUL-terminated string.
            let got = unsafe { CStr::from_ptr(sik_status_name(status as i32)) };
            assert_eq!(got.to_str().unwrap(), format!("{status:?}"));
        }
        for unknown in [-1, SikStatus::ALL.len() as i32, 99, i32::MIN, i32::MAX] {
            // SAFETY: as above.
            let got = unsafe { CStr::from_ptr(sik_status_name(unknown)) };
            assert_eq!(got.to_str().unwrap(), "SIK_UNKNOWN_STATUS");
        }
    }
}

// SPDX-License-Identifier: MIT OR Apache-2.0
//! The errors of the Rust API (the C API maps each to a status code).

use crate::table::TableError;
use std::fmt;

/// Why a solver could not be built or could not evaluate.
#[derive(Clone, Debug, PartialEq)]
pub enum Error {
    /// An input was NaN or infinite.
    NotFinite {
        /// The elevation given (degrees).
        elevation_deg: f64,
        /// The plane of elevation given (degrees).
        plane_deg: f64,
    },
    /// An input lies outside the table and the solver was built to reject such inputs.
    OutOfRange {
        /// The elevation given (degrees).
        elevation_deg: f64,
        /// The plane of elevation given (degrees).
        plane_deg: f64,
        /// The table's elevations, lowest and highest (degrees).
        elevation_range_deg: [f64; 2],
        /// The table's planes, lowest and highest (degrees).
        plane_range_deg: [f64; 2],
    },
    /// The table text was rejected.
    InvalidTable(TableError),
    /// A quaternion or vector input had a NaN or infinite component.
    NotFiniteInput {
        /// The input's name, as the API documents it.
        input: &'static str,
    },
    /// A quaternion or vector input was zero and cannot be normalised.
    ZeroLength {
        /// The input's name, as the API documents it.
        input: &'static str,
    },
    /// Arm mode in a solver that rejects inputs outside the data: the girdle
    /// for this direction would come from the extension, not the table.
    OutsideData {
        /// The nominal elevation the direction inverts to (degrees).
        elevation_deg: f64,
        /// The nominal plane of elevation it inverts to (degrees).
        plane_deg: f64,
    },
    /// One element of a batch call was invalid; nothing was written.
    Batch {
        /// The first invalid element.
        index: usize,
        /// What is wrong with it.
        error: Box<Error>,
    },
    /// The slices of a batch call differ in length.
    BatchLengths {
        /// The lengths of the input slices.
        inputs: Vec<usize>,
        /// The length of the output slice.
        outputs: usize,
    },
    /// A rig description cannot describe a rig: `field` names the part of
    /// the description, `problem` says what is wrong with it.
    InvalidRig {
        /// The field of the description, as the C struct names it (`clavicle.position`).
        field: &'static str,
        /// What is wrong with it.
        problem: String,
    },
    /// A blend weight was outside 0..1 (NaN is [`Error::NotFiniteInput`]).
    InvalidWeight {
        /// The weight given.
        weight: f64,
    },
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::NotFinite {
                elevation_deg,
                plane_deg,
            } => write!(
                f,
                "input is not finite: elevation {elevation_deg} deg, plane {plane_deg} deg"
            ),
            Error::OutOfRange {
                elevation_deg,
                plane_deg,
                elevation_range_deg: [elevation_min, elevation_max],
                plane_range_deg: [plane_min, plane_max],
            } => write!(
                f,
                "input outside the table: elevation {elevation_deg} deg (table {elevation_min}..{elevation_max}), \
                 plane {plane_deg} deg (table {plane_min}..{plane_max})"
            ),
            Error::InvalidTable(error) => write!(f, "invalid table: {error}"),
            Error::NotFiniteInput { input } => {
                write!(f, "`{input}` has a NaN or infinite component")
            }
            Error::ZeroLength { input } => {
                write!(f, "`{input}` is zero and has no direction")
            }
            Error::Batch { index, error } => {
                write!(f, "element {index} of the batch: {error}; nothing was written")
            }
            Error::BatchLengths { inputs, outputs } => write!(
                f,
                "batch slices differ in length: inputs {inputs:?}, outputs {outputs}"
            ),
            Error::InvalidRig { field, problem } => write!(f, "rig `{field}`: {problem}"),
            Error::InvalidWeight { weight } => {
                write!(f, "weight {weight} is outside 0..1")
            }
            Error::OutsideData {
                elevation_deg,
                plane_deg,
            } => write!(
                f,
                "the arm lies outside the measured data (nominal elevation {elevation_deg:.2} deg, \
                 plane {plane_deg:.2} deg) and the solver rejects such inputs"
            ),
        }
    }
}

impl std::error::Error for Error {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            Error::InvalidTable(error) => Some(error),
            _ => None,
        }
    }
}

impl From<TableError> for Error {
    fn from(error: TableError) -> Error {
        Error::InvalidTable(error)
    }
}

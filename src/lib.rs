// SPDX-License-Identifier: MIT OR Apache-2.0
//! # shoulder-ik
//!
//! Data-driven shoulder inverse kinematics: given the upper arm's
//! humerothoracic elevation and plane of elevation (degrees), the solver
//! returns the sternoclavicular (clavicle in thorax), acromioclavicular
//! (scapula in clavicle) and glenohumeral (humerus in scapula) rotations as
//! unit quaternions, interpolated from bone-pin measurements of real shoulders
//! (Ludewig et al. 2009) with the method of Kim, Park, Jung and Han,
//! "Data-driven shoulder inverse kinematics" (IJCGA 2016).
//!
//! ## Conventions
//! - ISB segment frames of the right side: x anterior, y superior, z lateral (right).
//! - A joint rotation maps child coordinates to parent coordinates: the
//!   humerus in the thorax is `sc * ac * gh`.
//! - Quaternions are (x, y, z, w), glam's order.
//! - Angles in the API are degrees. Plane of elevation 0 = frontal plane
//!   (abduction), 40 = scapular plane, 90 = sagittal plane (flexion).
//! - Table angles: SC and AC intrinsic Y-X'-Z'', GH intrinsic X-Z'-Y''.
//!
//! The data flows one way through small private modules: `table` (the
//! measured grid and its text format) → `rotation` (Euler sequences to
//! quaternions) → `cell` and `interpolation` (knot lookup; slerp, squad) →
//! `paper` (paper mode) → `fast` (paper mode's per-cell polynomials) → `arm`
//! (the inversion of the data map over the sphere) → `solver` (options, left
//! side, validation) → `rig` (game skeletons) → `c_api` (the C ABI). `axes`
//! (engine coordinate axes) stands beside them, and `parallel` (the build's
//! work spread over cores) below the fits. The README's "Architecture"
//! section walks through them.
//!
//! `unsafe` is denied in the whole crate and allowed in `c_api` alone.
//!
//! ## The public API
//! Everything public is re-exported here or lives in [`axes`]:
//! the [`Solver`] with its [`Options`] ([`Interpolation`], [`Side`],
//! [`OutOfRange`]), the poses it returns ([`ShoulderPose`],
//! [`ShoulderPoseF64`], [`ArmPosture`]), its [`Error`]s, the table
//! ([`MotionTable`], [`Joint`], [`EulerSequence`], [`TableError`]), and a few
//! geometric helpers ([`angle_between`], [`direction_angles_deg`],
//! [`humerothoracic_deg`], ...).
//!
//! ```
//! use shoulder_ik::{Options, Solver};
//! let solver = Solver::new(Options::default()).unwrap();
//! let pose = solver.evaluate(90.0, 40.0).unwrap();
//! let humerus_in_thorax = pose.sc * pose.ac * pose.gh;
//! assert!((humerus_in_thorax.length() - 1.0).abs() < 1e-5);
//! ```

#![deny(unsafe_code)]
#![warn(missing_docs, unreachable_pub)]

mod arm;
pub mod axes;
mod c_api;
mod cell;
mod error;
mod fast;
mod interpolation;
mod paper;
mod parallel;
mod report;
pub mod rig;
mod rotation;
mod solver;
/// The benchmarks' synthetic tables, for the build's tests (`pub` there
/// for the benchmarks).
#[cfg(test)]
#[allow(unreachable_pub)]
#[path = "../benches/synthetic_table.rs"]
mod synthetic_table;
mod table;
#[cfg(test)]
mod test_stream;

pub use arm::{direction_angles_deg, direction_from_angles_deg, swing_from_hanging, HUMERUS_AXIS};
pub use cell::Cell;
pub use error::Error;
pub use interpolation::Interpolation;
pub use report::{ArmPieceFit, ArmPieceReport, FastPathReport};
pub use rotation::{
    angle_between, humerothoracic_deg, mirror_sagittal, mirror_sagittal_f64, Axis, EulerSequence,
};
pub use solver::{ArmPosture, Options, OutOfRange, ShoulderPose, ShoulderPoseF64, Side, Solver};
pub use table::{
    Joint, MotionTable, TableError, TableErrorKind, EMBEDDED_TABLE, MAX_TABLE_BYTES,
    MAX_TABLE_NODES,
};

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
//! The data flows one way through small modules: [`table`] (the measured
//! grid and its text format) → [`rotation`] (Euler sequences to quaternions)
//! → [`interpolation`] (slerp, squad) → [`paper`] (paper mode) → [`arm`]
//! (inversion of the data map over the sphere) → [`solver`] (options, left
//! side, validation) → [`c_api`]
//! (the C ABI, the only module with `unsafe`; the others `forbid` it).
//!
//! ```
//! use shoulder_ik::{Options, Solver};
//! let solver = Solver::new(Options::default()).unwrap();
//! let pose = solver.evaluate(90.0, 40.0).unwrap();
//! let humerus_in_thorax = pose.sc * pose.ac * pose.gh;
//! assert!((humerus_in_thorax.length() - 1.0).abs() < 1e-5);
//! ```

pub mod arm;
pub mod axes;
pub mod c_api;
pub mod cell;
pub mod error;
pub mod fast;
pub mod interpolation;
pub mod paper;
pub mod rotation;
pub mod solver;
pub mod table;

pub use error::Error;
pub use interpolation::Interpolation;
pub use rotation::EulerSequence;
pub use solver::{Options, OutOfRange, ShoulderPose, ShoulderPoseF64, Side, Solver};
pub use table::{Joint, MotionTable, TableError, TableErrorKind};

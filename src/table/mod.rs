// SPDX-License-Identifier: MIT OR Apache-2.0
//! The motion table: measured joint angles on a grid of (plane of elevation,
//! humerothoracic elevation), its text format, and the validator that reads it.
//!
//! The format is described for users in `data/README.md`. In short: UTF-8
//! text, comma-separated fields, `#` comment lines and blank lines ignored; a
//! header of `shoulder-ik-table,1`, `unit,deg|rad`, one `joint,NAME,SEQUENCE,c1,c2,c3`
//! line for each of SC, AC and GH, and a `columns,...` line naming every field
//! of the data rows; then one row per (plane, elevation), grouped by plane in
//! ascending order, elevations ascending within each plane, the same
//! elevations in every plane.
//!
//! Parsing never panics: every problem is a [`TableError`] naming the line,
//! the column (1-based field number) when there is one, and what is wrong.

mod error;
mod parse;

pub use error::{TableError, TableErrorKind};

use crate::rotation::EulerSequence;
use glam::DQuat;

/// The table shipped with the library (Ludewig et al. 2009), embedded at compile time.
pub const EMBEDDED_TABLE: &str = include_str!("../../data/ludewig2009.csv");

/// The first line of every table, with the format version this library reads.
const MAGIC: &str = "shoulder-ik-table";
const FORMAT_VERSION: &str = "1";
const PLANE_COLUMN: &str = "plane_deg";
/// The largest table text accepted, in bytes (16 MiB: about 100,000 rows,
/// far more than any measured table). Larger inputs are rejected before they
/// are read, so a wrong length or a stray file cannot make the parser work
/// for long or hold much memory.
pub const MAX_TABLE_BYTES: usize = 16 << 20;
const ELEVATION_COLUMN: &str = "elevation_deg";
/// The most nodes (planes × elevations) a table may have. A solver's build
/// time and memory grow with the number of nodes (README, "Limits": arm
/// mode bakes a fit per table cell); this keeps building any accepted table
/// within about a second and a few MiB. The shipped table has 57.
pub const MAX_TABLE_NODES: usize = 512;
/// Quoted input in error messages is cut to this many characters.
const QUOTE_CHARS: usize = 80;

/// The three joints of the shoulder chain, in chain order.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Joint {
    /// Sternoclavicular: clavicle in thorax.
    Sc,
    /// Acromioclavicular: scapula in clavicle.
    Ac,
    /// Glenohumeral: humerus in scapula.
    Gh,
}

impl Joint {
    /// SC, AC, GH: the order of the chain and of every per-joint array.
    pub const ALL: [Joint; 3] = [Joint::Sc, Joint::Ac, Joint::Gh];

    /// Position in [`Joint::ALL`].
    pub fn index(self) -> usize {
        match self {
            Joint::Sc => 0,
            Joint::Ac => 1,
            Joint::Gh => 2,
        }
    }

    /// The name used in table files: `SC`, `AC` or `GH`.
    pub fn name(self) -> &'static str {
        match self {
            Joint::Sc => "SC",
            Joint::Ac => "AC",
            Joint::Gh => "GH",
        }
    }

    fn from_name(name: &str) -> Option<Joint> {
        Joint::ALL.into_iter().find(|joint| joint.name() == name)
    }
}

/// Unit of the joint angles in a table (the knots are always degrees).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub(crate) enum AngleUnit {
    Degrees,
    Radians,
}

impl AngleUnit {
    fn to_radians(self, value: f64) -> f64 {
        match self {
            AngleUnit::Degrees => value.to_radians(),
            AngleUnit::Radians => value,
        }
    }
}

/// A validated table: a complete grid of joint angles over strictly
/// ascending planes (at least 2) and elevations (at least 2).
#[derive(Clone, Debug, PartialEq)]
pub struct MotionTable {
    planes_deg: Vec<f64>,
    elevations_deg: Vec<f64>,
    sequences: [EulerSequence; 3],
    /// Joint angles in radians, plane-major: `[plane * elevations + elevation][joint][angle]`.
    angles_rad: Vec<[[f64; 3]; 3]>,
}

impl MotionTable {
    /// The shipped table (Ludewig et al. 2009): planes 0, 40, 90; elevations 30..=120 by 5.
    pub fn embedded() -> Result<MotionTable, TableError> {
        MotionTable::parse(EMBEDDED_TABLE)
    }
    /// Heap bytes held.
    pub fn heap_bytes(&self) -> usize {
        (self.planes_deg.capacity() + self.elevations_deg.capacity()) * 8
            + self.angles_rad.capacity() * std::mem::size_of::<[[f64; 3]; 3]>()
    }

    /// The plane-of-elevation knots in degrees, strictly ascending.
    pub fn planes_deg(&self) -> &[f64] {
        &self.planes_deg
    }

    /// The humerothoracic elevation knots in degrees, strictly ascending.
    pub fn elevations_deg(&self) -> &[f64] {
        &self.elevations_deg
    }

    /// The intrinsic Euler sequence in which the table gives `joint`'s angles.
    pub fn sequence(&self, joint: Joint) -> EulerSequence {
        self.sequences[joint.index()]
    }

    /// The three angles (radians, in the table's sequence) of `joint` at a node.
    pub fn angles_rad(&self, plane_index: usize, elevation_index: usize, joint: Joint) -> [f64; 3] {
        self.angles_rad[plane_index * self.elevations_deg.len() + elevation_index][joint.index()]
    }

    /// The rotation of `joint` at a node, converted in f64 from the stored angles.
    pub fn rotation(&self, plane_index: usize, elevation_index: usize, joint: Joint) -> DQuat {
        self.sequence(joint)
            .to_quat(self.angles_rad(plane_index, elevation_index, joint))
    }
}

// SPDX-License-Identifier: MIT OR Apache-2.0
//! The public solver: options, range policy, input validation and the left
//! side around the two modes, paper mode ([`crate::paper`]: from elevation
//! and plane) and arm mode ([`crate::arm`]: from the humerus itself).
//!
//! Built once, immutable afterwards, so one solver can be shared by any number
//! of threads. Evaluation allocates nothing.

mod arm;
mod checks;
mod paper;

pub(crate) use checks::{at_working_scale, in_batch, unit, unit_f32, WORKING_SCALE};

use crate::arm::{ArmModel, ArmSolution, CellSource};
use crate::cell::Cell;
use crate::error::Error;
use crate::fast::CellPolynomials;
use crate::interpolation::Interpolation;
use crate::paper::PaperModel;
use crate::parallel::unshared;
use crate::report::{ArmPieceReport, FastPathReport};
use crate::table::{Joint, MotionTable};
use glam::{DQuat, Quat};
use std::sync::Arc;

/// Which shoulder the solver poses. The table is of right shoulders; a left
/// solver returns their mirror image across the sagittal plane, in the same
/// right-handed axes (x anterior, y superior, z to the body's right).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Side {
    /// The right shoulder, as measured.
    #[default]
    Right,
    /// The left shoulder: the right one's mirror image.
    Left,
}

impl Side {
    /// Both sides, in the order of their C values (0, 1).
    pub const ALL: [Side; 2] = [Side::Right, Side::Left];
}

/// What to do with inputs outside the table's knots.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum OutOfRange {
    /// Paper mode clamps each input to the table's range independently; arm
    /// mode uses its whole-sphere extension.
    #[default]
    Clamp,
    /// Such inputs are an error ([`Error::OutOfRange`]); in arm mode, directions
    /// whose girdle would come from the extension rather than the data.
    Reject,
}

impl OutOfRange {
    /// Both policies, in the order of their C values (0, 1).
    pub const ALL: [OutOfRange; 2] = [OutOfRange::Clamp, OutOfRange::Reject];
}

/// How a solver is built. The default is the seed's squad, right side, clamping.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Options {
    /// How the table is interpolated (both directions).
    pub interpolation: Interpolation,
    /// Which shoulder the solver poses.
    pub side: Side,
    /// What happens to inputs outside the table.
    pub out_of_range: OutOfRange,
}

/// The three joint rotations of one shoulder pose, unit quaternions (x, y, z, w).
/// Each maps child coordinates to parent coordinates, so the humerus in the
/// thorax is `sc * ac * gh`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ShoulderPose {
    /// Sternoclavicular: clavicle in thorax.
    pub sc: Quat,
    /// Acromioclavicular: scapula in clavicle.
    pub ac: Quat,
    /// Glenohumeral: humerus in scapula.
    pub gh: Quat,
}

/// [`ShoulderPose`] in f64: the solver's own precision before the final rounding.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ShoulderPoseF64 {
    /// Sternoclavicular: clavicle in thorax.
    pub sc: DQuat,
    /// Acromioclavicular: scapula in clavicle.
    pub ac: DQuat,
    /// Glenohumeral: humerus in scapula.
    pub gh: DQuat,
}

impl ShoulderPoseF64 {
    /// The rotation of one joint.
    pub fn joint(&self, joint: Joint) -> DQuat {
        match joint {
            Joint::Sc => self.sc,
            Joint::Ac => self.ac,
            Joint::Gh => self.gh,
        }
    }

    /// The humerus in the thorax, `sc * ac * gh`.
    pub fn humerus_in_thorax(&self) -> DQuat {
        self.sc * self.ac * self.gh
    }
}

impl ShoulderPose {
    /// The rotation of one joint.
    pub fn joint(&self, joint: Joint) -> Quat {
        match joint {
            Joint::Sc => self.sc,
            Joint::Ac => self.ac,
            Joint::Gh => self.gh,
        }
    }
}

impl From<ShoulderPoseF64> for ShoulderPose {
    fn from(pose: ShoulderPoseF64) -> ShoulderPose {
        ShoulderPose {
            sc: pose.sc.as_quat(),
            ac: pose.ac.as_quat(),
            gh: pose.gh.as_quat(),
        }
    }
}

/// A shoulder solver: paper mode and arm mode on one immutable table.
#[derive(Clone, Debug)]
pub struct Solver {
    options: Options,
    paper: PaperModel,
    fast: CellPolynomials,
    arm: ArmModel,
}

/// Paper mode through the cell polynomials where they are accurate, exact
/// elsewhere: the source arm mode's baked map is fitted on (shared with the
/// build's threads).
struct FastPaper {
    paper: Arc<PaperModel>,
    fast: Arc<CellPolynomials>,
}

impl CellSource for FastPaper {
    fn elevations(&self) -> &[f64] {
        self.paper.table().elevations_deg()
    }

    fn planes(&self) -> &[f64] {
        self.paper.table().planes_deg()
    }

    fn pose_in_cell(&self, i: usize, j: usize, t_elevation: f64, t_plane: f64) -> [DQuat; 3] {
        let (elevation, plane) = (
            Cell {
                index: i,
                t: t_elevation,
            },
            Cell {
                index: j,
                t: t_plane,
            },
        );
        self.fast
            .evaluate_f64(elevation, plane)
            .unwrap_or_else(|| self.paper.pose_in_cells(elevation, plane))
    }
}

/// Where arm mode found a humerus direction on the data (see [`Solver::arm_posture`]).
pub type ArmPosture = ArmSolution;

impl Solver {
    /// The fast path's accuracy: paper mode's [`Solver::evaluate`] is within
    /// this angle (radians, each joint) of [`Solver::evaluate_f64`], and arm
    /// mode's girdle within it of [`Solver::evaluate_direction_exact`] for
    /// directions the data covers.
    pub const FAST_PATH_TOLERANCE_RAD: f64 = crate::fast::FIT_TOLERANCE_RAD;

    /// A solver on the embedded table (Ludewig et al. 2009); needs no file.
    ///
    /// Building fits both fast paths to the table (tens of milliseconds for
    /// the embedded one) on up to four threads (this one and helpers that
    /// are joined before the call returns) where the platform can start
    /// them, else on this thread alone. The solver is the same either way.
    pub fn new(options: Options) -> Result<Solver, Error> {
        Ok(Solver::from_table(MotionTable::embedded()?, options))
    }

    /// A solver on a table in the shoulder-ik text format (see `data/README.md`).
    pub fn from_table_text(text: &str, options: Options) -> Result<Solver, Error> {
        Ok(Solver::from_table(MotionTable::parse(text)?, options))
    }

    /// A solver on an already validated table.
    pub fn from_table(table: MotionTable, options: Options) -> Solver {
        // Shared with the build's helper threads, and taken back whole once
        // they are joined.
        let paper = Arc::new(PaperModel::new(table, options.interpolation));
        let fast = Arc::new(CellPolynomials::new(&paper));
        let arm = ArmModel::new(
            paper.as_ref(),
            Arc::new(FastPaper {
                paper: Arc::clone(&paper),
                fast: Arc::clone(&fast),
            }),
        );
        Solver {
            options,
            paper: unshared(paper),
            fast: unshared(fast),
            arm,
        }
    }

    /// The options the solver was built with.
    pub fn options(&self) -> Options {
        self.options
    }

    /// The table the solver interpolates.
    pub fn table(&self) -> &MotionTable {
        self.paper.table()
    }

    /// How well the fast path fits the exact method on this solver's table
    /// (for reports such as `examples/fit_report.rs`).
    pub fn fast_path_report(&self) -> FastPathReport {
        let (arm_pieces, arm_exact_pieces, arm_worst_error_rad) = self.arm.fit_report();
        FastPathReport {
            paper_cells: self.fast.cell_count(),
            paper_exact_cells: self.fast.exact_cells(),
            paper_worst_error_rad: self.fast.worst_error_rad(),
            arm_pieces,
            arm_exact_pieces,
            arm_worst_error_rad,
        }
    }

    /// Arm mode's baked map piece by piece: where each piece lies, which
    /// polynomials it holds and how well they fit the exact inversion, in
    /// the map's order (band by band from the hanging arm, sector by sector).
    /// The worst of the pieces' girdle errors is
    /// [`FastPathReport::arm_worst_error_rad`]. Builds the list (allocates):
    /// for reports, not for the hot path.
    pub fn arm_piece_reports(&self) -> Vec<ArmPieceReport> {
        self.arm.piece_reports()
    }

    /// Heap bytes held by the solver, besides the `Solver` value itself.
    pub fn heap_bytes(&self) -> usize {
        self.paper.heap_bytes() + self.fast.heap_bytes() + self.arm.heap_bytes()
    }
}

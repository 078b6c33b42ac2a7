// SPDX-License-Identifier: MIT OR Apache-2.0
//! How well a solver's fast paths fit the exact method: the summary
//! ([`FastPathReport`]) and arm mode's piece by piece ([`ArmPieceReport`]),
//! for reports such as `examples/fit_report.rs` and for users who bring
//! their own tables and want to see where the baked map works hardest.

/// How well a solver's fast path fits the exact method
/// ([`Solver::fast_path_report`](crate::Solver::fast_path_report)).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FastPathReport {
    /// Paper mode's table cells.
    pub paper_cells: usize,
    /// Cells whose polynomial missed
    /// [`Solver::FAST_PATH_TOLERANCE_RAD`](crate::Solver::FAST_PATH_TOLERANCE_RAD)
    /// on its check points, which are evaluated exactly instead.
    pub paper_exact_cells: usize,
    /// The largest error found on the check points (radians, any joint).
    pub paper_worst_error_rad: f64,
    /// Arm mode's baked pieces (patches of the extended map, or parts of them).
    pub arm_pieces: usize,
    /// Pieces whose fit missed its tolerances, answered by the reference
    /// inversion instead (slowly).
    pub arm_exact_pieces: usize,
    /// The largest girdle error of arm mode's fits on their check points (radians).
    pub arm_worst_error_rad: f64,
}

/// One piece of arm mode's baked map
/// ([`Solver::arm_piece_reports`](crate::Solver::arm_piece_reports)): a
/// rectangle of nominal (elevation, plane), where one formula of the data
/// or of its whole-sphere extension holds, and the polynomials fitted to its
/// inversion.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ArmPieceReport {
    /// The nominal elevations the piece covers (degrees, low to high).
    pub elevation_deg: [f64; 2],
    /// The nominal planes it covers (degrees, low to high, in the
    /// extension's turn: from the lowest plane less the hold, over one turn).
    pub plane_deg: [f64; 2],
    /// The extension's band of elevations the piece lies in: `"rest
    /// converging"` (from the hanging arm), `"rest"`, `"table"`,
    /// `"overhead"` or `"overhead converging"` (to straight up).
    pub band: &'static str,
    /// Its sector of planes: `"held low"` (below the lowest plane),
    /// `"table"`, `"held high"` or `"behind"` (the highest plane blending
    /// into the lowest behind the back).
    pub sector: &'static str,
    /// Whether the piece is the table's own data (band and sector both
    /// `"table"`).
    pub inside_table: bool,
    /// The fit, or `None` where no fit met the tolerances and the reference
    /// inversion answers (slowly).
    pub fit: Option<ArmPieceFit>,
}

/// The polynomials of an [`ArmPieceReport`] and how well they fit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ArmPieceFit {
    /// Degrees (elevation, plane) of stage 1: the nominal angles from the
    /// direction's angles.
    pub nominal_degrees: (usize, usize),
    /// Degrees of stage 2's girdle (SC and AC) from the nominal angles.
    pub girdle_degrees: (usize, usize),
    /// Degrees of stage 2's twist (read by direction calls only).
    pub twist_degrees: (usize, usize),
    /// The largest angle (radians) between the run time's SC or AC and the
    /// exact inversion's on the piece's check points (points between the
    /// fitted samples), with stage 1's own error included.
    pub girdle_error_rad: f64,
    /// The same for the twist about the humerus axis.
    pub twist_error_rad: f64,
    /// Four-float coefficient groups the piece holds (16 bytes each).
    pub coefficient_groups: usize,
}

// SPDX-License-Identifier: MIT OR Apache-2.0
//! The public solver: options, range policy, input validation and the left
//! side around the two modes, paper mode ([`crate::paper`]: from elevation
//! and plane) and arm mode ([`crate::arm`]: from the humerus itself).
//!
//! Built once, immutable afterwards, so one solver can be shared by any number
//! of threads. Evaluation allocates nothing.

use crate::arm::{
    scaled_hanging_axis, swing_from_hanging, swing_from_hanging_f32, ArmModel, ArmSolution, Baked,
    CellSource, HUMERUS_AXIS,
};
use crate::cell::Cell;
use crate::error::Error;
use crate::fast::CellPolynomials;
use crate::interpolation::Interpolation;
use crate::paper::PaperModel;
use crate::parallel::unshared;
use crate::report::{ArmPieceReport, FastPathReport};
use crate::rotation::{mirror_sagittal, mirror_sagittal_f64, EulerSequence};
use crate::table::{Joint, MotionTable};
use glam::{DQuat, DVec3, Quat, Vec3};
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

    /// Paper mode: the shoulder pose for a humerothoracic elevation and plane
    /// of elevation, both in degrees (plane 0 = abduction in the frontal plane,
    /// 90 = forward flexion). Allocates nothing.
    ///
    /// This is the fast path: per-cell polynomials fitted to the exact method
    /// when the solver was built, within [`Solver::FAST_PATH_TOLERANCE_RAD`] of
    /// [`Solver::evaluate_f64`] (cells that miss it are evaluated exactly).
    pub fn evaluate(&self, elevation_deg: f64, plane_deg: f64) -> Result<ShoulderPose, Error> {
        self.check_range(elevation_deg, plane_deg)?;
        Ok(self.evaluate_checked(elevation_deg, plane_deg))
    }

    /// [`Solver::evaluate`] for inputs that passed [`Solver::check_range`].
    fn evaluate_checked(&self, elevation_deg: f64, plane_deg: f64) -> ShoulderPose {
        let (elevation, plane) = self.paper.locate(elevation_deg, plane_deg);
        let [sc, ac, gh] = match self.fast.evaluate(elevation, plane) {
            Some(pose) => pose,
            None => self
                .paper
                .pose_in_cells(elevation, plane)
                .map(|q| q.as_quat()),
        };
        let pose = ShoulderPose { sc, ac, gh };
        match self.options.side {
            Side::Right => pose,
            Side::Left => ShoulderPose {
                sc: mirror_sagittal(pose.sc),
                ac: mirror_sagittal(pose.ac),
                gh: mirror_sagittal(pose.gh),
            },
        }
    }

    /// Paper mode for many inputs: `out[i]` is [`Solver::evaluate`] of
    /// `(elevation_deg[i], plane_deg[i])`, identical to the single call.
    ///
    /// All or nothing: every input is checked first, and if any is invalid
    /// (NaN, infinite, or outside the table for a rejecting solver) the call
    /// returns [`Error::Batch`] with the first bad index and writes nothing.
    /// The three slices must have the same length. Allocates nothing on success.
    pub fn evaluate_batch(
        &self,
        elevation_deg: &[f32],
        plane_deg: &[f32],
        out: &mut [ShoulderPose],
    ) -> Result<(), Error> {
        check_lengths(&[elevation_deg.len(), plane_deg.len()], out.len())?;
        self.evaluate_batch_with(elevation_deg, plane_deg, |index, pose| out[index] = pose)
    }

    /// [`Solver::evaluate_batch`] handing each result to `write(index, pose)`,
    /// in order, only after every input passed its checks.
    pub fn evaluate_batch_with(
        &self,
        elevation_deg: &[f32],
        plane_deg: &[f32],
        mut write: impl FnMut(usize, ShoulderPose),
    ) -> Result<(), Error> {
        check_lengths(&[elevation_deg.len()], plane_deg.len())?;
        // Validation first (cheap: finiteness, and the range for a rejecting
        // solver), then evaluation without checking again.
        for (index, (&elevation, &plane)) in elevation_deg.iter().zip(plane_deg).enumerate() {
            self.check_range(f64::from(elevation), f64::from(plane))
                .map_err(in_batch(index))?;
        }
        for (index, (&elevation, &plane)) in elevation_deg.iter().zip(plane_deg).enumerate() {
            write(
                index,
                self.evaluate_checked(f64::from(elevation), f64::from(plane)),
            );
        }
        Ok(())
    }

    /// Arm mode for many humerus orientations: `out[i]` is
    /// [`Solver::evaluate_arm`] of `humerus_in_thorax[i]`.
    ///
    /// All or nothing, like [`Solver::evaluate_batch`]: every input is checked
    /// first (NaN, infinite, zero); a rejecting solver also solves every
    /// element once before writing any, which doubles the cost of the call.
    pub fn evaluate_arm_batch(
        &self,
        humerus_in_thorax: &[Quat],
        out: &mut [ShoulderPose],
    ) -> Result<(), Error> {
        check_lengths(&[humerus_in_thorax.len()], out.len())?;
        self.evaluate_arm_batch_with(
            humerus_in_thorax.len(),
            |index| humerus_in_thorax[index],
            |index, pose| out[index] = pose,
        )
    }

    /// [`Solver::evaluate_arm_batch`] over `count` inputs given by
    /// `humerus(index)`, handing each result to `write(index, pose)` in order,
    /// only after every input passed [`Solver::check_arm`].
    pub fn evaluate_arm_batch_with(
        &self,
        count: usize,
        humerus: impl Fn(usize) -> Quat,
        mut write: impl FnMut(usize, ShoulderPose),
    ) -> Result<(), Error> {
        for index in 0..count {
            self.check_arm(humerus(index)).map_err(in_batch(index))?;
        }
        // Four at a time: their direction angles side by side.
        let mut index = 0;
        while index + 4 <= count {
            let humeri = std::array::from_fn(|k| humerus(index + k));
            self.evaluate_arm_four(humeri, |k, pose| write(index + k, pose))?;
            index += 4;
        }
        for index in index..count {
            write(index, self.evaluate_arm(humerus(index))?);
        }
        Ok(())
    }

    /// [`Solver::evaluate_arm`] of four humeri, identical to four calls,
    /// handing each pose to `write(k, pose)` in order: the fast path of all
    /// four located at once ([`ArmModel::locate_four`]), the single call for any that
    /// it does not answer.
    #[inline]
    fn evaluate_arm_four(
        &self,
        humeri: [Quat; 4],
        mut write: impl FnMut(usize, ShoulderPose),
    ) -> Result<(), Error> {
        let scaled = humeri.map(at_working_scale);
        // Nearly always all four in f32's range (one test and no branch per
        // lane: measured 7% faster than choosing lane by lane).
        if !scaled.iter().all(Option::is_some) {
            for (k, &humerus) in humeri.iter().enumerate() {
                write(k, self.evaluate_arm(humerus)?);
            }
            return Ok(());
        }
        let right = scaled.map(|humerus| self.to_right_f32(humerus.unwrap_or(Quat::IDENTITY)));
        // Located four at a time, then each lane answered and written in
        // turn (not all four answers first: that kept four of them in memory
        // between two loops).
        let located = self.arm.locate_four(right.map(scaled_hanging_axis));
        for k in 0..4 {
            let pose = match self.arm.fast_located(located[k], false) {
                Some(baked) => self.pose_from_baked(&baked, right[k])?,
                None => self.evaluate_arm(humeri[k])?,
            };
            write(k, pose);
        }
        Ok(())
    }

    /// Whether [`Solver::evaluate_arm`] would succeed for this input.
    pub fn check_arm(&self, humerus_in_thorax: Quat) -> Result<(), Error> {
        // A squared length f32 can normalise by belongs to a finite, non-zero
        // quaternion (nearly every input, without a test per component);
        // otherwise the f64 check, which names the fault.
        if !normalisable_f32(humerus_in_thorax.length_squared()) {
            unit(
                &humerus_in_thorax.as_dquat().to_array(),
                "humerus_in_thorax",
            )?;
        }
        if self.options.out_of_range == OutOfRange::Reject {
            self.evaluate_arm(humerus_in_thorax)?;
        }
        Ok(())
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

    /// Paper mode evaluated exactly in f64 (the reference of the fast path).
    pub fn evaluate_f64(
        &self,
        elevation_deg: f64,
        plane_deg: f64,
    ) -> Result<ShoulderPoseF64, Error> {
        self.check_range(elevation_deg, plane_deg)?;
        let [sc, ac, gh] = self.paper.pose(elevation_deg, plane_deg);
        Ok(self.for_side(ShoulderPoseF64 { sc, ac, gh }))
    }

    /// Arm mode: the pose whose chain SC·AC·GH is exactly `humerus_in_thorax`
    /// (the humerus frame in the thorax frame), with the girdle (SC, AC) that
    /// the data gives for the direction of that humerus. Non-unit quaternions
    /// are normalised; zero, NaN or infinite ones are an error.
    pub fn evaluate_arm(&self, humerus_in_thorax: Quat) -> Result<ShoulderPose, Error> {
        self.evaluate_arm_inline(humerus_in_thorax)
    }

    /// [`Solver::evaluate_arm`], always inlined: what the C boundary's
    /// export calls, where a call and the copy of its result out of it cost
    /// every single call about 10 ns (the batches' rare fallbacks call the
    /// outlined one, which keeps their loops small).
    #[inline(always)]
    pub(crate) fn evaluate_arm_inline(
        &self,
        humerus_in_thorax: Quat,
    ) -> Result<ShoulderPose, Error> {
        // The fast path in f32 (the baked girdle is f32 already); inputs f32
        // cannot normalise, and directions without a fit, take the f64 path,
        // which also gives the errors.
        // The direction's angles do not depend on the humerus's scale, and
        // GH is normalised at the end.
        let fast = at_working_scale(humerus_in_thorax).and_then(|humerus| {
            let humerus = self.to_right_f32(humerus);
            Some((humerus, self.arm.fast(scaled_hanging_axis(humerus), false)?))
        });
        let Some((humerus, baked)) = fast else {
            return self
                .evaluate_arm_f64(humerus_in_thorax.as_dquat())
                .map(ShoulderPose::from);
        };
        self.pose_from_baked(&baked, humerus)
    }

    /// [`Solver::evaluate_arm`] in f64. The chain closes on the input in f64
    /// arithmetic (GH = (SC·AC)⁻¹·H); the girdle is the fast path's (f32
    /// polynomial values: within the fit tolerance of the exact inversion,
    /// 4.5e-7 rad measured on the shipped table).
    pub fn evaluate_arm_f64(&self, humerus_in_thorax: DQuat) -> Result<ShoulderPoseF64, Error> {
        let components = humerus_in_thorax.to_array();
        let humerus = DQuat::from_array(unit(&components, "humerus_in_thorax")?);
        let humerus = self.to_right(humerus);
        let solution = self.solve_right(humerus * HUMERUS_AXIS, false)?;
        Ok(self.for_side(pose_from(solution.girdle, humerus)))
    }

    /// Arm mode from the direction of the humerus alone (GH to elbow, thorax
    /// axes): the humerus ends up exactly along it, with the axial rotation
    /// and the girdle from the data. Non-unit vectors are normalised; zero,
    /// NaN or infinite ones are an error.
    pub fn evaluate_direction(&self, humerus_axis_in_thorax: Vec3) -> Result<ShoulderPose, Error> {
        self.evaluate_direction_inline(humerus_axis_in_thorax)
    }

    /// [`Solver::evaluate_direction`], always inlined: what the C boundary's
    /// export calls (see [`Solver::evaluate_arm_inline`]).
    #[inline(always)]
    pub(crate) fn evaluate_direction_inline(
        &self,
        humerus_axis_in_thorax: Vec3,
    ) -> Result<ShoulderPose, Error> {
        let fast = unit_f32(humerus_axis_in_thorax.to_array()).and_then(|components| {
            let [x, y, z] = components;
            let direction = match self.options.side {
                Side::Right => Vec3::new(x, y, z),
                Side::Left => Vec3::new(x, y, -z),
            };
            Some((direction, self.arm.fast(direction, true)?))
        });
        let Some((direction, baked)) = fast else {
            return self
                .evaluate_direction_f64(humerus_axis_in_thorax.as_dvec3())
                .map(ShoulderPose::from);
        };
        // Neither the swing nor the twist is unit: GH's normalisation at the
        // end takes their scale out.
        let humerus = swing_from_hanging_f32(direction) * baked.twist;
        self.pose_from_baked(&baked, humerus)
    }

    /// [`Solver::evaluate_direction`] in f64, with the girdle's precision as
    /// in [`Solver::evaluate_arm_f64`].
    pub fn evaluate_direction_f64(
        &self,
        humerus_axis_in_thorax: DVec3,
    ) -> Result<ShoulderPoseF64, Error> {
        let direction = self.right_side_direction(humerus_axis_in_thorax)?;
        let solution = self.solve_right(direction, true)?;
        let twist = solution.twist_rad.unwrap_or(0.0);
        let humerus = swing_from_hanging(direction) * DQuat::from_rotation_y(twist);
        Ok(self.for_side(pose_from(solution.girdle, humerus)))
    }

    /// Where arm mode places a humerus direction (thorax axes, this solver's
    /// side) on the data: the nominal elevation and plane whose extended data
    /// chain points along it, and whether that lies in the table.
    pub fn arm_posture(&self, humerus_axis_in_thorax: DVec3) -> Result<ArmPosture, Error> {
        let direction = self.right_side_direction(humerus_axis_in_thorax)?;
        Ok(self.arm.posture(&self.paper, direction))
    }

    /// SC and AC with the arm hanging (elevation 0), right side: the rest
    /// pose that arm mode's extension reaches below the table.
    pub fn rest_girdle(&self) -> [DQuat; 2] {
        self.arm.rest_girdle()
    }

    /// SC and AC with the arm straight up (elevation 180), right side.
    pub fn overhead_girdle(&self) -> [DQuat; 2] {
        self.arm.overhead_girdle()
    }

    /// Arm mode's reference: the inversion done exactly (the exact f64
    /// surface of [`Solver::evaluate_f64`] and its extension, Newton's
    /// method to 1e-10°), with the twist, for a humerus direction of this
    /// solver's side. Slow (tens of microseconds): it is what the fast path
    /// of [`Solver::evaluate_direction`] is built from and checked against.
    pub fn evaluate_direction_exact(
        &self,
        humerus_axis_in_thorax: DVec3,
    ) -> Result<ShoulderPoseF64, Error> {
        let direction = self.right_side_direction(humerus_axis_in_thorax)?;
        let solution = self.exact_inversion(direction)?;
        let twist = solution.twist_rad.unwrap_or(0.0);
        let humerus = swing_from_hanging(direction) * DQuat::from_rotation_y(twist);
        Ok(self.for_side(pose_from(solution.girdle, humerus)))
    }

    /// [`Solver::evaluate_arm`] by the exact inversion of
    /// [`Solver::evaluate_direction_exact`].
    pub fn evaluate_arm_exact(&self, humerus_in_thorax: DQuat) -> Result<ShoulderPoseF64, Error> {
        let components = humerus_in_thorax.to_array();
        let humerus = DQuat::from_array(unit(&components, "humerus_in_thorax")?);
        let humerus = self.to_right(humerus);
        let solution = self.exact_inversion(humerus * HUMERUS_AXIS)?;
        Ok(self.for_side(pose_from(solution.girdle, humerus)))
    }

    /// The reference inversion on the exact surface, with the range policy.
    fn exact_inversion(&self, direction: DVec3) -> Result<ArmSolution, Error> {
        let solution = self.arm.solve_exactly(&self.paper, direction);
        self.reject_outside(&solution)?;
        Ok(solution)
    }

    /// Arm mode's girdle (SC, AC of the right side) for a unit direction of
    /// the right humerus, with this solver's range policy: what rig mode
    /// builds on.
    pub(crate) fn girdle_right(&self, direction: DVec3) -> Result<[DQuat; 2], Error> {
        Ok(self.solve_right(direction, false)?.girdle)
    }

    /// [`Solver::girdle_right`] in f32 from the baked map alone (SC and AC
    /// not normalised, and their product: see [`Baked`]), with the range
    /// policy; `Ok(None)` where the baked map has no fit (the f64 path
    /// answers). `direction` may have any positive scale.
    #[inline]
    pub(crate) fn girdle_right_fast(&self, direction: Vec3) -> Result<Option<Baked>, Error> {
        let Some(baked) = self.arm.fast(direction, false) else {
            return Ok(None);
        };
        self.reject_outside_f32(&baked)?;
        Ok(Some(baked))
    }

    /// [`Solver::girdle_right_fast`] of four directions, identical to four
    /// calls (the first error, if any, in lane order).
    #[inline]
    pub(crate) fn girdle_right_fast_four(
        &self,
        directions: [Vec3; 4],
    ) -> Result<[Option<Baked>; 4], Error> {
        let baked = self.arm.fast_four(directions, false);
        for lane in baked.iter().flatten() {
            self.reject_outside_f32(lane)?;
        }
        Ok(baked)
    }

    /// [`Solver::girdle_right`] by the reference inversion (no fast path).
    pub(crate) fn girdle_right_exact(&self, direction: DVec3) -> Result<[DQuat; 2], Error> {
        Ok(self.exact_inversion(direction)?.girdle)
    }

    /// Arm mode's inversion for a right-side direction, with the twist if asked.
    fn solve_right(&self, direction: DVec3, twist: bool) -> Result<ArmSolution, Error> {
        let solution = self.arm.solve(&self.paper, direction, twist);
        self.reject_outside(&solution)?;
        Ok(solution)
    }

    /// The fast path's pose from the baked girdle and the right humerus
    /// (any positive scale): a rejecting solver's error outside the table, else GH closing
    /// the chain (GH = (SC·AC)⁻¹·H) and the pose on this solver's side.
    #[inline]
    fn pose_from_baked(&self, baked: &Baked, humerus: Quat) -> Result<ShoulderPose, Error> {
        self.reject_outside_f32(baked)?;
        let [sc, ac] = baked.unit_girdle();
        let gh = (baked.chain.conjugate() * humerus).normalize();
        Ok(self.for_side_f32(ShoulderPose { sc, ac, gh }))
    }

    /// [`Solver::reject_outside`] for the f32 fast path's answer.
    #[inline]
    fn reject_outside_f32(&self, baked: &Baked) -> Result<(), Error> {
        if self.options.out_of_range == OutOfRange::Reject && !baked.inside_table {
            return Err(Error::OutsideData {
                elevation_deg: f64::from(baked.nominal_deg[0]),
                plane_deg: f64::from(baked.nominal_deg[1]),
            });
        }
        Ok(())
    }

    /// The error of a rejecting solver for an answer outside the table.
    fn reject_outside(&self, solution: &ArmSolution) -> Result<(), Error> {
        if self.options.out_of_range == OutOfRange::Reject && !solution.inside_table {
            return Err(Error::OutsideData {
                elevation_deg: solution.elevation_deg,
                plane_deg: solution.plane_deg,
            });
        }
        Ok(())
    }

    /// A humerus direction of this solver's side, normalised, as the right
    /// side's (mirrored across the sagittal plane for a left solver).
    fn right_side_direction(&self, humerus_axis_in_thorax: DVec3) -> Result<DVec3, Error> {
        let direction = DVec3::from_array(unit(
            &humerus_axis_in_thorax.to_array(),
            "humerus_axis_in_thorax",
        )?);
        Ok(match self.options.side {
            Side::Right => direction,
            Side::Left => DVec3::new(direction.x, direction.y, -direction.z),
        })
    }

    fn to_right(&self, q: DQuat) -> DQuat {
        match self.options.side {
            Side::Right => q,
            Side::Left => mirror_sagittal_f64(q),
        }
    }

    #[inline]
    fn to_right_f32(&self, q: Quat) -> Quat {
        match self.options.side {
            Side::Right => q,
            Side::Left => mirror_sagittal(q),
        }
    }

    #[inline]
    fn for_side_f32(&self, pose: ShoulderPose) -> ShoulderPose {
        match self.options.side {
            Side::Right => pose,
            Side::Left => ShoulderPose {
                sc: mirror_sagittal(pose.sc),
                ac: mirror_sagittal(pose.ac),
                gh: mirror_sagittal(pose.gh),
            },
        }
    }

    fn for_side(&self, pose: ShoulderPoseF64) -> ShoulderPoseF64 {
        match self.options.side {
            Side::Right => pose,
            Side::Left => ShoulderPoseF64 {
                sc: mirror_sagittal_f64(pose.sc),
                ac: mirror_sagittal_f64(pose.ac),
                gh: mirror_sagittal_f64(pose.gh),
            },
        }
    }

    /// The elevation cell and the plane cell of an input, after the range policy.
    pub fn locate(&self, elevation_deg: f64, plane_deg: f64) -> Result<(Cell, Cell), Error> {
        self.check_range(elevation_deg, plane_deg)?;
        Ok(self.paper.locate(elevation_deg, plane_deg))
    }

    /// The range policy: finite inputs, and inside the table for a rejecting solver.
    pub fn check_range(&self, elevation_deg: f64, plane_deg: f64) -> Result<(), Error> {
        if !elevation_deg.is_finite() || !plane_deg.is_finite() {
            return Err(Error::NotFinite {
                elevation_deg,
                plane_deg,
            });
        }
        let elevations = self.table().elevations_deg();
        let planes = self.table().planes_deg();
        let range = |knots: &[f64]| [knots[0], knots[knots.len() - 1]];
        let inside = |value: f64, [low, high]: [f64; 2]| (low..=high).contains(&value);
        if self.options.out_of_range == OutOfRange::Reject
            && !(inside(elevation_deg, range(elevations)) && inside(plane_deg, range(planes)))
        {
            return Err(Error::OutOfRange {
                elevation_deg,
                plane_deg,
                elevation_range_deg: range(elevations),
                plane_range_deg: range(planes),
            });
        }
        Ok(())
    }

    /// [`Solver::joint_angles_deg`] for poses from outside: quaternions with
    /// NaN, infinite or all-zero components are an error; others are normalised.
    pub fn joint_angles_deg_checked(&self, pose: &ShoulderPose) -> Result<[[f64; 3]; 3], Error> {
        let mut angles = [[0.0; 3]; 3];
        for (joint, name) in Joint::ALL
            .into_iter()
            .zip(["pose.sc", "pose.ac", "pose.gh"])
        {
            let q = DQuat::from_array(unit(&pose.joint(joint).as_dquat().to_array(), name)?);
            angles[joint.index()] = self
                .table()
                .sequence(joint)
                .from_quat(q)
                .map(f64::to_degrees);
        }
        Ok(angles)
    }

    /// The joint angles (degrees) of a pose in the table's own Euler sequences.
    pub fn joint_angles_deg(&self, pose: &ShoulderPose) -> [[f64; 3]; 3] {
        Joint::ALL.map(|joint| {
            let sequence: EulerSequence = self.table().sequence(joint);
            sequence
                .from_quat(pose.joint(joint).as_dquat())
                .map(f64::to_degrees)
        })
    }
}

/// Every length in `inputs` must equal `outputs`.
fn check_lengths(inputs: &[usize], outputs: usize) -> Result<(), Error> {
    if inputs.iter().all(|&length| length == outputs) {
        Ok(())
    } else {
        Err(Error::BatchLengths {
            inputs: inputs.to_vec(),
            outputs,
        })
    }
}

/// Wraps an element's error with its index in the batch.
fn in_batch(index: usize) -> impl Fn(Error) -> Error {
    move |error| Error::Batch {
        index,
        error: Box::new(error),
    }
}

/// The pose with the given girdle whose chain is exactly `humerus`: GH = (SC·AC)⁻¹·H.
fn pose_from([sc, ac]: [DQuat; 2], humerus: DQuat) -> ShoulderPoseF64 {
    let gh = ((sc * ac).conjugate() * humerus).normalize();
    ShoulderPoseF64 { sc, ac, gh }
}

/// `q` at a scale whose squares f32 holds comfortably, for callers that
/// read only its direction or normalise what they build from it: `q`
/// itself when its squared length is within 1e-8..1e8 (a square root and a
/// division fewer at the start of an evaluation's chain of dependent
/// steps), else `q` normalised as [`unit_f32`] does; `None` where that
/// cannot (the f64 path normalises or refuses).
#[inline]
pub(crate) fn at_working_scale(q: Quat) -> Option<Quat> {
    if (1e-8..1e8).contains(&q.length_squared()) {
        Some(q)
    } else {
        unit_f32(q.to_array()).map(Quat::from_array)
    }
}

/// Whether f32 normalises by this squared length (a normal number, far
/// from overflow): [`unit_f32`]'s range, which [`Solver::check_arm`] shares.
#[inline(always)]
fn normalisable_f32(length_squared: f32) -> bool {
    (1e-30..1e30).contains(&length_squared)
}

/// The components scaled to unit length in f32 when their squares sum to a
/// normal f32 number (every usual input); `None` otherwise (not finite,
/// zero, subnormal or huge), for the f64 path to normalise or refuse.
#[inline]
pub(crate) fn unit_f32<const N: usize>(components: [f32; N]) -> Option<[f32; N]> {
    let length_squared: f32 = components.iter().map(|c| c * c).sum();
    if normalisable_f32(length_squared) {
        let inverse = length_squared.sqrt().recip();
        Some(components.map(|c| c * inverse))
    } else {
        None
    }
}

/// The components scaled to unit length (in f64, so any finite non-zero f32
/// input works, subnormal or huge), or the reason they cannot be.
pub(crate) fn unit<const N: usize>(
    components: &[f64; N],
    input: &'static str,
) -> Result<[f64; N], Error> {
    if components.iter().any(|c| !c.is_finite()) {
        return Err(Error::NotFiniteInput { input });
    }
    // Usual lengths: one square root, nothing to fear from squaring.
    let length_squared: f64 = components.iter().map(|c| c * c).sum();
    if (1e-200..1e200).contains(&length_squared) {
        let inverse = length_squared.sqrt().recip();
        return Ok(components.map(|c| c * inverse));
    }
    // Otherwise scale by the largest component first so that squaring cannot overflow or underflow.
    let largest = components.iter().fold(0.0f64, |m, c| m.max(c.abs()));
    if largest == 0.0 {
        return Err(Error::ZeroLength { input });
    }
    let scaled = components.map(|c| c / largest);
    let length = scaled.iter().map(|c| c * c).sum::<f64>().sqrt();
    Ok(scaled.map(|c| c / length))
}

//! Paper mode's calls: a pose from elevation and plane, one or many, the
//! table's range, and the joint angles of a pose.

use super::checks::{check_lengths, in_batch, unit};
use super::{OutOfRange, ShoulderPose, ShoulderPoseF64, Side, Solver};
use crate::cell::Cell;
use crate::error::Error;
use crate::rotation::{mirror_sagittal, EulerSequence};
use crate::table::Joint;
use glam::DQuat;

impl Solver {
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

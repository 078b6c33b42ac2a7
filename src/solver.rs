//! The solver in paper mode: the seed's bi-directional interpolation of the
//! table, first along elevation in every plane column, then across the planes.
//!
//! Built once (nodes converted and their controls along elevation computed in
//! f64, stored as f32), immutable afterwards, so one solver can be shared by
//! any number of threads. Evaluation allocates nothing.
#![forbid(unsafe_code)]

use crate::cell::{locate, Cell};
use crate::error::Error;
use crate::interpolation::{
    align_hemisphere, interpolate_cell, knot_controls, slerp, Interpolation, KnotControls,
    Neighbour,
};
use crate::rotation::{mirror_sagittal_f64, EulerSequence};
use crate::table::{Joint, MotionTable};
use glam::{DQuat, Quat};

/// Which shoulder the solver poses. The table is of right shoulders; a left
/// solver returns their mirror image across the sagittal plane, in the same
/// right-handed axes (x anterior, y superior, z to the body's right).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Side {
    #[default]
    Right,
    Left,
}

/// What to do with inputs outside the table's knots.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum OutOfRange {
    /// Each input is clamped to the table's range independently.
    #[default]
    Clamp,
    /// Such inputs are an error ([`Error::OutOfRange`]).
    Reject,
}

/// How a solver is built. The default is the seed's squad, right side, clamping.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Options {
    pub interpolation: Interpolation,
    pub side: Side,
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
    pub sc: DQuat,
    pub ac: DQuat,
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

/// One joint's rotation at a node and its controls along elevation, stored in f32.
#[derive(Clone, Copy, Debug)]
struct StoredKnot {
    rotation: Quat,
    incoming: Quat,
    outgoing: Quat,
}

impl StoredKnot {
    fn rotation(&self) -> DQuat {
        self.rotation.as_dquat()
    }

    fn controls(&self) -> KnotControls {
        KnotControls {
            incoming: self.incoming.as_dquat(),
            outgoing: self.outgoing.as_dquat(),
        }
    }
}

/// A shoulder solver: an immutable table with its precomputed controls.
#[derive(Clone, Debug)]
pub struct Solver {
    options: Options,
    table: MotionTable,
    /// Plane-major like the table: `knots[plane * elevations + elevation][joint]`.
    knots: Vec<[StoredKnot; 3]>,
}

impl Solver {
    /// A solver on the embedded table (Ludewig et al. 2009); needs no file.
    pub fn new(options: Options) -> Result<Solver, Error> {
        Ok(Solver::from_table(MotionTable::embedded()?, options))
    }

    /// A solver on a table in the shoulder-ik text format (see `data/README.md`).
    pub fn from_table_text(text: &str, options: Options) -> Result<Solver, Error> {
        Ok(Solver::from_table(MotionTable::parse(text)?, options))
    }

    /// A solver on an already validated table.
    pub fn from_table(table: MotionTable, options: Options) -> Solver {
        let elevations = table.elevations_deg();
        let mut knots = Vec::with_capacity(table.planes_deg().len() * elevations.len());
        for plane_index in 0..table.planes_deg().len() {
            let columns = Joint::ALL.map(|joint| {
                // One hemisphere along the column: start with w >= 0, then each
                // node on the side of its predecessor.
                let mut column: Vec<DQuat> = (0..elevations.len())
                    .map(|elevation_index| table.rotation(plane_index, elevation_index, joint))
                    .collect();
                column[0] = align_hemisphere(DQuat::IDENTITY, column[0]);
                for index in 1..column.len() {
                    column[index] = align_hemisphere(column[index - 1], column[index]);
                }
                column
            });
            for elevation_index in 0..elevations.len() {
                knots.push(Joint::ALL.map(|joint| {
                    let column = &columns[joint.index()];
                    let neighbour = |index: usize| Neighbour {
                        rotation: column[index],
                        spacing: (elevations[index] - elevations[elevation_index]).abs(),
                    };
                    let previous = elevation_index.checked_sub(1).map(neighbour);
                    let next = (elevation_index + 1 < column.len())
                        .then(|| neighbour(elevation_index + 1));
                    let rotation = column[elevation_index];
                    let controls = knot_controls(options.interpolation, previous, rotation, next);
                    StoredKnot {
                        rotation: rotation.as_quat(),
                        incoming: controls.incoming.as_quat(),
                        outgoing: controls.outgoing.as_quat(),
                    }
                }));
            }
        }
        Solver {
            options,
            table,
            knots,
        }
    }

    /// The options the solver was built with.
    pub fn options(&self) -> Options {
        self.options
    }

    /// The table the solver interpolates.
    pub fn table(&self) -> &MotionTable {
        &self.table
    }

    /// The shoulder pose for a humerothoracic elevation and plane of elevation,
    /// both in degrees (plane 0 = abduction in the frontal plane, 90 = forward
    /// flexion). Allocates nothing.
    pub fn evaluate(&self, elevation_deg: f64, plane_deg: f64) -> Result<ShoulderPose, Error> {
        self.evaluate_f64(elevation_deg, plane_deg)
            .map(ShoulderPose::from)
    }

    /// [`Solver::evaluate`] without the final rounding to f32.
    pub fn evaluate_f64(
        &self,
        elevation_deg: f64,
        plane_deg: f64,
    ) -> Result<ShoulderPoseF64, Error> {
        let (elevation, plane) = self.locate(elevation_deg, plane_deg)?;
        let [sc, ac, gh] = Joint::ALL.map(|joint| self.across_planes(joint, elevation, plane));
        let pose = ShoulderPoseF64 { sc, ac, gh };
        Ok(match self.options.side {
            Side::Right => pose,
            Side::Left => ShoulderPoseF64 {
                sc: mirror_sagittal_f64(pose.sc),
                ac: mirror_sagittal_f64(pose.ac),
                gh: mirror_sagittal_f64(pose.gh),
            },
        })
    }

    /// The elevation cell and the plane cell of an input, after the range policy.
    pub fn locate(&self, elevation_deg: f64, plane_deg: f64) -> Result<(Cell, Cell), Error> {
        if !elevation_deg.is_finite() || !plane_deg.is_finite() {
            return Err(Error::NotFinite {
                elevation_deg,
                plane_deg,
            });
        }
        let elevations = self.table.elevations_deg();
        let planes = self.table.planes_deg();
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
        Ok((locate(elevations, elevation_deg), locate(planes, plane_deg)))
    }

    /// The joint angles (degrees) of a pose in the table's own Euler sequences.
    pub fn joint_angles_deg(&self, pose: &ShoulderPose) -> [[f64; 3]; 3] {
        Joint::ALL.map(|joint| {
            let sequence: EulerSequence = self.table.sequence(joint);
            sequence
                .from_quat(pose.joint(joint).as_dquat())
                .map(f64::to_degrees)
        })
    }

    fn stored(&self, plane_index: usize, elevation_index: usize, joint: Joint) -> &StoredKnot {
        let elevations = self.table.elevations_deg().len();
        &self.knots[plane_index * elevations + elevation_index][joint.index()]
    }

    /// Step 1: interpolation along elevation inside one plane column.
    fn along_elevation(&self, plane_index: usize, joint: Joint, elevation: Cell) -> DQuat {
        let start = self.stored(plane_index, elevation.index, joint);
        let end = self.stored(plane_index, elevation.index + 1, joint);
        interpolate_cell(
            self.options.interpolation,
            start.rotation(),
            &start.controls(),
            end.rotation(),
            &end.controls(),
            elevation.t,
        )
    }

    /// Step 2: interpolation across the planes of the column results, with
    /// controls from the neighbouring columns' results.
    fn across_planes(&self, joint: Joint, elevation: Cell, plane: Cell) -> DQuat {
        let method = self.options.interpolation;
        let planes = self.table.planes_deg();
        let index = plane.index;
        let column = |plane_index| self.along_elevation(plane_index, joint, elevation);
        let start = column(index);
        let end = align_hemisphere(start, column(index + 1));
        if method == Interpolation::Slerp {
            return slerp(start, end, plane.t);
        }
        let spacing = planes[index + 1] - planes[index];
        let previous = index.checked_sub(1).map(|before| Neighbour {
            rotation: align_hemisphere(start, column(before)),
            spacing: planes[index] - planes[before],
        });
        let next = (index + 2 < planes.len()).then(|| Neighbour {
            rotation: align_hemisphere(end, column(index + 2)),
            spacing: planes[index + 2] - planes[index + 1],
        });
        let start_controls = knot_controls(
            method,
            previous,
            start,
            Some(Neighbour {
                rotation: end,
                spacing,
            }),
        );
        let end_controls = knot_controls(
            method,
            Some(Neighbour {
                rotation: start,
                spacing,
            }),
            end,
            next,
        );
        interpolate_cell(method, start, &start_controls, end, &end_controls, plane.t)
    }
}

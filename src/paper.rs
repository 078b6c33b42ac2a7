// SPDX-License-Identifier: MIT OR Apache-2.0
//! Paper mode: the seed's interpolation of the table, first along elevation
//! in every plane column, then across the planes (docs/conventions.md,
//! "Paper mode: the seed method").
//!
//! Built once: nodes converted and their controls along elevation computed in
//! f64, stored as f32. Evaluation is in f64, allocates nothing, and always
//! clamps to the table; range policy and the left side belong to the caller.

use crate::cell::{Cell, Lookup};
use crate::interpolation::{
    align_hemisphere, interpolate_cell, knot_controls, slerp, Interpolation, KnotControls,
    Neighbour,
};
use crate::table::{Joint, MotionTable};
use glam::{DQuat, Quat};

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

impl crate::arm::CellSource for PaperModel {
    fn elevations(&self) -> &[f64] {
        self.table.elevations_deg()
    }

    fn planes(&self) -> &[f64] {
        self.table.planes_deg()
    }

    fn pose_in_cell(&self, i: usize, j: usize, t_elevation: f64, t_plane: f64) -> [DQuat; 3] {
        self.pose_in_cells(
            Cell {
                index: i,
                t: t_elevation,
            },
            Cell {
                index: j,
                t: t_plane,
            },
        )
    }
}

/// The table with its precomputed controls, for one interpolation method.
#[derive(Clone, Debug)]
pub(crate) struct PaperModel {
    interpolation: Interpolation,
    table: MotionTable,
    /// Plane-major like the table: `knots[plane * elevations + elevation][joint]`.
    knots: Vec<[StoredKnot; 3]>,
    elevation_lookup: Lookup,
    plane_lookup: Lookup,
}

impl PaperModel {
    /// Converts the nodes and precomputes their controls along elevation.
    pub(crate) fn new(table: MotionTable, interpolation: Interpolation) -> PaperModel {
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
                    let controls = knot_controls(interpolation, previous, rotation, next);
                    StoredKnot {
                        rotation: rotation.as_quat(),
                        incoming: controls.incoming.as_quat(),
                        outgoing: controls.outgoing.as_quat(),
                    }
                }));
            }
        }
        PaperModel {
            interpolation,
            elevation_lookup: Lookup::new(table.elevations_deg()),
            plane_lookup: Lookup::new(table.planes_deg()),
            table,
            knots,
        }
    }

    /// The table this model interpolates.
    pub(crate) fn table(&self) -> &MotionTable {
        &self.table
    }

    /// The elevation cell and the plane cell of an input, clamped to the table.
    pub(crate) fn locate(&self, elevation_deg: f64, plane_deg: f64) -> (Cell, Cell) {
        (
            self.elevation_lookup
                .locate(self.table.elevations_deg(), elevation_deg),
            self.plane_lookup.locate(self.table.planes_deg(), plane_deg),
        )
    }

    /// SC, AC, GH of the right side at (elevation, plane) in degrees, clamped to the table.
    pub(crate) fn pose(&self, elevation_deg: f64, plane_deg: f64) -> [DQuat; 3] {
        let (elevation, plane) = self.locate(elevation_deg, plane_deg);
        self.pose_in_cells(elevation, plane)
    }

    /// SC, AC, GH of the right side at already located cells.
    pub(crate) fn pose_in_cells(&self, elevation: Cell, plane: Cell) -> [DQuat; 3] {
        Joint::ALL.map(|joint| self.across_planes(joint, elevation, plane))
    }

    /// Heap bytes held (the table and the stored knots).
    pub(crate) fn heap_bytes(&self) -> usize {
        self.table.heap_bytes() + self.knots.capacity() * std::mem::size_of::<[StoredKnot; 3]>()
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
            self.interpolation,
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
        let method = self.interpolation;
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

#[cfg(test)]
mod tests {
    use super::*;

    /// The model's heap bytes (which the solver's memory limit is tested
    /// on) count the table and, for every node, three joints' rotation and
    /// two controls of four f32 each.
    #[test]
    fn heap_bytes_count_the_table_and_every_stored_knot() {
        let table = MotionTable::embedded().unwrap();
        let nodes = table.planes_deg().len() * table.elevations_deg().len();
        assert_eq!(nodes, 3 * 19);
        for interpolation in Interpolation::ALL {
            let paper = PaperModel::new(table.clone(), interpolation);
            assert_eq!(
                paper.heap_bytes(),
                paper.table().heap_bytes() + nodes * 3 * 3 * 4 * 4,
                "{interpolation:?}"
            );
        }
    }
}

// SPDX-License-Identifier: MIT OR Apache-2.0
//! Arm-driven mode: from the direction of the humerus to the girdle pose that
//! the data gives for it, over the whole sphere of arm directions.
//!
//! The data chain does not point its humerus along the nominal (elevation,
//! plane) of the table: frontal trials lie near a plane of 7°, sagittal near
//! 73°. So the girdle for a requested arm direction `d` is found by inverting
//! the data map `G(θ, ψ) = direction of SC·AC·GH at nominal (θ, ψ)`: Newton's
//! method on the interpolated surface solves `G(θ, ψ) = d`, and the girdle is
//! the data's SC and AC at that (θ, ψ). (How it is kept fast: see
//! [`ArmModel::solve`]; the README's Performance section has the numbers.)
//!
//! Outside the table, `G` and the girdle are extended to every direction
//! (a model choice; nothing was measured there):
//! - **Below the lowest elevation** the girdle blends (slerp, linear in
//!   elevation) into one resting pose shared by all planes, reached with the
//!   arm hanging (elevation 0). The resting pose continues each plane's
//!   measured rhythm: every plane column is extrapolated down to 0° along its
//!   geodesic with the mean rate of its first 30° of data, and the planes'
//!   results are averaged.
//! - **Above the highest elevation** the girdle blends likewise into one
//!   overhead pose reached at 180°, each column extrapolated with the mean rate
//!   of its last 30° of data, then averaged.
//! - **Planes outside the table** (behind the frontal plane, across the
//!   body): the nearest edge plane's girdle is held for 60° beyond each edge
//!   (a quarter of the gap, if the gap is smaller); over the rest of the gap,
//!   behind the back, the girdle blends from one edge plane to the other with
//!   a smoothstep.
//! - The map `G` itself is extended the same way through its offsets from
//!   the nominal angles (elevation offset faded to zero at the poles), which
//!   keeps it one-to-one over the sphere so that the inversion has one answer.
//!
//! The humerus's own axial rotation, for callers that give only a direction,
//! is the data's twist about the humerus axis relative to the minimal swing
//! from the hanging arm, extended the same way (to the planes' mean at rest).
//! A continuous axial rotation over the whole sphere cannot exist (the hairy
//! ball theorem); this one is continuous everywhere except exactly overhead,
//! where the swing takes the sagittal plane's limit.

mod geometry;
mod grids;
mod inversion;

pub(crate) use geometry::{blend_slerp, twist_rad};
pub use geometry::{
    direction_angles_deg, direction_from_angles_deg, swing_from_hanging, HUMERUS_AXIS,
};

use crate::interpolation::{align_hemisphere, exp_pure, log_unit};
use crate::paper::{Derivatives, PaperModel, PoseSource};
use crate::rotation::wrap_angle;
use geometry::{approximate_direction_angles_deg, turned_axis, PRECISE_ATAN};
use glam::DQuat;
use grids::{FixedOffsets, NominalGrid, SeedGrid, SEED_COLUMNS, SEED_ROWS, SEED_STEP_DEG};

/// Width (degrees) of the zone beyond each edge plane where that plane's girdle is held.
const PLANE_HOLD_DEG: f64 = 60.0;

/// Span (degrees) of data used for the rate of the rest and overhead extrapolations.
const EXTRAPOLATION_SPAN_DEG: f64 = 30.0;

/// Normalised mean of nearby unit quaternions.
fn mean_rotation(rotations: &[DQuat]) -> DQuat {
    let first = rotations[0];
    rotations
        .iter()
        .fold(DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0), |sum, &q| {
            sum + align_hemisphere(first, q)
        })
        .normalize()
}

/// Geodesic extrapolation: from `at`, continue the rotation that goes from
/// `from` to `at` by `factor` times its own size.
fn extrapolate(from: DQuat, at: DQuat, factor: f64) -> DQuat {
    let step = log_unit(align_hemisphere(DQuat::IDENTITY, from.conjugate() * at));
    at * exp_pure(step * factor)
}

/// The data chain's angle offsets at a nominal point and their derivatives
/// per degree of nominal elevation and plane.
#[derive(Clone, Copy, Debug)]
struct OffsetsJet {
    offsets: [f64; 2],
    d_elevation: [f64; 2],
    d_plane: [f64; 2],
}

/// The data at a corner of the table, where the extension reads it for every
/// direction whose elevation and plane both lie outside the table (most
/// hanging and overhead arms): taken once, when the seeds are prepared.
#[derive(Clone, Copy, Debug)]
struct Corner {
    elevation_deg: f64,
    plane_deg: f64,
    /// The sample from the f32 values, with the twist.
    sample: Sample,
    /// The offsets and their derivatives from the source's jet, if it has one.
    offsets: Option<OffsetsJet>,
}

/// Which values of the surface a sample is taken from: the polynomials' f32
/// values where the source has them (answers: the precision of the fast
/// path), or the source's f64 pose (grids, and full Newton steps, which
/// converge far below f32's noise).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Values {
    F32,
    F64,
}

/// What the extended data gives at one nominal (θ, ψ).
#[derive(Clone, Copy, Debug)]
struct Sample {
    /// Chain elevation minus nominal elevation (degrees).
    elevation_offset: f64,
    /// Chain plane minus nominal plane (degrees, wrapped).
    plane_offset: f64,
    /// SC and AC.
    girdle: [DQuat; 2],
    /// The humerus's twist about its axis (radians).
    twist: f64,
}

impl Sample {
    /// The blend `(1 − weight) * self + weight * other`.
    fn blend(&self, other: &Sample, weight: f64) -> Sample {
        let mix = |a: f64, b: f64| a + (b - a) * weight;
        Sample {
            elevation_offset: mix(self.elevation_offset, other.elevation_offset),
            plane_offset: self.plane_offset
                + wrap_angle(other.plane_offset - self.plane_offset, 180.0) * weight,
            girdle: [0, 1].map(|i| {
                blend_slerp(
                    self.girdle[i],
                    align_hemisphere(self.girdle[i], other.girdle[i]),
                    weight,
                )
            }),
            twist: self.twist + wrap_angle(other.twist - self.twist, std::f64::consts::PI) * weight,
        }
    }
}

/// Where the extension reads the data for a nominal plane of elevation.
#[derive(Clone, Copy, Debug)]
enum DataPlanes {
    /// One plane of the table: the nominal plane itself when it lies within
    /// the table's planes (`follows`: it moves with the nominal plane), or
    /// the nearest edge plane in that plane's hold zone.
    One { plane: f64, follows: bool },
    /// Behind the back: the highest plane blended into the lowest by a
    /// smoothstep `weight` (0 at the highest), which changes by `slope` per
    /// degree of nominal plane.
    Two { weight: f64, slope: f64 },
}

/// The result of inverting the data map for one direction.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ArmSolution {
    /// The nominal humerothoracic elevation (degrees) whose extended data
    /// chain points the humerus along the requested direction.
    pub elevation_deg: f64,
    /// The nominal plane of elevation (degrees); outside the table's planes
    /// it is given in [lowest plane − hold, lowest plane − hold + 360).
    pub plane_deg: f64,
    /// Whether (elevation, plane) lies in the table, where the girdle is the data's.
    pub inside_table: bool,
    /// SC (clavicle in thorax) and AC (scapula in clavicle), right side.
    pub girdle: [DQuat; 2],
    /// The data's twist of the humerus about its axis (radians), see [`twist_rad`].
    pub twist_rad: f64,
    /// The angle (degrees) between the direction and the extended chain's
    /// humerus at (elevation, plane), as measured by [`ArmModel::posture`].
    /// From [`ArmModel::solve`] it is the error of the last surface
    /// evaluation, which for a final Newton step inside the table is taken
    /// before that step: a bound, about the square root of the error left.
    pub residual_deg: f64,
}

/// The whole-sphere extension of a paper model and its inversion.
#[derive(Clone, Debug)]
pub(crate) struct ArmModel {
    /// Seeds for the inversion: the solution's offsets from the direction's
    /// own angles on a grid over the sphere (empty until [`ArmModel::prepare_seeds`]).
    seeds: SeedGrid,
    /// The data chain's offsets on a grid inside the table, for first guesses
    /// there (empty until [`ArmModel::prepare_seeds`]).
    nominal: NominalGrid,
    elevation_range: [f64; 2],
    plane_range: [f64; 2],
    /// Width of each edge plane's hold zone, and of the blend zone behind the back.
    hold_deg: f64,
    blend_deg: f64,
    rest_girdle: [DQuat; 2],
    overhead_girdle: [DQuat; 2],
    rest_twist: f64,
    /// The data at the table's four corners (empty until [`ArmModel::prepare_seeds`]).
    corners: Vec<Corner>,
}

impl ArmModel {
    /// Derives the rest and overhead poses from the data of `paper`.
    pub(crate) fn new(paper: &PaperModel) -> ArmModel {
        let table = paper.table();
        let elevations = table.elevations_deg();
        let planes = table.planes_deg();
        let (low, high) = (elevations[0], elevations[elevations.len() - 1]);
        let span = EXTRAPOLATION_SPAN_DEG.min(high - low);
        let gap = 360.0 - (planes[planes.len() - 1] - planes[0]);
        let hold_deg = PLANE_HOLD_DEG.min(gap / 4.0);

        let girdle_at = |elevation: f64, plane: f64| {
            let [sc, ac, _] = paper.pose(elevation, plane);
            [sc, ac]
        };
        let extrapolated = |from: f64, at: f64, to: f64| -> [DQuat; 2] {
            let [sc, ac] = [0, 1].map(|joint| {
                let column: Vec<DQuat> = planes
                    .iter()
                    .map(|&plane| {
                        let start = girdle_at(from, plane)[joint];
                        let end = girdle_at(at, plane)[joint];
                        extrapolate(start, end, (to - at).abs() / span)
                    })
                    .collect();
                mean_rotation(&column)
            });
            [sc, ac]
        };
        let twists: Vec<f64> = planes
            .iter()
            .map(|&plane| {
                let [sc, ac, gh] = paper.pose(low, plane);
                twist_rad(sc * ac * gh)
            })
            .collect();
        let rest_twist = twists[0]
            + twists
                .iter()
                .map(|&t| wrap_angle(t - twists[0], std::f64::consts::PI))
                .sum::<f64>()
                / twists.len() as f64;
        ArmModel {
            seeds: SeedGrid::default(),
            nominal: NominalGrid::lines(elevations, planes),
            elevation_range: [low, high],
            plane_range: [planes[0], planes[planes.len() - 1]],
            hold_deg,
            blend_deg: gap - 2.0 * hold_deg,
            rest_girdle: extrapolated(low + span, low, 0.0),
            overhead_girdle: extrapolated(high - span, high, 180.0),
            rest_twist,
            corners: Vec::new(),
        }
    }

    /// The cached data at a corner of the table, if (elevation, plane) is one.
    #[inline]
    fn corner(&self, elevation_deg: f64, plane_deg: f64) -> Option<&Corner> {
        self.corners
            .iter()
            .find(|c| c.elevation_deg == elevation_deg && c.plane_deg == plane_deg)
    }

    /// Heap bytes held (the seed grid).
    pub(crate) fn heap_bytes(&self) -> usize {
        self.seeds.offsets.capacity() * std::mem::size_of::<FixedOffsets>()
            + self.nominal.heap_bytes()
            + self.corners.capacity() * std::mem::size_of::<Corner>()
    }

    /// SC and AC with the arm hanging (elevation 0), the same for every plane.
    pub(crate) fn rest_girdle(&self) -> [DQuat; 2] {
        self.rest_girdle
    }

    /// SC and AC with the arm straight up (elevation 180).
    pub(crate) fn overhead_girdle(&self) -> [DQuat; 2] {
        self.overhead_girdle
    }

    /// A nominal plane brought into [lowest − hold, lowest − hold + 360).
    fn wrap_plane(&self, plane_deg: f64) -> f64 {
        let start = self.plane_range[0] - self.hold_deg;
        let offset = plane_deg - start;
        // Most planes are in range or one turn away: no division for them.
        if (0.0..360.0).contains(&offset) {
            plane_deg
        } else if (-360.0..0.0).contains(&offset) {
            plane_deg + 360.0
        } else if (360.0..720.0).contains(&offset) {
            plane_deg - 360.0
        } else {
            start + offset.rem_euclid(360.0)
        }
    }

    fn data_planes(&self, plane_deg: f64) -> DataPlanes {
        let plane = self.wrap_plane(plane_deg);
        let [lowest, highest] = self.plane_range;
        if plane < lowest {
            DataPlanes::One {
                plane: lowest,
                follows: false,
            }
        } else if plane <= highest {
            DataPlanes::One {
                plane,
                follows: true,
            }
        } else if plane <= highest + self.hold_deg {
            DataPlanes::One {
                plane: highest,
                follows: false,
            }
        } else {
            let t = ((plane - highest - self.hold_deg) / self.blend_deg).clamp(0.0, 1.0);
            DataPlanes::Two {
                weight: t * t * (3.0 - 2.0 * t),
                slope: 6.0 * t * (1.0 - t) / self.blend_deg,
            }
        }
    }

    /// How much of the data's elevation offset is kept at a nominal
    /// elevation (1 within the table's elevations, fading linearly to 0 at
    /// the rest pose below and the overhead pose above, which have none), and
    /// its change per degree.
    fn elevation_weight(&self, elevation_deg: f64) -> (f64, f64) {
        let [low, high] = self.elevation_range;
        if elevation_deg < low && low > 0.0 {
            ((elevation_deg / low).max(0.0), 1.0 / low)
        } else if elevation_deg > high && high < 180.0 {
            (
                1.0 - ((elevation_deg - high) / (180.0 - high)).min(1.0),
                -1.0 / (180.0 - high),
            )
        } else {
            (1.0, 0.0)
        }
    }

    /// The data at a nominal point inside the table; the twist only if asked
    /// (NaN otherwise).
    fn measured(
        &self,
        paper: &impl PoseSource,
        elevation_deg: f64,
        plane_deg: f64,
        twist: bool,
        values: Values,
    ) -> Sample {
        if values == Values::F32 {
            if let Some(corner) = self.corner(elevation_deg, plane_deg) {
                let mut sample = corner.sample;
                if !twist {
                    sample.twist = f64::NAN;
                }
                return sample;
            }
        }
        let [sc, ac, gh] = match (values, paper.pose_value(elevation_deg, plane_deg)) {
            (Values::F32, Some(quats)) => quats.map(|q| q.normalize().as_dquat()),
            _ => paper.pose(elevation_deg, plane_deg),
        };
        let humerus = sc * ac * gh;
        let (elevation, plane) =
            approximate_direction_angles_deg(humerus * HUMERUS_AXIS, &PRECISE_ATAN);
        Sample {
            elevation_offset: elevation - elevation_deg,
            plane_offset: wrap_angle(plane - plane_deg, 180.0),
            girdle: [sc, ac],
            twist: if twist { twist_rad(humerus) } else { f64::NAN },
        }
    }

    /// The data chain's angle offsets at a nominal point inside the table,
    /// from the source's cheap values where it has them.
    fn measured_offsets(
        &self,
        paper: &impl PoseSource,
        elevation_deg: f64,
        plane_deg: f64,
    ) -> [f64; 2] {
        if let Some(corner) = self.corner(elevation_deg, plane_deg) {
            return [corner.sample.elevation_offset, corner.sample.plane_offset];
        }
        let direction = match paper.pose_value(elevation_deg, plane_deg) {
            Some([sc, ac, gh]) => turned_axis(sc * ac * gh).0.as_dvec3(),
            None => {
                let [sc, ac, gh] = paper.pose(elevation_deg, plane_deg);
                sc * ac * gh * HUMERUS_AXIS
            }
        };
        let (elevation, plane) = approximate_direction_angles_deg(direction, &PRECISE_ATAN);
        [
            elevation - elevation_deg,
            wrap_angle(plane - plane_deg, 180.0),
        ]
    }

    /// The offsets of [`ArmModel::sample`] alone, which is all the iteration
    /// needs: no girdle blends, no twist.
    fn sample_offsets(
        &self,
        paper: &impl PoseSource,
        elevation_deg: f64,
        plane_deg: f64,
    ) -> [f64; 2] {
        let [low, high] = self.elevation_range;
        let [lowest, highest] = self.plane_range;
        let clamped = elevation_deg.clamp(low, high);
        let [elevation_offset, plane_offset] = match self.data_planes(plane_deg) {
            DataPlanes::One { plane, .. } => self.measured_offsets(paper, clamped, plane),
            DataPlanes::Two { weight, .. } => {
                let from = self.measured_offsets(paper, clamped, highest);
                let to = self.measured_offsets(paper, clamped, lowest);
                [
                    from[0] + (to[0] - from[0]) * weight,
                    from[1] + wrap_angle(to[1] - from[1], 180.0) * weight,
                ]
            }
        };
        // The rest and overhead poses have no elevation offset and keep the plane's.
        let (elevation_weight, _) = self.elevation_weight(elevation_deg);
        [elevation_offset * elevation_weight, plane_offset]
    }

    /// The extended data at any nominal (θ, ψ): θ in [0, 180], ψ any angle;
    /// the twist only if asked (NaN otherwise).
    fn sample(
        &self,
        paper: &impl PoseSource,
        elevation_deg: f64,
        plane_deg: f64,
        twist: bool,
        values: Values,
    ) -> Sample {
        let [low, high] = self.elevation_range;
        let [lowest, highest] = self.plane_range;
        let clamped = elevation_deg.clamp(low, high);
        let mut sample = match self.data_planes(plane_deg) {
            DataPlanes::One { plane, .. } => self.measured(paper, clamped, plane, twist, values),
            DataPlanes::Two { weight, .. } => {
                self.measured(paper, clamped, highest, twist, values).blend(
                    &self.measured(paper, clamped, lowest, twist, values),
                    weight,
                )
            }
        };
        // Below the table, from the rest pose at 0 to the data at the lowest
        // elevation; above it, from the data to the overhead pose at 180.
        let (weight, _) = self.elevation_weight(elevation_deg);
        if elevation_deg < low {
            let rest = Sample {
                elevation_offset: 0.0,
                plane_offset: sample.plane_offset,
                girdle: self.rest_girdle,
                twist: self.rest_twist,
            };
            sample = rest.blend(&sample, weight);
        } else if elevation_deg > high {
            let overhead = Sample {
                elevation_offset: 0.0,
                plane_offset: sample.plane_offset,
                girdle: self.overhead_girdle,
                twist: sample.twist,
            };
            sample = sample.blend(&overhead, 1.0 - weight);
        }
        sample
    }

    /// The extended chain's humerus angles (elevation, plane) at a nominal point.
    fn chain_angles(&self, sample: &Sample, elevation_deg: f64, plane_deg: f64) -> (f64, f64) {
        (
            elevation_deg + sample.elevation_offset,
            plane_deg + sample.plane_offset,
        )
    }

    /// Tabulates the inversion on a coarse grid of directions over the
    /// sphere (10 degrees, 2.8 KB) and the data chain's offsets on the inner
    /// grid (5 degrees, 2.9 KB on the shipped table), so that later solves
    /// start close to their answer. `paper` is the surface that
    /// [`ArmModel::solve`] will be given.
    pub(crate) fn prepare_seeds(&mut self, paper: &impl PoseSource) {
        let mut offsets = Vec::with_capacity(SEED_ROWS * SEED_COLUMNS);
        for row in 0..SEED_ROWS {
            // The poles are approached, not met, so that each column keeps its plane.
            let elevation = (row as f64 * SEED_STEP_DEG).clamp(1e-3, 180.0 - 1e-3);
            for column in 0..SEED_COLUMNS {
                let plane = -180.0 + column as f64 * SEED_STEP_DEG;
                let solution =
                    self.solve_newton(paper, direction_from_angles_deg(elevation, plane), None);
                offsets.push(FixedOffsets::new([
                    solution.elevation_deg - elevation,
                    wrap_angle(solution.plane_deg - plane, 180.0),
                ]));
            }
        }
        self.seeds = SeedGrid { offsets };
        let (elevations, planes) = (&self.nominal.elevations.lines, &self.nominal.planes.lines);
        let mut offsets = Vec::with_capacity(planes.len() * elevations.len());
        for &plane in planes {
            for &elevation in elevations {
                let sample = self.measured(paper, elevation, plane, false, Values::F64);
                offsets.push([sample.elevation_offset as f32, sample.plane_offset as f32]);
            }
        }
        self.nominal.offsets = offsets;
        self.nominal.image = self.nominal.image_bounds();
        self.nominal.inverse = self.nominal.affine_inverse();
        let mut corners = Vec::with_capacity(4);
        for elevation_deg in self.elevation_range {
            for plane_deg in self.plane_range {
                corners.push(Corner {
                    elevation_deg,
                    plane_deg,
                    sample: self.measured(paper, elevation_deg, plane_deg, true, Values::F32),
                    offsets: self.measured_offsets_jet(
                        paper,
                        elevation_deg,
                        plane_deg,
                        Derivatives::Both,
                    ),
                });
            }
        }
        self.corners = corners;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rotation::angle_between;

    #[test]
    fn extrapolation_continues_a_rotation() {
        let from = DQuat::from_rotation_x(0.1);
        let at = DQuat::from_rotation_x(0.3);
        assert!(angle_between(extrapolate(from, at, 2.0), DQuat::from_rotation_x(0.7)) < 1e-12);
    }
}

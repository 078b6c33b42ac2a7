// SPDX-License-Identifier: MIT OR Apache-2.0
//! The inversion of the extended data map: Newton steps with the surface's
//! own derivatives inside the table and through the extension, quasi-Newton
//! (Broyden) corrections, and full finite-difference Newton steps as the
//! robust last resort.

use super::geometry::{
    approximate_direction_angles_deg, direction_angles_deg, direction_from_angles_deg, solve_2x2,
    sphere_tangents, turned_axis, turned_axis_velocity, twist_rad, HUMERUS_AXIS, PRECISE_ATAN,
    SEED_ATAN,
};
use super::grids::Seed;
use super::{ArmModel, ArmSolution, DataPlanes, OffsetsJet, Sample, Values};
use crate::paper::{Derivatives, PoseSource};
use crate::rotation::wrap_angle;
use glam::{DVec3, Quat};

/// Full Newton stops when the direction error is below this (degrees), or
/// after this many steps.
const DIRECTION_TOLERANCE_DEG: f64 = 1e-10;
const MAX_NEWTON_STEPS: usize = 40;

/// Finite-difference step (degrees of nominal angle) for the Newton Jacobian.
const JACOBIAN_STEP_DEG: f64 = 1e-4;

/// Corrections with the seed grid's Jacobian before falling back to Newton.
const FAST_STEPS: usize = 6;

/// How far (degrees) past a cell's or the table's edge a Newton step may
/// land and still count as inside: above the f32 surface's noise (a few
/// 1e-6 deg), so that answers on the edge (the data's edge nodes) stay on
/// the fast path; there the extension differs from the polynomial's
/// continuation by about 1e-6 rad per 1e-4 deg.
const EDGE_TOLERANCE_DEG: f64 = 1e-4;

/// Newton steps on the extended map before the quasi-Newton iteration takes
/// over, and the direction error (degrees) below which a step is checked on
/// the surface (after it, about the square of this in radians is left).
const EXTENDED_STEPS: usize = 3;
const EXTENDED_FINISH_DEG: f64 = 0.05;

/// Newton steps inside the table before the general iteration takes over.
const INSIDE_STEPS: usize = 4;

/// Direction error (radians) below which one more Newton step is final: the
/// error after it is about the square of this (quadratic convergence).
const FINISH_RAD: f64 = 5e-4;

/// Direction error (degrees) at which the fast corrections stop: 5.2e-7 rad,
/// a few times the f32 surface's own noise.
const FAST_TOLERANCE_DEG: f64 = 3e-5;

impl ArmModel {
    /// Inverts the extended data map for a unit direction of the right humerus.
    /// Inside the table: a first guess on the inner grid's model, then Newton
    /// steps with the surface's own derivatives. Elsewhere (or where those
    /// leave the table): a seed from the sphere's grid, Newton steps on the
    /// extended map with those derivatives carried through the extension;
    /// where they do not converge at once, quasi-Newton corrections from the
    /// grid's inverse Jacobian (Broyden updates), and full finite-difference
    /// Newton steps only where those do not converge within a few steps.
    pub(crate) fn solve(&self, paper: &impl PoseSource, direction: DVec3) -> ArmSolution {
        self.solve_with(paper, direction, true)
    }

    /// [`ArmModel::solve`] with `residual_deg` measured at the answer, by one
    /// more evaluation of the extended surface.
    pub(crate) fn posture(&self, paper: &impl PoseSource, direction: DVec3) -> ArmSolution {
        let mut solution = self.solve(paper, direction);
        let (elevation, plane) = (solution.elevation_deg, solution.plane_deg);
        let sample = self.sample(paper, elevation, plane, false, Values::F32);
        let (chain_elevation, chain_plane) = self.chain_angles(&sample, elevation, plane);
        solution.residual_deg = direction_from_angles_deg(chain_elevation, chain_plane)
            .angle_between(direction)
            .to_degrees();
        solution
    }

    /// [`ArmModel::solve`] for callers that need only the girdle: the
    /// humerus's twist is not computed, and `twist_rad` is NaN (except from
    /// the rare full Newton fallback, which computes it anyway).
    pub(crate) fn solve_girdle(&self, paper: &impl PoseSource, direction: DVec3) -> ArmSolution {
        self.solve_with(paper, direction, false)
    }

    fn solve_with(&self, paper: &impl PoseSource, direction: DVec3, twist: bool) -> ArmSolution {
        // A first guess needs the direction's angles only roughly.
        let (rough_elevation, rough_plane) =
            approximate_direction_angles_deg(direction, &SEED_ATAN);
        if let Some(guess) = self.nominal.first_guess(rough_elevation, rough_plane) {
            if let Some(solution) = self.solve_inside(paper, direction, guess, twist) {
                return solution;
            }
        }
        let (target_elevation, target_plane) =
            approximate_direction_angles_deg(direction, &PRECISE_ATAN);
        let Some(seed) = self.seeds.seed(target_elevation, target_plane) else {
            return self.solve_newton(paper, direction, None);
        };
        let (along_elevation, along_plane, sin_elevation) = sphere_tangents(direction);
        if let Some(solution) = self.solve_extended(
            paper,
            (target_elevation, target_plane),
            sin_elevation,
            &seed,
            twist,
        ) {
            return solution;
        }
        let (mut elevation, mut plane) = (seed.elevation_deg, self.wrap_plane(seed.plane_deg));
        // Quasi-Newton: the grid's inverse Jacobian, improved by Broyden's
        // update from each step's secant.
        let mut inverse = seed.inverse_jacobian;
        // (x, r) of the last step, for the secant.
        let mut previous: Option<([f64; 2], [f64; 2])> = None;
        // Inside the table the residual is the direction gap projected on the
        // sphere's tangents at the target, which needs no angle of the chain.
        for _ in 0..FAST_STEPS {
            let clamped = elevation.clamp(0.0, 180.0);
            let r = if sin_elevation > 0.1 && self.inside_table(clamped, plane) {
                let [sc, ac, gh] = paper.pose(clamped, plane);
                let humerus = sc * ac * gh;
                let gap = direction - humerus * HUMERUS_AXIS;
                let r = [
                    gap.dot(along_elevation).to_degrees(),
                    (gap.dot(along_plane) / sin_elevation).to_degrees(),
                ];
                let error = (r[0] * r[0] + (r[1] * sin_elevation).powi(2)).sqrt();
                if error < FAST_TOLERANCE_DEG {
                    let sample = Sample {
                        elevation_offset: 0.0,
                        plane_offset: 0.0,
                        girdle: [sc, ac],
                        twist: twist_rad(humerus),
                    };
                    return self.solution(clamped, plane, &sample, error);
                }
                r
            } else {
                let [elevation_offset, plane_offset] = self.sample_offsets(paper, clamped, plane);
                let r = [
                    target_elevation - (clamped + elevation_offset),
                    wrap_angle(target_plane - (plane + plane_offset), 180.0),
                ];
                let error = (r[0] * r[0] + (r[1] * sin_elevation).powi(2)).sqrt();
                if error < FAST_TOLERANCE_DEG {
                    let sample = self.sample(paper, clamped, plane, twist, Values::F32);
                    return self.solution(clamped, plane, &sample, error);
                }
                r
            };
            let x = [clamped, plane];
            if let Some((last_x, last_r)) = previous {
                // Secant: s = x − last_x, y = last_r − r (the change of G).
                let s = [x[0] - last_x[0], wrap_angle(x[1] - last_x[1], 180.0)];
                let y = [last_r[0] - r[0], last_r[1] - r[1]];
                let yy = y[0] * y[0] + y[1] * y[1];
                if yy > 1e-30 {
                    let hy = [
                        inverse[0][0] * y[0] + inverse[0][1] * y[1],
                        inverse[1][0] * y[0] + inverse[1][1] * y[1],
                    ];
                    for i in 0..2 {
                        for j in 0..2 {
                            inverse[i][j] += (s[i] - hy[i]) * y[j] / yy;
                        }
                    }
                }
            }
            previous = Some((x, r));
            elevation = clamped + inverse[0][0] * r[0] + inverse[0][1] * r[1];
            plane = self.wrap_plane(plane + inverse[1][0] * r[0] + inverse[1][1] * r[1]);
        }
        self.solve_newton(paper, direction, Some((elevation.clamp(0.0, 180.0), plane)))
    }

    /// The data chain's angle offsets at a nominal point inside the table and
    /// the derivatives asked for there (per degree; the other is zero), from
    /// the source's jet; `None` where it has none.
    pub(super) fn measured_offsets_jet(
        &self,
        paper: &impl PoseSource,
        elevation_deg: f64,
        plane_deg: f64,
        derivatives: Derivatives,
    ) -> Option<OffsetsJet> {
        if let Some(corner) = self.corner(elevation_deg, plane_deg) {
            return corner.offsets;
        }
        let (jet, _) = paper.pose_jet(elevation_deg, plane_deg, derivatives)?;
        let [sc, ac, gh] = jet.value;
        let (girdle, humerus_in_clavicle) = (sc * ac, ac * gh);
        let chain = girdle * gh;
        let (pointing, inverse_length_squared) = turned_axis(chain);
        let chain_derivative =
            |d: &[Quat; 3]| d[0] * humerus_in_clavicle + sc * d[1] * gh + girdle * d[2];
        let moved = |d: &[Quat; 3]| {
            turned_axis_velocity(chain, chain_derivative(d), pointing, inverse_length_squared)
                .as_dvec3()
        };
        let pointing = pointing.as_dvec3();
        let (angle_elevation, angle_plane) =
            approximate_direction_angles_deg(pointing, &PRECISE_ATAN);
        // The angles move with the direction along the sphere's tangents
        // (radians per degree of nominal angle, then degrees).
        let (along_elevation, along_plane, horizontal) = sphere_tangents(pointing);
        if horizontal < 1e-6 {
            return None;
        }
        let rate = |d: DVec3| {
            [
                d.dot(along_elevation).to_degrees(),
                (d.dot(along_plane) / horizontal).to_degrees(),
            ]
        };
        let (wants_elevation, wants_plane) = match derivatives {
            Derivatives::Both => (true, true),
            Derivatives::Elevation => (true, false),
            Derivatives::Plane => (false, true),
        };
        let d_elevation = if wants_elevation {
            let by_elevation = rate(moved(&jet.d_elevation));
            [by_elevation[0] - 1.0, by_elevation[1]]
        } else {
            [0.0; 2]
        };
        let d_plane = if wants_plane {
            let by_plane = rate(moved(&jet.d_plane));
            [by_plane[0], by_plane[1] - 1.0]
        } else {
            [0.0; 2]
        };
        Some(OffsetsJet {
            offsets: [
                angle_elevation - elevation_deg,
                wrap_angle(angle_plane - plane_deg, 180.0),
            ],
            d_elevation,
            d_plane,
        })
    }

    /// The extended chain's angles at any nominal point and their Jacobian
    /// (rows: chain elevation, chain plane; columns: nominal elevation,
    /// plane), by the chain rule through the extension: the clamp of the
    /// elevation, the plane zones, the blends into the rest and overhead poses.
    fn extended_angles_jet(
        &self,
        paper: &impl PoseSource,
        elevation_deg: f64,
        plane_deg: f64,
    ) -> Option<([f64; 2], [[f64; 2]; 2])> {
        let [low, high] = self.elevation_range;
        let [lowest, highest] = self.plane_range;
        let clamped = elevation_deg.clamp(low, high);
        // d(clamped)/d(elevation).
        let follows = if (low..=high).contains(&elevation_deg) {
            1.0
        } else {
            0.0
        };
        // Only the derivatives the extension passes on are computed.
        let needed = |plane_follows: bool| match (follows > 0.0, plane_follows) {
            (true, false) => Derivatives::Elevation,
            (false, true) => Derivatives::Plane,
            _ => Derivatives::Both,
        };
        let (offsets, d_elevation, d_plane) = match self.data_planes(plane_deg) {
            DataPlanes::One {
                plane,
                follows: follows_plane,
            } => {
                let jet =
                    self.measured_offsets_jet(paper, clamped, plane, needed(follows_plane))?;
                (
                    jet.offsets,
                    jet.d_elevation.map(|d| d * follows),
                    if follows_plane { jet.d_plane } else { [0.0; 2] },
                )
            }
            DataPlanes::Two { weight, slope } => {
                let from = self.measured_offsets_jet(paper, clamped, highest, needed(false))?;
                let to = self.measured_offsets_jet(paper, clamped, lowest, needed(false))?;
                let gap = [
                    to.offsets[0] - from.offsets[0],
                    wrap_angle(to.offsets[1] - from.offsets[1], 180.0),
                ];
                (
                    [
                        from.offsets[0] + gap[0] * weight,
                        from.offsets[1] + gap[1] * weight,
                    ],
                    [0, 1].map(|k| {
                        (from.d_elevation[k] * (1.0 - weight) + to.d_elevation[k] * weight)
                            * follows
                    }),
                    [gap[0] * slope, gap[1] * slope],
                )
            }
        };
        // The elevation offset fades into the rest and overhead poses.
        let (weight, d_weight) = self.elevation_weight(elevation_deg);
        Some((
            [elevation_deg + offsets[0] * weight, plane_deg + offsets[1]],
            [
                [
                    1.0 + d_weight * offsets[0] + weight * d_elevation[0],
                    weight * d_plane[0],
                ],
                [d_elevation[1], 1.0 + d_plane[1]],
            ],
        ))
    }

    /// Newton's method on the extended map with the surface's own
    /// derivatives, from the seed: usually one step, then one sample at the
    /// answer that checks the residual and gives the girdle. `None` when the
    /// source has no derivatives or the steps do not converge quickly: the
    /// quasi-Newton iteration takes over.
    fn solve_extended(
        &self,
        paper: &impl PoseSource,
        (target_elevation, target_plane): (f64, f64),
        sin_elevation: f64,
        seed: &Seed,
        twist: bool,
    ) -> Option<ArmSolution> {
        let size = |r: [f64; 2]| (r[0] * r[0] + (r[1] * sin_elevation).powi(2)).sqrt();
        let (mut elevation, mut plane) = (
            seed.elevation_deg.clamp(0.0, 180.0),
            self.wrap_plane(seed.plane_deg),
        );
        for _ in 0..EXTENDED_STEPS {
            let (angles, jacobian) = self.extended_angles_jet(paper, elevation, plane)?;
            let r = [
                target_elevation - angles[0],
                wrap_angle(target_plane - angles[1], 180.0),
            ];
            let step = solve_2x2(jacobian, r, 1e-9)?;
            elevation = (elevation + step[0]).clamp(0.0, 180.0);
            plane = self.wrap_plane(plane + step[1]);
            if size(r) < EXTENDED_FINISH_DEG {
                // Check the answer on the surface itself, and take the girdle there.
                let sample = self.sample(paper, elevation, plane, twist, Values::F32);
                let (chain_elevation, chain_plane) = self.chain_angles(&sample, elevation, plane);
                let error = size([
                    target_elevation - chain_elevation,
                    wrap_angle(target_plane - chain_plane, 180.0),
                ]);
                if error < FAST_TOLERANCE_DEG {
                    return Some(self.solution(elevation, plane, &sample, error));
                }
            }
        }
        None
    }

    /// Newton's method inside the table with the surface's own derivatives
    /// ([`PoseSource::pose_jet`]): one surface evaluation per step. Once the
    /// direction error is below [`FINISH_RAD`], the last step lands within
    /// about its square of the answer, so the girdle there is taken to first
    /// order from the same evaluation instead of a new one (when the step
    /// stays in its cell; across a knot the surface may bend, so it samples
    /// again). `None` when the source has no derivatives, the direction is
    /// near a pole, or the iterates leave the table: the caller takes over.
    fn solve_inside(
        &self,
        paper: &impl PoseSource,
        direction: DVec3,
        (mut elevation, mut plane): (f64, f64),
        twist: bool,
    ) -> Option<ArmSolution> {
        let (along_elevation, along_plane, horizontal) = sphere_tangents(direction);
        if horizontal < 0.1 {
            return None;
        }
        let (target, along_elevation, along_plane) = (
            direction.as_vec3(),
            along_elevation.as_vec3(),
            along_plane.as_vec3(),
        );
        // An iterate that steps out of the table is put back on its edge; a
        // second step out in a row means the answer lies outside.
        let mut on_edge = false;
        for _ in 0..INSIDE_STEPS {
            let (jet, [elevation_cell, plane_cell]) =
                paper.pose_jet(elevation, plane, Derivatives::Both)?;
            let [sc, ac, gh] = jet.value;
            let (girdle, humerus_in_clavicle) = (sc * ac, ac * gh);
            let chain = girdle * gh;
            let (pointing, inverse_length_squared) = turned_axis(chain);
            let gap = target - pointing;
            let r = [gap.dot(along_elevation), gap.dot(along_plane)];
            // d(chain) by the product rule, then how the axis moves with it.
            let chain_derivative =
                |d: &[Quat; 3]| d[0] * humerus_in_clavicle + sc * d[1] * gh + girdle * d[2];
            let (chain_e, chain_p) = (
                chain_derivative(&jet.d_elevation),
                chain_derivative(&jet.d_plane),
            );
            let moved = |d: Quat| turned_axis_velocity(chain, d, pointing, inverse_length_squared);
            let (moved_e, moved_p) = (moved(chain_e), moved(chain_p));
            let j = [
                [moved_e.dot(along_elevation), moved_p.dot(along_elevation)],
                [moved_e.dot(along_plane), moved_p.dot(along_plane)],
            ]
            .map(|row| row.map(f64::from));
            let r = r.map(f64::from);
            let step = solve_2x2(j, r, 1e-12)?;
            let (next_elevation, next_plane) = (elevation + step[0], plane + step[1]);
            let error = (r[0] * r[0] + r[1] * r[1]).sqrt();
            // Within a hair of the cell (the polynomial continues smoothly; at
            // the table's edge the extension differs by < 1e-8 rad there).
            let near = |value: f64, [low, high]: [f64; 2]| {
                (low - EDGE_TOLERANCE_DEG..=high + EDGE_TOLERANCE_DEG).contains(&value)
            };
            if error < FINISH_RAD
                && near(next_elevation, elevation_cell)
                && near(next_plane, plane_cell)
            {
                let (step_e, step_p) = (step[0] as f32, step[1] as f32);
                let at = |value: Quat, d_e: Quat, d_p: Quat| {
                    (value + d_e * step_e + d_p * step_p).normalize().as_dquat()
                };
                let sample = Sample {
                    elevation_offset: 0.0,
                    plane_offset: 0.0,
                    girdle: [0, 1].map(|k| at(jet.value[k], jet.d_elevation[k], jet.d_plane[k])),
                    twist: if twist {
                        twist_rad(at(chain, chain_e, chain_p))
                    } else {
                        f64::NAN
                    },
                };
                // The error left after the step is of the order of error², far below this.
                return Some(self.solution(
                    next_elevation,
                    next_plane,
                    &sample,
                    error.to_degrees(),
                ));
            }
            let [low, high] = self.elevation_range;
            let [lowest, highest] = self.plane_range;
            let clamped = (
                next_elevation.clamp(low, high),
                next_plane.clamp(lowest, highest),
            );
            let overshoot = (clamped.0 - next_elevation).abs() + (clamped.1 - next_plane).abs();
            if overshoot > EDGE_TOLERANCE_DEG {
                if on_edge {
                    return None;
                }
                on_edge = true;
            } else {
                on_edge = false;
            }
            (elevation, plane) = clamped;
        }
        None
    }

    /// Whether a nominal point lies in the table (no extension involved).
    fn inside_table(&self, elevation: f64, plane: f64) -> bool {
        let [low, high] = self.elevation_range;
        let [lowest, highest] = self.plane_range;
        (low..=high).contains(&elevation) && (lowest..=highest).contains(&plane)
    }

    fn solution(
        &self,
        elevation: f64,
        plane: f64,
        sample: &Sample,
        residual_deg: f64,
    ) -> ArmSolution {
        let [low, high] = self.elevation_range;
        let [lowest, highest] = self.plane_range;
        // Nodes are stored in f32, so a direction taken from a node on the
        // table's edge may land a few 1e-6 deg outside it.
        let tolerance = 1e-4;
        ArmSolution {
            elevation_deg: elevation,
            plane_deg: plane,
            inside_table: (low - tolerance..=high + tolerance).contains(&elevation)
                && (lowest - tolerance..=highest + tolerance).contains(&plane),
            girdle: sample.girdle,
            twist_rad: sample.twist,
            residual_deg,
        }
    }

    /// Newton's method with finite-difference Jacobians and backtracking:
    /// robust anywhere, from `start` or from one fixed-point step.
    pub(crate) fn solve_newton(
        &self,
        paper: &impl PoseSource,
        direction: DVec3,
        start: Option<(f64, f64)>,
    ) -> ArmSolution {
        let (target_elevation, target_plane) = direction_angles_deg(direction);
        let sin_elevation = target_elevation.to_radians().sin();
        // Residual in degrees of direction: the plane error counts sin(elevation) times.
        let residual = |elevation: f64, plane: f64, sample: &Sample| {
            let (chain_elevation, chain_plane) = self.chain_angles(sample, elevation, plane);
            (
                target_elevation - chain_elevation,
                wrap_angle(target_plane - chain_plane, 180.0),
            )
        };
        let size = |(r_elevation, r_plane): (f64, f64)| {
            (r_elevation * r_elevation + (r_plane * sin_elevation).powi(2)).sqrt()
        };

        // Seed: the given start, or one fixed-point step from the nominal reading.
        let (mut elevation, mut plane) = start.unwrap_or_else(|| {
            let first = self.sample(paper, target_elevation, target_plane, true, Values::F64);
            (
                (target_elevation - first.elevation_offset).clamp(0.0, 180.0),
                target_plane - first.plane_offset,
            )
        });
        plane = self.wrap_plane(plane);
        let mut sample = self.sample(paper, elevation, plane, true, Values::F64);
        let mut error = residual(elevation, plane, &sample);
        for _ in 0..MAX_NEWTON_STEPS {
            if size(error) < DIRECTION_TOLERANCE_DEG {
                break;
            }
            // Jacobian of the chain angles by one-sided differences, stepping inward.
            let step_elevation = if elevation + JACOBIAN_STEP_DEG > 180.0 {
                -JACOBIAN_STEP_DEG
            } else {
                JACOBIAN_STEP_DEG
            };
            let moved_elevation =
                self.sample(paper, elevation + step_elevation, plane, true, Values::F64);
            let moved_plane = self.sample(
                paper,
                elevation,
                plane + JACOBIAN_STEP_DEG,
                true,
                Values::F64,
            );
            let d_elevation = residual(elevation + step_elevation, plane, &moved_elevation);
            let d_plane = residual(elevation, plane + JACOBIAN_STEP_DEG, &moved_plane);
            // Residual derivatives are minus the chain-angle derivatives.
            let j = [
                [
                    (error.0 - d_elevation.0) / step_elevation,
                    (error.0 - d_plane.0) / JACOBIAN_STEP_DEG,
                ],
                [
                    wrap_angle(error.1 - d_elevation.1, 180.0) / step_elevation,
                    wrap_angle(error.1 - d_plane.1, 180.0) / JACOBIAN_STEP_DEG,
                ],
            ];
            let determinant = j[0][0] * j[1][1] - j[0][1] * j[1][0];
            let (mut delta_elevation, mut delta_plane) =
                if determinant.is_finite() && determinant.abs() > 1e-6 {
                    (
                        (j[1][1] * error.0 - j[0][1] * error.1) / determinant,
                        (j[0][0] * error.1 - j[1][0] * error.0) / determinant,
                    )
                } else {
                    error
                };
            let length = delta_elevation.hypot(delta_plane);
            if length > 20.0 {
                delta_elevation *= 20.0 / length;
                delta_plane *= 20.0 / length;
            }
            // Backtrack until the step helps.
            let mut scale = 1.0;
            loop {
                let next_elevation = (elevation + scale * delta_elevation).clamp(0.0, 180.0);
                let next_plane = self.wrap_plane(plane + scale * delta_plane);
                let next_sample = self.sample(paper, next_elevation, next_plane, true, Values::F64);
                let next_error = residual(next_elevation, next_plane, &next_sample);
                if size(next_error) < size(error) || scale < 1e-3 {
                    elevation = next_elevation;
                    plane = next_plane;
                    sample = next_sample;
                    error = next_error;
                    break;
                }
                scale *= 0.5;
            }
        }
        self.solution(elevation, plane, &sample, size(error))
    }
}

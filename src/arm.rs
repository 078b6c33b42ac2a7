//! Arm-driven mode: from the direction of the humerus to the girdle pose that
//! the data gives for it, over the whole sphere of arm directions.
//!
//! The data chain does not point its humerus along the nominal (elevation,
//! plane) of the table: frontal trials lie near a plane of 7°, sagittal near
//! 73°. So the girdle for a requested arm direction `d` is found by inverting
//! the data map `G(θ, ψ) = direction of SC·AC·GH at nominal (θ, ψ)`: Newton's
//! method on the interpolated surface solves `G(θ, ψ) = d`, and the girdle is
//! the data's SC and AC at that (θ, ψ).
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
#![forbid(unsafe_code)]

use crate::interpolation::{align_hemisphere, exp_pure, log_unit, slerp};
use crate::paper::{PaperModel, PoseSource};
use crate::rotation::wrap_angle;
use glam::{DQuat, DVec3};

/// The humerus axis from GH to the elbow, in the humerus frame (ISB y runs from the elbow to GH).
pub const HUMERUS_AXIS: DVec3 = DVec3::NEG_Y;

/// Width (degrees) of the zone beyond each edge plane where that plane's girdle is held.
const PLANE_HOLD_DEG: f64 = 60.0;
/// Span (degrees) of data used for the rate of the rest and overhead extrapolations.
const EXTRAPOLATION_SPAN_DEG: f64 = 30.0;
/// Newton stops when the direction error is below this (degrees).
const DIRECTION_TOLERANCE_DEG: f64 = 1e-10;
const MAX_NEWTON_STEPS: usize = 40;
/// Finite-difference step (degrees of nominal angle) for the Newton Jacobian.
const JACOBIAN_STEP_DEG: f64 = 1e-4;

/// The humerothoracic angles (degrees) of a unit direction: elevation from the
/// hanging arm (0 = down, 180 = straight up) and plane of elevation (0 = lateral,
/// 90 = anterior), in (-180, 180].
pub fn direction_angles_deg(direction: DVec3) -> (f64, f64) {
    let horizontal = (direction.x * direction.x + direction.z * direction.z).sqrt();
    let elevation = horizontal.atan2(-direction.y).to_degrees();
    let plane = direction.x.atan2(direction.z).to_degrees();
    (elevation, plane)
}

/// The unit direction of humerothoracic angles in degrees (inverse of [`direction_angles_deg`]).
pub fn direction_from_angles_deg(elevation_deg: f64, plane_deg: f64) -> DVec3 {
    let (elevation, plane) = (elevation_deg.to_radians(), plane_deg.to_radians());
    DVec3::new(
        elevation.sin() * plane.sin(),
        -elevation.cos(),
        elevation.sin() * plane.cos(),
    )
}

/// The minimal rotation that takes the hanging arm (−y) to `direction` (unit).
/// Straight up, where every axis in the horizontal plane would do, it is the
/// limit along the sagittal plane: 180° about z.
pub fn swing_from_hanging(direction: DVec3) -> DQuat {
    // q = (a × b, 1 + a·b) normalised, with a = −y, b = direction.
    let q = DQuat::from_xyzw(-direction.z, 0.0, direction.x, 1.0 - direction.y);
    let length = q.length();
    if length < 1e-12 {
        DQuat::from_xyzw(0.0, 0.0, 1.0, 0.0)
    } else {
        q / length
    }
}

/// The twist (radians) of a humerus orientation about its own axis, after the
/// minimal swing: `humerus = swing_from_hanging(axis) * q_y(twist)`.
pub fn twist_rad(humerus_in_thorax: DQuat) -> f64 {
    let axis = humerus_in_thorax * HUMERUS_AXIS;
    let twist = swing_from_hanging(axis).conjugate() * humerus_in_thorax;
    2.0 * twist.y.atan2(twist.w)
}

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
                slerp(
                    self.girdle[i],
                    align_hemisphere(self.girdle[i], other.girdle[i]),
                    weight,
                )
            }),
            twist: self.twist + wrap_angle(other.twist - self.twist, std::f64::consts::PI) * weight,
        }
    }
}

/// Where a nominal plane of elevation lies relative to the table's planes.
enum PlaneZone {
    /// Within the table's planes.
    Inside(f64),
    /// In the hold zone of the lowest (first) or highest (last) plane.
    Lowest,
    Highest,
    /// Behind the back: from the highest plane (weight 0) to the lowest (weight 1).
    Between(f64),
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
    /// The remaining angle (degrees) between the extended chain's humerus and the direction.
    pub residual_deg: f64,
}

/// The whole-sphere extension of a paper model and its inversion.
#[derive(Clone, Debug)]
pub struct ArmModel {
    /// Seeds for the inversion: the solution's offsets from the direction's
    /// own angles on a grid over the sphere (empty until [`ArmModel::prepare_seeds`]).
    seeds: SeedGrid,
    elevation_range: [f64; 2],
    plane_range: [f64; 2],
    /// Width of each edge plane's hold zone, and of the blend zone behind the back.
    hold_deg: f64,
    blend_deg: f64,
    rest_girdle: [DQuat; 2],
    overhead_girdle: [DQuat; 2],
    rest_twist: f64,
}

impl ArmModel {
    /// Derives the rest and overhead poses from the data of `paper`.
    pub fn new(paper: &PaperModel) -> ArmModel {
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
            elevation_range: [low, high],
            plane_range: [planes[0], planes[planes.len() - 1]],
            hold_deg,
            blend_deg: gap - 2.0 * hold_deg,
            rest_girdle: extrapolated(low + span, low, 0.0),
            overhead_girdle: extrapolated(high - span, high, 180.0),
            rest_twist,
        }
    }

    /// Heap bytes held (the seed grid).
    pub fn heap_bytes(&self) -> usize {
        self.seeds.offsets.capacity() * std::mem::size_of::<[f32; 2]>()
    }

    /// SC and AC with the arm hanging (elevation 0), the same for every plane.
    pub fn rest_girdle(&self) -> [DQuat; 2] {
        self.rest_girdle
    }

    /// SC and AC with the arm straight up (elevation 180).
    pub fn overhead_girdle(&self) -> [DQuat; 2] {
        self.overhead_girdle
    }

    /// A nominal plane brought into [lowest − hold, lowest − hold + 360).
    fn wrap_plane(&self, plane_deg: f64) -> f64 {
        let start = self.plane_range[0] - self.hold_deg;
        let offset = plane_deg - start;
        if (0.0..360.0).contains(&offset) {
            plane_deg
        } else {
            start + offset.rem_euclid(360.0)
        }
    }

    fn plane_zone(&self, plane_deg: f64) -> PlaneZone {
        let plane = self.wrap_plane(plane_deg);
        let [lowest, highest] = self.plane_range;
        if plane < lowest {
            PlaneZone::Lowest
        } else if plane <= highest {
            PlaneZone::Inside(plane)
        } else if plane <= highest + self.hold_deg {
            PlaneZone::Highest
        } else {
            let t = ((plane - highest - self.hold_deg) / self.blend_deg).clamp(0.0, 1.0);
            PlaneZone::Between(t * t * (3.0 - 2.0 * t))
        }
    }

    /// The data at a nominal point inside the table.
    fn measured(&self, paper: &impl PoseSource, elevation_deg: f64, plane_deg: f64) -> Sample {
        let [sc, ac, gh] = paper.pose(elevation_deg, plane_deg);
        let humerus = sc * ac * gh;
        let (elevation, plane) = direction_angles_deg(humerus * HUMERUS_AXIS);
        Sample {
            elevation_offset: elevation - elevation_deg,
            plane_offset: wrap_angle(plane - plane_deg, 180.0),
            girdle: [sc, ac],
            twist: twist_rad(humerus),
        }
    }

    /// The extended data at any nominal (θ, ψ): θ in [0, 180], ψ any angle.
    fn sample(&self, paper: &impl PoseSource, elevation_deg: f64, plane_deg: f64) -> Sample {
        let [low, high] = self.elevation_range;
        let [lowest, highest] = self.plane_range;
        let clamped = elevation_deg.clamp(low, high);
        let mut sample = match self.plane_zone(plane_deg) {
            PlaneZone::Inside(plane) => self.measured(paper, clamped, plane),
            PlaneZone::Lowest => self.measured(paper, clamped, lowest),
            PlaneZone::Highest => self.measured(paper, clamped, highest),
            PlaneZone::Between(weight) => self
                .measured(paper, clamped, highest)
                .blend(&self.measured(paper, clamped, lowest), weight),
        };
        if elevation_deg < low {
            // From the rest pose at 0 to the data at the lowest elevation.
            let weight = if low > 0.0 { elevation_deg / low } else { 1.0 };
            let rest = Sample {
                elevation_offset: 0.0,
                plane_offset: sample.plane_offset,
                girdle: self.rest_girdle,
                twist: self.rest_twist,
            };
            sample = rest.blend(&sample, weight.max(0.0));
        } else if elevation_deg > high {
            let weight = if high < 180.0 {
                (elevation_deg - high) / (180.0 - high)
            } else {
                0.0
            };
            let overhead = Sample {
                elevation_offset: 0.0,
                plane_offset: sample.plane_offset,
                girdle: self.overhead_girdle,
                twist: sample.twist,
            };
            sample = sample.blend(&overhead, weight.min(1.0));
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

    /// Tabulates the inversion on a coarse grid of directions (10 degrees,
    /// 5.6 KB), so that later solves start close to their answer. `paper` is the surface that
    /// [`ArmModel::solve`] will be given.
    pub fn prepare_seeds(&mut self, paper: &impl PoseSource) {
        let mut offsets = Vec::with_capacity(SEED_ROWS * SEED_COLUMNS);
        for row in 0..SEED_ROWS {
            // The poles are approached, not met, so that each column keeps its plane.
            let elevation = (row as f64 * SEED_STEP_DEG).clamp(1e-3, 180.0 - 1e-3);
            for column in 0..SEED_COLUMNS {
                let plane = -180.0 + column as f64 * SEED_STEP_DEG;
                let solution =
                    self.solve_newton(paper, direction_from_angles_deg(elevation, plane), None);
                offsets.push([
                    (solution.elevation_deg - elevation) as f32,
                    wrap_angle(solution.plane_deg - plane, 180.0) as f32,
                ]);
            }
        }
        self.seeds = SeedGrid { offsets };
    }

    /// Inverts the extended data map for a unit direction of the right humerus:
    /// a seed from the grid, quasi-Newton corrections starting from the grid's
    /// inverse Jacobian (Broyden updates), and full Newton steps only where
    /// those do not converge within [`FAST_STEPS`].
    pub fn solve(&self, paper: &impl PoseSource, direction: DVec3) -> ArmSolution {
        let (target_elevation, target_plane) = direction_angles_deg(direction);
        let Some(seed) = self.seeds.seed(target_elevation, target_plane) else {
            return self.solve_newton(paper, direction, None);
        };
        let sin_elevation = target_elevation.to_radians().sin();
        let (mut elevation, mut plane) = (seed.elevation_deg, self.wrap_plane(seed.plane_deg));
        // Quasi-Newton: the grid's inverse Jacobian, improved by Broyden's
        // update from each step's secant.
        let mut inverse = seed.inverse_jacobian;
        // (x, r) of the last step, for the secant.
        let mut previous: Option<([f64; 2], [f64; 2])> = None;
        // Unit tangents of the sphere at the target, along elevation and plane:
        // inside the table the residual is the direction gap projected on
        // them, which needs no angle of the chain (no atan2).
        let (e, p) = (target_elevation.to_radians(), target_plane.to_radians());
        let along_elevation = DVec3::new(e.cos() * p.sin(), e.sin(), e.cos() * p.cos());
        let along_plane = DVec3::new(p.cos(), 0.0, -p.sin());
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
                let sample = self.sample(paper, clamped, plane);
                let (chain_elevation, chain_plane) = self.chain_angles(&sample, clamped, plane);
                let r = [
                    target_elevation - chain_elevation,
                    wrap_angle(target_plane - chain_plane, 180.0),
                ];
                let error = (r[0] * r[0] + (r[1] * sin_elevation).powi(2)).sqrt();
                if error < FAST_TOLERANCE_DEG {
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
    pub fn solve_newton(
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
            let first = self.sample(paper, target_elevation, target_plane);
            (
                (target_elevation - first.elevation_offset).clamp(0.0, 180.0),
                target_plane - first.plane_offset,
            )
        });
        plane = self.wrap_plane(plane);
        let mut sample = self.sample(paper, elevation, plane);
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
            let moved_elevation = self.sample(paper, elevation + step_elevation, plane);
            let moved_plane = self.sample(paper, elevation, plane + JACOBIAN_STEP_DEG);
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
                let next_sample = self.sample(paper, next_elevation, next_plane);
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

/// Grid spacing (degrees) of the seeds over elevation 0..180 and plane −180..180.
const SEED_STEP_DEG: f64 = 10.0;
const SEED_ROWS: usize = 19;
const SEED_COLUMNS: usize = 37;
/// Corrections with the seed grid's Jacobian before falling back to Newton.
const FAST_STEPS: usize = 6;
/// Direction error (degrees) at which the fast corrections stop: 1.7e-7 rad.
const FAST_TOLERANCE_DEG: f64 = 1e-5;

/// The inversion's offsets `(θ − e, ψ − p)` at grid directions (e, p), f32.
#[derive(Clone, Debug, Default)]
struct SeedGrid {
    offsets: Vec<[f32; 2]>,
}

/// A seed and the local inverse Jacobian ∂(θ, ψ)/∂(e, p) of the inversion.
struct Seed {
    elevation_deg: f64,
    plane_deg: f64,
    inverse_jacobian: [[f64; 2]; 2],
}

impl SeedGrid {
    /// Bilinear interpolation of the offsets and their gradient at (e, p).
    fn seed(&self, elevation_deg: f64, plane_deg: f64) -> Option<Seed> {
        if self.offsets.is_empty() {
            return None;
        }
        let row_f = (elevation_deg / SEED_STEP_DEG).clamp(0.0, (SEED_ROWS - 1) as f64);
        let column_f = ((wrap_angle(plane_deg, 180.0) + 180.0) / SEED_STEP_DEG)
            .clamp(0.0, (SEED_COLUMNS - 1) as f64);
        let row = (row_f as usize).min(SEED_ROWS - 2);
        let column = (column_f as usize).min(SEED_COLUMNS - 2);
        let (u, v) = (row_f - row as f64, column_f - column as f64);
        let at = |r: usize, c: usize| {
            let o = self.offsets[r * SEED_COLUMNS + c];
            [f64::from(o[0]), f64::from(o[1])]
        };
        let (o00, o01, o10, o11) = (
            at(row, column),
            at(row, column + 1),
            at(row + 1, column),
            at(row + 1, column + 1),
        );
        let mut offset = [0.0; 2];
        let mut d_elevation = [0.0; 2];
        let mut d_plane = [0.0; 2];
        for k in 0..2 {
            offset[k] = o00[k] * (1.0 - u) * (1.0 - v)
                + o01[k] * (1.0 - u) * v
                + o10[k] * u * (1.0 - v)
                + o11[k] * u * v;
            d_elevation[k] =
                ((o10[k] - o00[k]) * (1.0 - v) + (o11[k] - o01[k]) * v) / SEED_STEP_DEG;
            d_plane[k] = ((o01[k] - o00[k]) * (1.0 - u) + (o11[k] - o10[k]) * u) / SEED_STEP_DEG;
        }
        Some(Seed {
            elevation_deg: elevation_deg + offset[0],
            plane_deg: plane_deg + offset[1],
            inverse_jacobian: [
                [1.0 + d_elevation[0], d_plane[0]],
                [d_elevation[1], 1.0 + d_plane[1]],
            ],
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rotation::angle_between;

    #[test]
    fn direction_angles_round_trip() {
        for (elevation, plane) in [(30.0, 0.0), (90.0, 90.0), (120.0, -45.0), (5.0, 170.0)] {
            let d = direction_from_angles_deg(elevation, plane);
            let (e, p) = direction_angles_deg(d);
            assert!((e - elevation).abs() < 1e-9 && (p - plane).abs() < 1e-9);
        }
        assert_eq!(direction_angles_deg(DVec3::NEG_Y).0, 0.0);
        assert_eq!(direction_angles_deg(DVec3::Y).0, 180.0);
        // Frontal abduction points laterally, sagittal flexion anteriorly.
        assert!((direction_from_angles_deg(90.0, 0.0) - DVec3::Z).length() < 1e-12);
        assert!((direction_from_angles_deg(90.0, 90.0) - DVec3::X).length() < 1e-12);
    }

    #[test]
    fn swing_takes_the_hanging_arm_to_the_direction() {
        for (elevation, plane) in [(0.0, 0.0), (45.0, 30.0), (120.0, -100.0), (179.9, 10.0)] {
            let d = direction_from_angles_deg(elevation, plane);
            assert!((swing_from_hanging(d) * HUMERUS_AXIS - d).length() < 1e-9);
        }
        assert!((swing_from_hanging(DVec3::Y) * HUMERUS_AXIS - DVec3::Y).length() < 1e-12);
    }

    #[test]
    fn twist_recovers_the_axial_rotation() {
        let d = direction_from_angles_deg(70.0, 25.0);
        for twist in [-2.0, -0.5, 0.0, 1.0, 3.0] {
            let h = swing_from_hanging(d) * DQuat::from_rotation_y(twist);
            assert!((twist_rad(h) - twist).abs() < 1e-9);
        }
    }

    #[test]
    fn extrapolation_continues_a_rotation() {
        let from = DQuat::from_rotation_x(0.1);
        let at = DQuat::from_rotation_x(0.3);
        assert!(angle_between(extrapolate(from, at, 2.0), DQuat::from_rotation_x(0.7)) < 1e-12);
    }
}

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
#![forbid(unsafe_code)]

use crate::cell::Lookup;
use crate::interpolation::{align_hemisphere, exp_pure, log_unit};
use crate::paper::{PaperModel, PoseSource};
use crate::rotation::wrap_angle;
use glam::{DQuat, DVec3, Quat, Vec3};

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

/// The solution of the 2 × 2 system `jacobian · step = residual`, or `None`
/// when the determinant is NaN or at most `smallest` in size.
#[inline]
fn solve_2x2(jacobian: [[f64; 2]; 2], residual: [f64; 2], smallest: f64) -> Option<[f64; 2]> {
    let determinant = jacobian[0][0] * jacobian[1][1] - jacobian[0][1] * jacobian[1][0];
    if determinant.is_nan() || determinant.abs() <= smallest {
        return None;
    }
    let inverse = 1.0 / determinant;
    Some([
        (jacobian[1][1] * residual[0] - jacobian[0][1] * residual[1]) * inverse,
        (jacobian[0][0] * residual[1] - jacobian[1][0] * residual[0]) * inverse,
    ])
}

/// Bilinear interpolation of offset pairs at the corners of a grid cell
/// (`o_ab`: `a` along the first axis, `b` along the second) at weights (u, v):
/// the value, and its derivatives in u and in v.
#[inline]
fn bilinear([o00, o10, o01, o11]: [[f64; 2]; 4], u: f64, v: f64) -> ([f64; 2], [f64; 2], [f64; 2]) {
    let (mut value, mut d_u, mut d_v) = ([0.0; 2], [0.0; 2], [0.0; 2]);
    for k in 0..2 {
        value[k] = o00[k] * (1.0 - u) * (1.0 - v)
            + o10[k] * u * (1.0 - v)
            + o01[k] * (1.0 - u) * v
            + o11[k] * u * v;
        d_u[k] = (o10[k] - o00[k]) * (1.0 - v) + (o11[k] - o01[k]) * v;
        d_v[k] = (o01[k] - o00[k]) * (1.0 - u) + (o11[k] - o10[k]) * u;
    }
    (value, d_u, d_v)
}

/// Spherical linear interpolation of unit quaternions for the extension's
/// blends, without libm calls: the arc from [`PRECISE_ATAN`] (1.4e-9
/// rad) and sines from their Taylor series to degree 15 (6.1e-12 on [0, π/2]).
/// Agrees with [`crate::interpolation::slerp`] within 3e-9 rad.
fn blend_slerp(from: DQuat, to: DQuat, t: f64) -> DQuat {
    let arc = 2.0 * approximate_atan2((from - to).length(), (from + to).length(), &PRECISE_ATAN);
    if arc < 1e-6 {
        return (from * (1.0 - t) + to * t).normalize();
    }
    let sin_arc = taylor_sin(arc);
    let weight_from = taylor_sin((1.0 - t) * arc) / sin_arc;
    let weight_to = taylor_sin(t * arc) / sin_arc;
    (from * weight_from + to * weight_to).normalize()
}

/// `sin(x)` for x in [0, π], by the Taylor series to degree 15 about 0 after
/// folding x into [0, π/2] (error below 6.1e-12).
fn taylor_sin(x: f64) -> f64 {
    let x = if x > std::f64::consts::FRAC_PI_2 {
        std::f64::consts::PI - x
    } else {
        x
    };
    let square = x * x;
    // Horner over the terms x^(2k+1) / (2k+1)! for k = 7 down to 0.
    let mut sum = 1.0;
    for k in (1..=7).rev() {
        sum = 1.0 - sum * square / ((2 * k) * (2 * k + 1)) as f64;
    }
    x * sum
}

/// The humerus axis ([`HUMERUS_AXIS`], −y) turned by a quaternion that need
/// not be unit, `q·a·q* / |q|²`, in closed form; and `1/|q|²`.
#[inline]
fn turned_axis(q: Quat) -> (Vec3, f32) {
    let inverse_length_squared = q.length_squared().recip();
    let turned = Vec3::new(
        2.0 * (q.w * q.z - q.x * q.y),
        q.x * q.x + q.z * q.z - q.w * q.w - q.y * q.y,
        -2.0 * (q.y * q.z + q.w * q.x),
    );
    (turned * inverse_length_squared, inverse_length_squared)
}

/// The derivative of [`turned_axis`] when `q` moves by `dq`, given its value
/// `axis` and `1/|q|²` at `q`.
#[inline]
fn turned_axis_velocity(q: Quat, dq: Quat, axis: Vec3, inverse_length_squared: f32) -> Vec3 {
    let moved = Vec3::new(
        2.0 * (dq.w * q.z + q.w * dq.z - dq.x * q.y - q.x * dq.y),
        2.0 * (q.x * dq.x + q.z * dq.z - q.w * dq.w - q.y * dq.y),
        -2.0 * (dq.y * q.z + q.y * dq.z + dq.w * q.x + q.w * dq.x),
    );
    (moved - axis * (2.0 * q.dot(dq))) * inverse_length_squared
}

/// The unit tangents of the sphere at a unit direction along elevation and
/// along the plane of elevation, and the sine of the elevation, from the
/// components (cos e = −y, sin e = h, sin p = x/h, cos p = z/h). At the poles,
/// where the plane is undefined, the tangents are zero.
fn sphere_tangents(direction: DVec3) -> (DVec3, DVec3, f64) {
    let horizontal = (direction.x * direction.x + direction.z * direction.z).sqrt();
    if horizontal == 0.0 {
        return (DVec3::ZERO, DVec3::ZERO, 0.0);
    }
    let inverse = 1.0 / horizontal;
    let (sin_plane, cos_plane) = (direction.x * inverse, direction.z * inverse);
    (
        DVec3::new(
            -direction.y * sin_plane,
            horizontal,
            -direction.y * cos_plane,
        ),
        DVec3::new(cos_plane, 0.0, -sin_plane),
        horizontal,
    )
}

/// An odd polynomial of degree 19 for atan on [0, 1], within 1.4e-9 rad
/// (least squares on 600 Chebyshev points of [0, 1], fitted for this crate).
const PRECISE_ATAN: [f64; 10] = [
    0.999_999_977_636_841,
    -0.333_331_506_236_734_4,
    0.199_958_026_689_192_4,
    -0.142_416_033_641_211_86,
    0.108_520_500_338_550_72,
    -0.081_447_208_968_422_9,
    0.053_931_567_583_300_345,
    -0.027_463_749_397_890_983,
    0.009_044_044_924_887_779,
    -0.001_397_455_938_283_440_9,
];

/// Degree 11, within 1.8e-6 rad (400 points): enough for a first guess.
const SEED_ATAN: [f64; 6] = [
    0.999_979_834_0,
    -0.332_655_482_8,
    0.193_670_316_7,
    -0.116_651_117_6,
    0.052_823_489_1,
    -0.011_770_500_4,
];

/// [`direction_angles_deg`] without a libm call, with the atan polynomial
/// given ([`PRECISE_ATAN`]: within 1e-7 deg).
fn approximate_direction_angles_deg(direction: DVec3, atan: &[f64]) -> (f64, f64) {
    let horizontal = (direction.x * direction.x + direction.z * direction.z).sqrt();
    (
        approximate_atan2(horizontal, -direction.y, atan).to_degrees(),
        approximate_atan2(direction.x, direction.z, atan).to_degrees(),
    )
}

/// `atan2(y, x)` from an odd polynomial for atan on [0, 1] (coefficients of
/// x, x³, x⁵, …), extended to every quadrant by symmetry. 0 for (0, 0).
#[inline]
fn approximate_atan2(y: f64, x: f64, atan: &[f64]) -> f64 {
    let (ax, ay) = (x.abs(), y.abs());
    let (small, large) = if ay > ax { (ax, ay) } else { (ay, ax) };
    if large == 0.0 {
        return 0.0;
    }
    let ratio = small / large;
    let square = ratio * ratio;
    let mut angle = atan[atan.len() - 1];
    for &coefficient in atan[..atan.len() - 1].iter().rev() {
        angle = angle * square + coefficient;
    }
    angle *= ratio;
    if ay > ax {
        angle = std::f64::consts::FRAC_PI_2 - angle;
    }
    if x < 0.0 {
        angle = std::f64::consts::PI - angle;
    }
    if y < 0.0 {
        -angle
    } else {
        angle
    }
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

/// The data chain's angle offsets at a nominal point and their derivatives
/// per degree of nominal elevation and plane.
#[derive(Clone, Copy, Debug)]
struct OffsetsJet {
    offsets: [f64; 2],
    d_elevation: [f64; 2],
    d_plane: [f64; 2],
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
    /// The angle (degrees) between the direction and the extended chain's
    /// humerus at (elevation, plane), as measured by [`ArmModel::posture`].
    /// From [`ArmModel::solve`] it is the error of the last surface
    /// evaluation, which for a final Newton step inside the table is taken
    /// before that step: a bound, about the square root of the error left.
    pub residual_deg: f64,
}

/// The whole-sphere extension of a paper model and its inversion.
#[derive(Clone, Debug)]
pub struct ArmModel {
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
            nominal: NominalGrid::lines(elevations, planes),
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
        self.seeds.offsets.capacity() * std::mem::size_of::<FixedOffsets>()
            + self.nominal.heap_bytes()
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
        let [elevation_offset, plane_offset] = match self.plane_zone(plane_deg) {
            PlaneZone::Inside(plane) => self.measured_offsets(paper, clamped, plane),
            PlaneZone::Lowest => self.measured_offsets(paper, clamped, lowest),
            PlaneZone::Highest => self.measured_offsets(paper, clamped, highest),
            PlaneZone::Between(weight) => {
                let from = self.measured_offsets(paper, clamped, highest);
                let to = self.measured_offsets(paper, clamped, lowest);
                [
                    from[0] + (to[0] - from[0]) * weight,
                    from[1] + wrap_angle(to[1] - from[1], 180.0) * weight,
                ]
            }
        };
        // The rest and overhead poses have no elevation offset and keep the plane's.
        let elevation_weight = if elevation_deg < low {
            if low > 0.0 {
                (elevation_deg / low).max(0.0)
            } else {
                1.0
            }
        } else if elevation_deg > high && high < 180.0 {
            1.0 - ((elevation_deg - high) / (180.0 - high)).min(1.0)
        } else {
            1.0
        };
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
        let mut sample = match self.plane_zone(plane_deg) {
            PlaneZone::Inside(plane) => self.measured(paper, clamped, plane, twist, values),
            PlaneZone::Lowest => self.measured(paper, clamped, lowest, twist, values),
            PlaneZone::Highest => self.measured(paper, clamped, highest, twist, values),
            PlaneZone::Between(weight) => {
                self.measured(paper, clamped, highest, twist, values).blend(
                    &self.measured(paper, clamped, lowest, twist, values),
                    weight,
                )
            }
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

    /// Tabulates the inversion on a coarse grid of directions over the
    /// sphere (10 degrees, 2.8 KB) and the data chain's offsets on the inner
    /// grid (5 degrees, 2.9 KB on the shipped table), so that later solves
    /// start close to their answer. `paper` is the surface that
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
                offsets.push(FixedOffsets::new([
                    solution.elevation_deg - elevation,
                    wrap_angle(solution.plane_deg - plane, 180.0),
                ]));
            }
        }
        self.seeds = SeedGrid { offsets };
        let mut nominal = std::mem::take(&mut self.nominal);
        let mut offsets =
            Vec::with_capacity(nominal.planes.lines.len() * nominal.elevations.lines.len());
        for &plane in &nominal.planes.lines {
            for &elevation in &nominal.elevations.lines {
                let sample = self.measured(paper, elevation, plane, false, Values::F64);
                offsets.push([sample.elevation_offset as f32, sample.plane_offset as f32]);
            }
        }
        nominal.offsets = offsets;
        nominal.image = nominal.image_bounds();
        nominal.inverse = nominal.affine_inverse();
        self.nominal = nominal;
    }

    /// Inverts the extended data map for a unit direction of the right humerus.
    /// Inside the table: a first guess on the inner grid's model, then Newton
    /// steps with the surface's own derivatives. Elsewhere (or where those
    /// leave the table): a seed from the sphere's grid, Newton steps on the
    /// extended map with those derivatives carried through the extension;
    /// where they do not converge at once, quasi-Newton corrections from the
    /// grid's inverse Jacobian (Broyden updates), and full finite-difference
    /// Newton steps only where those do not converge within a few steps.
    pub fn solve(&self, paper: &impl PoseSource, direction: DVec3) -> ArmSolution {
        self.solve_with(paper, direction, true)
    }

    /// [`ArmModel::solve`] with `residual_deg` measured at the answer, by one
    /// more evaluation of the extended surface.
    pub fn posture(&self, paper: &impl PoseSource, direction: DVec3) -> ArmSolution {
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
    pub fn solve_girdle(&self, paper: &impl PoseSource, direction: DVec3) -> ArmSolution {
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
        // Unit tangents of the sphere at the target, along elevation and plane:
        // inside the table the residual is the direction gap projected on
        // them, which needs no angle of the chain (no atan2).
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
    /// their derivatives there (per degree), from the source's jet; `None`
    /// where it has none.
    fn measured_offsets_jet(
        &self,
        paper: &impl PoseSource,
        elevation_deg: f64,
        plane_deg: f64,
    ) -> Option<OffsetsJet> {
        let (jet, _) = paper.pose_jet(elevation_deg, plane_deg)?;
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
        let (by_elevation, by_plane) = (rate(moved(&jet.d_elevation)), rate(moved(&jet.d_plane)));
        Some(OffsetsJet {
            offsets: [
                angle_elevation - elevation_deg,
                wrap_angle(angle_plane - plane_deg, 180.0),
            ],
            d_elevation: [by_elevation[0] - 1.0, by_elevation[1]],
            d_plane: [by_plane[0], by_plane[1] - 1.0],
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
        let (offsets, d_elevation, d_plane) = match self.plane_zone(plane_deg) {
            PlaneZone::Inside(plane) => {
                let jet = self.measured_offsets_jet(paper, clamped, plane)?;
                (
                    jet.offsets,
                    jet.d_elevation.map(|d| d * follows),
                    jet.d_plane,
                )
            }
            PlaneZone::Lowest | PlaneZone::Highest => {
                let edge = if matches!(self.plane_zone(plane_deg), PlaneZone::Lowest) {
                    lowest
                } else {
                    highest
                };
                let jet = self.measured_offsets_jet(paper, clamped, edge)?;
                (jet.offsets, jet.d_elevation.map(|d| d * follows), [0.0; 2])
            }
            PlaneZone::Between(weight) => {
                let from = self.measured_offsets_jet(paper, clamped, highest)?;
                let to = self.measured_offsets_jet(paper, clamped, lowest)?;
                let gap = [
                    to.offsets[0] - from.offsets[0],
                    wrap_angle(to.offsets[1] - from.offsets[1], 180.0),
                ];
                // The smoothstep's slope in the plane.
                let s = ((self.wrap_plane(plane_deg) - highest - self.hold_deg) / self.blend_deg)
                    .clamp(0.0, 1.0);
                let slope = 6.0 * s * (1.0 - s) / self.blend_deg;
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
        let (weight, d_weight) = if elevation_deg < low && low > 0.0 {
            ((elevation_deg / low).max(0.0), 1.0 / low)
        } else if elevation_deg > high && high < 180.0 {
            (
                1.0 - ((elevation_deg - high) / (180.0 - high)).min(1.0),
                -1.0 / (180.0 - high),
            )
        } else {
            (1.0, 0.0)
        };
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
            let (jet, [elevation_cell, plane_cell]) = paper.pose_jet(elevation, plane)?;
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

/// Grid spacing (degrees) of the seeds over elevation 0..180 and plane −180..180.
const SEED_STEP_DEG: f64 = 10.0;
const SEED_ROWS: usize = 19;
const SEED_COLUMNS: usize = 37;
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

/// Largest spacing (degrees) of the nominal grid inside each table cell.
const NOMINAL_STEP_DEG: f64 = 5.0;
/// Newton steps on the nominal grid's bilinear model for a first guess, and
/// the step (degrees) that ends them. From the affine start a degree or two
/// away, one step lands within a few hundredths of a degree (the error goes
/// as the step squared), about as close as the model itself is to the data;
/// the Newton steps on the surface that follow do the rest.
const GUESS_STEPS: usize = 6;
const GUESS_TOLERANCE_DEG: f64 = 5.0;
/// How far (degrees) outside the table a final guess may lie to be put on its edge.
const GUESS_EDGE_DEG: f64 = 0.5;
/// How far (degrees) outside the table a guess may wander before it is given up.
const GUESS_MARGIN_DEG: f64 = 5.0;

/// One axis of the nominal grid: its lines, and for evenly spaced lines (the
/// shipped table's) the spacing's reciprocal, so that locating a value costs
/// a multiplication instead of a division or a scan.
#[derive(Clone, Debug, Default)]
struct GridAxis {
    lines: Vec<f64>,
    lookup: Option<Lookup>,
    /// First line, and the reciprocal of the spacing, when it is even.
    even: Option<(f64, f64)>,
}

impl GridAxis {
    /// The knots with every cell split into equal parts of at most [`NOMINAL_STEP_DEG`].
    fn new(knots: &[f64]) -> GridAxis {
        let mut lines = vec![knots[0]];
        for pair in knots.windows(2) {
            let parts = ((pair[1] - pair[0]) / NOMINAL_STEP_DEG).ceil().max(1.0) as usize;
            lines.extend(
                (1..=parts).map(|k| pair[0] + (pair[1] - pair[0]) * k as f64 / parts as f64),
            );
        }
        let step = lines[1] - lines[0];
        let even = lines
            .windows(2)
            .all(|w| ((w[1] - w[0]) - step).abs() <= 1e-9 * step)
            .then_some((lines[0], 1.0 / step))
            .filter(|_| lines.len() < i32::MAX as usize);
        GridAxis {
            lookup: Some(Lookup::new(&lines)),
            lines,
            even,
        }
    }

    /// The grid cell of a value (clamped to the axis), the weight in it, and
    /// the reciprocal of its width.
    #[inline(always)]
    fn locate(&self, value: f64) -> (usize, f64, f64) {
        let cells = self.lines.len() - 1;
        match (self.even, self.lookup) {
            (Some((first, inverse_step)), _) => {
                let x = ((value - first) * inverse_step).clamp(0.0, cells as f64);
                // Through i32, whose conversions are single instructions.
                let index = (x as i32).min(cells as i32 - 1);
                (index as usize, x - f64::from(index), inverse_step)
            }
            (None, Some(lookup)) => {
                let cell = lookup.locate(&self.lines, value);
                let width = self.lines[cell.index + 1] - self.lines[cell.index];
                (cell.index, cell.t, 1.0 / width)
            }
            (None, None) => (0, 0.0, 0.0),
        }
    }

    /// A value clamped to the axis's lines.
    fn clamp(&self, value: f64) -> f64 {
        value.clamp(self.lines[0], self.lines[self.lines.len() - 1])
    }

    /// Whether a value lies within `margin` of the axis's lines.
    fn covers(&self, value: f64, margin: f64) -> bool {
        (self.lines[0] - margin..=self.lines[self.lines.len() - 1] + margin).contains(&value)
    }
}

/// The data chain's humerus angles minus the nominal angles, `(e − θ, p − ψ)`,
/// on a grid of nominal points inside the table whose lines include every
/// knot (each cell split into parts of at most [`NOMINAL_STEP_DEG`]), so no
/// grid cell straddles a knot, where the data surface may bend. Solving
/// `x + offsets(x) = target` on its bilinear model costs no surface
/// evaluation and lands within about 1e-3 rad of the answer.
#[derive(Clone, Debug, Default)]
struct NominalGrid {
    elevations: GridAxis,
    planes: GridAxis,
    /// `offsets[plane_line * elevation lines + elevation_line]`, degrees (f32:
    /// this grid is read on every solve inside the table, where converting
    /// fixed point costs more than the memory it saves).
    offsets: Vec<[f32; 2]>,
    /// The chain angles' range over the grid, `[[elevation low, high], [plane
    /// low, high]]` (degrees), widened by [`GUESS_MARGIN_DEG`]: targets
    /// outside it cannot be inside the table.
    image: [[f64; 2]; 2],
    /// The affine map from chain angles to nominal angles that fits the grid
    /// best (least squares): `nominal ≈ inverse[k][0] * e + inverse[k][1] * p
    /// + inverse[k][2]`, where the guess starts, a degree or two from it.
    inverse: [[f64; 3]; 2],
}

impl NominalGrid {
    /// The least-squares affine map from the nodes' chain angles to their
    /// nominal angles (normal equations, 3 × 3).
    fn affine_inverse(&self) -> [[f64; 3]; 2] {
        let rows = self.elevations.lines.len();
        let mut normal = [[0.0f64; 3]; 3];
        let mut right = [[0.0f64; 3]; 2];
        for (index, offsets) in self.offsets.iter().enumerate() {
            let nominal = [
                self.elevations.lines[index % rows],
                self.planes.lines[index / rows],
            ];
            let chain = [
                nominal[0] + f64::from(offsets[0]),
                nominal[1] + f64::from(offsets[1]),
                1.0,
            ];
            for a in 0..3 {
                for b in 0..3 {
                    normal[a][b] += chain[a] * chain[b];
                }
                for k in 0..2 {
                    right[k][a] += chain[a] * nominal[k];
                }
            }
        }
        // Cramer's rule on the symmetric 3 × 3 system, for each output.
        let determinant = |m: &[[f64; 3]; 3]| {
            m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
                - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
                + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
        };
        let whole = determinant(&normal);
        if whole.abs() < 1e-12 || !whole.is_finite() {
            // No fit (a degenerate grid): start at the target itself.
            return [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]];
        }
        right.map(|b| {
            [0, 1, 2].map(|column| {
                let mut m = normal;
                for (row, value) in b.iter().enumerate() {
                    m[row][column] = *value;
                }
                determinant(&m) / whole
            })
        })
    }

    /// The range of the chain angles over the grid's nodes, widened by the margin.
    fn image_bounds(&self) -> [[f64; 2]; 2] {
        let mut image = [[f64::INFINITY, f64::NEG_INFINITY]; 2];
        let rows = self.elevations.lines.len();
        for (index, offsets) in self.offsets.iter().enumerate() {
            let nominal = [
                self.elevations.lines[index % rows],
                self.planes.lines[index / rows],
            ];
            for k in 0..2 {
                let angle = nominal[k] + f64::from(offsets[k]);
                image[k] = [image[k][0].min(angle), image[k][1].max(angle)];
            }
        }
        image.map(|[low, high]| [low - GUESS_MARGIN_DEG, high + GUESS_MARGIN_DEG])
    }

    /// The grid lines for a table's knots (no offsets yet).
    fn lines(elevations: &[f64], planes: &[f64]) -> NominalGrid {
        NominalGrid {
            elevations: GridAxis::new(elevations),
            planes: GridAxis::new(planes),
            offsets: Vec::new(),
            image: [[0.0; 2]; 2],
            inverse: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
        }
    }

    fn heap_bytes(&self) -> usize {
        (self.elevations.lines.capacity() + self.planes.lines.capacity()) * 8
            + self.offsets.capacity() * std::mem::size_of::<[f32; 2]>()
    }

    /// The nominal point whose bilinear offsets reach the target angles
    /// (degrees), by Newton's method on the model; `None` when the grid is
    /// empty or the point is not inside the table.
    fn first_guess(&self, target_elevation: f64, target_plane: f64) -> Option<(f64, f64)> {
        let within = |value: f64, [low, high]: [f64; 2]| (low..=high).contains(&value);
        if self.offsets.is_empty()
            || !(within(target_elevation, self.image[0]) && within(target_plane, self.image[1]))
        {
            return None;
        }
        let rows = self.elevations.lines.len();
        let start = |k: usize| {
            let [a, b, c] = self.inverse[k];
            a * target_elevation + b * target_plane + c
        };
        let (mut elevation, mut plane) = (start(0), start(1));
        for _ in 0..GUESS_STEPS {
            let (row, u, inverse_width_e) = self.elevations.locate(elevation);
            let (line, v, inverse_width_p) = self.planes.locate(plane);
            let at = |row: usize, line: usize| self.offsets[line * rows + row].map(f64::from);
            let corners = [
                at(row, line),
                at(row + 1, line),
                at(row, line + 1),
                at(row + 1, line + 1),
            ];
            let (offset, d_u, d_v) = bilinear(corners, u, v);
            let residual = [
                elevation + offset[0] - target_elevation,
                plane + offset[1] - target_plane,
            ];
            let jacobian = [
                [1.0 + d_u[0] * inverse_width_e, d_v[0] * inverse_width_p],
                [d_u[1] * inverse_width_e, 1.0 + d_v[1] * inverse_width_p],
            ];
            let step = solve_2x2(jacobian, residual, 1e-6)?;
            elevation -= step[0];
            plane -= step[1];
            if step[0].abs() + step[1].abs() < GUESS_TOLERANCE_DEG {
                break;
            }
            // Far outside the table, the answer is not in it: stop early.
            if !(self.elevations.covers(elevation, GUESS_MARGIN_DEG)
                && self.planes.covers(plane, GUESS_MARGIN_DEG))
            {
                return None;
            }
        }
        // A guess just outside is put on the table's edge: answers on the edge
        // (the data's own edge nodes) are common, and the model is coarse.
        (self.elevations.covers(elevation, GUESS_EDGE_DEG)
            && self.planes.covers(plane, GUESS_EDGE_DEG))
        .then(|| (self.elevations.clamp(elevation), self.planes.clamp(plane)))
    }
}

/// A pair of angle offsets for the arm grids, in thousandths of a degree:
/// within ±32.767° (larger offsets saturate: the guess is then poorer and
/// the iterations after it take longer, nothing else), to 0.0005°, which is
/// far finer than the grids interpolate. Half the size of two f32.
#[derive(Clone, Copy, Debug, Default)]
struct FixedOffsets([i16; 2]);

impl FixedOffsets {
    const UNIT_DEG: f64 = 1e-3;

    fn new(degrees: [f64; 2]) -> FixedOffsets {
        // `as` saturates, and NaN becomes 0.
        FixedOffsets(degrees.map(|d| (d / Self::UNIT_DEG).round() as i16))
    }

    #[inline]
    fn degrees(self) -> [f64; 2] {
        self.0.map(|units| f64::from(units) * Self::UNIT_DEG)
    }
}

/// The inversion's offsets `(θ − e, ψ − p)` at grid directions (e, p).
#[derive(Clone, Debug, Default)]
struct SeedGrid {
    offsets: Vec<FixedOffsets>,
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
        let at = |r: usize, c: usize| self.offsets[r * SEED_COLUMNS + c].degrees();
        let corners = [
            at(row, column),
            at(row + 1, column),
            at(row, column + 1),
            at(row + 1, column + 1),
        ];
        let (offset, d_u, d_v) = bilinear(corners, u, v);
        let (d_elevation, d_plane) = (
            d_u.map(|d| d / SEED_STEP_DEG),
            d_v.map(|d| d / SEED_STEP_DEG),
        );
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
    fn fixed_offsets_round_to_a_thousandth_and_saturate() {
        let back = FixedOffsets::new([1.23456, -17.0004]).degrees();
        assert!((back[0] - 1.235).abs() < 1e-12 && (back[1] + 17.0).abs() < 1e-12);
        assert_eq!(
            FixedOffsets::new([100.0, f64::NAN]).degrees(),
            [32.767, 0.0]
        );
    }

    #[test]
    fn blend_slerp_agrees_with_slerp() {
        assert!((0..=1000)
            .map(|k| k as f64 * std::f64::consts::PI / 1000.0)
            .all(|x| (taylor_sin(x) - x.sin()).abs() < 6.1e-12));
        let mut worst: f64 = 0.0;
        for k in 0..500 {
            let a = DQuat::from_euler(glam::EulerRot::YXZ, 0.1 * k as f64, 0.3, -0.2);
            let b = DQuat::from_euler(glam::EulerRot::YXZ, -0.7, 0.013 * k as f64, 1.1);
            let b = align_hemisphere(a, b);
            for t in [0.0, 0.1, 0.5, 0.77, 1.0] {
                let fast = blend_slerp(a, b, t);
                worst = worst.max(angle_between(fast, crate::interpolation::slerp(a, b, t)));
            }
        }
        assert!(worst < 3e-9, "{worst}");
    }

    #[test]
    fn the_turned_axis_and_its_velocity_in_closed_form() {
        let q = Quat::from_xyzw(0.3, -0.5, 0.2, 0.8) * 1.7;
        let dq = Quat::from_xyzw(-0.1, 0.4, 0.25, -0.3);
        let (axis, inverse) = turned_axis(q);
        let expected = q.normalize() * HUMERUS_AXIS.as_vec3();
        assert!((axis - expected).length() < 1e-6);
        assert!((inverse - 1.0 / q.length_squared()).abs() < 1e-6);
        let h = 1e-3;
        let numeric = (turned_axis(q + dq * h).0 - turned_axis(q - dq * h).0) / (2.0 * h);
        let velocity = turned_axis_velocity(q, dq, axis, inverse);
        assert!((velocity - numeric).length() < 1e-4, "{velocity} {numeric}");
    }

    #[test]
    fn approximate_atan2_is_within_its_bounds() {
        for (atan, bound, floor) in [
            (&PRECISE_ATAN[..], 1.4e-9, 1e-10),
            (&SEED_ATAN[..], 1.9e-6, 1e-7),
        ] {
            let mut worst: f64 = 0.0;
            for k in 0..100_000 {
                let angle =
                    -std::f64::consts::PI + k as f64 * 2.0 * std::f64::consts::PI / 99_999.0;
                for radius in [1e-3, 1.0, 7.5] {
                    let (y, x) = (radius * angle.sin(), radius * angle.cos());
                    worst = worst.max((approximate_atan2(y, x, atan) - y.atan2(x)).abs());
                }
            }
            assert!(worst < bound, "{worst}");
            assert!(worst > floor, "the bound is tight: {worst}");
            assert_eq!(approximate_atan2(0.0, 0.0, atan), 0.0);
            assert_eq!(approximate_atan2(0.0, 2.0, atan), 0.0);
        }
    }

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

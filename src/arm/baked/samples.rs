//! A piece's samples: the patch's own formula at nominal angles on and
//! around the piece, and the piece they define before any fit (stage 1's
//! input map and reach).

use super::super::extension::{CellSource, Extension, Patch};
use super::least_squares::lobatto;
use super::piece::{NominalRectangle, Piece, MEMBERSHIP_MARGIN_DEG, REACH_SLACK_DEG};
use super::{OUTPUTS, SAMPLED};
use crate::arm::{gh_line, line_aim};
use crate::interpolation::align_hemisphere;
use crate::rotation::wrap_angle;
use glam::DQuat;

/// One sample of a piece: where the chain points (e, p) and the outputs.
pub(super) struct Point {
    pub(super) e: f64,
    pub(super) p: f64,
    pub(super) outputs: [f64; SAMPLED],
}

/// Samples of a piece of a patch from the patch's own formula (also beyond
/// its bounds), each rotation in the hemisphere of the piece's middle.
pub(super) struct Sampler<'a, S> {
    extension: &'a Extension,
    source: &'a S,
    patch: Patch,
    /// The sample at the piece's middle, as the formula gives it.
    pub(super) middle: Point,
}

impl<'a, S: CellSource> Sampler<'a, S> {
    /// A sampler of `patch`, for its piece over `elevation_deg` × `plane_deg`.
    pub(super) fn new(
        extension: &'a Extension,
        source: &'a S,
        patch: Patch,
        [e0, e1]: [f64; 2],
        [p0, p1]: [f64; 2],
    ) -> Self {
        let middle = sample(
            extension,
            source,
            &patch,
            (e0 + e1) / 2.0,
            (p0 + p1) / 2.0,
            None,
        );
        Sampler {
            extension,
            source,
            patch,
            middle,
        }
    }

    /// The sample at nominal (θ, ψ).
    fn at(&self, theta: f64, psi: f64) -> Point {
        let reference = Some(&self.middle.outputs);
        sample(
            self.extension,
            self.source,
            &self.patch,
            theta,
            psi,
            reference,
        )
    }

    /// Samples on the Chebyshev–Lobatto grid of [`FIT_SAMPLES`] points over
    /// `elevation_deg` × `plane_deg`, elevation by elevation.
    pub(super) fn grid(&self, [e0, e1]: [f64; 2], [p0, p1]: [f64; 2]) -> Vec<Point> {
        let elevations = lobatto(e0, e1, FIT_SAMPLES[0]);
        let planes = lobatto(p0, p1, FIT_SAMPLES[1]);
        elevations
            .iter()
            .flat_map(|&theta| planes.iter().map(move |&psi| (theta, psi)))
            .map(|(theta, psi)| self.at(theta, psi))
            .collect()
    }

    /// Check points: between the nodes of a Lobatto grid over
    /// `elevation_deg` × `plane_deg` one node finer than [`Sampler::grid`]'s,
    /// so that they fall between its samples.
    pub(super) fn between(&self, [e0, e1]: [f64; 2], [p0, p1]: [f64; 2]) -> Vec<Point> {
        let elevations = lobatto(e0, e1, FIT_SAMPLES[0] + 1);
        let planes = lobatto(p0, p1, FIT_SAMPLES[1] + 1);
        let mut checks = Vec::new();
        for window_e in elevations.windows(2) {
            for window_p in planes.windows(2) {
                let theta = (window_e[0] + window_e[1]) / 2.0;
                let psi = (window_p[0] + window_p[1]) / 2.0;
                checks.push(self.at(theta, psi));
            }
        }
        checks
    }
}

/// Samples per direction of a piece's grid ([`Sampler::grid`]).
pub(super) const FIT_SAMPLES: [usize; 2] = [10, 12];

/// The patch's outputs at nominal (θ, ψ): the angles, SC and AC (in
/// `reference`'s hemispheres if given), the tangent of half the twist (the
/// same for either sign of its rotation), and the aim of the clavicle line
/// (w positive; NaN where the line has none, which no fit can then meet);
/// and where the chain points.
fn sample(
    extension: &Extension,
    source: &impl CellSource,
    patch: &Patch,
    theta: f64,
    psi: f64,
    reference: Option<&[f64; SAMPLED]>,
) -> Point {
    let sample = extension.sample(source, patch, theta, psi);
    let mut girdle = sample.girdle;
    if let Some(r) = reference {
        for (k, q) in girdle.iter_mut().enumerate() {
            let base = DQuat::from_xyzw(r[2 + 4 * k], r[3 + 4 * k], r[4 + 4 * k], r[5 + 4 * k]);
            *q = align_hemisphere(base, *q);
        }
    }
    let aim = line_aim(gh_line(girdle[0], girdle[1])).map_or([f64::NAN; 4], |q| q.to_array());
    let mut outputs = [0.0; SAMPLED];
    outputs[0] = theta;
    outputs[1] = psi;
    for (k, q) in girdle.iter().enumerate() {
        outputs[2 + 4 * k..6 + 4 * k].copy_from_slice(&q.to_array());
    }
    outputs[10] = (sample.twist / 2.0).tan();
    outputs[OUTPUTS..].copy_from_slice(&aim);
    Point {
        e: theta + sample.elevation_offset,
        p: psi + sample.plane_offset,
        outputs,
    }
}

/// The piece of `patch` over `elevation_deg` × `plane_deg` before its fit:
/// its outputs' base at the middle, stage 1's input map fitted on the
/// samples, and its reach over the samples and the check points.
pub(super) fn unfitted_piece(
    patch: Patch,
    elevation_deg: [f64; 2],
    plane_deg: [f64; 2],
    middle: &Point,
    samples: &[Point],
    checks: &[Point],
) -> Piece {
    let [e0, e1] = elevation_deg;
    let [p0, p1] = plane_deg;
    let centre = [middle.e as f32, wrap_angle(middle.p, 180.0) as f32];
    let mut reach = [f32::MAX, f32::MIN, f32::MAX, f32::MIN];
    for s in samples.iter().chain(checks) {
        let local = wrap_angle(s.p - f64::from(centre[1]), 180.0) as f32;
        reach = [
            reach[0].min(s.e as f32),
            reach[1].max(s.e as f32),
            reach[2].min(local),
            reach[3].max(local),
        ];
    }
    let nominal = NominalRectangle::new(elevation_deg, plane_deg, MEMBERSHIP_MARGIN_DEG);
    let nominal_scale = [
        (2.0 / (e1 - e0).max(1e-9)) as f32,
        (2.0 / (p1 - p0).max(1e-9)) as f32,
    ];
    Piece {
        patch,
        nominal,
        centre,
        matrix: input_map(centre, elevation_deg, plane_deg, samples),
        reach: [
            reach[0] - REACH_SLACK_DEG,
            reach[1] + REACH_SLACK_DEG,
            reach[2] - REACH_SLACK_DEG,
            reach[3] + REACH_SLACK_DEG,
        ],
        nominal_scale,
        half_size: [((e1 - e0) / 2.0) as f32, ((p1 - p0) / 2.0) as f32],
        input_extent: [
            nominal.half_extent[0] * nominal_scale[0],
            nominal.half_extent[1] * nominal_scale[1],
        ],
        base: std::array::from_fn(|k| middle.outputs[k] as f32),
        fit: None,
        in_table: patch.inside_table(),
        // Set when the piece joins the map, which knows the table.
        table_turn: None,
    }
}

/// Stage 1's input map: the linear map from the direction's angles around
/// `centre` to the nominal rectangle's [−1, 1]², by least squares over the
/// samples (an offset fitted with it, and dropped); a plain scaling where
/// that is singular.
fn input_map(
    centre: [f32; 2],
    [e0, e1]: [f64; 2],
    [p0, p1]: [f64; 2],
    samples: &[Point],
) -> [[f32; 2]; 2] {
    let mut normal = [[0.0f64; 3]; 3];
    let mut right = [[0.0f64; 2]; 3];
    for s in samples {
        let x = [
            s.e - f64::from(centre[0]),
            wrap_angle(s.p - f64::from(centre[1]), 180.0),
            1.0,
        ];
        let target = [
            2.0 * (s.outputs[0] - (e0 + e1) / 2.0) / (e1 - e0).max(1e-9),
            2.0 * (s.outputs[1] - (p0 + p1) / 2.0) / (p1 - p0).max(1e-9),
        ];
        for a in 0..3 {
            for b in 0..3 {
                normal[a][b] += x[a] * x[b];
            }
            for t in 0..2 {
                right[a][t] += x[a] * target[t];
            }
        }
    }
    solve_3x3(normal, right)
        .map(|m| {
            [
                [m[0][0] as f32, m[1][0] as f32],
                [m[0][1] as f32, m[1][1] as f32],
            ]
        })
        .unwrap_or([
            [2.0 / (e1 - e0).max(1e-9) as f32, 0.0],
            [0.0, 2.0 / (p1 - p0).max(1e-9) as f32],
        ])
}

/// The solution `X` (3 × 2) of `A X = B` for a symmetric 3 × 3 `A`, or
/// `None` when it is singular: the rows of `X` are the coefficients of
/// (de, dp, 1) for each of the two targets.
fn solve_3x3(a: [[f64; 3]; 3], b: [[f64; 2]; 3]) -> Option<[[f64; 2]; 3]> {
    let det = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1])
        - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0])
        + a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
    if !det.is_finite() || det.abs() < 1e-300 {
        return None;
    }
    let mut x = [[0.0; 2]; 3];
    for t in 0..2 {
        for k in 0..3 {
            let mut m = a;
            for r in 0..3 {
                m[r][k] = b[r][t];
            }
            let dk = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
                - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
                + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
            x[k][t] = dk / det;
        }
    }
    Some(x)
}

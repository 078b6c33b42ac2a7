// SPDX-License-Identifier: MIT OR Apache-2.0
//! The fast path of paper mode: per-cell polynomials.
//!
//! Inside one cell of the table (one elevation interval by one plane
//! interval) every joint's quaternion is a smooth function of the two cell
//! weights. When the solver is built, each cell's four quaternion components
//! of each joint are interpolated by a tensor-product polynomial through
//! Chebyshev–Lobatto samples of the exact (f64) method, in the variables
//! `u = 2t − 1`. Evaluation is then a fixed number of multiply-adds and three
//! normalisations, with no transcendental function, branch-free per cell and
//! friendly to SIMD.
//!
//! Every cell's fit is checked against the exact method on a grid of points
//! that were not fitted; a cell whose error exceeds [`FIT_TOLERANCE_RAD`] is
//! marked, and the solver evaluates it exactly instead. Samples include the
//! cell's corners, so the knots are reproduced to f32 precision.

use crate::cell::Cell;
use crate::interpolation::align_hemisphere;
use crate::paper::PaperModel;
use crate::parallel::{build_threads, map_indices};
use crate::rotation::angle_between;
use glam::{DQuat, DVec4, Quat, Vec4};
use std::sync::Arc;

/// Samples (polynomial degree + 1) along elevation and across planes per cell.
pub(crate) const ELEVATION_SAMPLES: usize = 4;
pub(crate) const PLANE_SAMPLES: usize = 6;
const TERMS: usize = ELEVATION_SAMPLES * PLANE_SAMPLES;
/// Joints per term: SC, AC, GH, each a quaternion (x, y, z, w).
const JOINTS: usize = 3;
const COMPONENTS: usize = 4 * JOINTS;
/// A cell whose fit is worse than this (radians, any joint) is evaluated exactly.
pub(crate) const FIT_TOLERANCE_RAD: f64 = 2e-6;
/// Check points per direction and cell (interior points between the samples).
const CHECKS: usize = 6;

/// The polynomial of one cell: `coefficients[i * PLANE_SAMPLES + j][joint]`
/// multiplies `u_e^i * u_p^j` in that joint's quaternion (x, y, z, w).
#[derive(Clone, Debug)]
struct CellFit {
    coefficients: [[Vec4; JOINTS]; TERMS],
    /// False when the fit missed the tolerance: the cell is evaluated exactly.
    accurate: bool,
}

/// The fitted polynomials of every cell of a paper model.
#[derive(Clone, Debug)]
pub(crate) struct CellPolynomials {
    elevation_cells: usize,
    /// `cells[plane_cell * elevation_cells + elevation_cell]`.
    cells: Vec<CellFit>,
    /// The largest fit error found by the checks over all cells (radians).
    worst_error_rad: f64,
}

/// Chebyshev–Lobatto points in [−1, 1], ascending.
fn lobatto(count: usize) -> Vec<f64> {
    (0..count)
        .map(|k| -(std::f64::consts::PI * k as f64 / (count - 1) as f64).cos())
        .collect()
}

/// The inverse of the Vandermonde matrix of `points`: row i gives the
/// coefficient of u^i as a combination of the values at the points.
fn inverse_vandermonde(points: &[f64]) -> Vec<Vec<f64>> {
    let n = points.len();
    // Gauss–Jordan on [V | I] with V[k][i] = points[k]^i.
    let mut a: Vec<Vec<f64>> = points
        .iter()
        .enumerate()
        .map(|(k, &u)| {
            let mut row: Vec<f64> = (0..n).map(|i| u.powi(i as i32)).collect();
            row.extend((0..n).map(|j| if j == k { 1.0 } else { 0.0 }));
            row
        })
        .collect();
    for column in 0..n {
        let pivot = (column..n)
            .max_by(|&x, &y| a[x][column].abs().total_cmp(&a[y][column].abs()))
            .unwrap_or(column);
        a.swap(column, pivot);
        let divisor = a[column][column];
        for value in a[column].iter_mut() {
            *value /= divisor;
        }
        for row in 0..n {
            if row != column {
                let factor = a[row][column];
                if factor != 0.0 {
                    let pivot_row = a[column].clone();
                    for (value, p) in a[row].iter_mut().zip(pivot_row) {
                        *value -= factor * p;
                    }
                }
            }
        }
    }
    // a = [I | V⁻¹]; V⁻¹ maps values to coefficients.
    a.into_iter().map(|row| row[n..].to_vec()).collect()
}

/// Powers 1, u, u², … of `u = 2t − 1`.
fn powers<const N: usize>(t: f64) -> [f64; N] {
    let u = 2.0 * t - 1.0;
    let mut result = [1.0; N];
    for i in 1..N {
        result[i] = result[i - 1] * u;
    }
    result
}

/// Powers of `u = 2t − 1` in f32, and their derivatives in `t` divided by `width`.
#[inline]
fn powers_f32<const N: usize>(t: f32, width: f32) -> ([f32; N], [f32; N]) {
    let u = 2.0 * t - 1.0;
    let scale = 2.0 / width;
    let (mut power, mut derivative) = ([1.0f32; N], [0.0f32; N]);
    for i in 1..N {
        power[i] = power[i - 1] * u;
        derivative[i] = i as f32 * scale * power[i - 1];
    }
    (power, derivative)
}

impl CellFit {
    /// The three joints at weights (t_e, t_p), in f64.
    #[inline]
    fn evaluate_f64(&self, t_elevation: f64, t_plane: f64) -> [DQuat; 3] {
        self.evaluate_raw_f64(t_elevation, t_plane)
            .map(DQuat::normalize)
    }

    /// The polynomials' values at weights (t_e, t_p), in f64, not normalised.
    #[inline]
    fn evaluate_raw_f64(&self, t_elevation: f64, t_plane: f64) -> [DQuat; 3] {
        let pe = powers::<ELEVATION_SAMPLES>(t_elevation);
        let pp = powers::<PLANE_SAMPLES>(t_plane);
        let mut sum = [DVec4::ZERO; JOINTS];
        for (i, &we) in pe.iter().enumerate() {
            for (j, &wp) in pp.iter().enumerate() {
                let weight = we * wp;
                let terms = &self.coefficients[i * PLANE_SAMPLES + j];
                for joint in 0..JOINTS {
                    sum[joint] += terms[joint].as_dvec4() * weight;
                }
            }
        }
        sum.map(DQuat::from_vec4)
    }

    /// Row `i` of the tensor sum, `Σ_j weights[j] · C_ij`, for every `i`:
    /// one joint at a time, four independent accumulations of six terms
    /// each, which stay in registers.
    #[inline(always)]
    fn rows(&self, weights: &[f32; PLANE_SAMPLES]) -> [[Vec4; JOINTS]; ELEVATION_SAMPLES] {
        let mut rows = [[Vec4::ZERO; JOINTS]; ELEVATION_SAMPLES];
        for joint in 0..JOINTS {
            for (row, terms) in rows
                .iter_mut()
                .zip(self.coefficients.chunks_exact(PLANE_SAMPLES))
            {
                let mut sum = Vec4::ZERO;
                for (term, &weight) in terms.iter().zip(weights) {
                    sum += term[joint] * weight;
                }
                row[joint] = sum;
            }
        }
        rows
    }

    /// `Σ_i weights[i] · rows[i]`.
    #[inline(always)]
    fn combine(
        rows: &[[Vec4; JOINTS]; ELEVATION_SAMPLES],
        weights: &[f32; ELEVATION_SAMPLES],
    ) -> [Quat; JOINTS] {
        let mut sum = [Vec4::ZERO; JOINTS];
        for (row, &weight) in rows.iter().zip(weights) {
            for joint in 0..JOINTS {
                sum[joint] += row[joint] * weight;
            }
        }
        sum.map(Quat::from_vec4)
    }

    /// The three joints at weights (t_e, t_p), in f32 arithmetic.
    #[inline(always)]
    fn evaluate_f32(&self, t_elevation: f32, t_plane: f32) -> [Quat; 3] {
        self.value_f32(t_elevation, t_plane).map(Quat::normalize)
    }

    /// The polynomials' values at weights (t_e, t_p), in f32, not normalised.
    #[inline(always)]
    fn value_f32(&self, t_elevation: f32, t_plane: f32) -> [Quat; 3] {
        let (pe, _) = powers_f32::<ELEVATION_SAMPLES>(t_elevation, 1.0);
        let (pp, _) = powers_f32::<PLANE_SAMPLES>(t_plane, 1.0);
        Self::combine(&self.rows(&pp), &pe)
    }
}

impl CellPolynomials {
    /// Fits every cell of `paper` and checks each fit against the exact method.
    /// `paper` is shared with the build's helper threads.
    pub(crate) fn new(paper: &Arc<PaperModel>) -> CellPolynomials {
        let elevations = paper.table().elevations_deg();
        let planes = paper.table().planes_deg();
        let elevation_nodes = lobatto(ELEVATION_SAMPLES);
        let plane_nodes = lobatto(PLANE_SAMPLES);
        let to_elevation = inverse_vandermonde(&elevation_nodes);
        let to_plane = inverse_vandermonde(&plane_nodes);
        let elevation_cells = elevations.len() - 1;
        let cell_count = elevation_cells * (planes.len() - 1);
        // Cells plane by plane, each on its own (on up to build_threads()).
        let paper = Arc::clone(paper);
        let fitted = map_indices(cell_count, build_threads(), move |index| {
            let (plane_cell, elevation_cell) = (index / elevation_cells, index % elevation_cells);
            {
                let at = |t_e: f64, t_p: f64| {
                    paper.pose_in_cells(
                        Cell {
                            index: elevation_cell,
                            t: t_e,
                        },
                        Cell {
                            index: plane_cell,
                            t: t_p,
                        },
                    )
                };
                // One hemisphere per joint over the cell, that of its first corner.
                let reference = at(0.0, 0.0);
                let mut values = vec![[0.0f64; COMPONENTS]; TERMS];
                for (k, &ue) in elevation_nodes.iter().enumerate() {
                    for (l, &up) in plane_nodes.iter().enumerate() {
                        let pose = at((ue + 1.0) / 2.0, (up + 1.0) / 2.0);
                        for joint in 0..3 {
                            let q = align_hemisphere(reference[joint], pose[joint]);
                            values[k * PLANE_SAMPLES + l][joint * 4..joint * 4 + 4]
                                .copy_from_slice(&q.to_array());
                        }
                    }
                }
                // coefficients = A_e · values · A_pᵀ, per component.
                let mut coefficients = [[Vec4::ZERO; JOINTS]; TERMS];
                for i in 0..ELEVATION_SAMPLES {
                    for j in 0..PLANE_SAMPLES {
                        for c in 0..COMPONENTS {
                            let mut sum = 0.0;
                            for k in 0..ELEVATION_SAMPLES {
                                for l in 0..PLANE_SAMPLES {
                                    sum += to_elevation[i][k]
                                        * values[k * PLANE_SAMPLES + l][c]
                                        * to_plane[j][l];
                                }
                            }
                            coefficients[i * PLANE_SAMPLES + j][c / 4][c % 4] = sum as f32;
                        }
                    }
                }
                let mut fit = CellFit {
                    coefficients,
                    accurate: true,
                };
                let mut cell_error: f64 = 0.0;
                for a in 0..=CHECKS {
                    for b in 0..=CHECKS {
                        let (t_e, t_p) = (a as f64 / CHECKS as f64, b as f64 / CHECKS as f64);
                        let exact = at(t_e, t_p);
                        let fitted = fit.evaluate_f32(t_e as f32, t_p as f32);
                        for joint in 0..3 {
                            cell_error = cell_error
                                .max(angle_between(exact[joint], fitted[joint].as_dquat()));
                        }
                    }
                }
                fit.accurate = cell_error <= FIT_TOLERANCE_RAD;
                (fit, cell_error)
            }
        });
        // Unzipped into new vectors of exactly the cells' count (collecting
        // in place would keep the larger allocation of the pairs).
        let (cells, errors): (Vec<CellFit>, Vec<f64>) = fitted.into_iter().unzip();
        CellPolynomials {
            elevation_cells,
            worst_error_rad: errors.into_iter().fold(0.0, f64::max),
            cells,
        }
    }

    fn cell(&self, elevation: Cell, plane: Cell) -> &CellFit {
        &self.cells[plane.index * self.elevation_cells + elevation.index]
    }

    /// The pose at located cells in f32, or `None` when the cell must be evaluated exactly.
    #[inline]
    pub(crate) fn evaluate(&self, elevation: Cell, plane: Cell) -> Option<[Quat; 3]> {
        let fit = self.cell(elevation, plane);
        fit.accurate
            .then(|| fit.evaluate_f32(elevation.t as f32, plane.t as f32))
    }

    /// The pose at located cells with f64 accumulation, or `None` as above.
    pub(crate) fn evaluate_f64(&self, elevation: Cell, plane: Cell) -> Option<[DQuat; 3]> {
        let fit = self.cell(elevation, plane);
        fit.accurate.then(|| fit.evaluate_f64(elevation.t, plane.t))
    }

    pub(crate) fn worst_error_rad(&self) -> f64 {
        self.worst_error_rad
    }

    /// How many cells are evaluated exactly because their fit missed the tolerance.
    pub(crate) fn cell_count(&self) -> usize {
        self.cells.len()
    }

    /// The number of cells that are evaluated exactly (their fit missed the tolerance).
    pub(crate) fn exact_cells(&self) -> usize {
        self.cells.iter().filter(|cell| !cell.accurate).count()
    }

    /// Heap bytes held.
    pub(crate) fn heap_bytes(&self) -> usize {
        self.cells.capacity() * std::mem::size_of::<CellFit>()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The cells are held in a vector of exactly their count (the heap the
    /// solver reports is what it holds).
    #[test]
    fn cells_take_no_more_memory_than_they_fill() {
        let table = crate::table::MotionTable::parse(&crate::synthetic_table::table(16, 16, false));
        let paper = Arc::new(PaperModel::new(
            table.unwrap(),
            crate::interpolation::Interpolation::SeedSquad,
        ));
        let fitted = CellPolynomials::new(&paper);
        assert_eq!(fitted.cells.len(), 15 * 15);
        assert_eq!(fitted.cells.capacity(), fitted.cells.len());
    }

    #[test]
    fn vandermonde_inverse_recovers_a_polynomial() {
        let points = lobatto(6);
        let inverse = inverse_vandermonde(&points);
        let polynomial = [0.5, -1.0, 0.25, 2.0, -0.75, 0.1];
        let values: Vec<f64> = points
            .iter()
            .map(|&u| (0..6).map(|i| polynomial[i] * u.powi(i as i32)).sum())
            .collect();
        for (i, row) in inverse.iter().enumerate() {
            let coefficient: f64 = row.iter().zip(&values).map(|(a, v)| a * v).sum();
            assert!((coefficient - polynomial[i]).abs() < 1e-12);
        }
    }

    #[test]
    fn lobatto_points_include_the_ends() {
        let points = lobatto(4);
        assert!((points[0] + 1.0).abs() < 1e-15 && (points[3] - 1.0).abs() < 1e-15);
        assert!(points.windows(2).all(|w| w[0] < w[1]));
    }
}

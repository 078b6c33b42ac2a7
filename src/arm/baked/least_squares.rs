//! Least-squares fits of tensor polynomials, every degree pair from one
//! set of moments, and the sample points they are fitted on.

use super::super::kernel::MAX_DEGREE;

pub(super) fn terms((de, dp): (usize, usize)) -> usize {
    (de + 1) * (dp + 1)
}

/// The normal equations of a least-squares fit over every monomial
/// `u^i v^j` (i, j ≤ [`MAX_DEGREE`]) at once: each degree pair is then a
/// sub-system, solved by Cholesky, so trying many degrees costs little. The
/// Gram matrix of tensor monomials depends only on the moments
/// `Σ_s u^p v^q` (p, q ≤ 2 · MAX_DEGREE), which is all it keeps.
pub(super) struct NormalEquations {
    /// `Σ_s u^p v^q`, `[p · MOMENTS + q]`.
    moments: Vec<f64>,
    /// `Σ_s u^i v^j y_k(s)`, `[(i · (MAX_DEGREE + 1) + j) · outputs + k]`.
    right: Vec<f64>,
    outputs: usize,
}

/// Powers per variable kept by the moments.
const MOMENTS: usize = 2 * MAX_DEGREE + 1;

impl NormalEquations {
    /// From the inputs and, per sample, the targets.
    pub(super) fn new(inputs: &[(f32, f32)], targets: &[Vec<f64>]) -> NormalEquations {
        let outputs = targets.first().map_or(0, Vec::len);
        let width = MAX_DEGREE + 1;
        let mut moments = vec![0.0; MOMENTS * MOMENTS];
        let mut right = vec![0.0; width * width * outputs];
        let mut scaled = Vec::with_capacity(width * outputs);
        for (&(u, v), target) in inputs.iter().zip(targets) {
            let (u, v) = (f64::from(u), f64::from(v));
            let mut pu = [1.0f64; MOMENTS];
            let mut pv = [1.0f64; MOMENTS];
            for k in 1..MOMENTS {
                pu[k] = pu[k - 1] * u;
                pv[k] = pv[k - 1] * v;
            }
            for (row, &power_u) in moments.chunks_exact_mut(MOMENTS).zip(&pu) {
                for (m, &power_v) in row.iter_mut().zip(&pv) {
                    *m += power_u * power_v;
                }
            }
            // v^j · y_k for every (j, k), then each power of u times that
            // whole row at once (long, even loops that compilers vectorise).
            scaled.clear();
            for &power_v in pv.iter().take(width) {
                scaled.extend(target.iter().map(|y| power_v * y));
            }
            for (row, &power_u) in right.chunks_exact_mut(width * outputs).zip(&pu) {
                for (r, &v) in row.iter_mut().zip(&scaled) {
                    *r += power_u * v;
                }
            }
        }
        NormalEquations {
            moments,
            right,
            outputs,
        }
    }

    /// The coefficients (f32, term-major: `[(i · (dp + 1) + j) · K + k]`) of
    /// the fit with `degrees`, or `None` when its system is singular.
    pub(super) fn solve(&self, (de, dp): (usize, usize)) -> Option<Vec<f32>> {
        let width = MAX_DEGREE + 1;
        let pairs: Vec<(usize, usize)> = (0..=de)
            .flat_map(|i| (0..=dp).map(move |j| (i, j)))
            .collect();
        let n = pairs.len();
        // Cholesky factor L of the sub-matrix, in place.
        let mut l = vec![0.0; n * n];
        for a in 0..n {
            for b in 0..=a {
                let (i, j) = (pairs[a].0 + pairs[b].0, pairs[a].1 + pairs[b].1);
                let (row_a, row_b) = (&l[a * n..a * n + b], &l[b * n..b * n + b]);
                let sum = row_a
                    .iter()
                    .zip(row_b)
                    .fold(self.moments[i * MOMENTS + j], |sum, (x, y)| sum - x * y);
                if a == b {
                    if sum <= 0.0 {
                        return None;
                    }
                    l[a * n + a] = sum.sqrt();
                } else {
                    l[a * n + b] = sum / l[b * n + b];
                }
            }
        }
        let mut coefficients = vec![0.0f32; n * self.outputs];
        let mut z = vec![0.0; n];
        for k in 0..self.outputs {
            for a in 0..n {
                let (i, j) = pairs[a];
                let sum = l[a * n..a * n + a].iter().zip(&z[..a]).fold(
                    self.right[(i * width + j) * self.outputs + k],
                    |sum, (x, y)| sum - x * y,
                );
                z[a] = sum / l[a * n + a];
            }
            for a in (0..n).rev() {
                let mut sum = z[a];
                for b in a + 1..n {
                    sum -= l[b * n + a] * z[b];
                }
                z[a] = sum / l[a * n + a];
            }
            for a in 0..n {
                coefficients[a * self.outputs + k] = z[a] as f32;
            }
        }
        Some(coefficients)
    }
}

/// Chebyshev–Lobatto points of [a, b].
pub(super) fn lobatto(a: f64, b: f64, count: usize) -> Vec<f64> {
    (0..count)
        .map(|k| {
            let x = -(std::f64::consts::PI * k as f64 / (count - 1) as f64).cos();
            a + (b - a) * (x + 1.0) / 2.0
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn normal_equations_recover_a_polynomial() {
        let mut inputs = Vec::new();
        let mut targets = Vec::new();
        for a in 0..9 {
            for b in 0..7 {
                let (u, v) = (-1.0 + a as f32 * 0.25, -1.0 + b as f32 / 3.0);
                let (x, y) = (f64::from(u), f64::from(v));
                inputs.push((u, v));
                targets.push(vec![0.5 - 2.0 * x + 3.0 * x * x * y, 1.0 - y * y * y]);
            }
        }
        let equations = NormalEquations::new(&inputs, &targets);
        // Degrees (2, 3): terms u^i v^j at (i·4 + j)·2 + output.
        let c = equations.solve((2, 3)).unwrap();
        let at = |i: usize, j: usize, k: usize| f64::from(c[(i * 4 + j) * 2 + k]);
        assert!((at(0, 0, 0) - 0.5).abs() < 1e-6 && (at(1, 0, 0) + 2.0).abs() < 1e-6);
        assert!((at(2, 1, 0) - 3.0).abs() < 1e-6 && at(1, 1, 0).abs() < 1e-6);
        assert!((at(0, 0, 1) - 1.0).abs() < 1e-6 && (at(0, 3, 1) + 1.0).abs() < 1e-6);
    }
}

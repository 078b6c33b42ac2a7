// SPDX-License-Identifier: MIT OR Apache-2.0
//! The baked map's polynomials, one compiled evaluation per degree pair.
//!
//! A piece's tensor polynomial `Σ_ij c_ij u^i v^j` has the degrees its fit
//! needed, which differ from piece to piece. Evaluated by loops over those
//! degrees, the loop counts change from call to call (a mispredicted branch
//! each) and every coefficient's index is checked; compiled once per degree
//! pair instead, each evaluation is straight-line code, chosen when the
//! piece is fitted and called through a function pointer.

/// Evaluates a tensor polynomial for K outputs at (u, v); the coefficients
/// are laid out `[(i · (dp + 1) + j) · K + k]` for `u^i v^j` and output k.
pub(super) type Kernel<const K: usize> = fn(&[f32], f32, f32) -> [f32; K];

/// `Σ_ij c_ij u^i v^j` with `ROWS − 1` and `COLUMNS − 1` the degrees in u
/// and v: each row's sum over v first, then the rows weighted by powers of u.
///
/// The powers come by squaring and the sums pairwise, so that the longest
/// chain of dependent operations grows with the logarithm of the degrees
/// rather than with the degrees: the run time is bound by that chain (one
/// evaluation's steps wait on each other), not by the operation count.
#[inline(always)]
fn tensor<const K: usize, const ROWS: usize, const COLUMNS: usize>(
    coefficients: &[f32],
    u: f32,
    v: f32,
) -> [f32; K] {
    let coefficients = &coefficients[..ROWS * COLUMNS * K];
    let power_u = powers::<ROWS>(u);
    let power_v = powers::<COLUMNS>(v);
    let mut rows = [[0.0f32; K]; ROWS];
    for (row, row_terms) in rows.iter_mut().zip(coefficients.chunks_exact(COLUMNS * K)) {
        let mut terms = [[0.0f32; K]; COLUMNS];
        for ((term, coefficient), &pv) in terms
            .iter_mut()
            .zip(row_terms.chunks_exact(K))
            .zip(&power_v)
        {
            for k in 0..K {
                term[k] = coefficient[k] * pv;
            }
        }
        *row = pairwise_sum(&mut terms);
    }
    for (row, &pu) in rows.iter_mut().zip(&power_u) {
        for value in row.iter_mut() {
            *value *= pu;
        }
    }
    pairwise_sum(&mut rows)
}

/// `[1, x, x², …]`, each power the product of two lower ones of about half
/// its degree.
#[inline(always)]
fn powers<const N: usize>(x: f32) -> [f32; N] {
    let mut power = [1.0f32; N];
    if N > 1 {
        power[1] = x;
    }
    for j in 2..N {
        power[j] = power[j / 2] * power[j - j / 2];
    }
    power
}

/// The sum of `values` by pairs of neighbours, level by level (the slice is
/// overwritten).
#[inline(always)]
fn pairwise_sum<const K: usize>(values: &mut [[f32; K]]) -> [f32; K] {
    let mut count = values.len();
    while count > 1 {
        let half = count / 2;
        for i in 0..half {
            let (a, b) = (values[2 * i], values[2 * i + 1]);
            values[i] = std::array::from_fn(|k| a[k] + b[k]);
        }
        if count % 2 == 1 {
            values[half] = values[count - 1];
        }
        count = half + count % 2;
    }
    values[0]
}

/// The degree pairs (elevation, plane) the fits try, cheapest first, and
/// the compiled evaluation of each: one list, so that they cannot disagree.
macro_rules! degree_pairs {
    ($(($e:literal, $p:literal)),* $(,)?) => {
        /// Degree pairs (elevation, plane) tried in order, cheapest first, for both stages.
        pub(super) const DEGREES: [(usize, usize); [$($e),*].len()] = [$(($e, $p)),*];

        /// The compiled evaluation of a degree pair of [`DEGREES`].
        pub(super) fn kernel<const K: usize>(degrees: (usize, usize)) -> Option<Kernel<K>> {
            match degrees {
                $(($e, $p) => Some(tensor::<K, { $e + 1 }, { $p + 1 }>),)*
                _ => None,
            }
        }
    };
}

degree_pairs![
    (2, 0),
    (3, 0),
    (4, 0),
    (5, 0),
    (3, 1),
    (5, 1),
    (3, 2),
    (5, 2),
    (3, 3),
    (4, 3),
    (3, 5),
    (4, 4),
    (4, 5),
    (5, 5),
    (7, 0),
    (7, 1),
    (6, 3),
    (3, 7),
    (7, 4),
    (5, 7),
];

/// The highest degree in either variable.
pub(super) const MAX_DEGREE: usize = 7;

#[cfg(test)]
mod tests {
    use super::*;

    /// Every pair has its kernel, within the highest degree, and each
    /// kernel evaluates its own degrees' monomials (and no others).
    #[test]
    fn every_pair_has_a_kernel_of_its_degrees() {
        for &(de, dp) in &DEGREES {
            assert!(de <= MAX_DEGREE && dp <= MAX_DEGREE);
            let kernel = kernel::<2>((de, dp)).unwrap();
            let terms = (de + 1) * (dp + 1);
            let (u, v) = (0.7f32, -1.3f32);
            for i in 0..=de {
                for j in 0..=dp {
                    let mut c = vec![0.0f32; terms * 2];
                    c[(i * (dp + 1) + j) * 2 + 1] = 1.0;
                    let out = kernel(&c, u, v);
                    let expected = u.powi(i as i32) * v.powi(j as i32);
                    assert_eq!(out[0], 0.0);
                    assert!((out[1] - expected).abs() <= 1e-6 * expected.abs().max(1.0));
                }
            }
        }
        assert!(kernel::<8>((1, 1)).is_none());
    }
}

// SPDX-License-Identifier: MIT OR Apache-2.0
//! The baked map's polynomials, one compiled evaluation per degree pair.
//!
//! A piece's tensor polynomial `Σ_ij c_ij u^i v^j` has the degrees its fit
//! needed, which differ from piece to piece. Evaluated by loops over those
//! degrees, the loop counts change from call to call (a mispredicted branch
//! each) and every coefficient's index is checked; compiled once per degree
//! pair instead, each evaluation is straight-line code, chosen when the
//! piece is fitted and called through a function pointer.

use glam::{Vec4, Vec4Swizzles};

/// Evaluates a tensor polynomial for K outputs at (u, v) from its packed
/// coefficients ([`pack`]).
///
/// Called through the C calling convention, never from C: Rust's own
/// returns a SIMD vector through memory (a store in the kernel and a load
/// after it, on the run time's chain from stage 1 to stage 2), the C one in
/// a vector register (xmm0 on x86-64, v0 on ARM64). Through the C ABI
/// direction singles 2-4% faster, rig mode 2-3% (`glm_peer`, runs
/// alternating). The slice is not a C type, which this convention between
/// two Rust functions does not need.
///
/// The point (u, v) comes in the first two lanes of one register (the
/// others are not read): stage 1 gives stage 2's input that way, which as
/// two `f32` arguments went from its register through a general one and
/// back, on the same chain.
#[allow(improper_ctypes_definitions)]
pub(super) type Kernel<const K: usize> =
    extern "C" fn(&[Vec4], Vec4) -> <Outputs<K> as KernelOutputs>::Values;

/// The outputs of a kernel of K outputs ([`KernelOutputs`]).
pub(super) struct Outputs<const K: usize>;

/// How a kernel hands back its outputs, from the sums of its lane groups
/// (outputs 0–3 and 4–7 for eight; for two, the lanes hold outputs 0, 1,
/// 0, 1 in the first group; for one, four terms' shares of it).
pub(super) trait KernelOutputs {
    type Values: Copy;
    fn from_groups(groups: [Vec4; 2]) -> Self::Values;
}

/// One output, the sum of the first group's four lanes (each a share of
/// the one output from terms of its own), as an `f32`: returned in a
/// vector register all the same.
impl KernelOutputs for Outputs<1> {
    type Values = f32;
    #[inline(always)]
    fn from_groups([low, _]: [Vec4; 2]) -> f32 {
        let pairs = low + low.zwxy();
        pairs.x + pairs.y
    }
}

/// Two outputs in the first two lanes of one register (the last two hold
/// their sum again): returned in a vector register, where an `[f32; 2]`
/// went through a general one and back, on the run time's chain.
impl KernelOutputs for Outputs<2> {
    type Values = Vec4;
    #[inline(always)]
    fn from_groups([low, _]: [Vec4; 2]) -> Vec4 {
        low + low.zwxy()
    }
}

/// Four outputs, a quaternion's (x, y, z, w): one lane group.
impl KernelOutputs for Outputs<4> {
    type Values = Vec4;
    #[inline(always)]
    fn from_groups([low, _]: [Vec4; 2]) -> Vec4 {
        low
    }
}

/// Eight outputs, SC's four then AC's.
impl KernelOutputs for Outputs<8> {
    type Values = [f32; 8];
    #[inline(always)]
    fn from_groups([low, high]: [Vec4; 2]) -> [f32; 8] {
        std::array::from_fn(|k| [low, high][k / 4][k % 4])
    }
}

/// The highest number of terms per row (a degree of [`MAX_DEGREE`] plus one).
const MAX_COLUMNS: usize = MAX_DEGREE + 1;

/// Four-lane groups per row of a polynomial with `columns` terms per row and
/// `k` outputs: the row's `columns · k` coefficients, term-major, in fours
/// (zeros after the last).
const fn chunks_per_row(columns: usize, k: usize) -> usize {
    (columns * k).div_ceil(4)
}

/// The length in four-lane groups of a polynomial of `degrees` with K outputs.
pub(super) fn packed_len<const K: usize>((de, dp): (usize, usize)) -> usize {
    (de + 1) * chunks_per_row(dp + 1, K)
}

/// Coefficients laid out `[(i · (dp + 1) + j) · K + k]` for `u^i v^j` and
/// output k, as the run time reads them: each row's in four-lane groups,
/// aligned, so that one packed product covers four coefficients (four
/// terms of a one-output polynomial, two of a two-output one, half a term
/// of an eight-output one).
pub(super) fn pack<const K: usize>(coefficients: &[f32], (de, dp): (usize, usize)) -> Vec<Vec4> {
    let row = (dp + 1) * K;
    let chunks = chunks_per_row(dp + 1, K);
    let mut packed = Vec::with_capacity((de + 1) * chunks);
    for i in 0..=de {
        for c in 0..chunks {
            let lane = |l: usize| {
                let f = 4 * c + l;
                if f < row {
                    coefficients[i * row + f]
                } else {
                    0.0
                }
            };
            packed.push(Vec4::new(lane(0), lane(1), lane(2), lane(3)));
        }
    }
    packed
}

/// `Σ_ij c_ij u^i v^j` with `ROWS − 1` and `COLUMNS − 1` the degrees in u
/// and v: each row's sum over v first, then the rows weighted by powers of u.
///
/// Four coefficients per packed product: the lanes of a group are weighted
/// by the power of v of their own term, and summed into the outputs they
/// belong to at the end. The powers come by squaring and the sums pairwise,
/// so that the longest chain of dependent operations grows with the
/// logarithm of the degrees rather than with the degrees.
#[inline(always)]
#[allow(improper_ctypes_definitions)]
extern "C" fn tensor<const K: usize, const ROWS: usize, const COLUMNS: usize>(
    coefficients: &[Vec4],
    point: Vec4,
) -> <Outputs<K> as KernelOutputs>::Values
where
    Outputs<K>: KernelOutputs,
{
    let (u, v) = (point.x, point.y);
    // Lane groups summed apart: two for eight outputs (outputs 0–3 and
    // 4–7), one for two (the lanes hold outputs 0, 1, 0, 1) and for one
    // (four terms' shares of it).
    let groups = K.div_ceil(4);
    let chunks = chunks_per_row(COLUMNS, K);
    let coefficients = &coefficients[..ROWS * chunks];
    let power_u = powers::<ROWS>(u);
    let power_v = powers::<COLUMNS>(v);
    let weight = |c: usize| {
        let lane = |l: usize| {
            let term = (4 * c + l) / K;
            if term < COLUMNS {
                power_v[term]
            } else {
                0.0
            }
        };
        Vec4::new(lane(0), lane(1), lane(2), lane(3))
    };
    let mut rows = [[Vec4::ZERO; 2]; MAX_DEGREE + 1];
    for (i, row) in rows.iter_mut().enumerate().take(ROWS) {
        let mut terms = [[Vec4::ZERO; 2]; 2 * MAX_COLUMNS];
        for c in 0..chunks {
            terms[c / groups][c % groups] = coefficients[i * chunks + c] * weight(c);
        }
        let sum = pairwise_sum(&mut terms[..chunks.div_ceil(groups)]);
        *row = sum.map(|group| group * power_u[i]);
    }
    Outputs::<K>::from_groups(pairwise_sum(&mut rows[..ROWS]))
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
fn pairwise_sum(values: &mut [[Vec4; 2]]) -> [Vec4; 2] {
    let mut count = values.len();
    while count > 1 {
        let half = count / 2;
        for i in 0..half {
            let (a, b) = (values[2 * i], values[2 * i + 1]);
            values[i] = [a[0] + b[0], a[1] + b[1]];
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
        pub(super) fn kernel<const K: usize>(degrees: (usize, usize)) -> Option<Kernel<K>>
        where
            Outputs<K>: KernelOutputs,
        {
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

    /// A kernel's `count` values as an array (for two outputs, the
    /// register's first two lanes, and the last two must repeat them).
    trait AsOutputs {
        fn outputs(&self, count: usize) -> [f32; 8];
    }

    impl AsOutputs for f32 {
        fn outputs(&self, _: usize) -> [f32; 8] {
            [*self, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
        }
    }

    impl AsOutputs for Vec4 {
        fn outputs(&self, count: usize) -> [f32; 8] {
            if count == 2 {
                assert_eq!((self.z, self.w), (self.x, self.y));
                [self.x, self.y, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
            } else {
                [self.x, self.y, self.z, self.w, 0.0, 0.0, 0.0, 0.0]
            }
        }
    }

    impl AsOutputs for [f32; 8] {
        fn outputs(&self, _: usize) -> [f32; 8] {
            *self
        }
    }

    /// Every pair has its kernel, within the highest degree, and each
    /// kernel evaluates its own degrees' monomials (and no others).
    #[test]
    fn every_pair_has_a_kernel_of_its_degrees() {
        fn check<const K: usize>()
        where
            Outputs<K>: KernelOutputs,
            <Outputs<K> as KernelOutputs>::Values: AsOutputs,
        {
            for &(de, dp) in &DEGREES {
                assert!(de <= MAX_DEGREE && dp <= MAX_DEGREE);
                let kernel = kernel::<K>((de, dp)).unwrap();
                let terms = (de + 1) * (dp + 1);
                let (u, v) = (0.7f32, -1.3f32);
                for i in 0..=de {
                    for j in 0..=dp {
                        for output in 0..K {
                            let mut c = vec![0.0f32; terms * K];
                            c[(i * (dp + 1) + j) * K + output] = 1.0;
                            let packed = pack::<K>(&c, (de, dp));
                            assert_eq!(packed.len(), packed_len::<K>((de, dp)));
                            let out = kernel(&packed, Vec4::new(u, v, 0.0, 0.0));
                            let expected = u.powi(i as i32) * v.powi(j as i32);
                            for (k, &value) in out.outputs(K).iter().take(K).enumerate() {
                                if k == output {
                                    let error = (value - expected).abs();
                                    assert!(error <= 1e-6 * expected.abs().max(1.0));
                                } else {
                                    assert_eq!(value, 0.0, "{K} {de} {dp} {i} {j} {k}");
                                }
                            }
                        }
                    }
                }
            }
        }
        check::<1>();
        check::<2>();
        check::<4>();
        check::<8>();
        assert!(kernel::<8>((1, 1)).is_none());
    }
}

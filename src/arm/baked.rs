// SPDX-License-Identifier: MIT OR Apache-2.0
//! Arm mode's fast path: the inversion baked into polynomials when the solver
//! is built, so that an arm direction costs a lookup and a small evaluation.
//!
//! Each patch of the extension (a table cell, or a zone's band by sector,
//! where the extended map is smooth) is fitted on its own, in two stages:
//!
//! 1. over the image of the patch (a little extended) in the direction's own
//!    angles (elevation e, plane p), a tensor polynomial gives the patch's
//!    nominal (θ, ψ): the inversion itself;
//! 2. in those nominal coordinates, where the girdle is as smooth as the
//!    table's interpolation, a second polynomial gives SC, AC and the twist's
//!    half-angle vector.
//!
//! The samples come from the forward map, which is cheap: no inversion runs
//! while building. Each fit is checked on points between its samples, in the
//! run time's own f32 arithmetic; a patch whose fit misses is split, and one
//! that still misses is left to the reference inversion.
//!
//! At run time: a grid over a chart of the directions that needs no square
//! root or arctangent, so that its cell's two candidate pieces (the second
//! where a piece boundary crosses the cell) are read while the direction's
//! angles are computed; a candidate's (θ, ψ) from the angles to confirm it
//! (or, rarely, one of up to two more that the cell names, or a walk to the
//! piece that holds the answer), then its girdle from (θ, ψ).

use super::extension::{CellSource, Extension, Patch};
use super::geometry::{approximate_atan2_f32x4, select};
use super::kernel::{kernel, pack, packed_len, Kernel, DEGREES, MAX_DEGREE};
use crate::interpolation::align_hemisphere;
use crate::parallel::{build_threads, map_indices, unshared};
use crate::report::{ArmPieceFit, ArmPieceReport};
use crate::rotation::wrap_angle;
use glam::{DQuat, Quat, Vec3, Vec4};
use std::sync::Arc;

/// Fit tolerances: the girdle and the twist (radians), and the nominal
/// angles (degrees), on the check points.
pub(crate) const GIRDLE_TOLERANCE_RAD: f64 = 1e-6;
const TWIST_TOLERANCE_RAD: f64 = 2e-6;
const NOMINAL_TOLERANCE_DEG: f64 = 3e-4;
/// The share of the tolerances a stage 2 fitted at exact (θ, ψ) may take:
/// the rest is left to stage 1's error, which its answers carry into it.
const EXACT_SHARE: f64 = 0.6;

/// How far (degrees of nominal angle) a patch's (θ, ψ) may lie outside it
/// and still count as in it: the two patches of a boundary agree there to
/// their fit tolerance.
const MEMBERSHIP_MARGIN_DEG: f64 = 1e-3;

/// How far (degrees of direction angle) beyond its samples a piece's
/// polynomials are still trusted.
const REACH_SLACK_DEG: f32 = 1e-3;

/// Samples per direction of a patch's fit (over the patch extended by
/// [`MARGIN`] of its size on each side), and check points (between them).
const FIT_SAMPLES: [usize; 2] = [10, 12];
const MARGIN: f64 = 0.08;
/// Patches are split into at most this many parts per direction, and all
/// patches together into at most this many pieces per patch on average: a
/// table whose data does not fit (half turns between knots) is left to the
/// reference inversion rather than split without end.
const MAX_SPLITS: usize = 4;
const PIECES_PER_PATCH: usize = 3;
/// A piece whose best fit misses its tolerance by more than this factor is
/// not split: its data is not smooth enough for splitting to help (on the
/// shipped table no piece misses by more than a few times before its split
/// fits; tables whose direction map folds miss by far more, and splitting
/// them only costs build time).
const HOPELESS: f64 = 10.0;

/// What `f32::to_degrees` multiplies by (the constant itself, not a
/// rounded quotient), for four lanes at once.
const DEGREES_PER_RADIAN: f32 = 1f32.to_degrees();

/// The direction grid that names candidate pieces: rows by the height
/// coordinate, columns by the turn coordinate of [`grid_chart`] (cells of
/// 1.4–2.7° of elevation by 1.9–3.8° of plane).
const GRID_ROWS: usize = 60;
const GRID_COLUMNS: usize = 120;
/// Directions per side of a grid cell that name its candidates, its edges
/// and corners among them (the pieces that only enter a cell at its edge
/// are named too: sampled inside it alone, the walk answered 1.4% of
/// uniformly random humeri and 2.7% of the data chain's, with them 0.5% and
/// 1.6%; with up to four candidates per cell, 0.003% and 0.005%: the rest
/// were cells around the table's knots, where three or four pieces meet).
const GRID_SPREAD: usize = 3;

/// The grid's mark of a candidate slot without a piece.
const NO_PIECE: u16 = u16::MAX;

/// Outputs of a fit: θ, ψ; SC and AC (x, y, z, w); the twist's half-angle
/// vector (cos, sin).
const NOMINAL: usize = 2;
const GIRDLE: usize = 8;
const TWIST: usize = 2;
const OUTPUTS: usize = NOMINAL + GIRDLE + TWIST;

/// One fitted piece: a patch, or a part of one. Aligned to a cache line
/// (64 bytes), which makes it 256 bytes (from 240): a piece's address is its
/// index shifted rather than multiplied, on the chain of loads from the
/// grid to the polynomials, and its fields always fall on the same lines
/// (a Rust loop 0.6–2% faster on every set, singles and batches; `glm_peer`
/// within its noise, 0–1%).
#[derive(Clone, Debug)]
#[repr(align(64))]
struct Piece {
    patch: Patch,
    /// The piece's nominal rectangle (planes in the extension's turn)
    /// widened by [`MEMBERSHIP_MARGIN_DEG`]: the run time's membership test;
    /// its centre is also stage 2's origin.
    nominal: NominalRectangle,
    /// Stage 1's inputs: `(u, v) = M · (e − e_c, wrap(p − p_c))`, an affine
    /// map fitted so that the piece's nominal rectangle lands near [−1, 1]²:
    /// it takes up the direction map's linear part and keeps the polynomial
    /// well conditioned.
    centre: [f32; 2],
    matrix: [[f32; 2]; 2],
    /// The direction angles its samples cover, widened by [`REACH_SLACK_DEG`]:
    /// e from `reach[0]` to `reach[1]`, p from `reach[2]` to `reach[3]`
    /// around `centre[1]`. Its polynomials are trusted only there.
    reach: [f32; 4],
    /// Stage 2's inputs: the nominal angles less the rectangle's centre,
    /// scaled to [−1, 1] on the piece.
    nominal_scale: [f32; 2],
    /// The outputs at the piece's centre (θ, ψ, SC, AC, the twist's
    /// half-angle vector): the polynomials give differences from them, which
    /// keeps f32's rounding small.
    base: [f32; OUTPUTS],
    /// The fits' degrees and where their coefficients start in
    /// [`BakedMap::coefficients`]; `None` when no fit met the tolerances
    /// (the reference inversion answers).
    fit: Option<Fit>,
    /// Whether the piece is part of a table cell (its answers lie in the
    /// table), and the whole turns (degrees) that bring its planes into the
    /// table rectangle's turn (`None` for a piece so wide that some of its
    /// planes would need another turn, which the wrapped test answers):
    /// kept, so that the table test of an answer on the piece needs neither
    /// the patch's kinds nor, nearly always, a wrap.
    in_table: bool,
    table_turn: Option<f32>,
}

/// Where a piece's polynomials are, of which degrees, and their compiled
/// evaluations: stage 1's (θ, ψ), then stage 2's girdle and twist.
#[derive(Clone, Copy, Debug)]
struct Fit {
    offset: usize,
    /// Where stage 2's girdle and twist coefficients start, after stage
    /// 1's (from the piece's first): kept, not recomputed per call.
    girdle_offset: usize,
    twist_offset: usize,
    nominal: Kernel<NOMINAL>,
    girdle: Kernel<GIRDLE>,
    twist: Kernel<TWIST>,
}

impl Fit {
    /// The kernels of a degree pair per polynomial (`None` for a pair
    /// without one): stage 1's, the girdle's and the twist's (the twist,
    /// read by direction calls only, may need other degrees than the girdle).
    fn new(
        nominal_degrees: (usize, usize),
        girdle_degrees: (usize, usize),
        twist_degrees: (usize, usize),
    ) -> Option<Fit> {
        let girdle_offset = packed_len::<NOMINAL>(nominal_degrees);
        Some(Fit {
            offset: 0,
            girdle_offset,
            twist_offset: girdle_offset + packed_len::<GIRDLE>(girdle_degrees),
            nominal: kernel(nominal_degrees)?,
            girdle: kernel(girdle_degrees)?,
            twist: kernel(twist_degrees)?,
        })
    }
}

/// A patch's pieces: a uniform split into `splits` parts.
#[derive(Clone, Debug)]
struct PatchPieces {
    first: usize,
    splits: [usize; 2],
}

/// The baked inversion of one extension.
#[derive(Clone, Debug)]
pub(crate) struct BakedMap {
    /// Bands' elevation limits and sectors' plane limits, for the nominal lookup.
    band_tops: Vec<f64>,
    sector_ends: Vec<f64>,
    plane_start: f64,
    patches: Vec<PatchPieces>,
    pieces: Vec<Piece>,
    /// Every piece's coefficients, packed ([`pack`]) stage by stage.
    coefficients: Vec<Vec4>,
    /// Two candidate pieces per direction-grid node.
    grid: Vec<[u16; 2]>,
    /// Up to two more per node ([`NO_PIECE`] where there are none), where
    /// three or four pieces meet in a cell (around the table's knots): read
    /// only when neither of the first two holds the answer, so kept apart,
    /// out of the way of the cache lines the first two share.
    extra: Vec<[u16; 2]>,
    /// Per piece, what the fit report tells of its fit (`None` where the
    /// reference answers), its worst errors included; never read at run
    /// time.
    notes: Vec<Option<FitNotes>>,
    /// The table's nominal rectangle widened by the edge tolerance.
    table: NominalRectangle,
}

/// A rectangle of nominal angles as its centre and half extents (degrees),
/// for a membership test without branches in f32.
#[derive(Clone, Copy, Debug)]
struct NominalRectangle {
    centre: [f32; 2],
    half_extent: [f32; 2],
}

impl NominalRectangle {
    fn new(elevation_deg: [f64; 2], plane_deg: [f64; 2], margin_deg: f64) -> NominalRectangle {
        let [e0, e1] = elevation_deg;
        let [p0, p1] = plane_deg;
        NominalRectangle {
            centre: [((e0 + e1) / 2.0) as f32, ((p0 + p1) / 2.0) as f32],
            half_extent: [
                ((e1 - e0) / 2.0 + margin_deg) as f32,
                ((p1 - p0) / 2.0 + margin_deg) as f32,
            ],
        }
    }

    /// Whether (θ, ψ) lies in the rectangle (ψ in any turn).
    #[inline(always)]
    fn holds(&self, [theta, psi]: [f32; 2]) -> bool {
        self.holds_from_centre(theta, wrap_half_turn(psi - self.centre[1]))
    }

    /// [`NominalRectangle::holds`] for a ψ whose difference from the
    /// rectangle's centre, plus `turn` (whole turns), is already within a half
    /// turn wherever it can hold: the wrap's own result there, without its
    /// two selects (a piece's [`Piece::table_turn`] for answers on it).
    #[inline(always)]
    fn holds_turned(&self, [theta, psi]: [f32; 2], turn: f32) -> bool {
        self.holds_from_centre(theta, (psi - self.centre[1]) + turn)
    }

    /// [`NominalRectangle::holds`] for a ψ in the rectangle's own turn (the
    /// planes its centre is given in), such as a piece's stage 1 gives
    /// for its own rectangle: no wrap needed.
    #[inline(always)]
    fn holds_in_turn(&self, [theta, psi]: [f32; 2]) -> bool {
        self.holds_from_centre(theta, psi - self.centre[1])
    }

    /// The test the three above share, with ψ's difference from the centre
    /// (in whichever turn each brings it to).
    #[inline(always)]
    fn holds_from_centre(&self, theta: f32, psi_from_centre: f32) -> bool {
        ((theta - self.centre[0]).abs() <= self.half_extent[0])
            & (psi_from_centre.abs() <= self.half_extent[1])
    }
}

/// The piece that holds a direction's answer, as the run time found it:
/// its fit, its coefficients (from stage 1's first) and the (θ, ψ) its
/// stage 1 gave, all kept from the test that settled it rather than looked
/// up again by index (each look-up a bounds check).
#[derive(Clone, Copy)]
struct Settled<'a> {
    piece: &'a Piece,
    fit: Fit,
    coefficients: &'a [Vec4],
    nominal: [f32; 2],
}

/// What the baked map gives for a direction, in the run time's f32.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Baked {
    /// The nominal elevation and plane (degrees).
    pub(crate) nominal_deg: [f32; 2],
    /// Whether the answer lies in the table: its piece is a table cell, or
    /// its (θ, ψ) is within the edge tolerance of the table.
    pub(crate) inside_table: bool,
    /// SC and AC (right side) as the polynomials give them: positive
    /// multiples of the unit rotations, within the fit of unit length.
    /// Normalised by whoever needs them unit ([`Baked::unit_girdle`]); rig
    /// mode reads only their directions and saves the two square roots.
    pub(crate) girdle: [Quat; 2],
    /// SC · AC from the polynomials' values before normalisation: a positive
    /// multiple of the unit product, so that the chain's GH = (SC·AC)⁻¹·H,
    /// normalised, need not wait for SC and AC to be normalised first.
    pub(crate) chain: Quat,
    /// The data's twist about the humerus axis as a rotation about y, times
    /// a positive factor (the polynomial's half-angle vector, within its fit
    /// of unit length), when asked for; the identity otherwise. Not an
    /// `Option`: whoever asks knows, and an `Option` here made the answer's
    /// own `None` a 16-byte pattern, which callers tested by one wide load
    /// over two narrower stores (a load the processor cannot forward from
    /// them, so it waits until they are written out, on every call).
    pub(crate) twist: Quat,
}

impl Baked {
    /// SC and AC normalised.
    #[inline(always)]
    pub(crate) fn unit_girdle(&self) -> [Quat; 2] {
        self.girdle.map(Quat::normalize)
    }
}

/// A direction's angles (degrees): elevation from hanging (0 to 180) and
/// plane from the front (−180 to 180), both in the lanes of one arctangent.
#[inline(always)]
fn direction_angles_deg(direction: Vec3) -> [f32; 2] {
    let horizontal = (direction.x * direction.x + direction.z * direction.z).sqrt();
    let angles = approximate_atan2_f32x4(
        Vec4::new(horizontal, direction.x, 0.0, 0.0),
        Vec4::new(-direction.y, direction.z, 1.0, 1.0),
    ) * DEGREES_PER_RADIAN;
    [angles.x, angles.y]
}

/// Where a direction lies for the baked map: its grid cell and its angles
/// (elevation, plane; degrees), as a single call finds them.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Located {
    cell: usize,
    angles_deg: [f32; 2],
}

/// Four directions located at once (any positive scales), each lane as
/// [`BakedMap::evaluate`] would locate it: the angles of all four side by
/// side (each angle's chain of dependent steps, a square root, a division
/// and the arctangent's polynomial, is most of what an evaluation waits for
/// before its pieces can be read, and side by side the four chains cost
/// one, in half the instructions).
#[inline]
pub(crate) fn locate_four(directions: [Vec3; 4]) -> [Located; 4] {
    let [a, b, c, d] = directions;
    let x = Vec4::new(a.x, b.x, c.x, d.x);
    let y = Vec4::new(a.y, b.y, c.y, d.y);
    let z = Vec4::new(a.z, b.z, c.z, d.z);
    let horizontal = (x * x + z * z).sqrt();
    let elevation = approximate_atan2_f32x4(horizontal, -y) * DEGREES_PER_RADIAN;
    let plane = approximate_atan2_f32x4(x, z) * DEGREES_PER_RADIAN;
    std::array::from_fn(|k| Located {
        cell: grid_cell(directions[k]),
        angles_deg: [elevation[k], plane[k]],
    })
}

/// The grid's chart of the sphere of directions (any positive scale):
/// height `y / (|x| + |y| + |z|)` from −1 (hanging) to 1 (straight up),
/// and turn, a monotone stand-in for the plane angle from 0 (−180°)
/// through 2 (0°, the front) to 4 (180°): the diamond angle of (x, z),
/// `x / (|x| + |z|)` by quadrant. Neither needs a square root or an
/// arctangent, so the grid and the pieces it names are read while the
/// direction's angles are still being computed (rather than after them).
#[inline(always)]
fn grid_chart(direction: Vec3) -> [f32; 2] {
    let Vec3 { x, y, z } = direction;
    let around = x.abs() + z.abs();
    // Both divisions in the lanes of one; straight up or down (no
    // horizontal part), the front's turn, where the angles give plane 0.
    let ratios = Vec4::new(y, x, 0.0, 0.0) / Vec4::new(around + y.abs(), around, 1.0, 1.0);
    let across = select(around > 0.0, ratios.y, 0.0);
    let turn = select(
        z >= 0.0,
        2.0 + across,
        select(x >= 0.0, 4.0 - across, -across),
    );
    [ratios.x, turn]
}

/// The grid cell of a direction (any positive scale) by [`grid_chart`].
#[inline(always)]
fn grid_cell(direction: Vec3) -> usize {
    let [height, turn] = grid_chart(direction);
    // Through i32, whose conversion is one instruction and a clamp (to
    // usize it takes a dozen).
    let index =
        |coordinate: f32, count: usize| (coordinate as i32).clamp(0, count as i32 - 1) as usize;
    let row = index((height + 1.0) * (GRID_ROWS as f32 / 2.0), GRID_ROWS);
    let column = index(turn * (GRID_COLUMNS as f32 / 4.0), GRID_COLUMNS);
    row * GRID_COLUMNS + column
}

/// The direction (f32, unit in the chart's L1 sense) at chart coordinates
/// (height, turn) of [`grid_chart`], for the grid's build.
fn chart_direction(height: f64, turn: f64) -> Vec3 {
    // The turn's point on the diamond |x| + |z| = 1, then scaled so that
    // |x| + |y| + |z| = 1.
    let (x, z) = if turn < 1.0 {
        (-turn, -(1.0 - turn))
    } else if turn <= 3.0 {
        (turn - 2.0, 1.0 - (turn - 2.0).abs())
    } else {
        (4.0 - turn, -(1.0 - (4.0 - turn)))
    };
    let around = 1.0 - height.abs();
    Vec3::new((around * x) as f32, height as f32, (around * z) as f32)
}

/// An angle difference (degrees, within a turn and a half of zero) wrapped into
/// (−180, 180], by selects rather than branches: the differences of
/// scattered directions fall on either side at random, and a mispredicted
/// branch costs more than both arms.
#[inline(always)]
fn wrap_half_turn(x: f32) -> f32 {
    let turn = select(x > 180.0, -360.0, 0.0);
    x + select(x <= -180.0, 360.0, turn)
}

fn terms((de, dp): (usize, usize)) -> usize {
    (de + 1) * (dp + 1)
}

/// The normal equations of a least-squares fit over every monomial
/// `u^i v^j` (i, j ≤ [`MAX_DEGREE`]) at once: each degree pair is then a
/// sub-system, solved by Cholesky, so trying many degrees costs little. The
/// Gram matrix of tensor monomials depends only on the moments
/// `Σ_s u^p v^q` (p, q ≤ 2 · MAX_DEGREE), which is all it keeps.
struct NormalEquations {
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
    fn new(inputs: &[(f32, f32)], targets: &[Vec<f64>]) -> NormalEquations {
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
    fn solve(&self, (de, dp): (usize, usize)) -> Option<Vec<f32>> {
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
fn lobatto(a: f64, b: f64, count: usize) -> Vec<f64> {
    (0..count)
        .map(|k| {
            let x = -(std::f64::consts::PI * k as f64 / (count - 1) as f64).cos();
            a + (b - a) * (x + 1.0) / 2.0
        })
        .collect()
}

/// One sample of a piece: where the chain points (e, p) and the outputs.
struct Point {
    e: f64,
    p: f64,
    outputs: [f64; OUTPUTS],
}

impl BakedMap {
    /// Fits every patch of `extension` on `source`.
    /// Answers within `edge_tolerance_deg` of the table count as inside it.
    pub(crate) fn new(
        extension: &Arc<Extension>,
        source: Arc<impl CellSource + Send + Sync + 'static>,
        edge_tolerance_deg: f64,
    ) -> BakedMap {
        let bands = extension.bands();
        let sectors = extension.sectors();
        let mut map = BakedMap {
            band_tops: bands.iter().map(|(_, [_, top])| *top).collect(),
            sector_ends: sectors.iter().map(|(_, [_, end])| *end).collect(),
            plane_start: sectors[0].1[0],
            patches: Vec::new(),
            pieces: Vec::new(),
            coefficients: Vec::new(),
            grid: Vec::new(),
            extra: Vec::new(),
            notes: Vec::new(),
            table: NominalRectangle::new(
                extension.table_elevations_deg(),
                extension.table_planes_deg(),
                edge_tolerance_deg,
            ),
        };
        let budget = PIECES_PER_PATCH * bands.len() * sectors.len();
        let patches = patches_of(extension).into();
        for fitted in fit_patches(extension, &source, &patches, budget, build_threads()) {
            map.add_patch(fitted);
        }
        // Shared with the grid's helper threads, then taken back whole.
        let shared = Arc::new(map);
        let grid = BakedMap::grid(&shared);
        let mut map = unshared(shared);
        map.grid = grid.iter().map(|&[a, b, _, _]| [a, b]).collect();
        map.extra = grid.iter().map(|&[_, _, c, d]| [c, d]).collect();
        map.coefficients.shrink_to_fit();
        map.pieces.shrink_to_fit();
        map.patches.shrink_to_fit();
        map.notes.shrink_to_fit();
        map
    }

    /// Appends a fitted patch: its pieces, their coefficients (each fit's
    /// offset set to where they land) and their fit notes.
    fn add_patch(&mut self, fitted: FittedPatch) {
        self.patches.push(PatchPieces {
            first: self.pieces.len(),
            splits: fitted.splits,
        });
        for (mut piece, fit) in fitted.pieces {
            // Within a half turn of the table's centre plane after the turn
            // wherever the table test can hold, when the piece's and the
            // table's half widths leave a gap between them around the back.
            let (table, own) = (self.table.centre[1], piece.nominal.centre[1]);
            let widths = piece.nominal.half_extent[1] + self.table.half_extent[1];
            piece.table_turn = (widths < 179.0).then(|| 360.0 * ((table - own) / 360.0).round());
            if let Some(found) = &fit {
                piece.fit = Some(Fit {
                    offset: self.coefficients.len(),
                    ..found.fit
                });
                self.coefficients.extend(&found.coefficients);
            }
            self.notes.push(fit.map(|found| found.notes));
            self.pieces.push(piece);
        }
    }

    /// The nominal lookup: the piece that holds (θ, ψ).
    fn piece_at(&self, elevation_deg: f64, plane_deg: f64) -> usize {
        let elevation = elevation_deg.clamp(0.0, 180.0);
        // The turn's offset, as `rem_euclid` gives it, by one addition where
        // it can be (the walk's planes lie within a turn of the start),
        // sparing the run time a call to fmod.
        let offset = plane_deg - self.plane_start;
        let offset = if (-360.0..0.0).contains(&offset) {
            offset + 360.0
        } else if (0.0..360.0).contains(&offset) {
            offset
        } else if (360.0..720.0).contains(&offset) {
            offset - 360.0
        } else {
            offset.rem_euclid(360.0)
        };
        let plane = self.plane_start + offset;
        let band = self
            .band_tops
            .partition_point(|&top| top < elevation)
            .min(self.band_tops.len() - 1);
        let sector = self
            .sector_ends
            .partition_point(|&end| end < plane)
            .min(self.sector_ends.len() - 1);
        let patch = &self.patches[band * self.sector_ends.len() + sector];
        let first = &self.pieces[patch.first];
        let [e0, _] = first.patch.elevation_deg;
        let [p0, _] = first.patch.plane_deg;
        let [e_all, p_all] = [
            first.patch.elevation_deg[1] - e0,
            first.patch.plane_deg[1] - p0,
        ];
        let part = |x: f64, width: f64, n: usize| {
            if width <= 0.0 {
                0
            } else {
                ((x / width * n as f64) as usize).min(n - 1)
            }
        };
        let a = part(elevation - e0, e_all, patch.splits[0]);
        let b = part(plane - p0, p_all, patch.splits[1]);
        patch.first + a * patch.splits[1] + b
    }

    /// The direction grid of a map of fitted pieces: up to four candidate
    /// pieces per node ([`NO_PIECE`] after the second where there are
    /// fewer), the pieces that hold the answer most often over a spread
    /// of directions in the node's cell of [`grid_chart`] (the most
    /// frequent first; the second is where a piece boundary crosses the
    /// cell), as the walk finds them from the nominal lookup of the
    /// direction's own angles. Nodes where the walk never settles take a
    /// named neighbour's candidates.
    fn grid(map: &Arc<BakedMap>) -> Vec<[u16; 4]> {
        const UNNAMED: [u16; 4] = [NO_PIECE; 4];
        // Row by row, each on its own (on up to build_threads()).
        let map = Arc::clone(map);
        let rows = map_indices(GRID_ROWS, build_threads(), move |row| {
            let mut nodes = vec![UNNAMED; GRID_COLUMNS];
            let mut held: Vec<(usize, usize)> = Vec::new();
            for (column, node) in nodes.iter_mut().enumerate() {
                held.clear();
                // The cell's centre first (GRID_SPREAD is odd), from the
                // nominal lookup of its own angles; the other directions
                // start from the centre's piece, which nearly always holds
                // them (one polynomial each, where the lookup's guess would
                // take a walk of several).
                let mut start = None;
                let centre = GRID_SPREAD * GRID_SPREAD / 2;
                for k in (centre..GRID_SPREAD * GRID_SPREAD).chain(0..centre) {
                    let [a, b] = [k / GRID_SPREAD, k % GRID_SPREAD]
                        .map(|i| i as f64 / (GRID_SPREAD - 1) as f64);
                    let [e, p] = direction_angles_deg(chart_direction(
                        -1.0 + (row as f64 + a) * 2.0 / GRID_ROWS as f64,
                        (column as f64 + b) * 4.0 / GRID_COLUMNS as f64,
                    ));
                    let from = start.unwrap_or_else(|| map.piece_at(f64::from(e), f64::from(p)));
                    if let Some((piece, _)) = map.walk(from, e, p) {
                        start = start.or(Some(piece));
                        match held.iter_mut().find(|(named, _)| *named == piece) {
                            Some((_, count)) => *count += 1,
                            None => held.push((piece, 1)),
                        }
                    }
                }
                held.sort_by_key(|&(piece, count)| (std::cmp::Reverse(count), piece));
                if let Some(&(first, _)) = held.first() {
                    let named = |k: usize| held.get(k).map(|&(piece, _)| piece as u16);
                    let second = named(1).unwrap_or(first as u16);
                    *node = [
                        first as u16,
                        second,
                        named(2).unwrap_or(NO_PIECE),
                        named(3).unwrap_or(NO_PIECE),
                    ];
                }
            }
            nodes
        });
        let mut grid: Vec<[u16; 4]> = rows.concat();
        // Unnamed nodes take a named neighbour's candidates.
        for _ in 0..GRID_ROWS + GRID_COLUMNS {
            let mut changed = false;
            for row in 0..GRID_ROWS {
                for column in 0..GRID_COLUMNS {
                    if grid[row * GRID_COLUMNS + column] != UNNAMED {
                        continue;
                    }
                    let neighbours = [
                        (row.wrapping_sub(1), column),
                        (row + 1, column),
                        (row, (column + 1) % GRID_COLUMNS),
                        (row, (column + GRID_COLUMNS - 1) % GRID_COLUMNS),
                    ];
                    if let Some(&(r, c)) = neighbours
                        .iter()
                        .find(|&&(r, c)| r < GRID_ROWS && grid[r * GRID_COLUMNS + c] != UNNAMED)
                    {
                        grid[row * GRID_COLUMNS + column] = grid[r * GRID_COLUMNS + c];
                        changed = true;
                    }
                }
            }
            if !changed {
                break;
            }
        }
        for node in grid.iter_mut() {
            if *node == UNNAMED {
                *node = [0, 0, NO_PIECE, NO_PIECE];
            }
        }
        grid
    }

    /// A candidate piece's (θ, ψ) at (e, p) when the piece has a fit that
    /// reaches (e, p) and holds the answer there.
    #[inline(always)]
    fn settles(&self, index: usize, e: f32, p: f32) -> Option<Settled<'_>> {
        let piece = &self.pieces[index];
        let local = plane_from_centre(piece, p);
        if !reaches(piece, e, local) {
            return None;
        }
        let (fit, coefficients) = self.fitted(piece)?;
        let nominal = nominal_of(piece, &fit, coefficients, e, local);
        piece.nominal.holds_in_turn(nominal).then_some(Settled {
            piece,
            fit,
            coefficients,
            nominal,
        })
    }

    /// The nominal (θ, ψ) a piece's first polynomial gives at elevation `e`
    /// and plane `local` from the piece's centre ([`plane_from_centre`]),
    /// if it has one.
    #[inline]
    fn nominal(&self, piece: &Piece, e: f32, local: f32) -> Option<[f32; 2]> {
        let (fit, coefficients) = self.fitted(piece)?;
        Some(nominal_of(piece, &fit, coefficients, e, local))
    }

    /// A piece's fit and its coefficients (from stage 1's first), if it
    /// has one.
    #[inline(always)]
    fn fitted<'a>(&'a self, piece: &Piece) -> Option<(Fit, &'a [Vec4])> {
        let fit = piece.fit?;
        Some((fit, &self.coefficients[fit.offset..]))
    }

    /// From a candidate piece to the one whose (θ, ψ) it holds, with that
    /// (θ, ψ); `None` when the walk does not settle or lands on a piece
    /// without a fit.
    #[cold]
    #[inline(never)]
    fn walk(&self, start: usize, e: f32, p: f32) -> Option<(usize, [f32; 2])> {
        let reached = |piece: &Piece| reaches(piece, e, plane_from_centre(piece, p));
        let mut current = start;
        if !reached(&self.pieces[current]) {
            // The candidate's polynomials do not reach this far: the piece
            // at the direction's own angles taken as nominal ones (they
            // differ by the chain's offsets, a few degrees), which nearly
            // always does; else any piece that does.
            let usable =
                |index: usize| reached(&self.pieces[index]) && self.pieces[index].fit.is_some();
            let guess = self.piece_at(f64::from(e), f64::from(p));
            current = if usable(guess) {
                guess
            } else {
                (0..self.pieces.len()).find(|&index| usable(index))?
            };
        }
        for _ in 0..6 {
            let piece = &self.pieces[current];
            let local = plane_from_centre(piece, p);
            if !reaches(piece, e, local) {
                return None;
            }
            let nominal = self.nominal(piece, e, local)?;
            let [theta, psi] = nominal;
            if piece.nominal.holds_in_turn(nominal) {
                return Some((current, nominal));
            }
            let next = self.piece_at(f64::from(theta), f64::from(psi));
            if next == current {
                return Some((current, nominal));
            }
            current = next;
        }
        None
    }

    /// Where neither of a cell's first two candidates holds the answer: its
    /// extra candidates, then the walk from the first.
    #[cold]
    #[inline(never)]
    fn settle_rarely(&self, cell: usize, first: usize, e: f32, p: f32) -> Option<Settled<'_>> {
        self.extra[cell]
            .iter()
            .filter(|&&index| index != NO_PIECE)
            .find_map(|&index| self.settles(usize::from(index), e, p))
            .or_else(|| {
                let (index, nominal) = self.walk(first, e, p)?;
                let piece = &self.pieces[index];
                let (fit, coefficients) = self.fitted(piece)?;
                Some(Settled {
                    piece,
                    fit,
                    coefficients,
                    nominal,
                })
            })
    }

    /// The baked answer for a direction of the right humerus (any positive
    /// scale: only its angles are read), the twist only if asked; `None`
    /// where the reference must answer.
    #[inline]
    pub(crate) fn evaluate(&self, direction: Vec3, twist: bool) -> Option<Baked> {
        let [e, p] = direction_angles_deg(direction);
        self.evaluate_at(grid_cell(direction), e, p, twist)
    }

    /// [`BakedMap::evaluate`] of four directions, identical to four calls
    /// (every lane computes what the single call's lanes do), located four
    /// at a time ([`locate_four`]).
    #[inline]
    pub(crate) fn evaluate_four(&self, directions: [Vec3; 4], twist: bool) -> [Option<Baked>; 4] {
        locate_four(directions).map(|located| self.evaluate_located(located, twist))
    }

    /// [`BakedMap::evaluate`] of a direction located by [`locate_four`].
    #[inline]
    pub(crate) fn evaluate_located(&self, located: Located, twist: bool) -> Option<Baked> {
        let Located { cell, angles_deg } = located;
        self.evaluate_at(cell, angles_deg[0], angles_deg[1], twist)
    }

    /// The baked answer at the direction angles (e, p) (degrees): elevation
    /// from hanging, plane from the front; `cell` is the direction's
    /// [`grid_cell`].
    #[inline]
    fn evaluate_at(&self, cell: usize, e: f32, p: f32, twist: bool) -> Option<Baked> {
        let [first, second] = self.grid[cell].map(usize::from);
        // Nearly always one of the grid's two candidates holds the answer;
        // otherwise the walk finds the piece that does.
        let settled = self
            .settles(first, e, p)
            .or_else(|| self.settles(second, e, p));
        let Settled {
            piece,
            fit,
            coefficients,
            nominal,
        } = match settled {
            Some(settled) => settled,
            None => self.settle_rarely(cell, first, e, p)?,
        };
        let ([sc, ac, half], chain) = girdle_of(piece, &fit, coefficients, nominal, twist);
        Some(Baked {
            nominal_deg: nominal,
            inside_table: piece.in_table
                | match piece.table_turn {
                    Some(turn) => self.table.holds_turned(nominal, turn),
                    None => self.table.holds(nominal),
                },
            girdle: [sc, ac],
            chain,
            twist: half,
        })
    }

    /// Heap bytes held.
    pub(crate) fn heap_bytes(&self) -> usize {
        self.coefficients.capacity() * std::mem::size_of::<Vec4>()
            + (self.grid.capacity() + self.extra.capacity()) * std::mem::size_of::<[u16; 2]>()
            + self.pieces.capacity() * std::mem::size_of::<Piece>()
            + self.patches.capacity() * std::mem::size_of::<PatchPieces>()
            + self.notes.capacity() * std::mem::size_of::<Option<FitNotes>>()
            + (self.band_tops.capacity() + self.sector_ends.capacity()) * 8
    }

    /// The number of pieces, and how many of them the reference answers.
    pub(crate) fn piece_counts(&self) -> (usize, usize) {
        (
            self.pieces.len(),
            self.pieces.iter().filter(|p| p.fit.is_none()).count(),
        )
    }

    /// The largest girdle fit error on the check points (radians).
    pub(crate) fn worst_error_rad(&self) -> f64 {
        self.notes
            .iter()
            .flatten()
            .map(|notes| notes.girdle_error_rad)
            .fold(0.0, f64::max)
    }

    /// Every piece as the fit report tells of it, in the map's order.
    pub(crate) fn piece_reports(&self) -> Vec<ArmPieceReport> {
        let mut reports = Vec::with_capacity(self.pieces.len());
        for patch in &self.patches {
            let [rows, columns] = patch.splits;
            for a in 0..rows {
                for b in 0..columns {
                    let index = patch.first + a * columns + b;
                    let piece = &self.pieces[index];
                    let [elevation_deg, plane_deg] = piece_bounds(&piece.patch, patch.splits, a, b);
                    let fit = piece.fit.zip(self.notes[index]).map(|(fit, notes)| {
                        let [nominal, girdle, twist] =
                            notes.degrees.map(|[e, p]| (usize::from(e), usize::from(p)));
                        ArmPieceFit {
                            nominal_degrees: nominal,
                            girdle_degrees: girdle,
                            twist_degrees: twist,
                            girdle_error_rad: notes.girdle_error_rad,
                            twist_error_rad: notes.twist_error_rad,
                            // Stage 1's, the girdle's, then the twist's.
                            coefficient_groups: fit.twist_offset + packed_len::<TWIST>(twist),
                        }
                    });
                    reports.push(ArmPieceReport {
                        elevation_deg,
                        plane_deg,
                        band: piece.patch.band.name(),
                        sector: piece.patch.sector.name(),
                        inside_table: piece.in_table,
                        fit,
                    });
                }
            }
        }
        reports
    }
}

/// The extension's patches, band by band, sector by sector.
fn patches_of(extension: &Extension) -> Vec<Patch> {
    let sectors = extension.sectors();
    extension
        .bands()
        .iter()
        .flat_map(|&(band, elevation)| {
            sectors.iter().map(move |&(sector, plane)| Patch {
                band,
                sector,
                elevation_deg: elevation,
                plane_deg: plane,
            })
        })
        .collect()
}

/// A piece's fit that met the tolerances, as found.
#[derive(Clone, Debug)]
struct Found {
    coefficients: Vec<Vec4>,
    fit: Fit,
    notes: FitNotes,
}

/// What the fit report tells of a fitted piece besides where it lies,
/// kept small (the report is built from it on demand): the degree pairs
/// (elevation, plane) of stage 1, the girdle and the twist, and the worst
/// errors on the check points (radians).
#[derive(Clone, Copy, Debug, PartialEq)]
struct FitNotes {
    degrees: [[u8; 2]; 3],
    girdle_error_rad: f64,
    twist_error_rad: f64,
}

impl FitNotes {
    fn new(degrees: [(usize, usize); 3], (girdle_error_rad, twist_error_rad): (f64, f64)) -> Self {
        FitNotes {
            degrees: degrees.map(|(e, p)| [e as u8, p as u8]),
            girdle_error_rad,
            twist_error_rad,
        }
    }
}

/// A patch's pieces as fitted, before they join the map: the uniform split
/// and, per piece, its fit if one met the tolerances.
type FittedPieces = Vec<(Piece, Option<Found>)>;

/// The nominal bounds (elevation, plane) of part (`a`, `b`) of a patch
/// split uniformly into `splits`.
fn piece_bounds(patch: &Patch, splits: [usize; 2], a: usize, b: usize) -> [[f64; 2]; 2] {
    let part = |[low, high]: [f64; 2], k: usize, n: usize| {
        [
            low + (high - low) * k as f64 / n as f64,
            low + (high - low) * (k + 1) as f64 / n as f64,
        ]
    };
    [
        part(patch.elevation_deg, a, splits[0]),
        part(patch.plane_deg, b, splits[1]),
    ]
}

/// One patch's fit, ready for [`BakedMap::add_patch`].
struct FittedPatch {
    splits: [usize; 2],
    pieces: FittedPieces,
}

/// Every patch fitted, exactly as fitting them one after another under the
/// shared piece budget would: first all at once on up to `threads` threads
/// without the budget (each patch's fit depends on nothing else), which
/// gives the same pieces wherever the budget would not have stopped a
/// split; from the first patch where it would have, one after another with
/// it.
fn fit_patches<S: CellSource + Send + Sync + 'static>(
    extension: &Arc<Extension>,
    source: &Arc<S>,
    patches: &Arc<[Patch]>,
    budget: usize,
    threads: usize,
) -> Vec<FittedPatch> {
    let mut fitted = {
        let (extension, source, patches) = (extension.clone(), source.clone(), patches.clone());
        map_indices(patches.len(), threads, move |index| {
            fit_patch(&extension, source.as_ref(), patches[index], 0, usize::MAX)
        })
    };
    let mut before = 0;
    for index in 0..fitted.len() {
        // A patch of n > 1 pieces split last from n/2 to n, which the
        // budget allows when the pieces before it and its n fit in it (and
        // then its earlier, smaller splits too).
        let count = fitted[index].pieces.len();
        if count > 1 && before + count > budget {
            fitted.truncate(index);
            for &patch in &patches[index..] {
                let patch = fit_patch(extension, source.as_ref(), patch, before, budget);
                before += patch.pieces.len();
                fitted.push(patch);
            }
            break;
        }
        before += count;
    }
    fitted
}

/// Fits a patch, split until every part meets the tolerances (or the splits
/// or the budget run out, or splitting cannot help: the parts that miss are
/// left to the reference). `pieces_before` is how many pieces the map holds
/// already, counted against `budget`.
fn fit_patch(
    extension: &Extension,
    source: &impl CellSource,
    patch: Patch,
    pieces_before: usize,
    budget: usize,
) -> FittedPatch {
    let mut splits = [1usize, 1usize];
    loop {
        let mut fitted = Vec::new();
        let mut all = true;
        let mut hopeless = false;
        for a in 0..splits[0] {
            for b in 0..splits[1] {
                let [elevation, plane] = piece_bounds(&patch, splits, a, b);
                let (piece, fit, miss) = fit_piece(extension, source, patch, elevation, plane);
                all &= fit.is_some();
                hopeless |= fit.is_none() && miss > HOPELESS;
                fitted.push((piece, fit));
            }
        }
        let can_split = (splits[0] * 2 <= MAX_SPLITS || splits[1] * 2 <= MAX_SPLITS)
            && pieces_before.saturating_add(2 * splits[0] * splits[1]) <= budget;
        if all || hopeless || !can_split {
            return FittedPatch {
                splits,
                pieces: fitted,
            };
        }
        // Split the longer side (planes count at a quarter: they span more).
        let [e0, e1] = patch.elevation_deg;
        let [p0, p1] = patch.plane_deg;
        let elevation_part = (e1 - e0) / splits[0] as f64;
        let plane_part = (p1 - p0) / splits[1] as f64 / 4.0;
        if (elevation_part >= plane_part && splits[0] * 2 <= MAX_SPLITS)
            || splits[1] * 2 > MAX_SPLITS
        {
            splits[0] *= 2;
        } else {
            splits[1] *= 2;
        }
    }
}

/// Stage 1: the nominal (θ, ψ) at direction elevation `e` and plane
/// `local` from the piece's centre.
#[inline(always)]
fn nominal_of(piece: &Piece, fit: &Fit, coefficients: &[Vec4], e: f32, local: f32) -> [f32; 2] {
    let (u, v) = affine(piece.centre, piece.matrix, e, local);
    let n = (fit.nominal)(coefficients, u, v);
    [piece.base[0] + n[0], piece.base[1] + n[1]]
}

/// Stage 2: SC, AC (not normalised) and the twist's half-angle vector (as the y and w
/// of a quaternion, only when asked; identity otherwise) at nominal (θ, ψ);
/// `coefficients` start with the piece's (stage 1's first).
#[inline(always)]
fn girdle_of(
    piece: &Piece,
    fit: &Fit,
    coefficients: &[Vec4],
    nominal: [f32; 2],
    twist: bool,
) -> ([Quat; 3], Quat) {
    let (s, t) = stage_two_input(piece, nominal);
    let b = &piece.base;
    let g = (fit.girdle)(&coefficients[fit.girdle_offset..], s, t);
    // Four lanes at a time (written lane by lane, the compiler kept SC's
    // four sums apart).
    let quaternion = |k: usize| {
        Quat::from_vec4(Vec4::from_slice(&b[2 + k..6 + k]) + Vec4::from_slice(&g[k..k + 4]))
    };
    let (sc, ac) = (quaternion(0), quaternion(4));
    let chain = sc * ac;
    let half = if twist {
        let h = (fit.twist)(&coefficients[fit.twist_offset..], s, t);
        Quat::from_xyzw(0.0, b[11] + h[1], 0.0, b[10] + h[0])
    } else {
        Quat::IDENTITY
    };
    ([sc, ac, half], chain)
}

/// Stage 2's input for nominal angles: less the piece's centre, scaled to
/// [−1, 1] on the piece (the fits are fitted on exactly these values).
#[inline(always)]
fn stage_two_input(piece: &Piece, [theta, psi]: [f32; 2]) -> (f32, f32) {
    (
        (theta - piece.nominal.centre[0]) * piece.nominal_scale[0],
        (psi - piece.nominal.centre[1]) * piece.nominal_scale[1],
    )
}

/// A direction's plane `p` from a piece's centre, wrapped into (−180, 180]:
/// what the piece's reach and its stage 1 read (computed once for both).
#[inline(always)]
fn plane_from_centre(piece: &Piece, p: f32) -> f32 {
    wrap_half_turn(p - piece.centre[1])
}

/// Whether a piece's polynomials reach direction elevation `e` and plane
/// `local` from the piece's centre ([`plane_from_centre`]).
#[inline]
fn reaches(piece: &Piece, e: f32, local: f32) -> bool {
    let r = piece.reach;
    (e >= r[0]) & (e <= r[1]) & (local >= r[2]) & (local <= r[3])
}

/// The affine input map of a piece, at elevation `e` and plane `local`
/// from its centre.
#[inline(always)]
fn affine(centre: [f32; 2], m: [[f32; 2]; 2], e: f32, local: f32) -> (f32, f32) {
    let de = e - centre[0];
    (
        m[0][0] * de + m[0][1] * local,
        m[1][0] * de + m[1][1] * local,
    )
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

/// The targets of a stage: outputs `from..from + count` minus the base, per sample.
fn targets(samples: &[Point], base: &[f32; OUTPUTS], from: usize, count: usize) -> Vec<Vec<f64>> {
    samples
        .iter()
        .map(|s| {
            (from..from + count)
                .map(|k| s.outputs[k] - f64::from(base[k]))
                .collect()
        })
        .collect()
}

/// Samples one piece of a patch, fits its two stages with the cheapest
/// degrees that meet the tolerances on the check points, and returns the
/// piece with its coefficients, degrees and worst girdle error, or without
/// them when none does.
/// The third value says by how much the best attempt missed (its worst
/// error found over its tolerance; 0 when a fit succeeded).
#[allow(clippy::type_complexity)]
fn fit_piece(
    extension: &Extension,
    source: &impl CellSource,
    patch: Patch,
    elevation_deg: [f64; 2],
    plane_deg: [f64; 2],
) -> (Piece, Option<Found>, f64) {
    let [e0, e1] = elevation_deg;
    let [p0, p1] = plane_deg;
    let margin_e = (e1 - e0) * MARGIN;
    let margin_p = (p1 - p0) * MARGIN;
    // Samples from the patch's own formula, also beyond its bounds.
    let at = |theta: f64, psi: f64, reference: Option<&[f64; OUTPUTS]>| -> Point {
        let sample = extension.sample(source, &patch, theta, psi);
        let twist_half = sample.twist / 2.0;
        let mut girdle = sample.girdle;
        let mut half = DQuat::from_xyzw(0.0, twist_half.sin(), 0.0, twist_half.cos());
        if let Some(r) = reference {
            for (k, q) in girdle.iter_mut().enumerate() {
                let base = DQuat::from_xyzw(r[2 + 4 * k], r[3 + 4 * k], r[4 + 4 * k], r[5 + 4 * k]);
                *q = align_hemisphere(base, *q);
            }
            half = align_hemisphere(DQuat::from_xyzw(0.0, r[11], 0.0, r[10]), half);
        }
        let mut outputs = [0.0; OUTPUTS];
        outputs[0] = theta;
        outputs[1] = psi;
        for (k, q) in girdle.iter().enumerate() {
            outputs[2 + 4 * k..6 + 4 * k].copy_from_slice(&q.to_array());
        }
        outputs[10] = half.w;
        outputs[11] = half.y;
        Point {
            e: theta + sample.elevation_offset,
            p: psi + sample.plane_offset,
            outputs,
        }
    };
    let middle = at((e0 + e1) / 2.0, (p0 + p1) / 2.0, None);
    let reference = middle.outputs;
    let fit_e = lobatto(
        (e0 - margin_e).max(0.0),
        (e1 + margin_e).min(180.0),
        FIT_SAMPLES[0],
    );
    let fit_p = lobatto(p0 - margin_p, p1 + margin_p, FIT_SAMPLES[1]);
    let mut samples = Vec::with_capacity(fit_e.len() * fit_p.len());
    for &theta in &fit_e {
        for &psi in &fit_p {
            samples.push(at(theta, psi, Some(&reference)));
        }
    }
    // Check points: between the samples, inside the piece itself.
    let mut checks = Vec::new();
    let check_e = lobatto(e0, e1, FIT_SAMPLES[0] + 1);
    let check_p = lobatto(p0, p1, FIT_SAMPLES[1] + 1);
    for window_e in check_e.windows(2) {
        for window_p in check_p.windows(2) {
            let theta = (window_e[0] + window_e[1]) / 2.0;
            let psi = (window_p[0] + window_p[1]) / 2.0;
            checks.push(at(theta, psi, Some(&reference)));
        }
    }
    // Stage 1's inputs: an affine map from the direction's angles (around
    // the middle's) to the nominal rectangle's [−1, 1]², by least squares.
    let centre = [middle.e as f32, wrap_angle(middle.p, 180.0) as f32];
    let mut normal = [[0.0f64; 3]; 3];
    let mut right = [[0.0f64; 2]; 3];
    for s in samples.iter() {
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
    let matrix = solve_3x3(normal, right)
        .map(|m| {
            [
                [m[0][0] as f32, m[1][0] as f32],
                [m[0][1] as f32, m[1][1] as f32],
            ]
        })
        .unwrap_or([
            [2.0 / (e1 - e0).max(1e-9) as f32, 0.0],
            [0.0, 2.0 / (p1 - p0).max(1e-9) as f32],
        ]);
    let base = reference.map(|v| v as f32);
    let mut reach = [f32::MAX, f32::MIN, f32::MAX, f32::MIN];
    for s in samples.iter().chain(&checks) {
        let local = wrap_angle(s.p - f64::from(centre[1]), 180.0) as f32;
        reach = [
            reach[0].min(s.e as f32),
            reach[1].max(s.e as f32),
            reach[2].min(local),
            reach[3].max(local),
        ];
    }
    let reach = [
        reach[0] - REACH_SLACK_DEG,
        reach[1] + REACH_SLACK_DEG,
        reach[2] - REACH_SLACK_DEG,
        reach[3] + REACH_SLACK_DEG,
    ];
    let piece = Piece {
        patch,
        nominal: NominalRectangle::new(elevation_deg, plane_deg, MEMBERSHIP_MARGIN_DEG),
        centre,
        matrix,
        reach,
        nominal_scale: [
            (2.0 / (e1 - e0).max(1e-9)) as f32,
            (2.0 / (p1 - p0).max(1e-9)) as f32,
        ],
        base,
        fit: None,
        in_table: patch.inside_table(),
        // Set when the piece joins the map, which knows the table.
        table_turn: None,
    };
    // The run time's own arithmetic from the f32 angles.
    let stage_one_inputs = |points: &[Point]| -> Vec<(f32, f32)> {
        points
            .iter()
            .map(|s| {
                let local = plane_from_centre(&piece, wrap_angle(s.p, 180.0) as f32);
                affine(piece.centre, piece.matrix, s.e as f32, local)
            })
            .collect()
    };
    let (sample_inputs, check_inputs) = (stage_one_inputs(&samples), stage_one_inputs(&checks));
    let equations = NormalEquations::new(&sample_inputs, &targets(&samples, &base, 0, NOMINAL));
    // A stage 1 of `degrees`: its packed coefficients, kernel and worst (θ, ψ)
    // error on the check points (degrees).
    let stage_one = |degrees: (usize, usize)| {
        if samples.len() < 2 * terms(degrees) {
            return None;
        }
        let coefficients = pack::<NOMINAL>(&equations.solve(degrees)?, degrees);
        let nominal = kernel::<NOMINAL>(degrees)?;
        let worst = checks
            .iter()
            .zip(&check_inputs)
            .map(|(s, &(u, v))| {
                let n = nominal(&coefficients, u, v);
                (f64::from(base[0] + n[0]) - s.outputs[0])
                    .abs()
                    .max((f64::from(base[1] + n[1]) - s.outputs[1]).abs())
            })
            .fold(0.0f64, f64::max);
        Some((coefficients, nominal, worst))
    };
    // First the two richest degree pairs: where even they miss by more than
    // HOPELESS (the direction map folds, or bends too fast), no cheaper fit
    // and no split will do, and the piece goes to the reference at once.
    let probe_miss = DEGREES[DEGREES.len() - 2..]
        .iter()
        .filter_map(|&degrees| stage_one(degrees))
        .map(|(_, _, worst)| worst / NOMINAL_TOLERANCE_DEG)
        .fold(f64::INFINITY, f64::min);
    if probe_miss > HOPELESS {
        return (piece, None, probe_miss);
    }
    // A stage 1's (θ, ψ) at the given inputs (u, v).
    let at_stage_one =
        |nominal: Kernel<NOMINAL>, coefficients: &[Vec4], inputs: &[(f32, f32)]| -> Vec<[f32; 2]> {
            inputs
                .iter()
                .map(|&(u, v)| {
                    let n = nominal(coefficients, u, v);
                    [base[0] + n[0], base[1] + n[1]]
                })
                .collect()
        };
    // The exact rotations at the check points: SC, AC and the twist's half
    // angle (about y).
    let exact: Vec<[DQuat; 3]> = checks
        .iter()
        .map(|s| {
            let o = &s.outputs;
            [
                DQuat::from_xyzw(o[2], o[3], o[4], o[5]),
                DQuat::from_xyzw(o[6], o[7], o[8], o[9]),
                DQuat::from_xyzw(0.0, o[11], 0.0, o[10]),
            ]
        })
        .collect();
    // The worst girdle and twist errors (radians) of the run time's stage 2
    // at the check points, from the given (θ, ψ) there.
    let girdle_errors = |fit: &Fit, coefficients: &[Vec4], nominals: &[[f32; 2]]| {
        // The tangent of half the angle between two rotations (any scale),
        // which grows with the angle: one arctangent per call, not per point.
        let tan_half = |a: Quat, b: DQuat| {
            let relative = a.as_dquat().conjugate() * b;
            relative.xyz().length() / relative.w.abs()
        };
        let mut worst = (0.0f64, 0.0f64);
        for (exact, &n) in exact.iter().zip(nominals) {
            let ([sc, ac, half], _) = girdle_of(&piece, fit, coefficients, n, true);
            // Unit, as the run time's poses give them.
            let girdle = tan_half(sc.normalize(), exact[0]).max(tan_half(ac.normalize(), exact[1]));
            worst = (worst.0.max(girdle), worst.1.max(tan_half(half, exact[2])));
        }
        (2.0 * worst.0.atan(), 2.0 * worst.1.atan())
    };
    // Stage 2's least-squares solution (girdle and twist per term), packed:
    // the girdle's part, and the twist's.
    let part = |girdle_and_twist: &[f32], degrees: (usize, usize), twist: bool| -> Vec<Vec4> {
        let outputs = if twist {
            GIRDLE..GIRDLE + TWIST
        } else {
            0..GIRDLE
        };
        let values: Vec<f32> = girdle_and_twist
            .chunks_exact(GIRDLE + TWIST)
            .flat_map(|term| term[outputs.clone()].iter().copied())
            .collect();
        if twist {
            pack::<TWIST>(&values, degrees)
        } else {
            pack::<GIRDLE>(&values, degrees)
        }
    };
    let within = |(girdle, twist): (f64, f64), share: f64| {
        girdle <= share * GIRDLE_TOLERANCE_RAD && twist <= share * TWIST_TOLERANCE_RAD
    };

    // Stage 2 first, on samples of the piece itself at their exact (θ, ψ),
    // where the girdle is as smooth as the table's interpolation (a cubic
    // each way fits most table cells), within EXACT_SHARE of the
    // tolerances; then the cheapest stage 1 whose answers keep the run
    // time's whole path within them.
    let exact_fit = 'exact: {
        let own_e = lobatto(e0, e1, FIT_SAMPLES[0]);
        let own_p = lobatto(p0, p1, FIT_SAMPLES[1]);
        let own: Vec<Point> = own_e
            .iter()
            .flat_map(|&theta| own_p.iter().map(move |&psi| (theta, psi)))
            .map(|(theta, psi)| at(theta, psi, Some(&reference)))
            .collect();
        let exact_nominal = |s: &Point| [s.outputs[0] as f32, s.outputs[1] as f32];
        let inputs: Vec<(f32, f32)> = own
            .iter()
            .map(|s| stage_two_input(&piece, exact_nominal(s)))
            .collect();
        let equations =
            NormalEquations::new(&inputs, &targets(&own, &base, NOMINAL, GIRDLE + TWIST));
        let check_exact: Vec<[f32; 2]> = checks.iter().map(exact_nominal).collect();
        // Stage 2 alone, after a stage 1 of zeros (replaced below): the
        // cheapest girdle and the cheapest twist, each within its share.
        let placeholder = DEGREES[0];
        let (mut girdle_part, mut twist_part) = (None, None);
        for degrees in DEGREES {
            if own.len() < 2 * terms(degrees) {
                continue;
            }
            let (Some(girdle_and_twist), Some(fit)) = (
                equations.solve(degrees),
                Fit::new(placeholder, degrees, degrees),
            ) else {
                continue;
            };
            let (girdle, twist) = (
                part(&girdle_and_twist, degrees, false),
                part(&girdle_and_twist, degrees, true),
            );
            let mut coefficients = vec![Vec4::ZERO; packed_len::<NOMINAL>(placeholder)];
            coefficients.extend(&girdle);
            coefficients.extend(&twist);
            let errors = girdle_errors(&fit, &coefficients, &check_exact);
            if girdle_part.is_none() && errors.0 <= EXACT_SHARE * GIRDLE_TOLERANCE_RAD {
                girdle_part = Some((girdle, degrees));
            }
            if twist_part.is_none() && errors.1 <= EXACT_SHARE * TWIST_TOLERANCE_RAD {
                twist_part = Some((twist, degrees));
            }
            if girdle_part.is_some() && twist_part.is_some() {
                break;
            }
        }
        let (Some((girdle_packed, girdle_degrees)), Some((twist_packed, twist_degrees))) =
            (girdle_part, twist_part)
        else {
            break 'exact None;
        };
        for degrees in DEGREES {
            let Some((mut coefficients, nominal, worst)) = stage_one(degrees) else {
                continue;
            };
            if worst > NOMINAL_TOLERANCE_DEG {
                continue;
            }
            let Some(fit) = Fit::new(degrees, girdle_degrees, twist_degrees) else {
                continue;
            };
            let nominals = at_stage_one(nominal, &coefficients, &check_inputs);
            coefficients.extend(&girdle_packed);
            coefficients.extend(&twist_packed);
            let errors = girdle_errors(&fit, &coefficients, &nominals);
            if within(errors, 1.0) {
                break 'exact Some(Found {
                    coefficients,
                    fit,
                    notes: FitNotes::new([degrees, girdle_degrees, twist_degrees], errors),
                });
            }
        }
        None
    };
    if let Some(found) = exact_fit {
        return (piece, Some(found), 0.0);
    }

    // Otherwise the cheapest stage 1 within its tolerance, and stage 2 on
    // its own answers over the samples, which absorbs stage 1's error (at
    // higher degrees).
    let mut best_miss = f64::INFINITY;
    let mut stage_one_fit = None;
    for degrees in DEGREES {
        let Some((coefficients, nominal, worst)) = stage_one(degrees) else {
            continue;
        };
        if worst <= NOMINAL_TOLERANCE_DEG {
            stage_one_fit = Some((coefficients, degrees, nominal));
            break;
        }
        best_miss = best_miss.min(worst / NOMINAL_TOLERANCE_DEG);
    }
    let Some((nominal_coefficients, nominal_degrees, nominal)) = stage_one_fit else {
        return (piece, None, best_miss);
    };
    best_miss = f64::INFINITY;
    let check_nominals = at_stage_one(nominal, &nominal_coefficients, &check_inputs);
    let sample_nominal: Vec<(f32, f32)> =
        at_stage_one(nominal, &nominal_coefficients, &sample_inputs)
            .into_iter()
            .map(|n| stage_two_input(&piece, n))
            .collect();
    let equations = NormalEquations::new(
        &sample_nominal,
        &targets(&samples, &base, NOMINAL, GIRDLE + TWIST),
    );
    for degrees in DEGREES {
        if samples.len() < 2 * terms(degrees) {
            continue;
        }
        let (Some(girdle_and_twist), Some(fit)) = (
            equations.solve(degrees),
            Fit::new(nominal_degrees, degrees, degrees),
        ) else {
            continue;
        };
        let mut coefficients = nominal_coefficients.clone();
        coefficients.extend(part(&girdle_and_twist, degrees, false));
        coefficients.extend(part(&girdle_and_twist, degrees, true));
        // The check: the run time's own computation, in f32.
        let errors = girdle_errors(&fit, &coefficients, &check_nominals);
        if within(errors, 1.0) {
            let found = Found {
                coefficients,
                fit,
                notes: FitNotes::new([nominal_degrees, degrees, degrees], errors),
            };
            return (piece, Some(found), 0.0);
        }
        best_miss =
            best_miss.min((errors.0 / GIRDLE_TOLERANCE_RAD).max(errors.1 / TWIST_TOLERANCE_RAD));
    }
    (piece, None, best_miss)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::interpolation::Interpolation;
    use crate::paper::PaperModel;
    use crate::table::MotionTable;

    /// The parallel build gives the pieces the one-by-one build gives, on
    /// any number of threads, with a budget that never binds and with one
    /// that stops splits part of the way (the fallback from there on).
    #[test]
    fn patches_fit_in_parallel_as_one_after_another() {
        // 3 planes by 19 elevations, angles linear in the knots: narrow cells.
        let table = MotionTable::parse(&crate::synthetic_table::table(3, 19, false)).unwrap();
        let paper = PaperModel::new(table, Interpolation::SeedSquad);
        let extension = Extension::new(&paper);
        // Patches of this table's extension that split in two (14, 34) and
        // in eight (102), with unsplit ones between (asserted below).
        let all = patches_of(&extension);
        let patches: Vec<Patch> = [13, 14, 15, 34, 102].iter().map(|&i| all[i]).collect();
        let one_by_one = |budget: usize| {
            let mut before = 0;
            patches
                .iter()
                .map(|&patch| {
                    let fitted = fit_patch(&extension, &paper, patch, before, budget);
                    before += fitted.pieces.len();
                    fitted
                })
                .collect::<Vec<_>>()
        };
        let summary = |fitted: &[FittedPatch]| -> Vec<_> {
            fitted
                .iter()
                .map(|patch| {
                    let pieces: Vec<_> = patch
                        .pieces
                        .iter()
                        .map(|(piece, fit)| {
                            let fit = fit
                                .as_ref()
                                .map(|f| (f.coefficients.clone(), f.fit.girdle_offset, f.notes));
                            (piece.centre, fit)
                        })
                        .collect();
                    (patch.splits, pieces)
                })
                .collect()
        };
        let total = |fitted: &[FittedPatch]| fitted.iter().map(|p| p.pieces.len()).sum::<usize>();
        let unlimited = total(&one_by_one(usize::MAX));
        assert!(
            unlimited > patches.len() + 2,
            "some patches split: {unlimited}"
        );
        // 8: the last patch stops at two pieces instead of eight.
        for budget in [usize::MAX, 8] {
            let expected = one_by_one(budget);
            for threads in [1, 2, 3] {
                let fitted = fit_patches(
                    &Arc::new(extension.clone()),
                    &Arc::new(paper.clone()),
                    &Arc::from(patches.as_slice()),
                    budget,
                    threads,
                );
                assert!(
                    summary(&fitted) == summary(&expected),
                    "budget {budget}, {threads} threads"
                );
            }
            if budget != usize::MAX {
                assert!(total(&expected) < unlimited, "the small budget binds");
            }
        }
    }

    /// The table test in each piece's own turn agrees with the wrapped one
    /// on a grid over the piece's rectangle (membership margin and edges
    /// included), on the shipped table and a synthetic one; only pieces too
    /// wide for one turn keep the wrapped test. Both outcomes occur, and so
    /// do turns other than zero (the pieces behind the back).
    #[test]
    fn the_table_test_in_each_pieces_turn_is_the_wrapped_one() {
        let tables = [
            MotionTable::embedded().unwrap(),
            MotionTable::parse(&crate::synthetic_table::table(3, 4, false)).unwrap(),
        ];
        for table in tables {
            let paper = PaperModel::new(table, Interpolation::SeedSquad);
            let extension = Arc::new(Extension::new(&paper));
            let map = BakedMap::new(&extension, Arc::new(paper), 1e-3);
            let (mut inside, mut outside, mut turned) = (0, 0, 0);
            for piece in &map.pieces {
                let Some(turn) = piece.table_turn else {
                    continue;
                };
                turned += usize::from(turn != 0.0);
                let NominalRectangle {
                    centre,
                    half_extent,
                } = piece.nominal;
                for i in 0..=20 {
                    for j in 0..=20 {
                        let at = |k: usize, axis: usize| {
                            centre[axis] + half_extent[axis] * (k as f32 / 10.0 - 1.0)
                        };
                        let nominal = [at(i, 0), at(j, 1)];
                        let wrapped = map.table.holds(nominal);
                        assert_eq!(
                            map.table.holds_turned(nominal, turn),
                            wrapped,
                            "{nominal:?} on {:?}",
                            piece.patch
                        );
                        inside += usize::from(wrapped);
                        outside += usize::from(!wrapped);
                    }
                }
            }
            assert!(
                inside > 0 && outside > 0 && turned > 0,
                "{inside} {outside} {turned}"
            );
        }
        // Answers given a turn away (the pieces of these tables that meet
        // the table's edges share its turn, so the turn itself is tested
        // here): around both plane edges, a turn up or down.
        let table = NominalRectangle::new([30.0, 120.0], [-20.0, 160.0], 1e-3);
        for k in 0..=400 {
            let psi = -30.0 + k as f32 * 0.5;
            for (theta, m) in [(50.0, 1.0), (60.0, -1.0), (150.0, 1.0)] {
                assert_eq!(
                    table.holds_turned([theta, psi + 360.0 * m], -360.0 * m),
                    table.holds([theta, psi]),
                    "{theta} {psi} {m}"
                );
            }
        }
    }

    /// The grid's chart and its inverse agree at every cell's centre (for
    /// directions of any scale), each centre lies in its own cell, the turn
    /// grows with the plane angle all the way round, and the arm straight
    /// down or up lies in the front's column, where the angles give plane 0.
    #[test]
    fn the_grid_chart_inverts_and_names_its_cells() {
        for row in 0..GRID_ROWS {
            for column in 0..GRID_COLUMNS {
                let height = -1.0 + (row as f64 + 0.5) * 2.0 / GRID_ROWS as f64;
                let turn = (column as f64 + 0.5) * 4.0 / GRID_COLUMNS as f64;
                let direction = chart_direction(height, turn);
                for scale in [1e-3, 1.0, 3.7e3] {
                    let [h, t] = grid_chart(direction * scale);
                    assert!((f64::from(h) - height).abs() < 1e-6, "{row} {column}");
                    assert!((f64::from(t) - turn).abs() < 1e-6, "{row} {column}");
                }
                assert_eq!(grid_cell(direction), row * GRID_COLUMNS + column);
            }
        }
        let mut last = f32::NEG_INFINITY;
        for k in 0..3600 {
            let plane = (-180.0 + 0.1 * k as f32 + 0.05).to_radians();
            let [_, turn] = grid_chart(Vec3::new(plane.sin(), -0.3, plane.cos()));
            assert!(turn > last, "{k}");
            last = turn;
        }
        for scale in [1e-3, 1.0, 1e3] {
            assert_eq!(grid_cell(Vec3::new(0.0, -scale, 0.0)), GRID_COLUMNS / 2);
            assert_eq!(
                grid_cell(Vec3::new(0.0, scale, -0.0)),
                (GRID_ROWS - 1) * GRID_COLUMNS + GRID_COLUMNS / 2
            );
            assert_eq!(direction_angles_deg(Vec3::new(0.0, -scale, 0.0))[1], 0.0);
        }
    }

    /// A cell's candidates hold nearly every direction in it: over the
    /// data chain's humeri and uniformly random directions, the first two
    /// hold most, the extra ones nearly all the rest, and the walk is all
    /// but never needed (0.005% and 0.003% measured on the shipped table;
    /// without the extra candidates it was 1.6% and 0.5%).
    #[test]
    fn the_grid_names_the_pieces_that_hold_its_directions() {
        let table = MotionTable::embedded().unwrap();
        let paper = PaperModel::new(table, Interpolation::SeedSquad);
        let extension = Arc::new(Extension::new(&paper));
        let map = BakedMap::new(&extension, Arc::new(paper.clone()), 1e-3);
        let mut state = 0x9E37_79B9_7F4A_7C15u64;
        let mut unit = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 11) as f64 / (1u64 << 53) as f64
        };
        for chain in [true, false] {
            // [first, second, an extra one, the walk or none].
            let mut counts = [0usize; 4];
            let count = 100_000;
            for _ in 0..count {
                let direction = if chain {
                    let [sc, ac, gh] = paper.pose(30.0 + 90.0 * unit(), 90.0 * unit());
                    ((sc * ac * gh) * crate::arm::HUMERUS_AXIS).as_vec3()
                } else {
                    let mut axis = || 2.0 * unit() as f32 - 1.0;
                    Vec3::new(axis(), axis(), axis())
                };
                let [e, p] = direction_angles_deg(direction);
                let cell = grid_cell(direction);
                let [first, second] = map.grid[cell].map(usize::from);
                let holds = |index: usize| map.settles(index, e, p).is_some();
                let extra = map.extra[cell].iter().filter(|&&index| index != NO_PIECE);
                let which = if holds(first) {
                    0
                } else if holds(second) {
                    1
                } else if extra.clone().any(|&index| holds(usize::from(index))) {
                    2
                } else {
                    3
                };
                counts[which] += 1;
            }
            assert!(counts[0] > count / 2, "{chain} {counts:?}");
            assert!(
                counts[2] > 0,
                "the extra candidates answer some: {counts:?}"
            );
            assert!(
                counts[3] * 5_000 <= count,
                "walks at most 0.02%: {chain} {counts:?}"
            );
        }
    }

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

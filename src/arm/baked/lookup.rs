//! The run time: from a direction to the piece that holds its answer (the
//! grid's candidates, rarely a walk), then that piece's two stages.

use super::super::geometry::approximate_atan2_deg_f32x4;
use super::grid::{grid_cell, grid_cells_four, NO_PIECE};
use super::piece::{
    girdle_of, holds, line_aim_of, nominal_at, plane_from_centre, reaches, stage_one, Fit, Piece,
};
use super::BakedMap;
use glam::{Quat, Vec3, Vec4};

/// The piece that holds a direction's answer, as the run time found it:
/// its fit, its coefficients (from stage 1's first) and stage 2's input
/// its stage 1 gave, all kept from the test that settled it rather than
/// looked up again by index (each look-up a bounds check).
#[derive(Clone, Copy)]
struct Settled<'a> {
    /// The piece's index in the map (for what is kept per piece apart
    /// from it).
    index: usize,
    piece: &'a Piece,
    fit: Fit,
    coefficients: &'a [Vec4],
    input: Vec4,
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
    /// The tangent of half the data's twist about the humerus axis (the
    /// rotation (0, tan, 0, 1) about y, not unit), when asked for; 0
    /// otherwise. Not an `Option`: whoever asks knows, and an `Option` of
    /// the twist's rotation made the answer's own `None` a 16-byte pattern,
    /// which callers tested by one wide load over two narrower stores (a
    /// load the processor cannot forward from them, so it waits until they
    /// are written out, on every call).
    pub(crate) twist_tan: f32,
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
pub(super) fn direction_angles_deg(direction: Vec3) -> [f32; 2] {
    let horizontal = (direction.x * direction.x + direction.z * direction.z).sqrt();
    let angles = approximate_atan2_deg_f32x4(
        Vec4::new(horizontal, direction.x, 0.0, 0.0),
        Vec4::new(-direction.y, direction.z, 1.0, 1.0),
    );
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
    let elevation = approximate_atan2_deg_f32x4(horizontal, -y);
    let plane = approximate_atan2_deg_f32x4(x, z);
    let cells = grid_cells_four(x, y, z);
    std::array::from_fn(|k| Located {
        cell: cells[k],
        angles_deg: [elevation[k], plane[k]],
    })
}

/// The piece that holds the answer at (e, p) in grid cell `cell`, as a
/// [`Settled`], or a `return None` from the function it is written in where
/// none does. Nearly always one of the cell's two candidates holds the
/// answer; otherwise its extra candidates or the walk find the piece that
/// does. A macro, written out in `evaluate_at` and `line_aim_at` alike:
/// through one helper function (by `or_else` or by a match) arm calls took
/// 3% longer through the C ABI (for 3 instructions more per call).
macro_rules! settled_at {
    ($map:ident, $cell:ident, $e:ident, $p:ident) => {{
        let [first, second] = $map.grid[$cell].map(usize::from);
        // A match, not `Option::or_else`: the compiler left that closure's
        // call out of line in some callers (direction batches 18-33%
        // slower there).
        let settled = match $map.settles(first, $e, $p) {
            Some(settled) => Some(settled),
            None => $map.settles(second, $e, $p),
        };
        match settled {
            Some(settled) => settled,
            None => $map.settle_rarely($cell, first, $e, $p)?,
        }
    }};
}

/// The baked lookup's one body, compiled as two functions that differ only
/// in their inlining (see [`BakedMap::evaluate_at_inlined`]).
macro_rules! evaluate_at {
    ($(#[$attribute:meta])* fn $name:ident) => {
        $(#[$attribute])*
        fn $name(&self, cell: usize, e: f32, p: f32, twist: bool) -> Option<Baked> {
            let Settled {
                piece,
                fit,
                coefficients,
                input,
                ..
            } = settled_at!(self, cell, e, p);
            let ([sc, ac], twist_tan, chain) = girdle_of(piece, &fit, coefficients, input, twist);
            let (nominal_deg, inside_table) = self.nominal(piece, input);
            Some(Baked {
                nominal_deg,
                inside_table,
                girdle: [sc, ac],
                chain,
                twist_tan,
            })
        }
    };
}

/// The rig's lookup of the clavicle line's aim, one body compiled as two
/// functions that differ only in their inlining (see
/// [`BakedMap::line_aim_at_inlined`]), as [`evaluate_at!`] is.
macro_rules! line_aim_at {
    ($(#[$attribute:meta])* fn $name:ident) => {
        $(#[$attribute])*
        fn $name(&self, cell: usize, e: f32, p: f32) -> Option<BakedAim> {
            let Settled {
                index,
                piece,
                input,
                ..
            } = settled_at!(self, cell, e, p);
            let aim = line_aim_of(
                self.aim_fits[index].as_ref()?,
                &self.aim_coefficients,
                input,
            );
            let (nominal_deg, inside_table) = self.nominal(piece, input);
            Some(BakedAim {
                nominal_deg,
                inside_table,
                aim,
            })
        }
    };
}

impl BakedMap {
    /// A candidate piece's stage-2 input at (e, p) when the piece has a fit
    /// that reaches (e, p) and holds the answer there.
    #[inline(always)]
    fn settles(&self, index: usize, e: f32, p: f32) -> Option<Settled<'_>> {
        let piece = &self.pieces[index];
        let (fit, coefficients, input) = self.stage_one_at(piece, e, p)?;
        holds(piece, input).then_some(Settled {
            index,
            piece,
            fit,
            coefficients,
            input,
        })
    }

    /// A piece's fit, its coefficients and its stage 1's answer (stage 2's
    /// input) at (e, p), when the piece has a fit that reaches (e, p).
    #[inline(always)]
    fn stage_one_at(&self, piece: &Piece, e: f32, p: f32) -> Option<(Fit, &[Vec4], Vec4)> {
        let local = plane_from_centre(piece, p);
        if !reaches(piece, e, local) {
            return None;
        }
        let (fit, coefficients) = self.fitted(piece)?;
        Some((
            fit,
            coefficients,
            stage_one(piece, &fit, coefficients, e, local),
        ))
    }

    /// A piece's fit and its coefficients (from stage 1's first), if it
    /// has one.
    #[inline(always)]
    fn fitted<'a>(&'a self, piece: &Piece) -> Option<(Fit, &'a [Vec4])> {
        let fit = piece.fit?;
        Some((fit, &self.coefficients[fit.offset..]))
    }

    /// From a candidate piece to the one whose (θ, ψ) it holds, with its
    /// stage-2 input there; `None` when the walk does not settle or lands on
    /// a piece without a fit.
    #[cold]
    #[inline(never)]
    pub(super) fn walk(&self, start: usize, e: f32, p: f32) -> Option<(usize, Vec4)> {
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
            let (_, _, input) = self.stage_one_at(piece, e, p)?;
            if holds(piece, input) {
                return Some((current, input));
            }
            let [theta, psi] = nominal_at(piece, input);
            let next = self.piece_at(f64::from(theta), f64::from(psi));
            if next == current {
                return Some((current, input));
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
        self.extra_candidates(cell)
            .iter()
            .filter(|&&index| index != NO_PIECE)
            .find_map(|&index| self.settles(usize::from(index), e, p))
            .or_else(|| {
                let (index, input) = self.walk(first, e, p)?;
                let piece = &self.pieces[index];
                let (fit, coefficients) = self.fitted(piece)?;
                Some(Settled {
                    index,
                    piece,
                    fit,
                    coefficients,
                    input,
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
        self.evaluate_at_inlined(cell, angles_deg[0], angles_deg[1], twist)
    }

    evaluate_at! {
        /// The baked answer at the direction angles (e, p) (degrees):
        /// elevation from hanging, plane from the front; `cell` is the
        /// direction's [`grid_cell`]. A call of its own in single calls:
        /// marked, since the compiler inlines it into the exports once its
        /// grid's cell is a few instructions shorter (singles 13-15% slower,
        /// see [`BakedMap::evaluate_at_inlined`]).
        #[inline(never)]
        fn evaluate_at
    }

    evaluate_at! {
        /// [`BakedMap::evaluate_at`] written into its caller: the batches'
        /// lanes ([`BakedMap::evaluate_located`]), where the lookup inside
        /// the loop over four made arm and direction batches 2-6% faster
        /// (`glm_peer`, three runs alternating with the call). Single calls
        /// keep the call: inlined there, or compiled from this one body
        /// through a wrapper, they took 13-15% longer.
        #[inline(always)]
        fn evaluate_at_inlined
    }

    /// The nominal (θ, ψ) of stage 2's input on a piece, and whether it
    /// lies in the table.
    #[inline(always)]
    fn nominal(&self, piece: &Piece, input: Vec4) -> ([f32; 2], bool) {
        let nominal = nominal_at(piece, input);
        let inside_table = piece.in_table
            | match piece.table_turn {
                Some(turn) => self.table.holds_turned(nominal, turn),
                None => self.table.holds(nominal),
            };
        (nominal, inside_table)
    }

    /// The aim of the clavicle line SC → GH for a direction of the right
    /// humerus (any positive scale), from its polynomial: `None` where the
    /// reference must answer or the piece has no aim polynomial (rig mode
    /// then builds the aim from the girdle).
    #[inline]
    pub(crate) fn line_aim(&self, direction: Vec3) -> Option<BakedAim> {
        let [e, p] = direction_angles_deg(direction);
        self.line_aim_at(grid_cell(direction), e, p)
    }

    /// [`BakedMap::line_aim`] of a direction located by [`locate_four`].
    #[inline]
    pub(crate) fn line_aim_located(&self, located: Located) -> Option<BakedAim> {
        let Located { cell, angles_deg } = located;
        self.line_aim_at_inlined(cell, angles_deg[0], angles_deg[1])
    }

    line_aim_at! {
        /// [`BakedMap::line_aim`] at the direction angles (e, p) of a
        /// direction in grid cell `cell`. A call of its own in single calls:
        /// written into the rig's export, its kernel calls spilled more
        /// registers (25% slower); kept out of line on purpose, since with
        /// a single caller the compiler would inline it there.
        #[inline(never)]
        fn line_aim_at
    }

    line_aim_at! {
        /// [`BakedMap::line_aim_at`] written into its caller: the rig
        /// batches' four lanes ([`BakedMap::line_aim_located`]), as
        /// [`BakedMap::evaluate_at_inlined`] is for arm batches (rig batches
        /// 1-5% faster, `glm_peer`, three runs alternating with the call;
        /// single calls unchanged).
        #[inline(always)]
        fn line_aim_at_inlined
    }
}

/// What the baked map gives rig mode for a direction: the aim of the
/// clavicle line SC → GH ([`line_aim`](crate::arm::line_aim), right side),
/// within its fit of unit length, and where the answer lies.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct BakedAim {
    /// The nominal elevation and plane (degrees).
    pub(crate) nominal_deg: [f32; 2],
    /// Whether the answer lies in the table (as [`Baked::inside_table`]).
    pub(crate) inside_table: bool,
    pub(crate) aim: Quat,
}

#[cfg(test)]
mod tests {
    use super::super::super::extension::Extension;
    use super::*;
    use crate::interpolation::Interpolation;
    use crate::paper::PaperModel;
    use crate::table::MotionTable;
    use std::sync::Arc;

    /// The shipped table's baked map (seed squad), as a solver bakes it.
    fn shipped_map() -> (PaperModel, BakedMap) {
        let table = MotionTable::embedded().unwrap();
        let paper = PaperModel::new(table, Interpolation::SeedSquad);
        let extension = Arc::new(Extension::new(&paper));
        let map = BakedMap::new(&extension, Arc::new(paper.clone()), 1e-3);
        (paper, map)
    }

    /// `count` directions, the data chain's humeri (`chain`) or uniformly
    /// random ones (of lengths up to √3), from a fixed seed.
    fn directions(paper: &PaperModel, chain: bool, count: usize) -> Vec<Vec3> {
        let mut unit = crate::test_stream::unit_stream(0x9E37_79B9_7F4A_7C15);
        (0..count)
            .map(|_| {
                if chain {
                    let [sc, ac, gh] = paper.pose(30.0 + 90.0 * unit(), 90.0 * unit());
                    ((sc * ac * gh) * crate::arm::HUMERUS_AXIS).as_vec3()
                } else {
                    let mut axis = || 2.0 * unit() as f32 - 1.0;
                    Vec3::new(axis(), axis(), axis())
                }
            })
            .collect()
    }

    /// A cell's candidates hold nearly every direction in it: over the
    /// data chain's humeri and uniformly random directions, the first two
    /// hold most, the extra ones nearly all the rest, and the walk is all
    /// but never needed (0.005% and 0.003% measured on the shipped table;
    /// without the extra candidates it was 1.6% and 0.5%). And on the
    /// shipped table, where every piece has its fits, the baked map answers
    /// every direction itself, also those beyond the first two candidates
    /// (left to the reference, they would still be right, only slow, which
    /// no test of the answers sees).
    #[test]
    fn the_grid_names_the_pieces_that_hold_its_directions() {
        let (paper, map) = shipped_map();
        for chain in [true, false] {
            // [first, second, an extra one, the walk or none].
            let mut counts = [0usize; 4];
            let count = 100_000;
            for direction in directions(&paper, chain, count) {
                let [e, p] = direction_angles_deg(direction);
                let cell = grid_cell(direction);
                let [first, second] = map.grid[cell].map(usize::from);
                let holds = |index: usize| map.settles(index, e, p).is_some();
                let extra = map.extra_candidates(cell);
                let extra = extra.iter().filter(|&&index| index != NO_PIECE);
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
                assert!(map.evaluate(direction, false).is_some(), "{direction}");
                assert!(map.evaluate(direction, true).is_some(), "{direction}");
                assert!(map.line_aim(direction).is_some(), "{direction}");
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
}

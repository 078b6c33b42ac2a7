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
//!    table's interpolation, a second polynomial gives SC, AC and the tangent
//!    of half the twist.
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
//!
//! - [`fit`]: the build: each patch fitted piece by piece, split where its
//!   pieces miss;
//! - [`samples`]: a piece's samples and check points, and the piece they
//!   define before its fit;
//! - [`stages`]: a piece's two stages fitted and checked;
//! - [`least_squares`]: the normal equations every degree pair is solved
//!   from;
//! - [`piece`]: one piece: where its polynomials hold, and their evaluation;
//! - [`grid`]: the direction grid and the candidate pieces of its cells;
//! - [`lookup`]: the run time, from a direction to its piece's answer.

mod fit;
mod grid;
mod least_squares;
mod lookup;
mod piece;
mod samples;
mod stages;

pub(crate) use lookup::{locate_four, Baked, BakedAim, Located};

use super::extension::{CellSource, Extension};
use super::kernel::packed_len;
use crate::parallel::{build_threads, unshared};
use crate::report::{ArmPieceFit, ArmPieceReport};
use fit::{fit_patches, patches_of, piece_bounds, FitNotes, FittedPatch, PIECES_PER_PATCH};
use glam::Vec4;
use piece::{AimFit, Fit, NominalRectangle, Piece};
use std::sync::Arc;

/// Outputs of a fit: θ, ψ; SC and AC (x, y, z, w); the tangent of half the
/// twist (one output where its half-angle vector took two: the twist's
/// polynomial in fewer products, four terms to each, and its rotation
/// (0, tan, 0, 1) needs no normalisation of its own); the aim of the
/// clavicle line SC → GH (x, y, z, w), which rig mode reads
/// ([`line_aim`](super::line_aim)).
const NOMINAL: usize = 2;
const GIRDLE: usize = 8;
const TWIST: usize = 1;
const AIM: usize = 4;
/// The outputs fitted as differences from their value at the piece's
/// centre ([`Piece::base`](piece::Piece)): all but the aim, which is fitted
/// as it is (its base would not fit in the piece's four cache lines; its
/// check, in the run time's f32, includes the rounding that leaves).
const OUTPUTS: usize = NOMINAL + GIRDLE + TWIST;
/// Every output a sample holds.
const SAMPLED: usize = OUTPUTS + AIM;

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
    /// Every piece's coefficients, packed ([`pack`](super::kernel::pack)) stage by stage.
    coefficients: Vec<Vec4>,
    /// Per piece, its polynomial for the aim of the clavicle line (`None`
    /// where none met its tolerance, or the piece has no fit), and every
    /// piece's aim coefficients, packed: apart from the pieces and the rest
    /// of the coefficients (see [`AimFit`]).
    aim_fits: Vec<Option<AimFit>>,
    aim_coefficients: Vec<Vec4>,
    /// Two candidate pieces per direction-grid node.
    grid: Vec<[u16; 2]>,
    /// Up to two more ([`NO_PIECE`](grid::NO_PIECE) after the last) for
    /// the nodes where three or four pieces meet in a cell (around the
    /// table's knots), by node index, in order: read only when neither of
    /// the first two holds the answer, so kept apart, out of the way of the
    /// cache lines the first two share, and only for the nodes that have
    /// them (1,184 bytes on the shipped table, where a pair for every node
    /// took 29,524).
    extra: Vec<(u32, [u16; 2])>,
    /// Per piece, what the fit report tells of its fit (`None` where the
    /// reference answers), its worst errors included; never read at run
    /// time.
    notes: Vec<Option<FitNotes>>,
    /// The table's nominal rectangle widened by the edge tolerance.
    table: NominalRectangle,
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
            aim_fits: Vec::new(),
            aim_coefficients: Vec::new(),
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
        map.extra = (0u32..)
            .zip(grid.iter())
            .filter(|(_, &[_, _, c, _])| c != grid::NO_PIECE)
            .map(|(node, &[_, _, c, d])| (node, [c, d]))
            .collect();
        map.coefficients.shrink_to_fit();
        map.aim_coefficients.shrink_to_fit();
        map.aim_fits.shrink_to_fit();
        map.extra.shrink_to_fit();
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
            let notes = fit.as_ref().map(|found| found.notes);
            let mut aim = None;
            if let Some(found) = &fit {
                piece.fit = Some(Fit {
                    offset: self.coefficients.len(),
                    ..found.fit
                });
                self.coefficients.extend(&found.coefficients);
                aim = found.aim.map(|aim| AimFit {
                    offset: self.aim_coefficients.len(),
                    ..aim
                });
                self.aim_coefficients.extend(&found.aim_coefficients);
            }
            self.aim_fits.push(aim);
            self.notes.push(notes);
            self.pieces.push(piece);
        }
    }

    /// Drops the aim polynomial of every piece `keep` refuses, as if its
    /// fit had missed the tolerance (for tests of what rig mode does
    /// without one: the shipped table fits every piece's aim).
    #[cfg(test)]
    pub(crate) fn drop_aim_fits(&mut self, keep: impl Fn(usize) -> bool) {
        for (index, aim) in self.aim_fits.iter_mut().enumerate() {
            if !keep(index) {
                *aim = None;
            }
        }
    }

    /// A grid node's extra candidates ([`NO_PIECE`](grid::NO_PIECE) where
    /// there are none).
    fn extra_candidates(&self, node: usize) -> [u16; 2] {
        let node = u32::try_from(node).unwrap_or(u32::MAX);
        match self.extra.binary_search_by_key(&node, |&(at, _)| at) {
            Ok(found) => self.extra[found].1,
            Err(_) => [grid::NO_PIECE; 2],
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

    /// Heap bytes held.
    pub(crate) fn heap_bytes(&self) -> usize {
        (self.coefficients.capacity() + self.aim_coefficients.capacity())
            * std::mem::size_of::<Vec4>()
            + self.grid.capacity() * std::mem::size_of::<[u16; 2]>()
            + self.extra.capacity() * std::mem::size_of::<(u32, [u16; 2])>()
            + self.pieces.capacity() * std::mem::size_of::<Piece>()
            + self.aim_fits.capacity() * std::mem::size_of::<Option<AimFit>>()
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
                            // Stage 1's, the girdle's, the twist's, then the aim's.
                            coefficient_groups: fit.twist_offset
                                + packed_len::<TWIST>(twist)
                                + notes.aim_groups(),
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::interpolation::Interpolation;
    use crate::paper::PaperModel;
    use crate::table::MotionTable;
    use piece::NominalRectangle;

    /// Every fitted piece has its clavicle line's aim within the tolerance,
    /// on the shipped table for every interpolation and on synthetic tables
    /// of other shapes, and the aim's coefficients are kept apart from the
    /// rest (one group per term of its degrees, all of them counted).
    #[test]
    fn every_piece_has_its_line_aim() {
        let tables = [
            MotionTable::embedded().unwrap(),
            MotionTable::parse(&crate::synthetic_table::table(3, 4, false)).unwrap(),
            MotionTable::parse(&crate::synthetic_table::table(8, 8, false)).unwrap(),
        ];
        for table in tables {
            for method in Interpolation::ALL {
                let paper = PaperModel::new(table.clone(), method);
                let extension = Arc::new(Extension::new(&paper));
                let map = BakedMap::new(&extension, Arc::new(paper), 1e-3);
                let mut groups = 0;
                assert_eq!(map.aim_fits.len(), map.pieces.len());
                for ((piece, notes), aim) in map.pieces.iter().zip(&map.notes).zip(&map.aim_fits) {
                    let (Some(_), Some(notes)) = (piece.fit, notes) else {
                        assert!(aim.is_none());
                        continue;
                    };
                    let (_, error) = notes.aim.expect("an aim");
                    assert!(error <= 1e-6, "{method:?} {:?}: {error}", piece.patch);
                    assert_eq!(aim.expect("an aim").offset, groups);
                    groups += notes.aim_groups();
                }
                assert!(groups > 0);
                assert_eq!(groups, map.aim_coefficients.len());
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
}

//! The build: each patch sampled from the extension's forward map, its two
//! stages fitted with the cheapest degrees that meet the tolerances on
//! check points (in the run time's own f32 arithmetic), split where they
//! do not.

use super::super::extension::{CellSource, Extension, Patch};
use super::super::kernel::packed_len;
use super::piece::{AimFit, Fit, Piece};
use super::samples::{unfitted_piece, Sampler};
use super::stages::PieceFit;
use super::AIM;
use crate::parallel::map_indices;
use glam::Vec4;
use std::sync::Arc;

/// How far beyond a piece its samples reach, as a share of its size on
/// each side: its polynomials are fitted a little beyond it, so that they
/// hold on its edges and a little across.
const MARGIN: f64 = 0.08;
/// Patches are split into at most this many parts per direction, and all
/// patches together into at most this many pieces per patch on average: a
/// table whose data does not fit (half turns between knots) is left to the
/// reference inversion rather than split without end.
const MAX_SPLITS: usize = 4;
pub(super) const PIECES_PER_PATCH: usize = 3;
/// A piece whose best fit misses its tolerance by more than this factor is
/// not split: its data is not smooth enough for splitting to help (on the
/// shipped table no piece misses by more than a few times before its split
/// fits; tables whose direction map folds miss by far more, and splitting
/// them only costs build time).
const HOPELESS: f64 = 10.0;

/// The extension's patches, band by band, sector by sector.
pub(super) fn patches_of(extension: &Extension) -> Vec<Patch> {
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
pub(super) struct Found {
    pub(super) coefficients: Vec<Vec4>,
    /// The clavicle line's aim's polynomial (its coefficients from the
    /// start of `aim_coefficients`), where one met its tolerance.
    pub(super) aim: Option<AimFit>,
    pub(super) aim_coefficients: Vec<Vec4>,
    pub(super) fit: Fit,
    pub(super) notes: FitNotes,
}

/// What the fit report tells of a fitted piece besides where it lies,
/// kept small (the report is built from it on demand): the degree pairs
/// (elevation, plane) of stage 1, the girdle and the twist, and the worst
/// errors on the check points (radians); the clavicle line's aim's
/// degrees and error where it has a fit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct FitNotes {
    pub(super) degrees: [[u8; 2]; 3],
    pub(super) girdle_error_rad: f64,
    pub(super) twist_error_rad: f64,
    pub(super) aim: Option<([u8; 2], f64)>,
}

impl FitNotes {
    pub(super) fn new(
        degrees: [(usize, usize); 3],
        (girdle_error_rad, twist_error_rad): (f64, f64),
    ) -> Self {
        FitNotes {
            degrees: degrees.map(|(e, p)| [e as u8, p as u8]),
            girdle_error_rad,
            twist_error_rad,
            aim: None,
        }
    }

    /// The coefficient groups of the aim's polynomial (none without one).
    pub(super) fn aim_groups(&self) -> usize {
        self.aim.map_or(0, |([e, p], _)| {
            packed_len::<AIM>((usize::from(e), usize::from(p)))
        })
    }
}

/// A patch's pieces as fitted, before they join the map: the uniform split
/// and, per piece, its fit if one met the tolerances.
pub(super) type FittedPieces = Vec<(Piece, Option<Found>)>;

/// The nominal bounds (elevation, plane) of part (`a`, `b`) of a patch
/// split uniformly into `splits`.
pub(super) fn piece_bounds(patch: &Patch, splits: [usize; 2], a: usize, b: usize) -> [[f64; 2]; 2] {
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

/// One patch's fit, ready for [`BakedMap::add_patch`](super::BakedMap::add_patch).
pub(super) struct FittedPatch {
    pub(super) splits: [usize; 2],
    pub(super) pieces: FittedPieces,
}

/// Every patch fitted, exactly as fitting them one after another under the
/// shared piece budget would: first all at once on up to `threads` threads
/// without the budget (each patch's fit depends on nothing else), which
/// gives the same pieces wherever the budget would not have stopped a
/// split; from the first patch where it would have, one after another with
/// it.
pub(super) fn fit_patches<S: CellSource + Send + Sync + 'static>(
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

/// Samples one piece of a patch, fits its two stages with the cheapest
/// degrees that meet the tolerances on the check points, and returns the
/// piece with its coefficients, degrees and worst girdle error, or without
/// them when none does.
/// The third value says by how much the best attempt missed (its worst
/// error found over its tolerance; 0 when a fit succeeded).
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
    let sampler = Sampler::new(extension, source, patch, elevation_deg, plane_deg);
    let samples = sampler.grid(
        [(e0 - margin_e).max(0.0), (e1 + margin_e).min(180.0)],
        [p0 - margin_p, p1 + margin_p],
    );
    let checks = sampler.between(elevation_deg, plane_deg);
    let piece = unfitted_piece(
        patch,
        elevation_deg,
        plane_deg,
        &sampler.middle,
        &samples,
        &checks,
    );
    let fitting = PieceFit::new(&piece, &samples, &checks);
    let miss = fitting.richest_miss();
    if miss > HOPELESS {
        return (piece, None, miss);
    }
    let found = match fitting.with_exact_stage_two(&sampler.grid(elevation_deg, plane_deg)) {
        Some(found) => Ok(found),
        None => fitting.with_stage_two_on_stage_one(),
    };
    match found {
        Ok(found) => {
            let found = fitting.with_line_aim(found);
            (piece, Some(found), 0.0)
        }
        Err(miss) => (piece, None, miss),
    }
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
}

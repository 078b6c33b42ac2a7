//! The build: each patch sampled from the extension's forward map, its two
//! stages fitted with the cheapest degrees that meet the tolerances on
//! check points (in the run time's own f32 arithmetic), split where they
//! do not.

use super::super::extension::{CellSource, Extension, Patch};
use super::super::kernel::{kernel, pack, packed_len, Kernel, DEGREES};
use super::least_squares::{lobatto, terms, NormalEquations};
use super::piece::{
    affine, girdle_of, plane_from_centre, stage_two_input, Fit, NominalRectangle, Piece,
    MEMBERSHIP_MARGIN_DEG, REACH_SLACK_DEG,
};
use super::{GIRDLE, NOMINAL, OUTPUTS, TWIST};
use crate::interpolation::align_hemisphere;
use crate::parallel::map_indices;
use crate::rotation::wrap_angle;
use glam::{DQuat, Quat, Vec4};
use std::sync::Arc;

/// Fit tolerances: the girdle and the twist (radians), and the nominal
/// angles (degrees), on the check points.
const GIRDLE_TOLERANCE_RAD: f64 = 1e-6;
const TWIST_TOLERANCE_RAD: f64 = 2e-6;
const NOMINAL_TOLERANCE_DEG: f64 = 3e-4;
/// The share of the tolerances a stage 2 fitted at exact (θ, ψ) may take:
/// the rest is left to stage 1's error, which its answers carry into it.
const EXACT_SHARE: f64 = 0.6;

/// Samples per direction of a patch's fit (over the patch extended by
/// [`MARGIN`] of its size on each side), and check points (between them).
const FIT_SAMPLES: [usize; 2] = [10, 12];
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

/// One sample of a piece: where the chain points (e, p) and the outputs.
struct Point {
    e: f64,
    p: f64,
    outputs: [f64; OUTPUTS],
}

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
    pub(super) fit: Fit,
    pub(super) notes: FitNotes,
}

/// What the fit report tells of a fitted piece besides where it lies,
/// kept small (the report is built from it on demand): the degree pairs
/// (elevation, plane) of stage 1, the girdle and the twist, and the worst
/// errors on the check points (radians).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct FitNotes {
    pub(super) degrees: [[u8; 2]; 3],
    pub(super) girdle_error_rad: f64,
    pub(super) twist_error_rad: f64,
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
}

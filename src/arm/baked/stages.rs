//! A piece's two stages fitted: stage 1 (nominal angles from the
//! direction's) and stage 2 (the girdle and the twist from the nominal
//! angles), each with the cheapest degree pair that keeps the run time's
//! whole path, in its own f32 arithmetic, within the tolerances on the
//! check points.

use super::super::kernel::{kernel, pack, packed_len, Kernel, DEGREES};
use super::fit::{FitNotes, Found};
use super::least_squares::{terms, NormalEquations};
use super::piece::{
    affine, girdle_of, kernel_point, line_aim_of, nominal_at, plane_from_centre, stage_two_input,
    AimFit, Fit, Piece,
};
use super::samples::Point;
use super::{AIM, GIRDLE, NOMINAL, OUTPUTS, TWIST};
use crate::rotation::wrap_angle;
use glam::{DQuat, Quat, Vec4};

/// Fit tolerances: the girdle and the twist (radians), and the nominal
/// angles (degrees), on the check points.
const GIRDLE_TOLERANCE_RAD: f64 = 1e-6;
const TWIST_TOLERANCE_RAD: f64 = 2e-6;
/// The clavicle line's aim, whose error rig mode's clavicle takes on as
/// it is: the girdle's.
const AIM_TOLERANCE_RAD: f64 = GIRDLE_TOLERANCE_RAD;
pub(super) const NOMINAL_TOLERANCE_DEG: f64 = 3e-4;
/// The share of the tolerances a stage 2 fitted at exact (θ, ψ) may take:
/// the rest is left to stage 1's error, which its answers carry into it.
const EXACT_SHARE: f64 = 0.6;

/// A stage 1 fit: its packed coefficients, degrees and compiled kernel.
struct StageOne {
    coefficients: Vec<Vec4>,
    degrees: (usize, usize),
    kernel: Kernel<NOMINAL>,
}

/// One piece's fit in the making: its samples and check points as the
/// stages read them.
pub(super) struct PieceFit<'a> {
    piece: &'a Piece,
    samples: &'a [Point],
    checks: &'a [Point],
    /// Stage 1's inputs at the samples and the check points, from the f32
    /// angles by the run time's own arithmetic.
    sample_inputs: Vec<(f32, f32)>,
    check_inputs: Vec<(f32, f32)>,
    /// Stage 1's normal equations over the samples.
    stage_one_equations: NormalEquations,
    /// The exact rotations at the check points: SC, AC and the twist (about
    /// y, as (0, tan, 0, 1) of its half angle).
    exact: Vec<[DQuat; 3]>,
}

impl<'a> PieceFit<'a> {
    /// The fit of `piece` (whose input map and reach are set) on `samples`,
    /// checked on `checks`.
    pub(super) fn new(piece: &'a Piece, samples: &'a [Point], checks: &'a [Point]) -> Self {
        let stage_one_inputs = |points: &[Point]| -> Vec<(f32, f32)> {
            points
                .iter()
                .map(|s| {
                    let local = plane_from_centre(piece, wrap_angle(s.p, 180.0) as f32);
                    affine(piece.centre, piece.matrix, s.e as f32, local)
                })
                .collect()
        };
        let sample_inputs = stage_one_inputs(samples);
        // Stage 1's targets: stage 2's inputs at the exact (θ, ψ), in f64.
        let stage_one_targets: Vec<Vec<f64>> = samples
            .iter()
            .map(|s| {
                (0..NOMINAL)
                    .map(|k| {
                        (s.outputs[k] - f64::from(piece.nominal.centre[k]))
                            * f64::from(piece.nominal_scale[k])
                    })
                    .collect()
            })
            .collect();
        let stage_one_equations = NormalEquations::new(&sample_inputs, &stage_one_targets);
        let exact = checks
            .iter()
            .map(|s| {
                let o = &s.outputs;
                [
                    DQuat::from_xyzw(o[2], o[3], o[4], o[5]),
                    DQuat::from_xyzw(o[6], o[7], o[8], o[9]),
                    DQuat::from_xyzw(0.0, o[10], 0.0, 1.0),
                ]
            })
            .collect();
        PieceFit {
            piece,
            samples,
            checks,
            sample_inputs,
            check_inputs: stage_one_inputs(checks),
            stage_one_equations,
            exact,
        }
    }

    /// A stage 1 of `degrees` and its worst (θ, ψ) error on the check
    /// points (degrees).
    fn stage_one(&self, degrees: (usize, usize)) -> Option<(StageOne, f64)> {
        if self.samples.len() < 2 * terms(degrees) {
            return None;
        }
        let coefficients = pack::<NOMINAL>(&self.stage_one_equations.solve(degrees)?, degrees);
        let kernel = kernel::<NOMINAL>(degrees)?;
        let worst = self
            .checks
            .iter()
            .zip(&self.check_inputs)
            .map(|(s, &(u, v))| {
                let n = kernel(&coefficients, kernel_point(u, v));
                let [theta, psi] = nominal_at(self.piece, n);
                (f64::from(theta) - s.outputs[0])
                    .abs()
                    .max((f64::from(psi) - s.outputs[1]).abs())
            })
            .fold(0.0f64, f64::max);
        let stage = StageOne {
            coefficients,
            degrees,
            kernel,
        };
        Some((stage, worst))
    }

    /// By how much (over the tolerance) the two richest stage-1 degree
    /// pairs miss at best: where even they miss by far (the direction map
    /// folds, or bends too fast), no cheaper fit and no split will do.
    pub(super) fn richest_miss(&self) -> f64 {
        DEGREES[DEGREES.len() - 2..]
            .iter()
            .filter_map(|&degrees| self.stage_one(degrees))
            .map(|(_, worst)| worst / NOMINAL_TOLERANCE_DEG)
            .fold(f64::INFINITY, f64::min)
    }

    /// The worst girdle and twist errors (radians) of the run time's stage
    /// 2 at the check points, from the given stage-2 inputs there.
    fn errors(&self, fit: &Fit, coefficients: &[Vec4], inputs: &[[f32; 2]]) -> (f64, f64) {
        // The tangent of half the angle ([`tan_half`]): one arctangent per
        // call, not per point.
        let mut worst = (0.0f64, 0.0f64);
        for (exact, &input) in self.exact.iter().zip(inputs) {
            let point = kernel_point(input[0], input[1]);
            let ([sc, ac], tan, _) = girdle_of(self.piece, fit, coefficients, point, true);
            // Unit, as the run time's poses give them.
            let girdle = tan_half(sc.normalize(), exact[0]).max(tan_half(ac.normalize(), exact[1]));
            let twist = Quat::from_xyzw(0.0, tan, 0.0, 1.0);
            worst = (worst.0.max(girdle), worst.1.max(tan_half(twist, exact[2])));
        }
        (2.0 * worst.0.atan(), 2.0 * worst.1.atan())
    }

    /// Stage 2 first, on samples of the piece itself (`own`) at their exact
    /// (θ, ψ), where the girdle is as smooth as the table's interpolation
    /// (a cubic each way fits most table cells): the cheapest girdle and
    /// the cheapest twist within [`EXACT_SHARE`] of the tolerances; then
    /// the cheapest stage 1 whose answers keep the run time's whole path
    /// within them.
    pub(super) fn with_exact_stage_two(&self, own: &[Point]) -> Option<Found> {
        let piece = self.piece;
        let exact_nominal = |s: &Point| [s.outputs[0] as f32, s.outputs[1] as f32];
        let inputs: Vec<(f32, f32)> = own
            .iter()
            .map(|s| stage_two_input(piece, exact_nominal(s)).into())
            .collect();
        let equations =
            NormalEquations::new(&inputs, &targets(own, &piece.base, NOMINAL, GIRDLE + TWIST));
        let check_exact: Vec<[f32; 2]> = self
            .checks
            .iter()
            .map(|s| stage_two_input(piece, exact_nominal(s)))
            .collect();
        // Stage 2 alone, after a stage 1 of zeros (replaced below).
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
                stage_two_part(&girdle_and_twist, degrees, false),
                stage_two_part(&girdle_and_twist, degrees, true),
            );
            let mut coefficients = vec![Vec4::ZERO; packed_len::<NOMINAL>(placeholder)];
            coefficients.extend(&girdle);
            coefficients.extend(&twist);
            let errors = self.errors(&fit, &coefficients, &check_exact);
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
            return None;
        };
        DEGREES.iter().find_map(|&degrees| {
            let (stage, worst) = self.stage_one(degrees)?;
            if worst > NOMINAL_TOLERANCE_DEG {
                return None;
            }
            let fit = Fit::new(degrees, girdle_degrees, twist_degrees)?;
            let inputs = stage_two_inputs(stage.kernel, &stage.coefficients, &self.check_inputs);
            let mut coefficients = stage.coefficients;
            coefficients.extend(&girdle_packed);
            coefficients.extend(&twist_packed);
            let errors = self.errors(&fit, &coefficients, &inputs);
            within(errors).then(|| Found {
                coefficients,
                aim: None,
                aim_coefficients: Vec::new(),
                fit,
                notes: FitNotes::new([degrees, girdle_degrees, twist_degrees], errors),
            })
        })
    }

    /// Otherwise the cheapest stage 1 within its tolerance, and stage 2 on
    /// its own answers over the samples, which absorbs stage 1's error (at
    /// higher degrees). Without a fit, by how much (over the tolerance) the
    /// best attempt missed.
    pub(super) fn with_stage_two_on_stage_one(&self) -> Result<Found, f64> {
        let mut best_miss = f64::INFINITY;
        let mut stage_one = None;
        for degrees in DEGREES {
            let Some((stage, worst)) = self.stage_one(degrees) else {
                continue;
            };
            if worst <= NOMINAL_TOLERANCE_DEG {
                stage_one = Some(stage);
                break;
            }
            best_miss = best_miss.min(worst / NOMINAL_TOLERANCE_DEG);
        }
        let Some(stage) = stage_one else {
            return Err(best_miss);
        };
        best_miss = f64::INFINITY;
        let check_inputs = stage_two_inputs(stage.kernel, &stage.coefficients, &self.check_inputs);
        let sample_inputs: Vec<(f32, f32)> =
            stage_two_inputs(stage.kernel, &stage.coefficients, &self.sample_inputs)
                .into_iter()
                .map(<(f32, f32)>::from)
                .collect();
        let equations = NormalEquations::new(
            &sample_inputs,
            &targets(self.samples, &self.piece.base, NOMINAL, GIRDLE + TWIST),
        );
        for degrees in DEGREES {
            if self.samples.len() < 2 * terms(degrees) {
                continue;
            }
            let (Some(girdle_and_twist), Some(fit)) = (
                equations.solve(degrees),
                Fit::new(stage.degrees, degrees, degrees),
            ) else {
                continue;
            };
            let mut coefficients = stage.coefficients.clone();
            coefficients.extend(stage_two_part(&girdle_and_twist, degrees, false));
            coefficients.extend(stage_two_part(&girdle_and_twist, degrees, true));
            // The check: the run time's own computation, in f32.
            let errors = self.errors(&fit, &coefficients, &check_inputs);
            if within(errors) {
                return Ok(Found {
                    coefficients,
                    aim: None,
                    aim_coefficients: Vec::new(),
                    fit,
                    notes: FitNotes::new([stage.degrees, degrees, degrees], errors),
                });
            }
            best_miss = best_miss
                .min((errors.0 / GIRDLE_TOLERANCE_RAD).max(errors.1 / TWIST_TOLERANCE_RAD));
        }
        Err(best_miss)
    }
}

impl PieceFit<'_> {
    /// `found` with the clavicle line's aim fitted where a polynomial of
    /// [`DEGREES`] meets its tolerance (the cheapest that does): on the
    /// samples at the found stage 1's answers, which absorbs stage 1's
    /// error, and checked on the check points through the run time's whole
    /// path in f32. Unchanged where none does, or where the line has no
    /// aim (vertical), and rig mode builds the aim from the girdle there.
    pub(super) fn with_line_aim(&self, mut found: Found) -> Found {
        let exact_aim =
            |s: &Point| -> [f64; AIM] { std::array::from_fn(|k| s.outputs[OUTPUTS + k]) };
        let defined = |s: &Point| exact_aim(s).iter().all(|c| c.is_finite());
        if !self.samples.iter().chain(self.checks).all(defined) {
            return found;
        }
        let stage_one = &found.coefficients[..found.fit.girdle_offset];
        let answers = |inputs| stage_two_inputs(found.fit.nominal, stage_one, inputs);
        let sample_inputs: Vec<(f32, f32)> = answers(&self.sample_inputs)
            .into_iter()
            .map(<(f32, f32)>::from)
            .collect();
        let check_inputs = answers(&self.check_inputs);
        let targets: Vec<Vec<f64>> = self.samples.iter().map(|s| exact_aim(s).to_vec()).collect();
        let equations = NormalEquations::new(&sample_inputs, &targets);
        let exact: Vec<DQuat> = self
            .checks
            .iter()
            .map(|s| DQuat::from_array(exact_aim(s)))
            .collect();
        // A check stops at its first point over the tolerance (most degree
        // pairs tried miss, and early: the solver's build 0.5 ms faster than
        // checking them to the end).
        let limit = (AIM_TOLERANCE_RAD / 2.0).tan();
        for degrees in DEGREES {
            if self.samples.len() < 2 * terms(degrees) {
                continue;
            }
            let Some(solution) = equations.solve(degrees) else {
                continue;
            };
            let Some(aim) = AimFit::new(degrees, 0) else {
                continue;
            };
            let coefficients = pack::<AIM>(&solution, degrees);
            // The worst error, or `None` at the first miss.
            let worst = exact
                .iter()
                .zip(&check_inputs)
                .map(|(exact, &input)| {
                    tan_half(
                        line_aim_of(&aim, &coefficients, kernel_point(input[0], input[1])),
                        *exact,
                    )
                })
                .try_fold(0.0f64, |worst, tan| {
                    (tan <= limit).then_some(worst.max(tan))
                });
            let Some(worst) = worst else {
                continue;
            };
            let error = 2.0 * worst.atan();
            if error <= AIM_TOLERANCE_RAD {
                found.aim_coefficients = coefficients;
                found.aim = Some(aim);
                found.notes.aim = Some(([degrees.0 as u8, degrees.1 as u8], error));
                return found;
            }
        }
        found
    }
}

/// The tangent of half the angle between two rotations (any scale, either
/// sign; NaN compares as a miss), which grows with the angle.
fn tan_half(a: Quat, b: DQuat) -> f64 {
    let relative = a.as_dquat().conjugate() * b;
    let tan = relative.xyz().length() / relative.w.abs();
    if tan.is_nan() {
        f64::INFINITY
    } else {
        tan
    }
}

/// A stage 1's answers (stage 2's inputs) at the given inputs (u, v).
fn stage_two_inputs(
    kernel: Kernel<NOMINAL>,
    coefficients: &[Vec4],
    inputs: &[(f32, f32)],
) -> Vec<[f32; 2]> {
    inputs
        .iter()
        .map(|&(u, v)| {
            let n = kernel(coefficients, kernel_point(u, v));
            [n.x, n.y]
        })
        .collect()
}

/// Whether girdle and twist errors (radians) are within the tolerances.
fn within((girdle, twist): (f64, f64)) -> bool {
    girdle <= GIRDLE_TOLERANCE_RAD && twist <= TWIST_TOLERANCE_RAD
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

/// Stage 2's least-squares solution (girdle and twist per term), packed:
/// the girdle's part, or the twist's.
fn stage_two_part(girdle_and_twist: &[f32], degrees: (usize, usize), twist: bool) -> Vec<Vec4> {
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
}

// SPDX-License-Identifier: MIT OR Apache-2.0
//! The reference inversion of the extended data map: for a humerus
//! direction, the nominal (θ, ψ) whose extended data chain points the humerus
//! there, found by Newton's method. Readable rather than fast (tens of
//! microseconds): it is what the baked map is checked against, and what a
//! patch whose fit failed falls back to.

use super::extension::{CellSource, Extension, Sample};
use super::geometry::{direction_angles_deg, solve_2x2};
use crate::rotation::wrap_angle;
use glam::DVec3;

/// Newton stops when the direction error is below this (degrees), or after
/// this many steps.
const TOLERANCE_DEG: f64 = 1e-10;
const MAX_STEPS: usize = 50;

/// Finite-difference step (degrees of nominal angle) for the Jacobian.
const JACOBIAN_STEP_DEG: f64 = 1e-5;

/// Where a direction lies on the extended data.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Inverted {
    pub(crate) elevation_deg: f64,
    /// In the turn of [`Extension::sectors`].
    pub(crate) plane_deg: f64,
    pub(crate) sample: Sample,
    /// The angle (degrees) between the direction and the chain at the answer.
    pub(crate) residual_deg: f64,
}

/// The chain's direction angles at a nominal point and the sample there.
fn chain(
    extension: &Extension,
    source: &impl CellSource,
    elevation: f64,
    plane: f64,
) -> (f64, f64, Sample) {
    let sample = extension.sample_at(source, elevation, plane);
    (
        elevation + sample.elevation_offset,
        plane + sample.plane_offset,
        sample,
    )
}

/// Inverts the extended map for a unit direction of the right humerus.
pub(crate) fn invert(
    extension: &Extension,
    source: &impl CellSource,
    direction: DVec3,
) -> Inverted {
    let (target_elevation, target_plane) = direction_angles_deg(direction);
    let sin_elevation = target_elevation.to_radians().sin();
    // The residual in degrees of direction: the plane error counts sin(e) times.
    let residual = |elevation: f64, plane: f64| {
        let (e, p, sample) = chain(extension, source, elevation, plane);
        (
            [target_elevation - e, wrap_angle(target_plane - p, 180.0)],
            sample,
        )
    };
    let size = |r: [f64; 2]| (r[0] * r[0] + (r[1] * sin_elevation).powi(2)).sqrt();
    // Start: the direction's own angles less the offsets found there, twice.
    let (mut elevation, mut plane) = (target_elevation, target_plane);
    for _ in 0..2 {
        let sample = extension.sample_at(source, elevation, plane);
        elevation = (target_elevation - sample.elevation_offset).clamp(0.0, 180.0);
        plane = extension.wrap_plane(target_plane - sample.plane_offset);
    }
    let (mut r, mut sample) = residual(elevation, plane);
    for _ in 0..MAX_STEPS {
        if size(r) < TOLERANCE_DEG {
            break;
        }
        // Jacobian of the residual by one-sided differences, stepping inward at 180°.
        let step_e = if elevation + JACOBIAN_STEP_DEG > 180.0 {
            -JACOBIAN_STEP_DEG
        } else {
            JACOBIAN_STEP_DEG
        };
        let (r_e, _) = residual(elevation + step_e, plane);
        let (r_p, _) = residual(elevation, plane + JACOBIAN_STEP_DEG);
        let jacobian = [
            [
                (r[0] - r_e[0]) / step_e,
                (r[0] - r_p[0]) / JACOBIAN_STEP_DEG,
            ],
            [
                wrap_angle(r[1] - r_e[1], 180.0) / step_e,
                wrap_angle(r[1] - r_p[1], 180.0) / JACOBIAN_STEP_DEG,
            ],
        ];
        let Some(step) = solve_2x2(jacobian, r, 1e-300) else {
            break;
        };
        // Damped: halve the step until the residual shrinks.
        let mut scale = 1.0;
        let mut improved = false;
        for _ in 0..30 {
            let candidate_e = (elevation + scale * step[0]).clamp(0.0, 180.0);
            let candidate_p = extension.wrap_plane(plane + scale * step[1]);
            let (r_new, sample_new) = residual(candidate_e, candidate_p);
            if size(r_new) < size(r) {
                (elevation, plane, r, sample) = (candidate_e, candidate_p, r_new, sample_new);
                improved = true;
                break;
            }
            scale *= 0.5;
        }
        if !improved {
            break;
        }
    }
    Inverted {
        elevation_deg: elevation,
        plane_deg: plane,
        sample,
        residual_deg: size(r),
    }
}

#[cfg(test)]
mod tests {
    use super::super::geometry::direction_from_angles_deg;
    use super::*;
    use crate::interpolation::Interpolation;
    use crate::paper::PaperModel;
    use crate::table::MotionTable;

    /// Newton reaches its own stopping rule (a direction error below
    /// TOLERANCE_DEG) everywhere on the sphere: uniformly random
    /// directions, directions within 1e-6° of straight up (where the
    /// Jacobian's elevation step must point back below 180°) and within
    /// 1e-3° of hanging, and both poles exactly; and what it answers is the
    /// extension's sample at the nominal angles it answers, in range. The
    /// damping alone would still land a weaker Newton (a wrong Jacobian, a
    /// wrong start) near the answer, within what the callers' tests allow.
    #[test]
    fn newton_meets_its_tolerance_over_the_whole_sphere() {
        let table = MotionTable::embedded().unwrap();
        for method in Interpolation::ALL {
            let paper = PaperModel::new(table.clone(), method);
            let extension = Extension::new(&paper);
            let mut unit = crate::test_stream::unit_stream(0x9E37_79B9_7F4A_7C15);
            let mut tried = 0;
            let mut worst: f64 = 0.0;
            for k in 0..3_002 {
                let elevation = match k {
                    3_000 => 0.0,
                    3_001 => 180.0,
                    _ => match k % 3 {
                        0 => 180.0 * unit(),
                        1 => 180.0 - 1e-6 * unit(),
                        _ => 1e-3 * unit(),
                    },
                };
                let plane = 360.0 * unit() - 180.0;
                let direction = direction_from_angles_deg(elevation, plane);
                let inverted = invert(&extension, &paper, direction);
                let at = format!("{method:?} ({elevation}, {plane}): {inverted:?}");
                assert!(inverted.residual_deg < TOLERANCE_DEG, "{at}");
                assert!((0.0..=180.0).contains(&inverted.elevation_deg), "{at}");
                assert_eq!(
                    inverted.plane_deg,
                    extension.wrap_plane(inverted.plane_deg),
                    "{at}"
                );
                let sample =
                    extension.sample_at(&paper, inverted.elevation_deg, inverted.plane_deg);
                assert_eq!(sample, inverted.sample, "{at}");
                worst = worst.max(inverted.residual_deg);
                tried += 1;
            }
            assert_eq!(tried, 3_002);
            println!("{method:?}: {tried} directions, residual <= {worst:.1e} deg");
        }
    }
}

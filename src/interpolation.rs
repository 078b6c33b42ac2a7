// SPDX-License-Identifier: MIT OR Apache-2.0
//! Quaternion interpolation between knots: slerp, Shoemake's squad with the
//! seed's controls, and our C1 squad for uneven knot spacing.
//!
//! Everything here works in f64 on unit quaternions that the caller has
//! already put in one hemisphere (non-negative dot product between
//! neighbours). None of these functions flips a sign on its own: squad's inner
//! slerps must follow the geometric arcs between the given quaternions, not
//! the shortest ones, or the curve would change between cells.

use glam::{DQuat, DVec3};

/// How the solver interpolates between the table's knots, both along
/// elevation and across the planes of elevation.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Interpolation {
    /// Shoemake's squad with the seed's controls
    /// `s_k = q_k exp(-(log(q_k⁻¹ q_k+1) + log(q_k⁻¹ q_k−1)) / 4)`.
    /// C1 on uniform knots; on uneven knots (the planes 0, 40, 90) it keeps
    /// the direction of motion but the speed jumps by the ratio of the spacings.
    #[default]
    SeedSquad,
    /// Spherical linear interpolation in each cell: continuous, with kinks at the knots
    /// (the seed paper's comparison, its Figure 13).
    Slerp,
    /// Squad with separate incoming and outgoing controls from a three-point
    /// tangent that uses the real knot spacing: C1 on uneven knots too. Our
    /// extension; identical to [`Interpolation::SeedSquad`] on uniform knots.
    C1Squad,
}

impl Interpolation {
    /// Every method, in the order of their C values (0, 1, 2).
    pub const ALL: [Interpolation; 3] = [
        Interpolation::SeedSquad,
        Interpolation::Slerp,
        Interpolation::C1Squad,
    ];
}

/// The two control quaternions of one knot: `incoming` shapes the cell that
/// ends at the knot, `outgoing` the cell that starts there.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct KnotControls {
    pub incoming: DQuat,
    pub outgoing: DQuat,
}

/// A neighbouring knot: its quaternion and its distance from the knot in
/// parameter units (degrees for this library), always positive.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Neighbour {
    pub rotation: DQuat,
    pub spacing: f64,
}

/// Below this rotation angle (radians) slerp falls back to normalised lerp,
/// where both agree to far better than f64 noise on the angle.
const SMALL_ANGLE: f64 = 1e-9;

/// Within this of π (radians of 4-vector arc) two quaternions count as
/// antipodal: the sine that divides the slerp weights is then below about
/// 1e-7, where the formula loses the arc's plane to rounding.
const ANTIPODAL_GAP: f64 = 1e-7;

/// Spherical linear interpolation along the arc from `from` to `to` (no sign flip).
///
/// Antipodal inputs (`to = −from`, which squad's inner slerp can meet on a
/// table that turns a joint by half a turn between knots) have no one arc:
/// the path then runs through a fixed quaternion perpendicular to `from`,
/// so the result stays finite (docs/conventions.md, "Half-turns between
/// neighbours").
pub(crate) fn slerp(from: DQuat, to: DQuat, t: f64) -> DQuat {
    // The angle between the two unit 4-vectors, from the chord lengths:
    // accurate near 0 and near π, unlike acos of the dot product.
    let arc = 2.0 * (from - to).length().atan2((from + to).length());
    if arc < SMALL_ANGLE {
        return (from * (1.0 - t) + to * t).normalize();
    }
    if std::f64::consts::PI - arc < ANTIPODAL_GAP {
        // (−y, x, −w, z) is perpendicular to (x, y, z, w) as a 4-vector.
        let perpendicular = DQuat::from_xyzw(-from.y, from.x, -from.w, from.z);
        let angle = t * std::f64::consts::PI;
        return (from * angle.cos() + perpendicular * angle.sin()).normalize();
    }
    let sin_arc = arc.sin();
    let weight_from = ((1.0 - t) * arc).sin() / sin_arc;
    let weight_to = (t * arc).sin() / sin_arc;
    (from * weight_from + to * weight_to).normalize()
}

/// The logarithm of a unit quaternion: the axis times half the rotation angle.
pub(crate) fn log_unit(q: DQuat) -> DVec3 {
    let vector = q.xyz();
    let sin_half = vector.length();
    if sin_half < SMALL_ANGLE {
        return vector;
    }
    vector * (sin_half.atan2(q.w) / sin_half)
}

/// The exponential of a pure quaternion given by its vector part (inverse of [`log_unit`]).
pub(crate) fn exp_pure(vector: DVec3) -> DQuat {
    let half_angle = vector.length();
    if half_angle < SMALL_ANGLE {
        return DQuat::from_xyzw(vector.x, vector.y, vector.z, 1.0).normalize();
    }
    let scale = half_angle.sin() / half_angle;
    DQuat::from_xyzw(
        vector.x * scale,
        vector.y * scale,
        vector.z * scale,
        half_angle.cos(),
    )
}

/// Shoemake's spherical quadrangle:
/// `slerp(slerp(q0, q1, t), slerp(s0, s1, t), 2t(1 − t))`.
pub(crate) fn squad(q0: DQuat, q1: DQuat, s0: DQuat, s1: DQuat, t: f64) -> DQuat {
    slerp(slerp(q0, q1, t), slerp(s0, s1, t), 2.0 * t * (1.0 - t))
}

/// `q` or `-q`, whichever lies in the hemisphere of `reference` (non-negative dot product).
pub(crate) fn align_hemisphere(reference: DQuat, q: DQuat) -> DQuat {
    if reference.dot(q) < 0.0 {
        -q
    } else {
        q
    }
}

/// The controls of the knot `rotation` between its neighbours. At either end
/// of a sequence (a missing neighbour) both controls equal the knot itself,
/// the seed's end condition `s = q`.
pub(crate) fn knot_controls(
    method: Interpolation,
    previous: Option<Neighbour>,
    rotation: DQuat,
    next: Option<Neighbour>,
) -> KnotControls {
    let at_knot = KnotControls {
        incoming: rotation,
        outgoing: rotation,
    };
    let (Some(previous), Some(next)) = (previous, next) else {
        return at_knot;
    };
    let inverse = rotation.conjugate();
    let log_next = log_unit(inverse * next.rotation);
    let log_previous = log_unit(inverse * previous.rotation);
    match method {
        Interpolation::Slerp => at_knot,
        Interpolation::SeedSquad => {
            let control = rotation * exp_pure(-(log_next + log_previous) / 4.0);
            KnotControls {
                incoming: control,
                outgoing: control,
            }
        }
        Interpolation::C1Squad => {
            let (h0, h1) = (previous.spacing, next.spacing);
            // Three-point (Bessel) tangent per unit of the parameter, in log space.
            let tangent =
                (log_next / h1) * (h0 / (h0 + h1)) - (log_previous / h0) * (h1 / (h0 + h1));
            KnotControls {
                incoming: rotation * exp_pure(-(tangent * h0 + log_previous) / 2.0),
                outgoing: rotation * exp_pure((tangent * h1 - log_next) / 2.0),
            }
        }
    }
}

/// The value inside the cell from knot `start` to knot `end` at `t` in [0, 1].
pub(crate) fn interpolate_cell(
    method: Interpolation,
    start: DQuat,
    start_controls: &KnotControls,
    end: DQuat,
    end_controls: &KnotControls,
    t: f64,
) -> DQuat {
    match method {
        Interpolation::Slerp => slerp(start, end, t),
        Interpolation::SeedSquad | Interpolation::C1Squad => squad(
            start,
            end,
            start_controls.outgoing,
            end_controls.incoming,
            t,
        ),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rotation::angle_between;

    fn sample(angle: f64, axis: DVec3) -> DQuat {
        DQuat::from_axis_angle(axis.normalize(), angle)
    }

    #[test]
    fn slerp_ends_and_middle() {
        let a = sample(0.2, DVec3::new(1.0, 2.0, 0.5));
        let b = sample(1.1, DVec3::new(-0.3, 1.0, 0.8));
        assert!(angle_between(slerp(a, b, 0.0), a) < 1e-12);
        assert!(angle_between(slerp(a, b, 1.0), b) < 1e-12);
        let middle = slerp(a, b, 0.5);
        let whole = angle_between(a, b);
        assert!((angle_between(a, middle) - whole / 2.0).abs() < 1e-12);
        assert!((angle_between(middle, b) - whole / 2.0).abs() < 1e-12);
    }

    #[test]
    fn slerp_of_nearly_equal_rotations_is_finite() {
        let a = sample(0.3, DVec3::X);
        let b = sample(0.3 + 1e-12, DVec3::X);
        let q = slerp(a, b, 0.5);
        assert!(q.is_finite() && (q.length() - 1.0).abs() < 1e-12);
    }

    /// The arc between two unit quaternions as 4-vectors (radians, [0, π]),
    /// from the chord lengths: `q` and `-q` are π apart here.
    fn four_vector_arc(a: DQuat, b: DQuat) -> f64 {
        2.0 * (a - b).length().atan2((a + b).length())
    }

    /// Below `SMALL_ANGLE` slerp lerps: still the fraction `t` of the way,
    /// not merely somewhere near both ends.
    #[test]
    fn slerp_of_nearly_equal_rotations_moves_by_the_fraction_asked() {
        let a = sample(0.3, DVec3::new(0.4, 1.0, -0.2));
        let b = a * sample(2e-10, DVec3::new(-0.7, 0.1, 1.0));
        let whole = four_vector_arc(a, b);
        assert!(whole < SMALL_ANGLE && whole > 0.0, "{whole}");
        for t in [0.25, 0.5, 0.8] {
            let q = slerp(a, b, t);
            assert!((q.length() - 1.0).abs() < 1e-12);
            let travelled = four_vector_arc(a, q);
            assert!(
                (travelled - t * whole).abs() < 1e-3 * whole,
                "t {t}: {travelled} of {whole}"
            );
            let left = four_vector_arc(q, b);
            assert!(
                (left - (1.0 - t) * whole).abs() < 1e-3 * whole,
                "t {t}: {left} of {whole}"
            );
        }
    }

    /// Antipodal inputs, and inputs within `ANTIPODAL_GAP` of it, follow one
    /// great half-circle at constant speed: the fraction `t` of π from `from`
    /// and the rest to `to`.
    #[test]
    fn slerp_between_antipodes_runs_half_a_circle_evenly() {
        let starts = [
            sample(0.3, DVec3::new(0.4, 1.0, -0.2)),
            sample(2.5, DVec3::new(-1.0, 0.3, 0.6)),
            DQuat::IDENTITY,
        ];
        for from in starts {
            let nudged = (-from + DQuat::from_xyzw(1e-9, -2e-9, 0.0, 1e-9)).normalize();
            for to in [-from, nudged] {
                assert!(std::f64::consts::PI - four_vector_arc(from, to) < ANTIPODAL_GAP);
                for t in [0.25, 0.5, 0.75] {
                    let q = slerp(from, to, t);
                    assert!((q.length() - 1.0).abs() < 1e-12);
                    let travelled = four_vector_arc(from, q);
                    let left = four_vector_arc(q, to);
                    let pi = std::f64::consts::PI;
                    assert!((travelled - t * pi).abs() < 1e-8, "t {t}: {travelled}");
                    assert!((left - (1.0 - t) * pi).abs() < 1e-8, "t {t}: {left}");
                }
            }
        }
    }

    #[test]
    fn log_and_exp_are_inverse() {
        for step in 0..50 {
            let angle = step as f64 * 0.06;
            let q = sample(angle, DVec3::new(0.2, -1.0, 0.4));
            assert!(angle_between(exp_pure(log_unit(q)), q) < 1e-12);
            assert!((log_unit(q).length() - angle / 2.0).abs() < 1e-12);
        }
    }

    #[test]
    fn c1_controls_equal_seed_controls_on_uniform_knots() {
        let previous = sample(0.1, DVec3::new(1.0, 0.2, 0.0));
        let knot = sample(0.3, DVec3::new(0.8, 0.4, 0.1));
        let next = sample(0.45, DVec3::new(0.6, 0.7, 0.2));
        let neighbour = |rotation| Neighbour {
            rotation,
            spacing: 5.0,
        };
        let seed = knot_controls(
            Interpolation::SeedSquad,
            Some(neighbour(previous)),
            knot,
            Some(neighbour(next)),
        );
        let c1 = knot_controls(
            Interpolation::C1Squad,
            Some(neighbour(previous)),
            knot,
            Some(neighbour(next)),
        );
        assert!(angle_between(seed.outgoing, c1.outgoing) < 1e-12);
        assert!(angle_between(seed.incoming, c1.incoming) < 1e-12);
        assert!(angle_between(c1.incoming, c1.outgoing) < 1e-12);
    }

    #[test]
    fn end_knots_use_themselves_as_controls() {
        let knot = sample(0.3, DVec3::Y);
        let next = Neighbour {
            rotation: sample(0.5, DVec3::Y),
            spacing: 1.0,
        };
        let controls = knot_controls(Interpolation::SeedSquad, None, knot, Some(next));
        assert_eq!(controls.incoming, knot);
        assert_eq!(controls.outgoing, knot);
    }

    #[test]
    fn squad_passes_through_its_knots() {
        let q0 = sample(0.1, DVec3::X);
        let q1 = sample(0.9, DVec3::new(0.3, 1.0, 0.0));
        let s0 = sample(0.3, DVec3::Z);
        let s1 = sample(0.6, DVec3::new(1.0, 1.0, 1.0));
        assert!(angle_between(squad(q0, q1, s0, s1, 0.0), q0) < 1e-12);
        assert!(angle_between(squad(q0, q1, s0, s1, 1.0), q1) < 1e-12);
    }

    #[test]
    fn hemisphere_alignment_keeps_the_rotation() {
        let reference = sample(0.2, DVec3::X);
        let q = -sample(0.4, DVec3::X);
        let aligned = align_hemisphere(reference, q);
        assert!(reference.dot(aligned) >= 0.0);
        assert!(angle_between(aligned, q) < 1e-12);
    }
}

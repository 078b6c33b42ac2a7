// SPDX-License-Identifier: MIT OR Apache-2.0
//! The geometry of arm directions: humerothoracic angles, the hanging
//! arm's swing and the humerus's twist, and the small numerical tools of arm
//! mode (a polynomial atan2 for the baked map's inputs, a slerp without libm
//! calls for the extension's blends, 2 × 2 solves for the reference).

use glam::{DQuat, DVec3};

/// The humerus axis from GH to the elbow, in the humerus frame (ISB y runs from the elbow to GH).
pub const HUMERUS_AXIS: DVec3 = DVec3::NEG_Y;

/// The humerothoracic angles (degrees) of a unit direction: elevation from the
/// hanging arm (0 = down, 180 = straight up) and plane of elevation (0 = lateral,
/// 90 = anterior), in (-180, 180].
pub fn direction_angles_deg(direction: DVec3) -> (f64, f64) {
    let horizontal = (direction.x * direction.x + direction.z * direction.z).sqrt();
    let elevation = horizontal.atan2(-direction.y).to_degrees();
    let plane = direction.x.atan2(direction.z).to_degrees();
    (elevation, plane)
}

/// The unit direction of humerothoracic angles in degrees (inverse of [`direction_angles_deg`]).
pub fn direction_from_angles_deg(elevation_deg: f64, plane_deg: f64) -> DVec3 {
    let (elevation, plane) = (elevation_deg.to_radians(), plane_deg.to_radians());
    DVec3::new(
        elevation.sin() * plane.sin(),
        -elevation.cos(),
        elevation.sin() * plane.cos(),
    )
}

/// The minimal rotation that takes the hanging arm (−y) to `direction` (unit).
/// Straight up, where every axis in the horizontal plane would do, it is the
/// limit along the sagittal plane: 180° about z.
pub fn swing_from_hanging(direction: DVec3) -> DQuat {
    // q = (a × b, 1 + a·b) normalised, with a = −y, b = direction.
    let q = DQuat::from_xyzw(-direction.z, 0.0, direction.x, 1.0 - direction.y);
    let length = q.length();
    if length < 1e-12 {
        DQuat::from_xyzw(0.0, 0.0, 1.0, 0.0)
    } else {
        q / length
    }
}

/// The twist (radians) of a humerus orientation about its own axis, after the
/// minimal swing: `humerus = swing_from_hanging(axis) * q_y(twist)`.
pub(crate) fn twist_rad(humerus_in_thorax: DQuat) -> f64 {
    let axis = humerus_in_thorax * HUMERUS_AXIS;
    let twist = swing_from_hanging(axis).conjugate() * humerus_in_thorax;
    2.0 * twist.y.atan2(twist.w)
}

/// An odd polynomial of degree 19 for atan on [0, 1], within 1.4e-9 rad
/// (least squares on 600 Chebyshev points of [0, 1], fitted for this crate).
pub(crate) const PRECISE_ATAN: [f64; 10] = [
    0.999_999_977_636_841,
    -0.333_331_506_236_734_4,
    0.199_958_026_689_192_4,
    -0.142_416_033_641_211_86,
    0.108_520_500_338_550_72,
    -0.081_447_208_968_422_9,
    0.053_931_567_583_300_345,
    -0.027_463_749_397_890_983,
    0.009_044_044_924_887_779,
    -0.001_397_455_938_283_440_9,
];

/// `atan2(y, x)` from an odd polynomial for atan on [0, 1] (coefficients of
/// x, x³, x⁵, …), extended to every quadrant by symmetry. 0 for (0, 0).
#[inline]
pub(crate) fn approximate_atan2(y: f64, x: f64, atan: &[f64]) -> f64 {
    let (ax, ay) = (x.abs(), y.abs());
    let (small, large) = if ay > ax { (ax, ay) } else { (ay, ax) };
    if large == 0.0 {
        return 0.0;
    }
    let ratio = small / large;
    let square = ratio * ratio;
    let mut angle = atan[atan.len() - 1];
    for &coefficient in atan[..atan.len() - 1].iter().rev() {
        angle = angle * square + coefficient;
    }
    angle *= ratio;
    if ay > ax {
        angle = std::f64::consts::FRAC_PI_2 - angle;
    }
    if x < 0.0 {
        angle = std::f64::consts::PI - angle;
    }
    if y < 0.0 {
        -angle
    } else {
        angle
    }
}

/// Spherical linear interpolation of unit quaternions for the extension's
/// blends, without libm calls: the arc from [`PRECISE_ATAN`] (1.4e-9
/// rad) and sines from their Taylor series to degree 15 (6.1e-12 on [0, π/2]).
/// Agrees with [`crate::interpolation::slerp`] within 3e-9 rad.
pub(crate) fn blend_slerp(from: DQuat, to: DQuat, t: f64) -> DQuat {
    let arc = 2.0 * approximate_atan2((from - to).length(), (from + to).length(), &PRECISE_ATAN);
    if arc < 1e-6 {
        return (from * (1.0 - t) + to * t).normalize();
    }
    let sin_arc = taylor_sin(arc);
    let weight_from = taylor_sin((1.0 - t) * arc) / sin_arc;
    let weight_to = taylor_sin(t * arc) / sin_arc;
    (from * weight_from + to * weight_to).normalize()
}

/// `sin(x)` for x in [0, π], by the Taylor series to degree 15 about 0 after
/// folding x into [0, π/2] (error below 6.1e-12).
pub(super) fn taylor_sin(x: f64) -> f64 {
    let x = if x > std::f64::consts::FRAC_PI_2 {
        std::f64::consts::PI - x
    } else {
        x
    };
    // 1 / ((2k)(2k + 1)) for k = 1..=7, so that Horner's scheme over the
    // terms x^(2k+1) / (2k+1)! needs no division.
    const RATIOS: [f64; 7] = [
        1.0 / 6.0,
        1.0 / 20.0,
        1.0 / 42.0,
        1.0 / 72.0,
        1.0 / 110.0,
        1.0 / 156.0,
        1.0 / 210.0,
    ];
    let square = x * x;
    let mut sum = 1.0;
    for ratio in RATIOS.iter().rev() {
        sum = 1.0 - sum * square * ratio;
    }
    x * sum
}

/// The solution of the 2 × 2 system `jacobian · step = residual`, or `None`
/// when the determinant is NaN or at most `smallest` in size.
#[inline]
pub(crate) fn solve_2x2(
    jacobian: [[f64; 2]; 2],
    residual: [f64; 2],
    smallest: f64,
) -> Option<[f64; 2]> {
    let determinant = jacobian[0][0] * jacobian[1][1] - jacobian[0][1] * jacobian[1][0];
    if determinant.is_nan() || determinant.abs() <= smallest {
        return None;
    }
    let inverse = 1.0 / determinant;
    Some([
        (jacobian[1][1] * residual[0] - jacobian[0][1] * residual[1]) * inverse,
        (jacobian[0][0] * residual[1] - jacobian[1][0] * residual[0]) * inverse,
    ])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::interpolation::align_hemisphere;
    use crate::rotation::angle_between;

    #[test]
    fn direction_angles_round_trip() {
        for (elevation, plane) in [(30.0, 0.0), (90.0, 90.0), (120.0, -45.0), (5.0, 170.0)] {
            let d = direction_from_angles_deg(elevation, plane);
            let (e, p) = direction_angles_deg(d);
            assert!((e - elevation).abs() < 1e-9 && (p - plane).abs() < 1e-9);
        }
        assert_eq!(direction_angles_deg(DVec3::NEG_Y).0, 0.0);
        assert_eq!(direction_angles_deg(DVec3::Y).0, 180.0);
        // Frontal abduction points laterally, sagittal flexion anteriorly.
        assert!((direction_from_angles_deg(90.0, 0.0) - DVec3::Z).length() < 1e-12);
        assert!((direction_from_angles_deg(90.0, 90.0) - DVec3::X).length() < 1e-12);
    }

    #[test]
    fn swing_takes_the_hanging_arm_to_the_direction() {
        for (elevation, plane) in [(0.0, 0.0), (45.0, 30.0), (120.0, -100.0), (179.9, 10.0)] {
            let d = direction_from_angles_deg(elevation, plane);
            assert!((swing_from_hanging(d) * HUMERUS_AXIS - d).length() < 1e-9);
        }
        assert!((swing_from_hanging(DVec3::Y) * HUMERUS_AXIS - DVec3::Y).length() < 1e-12);
    }

    #[test]
    fn twist_recovers_the_axial_rotation() {
        let d = direction_from_angles_deg(70.0, 25.0);
        for twist in [-2.0, -0.5, 0.0, 1.0, 3.0] {
            let h = swing_from_hanging(d) * DQuat::from_rotation_y(twist);
            assert!((twist_rad(h) - twist).abs() < 1e-9);
        }
    }

    #[test]
    fn approximate_atan2_is_within_its_bounds() {
        for (atan, bound, floor) in [(&PRECISE_ATAN[..], 1.4e-9, 1e-10)] {
            let mut worst: f64 = 0.0;
            for k in 0..100_000 {
                let angle =
                    -std::f64::consts::PI + k as f64 * 2.0 * std::f64::consts::PI / 99_999.0;
                for radius in [1e-3, 1.0, 7.5] {
                    let (y, x) = (radius * angle.sin(), radius * angle.cos());
                    worst = worst.max((approximate_atan2(y, x, atan) - y.atan2(x)).abs());
                }
            }
            assert!(worst < bound, "{worst}");
            assert!(worst > floor, "the bound is tight: {worst}");
            assert_eq!(approximate_atan2(0.0, 0.0, atan), 0.0);
            assert_eq!(approximate_atan2(0.0, 2.0, atan), 0.0);
        }
    }

    #[test]
    fn blend_slerp_agrees_with_slerp() {
        assert!((0..=1000)
            .map(|k| k as f64 * std::f64::consts::PI / 1000.0)
            .all(|x| (taylor_sin(x) - x.sin()).abs() < 6.1e-12));
        let mut worst: f64 = 0.0;
        for k in 0..500 {
            let a = DQuat::from_euler(glam::EulerRot::YXZ, 0.1 * k as f64, 0.3, -0.2);
            let b = DQuat::from_euler(glam::EulerRot::YXZ, -0.7, 0.013 * k as f64, 1.1);
            let b = align_hemisphere(a, b);
            for t in [0.0, 0.1, 0.5, 0.77, 1.0] {
                let fast = blend_slerp(a, b, t);
                worst = worst.max(angle_between(fast, crate::interpolation::slerp(a, b, t)));
            }
        }
        assert!(worst < 3e-9, "{worst}");
    }
}

// SPDX-License-Identifier: MIT OR Apache-2.0
//! The geometry of arm directions: humerothoracic angles, the hanging
//! arm's swing and the humerus's twist, and the small numerical tools of arm
//! mode (a polynomial atan2 for the baked map's inputs, a slerp without libm
//! calls for the extension's blends, 2 × 2 solves for the reference).

use glam::{DQuat, DVec3, Quat, Vec3, Vec4};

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

/// A direction above the horizon is straight up for the f32 swings where
/// its horizontal part's square times this is less than its squared
/// length: where the f64 swing's unit quaternion is shorter than 1e-12.
/// Scaled on the horizontal side, since the bound times the squared length
/// would underflow for short directions (and a product that overflows is
/// not straight up).
const STRAIGHT_UP_SCALE: f32 = 1e24;

/// [`swing_from_hanging`] in f32 for a direction whose length is `length`,
/// at the working scale or unit (as `swing_direction_f32` in the solver's
/// checks gives it: further from unit, the swing's squares can fall among
/// f32's subnormals next to straight up), times a positive factor (callers
/// normalise what they build from it): the unit direction's
/// `(−z, 0, x, 1 − y)` times the length, `(−z, 0, x, length − y)`, which
/// needs the direction's length
/// but not the direction normalised (a division and three products fewer
/// per direction call: direction singles through the C ABI 1-1.6% faster
/// on the Zen 5 machine, `glm_peer`, six runs alternating). `length − y`
/// is taken as `(x² + z²) / (length + y)` above the horizon, where the
/// subtraction would lose the digits that place an arm near straight up:
/// both computed and one selected, since the sign of y over scattered
/// directions is a coin flip that a branch would mispredict half the time.
#[inline]
pub(crate) fn swing_from_hanging_f32(direction: Vec3, length: f32) -> Quat {
    let Vec3 { x, y, z } = direction;
    let horizontal_squared = x * x + z * z;
    // Straight up as the f64 swing sees it: the same limit, 180° about z.
    if (y > 0.0) & (horizontal_squared * STRAIGHT_UP_SCALE < length * length) {
        return Quat::from_xyzw(0.0, 0.0, 1.0, 0.0);
    }
    let w = select(y > 0.0, horizontal_squared / (length + y), length - y);
    Quat::from_xyzw(-z, 0.0, x, w)
}

/// [`swing_from_hanging_f32`] of four directions given component by
/// component with their lengths, lane by lane the same quaternions: the
/// division above the horizon for all four in one, and straight up by a
/// select rather than a return (direction batches through the C ABI 2-3%
/// faster on the Zen 5 machine, `glm_peer`, five runs alternating).
#[inline(always)]
pub(crate) fn swings_from_hanging_f32_four([x, y, z]: [Vec4; 3], length: Vec4) -> [Quat; 4] {
    let horizontal_squared = x * x + z * z;
    let above = y.cmpgt(Vec4::ZERO);
    let w = Vec4::select(above, horizontal_squared / (length + y), length - y);
    let straight_up = above & (horizontal_squared * STRAIGHT_UP_SCALE).cmplt(length * length);
    let qx = Vec4::select(straight_up, Vec4::ZERO, -z);
    let qz = Vec4::select(straight_up, Vec4::ONE, x);
    let qw = Vec4::select(straight_up, Vec4::ZERO, w);
    std::array::from_fn(|k| Quat::from_xyzw(qx[k], 0.0, qz[k], qw[k]))
}

/// `swing · twist` for a swing of [`swing_from_hanging_f32`] (no y
/// component) and the twist about y whose half angle has the tangent
/// `tan_half`, as the rotation (0, tan_half, 0, 1) (not unit: its scale,
/// 1/cos of the half angle, is the caller's to take out), with the products
/// of those zeros and ones left out: 4 products and 2 sums instead of a
/// general quaternion product's 16 and 12, the same values (the terms left
/// out are exact zeros, the factors exact ones).
#[inline(always)]
pub(crate) fn swing_then_twist_f32(swing: Quat, tan_half: f32) -> Quat {
    let [sx, _, sz, sw] = swing.to_array();
    Quat::from_xyzw(sx - sz * tan_half, sw * tan_half, sx * tan_half + sz, sw)
}

/// `v` rotated by `q`, times `q`'s squared length: the homogeneous form of
/// the rotation, which needs no unit `q` (so no square root and division
/// before it: where only a direction matters, its scale does not).
#[inline(always)]
pub(crate) fn scaled_rotation(q: Quat, v: Vec3) -> Vec3 {
    let axis = Vec3::new(q.x, q.y, q.z);
    let w = q.w;
    v * (w * w - axis.length_squared()) + axis * (2.0 * axis.dot(v)) + axis.cross(v) * (2.0 * w)
}

/// [`scaled_rotation`] of the hanging axis (0, −1, 0): the humerus axis of
/// a humerus orientation, times its squared length. Written out, because the
/// general form multiplies the axis's zeros as well (f32 cannot drop `0 · x`:
/// it is NaN for an infinite x), which costs arm mode half again its
/// direction's instructions.
#[inline(always)]
pub(crate) fn scaled_hanging_axis(q: Quat) -> Vec3 {
    let [x, y, z, w] = q.to_array();
    Vec3::new(
        2.0 * (w * z - x * y),
        (x * x + z * z) - (w * w + y * y),
        -2.0 * (y * z + w * x),
    )
}

/// [`scaled_rotation`] of the z axis (0, 0, 1), written out for the reason
/// [`scaled_hanging_axis`] is: the clavicle's line from SC to AC, in rig
/// mode.
#[inline(always)]
pub(crate) fn scaled_z_axis(q: Quat) -> Vec3 {
    let [x, y, z, w] = q.to_array();
    Vec3::new(
        2.0 * (x * z + w * y),
        2.0 * (y * z - w * x),
        (w * w + z * z) - (x * x + y * y),
    )
}

/// `yes` where `condition` holds, `no` otherwise: between two values
/// already computed, in the float registers, which compilers turn into a
/// compare mask and no branch (a mask on the integer bits would be turned
/// into a conditional move, and that, in loops, back into a branch).
#[inline(always)]
pub(crate) fn select(condition: bool, yes: f32, no: f32) -> f32 {
    if condition {
        yes
    } else {
        no
    }
}

/// Abramowitz and Stegun 4.4.49: atan x = x Σ a_k x^2k on [0, 1].
const ATAN_SERIES_F64: [f64; 9] = [
    1.0, // the leading term, added exactly
    -0.333_331_452_8,
    0.199_935_508_5,
    -0.142_088_994_4,
    0.106_562_639_3,
    -0.075_289_640_0,
    0.042_909_613_8,
    -0.016_165_736_7,
    0.002_866_225_7,
];

/// [`ATAN_SERIES_F64`] in f32.
const ATAN_SERIES: [f32; 9] = [
    ATAN_SERIES_F64[0] as f32,
    ATAN_SERIES_F64[1] as f32,
    ATAN_SERIES_F64[2] as f32,
    ATAN_SERIES_F64[3] as f32,
    ATAN_SERIES_F64[4] as f32,
    ATAN_SERIES_F64[5] as f32,
    ATAN_SERIES_F64[6] as f32,
    ATAN_SERIES_F64[7] as f32,
    ATAN_SERIES_F64[8] as f32,
];

/// `atan2(y, x)` in f32 for the run time's direction angles, within 3e-7
/// rad (0 for (0, 0); the f64 [`approximate_atan2`] reduces the range
/// instead, for its 2.8e-9 rad): the ratio of the smaller to the larger coordinate (in [0, 1])
/// in Hastings' odd polynomial of degree 17 (Abramowitz and Stegun 4.4.49,
/// within 2e-8 rad on [0, 1]; the rest is f32 rounding, half an ulp of π
/// alone 1.2e-7), evaluated by Estrin's scheme. One division and a
/// polynomial four products deep: these angles start every evaluation, so
/// the length of their chain of dependent steps is the run time's (a second
/// division for a range reduction and a Horner series cost about twice as
/// long). Both sides of every case are computed and one is selected,
/// without branches: scattered directions fall on either side at random,
/// and a mispredicted branch costs more than the work it would skip.
#[inline]
pub(crate) fn approximate_atan2_f32(y: f32, x: f32) -> f32 {
    approximate_atan2_f32x4(Vec4::splat(y), Vec4::splat(x)).x
}

/// [`approximate_atan2_f32`] of four (y, x) pairs at once, lane by lane the
/// same operations (so each lane is the scalar answer, bit for bit): the
/// run time's two direction angles for the price of one.
#[inline(always)]
pub(crate) fn approximate_atan2_f32x4(y: Vec4, x: Vec4) -> Vec4 {
    atan2_in_units_f32x4(y, x, 1.0)
}

/// [`approximate_atan2_f32x4`] in degrees: the ratio scaled to degrees
/// beside its square, so that the angles come out in degrees without a
/// product after the polynomial, on the chain of dependent steps that
/// every arm evaluation starts with.
#[inline(always)]
pub(crate) fn approximate_atan2_deg_f32x4(y: Vec4, x: Vec4) -> Vec4 {
    atan2_in_units_f32x4(y, x, 1f32.to_degrees())
}

/// The arctangent of [`approximate_atan2_f32x4`] in units of `unit`
/// radians (1 for radians: then the same operations, bit for bit).
#[inline(always)]
fn atan2_in_units_f32x4(y: Vec4, x: Vec4, unit: f32) -> Vec4 {
    use std::f32::consts::{FRAC_PI_2, PI};
    let (ax, ay) = (x.abs(), y.abs());
    let steep = ay.cmpgt(ax);
    let (small, large) = (Vec4::select(steep, ax, ay), Vec4::select(steep, ay, ax));
    let ratio = small / large;
    let t = ratio * ratio;
    let t2 = t * t;
    let t4 = t2 * t2;
    let a = |k: usize| Vec4::splat(ATAN_SERIES[k]);
    // x + x·t·(a₁ + a₂t + …): the leading term exact, the correction (at
    // most a fifth of it) carrying the rounding.
    let low = (a(1) + a(2) * t) + (a(3) + a(4) * t) * t2;
    let high = (a(5) + a(6) * t) + (a(7) + a(8) * t) * t2;
    let scaled = ratio * unit;
    let angle = scaled + (scaled * t) * (low + high * t4);
    let angle = Vec4::select(steep, Vec4::splat(FRAC_PI_2 * unit) - angle, angle);
    let angle = Vec4::select(x.cmplt(Vec4::ZERO), Vec4::splat(PI * unit) - angle, angle);
    // The sign by its bit, not a select: compilers made that one a branch,
    // which the sign of a scattered direction's coordinate mispredicts half
    // the time (atan2(−0, x) is then −angle, as IEEE's atan2 has it); 0 for
    // (0, 0), where the ratio is 0/0.
    Vec4::select(large.cmpeq(Vec4::ZERO), Vec4::ZERO, angle.copysign(y))
}

/// The twist (radians) of a humerus orientation about its own axis, after the
/// minimal swing: `humerus = swing_from_hanging(axis) * q_y(twist)`.
pub(crate) fn twist_rad(humerus_in_thorax: DQuat) -> f64 {
    let axis = humerus_in_thorax * HUMERUS_AXIS;
    let twist = swing_from_hanging(axis).conjugate() * humerus_in_thorax;
    2.0 * twist.y.atan2(twist.w)
}

/// `atan2(y, x)` without a libm call, within 2.8e-9 rad; 0 for (0, 0).
/// The ratio of the smaller to the larger magnitude (in [0, 1]) is brought
/// into [0, tan 15°] by `atan r = 30° + atan((r√3 − 1) / (r + √3))`, where
/// atan's Taylor series to x¹¹ is within x¹³/13 ≤ 2.8e-9 (alternating); the
/// quadrant follows by symmetry. Six terms where [0, 1] would need twenty:
/// arm mode calls it twice per evaluation.
#[inline]
pub(crate) fn approximate_atan2(y: f64, x: f64) -> f64 {
    use std::f64::consts::{FRAC_PI_2, FRAC_PI_6, PI};
    const TAN_15_DEG: f64 = 0.267_949_192_431_122_7;
    const SQRT_3: f64 = 1.732_050_807_568_877_2;
    let (ax, ay) = (x.abs(), y.abs());
    let (small, large) = if ay > ax { (ax, ay) } else { (ay, ax) };
    if large == 0.0 {
        return 0.0;
    }
    let ratio = small / large;
    let (reduced, base) = if ratio > TAN_15_DEG {
        ((ratio * SQRT_3 - 1.0) / (ratio + SQRT_3), FRAC_PI_6)
    } else {
        (ratio, 0.0)
    };
    let square = reduced * reduced;
    let series = 1.0
        + square
            * (-1.0 / 3.0
                + square
                    * (1.0 / 5.0 + square * (-1.0 / 7.0 + square * (1.0 / 9.0 - square / 11.0))));
    let mut angle = base + reduced * series;
    if ay > ax {
        angle = FRAC_PI_2 - angle;
    }
    if x < 0.0 {
        angle = PI - angle;
    }
    if y < 0.0 {
        -angle
    } else {
        angle
    }
}

/// A shortest-arc slerp of unit quaternions without libm calls, for one
/// float type: where `near_weights(cos Ω, t)` gives slerp's weights outright,
/// their sum (unit to the weights' precision); otherwise the arc from the
/// polynomial atan2, sines from their Taylor series, or the lerp below
/// `small_arc` (where the two differ by about arc³/12), normalised.
macro_rules! blend_slerp {
    ($(#[$attribute:meta])* $name:ident($quat:ty, $float:ty), $atan2:ident, $sin:ident, $small_arc:expr, $near_weights:expr) => {
        $(#[$attribute])*
        pub(crate) fn $name(from: $quat, to: $quat, t: $float) -> $quat {
            // The shorter way round: `to` or `−to`, whichever lies in
            // `from`'s hemisphere, by the dot product's sign (no branch).
            let dot = from.dot(to);
            let (to, dot) = (to * (1.0 as $float).copysign(dot), dot.abs());
            let near_weights: fn($float, $float) -> Option<[$float; 2]> = $near_weights;
            if let Some([from_weight, to_weight]) = near_weights(dot, t) {
                return from * from_weight + to * to_weight;
            }
            let arc = 2.0 * $atan2((from - to).length(), (from + to).length());
            let blend = if arc < $small_arc {
                from * (1.0 - t) + to * t
            } else {
                from * $sin((1.0 - t) * arc) + to * $sin(t * arc)
            };
            blend.normalize()
        }
    };
}

blend_slerp!(
    /// Spherical linear interpolation of unit quaternions for the extension's
    /// blends, without libm calls: the arc from [`approximate_atan2`] (2.8e-9
    /// rad) and sines from their Taylor series to degree 15 (6.1e-12 on [0, π/2]).
    /// Agrees with [`crate::interpolation::slerp`] within 3e-9 rad.
    blend_slerp(DQuat, f64),
    approximate_atan2,
    taylor_sin,
    1e-6,
    |_, _| None
);

blend_slerp!(
    /// [`blend_slerp`](fn@blend_slerp) in f32 for rig mode's per-frame blend: rotations
    /// within 57.9° of each other by [`near_slerp_weights_f32`] (unit within
    /// 4e-7, not normalised again); wider ones
    /// by the arc from [`approximate_atan2_f32`] (3e-7 rad) and sines to
    /// degree 11 (5.7e-8 on [0, π/2]); no libm call, where glam's slerp
    /// makes four.
    #[inline(always)]
    blend_slerp_f32(Quat, f32),
    approximate_atan2_f32,
    taylor_sin_f32,
    1e-3,
    near_slerp_weights_f32
);

/// Slerp's weights `sin((1 − t)Ω) / sin Ω` and `sin(tΩ) / sin Ω` for unit
/// quaternions `dot = cos Ω` apart, when Ω ≤ 28.9° (rotations within 57.9° of
/// each other, where rig mode's blends between the animation's clavicle and
/// the data's nearly always are), with no square root, arctangent or sine:
/// the hypergeometric series `sin(tΩ) / sin Ω = t · Σ a_k z^k` in
/// `z = sin²(Ω/2) = (1 − dot) / 2`, `a_0 = 1`,
/// `a_k = a_(k−1) · (k² − t²) / (k (k + ½))`. For t in [0, 1] every a_k is in
/// [0, 1], so the seven terms kept are within `z⁷ / (1 − z)` ≤ 2.9e-9 of the
/// sum for z ≤ 1/16 (cos Ω ≥ 7/8). `None` for wider arcs (and NaN).
#[inline(always)]
fn near_slerp_weights_f32(dot: f32, t: f32) -> Option<[f32; 2]> {
    const Z_MAX: f32 = 1.0 / 16.0;
    let z = 0.5 * (1.0 - dot);
    // Below zero only by rounding for unit inputs; false for NaN.
    if !(-1e-3..=Z_MAX).contains(&z) {
        return None;
    }
    let (z2, z4) = (z * z, z * z * z * z);
    // Σ a_k z^k for both weights at once (lanes 1 − t and t): the a_k by
    // products of about half their length, the sum in Estrin's form (both
    // to keep the chain of dependent operations short).
    let lanes = Vec4::new(1.0 - t, t, 0.0, 0.0);
    let square = lanes * lanes;
    let ratio = |k: f32| (Vec4::splat(k * k) - square) * (1.0 / (k * (k + 0.5)));
    let (r1, r2, r3, r4, r5, r6) = (
        ratio(1.0),
        ratio(2.0),
        ratio(3.0),
        ratio(4.0),
        ratio(5.0),
        ratio(6.0),
    );
    let a2 = r1 * r2;
    let a4 = a2 * (r3 * r4);
    let (a3, a5, a6) = (a2 * r3, a4 * r5, a4 * (r5 * r6));
    let sum = (1.0 + r1 * z) + (a2 + a3 * z) * z2 + (a4 + a5 * z + a6 * z2) * z4;
    let weights = lanes * sum;
    Some([weights.x, weights.y])
}

/// `sin(x)` for x in [0, π] in f32: the Taylor series to degree 11 after
/// folding x into [0, π/2] (truncation below 5.7e-8).
#[inline]
fn taylor_sin_f32(x: f32) -> f32 {
    let x = if x > std::f32::consts::FRAC_PI_2 {
        std::f32::consts::PI - x
    } else {
        x
    };
    let square = x * x;
    let mut sum = 1.0;
    for &ratio in SINE_RATIOS[..5].iter().rev() {
        sum = 1.0 - sum * square * ratio as f32;
    }
    x * sum
}

/// 1 / ((2k)(2k + 1)) for k = 1..=7, so that Horner's scheme over the
/// Taylor terms x^(2k+1) / (2k+1)! of the sine needs no division.
const SINE_RATIOS: [f64; 7] = [
    1.0 / 6.0,
    1.0 / 20.0,
    1.0 / 42.0,
    1.0 / 72.0,
    1.0 / 110.0,
    1.0 / 156.0,
    1.0 / 210.0,
];

/// `sin(x)` for x in [0, π], by the Taylor series to degree 15 about 0 after
/// folding x into [0, π/2] (error below 6.1e-12).
pub(super) fn taylor_sin(x: f64) -> f64 {
    let x = if x > std::f64::consts::FRAC_PI_2 {
        std::f64::consts::PI - x
    } else {
        x
    };
    let square = x * x;
    let mut sum = 1.0;
    for ratio in SINE_RATIOS.iter().rev() {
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

    /// Four swings at once are the four single swings, bit for bit, at any
    /// scale: above and below the horizon, on it, and straight up and down
    /// (signed zeros included), as well as over the sphere.
    #[test]
    fn four_swings_at_once_are_the_single_swings() {
        let mut unit = crate::test_stream::unit_stream(0xD1B5_4A32_D192_ED03);
        let mut directions = vec![
            Vec3::new(0.0, 1.0, 0.0),
            Vec3::new(-0.0, 1e-14, 0.0),
            Vec3::new(0.0, 1.0, -0.0),
            Vec3::new(1e-13, 1.0, 0.0),
            Vec3::new(0.0, -1.0, 0.0),
            Vec3::new(1.0, 0.0, 0.0),
            Vec3::new(0.0, -0.0, -1.0),
            Vec3::new(0.6, 0.0, 0.8),
        ];
        for k in 0..100_000 {
            let scale = 10f32.powi(k % 29 - 14);
            let mut axis = || (2.0 * unit() - 1.0) as f32;
            directions.push(Vec3::new(axis(), axis(), axis()) * scale);
        }
        for four in directions.chunks_exact(4) {
            let component = |axis: usize| Vec4::from_array(std::array::from_fn(|k| four[k][axis]));
            let lengths = Vec4::from_array(std::array::from_fn(|k| four[k].length()));
            let swings =
                swings_from_hanging_f32_four([component(0), component(1), component(2)], lengths);
            for (k, &direction) in four.iter().enumerate() {
                let single = swing_from_hanging_f32(direction, direction.length());
                assert_eq!(
                    swings[k].to_array().map(f32::to_bits),
                    single.to_array().map(f32::to_bits),
                    "{direction:?}"
                );
            }
        }
    }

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
        // The f32 swing agrees with it, also near and exactly straight up.
        for d in [
            direction_from_angles_deg(45.0, 30.0),
            direction_from_angles_deg(179.99, 10.0),
            DVec3::new(0.0, 1.0, 1.2e-16),
            DVec3::Y,
            DVec3::NEG_Y,
        ] {
            // At any scale: the length given with it.
            for scale in [1e-15f32, 1e-6, 1.0, 3.7e5, 1e15] {
                let scaled = d.as_vec3() * scale;
                let f32_swing = swing_from_hanging_f32(scaled, scaled.length())
                    .normalize()
                    .as_dquat();
                let error = crate::rotation::angle_between(f32_swing, swing_from_hanging(d));
                assert!(error < 1e-5, "{d:?} {scale}: {error}");
            }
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
    fn scaled_rotation_is_the_rotation_times_the_squared_length() {
        for k in 0..1000 {
            let a = k as f32 * 0.731;
            let q = Quat::from_xyzw(a.sin(), (1.7 * a).cos(), (0.3 * a).sin(), (2.9 * a).cos());
            let v = Vec3::new(
                (0.4 * a).cos(),
                (1.1 * a).sin() - 0.5,
                (2.3 * a).cos() * 2.0,
            );
            let scale = 10f32.powf((k % 7) as f32 - 3.0);
            let expected = q.normalize() * v * q.length_squared() * scale * scale;
            let rotated = scaled_rotation(q * scale, v);
            assert!(
                (rotated - expected).length() <= 1e-6 * expected.length(),
                "{q:?} {v:?} {scale}"
            );
        }
    }

    /// The swing-then-twist product written out is glam's general product
    /// with the twist (0, tan, 0, 1), bit for bit, over 10,000 directions
    /// and twists up to 97° either way.
    #[test]
    fn swing_then_twist_is_the_general_product() {
        for k in 0..10_000 {
            let a = k as f32 * 0.618;
            let direction = Vec3::new((1.3 * a).sin(), (0.7 * a).cos(), (2.1 * a).sin());
            let swing = swing_from_hanging_f32(direction, direction.length());
            let tan_half = (0.5 * (3.7 * a).sin() * 1.7).tan();
            let twist = Quat::from_xyzw(0.0, tan_half, 0.0, 1.0);
            let general = swing * twist;
            let written_out = swing_then_twist_f32(swing, tan_half);
            assert_eq!(
                general.to_array().map(f32::to_bits),
                written_out.to_array().map(f32::to_bits),
                "{direction:?} {twist:?}"
            );
        }
    }

    /// The axes written out are the general scaled rotation of their axes,
    /// over 1,000 rotations at seven scales.
    #[test]
    fn written_out_axes_are_the_scaled_rotations_of_their_axes() {
        let axes = [
            (scaled_hanging_axis as fn(Quat) -> Vec3, Vec3::NEG_Y),
            (scaled_z_axis, Vec3::Z),
        ];
        for (written_out, axis) in axes {
            for k in 0..1000 {
                let a = k as f32 * 0.731;
                let q = Quat::from_xyzw(a.sin(), (1.7 * a).cos(), (0.3 * a).sin(), (2.9 * a).cos());
                let scale = 10f32.powf((k % 7) as f32 - 3.0);
                let expected = scaled_rotation(q * scale, axis);
                let got = written_out(q * scale);
                assert!(
                    (got - expected).length() <= 1e-6 * expected.length(),
                    "{axis:?} {q:?} {scale}"
                );
            }
        }
    }

    #[test]
    fn approximate_atan2_is_within_its_bounds() {
        for (bound, floor) in [(2.8e-9, 1e-10)] {
            let mut worst: f64 = 0.0;
            for k in 0..100_000 {
                let angle =
                    -std::f64::consts::PI + k as f64 * 2.0 * std::f64::consts::PI / 99_999.0;
                for radius in [1e-3, 1.0, 7.5] {
                    let (y, x) = (radius * angle.sin(), radius * angle.cos());
                    worst = worst.max((approximate_atan2(y, x) - y.atan2(x)).abs());
                }
            }
            assert!(worst < bound, "{worst}");
            let mut worst_f32: f64 = 0.0;
            for k in 0..100_000 {
                let angle =
                    -std::f32::consts::PI + k as f32 * 2.0 * std::f32::consts::PI / 99_999.0;
                for radius in [1e-3f32, 1.0, 7.5] {
                    let (y, x) = (radius * angle.sin(), radius * angle.cos());
                    let exact = f64::from(y).atan2(f64::from(x));
                    worst_f32 =
                        worst_f32.max((f64::from(approximate_atan2_f32(y, x)) - exact).abs());
                }
            }
            assert!(worst_f32 < 3e-7, "f32: {worst_f32}");
            assert!(worst > floor, "the bound is tight: {worst}");
            assert_eq!(approximate_atan2(0.0, 0.0), 0.0);
            assert_eq!(approximate_atan2_f32(0.0, 0.0), 0.0);
            assert_eq!(approximate_atan2(0.0, 2.0), 0.0);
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

    /// The series weights against slerp's sine ratios (f64) for arcs up to
    /// the limit, and no answer beyond it.
    #[test]
    fn near_slerp_weights_are_the_sine_ratios() {
        let mut worst: f64 = 0.0;
        for k in 0..=289 {
            let arc = (0.1 * k as f64).to_radians();
            for j in 0..=20 {
                let t = j as f64 / 20.0;
                let [from, to] = near_slerp_weights_f32(arc.cos() as f32, t as f32).unwrap();
                let exact = |t: f64| {
                    if arc == 0.0 {
                        t
                    } else {
                        (t * arc).sin() / arc.sin()
                    }
                };
                worst = worst
                    .max((f64::from(from) - exact(1.0 - t)).abs())
                    .max((f64::from(to) - exact(t)).abs());
            }
        }
        println!("series weights within {worst:.1e}");
        assert!(worst < 2e-7, "{worst}");
        assert_eq!(near_slerp_weights_f32(1.0, 0.3), Some([1.0 - 0.3, 0.3]));
        assert!(near_slerp_weights_f32(30f32.to_radians().cos(), 0.5).is_none());
        assert!(near_slerp_weights_f32(f32::NAN, 0.5).is_none());
    }

    /// The f32 blend: its sines, and the blend against the f64 slerp over
    /// pairs from nearly equal to a half turn apart.
    #[test]
    fn f32_blend_slerp_agrees_with_slerp() {
        assert!((0..=1000)
            .map(|k| k as f32 * std::f32::consts::PI / 1000.0)
            .all(|x| (f64::from(taylor_sin_f32(x)) - f64::from(x).sin()).abs() < 3e-7));
        let (mut worst, mut worst_length): (f64, f64) = (0.0, 0.0);
        for k in 0..500 {
            let a = DQuat::from_euler(glam::EulerRot::YXZ, 0.1 * k as f64, 0.3, -0.2);
            let b = DQuat::from_euler(glam::EulerRot::YXZ, -0.7, 0.013 * k as f64, 1.1);
            let b = align_hemisphere(a, b);
            let near = (a * DQuat::from_rotation_x(1e-4 * k as f64)).normalize();
            // Rotations 0.2° to 100° apart: across the series' 57.9° limit.
            let apart = (a * DQuat::from_rotation_y((0.2 * k as f64).to_radians())).normalize();
            for to in [b, near, apart] {
                for t in [0.0f32, 0.1, 0.5, 0.77, 1.0] {
                    let fast = blend_slerp_f32(a.as_quat(), to.as_quat(), t).as_dquat();
                    let exact = crate::interpolation::slerp(a, to, f64::from(t));
                    worst = worst.max(angle_between(fast, exact));
                    worst_length = worst_length.max((fast.length() - 1.0).abs());
                }
            }
        }
        assert!(worst < 1e-6, "{worst}");
        // Unit: normalised, or the series' weights (not normalised again).
        assert!(worst_length < 4e-7, "{worst_length}");
    }
}

//! Rig inputs and descriptions checked: every field finite and not zero,
//! the weight in 0..=1, or the error that names the first fault.

use super::RigInput;
use crate::error::Error;
use crate::solver::unit;
use glam::{DQuat, DVec3, Quat, Vec3, Vec4};

/// A quaternion input is finite and not zero, or the error naming it.
#[inline]
fn check_quat(q: Quat, field: &'static str) -> Result<(), Error> {
    if !q.is_finite() {
        return Err(Error::NotFiniteInput { input: field });
    }
    if q == Quat::from_xyzw(0.0, 0.0, 0.0, 0.0) {
        return Err(Error::ZeroLength { input: field });
    }
    Ok(())
}

/// An input's rotations are finite and not zero, its weight in 0..=1; or why not.
#[inline]
pub(super) fn validate(input: &RigInput) -> Result<(), Error> {
    if valid_at_a_glance(input) {
        return Ok(());
    }
    explain_invalid(input)
}

/// [`validate`]'s answer for every valid input, by whole-register tests
/// without a branch per component: `0 · q` is zero in every lane exactly
/// when each component is finite (infinities and NaN give NaN).
#[inline(always)]
fn valid_at_a_glance(input: &RigInput) -> bool {
    let [thorax, upper_arm, clavicle] =
        [input.thorax, input.upper_arm, input.clavicle_local].map(Vec4::from);
    let finite = (thorax * 0.0 + upper_arm * 0.0 + clavicle * 0.0)
        .cmpeq(Vec4::ZERO)
        .all();
    let not_zero = |q: Vec4| q.cmpne(Vec4::ZERO).any();
    finite
        & not_zero(thorax)
        & not_zero(upper_arm)
        & not_zero(clavicle)
        & (0.0..=1.0).contains(&input.weight)
}

/// The first of an invalid input's faults, in field order.
#[cold]
#[inline(never)]
fn explain_invalid(input: &RigInput) -> Result<(), Error> {
    check_quat(input.thorax, "input.thorax")?;
    check_quat(input.upper_arm, "input.upper_arm")?;
    check_quat(input.clavicle_local, "input.clavicle_local")?;
    if input.weight.is_nan() {
        return Err(Error::NotFiniteInput {
            input: "input.weight",
        });
    }
    if !(0.0..=1.0).contains(&input.weight) {
        return Err(Error::InvalidWeight {
            weight: f64::from(input.weight),
        });
    }
    Ok(())
}

/// The unit quaternion of a rig field (f64), or the error naming it.
pub(super) fn unit_quat(q: Quat, field: &'static str) -> Result<DQuat, Error> {
    Ok(DQuat::from_array(unit(&q.as_dquat().to_array(), field)?))
}

pub(super) fn finite_vec(v: Vec3, field: &'static str) -> Result<DVec3, Error> {
    if v.is_finite() {
        Ok(v.as_dvec3())
    } else {
        Err(Error::NotFiniteInput { input: field })
    }
}

pub(super) fn invalid(field: &'static str, problem: impl Into<String>) -> Error {
    Error::InvalidRig {
        field,
        problem: problem.into(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_stream::unit_stream;

    /// The fast test and the field-by-field one agree on every input, so
    /// that [`validate`] never turns a valid input away and never passes an
    /// invalid one for being quick about it: components drawn from the
    /// floats that sit on the tests' edges (zeros of both signs, subnormal,
    /// huge, infinite, NaN) and ordinary ones, weights on and just past
    /// 0..=1.
    #[test]
    fn the_glance_agrees_with_the_explanation() {
        let edges = [
            0.0,
            -0.0,
            1.0,
            -0.5,
            1e-40,
            -1e-45,
            f32::MAX,
            -f32::MAX,
            f32::INFINITY,
            f32::NEG_INFINITY,
            f32::NAN,
        ];
        let weights = [
            0.0,
            -0.0,
            0.5,
            1.0,
            1.0 + f32::EPSILON,
            -1e-30,
            f32::NAN,
            f32::INFINITY,
        ];
        let mut next = unit_stream(0x5eed_c1a7_1c1e);
        let mut component = || {
            let pick = next();
            if pick < 0.6 {
                edges[(next() * edges.len() as f64) as usize % edges.len()]
            } else {
                (next() * 4.0 - 2.0) as f32
            }
        };
        let (mut valid, mut invalid) = (0, 0);
        for case in 0..40_000 {
            let mut quat = || Quat::from_xyzw(component(), component(), component(), component());
            let input = RigInput {
                thorax: quat(),
                upper_arm: quat(),
                clavicle_local: quat(),
                weight: weights[case % weights.len()],
            };
            let explained = explain_invalid(&input).is_ok();
            assert_eq!(valid_at_a_glance(&input), explained, "{input:?}");
            if explained {
                valid += 1;
            } else {
                invalid += 1;
            }
        }
        // Both answers were tried often enough to mean something.
        assert!(
            valid > 1_000 && invalid > 1_000,
            "{valid} valid, {invalid} invalid"
        );
    }
}

//! Input checks shared by the solver's calls: batch lengths, element
//! errors, and quaternions and vectors brought to unit length (or a working
//! scale) in f32 and f64.

use crate::error::Error;
use glam::{Quat, Vec3};

/// Every length in `inputs` must equal `outputs`.
pub(super) fn check_lengths(inputs: &[usize], outputs: usize) -> Result<(), Error> {
    if inputs.iter().all(|&length| length == outputs) {
        Ok(())
    } else {
        Err(Error::BatchLengths {
            inputs: inputs.to_vec(),
            outputs,
        })
    }
}

/// Wraps an element's error with its index in the batch.
pub(crate) fn in_batch(index: usize) -> impl Fn(Error) -> Error {
    move |error| Error::Batch {
        index,
        error: Box::new(error),
    }
}

/// The squared lengths [`at_working_scale`] takes as they are: from 1e-8
/// (included) to 1e8.
pub(crate) const WORKING_SCALE: [f32; 2] = [1e-8, 1e8];

/// `q` at a scale whose squares f32 holds comfortably, for callers that
/// read only its direction or normalise what they build from it: `q`
/// itself when its squared length is within 1e-8..1e8 (a square root and a
/// division fewer at the start of an evaluation's chain of dependent
/// steps), else `q` normalised as [`unit_f32`] does; `None` where that
/// cannot (the f64 path normalises or refuses).
#[inline]
pub(crate) fn at_working_scale(q: Quat) -> Option<Quat> {
    if at_working_scale_squared(q.length_squared()) {
        Some(q)
    } else {
        unit_f32(q.to_array()).map(Quat::from_array)
    }
}

/// Whether f32 normalises by this squared length (a normal number, far
/// from overflow): [`unit_f32`]'s range, which [`Solver::check_arm`](super::Solver::check_arm) shares.
#[inline(always)]
pub(super) fn normalisable_f32(length_squared: f32) -> bool {
    (1e-30..1e30).contains(&length_squared)
}

/// The components scaled to unit length in f32 when their squares sum to a
/// normal f32 number (every usual input); `None` otherwise (not finite,
/// zero, subnormal or huge), for the f64 path to normalise or refuse.
#[inline]
pub(crate) fn unit_f32<const N: usize>(components: [f32; N]) -> Option<[f32; N]> {
    let length_squared: f32 = components.iter().map(|c| c * c).sum();
    if normalisable_f32(length_squared) {
        let inverse = length_squared.sqrt().recip();
        Some(components.map(|c| c * inverse))
    } else {
        None
    }
}

/// A direction as the f32 swing from hanging takes it, with its length
/// ([`swing_from_hanging_f32`](crate::arm::swing_from_hanging_f32)): as it
/// is where its squared length lies in [`WORKING_SCALE`] (the swing's
/// components, about as long as the direction's horizontal part, then keep
/// their squares far from f32's smallest numbers even next to straight
/// up), else normalised as [`unit_f32`] does, with length 1; `None` where
/// f32 cannot normalise it (the f64 path normalises or refuses).
#[inline(always)]
pub(crate) fn swing_direction_f32(direction: Vec3) -> Option<(Vec3, f32)> {
    let length_squared = direction.length_squared();
    if at_working_scale_squared(length_squared) {
        Some((direction, length_squared.sqrt()))
    } else {
        unit_f32(direction.to_array()).map(|unit| (Vec3::from_array(unit), 1.0))
    }
}

/// Whether a squared length lies in [`WORKING_SCALE`].
#[inline(always)]
pub(crate) fn at_working_scale_squared(length_squared: f32) -> bool {
    (WORKING_SCALE[0]..WORKING_SCALE[1]).contains(&length_squared)
}

/// The components scaled to unit length (in f64, so any finite non-zero f32
/// input works, subnormal or huge), or the reason they cannot be.
pub(crate) fn unit<const N: usize>(
    components: &[f64; N],
    input: &'static str,
) -> Result<[f64; N], Error> {
    if components.iter().any(|c| !c.is_finite()) {
        return Err(Error::NotFiniteInput { input });
    }
    // Usual lengths: one square root, nothing to fear from squaring.
    let length_squared: f64 = components.iter().map(|c| c * c).sum();
    if (1e-200..1e200).contains(&length_squared) {
        let inverse = length_squared.sqrt().recip();
        return Ok(components.map(|c| c * inverse));
    }
    // Otherwise scale by the largest component first so that squaring cannot overflow or underflow.
    let largest = components.iter().fold(0.0f64, |m, c| m.max(c.abs()));
    if largest == 0.0 {
        return Err(Error::ZeroLength { input });
    }
    let scaled = components.map(|c| c / largest);
    let length = scaled.iter().map(|c| c * c).sum::<f64>().sqrt();
    Ok(scaled.map(|c| c / length))
}

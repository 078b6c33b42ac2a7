// SPDX-License-Identifier: MIT OR Apache-2.0
//! The axes exports: rotations, vectors and poses re-expressed in the axes
//! of an engine or file format.

use super::boundary::{check_output, guard, read, write, Failure};
use super::status::SikStatus;
use super::types::{SikQuat, SikShoulderPose, SikVec3};
use super::values::{allowed, decode, AXES};
use crate::axes::{convert_quat, convert_vec3, Axes};

/// The axes of a C value, or the failure naming the argument.
pub(crate) fn axes_from_c(value: u32, name: &str) -> Result<Axes, Failure> {
    decode(AXES, value).ok_or_else(|| {
        Failure::new(
            SikStatus::SIK_ERROR_INVALID_OPTIONS,
            format!("{name} = {value} is not one of {}", allowed(AXES)),
        )
    })
}

/// The failure for a NaN or infinite component, if any.
pub(crate) fn finite(values: &[f32], name: &str) -> Result<(), Failure> {
    if values.iter().all(|v| v.is_finite()) {
        Ok(())
    } else {
        Err(Failure::new(
            SikStatus::SIK_ERROR_NOT_FINITE,
            format!("`{name}` has a NaN or infinite component"),
        ))
    }
}

fn convert_sik_quat(q: SikQuat, from: Axes, to: Axes) -> SikQuat {
    convert_quat(q.into(), from, to).into()
}

/// Both axes arguments, decoded.
fn both_axes(from_axes: u32, to_axes: u32) -> Result<(Axes, Axes), Failure> {
    Ok((
        axes_from_c(from_axes, "from_axes")?,
        axes_from_c(to_axes, "to_axes")?,
    ))
}

/// Re-expresses a rotation given in one set of axes in another
/// (`SIK_AXES_ISB`, `SIK_AXES_UNITY`, `SIK_AXES_UNREAL`, `SIK_AXES_GLTF`):
/// `P R Pᵀ` for the axis permutation `P`, so rotating a converted vector by
/// the converted quaternion, with the engine's own quaternion-times-vector,
/// gives the converted rotated vector. Both (x, y, z, w). The quaternion is
/// not normalised. Returns `SIK_OK`, `SIK_ERROR_NULL_ARGUMENT`,
/// `SIK_ERROR_INVALID_ARGUMENT` (a misaligned pointer),
/// `SIK_ERROR_NOT_FINITE` or `SIK_ERROR_INVALID_OPTIONS` (unknown axes);
/// `out` is untouched on failure. Thread-safe.
///
/// # Safety
/// `out` is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn sik_axes_convert_quat(
    q: SikQuat,
    from_axes: u32,
    to_axes: u32,
    out: *mut SikQuat,
) -> SikStatus {
    guard(|| {
        check_output(out, "out")?;
        finite(&q.components(), "q")?;
        let (from, to) = both_axes(from_axes, to_axes)?;
        // SAFETY: checked above; writable by the caller's guarantee.
        unsafe { write(out, convert_sik_quat(q, from, to)) };
        Ok(())
    })
}

/// Re-expresses a vector (a direction or a position) given in one set of
/// axes in another; see `sik_axes_convert_quat`. Metres stay metres.
/// Returns as `sik_axes_convert_quat`. Thread-safe.
///
/// # Safety
/// `out` is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn sik_axes_convert_vec3(
    v: SikVec3,
    from_axes: u32,
    to_axes: u32,
    out: *mut SikVec3,
) -> SikStatus {
    guard(|| {
        check_output(out, "out")?;
        finite(&v.components(), "v")?;
        let (from, to) = both_axes(from_axes, to_axes)?;
        // SAFETY: checked above; writable by the caller's guarantee.
        unsafe { write(out, convert_vec3(v.into(), from, to).into()) };
        Ok(())
    })
}

/// Re-expresses the three joint rotations of a pose in other axes, each as
/// `sik_axes_convert_quat` does. Right for a rig whose bones, in bind pose,
/// carry the engine's axes aligned with the anatomical ones; for game rigs
/// use the rig calls (`sik_rig_new`). `out` may be `pose` itself. Returns
/// as `sik_axes_convert_quat`. Thread-safe.
///
/// # Safety
/// `pose` is NULL or readable; `out` is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn sik_axes_convert_pose(
    pose: *const SikShoulderPose,
    from_axes: u32,
    to_axes: u32,
    out: *mut SikShoulderPose,
) -> SikStatus {
    guard(|| {
        // SAFETY: the caller guarantees `pose` is NULL or readable; it is copied at once.
        let pose = unsafe { read(pose, "pose") }?;
        check_output(out, "out")?;
        for q in [&pose.sc, &pose.ac, &pose.gh] {
            finite(&q.components(), "pose")?;
        }
        let (from, to) = both_axes(from_axes, to_axes)?;
        let converted = SikShoulderPose {
            sc: convert_sik_quat(pose.sc, from, to),
            ac: convert_sik_quat(pose.ac, from, to),
            gh: convert_sik_quat(pose.gh, from, to),
        };
        // SAFETY: checked above; writable by the caller's guarantee (it may
        // be `pose`, which was copied before).
        unsafe { write(out, converted) };
        Ok(())
    })
}

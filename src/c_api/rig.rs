// SPDX-License-Identifier: MIT OR Apache-2.0
//! The rig's exports: a game skeleton's bind pose in, local bone rotations out.

use super::axes::axes_from_c;
use super::boundary::{
    check_output, check_pointer, guard, input_array, output_array, read_extensible, write, Failure,
};
use super::solver::{solver_ref, SikSolver};
use super::status::SikStatus;
use super::types::{SikQuat, SikVec3};
use super::values::SIK_AXES_ISB;
use crate::rig::{Bone, Rig, RigDescription, RigInput, RigOutput};
use glam::Vec3;
use std::panic::{catch_unwind, AssertUnwindSafe};

/// `SikRigDesc.flags`: a scapula bone sits between the clavicle and the upper
/// arm (`SikRigDesc.scapula` is read, and `SikRigOutput.scapula_local` moves).
pub const SIK_RIG_HAS_SCAPULA: u32 = 1;

/// One bone of a bind pose, in model space and the rig's axes.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SikBone {
    /// The bone's rotation in model space (maps bone coordinates to model coordinates), (x, y, z, w).
    pub rotation: SikQuat,
    /// The bone's origin in model space (any length unit, used consistently).
    pub position: SikVec3,
}

/// A rig's bind (reference) pose for one side: which bones, where, in which
/// axes. Extensible: start from `sik_rig_desc_default()`, which sets
/// `struct_size`.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SikRigDesc {
    /// `sizeof(SikRigDesc)` (160 in this version); any other value is `SIK_ERROR_INVALID_RIG`.
    pub struct_size: u32,
    /// `SIK_AXES_ISB`, `SIK_AXES_UNITY`, `SIK_AXES_UNREAL` or `SIK_AXES_GLTF`: the rig's model-space axes.
    pub axes: u32,
    /// 0, or `SIK_RIG_HAS_SCAPULA`; other bits are `SIK_ERROR_INVALID_RIG`.
    pub flags: u32,
    /// The character's up in model space; (0, 0, 0) for the axes' default
    /// (ISB, Unity, glTF: +y; Unreal: +z).
    pub up: SikVec3,
    /// The direction the character faces in model space; (0, 0, 0) for the
    /// axes' default (ISB, Unreal: +x; Unity, glTF: +z). Within 15° of
    /// perpendicular to `up`.
    pub forward: SikVec3,
    /// The clavicle's parent bone (chest, upper chest, spine_05, ...), bind pose.
    pub thorax: SikBone,
    /// Bind pose; its origin is the sternoclavicular joint.
    pub clavicle: SikBone,
    /// Bind pose; read only with `SIK_RIG_HAS_SCAPULA`.
    pub scapula: SikBone,
    /// Bind pose; its origin is the glenohumeral joint (the shoulder).
    pub upper_arm: SikBone,
    /// The bind position of the elbow (the forearm bone's origin).
    pub elbow: SikVec3,
}

/// One frame of animation for one side, in the rig's axes.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SikRigInput {
    /// The thorax bone's current rotation, model (or world) space.
    pub thorax: SikQuat,
    /// The upper arm's wanted rotation in the same space (animation or IK result).
    pub upper_arm: SikQuat,
    /// The animation's own clavicle local rotation, used when weight < 1.
    pub clavicle_local: SikQuat,
    /// 0: the animation's clavicle, 1: the data's girdle, between: a blend
    /// (the shorter way between the two rotations; where they are half a
    /// turn apart there is none, and the way round may change with
    /// rounding); outside 0..1 is `SIK_ERROR_OUT_OF_RANGE`, NaN
    /// `SIK_ERROR_NOT_FINITE`.
    pub weight: f32,
}

/// The local rotations to write into the skeleton, each
/// `model(parent)⁻¹ · model(bone)`, in the rig's axes.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SikRigOutput {
    /// Relative to the thorax bone.
    pub clavicle_local: SikQuat,
    /// Relative to the clavicle bone; the identity (0, 0, 0, 1) when the rig has no scapula bone.
    pub scapula_local: SikQuat,
    /// Relative to its parent bone: the scapula bone if there is one, else the clavicle.
    pub upper_arm_local: SikQuat,
}

/// An opaque, immutable rig: a bind pose and its own copy of a solver.
/// Create it with `sik_rig_new`, release it with `sik_rig_free`. Any number
/// of threads may evaluate one rig at the same time.
pub struct SikRig {
    rig: Rig,
}

/// Every `struct_size` a `SikRigDesc` has had: one version so far.
const RIG_DESC_SIZES: [u32; 1] = [std::mem::size_of::<SikRigDesc>() as u32];

impl From<SikBone> for Bone {
    fn from(bone: SikBone) -> Bone {
        Bone {
            rotation: bone.rotation.into(),
            position: bone.position.into(),
        }
    }
}

impl From<&SikRigInput> for RigInput {
    /// Read where the input lies, each quaternion in one load (`SikQuat::load`).
    #[inline(always)]
    fn from(input: &SikRigInput) -> RigInput {
        RigInput {
            thorax: input.thorax.load(),
            upper_arm: input.upper_arm.load(),
            clavicle_local: input.clavicle_local.load(),
            weight: input.weight,
        }
    }
}

impl From<RigOutput> for SikRigOutput {
    fn from(output: RigOutput) -> SikRigOutput {
        SikRigOutput {
            clavicle_local: output.clavicle_local.into(),
            scapula_local: output.scapula_local.into(),
            upper_arm_local: output.upper_arm_local.into(),
        }
    }
}

fn invalid_rig(message: String) -> Failure {
    Failure::new(SikStatus::SIK_ERROR_INVALID_RIG, message)
}

fn description_from_c(desc: &SikRigDesc) -> Result<RigDescription, Failure> {
    let axes = axes_from_c(desc.axes, "desc.axes").map_err(|f| invalid_rig(f.message))?;
    if desc.flags & !SIK_RIG_HAS_SCAPULA != 0 {
        return Err(invalid_rig(format!(
            "desc.flags = {:#x} has bits this version does not know (SIK_RIG_HAS_SCAPULA = {SIK_RIG_HAS_SCAPULA})",
            desc.flags
        )));
    }
    let optional = |v: SikVec3| {
        let v: Vec3 = v.into();
        (v != Vec3::ZERO).then_some(v)
    };
    Ok(RigDescription {
        axes,
        up: optional(desc.up),
        forward: optional(desc.forward),
        thorax: desc.thorax.into(),
        clavicle: desc.clavicle.into(),
        scapula: (desc.flags & SIK_RIG_HAS_SCAPULA != 0).then(|| desc.scapula.into()),
        upper_arm: desc.upper_arm.into(),
        elbow: desc.elbow.into(),
    })
}

/// The rig behind a handle, or the failure for a NULL or misaligned one.
///
/// # Safety
/// `rig` is NULL or a live rig, which outlives the returned reference.
unsafe fn rig_ref<'a>(rig: *const SikRig) -> Result<&'a Rig, Failure> {
    check_pointer(rig, "rig")?;
    // SAFETY: non-NULL and aligned (checked); a live rig by the caller's guarantee.
    Ok(unsafe { &(*rig).rig })
}

/// A rig description to fill in: `struct_size` set, ISB axes, no flags,
/// default up and forward, identity rotations at the origin (not a valid rig
/// until the bones are set). Thread-safe; never fails.
#[no_mangle]
pub extern "C" fn sik_rig_desc_default() -> SikRigDesc {
    let bone = SikBone {
        rotation: SikQuat {
            x: 0.0,
            y: 0.0,
            z: 0.0,
            w: 1.0,
        },
        position: SikVec3 {
            x: 0.0,
            y: 0.0,
            z: 0.0,
        },
    };
    SikRigDesc {
        struct_size: std::mem::size_of::<SikRigDesc>() as u32,
        axes: SIK_AXES_ISB,
        flags: 0,
        up: bone.position,
        forward: bone.position,
        thorax: bone,
        clavicle: bone,
        scapula: bone,
        upper_arm: bone,
        elbow: bone.position,
    }
}

/// Creates a rig from a bind pose, for the side of `solver` (a left solver
/// for a left shoulder; both sides use the same description layout). The
/// rig keeps its own copy of the solver: freeing the solver first is allowed.
///
/// - `desc`: the bind pose, copied (not kept). Rotations need not be unit.
/// - `out`: receives the rig on success, untouched on failure; the caller
///   owns it and releases it with `sik_rig_free`.
///
/// Returns `SIK_OK`, `SIK_ERROR_NULL_ARGUMENT`, `SIK_ERROR_INVALID_ARGUMENT`
/// (a misaligned pointer), `SIK_ERROR_NOT_FINITE` or `SIK_ERROR_ZERO_LENGTH`
/// (a NaN, infinite or zero rotation or vector; the message names the field),
/// `SIK_ERROR_OUT_OF_RANGE` (a rejecting solver and a bind arm outside the
/// data) or `SIK_ERROR_INVALID_RIG`: a `struct_size` other than
/// `sizeof(SikRigDesc)`, unknown axes or flags, up more than 15° from
/// perpendicular to forward, zero-length bones (the shoulder at the
/// clavicle's origin, the elbow at the shoulder, a scapula at the clavicle's
/// origin), a clavicle within 5° of vertical, or a clavicle on the other
/// side of the thorax from the solver's side; the message names the field.
/// Thread-safe.
///
/// # Safety
/// `solver` is NULL or a live solver; `desc` is NULL or readable for its
/// `struct_size` bytes; `out` is NULL or writable for one pointer.
#[no_mangle]
pub unsafe extern "C" fn sik_rig_new(
    solver: *const SikSolver,
    desc: *const SikRigDesc,
    out: *mut *mut SikRig,
) -> SikStatus {
    guard(|| {
        // SAFETY: forwarded caller guarantee on `solver`.
        let solver = unsafe { solver_ref(solver) }?;
        check_output(out, "out")?;
        // SAFETY: forwarded caller guarantee on `desc`.
        let desc = unsafe {
            read_extensible(
                desc,
                "desc",
                &RIG_DESC_SIZES,
                sik_rig_desc_default(),
                |size| {
                    invalid_rig(format!(
                        "desc.struct_size = {size} is not sizeof(SikRigDesc) ({RIG_DESC_SIZES:?}); \
                         start from sik_rig_desc_default()"
                    ))
                },
            )
        }?;
        let rig = Rig::new(solver, &description_from_c(&desc)?)?;
        let handle = Box::into_raw(Box::new(SikRig { rig }));
        // SAFETY: checked above; writable by the caller's guarantee.
        unsafe { write(out, handle) };
        Ok(())
    })
}

/// Evaluates one frame: the clavicle's (and scapula's) local rotations from
/// the data's girdle for where the upper arm points, and the upper arm's
/// local rotation that puts it exactly at `input->upper_arm` (twist
/// included) under the new clavicle.
///
/// - `input`: the thorax and upper arm rotations (model or world space, the
///   rig's axes), the animation's clavicle local rotation and the weight.
///   Quaternions need not be unit.
/// - `out`: receives the local rotations; untouched on failure.
///
/// Returns `SIK_OK`, `SIK_ERROR_NULL_ARGUMENT`, `SIK_ERROR_INVALID_ARGUMENT`,
/// `SIK_ERROR_NOT_FINITE` (NaN or infinite components, a NaN weight),
/// `SIK_ERROR_ZERO_LENGTH` (a zero quaternion) or `SIK_ERROR_OUT_OF_RANGE`
/// (a weight outside 0..1, or a rejecting solver and an arm outside the
/// data). Allocates nothing on success. Thread-safe.
///
/// # Safety
/// `rig` is NULL or a live rig; `input` is NULL or readable; `out` is NULL
/// or writable.
#[no_mangle]
pub unsafe extern "C" fn sik_rig_evaluate(
    rig: *const SikRig,
    input: *const SikRigInput,
    out: *mut SikRigOutput,
) -> SikStatus {
    guard(|| {
        // SAFETY: forwarded caller guarantee on `rig`.
        let rig = unsafe { rig_ref(rig) }?;
        // Both pointers checked before the input is read (in the order of
        // the arguments, as everywhere), so that no value read waits in
        // memory across the checks' error paths.
        check_pointer(input, "input")?;
        check_output(out, "out")?;
        // SAFETY: non-NULL and aligned (checked); readable by the caller's
        // guarantee, and not written during the call.
        let input = RigInput::from(unsafe { &*input });
        let output = rig.evaluate_inline(&input)?;
        // SAFETY: checked above; writable by the caller's guarantee.
        unsafe { write(out, output.into()) };
        Ok(())
    })
}

/// `count` frames (or characters sharing one skeleton): `outputs[i]` is what
/// `sik_rig_evaluate` gives for `inputs[i]`, bit for bit.
///
/// All or nothing: every input is checked first (a rejecting solver also
/// solves every element once); on failure the message names the first bad
/// index and nothing is written. `count` 0 succeeds without reading the
/// arrays (which may then be NULL), but `rig` is always checked. `outputs`
/// must not overlap `inputs` (`SIK_ERROR_INVALID_ARGUMENT`). Returns the
/// statuses of `sik_rig_evaluate`. Allocates nothing on success. Thread-safe.
///
/// # Safety
/// `rig` is NULL or a live rig; unless `count` is 0, `inputs` is NULL or
/// readable for `count` inputs and `outputs` NULL or writable for `count` outputs.
#[no_mangle]
pub unsafe extern "C" fn sik_rig_evaluate_batch(
    rig: *const SikRig,
    inputs: *const SikRigInput,
    count: usize,
    outputs: *mut SikRigOutput,
) -> SikStatus {
    guard(|| {
        // SAFETY: forwarded caller guarantee on `rig`.
        let rig = unsafe { rig_ref(rig) }?;
        if count == 0 {
            return Ok(());
        }
        // SAFETY: the caller's guarantee on the array, forwarded.
        let (inputs, span) = unsafe { input_array(inputs, count, "inputs") }?;
        // SAFETY: the caller's guarantee on the array, forwarded.
        let mut out = unsafe { output_array(outputs, count, "outputs", &[span]) }?;
        rig.evaluate_batch_with(
            count,
            |index| (&inputs[index]).into(),
            |index, output| out.write(index, output.into()),
        )?;
        Ok(())
    })
}

/// Releases a rig. NULL is a no-op. The rig must not be in use by another
/// thread, and must not be used or freed again afterwards.
///
/// # Safety
/// `rig` is NULL or a pointer returned by `sik_rig_new` that has not been freed.
#[no_mangle]
pub unsafe extern "C" fn sik_rig_free(rig: *mut SikRig) {
    if rig.is_null() {
        return;
    }
    let _ = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: the caller guarantees `rig` came from Box::into_raw in
        // sik_rig_new and is freed only once.
        drop(unsafe { Box::from_raw(rig) });
    }));
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::mem::{offset_of, size_of};

    #[test]
    fn layouts_are_plain_floats() {
        assert_eq!(size_of::<SikBone>(), 28);
        assert_eq!(size_of::<SikRigDesc>(), 160);
        assert_eq!(offset_of!(SikRigDesc, up), 12);
        assert_eq!(offset_of!(SikRigDesc, thorax), 36);
        assert_eq!(offset_of!(SikRigDesc, elbow), 148);
        assert_eq!(size_of::<SikRigInput>(), 52);
        assert_eq!(size_of::<SikRigOutput>(), 48);
    }
}

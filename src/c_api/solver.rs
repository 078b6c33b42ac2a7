// SPDX-License-Identifier: MIT OR Apache-2.0
//! The solver's exports: options, creation and release, paper mode, arm
//! mode, their batches, and joint angles.

use super::boundary::{
    check_output, check_pointer, guard, input_array, output_array, read, read_extensible, write,
    Failure,
};
use super::status::SikStatus;
use super::types::{SikJointAngles, SikOptions, SikQuat, SikShoulderPose, SikVec3};
use super::values::{allowed, decode, encode, INTERPOLATIONS, OUT_OF_RANGE, SIDES};
use crate::error::Error;
use crate::solver::{Options, ShoulderPose, Solver};
use crate::table::MotionTable;
use glam::Quat;
use std::ffi::c_char;
use std::panic::{catch_unwind, AssertUnwindSafe};

/// An opaque, immutable solver. Create it with `sik_solver_new` or
/// `sik_solver_new_from_table`, release it with `sik_solver_free`. Any number
/// of threads may evaluate one solver at the same time.
pub struct SikSolver {
    pub(crate) solver: Solver,
}

/// Every `struct_size` a `SikOptions` has had: one version so far.
const OPTIONS_SIZES: [u32; 1] = [std::mem::size_of::<SikOptions>() as u32];

fn options_from_c(options: &SikOptions) -> Result<Options, Failure> {
    fn field<T: Copy>(
        table: super::values::ValueTable<T>,
        value: u32,
        name: &str,
    ) -> Result<T, Failure> {
        decode(table, value).ok_or_else(|| {
            Failure::new(
                SikStatus::SIK_ERROR_INVALID_OPTIONS,
                format!("options.{name} = {value} is not one of {}", allowed(table)),
            )
        })
    }
    Ok(Options {
        interpolation: field(INTERPOLATIONS, options.interpolation, "interpolation")?,
        side: field(SIDES, options.side, "side")?,
        out_of_range: field(OUT_OF_RANGE, options.out_of_range, "out_of_range")?,
    })
}

/// Reads the optional options pointer: NULL means the defaults.
///
/// # Safety
/// `options` is NULL or points to a readable `SikOptions` of its `struct_size`.
unsafe fn read_options(options: *const SikOptions) -> Result<Options, Failure> {
    if options.is_null() {
        return Ok(Options::default());
    }
    // SAFETY: forwarded caller guarantee.
    let options = unsafe {
        read_extensible(
            options,
            "options",
            &OPTIONS_SIZES,
            sik_options_default(),
            |size| {
                Failure::new(
                    SikStatus::SIK_ERROR_INVALID_OPTIONS,
                    format!(
                        "options.struct_size = {size} is not the size of a SikOptions \
                         ({OPTIONS_SIZES:?}); start from sik_options_default()"
                    ),
                )
            },
        )
    }?;
    options_from_c(&options)
}

/// Hands a new solver to the caller through `out_solver`.
///
/// # Safety
/// `out_solver` passed [`check_output`] and is valid for a write of one pointer.
unsafe fn hand_out(solver: Solver, out_solver: *mut *mut SikSolver) {
    let handle = Box::into_raw(Box::new(SikSolver { solver }));
    // SAFETY: checked by the caller of this function; writable by the
    // export's caller's guarantee.
    unsafe { write(out_solver, handle) };
}

/// The solver behind a handle, or the failure for a NULL or misaligned one.
///
/// # Safety
/// `solver` is NULL or a live solver, which outlives the returned reference.
pub(crate) unsafe fn solver_ref<'a>(solver: *const SikSolver) -> Result<&'a Solver, Failure> {
    check_pointer(solver, "solver")?;
    // SAFETY: non-NULL and aligned (checked); a live solver by the caller's guarantee.
    Ok(unsafe { &(*solver).solver })
}

/// The body of the single-pose evaluations: checks `solver` and `out_pose`,
/// evaluates, and writes the pose only on success.
///
/// # Safety
/// `solver` is NULL or a live solver; `out_pose` is NULL or writable.
unsafe fn evaluate_into(
    solver: *const SikSolver,
    out_pose: *mut SikShoulderPose,
    evaluate: impl FnOnce(&Solver) -> Result<ShoulderPose, Error>,
) -> SikStatus {
    guard(|| {
        // SAFETY: forwarded caller guarantee on `solver`.
        let solver = unsafe { solver_ref(solver) }?;
        check_output(out_pose, "out_pose")?;
        let pose = evaluate(solver)?;
        // SAFETY: checked above; writable by the caller's guarantee.
        unsafe { write(out_pose, pose.into()) };
        Ok(())
    })
}

/// The default options: seed squad, right side, clamp, and `struct_size`
/// set to this header's `sizeof(SikOptions)`. Change fields of the result
/// rather than filling a `SikOptions` by hand.
///
/// Thread-safe; never fails.
#[no_mangle]
pub extern "C" fn sik_options_default() -> SikOptions {
    // The Rust defaults, in their C values: one source for both APIs.
    let defaults = Options::default();
    SikOptions {
        struct_size: std::mem::size_of::<SikOptions>() as u32,
        interpolation: encode(INTERPOLATIONS, defaults.interpolation),
        side: encode(SIDES, defaults.side),
        out_of_range: encode(OUT_OF_RANGE, defaults.out_of_range),
    }
}

/// Creates a solver on the table embedded in the library (Ludewig et al.
/// 2009: planes of elevation 0, 40 and 90 deg, humerothoracic elevation 30 to
/// 120 deg in steps of 5). Needs no file.
///
/// - `options`: NULL for the defaults, or options to copy (not kept).
/// - `out_solver`: receives the new solver on success, untouched on failure.
///   The caller owns the solver and releases it with `sik_solver_free`.
///
/// Building fits both fast paths to the table: tens of milliseconds for the
/// embedded one, shared by up to four threads (this one and helpers that end
/// before the call returns) where the platform can start them, else done on
/// this thread alone; the solver is the same either way.
///
/// Returns `SIK_OK`, `SIK_ERROR_NULL_ARGUMENT` (`out_solver` NULL),
/// `SIK_ERROR_INVALID_OPTIONS` or `SIK_ERROR_INVALID_ARGUMENT` (a misaligned
/// pointer). Thread-safe.
///
/// # Safety
/// `options` is NULL or points to a readable `SikOptions`; `out_solver` is
/// NULL or points to writable storage for one pointer.
#[no_mangle]
pub unsafe extern "C" fn sik_solver_new(
    options: *const SikOptions,
    out_solver: *mut *mut SikSolver,
) -> SikStatus {
    guard(|| {
        check_output(out_solver, "out_solver")?;
        // SAFETY: forwarded caller guarantee on `options`.
        let options = unsafe { read_options(options) }?;
        let solver = Solver::new(options)?;
        // SAFETY: checked above; writable by the caller's guarantee.
        unsafe { hand_out(solver, out_solver) };
        Ok(())
    })
}

/// Creates a solver on a table given as text in the shoulder-ik table format
/// (`data/README.md`: one row per (plane, elevation), a header naming each
/// joint's columns and intrinsic Euler sequence, and the unit).
///
/// - `text`, `len`: `len` bytes of UTF-8 text; no NUL terminator is needed,
///   and one terminating NUL counted in `len` (`sizeof` of a string literal)
///   is ignored. The bytes are not kept after the call. `text` must not be
///   NULL, even when `len` is 0.
/// - `options`: NULL for the defaults, or options to copy.
/// - `out_solver`: receives the new solver on success, untouched on failure;
///   the caller owns it and releases it with `sik_solver_free`.
///
/// Limits (README, "Limits"): at most 16 MiB of text and at most 512 nodes
/// (planes × elevations); larger tables are `SIK_ERROR_INVALID_TABLE`.
///
/// Building takes longer for larger tables (README, "Limits"), on threads as
/// `sik_solver_new` describes.
///
/// Returns `SIK_OK`, `SIK_ERROR_NULL_ARGUMENT`, `SIK_ERROR_INVALID_OPTIONS`,
/// `SIK_ERROR_INVALID_ARGUMENT` (a misaligned pointer) or
/// `SIK_ERROR_INVALID_TABLE` (the message gives line, column and problem).
/// Thread-safe.
///
/// # Safety
/// `text` is NULL or valid for reads of `len` bytes; `options` is NULL or
/// points to a readable `SikOptions`; `out_solver` is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn sik_solver_new_from_table(
    text: *const c_char,
    len: usize,
    options: *const SikOptions,
    out_solver: *mut *mut SikSolver,
) -> SikStatus {
    guard(|| {
        if text.is_null() {
            return Err(Failure::null("text"));
        }
        check_output(out_solver, "out_solver")?;
        if len > isize::MAX as usize {
            return Err(Failure::invalid_argument(format!(
                "table length {len} is larger than any object can be"
            )));
        }
        // SAFETY: forwarded caller guarantee on `options`.
        let options = unsafe { read_options(options) }?;
        // SAFETY: `text` is non-NULL, the caller guarantees `len` readable
        // bytes, and `len` fits an isize as slices require (checked).
        let bytes = unsafe { std::slice::from_raw_parts(text.cast::<u8>(), len) };
        let bytes = bytes.strip_suffix(b"\0").unwrap_or(bytes);
        let table = MotionTable::parse_bytes(bytes).map_err(Error::from)?;
        let solver = Solver::from_table(table, options);
        // SAFETY: checked above; writable by the caller's guarantee.
        unsafe { hand_out(solver, out_solver) };
        Ok(())
    })
}

/// Releases a solver. NULL is a no-op. The solver must not be in use by
/// another thread, and must not be used or freed again afterwards. Rigs made
/// from it stay valid (they hold their own copy of what they need).
///
/// # Safety
/// `solver` is NULL or a pointer returned by `sik_solver_new` or
/// `sik_solver_new_from_table` that has not been freed.
#[no_mangle]
pub unsafe extern "C" fn sik_solver_free(solver: *mut SikSolver) {
    if solver.is_null() {
        return;
    }
    // Dropping a solver cannot panic; if it ever did, the panic must not
    // cross the boundary, and there is no status to report it with.
    let _ = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: the caller guarantees `solver` came from Box::into_raw in
        // this module and is freed only once.
        drop(unsafe { Box::from_raw(solver) });
    }));
}

/// Evaluates the shoulder pose for an arm posture (paper mode).
///
/// - `elevation_deg`: humerothoracic elevation in degrees (0 = arm at the
///   side, 90 = horizontal). The embedded table covers 30 to 120.
/// - `plane_deg`: plane of elevation in degrees: 0 = frontal plane
///   (abduction), 40 = scapular plane, 90 = sagittal plane (forward flexion).
///   The embedded table covers 0 to 90.
/// - `out_pose`: receives SC (clavicle in thorax), AC (scapula in clavicle)
///   and GH (humerus in scapula) as unit quaternions (x, y, z, w) in ISB
///   frames; untouched on failure.
///
/// Outside the table, a clamping solver clamps each input to the table's
/// range; a rejecting one returns `SIK_ERROR_OUT_OF_RANGE`. NaN or infinite
/// inputs return `SIK_ERROR_NOT_FINITE`. Returns `SIK_OK`,
/// `SIK_ERROR_NULL_ARGUMENT` and `SIK_ERROR_INVALID_ARGUMENT` (a misaligned
/// pointer) too. Allocates nothing on success. Thread-safe: any number of
/// threads may evaluate the same solver at once.
///
/// # Safety
/// `solver` is NULL or a live solver; `out_pose` is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn sik_solver_evaluate(
    solver: *const SikSolver,
    elevation_deg: f32,
    plane_deg: f32,
    out_pose: *mut SikShoulderPose,
) -> SikStatus {
    // SAFETY: forwarded caller guarantees on `solver` and `out_pose`.
    unsafe {
        evaluate_into(solver, out_pose, |solver| {
            solver.evaluate(f64::from(elevation_deg), f64::from(plane_deg))
        })
    }
}

/// Arm mode: the shoulder pose for a full humerus orientation.
///
/// - `humerus_in_thorax`: the humerus frame in the thorax frame (maps humerus
///   coordinates to thorax coordinates), (x, y, z, w), ISB axes: x anterior,
///   y superior, z to the right; the humerus's y axis runs from the elbow to
///   GH. Need not be unit length: it is normalised. For a left solver, give
///   the left humerus in the same right-handed thorax axes.
/// - `out_pose`: receives SC, AC, GH with `sc * ac * gh` equal to the
///   normalised input (to float precision); untouched on failure.
///
/// SC and AC come from the data at the nominal (elevation, plane) whose data
/// chain points the humerus where the input does (found by inverting the
/// interpolated data, with the solver's interpolation); outside the measured
/// directions they follow the documented whole-sphere extension (README, "Arm
/// mode"), or the call fails with `SIK_ERROR_OUT_OF_RANGE` when the solver was
/// built with `SIK_OUT_OF_RANGE_REJECT`. Returns `SIK_OK`,
/// `SIK_ERROR_NULL_ARGUMENT`, `SIK_ERROR_INVALID_ARGUMENT` (a misaligned
/// pointer), `SIK_ERROR_NOT_FINITE` (a NaN or infinite component),
/// `SIK_ERROR_ZERO_LENGTH` (all components zero) or `SIK_ERROR_OUT_OF_RANGE`.
/// Allocates nothing on success. Thread-safe.
///
/// # Safety
/// `solver` is NULL or a live solver; `out_pose` is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn sik_solver_evaluate_arm(
    solver: *const SikSolver,
    humerus_in_thorax: SikQuat,
    out_pose: *mut SikShoulderPose,
) -> SikStatus {
    // Into glam's form before the closure: the C ABI passes the quaternion
    // in two halves, and a closure capturing it by reference read it with
    // one wide load from their two narrower stores, which the processor
    // cannot forward (it waits until they are written out).
    let humerus = Quat::from(humerus_in_thorax);
    // SAFETY: forwarded caller guarantees on `solver` and `out_pose`.
    unsafe {
        evaluate_into(solver, out_pose, move |solver| {
            solver.evaluate_arm_inline(humerus)
        })
    }
}

/// Arm mode from the direction of the humerus alone.
///
/// - `humerus_axis_in_thorax`: the direction from GH to the elbow in thorax
///   axes (x anterior, y superior, z to the right); (0, -1, 0) is the arm
///   hanging, (0, 0, 1) abducted to the right side, (1, 0, 0) flexed forward.
///   Need not be unit length: it is normalised.
/// - `out_pose`: receives SC, AC, GH; the humerus of `sc * ac * gh` points
///   along the direction (to float precision) with the axial rotation the
///   data gives there; untouched on failure.
///
/// The girdle is as in `sik_solver_evaluate_arm`. The axial rotation is
/// continuous over every direction except exactly straight up. Returns the
/// same statuses as `sik_solver_evaluate_arm`. Allocates nothing on success.
/// Thread-safe.
///
/// # Safety
/// `solver` is NULL or a live solver; `out_pose` is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn sik_solver_evaluate_direction(
    solver: *const SikSolver,
    humerus_axis_in_thorax: SikVec3,
    out_pose: *mut SikShoulderPose,
) -> SikStatus {
    // SAFETY: forwarded caller guarantees on `solver` and `out_pose`.
    unsafe {
        evaluate_into(solver, out_pose, |solver| {
            solver.evaluate_direction_inline(humerus_axis_in_thorax.into())
        })
    }
}

/// Paper mode for `count` inputs: `out_poses[i]` is what `sik_solver_evaluate`
/// gives for `(elevation_deg[i], plane_deg[i])`, bit for bit.
///
/// - `solver`: always checked, even when `count` is 0.
/// - `elevation_deg`, `plane_deg`: `count` floats each, degrees.
/// - `out_poses`: room for `count` poses; it must not overlap the inputs
///   (`SIK_ERROR_INVALID_ARGUMENT` if it does).
///
/// All or nothing: every input is checked first; if any is NaN or infinite
/// (`SIK_ERROR_NOT_FINITE`) or outside the table for a rejecting solver
/// (`SIK_ERROR_OUT_OF_RANGE`), the call fails, the message names the first bad
/// index, and nothing is written. `count` 0 succeeds without reading the
/// array pointers (which may then be NULL); otherwise NULL arrays give
/// `SIK_ERROR_NULL_ARGUMENT`, and arrays not aligned to their type or a
/// `count` too large for any array `SIK_ERROR_INVALID_ARGUMENT`. Allocates
/// nothing on success. Thread-safe.
///
/// # Safety
/// `solver` is NULL or a live solver; unless `count` is 0, the input pointers
/// are NULL or readable for `count` floats and `out_poses` is NULL or writable
/// for `count` poses.
#[no_mangle]
pub unsafe extern "C" fn sik_solver_evaluate_batch(
    solver: *const SikSolver,
    elevation_deg: *const f32,
    plane_deg: *const f32,
    count: usize,
    out_poses: *mut SikShoulderPose,
) -> SikStatus {
    guard(|| {
        // SAFETY: forwarded caller guarantee on `solver`.
        let solver = unsafe { solver_ref(solver) }?;
        if count == 0 {
            return Ok(());
        }
        // SAFETY: the caller's guarantee on the array, forwarded.
        let (elevations, elevation_span) =
            unsafe { input_array(elevation_deg, count, "elevation_deg") }?;
        // SAFETY: the caller's guarantee on the array, forwarded.
        let (planes, plane_span) = unsafe { input_array(plane_deg, count, "plane_deg") }?;
        // SAFETY: the caller's guarantee on the array, forwarded.
        let mut out =
            unsafe { output_array(out_poses, count, "out_poses", &[elevation_span, plane_span]) }?;
        solver.evaluate_batch_with(elevations, planes, |index, pose| {
            out.write(index, pose.into())
        })?;
        Ok(())
    })
}

/// Arm mode for `count` humerus orientations: `out_poses[i]` is what
/// `sik_solver_evaluate_arm` gives for `humerus_in_thorax[i]`.
///
/// All or nothing, like `sik_solver_evaluate_batch`: every quaternion is
/// checked first (`SIK_ERROR_NOT_FINITE`, `SIK_ERROR_ZERO_LENGTH`); a solver
/// built with `SIK_OUT_OF_RANGE_REJECT` also solves every element once before
/// writing any (`SIK_ERROR_OUT_OF_RANGE`), which doubles the cost. On failure
/// the message names the first bad index and nothing is written. `count`,
/// NULL, alignment and overlap as in `sik_solver_evaluate_batch`. Allocates
/// nothing on success. Thread-safe.
///
/// # Safety
/// `solver` is NULL or a live solver; unless `count` is 0,
/// `humerus_in_thorax` is NULL or readable for `count` quaternions and
/// `out_poses` is NULL or writable for `count` poses.
#[no_mangle]
pub unsafe extern "C" fn sik_solver_evaluate_arm_batch(
    solver: *const SikSolver,
    humerus_in_thorax: *const SikQuat,
    count: usize,
    out_poses: *mut SikShoulderPose,
) -> SikStatus {
    guard(|| {
        // SAFETY: forwarded caller guarantee on `solver`.
        let solver = unsafe { solver_ref(solver) }?;
        if count == 0 {
            return Ok(());
        }
        // SAFETY: the caller's guarantee on the array, forwarded.
        let (inputs, span) = unsafe { input_array(humerus_in_thorax, count, "humerus_in_thorax") }?;
        // SAFETY: the caller's guarantee on the array, forwarded.
        let mut out = unsafe { output_array(out_poses, count, "out_poses", &[span]) }?;
        solver.evaluate_arm_batch_with(
            count,
            |index| inputs[index].into(),
            |index, pose| out.write(index, pose.into()),
        )?;
        Ok(())
    })
}

/// Arm mode for `count` humerus directions: `out_poses[i]` is what
/// `sik_solver_evaluate_direction` gives for `humerus_axis_in_thorax[i]`,
/// bit for bit.
///
/// - `humerus_axis_in_thorax`: `count` directions from GH to the elbow in
///   thorax axes (x anterior, y superior, z to the right), any non-zero
///   length.
/// - `out_poses`: room for `count` poses (SC, AC, GH as (x, y, z, w)); it
///   must not overlap the inputs (`SIK_ERROR_INVALID_ARGUMENT` if it does).
///
/// All or nothing, like `sik_solver_evaluate_arm_batch`: every direction is
/// checked first (`SIK_ERROR_NOT_FINITE`, `SIK_ERROR_ZERO_LENGTH`); a solver
/// built with `SIK_OUT_OF_RANGE_REJECT` also solves every element once before
/// writing any (`SIK_ERROR_OUT_OF_RANGE`). On failure the message names the
/// first bad index and nothing is written. `count`, NULL, alignment and
/// overlap as in `sik_solver_evaluate_batch`. Allocates nothing on success.
/// Thread-safe. Since 0.2.1.
///
/// # Safety
/// `solver` is NULL or a live solver; unless `count` is 0,
/// `humerus_axis_in_thorax` is NULL or readable for `count` vectors and
/// `out_poses` is NULL or writable for `count` poses.
#[no_mangle]
pub unsafe extern "C" fn sik_solver_evaluate_direction_batch(
    solver: *const SikSolver,
    humerus_axis_in_thorax: *const SikVec3,
    count: usize,
    out_poses: *mut SikShoulderPose,
) -> SikStatus {
    guard(|| {
        // SAFETY: forwarded caller guarantee on `solver`.
        let solver = unsafe { solver_ref(solver) }?;
        if count == 0 {
            return Ok(());
        }
        // SAFETY: the caller's guarantee on the array, forwarded.
        let (inputs, span) =
            unsafe { input_array(humerus_axis_in_thorax, count, "humerus_axis_in_thorax") }?;
        // SAFETY: the caller's guarantee on the array, forwarded.
        let mut out = unsafe { output_array(out_poses, count, "out_poses", &[span]) }?;
        solver.evaluate_direction_batch_with(
            count,
            |index| inputs[index].into(),
            |index, pose| out.write(index, pose.into()),
        )?;
        Ok(())
    })
}

/// The joint angles of a pose, in degrees, in the intrinsic Euler sequences
/// of the solver's table: what a biomechanics report would print.
///
/// - `pose`: a pose (for example from `sik_solver_evaluate`); its quaternions
///   are read as (x, y, z, w) and need not be exactly unit length.
/// - `out_angles`: receives the angles; untouched on failure. For each joint,
///   the first and third angles lie in (-180, 180], the middle one in
///   [-90, 90] for Cardan sequences (three different axes).
///
/// A left solver's poses are mirror images, so their angles differ from the
/// table's in sign where the mirror changes them. Returns `SIK_OK`,
/// `SIK_ERROR_NULL_ARGUMENT`, `SIK_ERROR_INVALID_ARGUMENT` (a misaligned
/// pointer), `SIK_ERROR_NOT_FINITE` or `SIK_ERROR_ZERO_LENGTH`. Thread-safe.
///
/// # Safety
/// `solver` is NULL or a live solver; `pose` is NULL or readable;
/// `out_angles` is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn sik_solver_joint_angles(
    solver: *const SikSolver,
    pose: *const SikShoulderPose,
    out_angles: *mut SikJointAngles,
) -> SikStatus {
    guard(|| {
        // SAFETY: forwarded caller guarantee on `solver`.
        let solver = unsafe { solver_ref(solver) }?;
        // SAFETY: the caller guarantees `pose` is NULL or readable.
        let pose = unsafe { read(pose, "pose") }?;
        check_output(out_angles, "out_angles")?;
        let angles = solver.joint_angles_deg_checked(&pose.into())?;
        let to_f32 = |a: [f64; 3]| a.map(|v| v as f32);
        // SAFETY: checked above; writable by the caller's guarantee.
        unsafe {
            write(
                out_angles,
                SikJointAngles {
                    sc: to_f32(angles[0]),
                    ac: to_f32(angles[1]),
                    gh: to_f32(angles[2]),
                },
            )
        };
        Ok(())
    })
}

/// The library's version as `(major << 16) | (minor << 8) | patch`; equal to
/// `SIK_VERSION_MAJOR`, `SIK_VERSION_MINOR` and `SIK_VERSION_PATCH` of the
/// header the caller was compiled with when the library matches it.
/// Thread-safe; never fails.
#[no_mangle]
pub extern "C" fn sik_version() -> u32 {
    use super::values::{SIK_VERSION_MAJOR, SIK_VERSION_MINOR, SIK_VERSION_PATCH};
    (SIK_VERSION_MAJOR << 16) | (SIK_VERSION_MINOR << 8) | SIK_VERSION_PATCH
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn options_of_an_unknown_size_are_refused() {
        let mut options = sik_options_default();
        let mut solver: *mut SikSolver = std::ptr::null_mut();
        for size in [0, 12, 15, 17, 20, u32::MAX] {
            options.struct_size = size;
            // SAFETY: valid pointers to locals.
            let status = unsafe { sik_solver_new(&options, &mut solver) };
            assert_eq!(status, SikStatus::SIK_ERROR_INVALID_OPTIONS, "{size}");
            assert!(solver.is_null());
        }
        options.struct_size = 16;
        // SAFETY: as above.
        assert_eq!(
            unsafe { sik_solver_new(&options, &mut solver) },
            SikStatus::SIK_OK
        );
        // SAFETY: a solver just made.
        unsafe { sik_solver_free(solver) };
    }
}

//! The C ABI: every `extern "C"` function and every `unsafe` block of the
//! library lives here. `include/shoulder_ik.h` is generated from this file by
//! cbindgen; the doc comments below are the header's documentation.
//!
//! Rules kept by every export: pointers are checked for NULL; outputs are
//! written only on success; panics are caught and become
//! `SIK_ERROR_INTERNAL_PANIC`; every error sets the thread-local message that
//! `sik_last_error_message` returns.
#![deny(unsafe_op_in_unsafe_fn)]
#![allow(non_camel_case_types)]

use crate::axes::{convert_quat, convert_vec3, Axes};
use crate::error::Error;
use crate::interpolation::Interpolation;
use crate::solver::{Options, OutOfRange, ShoulderPose, Side, Solver};
use crate::table::MotionTable;
use glam::{Quat, Vec3};
use std::cell::RefCell;
use std::ffi::{c_char, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};

/// Major version of the library. Equal to the major version in Cargo.toml.
pub const SIK_VERSION_MAJOR: u32 = 0;
/// Minor version of the library. Equal to the minor version in Cargo.toml.
pub const SIK_VERSION_MINOR: u32 = 1;
/// Patch version of the library. Equal to the patch version in Cargo.toml.
pub const SIK_VERSION_PATCH: u32 = 0;

/// `SikOptions.interpolation`: Shoemake's squad with the seed paper's controls (the default).
pub const SIK_INTERPOLATION_SEED_SQUAD: u32 = 0;
/// `SikOptions.interpolation`: slerp along elevation and across planes (kinks at the knots).
pub const SIK_INTERPOLATION_SLERP: u32 = 1;
/// `SikOptions.interpolation`: squad with controls from the real knot spacing, C1 on uneven knots.
pub const SIK_INTERPOLATION_C1_SQUAD: u32 = 2;
/// `SikOptions.side`: the right shoulder, as measured (the default).
pub const SIK_SIDE_RIGHT: u32 = 0;
/// `SikOptions.side`: the left shoulder, the mirror image across the sagittal plane.
pub const SIK_SIDE_LEFT: u32 = 1;
/// `SikOptions.out_of_range`: inputs outside the table are clamped to it (the default).
pub const SIK_OUT_OF_RANGE_CLAMP: u32 = 0;
/// `SikOptions.out_of_range`: inputs outside the table fail with `SIK_ERROR_OUT_OF_RANGE`.
pub const SIK_OUT_OF_RANGE_REJECT: u32 = 1;

/// Axes `ISB`: x anterior, y superior, z right (right-handed): the library's own.
pub const SIK_AXES_ISB: u32 = 0;
/// Axes of Unity: x right, y up, z forward (left-handed).
pub const SIK_AXES_UNITY: u32 = 1;
/// Axes of Unreal: x forward, y right, z up (left-handed).
pub const SIK_AXES_UNREAL: u32 = 2;
/// Axes of glTF (and Blender's glTF export): x left, y up, z forward (right-handed).
pub const SIK_AXES_GLTF: u32 = 3;

/// The result of every fallible call. Values are explicit and append-only:
/// a value, once released, never changes meaning; new errors get new values.
#[repr(i32)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SikStatus {
    /// Success; the outputs were written.
    SIK_OK = 0,
    /// A required pointer argument was NULL.
    SIK_ERROR_NULL_ARGUMENT = 1,
    /// An input number was NaN or infinite.
    SIK_ERROR_NOT_FINITE = 2,
    /// An input lay outside the table and the solver rejects such inputs.
    SIK_ERROR_OUT_OF_RANGE = 3,
    /// The table text was rejected; the message names the line, column and problem.
    SIK_ERROR_INVALID_TABLE = 4,
    /// A field of `SikOptions` had an unknown value.
    SIK_ERROR_INVALID_OPTIONS = 5,
    /// A bug inside the library was caught at the boundary; please report the message.
    SIK_ERROR_INTERNAL_PANIC = 6,
    /// A quaternion or vector input was zero and has no direction.
    SIK_ERROR_ZERO_LENGTH = 7,
}

/// A unit quaternion in the order (x, y, z, w), w the scalar part.
/// Beware: glm::quat's constructor takes (w, x, y, z).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SikQuat {
    pub x: f32,
    pub y: f32,
    pub z: f32,
    pub w: f32,
}

/// A 3D vector in thorax axes: x anterior, y superior, z to the right.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SikVec3 {
    pub x: f32,
    pub y: f32,
    pub z: f32,
}

/// The three joint rotations of a shoulder. Each maps child-segment
/// coordinates to parent-segment coordinates (ISB frames: x anterior,
/// y superior, z lateral), so the humerus in the thorax is sc * ac * gh.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SikShoulderPose {
    /// Sternoclavicular joint: clavicle in thorax.
    pub sc: SikQuat,
    /// Acromioclavicular joint: scapula in clavicle.
    pub ac: SikQuat,
    /// Glenohumeral joint: humerus in scapula.
    pub gh: SikQuat,
}

/// The three joints' angles in degrees, each in the intrinsic Euler sequence
/// of the solver's table (the embedded table: SC and AC Y-X'-Z'', GH X-Z'-Y'').
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SikJointAngles {
    /// Sternoclavicular: protraction, elevation, rotation for the embedded table.
    pub sc: [f32; 3],
    /// Acromioclavicular: internal rotation, upward rotation, tilt for the embedded table.
    pub ac: [f32; 3],
    /// Glenohumeral: abduction, flexion, axial rotation for the embedded table.
    pub gh: [f32; 3],
}

/// How a solver is built. Start from `sik_options_default()`; unknown values
/// are rejected with `SIK_ERROR_INVALID_OPTIONS`, never ignored.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SikOptions {
    /// `SIK_INTERPOLATION_SEED_SQUAD` (0, default), `SIK_INTERPOLATION_SLERP` (1) or `SIK_INTERPOLATION_C1_SQUAD` (2).
    pub interpolation: u32,
    /// `SIK_SIDE_RIGHT` (0, default) or `SIK_SIDE_LEFT` (1).
    pub side: u32,
    /// `SIK_OUT_OF_RANGE_CLAMP` (0, default) or `SIK_OUT_OF_RANGE_REJECT` (1).
    pub out_of_range: u32,
}

/// An opaque, immutable solver. Create it with `sik_solver_new` or
/// `sik_solver_new_from_table`, release it with `sik_solver_free`. Any number
/// of threads may evaluate one solver at the same time.
pub struct SikSolver {
    solver: Solver,
}

/// A failed call: the status to return and the message to keep.
struct Failure {
    status: SikStatus,
    message: String,
}

impl Failure {
    fn new(status: SikStatus, message: impl Into<String>) -> Failure {
        Failure {
            status,
            message: message.into(),
        }
    }

    fn null(argument: &str) -> Failure {
        Failure::new(
            SikStatus::SIK_ERROR_NULL_ARGUMENT,
            format!("`{argument}` is NULL"),
        )
    }
}

/// The status a Rust error becomes at the boundary.
fn status_of(error: &Error) -> SikStatus {
    match error {
        Error::NotFinite { .. } | Error::NotFiniteInput { .. } => SikStatus::SIK_ERROR_NOT_FINITE,
        Error::OutOfRange { .. } | Error::OutsideData { .. } => SikStatus::SIK_ERROR_OUT_OF_RANGE,
        Error::InvalidTable(_) => SikStatus::SIK_ERROR_INVALID_TABLE,
        Error::ZeroLength { .. } => SikStatus::SIK_ERROR_ZERO_LENGTH,
        Error::Batch { error, .. } => status_of(error),
        // The C batch calls build their slices from one count: a mismatch is a bug.
        Error::BatchLengths { .. } => SikStatus::SIK_ERROR_INTERNAL_PANIC,
    }
}

impl From<Error> for Failure {
    fn from(error: Error) -> Failure {
        Failure::new(status_of(&error), error.to_string())
    }
}

thread_local! {
    /// The message of this thread's last failed call; `None` after a success.
    static LAST_ERROR: RefCell<Option<CString>> = const { RefCell::new(None) };
}

fn set_last_error(message: String) {
    // Interior NUL bytes cannot be in a C string; none of our messages has
    // one, but table text quoted in a message might.
    let message = CString::new(message.replace('\0', "\\0")).unwrap_or_default();
    LAST_ERROR.with(|slot| *slot.borrow_mut() = Some(message));
}

fn clear_last_error() {
    LAST_ERROR.with(|slot| {
        if slot.borrow().is_some() {
            *slot.borrow_mut() = None;
        }
    });
}

fn panic_message(payload: &(dyn std::any::Any + Send)) -> String {
    if let Some(text) = payload.downcast_ref::<&str>() {
        (*text).to_string()
    } else if let Some(text) = payload.downcast_ref::<String>() {
        text.clone()
    } else {
        "unknown panic".to_string()
    }
}

/// Runs the body of a fallible export: catches panics, keeps the last-error
/// message in step with the returned status.
fn guard(body: impl FnOnce() -> Result<(), Failure>) -> SikStatus {
    match catch_unwind(AssertUnwindSafe(body)) {
        Ok(Ok(())) => {
            clear_last_error();
            SikStatus::SIK_OK
        }
        Ok(Err(failure)) => {
            set_last_error(failure.message);
            failure.status
        }
        Err(payload) => {
            set_last_error(format!(
                "internal panic in shoulder-ik: {}",
                panic_message(payload.as_ref())
            ));
            SikStatus::SIK_ERROR_INTERNAL_PANIC
        }
    }
}

fn options_from_c(options: &SikOptions) -> Result<Options, Failure> {
    let invalid = |field: &str, value: u32, allowed: &str| {
        Failure::new(
            SikStatus::SIK_ERROR_INVALID_OPTIONS,
            format!("options.{field} = {value} is not one of {allowed}"),
        )
    };
    let interpolation = match options.interpolation {
        SIK_INTERPOLATION_SEED_SQUAD => Interpolation::SeedSquad,
        SIK_INTERPOLATION_SLERP => Interpolation::Slerp,
        SIK_INTERPOLATION_C1_SQUAD => Interpolation::C1Squad,
        other => {
            return Err(invalid(
                "interpolation",
                other,
                "0 (seed squad), 1 (slerp), 2 (C1 squad)",
            ))
        }
    };
    let side = match options.side {
        SIK_SIDE_RIGHT => Side::Right,
        SIK_SIDE_LEFT => Side::Left,
        other => return Err(invalid("side", other, "0 (right), 1 (left)")),
    };
    let out_of_range = match options.out_of_range {
        SIK_OUT_OF_RANGE_CLAMP => OutOfRange::Clamp,
        SIK_OUT_OF_RANGE_REJECT => OutOfRange::Reject,
        other => return Err(invalid("out_of_range", other, "0 (clamp), 1 (reject)")),
    };
    Ok(Options {
        interpolation,
        side,
        out_of_range,
    })
}

/// Reads the optional options pointer: NULL means the defaults.
///
/// # Safety
/// `options` is NULL or points to a readable `SikOptions`.
unsafe fn read_options(options: *const SikOptions) -> Result<Options, Failure> {
    // SAFETY: the caller guarantees `options` is NULL or valid for reads.
    match unsafe { options.as_ref() } {
        None => Ok(Options::default()),
        Some(options) => options_from_c(options),
    }
}

/// Hands a new solver to the caller through `out_solver`.
///
/// # Safety
/// `out_solver` is non-NULL and valid for a write of one pointer.
unsafe fn hand_out(solver: Solver, out_solver: *mut *mut SikSolver) {
    let handle = Box::into_raw(Box::new(SikSolver { solver }));
    // SAFETY: checked non-NULL by the caller of this function; the caller of
    // the export guarantees it is writable.
    unsafe { out_solver.write(handle) };
}

/// The solver behind a handle, or the NULL-argument failure.
///
/// # Safety
/// `solver` is NULL or a live solver, which outlives the returned reference.
unsafe fn solver_ref<'a>(solver: *const SikSolver) -> Result<&'a SikSolver, Failure> {
    // SAFETY: the caller guarantees `solver` is NULL or a live solver.
    unsafe { solver.as_ref() }.ok_or_else(|| Failure::null("solver"))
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
        let handle = unsafe { solver_ref(solver) }?;
        if out_pose.is_null() {
            return Err(Failure::null("out_pose"));
        }
        let pose = evaluate(&handle.solver)?;
        // SAFETY: `out_pose` was checked non-NULL; the caller guarantees it is writable.
        unsafe { out_pose.write(pose_to_c(&pose)) };
        Ok(())
    })
}

fn quat_to_c(q: Quat) -> SikQuat {
    SikQuat {
        x: q.x,
        y: q.y,
        z: q.z,
        w: q.w,
    }
}

fn pose_to_c(pose: &ShoulderPose) -> SikShoulderPose {
    SikShoulderPose {
        sc: quat_to_c(pose.sc),
        ac: quat_to_c(pose.ac),
        gh: quat_to_c(pose.gh),
    }
}

/// The default options: seed squad, right side, clamp.
///
/// Thread-safe; never fails.
#[no_mangle]
pub extern "C" fn sik_options_default() -> SikOptions {
    SikOptions {
        interpolation: SIK_INTERPOLATION_SEED_SQUAD,
        side: SIK_SIDE_RIGHT,
        out_of_range: SIK_OUT_OF_RANGE_CLAMP,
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
/// Returns `SIK_OK`, `SIK_ERROR_NULL_ARGUMENT` (`out_solver` NULL) or
/// `SIK_ERROR_INVALID_OPTIONS`. Thread-safe.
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
        if out_solver.is_null() {
            return Err(Failure::null("out_solver"));
        }
        // SAFETY: forwarded caller guarantee on `options`.
        let options = unsafe { read_options(options) }?;
        let solver = Solver::new(options)?;
        // SAFETY: `out_solver` was checked non-NULL; the caller guarantees it is writable.
        unsafe { hand_out(solver, out_solver) };
        Ok(())
    })
}

/// Creates a solver on a table given as text in the shoulder-ik table format
/// (`data/README.md`: one row per (plane, elevation), a header naming each
/// joint's columns and intrinsic Euler sequence, and the unit).
///
/// - `text`, `len`: `len` bytes of UTF-8 text; no NUL terminator is needed and
///   the bytes are not kept after the call. `text` must not be NULL, even when
///   `len` is 0.
/// - `options`: NULL for the defaults, or options to copy.
/// - `out_solver`: receives the new solver on success, untouched on failure;
///   the caller owns it and releases it with `sik_solver_free`.
///
/// Returns `SIK_OK`, `SIK_ERROR_NULL_ARGUMENT`, `SIK_ERROR_INVALID_OPTIONS` or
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
        if out_solver.is_null() {
            return Err(Failure::null("out_solver"));
        }
        if len > isize::MAX as usize {
            return Err(Failure::new(
                SikStatus::SIK_ERROR_INVALID_TABLE,
                format!("table length {len} is larger than any object can be"),
            ));
        }
        // SAFETY: forwarded caller guarantee on `options`.
        let options = unsafe { read_options(options) }?;
        // SAFETY: `text` is non-NULL, the caller guarantees `len` readable
        // bytes, and `len` fits an isize as slices require.
        let bytes = unsafe { std::slice::from_raw_parts(text.cast::<u8>(), len) };
        let table = MotionTable::parse_bytes(bytes).map_err(Error::from)?;
        // SAFETY: `out_solver` was checked non-NULL; the caller guarantees it is writable.
        unsafe { hand_out(Solver::from_table(table, options), out_solver) };
        Ok(())
    })
}

/// Releases a solver. NULL is a no-op. The solver must not be in use by
/// another thread, and must not be used or freed again afterwards.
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
/// `SIK_ERROR_NULL_ARGUMENT` too. Allocates nothing on success. Thread-safe:
/// any number of threads may evaluate the same solver at once.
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
/// `SIK_ERROR_NULL_ARGUMENT`, `SIK_ERROR_NOT_FINITE` (a NaN or infinite
/// component), `SIK_ERROR_ZERO_LENGTH` (all components zero) or
/// `SIK_ERROR_OUT_OF_RANGE`. Allocates nothing on success. Thread-safe.
///
/// # Safety
/// `solver` is NULL or a live solver; `out_pose` is NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn sik_solver_evaluate_arm(
    solver: *const SikSolver,
    humerus_in_thorax: SikQuat,
    out_pose: *mut SikShoulderPose,
) -> SikStatus {
    let q = humerus_in_thorax;
    // SAFETY: forwarded caller guarantees on `solver` and `out_pose`.
    unsafe {
        evaluate_into(solver, out_pose, |solver| {
            solver.evaluate_arm(Quat::from_xyzw(q.x, q.y, q.z, q.w))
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
    let d = humerus_axis_in_thorax;
    // SAFETY: forwarded caller guarantees on `solver` and `out_pose`.
    unsafe {
        evaluate_into(solver, out_pose, |solver| {
            solver.evaluate_direction(Vec3::new(d.x, d.y, d.z))
        })
    }
}

/// Checks a batch's pointers and size; `None` when `count` is 0 (nothing to do).
fn batch_size_ok(count: usize, pointers: &[(*const u8, &str)]) -> Result<bool, Failure> {
    if count == 0 {
        return Ok(false);
    }
    if let Some((_, name)) = pointers.iter().find(|(pointer, _)| pointer.is_null()) {
        return Err(Failure::null(name));
    }
    if count > isize::MAX as usize / std::mem::size_of::<SikShoulderPose>() {
        return Err(Failure::new(
            SikStatus::SIK_ERROR_OUT_OF_RANGE,
            format!("count {count} is larger than any array can be"),
        ));
    }
    Ok(true)
}

/// Paper mode for `count` inputs: `out_poses[i]` is what `sik_solver_evaluate`
/// gives for `(elevation_deg[i], plane_deg[i])`, bit for bit.
///
/// - `elevation_deg`, `plane_deg`: `count` floats each, degrees.
/// - `out_poses`: room for `count` poses; it must not overlap the inputs.
///
/// All or nothing: every input is checked first; if any is NaN or infinite
/// (`SIK_ERROR_NOT_FINITE`) or outside the table for a rejecting solver
/// (`SIK_ERROR_OUT_OF_RANGE`), the call fails, the message names the first bad
/// index, and nothing is written. `count` 0 succeeds and touches no pointer
/// (which may then be NULL); otherwise NULL pointers give
/// `SIK_ERROR_NULL_ARGUMENT`. Allocates nothing on success. Thread-safe.
///
/// # Safety
/// `solver` is NULL or a live solver; unless `count` is 0, the input pointers
/// are NULL or readable for `count` floats and `out_poses` is NULL or writable
/// for `count` poses, not overlapping the inputs.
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
        let handle = unsafe { solver_ref(solver) }?;
        let pointers = [
            (elevation_deg.cast::<u8>(), "elevation_deg"),
            (plane_deg.cast::<u8>(), "plane_deg"),
            (out_poses.cast_const().cast::<u8>(), "out_poses"),
        ];
        if !batch_size_ok(count, &pointers)? {
            return Ok(());
        }
        // SAFETY: non-NULL, readable for `count` floats (caller), and `count`
        // floats fit an isize (checked above, a pose is larger than a float).
        let (elevations, planes) = unsafe {
            (
                std::slice::from_raw_parts(elevation_deg, count),
                std::slice::from_raw_parts(plane_deg, count),
            )
        };
        handle
            .solver
            .evaluate_batch_with(elevations, planes, |index, pose| {
                // SAFETY: `index < count`, `out_poses` is writable for `count`
                // poses and does not overlap the inputs (caller).
                unsafe { out_poses.add(index).write(pose_to_c(&pose)) }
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
/// the message names the first bad index and nothing is written. `count` 0
/// succeeds and touches no pointer. `out_poses` must not overlap the inputs.
/// Allocates nothing on success. Thread-safe.
///
/// # Safety
/// `solver` is NULL or a live solver; unless `count` is 0,
/// `humerus_in_thorax` is NULL or readable for `count` quaternions and
/// `out_poses` is NULL or writable for `count` poses, not overlapping it.
#[no_mangle]
pub unsafe extern "C" fn sik_solver_evaluate_arm_batch(
    solver: *const SikSolver,
    humerus_in_thorax: *const SikQuat,
    count: usize,
    out_poses: *mut SikShoulderPose,
) -> SikStatus {
    guard(|| {
        // SAFETY: forwarded caller guarantee on `solver`.
        let handle = unsafe { solver_ref(solver) }?;
        let pointers = [
            (humerus_in_thorax.cast::<u8>(), "humerus_in_thorax"),
            (out_poses.cast_const().cast::<u8>(), "out_poses"),
        ];
        if !batch_size_ok(count, &pointers)? {
            return Ok(());
        }
        // SAFETY: non-NULL and readable for `count` quaternions (caller), and
        // `count` quaternions fit an isize (checked above).
        let inputs = unsafe { std::slice::from_raw_parts(humerus_in_thorax, count) };
        handle.solver.evaluate_arm_batch_with(
            count,
            |index| {
                let q = &inputs[index];
                Quat::from_xyzw(q.x, q.y, q.z, q.w)
            },
            |index, pose| {
                // SAFETY: `index < count`, `out_poses` is writable for `count`
                // poses and does not overlap the inputs (caller).
                unsafe { out_poses.add(index).write(pose_to_c(&pose)) }
            },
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
/// `SIK_ERROR_NULL_ARGUMENT`, `SIK_ERROR_NOT_FINITE` or
/// `SIK_ERROR_ZERO_LENGTH`. Thread-safe.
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
        let handle = unsafe { solver_ref(solver) }?;
        // SAFETY: the caller guarantees `pose` is NULL or readable.
        let Some(pose) = (unsafe { pose.as_ref() }) else {
            return Err(Failure::null("pose"));
        };
        if out_angles.is_null() {
            return Err(Failure::null("out_angles"));
        }
        let quat = |q: &SikQuat| Quat::from_xyzw(q.x, q.y, q.z, q.w);
        let angles = handle.solver.joint_angles_deg_checked(&ShoulderPose {
            sc: quat(&pose.sc),
            ac: quat(&pose.ac),
            gh: quat(&pose.gh),
        })?;
        let to_f32 = |a: [f64; 3]| a.map(|v| v as f32);
        // SAFETY: `out_angles` was checked non-NULL; the caller guarantees it is writable.
        unsafe {
            out_angles.write(SikJointAngles {
                sc: to_f32(angles[0]),
                ac: to_f32(angles[1]),
                gh: to_f32(angles[2]),
            })
        };
        Ok(())
    })
}

fn axes_from_c(value: u32, name: &str) -> Result<Axes, Failure> {
    match value {
        SIK_AXES_ISB => Ok(Axes::Isb),
        SIK_AXES_UNITY => Ok(Axes::Unity),
        SIK_AXES_UNREAL => Ok(Axes::Unreal),
        SIK_AXES_GLTF => Ok(Axes::Gltf),
        other => Err(Failure::new(
            SikStatus::SIK_ERROR_INVALID_OPTIONS,
            format!("{name} = {other} is not one of 0 (ISB), 1 (Unity), 2 (Unreal), 3 (glTF)"),
        )),
    }
}

fn finite(values: &[f32], name: &str) -> Result<(), Failure> {
    if values.iter().all(|v| v.is_finite()) {
        Ok(())
    } else {
        Err(Failure::new(
            SikStatus::SIK_ERROR_NOT_FINITE,
            format!("`{name}` has a NaN or infinite component"),
        ))
    }
}

fn convert_sik_quat(q: &SikQuat, from: Axes, to: Axes) -> SikQuat {
    quat_to_c(convert_quat(Quat::from_xyzw(q.x, q.y, q.z, q.w), from, to))
}

/// Re-expresses a rotation given in one set of axes in another
/// (`SIK_AXES_ISB`, `SIK_AXES_UNITY`, `SIK_AXES_UNREAL`, `SIK_AXES_GLTF`):
/// `P R Pᵀ` for the axis permutation `P`, so rotating a converted vector by
/// the converted quaternion, with the engine's own quaternion-times-vector,
/// gives the converted rotated vector. Both (x, y, z, w). The quaternion is
/// not normalised. Returns `SIK_OK`, `SIK_ERROR_NULL_ARGUMENT`,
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
        if out.is_null() {
            return Err(Failure::null("out"));
        }
        finite(&[q.x, q.y, q.z, q.w], "q")?;
        let (from, to) = (
            axes_from_c(from_axes, "from_axes")?,
            axes_from_c(to_axes, "to_axes")?,
        );
        // SAFETY: checked non-NULL; the caller guarantees it is writable.
        unsafe { out.write(convert_sik_quat(&q, from, to)) };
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
        if out.is_null() {
            return Err(Failure::null("out"));
        }
        finite(&[v.x, v.y, v.z], "v")?;
        let (from, to) = (
            axes_from_c(from_axes, "from_axes")?,
            axes_from_c(to_axes, "to_axes")?,
        );
        let c = convert_vec3(Vec3::new(v.x, v.y, v.z), from, to);
        // SAFETY: checked non-NULL; the caller guarantees it is writable.
        unsafe {
            out.write(SikVec3 {
                x: c.x,
                y: c.y,
                z: c.z,
            })
        };
        Ok(())
    })
}

/// Re-expresses the three joint rotations of a pose in other axes, each as
/// `sik_axes_convert_quat` does. Right for a rig whose bones, in bind pose,
/// carry the engine's axes aligned with the anatomical ones (README, rigging
/// guide: docs/rigging.md). `out` may be `pose` itself. Returns as
/// `sik_axes_convert_quat`. Thread-safe.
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
        let Some(pose) = (unsafe { pose.as_ref() }).copied() else {
            return Err(Failure::null("pose"));
        };
        if out.is_null() {
            return Err(Failure::null("out"));
        }
        for q in [&pose.sc, &pose.ac, &pose.gh] {
            finite(&[q.x, q.y, q.z, q.w], "pose")?;
        }
        let (from, to) = (
            axes_from_c(from_axes, "from_axes")?,
            axes_from_c(to_axes, "to_axes")?,
        );
        let converted = SikShoulderPose {
            sc: convert_sik_quat(&pose.sc, from, to),
            ac: convert_sik_quat(&pose.ac, from, to),
            gh: convert_sik_quat(&pose.gh, from, to),
        };
        // SAFETY: checked non-NULL; the caller guarantees it is writable (it may be `pose`,
        // which was copied before).
        unsafe { out.write(converted) };
        Ok(())
    })
}

/// The message of this thread's last failed `sik_` call, NUL-terminated
/// UTF-8; "" when the last status-returning call succeeded or none failed yet.
///
/// The library owns the string: do not free it. It stays valid until the
/// next `sik_` call on this thread. Never NULL. Thread-local: each thread
/// sees its own errors.
#[no_mangle]
pub extern "C" fn sik_last_error_message() -> *const c_char {
    const EMPTY: &CStr = c"";
    catch_unwind(|| {
        LAST_ERROR.with(|slot| match slot.borrow().as_ref() {
            // The CString lives in this thread's slot until it is replaced or
            // cleared, which only the next sik_ call on this thread does.
            Some(message) => message.as_ptr(),
            None => EMPTY.as_ptr(),
        })
    })
    .unwrap_or(EMPTY.as_ptr())
}

/// A static, NUL-terminated name for a status value, such as "SIK_OK";
/// "SIK_UNKNOWN_STATUS" for a value this version does not know. Never NULL,
/// never to be freed. Thread-safe.
#[no_mangle]
pub extern "C" fn sik_status_name(status: i32) -> *const c_char {
    let name: &CStr = match status {
        0 => c"SIK_OK",
        1 => c"SIK_ERROR_NULL_ARGUMENT",
        2 => c"SIK_ERROR_NOT_FINITE",
        3 => c"SIK_ERROR_OUT_OF_RANGE",
        4 => c"SIK_ERROR_INVALID_TABLE",
        5 => c"SIK_ERROR_INVALID_OPTIONS",
        6 => c"SIK_ERROR_INTERNAL_PANIC",
        7 => c"SIK_ERROR_ZERO_LENGTH",
        _ => c"SIK_UNKNOWN_STATUS",
    };
    name.as_ptr()
}

/// The library's version as `(major << 16) | (minor << 8) | patch`; equal to
/// `SIK_VERSION_MAJOR`, `SIK_VERSION_MINOR` and `SIK_VERSION_PATCH` of the
/// header the caller was compiled with when the library matches it.
/// Thread-safe; never fails.
#[no_mangle]
pub extern "C" fn sik_version() -> u32 {
    (SIK_VERSION_MAJOR << 16) | (SIK_VERSION_MINOR << 8) | SIK_VERSION_PATCH
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn version_constants_follow_cargo_toml() {
        assert_eq!(
            SIK_VERSION_MAJOR.to_string(),
            env!("CARGO_PKG_VERSION_MAJOR")
        );
        assert_eq!(
            SIK_VERSION_MINOR.to_string(),
            env!("CARGO_PKG_VERSION_MINOR")
        );
        assert_eq!(
            SIK_VERSION_PATCH.to_string(),
            env!("CARGO_PKG_VERSION_PATCH")
        );
        assert_eq!(
            sik_version(),
            (SIK_VERSION_MAJOR << 16) | (SIK_VERSION_MINOR << 8) | SIK_VERSION_PATCH
        );
    }

    #[test]
    fn layouts_are_plain_floats() {
        use std::mem::{align_of, offset_of, size_of};
        assert_eq!((size_of::<SikQuat>(), align_of::<SikQuat>()), (16, 4));
        assert_eq!(offset_of!(SikQuat, w), 12);
        assert_eq!(size_of::<SikVec3>(), 12);
        assert_eq!(size_of::<SikShoulderPose>(), 48);
        assert_eq!(offset_of!(SikShoulderPose, gh), 32);
        assert_eq!(size_of::<SikOptions>(), 12);
        assert_eq!(size_of::<SikStatus>(), 4);
        assert_eq!(size_of::<SikJointAngles>(), 36);
        assert_eq!(offset_of!(SikJointAngles, gh), 24);
    }

    #[test]
    fn a_panic_becomes_a_status_and_a_message() {
        let status = guard(|| panic!("deliberate test panic"));
        assert_eq!(status, SikStatus::SIK_ERROR_INTERNAL_PANIC);
        // SAFETY: the pointer is a live NUL-terminated string of this thread.
        let message = unsafe { CStr::from_ptr(sik_last_error_message()) };
        assert!(message
            .to_str()
            .unwrap()
            .contains("internal panic in shoulder-ik: deliberate test panic"));
        assert_eq!(guard(|| Ok(())), SikStatus::SIK_OK);
        // SAFETY: as above.
        let message = unsafe { CStr::from_ptr(sik_last_error_message()) };
        assert!(message.to_bytes().is_empty());
    }

    #[test]
    fn every_status_has_its_name() {
        for (status, name) in [
            (SikStatus::SIK_OK, "SIK_OK"),
            (
                SikStatus::SIK_ERROR_NULL_ARGUMENT,
                "SIK_ERROR_NULL_ARGUMENT",
            ),
            (SikStatus::SIK_ERROR_NOT_FINITE, "SIK_ERROR_NOT_FINITE"),
            (SikStatus::SIK_ERROR_OUT_OF_RANGE, "SIK_ERROR_OUT_OF_RANGE"),
            (
                SikStatus::SIK_ERROR_INVALID_TABLE,
                "SIK_ERROR_INVALID_TABLE",
            ),
            (
                SikStatus::SIK_ERROR_INVALID_OPTIONS,
                "SIK_ERROR_INVALID_OPTIONS",
            ),
            (
                SikStatus::SIK_ERROR_INTERNAL_PANIC,
                "SIK_ERROR_INTERNAL_PANIC",
            ),
        ] {
            // SAFETY: sik_status_name returns a static NUL-terminated string.
            let got = unsafe { CStr::from_ptr(sik_status_name(status as i32)) };
            assert_eq!(got.to_str().unwrap(), name);
            assert_eq!(format!("{status:?}"), name);
        }
        // SAFETY: as above.
        let unknown = unsafe { CStr::from_ptr(sik_status_name(99)) };
        assert_eq!(unknown.to_str().unwrap(), "SIK_UNKNOWN_STATUS");
    }
}

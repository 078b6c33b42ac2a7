// SPDX-License-Identifier: MIT OR Apache-2.0
//! What every export shares: the panic guard, the thread-local error
//! message, and the checks and copies of caller memory (NULL, alignment,
//! sizes, overlap, extensible structs).

use super::status::SikStatus;
use crate::error::Error;
use std::cell::RefCell;
use std::ffi::{c_char, CStr};
use std::mem::align_of;
use std::panic::{catch_unwind, AssertUnwindSafe};

/// A failed call: the status to return and the message to keep.
pub(crate) struct Failure {
    pub(crate) status: SikStatus,
    pub(crate) message: String,
}

impl Failure {
    pub(crate) fn new(status: SikStatus, message: impl Into<String>) -> Failure {
        Failure {
            status,
            message: message.into(),
        }
    }

    pub(crate) fn null(argument: &str) -> Failure {
        Failure::new(
            SikStatus::SIK_ERROR_NULL_ARGUMENT,
            format!("`{argument}` is NULL"),
        )
    }

    pub(crate) fn invalid_argument(message: impl Into<String>) -> Failure {
        Failure::new(SikStatus::SIK_ERROR_INVALID_ARGUMENT, message)
    }
}

impl From<Error> for Failure {
    fn from(error: Error) -> Failure {
        Failure::new(super::status::status_of(&error), error.to_string())
    }
}

/// Room for one message, its terminating NUL included. Longer messages are
/// cut at a character boundary and end in "…".
const MESSAGE_CAPACITY: usize = 1024;

thread_local! {
    /// The message of this thread's last failed call, NUL-terminated; empty
    /// after a success. A plain byte array: it needs no destructor, so the
    /// first call on a new thread allocates nothing and a call from a
    /// thread-exit destructor finds it still usable.
    static LAST_ERROR: RefCell<[u8; MESSAGE_CAPACITY]> =
        const { RefCell::new([0; MESSAGE_CAPACITY]) };
}

/// The bytes of a message as the C string will hold them: NUL bytes spelled
/// out, cut to the capacity with an ellipsis.
fn message_bytes(message: &str) -> Vec<u8> {
    let mut text = message.replace('\0', "\\0");
    if text.len() >= MESSAGE_CAPACITY {
        let mut end = MESSAGE_CAPACITY - 1 - "…".len();
        while !text.is_char_boundary(end) {
            end -= 1;
        }
        text.truncate(end);
        text.push('…');
    }
    text.into_bytes()
}

fn set_last_error(message: &str) {
    let bytes = message_bytes(message);
    // `try_with` fails only while the thread's storage is being torn down;
    // the status still tells the caller what happened.
    let _ = LAST_ERROR.try_with(|slot| {
        let mut slot = slot.borrow_mut();
        slot[..bytes.len()].copy_from_slice(&bytes);
        slot[bytes.len()] = 0;
    });
}

fn clear_last_error() {
    let _ = LAST_ERROR.try_with(|slot| slot.borrow_mut()[0] = 0);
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
pub(crate) fn guard(body: impl FnOnce() -> Result<(), Failure>) -> SikStatus {
    let outcome = catch_unwind(AssertUnwindSafe(body));
    // Setting the message cannot panic (no allocation fails loudly here that
    // would not abort anyway), but keep it inside a guard all the same.
    let status = catch_unwind(AssertUnwindSafe(|| match outcome {
        Ok(Ok(())) => {
            clear_last_error();
            SikStatus::SIK_OK
        }
        Ok(Err(failure)) => {
            set_last_error(&failure.message);
            failure.status
        }
        Err(payload) => {
            set_last_error(&format!(
                "internal panic in shoulder-ik: {}",
                panic_message(payload.as_ref())
            ));
            SikStatus::SIK_ERROR_INTERNAL_PANIC
        }
    }));
    status.unwrap_or(SikStatus::SIK_ERROR_INTERNAL_PANIC)
}

/// The message of this thread's last failed `sik_` call, NUL-terminated
/// UTF-8; "" when the last status-returning call succeeded or none failed yet.
///
/// The library owns the string: do not free it. It stays valid until the
/// next `sik_` call on this thread, and never outlives the thread: copy it
/// before handing it to another thread. Never NULL. At most 1023 bytes:
/// longer messages end in "…", and quoted input is cut to 80 characters.
/// Thread-local: each thread sees its own errors.
#[no_mangle]
pub extern "C" fn sik_last_error_message() -> *const c_char {
    const EMPTY: &CStr = c"";
    catch_unwind(|| {
        LAST_ERROR
            .try_with(|slot| slot.as_ptr().cast::<c_char>().cast_const())
            .unwrap_or(EMPTY.as_ptr())
    })
    .unwrap_or(EMPTY.as_ptr())
}

/// NULL or misaligned: the failure for a pointer argument, if any.
#[inline(always)]
pub(crate) fn check_pointer<T>(pointer: *const T, name: &str) -> Result<(), Failure> {
    if pointer.is_null() || (pointer as usize) % align_of::<T>() != 0 {
        return Err(pointer_failure(pointer.cast(), align_of::<T>(), name));
    }
    Ok(())
}

/// [`check_pointer`]'s failure, built apart: written in line, its message's
/// arguments (the name, its length, the pointer) were stored on every call
/// for the case that needed them, three stores per pointer on the path that
/// every single call takes.
#[cold]
#[inline(never)]
fn pointer_failure(pointer: *const u8, alignment: usize, name: &str) -> Failure {
    if pointer.is_null() {
        return Failure::null(name);
    }
    Failure::invalid_argument(format!(
        "`{name}` ({pointer:p}) is not aligned to {alignment} bytes, as its type requires"
    ))
}

/// Reads one value through a checked pointer.
///
/// # Safety
/// `pointer` is NULL, misaligned (both refused), or valid for a read of `T`.
pub(crate) unsafe fn read<T: Copy>(pointer: *const T, name: &str) -> Result<T, Failure> {
    check_pointer(pointer, name)?;
    // SAFETY: non-NULL and aligned (checked); readable by the caller's guarantee.
    Ok(unsafe { pointer.read() })
}

/// Checks an output pointer before anything is computed, so that a bad one
/// fails before the work and leaves nothing written.
pub(crate) fn check_output<T>(pointer: *mut T, name: &str) -> Result<(), Failure> {
    check_pointer(pointer.cast_const(), name)
}

/// Writes one value through a pointer that passed [`check_output`].
///
/// # Safety
/// `pointer` passed [`check_output`] and is valid for a write of `T`.
pub(crate) unsafe fn write<T>(pointer: *mut T, value: T) {
    // SAFETY: non-NULL and aligned (checked by the caller through
    // check_output); writable by the export's caller's guarantee.
    unsafe { pointer.write(value) };
}

/// An array argument of `count` elements: the pointer, and its byte range for
/// the overlap check.
#[derive(Clone, Copy)]
pub(crate) struct ArraySpan {
    name: &'static str,
    start: usize,
    bytes: usize,
}

/// Checks an array argument of `count` elements (`count` > 0): not NULL,
/// aligned, and small enough to be an array at all.
fn check_array<T>(
    pointer: *const T,
    count: usize,
    name: &'static str,
) -> Result<ArraySpan, Failure> {
    check_pointer(pointer, name)?;
    let size = std::mem::size_of::<T>();
    match count
        .checked_mul(size)
        .filter(|&b| b <= isize::MAX as usize)
    {
        Some(bytes) => Ok(ArraySpan {
            name,
            start: pointer as usize,
            bytes,
        }),
        None => Err(Failure::invalid_argument(format!(
            "count {count} is larger than any array of `{name}` can be"
        ))),
    }
}

/// A checked input array of `count` elements (`count` > 0) as a slice, with
/// its span for the overlap check ([`check_array`]).
///
/// # Safety
/// `pointer` is NULL, misaligned or too long (all refused), or readable for
/// `count` elements while the slice is in use.
pub(crate) unsafe fn input_array<'a, T>(
    pointer: *const T,
    count: usize,
    name: &'static str,
) -> Result<(&'a [T], ArraySpan), Failure> {
    let span = check_array(pointer, count, name)?;
    // SAFETY: non-NULL, aligned, and `count` elements fit an isize (checked);
    // readable by the caller's guarantee.
    Ok((unsafe { std::slice::from_raw_parts(pointer, count) }, span))
}

/// A batch's output array, checked before anything is computed (not NULL,
/// aligned, `count` elements fit, no byte shared with the inputs): written
/// element by element, by index.
pub(crate) struct OutputArray<T> {
    pointer: *mut T,
    count: usize,
}

impl<T> OutputArray<T> {
    /// Writes element `index` (an index past the array, which the batches
    /// never give, writes nothing; debug builds and the tests stop there).
    #[inline(always)]
    pub(crate) fn write(&mut self, index: usize, value: T) {
        debug_assert!(index < self.count, "batch index {index} of {}", self.count);
        if index < self.count {
            // SAFETY: `index < count`; the array is aligned and writable for
            // `count` elements ([`output_array`]'s caller) and disjoint from
            // the inputs (checked).
            unsafe { self.pointer.add(index).write(value) }
        }
    }
}

/// Checks a batch's output array of `count` elements (`count` > 0) as
/// [`check_array`] does, and that it shares no byte with `inputs`.
///
/// # Safety
/// `pointer` is NULL, misaligned or too long (all refused), or writable for
/// `count` elements while the result is in use.
pub(crate) unsafe fn output_array<T>(
    pointer: *mut T,
    count: usize,
    name: &'static str,
    inputs: &[ArraySpan],
) -> Result<OutputArray<T>, Failure> {
    check_disjoint(&check_array(pointer.cast_const(), count, name)?, inputs)?;
    Ok(OutputArray { pointer, count })
}

/// An output array must not share a byte with any input array: the calls
/// check every input before they write, and that promise needs it.
fn check_disjoint(output: &ArraySpan, inputs: &[ArraySpan]) -> Result<(), Failure> {
    for input in inputs {
        let overlap =
            output.start < input.start + input.bytes && input.start < output.start + output.bytes;
        if overlap {
            return Err(Failure::invalid_argument(format!(
                "`{}` overlaps `{}`; outputs must not share memory with other arrays",
                output.name, input.name
            )));
        }
    }
    Ok(())
}

/// Reads an extensible struct: a `uint32_t struct_size` first, then fields
/// that later versions only append to. `known_sizes` are the sizes of every
/// version this library has defined (each at most `size_of::<T>()`); fields
/// beyond the caller's size keep their value in `defaults`.
///
/// # Safety
/// `pointer` is NULL, misaligned (both refused), or valid for reads of
/// `struct_size` bytes (at least 4), the size the caller's header declares.
pub(crate) unsafe fn read_extensible<T: Copy>(
    pointer: *const T,
    name: &str,
    known_sizes: &[u32],
    defaults: T,
    bad_size: impl FnOnce(u32) -> Failure,
) -> Result<T, Failure> {
    check_pointer(pointer, name)?;
    // SAFETY: non-NULL and aligned for T (whose alignment is at least that
    // of u32, its first field); the first 4 bytes are readable (caller).
    let size = unsafe { pointer.cast::<u32>().read() };
    if !known_sizes.contains(&size) || size as usize > std::mem::size_of::<T>() {
        return Err(bad_size(size));
    }
    let mut value = defaults;
    // SAFETY: `size` bytes are readable (caller) and fit in `value` (checked
    // above); the regions are distinct (one is a local).
    unsafe {
        std::ptr::copy_nonoverlapping(
            pointer.cast::<u8>(),
            (&mut value as *mut T).cast::<u8>(),
            size as usize,
        )
    };
    Ok(value)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn message() -> String {
        // SAFETY: a live NUL-terminated string of this thread.
        let message = unsafe { CStr::from_ptr(sik_last_error_message()) };
        message.to_str().unwrap().to_string()
    }

    #[test]
    fn a_panic_becomes_a_status_and_a_message() {
        let status = guard(|| panic!("deliberate test panic"));
        assert_eq!(status, SikStatus::SIK_ERROR_INTERNAL_PANIC);
        assert!(message().contains("internal panic in shoulder-ik: deliberate test panic"));
        assert_eq!(guard(|| Ok(())), SikStatus::SIK_OK);
        assert!(message().is_empty());
    }

    #[test]
    fn long_messages_are_cut_with_an_ellipsis() {
        let long = "é".repeat(2000);
        let status = guard(|| Err(Failure::invalid_argument(long.clone())));
        assert_eq!(status, SikStatus::SIK_ERROR_INVALID_ARGUMENT);
        let got = message();
        assert!(got.len() < MESSAGE_CAPACITY, "{}", got.len());
        assert!(got.ends_with('…'));
        assert!(long.starts_with(got.trim_end_matches('…')));
        guard(|| Err(Failure::invalid_argument("a\0b")));
        assert_eq!(message(), "a\\0b");
    }

    #[test]
    fn misaligned_and_huge_arrays_are_refused() {
        let values = [0u32; 4];
        let misaligned = values.as_ptr().cast::<u8>().wrapping_add(1).cast::<u32>();
        let failure = check_pointer(misaligned, "values").err().unwrap();
        assert_eq!(failure.status, SikStatus::SIK_ERROR_INVALID_ARGUMENT);
        assert!(check_pointer(values.as_ptr(), "values").is_ok());
        let failure = check_array(values.as_ptr(), usize::MAX / 2, "values")
            .err()
            .unwrap();
        assert_eq!(failure.status, SikStatus::SIK_ERROR_INVALID_ARGUMENT);
        let whole = check_array(values.as_ptr(), 4, "whole").ok().unwrap();
        let tail = check_array(values[2..].as_ptr(), 2, "tail").ok().unwrap();
        let head = check_array(values.as_ptr(), 2, "head").ok().unwrap();
        assert!(check_disjoint(&tail, &[head]).is_ok());
        assert!(check_disjoint(&whole, &[tail]).is_err());
    }
}

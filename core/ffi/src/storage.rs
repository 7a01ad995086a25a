//! Caller-owned storage: how a controller or state lives in memory the C caller provides.
//!
//! Every object type of the C API (`FoaicCic`, `FoaicCicState`, …, see `objects.rs`) is an
//! opaque array of `uint32_t` whose size and alignment are literal constants in the header
//! (`FOAIC_CIC_SIZE`, `FOAIC_CIC_ALIGN`), checked there by `_Static_assert` and here by `const`
//! assertions against the Rust type it holds. Its contents are a [`Slot`]: a tag word naming
//! the type, then the Rust value. A constructor writes both; every other function first checks
//! the pointer (NULL, alignment) and the tag, so a NULL, misaligned, never-constructed
//! (zero-initialised), failed or wrongly typed object gets an error code instead of being read
//! as a Rust value. This is the only module that turns raw pointers into references (besides
//! `coefficients.rs`, which reads a checked coefficient struct as the core's type in place).
#![allow(unsafe_code)]

use crate::error::{FoaicCode, FoaicError};
use core::mem::{align_of, size_of};

/// An object type of the C API: opaque storage holding a `Value`, recognised by `TAG`.
pub(crate) trait Object {
    /// The Rust value the storage holds.
    type Value;
    /// The tag word of a constructed object of this type (never 0).
    const TAG: u32;
}

/// The layout of every object: the tag, then the value.
#[repr(C)]
pub(crate) struct Slot<T> {
    tag: u32,
    value: T,
}

/// `true` if storage of type `O` (size `size`, alignment `align` as the header states them)
/// holds a [`Slot`] of its value exactly: used in the `const` assertions of `objects.rs`.
pub(crate) const fn layout_matches<O: Object>(size: usize, align: usize) -> bool {
    size_of::<O>() == size
        && align_of::<O>() == align
        && size_of::<Slot<O::Value>>() == size
        && align_of::<Slot<O::Value>>() <= align
        && O::TAG != 0
}

/// NULL and alignment checks of a pointer parameter named `name`.
#[inline(always)]
pub(crate) fn check<T>(p: *const T, name: &'static str) -> Result<(), FoaicError> {
    if p.is_null() {
        Err(FoaicError::new(FoaicCode::NullPointer, name))
    } else if !(p as usize).is_multiple_of(align_of::<T>()) {
        Err(FoaicError::new(FoaicCode::Misaligned, name))
    } else {
        Ok(())
    }
}

/// Builds a value with `build` and stores it into `out` (named `name`). On an error of
/// `build`, `out` is marked unconstructed (tag 0) and the error returned.
///
/// # Safety
/// `out` is NULL or points to writable memory of `size_of::<O>()` bytes.
#[inline(always)]
pub(crate) unsafe fn construct<O: Object>(
    out: *mut O,
    name: &'static str,
    build: impl FnOnce() -> Result<O::Value, FoaicError>,
) -> FoaicError {
    if let Err(e) = check(out, name) {
        return e;
    }
    match build() {
        Ok(value) => {
            // SAFETY: `out` is non-null, aligned and (by the contract) writable for the
            // object's size, which equals the slot's (`layout_matches`).
            unsafe {
                out.cast::<Slot<O::Value>>()
                    .write(Slot { tag: O::TAG, value })
            };
            FoaicError::OK
        }
        Err(e) => {
            // SAFETY: as above; the tag is the first word.
            unsafe { out.cast::<u32>().write(0) };
            e
        }
    }
}

/// `true` if `p` is non-null and aligned for a `T`: the fast path of [`check`], one test.
#[inline(always)]
pub(crate) fn usable<T>(p: *const T) -> bool {
    let addr = p as usize;
    addr != 0 && addr.is_multiple_of(align_of::<T>())
}

/// `true` if the three pointers are each aligned for their type: one test of the three
/// low-bit remainders together (the fast path of a step call, which takes a controller, a
/// state and a command, after its NULL tests).
#[inline(always)]
pub(crate) fn aligned3<A, B, C>(a: *const A, b: *const B, c: *const C) -> bool {
    let (a, b, c) = (a as usize, b as usize, c as usize);
    (a % align_of::<A>()) | (b % align_of::<B>()) | (c % align_of::<C>()) == 0
}

/// Why the object at `p` (named `name`; alignment `align`, tag word `tag` when constructed)
/// is not usable, or `None` if it is: out of line and the same for every type, so that the
/// success paths carry only the tests of [`constructed`] and a firmware links the error path
/// once.
///
/// # Safety
/// `p` is NULL or points to readable memory of at least one `u32`.
#[cold]
#[inline(never)]
pub(crate) unsafe fn object_fault(
    p: *const u32,
    align: usize,
    tag: u32,
    name: &'static str,
) -> Option<FoaicError> {
    let code = if p.is_null() {
        FoaicCode::NullPointer
    } else if !(p as usize).is_multiple_of(align) {
        FoaicCode::Misaligned
    // SAFETY: non-null and aligned (the tests above); readable by the contract.
    } else if unsafe { p.read() } != tag {
        FoaicCode::NotConstructed
    } else {
        return None;
    };
    Some(FoaicError::new(code, name))
}

/// [`object_fault`] of the non-null object pointer `p` of type `O`, inline: the alignment and
/// tag tests without a call, for the error paths a step's NULL tests take (kept next to those
/// tests, within reach of a `cbz`).
///
/// # Safety
/// `p` is non-null and points to readable memory of at least one `u32` when aligned.
#[inline(always)]
pub(crate) unsafe fn inline_fault<O: Object>(
    p: *const O,
    name: &'static str,
) -> Option<FoaicError> {
    if !(p as usize).is_multiple_of(align_of::<O>()) {
        Some(FoaicError::new(FoaicCode::Misaligned, name))
    // SAFETY: aligned (the test above), non-null and readable by the contract.
    } else if unsafe { !tagged(p) } {
        Some(FoaicError::new(FoaicCode::NotConstructed, name))
    } else {
        None
    }
}

/// [`object_fault`] of the object pointer `p` of type `O`.
///
/// # Safety
/// As [`object_fault`].
#[inline(always)]
pub(crate) unsafe fn fault_of<O: Object>(p: *const O, name: &'static str) -> Option<FoaicError> {
    // SAFETY: forwarded contract.
    unsafe { object_fault(p.cast::<u32>(), align_of::<O>(), O::TAG, name) }
}

/// The error of an object pointer that failed [`constructed`].
///
/// # Safety
/// As [`object_fault`].
#[inline(always)]
unsafe fn object_error<O: Object>(p: *const O, name: &'static str) -> FoaicError {
    // SAFETY: forwarded contract.
    unsafe { fault_of(p, name) }.unwrap_or(FoaicError::new(FoaicCode::NotConstructed, name))
}

/// `true` if the object pointer `p` is usable and holds a constructed object of type `O`.
///
/// # Safety
/// `p` is NULL or points to readable memory of `size_of::<O>()` bytes.
#[inline(always)]
pub(crate) unsafe fn constructed<O: Object>(p: *const O) -> bool {
    // SAFETY: read only once `p` is non-null and aligned (short-circuit); readable by the
    // contract; any bit pattern is a valid `u32`.
    usable(p) && unsafe { p.cast::<u32>().read() } == O::TAG
}

/// The tag test of [`constructed`] alone.
///
/// # Safety
/// `p` is non-null, aligned and points to readable memory of `size_of::<O>()` bytes.
#[inline(always)]
pub(crate) unsafe fn tagged<O: Object>(p: *const O) -> bool {
    // SAFETY: the contract; any bit pattern is a valid `u32`.
    let tag = unsafe { p.cast::<u32>().read() };
    tag == O::TAG
}

/// The value of an object that [`constructed`] accepted.
///
/// # Safety
/// `constructed(p)` returned `true`; nothing writes the object while the reference lives.
#[inline(always)]
pub(crate) unsafe fn value<'a, O: Object>(p: *const O) -> &'a O::Value {
    // SAFETY: the tag says a constructor wrote a `Slot<O::Value>` here.
    unsafe { &(*p.cast::<Slot<O::Value>>()).value }
}

/// [`value`], mutably.
///
/// # Safety
/// `constructed(p)` returned `true`; nothing else reads or writes the object while the
/// reference lives.
#[inline(always)]
pub(crate) unsafe fn value_mut<'a, O: Object>(p: *mut O) -> &'a mut O::Value {
    // SAFETY: the tag says a constructor wrote a `Slot<O::Value>` here; exclusive by contract.
    unsafe { &mut (*p.cast::<Slot<O::Value>>()).value }
}

/// The value held by the constructed object at `p` (named `name`).
///
/// # Safety
/// `p` is NULL or points to readable memory of `size_of::<O>()` bytes that nothing writes
/// while the reference lives.
#[inline(always)]
pub(crate) unsafe fn get<'a, O: Object>(
    p: *const O,
    name: &'static str,
) -> Result<&'a O::Value, FoaicError> {
    // SAFETY: the contract.
    if unsafe { constructed(p) } {
        // SAFETY: the tag says a constructor wrote a `Slot<O::Value>` here.
        Ok(unsafe { &(*p.cast::<Slot<O::Value>>()).value })
    } else {
        // SAFETY: the contract.
        Err(unsafe { object_error(p, name) })
    }
}

/// [`get`], mutably.
///
/// # Safety
/// `p` is NULL or points to readable and writable memory of `size_of::<O>()` bytes that
/// nothing else reads or writes while the reference lives.
#[inline(always)]
pub(crate) unsafe fn get_mut<'a, O: Object>(
    p: *mut O,
    name: &'static str,
) -> Result<&'a mut O::Value, FoaicError> {
    // SAFETY: the contract.
    if unsafe { constructed(p) } {
        // SAFETY: the tag says a constructor wrote a `Slot<O::Value>` here; exclusive by
        // the contract.
        Ok(unsafe { &mut (*p.cast::<Slot<O::Value>>()).value })
    } else {
        // SAFETY: the contract.
        Err(unsafe { object_error(p, name) })
    }
}

/// Writes `value` to the output parameter `out` (named `name`) after the NULL and alignment
/// checks.
///
/// # Safety
/// `out` is NULL or points to writable memory for a `T`.
#[inline(always)]
pub(crate) unsafe fn write<T>(out: *mut T, name: &'static str, value: T) -> FoaicError {
    match check(out, name) {
        // SAFETY: checked non-null and aligned; writable by the contract.
        Ok(()) => {
            unsafe { out.write(value) };
            FoaicError::OK
        }
        Err(e) => e,
    }
}

/// Reads the input parameter `p` (named `name`) after the NULL and alignment checks.
///
/// # Safety
/// `p` is NULL or points to a readable, initialised `T`.
#[inline(always)]
pub(crate) unsafe fn read<'a, T>(p: *const T, name: &'static str) -> Result<&'a T, FoaicError> {
    check(p, name)?;
    // SAFETY: checked non-null and aligned; initialised by the contract.
    Ok(unsafe { &*p })
}

/// `n` consecutive input values at `p` (named `name`).
///
/// # Safety
/// `p` is NULL or points to `N` readable, initialised `T`s.
#[inline(always)]
pub(crate) unsafe fn read_array<'a, T, const N: usize>(
    p: *const T,
    name: &'static str,
) -> Result<&'a [T; N], FoaicError> {
    check(p, name)?;
    // SAFETY: checked non-null and aligned; `N` initialised values by the contract.
    Ok(unsafe { &*p.cast::<[T; N]>() })
}

//! The C-ABI helpers both `fmi2/ffi.rs` and `fmi3/ffi.rs` use: an instance pointer to the
//! instance, array pointers to slices, C strings, FMU-state tokens, the boxing of a new
//! instance behind `catch_unwind` and its freeing. With the two `ffi` files the only unsafe
//! code of the crate.
//!
//! The contract with the importer is the standard's (FMI 2.0 §2.1.5, FMI 3.0 §2.1.4): a
//! non-NULL instance pointer came from the instantiate function and is not yet freed, one
//! instance is used by one thread at a time, array arguments hold at least the number of
//! elements passed with them, and strings are NUL-terminated.

use crate::slave::{Fault, panic_message};
use std::ffi::{CStr, CString, c_char, c_int, c_void};
use std::panic::{AssertUnwindSafe, catch_unwind};

/// Runs `f` on the instance behind `p`, or returns `null_status` for a NULL `p`.
///
/// Safety: a non-NULL `p` is the `Box<I>` of [`boxed`], not yet freed, and used by one thread
/// at a time.
pub unsafe fn with_instance<I>(
    p: *mut c_void,
    null_status: c_int,
    f: impl FnOnce(&mut I) -> c_int,
) -> c_int {
    if p.is_null() {
        return null_status;
    }
    // SAFETY: as promised by the caller, this is the only reference to a live instance.
    f(unsafe { &mut *p.cast::<I>() })
}

/// The new instance `make` returns, boxed (NULL if it returns `None`), or the message of its
/// panic. The instance is freed by [`free`].
pub fn boxed<I>(make: impl FnOnce() -> Option<I>) -> Result<*mut c_void, String> {
    match catch_unwind(AssertUnwindSafe(make)) {
        Ok(Some(instance)) => Ok(Box::into_raw(Box::new(instance)).cast()),
        Ok(None) => Ok(std::ptr::null_mut()),
        Err(panic) => Err(panic_message(&*panic)),
    }
}

/// Frees an instance of [`boxed`]; NULL is ignored. A panic while dropping is swallowed.
///
/// Safety: a non-NULL `p` is the `Box<I>` of [`boxed`], freed exactly once.
pub unsafe fn free<I>(p: *mut c_void) {
    if p.is_null() {
        return;
    }
    // SAFETY: as promised by the caller.
    let instance = unsafe { Box::from_raw(p.cast::<I>()) };
    let _ = catch_unwind(AssertUnwindSafe(move || drop(instance)));
}

/// `n` elements at `p`; (NULL, 0) is the empty slice.
///
/// Safety: a non-NULL `p` points to `n` readable elements.
pub unsafe fn input<'a, T>(p: *const T, n: usize, what: &str) -> Result<&'a [T], Fault> {
    if n == 0 {
        return Ok(&[]);
    }
    if p.is_null() || !p.is_aligned() {
        return Err(Fault::error(format!(
            "{what} is NULL or misaligned, n = {n}"
        )));
    }
    // SAFETY: non-NULL and aligned, and the importer passes n readable elements.
    Ok(unsafe { std::slice::from_raw_parts(p, n) })
}

/// `n` writable elements at `p`; (NULL, 0) is the empty slice.
///
/// Safety: a non-NULL `p` points to `n` writable elements that alias no other argument.
pub unsafe fn output<'a, T>(p: *mut T, n: usize, what: &str) -> Result<&'a mut [T], Fault> {
    if n == 0 {
        return Ok(&mut []);
    }
    if p.is_null() || !p.is_aligned() {
        return Err(Fault::error(format!(
            "{what} is NULL or misaligned, n = {n}"
        )));
    }
    // SAFETY: non-NULL and aligned, and the importer passes n writable elements that do not
    // alias the other arguments.
    Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
}

/// One writable value at `p`.
///
/// Safety: as for [`output`] with n = 1.
pub unsafe fn out_ref<'a, T>(p: *mut T, what: &str) -> Result<&'a mut T, Fault> {
    // SAFETY: as for `output`, with n = 1.
    unsafe { output(p, 1, what) }.map(|s| &mut s[0])
}

/// A C string argument; NULL is `None`, invalid UTF-8 is replaced.
///
/// Safety: a non-NULL `p` is NUL-terminated.
pub unsafe fn string<'a>(p: *const c_char) -> Option<std::borrow::Cow<'a, str>> {
    if p.is_null() {
        return None;
    }
    // SAFETY: non-NULL strings passed by the importer are NUL-terminated.
    Some(unsafe { CStr::from_ptr(p) }.to_string_lossy())
}

/// `n` C strings (the categories of fmi2/fmi3SetDebugLogging).
///
/// Safety: as for [`input`]; each element as for [`string`].
pub unsafe fn strings(p: *const *const c_char, n: usize) -> Result<Vec<String>, Fault> {
    // SAFETY: as for `input`; each element as for `string`.
    let ptrs = unsafe { input(p, n, "categories[]") }?;
    ptrs.iter()
        .map(|&s| unsafe { string(s) }.map(|s| s.into_owned()))
        .collect::<Option<Vec<_>>>()
        .ok_or_else(|| Fault::error("categories[] holds a NULL string"))
}

/// The slave's handle of an FMU-state pointer (never dereferenced).
pub fn token(state: *mut c_void) -> usize {
    state.addr()
}

/// The FMU-state pointer of a slave's handle.
pub fn handle(token: usize) -> *mut c_void {
    std::ptr::without_provenance_mut(token)
}

/// A C string of `s`, NUL bytes replaced by spaces.
pub fn c_string(s: &str) -> CString {
    CString::new(s.replace('\0', " ")).unwrap_or_default()
}

/// A message as both standards want it: '#' starts a value-reference escape (#r12#, FMI 2.0
/// §2.1.5, FMI 3.0 §2.3.1), so a literal '#' is written '##'.
pub fn escape_hashes(message: &str) -> String {
    message.replace('#', "##")
}

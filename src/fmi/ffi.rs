//! The boundary between C and the safe core: `guard` runs every call on an instance (the
//! state-table check, the name of the call for its messages, panics caught so that none
//! crosses the boundary, the state transition of the returned status), and the pointer
//! conversions both standards use.

use super::instance::Instance;
use super::model::FmuModel;
use super::state::{Func, State};
use super::status::Status;
use std::ffi::{c_char, c_void, CStr};
use std::panic::{catch_unwind, AssertUnwindSafe};

fn panic_text(p: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = p.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = p.downcast_ref::<String>() {
        s.clone()
    } else {
        "unknown panic".to_string()
    }
}

/// Runs `f` on the instance behind `c` after checking the call against the state table (the
/// one place the table is consulted), never letting a panic escape. `fname` is the C
/// function's name, which every message of the call starts with.
///
/// # Safety
/// `c` must be NULL or a pointer returned by this library's instantiation and not yet freed.
pub unsafe fn guard<S: FmuModel>(
    c: *mut c_void,
    func: Func,
    fname: &'static str,
    f: impl FnOnce(&mut Instance<S>) -> Status,
) -> i32 {
    if c.is_null() {
        return Status::Error as i32;
    }
    // SAFETY: the caller guarantees `c` came from instantiation.
    let inst = unsafe { &mut *(c as *mut Instance<S>) };
    inst.call = fname;
    if inst.state == State::Fatal {
        // Nothing is callable after a fatal error; say so without leaving the fatal state.
        let _ = catch_unwind(AssertUnwindSafe(|| {
            inst.log(
                Status::Error,
                "illegal call sequence: the instance is in state Fatal",
            )
        }));
        return Status::Error as i32;
    }
    inst.string_cache.clear();
    match catch_unwind(AssertUnwindSafe(|| match inst.check(func, fname) {
        Ok(()) => f(inst),
        Err(s) => s,
    })) {
        Ok(status) => inst.finish(status) as i32,
        Err(p) => {
            let text = panic_text(p.as_ref());
            let _ = catch_unwind(AssertUnwindSafe(|| {
                inst.log(Status::Error, &format!("internal error (caught): {text}"))
            }));
            inst.state = State::Error;
            Status::Error as i32
        }
    }
}

/// Logs `msg` as an error of the call (state Error), after the state-table check.
///
/// # Safety
/// As [`guard`].
pub unsafe fn refuse<S: FmuModel>(
    c: *mut c_void,
    func: Func,
    fname: &'static str,
    msg: &str,
) -> i32 {
    unsafe {
        guard::<S>(c, func, fname, |inst| {
            inst.error(&format!("{fname}: {msg}"))
        })
    }
}

/// Slices from a C array and its length; NULL is allowed only for length 0.
///
/// # Safety
/// A non-NULL `p` points to `n` elements that stay valid for `'a`.
pub unsafe fn slice<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if p.is_null() {
        None
    } else {
        // SAFETY: the importer passes an array of n elements.
        Some(unsafe { std::slice::from_raw_parts(p, n) })
    }
}

/// As [`slice`], writable.
///
/// # Safety
/// A non-NULL `p` points to `n` writable elements that stay valid for `'a`.
pub unsafe fn slice_mut<'a, T>(p: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        Some(&mut [])
    } else if p.is_null() {
        None
    } else {
        // SAFETY: the importer passes an array of n elements.
        Some(unsafe { std::slice::from_raw_parts_mut(p, n) })
    }
}

/// A C string as Rust text (NULL: `None`).
///
/// # Safety
/// A non-NULL `p` is NUL-terminated.
pub unsafe fn cstr(p: *const c_char) -> Option<String> {
    if p.is_null() {
        None
    } else {
        // SAFETY: a non-NULL C string is NUL-terminated.
        Some(unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
    }
}

/// The two standards' booleans: `fmi2Boolean` is an int, `fmi3Boolean` a C `bool`.
pub trait FmiBool: Copy + std::fmt::Display {
    fn truth(self) -> bool;
    fn of(b: bool) -> Self;
}

impl FmiBool for i32 {
    fn truth(self) -> bool {
        self != 0
    }
    fn of(b: bool) -> Self {
        i32::from(b)
    }
}

impl FmiBool for bool {
    fn truth(self) -> bool {
        self
    }
    fn of(b: bool) -> Self {
        b
    }
}

/// Decodes `file:` URIs in all three spellings (`file:///p`, `file:/p`, `file://localhost/p`).
///
/// ```
/// use orca_rally_car::fmi::ffi::resource_path_from_uri;
/// assert_eq!(resource_path_from_uri("file:///a%20b/r").unwrap(), std::path::PathBuf::from("/a b/r"));
/// assert!(resource_path_from_uri("http://x/r").is_none());
/// ```
pub fn resource_path_from_uri(uri: &str) -> Option<std::path::PathBuf> {
    let rest = uri.strip_prefix("file:")?;
    let path = if let Some(after) = rest.strip_prefix("//") {
        let slash = after.find('/')?;
        let authority = &after[..slash];
        if !(authority.is_empty() || authority.eq_ignore_ascii_case("localhost")) {
            return None;
        }
        &after[slash..]
    } else if rest.starts_with('/') {
        rest
    } else {
        return None;
    };
    let decoded = percent_encoding::percent_decode_str(path)
        .decode_utf8()
        .ok()?;
    Some(std::path::PathBuf::from(decoded.into_owned()))
}

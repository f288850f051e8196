//! What both versions' libraries and instances use: loading a shared library with its
//! required symbols checked, resolving functions, and the log buffer the FMU's messages go
//! to (through the C shim's `fmi_import_log_sink`), whose last line every error carries.

use crate::{FmiStatus, FmuError};
use std::ffi::{c_char, c_void, CStr, CString};
use std::path::Path;
use std::sync::Mutex;

/// Messages the FMU logged for one instance (the last few, for error reports).
#[derive(Default)]
pub struct LogBuffer {
    lines: Mutex<Vec<String>>,
    echo: bool,
}

/// An experiment: the tolerance, the start time and the stop time.
pub type Experiment = (Option<f64>, f64, Option<f64>);

const KEEP_LINES: usize = 20;

impl LogBuffer {
    pub(crate) fn new(echo: bool) -> LogBuffer {
        LogBuffer {
            lines: Mutex::new(Vec::new()),
            echo,
        }
    }

    pub(crate) fn lines(&self) -> Vec<String> {
        self.lines.lock().map(|l| l.clone()).unwrap_or_default()
    }
}

/// The environment pointer handed to the FMU for `log`.
pub(crate) fn log_sink_env(log: &LogBuffer) -> *mut c_void {
    log as *const LogBuffer as *mut c_void
}

/// A C string copied into Rust ("" for NULL).
pub(crate) fn text(p: *const c_char) -> String {
    if p.is_null() {
        String::new()
    } else {
        // SAFETY: the FMU hands NUL-terminated strings.
        unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
    }
}

/// Called by the FMI 2.0 C shim with the formatted text, and by the FMI 3.0 callback.
///
/// # Safety
/// `env` is the `LogBuffer` registered at instantiation; strings are NULL or NUL-terminated.
#[no_mangle]
pub unsafe extern "C" fn fmi_import_log_sink(
    env: *mut c_void,
    instance: *const c_char,
    status: i32,
    category: *const c_char,
    message: *const c_char,
) {
    let _ = std::panic::catch_unwind(|| {
        if env.is_null() {
            return;
        }
        // SAFETY: env points to the LogBuffer owned by the live instance.
        let buf = unsafe { &*(env as *const LogBuffer) };
        let who = text(instance);
        let line = if who.is_empty() {
            format!(
                "{:?} {}: {}",
                FmiStatus::from_raw(status),
                text(category),
                text(message)
            )
        } else {
            format!(
                "[{who}] {:?} {}: {}",
                FmiStatus::from_raw(status),
                text(category),
                text(message)
            )
        };
        if buf.echo {
            eprintln!("{line}");
        }
        if let Ok(mut l) = buf.lines.lock() {
            if l.len() >= KEEP_LINES {
                l.remove(0);
            }
            l.push(line);
        }
    });
}

/// Turns a status into `Ok` (OK, Warning) or an error carrying the last log line.
pub(crate) fn check(call: &'static str, raw: i32, log: &LogBuffer) -> Result<(), FmuError> {
    let status = FmiStatus::from_raw(raw);
    match status {
        FmiStatus::Ok | FmiStatus::Warning => Ok(()),
        _ => Err(FmuError::Call {
            call,
            status,
            log: tail(log),
        }),
    }
}

pub(crate) fn tail(log: &LogBuffer) -> String {
    match log.lines().last() {
        Some(last) => format!(": {last}"),
        None => String::new(),
    }
}

/// Loads a shared library and checks that it exports every name in `required`.
pub(crate) fn open_library(
    path: &Path,
    required: &[&str],
) -> Result<libloading::Library, FmuError> {
    let shown = path.display().to_string();
    if !path.exists() {
        return Err(FmuError::MissingBinary(shown));
    }
    // SAFETY: loading a shared library runs its initialisers; that is what importing an FMU
    // means. The library stays loaded as long as the returned value lives.
    let lib = unsafe { libloading::Library::new(path) }.map_err(|source| FmuError::Load {
        path: shown.clone(),
        source,
    })?;
    for name in required {
        // SAFETY: only checks that the symbol exists.
        if unsafe { lib.get::<*const c_void>(name.as_bytes()) }.is_err() {
            return Err(FmuError::MissingFunction {
                path: shown,
                name: name.to_string(),
            });
        }
    }
    Ok(lib)
}

/// Resolves one function of a library whose symbols were checked by `open_library`.
macro_rules! resolve {
    ($lib:expr, $path:expr, $name:literal) => {
        // SAFETY: the symbol exists (checked on opening) and has the standard's signature,
        // which the field's type states.
        *unsafe { $lib.get($name.as_bytes()) }.map_err(|_| FmuError::MissingFunction {
            path: $path.display().to_string(),
            name: $name.into(),
        })?
    };
}
pub(crate) use resolve;

/// A standard's `Library`: its function table, a line per function (the field, its C type
/// and the function's name), and `load`, which opens the library after checking that every
/// function of the standard's `REQUIRED_CO_SIMULATION` is there and resolves each one.
macro_rules! library {
    ($(#[$doc:meta])* $($field:ident: $t:ty = $name:literal,)*) => {
        $(#[$doc])*
        pub struct Library {
            $(pub $field: $t,)*
            /// Keeps the code mapped while the function pointers above are in use.
            _lib: libloading::Library,
        }

        impl Library {
            /// Loads the library at `path`; every function of the standard's
            /// `REQUIRED_CO_SIMULATION` must be there.
            pub fn load(path: &Path) -> Result<Library, FmuError> {
                let lib = crate::library::open_library(path, &c::REQUIRED_CO_SIMULATION)?;
                Ok(Library {
                    $($field: crate::library::resolve!(lib, path, $name),)*
                    _lib: lib,
                })
            }
        }
    };
}
pub(crate) use library;

/// The getters and setters of one value per reference of the numeric types, a line each:
/// the methods (named as the library's fields), the Rust type, and the functions' names in
/// the standard for the messages, then a last line `@strings SET, GET;` with the names of
/// the String setter and getter. An instance's handle is `$handle`; FMI 3.0's functions
/// take the count of values after the values, FMI 2.0's do not.
macro_rules! scalar_access {
    (fmi2 $handle:ident; $($set:ident, $get:ident: $t:ty, $set_name:literal, $get_name:literal;)*
     @strings $set_s:literal, $get_s:literal;) => {
        $(scalar_access!(@pair $handle, [], $set, $get, $t, $set_name, $get_name);)*
        scalar_access!(@strings $handle, [], $set_s, $get_s);
    };
    (fmi3 $handle:ident; $($set:ident, $get:ident: $t:ty, $set_name:literal, $get_name:literal;)*
     @strings $set_s:literal, $get_s:literal;) => {
        $(scalar_access!(@pair $handle, [len], $set, $get, $t, $set_name, $get_name);)*
        scalar_access!(@strings $handle, [len], $set_s, $get_s);
    };
    (@strings $handle:ident, [$($count:ident)?], $set_name:literal, $get_name:literal) => {
        /// Sets String variables (a NUL in a value ends it, as C reads it).
        pub fn set_string(&mut self, vrs: &[u32], values: &[&str]) -> Result<(), FmuError> {
            assert_eq!(vrs.len(), values.len());
            let owned: Vec<CString> = values.iter().map(|v| cstring(v)).collect();
            let ptrs: Vec<*const c_char> = owned.iter().map(|c| c.as_ptr()).collect();
            // SAFETY: arrays of equal length; the strings live until the call returns.
            let raw = unsafe {
                (self.lib.set_string)(self.$handle, vrs.as_ptr(), vrs.len(), ptrs.as_ptr() $(, ptrs.$count())?)
            };
            check($set_name, raw, &self.log)
        }

        /// Reads String variables (copied out before the FMU may reuse its buffers).
        pub fn get_string(&mut self, vrs: &[u32]) -> Result<Vec<String>, FmuError> {
            let mut ptrs: Vec<*const c_char> = vec![std::ptr::null(); vrs.len()];
            // SAFETY: arrays of equal length.
            let raw = unsafe {
                (self.lib.get_string)(self.$handle, vrs.as_ptr(), vrs.len(), ptrs.as_mut_ptr() $(, ptrs.$count())?)
            };
            check($get_name, raw, &self.log)?;
            Ok(ptrs.into_iter().map(crate::library::text).collect())
        }
    };
    (@pair $handle:ident, [$($count:ident)?], $set:ident, $get:ident, $t:ty, $set_name:literal, $get_name:literal) => {
        pub fn $set(&mut self, vrs: &[u32], values: &[$t]) -> Result<(), FmuError> {
            assert_eq!(vrs.len(), values.len());
            // SAFETY: a live instance; arrays of equal length, one value per reference.
            let raw = unsafe {
                (self.lib.$set)(self.$handle, vrs.as_ptr(), vrs.len(), values.as_ptr() $(, values.$count())?)
            };
            check($set_name, raw, &self.log)
        }

        pub fn $get(&mut self, vrs: &[u32], out: &mut [$t]) -> Result<(), FmuError> {
            assert_eq!(vrs.len(), out.len());
            // SAFETY: a live instance; arrays of equal length, one value per reference.
            let raw = unsafe {
                (self.lib.$get)(self.$handle, vrs.as_ptr(), vrs.len(), out.as_mut_ptr() $(, out.$count())?)
            };
            check($get_name, raw, &self.log)
        }
    };
}
pub(crate) use scalar_access;

/// The calls that take only the instance, a line each: the method (named as the library's
/// field) and the function's name in the standard for the messages.
macro_rules! instance_calls {
    ($handle:ident; $($(#[$doc:meta])* $method:ident, $name:literal;)*) => {$(
        $(#[$doc])*
        pub fn $method(&mut self) -> Result<(), FmuError> {
            // SAFETY: a live instance, the function's only argument.
            let raw = unsafe { (self.lib.$method)(self.$handle) };
            check($name, raw, &self.log)
        }
    )*};
}
pub(crate) use instance_calls;

/// A C string of `s` up to its first NUL.
pub(crate) fn cstring(s: &str) -> CString {
    CString::new(s.split('\0').next().unwrap_or_default()).unwrap_or_default()
}

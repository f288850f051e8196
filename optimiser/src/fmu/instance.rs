//! A safe RAII wrapper around one FMU instance: each C call in one line, its status turned
//! into a `Result` carrying the FMU's last log messages; `Drop` frees the instance. An
//! instance may move to a worker thread (FMI 2.0 allows instances on different threads).

use super::binary::{CallbackFunctions, Component, FmuLibrary};
use super::description::ModelDescription;
use super::FmuError;
use std::ffi::{c_char, c_void, CStr, CString};
use std::sync::{Arc, Mutex};

/// fmi2Status as seen by the importer.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum FmiStatus {
    Ok,
    Warning,
    Discard,
    Error,
    Fatal,
    Pending,
    Unknown(i32),
}

impl FmiStatus {
    fn from_raw(s: i32) -> FmiStatus {
        match s {
            0 => FmiStatus::Ok,
            1 => FmiStatus::Warning,
            2 => FmiStatus::Discard,
            3 => FmiStatus::Error,
            4 => FmiStatus::Fatal,
            5 => FmiStatus::Pending,
            x => FmiStatus::Unknown(x),
        }
    }
}

/// Messages the FMU logged for one instance (the last few, for error reports).
#[derive(Default)]
pub struct LogBuffer {
    pub lines: Mutex<Vec<String>>,
    pub echo: bool,
}

const KEEP_LINES: usize = 20;

extern "C" {
    fn orca_fmi2_logger(
        env: *mut c_void,
        instance: *const c_char,
        status: i32,
        category: *const c_char,
        message: *const c_char,
        ...
    );
}

/// Called by the C shim with the formatted text.
///
/// # Safety
/// `env` is the `LogBuffer` registered at instantiation; strings are NULL or NUL-terminated.
#[no_mangle]
pub unsafe extern "C" fn orca_fmi_log_sink(
    env: *mut c_void,
    instance: *const c_char,
    status: i32,
    category: *const c_char,
    text: *const c_char,
) {
    let _ = std::panic::catch_unwind(|| {
        if env.is_null() {
            return;
        }
        // SAFETY: env points to the LogBuffer owned by the live FmuInstance.
        let buf = unsafe { &*(env as *const LogBuffer) };
        let s = |p: *const c_char| {
            if p.is_null() {
                String::new()
            } else {
                unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
            }
        };
        let line = format!(
            "[{}] {:?} {}: {}",
            s(instance),
            FmiStatus::from_raw(status),
            s(category),
            s(text)
        );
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

pub struct FmuInstance {
    lib: Arc<FmuLibrary>,
    comp: Component,
    log: Box<LogBuffer>,
    _name: CString,
}

// SAFETY: FMI 2.0 lets different instances run on different threads; one instance is used
// by one thread at a time (it is moved, never shared).
unsafe impl Send for FmuInstance {}

impl Drop for FmuInstance {
    fn drop(&mut self) {
        // SAFETY: comp came from fmi2Instantiate and is freed exactly once.
        unsafe { (self.lib.free_instance)(self.comp) };
    }
}

fn check(call: &'static str, raw: i32, log: &LogBuffer) -> Result<FmiStatus, FmuError> {
    let status = FmiStatus::from_raw(raw);
    match status {
        FmiStatus::Ok | FmiStatus::Warning => Ok(status),
        _ => Err(FmuError::Call {
            call,
            status,
            log: tail(log),
        }),
    }
}

fn tail(log: &LogBuffer) -> String {
    let lines = log.lines.lock().map(|l| l.clone()).unwrap_or_default();
    match lines.last() {
        Some(last) => format!(": {last}"),
        None => String::new(),
    }
}

impl FmuInstance {
    /// Instantiates a Co-Simulation instance.
    pub fn new(
        lib: Arc<FmuLibrary>,
        md: &ModelDescription,
        name: &str,
        resource_uri: &str,
        echo_log: bool,
    ) -> Result<FmuInstance, FmuError> {
        let log = Box::new(LogBuffer {
            lines: Mutex::new(Vec::new()),
            echo: echo_log,
        });
        let cb = CallbackFunctions {
            logger: Some(orca_fmi2_logger),
            allocate_memory: Some(libc_calloc),
            free_memory: Some(libc_free),
            step_finished: None,
            component_environment: &*log as *const LogBuffer as *mut c_void,
        };
        let cname = CString::new(name)
            .map_err(|_| FmuError::Instantiate(": instance name contains NUL".into()))?;
        let guid = CString::new(md.guid.clone())
            .map_err(|_| FmuError::InvalidDescription("GUID contains NUL".into()))?;
        let res = CString::new(resource_uri).unwrap_or_default();
        // SAFETY: all pointers are live for the call; the callbacks and log buffer outlive the instance.
        let comp =
            unsafe { (lib.instantiate)(cname.as_ptr(), 1, guid.as_ptr(), res.as_ptr(), &cb, 0, 0) };
        if comp.is_null() {
            let t = tail(&log);
            if t.to_lowercase().contains("guid") {
                return Err(FmuError::GuidMismatch {
                    expected: md.guid.clone(),
                    log: t,
                });
            }
            return Err(FmuError::Instantiate(t));
        }
        Ok(FmuInstance {
            lib,
            comp,
            log,
            _name: cname,
        })
    }

    pub fn log_lines(&self) -> Vec<String> {
        self.log.lines.lock().map(|l| l.clone()).unwrap_or_default()
    }

    pub fn reset(&mut self) -> Result<(), FmuError> {
        // SAFETY: live instance.
        check(
            "fmi2Reset",
            unsafe { (self.lib.reset)(self.comp) },
            &self.log,
        )
        .map(|_| ())
    }

    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Result<(), FmuError> {
        // SAFETY: live instance.
        let raw = unsafe {
            (self.lib.setup_experiment)(
                self.comp,
                i32::from(tolerance.is_some()),
                tolerance.unwrap_or(0.0),
                start,
                i32::from(stop.is_some()),
                stop.unwrap_or(0.0),
            )
        };
        check("fmi2SetupExperiment", raw, &self.log).map(|_| ())
    }

    pub fn enter_initialization_mode(&mut self) -> Result<(), FmuError> {
        // SAFETY: live instance.
        check(
            "fmi2EnterInitializationMode",
            unsafe { (self.lib.enter_initialization_mode)(self.comp) },
            &self.log,
        )
        .map(|_| ())
    }

    pub fn exit_initialization_mode(&mut self) -> Result<(), FmuError> {
        // SAFETY: live instance.
        check(
            "fmi2ExitInitializationMode",
            unsafe { (self.lib.exit_initialization_mode)(self.comp) },
            &self.log,
        )
        .map(|_| ())
    }

    pub fn terminate(&mut self) -> Result<(), FmuError> {
        // SAFETY: live instance.
        check(
            "fmi2Terminate",
            unsafe { (self.lib.terminate)(self.comp) },
            &self.log,
        )
        .map(|_| ())
    }

    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), FmuError> {
        assert_eq!(vrs.len(), values.len());
        // SAFETY: arrays of equal length.
        check(
            "fmi2SetReal",
            unsafe { (self.lib.set_real)(self.comp, vrs.as_ptr(), vrs.len(), values.as_ptr()) },
            &self.log,
        )
        .map(|_| ())
    }

    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), FmuError> {
        assert_eq!(vrs.len(), values.len());
        // SAFETY: arrays of equal length.
        check(
            "fmi2SetInteger",
            unsafe { (self.lib.set_integer)(self.comp, vrs.as_ptr(), vrs.len(), values.as_ptr()) },
            &self.log,
        )
        .map(|_| ())
    }

    pub fn set_boolean(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), FmuError> {
        assert_eq!(vrs.len(), values.len());
        // SAFETY: arrays of equal length.
        check(
            "fmi2SetBoolean",
            unsafe { (self.lib.set_boolean)(self.comp, vrs.as_ptr(), vrs.len(), values.as_ptr()) },
            &self.log,
        )
        .map(|_| ())
    }

    /// Sets String variables (a NUL in a value ends it, as C reads it).
    pub fn set_string(&mut self, vrs: &[u32], values: &[&str]) -> Result<(), FmuError> {
        assert_eq!(vrs.len(), values.len());
        let owned: Vec<CString> = values
            .iter()
            .map(|v| CString::new(v.split('\0').next().unwrap_or_default()).unwrap_or_default())
            .collect();
        let ptrs: Vec<*const c_char> = owned.iter().map(|c| c.as_ptr()).collect();
        // SAFETY: arrays of equal length; the strings live until the call returns.
        check(
            "fmi2SetString",
            unsafe { (self.lib.set_string)(self.comp, vrs.as_ptr(), vrs.len(), ptrs.as_ptr()) },
            &self.log,
        )
        .map(|_| ())
    }

    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<(), FmuError> {
        assert_eq!(vrs.len(), out.len());
        // SAFETY: arrays of equal length.
        check(
            "fmi2GetReal",
            unsafe { (self.lib.get_real)(self.comp, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) },
            &self.log,
        )
        .map(|_| ())
    }

    pub fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> Result<(), FmuError> {
        assert_eq!(vrs.len(), out.len());
        // SAFETY: arrays of equal length.
        check(
            "fmi2GetInteger",
            unsafe { (self.lib.get_integer)(self.comp, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) },
            &self.log,
        )
        .map(|_| ())
    }

    pub fn get_boolean(&mut self, vrs: &[u32], out: &mut [i32]) -> Result<(), FmuError> {
        assert_eq!(vrs.len(), out.len());
        // SAFETY: arrays of equal length.
        check(
            "fmi2GetBoolean",
            unsafe { (self.lib.get_boolean)(self.comp, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) },
            &self.log,
        )
        .map(|_| ())
    }

    /// One communication step; Discard is an error carrying the last successful time.
    pub fn do_step(&mut self, tc: f64, h: f64) -> Result<(), FmuError> {
        // SAFETY: live instance.
        check(
            "fmi2DoStep",
            unsafe { (self.lib.do_step)(self.comp, tc, h, 1) },
            &self.log,
        )
        .map(|_| ())
    }

    /// Whether the FMU has ended the simulation itself (fmi2GetBooleanStatus of
    /// fmi2Terminated after a Discarded step, FMI 2.0 §4.2.3); false when it cannot say.
    pub fn terminated(&mut self) -> bool {
        let mut v: i32 = 0;
        // SAFETY: live instance, valid out pointer; fmi2Terminated = 2.
        let s = unsafe { (self.lib.get_boolean_status)(self.comp, 2, &mut v) };
        s == 0 && v != 0
    }

    pub fn last_successful_time(&mut self) -> Option<f64> {
        let mut t = 0.0;
        // SAFETY: live instance, valid out pointer.
        let s = unsafe { (self.lib.get_real_status)(self.comp, 2, &mut t) };
        (s == 0).then_some(t)
    }
}

unsafe extern "C" fn libc_calloc(n: usize, size: usize) -> *mut c_void {
    extern "C" {
        fn calloc(n: usize, size: usize) -> *mut c_void;
    }
    // SAFETY: plain C allocation for FMUs that use the memory callbacks.
    unsafe { calloc(n, size) }
}

unsafe extern "C" fn libc_free(p: *mut c_void) {
    extern "C" {
        fn free(p: *mut c_void);
    }
    // SAFETY: frees memory from libc_calloc.
    unsafe { free(p) }
}

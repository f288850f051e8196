//! FMI 2.0 Co-Simulation: the shared library with its 34 functions resolved once, and one
//! RAII instance over it (each C call in one line, its status turned into a `Result` that
//! carries the FMU's last log message; `Drop` frees the instance).

use crate::library::{
    check, cstring, instance_calls, library, log_sink_env, scalar_access, tail, Experiment,
    LogBuffer,
};
use crate::{FmuError, ModelDescription};
use fmi_sys::fmi2 as c;
use std::ffi::{c_char, c_void, CString};
use std::path::Path;
use std::sync::Arc;

extern "C" {
    /// The C shim (csrc/logger.c) that formats FMI 2.0's variadic log calls.
    fn fmi_import_fmi2_logger(
        env: *mut c_void,
        instance: *const c_char,
        status: i32,
        category: *const c_char,
        message: *const c_char,
        ...
    );
}

library! {
    /// A loaded FMI 2.0 library with its function table.
    instantiate: c::InstantiateFn = "fmi2Instantiate",
    free_instance: c::FreeInstanceFn = "fmi2FreeInstance",
    setup_experiment: c::SetupExperimentFn = "fmi2SetupExperiment",
    enter_initialization_mode: c::ComponentFn = "fmi2EnterInitializationMode",
    exit_initialization_mode: c::ComponentFn = "fmi2ExitInitializationMode",
    terminate: c::ComponentFn = "fmi2Terminate",
    reset: c::ComponentFn = "fmi2Reset",
    get_real: c::GetRealFn = "fmi2GetReal",
    set_real: c::SetRealFn = "fmi2SetReal",
    get_integer: c::GetIntegerFn = "fmi2GetInteger",
    set_integer: c::SetIntegerFn = "fmi2SetInteger",
    get_boolean: c::GetIntegerFn = "fmi2GetBoolean",
    set_boolean: c::SetIntegerFn = "fmi2SetBoolean",
    get_string: c::GetStringFn = "fmi2GetString",
    set_string: c::SetStringFn = "fmi2SetString",
    do_step: c::DoStepFn = "fmi2DoStep",
    get_real_status: c::GetRealStatusFn = "fmi2GetRealStatus",
    get_boolean_status: c::GetBooleanStatusFn = "fmi2GetBooleanStatus",
    set_debug_logging: c::SetDebugLoggingFn = "fmi2SetDebugLogging",
}

/// One FMI 2.0 Co-Simulation instance.
pub struct Instance {
    lib: Arc<Library>,
    comp: c::Component,
    log: Box<LogBuffer>,
    _name: CString,
}

// SAFETY: FMI 2.0 lets different instances run on different threads; one instance is used
// by one thread at a time (it is moved, never shared).
unsafe impl Send for Instance {}

impl Drop for Instance {
    fn drop(&mut self) {
        // SAFETY: comp came from fmi2Instantiate and is freed exactly once.
        unsafe { (self.lib.free_instance)(self.comp) };
    }
}

impl Instance {
    /// Instantiates a Co-Simulation instance; `resource_uri` is the `file:` URI of the
    /// unpacked resources folder.
    pub fn new(
        lib: Arc<Library>,
        md: &ModelDescription,
        name: &str,
        resource_uri: &str,
        echo_log: bool,
    ) -> Result<Instance, FmuError> {
        let log = Box::new(LogBuffer::new(echo_log));
        let cb = c::CallbackFunctions {
            logger: Some(fmi_import_fmi2_logger),
            allocate_memory: Some(libc_calloc),
            free_memory: Some(libc_free),
            step_finished: None,
            component_environment: log_sink_env(&log),
        };
        let cname = CString::new(name).map_err(|_| FmuError::Instantiate {
            call: "fmi2Instantiate",
            log: ": instance name contains NUL".into(),
        })?;
        let guid = CString::new(md.guid.clone())
            .map_err(|_| FmuError::InvalidDescription("GUID contains NUL".into()))?;
        let res = cstring(resource_uri);
        // SAFETY: all pointers are live for the call; the callbacks' environment (the log
        // buffer) outlives the instance. FMI 2.0 lets the FMU keep the pointer to `cb` only
        // for the duration of the call or copy it (§2.1.5: "the FMU must copy the struct").
        let comp = unsafe {
            (lib.instantiate)(
                cname.as_ptr(),
                c::CO_SIMULATION,
                guid.as_ptr(),
                res.as_ptr(),
                &cb,
                c::FALSE,
                c::FALSE,
            )
        };
        if comp.is_null() {
            let t = tail(&log);
            if t.to_lowercase().contains("guid") {
                return Err(FmuError::GuidMismatch {
                    expected: md.guid.clone(),
                    log: t,
                });
            }
            return Err(FmuError::Instantiate {
                call: "fmi2Instantiate",
                log: t,
            });
        }
        Ok(Instance {
            lib,
            comp,
            log,
            _name: cname,
        })
    }

    /// The FMU's last log messages (at most 20).
    pub fn log_lines(&self) -> Vec<String> {
        self.log.lines()
    }

    instance_calls! { comp;
        reset, "fmi2Reset";
        enter_initialization_mode, "fmi2EnterInitializationMode";
        exit_initialization_mode, "fmi2ExitInitializationMode";
        terminate, "fmi2Terminate";
    }

    /// fmi2SetupExperiment with the experiment's tolerance, start and stop time.
    pub fn setup_experiment(&mut self, experiment: Experiment) -> Result<(), FmuError> {
        let (tolerance, start, stop) = experiment;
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
        check("fmi2SetupExperiment", raw, &self.log)
    }

    scalar_access! { fmi2 comp;
        set_real, get_real: f64, "fmi2SetReal", "fmi2GetReal";
        set_integer, get_integer: i32, "fmi2SetInteger", "fmi2GetInteger";
        @strings "fmi2SetString", "fmi2GetString";
    }

    pub fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> Result<(), FmuError> {
        assert_eq!(vrs.len(), values.len());
        let ints: Vec<c::Boolean> = values
            .iter()
            .map(|&b| if b { c::TRUE } else { c::FALSE })
            .collect();
        // SAFETY: arrays of equal length.
        let raw =
            unsafe { (self.lib.set_boolean)(self.comp, vrs.as_ptr(), vrs.len(), ints.as_ptr()) };
        check("fmi2SetBoolean", raw, &self.log)
    }

    pub fn get_boolean(&mut self, vrs: &[u32], out: &mut [bool]) -> Result<(), FmuError> {
        assert_eq!(vrs.len(), out.len());
        let mut ints = vec![c::FALSE; vrs.len()];
        // SAFETY: arrays of equal length.
        let raw = unsafe {
            (self.lib.get_boolean)(self.comp, vrs.as_ptr(), vrs.len(), ints.as_mut_ptr())
        };
        check("fmi2GetBoolean", raw, &self.log)?;
        for (o, i) in out.iter_mut().zip(ints) {
            *o = i != c::FALSE;
        }
        Ok(())
    }

    /// One communication step (`noSetFMUStatePriorToCurrentPoint` true).
    pub fn do_step(&mut self, tc: f64, h: f64) -> Result<(), FmuError> {
        // SAFETY: live instance.
        let raw = unsafe { (self.lib.do_step)(self.comp, tc, h, c::TRUE) };
        check("fmi2DoStep", raw, &self.log)
    }

    /// Whether the FMU has ended the simulation itself (fmi2GetBooleanStatus of
    /// fmi2Terminated after a Discarded step, FMI 2.0 §4.2.3); false when it cannot say.
    pub fn terminated(&mut self) -> bool {
        let mut v: c::Boolean = c::FALSE;
        // SAFETY: live instance, valid out pointer.
        let s = unsafe { (self.lib.get_boolean_status)(self.comp, c::TERMINATED, &mut v) };
        s == c::OK && v != c::FALSE
    }

    /// fmi2GetRealStatus of fmi2LastSuccessfulTime, when the FMU gives it.
    pub fn last_successful_time(&mut self) -> Option<f64> {
        let mut t = 0.0;
        // SAFETY: live instance, valid out pointer.
        let s = unsafe { (self.lib.get_real_status)(self.comp, c::LAST_SUCCESSFUL_TIME, &mut t) };
        (s == c::OK).then_some(t)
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

//! FMI 3.0 Co-Simulation: the shared library with its functions resolved once, and one RAII
//! instance over it. FMI 3.0's logger is an ordinary C function, so no shim is needed; the
//! instance's log buffer is the instance environment.

use crate::library::{
    check, cstring, instance_calls, library, log_sink_env, scalar_access, tail, Experiment,
    LogBuffer,
};
use crate::{FmuError, ModelDescription};
use fmi_sys::fmi3 as c;
use std::ffi::{c_char, CString};
use std::path::Path;
use std::sync::Arc;

library! {
    /// A loaded FMI 3.0 library with its function table.
    instantiate_co_simulation: c::InstantiateCoSimulationFn = "fmi3InstantiateCoSimulation",
    free_instance: c::FreeInstanceFn = "fmi3FreeInstance",
    enter_initialization_mode: c::EnterInitializationModeFn = "fmi3EnterInitializationMode",
    exit_initialization_mode: c::InstanceFn = "fmi3ExitInitializationMode",
    terminate: c::InstanceFn = "fmi3Terminate",
    reset: c::InstanceFn = "fmi3Reset",
    get_float64: c::GetFloat64Fn = "fmi3GetFloat64",
    set_float64: c::SetFloat64Fn = "fmi3SetFloat64",
    get_int32: c::GetInt32Fn = "fmi3GetInt32",
    set_int32: c::SetInt32Fn = "fmi3SetInt32",
    get_int64: c::GetInt64Fn = "fmi3GetInt64",
    set_int64: c::SetInt64Fn = "fmi3SetInt64",
    get_boolean: c::GetBooleanFn = "fmi3GetBoolean",
    set_boolean: c::SetBooleanFn = "fmi3SetBoolean",
    get_string: c::GetStringFn = "fmi3GetString",
    set_string: c::SetStringFn = "fmi3SetString",
    do_step: c::DoStepFn = "fmi3DoStep",
    set_debug_logging: c::SetDebugLoggingFn = "fmi3SetDebugLogging",
}

/// What fmi3DoStep reported besides its status.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DoStepResult {
    pub event_handling_needed: bool,
    pub terminate_simulation: bool,
    pub early_return: bool,
    pub last_successful_time: f64,
}

/// One FMI 3.0 Co-Simulation instance.
pub struct Instance {
    lib: Arc<Library>,
    inst: c::Instance,
    log: Box<LogBuffer>,
    last: Option<DoStepResult>,
    _name: CString,
}

// SAFETY: FMI 3.0 lets different instances run on different threads; one instance is used
// by one thread at a time (it is moved, never shared).
unsafe impl Send for Instance {}

impl Drop for Instance {
    fn drop(&mut self) {
        // SAFETY: inst came from fmi3InstantiateCoSimulation and is freed exactly once.
        unsafe { (self.lib.free_instance)(self.inst) };
    }
}

/// fmi3LogMessageCallback: hands the message to the instance's log buffer.
unsafe extern "C" fn log_message(
    env: c::InstanceEnvironment,
    status: c::Status,
    category: c::String,
    message: c::String,
) {
    // SAFETY: env is the LogBuffer registered at instantiation; strings are NULL or
    // NUL-terminated.
    unsafe { crate::library::fmi_import_log_sink(env, std::ptr::null(), status, category, message) }
}

impl Instance {
    /// Instantiates a Co-Simulation instance (no event mode, no early return);
    /// `resource_path` is the native path of the unpacked resources folder with a trailing
    /// separator.
    pub fn new(
        lib: Arc<Library>,
        md: &ModelDescription,
        name: &str,
        resource_path: &str,
        echo_log: bool,
    ) -> Result<Instance, FmuError> {
        let log = Box::new(LogBuffer::new(echo_log));
        let cname = CString::new(name).map_err(|_| FmuError::Instantiate {
            call: "fmi3InstantiateCoSimulation",
            log: ": instance name contains NUL".into(),
        })?;
        let token = CString::new(md.guid.clone())
            .map_err(|_| FmuError::InvalidDescription("instantiationToken contains NUL".into()))?;
        let res = cstring(resource_path);
        // SAFETY: all pointers are live for the call; the environment (the log buffer)
        // outlives the instance.
        let inst = unsafe {
            (lib.instantiate_co_simulation)(
                cname.as_ptr(),
                token.as_ptr(),
                res.as_ptr(),
                false,
                false,
                false,
                false,
                std::ptr::null(),
                0,
                log_sink_env(&log),
                Some(log_message),
                None,
            )
        };
        if inst.is_null() {
            let t = tail(&log);
            let lower = t.to_lowercase();
            if lower.contains("token") || lower.contains("guid") {
                return Err(FmuError::GuidMismatch {
                    expected: md.guid.clone(),
                    log: t,
                });
            }
            return Err(FmuError::Instantiate {
                call: "fmi3InstantiateCoSimulation",
                log: t,
            });
        }
        Ok(Instance {
            lib,
            inst,
            log,
            last: None,
            _name: cname,
        })
    }

    /// The FMU's last log messages (at most 20).
    pub fn log_lines(&self) -> Vec<String> {
        self.log.lines()
    }

    pub fn reset(&mut self) -> Result<(), FmuError> {
        self.last = None;
        // SAFETY: live instance.
        check(
            "fmi3Reset",
            unsafe { (self.lib.reset)(self.inst) },
            &self.log,
        )
    }

    /// fmi3EnterInitializationMode with the experiment's tolerance, start and stop time.
    pub fn enter_initialization_mode(&mut self, experiment: Experiment) -> Result<(), FmuError> {
        let (tolerance, start, stop) = experiment;
        // SAFETY: live instance.
        let raw = unsafe {
            (self.lib.enter_initialization_mode)(
                self.inst,
                tolerance.is_some(),
                tolerance.unwrap_or(0.0),
                start,
                stop.is_some(),
                stop.unwrap_or(0.0),
            )
        };
        check("fmi3EnterInitializationMode", raw, &self.log)
    }

    instance_calls! { inst;
        /// fmi3ExitInitializationMode; without event mode the instance is then in Step Mode.
        exit_initialization_mode, "fmi3ExitInitializationMode";
        terminate, "fmi3Terminate";
    }

    scalar_access! { fmi3 inst;
        set_float64, get_float64: f64, "fmi3SetFloat64", "fmi3GetFloat64";
        set_int32, get_int32: i32, "fmi3SetInt32", "fmi3GetInt32";
        set_int64, get_int64: i64, "fmi3SetInt64", "fmi3GetInt64";
        @strings "fmi3SetString", "fmi3GetString";
    }

    pub fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> Result<(), FmuError> {
        assert_eq!(vrs.len(), values.len());
        // SAFETY: arrays of equal length; Rust's bool is C's bool.
        let raw = unsafe {
            (self.lib.set_boolean)(
                self.inst,
                vrs.as_ptr(),
                vrs.len(),
                values.as_ptr(),
                values.len(),
            )
        };
        check("fmi3SetBoolean", raw, &self.log)
    }

    pub fn get_boolean(&mut self, vrs: &[u32], out: &mut [bool]) -> Result<(), FmuError> {
        assert_eq!(vrs.len(), out.len());
        // The FMU writes C bools; read them as bytes so that a value other than 0 or 1 can
        // never become an invalid Rust bool.
        let mut bytes = vec![0u8; vrs.len()];
        // SAFETY: arrays of equal length; u8 has bool's size and alignment.
        let raw = unsafe {
            (self.lib.get_boolean)(
                self.inst,
                vrs.as_ptr(),
                vrs.len(),
                bytes.as_mut_ptr() as *mut bool,
                bytes.len(),
            )
        };
        check("fmi3GetBoolean", raw, &self.log)?;
        for (o, b) in out.iter_mut().zip(bytes) {
            *o = b != 0;
        }
        Ok(())
    }

    /// One communication step (`noSetFMUStatePriorToCurrentPoint` true).
    pub fn do_step(&mut self, tc: f64, h: f64) -> Result<DoStepResult, FmuError> {
        // The flags are read as bytes: a value other than 0 or 1 from C must never become an
        // invalid Rust bool.
        let (mut event, mut terminate, mut early, mut last) = (0u8, 0u8, 0u8, tc);
        // SAFETY: live instance, valid out pointers; u8 has bool's size and alignment.
        let raw = unsafe {
            (self.lib.do_step)(
                self.inst,
                tc,
                h,
                true,
                &mut event as *mut u8 as *mut bool,
                &mut terminate as *mut u8 as *mut bool,
                &mut early as *mut u8 as *mut bool,
                &mut last,
            )
        };
        let r = DoStepResult {
            event_handling_needed: event != 0,
            terminate_simulation: terminate != 0,
            early_return: early != 0,
            last_successful_time: last,
        };
        self.last = Some(r);
        check("fmi3DoStep", raw, &self.log)?;
        Ok(r)
    }

    /// What the last fmi3DoStep reported.
    pub fn last_step(&self) -> Option<DoStepResult> {
        self.last
    }
}

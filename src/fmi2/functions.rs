//! The calls only FMI 2.0 has, generic over the model: instantiation with its callback
//! struct, the experiment set-up, the status queries, the event-info struct. The calls it
//! refuses (derivatives, asynchronous steps) and the rest of its 44 functions are the core's (`fmi::calls`); `export_fmi2!` names them all.

use super::types::*;
use crate::fmi::ffi::{cstr, guard, resource_path_from_uri};
use crate::fmi::instance::{EventInfo, Instance, LogSink};
use crate::fmi::model::FmuModel;
use crate::fmi::state::Func;
use std::ffi::{c_char, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::ptr;

pub fn get_types_platform() -> *const c_char {
    c"default".as_ptr()
}

pub fn get_version() -> *const c_char {
    c"2.0".as_ptr()
}

/// # Safety
/// Pointer arguments follow the FMI 2.0 standard: NUL-terminated strings or NULL, and a
/// callback struct valid for the duration of the call.
#[allow(clippy::too_many_arguments)]
pub unsafe fn instantiate<S: FmuModel>(
    instance_name: Fmi2String,
    fmu_type: i32,
    fmu_guid: Fmi2String,
    fmu_resource_location: Fmi2String,
    functions: *const CallbackFunctions,
    _visible: Fmi2Boolean,
    logging_on: Fmi2Boolean,
    fname: &'static str,
) -> Fmi2Component {
    let r = catch_unwind(AssertUnwindSafe(|| {
        if functions.is_null() {
            return ptr::null_mut();
        }
        // SAFETY: non-NULL and valid during the call; copied by value.
        let cb = unsafe { *functions };
        let Some(logger) = cb.logger else {
            return ptr::null_mut();
        };
        let env = cb.component_environment;
        // SAFETY: NULL or NUL-terminated.
        let name = unsafe { cstr(instance_name) };
        let fail = |name: &str, msg: &str| {
            let n = CString::new(name).unwrap_or_default();
            let m = CString::new(format!("{fname}: {msg}").replace('#', "##")).unwrap_or_default();
            // SAFETY: the importer's logger with live NUL-terminated strings.
            unsafe {
                logger(
                    env,
                    n.as_ptr(),
                    Status::Error as i32,
                    c"logStatusError".as_ptr(),
                    c"%s".as_ptr(),
                    m.as_ptr(),
                )
            };
            ptr::null_mut()
        };
        let name = match name {
            Some(n) if !n.trim().is_empty() => n,
            _ => return fail("", "instanceName must be a non-empty string"),
        };
        if fmu_type != FMI2_CO_SIMULATION && fmu_type != FMI2_MODEL_EXCHANGE {
            return fail(&name, &format!("fmuType {fmu_type} is not supported; this FMU offers Model Exchange (0) and Co-Simulation (1)"));
        }
        // SAFETY: NULL or NUL-terminated.
        match unsafe { cstr(fmu_guid) } {
            Some(g) if g == S::GUID => {}
            Some(g) => return fail(&name, &format!("wrong GUID {g} (expected {})", S::GUID)),
            None => return fail(&name, "fmuGUID is NULL"),
        }
        let cname = CString::new(name).unwrap_or_default();
        let mut inst: Instance<S> =
            Instance::new(cname, LogSink::C { logger, env }, logging_on != 0);
        inst.call = fname;
        if fmu_type == FMI2_MODEL_EXCHANGE {
            inst.set_model_exchange();
        }
        // SAFETY: NULL or NUL-terminated.
        if let Some(uri) = unsafe { cstr(fmu_resource_location) } {
            inst.resource_path = resource_path_from_uri(&uri);
            inst.model.set_resource_location(inst.resource_path.clone());
            if inst.resource_path.is_none() {
                inst.log(
                    Status::Ok,
                    &format!("resource location {uri} is not a local file URI; it is not needed"),
                );
            }
        }
        Box::into_raw(Box::new(inst)) as Fmi2Component
    }));
    r.unwrap_or(ptr::null_mut())
}

/// # Safety
/// `c` is a live instance.
pub unsafe fn setup_experiment<S: FmuModel>(
    c: Fmi2Component,
    _tolerance_defined: Fmi2Boolean,
    _tolerance: Fmi2Real,
    start_time: Fmi2Real,
    stop_time_defined: Fmi2Boolean,
    stop_time: Fmi2Real,
    fname: &'static str,
) -> Fmi2Status {
    unsafe {
        guard::<S>(c, Func::SetupExperiment, fname, |inst| {
            inst.setup_experiment(start_time, (stop_time_defined != 0).then_some(stop_time))
        })
    }
}

/// # Safety
/// `c` is a live instance.
pub unsafe fn do_step<S: FmuModel>(
    c: Fmi2Component,
    tc: Fmi2Real,
    h: Fmi2Real,
    _no_set_prior: Fmi2Boolean,
    fname: &'static str,
) -> Fmi2Status {
    unsafe { guard::<S>(c, Func::DoStep, fname, |inst| inst.do_step(tc, h)) }
}

/// Status queries: `answer` writes the value, or returns None when the kind cannot be
/// answered by this getter (fmi2Discard, as the standard says).
unsafe fn status_query<S: FmuModel>(
    c: Fmi2Component,
    fname: &'static str,
    answer: impl FnOnce(&Instance<S>) -> Option<()>,
) -> Fmi2Status {
    unsafe {
        guard::<S>(c, Func::GetStatus, fname, |inst| match answer(inst) {
            Some(()) => Status::Ok,
            None => {
                inst.log(
                    Status::Discard,
                    &format!("{fname}: this status kind is not available"),
                );
                Status::Discard
            }
        })
    }
}

/// # Safety
/// `value` is writable.
pub unsafe fn get_status<S: FmuModel>(
    c: Fmi2Component,
    _kind: i32,
    _value: *mut impl Sized,
    fname: &'static str,
) -> Fmi2Status {
    unsafe { status_query::<S>(c, fname, |_| None) }
}

/// A status this FMU answers, by the type of its value: fmi2GetRealStatus's
/// fmi2LastSuccessfulTime and fmi2GetBooleanStatus's fmi2Terminated.
pub trait StatusValue: Sized {
    /// The status kind the value answers.
    const KIND: i32;
    /// The value, read from the instance.
    fn of<S: FmuModel>(inst: &Instance<S>) -> Self;
}

impl StatusValue for Fmi2Real {
    const KIND: i32 = FMI2_LAST_SUCCESSFUL_TIME;
    fn of<S: FmuModel>(inst: &Instance<S>) -> Fmi2Real {
        inst.last_successful_time
    }
}

impl StatusValue for Fmi2Boolean {
    const KIND: i32 = FMI2_TERMINATED;
    fn of<S: FmuModel>(inst: &Instance<S>) -> Fmi2Boolean {
        if inst.terminated {
            FMI2_TRUE
        } else {
            FMI2_FALSE
        }
    }
}

/// The status kind a value of this type answers.
fn kind_of<T: StatusValue>(_: *mut T) -> i32 {
    T::KIND
}

/// fmi2GetRealStatus and fmi2GetBooleanStatus: the one kind each answers, fmi2Discard for
/// the others.
///
/// # Safety
/// `value` is writable.
pub unsafe fn get_value_status<S: FmuModel>(
    c: Fmi2Component,
    kind: i32,
    value: *mut impl StatusValue,
    fname: &'static str,
) -> Fmi2Status {
    unsafe {
        status_query::<S>(c, fname, |inst| {
            if value.is_null() || kind != kind_of(value) {
                return None;
            }
            *value = StatusValue::of(inst);
            Some(())
        })
    }
}

/// # Safety
/// `info` points to a writable fmi2EventInfo.
pub unsafe fn new_discrete_states<S: FmuModel>(
    c: Fmi2Component,
    info: *mut EventInfoC,
    fname: &'static str,
) -> Fmi2Status {
    unsafe {
        guard::<S>(c, Func::NewDiscreteStates, fname, |inst| {
            if info.is_null() {
                return inst.error(&format!("{fname}: eventInfo is NULL"));
            }
            let mut e = EventInfo::default();
            let status = inst.new_discrete_states(&mut e);
            if status == Status::Ok {
                // SAFETY: non-NULL and writable by the contract.
                let out = &mut *info;
                out.new_discrete_states_needed = i32::from(e.new_discrete_states_needed);
                out.terminate_simulation = i32::from(e.terminate_simulation);
                out.nominals_of_continuous_states_changed = i32::from(e.nominals_changed);
                out.values_of_continuous_states_changed = i32::from(e.values_changed);
                out.next_event_time_defined = i32::from(e.next_event_time.is_some());
                out.next_event_time = e.next_event_time.unwrap_or(0.0);
            }
            status
        })
    }
}

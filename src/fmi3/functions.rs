//! The calls only FMI 3.0 has, or makes differently, generic over the model: value
//! references are positions in the model's variable table (unique across types, as FMI 3.0
//! requires), followed by the event indicators; arrays are of scalars; instantiation takes
//! the non-variadic logger; `fmi3EnterInitializationMode` carries the experiment and
//! `fmi3DoStep` has out-arguments. Every call goes through the core's `guard`, so the state
//! table is checked in one place and no panic crosses the boundary; the calls the two
//! standards share are the core's (`fmi::calls`), named by `export_fmi3!`.

#![allow(clippy::too_many_arguments)]

use crate::fmi::calls;
use crate::fmi::ffi::{cstr, guard, refuse, slice};
use crate::fmi::instance::{EventInfo, Instance, LogSink};
use crate::fmi::model::FmuModel;
use crate::fmi::state::Func;
use crate::fmi::status::Status;
use crate::fmi::vars::BaseType;
use fmi_sys::fmi3::{
    Boolean, Float64, Instance as Inst3, InstanceEnvironment, LogMessageCallback, String as Str3,
    ValueReference,
};
use std::ffi::{c_char, c_void, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::ptr;

/// fmi3Status as returned (the numbers of fmi3OK ... fmi3Fatal are those of FMI 2.0).
type St = i32;

/// The model's value references of FMI 3.0 ones of variables of type `base`; `Err` names the
/// first that is not one.
fn translate<S: FmuModel>(
    vrs: &[u32],
    base: BaseType,
    type_name: &str,
) -> Result<Vec<u32>, String> {
    vrs.iter()
        .map(|&v| match S::VARIABLES.get(v as usize) {
            Some(info) if info.base == base => Ok(info.vr),
            Some(info) => Err(format!(
                "value reference {v} is \"{}\", not a {type_name} variable",
                info.name
            )),
            None => Err(format!(
                "value reference {v} is not a {type_name} variable of this FMU"
            )),
        })
        .collect()
}

fn first_indicator<S: FmuModel>() -> u32 {
    S::VARIABLES.len() as u32
}

fn is_indicator<S: FmuModel>(vr: u32) -> bool {
    vr >= first_indicator::<S>() && ((vr - first_indicator::<S>()) as usize) < S::N_EVENT_INDICATORS
}

/// All arrays are of scalars: nValues must equal nValueReferences.
fn scalar_counts(nvr: usize, nvalues: usize) -> Result<(), String> {
    if nvr == nvalues {
        Ok(())
    } else {
        Err(format!(
            "nValues = {nvalues} differs from nValueReferences = {nvr} (all variables are scalars)"
        ))
    }
}

/// The common front of the typed getters and setters: checks the arrays, translates the
/// value references of variables of `base` and runs `call` with the model's.
unsafe fn typed<S: FmuModel>(
    c: Inst3,
    func: Func,
    fname: &'static str,
    (vr, nvr, nvalues): (*const ValueReference, usize, usize),
    (base, type_name): (BaseType, &str),
    call: impl FnOnce(&[u32]) -> St,
) -> St {
    unsafe {
        let Some(vrs) = slice(vr, nvr) else {
            return refuse::<S>(c, func, fname, "valueReferences is NULL");
        };
        if let Err(m) = scalar_counts(nvr, nvalues) {
            return refuse::<S>(c, func, fname, &m);
        }
        match translate::<S>(vrs, base, type_name) {
            Ok(v2) => call(&v2),
            Err(m) => refuse::<S>(c, func, fname, &m),
        }
    }
}

pub fn get_version() -> *const c_char {
    c"3.0".as_ptr()
}

/// Creates an instance for either interface; NULL (with a logged reason) on bad arguments.
unsafe fn instantiate<S: FmuModel>(
    (name, token, resource_path): (Str3, Str3, Str3),
    logging_on: Boolean,
    env: InstanceEnvironment,
    logger: Option<LogMessageCallback>,
    model_exchange: bool,
    fname: &'static str,
) -> Inst3 {
    let r = catch_unwind(AssertUnwindSafe(|| {
        let Some(logger) = logger else {
            return ptr::null_mut();
        };
        let fail = |msg: &str| {
            let m = CString::new(format!("{fname}: {msg}")).unwrap_or_default();
            // SAFETY: the importer's callback with live NUL-terminated strings.
            unsafe {
                logger(
                    env,
                    Status::Error as i32,
                    c"logStatusError".as_ptr(),
                    m.as_ptr(),
                )
            };
            ptr::null_mut()
        };
        // SAFETY: NULL or NUL-terminated.
        let name = match unsafe { cstr(name) } {
            Some(n) if !n.trim().is_empty() => n,
            _ => return fail("instanceName must be a non-empty string"),
        };
        // SAFETY: NULL or NUL-terminated.
        match unsafe { cstr(token) } {
            Some(t) if t == S::GUID => {}
            Some(t) => {
                return fail(&format!(
                    "wrong instantiationToken {t} (expected {})",
                    S::GUID
                ))
            }
            None => return fail("instantiationToken is NULL"),
        }
        let sink = LogSink::Plain { logger, env };
        let cname = CString::new(name).unwrap_or_default();
        let mut inst: Instance<S> = Instance::new(cname, sink, logging_on);
        inst.fmi3 = true;
        inst.call = fname;
        if model_exchange {
            inst.set_model_exchange();
        }
        // FMI 3.0 passes the resources folder as a native path.
        // SAFETY: NULL or NUL-terminated.
        if let Some(p) = unsafe { cstr(resource_path) } {
            if !p.is_empty() {
                inst.resource_path = Some(std::path::PathBuf::from(p));
                inst.model.set_resource_location(inst.resource_path.clone());
            }
        }
        Box::into_raw(Box::new(inst)) as Inst3
    }));
    r.unwrap_or(ptr::null_mut())
}

/// # Safety
/// Pointer arguments follow the FMI 3.0 standard.
pub unsafe fn instantiate_model_exchange<S: FmuModel>(
    name: Str3,
    token: Str3,
    resource_path: Str3,
    _visible: Boolean,
    logging_on: Boolean,
    env: InstanceEnvironment,
    logger: Option<LogMessageCallback>,
    fname: &'static str,
) -> Inst3 {
    let names = (name, token, resource_path);
    unsafe { instantiate::<S>(names, logging_on, env, logger, true, fname) }
}

/// # Safety
/// Pointer arguments follow the FMI 3.0 standard.
pub unsafe fn instantiate_co_simulation<S: FmuModel>(
    name: Str3,
    token: Str3,
    resource_path: Str3,
    _visible: Boolean,
    logging_on: Boolean,
    _event_mode_used: Boolean,
    _early_return_allowed: Boolean,
    _required_intermediate: *const ValueReference,
    _n_required_intermediate: usize,
    env: InstanceEnvironment,
    logger: Option<LogMessageCallback>,
    _intermediate_update: *const c_void,
    fname: &'static str,
) -> Inst3 {
    // The FMU has no event mode and never returns early: eventModeUsed and
    // earlyReturnAllowed change nothing, and there are no intermediate variables.
    let names = (name, token, resource_path);
    unsafe { instantiate::<S>(names, logging_on, env, logger, false, fname) }
}

/// # Safety
/// Pointer arguments follow the FMI 3.0 standard.
pub unsafe fn instantiate_scheduled_execution<S: FmuModel>(
    _name: Str3,
    _token: Str3,
    _resource_path: Str3,
    _visible: Boolean,
    _logging_on: Boolean,
    env: InstanceEnvironment,
    logger: Option<LogMessageCallback>,
    _clock_update: *const c_void,
    _lock: *const c_void,
    _unlock: *const c_void,
    fname: &'static str,
) -> Inst3 {
    if let Some(logger) = logger {
        let m = format!("{fname}: this FMU offers Model Exchange and Co-Simulation only");
        let m = CString::new(m).unwrap_or_default();
        // SAFETY: the importer's callback with live NUL-terminated strings.
        let _ = catch_unwind(|| unsafe {
            logger(
                env,
                Status::Error as i32,
                c"logStatusError".as_ptr(),
                m.as_ptr(),
            )
        });
    }
    ptr::null_mut()
}

/// # Safety
/// `c` is a live instance.
pub unsafe fn enter_initialization_mode<S: FmuModel>(
    c: Inst3,
    _tolerance_defined: Boolean,
    _tolerance: Float64,
    start_time: Float64,
    stop_time_defined: Boolean,
    stop_time: Float64,
    fname: &'static str,
) -> St {
    unsafe {
        guard::<S>(c, Func::EnterInitializationMode, fname, |inst| {
            let s = inst.setup_experiment(start_time, stop_time_defined.then_some(stop_time));
            if s != Status::Ok {
                return s;
            }
            inst.enter_initialization_mode()
        })
    }
}

/// Float64 values, with the event indicators among the variables.
///
/// # Safety
/// `vr` holds `nvr` elements and `values` `nvalues`.
pub unsafe fn get_float64<S: FmuModel>(
    c: Inst3,
    vr: *const ValueReference,
    nvr: usize,
    values: *mut Float64,
    nvalues: usize,
    fname: &'static str,
) -> St {
    unsafe {
        let Some(vrs) = slice(vr, nvr) else {
            return refuse::<S>(c, Func::Get, fname, "valueReferences is NULL");
        };
        if let Err(m) = scalar_counts(nvr, nvalues) {
            return refuse::<S>(c, Func::Get, fname, &m);
        }
        if nvr > 0 && values.is_null() {
            return refuse::<S>(c, Func::Get, fname, "values is NULL");
        }
        if !vrs.iter().any(|&v| is_indicator::<S>(v)) {
            return match translate::<S>(vrs, BaseType::Real, "Float64") {
                Ok(v2) => calls::get_real::<S>(c, v2.as_ptr(), v2.len(), values, fname),
                Err(m) => refuse::<S>(c, Func::Get, fname, &m),
            };
        }
        // Event indicators among them: one value at a time.
        let mut worst = Status::Ok as i32;
        for (k, &v) in vrs.iter().enumerate() {
            let s = if is_indicator::<S>(v) {
                let i = (v - first_indicator::<S>()) as usize;
                guard::<S>(c, Func::Get, fname, |inst| {
                    let mut z = vec![0.0; S::N_EVENT_INDICATORS];
                    let s = inst.get_event_indicators(&mut z);
                    *values.add(k) = z[i];
                    s
                })
            } else {
                match translate::<S>(&[v], BaseType::Real, "Float64") {
                    Ok(v2) => calls::get_real::<S>(c, v2.as_ptr(), 1, values.add(k), fname),
                    Err(m) => refuse::<S>(c, Func::Get, fname, &m),
                }
            };
            worst = worst.max(s);
            if s >= Status::Error as i32 {
                return s;
            }
        }
        worst
    }
}

/// The typed getters and setters of the types the model has: each translates the value
/// references and calls the core's function of the same base type.
macro_rules! typed_calls {
    ($($name:ident($ptr:ty) => $func:ident, $base:ident, $type_name:literal, $core:ident;)*) => {
        $(
            /// # Safety
            /// `vr` holds `nvr` elements and `values` `nvalues`.
            pub unsafe fn $name<S: FmuModel>(
                c: Inst3,
                vr: *const ValueReference,
                nvr: usize,
                values: $ptr,
                nvalues: usize,
                fname: &'static str,
            ) -> St {
                let kind = (BaseType::$base, $type_name);
                unsafe {
                    typed::<S>(c, Func::$func, fname, (vr, nvr, nvalues), kind, |v2| {
                        calls::$core::<S>(c, v2.as_ptr(), v2.len(), values, fname)
                    })
                }
            }
        )*
    };
}

typed_calls! {
    set_float64(*const Float64) => Set, Real, "Float64", set_real;
    get_int32(*mut i32) => Get, Integer, "Int32", get_integer;
    set_int32(*const i32) => Set, Integer, "Int32", set_integer;
    get_boolean(*mut Boolean) => Get, Boolean, "Boolean", get_boolean;
    set_boolean(*const Boolean) => Set, Boolean, "Boolean", set_boolean;
    get_string(*mut Str3) => Get, String, "String", get_string;
    set_string(*const Str3) => Set, String, "String", set_string;
}

/// Getters and setters of the types this FMU has no variables of (the type is the C
/// function's name after `fmi3Get`/`fmi3Set`): an empty request is fine, anything else
/// names the problem.
unsafe fn no_such_type<S: FmuModel>(c: Inst3, func: Func, fname: &'static str, nvr: usize) -> St {
    let type_name = fname.get(7..).unwrap_or(fname);
    if nvr == 0 {
        unsafe { guard::<S>(c, func, fname, |_| Status::Ok) }
    } else {
        let msg = format!("this FMU has no {type_name} variables");
        unsafe { refuse::<S>(c, func, fname, &msg) }
    }
}

/// The getters and setters of the types without variables, from their arguments after the
/// value references.
macro_rules! no_values {
    ($($name:ident($($arg:ident: $t:ty),*) => $func:ident;)*) => {
        $(
            /// # Safety
            /// The arrays hold their counts of elements.
            pub unsafe fn $name<S: FmuModel>(
                c: Inst3,
                _vr: *const ValueReference,
                nvr: usize,
                $($arg: $t,)*
                fname: &'static str,
            ) -> St {
                $(let _ = $arg;)*
                unsafe { no_such_type::<S>(c, Func::$func, fname, nvr) }
            }
        )*
    };
}

no_values! {
    get_no_values(values: *mut impl Sized, nvalues: usize) => Get;
    set_no_values(values: *const impl Sized, nvalues: usize) => Set;
    get_no_binaries(sizes: *mut usize, values: *mut impl Sized, nvalues: usize) => Get;
    set_no_binaries(sizes: *const usize, values: *const impl Sized, nvalues: usize) => Set;
    get_no_clocks(values: *mut Boolean) => Get;
    set_no_clocks(values: *const Boolean) => Set;
}

/// # Safety
/// `c` is a live instance.
pub unsafe fn evaluate_discrete_states<S: FmuModel>(c: Inst3, fname: &'static str) -> St {
    // The model has no discrete states to evaluate apart from those of fmi3UpdateDiscreteStates.
    unsafe { guard::<S>(c, Func::NewDiscreteStates, fname, |_| Status::Ok) }
}

/// # Safety
/// The six out-arguments are writable.
pub unsafe fn update_discrete_states<S: FmuModel>(
    c: Inst3,
    need_update: *mut Boolean,
    terminate: *mut Boolean,
    nominals_changed: *mut Boolean,
    values_changed: *mut Boolean,
    next_defined: *mut Boolean,
    next_time: *mut Float64,
    fname: &'static str,
) -> St {
    unsafe {
        guard::<S>(c, Func::NewDiscreteStates, fname, |inst| {
            let outs = [
                need_update,
                terminate,
                nominals_changed,
                values_changed,
                next_defined,
            ];
            if outs.iter().any(|p| p.is_null()) || next_time.is_null() {
                return inst.error(&format!("{fname}: an out-argument is NULL"));
            }
            let mut e = EventInfo::default();
            let s = inst.new_discrete_states(&mut e);
            if s == Status::Ok {
                *need_update = e.new_discrete_states_needed;
                *terminate = e.terminate_simulation;
                *nominals_changed = e.nominals_changed;
                *values_changed = e.values_changed;
                *next_defined = e.next_event_time.is_some();
                *next_time = e.next_event_time.unwrap_or(0.0);
            }
            s
        })
    }
}

unsafe fn number_of<S: FmuModel>(c: Inst3, fname: &'static str, n: *mut usize, value: usize) -> St {
    unsafe {
        guard::<S>(c, Func::GetNumberOf, fname, |inst| {
            if n.is_null() {
                return inst.error(&format!("{fname}: the out-argument is NULL"));
            }
            *n = value;
            Status::Ok
        })
    }
}

/// # Safety
/// `n` is writable.
pub unsafe fn get_number_of_event_indicators<S: FmuModel>(
    c: Inst3,
    n: *mut usize,
    fname: &'static str,
) -> St {
    unsafe { number_of::<S>(c, fname, n, S::N_EVENT_INDICATORS) }
}

/// # Safety
/// `n` is writable.
pub unsafe fn get_number_of_continuous_states<S: FmuModel>(
    c: Inst3,
    n: *mut usize,
    fname: &'static str,
) -> St {
    unsafe { number_of::<S>(c, fname, n, S::N_STATES) }
}

/// # Safety
/// The four out-arguments are writable.
pub unsafe fn do_step<S: FmuModel>(
    c: Inst3,
    current: Float64,
    step: Float64,
    _no_set_prior: Boolean,
    event_handling_needed: *mut Boolean,
    terminate: *mut Boolean,
    early_return: *mut Boolean,
    last_successful_time: *mut Float64,
    fname: &'static str,
) -> St {
    unsafe {
        guard::<S>(c, Func::DoStep, fname, |inst| {
            if event_handling_needed.is_null()
                || terminate.is_null()
                || early_return.is_null()
                || last_successful_time.is_null()
            {
                return inst.error(&format!("{fname}: an out-argument is NULL"));
            }
            let s = inst.do_step(current, step);
            *event_handling_needed = false;
            *early_return = false;
            // A step the model could not complete ends the run (it stands at the last good
            // time, which lastSuccessfulTime reports).
            *terminate = s == Status::Discard;
            *last_successful_time = inst.last_successful_time;
            s
        })
    }
}

//! The FMI 3.0 C functions, generic over the model: value references are positions in the
//! model's variable table (unique across types, as FMI 3.0 requires), followed by the event
//! indicators; every call goes through the FMI 2.0 layer's `guard`, so the state table is
//! checked in one place and no panic crosses the boundary. Clocks, intervals, configuration
//! mode, event mode in Co-Simulation, directional and adjoint derivatives are not offered:
//! those calls return fmi3Error with a message.

#![allow(non_snake_case)]
// The signatures are the standard's.
#![allow(clippy::too_many_arguments)]

use crate::fmi2::exports as f2;
use crate::fmi2::exports::{cstr, guard, slice};
use crate::fmi2::instance::{EventInfo, Instance, LogSink};
use crate::fmi2::slave::Slave;
use crate::fmi2::state::Func;
use crate::fmi2::types::Status;
use crate::fmi2::vars::BaseType;
use fmi_sys::fmi3::{
    Binary, Boolean, Float64, FmuState, Instance as Inst3, InstanceEnvironment, Int32,
    LogMessageCallback, String as Str3, ValueReference,
};
use std::ffi::{c_char, c_void, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::ptr;

/// The FMI 3.0 C types (for `export_fmi3!`).
pub use fmi_sys::fmi3 as ffi;

/// fmi3Status as returned (the numbers of fmi3OK ... fmi3Fatal are those of FMI 2.0).
type St = i32;

/// Logs `msg` as an error of the call (state Error), after the state-table check.
unsafe fn refuse<S: Slave>(c: Inst3, func: Func, fname: &str, msg: &str) -> St {
    unsafe {
        guard::<S>(c, func, fname, |inst| {
            inst.error(&format!("{fname}: {msg}"))
        })
    }
}

/// The FMI 2.0 value references of FMI 3.0 ones of variables of type `base`; `Err` names the
/// first that is not one.
fn translate<S: Slave>(vrs: &[u32], base: BaseType, type_name: &str) -> Result<Vec<u32>, String> {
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

fn first_indicator<S: Slave>() -> u32 {
    S::VARIABLES.len() as u32
}

fn is_indicator<S: Slave>(vr: u32) -> bool {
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
/// value references of variables of `base` and runs `call` with the FMI 2.0 ones.
#[allow(clippy::too_many_arguments)]
unsafe fn typed<S: Slave>(
    c: Inst3,
    func: Func,
    fname: &str,
    vr: *const ValueReference,
    nvr: usize,
    nvalues: usize,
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

pub fn fmi3GetVersion() -> *const c_char {
    c"3.0".as_ptr()
}

/// # Safety
/// `categories` holds `n` strings.
pub unsafe fn fmi3SetDebugLogging<S: Slave>(
    c: Inst3,
    logging_on: Boolean,
    n: usize,
    categories: *const Str3,
) -> St {
    unsafe { f2::fmi2SetDebugLogging::<S>(c, i32::from(logging_on), n, categories) }
}

/// Creates an instance for either interface; NULL (with a logged reason) on bad arguments.
unsafe fn instantiate<S: Slave>(
    name: Str3,
    token: Str3,
    resource_path: Str3,
    logging_on: Boolean,
    env: InstanceEnvironment,
    logger: Option<LogMessageCallback>,
    model_exchange: bool,
    fname: &str,
) -> Inst3 {
    let r = catch_unwind(AssertUnwindSafe(|| {
        let Some(logger) = logger else {
            return ptr::null_mut();
        };
        let fail = |msg: &str| {
            let m = CString::new(msg).unwrap_or_default();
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
            _ => return fail(&format!("{fname}: instanceName must be a non-empty string")),
        };
        // SAFETY: NULL or NUL-terminated.
        match unsafe { cstr(token) } {
            Some(t) if t == S::GUID => {}
            Some(t) => {
                return fail(&format!(
                    "{fname}: wrong instantiationToken {t} (expected {})",
                    S::GUID
                ))
            }
            None => return fail(&format!("{fname}: instantiationToken is NULL")),
        }
        let sink = LogSink::Plain { logger, env };
        let cname = CString::new(name).unwrap_or_default();
        let mut inst: Instance<S> = Instance::new(cname, sink, logging_on);
        inst.fmi3 = true;
        if model_exchange {
            inst.set_model_exchange();
        }
        // FMI 3.0 passes the resources folder as a native path.
        // SAFETY: NULL or NUL-terminated.
        if let Some(p) = unsafe { cstr(resource_path) } {
            if !p.is_empty() {
                inst.resource_path = Some(std::path::PathBuf::from(p));
                inst.slave.set_resource_location(inst.resource_path.clone());
            }
        }
        Box::into_raw(Box::new(inst)) as Inst3
    }));
    r.unwrap_or(ptr::null_mut())
}

/// # Safety
/// Pointer arguments follow the FMI 3.0 standard.
#[allow(clippy::too_many_arguments)]
pub unsafe fn fmi3InstantiateModelExchange<S: Slave>(
    name: Str3,
    token: Str3,
    resource_path: Str3,
    _visible: Boolean,
    logging_on: Boolean,
    env: InstanceEnvironment,
    logger: Option<LogMessageCallback>,
) -> Inst3 {
    unsafe {
        instantiate::<S>(
            name,
            token,
            resource_path,
            logging_on,
            env,
            logger,
            true,
            "fmi3InstantiateModelExchange",
        )
    }
}

/// # Safety
/// Pointer arguments follow the FMI 3.0 standard.
#[allow(clippy::too_many_arguments)]
pub unsafe fn fmi3InstantiateCoSimulation<S: Slave>(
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
) -> Inst3 {
    // The FMU has no event mode and never returns early: eventModeUsed and
    // earlyReturnAllowed change nothing, and there are no intermediate variables.
    unsafe {
        instantiate::<S>(
            name,
            token,
            resource_path,
            logging_on,
            env,
            logger,
            false,
            "fmi3InstantiateCoSimulation",
        )
    }
}

/// # Safety
/// Pointer arguments follow the FMI 3.0 standard.
#[allow(clippy::too_many_arguments)]
pub unsafe fn fmi3InstantiateScheduledExecution<S: Slave>(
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
) -> Inst3 {
    if let Some(logger) = logger {
        let m = c"fmi3InstantiateScheduledExecution: this FMU offers Model Exchange and Co-Simulation only";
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
/// `c` is NULL or a live instance; it must not be used afterwards.
pub unsafe fn fmi3FreeInstance<S: Slave>(c: Inst3) {
    unsafe { f2::fmi2FreeInstance::<S>(c) }
}

/// # Safety
/// `c` is a live instance.
pub unsafe fn fmi3EnterInitializationMode<S: Slave>(
    c: Inst3,
    _tolerance_defined: Boolean,
    _tolerance: Float64,
    start_time: Float64,
    stop_time_defined: Boolean,
    stop_time: Float64,
) -> St {
    unsafe {
        guard::<S>(
            c,
            Func::EnterInitializationMode,
            "fmi3EnterInitializationMode",
            |inst| {
                let s = inst.setup_experiment(start_time, stop_time_defined.then_some(stop_time));
                if s != Status::Ok {
                    return s;
                }
                inst.enter_initialization_mode()
            },
        )
    }
}

/// # Safety
/// `c` is a live instance.
pub unsafe fn fmi3ExitInitializationMode<S: Slave>(c: Inst3) -> St {
    unsafe { f2::fmi2ExitInitializationMode::<S>(c) }
}

/// # Safety
/// `c` is a live instance.
pub unsafe fn fmi3EnterEventMode<S: Slave>(c: Inst3) -> St {
    unsafe { f2::fmi2EnterEventMode::<S>(c) }
}

/// # Safety
/// `c` is a live instance.
pub unsafe fn fmi3Terminate<S: Slave>(c: Inst3) -> St {
    unsafe { f2::fmi2Terminate::<S>(c) }
}

/// # Safety
/// `c` is a live instance.
pub unsafe fn fmi3Reset<S: Slave>(c: Inst3) -> St {
    unsafe { f2::fmi2Reset::<S>(c) }
}

/// # Safety
/// `vr` holds `nvr` elements and `values` `nvalues`.
pub unsafe fn fmi3GetFloat64<S: Slave>(
    c: Inst3,
    vr: *const ValueReference,
    nvr: usize,
    values: *mut Float64,
    nvalues: usize,
) -> St {
    let fname = "fmi3GetFloat64";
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
                Ok(v2) => f2::fmi2GetReal::<S>(c, v2.as_ptr(), v2.len(), values),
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
                    Ok(v2) => f2::fmi2GetReal::<S>(c, v2.as_ptr(), 1, values.add(k)),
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

/// # Safety
/// `vr` holds `nvr` elements and `values` `nvalues`.
pub unsafe fn fmi3SetFloat64<S: Slave>(
    c: Inst3,
    vr: *const ValueReference,
    nvr: usize,
    values: *const Float64,
    nvalues: usize,
) -> St {
    unsafe {
        typed::<S>(
            c,
            Func::Set,
            "fmi3SetFloat64",
            vr,
            nvr,
            nvalues,
            (BaseType::Real, "Float64"),
            |v2| f2::fmi2SetReal::<S>(c, v2.as_ptr(), v2.len(), values),
        )
    }
}

/// # Safety
/// `vr` holds `nvr` elements and `values` `nvalues`.
pub unsafe fn fmi3GetInt32<S: Slave>(
    c: Inst3,
    vr: *const ValueReference,
    nvr: usize,
    values: *mut Int32,
    nvalues: usize,
) -> St {
    unsafe {
        typed::<S>(
            c,
            Func::Get,
            "fmi3GetInt32",
            vr,
            nvr,
            nvalues,
            (BaseType::Integer, "Int32"),
            |v2| f2::fmi2GetInteger::<S>(c, v2.as_ptr(), v2.len(), values),
        )
    }
}

/// # Safety
/// `vr` holds `nvr` elements and `values` `nvalues`.
pub unsafe fn fmi3SetInt32<S: Slave>(
    c: Inst3,
    vr: *const ValueReference,
    nvr: usize,
    values: *const Int32,
    nvalues: usize,
) -> St {
    unsafe {
        typed::<S>(
            c,
            Func::Set,
            "fmi3SetInt32",
            vr,
            nvr,
            nvalues,
            (BaseType::Integer, "Int32"),
            |v2| f2::fmi2SetInteger::<S>(c, v2.as_ptr(), v2.len(), values),
        )
    }
}

/// # Safety
/// `vr` holds `nvr` elements and `values` `nvalues`.
pub unsafe fn fmi3GetBoolean<S: Slave>(
    c: Inst3,
    vr: *const ValueReference,
    nvr: usize,
    values: *mut Boolean,
    nvalues: usize,
) -> St {
    unsafe {
        if nvr > 0 && values.is_null() {
            return refuse::<S>(c, Func::Get, "fmi3GetBoolean", "values is NULL");
        }
        typed::<S>(
            c,
            Func::Get,
            "fmi3GetBoolean",
            vr,
            nvr,
            nvalues,
            (BaseType::Boolean, "Boolean"),
            |v2| {
                let mut wide = vec![0i32; v2.len()];
                let s = f2::fmi2GetBoolean::<S>(c, v2.as_ptr(), v2.len(), wide.as_mut_ptr());
                if s <= Status::Warning as i32 {
                    for (k, w) in wide.iter().enumerate() {
                        *values.add(k) = *w != 0;
                    }
                }
                s
            },
        )
    }
}

/// # Safety
/// `vr` holds `nvr` elements and `values` `nvalues`.
pub unsafe fn fmi3SetBoolean<S: Slave>(
    c: Inst3,
    vr: *const ValueReference,
    nvr: usize,
    values: *const Boolean,
    nvalues: usize,
) -> St {
    unsafe {
        typed::<S>(
            c,
            Func::Set,
            "fmi3SetBoolean",
            vr,
            nvr,
            nvalues,
            (BaseType::Boolean, "Boolean"),
            |v2| {
                let wide: Vec<i32> = match slice(values, v2.len()) {
                    Some(vals) => vals.iter().map(|b| i32::from(*b)).collect(),
                    None => return refuse::<S>(c, Func::Set, "fmi3SetBoolean", "values is NULL"),
                };
                f2::fmi2SetBoolean::<S>(c, v2.as_ptr(), v2.len(), wide.as_ptr())
            },
        )
    }
}

/// # Safety
/// `vr` holds `nvr` elements and `values` `nvalues`.
pub unsafe fn fmi3GetString<S: Slave>(
    c: Inst3,
    vr: *const ValueReference,
    nvr: usize,
    values: *mut Str3,
    nvalues: usize,
) -> St {
    unsafe {
        typed::<S>(
            c,
            Func::Get,
            "fmi3GetString",
            vr,
            nvr,
            nvalues,
            (BaseType::String, "String"),
            |v2| f2::fmi2GetString::<S>(c, v2.as_ptr(), v2.len(), values),
        )
    }
}

/// # Safety
/// `vr` holds `nvr` elements and `values` `nvalues`.
pub unsafe fn fmi3SetString<S: Slave>(
    c: Inst3,
    vr: *const ValueReference,
    nvr: usize,
    values: *const Str3,
    nvalues: usize,
) -> St {
    unsafe {
        typed::<S>(
            c,
            Func::Set,
            "fmi3SetString",
            vr,
            nvr,
            nvalues,
            (BaseType::String, "String"),
            |v2| f2::fmi2SetString::<S>(c, v2.as_ptr(), v2.len(), values),
        )
    }
}

/// Getters and setters of the types this FMU has no variables of: an empty request is
/// fine, anything else names the problem.
unsafe fn no_such_type<S: Slave>(
    c: Inst3,
    func: Func,
    fname: &str,
    nvr: usize,
    type_name: &str,
) -> St {
    if nvr == 0 {
        unsafe { guard::<S>(c, func, fname, |_| Status::Ok) }
    } else {
        unsafe {
            refuse::<S>(
                c,
                func,
                fname,
                &format!("this FMU has no {type_name} variables"),
            )
        }
    }
}

macro_rules! no_variables_of_type {
    ($($get:ident, $set:ident, $t:ty, $name:literal;)*) => {
        $(
            /// # Safety
            /// The arrays hold their counts of elements.
            pub unsafe fn $get<S: Slave>(
                c: Inst3,
                _vr: *const ValueReference,
                nvr: usize,
                _values: *mut $t,
                _nvalues: usize,
            ) -> St {
                unsafe { no_such_type::<S>(c, Func::Get, stringify!($get), nvr, $name) }
            }

            /// # Safety
            /// The arrays hold their counts of elements.
            pub unsafe fn $set<S: Slave>(
                c: Inst3,
                _vr: *const ValueReference,
                nvr: usize,
                _values: *const $t,
                _nvalues: usize,
            ) -> St {
                unsafe { no_such_type::<S>(c, Func::Set, stringify!($set), nvr, $name) }
            }
        )*
    };
}

no_variables_of_type! {
    fmi3GetFloat32, fmi3SetFloat32, f32, "Float32";
    fmi3GetInt8, fmi3SetInt8, i8, "Int8";
    fmi3GetUInt8, fmi3SetUInt8, u8, "UInt8";
    fmi3GetInt16, fmi3SetInt16, i16, "Int16";
    fmi3GetUInt16, fmi3SetUInt16, u16, "UInt16";
    fmi3GetUInt32, fmi3SetUInt32, u32, "UInt32";
    fmi3GetInt64, fmi3SetInt64, i64, "Int64";
    fmi3GetUInt64, fmi3SetUInt64, u64, "UInt64";
}

/// # Safety
/// The arrays hold `nvr` elements.
pub unsafe fn fmi3GetBinary<S: Slave>(
    c: Inst3,
    _vr: *const ValueReference,
    nvr: usize,
    _sizes: *mut usize,
    _values: *mut Binary,
    _nvalues: usize,
) -> St {
    unsafe { no_such_type::<S>(c, Func::Get, "fmi3GetBinary", nvr, "Binary") }
}

/// # Safety
/// The arrays hold `nvr` elements.
pub unsafe fn fmi3SetBinary<S: Slave>(
    c: Inst3,
    _vr: *const ValueReference,
    nvr: usize,
    _sizes: *const usize,
    _values: *const Binary,
    _nvalues: usize,
) -> St {
    unsafe { no_such_type::<S>(c, Func::Set, "fmi3SetBinary", nvr, "Binary") }
}

/// # Safety
/// The arrays hold `nvr` elements.
pub unsafe fn fmi3GetClock<S: Slave>(
    c: Inst3,
    _vr: *const ValueReference,
    nvr: usize,
    _values: *mut Boolean,
) -> St {
    unsafe { no_such_type::<S>(c, Func::Get, "fmi3GetClock", nvr, "Clock") }
}

/// # Safety
/// The arrays hold `nvr` elements.
pub unsafe fn fmi3SetClock<S: Slave>(
    c: Inst3,
    _vr: *const ValueReference,
    nvr: usize,
    _values: *const Boolean,
) -> St {
    unsafe { no_such_type::<S>(c, Func::Set, "fmi3SetClock", nvr, "Clock") }
}

macro_rules! not_offered {
    ($($name:ident($($arg:ident: $t:ty),*) => $why:literal;)*) => {
        $(
            /// # Safety
            /// `c` is a live instance; the call is refused with fmi3Error.
            pub unsafe fn $name<S: Slave>(c: Inst3, $($arg: $t),*) -> St {
                $(let _ = $arg;)*
                unsafe { refuse::<S>(c, Func::SetDebugLogging, stringify!($name), $why) }
            }
        )*
    };
}

not_offered! {
    fmi3GetNumberOfVariableDependencies(vr: ValueReference, n: *mut usize) => "variable dependencies are not provided (they are in the model description)";
    fmi3GetVariableDependencies(dependent: ValueReference, e1: *mut usize, ind: *mut ValueReference, e2: *mut usize, kinds: *mut i32, n: usize) => "variable dependencies are not provided (they are in the model description)";
    fmi3GetDirectionalDerivative(u: *const ValueReference, nu: usize, k: *const ValueReference, nk: usize, seed: *const Float64, ns: usize, sens: *mut Float64, nsens: usize) => "directional derivatives are not provided (providesDirectionalDerivatives = false)";
    fmi3GetAdjointDerivative(u: *const ValueReference, nu: usize, k: *const ValueReference, nk: usize, seed: *const Float64, ns: usize, sens: *mut Float64, nsens: usize) => "adjoint derivatives are not provided (providesAdjointDerivatives = false)";
    fmi3EnterConfigurationMode() => "the FMU has no structural parameters";
    fmi3ExitConfigurationMode() => "the FMU has no structural parameters";
    fmi3GetIntervalDecimal(vr: *const ValueReference, n: usize, i: *mut Float64, q: *mut i32) => "the FMU has no clocks";
    fmi3GetIntervalFraction(vr: *const ValueReference, n: usize, c1: *mut u64, r: *mut u64, q: *mut i32) => "the FMU has no clocks";
    fmi3GetShiftDecimal(vr: *const ValueReference, n: usize, s: *mut Float64) => "the FMU has no clocks";
    fmi3GetShiftFraction(vr: *const ValueReference, n: usize, c1: *mut u64, r: *mut u64) => "the FMU has no clocks";
    fmi3SetIntervalDecimal(vr: *const ValueReference, n: usize, i: *const Float64) => "the FMU has no clocks";
    fmi3SetIntervalFraction(vr: *const ValueReference, n: usize, c1: *const u64, r: *const u64) => "the FMU has no clocks";
    fmi3SetShiftDecimal(vr: *const ValueReference, n: usize, s: *const Float64) => "the FMU has no clocks";
    fmi3SetShiftFraction(vr: *const ValueReference, n: usize, c1: *const u64, r: *const u64) => "the FMU has no clocks";
    fmi3ActivateModelPartition(vr: ValueReference, t: Float64) => "the FMU has no Scheduled Execution";
    fmi3EnterStepMode() => "the FMU has no event mode in Co-Simulation (hasEventMode = false)";
    fmi3GetOutputDerivatives(vr: *const ValueReference, n: usize, o: *const Int32, v: *mut Float64, nv: usize) => "output derivatives are not provided (maxOutputDerivativeOrder = 0)";
}

/// # Safety
/// `state` points to a writable FMUState.
pub unsafe fn fmi3GetFMUState<S: Slave>(c: Inst3, state: *mut FmuState) -> St {
    unsafe { f2::fmi2GetFMUstate::<S>(c, state) }
}

/// # Safety
/// `state` is a snapshot of this instance.
pub unsafe fn fmi3SetFMUState<S: Slave>(c: Inst3, state: FmuState) -> St {
    unsafe { f2::fmi2SetFMUstate::<S>(c, state) }
}

/// # Safety
/// `state` points to NULL or to a snapshot of this instance.
pub unsafe fn fmi3FreeFMUState<S: Slave>(c: Inst3, state: *mut FmuState) -> St {
    unsafe { f2::fmi2FreeFMUstate::<S>(c, state) }
}

/// # Safety
/// `state` is a snapshot of this instance and `size` is writable.
pub unsafe fn fmi3SerializedFMUStateSize<S: Slave>(
    c: Inst3,
    state: FmuState,
    size: *mut usize,
) -> St {
    unsafe { f2::fmi2SerializedFMUstateSize::<S>(c, state, size) }
}

/// # Safety
/// `bytes` holds `size` writable bytes.
pub unsafe fn fmi3SerializeFMUState<S: Slave>(
    c: Inst3,
    state: FmuState,
    bytes: *mut u8,
    size: usize,
) -> St {
    unsafe { f2::fmi2SerializeFMUstate::<S>(c, state, bytes as *mut _, size) }
}

/// # Safety
/// `bytes` holds `size` bytes; `state` points to NULL or to a snapshot of this instance.
pub unsafe fn fmi3DeserializeFMUState<S: Slave>(
    c: Inst3,
    bytes: *const u8,
    size: usize,
    state: *mut FmuState,
) -> St {
    unsafe { f2::fmi2DeSerializeFMUstate::<S>(c, bytes as *const _, size, state) }
}

/// # Safety
/// `c` is a live instance.
pub unsafe fn fmi3EvaluateDiscreteStates<S: Slave>(c: Inst3) -> St {
    // The model has no discrete states to evaluate apart from those of fmi3UpdateDiscreteStates.
    unsafe {
        guard::<S>(
            c,
            Func::NewDiscreteStates,
            "fmi3EvaluateDiscreteStates",
            |_| Status::Ok,
        )
    }
}

/// # Safety
/// The six out-arguments are writable.
#[allow(clippy::too_many_arguments)]
pub unsafe fn fmi3UpdateDiscreteStates<S: Slave>(
    c: Inst3,
    need_update: *mut Boolean,
    terminate: *mut Boolean,
    nominals_changed: *mut Boolean,
    values_changed: *mut Boolean,
    next_defined: *mut Boolean,
    next_time: *mut Float64,
) -> St {
    unsafe {
        guard::<S>(
            c,
            Func::NewDiscreteStates,
            "fmi3UpdateDiscreteStates",
            |inst| {
                let outs = [
                    need_update,
                    terminate,
                    nominals_changed,
                    values_changed,
                    next_defined,
                ];
                if outs.iter().any(|p| p.is_null()) || next_time.is_null() {
                    return inst.error("fmi3UpdateDiscreteStates: an out-argument is NULL");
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
            },
        )
    }
}

/// # Safety
/// `c` is a live instance.
pub unsafe fn fmi3EnterContinuousTimeMode<S: Slave>(c: Inst3) -> St {
    unsafe { f2::fmi2EnterContinuousTimeMode::<S>(c) }
}

/// # Safety
/// The two out-arguments are writable.
pub unsafe fn fmi3CompletedIntegratorStep<S: Slave>(
    c: Inst3,
    no_set_prior: Boolean,
    enter_event_mode: *mut Boolean,
    terminate: *mut Boolean,
) -> St {
    unsafe {
        let (mut e, mut t) = (0i32, 0i32);
        let s = f2::fmi2CompletedIntegratorStep::<S>(c, i32::from(no_set_prior), &mut e, &mut t);
        if s == Status::Ok as i32 {
            if enter_event_mode.is_null() || terminate.is_null() {
                return refuse::<S>(
                    c,
                    Func::CompletedIntegratorStep,
                    "fmi3CompletedIntegratorStep",
                    "an out-argument is NULL",
                );
            }
            *enter_event_mode = e != 0;
            *terminate = t != 0;
        }
        s
    }
}

/// # Safety
/// `c` is a live instance.
pub unsafe fn fmi3SetTime<S: Slave>(c: Inst3, time: Float64) -> St {
    unsafe { f2::fmi2SetTime::<S>(c, time) }
}

/// # Safety
/// `x` holds `nx` elements.
pub unsafe fn fmi3SetContinuousStates<S: Slave>(c: Inst3, x: *const Float64, nx: usize) -> St {
    unsafe { f2::fmi2SetContinuousStates::<S>(c, x, nx) }
}

/// # Safety
/// `dx` holds `nx` writable elements.
pub unsafe fn fmi3GetContinuousStateDerivatives<S: Slave>(
    c: Inst3,
    dx: *mut Float64,
    nx: usize,
) -> St {
    unsafe { f2::fmi2GetDerivatives::<S>(c, dx, nx) }
}

/// # Safety
/// `z` holds `ni` writable elements.
pub unsafe fn fmi3GetEventIndicators<S: Slave>(c: Inst3, z: *mut Float64, ni: usize) -> St {
    unsafe { f2::fmi2GetEventIndicators::<S>(c, z, ni) }
}

/// # Safety
/// `x` holds `nx` writable elements.
pub unsafe fn fmi3GetContinuousStates<S: Slave>(c: Inst3, x: *mut Float64, nx: usize) -> St {
    unsafe { f2::fmi2GetContinuousStates::<S>(c, x, nx) }
}

/// # Safety
/// `x` holds `nx` writable elements.
pub unsafe fn fmi3GetNominalsOfContinuousStates<S: Slave>(
    c: Inst3,
    x: *mut Float64,
    nx: usize,
) -> St {
    unsafe { f2::fmi2GetNominalsOfContinuousStates::<S>(c, x, nx) }
}

unsafe fn number_of<S: Slave>(c: Inst3, fname: &str, n: *mut usize, value: usize) -> St {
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
pub unsafe fn fmi3GetNumberOfEventIndicators<S: Slave>(c: Inst3, n: *mut usize) -> St {
    unsafe {
        number_of::<S>(
            c,
            "fmi3GetNumberOfEventIndicators",
            n,
            S::N_EVENT_INDICATORS,
        )
    }
}

/// # Safety
/// `n` is writable.
pub unsafe fn fmi3GetNumberOfContinuousStates<S: Slave>(c: Inst3, n: *mut usize) -> St {
    unsafe { number_of::<S>(c, "fmi3GetNumberOfContinuousStates", n, S::N_STATES) }
}

/// # Safety
/// The four out-arguments are writable.
#[allow(clippy::too_many_arguments)]
pub unsafe fn fmi3DoStep<S: Slave>(
    c: Inst3,
    current: Float64,
    step: Float64,
    no_set_prior: Boolean,
    event_handling_needed: *mut Boolean,
    terminate: *mut Boolean,
    early_return: *mut Boolean,
    last_successful_time: *mut Float64,
) -> St {
    unsafe {
        guard::<S>(c, Func::DoStep, "fmi3DoStep", |inst| {
            let _ = no_set_prior;
            if event_handling_needed.is_null()
                || terminate.is_null()
                || early_return.is_null()
                || last_successful_time.is_null()
            {
                return inst.error("fmi3DoStep: an out-argument is NULL");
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

/// Exports the FMI 3.0 C functions for a model (each a `#[no_mangle]` wrapper of the generic
/// function of the same name in this module): `orca_rally_car::export_fmi3!(Model);`.
#[macro_export]
macro_rules! export_fmi3 {
    ($model:ty) => {
        /// The FMI 3.0 C functions of this library (generated by `export_fmi3!`).
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub mod fmi3_exports {
            use std::ffi::{c_char, c_void};
            use $crate::fmi3::exports as e;
            use $crate::fmi3::exports::ffi::*;
            type M = $model;
            #[no_mangle]
            pub extern "C" fn fmi3GetVersion() -> *const c_char {
                e::fmi3GetVersion()
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetDebugLogging(
                c: Instance,
                logging_on: Boolean,
                n: usize,
                categories: *const String,
            ) -> i32 {
                unsafe { e::fmi3SetDebugLogging::<M>(c, logging_on, n, categories) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateModelExchange(
                name: String,
                token: String,
                resource_path: String,
                _visible: Boolean,
                logging_on: Boolean,
                env: InstanceEnvironment,
                logger: Option<LogMessageCallback>,
            ) -> Instance {
                unsafe {
                    e::fmi3InstantiateModelExchange::<M>(
                        name,
                        token,
                        resource_path,
                        _visible,
                        logging_on,
                        env,
                        logger,
                    )
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
                name: String,
                token: String,
                resource_path: String,
                _visible: Boolean,
                logging_on: Boolean,
                _event_mode_used: Boolean,
                _early_return_allowed: Boolean,
                _required_intermediate: *const ValueReference,
                _n_required_intermediate: usize,
                env: InstanceEnvironment,
                logger: Option<LogMessageCallback>,
                _intermediate_update: *const c_void,
            ) -> Instance {
                unsafe {
                    e::fmi3InstantiateCoSimulation::<M>(
                        name,
                        token,
                        resource_path,
                        _visible,
                        logging_on,
                        _event_mode_used,
                        _early_return_allowed,
                        _required_intermediate,
                        _n_required_intermediate,
                        env,
                        logger,
                        _intermediate_update,
                    )
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
                _name: String,
                _token: String,
                _resource_path: String,
                _visible: Boolean,
                _logging_on: Boolean,
                env: InstanceEnvironment,
                logger: Option<LogMessageCallback>,
                _clock_update: *const c_void,
                _lock: *const c_void,
                _unlock: *const c_void,
            ) -> Instance {
                unsafe {
                    e::fmi3InstantiateScheduledExecution::<M>(
                        _name,
                        _token,
                        _resource_path,
                        _visible,
                        _logging_on,
                        env,
                        logger,
                        _clock_update,
                        _lock,
                        _unlock,
                    )
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3FreeInstance(c: Instance) {
                unsafe { e::fmi3FreeInstance::<M>(c) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterInitializationMode(
                c: Instance,
                _tolerance_defined: Boolean,
                _tolerance: Float64,
                start_time: Float64,
                stop_time_defined: Boolean,
                stop_time: Float64,
            ) -> i32 {
                unsafe {
                    e::fmi3EnterInitializationMode::<M>(
                        c,
                        _tolerance_defined,
                        _tolerance,
                        start_time,
                        stop_time_defined,
                        stop_time,
                    )
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3ExitInitializationMode(c: Instance) -> i32 {
                unsafe { e::fmi3ExitInitializationMode::<M>(c) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterEventMode(c: Instance) -> i32 {
                unsafe { e::fmi3EnterEventMode::<M>(c) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3Terminate(c: Instance) -> i32 {
                unsafe { e::fmi3Terminate::<M>(c) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3Reset(c: Instance) -> i32 {
                unsafe { e::fmi3Reset::<M>(c) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetFloat64(
                c: Instance,
                vr: *const ValueReference,
                nvr: usize,
                values: *mut Float64,
                nvalues: usize,
            ) -> i32 {
                unsafe { e::fmi3GetFloat64::<M>(c, vr, nvr, values, nvalues) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetFloat64(
                c: Instance,
                vr: *const ValueReference,
                nvr: usize,
                values: *const Float64,
                nvalues: usize,
            ) -> i32 {
                unsafe { e::fmi3SetFloat64::<M>(c, vr, nvr, values, nvalues) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetInt32(
                c: Instance,
                vr: *const ValueReference,
                nvr: usize,
                values: *mut Int32,
                nvalues: usize,
            ) -> i32 {
                unsafe { e::fmi3GetInt32::<M>(c, vr, nvr, values, nvalues) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetInt32(
                c: Instance,
                vr: *const ValueReference,
                nvr: usize,
                values: *const Int32,
                nvalues: usize,
            ) -> i32 {
                unsafe { e::fmi3SetInt32::<M>(c, vr, nvr, values, nvalues) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetBoolean(
                c: Instance,
                vr: *const ValueReference,
                nvr: usize,
                values: *mut Boolean,
                nvalues: usize,
            ) -> i32 {
                unsafe { e::fmi3GetBoolean::<M>(c, vr, nvr, values, nvalues) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetBoolean(
                c: Instance,
                vr: *const ValueReference,
                nvr: usize,
                values: *const Boolean,
                nvalues: usize,
            ) -> i32 {
                unsafe { e::fmi3SetBoolean::<M>(c, vr, nvr, values, nvalues) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetString(
                c: Instance,
                vr: *const ValueReference,
                nvr: usize,
                values: *mut String,
                nvalues: usize,
            ) -> i32 {
                unsafe { e::fmi3GetString::<M>(c, vr, nvr, values, nvalues) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetString(
                c: Instance,
                vr: *const ValueReference,
                nvr: usize,
                values: *const String,
                nvalues: usize,
            ) -> i32 {
                unsafe { e::fmi3SetString::<M>(c, vr, nvr, values, nvalues) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetBinary(
                c: Instance,
                _vr: *const ValueReference,
                nvr: usize,
                _sizes: *mut usize,
                _values: *mut Binary,
                _nvalues: usize,
            ) -> i32 {
                unsafe { e::fmi3GetBinary::<M>(c, _vr, nvr, _sizes, _values, _nvalues) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetBinary(
                c: Instance,
                _vr: *const ValueReference,
                nvr: usize,
                _sizes: *const usize,
                _values: *const Binary,
                _nvalues: usize,
            ) -> i32 {
                unsafe { e::fmi3SetBinary::<M>(c, _vr, nvr, _sizes, _values, _nvalues) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetClock(
                c: Instance,
                _vr: *const ValueReference,
                nvr: usize,
                _values: *mut Boolean,
            ) -> i32 {
                unsafe { e::fmi3GetClock::<M>(c, _vr, nvr, _values) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetClock(
                c: Instance,
                _vr: *const ValueReference,
                nvr: usize,
                _values: *const Boolean,
            ) -> i32 {
                unsafe { e::fmi3SetClock::<M>(c, _vr, nvr, _values) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetFMUState(c: Instance, state: *mut FmuState) -> i32 {
                unsafe { e::fmi3GetFMUState::<M>(c, state) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetFMUState(c: Instance, state: FmuState) -> i32 {
                unsafe { e::fmi3SetFMUState::<M>(c, state) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3FreeFMUState(c: Instance, state: *mut FmuState) -> i32 {
                unsafe { e::fmi3FreeFMUState::<M>(c, state) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
                c: Instance,
                state: FmuState,
                size: *mut usize,
            ) -> i32 {
                unsafe { e::fmi3SerializedFMUStateSize::<M>(c, state, size) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SerializeFMUState(
                c: Instance,
                state: FmuState,
                bytes: *mut u8,
                size: usize,
            ) -> i32 {
                unsafe { e::fmi3SerializeFMUState::<M>(c, state, bytes, size) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3DeserializeFMUState(
                c: Instance,
                bytes: *const u8,
                size: usize,
                state: *mut FmuState,
            ) -> i32 {
                unsafe { e::fmi3DeserializeFMUState::<M>(c, bytes, size, state) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3EvaluateDiscreteStates(c: Instance) -> i32 {
                unsafe { e::fmi3EvaluateDiscreteStates::<M>(c) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3UpdateDiscreteStates(
                c: Instance,
                need_update: *mut Boolean,
                terminate: *mut Boolean,
                nominals_changed: *mut Boolean,
                values_changed: *mut Boolean,
                next_defined: *mut Boolean,
                next_time: *mut Float64,
            ) -> i32 {
                unsafe {
                    e::fmi3UpdateDiscreteStates::<M>(
                        c,
                        need_update,
                        terminate,
                        nominals_changed,
                        values_changed,
                        next_defined,
                        next_time,
                    )
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterContinuousTimeMode(c: Instance) -> i32 {
                unsafe { e::fmi3EnterContinuousTimeMode::<M>(c) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3CompletedIntegratorStep(
                c: Instance,
                no_set_prior: Boolean,
                enter_event_mode: *mut Boolean,
                terminate: *mut Boolean,
            ) -> i32 {
                unsafe {
                    e::fmi3CompletedIntegratorStep::<M>(
                        c,
                        no_set_prior,
                        enter_event_mode,
                        terminate,
                    )
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetTime(c: Instance, time: Float64) -> i32 {
                unsafe { e::fmi3SetTime::<M>(c, time) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetContinuousStates(
                c: Instance,
                x: *const Float64,
                nx: usize,
            ) -> i32 {
                unsafe { e::fmi3SetContinuousStates::<M>(c, x, nx) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetContinuousStateDerivatives(
                c: Instance,
                dx: *mut Float64,
                nx: usize,
            ) -> i32 {
                unsafe { e::fmi3GetContinuousStateDerivatives::<M>(c, dx, nx) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetEventIndicators(
                c: Instance,
                z: *mut Float64,
                ni: usize,
            ) -> i32 {
                unsafe { e::fmi3GetEventIndicators::<M>(c, z, ni) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetContinuousStates(
                c: Instance,
                x: *mut Float64,
                nx: usize,
            ) -> i32 {
                unsafe { e::fmi3GetContinuousStates::<M>(c, x, nx) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetNominalsOfContinuousStates(
                c: Instance,
                x: *mut Float64,
                nx: usize,
            ) -> i32 {
                unsafe { e::fmi3GetNominalsOfContinuousStates::<M>(c, x, nx) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetNumberOfEventIndicators(
                c: Instance,
                n: *mut usize,
            ) -> i32 {
                unsafe { e::fmi3GetNumberOfEventIndicators::<M>(c, n) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetNumberOfContinuousStates(
                c: Instance,
                n: *mut usize,
            ) -> i32 {
                unsafe { e::fmi3GetNumberOfContinuousStates::<M>(c, n) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3DoStep(
                c: Instance,
                current: Float64,
                step: Float64,
                no_set_prior: Boolean,
                event_handling_needed: *mut Boolean,
                terminate: *mut Boolean,
                early_return: *mut Boolean,
                last_successful_time: *mut Float64,
            ) -> i32 {
                unsafe {
                    e::fmi3DoStep::<M>(
                        c,
                        current,
                        step,
                        no_set_prior,
                        event_handling_needed,
                        terminate,
                        early_return,
                        last_successful_time,
                    )
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetFloat32(
                c: Instance,
                vr: *const ValueReference,
                nvr: usize,
                values: *mut f32,
                nvalues: usize,
            ) -> i32 {
                unsafe { e::fmi3GetFloat32::<M>(c, vr, nvr, values, nvalues) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetFloat32(
                c: Instance,
                vr: *const ValueReference,
                nvr: usize,
                values: *const f32,
                nvalues: usize,
            ) -> i32 {
                unsafe { e::fmi3SetFloat32::<M>(c, vr, nvr, values, nvalues) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetInt8(
                c: Instance,
                vr: *const ValueReference,
                nvr: usize,
                values: *mut i8,
                nvalues: usize,
            ) -> i32 {
                unsafe { e::fmi3GetInt8::<M>(c, vr, nvr, values, nvalues) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetInt8(
                c: Instance,
                vr: *const ValueReference,
                nvr: usize,
                values: *const i8,
                nvalues: usize,
            ) -> i32 {
                unsafe { e::fmi3SetInt8::<M>(c, vr, nvr, values, nvalues) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetUInt8(
                c: Instance,
                vr: *const ValueReference,
                nvr: usize,
                values: *mut u8,
                nvalues: usize,
            ) -> i32 {
                unsafe { e::fmi3GetUInt8::<M>(c, vr, nvr, values, nvalues) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetUInt8(
                c: Instance,
                vr: *const ValueReference,
                nvr: usize,
                values: *const u8,
                nvalues: usize,
            ) -> i32 {
                unsafe { e::fmi3SetUInt8::<M>(c, vr, nvr, values, nvalues) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetInt16(
                c: Instance,
                vr: *const ValueReference,
                nvr: usize,
                values: *mut i16,
                nvalues: usize,
            ) -> i32 {
                unsafe { e::fmi3GetInt16::<M>(c, vr, nvr, values, nvalues) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetInt16(
                c: Instance,
                vr: *const ValueReference,
                nvr: usize,
                values: *const i16,
                nvalues: usize,
            ) -> i32 {
                unsafe { e::fmi3SetInt16::<M>(c, vr, nvr, values, nvalues) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetUInt16(
                c: Instance,
                vr: *const ValueReference,
                nvr: usize,
                values: *mut u16,
                nvalues: usize,
            ) -> i32 {
                unsafe { e::fmi3GetUInt16::<M>(c, vr, nvr, values, nvalues) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetUInt16(
                c: Instance,
                vr: *const ValueReference,
                nvr: usize,
                values: *const u16,
                nvalues: usize,
            ) -> i32 {
                unsafe { e::fmi3SetUInt16::<M>(c, vr, nvr, values, nvalues) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetUInt32(
                c: Instance,
                vr: *const ValueReference,
                nvr: usize,
                values: *mut u32,
                nvalues: usize,
            ) -> i32 {
                unsafe { e::fmi3GetUInt32::<M>(c, vr, nvr, values, nvalues) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetUInt32(
                c: Instance,
                vr: *const ValueReference,
                nvr: usize,
                values: *const u32,
                nvalues: usize,
            ) -> i32 {
                unsafe { e::fmi3SetUInt32::<M>(c, vr, nvr, values, nvalues) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetInt64(
                c: Instance,
                vr: *const ValueReference,
                nvr: usize,
                values: *mut i64,
                nvalues: usize,
            ) -> i32 {
                unsafe { e::fmi3GetInt64::<M>(c, vr, nvr, values, nvalues) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetInt64(
                c: Instance,
                vr: *const ValueReference,
                nvr: usize,
                values: *const i64,
                nvalues: usize,
            ) -> i32 {
                unsafe { e::fmi3SetInt64::<M>(c, vr, nvr, values, nvalues) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetUInt64(
                c: Instance,
                vr: *const ValueReference,
                nvr: usize,
                values: *mut u64,
                nvalues: usize,
            ) -> i32 {
                unsafe { e::fmi3GetUInt64::<M>(c, vr, nvr, values, nvalues) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetUInt64(
                c: Instance,
                vr: *const ValueReference,
                nvr: usize,
                values: *const u64,
                nvalues: usize,
            ) -> i32 {
                unsafe { e::fmi3SetUInt64::<M>(c, vr, nvr, values, nvalues) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetNumberOfVariableDependencies(
                c: Instance,
                vr: ValueReference,
                n: *mut usize,
            ) -> i32 {
                unsafe { e::fmi3GetNumberOfVariableDependencies::<M>(c, vr, n) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetVariableDependencies(
                c: Instance,
                dependent: ValueReference,
                e1: *mut usize,
                ind: *mut ValueReference,
                e2: *mut usize,
                kinds: *mut i32,
                n: usize,
            ) -> i32 {
                unsafe { e::fmi3GetVariableDependencies::<M>(c, dependent, e1, ind, e2, kinds, n) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetDirectionalDerivative(
                c: Instance,
                u: *const ValueReference,
                nu: usize,
                k: *const ValueReference,
                nk: usize,
                seed: *const Float64,
                ns: usize,
                sens: *mut Float64,
                nsens: usize,
            ) -> i32 {
                unsafe {
                    e::fmi3GetDirectionalDerivative::<M>(c, u, nu, k, nk, seed, ns, sens, nsens)
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetAdjointDerivative(
                c: Instance,
                u: *const ValueReference,
                nu: usize,
                k: *const ValueReference,
                nk: usize,
                seed: *const Float64,
                ns: usize,
                sens: *mut Float64,
                nsens: usize,
            ) -> i32 {
                unsafe { e::fmi3GetAdjointDerivative::<M>(c, u, nu, k, nk, seed, ns, sens, nsens) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterConfigurationMode(c: Instance) -> i32 {
                unsafe { e::fmi3EnterConfigurationMode::<M>(c) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3ExitConfigurationMode(c: Instance) -> i32 {
                unsafe { e::fmi3ExitConfigurationMode::<M>(c) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetIntervalDecimal(
                c: Instance,
                vr: *const ValueReference,
                n: usize,
                i: *mut Float64,
                q: *mut i32,
            ) -> i32 {
                unsafe { e::fmi3GetIntervalDecimal::<M>(c, vr, n, i, q) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetIntervalFraction(
                c: Instance,
                vr: *const ValueReference,
                n: usize,
                c1: *mut u64,
                r: *mut u64,
                q: *mut i32,
            ) -> i32 {
                unsafe { e::fmi3GetIntervalFraction::<M>(c, vr, n, c1, r, q) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetShiftDecimal(
                c: Instance,
                vr: *const ValueReference,
                n: usize,
                s: *mut Float64,
            ) -> i32 {
                unsafe { e::fmi3GetShiftDecimal::<M>(c, vr, n, s) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetShiftFraction(
                c: Instance,
                vr: *const ValueReference,
                n: usize,
                c1: *mut u64,
                r: *mut u64,
            ) -> i32 {
                unsafe { e::fmi3GetShiftFraction::<M>(c, vr, n, c1, r) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetIntervalDecimal(
                c: Instance,
                vr: *const ValueReference,
                n: usize,
                i: *const Float64,
            ) -> i32 {
                unsafe { e::fmi3SetIntervalDecimal::<M>(c, vr, n, i) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetIntervalFraction(
                c: Instance,
                vr: *const ValueReference,
                n: usize,
                c1: *const u64,
                r: *const u64,
            ) -> i32 {
                unsafe { e::fmi3SetIntervalFraction::<M>(c, vr, n, c1, r) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetShiftDecimal(
                c: Instance,
                vr: *const ValueReference,
                n: usize,
                s: *const Float64,
            ) -> i32 {
                unsafe { e::fmi3SetShiftDecimal::<M>(c, vr, n, s) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetShiftFraction(
                c: Instance,
                vr: *const ValueReference,
                n: usize,
                c1: *const u64,
                r: *const u64,
            ) -> i32 {
                unsafe { e::fmi3SetShiftFraction::<M>(c, vr, n, c1, r) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3ActivateModelPartition(
                c: Instance,
                vr: ValueReference,
                t: Float64,
            ) -> i32 {
                unsafe { e::fmi3ActivateModelPartition::<M>(c, vr, t) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterStepMode(c: Instance) -> i32 {
                unsafe { e::fmi3EnterStepMode::<M>(c) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetOutputDerivatives(
                c: Instance,
                vr: *const ValueReference,
                n: usize,
                o: *const Int32,
                v: *mut Float64,
                nv: usize,
            ) -> i32 {
                unsafe { e::fmi3GetOutputDerivatives::<M>(c, vr, n, o, v, nv) }
            }
        }
    };
}

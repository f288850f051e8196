//! The 44 C functions of FMI 2.0 Model Exchange and Co-Simulation, generic over the model
//! (a [`Slave`]); `export_fmi2!` turns them into the library's `#[no_mangle]` symbols for one
//! model, and nothing else is exported. Each converts pointers,
//! then runs the safe method of `Instance` inside one wrapper (`guard`) that checks the
//! instance pointer, catches panics so none crosses the boundary, and applies the state
//! transition of the returned status. All `unsafe` of the FMU lives in this folder.

#![allow(non_snake_case)]

use super::instance::{deserialize, serialize, Instance, LogSink, Snapshot};
use super::slave::Slave;
use super::state::{Func, State};
use super::types::*;
use super::vars::BaseType;
use std::ffi::{c_char, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::ptr;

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
/// one place the table is consulted), never letting a panic escape.
///
/// # Safety
/// `c` must be NULL or a pointer returned by `fmi2Instantiate` and not yet freed.
pub unsafe fn guard<S: Slave>(
    c: Fmi2Component,
    func: Func,
    fname: &str,
    f: impl FnOnce(&mut Instance<S>) -> Status,
) -> Fmi2Status {
    if c.is_null() {
        return Status::Error as i32;
    }
    // SAFETY: the caller guarantees `c` came from fmi2Instantiate.
    let inst = unsafe { &mut *(c as *mut Instance<S>) };
    if inst.state == State::Fatal {
        // Nothing is callable after fmi2Fatal; say so without leaving the fatal state.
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

/// Slices from a C array and its length; NULL is allowed only for length 0.
pub(crate) unsafe fn slice<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if p.is_null() {
        None
    } else {
        // SAFETY: the importer passes an array of n elements.
        Some(unsafe { std::slice::from_raw_parts(p, n) })
    }
}

unsafe fn slice_mut<'a, T>(p: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        Some(&mut [])
    } else if p.is_null() {
        None
    } else {
        // SAFETY: the importer passes an array of n elements.
        Some(unsafe { std::slice::from_raw_parts_mut(p, n) })
    }
}

pub(crate) unsafe fn cstr(p: *const c_char) -> Option<String> {
    if p.is_null() {
        None
    } else {
        // SAFETY: a non-NULL fmi2String is NUL-terminated.
        Some(unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
    }
}

pub fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

pub fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

/// Decodes `file:` URIs in all three spellings (`file:///p`, `file:/p`, `file://localhost/p`).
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

/// # Safety
/// Pointer arguments follow the FMI 2.0 standard: NUL-terminated strings or NULL, and a
/// callback struct valid for the duration of the call.
pub unsafe fn fmi2Instantiate<S: Slave>(
    instance_name: Fmi2String,
    fmu_type: i32,
    fmu_guid: Fmi2String,
    fmu_resource_location: Fmi2String,
    functions: *const CallbackFunctions,
    _visible: Fmi2Boolean,
    logging_on: Fmi2Boolean,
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
            let m = CString::new(msg.replace('#', "##")).unwrap_or_default();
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
            _ => {
                return fail(
                    "",
                    "fmi2Instantiate: instanceName must be a non-empty string",
                )
            }
        };
        if fmu_type != FMI2_CO_SIMULATION && fmu_type != FMI2_MODEL_EXCHANGE {
            return fail(&name, &format!("fmi2Instantiate: fmuType {fmu_type} is not supported; this FMU offers Model Exchange (0) and Co-Simulation (1)"));
        }
        // SAFETY: NULL or NUL-terminated.
        match unsafe { cstr(fmu_guid) } {
            Some(g) if g == S::GUID => {}
            Some(g) => {
                return fail(
                    &name,
                    &format!("fmi2Instantiate: wrong GUID {g} (expected {})", S::GUID),
                )
            }
            None => return fail(&name, "fmi2Instantiate: fmuGUID is NULL"),
        }
        let cname = CString::new(name).unwrap_or_default();
        let mut inst: Instance<S> =
            Instance::new(cname, LogSink::C { logger, env }, logging_on != 0);
        if fmu_type == FMI2_MODEL_EXCHANGE {
            inst.set_model_exchange();
        }
        // SAFETY: NULL or NUL-terminated.
        if let Some(uri) = unsafe { cstr(fmu_resource_location) } {
            inst.resource_path = resource_path_from_uri(&uri);
            inst.slave.set_resource_location(inst.resource_path.clone());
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
/// `c` is NULL or a live instance; it must not be used afterwards.
pub unsafe fn fmi2FreeInstance<S: Slave>(c: Fmi2Component) {
    if c.is_null() {
        return;
    }
    let _ = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: `c` came from fmi2Instantiate and ownership returns here.
        let mut inst = unsafe { Box::from_raw(c as *mut Instance<S>) };
        let _ = inst.check(Func::FreeInstance, "fmi2FreeInstance");
        for s in inst.live_snapshots() {
            // SAFETY: every tracked snapshot was created by Box::into_raw and not yet freed.
            drop(unsafe { Box::from_raw(s) });
        }
    }));
}

/// # Safety
/// `categories` holds `n` NUL-terminated strings when `n > 0`.
pub unsafe fn fmi2SetDebugLogging<S: Slave>(
    c: Fmi2Component,
    logging_on: Fmi2Boolean,
    n: usize,
    categories: *const Fmi2String,
) -> Fmi2Status {
    // SAFETY: see the function contract.
    let cats = unsafe { slice(categories, n) };
    let names: Option<Vec<String>> = cats.map(|cs| {
        cs.iter()
            .map(|&p| unsafe { cstr(p) }.unwrap_or_else(|| "(NULL)".into()))
            .collect()
    });
    unsafe {
        guard::<S>(
            c,
            Func::SetDebugLogging,
            "fmi2SetDebugLogging",
            |inst| match names {
                Some(names) => inst.set_debug_logging(logging_on != 0, &names),
                None => {
                    inst.log(
                        Status::Error,
                        "fmi2SetDebugLogging: categories is NULL but nCategories > 0",
                    );
                    Status::Error
                }
            },
        )
    }
}

/// # Safety
/// `c` is a live instance.
pub unsafe fn fmi2SetupExperiment<S: Slave>(
    c: Fmi2Component,
    _tolerance_defined: Fmi2Boolean,
    _tolerance: Fmi2Real,
    start_time: Fmi2Real,
    stop_time_defined: Fmi2Boolean,
    stop_time: Fmi2Real,
) -> Fmi2Status {
    unsafe {
        guard::<S>(c, Func::SetupExperiment, "fmi2SetupExperiment", |inst| {
            inst.setup_experiment(start_time, (stop_time_defined != 0).then_some(stop_time))
        })
    }
}

/// # Safety
/// `c` is a live instance.
pub unsafe fn fmi2EnterInitializationMode<S: Slave>(c: Fmi2Component) -> Fmi2Status {
    unsafe {
        guard::<S>(
            c,
            Func::EnterInitializationMode,
            "fmi2EnterInitializationMode",
            |inst| inst.enter_initialization_mode(),
        )
    }
}

/// # Safety
/// `c` is a live instance.
pub unsafe fn fmi2ExitInitializationMode<S: Slave>(c: Fmi2Component) -> Fmi2Status {
    unsafe {
        guard::<S>(
            c,
            Func::ExitInitializationMode,
            "fmi2ExitInitializationMode",
            |inst| inst.exit_initialization_mode(),
        )
    }
}

/// # Safety
/// `c` is a live instance.
pub unsafe fn fmi2Terminate<S: Slave>(c: Fmi2Component) -> Fmi2Status {
    unsafe { guard::<S>(c, Func::Terminate, "fmi2Terminate", |inst| inst.terminate()) }
}

/// # Safety
/// `c` is a live instance.
pub unsafe fn fmi2Reset<S: Slave>(c: Fmi2Component) -> Fmi2Status {
    unsafe { guard::<S>(c, Func::Reset, "fmi2Reset", |inst| inst.reset()) }
}

fn null_arrays<S: Slave>(inst: &mut Instance<S>, fname: &str) -> Status {
    inst.log(
        Status::Error,
        &format!("{fname}: vr or value is NULL with nvr > 0"),
    );
    Status::Error
}

/// # Safety
/// `vr` and `value` hold `nvr` elements.
pub unsafe fn fmi2GetReal<S: Slave>(
    c: Fmi2Component,
    vr: *const u32,
    nvr: usize,
    value: *mut Fmi2Real,
) -> Fmi2Status {
    unsafe {
        guard::<S>(c, Func::Get, "fmi2GetReal", |inst| {
            match (slice(vr, nvr), slice_mut(value, nvr)) {
                (Some(v), Some(out)) => {
                    let status = inst
                        .get_values(BaseType::Real, v, out, "fmi2GetReal", |s, r| s.get_real(r));
                    // A non-finite value is never reported with fmi2OK.
                    match out.iter().position(|x| !x.is_finite()) {
                        Some(k) if status == Status::Ok => {
                            let name = S::info(BaseType::Real, v[k]).map_or("?", |i| i.name);
                            inst.error(&format!(
                                "fmi2GetReal: \"{name}\" (vr {}) is {}; the model state is invalid",
                                v[k], out[k]
                            ))
                        }
                        _ => status,
                    }
                }
                _ => null_arrays(inst, "fmi2GetReal"),
            }
        })
    }
}

/// # Safety
/// `vr` and `value` hold `nvr` elements.
pub unsafe fn fmi2GetInteger<S: Slave>(
    c: Fmi2Component,
    vr: *const u32,
    nvr: usize,
    value: *mut Fmi2Integer,
) -> Fmi2Status {
    unsafe {
        guard::<S>(c, Func::Get, "fmi2GetInteger", |inst| {
            match (slice(vr, nvr), slice_mut(value, nvr)) {
                (Some(v), Some(out)) => {
                    inst.get_values(BaseType::Integer, v, out, "fmi2GetInteger", |s, r| {
                        s.get_integer(r)
                    })
                }
                _ => null_arrays(inst, "fmi2GetInteger"),
            }
        })
    }
}

/// # Safety
/// `vr` and `value` hold `nvr` elements.
pub unsafe fn fmi2GetBoolean<S: Slave>(
    c: Fmi2Component,
    vr: *const u32,
    nvr: usize,
    value: *mut Fmi2Boolean,
) -> Fmi2Status {
    unsafe {
        guard::<S>(c, Func::Get, "fmi2GetBoolean", |inst| {
            match (slice(vr, nvr), slice_mut(value, nvr)) {
                (Some(v), Some(out)) => {
                    inst.get_values(BaseType::Boolean, v, out, "fmi2GetBoolean", |s, r| {
                        s.get_boolean(r).map(i32::from)
                    })
                }
                _ => null_arrays(inst, "fmi2GetBoolean"),
            }
        })
    }
}

/// String variables (the file names of measured tables); pointers stay valid until the next
/// call on the instance.
///
/// # Safety
/// `vr` and `value` hold `nvr` elements.
pub unsafe fn fmi2GetString<S: Slave>(
    c: Fmi2Component,
    vr: *const u32,
    nvr: usize,
    value: *mut Fmi2String,
) -> Fmi2Status {
    unsafe {
        guard::<S>(c, Func::Get, "fmi2GetString", |inst| {
            match (slice(vr, nvr), slice_mut(value, nvr)) {
                (Some(v), Some(out)) => inst.get_strings(v, out),
                _ => null_arrays(inst, "fmi2GetString"),
            }
        })
    }
}

/// # Safety
/// `vr` and `value` hold `nvr` elements.
pub unsafe fn fmi2SetReal<S: Slave>(
    c: Fmi2Component,
    vr: *const u32,
    nvr: usize,
    value: *const Fmi2Real,
) -> Fmi2Status {
    unsafe {
        guard::<S>(c, Func::Set, "fmi2SetReal", |inst| {
            match (slice(vr, nvr), slice(value, nvr)) {
                (Some(v), Some(x)) => inst.set_values(
                    BaseType::Real,
                    v,
                    x,
                    "fmi2SetReal",
                    |x| x,
                    |s, r, x| s.set_real(r, x),
                ),
                _ => null_arrays(inst, "fmi2SetReal"),
            }
        })
    }
}

/// # Safety
/// `vr` and `value` hold `nvr` elements.
pub unsafe fn fmi2SetInteger<S: Slave>(
    c: Fmi2Component,
    vr: *const u32,
    nvr: usize,
    value: *const Fmi2Integer,
) -> Fmi2Status {
    unsafe {
        guard::<S>(c, Func::Set, "fmi2SetInteger", |inst| {
            match (slice(vr, nvr), slice(value, nvr)) {
                (Some(v), Some(x)) => inst.set_values(
                    BaseType::Integer,
                    v,
                    x,
                    "fmi2SetInteger",
                    f64::from,
                    |s, r, x| s.set_integer(r, x),
                ),
                _ => null_arrays(inst, "fmi2SetInteger"),
            }
        })
    }
}

/// # Safety
/// `vr` and `value` hold `nvr` elements.
pub unsafe fn fmi2SetBoolean<S: Slave>(
    c: Fmi2Component,
    vr: *const u32,
    nvr: usize,
    value: *const Fmi2Boolean,
) -> Fmi2Status {
    unsafe {
        guard::<S>(c, Func::Set, "fmi2SetBoolean", |inst| {
            match (slice(vr, nvr), slice(value, nvr)) {
                (Some(v), Some(x)) => inst.set_values(
                    BaseType::Boolean,
                    v,
                    x,
                    "fmi2SetBoolean",
                    |_| 0.0,
                    |s, r, x| s.set_boolean(r, x != 0),
                ),
                _ => null_arrays(inst, "fmi2SetBoolean"),
            }
        })
    }
}

/// # Safety
/// `vr` and `value` hold `nvr` elements.
pub unsafe fn fmi2SetString<S: Slave>(
    c: Fmi2Component,
    vr: *const u32,
    nvr: usize,
    value: *const Fmi2String,
) -> Fmi2Status {
    unsafe {
        guard::<S>(c, Func::Set, "fmi2SetString", |inst| {
            match (slice(vr, nvr), slice(value, nvr)) {
                (Some(v), Some(x)) => {
                    // SAFETY: each element is NULL or NUL-terminated.
                    let values: Vec<Option<String>> = x.iter().map(|p| cstr(*p)).collect();
                    inst.set_strings(v, &values)
                }
                _ => null_arrays(inst, "fmi2SetString"),
            }
        })
    }
}

/// # Safety
/// `state` points to NULL or to a snapshot of this instance.
pub unsafe fn fmi2GetFMUstate<S: Slave>(c: Fmi2Component, state: *mut Fmi2FmuState) -> Fmi2Status {
    unsafe {
        guard::<S>(c, Func::GetFmuState, "fmi2GetFMUstate", |inst| {
            if state.is_null() {
                inst.log(Status::Error, "fmi2GetFMUstate: FMUstate pointer is NULL");
                return Status::Error;
            }
            let existing = *state as *mut Snapshot<S>;
            let snap = inst.take_snapshot();
            if !existing.is_null() {
                if !inst.owns(existing) {
                    inst.log(
                        Status::Error,
                        "fmi2GetFMUstate: *FMUstate is not a live snapshot of this instance",
                    );
                    return Status::Error;
                }
                // SAFETY: tracked snapshots are live boxes owned by this instance.
                *existing = snap;
            } else {
                let p = Box::into_raw(Box::new(snap));
                inst.track(p);
                *state = p as Fmi2FmuState;
            }
            Status::Ok
        })
    }
}

fn check_snapshot<S: Slave>(
    inst: &mut Instance<S>,
    s: Fmi2FmuState,
    fname: &str,
) -> Result<*mut Snapshot<S>, Status> {
    let p = s as *mut Snapshot<S>;
    if p.is_null() || !inst.owns(p) {
        inst.log(
            Status::Error,
            &format!("{fname}: FMUstate is NULL or not a live snapshot of this instance"),
        );
        return Err(Status::Error);
    }
    Ok(p)
}

/// # Safety
/// `state` is a snapshot of this instance.
pub unsafe fn fmi2SetFMUstate<S: Slave>(c: Fmi2Component, state: Fmi2FmuState) -> Fmi2Status {
    unsafe {
        guard::<S>(c, Func::FmuStateOther, "fmi2SetFMUstate", |inst| {
            match check_snapshot(inst, state, "fmi2SetFMUstate") {
                Ok(p) => {
                    // SAFETY: tracked, live.
                    let snap = (*p).clone();
                    inst.restore(&snap);
                    Status::Ok
                }
                Err(s) => s,
            }
        })
    }
}

/// # Safety
/// `state` points to NULL or to a snapshot of this instance.
pub unsafe fn fmi2FreeFMUstate<S: Slave>(c: Fmi2Component, state: *mut Fmi2FmuState) -> Fmi2Status {
    unsafe {
        guard::<S>(c, Func::FmuStateOther, "fmi2FreeFMUstate", |inst| {
            if state.is_null() || (*state).is_null() {
                return Status::Ok;
            }
            let p = *state as *mut Snapshot<S>;
            if !inst.untrack(p) {
                inst.log(
                    Status::Error,
                    "fmi2FreeFMUstate: not a live snapshot of this instance",
                );
                return Status::Error;
            }
            // SAFETY: it was tracked, so it is a live box of ours.
            drop(Box::from_raw(p));
            *state = ptr::null_mut();
            Status::Ok
        })
    }
}

/// # Safety
/// `state` is a snapshot of this instance and `size` is writable.
pub unsafe fn fmi2SerializedFMUstateSize<S: Slave>(
    c: Fmi2Component,
    state: Fmi2FmuState,
    size: *mut usize,
) -> Fmi2Status {
    unsafe {
        guard::<S>(
            c,
            Func::FmuStateOther,
            "fmi2SerializedFMUstateSize",
            |inst| {
                let p = match check_snapshot(inst, state, "fmi2SerializedFMUstateSize") {
                    Ok(p) => p,
                    Err(s) => return s,
                };
                if size.is_null() {
                    inst.log(Status::Error, "fmi2SerializedFMUstateSize: size is NULL");
                    return Status::Error;
                }
                *size = serialize(&*p).len();
                Status::Ok
            },
        )
    }
}

/// # Safety
/// `bytes` holds `size` writable bytes.
pub unsafe fn fmi2SerializeFMUstate<S: Slave>(
    c: Fmi2Component,
    state: Fmi2FmuState,
    bytes: *mut Fmi2Byte,
    size: usize,
) -> Fmi2Status {
    unsafe {
        guard::<S>(c, Func::FmuStateOther, "fmi2SerializeFMUstate", |inst| {
            let p = match check_snapshot(inst, state, "fmi2SerializeFMUstate") {
                Ok(p) => p,
                Err(s) => return s,
            };
            let data = serialize(&*p);
            if data.len() != size || bytes.is_null() {
                inst.log(
                    Status::Error,
                    &format!(
                        "fmi2SerializeFMUstate: buffer of {size} bytes given, {} needed",
                        data.len()
                    ),
                );
                return Status::Error;
            }
            ptr::copy_nonoverlapping(data.as_ptr(), bytes as *mut u8, size);
            Status::Ok
        })
    }
}

/// # Safety
/// `bytes` holds `size` readable bytes; `state` points to NULL or to a snapshot of this instance.
pub unsafe fn fmi2DeSerializeFMUstate<S: Slave>(
    c: Fmi2Component,
    bytes: *const Fmi2Byte,
    size: usize,
    state: *mut Fmi2FmuState,
) -> Fmi2Status {
    unsafe {
        guard::<S>(c, Func::FmuStateOther, "fmi2DeSerializeFMUstate", |inst| {
            if state.is_null() || (bytes.is_null() && size > 0) {
                inst.log(Status::Error, "fmi2DeSerializeFMUstate: NULL argument");
                return Status::Error;
            }
            let data = slice(bytes as *const u8, size).unwrap_or(&[]);
            let snap = match deserialize::<S>(data) {
                Ok(s) if s.model_exchange == inst.model_exchange => s,
                Ok(s) => {
                    let kind = |me: bool| {
                        if me {
                            "Model Exchange"
                        } else {
                            "Co-Simulation"
                        }
                    };
                    inst.log(
                        Status::Error,
                        &format!(
                            "fmi2DeSerializeFMUstate: the state is of a {} instance; this one is {}",
                            kind(s.model_exchange),
                            kind(inst.model_exchange)
                        ),
                    );
                    return Status::Error;
                }
                Err(e) => {
                    inst.log(Status::Error, &format!("fmi2DeSerializeFMUstate: {e}"));
                    return Status::Error;
                }
            };
            let existing = *state as *mut Snapshot<S>;
            if !existing.is_null() && inst.owns(existing) {
                *existing = snap;
            } else {
                let p = Box::into_raw(Box::new(snap));
                inst.track(p);
                *state = p as Fmi2FmuState;
            }
            Status::Ok
        })
    }
}

/// # Safety
/// `c` is a live instance.
pub unsafe fn fmi2GetDirectionalDerivative<S: Slave>(
    c: Fmi2Component,
    _v_unknown: *const u32,
    _n_unknown: usize,
    _v_known: *const u32,
    _n_known: usize,
    _dv_known: *const Fmi2Real,
    _dv_unknown: *mut Fmi2Real,
) -> Fmi2Status {
    unsafe {
        guard::<S>(
            c,
            Func::GetDirectionalDerivative,
            "fmi2GetDirectionalDerivative",
            |inst| {
                inst.log(
                Status::Error,
                "fmi2GetDirectionalDerivative: not provided (providesDirectionalDerivative=false)",
            );
                Status::Error
            },
        )
    }
}

/// # Safety
/// `c` is a live instance.
pub unsafe fn fmi2SetRealInputDerivatives<S: Slave>(
    c: Fmi2Component,
    _vr: *const u32,
    _nvr: usize,
    _order: *const Fmi2Integer,
    _value: *const Fmi2Real,
) -> Fmi2Status {
    unsafe {
        guard::<S>(
            c,
            Func::SetRealInputDerivatives,
            "fmi2SetRealInputDerivatives",
            |inst| {
                inst.log(Status::Error, "fmi2SetRealInputDerivatives: inputs are not interpolated (canInterpolateInputs=false)");
                Status::Error
            },
        )
    }
}

/// # Safety
/// `c` is a live instance.
pub unsafe fn fmi2GetRealOutputDerivatives<S: Slave>(
    c: Fmi2Component,
    _vr: *const u32,
    _nvr: usize,
    _order: *const Fmi2Integer,
    _value: *mut Fmi2Real,
) -> Fmi2Status {
    unsafe {
        guard::<S>(
            c,
            Func::GetRealOutputDerivatives,
            "fmi2GetRealOutputDerivatives",
            |inst| {
                inst.log(
                    Status::Error,
                    "fmi2GetRealOutputDerivatives: maxOutputDerivativeOrder is 0",
                );
                Status::Error
            },
        )
    }
}

/// # Safety
/// `c` is a live instance.
pub unsafe fn fmi2DoStep<S: Slave>(
    c: Fmi2Component,
    tc: Fmi2Real,
    h: Fmi2Real,
    _no_set_prior: Fmi2Boolean,
) -> Fmi2Status {
    unsafe { guard::<S>(c, Func::DoStep, "fmi2DoStep", |inst| inst.do_step(tc, h)) }
}

/// # Safety
/// `c` is a live instance.
pub unsafe fn fmi2CancelStep<S: Slave>(c: Fmi2Component) -> Fmi2Status {
    unsafe {
        guard::<S>(c, Func::CancelStep, "fmi2CancelStep", |inst| {
            inst.log(
                Status::Error,
                "fmi2CancelStep: steps are never asynchronous",
            );
            Status::Error
        })
    }
}

/// Status queries: `answer` writes the value, or returns None when the kind cannot be
/// answered by this getter (fmi2Discard, as the standard says).
unsafe fn status_query<S: Slave>(
    c: Fmi2Component,
    fname: &str,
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
pub unsafe fn fmi2GetStatus<S: Slave>(
    c: Fmi2Component,
    _kind: i32,
    _value: *mut Fmi2Status,
) -> Fmi2Status {
    unsafe { status_query::<S>(c, "fmi2GetStatus", |_| None) }
}

/// # Safety
/// `value` is writable.
pub unsafe fn fmi2GetRealStatus<S: Slave>(
    c: Fmi2Component,
    kind: i32,
    value: *mut Fmi2Real,
) -> Fmi2Status {
    unsafe {
        status_query::<S>(c, "fmi2GetRealStatus", |inst| {
            if kind != FMI2_LAST_SUCCESSFUL_TIME || value.is_null() {
                return None;
            }
            *value = inst.last_successful_time;
            Some(())
        })
    }
}

/// # Safety
/// `value` is writable.
pub unsafe fn fmi2GetIntegerStatus<S: Slave>(
    c: Fmi2Component,
    _kind: i32,
    _value: *mut Fmi2Integer,
) -> Fmi2Status {
    unsafe { status_query::<S>(c, "fmi2GetIntegerStatus", |_| None) }
}

/// # Safety
/// `value` is writable.
pub unsafe fn fmi2GetBooleanStatus<S: Slave>(
    c: Fmi2Component,
    kind: i32,
    value: *mut Fmi2Boolean,
) -> Fmi2Status {
    unsafe {
        status_query::<S>(c, "fmi2GetBooleanStatus", |inst| {
            if kind != FMI2_TERMINATED || value.is_null() {
                return None;
            }
            *value = if inst.terminated {
                FMI2_TRUE
            } else {
                FMI2_FALSE
            };
            Some(())
        })
    }
}

/// # Safety
/// `value` is writable.
pub unsafe fn fmi2GetStringStatus<S: Slave>(
    c: Fmi2Component,
    _kind: i32,
    _value: *mut Fmi2String,
) -> Fmi2Status {
    unsafe { status_query::<S>(c, "fmi2GetStringStatus", |_| None) }
}

// ---------------------------------------------------------------------------------------
// Model Exchange
// ---------------------------------------------------------------------------------------

/// # Safety
/// `c` is a live instance.
pub unsafe fn fmi2EnterEventMode<S: Slave>(c: Fmi2Component) -> Fmi2Status {
    unsafe {
        guard::<S>(c, Func::EnterEventMode, "fmi2EnterEventMode", |inst| {
            inst.enter_event_mode()
        })
    }
}

/// # Safety
/// `info` points to a writable fmi2EventInfo.
pub unsafe fn fmi2NewDiscreteStates<S: Slave>(
    c: Fmi2Component,
    info: *mut EventInfoC,
) -> Fmi2Status {
    unsafe {
        guard::<S>(
            c,
            Func::NewDiscreteStates,
            "fmi2NewDiscreteStates",
            |inst| {
                if info.is_null() {
                    return inst.error("fmi2NewDiscreteStates: eventInfo is NULL");
                }
                let mut e = super::instance::EventInfo::default();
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
            },
        )
    }
}

/// # Safety
/// `c` is a live instance.
pub unsafe fn fmi2EnterContinuousTimeMode<S: Slave>(c: Fmi2Component) -> Fmi2Status {
    unsafe {
        guard::<S>(
            c,
            Func::EnterContinuousTimeMode,
            "fmi2EnterContinuousTimeMode",
            |inst| inst.enter_continuous_time_mode(),
        )
    }
}

/// # Safety
/// The two flags point to writable fmi2Booleans.
pub unsafe fn fmi2CompletedIntegratorStep<S: Slave>(
    c: Fmi2Component,
    _no_set_prior: Fmi2Boolean,
    enter_event_mode: *mut Fmi2Boolean,
    terminate_simulation: *mut Fmi2Boolean,
) -> Fmi2Status {
    unsafe {
        guard::<S>(
            c,
            Func::CompletedIntegratorStep,
            "fmi2CompletedIntegratorStep",
            |inst| {
                if enter_event_mode.is_null() || terminate_simulation.is_null() {
                    return inst.error(
                    "fmi2CompletedIntegratorStep: enterEventMode or terminateSimulation is NULL",
                );
                }
                let (status, event, terminate) = inst.completed_integrator_step();
                if status == Status::Ok {
                    *enter_event_mode = i32::from(event);
                    *terminate_simulation = i32::from(terminate);
                }
                status
            },
        )
    }
}

/// # Safety
/// `c` is a live instance.
pub unsafe fn fmi2SetTime<S: Slave>(c: Fmi2Component, time: Fmi2Real) -> Fmi2Status {
    unsafe { guard::<S>(c, Func::SetTime, "fmi2SetTime", |inst| inst.set_time(time)) }
}

/// A Model Exchange array argument: NULL is allowed only for length 0.
unsafe fn me_array<'a, S: Slave>(
    inst: &mut Instance<S>,
    p: *mut Fmi2Real,
    n: usize,
    fname: &str,
) -> Option<&'a mut [f64]> {
    // SAFETY: the importer passes an array of n elements.
    let s = unsafe { slice_mut(p, n) };
    if s.is_none() {
        inst.log(
            Status::Error,
            &format!("{fname}: the array is NULL with a length of {n}"),
        );
    }
    s
}

/// # Safety
/// `x` holds `nx` elements.
pub unsafe fn fmi2SetContinuousStates<S: Slave>(
    c: Fmi2Component,
    x: *const Fmi2Real,
    nx: usize,
) -> Fmi2Status {
    unsafe {
        guard::<S>(
            c,
            Func::SetContinuousStates,
            "fmi2SetContinuousStates",
            |inst| match slice(x, nx) {
                Some(x) => inst.set_continuous_states(x),
                None => inst.error("fmi2SetContinuousStates: x is NULL with nx > 0"),
            },
        )
    }
}

/// # Safety
/// `x` holds `nx` writable elements.
pub unsafe fn fmi2GetContinuousStates<S: Slave>(
    c: Fmi2Component,
    x: *mut Fmi2Real,
    nx: usize,
) -> Fmi2Status {
    unsafe {
        guard::<S>(
            c,
            Func::GetEventIndicators,
            "fmi2GetContinuousStates",
            |inst| match me_array(inst, x, nx, "fmi2GetContinuousStates") {
                Some(x) => inst.get_continuous_states(x),
                None => Status::Error,
            },
        )
    }
}

/// # Safety
/// `dx` holds `nx` writable elements.
pub unsafe fn fmi2GetDerivatives<S: Slave>(
    c: Fmi2Component,
    dx: *mut Fmi2Real,
    nx: usize,
) -> Fmi2Status {
    unsafe {
        guard::<S>(
            c,
            Func::GetDerivatives,
            "fmi2GetDerivatives",
            |inst| match me_array(inst, dx, nx, "fmi2GetDerivatives") {
                Some(dx) => inst.get_derivatives(dx),
                None => Status::Error,
            },
        )
    }
}

/// # Safety
/// `z` holds `ni` writable elements.
pub unsafe fn fmi2GetEventIndicators<S: Slave>(
    c: Fmi2Component,
    z: *mut Fmi2Real,
    ni: usize,
) -> Fmi2Status {
    unsafe {
        guard::<S>(
            c,
            Func::GetEventIndicators,
            "fmi2GetEventIndicators",
            |inst| match me_array(inst, z, ni, "fmi2GetEventIndicators") {
                Some(z) => inst.get_event_indicators(z),
                None => Status::Error,
            },
        )
    }
}

/// # Safety
/// `x` holds `nx` writable elements.
pub unsafe fn fmi2GetNominalsOfContinuousStates<S: Slave>(
    c: Fmi2Component,
    x: *mut Fmi2Real,
    nx: usize,
) -> Fmi2Status {
    unsafe {
        guard::<S>(
            c,
            Func::GetNominalsOfContinuousStates,
            "fmi2GetNominalsOfContinuousStates",
            |inst| match me_array(inst, x, nx, "fmi2GetNominalsOfContinuousStates") {
                Some(x) => inst.get_nominals(x),
                None => Status::Error,
            },
        )
    }
}

/// Exports the 44 C functions of FMI 2.0 (Model Exchange and Co-Simulation) for a model:
/// each is a thin `#[no_mangle]` wrapper around the generic function of the same name in
/// this module. Invoke it once per library, with the model's [`Slave`] type:
/// `orca_rally_car::export_fmi2!(crate::orca::Orca);`.
#[macro_export]
macro_rules! export_fmi2 {
    ($model:ty) => {
        /// The FMI 2.0 C functions of this library (generated by `export_fmi2!`).
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub mod fmi2_exports {
            use std::ffi::c_char;
            use $crate::fmi2::types::*;

            #[no_mangle]
            pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
                $crate::fmi2::exports::fmi2GetTypesPlatform()
            }

            #[no_mangle]
            pub extern "C" fn fmi2GetVersion() -> *const c_char {
                $crate::fmi2::exports::fmi2GetVersion()
            }

            /// # Safety
            /// The arguments follow the FMI 2.0 standard (see `$crate::fmi2::exports`).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Instantiate(
                instance_name: Fmi2String,
                fmu_type: i32,
                fmu_guid: Fmi2String,
                fmu_resource_location: Fmi2String,
                functions: *const CallbackFunctions,
                _visible: Fmi2Boolean,
                logging_on: Fmi2Boolean,
            ) -> Fmi2Component {
                unsafe {
                    $crate::fmi2::exports::fmi2Instantiate::<$model>(
                        instance_name,
                        fmu_type,
                        fmu_guid,
                        fmu_resource_location,
                        functions,
                        _visible,
                        logging_on,
                    )
                }
            }

            /// # Safety
            /// The arguments follow the FMI 2.0 standard (see `$crate::fmi2::exports`).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeInstance(c: Fmi2Component) {
                unsafe { $crate::fmi2::exports::fmi2FreeInstance::<$model>(c) }
            }

            /// # Safety
            /// The arguments follow the FMI 2.0 standard (see `$crate::fmi2::exports`).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetDebugLogging(
                c: Fmi2Component,
                logging_on: Fmi2Boolean,
                n: usize,
                categories: *const Fmi2String,
            ) -> Fmi2Status {
                unsafe {
                    $crate::fmi2::exports::fmi2SetDebugLogging::<$model>(
                        c, logging_on, n, categories,
                    )
                }
            }

            /// # Safety
            /// The arguments follow the FMI 2.0 standard (see `$crate::fmi2::exports`).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetupExperiment(
                c: Fmi2Component,
                _tolerance_defined: Fmi2Boolean,
                _tolerance: Fmi2Real,
                start_time: Fmi2Real,
                stop_time_defined: Fmi2Boolean,
                stop_time: Fmi2Real,
            ) -> Fmi2Status {
                unsafe {
                    $crate::fmi2::exports::fmi2SetupExperiment::<$model>(
                        c,
                        _tolerance_defined,
                        _tolerance,
                        start_time,
                        stop_time_defined,
                        stop_time,
                    )
                }
            }

            /// # Safety
            /// The arguments follow the FMI 2.0 standard (see `$crate::fmi2::exports`).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterInitializationMode(c: Fmi2Component) -> Fmi2Status {
                unsafe { $crate::fmi2::exports::fmi2EnterInitializationMode::<$model>(c) }
            }

            /// # Safety
            /// The arguments follow the FMI 2.0 standard (see `$crate::fmi2::exports`).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2ExitInitializationMode(c: Fmi2Component) -> Fmi2Status {
                unsafe { $crate::fmi2::exports::fmi2ExitInitializationMode::<$model>(c) }
            }

            /// # Safety
            /// The arguments follow the FMI 2.0 standard (see `$crate::fmi2::exports`).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Terminate(c: Fmi2Component) -> Fmi2Status {
                unsafe { $crate::fmi2::exports::fmi2Terminate::<$model>(c) }
            }

            /// # Safety
            /// The arguments follow the FMI 2.0 standard (see `$crate::fmi2::exports`).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Reset(c: Fmi2Component) -> Fmi2Status {
                unsafe { $crate::fmi2::exports::fmi2Reset::<$model>(c) }
            }

            /// # Safety
            /// The arguments follow the FMI 2.0 standard (see `$crate::fmi2::exports`).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetReal(
                c: Fmi2Component,
                vr: *const u32,
                nvr: usize,
                value: *mut Fmi2Real,
            ) -> Fmi2Status {
                unsafe { $crate::fmi2::exports::fmi2GetReal::<$model>(c, vr, nvr, value) }
            }

            /// # Safety
            /// The arguments follow the FMI 2.0 standard (see `$crate::fmi2::exports`).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetInteger(
                c: Fmi2Component,
                vr: *const u32,
                nvr: usize,
                value: *mut Fmi2Integer,
            ) -> Fmi2Status {
                unsafe { $crate::fmi2::exports::fmi2GetInteger::<$model>(c, vr, nvr, value) }
            }

            /// # Safety
            /// The arguments follow the FMI 2.0 standard (see `$crate::fmi2::exports`).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBoolean(
                c: Fmi2Component,
                vr: *const u32,
                nvr: usize,
                value: *mut Fmi2Boolean,
            ) -> Fmi2Status {
                unsafe { $crate::fmi2::exports::fmi2GetBoolean::<$model>(c, vr, nvr, value) }
            }

            /// # Safety
            /// The arguments follow the FMI 2.0 standard (see `$crate::fmi2::exports`).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetString(
                c: Fmi2Component,
                vr: *const u32,
                nvr: usize,
                value: *mut Fmi2String,
            ) -> Fmi2Status {
                unsafe { $crate::fmi2::exports::fmi2GetString::<$model>(c, vr, nvr, value) }
            }

            /// # Safety
            /// The arguments follow the FMI 2.0 standard (see `$crate::fmi2::exports`).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetReal(
                c: Fmi2Component,
                vr: *const u32,
                nvr: usize,
                value: *const Fmi2Real,
            ) -> Fmi2Status {
                unsafe { $crate::fmi2::exports::fmi2SetReal::<$model>(c, vr, nvr, value) }
            }

            /// # Safety
            /// The arguments follow the FMI 2.0 standard (see `$crate::fmi2::exports`).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetInteger(
                c: Fmi2Component,
                vr: *const u32,
                nvr: usize,
                value: *const Fmi2Integer,
            ) -> Fmi2Status {
                unsafe { $crate::fmi2::exports::fmi2SetInteger::<$model>(c, vr, nvr, value) }
            }

            /// # Safety
            /// The arguments follow the FMI 2.0 standard (see `$crate::fmi2::exports`).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetBoolean(
                c: Fmi2Component,
                vr: *const u32,
                nvr: usize,
                value: *const Fmi2Boolean,
            ) -> Fmi2Status {
                unsafe { $crate::fmi2::exports::fmi2SetBoolean::<$model>(c, vr, nvr, value) }
            }

            /// # Safety
            /// The arguments follow the FMI 2.0 standard (see `$crate::fmi2::exports`).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetString(
                c: Fmi2Component,
                vr: *const u32,
                nvr: usize,
                value: *const Fmi2String,
            ) -> Fmi2Status {
                unsafe { $crate::fmi2::exports::fmi2SetString::<$model>(c, vr, nvr, value) }
            }

            /// # Safety
            /// The arguments follow the FMI 2.0 standard (see `$crate::fmi2::exports`).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetFMUstate(
                c: Fmi2Component,
                state: *mut Fmi2FmuState,
            ) -> Fmi2Status {
                unsafe { $crate::fmi2::exports::fmi2GetFMUstate::<$model>(c, state) }
            }

            /// # Safety
            /// The arguments follow the FMI 2.0 standard (see `$crate::fmi2::exports`).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetFMUstate(
                c: Fmi2Component,
                state: Fmi2FmuState,
            ) -> Fmi2Status {
                unsafe { $crate::fmi2::exports::fmi2SetFMUstate::<$model>(c, state) }
            }

            /// # Safety
            /// The arguments follow the FMI 2.0 standard (see `$crate::fmi2::exports`).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeFMUstate(
                c: Fmi2Component,
                state: *mut Fmi2FmuState,
            ) -> Fmi2Status {
                unsafe { $crate::fmi2::exports::fmi2FreeFMUstate::<$model>(c, state) }
            }

            /// # Safety
            /// The arguments follow the FMI 2.0 standard (see `$crate::fmi2::exports`).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
                c: Fmi2Component,
                state: Fmi2FmuState,
                size: *mut usize,
            ) -> Fmi2Status {
                unsafe {
                    $crate::fmi2::exports::fmi2SerializedFMUstateSize::<$model>(c, state, size)
                }
            }

            /// # Safety
            /// The arguments follow the FMI 2.0 standard (see `$crate::fmi2::exports`).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializeFMUstate(
                c: Fmi2Component,
                state: Fmi2FmuState,
                bytes: *mut Fmi2Byte,
                size: usize,
            ) -> Fmi2Status {
                unsafe {
                    $crate::fmi2::exports::fmi2SerializeFMUstate::<$model>(c, state, bytes, size)
                }
            }

            /// # Safety
            /// The arguments follow the FMI 2.0 standard (see `$crate::fmi2::exports`).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
                c: Fmi2Component,
                bytes: *const Fmi2Byte,
                size: usize,
                state: *mut Fmi2FmuState,
            ) -> Fmi2Status {
                unsafe {
                    $crate::fmi2::exports::fmi2DeSerializeFMUstate::<$model>(c, bytes, size, state)
                }
            }

            /// # Safety
            /// The arguments follow the FMI 2.0 standard (see `$crate::fmi2::exports`).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
                c: Fmi2Component,
                _v_unknown: *const u32,
                _n_unknown: usize,
                _v_known: *const u32,
                _n_known: usize,
                _dv_known: *const Fmi2Real,
                _dv_unknown: *mut Fmi2Real,
            ) -> Fmi2Status {
                unsafe {
                    $crate::fmi2::exports::fmi2GetDirectionalDerivative::<$model>(
                        c,
                        _v_unknown,
                        _n_unknown,
                        _v_known,
                        _n_known,
                        _dv_known,
                        _dv_unknown,
                    )
                }
            }

            /// # Safety
            /// The arguments follow the FMI 2.0 standard (see `$crate::fmi2::exports`).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
                c: Fmi2Component,
                _vr: *const u32,
                _nvr: usize,
                _order: *const Fmi2Integer,
                _value: *const Fmi2Real,
            ) -> Fmi2Status {
                unsafe {
                    $crate::fmi2::exports::fmi2SetRealInputDerivatives::<$model>(
                        c, _vr, _nvr, _order, _value,
                    )
                }
            }

            /// # Safety
            /// The arguments follow the FMI 2.0 standard (see `$crate::fmi2::exports`).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
                c: Fmi2Component,
                _vr: *const u32,
                _nvr: usize,
                _order: *const Fmi2Integer,
                _value: *mut Fmi2Real,
            ) -> Fmi2Status {
                unsafe {
                    $crate::fmi2::exports::fmi2GetRealOutputDerivatives::<$model>(
                        c, _vr, _nvr, _order, _value,
                    )
                }
            }

            /// # Safety
            /// The arguments follow the FMI 2.0 standard (see `$crate::fmi2::exports`).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2DoStep(
                c: Fmi2Component,
                tc: Fmi2Real,
                h: Fmi2Real,
                _no_set_prior: Fmi2Boolean,
            ) -> Fmi2Status {
                unsafe { $crate::fmi2::exports::fmi2DoStep::<$model>(c, tc, h, _no_set_prior) }
            }

            /// # Safety
            /// The arguments follow the FMI 2.0 standard (see `$crate::fmi2::exports`).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2CancelStep(c: Fmi2Component) -> Fmi2Status {
                unsafe { $crate::fmi2::exports::fmi2CancelStep::<$model>(c) }
            }

            /// # Safety
            /// The arguments follow the FMI 2.0 standard (see `$crate::fmi2::exports`).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStatus(
                c: Fmi2Component,
                _kind: i32,
                _value: *mut Fmi2Status,
            ) -> Fmi2Status {
                unsafe { $crate::fmi2::exports::fmi2GetStatus::<$model>(c, _kind, _value) }
            }

            /// # Safety
            /// The arguments follow the FMI 2.0 standard (see `$crate::fmi2::exports`).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealStatus(
                c: Fmi2Component,
                kind: i32,
                value: *mut Fmi2Real,
            ) -> Fmi2Status {
                unsafe { $crate::fmi2::exports::fmi2GetRealStatus::<$model>(c, kind, value) }
            }

            /// # Safety
            /// The arguments follow the FMI 2.0 standard (see `$crate::fmi2::exports`).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetIntegerStatus(
                c: Fmi2Component,
                _kind: i32,
                _value: *mut Fmi2Integer,
            ) -> Fmi2Status {
                unsafe { $crate::fmi2::exports::fmi2GetIntegerStatus::<$model>(c, _kind, _value) }
            }

            /// # Safety
            /// The arguments follow the FMI 2.0 standard (see `$crate::fmi2::exports`).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBooleanStatus(
                c: Fmi2Component,
                kind: i32,
                value: *mut Fmi2Boolean,
            ) -> Fmi2Status {
                unsafe { $crate::fmi2::exports::fmi2GetBooleanStatus::<$model>(c, kind, value) }
            }

            /// # Safety
            /// The arguments follow the FMI 2.0 standard (see `$crate::fmi2::exports`).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStringStatus(
                c: Fmi2Component,
                _kind: i32,
                _value: *mut Fmi2String,
            ) -> Fmi2Status {
                unsafe { $crate::fmi2::exports::fmi2GetStringStatus::<$model>(c, _kind, _value) }
            }

            /// # Safety
            /// The arguments follow the FMI 2.0 standard (see `$crate::fmi2::exports`).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterEventMode(c: Fmi2Component) -> Fmi2Status {
                unsafe { $crate::fmi2::exports::fmi2EnterEventMode::<$model>(c) }
            }

            /// # Safety
            /// The arguments follow the FMI 2.0 standard (see `$crate::fmi2::exports`).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2NewDiscreteStates(
                c: Fmi2Component,
                info: *mut EventInfoC,
            ) -> Fmi2Status {
                unsafe { $crate::fmi2::exports::fmi2NewDiscreteStates::<$model>(c, info) }
            }

            /// # Safety
            /// The arguments follow the FMI 2.0 standard (see `$crate::fmi2::exports`).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: Fmi2Component) -> Fmi2Status {
                unsafe { $crate::fmi2::exports::fmi2EnterContinuousTimeMode::<$model>(c) }
            }

            /// # Safety
            /// The arguments follow the FMI 2.0 standard (see `$crate::fmi2::exports`).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
                c: Fmi2Component,
                _no_set_prior: Fmi2Boolean,
                enter_event_mode: *mut Fmi2Boolean,
                terminate_simulation: *mut Fmi2Boolean,
            ) -> Fmi2Status {
                unsafe {
                    $crate::fmi2::exports::fmi2CompletedIntegratorStep::<$model>(
                        c,
                        _no_set_prior,
                        enter_event_mode,
                        terminate_simulation,
                    )
                }
            }

            /// # Safety
            /// The arguments follow the FMI 2.0 standard (see `$crate::fmi2::exports`).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetTime(c: Fmi2Component, time: Fmi2Real) -> Fmi2Status {
                unsafe { $crate::fmi2::exports::fmi2SetTime::<$model>(c, time) }
            }

            /// # Safety
            /// The arguments follow the FMI 2.0 standard (see `$crate::fmi2::exports`).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetContinuousStates(
                c: Fmi2Component,
                x: *const Fmi2Real,
                nx: usize,
            ) -> Fmi2Status {
                unsafe { $crate::fmi2::exports::fmi2SetContinuousStates::<$model>(c, x, nx) }
            }

            /// # Safety
            /// The arguments follow the FMI 2.0 standard (see `$crate::fmi2::exports`).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetContinuousStates(
                c: Fmi2Component,
                x: *mut Fmi2Real,
                nx: usize,
            ) -> Fmi2Status {
                unsafe { $crate::fmi2::exports::fmi2GetContinuousStates::<$model>(c, x, nx) }
            }

            /// # Safety
            /// The arguments follow the FMI 2.0 standard (see `$crate::fmi2::exports`).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetDerivatives(
                c: Fmi2Component,
                dx: *mut Fmi2Real,
                nx: usize,
            ) -> Fmi2Status {
                unsafe { $crate::fmi2::exports::fmi2GetDerivatives::<$model>(c, dx, nx) }
            }

            /// # Safety
            /// The arguments follow the FMI 2.0 standard (see `$crate::fmi2::exports`).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetEventIndicators(
                c: Fmi2Component,
                z: *mut Fmi2Real,
                ni: usize,
            ) -> Fmi2Status {
                unsafe { $crate::fmi2::exports::fmi2GetEventIndicators::<$model>(c, z, ni) }
            }

            /// # Safety
            /// The arguments follow the FMI 2.0 standard (see `$crate::fmi2::exports`).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(
                c: Fmi2Component,
                x: *mut Fmi2Real,
                nx: usize,
            ) -> Fmi2Status {
                unsafe {
                    $crate::fmi2::exports::fmi2GetNominalsOfContinuousStates::<$model>(c, x, nx)
                }
            }
        }
    };
}

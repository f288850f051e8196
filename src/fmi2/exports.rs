//! The 44 C functions of FMI 2.0 Model Exchange and Co-Simulation, and nothing else. Each converts pointers,
//! then runs the safe method of `Instance` inside one wrapper (`guard`) that checks the
//! instance pointer, catches panics so none crosses the boundary, and applies the state
//! transition of the returned status. All `unsafe` of the FMU lives in this folder.

use super::instance::{deserialize, serialize, Instance, LogSink, Snapshot};
use super::slave::Slave;
use super::state::{Func, State};
use super::types::*;
use super::vars::BaseType;
use crate::orca::Orca;
use std::ffi::{c_char, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::ptr;

type Inst = Instance<Orca>;
type Snap = Snapshot<Orca>;

fn panic_text(p: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = p.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = p.downcast_ref::<String>() {
        s.clone()
    } else {
        "unknown panic".to_string()
    }
}

/// Runs `f` on the instance behind `c`, never letting a panic escape.
///
/// # Safety
/// `c` must be NULL or a pointer returned by `fmi2Instantiate` and not yet freed.
unsafe fn guard(c: Fmi2Component, f: impl FnOnce(&mut Inst) -> Status) -> Fmi2Status {
    if c.is_null() {
        return Status::Error as i32;
    }
    // SAFETY: the caller guarantees `c` came from fmi2Instantiate.
    let inst = unsafe { &mut *(c as *mut Inst) };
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
    match catch_unwind(AssertUnwindSafe(|| f(inst))) {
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
unsafe fn slice<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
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

unsafe fn cstr(p: *const c_char) -> Option<String> {
    if p.is_null() {
        None
    } else {
        // SAFETY: a non-NULL fmi2String is NUL-terminated.
        Some(unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
    }
}

#[no_mangle]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

#[no_mangle]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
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
            Some(g) if g == Orca::GUID => {}
            Some(g) => {
                return fail(
                    &name,
                    &format!("fmi2Instantiate: wrong GUID {g} (expected {})", Orca::GUID),
                )
            }
            None => return fail(&name, "fmi2Instantiate: fmuGUID is NULL"),
        }
        let cname = CString::new(name).unwrap_or_default();
        let mut inst: Inst = Instance::new(cname, LogSink::C { logger, env }, logging_on != 0);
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
#[no_mangle]
pub unsafe extern "C" fn fmi2FreeInstance(c: Fmi2Component) {
    if c.is_null() {
        return;
    }
    let _ = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: `c` came from fmi2Instantiate and ownership returns here.
        let mut inst = unsafe { Box::from_raw(c as *mut Inst) };
        let _ = inst.check(Func::FreeInstance, "fmi2FreeInstance");
        for s in inst.live_snapshots() {
            // SAFETY: every tracked snapshot was created by Box::into_raw and not yet freed.
            drop(unsafe { Box::from_raw(s) });
        }
    }));
}

/// # Safety
/// `categories` holds `n` NUL-terminated strings when `n > 0`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetDebugLogging(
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
        guard(c, |inst| match names {
            Some(names) => inst.set_debug_logging(logging_on != 0, &names),
            None => {
                inst.log(
                    Status::Error,
                    "fmi2SetDebugLogging: categories is NULL but nCategories > 0",
                );
                Status::Error
            }
        })
    }
}

/// # Safety
/// `c` is a live instance.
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
        guard(c, |inst| {
            inst.setup_experiment(start_time, (stop_time_defined != 0).then_some(stop_time))
        })
    }
}

/// # Safety
/// `c` is a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: Fmi2Component) -> Fmi2Status {
    unsafe { guard(c, |inst| inst.enter_initialization_mode()) }
}

/// # Safety
/// `c` is a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: Fmi2Component) -> Fmi2Status {
    unsafe { guard(c, |inst| inst.exit_initialization_mode()) }
}

/// # Safety
/// `c` is a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi2Terminate(c: Fmi2Component) -> Fmi2Status {
    unsafe { guard(c, |inst| inst.terminate()) }
}

/// # Safety
/// `c` is a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi2Reset(c: Fmi2Component) -> Fmi2Status {
    unsafe { guard(c, |inst| inst.reset()) }
}

fn null_arrays(inst: &mut Inst, fname: &str) -> Status {
    inst.log(
        Status::Error,
        &format!("{fname}: vr or value is NULL with nvr > 0"),
    );
    Status::Error
}

/// # Safety
/// `vr` and `value` hold `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetReal(
    c: Fmi2Component,
    vr: *const u32,
    nvr: usize,
    value: *mut Fmi2Real,
) -> Fmi2Status {
    unsafe {
        guard(c, |inst| match (slice(vr, nvr), slice_mut(value, nvr)) {
            (Some(v), Some(out)) => {
                let status =
                    inst.get_values(BaseType::Real, v, out, "fmi2GetReal", |s, r| s.get_real(r));
                // A non-finite value is never reported with fmi2OK.
                match out.iter().position(|x| !x.is_finite()) {
                    Some(k) if status == Status::Ok => {
                        let name = Orca::info(BaseType::Real, v[k]).map_or("?", |i| i.name);
                        inst.error(&format!(
                            "fmi2GetReal: \"{name}\" (vr {}) is {}; the model state is invalid",
                            v[k], out[k]
                        ))
                    }
                    _ => status,
                }
            }
            _ => null_arrays(inst, "fmi2GetReal"),
        })
    }
}

/// # Safety
/// `vr` and `value` hold `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetInteger(
    c: Fmi2Component,
    vr: *const u32,
    nvr: usize,
    value: *mut Fmi2Integer,
) -> Fmi2Status {
    unsafe {
        guard(c, |inst| match (slice(vr, nvr), slice_mut(value, nvr)) {
            (Some(v), Some(out)) => {
                inst.get_values(BaseType::Integer, v, out, "fmi2GetInteger", |s, r| {
                    s.get_integer(r)
                })
            }
            _ => null_arrays(inst, "fmi2GetInteger"),
        })
    }
}

/// # Safety
/// `vr` and `value` hold `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: Fmi2Component,
    vr: *const u32,
    nvr: usize,
    value: *mut Fmi2Boolean,
) -> Fmi2Status {
    unsafe {
        guard(c, |inst| match (slice(vr, nvr), slice_mut(value, nvr)) {
            (Some(v), Some(out)) => {
                inst.get_values(BaseType::Boolean, v, out, "fmi2GetBoolean", |s, r| {
                    s.get_boolean(r).map(i32::from)
                })
            }
            _ => null_arrays(inst, "fmi2GetBoolean"),
        })
    }
}

/// String variables (the file names of measured tables); pointers stay valid until the next
/// call on the instance.
///
/// # Safety
/// `vr` and `value` hold `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetString(
    c: Fmi2Component,
    vr: *const u32,
    nvr: usize,
    value: *mut Fmi2String,
) -> Fmi2Status {
    unsafe {
        guard(c, |inst| match (slice(vr, nvr), slice_mut(value, nvr)) {
            (Some(v), Some(out)) => inst.get_strings(v, out),
            _ => null_arrays(inst, "fmi2GetString"),
        })
    }
}

/// # Safety
/// `vr` and `value` hold `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetReal(
    c: Fmi2Component,
    vr: *const u32,
    nvr: usize,
    value: *const Fmi2Real,
) -> Fmi2Status {
    unsafe {
        guard(c, |inst| match (slice(vr, nvr), slice(value, nvr)) {
            (Some(v), Some(x)) => inst.set_values(
                BaseType::Real,
                v,
                x,
                "fmi2SetReal",
                |x| x,
                |s, r, x| s.set_real(r, x),
            ),
            _ => null_arrays(inst, "fmi2SetReal"),
        })
    }
}

/// # Safety
/// `vr` and `value` hold `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetInteger(
    c: Fmi2Component,
    vr: *const u32,
    nvr: usize,
    value: *const Fmi2Integer,
) -> Fmi2Status {
    unsafe {
        guard(c, |inst| match (slice(vr, nvr), slice(value, nvr)) {
            (Some(v), Some(x)) => inst.set_values(
                BaseType::Integer,
                v,
                x,
                "fmi2SetInteger",
                f64::from,
                |s, r, x| s.set_integer(r, x),
            ),
            _ => null_arrays(inst, "fmi2SetInteger"),
        })
    }
}

/// # Safety
/// `vr` and `value` hold `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: Fmi2Component,
    vr: *const u32,
    nvr: usize,
    value: *const Fmi2Boolean,
) -> Fmi2Status {
    unsafe {
        guard(c, |inst| match (slice(vr, nvr), slice(value, nvr)) {
            (Some(v), Some(x)) => inst.set_values(
                BaseType::Boolean,
                v,
                x,
                "fmi2SetBoolean",
                |_| 0.0,
                |s, r, x| s.set_boolean(r, x != 0),
            ),
            _ => null_arrays(inst, "fmi2SetBoolean"),
        })
    }
}

/// # Safety
/// `vr` and `value` hold `nvr` elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetString(
    c: Fmi2Component,
    vr: *const u32,
    nvr: usize,
    value: *const Fmi2String,
) -> Fmi2Status {
    unsafe {
        guard(c, |inst| match (slice(vr, nvr), slice(value, nvr)) {
            (Some(v), Some(x)) => {
                // SAFETY: each element is NULL or NUL-terminated.
                let values: Vec<Option<String>> = x.iter().map(|p| cstr(*p)).collect();
                inst.set_strings(v, &values)
            }
            _ => null_arrays(inst, "fmi2SetString"),
        })
    }
}

/// # Safety
/// `state` points to NULL or to a snapshot of this instance.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetFMUstate(c: Fmi2Component, state: *mut Fmi2FmuState) -> Fmi2Status {
    unsafe {
        guard(c, |inst| {
            if let Err(s) = inst.check(Func::GetFmuState, "fmi2GetFMUstate") {
                return s;
            }
            if state.is_null() {
                inst.log(Status::Error, "fmi2GetFMUstate: FMUstate pointer is NULL");
                return Status::Error;
            }
            let existing = *state as *mut Snap;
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

fn check_snapshot(inst: &mut Inst, s: Fmi2FmuState, fname: &str) -> Result<*mut Snap, Status> {
    let p = s as *mut Snap;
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
#[no_mangle]
pub unsafe extern "C" fn fmi2SetFMUstate(c: Fmi2Component, state: Fmi2FmuState) -> Fmi2Status {
    unsafe {
        guard(c, |inst| {
            if let Err(s) = inst.check(Func::FmuStateOther, "fmi2SetFMUstate") {
                return s;
            }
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
#[no_mangle]
pub unsafe extern "C" fn fmi2FreeFMUstate(
    c: Fmi2Component,
    state: *mut Fmi2FmuState,
) -> Fmi2Status {
    unsafe {
        guard(c, |inst| {
            if let Err(s) = inst.check(Func::FmuStateOther, "fmi2FreeFMUstate") {
                return s;
            }
            if state.is_null() || (*state).is_null() {
                return Status::Ok;
            }
            let p = *state as *mut Snap;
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
#[no_mangle]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: Fmi2Component,
    state: Fmi2FmuState,
    size: *mut usize,
) -> Fmi2Status {
    unsafe {
        guard(c, |inst| {
            if let Err(s) = inst.check(Func::FmuStateOther, "fmi2SerializedFMUstateSize") {
                return s;
            }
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
        })
    }
}

/// # Safety
/// `bytes` holds `size` writable bytes.
#[no_mangle]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: Fmi2Component,
    state: Fmi2FmuState,
    bytes: *mut Fmi2Byte,
    size: usize,
) -> Fmi2Status {
    unsafe {
        guard(c, |inst| {
            if let Err(s) = inst.check(Func::FmuStateOther, "fmi2SerializeFMUstate") {
                return s;
            }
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
#[no_mangle]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: Fmi2Component,
    bytes: *const Fmi2Byte,
    size: usize,
    state: *mut Fmi2FmuState,
) -> Fmi2Status {
    unsafe {
        guard(c, |inst| {
            if let Err(s) = inst.check(Func::FmuStateOther, "fmi2DeSerializeFMUstate") {
                return s;
            }
            if state.is_null() || (bytes.is_null() && size > 0) {
                inst.log(Status::Error, "fmi2DeSerializeFMUstate: NULL argument");
                return Status::Error;
            }
            let data = slice(bytes as *const u8, size).unwrap_or(&[]);
            let snap = match deserialize::<Orca>(data) {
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
            let existing = *state as *mut Snap;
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
        guard(c, |inst| {
            if let Err(s) = inst.check(
                Func::GetDirectionalDerivative,
                "fmi2GetDirectionalDerivative",
            ) {
                return s;
            }
            inst.log(
                Status::Error,
                "fmi2GetDirectionalDerivative: not provided (providesDirectionalDerivative=false)",
            );
            Status::Error
        })
    }
}

/// # Safety
/// `c` is a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: Fmi2Component,
    _vr: *const u32,
    _nvr: usize,
    _order: *const Fmi2Integer,
    _value: *const Fmi2Real,
) -> Fmi2Status {
    unsafe {
        guard(c, |inst| {
            if let Err(s) = inst.check(Func::SetRealInputDerivatives, "fmi2SetRealInputDerivatives")
            {
                return s;
            }
            inst.log(Status::Error, "fmi2SetRealInputDerivatives: inputs are not interpolated (canInterpolateInputs=false)");
            Status::Error
        })
    }
}

/// # Safety
/// `c` is a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: Fmi2Component,
    _vr: *const u32,
    _nvr: usize,
    _order: *const Fmi2Integer,
    _value: *mut Fmi2Real,
) -> Fmi2Status {
    unsafe {
        guard(c, |inst| {
            if let Err(s) = inst.check(
                Func::GetRealOutputDerivatives,
                "fmi2GetRealOutputDerivatives",
            ) {
                return s;
            }
            inst.log(
                Status::Error,
                "fmi2GetRealOutputDerivatives: maxOutputDerivativeOrder is 0",
            );
            Status::Error
        })
    }
}

/// # Safety
/// `c` is a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi2DoStep(
    c: Fmi2Component,
    tc: Fmi2Real,
    h: Fmi2Real,
    _no_set_prior: Fmi2Boolean,
) -> Fmi2Status {
    unsafe { guard(c, |inst| inst.do_step(tc, h)) }
}

/// # Safety
/// `c` is a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi2CancelStep(c: Fmi2Component) -> Fmi2Status {
    unsafe {
        guard(c, |inst| {
            if let Err(s) = inst.check(Func::CancelStep, "fmi2CancelStep") {
                return s;
            }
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
unsafe fn status_query(
    c: Fmi2Component,
    fname: &str,
    answer: impl FnOnce(&Inst) -> Option<()>,
) -> Fmi2Status {
    unsafe {
        guard(c, |inst| {
            if let Err(s) = inst.check(Func::GetStatus, fname) {
                return s;
            }
            match answer(inst) {
                Some(()) => Status::Ok,
                None => {
                    inst.log(
                        Status::Discard,
                        &format!("{fname}: this status kind is not available"),
                    );
                    Status::Discard
                }
            }
        })
    }
}

/// # Safety
/// `value` is writable.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetStatus(
    c: Fmi2Component,
    _kind: i32,
    _value: *mut Fmi2Status,
) -> Fmi2Status {
    unsafe { status_query(c, "fmi2GetStatus", |_| None) }
}

/// # Safety
/// `value` is writable.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealStatus(
    c: Fmi2Component,
    kind: i32,
    value: *mut Fmi2Real,
) -> Fmi2Status {
    unsafe {
        status_query(c, "fmi2GetRealStatus", |inst| {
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
#[no_mangle]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: Fmi2Component,
    _kind: i32,
    _value: *mut Fmi2Integer,
) -> Fmi2Status {
    unsafe { status_query(c, "fmi2GetIntegerStatus", |_| None) }
}

/// # Safety
/// `value` is writable.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: Fmi2Component,
    kind: i32,
    value: *mut Fmi2Boolean,
) -> Fmi2Status {
    unsafe {
        status_query(c, "fmi2GetBooleanStatus", |inst| {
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
#[no_mangle]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: Fmi2Component,
    _kind: i32,
    _value: *mut Fmi2String,
) -> Fmi2Status {
    unsafe { status_query(c, "fmi2GetStringStatus", |_| None) }
}

// ---------------------------------------------------------------------------------------
// Model Exchange
// ---------------------------------------------------------------------------------------

/// # Safety
/// `c` is a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi2EnterEventMode(c: Fmi2Component) -> Fmi2Status {
    unsafe { guard(c, |inst| inst.enter_event_mode()) }
}

/// # Safety
/// `info` points to a writable fmi2EventInfo.
#[no_mangle]
pub unsafe extern "C" fn fmi2NewDiscreteStates(
    c: Fmi2Component,
    info: *mut EventInfoC,
) -> Fmi2Status {
    unsafe {
        guard(c, |inst| {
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
        })
    }
}

/// # Safety
/// `c` is a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: Fmi2Component) -> Fmi2Status {
    unsafe { guard(c, |inst| inst.enter_continuous_time_mode()) }
}

/// # Safety
/// The two flags point to writable fmi2Booleans.
#[no_mangle]
pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
    c: Fmi2Component,
    _no_set_prior: Fmi2Boolean,
    enter_event_mode: *mut Fmi2Boolean,
    terminate_simulation: *mut Fmi2Boolean,
) -> Fmi2Status {
    unsafe {
        guard(c, |inst| {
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
        })
    }
}

/// # Safety
/// `c` is a live instance.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetTime(c: Fmi2Component, time: Fmi2Real) -> Fmi2Status {
    unsafe { guard(c, |inst| inst.set_time(time)) }
}

/// A Model Exchange array argument: NULL is allowed only for length 0.
unsafe fn me_array<'a>(
    inst: &mut Inst,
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
#[no_mangle]
pub unsafe extern "C" fn fmi2SetContinuousStates(
    c: Fmi2Component,
    x: *const Fmi2Real,
    nx: usize,
) -> Fmi2Status {
    unsafe {
        guard(c, |inst| match slice(x, nx) {
            Some(x) => inst.set_continuous_states(x),
            None => inst.error("fmi2SetContinuousStates: x is NULL with nx > 0"),
        })
    }
}

/// # Safety
/// `x` holds `nx` writable elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetContinuousStates(
    c: Fmi2Component,
    x: *mut Fmi2Real,
    nx: usize,
) -> Fmi2Status {
    unsafe {
        guard(c, |inst| {
            match me_array(inst, x, nx, "fmi2GetContinuousStates") {
                Some(x) => inst.get_continuous_states(x),
                None => Status::Error,
            }
        })
    }
}

/// # Safety
/// `dx` holds `nx` writable elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetDerivatives(
    c: Fmi2Component,
    dx: *mut Fmi2Real,
    nx: usize,
) -> Fmi2Status {
    unsafe {
        guard(c, |inst| {
            match me_array(inst, dx, nx, "fmi2GetDerivatives") {
                Some(dx) => inst.get_derivatives(dx),
                None => Status::Error,
            }
        })
    }
}

/// # Safety
/// `z` holds `ni` writable elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetEventIndicators(
    c: Fmi2Component,
    z: *mut Fmi2Real,
    ni: usize,
) -> Fmi2Status {
    unsafe {
        guard(c, |inst| {
            match me_array(inst, z, ni, "fmi2GetEventIndicators") {
                Some(z) => inst.get_event_indicators(z),
                None => Status::Error,
            }
        })
    }
}

/// # Safety
/// `x` holds `nx` writable elements.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(
    c: Fmi2Component,
    x: *mut Fmi2Real,
    nx: usize,
) -> Fmi2Status {
    unsafe {
        guard(c, |inst| {
            match me_array(inst, x, nx, "fmi2GetNominalsOfContinuousStates") {
                Some(x) => inst.get_nominals(x),
                None => Status::Error,
            }
        })
    }
}

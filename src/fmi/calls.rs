//! The C calls FMI 2.0 and FMI 3.0 make in the same way, written once over C pointers:
//! lifecycle, typed getters and setters (FMI 3.0 translates its value references first),
//! FMU states and the Model Exchange arrays. Each takes the C function's name last, which
//! the export tables fill in, so every message names the function the importer called.

use super::ffi::{cstr, guard, slice, slice_mut, FmiBool};
use super::fmu_state::{deserialize, serialize, Snapshot};
use super::instance::Instance;
use super::model::FmuModel;
use super::state::Func;
use super::status::Status;
use super::vars::BaseType;
use std::ffi::{c_char, c_void};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::ptr;

type C = *mut c_void;

/// # Safety
/// `c` is NULL or a live instance; it must not be used afterwards.
pub unsafe fn free_instance<S: FmuModel>(c: C, fname: &'static str) {
    if c.is_null() {
        return;
    }
    let _ = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: `c` came from instantiation and ownership returns here.
        let mut inst = unsafe { Box::from_raw(c as *mut Instance<S>) };
        inst.call = fname;
        let _ = inst.check(Func::FreeInstance, fname);
        for s in inst.live_snapshots() {
            // SAFETY: every tracked snapshot was created by Box::into_raw and not yet freed.
            drop(unsafe { Box::from_raw(s) });
        }
    }));
}

/// # Safety
/// `categories` holds `n` NUL-terminated strings when `n > 0`.
pub unsafe fn set_debug_logging<S: FmuModel>(
    c: C,
    logging_on: impl FmiBool,
    n: usize,
    categories: *const *const c_char,
    fname: &'static str,
) -> i32 {
    // SAFETY: see the function contract.
    let names: Option<Vec<String>> = unsafe { slice(categories, n) }.map(|cs| {
        cs.iter()
            .map(|&p| unsafe { cstr(p) }.unwrap_or_else(|| "(NULL)".into()))
            .collect()
    });
    unsafe {
        guard::<S>(c, Func::SetDebugLogging, fname, |inst| match names {
            Some(names) => inst.set_debug_logging(logging_on.truth(), &names),
            None => inst.error(&format!("{fname}: categories is NULL but nCategories > 0")),
        })
    }
}

macro_rules! instance_calls {
    ($($name:ident => $func:ident, $method:ident;)*) => {
        $(
            /// # Safety
            /// `c` is a live instance.
            pub unsafe fn $name<S: FmuModel>(c: C, fname: &'static str) -> i32 {
                unsafe { guard::<S>(c, Func::$func, fname, |inst| inst.$method()) }
            }
        )*
    };
}

instance_calls! {
    enter_initialization_mode => EnterInitializationMode, enter_initialization_mode;
    exit_initialization_mode => ExitInitializationMode, exit_initialization_mode;
    terminate => Terminate, terminate;
    reset => Reset, reset;
    enter_event_mode => EnterEventMode, enter_event_mode;
    enter_continuous_time_mode => EnterContinuousTimeMode, enter_continuous_time_mode;
}

fn null_arrays<S: FmuModel>(inst: &mut Instance<S>, fname: &str) -> Status {
    inst.error(&format!("{fname}: vr or value is NULL with nvr > 0"))
}

/// # Safety
/// `vr` and `value` hold `nvr` elements.
pub unsafe fn get_real<S: FmuModel>(
    c: C,
    vr: *const u32,
    nvr: usize,
    value: *mut f64,
    fname: &'static str,
) -> i32 {
    unsafe {
        guard::<S>(c, Func::Get, fname, |inst| {
            let (Some(v), Some(out)) = (slice(vr, nvr), slice_mut(value, nvr)) else {
                return null_arrays(inst, fname);
            };
            let status = inst.get_values(BaseType::Real, v, out, fname, |s, r| s.get_real(r));
            // A non-finite value is never reported with OK.
            match out.iter().position(|x| !x.is_finite()) {
                Some(k) if status == Status::Ok => {
                    let name = S::info(BaseType::Real, v[k]).map_or("?", |i| i.name);
                    let shown = inst.shown_vr(BaseType::Real, v[k]);
                    inst.error(&format!(
                        "{fname}: \"{name}\" (vr {shown}) is {}; the model state is invalid",
                        out[k]
                    ))
                }
                _ => status,
            }
        })
    }
}

/// Getters and setters of one base type: the value-reference and value arrays (NULL only
/// when empty), then the instance's typed read or write.
macro_rules! typed_calls {
    ($($name:ident($t:ty) => $func:ident, $slice:ident, |$inst:ident, $v:ident, $x:ident| $body:expr;)*) => {
        $(
            /// # Safety
            /// `vr` and `value` hold `nvr` elements.
            pub unsafe fn $name<S: FmuModel>(
                c: C,
                vr: *const u32,
                nvr: usize,
                value: $t,
                fname: &'static str,
            ) -> i32 {
                unsafe {
                    guard::<S>(c, Func::$func, fname, |$inst| {
                        match (slice(vr, nvr), $slice(value, nvr)) {
                            (Some($v), Some($x)) => $body,
                            _ => null_arrays($inst, fname),
                        }
                    })
                }
            }
        )*
    };
}

typed_calls! {
    get_integer(*mut i32) => Get, slice_mut, |inst, v, out| {
        inst.get_values(BaseType::Integer, v, out, inst.call, |s, r| s.get_integer(r))
    };
    get_boolean(*mut impl FmiBool) => Get, slice_mut, |inst, v, out| {
        inst.get_values(BaseType::Boolean, v, out, inst.call, |s, r| s.get_boolean(r).map(FmiBool::of))
    };
    set_real(*const f64) => Set, slice, |inst, v, x| {
        inst.set_values(BaseType::Real, v, x, inst.call, |x| x, |s, r, x| s.set_real(r, x))
    };
    set_integer(*const i32) => Set, slice, |inst, v, x| {
        inst.set_values(BaseType::Integer, v, x, inst.call, f64::from, |s, r, x| s.set_integer(r, x))
    };
    set_boolean(*const impl FmiBool) => Set, slice, |inst, v, x| {
        inst.set_values(BaseType::Boolean, v, x, inst.call, |_| 0.0, |s, r, x| s.set_boolean(r, x.truth()))
    };
    // String variables (the file names of measured tables); the pointers read stay valid
    // until the next call on the instance.
    get_string(*mut *const c_char) => Get, slice_mut, |inst, v, out| inst.get_strings(v, out);
    set_string(*const *const c_char) => Set, slice, |inst, v, x| {
        // SAFETY: each element is NULL or NUL-terminated.
        let values: Vec<Option<String>> = x.iter().map(|p| cstr(*p)).collect();
        inst.set_strings(v, &values)
    };
}

/// # Safety
/// `state` points to NULL or to a snapshot of this instance.
pub unsafe fn get_fmu_state<S: FmuModel>(c: C, state: *mut C, fname: &'static str) -> i32 {
    unsafe {
        guard::<S>(c, Func::GetFmuState, fname, |inst| {
            if state.is_null() {
                return inst.error(&format!("{fname}: FMUstate pointer is NULL"));
            }
            let existing = *state as *mut Snapshot<S>;
            let snap = inst.take_snapshot();
            if !existing.is_null() {
                if !inst.owns(existing) {
                    return inst.error(&format!(
                        "{fname}: *FMUstate is not a live snapshot of this instance"
                    ));
                }
                // SAFETY: tracked snapshots are live boxes owned by this instance.
                *existing = snap;
            } else {
                let p = Box::into_raw(Box::new(snap));
                inst.track(p);
                *state = p as C;
            }
            Status::Ok
        })
    }
}

/// Calls `f` with the instance and the snapshot `s`, once `s` is known to be a live
/// snapshot of this instance; an error names the call otherwise.
///
/// # Safety
/// `c` came from instantiation.
unsafe fn with_snapshot<S: FmuModel>(
    c: C,
    s: C,
    fname: &'static str,
    f: impl FnOnce(&mut Instance<S>, &Snapshot<S>) -> Status,
) -> i32 {
    unsafe {
        guard::<S>(c, Func::FmuStateOther, fname, |inst| {
            let p = s as *mut Snapshot<S>;
            if p.is_null() || !inst.owns(p) {
                return inst.error(&format!(
                    "{fname}: FMUstate is NULL or not a live snapshot of this instance"
                ));
            }
            // SAFETY: tracked snapshots are live boxes of this instance, apart from it.
            f(inst, &*p)
        })
    }
}

/// # Safety
/// `state` is a snapshot of this instance.
pub unsafe fn set_fmu_state<S: FmuModel>(c: C, state: C, fname: &'static str) -> i32 {
    unsafe {
        with_snapshot::<S>(c, state, fname, |inst, snap| {
            let snap = snap.clone();
            inst.restore(&snap);
            Status::Ok
        })
    }
}

/// # Safety
/// `state` points to NULL or to a snapshot of this instance.
pub unsafe fn free_fmu_state<S: FmuModel>(c: C, state: *mut C, fname: &'static str) -> i32 {
    unsafe {
        guard::<S>(c, Func::FmuStateOther, fname, |inst| {
            if state.is_null() || (*state).is_null() {
                return Status::Ok;
            }
            let p = *state as *mut Snapshot<S>;
            if !inst.untrack(p) {
                return inst.error(&format!("{fname}: not a live snapshot of this instance"));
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
pub unsafe fn serialized_fmu_state_size<S: FmuModel>(
    c: C,
    state: C,
    size: *mut usize,
    fname: &'static str,
) -> i32 {
    unsafe {
        with_snapshot::<S>(c, state, fname, |inst, p| {
            if size.is_null() {
                return inst.error(&format!("{fname}: size is NULL"));
            }
            *size = serialize(p).len();
            Status::Ok
        })
    }
}

/// # Safety
/// `bytes` holds `size` writable bytes (of either standard's byte type).
pub unsafe fn serialize_fmu_state<S: FmuModel>(
    c: C,
    state: C,
    bytes: *mut impl Sized,
    size: usize,
    fname: &'static str,
) -> i32 {
    unsafe {
        with_snapshot::<S>(c, state, fname, |inst, p| {
            let data = serialize(p);
            if data.len() != size || bytes.is_null() {
                return inst.error(&format!(
                    "{fname}: buffer of {size} bytes given, {} needed",
                    data.len()
                ));
            }
            ptr::copy_nonoverlapping(data.as_ptr(), bytes as *mut u8, size);
            Status::Ok
        })
    }
}

/// # Safety
/// `bytes` holds `size` readable bytes; `state` points to NULL or to a snapshot of this instance.
pub unsafe fn deserialize_fmu_state<S: FmuModel>(
    c: C,
    bytes: *const impl Sized,
    size: usize,
    state: *mut C,
    fname: &'static str,
) -> i32 {
    unsafe {
        guard::<S>(c, Func::FmuStateOther, fname, |inst| {
            if state.is_null() || (bytes.is_null() && size > 0) {
                return inst.error(&format!("{fname}: NULL argument"));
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
                    return inst.error(&format!(
                        "{fname}: the state is of a {} instance; this one is {}",
                        kind(s.model_exchange),
                        kind(inst.model_exchange)
                    ));
                }
                Err(e) => return inst.error(&format!("{fname}: {e}")),
            };
            let existing = *state as *mut Snapshot<S>;
            if !existing.is_null() && inst.owns(existing) {
                *existing = snap;
            } else {
                let p = Box::into_raw(Box::new(snap));
                inst.track(p);
                *state = p as C;
            }
            Status::Ok
        })
    }
}

/// # Safety
/// The two flags point to writable booleans of the standard.
pub unsafe fn completed_integrator_step<S: FmuModel>(
    c: C,
    _no_set_prior: impl FmiBool,
    enter_event_mode: *mut impl FmiBool,
    terminate_simulation: *mut impl FmiBool,
    fname: &'static str,
) -> i32 {
    unsafe {
        guard::<S>(c, Func::CompletedIntegratorStep, fname, |inst| {
            if enter_event_mode.is_null() || terminate_simulation.is_null() {
                return inst.error(&format!(
                    "{fname}: enterEventMode or terminateSimulation is NULL"
                ));
            }
            let (status, event, terminate) = inst.completed_integrator_step();
            if status == Status::Ok {
                *enter_event_mode = FmiBool::of(event);
                *terminate_simulation = FmiBool::of(terminate);
            }
            status
        })
    }
}

/// # Safety
/// `c` is a live instance.
pub unsafe fn set_time<S: FmuModel>(c: C, time: f64, fname: &'static str) -> i32 {
    unsafe { guard::<S>(c, Func::SetTime, fname, |inst| inst.set_time(time)) }
}

/// # Safety
/// `x` holds `nx` elements.
pub unsafe fn set_continuous_states<S: FmuModel>(
    c: C,
    x: *const f64,
    nx: usize,
    fname: &'static str,
) -> i32 {
    unsafe {
        guard::<S>(c, Func::SetContinuousStates, fname, |inst| {
            match slice(x, nx) {
                Some(x) => inst.set_continuous_states(x),
                None => inst.error(&format!("{fname}: x is NULL with nx > 0")),
            }
        })
    }
}

/// The Model Exchange arrays the model writes (NULL only when empty), each of its length.
macro_rules! model_arrays {
    ($($name:ident => $func:ident, $method:ident;)*) => {
        $(
            /// # Safety
            /// The array holds `n` writable elements.
            pub unsafe fn $name<S: FmuModel>(c: C, x: *mut f64, n: usize, fname: &'static str) -> i32 {
                unsafe {
                    guard::<S>(c, Func::$func, fname, |inst| match slice_mut(x, n) {
                        Some(x) => inst.$method(x),
                        None => inst.error(&format!("{fname}: the array is NULL with a length of {n}")),
                    })
                }
            }
        )*
    };
}

model_arrays! {
    get_continuous_states => GetEventIndicators, get_continuous_states;
    get_derivatives => GetDerivatives, get_derivatives;
    get_event_indicators => GetEventIndicators, get_event_indicators;
    get_nominals_of_continuous_states => GetNominalsOfContinuousStates, get_nominals;
}

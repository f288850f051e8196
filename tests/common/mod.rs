//! A minimal FMI 2.0 importer over the built shared library, shared by the C-ABI tests and
//! the benchmark, on the C types of `fmi-sys` (the one copy the FMU and orca-opt use too).
//! The logger here is a plain (non-variadic) C function: the FMU always calls it with the
//! format "%s" and one string argument, which the x86-64 System V ABI passes exactly like a
//! sixth fixed argument.
#![allow(dead_code, unused_imports)]

pub mod answers;

/// The six criteria the FMU reports, in the order of its objective outputs.
pub const CRITERIA: [&str; 6] = [
    "objective.peak_pitch",
    "objective.peak_az",
    "objective.std_az",
    "objective.max_std_Fz",
    "objective.az_wk_rms",
    "objective.vdv",
];

/// Runs 1.6 s in one step after `prepare` (with `resources` as the resource folder); the
/// criteria.
pub fn criteria_after(fmu: &Fmu, resources: Option<&str>, prepare: impl Fn(&Inst)) -> [f64; 6] {
    let i = Inst::new(fmu, resources);
    prepare(&i);
    i.init(Some(1.6));
    assert_eq!(i.step(0.0, 1.6), 0, "{:?}", i.messages());
    CRITERIA.map(|n| i.get(n))
}

/// The largest relative deviation of `a` from `b`: infinite where either is not a finite
/// number or the lengths differ, so that a NaN never passes as no deviation.
pub fn largest_deviation(a: &[f64], b: &[f64]) -> f64 {
    if a.len() != b.len() {
        return f64::INFINITY;
    }
    a.iter()
        .zip(b)
        .map(|(x, y)| {
            if x.is_finite() && y.is_finite() {
                let d = (x - y).abs() / y.abs();
                if d.is_nan() {
                    0.0 // both zero
                } else {
                    d
                }
            } else {
                f64::INFINITY
            }
        })
        .fold(0.0, f64::max)
}

/// The number in environment variable `name` (a test's size, a fuzzer's seed), or `default`
/// when it is unset or not a number of that type.
pub fn env_or<T: std::str::FromStr>(name: &str, default: T) -> T {
    std::env::var(name)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

/// The FMI 2.0 states the fuzzers' models reach (Co-Simulation and Model Exchange, the
/// standard's sections 4.2.4 and 3.2.3): instantiated, initialisation mode, step complete,
/// step failed, event mode, continuous-time mode, terminated, error.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum St {
    I,
    Im,
    Sc,
    Sf,
    Em,
    Ct,
    T,
    E,
}

/// A standard's state table as data, for the fuzzers' models of it: the states in column
/// order and, per group of calls, a row with `x` where those calls are legal.
pub struct StateTable<S: 'static> {
    pub states: &'static [S],
    pub rows: &'static [(&'static [&'static str], &'static str)],
}

impl<S: PartialEq> StateTable<S> {
    /// Whether call `op` is legal in state `s` (an op the table does not name is a defect of
    /// the test: it panics).
    pub fn legal(&self, op: &str, s: &S) -> bool {
        let row = self
            .rows
            .iter()
            .find(|(ops, _)| ops.contains(&op))
            .unwrap_or_else(|| panic!("unknown op {op}"))
            .1;
        let k = self
            .states
            .iter()
            .position(|x| x == s)
            .expect("a state of the table");
        row.as_bytes()[k] == b'x'
    }
}

use libloading::{Library, Symbol};
use std::ffi::{c_char, c_void, CStr, CString};
use std::path::PathBuf;
use std::ptr;
use std::sync::Mutex;

pub use fmi_sys::fmi2::CallbackFunctions as Callbacks;
pub use fmi_sys::fmi2::Component as Comp;

/// Callbacks with the recording [`logger`] and `log` as the environment.
pub fn callbacks(log: &LogRecord) -> Callbacks {
    type Fixed = unsafe extern "C" fn(
        *mut c_void,
        *const c_char,
        i32,
        *const c_char,
        *const c_char,
        *const c_char,
    );
    let fixed: Fixed = logger;
    Callbacks {
        // SAFETY: the FMU calls the logger only as logger(env, name, status, category, "%s",
        // text); on x86-64 System V a variadic call passes these six arguments in the same
        // registers as a call to this six-argument function.
        logger: Some(unsafe { std::mem::transmute::<Fixed, fmi_sys::fmi2::Logger>(fixed) }),
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: log as *const LogRecord as *mut c_void,
    }
}

/// One logger call: instance name, status, category, format, text, name pointer.
pub type LogLine = (String, i32, String, String, String, usize);

/// What the logger received.
#[derive(Default)]
pub struct LogRecord {
    pub lines: Mutex<Vec<LogLine>>,
}

pub unsafe extern "C" fn logger(
    env: *mut c_void,
    name: *const c_char,
    status: i32,
    category: *const c_char,
    format: *const c_char,
    arg: *const c_char,
) {
    let rec = unsafe { &*(env as *const LogRecord) };
    let s = |p: *const c_char| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned();
    rec.lines.lock().unwrap().push((
        s(name),
        status,
        s(category),
        s(format),
        s(arg),
        name as usize,
    ));
}

pub fn library_path() -> PathBuf {
    let exe = std::env::current_exe().unwrap();
    let dir = exe.parent().unwrap();
    for cand in [
        dir.join("liborca_rally_car.so"),
        dir.parent().unwrap().join("liborca_rally_car.so"),
    ] {
        if cand.exists() {
            return cand;
        }
    }
    panic!("liborca_rally_car.so not found next to {}", exe.display());
}

pub struct Fmu {
    pub lib: Library,
    pub guid: CString,
}

/// Resolves one exported function.
pub fn sym<T: Copy>(fmu: &Fmu, name: &str) -> T {
    // SAFETY: the caller names the type of the FMI 2.0 function.
    let s: Symbol<T> = unsafe { fmu.lib.get(name.as_bytes()) }.unwrap();
    *s
}

#[macro_export]
macro_rules! f {
    ($fmu:expr, $name:literal, $ty:ty) => {
        $crate::common::sym::<$ty>(&$fmu, $name)
    };
}

pub use fmi_sys::fmi2::{
    ComponentFn as CompFn, DeSerializeFmuStateFn as DeserFn, DoStepFn,
    FreeFmuStateFn as FreeStateFn, GetBooleanStatusFn as BoolStatusFn,
    GetDirectionalDerivativeFn as DirFn, GetFmuStateFn as GetStateFn, GetIntegerFn as GetIntFn,
    GetRealFn, GetRealOutputDerivativesFn as OutDerFn, GetRealStatusFn as RealStatusFn,
    GetStringFn, InstantiateFn, SerializeFmuStateFn as SerFn, SerializedFmuStateSizeFn as SizeFn,
    SetDebugLoggingFn as DebugFn, SetFmuStateFn as SetStateFn, SetIntegerFn as IntFn,
    SetIntegerFn as SetIntFn, SetRealFn, SetRealInputDerivativesFn as InDerFn,
    SetupExperimentFn as SetupFn,
};
pub use fmi_sys::fmi2::{DISCARD, ERROR, OK};
/// Value references from the generated table (the same numbers as modelDescription.xml).
pub fn vr(name: &str) -> u32 {
    orca_rally_car::variables::by_name(name)
        .unwrap_or_else(|| panic!("{name}"))
        .vr
}

impl Fmu {
    pub fn load() -> Fmu {
        Fmu::load_from(&library_path())
    }

    /// Another build of the model's library (the benchmark's side-by-side baseline).
    pub fn load_from(path: &std::path::Path) -> Fmu {
        let lib =
            unsafe { Library::new(path) }.unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        Fmu {
            lib,
            guid: CString::new(orca_rally_car::variables::GUID).unwrap(),
        }
    }
}

pub struct Inst<'a> {
    pub fmu: &'a Fmu,
    pub c: Comp,
    _cb: Box<Callbacks>,
    pub log: Box<LogRecord>,
}

impl<'a> Inst<'a> {
    pub fn new(fmu: &'a Fmu, resource: Option<&str>) -> Inst<'a> {
        Inst::of_type(fmu, resource, 1)
    }

    /// An instance with the parameter `name` set to `value`, initialised for 1.6 s and
    /// run to `until` in steps of `h`.
    pub fn running(fmu: &'a Fmu, (name, value): (&str, f64), h: f64, until: f64) -> Inst<'a> {
        let i = Inst::new(fmu, None);
        assert_eq!(i.set(name, value), OK);
        i.init(Some(1.6));
        i.run(h, until);
        i
    }

    /// A Model Exchange instance.
    pub fn model_exchange(fmu: &'a Fmu) -> Inst<'a> {
        Inst::of_type(fmu, None, 0)
    }

    fn of_type(fmu: &'a Fmu, resource: Option<&str>, fmu_type: i32) -> Inst<'a> {
        let log = Box::new(LogRecord::default());
        let cb = Box::new(callbacks(&log));
        let name = CString::new("test instance").unwrap();
        let res = resource.map(|r| CString::new(r).unwrap());
        let inst = f!(fmu, "fmi2Instantiate", InstantiateFn);
        let c = unsafe {
            inst(
                name.as_ptr(),
                fmu_type,
                fmu.guid.as_ptr(),
                res.as_ref().map_or(ptr::null(), |r| r.as_ptr()),
                &*cb,
                0,
                0,
            )
        };
        assert!(
            !c.is_null(),
            "instantiate failed: {:?}",
            log.lines.lock().unwrap()
        );
        Inst {
            fmu,
            c,
            _cb: cb,
            log,
        }
    }

    pub fn setup(&self, stop: Option<f64>) -> i32 {
        unsafe {
            f!(self.fmu, "fmi2SetupExperiment", SetupFn)(
                self.c,
                0,
                0.0,
                0.0,
                i32::from(stop.is_some()),
                stop.unwrap_or(0.0),
            )
        }
    }
    pub fn call(&self, name: &str) -> i32 {
        let s: Symbol<CompFn> = unsafe { self.fmu.lib.get(name.as_bytes()) }.unwrap();
        unsafe { s(self.c) }
    }
    pub fn init(&self, stop: Option<f64>) {
        assert_eq!(self.setup(stop), OK);
        assert_eq!(self.call("fmi2EnterInitializationMode"), OK);
        assert_eq!(self.call("fmi2ExitInitializationMode"), OK);
    }
    pub fn set(&self, name: &str, v: f64) -> i32 {
        unsafe { f!(self.fmu, "fmi2SetReal", SetRealFn)(self.c, &vr(name), 1, &v) }
    }
    /// Sets the prototype's parameters (the first calibration, docs/MODEL.md §14), so that
    /// a test of the prototype's figures holds whatever the start values are.
    pub fn first_calibration(&self) {
        for (name, v) in orca_rally_car::variables::first_calibration() {
            assert_eq!(self.set(name, v), OK, "{name}");
        }
    }
    pub fn set_str(&self, name: &str, v: &str) -> i32 {
        use fmi_sys::fmi2::SetStringFn as SetStrFn;
        let text = CString::new(v).unwrap();
        let p = text.as_ptr();
        unsafe { f!(self.fmu, "fmi2SetString", SetStrFn)(self.c, &vr(name), 1, &p) }
    }
    pub fn set_int(&self, name: &str, v: i32) -> i32 {
        unsafe { f!(self.fmu, "fmi2SetInteger", SetIntFn)(self.c, &vr(name), 1, &v) }
    }
    pub fn get(&self, name: &str) -> f64 {
        let mut v = f64::NAN;
        assert_eq!(
            unsafe { f!(self.fmu, "fmi2GetReal", GetRealFn)(self.c, &vr(name), 1, &mut v) },
            OK,
            "get {name}"
        );
        v
    }
    pub fn get_int(&self, name: &str) -> i32 {
        let mut v = 0;
        assert_eq!(
            unsafe { f!(self.fmu, "fmi2GetInteger", GetIntFn)(self.c, &vr(name), 1, &mut v) },
            OK,
            "get {name}"
        );
        v
    }
    pub fn step(&self, t: f64, h: f64) -> i32 {
        unsafe { f!(self.fmu, "fmi2DoStep", DoStepFn)(self.c, t, h, 1) }
    }
    /// Runs to `stop` in steps of `h` computed as start + k h.
    pub fn run(&self, h: f64, stop: f64) {
        // Resolved once, as an importer does (a lookup per step would be timed too).
        let do_step = f!(self.fmu, "fmi2DoStep", DoStepFn);
        let n = (stop / h).round() as u64;
        for k in 0..n {
            let t = k as f64 * h;
            let next = if k + 1 == n { stop } else { (k + 1) as f64 * h };
            assert_eq!(
                unsafe { do_step(self.c, t, next - t, 1) },
                OK,
                "step at {t}"
            );
        }
    }
    pub fn objectives(&self) -> [f64; 6] {
        [
            "objective.peak_pitch",
            "objective.peak_az",
            "objective.std_az",
            "objective.std_Fz_front",
            "objective.std_Fz_rear",
            "body.z",
        ]
        .map(|n| self.get(n))
    }
    /// fmi2GetFMUstate into a new snapshot.
    pub fn get_state(&self) -> *mut c_void {
        let mut s: *mut c_void = ptr::null_mut();
        assert_eq!(
            unsafe { sym::<GetStateFn>(self.fmu, "fmi2GetFMUstate")(self.c, &mut s) },
            0
        );
        s
    }

    /// fmi2SerializedFMUstateSize then fmi2SerializeFMUstate.
    pub fn serialize(&self, s: *mut c_void) -> Vec<u8> {
        let mut size = 0usize;
        assert_eq!(
            unsafe { sym::<SizeFn>(self.fmu, "fmi2SerializedFMUstateSize")(self.c, s, &mut size) },
            0
        );
        let mut buf = vec![0u8; size];
        assert_eq!(
            unsafe {
                sym::<SerFn>(self.fmu, "fmi2SerializeFMUstate")(
                    self.c,
                    s,
                    buf.as_mut_ptr() as *mut c_char,
                    size,
                )
            },
            0
        );
        buf
    }

    /// fmi2DeSerializeFMUstate into a new snapshot, then fmi2SetFMUstate; returns the snapshot.
    pub fn restore(&self, bytes: &[u8]) -> *mut c_void {
        let mut s: *mut c_void = ptr::null_mut();
        assert_eq!(
            unsafe {
                sym::<DeserFn>(self.fmu, "fmi2DeSerializeFMUstate")(
                    self.c,
                    bytes.as_ptr() as *const c_char,
                    bytes.len(),
                    &mut s,
                )
            },
            0
        );
        assert_eq!(
            unsafe { sym::<SetStateFn>(self.fmu, "fmi2SetFMUstate")(self.c, s) },
            0
        );
        s
    }

    pub fn messages(&self) -> Vec<String> {
        self.log
            .lines
            .lock()
            .unwrap()
            .iter()
            .map(|l| l.4.clone())
            .collect()
    }
}

impl Drop for Inst<'_> {
    fn drop(&mut self) {
        unsafe { f!(self.fmu, "fmi2FreeInstance", fmi_sys::fmi2::FreeInstanceFn)(self.c) };
    }
}

/// The fuzz tests' seeded xorshift generator (a fixed, documented sequence per seed).
pub struct Rng(pub u64);

impl Rng {
    pub fn next(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }
    pub fn below(&mut self, n: u64) -> u64 {
        self.next() % n
    }
    pub fn pick<T: Copy>(&mut self, v: &[T]) -> T {
        v[self.below(v.len() as u64) as usize]
    }
}

/// A fresh scratch folder `name` for this test binary (its process id in the name), empty.
pub fn scratch(name: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("orca-fmu-test-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Initialisation of an instance `prepare`d with bad data is refused with fmi2Error and
/// messages that contain every needle; the instance is usable after fmi2Reset (the defaults
/// run to 1.6 s), and is returned after that run.
pub fn refused_at_init<'a>(fmu: &'a Fmu, prepare: impl Fn(&Inst), needles: &[&str]) -> Inst<'a> {
    let i = Inst::new(fmu, None);
    prepare(&i);
    assert_eq!(i.setup(Some(1.6)), OK);
    assert_eq!(i.call("fmi2EnterInitializationMode"), OK);
    assert_eq!(i.call("fmi2ExitInitializationMode"), ERROR, "{needles:?}");
    let messages = i.messages().join("\n");
    for n in needles {
        assert!(messages.contains(n), "{n:?} missing in {messages}");
    }
    assert_eq!(i.call("fmi2Reset"), OK);
    i.init(Some(1.6));
    assert_eq!(i.step(0.0, 1.6), OK);
    i
}

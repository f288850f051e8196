//! The FMU's FMI 3.0 library through its C ABI, as an importer sees it (the binary packed in
//! `OrcaRallyCar-fmi3.fmu`, loaded with libloading): exactly the 75 functions of the
//! standard's `fmi3Functions.h` are exported; the state tables of Co-Simulation and Model
//! Exchange are walked cell by cell against the standard's "Allowed Function Calls" (FMI
//! 3.0, sections 2.3, 3.2 and 4.2); the functions it does not offer say why, in every state;
//! bad values are refused and change nothing; a seeded fuzzer over the `fmi3*` calls never
//! crashes, reports no non-finite value with fmi3OK, and a reset instance then gives the
//! reference run bit for bit. `FMI3_CYCLES` (the valgrind stage of scripts/test.sh) sets how
//! many life cycles `life_cycles` runs.

use fmi_import::{FmiVersion, ModelDescription};
use libloading::Library;
use std::ffi::{c_char, c_void, CStr, CString};
use std::path::PathBuf;
use std::ptr;
use std::sync::{Mutex, OnceLock};

type Inst = *mut c_void;
const OK: i32 = 0;
const ERROR: i32 = 3;

/// The 75 functions of FMI 3.0's `fmi3Functions.h` (modelica/fmi-standard, v3.0).
const FMI3_FUNCTIONS: [&str; 75] = [
    "fmi3ActivateModelPartition",
    "fmi3CompletedIntegratorStep",
    "fmi3DeserializeFMUState",
    "fmi3DoStep",
    "fmi3EnterConfigurationMode",
    "fmi3EnterContinuousTimeMode",
    "fmi3EnterEventMode",
    "fmi3EnterInitializationMode",
    "fmi3EnterStepMode",
    "fmi3EvaluateDiscreteStates",
    "fmi3ExitConfigurationMode",
    "fmi3ExitInitializationMode",
    "fmi3FreeFMUState",
    "fmi3FreeInstance",
    "fmi3GetAdjointDerivative",
    "fmi3GetBinary",
    "fmi3GetBoolean",
    "fmi3GetClock",
    "fmi3GetContinuousStateDerivatives",
    "fmi3GetContinuousStates",
    "fmi3GetDirectionalDerivative",
    "fmi3GetEventIndicators",
    "fmi3GetFMUState",
    "fmi3GetFloat32",
    "fmi3GetFloat64",
    "fmi3GetInt16",
    "fmi3GetInt32",
    "fmi3GetInt64",
    "fmi3GetInt8",
    "fmi3GetIntervalDecimal",
    "fmi3GetIntervalFraction",
    "fmi3GetNominalsOfContinuousStates",
    "fmi3GetNumberOfContinuousStates",
    "fmi3GetNumberOfEventIndicators",
    "fmi3GetNumberOfVariableDependencies",
    "fmi3GetOutputDerivatives",
    "fmi3GetShiftDecimal",
    "fmi3GetShiftFraction",
    "fmi3GetString",
    "fmi3GetUInt16",
    "fmi3GetUInt32",
    "fmi3GetUInt64",
    "fmi3GetUInt8",
    "fmi3GetVariableDependencies",
    "fmi3GetVersion",
    "fmi3InstantiateCoSimulation",
    "fmi3InstantiateModelExchange",
    "fmi3InstantiateScheduledExecution",
    "fmi3Reset",
    "fmi3SerializeFMUState",
    "fmi3SerializedFMUStateSize",
    "fmi3SetBinary",
    "fmi3SetBoolean",
    "fmi3SetClock",
    "fmi3SetContinuousStates",
    "fmi3SetDebugLogging",
    "fmi3SetFMUState",
    "fmi3SetFloat32",
    "fmi3SetFloat64",
    "fmi3SetInt16",
    "fmi3SetInt32",
    "fmi3SetInt64",
    "fmi3SetInt8",
    "fmi3SetIntervalDecimal",
    "fmi3SetIntervalFraction",
    "fmi3SetShiftDecimal",
    "fmi3SetShiftFraction",
    "fmi3SetString",
    "fmi3SetTime",
    "fmi3SetUInt16",
    "fmi3SetUInt32",
    "fmi3SetUInt64",
    "fmi3SetUInt8",
    "fmi3Terminate",
    "fmi3UpdateDiscreteStates",
];

struct Lib {
    lib: Library,
    md: ModelDescription,
    so: PathBuf,
    _unpacked: fmi_import::UnpackedFmu,
}

fn lib() -> &'static Lib {
    static LIB: OnceLock<Lib> = OnceLock::new();
    LIB.get_or_init(|| {
        let dir = std::env::temp_dir().join(format!("orca-fmi3-abi-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let fmu = dir.join("OrcaRallyCar-fmi3.fmu");
        orca_optimiser::orca::embedded::write_fmu3(&fmu).unwrap();
        let unpacked = fmi_import::unpack(&fmu).unwrap();
        let _ = std::fs::remove_dir_all(&dir);
        let md = ModelDescription::parse(
            &std::fs::read_to_string(unpacked.model_description_path()).unwrap(),
        )
        .unwrap();
        let so = unpacked.binary_path(FmiVersion::V3, &md.model_identifier);
        // SAFETY: the FMU's own library, whose initialisers are plain Rust statics.
        let lib = unsafe { Library::new(&so) }.unwrap();
        Lib {
            lib,
            md,
            so,
            _unpacked: unpacked,
        }
    })
}

/// A function of the library as the C type `T`.
fn f<T: Copy>(name: &str) -> T {
    // SAFETY: each caller names the standard's function with its standard signature.
    unsafe { *lib().lib.get::<T>(name.as_bytes()).unwrap() }
}

fn vr(name: &str) -> u32 {
    lib().md.variable(name).unwrap().value_reference
}

/// What the logger received, per instance.
#[derive(Default)]
struct Log(Mutex<Vec<(i32, String)>>);

unsafe extern "C" fn logger(
    env: *mut c_void,
    status: i32,
    _cat: *const c_char,
    msg: *const c_char,
) {
    let log = unsafe { &*(env as *const Log) };
    let text = unsafe { CStr::from_ptr(msg) }
        .to_string_lossy()
        .into_owned();
    log.0.lock().unwrap().push((status, text));
}

type Logger = unsafe extern "C" fn(*mut c_void, i32, *const c_char, *const c_char);

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Kind {
    Cs,
    Me,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum St {
    Instantiated,
    InitializationMode,
    StepMode,
    EventMode,
    ContinuousTimeMode,
    Terminated,
}

/// One instance with its log (boxed, so the environment pointer stays put).
struct I {
    c: Inst,
    log: Box<Log>,
}

impl Drop for I {
    fn drop(&mut self) {
        unsafe { f::<unsafe extern "C" fn(Inst)>("fmi3FreeInstance")(self.c) };
    }
}

impl I {
    fn new(kind: Kind) -> I {
        let log = Box::new(Log::default());
        let name = CString::new("abi3").unwrap();
        let token = CString::new(lib().md.guid.clone()).unwrap();
        let env = &*log as *const Log as *mut c_void;
        let c = unsafe {
            match kind {
                Kind::Cs => f::<
                    unsafe extern "C" fn(
                        *const c_char,
                        *const c_char,
                        *const c_char,
                        bool,
                        bool,
                        bool,
                        bool,
                        *const u32,
                        usize,
                        *mut c_void,
                        Option<Logger>,
                        *const c_void,
                    ) -> Inst,
                >("fmi3InstantiateCoSimulation")(
                    name.as_ptr(),
                    token.as_ptr(),
                    ptr::null(),
                    false,
                    false,
                    false,
                    false,
                    ptr::null(),
                    0,
                    env,
                    Some(logger),
                    ptr::null(),
                ),
                Kind::Me => f::<
                    unsafe extern "C" fn(
                        *const c_char,
                        *const c_char,
                        *const c_char,
                        bool,
                        bool,
                        *mut c_void,
                        Option<Logger>,
                    ) -> Inst,
                >("fmi3InstantiateModelExchange")(
                    name.as_ptr(),
                    token.as_ptr(),
                    ptr::null(),
                    false,
                    false,
                    env,
                    Some(logger),
                ),
            }
        };
        assert!(
            !c.is_null(),
            "instantiation failed: {:?}",
            log.0.lock().unwrap()
        );
        I { c, log }
    }

    fn last_log(&self) -> String {
        self.log
            .0
            .lock()
            .unwrap()
            .last()
            .map(|l| l.1.clone())
            .unwrap_or_default()
    }

    fn clear_log(&self) {
        self.log.0.lock().unwrap().clear();
    }

    fn call0(&self, name: &str) -> i32 {
        unsafe { f::<unsafe extern "C" fn(Inst) -> i32>(name)(self.c) }
    }

    fn enter_init(&self, stop: f64) -> i32 {
        unsafe {
            f::<unsafe extern "C" fn(Inst, bool, f64, f64, bool, f64) -> i32>(
                "fmi3EnterInitializationMode",
            )(self.c, false, 0.0, 0.0, true, stop)
        }
    }

    fn set_f64(&self, vrs: &[u32], v: &[f64]) -> i32 {
        unsafe {
            f::<unsafe extern "C" fn(Inst, *const u32, usize, *const f64, usize) -> i32>(
                "fmi3SetFloat64",
            )(self.c, vrs.as_ptr(), vrs.len(), v.as_ptr(), v.len())
        }
    }

    fn get_f64(&self, vrs: &[u32]) -> (i32, Vec<f64>) {
        let mut v = vec![f64::NAN; vrs.len()];
        let s = unsafe {
            f::<unsafe extern "C" fn(Inst, *const u32, usize, *mut f64, usize) -> i32>(
                "fmi3GetFloat64",
            )(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr(), v.len())
        };
        (s, v)
    }

    /// (status, eventHandlingNeeded, terminateSimulation, earlyReturn, lastSuccessfulTime)
    fn do_step(&self, t: f64, h: f64) -> (i32, bool, bool, bool, f64) {
        let (mut e, mut term, mut early, mut last) = (false, false, false, f64::NAN);
        let s = unsafe {
            f::<
                unsafe extern "C" fn(
                    Inst,
                    f64,
                    f64,
                    bool,
                    *mut bool,
                    *mut bool,
                    *mut bool,
                    *mut f64,
                ) -> i32,
            >("fmi3DoStep")(
                self.c, t, h, false, &mut e, &mut term, &mut early, &mut last,
            )
        };
        (s, e, term, early, last)
    }

    fn counts(&self) -> (usize, usize) {
        let (mut nx, mut nz) = (0usize, 0usize);
        unsafe {
            f::<unsafe extern "C" fn(Inst, *mut usize) -> i32>("fmi3GetNumberOfContinuousStates")(
                self.c, &mut nx,
            );
            f::<unsafe extern "C" fn(Inst, *mut usize) -> i32>("fmi3GetNumberOfEventIndicators")(
                self.c, &mut nz,
            );
        }
        (nx, nz)
    }

    /// A new instance of `kind` brought into `state` by legal calls.
    fn in_state(kind: Kind, state: St) -> I {
        let i = I::new(kind);
        if state == St::Instantiated {
            return i;
        }
        assert_eq!(i.enter_init(1.6), OK);
        if state == St::InitializationMode {
            return i;
        }
        assert_eq!(
            i.call0("fmi3ExitInitializationMode"),
            OK,
            "{}",
            i.last_log()
        );
        match (kind, state) {
            (Kind::Cs, St::StepMode) | (Kind::Me, St::EventMode) => {}
            (Kind::Me, St::ContinuousTimeMode) => {
                assert_eq!(i.call0("fmi3EnterContinuousTimeMode"), OK);
            }
            (_, St::Terminated) => assert_eq!(i.call0("fmi3Terminate"), OK),
            other => panic!("{other:?} is not a state of that interface"),
        }
        i.clear_log();
        i
    }
}

/// Calls function `name` on `i` with valid arguments (empty variable lists for the typed
/// getters and setters, so that only the state decides); its status.
fn call(i: &I, name: &str) -> i32 {
    // The sizes come from a Model Exchange instance: asked of a Co-Simulation one, the
    // question itself would be a refused call.
    let (nx, nz) = I::new(Kind::Me).counts();
    let c = i.c;
    unsafe {
        match name {
            "fmi3SetDebugLogging" => f::<
                unsafe extern "C" fn(Inst, bool, usize, *const *const c_char) -> i32,
            >(name)(c, false, 0, ptr::null()),
            "fmi3Reset"
            | "fmi3ExitInitializationMode"
            | "fmi3EnterEventMode"
            | "fmi3Terminate"
            | "fmi3EnterContinuousTimeMode"
            | "fmi3EvaluateDiscreteStates" => i.call0(name),
            "fmi3EnterInitializationMode" => i.enter_init(1.6),
            "fmi3GetFloat64" | "fmi3GetInt32" | "fmi3GetInt64" | "fmi3GetBoolean"
            | "fmi3GetString" | "fmi3SetFloat64" | "fmi3SetInt32" | "fmi3SetInt64"
            | "fmi3SetBoolean" | "fmi3SetString" => {
                let mut buf = [0u64; 1];
                f::<unsafe extern "C" fn(Inst, *const u32, usize, *mut c_void, usize) -> i32>(name)(
                    c,
                    [0u32].as_ptr(),
                    0,
                    buf.as_mut_ptr() as *mut c_void,
                    0,
                )
            }
            "fmi3DoStep" => i.do_step(0.0, 1e-3).0,
            "fmi3SetTime" => f::<unsafe extern "C" fn(Inst, f64) -> i32>(name)(c, 0.0),
            "fmi3GetContinuousStates"
            | "fmi3GetContinuousStateDerivatives"
            | "fmi3GetNominalsOfContinuousStates" => {
                let mut x = vec![0.0; nx];
                f::<unsafe extern "C" fn(Inst, *mut f64, usize) -> i32>(name)(c, x.as_mut_ptr(), nx)
            }
            "fmi3GetEventIndicators" => {
                let mut z = vec![0.0; nz];
                f::<unsafe extern "C" fn(Inst, *mut f64, usize) -> i32>(name)(c, z.as_mut_ptr(), nz)
            }
            "fmi3SetContinuousStates" => {
                // The instance's own states where it can give them, else the start's.
                let mut x = vec![0.0; nx];
                let get = f::<unsafe extern "C" fn(Inst, *mut f64, usize) -> i32>(
                    "fmi3GetContinuousStates",
                );
                let probe = I::in_state(Kind::Me, St::ContinuousTimeMode);
                get(probe.c, x.as_mut_ptr(), nx);
                f::<unsafe extern "C" fn(Inst, *const f64, usize) -> i32>(name)(c, x.as_ptr(), nx)
            }
            "fmi3CompletedIntegratorStep" => {
                let (mut e, mut t) = (false, false);
                f::<unsafe extern "C" fn(Inst, bool, *mut bool, *mut bool) -> i32>(name)(
                    c, true, &mut e, &mut t,
                )
            }
            "fmi3UpdateDiscreteStates" => {
                let (mut a, mut b, mut d, mut e, mut g, mut t) =
                    (false, false, false, false, false, 0.0);
                f::<
                    unsafe extern "C" fn(
                        Inst,
                        *mut bool,
                        *mut bool,
                        *mut bool,
                        *mut bool,
                        *mut bool,
                        *mut f64,
                    ) -> i32,
                >(name)(c, &mut a, &mut b, &mut d, &mut e, &mut g, &mut t)
            }
            "fmi3GetFMUState" => {
                let mut s: *mut c_void = ptr::null_mut();
                let status =
                    f::<unsafe extern "C" fn(Inst, *mut *mut c_void) -> i32>(name)(c, &mut s);
                if !s.is_null() {
                    f::<unsafe extern "C" fn(Inst, *mut *mut c_void) -> i32>("fmi3FreeFMUState")(
                        c, &mut s,
                    );
                }
                status
            }
            other => panic!("no call for {other}"),
        }
    }
}

/// The standard's table: the states in which each function the FMU offers may be called
/// (FMI 3.0 "Allowed Function Calls" of Instantiated, Initialization Mode, Event Mode,
/// Continuous-Time Mode, Step Mode and Terminated, the transitions out of them, and the
/// super states FMU State Settable (every state) and Initialized (Event, Continuous-Time and
/// Step Mode)). Functions of one interface are not callable on an instance of the other.
fn allowed(kind: Kind, func: &str, s: St) -> bool {
    use St::*;
    let me = kind == Kind::Me;
    match func {
        "fmi3SetDebugLogging" | "fmi3Reset" | "fmi3GetFMUState" => true,
        "fmi3GetFloat64" | "fmi3GetInt32" | "fmi3GetInt64" | "fmi3GetBoolean" | "fmi3GetString" => {
            true
        }
        "fmi3SetFloat64" | "fmi3SetInt32" | "fmi3SetInt64" | "fmi3SetBoolean" | "fmi3SetString" => {
            s != Terminated
        }
        "fmi3EnterInitializationMode" => s == Instantiated,
        "fmi3ExitInitializationMode" => s == InitializationMode,
        "fmi3Terminate" => matches!(s, StepMode | EventMode | ContinuousTimeMode),
        "fmi3DoStep" => !me && s == StepMode,
        "fmi3EnterEventMode" => me && s == ContinuousTimeMode,
        "fmi3EnterContinuousTimeMode"
        | "fmi3UpdateDiscreteStates"
        | "fmi3EvaluateDiscreteStates" => me && s == EventMode,
        "fmi3CompletedIntegratorStep" | "fmi3SetContinuousStates" => me && s == ContinuousTimeMode,
        "fmi3SetTime" => me && matches!(s, EventMode | ContinuousTimeMode),
        "fmi3GetContinuousStates"
        | "fmi3GetContinuousStateDerivatives"
        | "fmi3GetEventIndicators"
        | "fmi3GetNominalsOfContinuousStates" => {
            me && matches!(
                s,
                InitializationMode | EventMode | ContinuousTimeMode | Terminated
            )
        }
        other => panic!("{other} is not in the table"),
    }
}

const OFFERED: [&str; 25] = [
    "fmi3SetDebugLogging",
    "fmi3Reset",
    "fmi3GetFMUState",
    "fmi3GetFloat64",
    "fmi3GetInt32",
    "fmi3GetInt64",
    "fmi3GetBoolean",
    "fmi3GetString",
    "fmi3SetFloat64",
    "fmi3SetInt32",
    "fmi3SetInt64",
    "fmi3SetBoolean",
    "fmi3SetString",
    "fmi3EnterInitializationMode",
    "fmi3ExitInitializationMode",
    "fmi3Terminate",
    "fmi3DoStep",
    "fmi3EnterEventMode",
    "fmi3EnterContinuousTimeMode",
    "fmi3UpdateDiscreteStates",
    "fmi3CompletedIntegratorStep",
    "fmi3SetContinuousStates",
    "fmi3SetTime",
    "fmi3GetContinuousStates",
    "fmi3GetContinuousStateDerivatives",
];

const CS_STATES: [St; 4] = [
    St::Instantiated,
    St::InitializationMode,
    St::StepMode,
    St::Terminated,
];
const ME_STATES: [St; 5] = [
    St::Instantiated,
    St::InitializationMode,
    St::EventMode,
    St::ContinuousTimeMode,
    St::Terminated,
];

#[test]
fn exports_exactly_the_standards_75_functions() {
    use object::{Object, ObjectSymbol};
    let bytes = std::fs::read(&lib().so).unwrap();
    let file = object::File::parse(&*bytes).unwrap();
    let mut exported: Vec<String> = file
        .dynamic_symbols()
        .filter(|s| s.is_definition() && s.is_global())
        .filter_map(|s| s.name().ok().map(str::to_string))
        .collect();
    exported.sort();
    let mut expected: Vec<String> = FMI3_FUNCTIONS.iter().map(|s| s.to_string()).collect();
    expected.sort();
    assert_eq!(exported, expected);
}

#[test]
fn every_cell_of_both_state_tables_follows_the_standard() {
    let mut cells = 0;
    let mut wrong = Vec::new();
    for (kind, states) in [(Kind::Cs, &CS_STATES[..]), (Kind::Me, &ME_STATES[..])] {
        for &s in states {
            for func in OFFERED.iter().chain(
                [
                    "fmi3GetNominalsOfContinuousStates",
                    "fmi3GetEventIndicators",
                    "fmi3EvaluateDiscreteStates",
                ]
                .iter(),
            ) {
                let i = I::in_state(kind, s);
                let status = call(&i, func);
                let log = i.last_log();
                let expect = allowed(kind, func, s);
                cells += 1;
                // An allowed call on a valid instance with valid arguments succeeds: OK, not
                // merely "no Error" (issue 42 item 18: Warning and Discard passed).
                let ok = if expect {
                    status == OK
                } else {
                    status == ERROR && !log.is_empty()
                };
                if !ok {
                    wrong.push(format!(
                        "{kind:?} {s:?} {func}: status {status} (allowed by the standard: {expect}); log {log:?}"
                    ));
                }
                // Every function a message names is one of FMI 3.0's.
                for (_, m) in i.log.0.lock().unwrap().iter() {
                    for word in m.split(|ch: char| !ch.is_ascii_alphanumeric()) {
                        let known = FMI3_FUNCTIONS.contains(&word)
                            || [
                                "fmi3OK",
                                "fmi3Warning",
                                "fmi3Discard",
                                "fmi3Error",
                                "fmi3Fatal",
                                "fmi3True",
                                "fmi3False",
                            ]
                            .contains(&word);
                        if word.starts_with("fmi") && !known {
                            wrong.push(format!(
                                "{kind:?} {s:?} {func}: {word} is no FMI 3.0 name, in {m:?}"
                            ));
                        }
                    }
                }
            }
        }
    }
    assert!(
        wrong.is_empty(),
        "{} of {cells} cells differ:\n{}",
        wrong.len(),
        wrong.join("\n")
    );
    assert_eq!(cells, 28 * 9);
}

/// The functions the FMU does not offer, with the reason each gives.
const NOT_OFFERED: [(&str, &str); 17] = [
    (
        "fmi3GetNumberOfVariableDependencies",
        "variable dependencies are not provided (they are in the model description)",
    ),
    (
        "fmi3GetVariableDependencies",
        "variable dependencies are not provided (they are in the model description)",
    ),
    (
        "fmi3GetDirectionalDerivative",
        "directional derivatives are not provided (providesDirectionalDerivatives = false)",
    ),
    (
        "fmi3GetAdjointDerivative",
        "adjoint derivatives are not provided (providesAdjointDerivatives = false)",
    ),
    (
        "fmi3EnterConfigurationMode",
        "the FMU has no structural parameters",
    ),
    (
        "fmi3ExitConfigurationMode",
        "the FMU has no structural parameters",
    ),
    ("fmi3GetIntervalDecimal", "the FMU has no clocks"),
    ("fmi3GetIntervalFraction", "the FMU has no clocks"),
    ("fmi3GetShiftDecimal", "the FMU has no clocks"),
    ("fmi3GetShiftFraction", "the FMU has no clocks"),
    ("fmi3SetIntervalDecimal", "the FMU has no clocks"),
    ("fmi3SetIntervalFraction", "the FMU has no clocks"),
    ("fmi3SetShiftDecimal", "the FMU has no clocks"),
    ("fmi3SetShiftFraction", "the FMU has no clocks"),
    (
        "fmi3ActivateModelPartition",
        "the FMU has no Scheduled Execution",
    ),
    (
        "fmi3EnterStepMode",
        "the FMU has no event mode in Co-Simulation (hasEventMode = false)",
    ),
    (
        "fmi3GetOutputDerivatives",
        "output derivatives are not provided (maxOutputDerivativeOrder = 0)",
    ),
];

#[test]
fn functions_not_offered_say_why_in_every_state() {
    // Each is called with zero arguments (it reads none of them before refusing).
    type Any =
        unsafe extern "C" fn(Inst, usize, usize, usize, usize, usize, usize, usize, usize) -> i32;
    let mut checked = 0;
    for (kind, states) in [(Kind::Cs, &CS_STATES[..]), (Kind::Me, &ME_STATES[..])] {
        for &s in states {
            for (name, why) in NOT_OFFERED {
                let i = I::in_state(kind, s);
                let status = unsafe { f::<Any>(name)(i.c, 0, 0, 0, 0, 0, 0, 0, 0) };
                assert_eq!(status, ERROR, "{kind:?} {s:?} {name}");
                assert_eq!(i.last_log(), format!("{name}: {why}"), "{kind:?} {s:?}");
                checked += 1;
            }
        }
    }
    assert_eq!(checked, 17 * 9);
}

/// The model's settable Float64 variables (parameters and inputs) with their bounds.
fn settable_reals() -> Vec<(String, u32, Option<f64>, Option<f64>)> {
    lib()
        .md
        .variables
        .iter()
        .filter(|v| {
            v.var_type == fmi_import::VarType::Real
                && matches!(
                    v.causality,
                    fmi_import::Causality::Parameter | fmi_import::Causality::Input
                )
                && v.dimensions == 0
        })
        .map(|v| (v.name.clone(), v.value_reference, v.min, v.max))
        .collect()
}

#[test]
fn bad_values_are_refused_and_change_nothing() {
    let vars = settable_reals();
    assert!(vars.len() > 50, "{} settable Float64 variables", vars.len());
    let mut refused = 0;
    for (name, v, lo, hi) in &vars {
        let mut bad = vec![f64::NAN, f64::INFINITY, f64::NEG_INFINITY, 1e300, -1e300];
        if let Some(lo) = lo {
            bad.push(lo - (lo.abs() * 1e-6).max(1e-9));
        }
        if let Some(hi) = hi {
            bad.push(hi + (hi.abs() * 1e-6).max(1e-9));
        }
        for x in bad {
            if lo.is_none_or(|l| x >= l) && hi.is_none_or(|h| x <= h) && x.is_finite() {
                continue; // within an unbounded variable's range: not a bad value
            }
            let i = I::in_state(Kind::Cs, St::Instantiated);
            let (_, before) = i.get_f64(&[*v]);
            let status = i.set_f64(&[*v], &[x]);
            assert_ne!(status, OK, "{name} = {x} accepted");
            assert!(
                i.last_log().starts_with("fmi3SetFloat64: "),
                "{name} = {x}: {}",
                i.last_log()
            );
            // Nothing changed: the same instance reads the value it had before.
            let (status, after) = i.get_f64(&[*v]);
            assert_eq!(status, OK, "{name}: {}", i.last_log());
            assert_eq!(after[0].to_bits(), before[0].to_bits(), "{name}");
            refused += 1;
        }
    }
    assert!(refused > 5 * vars.len(), "{refused} bad values");
}

/// The reference run: hopa, 1.6 s in 1 ms steps, the objectives at the end.
fn reference_run(i: &I) -> Vec<u64> {
    assert_eq!(i.enter_init(1.6), OK, "{}", i.last_log());
    assert_eq!(
        i.call0("fmi3ExitInitializationMode"),
        OK,
        "{}",
        i.last_log()
    );
    let mut t = 0.0;
    for k in 1..=1600 {
        let next = k as f64 * 1e-3;
        let (s, ..) = i.do_step(t, next - t);
        assert_eq!(s, OK, "t = {t}: {}", i.last_log());
        t = next;
    }
    let names = [
        "objective.peak_pitch",
        "objective.peak_az",
        "objective.std_az",
        "body.z",
    ];
    let vrs: Vec<u32> = names.iter().map(|n| vr(n)).collect();
    let (s, v) = i.get_f64(&vrs);
    assert_eq!(s, OK);
    v.iter().map(|x| x.to_bits()).collect()
}

/// SplitMix64 (car-data's generator), for the fuzzer's choices.
struct Rng(orca_car_data::SplitMix);
impl Rng {
    fn below(&mut self, n: usize) -> usize {
        (self.0.next_u64() % n as u64) as usize
    }
}

#[test]
fn seeded_fuzzing_of_the_fmi3_calls_never_breaks_the_instance() {
    let reference = reference_run(&I::new(Kind::Cs));
    let reals = settable_reals();
    let outputs: Vec<u32> = lib()
        .md
        .variables
        .iter()
        .filter(|v| {
            v.var_type == fmi_import::VarType::Real && v.causality == fmi_import::Causality::Output
        })
        .map(|v| v.value_reference)
        .collect();
    let values = [
        f64::NAN,
        f64::INFINITY,
        -1.0,
        0.0,
        1e-3,
        0.5,
        1.0,
        25.0,
        1e300,
        -1e-300,
    ];
    let mut rng = Rng(orca_car_data::SplitMix(2026));
    let mut calls = 0;
    for case in 0..300 {
        let i = I::new(Kind::Cs);
        let mut t = 0.0;
        for _ in 0..(5 + rng.below(40)) {
            calls += 1;
            match rng.below(10) {
                0 => drop(i.enter_init(if rng.below(2) == 0 { 1.6 } else { -1.0 })),
                1 => drop(i.call0("fmi3ExitInitializationMode")),
                2 | 3 => {
                    let h = [1e-3, 0.05, -1e-3, 0.0, f64::NAN, 2.0][rng.below(6)];
                    let (s, _, _, _, last) = i.do_step(t, h);
                    if s == OK {
                        t += h;
                    } else if last.is_finite() && s != ERROR {
                        t = last;
                    }
                }
                4 => {
                    let (name, v, _, _) = &reals[rng.below(reals.len())];
                    let x = values[rng.below(values.len())];
                    let _ = (name, i.set_f64(&[*v], &[x]));
                }
                5 | 6 => {
                    let k = rng.below(outputs.len());
                    let (s, v) = i.get_f64(&outputs[k..k + 1]);
                    assert!(
                        s != OK || v[0].is_finite(),
                        "case {case}: a non-finite output reported with fmi3OK"
                    );
                }
                7 => drop(i.call0("fmi3Terminate")),
                8 => {
                    let mut s: *mut c_void = ptr::null_mut();
                    unsafe {
                        f::<unsafe extern "C" fn(Inst, *mut *mut c_void) -> i32>("fmi3GetFMUState")(
                            i.c, &mut s,
                        );
                        if !s.is_null() {
                            f::<unsafe extern "C" fn(Inst, *mut c_void) -> i32>("fmi3SetFMUState")(
                                i.c, s,
                            );
                            f::<unsafe extern "C" fn(Inst, *mut *mut c_void) -> i32>(
                                "fmi3FreeFMUState",
                            )(i.c, &mut s);
                        }
                    }
                }
                _ => drop(i.call0("fmi3Reset")),
            }
        }
        // Recovery: after anything, a reset instance gives the reference run bit for bit.
        assert_eq!(i.call0("fmi3Reset"), OK, "case {case}: {}", i.last_log());
        assert_eq!(reference_run(&i), reference, "case {case}");
    }
    assert!(calls > 300 * 5);
}

/// Whole life cycles, instantiate to free, for valgrind (scripts/test.sh runs this test under
/// memcheck with FMI3_CYCLES set); each ends with the reference objectives.
#[test]
fn life_cycles() {
    let cycles: usize = std::env::var("FMI3_CYCLES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(3);
    let first = reference_run(&I::new(Kind::Cs));
    for k in 0..cycles {
        let kind = if k % 2 == 0 { Kind::Cs } else { Kind::Me };
        let i = I::new(kind);
        if kind == Kind::Cs {
            assert_eq!(reference_run(&i), first, "cycle {k}");
        } else {
            assert_eq!(i.enter_init(1.6), OK);
            assert_eq!(i.call0("fmi3ExitInitializationMode"), OK);
            assert_eq!(i.call0("fmi3EnterContinuousTimeMode"), OK);
            assert_eq!(i.call0("fmi3Terminate"), OK);
        }
        let mut s: *mut c_void = ptr::null_mut();
        unsafe {
            assert_eq!(
                f::<unsafe extern "C" fn(Inst, *mut *mut c_void) -> i32>("fmi3GetFMUState")(
                    i.c, &mut s
                ),
                OK
            );
            assert_eq!(
                f::<unsafe extern "C" fn(Inst, *mut *mut c_void) -> i32>("fmi3FreeFMUState")(
                    i.c, &mut s
                ),
                OK
            );
        }
    }
}

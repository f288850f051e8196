//! FMI 2.0 (fmi2TypesPlatform.h, fmi2FunctionTypes.h): the types, constants, callback
//! structure and function signatures of the Co-Simulation and common interface.

use std::ffi::{c_char, c_void};

pub type Component = *mut c_void;
pub type ComponentEnvironment = *mut c_void;
pub type FmuState = *mut c_void;
pub type ValueReference = u32;
pub type Real = f64;
pub type Integer = i32;
pub type Boolean = i32;
pub type Char = c_char;
pub type String = *const c_char;
pub type Byte = c_char;
/// fmi2Status, as the integer C passes.
pub type Status = i32;

pub const TRUE: Boolean = 1;
pub const FALSE: Boolean = 0;

/// fmi2Status values.
pub const OK: Status = 0;
pub const WARNING: Status = 1;
pub const DISCARD: Status = 2;
pub const ERROR: Status = 3;
pub const FATAL: Status = 4;
pub const PENDING: Status = 5;

/// fmi2Type values.
pub const MODEL_EXCHANGE: i32 = 0;
pub const CO_SIMULATION: i32 = 1;

/// fmi2StatusKind values (FMI 2.0 §4.2.3).
pub const DO_STEP_STATUS: i32 = 0;
pub const PENDING_STATUS: i32 = 1;
pub const LAST_SUCCESSFUL_TIME: i32 = 2;
pub const TERMINATED: i32 = 3;

/// fmi2CallbackLogger: C-variadic (`message` is a printf format).
pub type Logger = unsafe extern "C" fn(ComponentEnvironment, String, Status, String, String, ...);
pub type AllocateMemory = unsafe extern "C" fn(usize, usize) -> *mut c_void;
pub type FreeMemory = unsafe extern "C" fn(*mut c_void);
pub type StepFinished = unsafe extern "C" fn(ComponentEnvironment, Status);

/// fmi2CallbackFunctions, field order as in fmi2FunctionTypes.h.
#[repr(C)]
#[derive(Clone, Copy)]
pub struct CallbackFunctions {
    pub logger: Option<Logger>,
    pub allocate_memory: Option<AllocateMemory>,
    pub free_memory: Option<FreeMemory>,
    pub step_finished: Option<StepFinished>,
    pub component_environment: ComponentEnvironment,
}

/// fmi2GetTypesPlatform, fmi2GetVersion.
pub type GetTextFn = unsafe extern "C" fn() -> *const c_char;
/// fmi2SetDebugLogging.
pub type SetDebugLoggingFn =
    unsafe extern "C" fn(Component, Boolean, usize, *const String) -> Status;
/// fmi2Instantiate(instanceName, fmuType, fmuGUID, fmuResourceLocation, functions, visible,
/// loggingOn).
pub type InstantiateFn = unsafe extern "C" fn(
    String,
    i32,
    String,
    String,
    *const CallbackFunctions,
    Boolean,
    Boolean,
) -> Component;
/// fmi2FreeInstance.
pub type FreeInstanceFn = unsafe extern "C" fn(Component);
/// fmi2SetupExperiment(c, toleranceDefined, tolerance, startTime, stopTimeDefined, stopTime).
pub type SetupExperimentFn =
    unsafe extern "C" fn(Component, Boolean, Real, Real, Boolean, Real) -> Status;
/// fmi2EnterInitializationMode, fmi2ExitInitializationMode, fmi2Terminate, fmi2Reset,
/// fmi2CancelStep.
pub type ComponentFn = unsafe extern "C" fn(Component) -> Status;
pub type GetRealFn =
    unsafe extern "C" fn(Component, *const ValueReference, usize, *mut Real) -> Status;
pub type SetRealFn =
    unsafe extern "C" fn(Component, *const ValueReference, usize, *const Real) -> Status;
/// fmi2GetInteger and fmi2GetBoolean (fmi2Boolean is an int).
pub type GetIntegerFn =
    unsafe extern "C" fn(Component, *const ValueReference, usize, *mut Integer) -> Status;
/// fmi2SetInteger and fmi2SetBoolean.
pub type SetIntegerFn =
    unsafe extern "C" fn(Component, *const ValueReference, usize, *const Integer) -> Status;
pub type GetStringFn =
    unsafe extern "C" fn(Component, *const ValueReference, usize, *mut String) -> Status;
pub type SetStringFn =
    unsafe extern "C" fn(Component, *const ValueReference, usize, *const String) -> Status;
/// fmi2GetFMUstate.
pub type GetFmuStateFn = unsafe extern "C" fn(Component, *mut FmuState) -> Status;
/// fmi2SetFMUstate.
pub type SetFmuStateFn = unsafe extern "C" fn(Component, FmuState) -> Status;
/// fmi2FreeFMUstate.
pub type FreeFmuStateFn = unsafe extern "C" fn(Component, *mut FmuState) -> Status;
pub type SerializedFmuStateSizeFn = unsafe extern "C" fn(Component, FmuState, *mut usize) -> Status;
pub type SerializeFmuStateFn =
    unsafe extern "C" fn(Component, FmuState, *mut Byte, usize) -> Status;
pub type DeSerializeFmuStateFn =
    unsafe extern "C" fn(Component, *const Byte, usize, *mut FmuState) -> Status;
/// fmi2GetDirectionalDerivative(c, vUnknown, nUnknown, vKnown, nKnown, dvKnown, dvUnknown).
pub type GetDirectionalDerivativeFn = unsafe extern "C" fn(
    Component,
    *const ValueReference,
    usize,
    *const ValueReference,
    usize,
    *const Real,
    *mut Real,
) -> Status;
/// fmi2SetRealInputDerivatives(c, vr, nvr, order, value).
pub type SetRealInputDerivativesFn = unsafe extern "C" fn(
    Component,
    *const ValueReference,
    usize,
    *const Integer,
    *const Real,
) -> Status;
/// fmi2GetRealOutputDerivatives(c, vr, nvr, order, value).
pub type GetRealOutputDerivativesFn = unsafe extern "C" fn(
    Component,
    *const ValueReference,
    usize,
    *const Integer,
    *mut Real,
) -> Status;
/// fmi2DoStep(c, currentCommunicationPoint, communicationStepSize,
/// noSetFMUStatePriorToCurrentPoint).
pub type DoStepFn = unsafe extern "C" fn(Component, Real, Real, Boolean) -> Status;
/// fmi2GetStatus(c, kind, value).
pub type GetStatusFn = unsafe extern "C" fn(Component, i32, *mut Status) -> Status;
pub type GetRealStatusFn = unsafe extern "C" fn(Component, i32, *mut Real) -> Status;
pub type GetIntegerStatusFn = unsafe extern "C" fn(Component, i32, *mut Integer) -> Status;
pub type GetBooleanStatusFn = unsafe extern "C" fn(Component, i32, *mut Boolean) -> Status;
pub type GetStringStatusFn = unsafe extern "C" fn(Component, i32, *mut String) -> Status;

/// All 34 functions a Co-Simulation FMU must export (FMI 2.0 §2.1 and §4.2).
pub const REQUIRED_CO_SIMULATION: [&str; 34] = [
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2SetDebugLogging",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
];

/// fmi2EventInfo: what fmi2NewDiscreteStates reports (FMI 2.0 §3.2.2).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct EventInfo {
    pub new_discrete_states_needed: Boolean,
    pub terminate_simulation: Boolean,
    pub nominals_of_continuous_states_changed: Boolean,
    pub values_of_continuous_states_changed: Boolean,
    pub next_event_time_defined: Boolean,
    pub next_event_time: Real,
}

pub type EnterEventModeFn = unsafe extern "C" fn(Component) -> Status;
pub type NewDiscreteStatesFn = unsafe extern "C" fn(Component, *mut EventInfo) -> Status;
pub type EnterContinuousTimeModeFn = unsafe extern "C" fn(Component) -> Status;
/// fmi2CompletedIntegratorStep(c, noSetFMUStatePriorToCurrentPoint, enterEventMode,
/// terminateSimulation).
pub type CompletedIntegratorStepFn =
    unsafe extern "C" fn(Component, Boolean, *mut Boolean, *mut Boolean) -> Status;
pub type SetTimeFn = unsafe extern "C" fn(Component, Real) -> Status;
pub type SetContinuousStatesFn = unsafe extern "C" fn(Component, *const Real, usize) -> Status;
/// fmi2GetDerivatives, fmi2GetEventIndicators, fmi2GetContinuousStates and
/// fmi2GetNominalsOfContinuousStates share this signature.
pub type GetRealArrayFn = unsafe extern "C" fn(Component, *mut Real, usize) -> Status;

/// The 10 functions of Model Exchange alone (FMI 2.0 §3.2); with the 24 common ones of
/// [`REQUIRED_CO_SIMULATION`] they are what a Model Exchange FMU exports.
pub const MODEL_EXCHANGE_ONLY: [&str; 10] = [
    "fmi2EnterEventMode",
    "fmi2NewDiscreteStates",
    "fmi2EnterContinuousTimeMode",
    "fmi2CompletedIntegratorStep",
    "fmi2SetTime",
    "fmi2SetContinuousStates",
    "fmi2GetEventIndicators",
    "fmi2GetContinuousStates",
    "fmi2GetDerivatives",
    "fmi2GetNominalsOfContinuousStates",
];

/// Every function of an FMU offering both interfaces: [`REQUIRED_CO_SIMULATION`] then
/// [`MODEL_EXCHANGE_ONLY`].
///
/// ```
/// assert_eq!(fmi_sys::fmi2::REQUIRED_BOTH.len(), 44);
/// assert_eq!(fmi_sys::fmi2::REQUIRED_BOTH[43], "fmi2GetNominalsOfContinuousStates");
/// ```
pub const REQUIRED_BOTH: [&str; 44] = {
    let mut all = [""; 44];
    let mut i = 0;
    while i < 44 {
        all[i] = if i < 34 {
            REQUIRED_CO_SIMULATION[i]
        } else {
            MODEL_EXCHANGE_ONLY[i - 34]
        };
        i += 1;
    }
    all
};

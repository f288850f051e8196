//! FMI 3.0 (fmi3PlatformTypes.h, fmi3FunctionTypes.h): the types, constants, callbacks and
//! function signatures of the common and Co-Simulation interface.

use std::ffi::{c_char, c_void};

pub type Instance = *mut c_void;
pub type InstanceEnvironment = *mut c_void;
pub type FmuState = *mut c_void;
pub type ValueReference = u32;
pub type Float32 = f32;
pub type Float64 = f64;
pub type Int8 = i8;
pub type UInt8 = u8;
pub type Int16 = i16;
pub type UInt16 = u16;
pub type Int32 = i32;
pub type UInt32 = u32;
pub type Int64 = i64;
pub type UInt64 = u64;
/// fmi3Boolean is C's `bool`: one byte, 0 or 1.
pub type Boolean = bool;
pub type Char = c_char;
pub type String = *const c_char;
pub type Byte = u8;
pub type Binary = *const u8;
pub type Clock = bool;
/// fmi3Status, as the integer C passes.
pub type Status = i32;

pub const OK: Status = 0;
pub const WARNING: Status = 1;
pub const DISCARD: Status = 2;
pub const ERROR: Status = 3;
pub const FATAL: Status = 4;

/// fmi3LogMessageCallback (not variadic, unlike FMI 2.0's logger).
pub type LogMessageCallback = unsafe extern "C" fn(InstanceEnvironment, Status, String, String);
/// fmi3IntermediateUpdateCallback.
pub type IntermediateUpdateCallback = unsafe extern "C" fn(
    InstanceEnvironment,
    Float64,
    Boolean,
    Boolean,
    Boolean,
    Boolean,
    *mut Boolean,
    *mut Float64,
);

/// fmi3GetVersion.
pub type GetVersionFn = unsafe extern "C" fn() -> *const c_char;
/// fmi3SetDebugLogging(instance, loggingOn, nCategories, categories).
pub type SetDebugLoggingFn =
    unsafe extern "C" fn(Instance, Boolean, usize, *const String) -> Status;
/// fmi3InstantiateCoSimulation(instanceName, instantiationToken, resourcePath, visible,
/// loggingOn, eventModeUsed, earlyReturnAllowed, requiredIntermediateVariables,
/// nRequiredIntermediateVariables, instanceEnvironment, logMessage, intermediateUpdate).
pub type InstantiateCoSimulationFn = unsafe extern "C" fn(
    String,
    String,
    String,
    Boolean,
    Boolean,
    Boolean,
    Boolean,
    *const ValueReference,
    usize,
    InstanceEnvironment,
    Option<LogMessageCallback>,
    Option<IntermediateUpdateCallback>,
) -> Instance;
/// fmi3FreeInstance.
pub type FreeInstanceFn = unsafe extern "C" fn(Instance);
/// fmi3EnterInitializationMode(instance, toleranceDefined, tolerance, startTime,
/// stopTimeDefined, stopTime).
pub type EnterInitializationModeFn =
    unsafe extern "C" fn(Instance, Boolean, Float64, Float64, Boolean, Float64) -> Status;
/// fmi3ExitInitializationMode, fmi3EnterEventMode, fmi3Terminate, fmi3Reset,
/// fmi3EnterStepMode, fmi3EnterConfigurationMode, fmi3ExitConfigurationMode,
/// fmi3EvaluateDiscreteStates.
pub type InstanceFn = unsafe extern "C" fn(Instance) -> Status;
/// fmi3GetFloat64(instance, valueReferences, nValueReferences, values, nValues).
pub type GetFloat64Fn =
    unsafe extern "C" fn(Instance, *const ValueReference, usize, *mut Float64, usize) -> Status;
pub type SetFloat64Fn =
    unsafe extern "C" fn(Instance, *const ValueReference, usize, *const Float64, usize) -> Status;
pub type GetInt32Fn =
    unsafe extern "C" fn(Instance, *const ValueReference, usize, *mut Int32, usize) -> Status;
pub type SetInt32Fn =
    unsafe extern "C" fn(Instance, *const ValueReference, usize, *const Int32, usize) -> Status;
pub type GetInt64Fn =
    unsafe extern "C" fn(Instance, *const ValueReference, usize, *mut Int64, usize) -> Status;
pub type SetInt64Fn =
    unsafe extern "C" fn(Instance, *const ValueReference, usize, *const Int64, usize) -> Status;
pub type GetBooleanFn =
    unsafe extern "C" fn(Instance, *const ValueReference, usize, *mut Boolean, usize) -> Status;
pub type SetBooleanFn =
    unsafe extern "C" fn(Instance, *const ValueReference, usize, *const Boolean, usize) -> Status;
pub type GetStringFn =
    unsafe extern "C" fn(Instance, *const ValueReference, usize, *mut String, usize) -> Status;
pub type SetStringFn =
    unsafe extern "C" fn(Instance, *const ValueReference, usize, *const String, usize) -> Status;
/// fmi3DoStep(instance, currentCommunicationPoint, communicationStepSize,
/// noSetFMUStatePriorToCurrentPoint, eventHandlingNeeded, terminateSimulation, earlyReturn,
/// lastSuccessfulTime).
pub type DoStepFn = unsafe extern "C" fn(
    Instance,
    Float64,
    Float64,
    Boolean,
    *mut Boolean,
    *mut Boolean,
    *mut Boolean,
    *mut Float64,
) -> Status;
/// fmi3GetFMUState.
pub type GetFmuStateFn = unsafe extern "C" fn(Instance, *mut FmuState) -> Status;
/// fmi3SetFMUState.
pub type SetFmuStateFn = unsafe extern "C" fn(Instance, FmuState) -> Status;
/// fmi3FreeFMUState.
pub type FreeFmuStateFn = unsafe extern "C" fn(Instance, *mut FmuState) -> Status;

/// The functions every FMI 3.0 FMU exports whatever its interface types (FMI 3.0 §2.3), less
/// the clock and interval functions, which only clocked models use.
pub const REQUIRED_COMMON: [&str; 48] = [
    "fmi3GetVersion",
    "fmi3SetDebugLogging",
    "fmi3FreeInstance",
    "fmi3EnterInitializationMode",
    "fmi3ExitInitializationMode",
    "fmi3EnterEventMode",
    "fmi3Terminate",
    "fmi3Reset",
    "fmi3GetFloat32",
    "fmi3GetFloat64",
    "fmi3GetInt8",
    "fmi3GetUInt8",
    "fmi3GetInt16",
    "fmi3GetUInt16",
    "fmi3GetInt32",
    "fmi3GetUInt32",
    "fmi3GetInt64",
    "fmi3GetUInt64",
    "fmi3GetBoolean",
    "fmi3GetString",
    "fmi3GetBinary",
    "fmi3SetFloat32",
    "fmi3SetFloat64",
    "fmi3SetInt8",
    "fmi3SetUInt8",
    "fmi3SetInt16",
    "fmi3SetUInt16",
    "fmi3SetInt32",
    "fmi3SetUInt32",
    "fmi3SetInt64",
    "fmi3SetUInt64",
    "fmi3SetBoolean",
    "fmi3SetString",
    "fmi3SetBinary",
    "fmi3GetNumberOfVariableDependencies",
    "fmi3GetVariableDependencies",
    "fmi3GetFMUState",
    "fmi3SetFMUState",
    "fmi3FreeFMUState",
    "fmi3SerializedFMUStateSize",
    "fmi3SerializeFMUState",
    "fmi3DeserializeFMUState",
    "fmi3GetDirectionalDerivative",
    "fmi3GetAdjointDerivative",
    "fmi3EnterConfigurationMode",
    "fmi3ExitConfigurationMode",
    "fmi3EvaluateDiscreteStates",
    "fmi3UpdateDiscreteStates",
];

/// The Co-Simulation functions (FMI 3.0 §4).
pub const CO_SIMULATION: [&str; 4] = [
    "fmi3InstantiateCoSimulation",
    "fmi3EnterStepMode",
    "fmi3GetOutputDerivatives",
    "fmi3DoStep",
];

/// What a Co-Simulation import resolves: [`REQUIRED_COMMON`] and [`CO_SIMULATION`].
pub const REQUIRED_CO_SIMULATION: [&str; 52] = {
    let mut all = [""; 52];
    let mut i = 0;
    while i < 48 {
        all[i] = REQUIRED_COMMON[i];
        i += 1;
    }
    while i < 52 {
        all[i] = CO_SIMULATION[i - 48];
        i += 1;
    }
    all
};

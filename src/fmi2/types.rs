//! The FMI 2.0 C ABI types as `#[repr(C)]` Rust, with enums received as plain `i32` (an
//! out-of-range value from C must never become an invalid Rust enum).

use std::ffi::{c_char, c_void};

pub type Fmi2Component = *mut c_void;
pub type Fmi2ComponentEnvironment = *mut c_void;
pub type Fmi2FmuState = *mut c_void;
pub type Fmi2ValueReference = u32;
pub type Fmi2Real = f64;
pub type Fmi2Integer = i32;
pub type Fmi2Boolean = i32;
pub type Fmi2String = *const c_char;
pub type Fmi2Byte = c_char;
pub type Fmi2Status = i32;

pub const FMI2_TRUE: Fmi2Boolean = 1;
pub const FMI2_FALSE: Fmi2Boolean = 0;

/// fmi2Status values.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
#[repr(i32)]
pub enum Status {
    Ok = 0,
    Warning = 1,
    Discard = 2,
    Error = 3,
    Fatal = 4,
    Pending = 5,
}

/// fmi2Type: only Co-Simulation is offered.
pub const FMI2_MODEL_EXCHANGE: i32 = 0;
pub const FMI2_CO_SIMULATION: i32 = 1;

/// fmi2StatusKind values.
pub const FMI2_DO_STEP_STATUS: i32 = 0;
pub const FMI2_PENDING_STATUS: i32 = 1;
pub const FMI2_LAST_SUCCESSFUL_TIME: i32 = 2;
pub const FMI2_TERMINATED: i32 = 3;

/// The importer's logger; C-variadic, always called here with the format "%s".
pub type Logger = unsafe extern "C" fn(
    Fmi2ComponentEnvironment,
    Fmi2String,
    Fmi2Status,
    Fmi2String,
    Fmi2String,
    ...
);
pub type AllocateMemory = unsafe extern "C" fn(usize, usize) -> *mut c_void;
pub type FreeMemory = unsafe extern "C" fn(*mut c_void);
pub type StepFinished = unsafe extern "C" fn(Fmi2ComponentEnvironment, Fmi2Status);

/// fmi2CallbackFunctions, field order as in fmi2FunctionTypes.h.
#[repr(C)]
#[derive(Clone, Copy)]
pub struct CallbackFunctions {
    pub logger: Option<Logger>,
    pub allocate_memory: Option<AllocateMemory>,
    pub free_memory: Option<FreeMemory>,
    pub step_finished: Option<StepFinished>,
    pub component_environment: Fmi2ComponentEnvironment,
}

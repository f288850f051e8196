//! The FMU's shared library and the FMI 2.0 functions this importer calls, resolved once.

use super::FmuError;
use std::ffi::{c_char, c_void};
use std::path::Path;

pub type Component = *mut c_void;
pub type Status = i32;

/// fmi2CallbackFunctions as passed to fmi2Instantiate.
#[repr(C)]
pub struct CallbackFunctions {
    pub logger: Option<
        unsafe extern "C" fn(*mut c_void, *const c_char, i32, *const c_char, *const c_char, ...),
    >,
    pub allocate_memory: Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>,
    pub free_memory: Option<unsafe extern "C" fn(*mut c_void)>,
    pub step_finished: Option<unsafe extern "C" fn(*mut c_void, i32)>,
    pub component_environment: *mut c_void,
}

pub type InstantiateFn = unsafe extern "C" fn(
    *const c_char,
    i32,
    *const c_char,
    *const c_char,
    *const CallbackFunctions,
    i32,
    i32,
) -> Component;
pub type FreeInstanceFn = unsafe extern "C" fn(Component);
pub type SetupExperimentFn = unsafe extern "C" fn(Component, i32, f64, f64, i32, f64) -> Status;
pub type ComponentFn = unsafe extern "C" fn(Component) -> Status;
pub type GetRealFn = unsafe extern "C" fn(Component, *const u32, usize, *mut f64) -> Status;
pub type SetRealFn = unsafe extern "C" fn(Component, *const u32, usize, *const f64) -> Status;
pub type GetIntegerFn = unsafe extern "C" fn(Component, *const u32, usize, *mut i32) -> Status;
pub type SetIntegerFn = unsafe extern "C" fn(Component, *const u32, usize, *const i32) -> Status;
pub type DoStepFn = unsafe extern "C" fn(Component, f64, f64, i32) -> Status;
pub type SetStringFn =
    unsafe extern "C" fn(Component, *const u32, usize, *const *const c_char) -> Status;
pub type GetRealStatusFn = unsafe extern "C" fn(Component, i32, *mut f64) -> Status;
pub type GetBooleanStatusFn = unsafe extern "C" fn(Component, i32, *mut i32) -> Status;
pub type SetDebugLoggingFn =
    unsafe extern "C" fn(Component, i32, usize, *const *const c_char) -> Status;

/// The loaded library with its function table.
pub struct FmuLibrary {
    pub instantiate: InstantiateFn,
    pub free_instance: FreeInstanceFn,
    pub setup_experiment: SetupExperimentFn,
    pub enter_initialization_mode: ComponentFn,
    pub exit_initialization_mode: ComponentFn,
    pub terminate: ComponentFn,
    pub reset: ComponentFn,
    pub get_real: GetRealFn,
    pub set_real: SetRealFn,
    pub get_integer: GetIntegerFn,
    pub set_integer: SetIntegerFn,
    pub get_boolean: GetIntegerFn,
    pub set_boolean: SetIntegerFn,
    pub set_string: SetStringFn,
    pub do_step: DoStepFn,
    pub get_real_status: GetRealStatusFn,
    pub get_boolean_status: GetBooleanStatusFn,
    pub set_debug_logging: SetDebugLoggingFn,
    /// Keeps the code mapped while the function pointers above are in use.
    _lib: libloading::Library,
}

/// All 34 functions a Co-Simulation FMU must export; a missing one means a broken FMU.
pub const REQUIRED: [&str; 34] = [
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

impl FmuLibrary {
    pub fn load(path: &Path) -> Result<FmuLibrary, FmuError> {
        let shown = path.display().to_string();
        if !path.exists() {
            return Err(FmuError::MissingBinary(shown));
        }
        // SAFETY: loading a shared library runs its initialisers; that is what importing an
        // FMU means. The library stays loaded as long as this value lives.
        let lib = unsafe { libloading::Library::new(path) }.map_err(|source| FmuError::Load {
            path: shown.clone(),
            source,
        })?;
        for name in REQUIRED {
            // SAFETY: only checks that the symbol exists.
            if unsafe { lib.get::<*const c_void>(name.as_bytes()) }.is_err() {
                return Err(FmuError::MissingFunction {
                    path: shown,
                    name: name.to_string(),
                });
            }
        }
        macro_rules! sym {
            ($name:literal) => {
                // SAFETY: the symbol exists (checked above) and has the FMI 2.0 signature.
                *unsafe { lib.get($name.as_bytes()) }.map_err(|_| FmuError::MissingFunction {
                    path: shown.clone(),
                    name: $name.into(),
                })?
            };
        }
        Ok(FmuLibrary {
            instantiate: sym!("fmi2Instantiate"),
            free_instance: sym!("fmi2FreeInstance"),
            setup_experiment: sym!("fmi2SetupExperiment"),
            enter_initialization_mode: sym!("fmi2EnterInitializationMode"),
            exit_initialization_mode: sym!("fmi2ExitInitializationMode"),
            terminate: sym!("fmi2Terminate"),
            reset: sym!("fmi2Reset"),
            get_real: sym!("fmi2GetReal"),
            set_real: sym!("fmi2SetReal"),
            get_integer: sym!("fmi2GetInteger"),
            set_integer: sym!("fmi2SetInteger"),
            get_boolean: sym!("fmi2GetBoolean"),
            set_boolean: sym!("fmi2SetBoolean"),
            set_string: sym!("fmi2SetString"),
            do_step: sym!("fmi2DoStep"),
            get_real_status: sym!("fmi2GetRealStatus"),
            get_boolean_status: sym!("fmi2GetBooleanStatus"),
            set_debug_logging: sym!("fmi2SetDebugLogging"),
            _lib: lib,
        })
    }
}

//! The version-independent face of the importer: a [`Library`] and an [`Instance`] that are
//! FMI 2.0 or FMI 3.0 underneath and offer one Co-Simulation API (set, initialise, step,
//! read, end).

use crate::{fmi2, fmi3, FmiStatus, FmiVersion, FmuError, ModelDescription, UnpackedFmu};
use std::path::Path;
use std::sync::Arc;

pub use crate::library::Experiment;

/// A loaded FMU library of either version.
#[derive(Clone)]
pub enum Library {
    V2(Arc<fmi2::Library>),
    V3(Arc<fmi3::Library>),
}

impl Library {
    /// Loads the library at `path` for `version`, resolving every required function.
    ///
    /// ```
    /// use fmi_import::{FmiVersion, FmuError, Library};
    /// let missing = Library::load(FmiVersion::V3, std::path::Path::new("/nonexistent.so"));
    /// assert!(matches!(missing, Err(FmuError::MissingBinary(_))));
    /// ```
    pub fn load(version: FmiVersion, path: &Path) -> Result<Library, FmuError> {
        Ok(match version {
            FmiVersion::V2 => Library::V2(Arc::new(fmi2::Library::load(path)?)),
            FmiVersion::V3 => Library::V3(Arc::new(fmi3::Library::load(path)?)),
        })
    }
}

/// How a communication step ended.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum StepOutcome {
    /// The step reached its end.
    Completed,
    /// The FMU ended the simulation itself at this time (FMI 2.0: Discard with
    /// fmi2Terminated; FMI 3.0: terminateSimulation).
    Terminated(f64),
}

enum Inner {
    V2(fmi2::Instance),
    V3(fmi3::Instance),
}

/// One Co-Simulation instance of either version, freed when dropped, `Send`.
///
/// Values are set and read by the types of [`crate::VarType`]: `Real` (Float64), `Integer`
/// (Int32), `Int64` (FMI 3.0, enumerations included), `Boolean` and `String`.
pub struct Instance {
    inner: Inner,
    /// The experiment given to `setup_experiment`, which FMI 3.0 takes on entering
    /// initialization.
    experiment: Experiment,
}

impl Instance {
    /// Instantiates `md`'s Co-Simulation model from `lib`, with `unpacked`'s resources.
    pub fn new(
        lib: Arc<Library>,
        md: &ModelDescription,
        name: &str,
        unpacked: &UnpackedFmu,
        echo_log: bool,
    ) -> Result<Instance, FmuError> {
        let inner = match &*lib {
            Library::V2(l) => Inner::V2(fmi2::Instance::new(
                l.clone(),
                md,
                name,
                &unpacked.resource_uri(),
                echo_log,
            )?),
            Library::V3(l) => Inner::V3(fmi3::Instance::new(
                l.clone(),
                md,
                name,
                &unpacked.resource_path(),
                echo_log,
            )?),
        };
        Ok(Instance {
            inner,
            experiment: (None, 0.0, None),
        })
    }

    /// The standard the instance follows.
    pub fn version(&self) -> FmiVersion {
        match self.inner {
            Inner::V2(_) => FmiVersion::V2,
            Inner::V3(_) => FmiVersion::V3,
        }
    }

    /// The FMU's last log messages (at most 20).
    pub fn log_lines(&self) -> Vec<String> {
        match &self.inner {
            Inner::V2(i) => i.log_lines(),
            Inner::V3(i) => i.log_lines(),
        }
    }

    either! {
        fn reset(&mut self) -> Result<(), FmuError> => reset / reset;
        fn exit_initialization_mode(&mut self) -> Result<(), FmuError> => exit_initialization_mode / exit_initialization_mode;
        fn terminate(&mut self) -> Result<(), FmuError> => terminate / terminate;
        /// Sets Real (FMI 3.0: Float64) variables.
        fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), FmuError> => set_real / set_float64;
        /// Reads Real (FMI 3.0: Float64) variables.
        fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<(), FmuError> => get_real / get_float64;
        /// Sets Integer (FMI 3.0: Int32) variables.
        fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), FmuError> => set_integer / set_int32;
        /// Reads Integer (FMI 3.0: Int32) variables.
        fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> Result<(), FmuError> => get_integer / get_int32;
        fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> Result<(), FmuError> => set_boolean / set_boolean;
        fn get_boolean(&mut self, vrs: &[u32], out: &mut [bool]) -> Result<(), FmuError> => get_boolean / get_boolean;
        /// Sets String variables (a NUL in a value ends it, as C reads it).
        fn set_string(&mut self, vrs: &[u32], values: &[&str]) -> Result<(), FmuError> => set_string / set_string;
        fn get_string(&mut self, vrs: &[u32]) -> Result<Vec<String>, FmuError> => get_string / get_string;
    }

    /// The experiment: FMI 2.0 calls fmi2SetupExperiment now, FMI 3.0 passes it to
    /// fmi3EnterInitializationMode.
    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Result<(), FmuError> {
        self.experiment = (tolerance, start, stop);
        match &mut self.inner {
            Inner::V2(i) => i.setup_experiment(self.experiment),
            Inner::V3(_) => Ok(()),
        }
    }

    pub fn enter_initialization_mode(&mut self) -> Result<(), FmuError> {
        match &mut self.inner {
            Inner::V2(i) => i.enter_initialization_mode(),
            Inner::V3(i) => i.enter_initialization_mode(self.experiment),
        }
    }

    /// Sets FMI 3.0 Int64 variables (and enumerations); FMI 2.0 has none.
    pub fn set_int64(&mut self, vrs: &[u32], values: &[i64]) -> Result<(), FmuError> {
        match &mut self.inner {
            Inner::V2(i) => {
                let narrow: Vec<i32> = values
                    .iter()
                    .map(|&v| v.clamp(i32::MIN as i64, i32::MAX as i64) as i32)
                    .collect();
                i.set_integer(vrs, &narrow)
            }
            Inner::V3(i) => i.set_int64(vrs, values),
        }
    }

    /// Reads FMI 3.0 Int64 variables (and enumerations); FMI 2.0 reads Integer.
    pub fn get_int64(&mut self, vrs: &[u32], out: &mut [i64]) -> Result<(), FmuError> {
        match &mut self.inner {
            Inner::V2(i) => {
                let mut narrow = vec![0; vrs.len()];
                i.get_integer(vrs, &mut narrow)?;
                for (o, n) in out.iter_mut().zip(narrow) {
                    *o = i64::from(n);
                }
                Ok(())
            }
            Inner::V3(i) => i.get_int64(vrs, out),
        }
    }

    /// One communication step from `tc` of length `h`. An FMU that ends the simulation
    /// itself gives `Ok(StepOutcome::Terminated(t))`; any other failure is an error (for a
    /// Discard, [`Instance::last_successful_time`] says how far the FMU got).
    pub fn do_step(&mut self, tc: f64, h: f64) -> Result<StepOutcome, FmuError> {
        match &mut self.inner {
            Inner::V2(i) => match i.do_step(tc, h) {
                Ok(()) => Ok(StepOutcome::Completed),
                Err(
                    e @ FmuError::Call {
                        status: FmiStatus::Discard,
                        ..
                    },
                ) => {
                    if i.terminated() {
                        Ok(StepOutcome::Terminated(
                            i.last_successful_time().unwrap_or(tc),
                        ))
                    } else {
                        Err(e)
                    }
                }
                Err(e) => Err(e),
            },
            Inner::V3(i) => {
                let r = i.do_step(tc, h)?;
                Ok(if r.terminate_simulation {
                    StepOutcome::Terminated(r.last_successful_time)
                } else {
                    StepOutcome::Completed
                })
            }
        }
    }

    /// Whether the FMU has ended the simulation itself.
    pub fn terminated(&mut self) -> bool {
        match &mut self.inner {
            Inner::V2(i) => i.terminated(),
            Inner::V3(i) => i.last_step().is_some_and(|r| r.terminate_simulation),
        }
    }

    /// How far the last step got, when the FMU says.
    pub fn last_successful_time(&mut self) -> Option<f64> {
        match &mut self.inner {
            Inner::V2(i) => i.last_successful_time(),
            Inner::V3(i) => i.last_step().map(|r| r.last_successful_time),
        }
    }
}

/// Methods that call the same-purpose function of either standard, a line each: the
/// signature, then the FMI 2.0 and the FMI 3.0 instance's method.
macro_rules! either {
    ($($(#[$doc:meta])* fn $name:ident(&mut self $(, $arg:ident: $t:ty)*) -> $ret:ty => $v2:ident / $v3:ident;)*) => {$(
        $(#[$doc])*
        pub fn $name(&mut self $(, $arg: $t)*) -> $ret {
            match &mut self.inner {
                Inner::V2(i) => i.$v2($($arg),*),
                Inner::V3(i) => i.$v3($($arg),*),
            }
        }
    )*};
}
use either;

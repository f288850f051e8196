//! The one small trait between the FMI core (either standard, either interface) and a
//! model: values by value reference, the initialization steps, one communication step (Co-Simulation) or the
//! continuous states, derivatives, event indicators and events (Model Exchange), and a byte
//! encoding of its state for snapshots. The layer owns everything FMI (states, checks,
//! logging, snapshots).

use super::snapshot::{Reader, SnapshotError, Writer};
use super::vars::VarInfo;

/// Result of one communication step.
#[derive(Clone, Debug, PartialEq)]
pub enum StepOutcome {
    Completed,
    /// The step could not be completed; the model stands at `t_reached`.
    Failed {
        t_reached: f64,
        message: String,
    },
}

/// A model the FMI core can run: what an FMU needs of it, and nothing of FMI itself.
pub trait FmuModel: Clone + Send + Sized {
    const GUID: &'static str;
    const LOG_CATEGORIES: &'static [&'static str];
    /// All variables in ModelVariables order.
    const VARIABLES: &'static [VarInfo];

    /// A fresh model with every variable at its start value.
    fn new() -> Self;

    /// Metadata of a value reference of a base type.
    fn info(base: super::vars::BaseType, vr: u32) -> Option<&'static VarInfo>;

    fn get_real(&self, vr: u32) -> Option<f64>;
    fn get_integer(&self, vr: u32) -> Option<i32>;
    fn get_boolean(&self, vr: u32) -> Option<bool>;
    /// Stores an already validated value; returns false if the variable is not settable.
    fn set_real(&mut self, vr: u32, value: f64) -> bool;
    fn set_integer(&mut self, vr: u32, value: i32) -> bool;
    fn set_boolean(&mut self, vr: u32, value: bool) -> bool;
    /// String variables (none by default).
    fn get_string(&self, _vr: u32) -> Option<&str> {
        None
    }
    fn set_string(&mut self, _vr: u32, _value: &str) -> bool {
        false
    }
    /// Checks an Integer value that lies within the variable's min and max against what
    /// the model knows beyond them (a click setting against a loaded click map); the
    /// reason when refused, and the value is then not set.
    fn check_integer(&mut self, _vr: u32, _value: i32) -> Result<(), String> {
        Ok(())
    }
    /// The first Real output whose value is not finite, if any (checked after every step).
    fn first_non_finite_output(&self) -> Option<&'static str>;
    /// The unpacked FMU's resources folder, when the importer gave one at instantiation.
    fn set_resource_location(&mut self, _path: Option<std::path::PathBuf>) {}

    /// Start time and (if defined) stop time of the experiment.
    fn setup_experiment(&mut self, start_time: f64, stop_time: Option<f64>);
    /// Makes the initial values available (initialization mode); errors name the parameters.
    fn compute_initial_values(&mut self) -> Result<(), String>;

    /// Notes on what the last initialisation read leniently (logged, never an error).
    fn take_notes(&mut self) -> Vec<String> {
        Vec::new()
    }
    /// Current model time.
    fn time(&self) -> f64;
    /// Advances to `t_target`.
    fn do_step(&mut self, t_target: f64) -> StepOutcome;
    /// A one-line summary for event logging (solver statistics and such).
    fn statistics(&self) -> String;

    /// Model Exchange: the numbers of continuous states and event indicators.
    const N_STATES: usize = 0;
    const N_EVENT_INDICATORS: usize = 0;
    /// Called at instantiation: whether the importer integrates the model (Model Exchange).
    fn set_model_exchange(&mut self, _on: bool) {}
    /// Model Exchange: the model's time, set by the importer.
    fn set_time(&mut self, _t: f64) {}
    /// Model Exchange: the continuous states, set by the importer (already checked finite
    /// and of length `N_STATES`).
    fn set_continuous_states(&mut self, _x: &[f64]) {}
    fn continuous_states(&self, _x: &mut [f64]) {}
    /// Model Exchange: the time derivatives of the states at the current time and states;
    /// an error when the model cannot be evaluated there.
    fn derivatives(&mut self, _dx: &mut [f64]) -> Result<(), String> {
        Err("this model has no continuous states".into())
    }
    fn event_indicators(&mut self, _z: &mut [f64]) -> Result<(), String> {
        Err("this model has no event indicators".into())
    }
    /// Model Exchange, event mode: handles the events due at the current time and returns
    /// the next time event.
    fn event_update(&mut self) -> Result<Option<f64>, String> {
        Ok(None)
    }
    /// Brings the outputs up to date before they are read (Model Exchange computes them
    /// from the current time and states on demand).
    fn prepare_outputs(&mut self) -> Result<(), String> {
        Ok(())
    }

    fn encode(&self, w: &mut Writer);
    fn decode(r: &mut Reader) -> Result<Self, SnapshotError>;
}

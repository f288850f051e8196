//! The version-neutral FMI core, shared by FMI 2.0 and FMI 3.0 and by Co-Simulation and
//! Model Exchange: the model trait ([`model::FmuModel`]), one instance with its state
//! machines, value checks and logging, FMU-state snapshots, the call guard that keeps
//! panics inside, and the calls both standards make in the same way. `fmi2` and `fmi3` are
//! peers over it that never call each other. It names no model.

pub mod calls;
pub mod export_table;
pub mod ffi;
pub mod fmu_state;
pub mod instance;
pub mod model;
pub mod snapshot;
pub mod state;
pub mod status;
pub mod vars;

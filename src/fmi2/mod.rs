//! The generic FMI 2.0 layer (Co-Simulation and Model Exchange): C ABI types, the exported
//! functions (generic over the model, made the library's symbols by `export_fmi2!`), the
//! state machines, logging and snapshots. It names no model. All `unsafe` of the FMU lives
//! here.

pub mod exports;
pub mod instance;
pub mod slave;
pub mod snapshot;
pub mod state;
pub mod types;
pub mod vars;

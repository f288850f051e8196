//! The generic FMI 2.0 Co-Simulation layer: C ABI types, the exported functions, the state
//! machine, logging and snapshots. All `unsafe` of the FMU lives here.

pub mod exports;
pub mod instance;
pub mod slave;
pub mod snapshot;
pub mod state;
pub mod types;
pub mod vars;

#[cfg(test)]
mod cell_tests;

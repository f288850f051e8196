//! FMI 2.0 (Co-Simulation and Model Exchange) over the version-neutral core in `fmi`: its C
//! types, the calls only FMI 2.0 has (instantiation with its callback struct, the
//! experiment set-up, status queries, the event-info struct) and `export_fmi2!`, the
//! table of its 44 C functions, one line each.

pub mod exports;
pub mod functions;
pub mod types;

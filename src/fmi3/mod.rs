//! The generic FMI 3.0 layer (Co-Simulation and Model Exchange) over the same model trait
//! (`fmi2::slave::Slave`) and the same instance, state tables and snapshots as FMI 2.0: the
//! FMI 3.0 functions translate their arguments (unique value references, scalar-only
//! arrays, the non-variadic logger, `fmi3DoStep`'s out-arguments) and call the shared code.
//! `export_fmi3!(Model)` makes them a library's symbols. It names no model.

pub mod exports;

//! FMI 3.0 (Co-Simulation and Model Exchange) over the version-neutral core in `fmi`: the
//! calls that translate FMI 3.0's arguments (value references unique across types,
//! scalar-only arrays, the non-variadic logger, `fmi3DoStep`'s out-arguments) and
//! `export_fmi3!`, the table of its C functions, one line each.

pub mod exports;
pub mod functions;

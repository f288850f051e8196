//! orca-opt's importer is the workspace crate `fmi-import` (FMI 2.0 and 3.0 Co-Simulation);
//! this module re-exports it and adds how orca-opt opens an FMU: with the unpacking limit
//! that `orca-opt --max-unpacked` passes to itself and its worker processes.

pub use fmi_import::*;

/// The environment variable carrying `--max-unpacked` [bytes] to worker processes.
pub const MAX_UNPACKED_VAR: &str = "ORCA_MAX_UNPACKED";

/// Opens an FMU within the default limits, the total raised by `--max-unpacked`.
pub fn open(path: &std::path::Path) -> Result<Fmu, FmuError> {
    Fmu::open_with(
        path,
        &Options {
            limits: Limits::from_env(MAX_UNPACKED_VAR),
        },
    )
}

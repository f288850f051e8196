//! The FMI C ABI written once in Rust, for both sides of it: the FMU that exports the
//! functions and every importer that calls them (orca-opt's `fmi-import`, the FMU's C-ABI
//! tests and its benchmarks). Enums cross the boundary as plain integers: a value from C
//! that no Rust enum variant has must never become an invalid enum.
//!
//! ```
//! use fmi_sys::{fmi2, fmi3};
//! assert_eq!(fmi2::TERMINATED, 3);
//! assert_eq!(fmi2::REQUIRED_CO_SIMULATION.len(), 34);
//! assert!(fmi3::REQUIRED_CO_SIMULATION.contains(&"fmi3DoStep"));
//! ```

pub mod fmi2;
pub mod fmi3;

//! ORCA rally car FMU: a 7-DOF planar model of an FIA T1 off-road rally car with
//! gas-charged hysteretic dampers, exported as FMI 2.0 and FMI 3.0 units for Co-Simulation
//! and Model Exchange.
//!
//! Layers: `model` (physics) and `solver` (Dormand–Prince) know nothing of FMI; `fmi` is
//! the version-neutral FMI core, with `fmi2` and `fmi3` as peers over it; `orca` joins the
//! physics to the core through the `fmi::model::FmuModel` trait; `variables` holds the code
//! generated from the one variable table.

pub mod fmi;
pub mod fmi2;
pub mod fmi3;
pub mod model;
pub mod orca;
pub mod solver;
pub mod variables;

#[cfg(all(test, feature = "fmi2-exports"))]
mod cell_tests;

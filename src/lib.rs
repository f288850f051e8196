//! ORCA rally car FMU: a 7-DOF planar model of an FIA T1 off-road rally car with
//! gas-charged hysteretic dampers, exported as an FMI 2.0 unit for Co-Simulation and Model
//! Exchange.
//!
//! Layers: `model` (physics) and `solver` (Dormand–Prince) know nothing of FMI;
//! `fmi2` is the generic FMI layer; `orca` joins them through the `fmi2::slave::Slave` trait;
//! `variables` holds the code generated from the one variable table.

pub mod fmi2;
pub mod fmi3;
pub mod model;
pub mod orca;
pub mod solver;
pub mod variables;

#[cfg(all(test, feature = "fmi2-exports"))]
mod cell_tests;

//! orca-optimiser: imports FMI 2.0 and FMI 3.0 Co-Simulation FMUs through the C ABI (never
//! linking a model's code) and searches for Pareto-optimal designs with NSGA-II, NSGA-III,
//! the paper's gamultiobj settings or EGO, in parallel, with checkpoints and a run record
//! that reproduces any design.

pub mod algorithm;
pub mod calibrate;
pub mod distributed;
pub mod embedded;
pub mod fit;
pub mod fmu;
pub mod isolate;
pub mod pareto;
pub mod platforms;
pub mod problem;
pub mod record;
pub mod report;
pub mod robust;
pub mod run;
pub mod sensitivity;
pub mod setup;
pub mod ssp;
pub mod web;

//! orca-optimiser: imports FMI 2.0 and FMI 3.0 Co-Simulation FMUs through the C ABI (never
//! linking a model's code) and searches for Pareto-optimal designs of N objectives with
//! NSGA-II, NSGA-III, the paper's gamultiobj settings or EGO, on continuous, stepped and
//! click variables, nominally or robustly over sampled uncertainties, in parallel, on MPI
//! ranks or in isolated workers, with checkpoints and a run record that reproduces any
//! design; plus sensitivity, parameter estimation from logged runs (`fit`) and SSP 1.0
//! parameter sets (`ssp`).

pub mod algorithm;
pub mod designs;
pub mod distributed;
pub mod error;
pub mod files;
pub mod fit;
pub mod fitting;
pub mod fmu;
pub mod input;
pub mod isolate;
pub mod orca;
pub mod pages;
pub mod pareto;
pub mod platforms;
pub mod plot;
pub mod problem;
pub mod record;
pub mod report;
pub mod results;
pub mod robust;
pub mod robustness;
pub mod run;
pub mod sensitivity;
pub mod simulation;
pub mod source;
pub mod ssp;
pub mod web;

//! The ORCA car and the paper, beside the generic engine (which imports nothing from here):
//! the paper's problem (`paper`), its study's calibration against the figures
//! (`calibrate`), damper setups as a mechanic reads them (`setup`), and the bundled FMU
//! carried inside orca-opt (`embedded`).

pub mod calibrate;
pub mod embedded;
pub mod paper;
pub mod setup;

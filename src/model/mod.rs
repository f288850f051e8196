//! The ORCA rally-car physics as plain Rust: vehicle, damper, springs, tyre, road, driver,
//! objectives. Nothing here knows it runs inside an FMU.

pub mod damper;
pub mod driver;
pub mod equilibrium;
pub mod objectives;
pub mod params;
pub mod road;
pub mod simulation;
pub mod suspension;
pub use orca_car_data as tables;
pub mod trig;
pub mod tyre;
pub mod vehicle;

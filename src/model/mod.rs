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

/// Uniform numbers in [0, 1) from a 64-bit linear congruential generator (Knuth's MMIX
/// constants), for the model's randomised tests: a fixed sequence for a seed.
#[cfg(test)]
pub(crate) fn uniform(seed: u64) -> impl FnMut() -> f64 {
    let mut state = seed;
    move || {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (state >> 11) as f64 / (1u64 << 53) as f64
    }
}

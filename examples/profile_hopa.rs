//! A profiling driver: N hopa runs of the first calibration (the setup of the model-speed
//! figures) through the Rust API with a 1 ms communication step, for `valgrind --tool=callgrind` or `perf` (README, "Where a run's time goes").
//! Run: `cargo run --release -p orca-rally-car --example profile_hopa -- 100`; a second
//! argument `wavy` runs the wavy road instead (0.05 m waves of 2 m at 15 m/s), `hopa` the
//! jump; a third, `one`, takes the run in one communication step.

use orca_rally_car::model::params::Params;
use orca_rally_car::model::simulation::Simulation;

fn main() {
    let n: usize = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(20);
    let mut p = Params::first_calibration();
    if std::env::args().nth(2).as_deref() == Some("wavy") {
        p = p.on_paper_waves();
    }
    // A third argument `one` takes the run in one communication step (as orca-opt does).
    let steps = if std::env::args().nth(3).as_deref() == Some("one") {
        1
    } else {
        1600
    };
    let mut peak = 0.0;
    let t0 = std::time::Instant::now();
    for _ in 0..n {
        let mut sim = Simulation::start(&p, [0.0; 2], 0.0, Some(1.6)).expect("set0 starts");
        for k in 1..=steps {
            sim.advance_to(k as f64 * 1.6 / steps as f64)
                .expect("set0 runs");
        }
        peak = sim.outputs.objective_peak_pitch;
    }
    eprintln!(
        "{n} runs, {:.3} ms per run, peak pitch {peak:.6} rad",
        t0.elapsed().as_secs_f64() * 1e3 / n as f64
    );
}

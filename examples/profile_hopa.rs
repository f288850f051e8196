use orca_rally_car::model::params::Params;
use orca_rally_car::model::simulation::Simulation;
fn main() {
    let n: usize = std::env::args()
        .nth(1)
        .map(|s| s.parse().unwrap())
        .unwrap_or(20);
    let p = Params::set0();
    let mut acc = 0.0;
    let t0 = std::time::Instant::now();
    for _ in 0..n {
        let mut sim = Simulation::start(&p, [0.0; 2], 0.0, Some(1.6)).unwrap();
        for k in 1..=1600 {
            sim.advance_to(k as f64 * 1e-3).unwrap();
        }
        acc += sim.outputs.objective_peak_pitch;
    }
    eprintln!(
        "{acc} {:.3} ms/run",
        t0.elapsed().as_secs_f64() * 1e3 / n as f64
    );
}

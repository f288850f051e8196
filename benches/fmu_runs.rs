//! Benchmark of the FMU through the C ABI: one 1.6 s hopa run and one wavy run of set0 with a
//! 1 ms communication step (instantiate to free), the right-hand-side evaluation count
//! against the prototype's, and the cost of one right-hand-side evaluation.
//! Run with `cargo bench -p orca-rally-car --bench fmu_runs`.

#[path = "../tests/common/mod.rs"]
mod common;

use common::*;
use orca_rally_car::model::params::Params;
use orca_rally_car::model::simulation::Simulation;
use orca_rally_car::solver::dopri5::OdeSystem;
use std::time::Instant;

struct Case {
    name: &'static str,
    settings: &'static [(&'static str, f64)],
    prototype_rhs: f64,
    target_ms: f64,
}

const CASES: [Case; 2] = [
    Case {
        name: "hopa",
        settings: &[],
        prototype_rhs: 2504.0,
        target_ms: 2.0,
    },
    Case {
        name: "wavy",
        settings: &[
            ("road.height", 0.05),
            ("road.length", 2.0),
            ("road.start", 1.0),
            ("vehicle.v0", 15.0),
        ],
        prototype_rhs: 4934.0,
        target_ms: 4.0,
    },
];

fn one_run(fmu: &Fmu, case: &Case) -> (f64, i32) {
    let t0 = Instant::now();
    let i = Inst::new(fmu, None);
    if case.name == "wavy" {
        assert_eq!(i.set_int("road.profile", 2), 0);
    }
    for (n, v) in case.settings {
        assert_eq!(i.set(n, *v), 0);
    }
    i.init(Some(1.6));
    i.run(1e-3, 1.6);
    let mut rhs = [0i32];
    let get_int = f!(fmu, "fmi2GetInteger", GetIntFn);
    let vr = orca_rally_car::variables::by_name("solver.rhs_evaluations")
        .unwrap()
        .vr;
    unsafe { get_int(i.c, &vr, 1, rhs.as_mut_ptr()) };
    drop(i);
    (t0.elapsed().as_secs_f64() * 1e3, rhs[0])
}

fn rhs_cost_ns() -> f64 {
    let p = Params::set0();
    let mut sim = Simulation::start(&p, [0.0; 2], 0.0, Some(1.6)).unwrap();
    let mut states = Vec::new();
    for k in 1..=160 {
        sim.advance_to(k as f64 * 0.01).unwrap();
        states.push((sim.t, sim.y));
    }
    let veh = sim.vehicle.clone();
    let mut dy = [0.0; 16];
    let reps = 2000;
    let t0 = Instant::now();
    let mut acc = 0.0;
    for _ in 0..reps {
        for (t, y) in &states {
            veh.rhs(*t, y, &mut dy).unwrap();
            acc += dy[9];
        }
    }
    let ns = t0.elapsed().as_secs_f64() * 1e9 / (reps * states.len()) as f64;
    assert!(acc.is_finite());
    ns
}

fn main() {
    let fmu = Fmu::load();
    println!("| scenario | median per run [ms] | best [ms] | target [ms] | RHS evaluations | prototype | ns per RHS (run time / RHS) |");
    println!("|---|---|---|---|---|---|---|");
    for case in &CASES {
        for _ in 0..5 {
            one_run(&fmu, case);
        }
        let mut times: Vec<f64> = Vec::new();
        let mut rhs = 0;
        for _ in 0..100 {
            let (ms, n) = one_run(&fmu, case);
            times.push(ms);
            rhs = n;
        }
        times.sort_by(f64::total_cmp);
        let median = times[times.len() / 2];
        println!(
            "| {} | {median:.3} | {:.3} | {} | {rhs} ({:+.1} %) | {} | {:.0} |",
            case.name,
            times[0],
            case.target_ms,
            100.0 * (rhs as f64 / case.prototype_rhs - 1.0),
            case.prototype_rhs,
            median * 1e6 / rhs as f64
        );
    }
    println!(
        "\none right-hand-side evaluation (5x5 Cholesky, two contact searches): {:.0} ns",
        rhs_cost_ns()
    );
}

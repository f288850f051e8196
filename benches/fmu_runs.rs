//! Benchmark of the FMU through the C ABI: one 1.6 s hopa run and one wavy run with a 1 ms
//! communication step (and in one 1.6 s step, as orca-opt runs them), of the first calibration (the setup the model-speed figures were measured on) and of
//! the calibrated set0 (instantiate to free), the right-hand-side evaluation count
//! against the prototype's, the cost of one right-hand-side evaluation and of its parts.
//! Run with `cargo bench -p orca-rally-car --bench fmu_runs`; with
//! `ORCA_BASELINE_LIB=path/to/liborca_rally_car.so` (another build of the same variable
//! table's value references; `ORCA_BASELINE_GUID` gives its GUID when that table has since
//! grown) both libraries run alternately in the same process and the table gives the ratio;
//! `ORCA_BENCH_ONLY=runs` or `parts` runs one of the two tables.

#[path = "../tests/common/mod.rs"]
mod common;

use common::*;
use orca_rally_car::model::params::Params;
use orca_rally_car::model::simulation::Simulation;
use orca_rally_car::model::suspension::stop_forces;
use orca_rally_car::model::tyre::{find_contact, tyre_forces};
use orca_rally_car::model::vehicle::{ix, solve_mass, State, Vehicle};
use orca_rally_car::solver::dopri5::OdeSystem;
use std::time::Instant;

struct Case {
    name: &'static str,
    /// The first calibration's parameters set explicitly (the setup of the model-speed figures
    /// and of the prototype's RHS counts); otherwise the start values (the calibrated set0).
    first: bool,
    settings: &'static [(&'static str, f64)],
    prototype_rhs: f64,
    target_ms: f64,
    /// Communication step [s]: 1 ms, or the whole run in one step (as orca-opt runs it).
    step: f64,
}

const WAVY: &[(&str, f64)] = &[
    ("road.height", 0.05),
    ("road.length", 2.0),
    ("road.start", 1.0),
    ("vehicle.v0", 15.0),
];

const CASES: [Case; 6] = [
    Case {
        name: "hopa",
        first: true,
        settings: &[],
        prototype_rhs: 2504.0,
        target_ms: 0.5,
        step: 1e-3,
    },
    Case {
        name: "wavy",
        first: true,
        settings: WAVY,
        prototype_rhs: 4934.0,
        target_ms: 1.0,
        step: 1e-3,
    },
    Case {
        name: "hopa, one 1.6 s step",
        first: true,
        settings: &[],
        prototype_rhs: 2504.0,
        target_ms: 0.5,
        step: 1.6,
    },
    Case {
        name: "wavy, one 1.6 s step",
        first: true,
        settings: WAVY,
        prototype_rhs: 4934.0,
        target_ms: 1.0,
        step: 1.6,
    },
    Case {
        name: "hopa, calibrated set0",
        first: false,
        settings: &[],
        prototype_rhs: 2504.0,
        target_ms: 0.5,
        step: 1e-3,
    },
    Case {
        name: "wavy, calibrated set0",
        first: false,
        settings: WAVY,
        prototype_rhs: 4934.0,
        target_ms: 1.0,
        step: 1e-3,
    },
];

fn one_run(fmu: &Fmu, case: &Case) -> (f64, i32) {
    let t0 = Instant::now();
    let i = Inst::new(fmu, None);
    if case.first {
        i.first_calibration();
    }
    if case.name.starts_with("wavy") {
        assert_eq!(i.set_int("road.profile", 2), 0);
    }
    for (n, v) in case.settings {
        assert_eq!(i.set(n, *v), 0);
    }
    i.init(Some(1.6));
    i.run(case.step, 1.6);
    let mut rhs = [0i32];
    let get_int = f!(fmu, "fmi2GetInteger", GetIntFn);
    let vr = orca_rally_car::variables::by_name("solver.rhs_evaluations")
        .unwrap()
        .vr;
    unsafe { get_int(i.c, &vr, 1, rhs.as_mut_ptr()) };
    drop(i);
    (t0.elapsed().as_secs_f64() * 1e3, rhs[0])
}

/// States of a run of the first calibration every 10 ms (hopa, or the wavy road), with the
/// vehicle.
fn recorded_states(wavy: bool) -> (Vehicle, Vec<(f64, State)>) {
    let mut p = Params::first_calibration();
    if wavy {
        p = p.on_paper_waves();
    }
    let mut sim = Simulation::start(&p, [0.0; 2], 0.0, Some(1.6)).unwrap();
    let mut states = Vec::new();
    for k in 1..=160 {
        sim.advance_to(k as f64 * 0.01).unwrap();
        states.push((sim.t, sim.y));
    }
    (sim.vehicle.clone(), states)
}

/// Median over 7 repetitions of the time per state of `f` over all recorded states [ns].
fn time_per_state(n: usize, mut f: impl FnMut(usize) -> f64) -> f64 {
    let reps = 2000;
    let mut acc = 0.0;
    let mut times: Vec<f64> = (0..7)
        .map(|_| {
            let t0 = Instant::now();
            for _ in 0..reps {
                for k in 0..n {
                    acc += f(k);
                }
            }
            t0.elapsed().as_secs_f64() * 1e9 / (reps * n) as f64
        })
        .collect();
    assert!(acc.is_finite());
    times.sort_by(f64::total_cmp);
    times[3]
}

/// One RHS evaluation and its parts, timed separately on the recorded states [ns].
fn rhs_parts(wavy: bool) -> Vec<(&'static str, f64)> {
    let (veh, states) = recorded_states(wavy);
    let n = states.len();
    let p = &veh.p;
    // The parts' inputs, prepared once per state and wheel.
    let geo: Vec<_> = states
        .iter()
        .map(|(_, y)| {
            let wc = veh.wheel_centres(y);
            let jac = veh.jacobians(y);
            let qd = &y[7..14];
            let vel = |i: usize, r: usize| (0..7).map(|c| jac[i][r][c] * qd[c]).sum::<f64>();
            [0, 1].map(|i| (wc[i], [vel(i, 0), vel(i, 1)]))
        })
        .collect();
    let contacts: Vec<_> = geo
        .iter()
        .map(|g| {
            [0, 1].map(|i| find_contact(&veh.road, g[i].0[0], g[i].0[1], p.tyre.radius).unwrap())
        })
        .collect();
    let masses: Vec<_> = states
        .iter()
        .map(|(_, y)| {
            let m = veh.mass_matrix(y);
            let q = [ix::X, ix::Z, ix::PHI, ix::S_F, ix::S_R];
            let mut body = [[0.0; 3]; 3];
            let mut arm = [[0.0; 3]; 2];
            for r in 0..3 {
                for c in 0..3 {
                    body[r][c] = m[q[r]][q[c]];
                }
                arm[0][r] = m[q[r]][ix::S_F];
                arm[1][r] = m[q[r]][ix::S_R];
            }
            (body, arm, [m[ix::S_F][ix::S_F], m[ix::S_R][ix::S_R]])
        })
        .collect();
    let mut dy = [0.0; 16];
    let full = time_per_state(n, |k| {
        let (t, y) = &states[k];
        veh.rhs(*t, y, &mut dy).unwrap();
        dy[9]
    });
    let kinematics = time_per_state(n, |k| {
        let y = &states[k].1;
        let (sp, cp) = orca_rally_car::model::trig::sin_cos(y[ix::PHI]);
        let g0 = veh.axle(0, y[ix::S_F]);
        let g1 = veh.axle(1, y[ix::S_R]);
        sp * g0.a + cp * g1.zb + g0.dda + g1.da
    });
    let contact = time_per_state(n, |k| {
        let g = &geo[k];
        (0..2)
            .map(|i| {
                find_contact(&veh.road, g[i].0[0], g[i].0[1], p.tyre.radius)
                    .unwrap()
                    .distance
            })
            .sum()
    });
    let tyre = time_per_state(n, |k| {
        let y = &states[k].1;
        (0..2)
            .map(|i| {
                tyre_forces(
                    &p.tyre,
                    contacts[k][i],
                    geo[k][i].1,
                    y[ix::VEL + ix::TH_F + i],
                )
                .long_force
            })
            .sum()
    });
    let dampers = time_per_state(n, |k| {
        let y = &states[k].1;
        (0..2)
            .map(|i| {
                orca_rally_car::model::damper::maxwell_rate(
                    &veh.backbone[i],
                    p.damper.k_h,
                    y[ix::VEL + ix::S_F + i],
                    y[ix::FD_F + i],
                )
            })
            .sum()
    });
    let elastic = time_per_state(n, |k| {
        let y = &states[k].1;
        (0..2)
            .map(|i| {
                let s = y[ix::S_F + i];
                let st = stop_forces(&p.stop, s, y[ix::VEL + ix::S_F + i]);
                veh.springs[i].force(s) + veh.gas.force(s) + st.bump + st.metal + st.rebound
            })
            .sum()
    });
    let solve = time_per_state(n, |k| {
        let (body, arm, stroke) = &masses[k];
        solve_mass(*body, arm, stroke, &[1.0, 2.0, 3.0, 4.0, 5.0]).unwrap()[2]
    });
    let parts = kinematics + contact + tyre + dampers + elastic + solve;
    vec![
        ("one right-hand-side evaluation", full),
        ("kinematics (pitch sin/cos, both arms)", kinematics),
        ("contact search, both wheels", contact),
        ("tyre forces (radial, Magic Formula), both", tyre),
        ("dampers (backbone, Maxwell rate), both", dampers),
        ("springs, gas, stops, both", elastic),
        ("mass-matrix solve (block elimination)", solve),
        (
            "the rest: assembly, velocity terms, driver, checks",
            full - parts,
        ),
    ]
}

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn main() {
    let fmu = Fmu::load();
    let baseline = std::env::var_os("ORCA_BASELINE_LIB").map(|p| {
        let mut b = Fmu::load_from(p.as_ref());
        if let Ok(g) = std::env::var("ORCA_BASELINE_GUID") {
            b.guid = std::ffi::CString::new(g).unwrap();
        }
        b
    });
    if baseline.is_some() {
        println!("| scenario | median per run [ms] | baseline [ms] | ratio | target [ms] | RHS evaluations | baseline RHS | ns per RHS (run time / RHS) |");
        println!("|---|---|---|---|---|---|---|---|");
    } else {
        println!("| scenario | median per run [ms] | best [ms] | target [ms] | RHS evaluations | prototype | ns per RHS (run time / RHS) |");
        println!("|---|---|---|---|---|---|---|");
    }
    // `ORCA_BENCH_ONLY=parts` or `=runs` runs one of the two tables.
    let only = std::env::var("ORCA_BENCH_ONLY").unwrap_or_default();
    for case in CASES.iter().filter(|_| only != "parts") {
        for _ in 0..5 {
            one_run(&fmu, case);
            if let Some(b) = &baseline {
                one_run(b, case);
            }
        }
        let (mut times, mut base_times) = (Vec::new(), Vec::new());
        let (mut rhs, mut base_rhs) = (0, 0);
        for _ in 0..100 {
            let (ms, n) = one_run(&fmu, case);
            times.push(ms);
            rhs = n;
            if let Some(b) = &baseline {
                let (ms, n) = one_run(b, case);
                base_times.push(ms);
                base_rhs = n;
            }
        }
        let med = median(&mut times);
        if baseline.is_some() {
            let base = median(&mut base_times);
            println!(
                "| {} | {med:.3} | {base:.3} | {:.2} | {} | {rhs} | {base_rhs} | {:.0} |",
                case.name,
                med / base,
                case.target_ms,
                med * 1e6 / rhs as f64
            );
        } else {
            println!(
                "| {} | {med:.3} | {:.3} | {} | {rhs} ({:+.1} %) | {} | {:.0} |",
                case.name,
                times[0],
                case.target_ms,
                100.0 * (rhs as f64 / case.prototype_rhs - 1.0),
                case.prototype_rhs,
                med * 1e6 / rhs as f64
            );
        }
    }
    if only == "runs" {
        return;
    }
    println!(
        "\n| part (first-calibration states every 10 ms) | hopa [ns] | wavy [ns] |\n|---|---|---|"
    );
    for ((name, hopa), (_, wavy)) in rhs_parts(false).into_iter().zip(rhs_parts(true)) {
        println!("| {name} | {hopa:.0} | {wavy:.0} |");
    }
}

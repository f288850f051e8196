//! How accurate the model's answers are at a solver setting, and what that setting costs:
//! the 42 cases of the same-answers test (set0 and 20 seeded random designs per scenario,
//! frozen parameters) at several tolerances, against a reference at a ten-thousand-fold
//! tighter one. It shows how far the default tolerance's answers are from converged ones,
//! how much a looser setting would move them, and how many RHS evaluations each needs, so
//! the speed/accuracy trade-off of `solver.*` is measured rather than guessed.
//! Run with `cargo bench -p orca-rally-car --bench answer_resolution`.

#[path = "../tests/common/mod.rs"]
mod common;

use common::answers::*;
use common::*;

/// One solver setting: a name and the values set after the frozen parameters.
struct Setting {
    name: &'static str,
    values: &'static [(&'static str, f64)],
}

/// The default tolerances (`solver.rtol` 1e-6, atol 1e-6 m, 1e-5 m/s, 0.01 N), set
/// explicitly so the frozen parameters' values are what is varied.
const SETTINGS: [Setting; 9] = [
    Setting {
        name: "default (rtol 1e-6, atol_force 0.01 N)",
        values: &[],
    },
    Setting {
        name: "rtol 1.0001e-6 (a 0.01 % change)",
        values: &[("solver.rtol", 1.0001e-6)],
    },
    Setting {
        name: "rtol 1e-7",
        values: &[("solver.rtol", 1e-7)],
    },
    Setting {
        name: "rtol 1e-5",
        values: &[("solver.rtol", 1e-5)],
    },
    Setting {
        name: "atol_force 0.1 N",
        values: &[("solver.atol_force", 0.1)],
    },
    Setting {
        name: "atol_force 1 N",
        values: &[("solver.atol_force", 1.0)],
    },
    Setting {
        name: "rtol 1e-5, atol_force 1 N",
        values: &[("solver.rtol", 1e-5), ("solver.atol_force", 1.0)],
    },
    Setting {
        name: "rtol 1e-4, atol_force 10 N",
        values: &[("solver.rtol", 1e-4), ("solver.atol_force", 10.0)],
    },
    Setting {
        name: "rtol 1e-3, all atol x 100",
        values: &[
            ("solver.rtol", 1e-3),
            ("solver.atol_position", 1e-4),
            ("solver.atol_velocity", 1e-3),
            ("solver.atol_force", 1.0),
        ],
    },
];

/// The reference: every tolerance 1e-4 of the default.
const REFERENCE: &[(&str, f64)] = &[
    ("solver.rtol", 1e-10),
    ("solver.atol_position", 1e-10),
    ("solver.atol_velocity", 1e-9),
    ("solver.atol_force", 1e-6),
];
/// A second reference at a tenfold tighter tolerance again, to show the first converged.
const REFERENCE_CHECK: &[(&str, f64)] = &[
    ("solver.rtol", 1e-11),
    ("solver.atol_position", 1e-11),
    ("solver.atol_velocity", 1e-10),
    ("solver.atol_force", 1e-7),
];

/// Relative differences of the 0.1 % objectives (not the event-type criteria) of `got`
/// against `want`, over all cases.
fn differences(names: &[&str], got: &[Vec<f64>], want: &[Vec<f64>]) -> Vec<f64> {
    let mut out = Vec::new();
    for (g, w) in got.iter().zip(want) {
        for ((name, a), b) in names.iter().zip(g).zip(w) {
            if EVENT_CRITERIA.iter().any(|(n, _)| n == name) {
                continue;
            }
            out.push((a - b).abs() / a.abs().max(b.abs()).max(1e-12));
        }
    }
    out.sort_by(f64::total_cmp);
    out
}

fn quantile(sorted: &[f64], q: f64) -> f64 {
    sorted[((sorted.len() - 1) as f64 * q).round() as usize]
}

fn main() {
    let fmu = Fmu::load();
    let params = frozen_parameters();
    let names = objective_names();
    let cases = cases();
    let all = |extra: &[(&str, f64)]| -> (Vec<Vec<f64>>, Vec<i32>) {
        cases
            .iter()
            .map(|(_, scenario, d)| run_with(&fmu, &params, scenario, d, 1.6, extra))
            .unzip()
    };
    // Wall time of all 42 runs in one 1.6 s step, median of 5 [ms].
    let timed = |extra: &[(&str, f64)]| -> f64 {
        let mut t: Vec<f64> = (0..5)
            .map(|_| {
                let t0 = std::time::Instant::now();
                all(extra);
                t0.elapsed().as_secs_f64() * 1e3
            })
            .collect();
        t.sort_by(f64::total_cmp);
        t[2]
    };
    let (reference, _) = all(REFERENCE);
    let (check, _) = all(REFERENCE_CHECK);
    let conv = differences(&names, &reference, &check);
    println!(
        "Reference (tolerances 1e-4 of the default) against one tenfold tighter: largest {:.1e}, median {:.1e} over {} values.\n",
        conv[conv.len() - 1],
        quantile(&conv, 0.5),
        conv.len()
    );
    println!("| setting | against the reference: median / 90 % / largest | against the default: largest | RHS, hopa cases (median) | RHS, wavy cases (median) | time of the 42 runs (one step each) against the default's |");
    println!("|---|---|---|---|---|---|");
    let (default, _) = all(SETTINGS[0].values);
    timed(SETTINGS[0].values); // warm-up: the first timed round runs slower
    let default_ms = timed(SETTINGS[0].values);
    for s in &SETTINGS {
        let (values, rhs) = all(s.values);
        let e = differences(&names, &values, &reference);
        let d = differences(&names, &values, &default);
        let median_rhs = |scenario: &str| {
            let mut r: Vec<i32> = cases
                .iter()
                .zip(&rhs)
                .filter(|((_, sc, _), _)| *sc == scenario)
                .map(|(_, n)| *n)
                .collect();
            r.sort();
            r[r.len() / 2]
        };
        println!(
            "| {} | {:.3} % / {:.3} % / {:.3} % | {:.3} % | {} | {} | {:.2} |",
            s.name,
            100.0 * quantile(&e, 0.5),
            100.0 * quantile(&e, 0.9),
            100.0 * e[e.len() - 1],
            100.0 * d[d.len() - 1],
            median_rhs("hopa"),
            median_rhs("wavy"),
            timed(s.values) / default_ms,
        );
    }
}

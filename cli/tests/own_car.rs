//! Bring your own car from the command line: the examples with measured damper tables and
//! ISO 8608 roads run, String parameters reach the FMU from problem files (relative to the
//! problem file) and from `simulate --set`, and a text for a numeric variable (or a number
//! for a String) is refused with exit 2.

mod common;

use common::{cli, cli_ok, dir as tmp, err, last_value, says};

use std::path::{Path, PathBuf};

fn examples() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../optimiser/examples")
}

#[test]
fn the_own_car_examples_run() {
    for (example, objectives) in [
        ("measured-dampers.toml", vec!["comfort", "grip"]),
        ("chassis.toml", vec!["pitch", "comfort", "grip"]),
    ] {
        let out = tmp(example);
        let o = cli(
            "optimise --algorithm nsga2 --problem {} --evals 80 --pop 20 --force --out {}",
            &[&examples().join(example), &out],
        );
        assert!(o.status.success(), "{example}: {}", err(&o));
        let s: serde_json::Value = common::json(&out.join("summary.json"));
        assert_eq!(s["objectives"], serde_json::json!(objectives), "{example}");
        assert_eq!(s["failures"], 0, "{example}");
        // set0 normalises every objective to 1; the front holds designs better than set0.
        assert!(s["pareto_size"].as_u64().unwrap() >= 1);
        assert_eq!(s["set0"]["w"].as_array().unwrap().len(), objectives.len());
    }
}

#[test]
fn string_parameters_reach_the_fmu() {
    let d = tmp("strings");
    // A measured front curve by --set changes the simulation against the parametric one.
    let table = examples().join("data/front-damper.csv");
    let base = d.join("base");
    cli_ok("simulate --out {}", &[&base]);
    let with = d.join("with");
    cli_ok(
        "simulate --set {} --out {}",
        &[&format!("damper.front.table={}", table.display()), &with],
    );
    let (a, b) = (
        last_value(&base.join("timeseries.csv"), "objective.peak_pitch"),
        last_value(&with.join("timeseries.csv"), "objective.peak_pitch"),
    );
    assert!((a - b).abs() > 1e-3 * a, "{a} {b}");
    // A missing file is named in the error.
    let o = cli(
        "simulate --set damper.front.table=/nonexistent/curve.csv --out {}",
        &[&d.join("bad")],
    );
    // Checked before any simulation: exit 2, the name as written.
    says(&o, 2, &["/nonexistent/curve.csv"]);
    // Problem files: a relative file beside the problem file; kinds must match.
    std::fs::copy(&table, d.join("front.csv")).unwrap();
    let problem = |fixed: &str| {
        let p = d.join("p.toml");
        std::fs::write(
            &p,
            format!("fixed = {{ {fixed} }}\n[[design]]\nname = \"damper.front.d2\"\nlower = 0.5\nupper = 1.5\nbaseline = 1.0\n[[scenario]]\nname = \"s\"\nstop = 1.6\n[[objective]]\nname = \"w1\"\noutput = \"objective.peak_pitch\"\n[[objective]]\nname = \"w2\"\noutput = \"objective.peak_az\"\n"),
        )
        .unwrap();
        p
    };
    let p = problem("\"damper.front.table\" = \"front.csv\"");
    let out = d.join("opt");
    let s = common::optimised(
        "optimise --algorithm nsga2 --problem {} --evals 40 --pop 20 --out {}",
        &[&p, &out],
        &out,
    );
    // set0's raw peak pitch is the measured-curve run's, not the parametric one's.
    let raw = s["set0"]["raw"][0].as_f64().unwrap();
    assert!((raw - b).abs() <= 1e-9 * b, "{raw} vs {b}");
    for (fixed, needle) in [
        (
            "\"damper.front.table\" = 3.0",
            "is a String: give it a quoted text",
        ),
        ("\"vehicle.v0\" = \"fast\"", "is numeric, not a String"),
    ] {
        let p = problem(fixed);
        let o = cli(
            "optimise --algorithm nsga2 --problem {} --evals 40 --pop 20 --force --out {}",
            &[&p, &out],
        );
        assert_eq!(o.status.code(), Some(2), "{fixed}: {}", err(&o));
        assert!(err(&o).contains(needle), "{fixed}: {}", err(&o));
    }
}

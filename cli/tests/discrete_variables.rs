//! Discrete design variables (`step`, `integer`) and the run-wide cache: every design every
//! algorithm evaluates lies on the variables' values, a design met again is taken from the
//! cache (counted, and exactly the values of its first evaluation), results do not depend on
//! the thread count, and bad declarations are refused naming the variable.

#[macro_use]
mod common;
use common::{cli, csv, dir as tmp, err, json, run};
use std::collections::HashMap;
use std::path::Path;

const STEPS: &str = concat!(
    r#"
title = "two adjusters in steps of 0.1"
[[design]]
name = "damper.front.d2"
lower = 0.5
upper = 1.5
baseline = 1.0
step = 0.1
[[design]]
name = "damper.rear.d4"
lower = 0.5
upper = 1.5
baseline = 1.0
step = 0.1
"#,
    hopa_scenario!(),
    two_objectives!()
);

fn optimise(problem: &Path, out: &Path, extra: &[&str]) {
    let o = run(&[
        &[
            "optimise",
            "--algorithm",
            "nsga2",
            "--problem",
            problem.to_str().unwrap(),
            "--pop",
            "20",
            "--seed",
            "3",
            "--out",
            out.to_str().unwrap(),
        ][..],
        extra,
    ]
    .concat());
    assert!(o.status.success(), "{}", err(&o));
}

/// The columns of a header that hold an adjuster's clicks (its name ends in lsc, hsc, lsr
/// or hsr).
fn adjuster_columns(header: &[String]) -> Vec<usize> {
    (0..header.len())
        .filter(|&k| {
            ["lsc", "hsc", "lsr", "hsr"]
                .iter()
                .any(|a| header[k].ends_with(a))
        })
        .collect()
}

#[test]
fn every_algorithm_evaluates_only_discrete_values_and_the_cache_saves_repeats() {
    let d = tmp("steps");
    let problem = d.join("steps.toml");
    std::fs::write(&problem, STEPS).unwrap();
    for algorithm in ["nsga2", "nsga3", "gamultiobj", "ego", "auto"] {
        let out = d.join(algorithm);
        let evals = if algorithm == "ego" { "60" } else { "300" };
        optimise(
            &problem,
            &out,
            &["--algorithm", algorithm, "--evals", evals],
        );
        let rows = csv(&out.join("archive.csv"));
        let col = |n: &str| rows[0].iter().position(|h| h == n).unwrap();
        let (a, b) = (col("damper.front.d2"), col("damper.rear.d4"));
        let mut first: HashMap<(String, String), Vec<String>> = HashMap::new();
        for r in &rows[1..] {
            for c in [a, b] {
                let v: f64 = r[c].parse().unwrap();
                // On the grid 0.5, 0.6, ..., 1.5, written as such.
                assert!((0.5..=1.5).contains(&v), "{algorithm}: {v}");
                let k = ((v - 0.5) / 0.1).round();
                assert_eq!(
                    r[c],
                    format!("{}", (5.0 + k) / 10.0),
                    "{algorithm}: {} written",
                    r[c]
                );
            }
            // A design met again has exactly the objectives of its first evaluation.
            let key = (r[a].clone(), r[b].clone());
            let f: Vec<String> = r[a.max(b) + 1..a.max(b) + 5].to_vec();
            if let Some(prev) = first.get(&key) {
                assert_eq!(prev, &f, "{algorithm}: {key:?}");
            } else {
                first.insert(key, f);
            }
        }
        let s = json(&out.join("summary.json"));
        let evaluated = rows.len() as u64 - 1;
        let hits = s["cache_hits"].as_u64().unwrap();
        // 121 designs exist: most of the budget repeats them, and only distinct ones were
        // simulated.
        assert_eq!(hits, evaluated - first.len() as u64, "{algorithm}");
        assert!(first.len() <= 121 && hits > 0, "{algorithm}: {hits} hits");
    }
    // Threads: the same front.
    let one = d.join("one");
    let two = d.join("two");
    optimise(&problem, &one, &["--evals", "300", "--threads", "1"]);
    optimise(&problem, &two, &["--evals", "300", "--threads", "2"]);
    assert_eq!(
        common::read(&one.join("pareto.csv")),
        common::read(&two.join("pareto.csv"))
    );
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn bad_discrete_declarations_are_refused_naming_the_variable() {
    let d = tmp("bad-steps");
    for (from, to, needle) in [
        (
            "step = 0.1\n[[design]]",
            "step = 0.0\n[[design]]",
            "design variable damper.front.d2: step must be positive, got 0",
        ),
        (
            "step = 0.1\n[[design]]",
            "step = 2.0\n[[design]]",
            "step 2 is larger than the range",
        ),
        (
            "baseline = 1.0\nstep = 0.1\n[[design]]",
            "baseline = 1.05\nstep = 0.1\n[[design]]",
            "baseline 1.05 is not one of its discrete values",
        ),
        (
            "step = 0.1\n[[design]]",
            "integer = true\n[[design]]",
            "integer = true needs whole-number bounds",
        ),
    ] {
        let text = STEPS.replacen(from, to, 1);
        assert_ne!(text, STEPS, "{needle}");
        let f = d.join("bad.toml");
        std::fs::write(&f, text).unwrap();
        let o = cli(
            "optimise --algorithm nsga2 --problem {} --evals 40 --out {}",
            &[&f, &d.join("out")],
        );
        assert_eq!(o.status.code(), Some(2), "{needle}: {}", err(&o));
        assert!(
            err(&o).contains(needle),
            "expected {needle:?} in {}",
            err(&o)
        );
    }
    let _ = std::fs::remove_dir_all(&d);
}

/// The click example (examples/clicks.toml: the eight click adjusters of the sample maps on
/// the paper's hopa problem) with 2,000 evaluations: every design evaluated is a valid
/// click setting, some are met again and taken from the cache, and the named setups come
/// out in clicks with their change against set0 and one setup-sheet page each.
#[test]
fn the_click_example_dials_only_valid_clicks() {
    let d = tmp("clicks");
    let problem = Path::new(env!("CARGO_MANIFEST_DIR")).join("../optimiser/examples/clicks.toml");
    let out = d.join("out");
    optimise(&problem, &out, &["--evals", "2000"]);
    let rows = csv(&out.join("archive.csv"));
    let adjusters = adjuster_columns(&rows[0]);
    assert_eq!(adjusters.len(), 8, "{:?}", rows[0]);
    for r in &rows[1..] {
        for &k in &adjusters {
            let c: i64 = r[k]
                .parse()
                .unwrap_or_else(|_| panic!("{} is not a whole number", r[k]));
            assert!((0..=24).contains(&c), "{} = {c}", rows[0][k]);
        }
    }
    let s = json(&out.join("summary.json"));
    assert_eq!(rows.len() - 1, 2000);
    assert!(s["cache_hits"].as_u64().unwrap() > 0, "{}", s["cache_hits"]);
    // setups.csv: the change in clicks against set0 (12 everywhere) is the setting less 12.
    let setups = csv(&out.join("setups.csv"));
    let adjusters = adjuster_columns(&setups[0]);
    assert_eq!(adjusters.len(), 8, "{:?}", setups[0]);
    for r in &setups[1..] {
        for (j, &k) in adjusters.iter().enumerate() {
            let name = &setups[0][k];
            let change = setups[0]
                .iter()
                .position(|h| h == &format!("{name} - set0 [clicks]"))
                .unwrap();
            let c: i64 = r[k].parse().unwrap();
            assert_eq!(r[change], (c - 12).to_string(), "{} {name} ({j})", r[0]);
        }
    }
    let sheet = common::read(&out.join("setup-sheet.html"));
    assert_eq!(
        sheet.matches("<section class=\"sheet\"").count(),
        setups.len() - 1
    );
    let _ = std::fs::remove_dir_all(&d);
}

//! `--algorithm ego` end to end: deterministic for a seed and a batch whatever the threads,
//! a run resumed from its checkpoint equals one uninterrupted, constraints are respected,
//! failed evaluations are known-bad points and never stop the run, and the surrogate's cost
//! is reported.

mod common;

use common::OSCILLATOR_PROBLEM as OSCILLATOR;
use common::{bin, cli, cli_ok, dir, err, read, says, words, OutputWithin};
use fmi_import::testing::oscillator_fmu;
use fmi_import::FmiVersion;
use std::path::Path;

fn json(p: &Path) -> serde_json::Value {
    serde_json::from_str(&read(p)).unwrap()
}

/// An EGO run on the oscillator FMU with `problem`, into `d/out`, with the arguments `extra`.
fn ego(d: &Path, problem: &str, out: &str, extra: &str) -> std::process::Output {
    let p = d.join("problem.toml");
    std::fs::write(&p, problem).unwrap();
    let fmu = oscillator_fmu(FmiVersion::V3).unwrap();
    let out = d.join(out);
    let line = "optimise --fmu {} --problem {} --algorithm ego --pop 10 --no-isolate --out {}";
    bin()
        .args(words(line, &[&fmu, &p, &out]))
        .args(extra.split_whitespace())
        .output_within()
}

#[test]
fn ego_is_deterministic_for_a_seed_and_a_batch_whatever_the_threads() {
    let d = dir("ego-det");
    let a = ego(&d, OSCILLATOR, "a", "--evals 42 --batch 4 --threads 1");
    assert!(a.status.success(), "{}", err(&a));
    let b = ego(&d, OSCILLATOR, "b", "--evals 42 --batch 4 --threads 2");
    assert!(b.status.success(), "{}", err(&b));
    assert_eq!(
        read(&d.join("a/archive.csv")),
        read(&d.join("b/archive.csv"))
    );
    let s = json(&d.join("a/summary.json"));
    assert_eq!(s["algorithm"], "ego");
    assert_eq!(s["evaluations"], 42);
    let cost = &s["surrogate"];
    assert_eq!(cost["batch"], 4);
    assert_eq!(
        cost["iterations"], 8,
        "(42 - 10) / 4 iterations after the initial design"
    );
    let (fit, acq) = (
        cost["fit_seconds"].as_f64().unwrap(),
        cost["acquisition_seconds"].as_f64().unwrap(),
    );
    assert!(fit > 0.0 && acq > 0.0, "fit {fit} s, acquisition {acq} s");
    // The models' time is part of the run's.
    let wall = s["wall_time_s"].as_f64().unwrap();
    assert!(
        fit + acq <= wall,
        "fit {fit} + acquisition {acq} > wall {wall}"
    );
    assert!(cost["hyperparameter_searches"].as_u64().unwrap() >= 1);
    // Each iteration's cost: one record per iteration, after 10 + 4 k evaluations, on that
    // many training points; per batch design, the acquisition search predicts at its 48
    // candidates in its initial population and in each of its 30 generations, and the
    // Kriging believer at the chosen design.
    let per = cost["per_iteration"].as_array().unwrap();
    assert_eq!(per.len(), 8);
    let number = |r: &serde_json::Value, key: &str| r[key].as_f64().unwrap();
    for (k, r) in per.iter().enumerate() {
        assert_eq!(r["evaluations"], 10 + 4 * k, "{r}");
        assert_eq!(r["training_points"], 10 + 4 * k, "{r}");
        assert_eq!(r["predictions"], 4 * (48 * 31 + 1), "{r}");
    }
    assert_eq!(cost["predictions"], 8 * 4 * (48 * 31 + 1));
    let searched = per.iter().filter(|r| r["hyperparameter_search"] == true);
    assert_eq!(
        searched.count() as u64,
        cost["hyperparameter_searches"].as_u64().unwrap()
    );
    assert_eq!(per[0]["hyperparameter_search"], true);
    let fit_sum: f64 = per.iter().map(|r| number(r, "fit_seconds")).sum();
    assert!((fit_sum - fit).abs() <= 1e-9 * fit, "{fit_sum} vs {fit}");
    let acq_sum: f64 = per.iter().map(|r| number(r, "acquisition_seconds")).sum();
    assert!((acq_sum - acq).abs() <= 1e-9 * acq, "{acq_sum} vs {acq}");
    // The progress line names the models' cost.
    assert!(err(&a).contains("acquisition"), "{}", err(&a));
    // Another batch is another search.
    let c = ego(&d, OSCILLATOR, "c", "--evals 42 --batch 2 --threads 2");
    assert!(c.status.success(), "{}", err(&c));
    assert_ne!(
        read(&d.join("a/archive.csv")),
        read(&d.join("c/archive.csv"))
    );
}

#[test]
fn a_resumed_ego_run_equals_an_uninterrupted_one() {
    let d = dir("ego-resume");
    let whole = ego(&d, OSCILLATOR, "whole", "--evals 50 --batch 4");
    assert!(whole.status.success(), "{}", err(&whole));
    let first = ego(&d, OSCILLATOR, "parts", "--evals 30 --batch 4");
    assert!(first.status.success(), "{}", err(&first));
    let wrong = ego(&d, OSCILLATOR, "parts", "--evals 50 --batch 3 --resume");
    says(&wrong, 2, &["--batch: checkpoint 4, now 3"]);
    let rest = ego(&d, OSCILLATOR, "parts", "--evals 50 --resume");
    says(&rest, 0, &["resuming after 30 evaluations"]);
    assert_eq!(
        read(&d.join("whole/pareto.csv")),
        read(&d.join("parts/pareto.csv"))
    );
    assert_eq!(
        read(&d.join("whole/archive.csv")),
        read(&d.join("parts/archive.csv"))
    );
}

#[test]
fn ego_respects_constraints() {
    let d = dir("ego-constraint");
    // No overshoot beyond 10 %: c / (2 sqrt k) must stay above about 0.59.
    let problem = format!("{OSCILLATOR}\n[[constraint]]\noutput = \"peak\"\nupper = 1.1\n");
    let o = ego(&d, &problem, "out", "--evals 50 --batch 4");
    assert!(o.status.success(), "{}", err(&o));
    let text = read(&d.join("out/pareto.csv"));
    let mut lines = text.lines();
    let head: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |n: &str| head.iter().position(|h| *h == n).unwrap();
    let (ipk, ik, ic) = (col("peak"), col("k"), col("c"));
    let rows: Vec<Vec<f64>> = lines
        .map(|l| {
            l.split(',')
                .map(|x| x.parse().unwrap_or(f64::NAN))
                .collect()
        })
        .collect();
    assert!(!rows.is_empty());
    for r in &rows {
        assert!(
            r[ipk] <= 1.1 + 1e-12,
            "infeasible point on the front: {r:?}"
        );
        let z = r[ic] / (2.0 * r[ik].sqrt());
        assert!(
            z > 0.55,
            "damping ratio {z} cannot keep the overshoot under 10 %"
        );
    }
    // Most of the designs EGO chose after the initial design are feasible.
    let archive = read(&d.join("out/archive.csv"));
    let feasible = archive
        .lines()
        .skip(11)
        .filter(|l| l.split(',').nth(1) == Some("true"))
        .count();
    assert!(
        feasible * 2 >= 40,
        "{feasible} of 40 chosen designs feasible"
    );
}

#[test]
fn failed_evaluations_are_known_bad_points() {
    let d = dir("ego-fail");
    // The tiny FMU fails (fmi2DoStep returns fmi2Error) for x > 0.7.
    let (fmu, p) = common::tiny(1, &d);
    let out = d.join("out");
    cli_ok(
        "optimise --fmu {} --problem {} --algorithm ego --evals 40 --pop 10 --batch 3 --out {}",
        &[&fmu, &p, &out],
    );
    let s = json(&out.join("summary.json"));
    let failures = s["failures"].as_u64().unwrap();
    assert!(
        failures >= 1,
        "the initial design should meet the failing region"
    );
    // Failures are avoided once known: fewer among the chosen designs than the 30 % of the
    // space they cover.
    let archive = read(&out.join("archive.csv"));
    let chosen_failed = archive
        .lines()
        .skip(11)
        .filter(|l| l.contains("fmi2DoStep"))
        .count();
    assert!(
        chosen_failed * 10 < 30 * 3,
        "{chosen_failed} of 30 chosen designs failed"
    );
    for line in read(&out.join("pareto.csv")).lines().skip(1) {
        let x: f64 = line.split(',').next().unwrap().parse().unwrap();
        assert!(x <= 0.7, "failed design {x} on the front");
    }
}

/// `orca-opt benchmark --algorithm ALG` with the arguments `line`; its summary.
fn benchmark(d: &Path, alg: &str, line: &str) -> serde_json::Value {
    let out = d.join(alg);
    cli_ok(
        &format!("benchmark --algorithm {alg} --out {{}} {line}"),
        &[&out],
    );
    json(&out.join("summary.json"))
}

#[test]
fn ego_needs_fewer_evaluations_with_two_and_three_objectives() {
    // Two objectives (exact EHVI): ZDT1 with 6 variables after 120 evaluations.
    let d = dir("ego-zdt1");
    let args = "--problem zdt1 --vars 6 --evals 120 --pop 30";
    let ego = benchmark(&d, "ego", args);
    let nsga2 = benchmark(&d, "nsga2", args);
    let (e, n) = (
        ego["hypervolume"].as_f64().unwrap(),
        nsga2["hypervolume"].as_f64().unwrap(),
    );
    assert!(e > n + 0.05, "ego {e} against nsga2 {n}");
    // The exact front's hypervolume is 1.21 - 1/3 = 0.8767.
    assert!(e > 0.80 && e < 0.8767, "{e}");
    // Three objectives (Monte Carlo ParEGO): DTLZ2 with 6 variables.
    let d = dir("ego-dtlz2");
    let args = "--problem dtlz2 --objectives 3 --vars 6 --evals 120 --pop 30";
    let ego = benchmark(&d, "ego", args);
    let nsga2 = benchmark(&d, "nsga2", args);
    let (e, n) = (
        ego["hypervolume"].as_f64().unwrap(),
        nsga2["hypervolume"].as_f64().unwrap(),
    );
    assert!(e > n, "ego {e} against nsga2 {n}");
    // Below the exact front's 1.331 - pi / 6.
    assert!(e < 1.331 - std::f64::consts::PI / 6.0, "{e}");
}

#[test]
fn the_batch_is_a_setting_of_benchmark_and_optimise() {
    let d = dir("ego-batch");
    let args = "--problem zdt1 --vars 4 --evals 60 --pop 20 --batch 8";
    let s = benchmark(&d, "ego", args);
    assert_eq!(s["evaluations"], 60);
    assert_eq!(s["batch"], 8);
    assert_eq!(s["surrogate"]["iterations"], 5, "(60 - 20) / 8 iterations");
    // Zero designs per iteration is refused by name, exit 2.
    let o = cli(
        "benchmark --problem zdt1 --algorithm ego --batch 0 --out {}",
        &[&d.join("z")],
    );
    assert_eq!(o.status.code(), Some(2));
    assert!(
        err(&o).contains("--batch must be at least 1"),
        "{}",
        err(&o)
    );
    let o = ego(&d, OSCILLATOR, "zero", "--evals 20 --batch 0");
    assert_eq!(o.status.code(), Some(2));
    assert!(
        err(&o).contains("--batch must be at least 1"),
        "{}",
        err(&o)
    );
}

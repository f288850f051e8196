//! More than two objectives end to end: the three-criteria example (objectives taken from
//! their own scenarios) with NSGA-II and NSGA-III, its files and report, NSGA-III's
//! determinism across threads and its resume after SIGKILL, and the scenario filter
//! against each scenario simulated alone.

mod common;
use common::{dir as tmp, words, OutputWithin};
use orca_optimiser::fmu::Fmu;
use orca_optimiser::problem::fmu_problem::FmuProblem;
use orca_optimiser::problem::spec::ProblemSpec;
use orca_optimiser::problem::Problem;
use std::path::{Path, PathBuf};
use std::process::Output;
use std::sync::Arc;

fn example() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../optimiser/examples/three-criteria.toml")
}

fn optimise(out: &Path, extra: &[&str]) -> Output {
    common::bin()
        .args([
            "optimise",
            "--algorithm",
            "nsga2",
            "--problem",
            example().to_str().unwrap(),
        ])
        .args(words("--evals 240 --pop 24 --seed 4", &[]))
        .args(["--out", out.to_str().unwrap()])
        .args(extra)
        .output_within()
}

#[test]
fn three_criteria_run_with_both_algorithms_and_report_every_objective() {
    let d = tmp("three");
    for alg in ["nsga2", "nsga3", "auto"] {
        let out = d.join(alg);
        let o = optimise(&out, &["--algorithm", alg, "--threads", "2"]);
        assert!(
            o.status.success(),
            "{alg}: {}",
            String::from_utf8_lossy(&o.stderr)
        );
        let stdout = String::from_utf8_lossy(&o.stdout);
        assert!(
            stdout.contains("set3 (best w3 with the others <= 1)"),
            "{stdout}"
        );
        let pareto = std::fs::read_to_string(out.join("pareto.csv")).unwrap();
        let header: Vec<&str> = pareto.lines().next().unwrap().split(',').collect();
        assert_eq!(header.len(), 8 + 3 + 3);
        assert_eq!(&header[8..11], ["w1", "w2", "w3"]);
        assert_eq!(
            &header[11..],
            [
                "objective.peak_pitch",
                "objective.peak_az",
                "objective.max_std_Fz"
            ]
        );
        let s: serde_json::Value = common::json(&out.join("summary.json"));
        assert_eq!(s["objectives"], serde_json::json!(["w1", "w2", "w3"]));
        assert_eq!(
            s["hypervolume_reference"],
            serde_json::json!([1.1, 1.1, 1.1])
        );
        assert!(s["hypervolume"].as_f64().unwrap() > 0.0);
        let base: Vec<f64> = common::numbers(&s["baseline"]["raw"]);
        // Every Pareto row: w_k = raw_k / set0's raw_k, and no row dominates another.
        let rows: Vec<Vec<f64>> = pareto
            .lines()
            .skip(1)
            .map(|l| l.split(',').map(|c| c.parse().unwrap()).collect())
            .collect();
        for r in &rows {
            for k in 0..3 {
                assert_eq!(r[8 + k], r[11 + k] / base[k]);
            }
        }
        for a in &rows {
            for b in &rows {
                assert!(!orca_optimiser::pareto::dominates(&a[8..11], &b[8..11]));
            }
        }
        // set_k: the best w_k among the rows with both other w <= 1.
        for k in 0..3 {
            let best = rows
                .iter()
                .filter(|r| (0..3).all(|j| j == k || r[8 + j] <= 1.0))
                .map(|r| r[8 + k])
                .fold(f64::INFINITY, f64::min);
            let name = format!("set{}", k + 1);
            if best.is_finite() {
                assert_eq!(s[&name]["w"][k].as_f64().unwrap(), best, "{alg} {name}");
            } else {
                assert!(s[&name].is_null());
            }
        }
        assert!(s["knee"]["w"].as_array().unwrap().len() == 3);
        let html = std::fs::read_to_string(out.join("report.html")).unwrap();
        for needle in [
            "w2 vs w1",
            "w3 vs w1",
            "w3 vs w2",
            "objectives of the Pareto-optimal designs",
            "Named setups",
            "<th>w3</th>",
        ] {
            assert!(html.contains(needle), "{alg}: report lacks {needle:?}");
        }
        for f in ["pareto.png", "parallel.svg", "parallel.png"] {
            assert!(out.join(f).exists(), "{f}");
        }
    }
}

#[test]
fn nsga3_does_not_depend_on_threads_and_resumes_after_sigkill() {
    let d = tmp("nsga3");
    let run = |name: &str, threads: &str| {
        let out = d.join(name);
        let o = optimise(&out, &["--algorithm", "nsga3", "--threads", threads]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        std::fs::read(out.join("pareto.csv")).unwrap()
    };
    let one = run("t1", "1");
    assert_eq!(one, run("t2", "2"), "threads 1 vs 2");
    // Killed (SIGKILL) in generation 5 of 10, after generation 4's checkpoint, then resumed.
    let out = d.join("killed");
    std::fs::create_dir_all(&out).unwrap();
    let o = common::bin()
        .args([
            "optimise",
            "--algorithm",
            "nsga2",
            "--problem",
            example().to_str().unwrap(),
        ])
        .args(words("--evals 240 --pop 24 --seed 4 --threads 1", &[]))
        .args(["--algorithm", "nsga3", "--out", out.to_str().unwrap()])
        .env("ORCA_OPT_TEST_KILL_IN_GENERATION", "5")
        .output_within();
    assert_eq!(
        std::os::unix::process::ExitStatusExt::signal(&o.status),
        Some(9),
        "killed, not finished"
    );
    let checkpoint = out.join("checkpoint.bin");
    let saved = orca_optimiser::run::read_checkpoint(&checkpoint).unwrap();
    assert_eq!(saved.algorithm.name(), "nsga3");
    assert_eq!((saved.generation, saved.evaluations), (4, 96));
    let o = optimise(
        &out,
        &["--algorithm", "nsga3", "--threads", "1", "--resume"],
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(String::from_utf8_lossy(&o.stderr)
        .contains(&format!("resuming after {} evaluations", saved.evaluations)));
    assert_eq!(std::fs::read(out.join("pareto.csv")).unwrap(), one);
    // A checkpoint of one algorithm does not resume as another.
    let o = optimise(&out, &["--algorithm", "nsga2", "--resume"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("--algorithm was nsga3, now nsga2"));
}

#[test]
fn each_objective_comes_from_its_own_scenarios() {
    let tmp = orca_optimiser::orca::embedded::temporary_fmu().unwrap();
    let fmu = Arc::new(Fmu::open(tmp.path()).unwrap());
    let spec: ProblemSpec = toml::from_str(&std::fs::read_to_string(example()).unwrap()).unwrap();
    let raw = |spec: ProblemSpec, x: &[f64]| {
        let p = FmuProblem::new(fmu.clone(), spec).unwrap();
        let mut w = p.make_worker().unwrap();
        p.raw_all(&mut w, x).unwrap()
    };
    let only = |name: &str| {
        let mut s = spec.clone();
        s.scenario.retain(|sc| sc.name == name);
        for o in &mut s.objective {
            o.scenarios = None;
        }
        s
    };
    let x = [0.7, 1.2, 0.9, 1.3, 1.1, 0.6, 1.4, 0.8];
    let all = raw(spec.clone(), &x);
    let hopa = raw(only("hopa"), &x);
    let wavy = raw(only("wavy"), &x);
    assert_eq!(all[0], hopa[0], "w1 from hopa alone");
    assert_eq!(all[1], hopa[1], "w2 from hopa alone");
    assert_eq!(all[2], wavy[2], "w3 from the wavy road alone");
    // Without the filter, "worst" would mix the roads: the wavy road's peak pitch differs.
    assert_ne!(hopa[0], wavy[0]);
    // Unknown scenario names are refused with the names on offer.
    let mut bad = spec.clone();
    bad.objective[2].scenarios = Some(vec!["wavey".into()]);
    let e = orca_optimiser::problem::spec::validate(&bad).unwrap_err();
    assert!(
        e.contains("unknown scenario \"wavey\" (the problem has: hopa, wavy)"),
        "{e}"
    );
}

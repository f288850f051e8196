//! What a problem file means, checked on the example problem (`examples/two-bumps.toml`)
//! with the bundled FMU: objectives are raw values divided by the baseline design's, the
//! constraint is met by every Pareto-optimal design, and "worst" and "mean" aggregate the
//! scenarios as their names say, against each scenario simulated on its own.

mod common;
use common::{dir as tmp, words, OutputWithin};
use orca_optimiser::fmu::Fmu;
use orca_optimiser::problem::fmu_problem::FmuProblem;
use orca_optimiser::problem::spec::{Aggregate, ProblemSpec};
use orca_optimiser::problem::Problem;
use orca_optimiser::run::{Driver, RunSettings};
use std::path::Path;
use std::sync::Arc;

fn example() -> ProblemSpec {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../optimiser/examples/two-bumps.toml");
    toml::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

/// Raw values (objectives, then constraints) of design `x` under `spec`.
fn raw(fmu: &Arc<Fmu>, spec: ProblemSpec, x: f64) -> Vec<f64> {
    let p = FmuProblem::new(fmu.clone(), spec).unwrap();
    let mut w = p.make_worker().unwrap();
    p.raw_all(&mut w, &[x]).unwrap()
}

#[test]
fn worst_and_mean_aggregate_the_scenarios_simulated_alone() {
    let (_tmp, fmu) = common::bundled_fmu();
    let spec = example();
    assert_eq!(spec.scenario.len(), 2);
    for x in [0.6, 1.0, 1.4] {
        let alone: Vec<Vec<f64>> = (0..2)
            .map(|k| {
                let mut s = spec.clone();
                s.scenario = vec![spec.scenario[k].clone()];
                raw(&fmu, s, x)
            })
            .collect();
        // The two bumps differ, or the test could not tell worst from mean.
        assert!((alone[0][0] - alone[1][0]).abs() > 1e-3 * alone[0][0].abs());
        let worst = raw(&fmu, spec.clone(), x);
        let mut mean_spec = spec.clone();
        mean_spec
            .objective
            .iter_mut()
            .for_each(|o| o.aggregate = Aggregate::Mean);
        mean_spec
            .constraint
            .iter_mut()
            .for_each(|c| c.aggregate = Aggregate::Mean);
        let mean = raw(&fmu, mean_spec, x);
        // Objectives (0, 1): the larger is worse. The constraint (2: rear stroke minimum,
        // bounded below): the smaller, deeper stroke is worse.
        assert_eq!(worst.len(), 3);
        for k in 0..2 {
            assert_eq!(worst[k], alone[0][k].max(alone[1][k]), "x {x}, value {k}");
        }
        assert_eq!(
            worst[2],
            alone[0][2].min(alone[1][2]),
            "x {x}: worst stroke"
        );
        assert!(
            (alone[0][2] - alone[1][2]).abs() > 1e-4,
            "the bumps' strokes differ"
        );
        for k in 0..worst.len() {
            let m = 0.5 * (alone[0][k] + alone[1][k]);
            assert!((mean[k] - m).abs() <= 1e-15 * m.abs(), "x {x}, value {k}");
        }
    }
}

fn rows(path: &Path) -> (Vec<String>, Vec<Vec<String>>) {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let header = lines.next().unwrap().split(',').map(String::from).collect();
    let rows = lines
        .map(|l| l.split(',').map(String::from).collect())
        .collect();
    (header, rows)
}

#[test]
fn objectives_are_raw_over_baseline_and_the_front_meets_the_constraint() {
    let (_tmp, fmu) = common::bundled_fmu();
    // The example's constraint (rear stroke >= -0.16 m) with a bound between the strokes
    // of the softest and the stiffest rear compression, so that it really cuts the space.
    let original = example();
    let stroke = |x: f64| raw(&fmu, original.clone(), x)[2];
    let mut spec = original.clone();
    let (soft, stiff) = (stroke(0.5), stroke(1.5));
    assert!(
        soft < stiff,
        "softer compression damping, deeper stroke: {soft} {stiff}"
    );
    let bound = 0.5 * (soft + stiff);
    spec.constraint[0].lower = Some(bound);
    let d = tmp("front");
    let problem = d.join("p.toml");
    std::fs::write(&problem, toml::to_string(&spec).unwrap()).unwrap();
    let out = d.join("out");
    let o = common::bin()
        .args([
            "optimise",
            "--algorithm",
            "nsga2",
            "--problem",
            problem.to_str().unwrap(),
        ])
        .args(words("--evals 48 --pop 12 --threads 2 --seed 2", &[]))
        .args(["--out", out.to_str().unwrap()])
        .output_within();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let summary: serde_json::Value = common::json(&out.join("summary.json"));
    let base: Vec<f64> = common::numbers(&summary["baseline"]["raw"]);
    // The baseline's raw values are the baseline design simulated here: the objectives'
    // and the constraint's quantity.
    let here = raw(&fmu, spec.clone(), 1.0);
    assert_eq!(base, here);
    let (header, archive) = rows(&out.join("archive.csv"));
    assert_eq!(
        header,
        [
            "id",
            "feasible",
            "damper.rear.d2",
            "w1",
            "w2",
            "objective.peak_pitch",
            "seat.az",
            "constraint suspension.rear.stroke",
            "margin suspension.rear.stroke",
            "violation",
            "failure"
        ]
    );
    let infeasible = archive.iter().filter(|r| r[1] == "false").count();
    assert!(
        infeasible > 0 && infeasible < archive.len(),
        "{infeasible} of {} infeasible: the constraint must cut",
        archive.len()
    );
    for r in &archive {
        let v: Vec<f64> = r[2..10].iter().map(|c| c.parse().unwrap()).collect();
        assert_eq!(v[1], v[3] / base[0], "w1 = raw / baseline raw");
        assert_eq!(v[2], v[4] / base[1], "w2 = raw / baseline raw");
        // Feasibility as the constraint says: stroke >= bound, violation = bound - stroke;
        // the stroke itself and its margin above the bound are reported beside them.
        let s = stroke(v[0]);
        assert_eq!(r[1] == "true", s >= bound, "design {}", v[0]);
        assert_eq!(v[7], (bound - s).max(0.0));
        assert_eq!(v[5], s);
        assert_eq!(v[6], s - bound);
    }
    let (_, front) = rows(&out.join("pareto.csv"));
    assert!(!front.is_empty());
    for r in &front {
        let x: f64 = r[0].parse().unwrap();
        assert!(
            stroke(x) >= bound,
            "Pareto design {x} violates the constraint"
        );
    }
}

/// A problem whose objectives are relative to set0 is not run before set0 is simulated:
/// the run driver refuses it and says why (it would otherwise report raw values as
/// ratios); normalised, it runs, and set0 (seeded) scores 1 on every objective.
#[test]
fn a_problem_relative_to_set0_is_not_run_before_set0_is_simulated() {
    let (_tmp, fmu) = common::bundled_fmu();
    let spec = example();
    assert!(spec.objective.iter().any(|o| o.normalise));
    let mut p = FmuProblem::new(fmu, spec).unwrap();
    let settings = RunSettings {
        algorithm: "nsga2".into(),
        evaluations: 8,
        population: 4,
        seed: 1,
        reference: vec![1.1, 1.1],
        operators: Default::default(),
        partitions: None,
    };
    let refused = Driver::new(&p, settings.clone(), None, 1)
        .err()
        .expect("refused");
    assert!(format!("{refused:#}").contains("set0"), "{refused:#}");
    p.normalise_by_baseline().unwrap();
    let done = Driver::new(&p, settings, None, 1)
        .unwrap()
        .run(&mut |_| {})
        .unwrap();
    assert_eq!(done.state.evaluations, 8);
    let set0 = &done.state.history[0];
    assert_eq!(set0.x, p.baseline_design());
    assert!(
        set0.f.iter().all(|w| (w - 1.0).abs() < 1e-12),
        "{:?}",
        set0.f
    );
}

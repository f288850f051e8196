//! What a finished optimisation leaves in its folder: the run record first (every design
//! below is reproduced from it), pareto.csv, archive.csv, units.csv and summary.json, the
//! plots of the front, the interactive report with its setup pages, and the SSP archive.

use crate::pages;
use crate::pareto::Individual;
use crate::plot::{self, Chart, Series};
use crate::problem::fmu_problem::FmuProblem;
use crate::problem::spec;
use crate::problem::Problem;
use crate::record::RunRecord;
use crate::report::{self, num};
use crate::run::RunState;
use anyhow::Result;
use serde_json::json;
use std::path::{Path, PathBuf};

/// A finished optimisation, as [`write_results`] writes it.
#[derive(Clone, Copy)]
pub struct Optimisation<'a> {
    pub problem: &'a FmuProblem,
    pub state: &'a RunState,
    /// The baseline's (set0's) raw outputs, which the objectives are normalised by.
    pub baseline_raw: &'a [f64],
    /// Wall time [s] and threads, for summary.json.
    pub wall: f64,
    pub threads: usize,
    pub title: &'a str,
    /// Whether the problem ran in this process (else in isolated workers): the report's
    /// setup pages simulate the setups again only then.
    pub in_process: bool,
    pub record: &'a RunRecord,
}

/// What an optimisation produced: the front, the named setups and the counts (the study's
/// tables are built from it).
pub struct OptimiseOutcome {
    pub front: Vec<Individual>,
    pub baseline_raw: Vec<f64>,
    pub set1: Option<Individual>,
    pub set2: Option<Individual>,
    /// set_k for every objective k (set1, set2 above are the first two).
    pub sets: Vec<Option<Individual>>,
    pub knee: Option<Individual>,
    pub objective_names: Vec<String>,
    pub variable_names: Vec<String>,
    pub evaluations: u64,
    pub wall: f64,
    /// Where the results went (the given folder, or DIR-k beside an earlier result).
    pub out: PathBuf,
}

impl OptimiseOutcome {
    /// The outcome of the finished run `state` of `spec`, whose results went to `out`.
    pub fn of(
        state: &RunState,
        spec: &crate::problem::spec::ProblemSpec,
        baseline_raw: Vec<f64>,
        wall: f64,
        out: &Path,
    ) -> OptimiseOutcome {
        let front = state.archive.sorted();
        let sets = report::pick_sets(&front);
        let knee = report::knee(&front);
        OptimiseOutcome {
            baseline_raw,
            set1: sets.first().cloned().flatten(),
            set2: sets.get(1).cloned().flatten(),
            sets,
            knee,
            objective_names: spec.objective.iter().map(|o| o.name.clone()).collect(),
            front,
            variable_names: spec.design.iter().map(|d| d.name.clone()).collect(),
            evaluations: state.evaluations,
            wall,
            out: out.to_path_buf(),
        }
    }
}

/// Writes every result of `run` into `out` (an existing folder); `with_ssp` adds the SSP
/// archive of the named setups.
///
/// ```
/// use orca_optimiser::problem::fmu_problem::FmuProblem;
/// use orca_optimiser::results::{write_results, Optimisation};
/// use orca_optimiser::run::{Driver, RunSettings};
/// let src = orca_optimiser::source::open_fmu(None).unwrap();
/// let spec = orca_optimiser::orca::paper::paper_problem("hopa", 1).unwrap();
/// let record = src.record(&spec);
/// let mut problem = FmuProblem::new(src.fmu.clone(), spec).unwrap();
/// let baseline = problem.normalise_by_baseline().unwrap();
/// let settings = RunSettings {
///     algorithm: "nsga2".into(),
///     evaluations: 40,
///     population: 8,
///     seed: 1,
///     reference: vec![1.1, 1.1],
///     operators: Default::default(),
///     partitions: None,
/// };
/// let done = Driver::new(&problem, settings, None, 2).unwrap().run(&mut |_| {}).unwrap();
/// let out = tempfile::tempdir().unwrap();
/// let run = Optimisation {
///     problem: &problem,
///     state: &done.state,
///     baseline_raw: &baseline,
///     wall: 1.0,
///     threads: 2,
///     title: "hopa",
///     in_process: true,
///     record: &record,
/// };
/// write_results(out.path(), &run, false).unwrap();
/// for f in ["run.json", "pareto.csv", "archive.csv", "summary.json", "report.html"] {
///     assert!(out.path().join(f).is_file(), "{f}");
/// }
/// ```
pub fn write_results(out: &Path, run: &Optimisation, with_ssp: bool) -> Result<()> {
    let Optimisation {
        problem,
        state,
        baseline_raw,
        wall,
        threads,
        title,
        in_process,
        record,
    } = *run;
    // What was run, first: every design file below is reproduced from it.
    crate::files::write_atomic(&out.join(crate::record::FILE), record.to_json().as_bytes())?;
    let front = &state.archive.sorted()[..];
    let sets = report::pick_sets(front);
    let knee = report::knee(front);
    let names = problem.objective_names();
    let mut header = problem.variable_names();
    header.extend(problem.objective_names());
    header.extend(problem.raw_names());
    // Each constraint's margin after its quantity's value: how far inside its bounds.
    header.extend(problem.margin_names());
    let with_margins = |d: &Individual, mut r: Vec<String>| {
        r.extend(problem.constraint_margins(&d.raw).iter().map(|v| num(*v)));
        r
    };
    let pareto_rows: Vec<Vec<String>> = front
        .iter()
        .zip(report::design_rows(front))
        .map(|(d, r)| with_margins(d, r))
        .collect();
    report::write_csv(&out.join("pareto.csv"), &header, &pareto_rows)?;
    let mut arch_header = vec!["id".to_string(), "feasible".to_string()];
    arch_header.extend(header.iter().cloned());
    arch_header.push("violation".into());
    arch_header.push("failure".into());
    let arch_rows: Vec<Vec<String>> = state
        .history
        .iter()
        .map(|d| {
            let mut r = vec![d.id.to_string(), d.feasible().to_string()];
            r.extend(d.x.iter().chain(&d.f).chain(&d.raw).map(|v| num(*v)));
            let mut r = with_margins(d, r);
            r.push(num(d.violation));
            r.push(d.failure.clone().unwrap_or_default());
            r
        })
        .collect();
    report::write_csv(&out.join("archive.csv"), &arch_header, &arch_rows)?;
    report::write_units(out, &problem.fmu.description, &arch_header)?;
    let describe = |s: &Option<Individual>| {
        s.as_ref().map(|d| {
            json!({
                "design": problem.variable_names().iter().zip(&d.x).map(|(n, v)| (n.clone(), json!(v))).collect::<serde_json::Map<_, _>>(),
                "w": d.f, "raw": d.raw, "id": d.id,
            })
        })
    };
    let mut summary = json!({
        "title": title,
        "algorithm": state.settings.algorithm,
        "evaluations": state.evaluations,
        "failures": state.failures,
        "cache_hits": state.cache_hits(),
        "generations": state.generation,
        "population": state.settings.population,
        "seed": state.settings.seed,
        "threads": threads,
        "objectives": names,
        "hypervolume": state.current_hypervolume(),
        "hypervolume_reference": state.settings.reference,
        "wall_time_s": wall,
        "evaluations_per_s": state.evaluations as f64 / wall.max(1e-9),
        "pareto_size": front.len(),
        "baseline": { "design": problem.baseline_design(), "raw": baseline_raw, "raw_names": problem.raw_names() },
        "set0": {
            "design": problem.variable_names().iter().zip(problem.baseline_design()).map(|(n, v)| (n.clone(), json!(v))).collect::<serde_json::Map<_, _>>(),
            "w": problem.spec.objective.iter().map(|o| if o.normalise { 1.0 } else { f64::NAN }).zip(baseline_raw).map(|(w, r)| if w.is_nan() { *r } else { w }).collect::<Vec<f64>>(),
            "raw": baseline_raw,
        },
        "knee": describe(&knee),
    });
    state.algorithm.diagnostics().write_sections(&mut summary);
    // A robust run: its samples, and what the designs cost in simulations.
    if let Some(r) = &problem.spec.robust {
        let dims = spec::uncertain_dimensions(&problem.spec).unwrap_or_default();
        summary["simulations"] = json!(
            (state.evaluations - state.cache_hits()) * problem.simulations_per_design() as u64
        );
        summary["robust"] = json!({
            "samples": problem.sample_count(),
            "plan": r.plan,
            "seed": r.seed,
            "normalise": r.normalise,
            "simulations_per_design": problem.simulations_per_design(),
            "uncertain": dims.iter().map(|d| json!({ "name": d.name, "relative": d.relative, "distribution": d.distribution })).collect::<Vec<_>>(),
            "sample_set": r.sample_set,
        });
    }
    // set_k: the best w_k with every other w <= 1 (set1, set2 as in the paper for N = 2).
    for (k, s) in sets.iter().enumerate() {
        summary[format!("set{}", k + 1)] = describe(s).unwrap_or(serde_json::Value::Null);
    }
    crate::files::write_atomic(
        &out.join("summary.json"),
        serde_json::to_string_pretty(&summary)?.as_bytes(),
    )?;
    let named: Vec<(String, &Individual)> = sets
        .iter()
        .enumerate()
        .filter_map(|(k, s)| s.as_ref().map(|d| (format!("set{}", k + 1), d)))
        .chain(knee.iter().map(|d| ("knee".to_string(), d)))
        .collect();
    let labels = pages::objective_labels(problem);
    let set0_w = vec![1.0; names.len()];
    if names.len() == 2 {
        let mut series = vec![
            Series {
                label: "Pareto front".into(),
                points: front.iter().map(|d| (d.f[0], d.f[1])).collect(),
            },
            Series {
                label: "set0".into(),
                points: vec![(1.0, 1.0)],
            },
        ];
        for (name, d) in &named {
            series.push(Series {
                label: name.clone(),
                points: vec![(d.f[0], d.f[1])],
            });
        }
        let axes = (title, labels[0].as_str(), labels[1].as_str());
        plot::chart(&out.join("pareto"), Chart::Scatter, axes, &series)?;
    } else {
        let mut series = vec![
            (
                "Pareto front".to_string(),
                front.iter().map(|d| d.f.clone()).collect::<Vec<_>>(),
            ),
            ("set0".to_string(), vec![set0_w.clone()]),
        ];
        series.extend(named.iter().map(|(n, d)| (n.clone(), vec![d.f.clone()])));
        plot::scatter_matrix(&out.join("pareto"), title, &names, &series)?;
    }
    // Parallel coordinates of the objectives over the front, with the named setups.
    let mut highlight = vec![("set0".to_string(), set0_w)];
    highlight.extend(named.iter().map(|(n, d)| (n.clone(), d.f.clone())));
    plot::parallel(
        &out.join("parallel"),
        "objectives of the Pareto-optimal designs",
        &names,
        &front.iter().map(|d| d.f.clone()).collect::<Vec<_>>(),
        &highlight,
    )?;
    let hv: Vec<(f64, f64)> = state
        .hypervolume
        .iter()
        .enumerate()
        .map(|(k, h)| ((k + 1) as f64, *h))
        .collect();
    plot::chart(
        &out.join("hypervolume"),
        Chart::Lines,
        ("hypervolume by generation", "generation", "hypervolume"),
        &[Series {
            label: "hv".into(),
            points: hv,
        }],
    )?;
    let summary_text = format!(
        "{} evaluations ({} failed) in {wall:.2} s on {threads} threads with {}; hypervolume {:.5} (reference {}); {} Pareto-optimal designs.",
        state.evaluations,
        state.failures,
        state.settings.algorithm,
        state.current_hypervolume(),
        state.settings.reference.iter().map(|r| r.to_string()).collect::<Vec<_>>().join(", "),
        front.len()
    );
    pages::write_optimise_report(
        out,
        problem,
        title,
        front,
        baseline_raw,
        &summary_text,
        in_process,
        &["pareto", "parallel", "hypervolume"],
        with_ssp,
    )?;
    Ok(())
}

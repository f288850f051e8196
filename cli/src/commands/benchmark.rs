//! `orca-opt benchmark`: the algorithms on ZDT/DTLZ test problems with known fronts.

use super::SearchArgs;
use anyhow::Result;
use clap::Args;
use orca_optimiser::error::{out_err, usage};
use orca_optimiser::files::create_dir;
use orca_optimiser::pareto::{hypervolume, igd_n};
use orca_optimiser::problem::test_problems::{Benchmark, TestProblem};
use orca_optimiser::problem::Problem;
use orca_optimiser::report::{self, num};
use orca_optimiser::run::{Driver, Finished, RunSettings, RunState};
use serde_json::json;
use std::path::PathBuf;

#[derive(Args)]
pub struct BenchmarkArgs {
    /// Test problem with a known Pareto front.
    /// (mixed: ZDT1's front over one continuous and whole-number variables, optimum inside
    /// their range at 3.)
    #[arg(long, value_parser = ["zdt1", "zdt2", "zdt3", "dtlz2", "mixed"])]
    problem: String,
    /// Number of variables (default 30 for ZDT, 12 for DTLZ2, 10 for mixed).
    #[arg(long)]
    vars: Option<usize>,
    /// Number of objectives (DTLZ2 only; ZDT problems have two).
    #[arg(long, default_value_t = 2)]
    objectives: usize,
    #[command(flatten)]
    pub search: SearchArgs,
    /// Worker threads (the result does not depend on them).
    #[arg(long, default_value_t = 1)]
    threads: usize,
    /// Designs per iteration of `--algorithm ego` (default 4, whatever the threads).
    #[arg(long)]
    batch: Option<usize>,
    /// Output folder (front.csv, designs.csv, summary.json).
    #[arg(long)]
    out: PathBuf,
}

pub fn benchmark(a: BenchmarkArgs) -> Result<()> {
    let kind = TestProblem::parse(&a.problem)
        .ok_or_else(|| usage(format!("unknown problem {}", a.problem)))?;
    let n_var = a.vars.unwrap_or(kind.default_vars());
    if n_var < 2 {
        return Err(usage("--vars must be at least 2"));
    }
    if a.search.evals <= 0 {
        return Err(usage(format!(
            "--evals must be positive, got {}",
            a.search.evals
        )));
    }
    if a.threads == 0 {
        return Err(usage("--threads must be at least 1"));
    }
    if a.objectives < 2 || (kind != TestProblem::Dtlz2 && a.objectives != 2) {
        return Err(usage(format!(
            "--objectives {}: ZDT problems have 2, DTLZ2 takes 2 or more",
            a.objectives
        )));
    }
    if n_var < a.objectives {
        return Err(usage(format!(
            "--vars {n_var} is fewer than --objectives {}",
            a.objectives
        )));
    }
    create_dir(&a.out)?;
    let problem = Benchmark {
        kind,
        n_var,
        n_obj: a.objectives,
    };
    let settings = a.search.settings(a.objectives, "nsga2")?;
    let algorithm = settings.algorithm.clone();
    let cost_ratio = a.search.cost_ratio_for(&algorithm, &problem)?;
    if a.batch == Some(0) {
        return Err(usage("--batch must be at least 1"));
    }
    // The archive's hypervolume after each generation and when it was reached, for the
    // time to quality.
    let started = std::time::Instant::now();
    let mut trace: Vec<(u64, f64, f64)> = Vec::new();
    let Finished { state, wall } = Driver::new(&problem, settings, a.batch, a.threads)
        .map_err(|e| usage(format!("{e:#}")))?
        .with_cost_ratio(cost_ratio)
        .run(&mut |s: &RunState| {
            let hv = s.hypervolume.last().copied().unwrap_or(0.0);
            trace.push((s.evaluations, started.elapsed().as_secs_f64(), hv));
        })?;
    let front: Vec<Vec<f64>> = state.archive.sorted().iter().map(|d| d.f.clone()).collect();
    let reference = RunSettings::reference_for(a.objectives);
    let hv = hypervolume(&front, &reference);
    // The final population's own non-dominated set, as pymoo reports it (res.F).
    let population: Vec<Vec<f64>> = state
        .algorithm
        .population()
        .iter()
        .filter(|d| d.feasible())
        .map(|d| d.f.clone())
        .collect();
    let population_hv = hypervolume(&population, &reference);
    let igd_v = igd_n(&front, &problem.true_front(1000));
    let rows: Vec<Vec<String>> = front
        .iter()
        .map(|p| p.iter().map(|v| num(*v)).collect())
        .collect();
    let header: Vec<String> = (1..=a.objectives).map(|k| format!("f{k}")).collect();
    report::write_csv(&a.out.join("front.csv"), &header, &rows).map_err(out_err)?;
    // The front's designs with their objectives (whole-number variables written as such).
    let sorted = state.archive.sorted();
    let mut design_header = problem.variable_names();
    design_header.extend(header.iter().cloned());
    let design_rows: Vec<Vec<String>> = sorted
        .iter()
        .map(|d| d.x.iter().chain(&d.f).map(|v| num(*v)).collect())
        .collect();
    report::write_csv(&a.out.join("designs.csv"), &design_header, &design_rows).map_err(out_err)?;
    let mut summary = json!({
        "problem": a.problem, "variables": n_var, "objectives": a.objectives, "algorithm": algorithm, "evaluations": state.evaluations,
        "population": a.search.pop, "seed": a.search.seed, "hypervolume": hv, "hypervolume_reference": reference, "igd": igd_v,
        "population_hypervolume": population_hv,
        "front_size": front.len(), "wall_time_s": wall, "cache_hits": state.cache_hits(),
        "batch": state.algorithm.batch(),
        "trace": trace.iter().map(|(e, t, h)| json!({"evaluations": e, "seconds": t, "hypervolume": h})).collect::<Vec<_>>(),
    });
    state.algorithm.diagnostics().write_sections(&mut summary);
    orca_optimiser::files::write_atomic(
        &a.out.join("summary.json"),
        serde_json::to_string_pretty(&summary)?.as_bytes(),
    )
    .map_err(out_err)?;
    println!(
        "{} ({} vars), {}: hypervolume {hv:.6}, IGD {igd_v:.6}, {} points, {wall:.2} s",
        a.problem,
        n_var,
        algorithm,
        front.len()
    );
    Ok(())
}

//! `orca-opt optimise`: the search, in-process, in worker processes or over MPI, and the
//! files it leaves (pareto.csv, archive.csv, summary.json, plots, report, checkpoint).

use super::{
    check_scenario, default_threads, free_folder, parse_seconds, stop_on_ctrl_c, SearchArgs,
};
use anyhow::{Context, Result};
use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};
use orca_optimiser::distributed::Cluster;
use orca_optimiser::error::{out_err, usage};
use orca_optimiser::files::create_dir;
use orca_optimiser::fmu::FmuError;
use orca_optimiser::isolate::IsolatedProblem;
use orca_optimiser::orca::paper;
use orca_optimiser::pareto::Individual;
use orca_optimiser::problem::fmu_problem::FmuProblem;
use orca_optimiser::problem::spec::{self, ProblemSpec};
use orca_optimiser::problem::Problem;
use orca_optimiser::results::{write_results, Optimisation, OptimiseOutcome};
use orca_optimiser::run::{Driver, Finished, RunState};
use orca_optimiser::run::{MAX_EVALUATIONS, MAX_POPULATION};
use orca_optimiser::source::{open_fmu, read_problem_file, FmuSource};
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::{Duration, Instant};

#[derive(Args, Clone)]
pub struct OptimiseArgs {
    /// FMU to optimise (default: the bundled OrcaRallyCar).
    #[arg(long)]
    pub fmu: Option<PathBuf>,
    /// Paper scenario: hopa (the jump, 25 m/s) or wavy (waves, 15 m/s) [default: hopa]; not
    /// with --problem.
    #[arg(long)]
    pub scenario: Option<String>,
    /// Valve system: 1, 2, 3 or 4-way adjustable dampers [default: 4]; not with --problem.
    #[arg(long)]
    pub valves: Option<u8>,
    /// Worker threads (default: all cores).
    #[arg(long)]
    pub threads: Option<usize>,
    /// Designs per iteration of `--algorithm ego`, evaluated in parallel (default: 2 x the
    /// threads). The result depends on it, not on the threads.
    #[arg(long)]
    pub batch: Option<usize>,
    #[command(flatten)]
    pub search: SearchArgs,
    /// TOML problem file: design variables, scenarios, objectives, constraints.
    #[arg(long)]
    pub problem: Option<PathBuf>,
    /// Output folder.
    #[arg(long, default_value = "out")]
    pub out: PathBuf,
    /// Continue from DIR/checkpoint.bin.
    #[arg(long, conflicts_with = "force")]
    pub resume: bool,
    /// Do not write setups.ssp (the named setups as an SSP 1.0 archive with their .ssv
    /// parameter sets, also written to DIR/ssv/).
    #[arg(long)]
    pub no_ssp: bool,
    /// Overwrite an earlier result in the output folder (without it a new run goes to the
    /// next free DIR-2, DIR-3, ... and the earlier result stays).
    #[arg(long)]
    pub force: bool,
    /// Run each evaluation in a worker process (the default for FMUs other than the bundled
    /// one): a crash or a hang of the FMU then costs one evaluation.
    #[arg(long, conflicts_with = "no_isolate")]
    pub isolate: bool,
    /// Evaluate in this process even for third-party FMUs.
    #[arg(long)]
    pub no_isolate: bool,
    /// Per-evaluation timeout with isolation [s].
    #[arg(long, default_value_t = 60.0, value_parser = parse_seconds, allow_negative_numbers = true)]
    pub timeout: f64,
    /// Distribute the evaluations over an MPI job (run under mpiexec; needs the `mpi` build
    /// feature). Rank 0 runs the search and writes the output.
    #[arg(long)]
    pub mpi: bool,
    /// Communication step [s] for every scenario (default: the scenario's own; the paper's
    /// scenarios run in one step, as their objectives are computed inside the FMU).
    #[arg(long, value_parser = parse_seconds, allow_negative_numbers = true)]
    pub step: Option<f64>,
}

/// An earlier result in `dir`: a summary or a checkpoint.
fn holds_result(dir: &Path) -> bool {
    dir.join("summary.json").exists() || dir.join("checkpoint.bin").exists()
}

/// The folder a new run writes to: `--out` itself, unless it holds an earlier result and
/// neither `--resume` nor `--force` was given; then the first free `DIR-2`, `DIR-3`, ...
fn output_folder(a: &OptimiseArgs, quiet: bool) -> PathBuf {
    if a.resume {
        return a.out.clone();
    }
    free_folder(
        &a.out,
        a.force,
        holds_result,
        quiet,
        "--resume continues the earlier run, ",
    )
}

fn load_problem(
    a: &OptimiseArgs,
    md: &orca_optimiser::fmu::ModelDescription,
) -> Result<ProblemSpec> {
    let mut spec = load_problem_file(a, md)?;
    if let Some(h) = a.step {
        if !(h > 0.0) || !h.is_finite() {
            return Err(usage(format!("--step must be positive, got {h}")));
        }
        spec.scenario.iter_mut().for_each(|s| s.step = Some(h));
    }
    // A robust problem's samples come from the run's seed (unless its [robust] gives one),
    // alike on every MPI rank, and go with the problem into the records.
    spec::draw_sample_set(&mut spec, a.search.seed).map_err(usage)?;
    Ok(spec)
}

fn load_problem_file(
    a: &OptimiseArgs,
    md: &orca_optimiser::fmu::ModelDescription,
) -> Result<ProblemSpec> {
    match &a.problem {
        Some(_) if a.scenario.is_some() || a.valves.is_some() => Err(usage(
            "--problem conflicts with --scenario and --valves: the problem file defines the scenarios and the design variables",
        )),
        Some(path) => read_problem_file(path, md),
        None => {
            let scenario = a.scenario.as_deref().unwrap_or("hopa");
            let valves = a.valves.unwrap_or(4);
            check_scenario(scenario)?;
            paper::paper_problem(scenario, valves)
                .ok_or_else(|| usage(format!("--valves must be 1, 2, 3 or 4, got {valves}")))
        }
    }
}

fn progress_reporter(total: u64, label: &str) -> (Option<ProgressBar>, Instant) {
    let start = Instant::now();
    if std::io::stderr().is_terminal() {
        let pb = ProgressBar::new(total);
        pb.set_style(
            ProgressStyle::with_template("{prefix} [{bar:30}] {pos}/{len} evals  {per_sec}  {msg}")
                .unwrap_or_else(|_| ProgressStyle::default_bar()),
        );
        pb.set_prefix(label.to_string());
        (Some(pb), start)
    } else {
        (None, start)
    }
}

pub fn optimise_with(
    a: &OptimiseArgs,
    src: &FmuSource,
    quiet: bool,
    cluster: Option<&Cluster>,
) -> Result<OptimiseOutcome> {
    let mut a = a.clone();
    a.out = output_folder(&a, quiet);
    let a = &a;
    if a.search.evals <= 0 {
        return Err(usage(format!(
            "--evals must be positive, got {}",
            a.search.evals
        )));
    }
    if a.search.pop < 4 {
        return Err(usage(format!(
            "--pop must be at least 4, got {}",
            a.search.pop
        )));
    }
    if a.search.pop > MAX_POPULATION as i64 || a.batch.is_some_and(|b| b > MAX_POPULATION) {
        return Err(usage(format!(
            "--pop and --batch take at most {MAX_POPULATION}, got {}",
            a.search.pop.max(a.batch.unwrap_or(0) as i64)
        )));
    }
    if a.search.evals > MAX_EVALUATIONS as i64 {
        return Err(usage(format!(
            "--evals takes at most {MAX_EVALUATIONS} (the archive keeps every evaluation in memory), got {}",
            a.search.evals
        )));
    }
    if a.batch == Some(0) {
        return Err(usage("--batch must be at least 1"));
    }
    if a.threads == Some(0) {
        return Err(usage("--threads must be at least 1"));
    }
    if !(a.timeout > 0.0) || !a.timeout.is_finite() {
        return Err(usage(format!(
            "--timeout must be positive, got {}",
            a.timeout
        )));
    }
    let spec = load_problem(a, &src.fmu.description)?;
    let title = spec.title.clone().unwrap_or_else(|| "optimisation".into());
    let record = src.record(&spec);
    let problem = FmuProblem::new(src.fmu.clone(), spec.clone()).map_err(|e| {
        if e.downcast_ref::<FmuError>().is_some() {
            e
        } else {
            usage(format!("{e:#}"))
        }
    })?;
    if !quiet {
        for w in orca_optimiser::orca::setup::table_warnings(&problem) {
            eprintln!("warning: {w}");
        }
    }
    create_dir(&a.out)?;
    // Third-party FMUs run in worker processes by default: a crash or a hang then costs one
    // evaluation. The bundled FMU is trusted and runs in-process unless --isolate is given.
    let isolate = if a.no_isolate {
        false
    } else {
        a.isolate || !src.bundled
    };
    let (state, baseline_raw, wall) = if isolate {
        let exe = std::env::current_exe().context("locating orca-opt for its worker processes")?;
        let mut iso = IsolatedProblem::new(
            problem,
            exe,
            src.path.clone(),
            Duration::from_secs_f64(a.timeout),
        )?;
        let baseline = iso.normalise_by_baseline()?;
        let (state, wall, threads) = drive(a, &iso, &title, quiet, cluster)?;
        let run = Optimisation {
            problem: &iso.inner,
            state: &state,
            baseline_raw: &baseline,
            wall,
            threads,
            title: &title,
            in_process: false,
            record: &record,
        };
        write_results(&a.out, &run, !a.no_ssp).map_err(out_err)?;
        (state, baseline, wall)
    } else {
        let mut problem = problem;
        let baseline = problem.normalise_by_baseline()?;
        let (state, wall, threads) = drive(a, &problem, &title, quiet, cluster)?;
        let run = Optimisation {
            problem: &problem,
            state: &state,
            baseline_raw: &baseline,
            wall,
            threads,
            title: &title,
            in_process: true,
            record: &record,
        };
        write_results(&a.out, &run, !a.no_ssp).map_err(out_err)?;
        (state, baseline, wall)
    };
    if !state.done() && orca_optimiser::run::stop_requested() {
        return Err(crate::InterruptedError(format!(
            "interrupted after generation {} ({} of {} evaluations); the front so far is in {}; continue with --resume",
            state.generation,
            state.evaluations,
            state.settings.evaluations,
            a.out.display()
        ))
        .into());
    }
    Ok(OptimiseOutcome::of(
        &state,
        &spec,
        baseline_raw,
        wall,
        &a.out,
    ))
}

/// Runs (or resumes) the search on `problem`; returns the final state, the wall time and the
/// thread count.
fn drive<P: Problem>(
    a: &OptimiseArgs,
    problem: &P,
    title: &str,
    quiet: bool,
    cluster: Option<&Cluster>,
) -> Result<(RunState, f64, usize)> {
    let settings = a.search.settings(problem.objective_names().len(), "auto")?;
    let cost_ratio = a.search.cost_ratio_for(&settings.algorithm, problem)?;
    let checkpoint = a.out.join("checkpoint.bin");
    let threads = a.threads.unwrap_or_else(default_threads);
    let driver = if a.resume {
        if !checkpoint.exists() {
            return Err(usage(format!(
                "--resume: no checkpoint at {}",
                checkpoint.display()
            )));
        }
        let driver = Driver::resume(problem, settings, &checkpoint, threads)
            .map_err(|e| usage(format!("{e:#}")))?;
        let state = driver.state();
        if let (Some(asked), Some(kept)) = (a.batch, state.algorithm.batch()) {
            if asked != kept {
                return Err(usage(format!(
                    "checkpoint {} was made with other settings: --batch: checkpoint {kept}, now {asked}; resume with the checkpoint's settings",
                    checkpoint.display()
                )));
            }
        }
        // The ratio a run timed or was given is part of its result: another is refused.
        let kept = state.algorithm.diagnostics().cost_ratio;
        if let (Some(asked), Some(kept)) = (a.search.given_cost_ratio(), kept) {
            let rounded = orca_optimiser::algorithm::auto::rounded_ratio(asked);
            if rounded != kept {
                return Err(usage(format!(
                    "checkpoint {} was made with other settings: --cost-ratio: checkpoint {kept}, now {asked} (kept as {rounded}); resume without --cost-ratio or with the checkpoint's",
                    checkpoint.display()
                )));
            }
        }
        if !quiet {
            eprintln!(
                "{title}: resuming after {} evaluations (generation {}); {} remaining",
                state.evaluations,
                state.generation,
                state.settings.evaluations - state.evaluations
            );
        }
        driver
    } else {
        // EGO's batch follows the threads; auto's does not, so that its result does not.
        let batch = a.batch.unwrap_or(if settings.algorithm == "auto" {
            4
        } else {
            2 * threads
        });
        Driver::new(problem, settings, Some(batch), threads)
            .map_err(|e| usage(format!("{e:#}")))?
            .checkpointed(&checkpoint)
    };
    let driver = match cluster {
        Some(c) if c.size() > 1 => driver.evaluating_on(c.evaluator(problem)),
        _ => driver,
    };
    let driver = driver.with_cost_ratio(cost_ratio);
    let state = driver.state();
    let (bar, started) = progress_reporter(state.settings.evaluations, title);
    if let Some(b) = &bar {
        b.set_position(state.evaluations);
    }
    let mut last_line = Instant::now();
    let per_design = problem.simulations_per_evaluation() as u64;
    let mut progress = |s: &RunState| {
        let rate = (s.evaluations as f64) / started.elapsed().as_secs_f64().max(1e-9);
        let hv = s.hypervolume.last().copied().unwrap_or(0.0);
        match &bar {
            Some(b) => {
                b.set_position(s.evaluations);
                let model = s.algorithm.diagnostics().progress.unzip().0;
                let model = model.unwrap_or_default();
                let sims = if per_design > 1 {
                    format!(
                        ", {} simulations",
                        (s.evaluations - s.cache_hits()) * per_design
                    )
                } else {
                    String::new()
                };
                b.set_message(format!("hv {hv:.5}, {} failed{sims}{model}", s.failures));
            }
            None if !quiet && (last_line.elapsed().as_secs_f64() > 1.0 || s.done()) => {
                let model = s.algorithm.diagnostics().progress.unzip().1;
                let model = model.unwrap_or_default();
                let sims = if per_design > 1 {
                    let n = (s.evaluations - s.cache_hits()) * per_design;
                    let per_s = n as f64 / started.elapsed().as_secs_f64().max(1e-9);
                    format!(" ({n} simulations, {per_s:.0}/s)")
                } else {
                    String::new()
                };
                eprintln!("{title}: generation {}, {}/{} evaluations{sims}, {rate:.0} eval/s, hypervolume {hv:.5}, {} failed{model}", s.generation, s.evaluations, s.settings.evaluations, s.failures);
                last_line = Instant::now();
            }
            None => {}
        }
    };
    let Finished { state, wall } = driver.run(&mut progress).map_err(out_err)?;
    if let Some(b) = bar {
        b.finish_and_clear();
    }
    Ok((state, wall, threads))
}

pub fn optimise(a: OptimiseArgs) -> Result<()> {
    let cluster = if a.mpi {
        Some(Cluster::init().map_err(|e| usage(format!("--mpi: {e:#}")))?)
    } else {
        None
    };
    if let Some(c) = &cluster {
        if c.rank() != 0 {
            // A worker rank: rank 0 reports errors; a worker that cannot serve ends the job.
            if let Err(e) = worker_rank(&a, c) {
                eprintln!("error on MPI rank {}: {e:#}", c.rank());
                c.abort(i32::from(crate::exit_code(&e)));
            }
            return Ok(());
        }
    }
    if cluster.is_none() {
        stop_on_ctrl_c();
    }
    let result = open_fmu(a.fmu.as_deref())
        .and_then(|src| optimise_with(&a, &src, false, cluster.as_ref()).map(|o| (src, o)));
    let (_src, o) = match (result, &cluster) {
        (Ok(r), Some(c)) => {
            c.stop_workers();
            r
        }
        (Ok(r), None) => r,
        (Err(e), Some(c)) if c.size() > 1 => {
            eprintln!("error: {e}");
            for cause in e.chain().skip(1) {
                eprintln!("  caused by: {cause}");
            }
            c.abort(i32::from(crate::exit_code(&e)));
        }
        (Err(e), _) => return Err(e),
    };
    println!(
        "{} evaluations in {:.2} s ({:.0}/s); {} Pareto-optimal designs",
        o.evaluations,
        o.wall,
        o.evaluations as f64 / o.wall.max(1e-9),
        o.front.len()
    );
    let names = &o.objective_names;
    let show = |d: &Individual| {
        names
            .iter()
            .zip(&d.f)
            .map(|(n, v)| format!("{n} = {v:.4}"))
            .collect::<Vec<_>>()
            .join(", ")
    };
    for (k, s) in o.sets.iter().enumerate() {
        let others = if names.len() == 2 {
            format!("{} <= 1", names[1 - k])
        } else {
            "the others <= 1".to_string()
        };
        let name = format!("set{} (best {} with {others})", k + 1, names[k]);
        match s {
            Some(d) => println!("{name}: {}", show(d)),
            None => println!("{name}: none found"),
        }
    }
    if let Some(d) = &o.knee {
        println!("knee (nearest the ideal point): {}", show(d));
    }
    println!("results in {}", o.out.display());
    Ok(())
}

// ------------------------------------------------------------------------------ worker

/// The worker process of `--isolate`: loads the FMU, rebuilds the problem and serves
/// evaluations on stdin/stdout.
pub fn worker(fmu: &Path, spec: &Path) -> Result<()> {
    let problem = (|| -> Result<FmuProblem> {
        let fmu = Arc::new(orca_optimiser::fmu::open(fmu)?);
        let text = std::fs::read(spec).with_context(|| format!("reading {}", spec.display()))?;
        let spec: ProblemSpec = serde_json::from_slice(&text).context("decoding the problem")?;
        FmuProblem::new(fmu, spec)
    })();
    match problem {
        Ok(p) => orca_optimiser::isolate::serve(&p),
        Err(e) => {
            println!("fail {}", format!("{e:#}").replace(['\n', '\r'], " "));
            Ok(())
        }
    }
}

/// An MPI worker rank: builds the same problem as rank 0 (same arguments) and evaluates the
/// designs it is sent, in worker processes when isolation applies.
fn worker_rank(a: &OptimiseArgs, c: &Cluster) -> Result<()> {
    let src = open_fmu(a.fmu.as_deref())?;
    let spec = load_problem(a, &src.fmu.description)?;
    let problem = FmuProblem::new(src.fmu.clone(), spec)?;
    let threads = a.threads.unwrap_or_else(default_threads);
    let isolate = if a.no_isolate {
        false
    } else {
        a.isolate || !src.bundled
    };
    if isolate {
        let exe = std::env::current_exe()?;
        let iso = IsolatedProblem::new(
            problem,
            exe,
            src.path.clone(),
            Duration::from_secs_f64(a.timeout),
        )?;
        c.serve(&iso, threads)
    } else {
        c.serve(&problem, threads)
    }
}

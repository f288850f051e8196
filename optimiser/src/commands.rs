//! The subcommands of orca-opt: argument types and what each command does with them.

use crate::plot::{self, Series};
use crate::{OutputError, UsageError};
use anyhow::{Context, Result};
use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};
use orca_optimiser::distributed::Cluster;
use orca_optimiser::embedded;
use orca_optimiser::fmu::{Fmu, FmuError, VarType};
use orca_optimiser::isolate::IsolatedProblem;
use orca_optimiser::pareto::{hypervolume_2d, igd, Individual};
use orca_optimiser::problem::fmu_problem::FmuProblem;
use orca_optimiser::problem::spec::{self, ProblemSpec};
use orca_optimiser::problem::test_problems::{Benchmark, TestProblem};
use orca_optimiser::problem::Problem;
use orca_optimiser::problem::RawSource;
use orca_optimiser::report::{self, num, Html};
use orca_optimiser::run::{self, Evaluate, Evaluator, RunSettings, RunState};
use serde_json::json;
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::{Duration, Instant};

fn usage(msg: impl Into<String>) -> anyhow::Error {
    UsageError(msg.into()).into()
}

fn create_dir(dir: &Path) -> Result<()> {
    std::fs::create_dir_all(dir).map_err(|e| {
        OutputError(format!(
            "cannot create output folder {}: {e}",
            dir.display()
        ))
    })?;
    let probe = dir.join(".orca-write-test");
    std::fs::write(&probe, b"x").map_err(|e| {
        OutputError(format!(
            "output folder {} is not writable: {e}",
            dir.display()
        ))
    })?;
    let _ = std::fs::remove_file(probe);
    Ok(())
}

fn out_err(e: anyhow::Error) -> anyhow::Error {
    let msg = format!("{e:#}");
    e.context(OutputError(format!("writing results failed: {msg}")))
}

/// The FMU to drive: a file given with --fmu, or the bundled one.
pub struct FmuSource {
    _temp: Option<embedded::tempfile_path::TempFmu>,
    /// Where the .fmu file is (worker processes open it themselves).
    pub path: PathBuf,
    pub fmu: Arc<Fmu>,
    pub bundled: bool,
}

pub fn open_fmu(path: Option<&Path>) -> Result<FmuSource> {
    match path {
        Some(p) => {
            if !p.exists() {
                return Err(usage(format!("FMU file {} does not exist", p.display())));
            }
            let fmu = Fmu::open(p).with_context(|| format!("cannot use FMU {}", p.display()))?;
            Ok(FmuSource {
                _temp: None,
                path: p.to_path_buf(),
                fmu: Arc::new(fmu),
                bundled: false,
            })
        }
        None => {
            let temp = embedded::temporary_fmu().context("unpacking the bundled FMU")?;
            let fmu = Fmu::open(temp.path()).context("opening the bundled FMU")?;
            Ok(FmuSource {
                path: temp.path().to_path_buf(),
                _temp: Some(temp),
                fmu: Arc::new(fmu),
                bundled: true,
            })
        }
    }
}

fn default_threads() -> usize {
    std::thread::available_parallelism()
        .map(|n| n.get())
        .unwrap_or(1)
}

fn check_scenario(name: &str) -> Result<()> {
    if spec::paper_scenario(name).is_none() {
        return Err(usage(format!(
            "unknown scenario \"{name}\" (choose one of: {})",
            spec::SCENARIOS.join(", ")
        )));
    }
    Ok(())
}

// ------------------------------------------------------------------------------ simulate

#[derive(Args)]
pub struct SimulateArgs {
    /// FMU to simulate (default: the bundled OrcaRallyCar).
    #[arg(long)]
    fmu: Option<PathBuf>,
    /// Paper scenario whose road and speed are set (bundled FMU only).
    #[arg(long, default_value = "hopa")]
    scenario: String,
    /// Set a parameter, e.g. --set damper.front.d4=1.2 (repeatable).
    #[arg(long = "set", value_name = "NAME=VALUE")]
    set: Vec<String>,
    /// Communication step [s].
    #[arg(long, default_value_t = 1e-3)]
    step: f64,
    /// Stop time [s] (default: the scenario's 1.6 s, or the FMU's DefaultExperiment).
    #[arg(long)]
    stop: Option<f64>,
    /// Output folder.
    #[arg(long)]
    out: PathBuf,
}

fn parse_assignments(fmu: &Fmu, list: &[String]) -> Result<Vec<(String, f64)>> {
    let mut out = Vec::new();
    for item in list {
        let Some((name, value)) = item.split_once('=') else {
            return Err(usage(format!("--set {item}: expected NAME=VALUE")));
        };
        let name = name.trim();
        let v = fmu.description.variable(name)?;
        if !matches!(v.causality.as_str(), "parameter" | "input") {
            return Err(usage(format!(
                "--set {name}: the variable has causality {} and cannot be set",
                v.causality
            )));
        }
        let value = value.trim();
        let x = match (v.var_type, value) {
            (VarType::Boolean, "true") => 1.0,
            (VarType::Boolean, "false") => 0.0,
            _ => value
                .parse::<f64>()
                .map_err(|_| usage(format!("--set {name}={value}: not a number")))?,
        };
        if v.var_type == VarType::String {
            return Err(usage(format!(
                "--set {name}: String variables are not supported"
            )));
        }
        out.push((name.to_string(), x));
    }
    Ok(out)
}

pub fn simulate(a: SimulateArgs) -> Result<()> {
    if !(a.step > 0.0) || !a.step.is_finite() {
        return Err(usage(format!("--step must be positive, got {}", a.step)));
    }
    let src = open_fmu(a.fmu.as_deref())?;
    let fmu = &src.fmu;
    let md = &fmu.description;
    let mut assignments = Vec::new();
    let mut stop = md.default_experiment.stop_time.unwrap_or(1.0);
    if src.bundled || md.variable("road.profile").is_ok() {
        check_scenario(&a.scenario)?;
        let sc = spec::paper_scenario(&a.scenario).expect("checked");
        stop = sc.stop;
        assignments.extend(sc.set.iter().map(|(k, v)| (k.clone(), v.as_f64())));
    }
    assignments.extend(parse_assignments(fmu, &a.set)?);
    let stop = a.stop.unwrap_or(stop);
    let start = md.default_experiment.start_time.unwrap_or(0.0);
    if !(stop > start) {
        return Err(usage(format!(
            "--stop {stop} must be after the start time {start}"
        )));
    }
    create_dir(&a.out)?;
    let mut inst = fmu.instantiate("orca-opt simulate", false)?;
    inst.setup_experiment(None, start, Some(stop))?;
    for (name, x) in &assignments {
        let v = md.variable(name)?;
        match v.var_type {
            VarType::Real => inst.set_real(&[v.value_reference], &[*x])?,
            VarType::Integer => inst.set_integer(&[v.value_reference], &[*x as i32])?,
            _ => inst.set_boolean(&[v.value_reference], &[i32::from(*x != 0.0)])?,
        }
    }
    inst.enter_initialization_mode()?;
    inst.exit_initialization_mode()?;
    let outputs: Vec<_> = md
        .outputs()
        .filter(|v| matches!(v.var_type, VarType::Real | VarType::Integer))
        .cloned()
        .collect();
    let real_vrs: Vec<u32> = outputs
        .iter()
        .filter(|v| v.var_type == VarType::Real)
        .map(|v| v.value_reference)
        .collect();
    let int_vrs: Vec<u32> = outputs
        .iter()
        .filter(|v| v.var_type == VarType::Integer)
        .map(|v| v.value_reference)
        .collect();
    let mut rows: Vec<Vec<f64>> = Vec::new();
    let mut sample = |inst: &mut orca_optimiser::fmu::FmuInstance, t: f64| -> Result<()> {
        let mut r = vec![0.0; real_vrs.len()];
        let mut i = vec![0; int_vrs.len()];
        inst.get_real(&real_vrs, &mut r)?;
        inst.get_integer(&int_vrs, &mut i)?;
        let (mut ri, mut ii) = (r.into_iter(), i.into_iter());
        let mut row = vec![t];
        for v in &outputs {
            row.push(if v.var_type == VarType::Real {
                ri.next().unwrap_or(f64::NAN)
            } else {
                f64::from(ii.next().unwrap_or(0))
            });
        }
        rows.push(row);
        Ok(())
    };
    sample(&mut inst, start)?;
    let n = ((stop - start) / a.step - 1e-9).ceil().max(1.0) as u64;
    let mut t = start;
    let mut failure = None;
    for k in 1..=n {
        let next = if k == n {
            stop
        } else {
            start + k as f64 * a.step
        };
        if let Err(e) = inst.do_step(t, next - t) {
            let at = inst.last_successful_time();
            failure = Some(
                anyhow::Error::new(e)
                    .context(format!("the simulation stopped at t = {}", at.unwrap_or(t))),
            );
            break;
        }
        t = next;
        sample(&mut inst, t)?;
    }
    let mut header = vec!["time".to_string()];
    header.extend(outputs.iter().map(|v| v.name.clone()));
    let text_rows: Vec<Vec<String>> = rows
        .iter()
        .map(|r| r.iter().map(|v| num(*v)).collect())
        .collect();
    report::write_csv(&a.out.join("timeseries.csv"), &header, &text_rows).map_err(out_err)?;
    let col = |name: &str| header.iter().position(|h| h == name);
    let mut html = Html::new(&format!("{} — {} scenario", md.model_name, a.scenario));
    for (stem, title, ylabel, names, scale) in plot::TIME_PLOTS {
        let series: Vec<Series> = names
            .iter()
            .filter_map(|n| {
                col(n).map(|c| Series {
                    label: n.to_string(),
                    points: rows.iter().map(|r| (r[0], r[c] * scale)).collect(),
                })
            })
            .collect();
        if series.is_empty() {
            continue;
        }
        let stem_path = a.out.join(stem);
        plot::lines(&stem_path, title, "time [s]", ylabel, &series).map_err(out_err)?;
        html.svg(&stem_path.with_extension("svg"));
    }
    let last = rows.last().cloned().unwrap_or_default();
    let mut obj_rows = Vec::new();
    for (k, v) in outputs.iter().enumerate() {
        if v.name.starts_with("objective.") {
            let val = last[k + 1];
            println!(
                "{:<24} {:>14} {}",
                v.name,
                num(val),
                v.unit.clone().unwrap_or_default()
            );
            obj_rows.push(vec![
                v.name.clone(),
                num(val),
                v.unit.clone().unwrap_or_default(),
            ]);
        }
    }
    html.heading("Objectives at the stop time");
    html.table(&["output".into(), "value".into(), "unit".into()], &obj_rows);
    html.write(&a.out.join("report.html")).map_err(out_err)?;
    eprintln!(
        "wrote {} rows to {}",
        rows.len(),
        a.out.join("timeseries.csv").display()
    );
    match failure {
        Some(e) => Err(e),
        None => Ok(()),
    }
}

// ------------------------------------------------------------------------------ optimise

#[derive(Args, Clone)]
pub struct OptimiseArgs {
    /// FMU to optimise (default: the bundled OrcaRallyCar).
    #[arg(long)]
    pub fmu: Option<PathBuf>,
    /// Paper scenario (ignored with --problem).
    #[arg(long, default_value = "hopa")]
    pub scenario: String,
    /// Valve system: 1, 2, 3 or 4-way adjustable dampers (ignored with --problem).
    #[arg(long, default_value_t = 4)]
    pub valves: u8,
    /// Evaluation budget.
    #[arg(long, default_value_t = 6000, allow_negative_numbers = true)]
    pub evals: i64,
    /// Population size.
    #[arg(long, default_value_t = 100, allow_negative_numbers = true)]
    pub pop: i64,
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Worker threads (default: all cores).
    #[arg(long)]
    pub threads: Option<usize>,
    #[arg(long, default_value = "nsga2", value_parser = ["nsga2", "gamultiobj"])]
    pub algorithm: String,
    /// TOML problem file: design variables, scenarios, objectives, constraints.
    #[arg(long)]
    pub problem: Option<PathBuf>,
    /// Output folder.
    #[arg(long, default_value = "out")]
    pub out: PathBuf,
    /// Continue from DIR/checkpoint.bin.
    #[arg(long)]
    pub resume: bool,
    /// Run each evaluation in a worker process (the default for FMUs other than the bundled
    /// one): a crash or a hang of the FMU then costs one evaluation.
    #[arg(long, conflicts_with = "no_isolate")]
    pub isolate: bool,
    /// Evaluate in this process even for third-party FMUs.
    #[arg(long)]
    pub no_isolate: bool,
    /// Per-evaluation timeout with isolation [s].
    #[arg(long, default_value_t = 60.0)]
    pub timeout: f64,
    /// Distribute the evaluations over an MPI job (run under mpiexec; needs the `mpi` build
    /// feature). Rank 0 runs the search and writes the output.
    #[arg(long)]
    pub mpi: bool,
    /// Communication step [s] for every scenario (default: the scenario's own; the paper's
    /// scenarios run in one step, as their objectives are computed inside the FMU).
    #[arg(long)]
    pub step: Option<f64>,
}

/// What an optimisation produced (for the study's tables).
pub struct OptimiseOutcome {
    pub front: Vec<Individual>,
    pub baseline_raw: Vec<f64>,
    pub set1: Option<Individual>,
    pub set2: Option<Individual>,
    pub variable_names: Vec<String>,
    pub evaluations: u64,
    pub wall: f64,
}

fn load_problem(a: &OptimiseArgs) -> Result<ProblemSpec> {
    let mut spec = load_problem_file(a)?;
    if let Some(h) = a.step {
        if !(h > 0.0) || !h.is_finite() {
            return Err(usage(format!("--step must be positive, got {h}")));
        }
        spec.scenario.iter_mut().for_each(|s| s.step = Some(h));
    }
    Ok(spec)
}

fn load_problem_file(a: &OptimiseArgs) -> Result<ProblemSpec> {
    match &a.problem {
        Some(path) => {
            let text = std::fs::read_to_string(path)
                .map_err(|e| usage(format!("cannot read problem file {}: {e}", path.display())))?;
            let spec: ProblemSpec = toml::from_str(&text)
                .map_err(|e| usage(format!("problem file {}: {e}", path.display())))?;
            spec::validate(&spec)
                .map_err(|e| usage(format!("problem file {}: {e}", path.display())))?;
            Ok(spec)
        }
        None => {
            check_scenario(&a.scenario)?;
            spec::paper_problem(&a.scenario, a.valves)
                .ok_or_else(|| usage(format!("--valves must be 1, 2, 3 or 4, got {}", a.valves)))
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
    if a.evals <= 0 {
        return Err(usage(format!("--evals must be positive, got {}", a.evals)));
    }
    if a.pop < 4 {
        return Err(usage(format!("--pop must be at least 4, got {}", a.pop)));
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
    let spec = load_problem(a)?;
    let title = spec.title.clone().unwrap_or_else(|| "optimisation".into());
    let problem = FmuProblem::new(src.fmu.clone(), spec.clone()).map_err(|e| {
        if e.downcast_ref::<FmuError>().is_some() {
            e
        } else {
            usage(format!("{e:#}"))
        }
    })?;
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
        let baseline = iso.calibrate()?;
        let (state, wall, threads) = drive(a, &iso, &title, quiet, cluster)?;
        write_optimisation(a, &iso.inner, &state, &baseline, wall, threads, &title)
            .map_err(out_err)?;
        (state, baseline, wall)
    } else {
        let mut problem = problem;
        let baseline = problem.calibrate()?;
        let (state, wall, threads) = drive(a, &problem, &title, quiet, cluster)?;
        write_optimisation(a, &problem, &state, &baseline, wall, threads, &title)
            .map_err(out_err)?;
        (state, baseline, wall)
    };
    let front = state.archive.sorted();
    let (set1, set2) = report::pick_sets(&front);
    Ok(OptimiseOutcome {
        front,
        baseline_raw,
        set1,
        set2,
        variable_names: spec.design.iter().map(|d| d.name.clone()).collect(),
        evaluations: state.evaluations,
        wall,
    })
}

/// Runs (or resumes) the search on `problem`; returns the final state, the wall time and the
/// thread count.
fn drive<P: Problem + RawSource>(
    a: &OptimiseArgs,
    problem: &P,
    title: &str,
    quiet: bool,
    cluster: Option<&Cluster>,
) -> Result<(RunState, f64, usize)> {
    let settings = RunSettings {
        algorithm: a.algorithm.clone(),
        evaluations: a.evals as u64,
        population: a.pop as usize,
        seed: a.seed,
        reference: [1.1, 1.1],
    };
    let checkpoint = a.out.join("checkpoint.bin");
    let mut state = if a.resume {
        if !checkpoint.exists() {
            return Err(usage(format!(
                "--resume: no checkpoint at {}",
                checkpoint.display()
            )));
        }
        run::load_checkpoint(&checkpoint, problem, &settings)
            .map_err(|e| usage(format!("{e:#}")))?
    } else {
        RunState::new(problem, settings).map_err(|e| usage(format!("{e:#}")))?
    };
    let threads = a.threads.unwrap_or_else(default_threads);
    let mut evaluator: Box<dyn Evaluate + '_> = match cluster {
        Some(c) if c.size() > 1 => c.evaluator(problem),
        _ => Box::new(Evaluator::new(problem, threads)?),
    };
    let (bar, started) = progress_reporter(state.settings.evaluations, title);
    if let Some(b) = &bar {
        b.set_position(state.evaluations);
    }
    let mut last_line = Instant::now();
    let mut progress = |s: &RunState| {
        let rate = (s.evaluations as f64) / started.elapsed().as_secs_f64().max(1e-9);
        let hv = s.hypervolume.last().copied().unwrap_or(0.0);
        match &bar {
            Some(b) => {
                b.set_position(s.evaluations);
                b.set_message(format!("hv {hv:.5}, {} failed", s.failures));
            }
            None if !quiet && (last_line.elapsed().as_secs_f64() > 1.0 || s.done()) => {
                eprintln!("{title}: generation {}, {}/{} evaluations, {rate:.0} eval/s, hypervolume {hv:.5}, {} failed", s.generation, s.evaluations, s.settings.evaluations, s.failures);
                last_line = Instant::now();
            }
            None => {}
        }
    };
    run::run(
        problem,
        &mut state,
        evaluator.as_mut(),
        Some(&checkpoint),
        &mut progress,
    )
    .map_err(out_err)?;
    if let Some(b) = bar {
        b.finish_and_clear();
    }
    let wall = state.elapsed_before + started.elapsed().as_secs_f64();
    state.elapsed_before = wall;
    run::save_checkpoint(&checkpoint, &state).map_err(out_err)?;
    Ok((state, wall, threads))
}

fn write_optimisation(
    a: &OptimiseArgs,
    problem: &FmuProblem,
    state: &RunState,
    baseline_raw: &[f64],
    wall: f64,
    threads: usize,
    title: &str,
) -> Result<()> {
    let front = &state.archive.sorted()[..];
    let (set1, set2) = report::pick_sets(front);
    let (set1, set2) = (&set1, &set2);
    let mut header = problem.variable_names();
    header.extend(problem.objective_names());
    header.extend(problem.raw_names());
    report::write_csv(
        &a.out.join("pareto.csv"),
        &header,
        &report::design_rows(front),
    )?;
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
            r.push(num(d.violation));
            r.push(d.failure.clone().unwrap_or_default());
            r
        })
        .collect();
    report::write_csv(&a.out.join("archive.csv"), &arch_header, &arch_rows)?;
    let describe = |s: &Option<Individual>| {
        s.as_ref().map(|d| {
            json!({
                "design": problem.variable_names().iter().zip(&d.x).map(|(n, v)| (n.clone(), json!(v))).collect::<serde_json::Map<_, _>>(),
                "w": d.f, "raw": d.raw, "id": d.id,
            })
        })
    };
    let summary = json!({
        "title": title,
        "algorithm": state.settings.algorithm,
        "evaluations": state.evaluations,
        "failures": state.failures,
        "generations": state.generation,
        "population": state.settings.population,
        "seed": state.settings.seed,
        "threads": threads,
        "hypervolume": state.current_hypervolume(),
        "hypervolume_reference": state.settings.reference,
        "wall_time_s": wall,
        "evaluations_per_s": state.evaluations as f64 / wall.max(1e-9),
        "pareto_size": front.len(),
        "baseline": { "design": problem.baseline_design(), "raw": baseline_raw, "raw_names": problem.raw_names() },
        "set1": describe(set1),
        "set2": describe(set2),
    });
    run::write_atomic(
        &a.out.join("summary.json"),
        serde_json::to_string_pretty(&summary)?.as_bytes(),
    )?;
    let mut html = Html::new(title);
    let pts: Vec<(f64, f64)> = front.iter().map(|d| (d.f[0], d.f[1])).collect();
    let mut series = vec![
        Series {
            label: "Pareto front".into(),
            points: pts,
        },
        Series {
            label: "set0".into(),
            points: vec![(1.0, 1.0)],
        },
    ];
    for (name, s) in [("set1", set1), ("set2", set2)] {
        if let Some(d) = s {
            series.push(Series {
                label: name.into(),
                points: vec![(d.f[0], d.f[1])],
            });
        }
    }
    let names = problem.objective_names();
    plot::scatter(&a.out.join("pareto"), title, &names[0], &names[1], &series)?;
    html.svg(&a.out.join("pareto.svg"));
    let hv: Vec<(f64, f64)> = state
        .hypervolume
        .iter()
        .enumerate()
        .map(|(k, h)| ((k + 1) as f64, *h))
        .collect();
    plot::lines(
        &a.out.join("hypervolume"),
        "hypervolume by generation",
        "generation",
        "hypervolume",
        &[Series {
            label: "hv".into(),
            points: hv,
        }],
    )?;
    html.svg(&a.out.join("hypervolume.svg"));
    html.heading("Summary");
    html.paragraph(&format!(
        "{} evaluations ({} failed) in {wall:.2} s on {threads} threads; hypervolume {:.5} (reference 1.1, 1.1); {} Pareto-optimal designs.",
        state.evaluations,
        state.failures,
        state.current_hypervolume(),
        front.len()
    ));
    html.heading("Pareto front");
    html.table(&header, &report::design_rows(front));
    html.write(&a.out.join("report.html"))?;
    Ok(())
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
    for (name, s) in [
        ("set1 (best w1 with w2 <= 1)", &o.set1),
        ("set2 (best w2 with w1 <= 1)", &o.set2),
    ] {
        match s {
            Some(d) => println!("{name}: w1 = {:.4}, w2 = {:.4}", d.f[0], d.f[1]),
            None => println!("{name}: none found"),
        }
    }
    println!("results in {}", a.out.display());
    Ok(())
}

// ------------------------------------------------------------------------------ study

#[derive(Args)]
pub struct StudyArgs {
    /// Evaluation budget of each optimisation.
    #[arg(long, default_value_t = 6000, allow_negative_numbers = true)]
    evals: i64,
    #[arg(long, default_value_t = 100, allow_negative_numbers = true)]
    pop: i64,
    #[arg(long, default_value_t = 1)]
    seed: u64,
    #[arg(long)]
    threads: Option<usize>,
    #[arg(long, default_value = "nsga2", value_parser = ["nsga2", "gamultiobj"])]
    algorithm: String,
    /// Output folder.
    #[arg(long, default_value = "out/study")]
    out: PathBuf,
}

pub fn study_paper(a: StudyArgs) -> Result<()> {
    crate::commands::study::run(a)
}

mod study {
    //! The paper's study: five optimisations, the figures 6-11 and the comparison table.
    use super::*;

    /// The paper's published numbers for the comparison table.
    const PAPER: [(&str, u8, &str); 5] = [
        ("hopa", 1, "poor improvement"),
        ("hopa", 2, "-"),
        ("hopa", 4, "set1: pitch -18 %; set2: seat acceleration -8 %"),
        ("wavy", 1, "poor improvement"),
        (
            "wavy",
            4,
            "set1: w1 0.91 at w2 0.99; set2: w2 0.95 at w1 0.98",
        ),
    ];

    pub fn run(a: StudyArgs) -> Result<()> {
        create_dir(&a.out)?;
        let src = open_fmu(None)?;
        let mut rows = Vec::new();
        let mut html = Html::new("Maniowski 2014 study replicated with orca-opt");
        let mut fronts: Vec<(String, String, Vec<Individual>)> = Vec::new();
        for (scenario, valves, paper) in PAPER {
            let out = a.out.join(format!("{scenario}-{valves}way"));
            let args = OptimiseArgs {
                fmu: None,
                scenario: scenario.into(),
                valves,
                evals: a.evals,
                pop: a.pop,
                seed: a.seed,
                threads: a.threads,
                algorithm: a.algorithm.clone(),
                problem: None,
                out: out.clone(),
                resume: false,
                step: None,
                isolate: false,
                no_isolate: false,
                timeout: 60.0,
                mpi: false,
            };
            eprintln!("study: {scenario}, {valves}-way dampers");
            let o = optimise_with(&args, &src, false, None)?;
            let fmt = |s: &Option<Individual>| {
                s.as_ref()
                    .map(|d| format!("{:.3} / {:.3}", d.f[0], d.f[1]))
                    .unwrap_or_else(|| "none".into())
            };
            let set0 = o
                .baseline_raw
                .iter()
                .map(|v| format!("{v:.4}"))
                .collect::<Vec<_>>()
                .join(" / ");
            rows.push(vec![
                scenario.to_string(),
                format!("{valves}-way"),
                set0,
                fmt(&o.set1),
                fmt(&o.set2),
                o.front.len().to_string(),
                paper.to_string(),
            ]);
            fronts.push((
                scenario.to_string(),
                format!("{valves}-way"),
                o.front.clone(),
            ));
            time_responses(&src, scenario, valves, &o, &out)?;
            damper_curves(&src, &o, &out)?;
        }
        for (scenario, fig) in [("hopa", "Fig. 7"), ("wavy", "Fig. 10")] {
            let series: Vec<Series> = fronts
                .iter()
                .filter(|(s, _, _)| s == scenario)
                .map(|(_, v, f)| Series {
                    label: v.clone(),
                    points: f.iter().map(|d| (d.f[0], d.f[1])).collect(),
                })
                .chain(std::iter::once(Series {
                    label: "set0".into(),
                    points: vec![(1.0, 1.0)],
                }))
                .collect();
            let stem = a.out.join(format!("fronts-{scenario}"));
            plot::scatter(
                &stem,
                &format!("{scenario}: Pareto fronts ({fig})"),
                "w1",
                "w2",
                &series,
            )
            .map_err(out_err)?;
            html.svg(&stem.with_extension("svg"));
        }
        let header: Vec<String> = [
            "scenario",
            "valves",
            "set0 W1 / W2 (raw)",
            "set1 w1 / w2",
            "set2 w1 / w2",
            "Pareto size",
            "paper",
        ]
        .iter()
        .map(|s| s.to_string())
        .collect();
        report::write_csv(&a.out.join("comparison.csv"), &header, &rows).map_err(out_err)?;
        html.heading("Comparison with the paper");
        html.table(&header, &rows);
        for (scenario, valves, _) in PAPER {
            for f in ["responses", "dampers"] {
                html.svg(
                    &a.out
                        .join(format!("{scenario}-{valves}way"))
                        .join(format!("{f}.svg")),
                );
            }
        }
        html.write(&a.out.join("report.html")).map_err(out_err)?;
        for r in &rows {
            println!(
                "{:<5} {:<6} set0 {:<20} set1 {:<15} set2 {:<15} | paper: {}",
                r[0], r[1], r[2], r[3], r[4], r[6]
            );
        }
        println!("study written to {}", a.out.display());
        Ok(())
    }

    fn designs(o: &OptimiseOutcome) -> Vec<(String, Vec<(String, f64)>)> {
        let mut v = vec![("set0".to_string(), vec![])];
        for (name, s) in [("set1", &o.set1), ("set2", &o.set2)] {
            if let Some(d) = s {
                v.push((
                    name.to_string(),
                    o.variable_names
                        .iter()
                        .cloned()
                        .zip(d.x.iter().copied())
                        .collect(),
                ));
            }
        }
        v
    }

    /// Fig. 6/9: pitch, seat acceleration and strokes of set0, set1 and set2.
    fn time_responses(
        src: &FmuSource,
        scenario: &str,
        _valves: u8,
        o: &OptimiseOutcome,
        out: &Path,
    ) -> Result<()> {
        let fmu = &src.fmu;
        let md = &fmu.description;
        let sc = spec::paper_scenario(scenario).expect("known");
        let names = [
            "body.pitch",
            "seat.az",
            "suspension.rear.stroke",
            "tyre.front.Fz",
        ];
        let vrs: Vec<u32> = names
            .iter()
            .map(|n| md.variable(n).map(|v| v.value_reference))
            .collect::<Result<_, _>>()?;
        let mut per_quantity: Vec<Vec<Series>> = vec![Vec::new(); names.len()];
        for (label, design) in designs(o) {
            let mut inst = fmu.instantiate("study", false)?;
            inst.setup_experiment(None, 0.0, Some(sc.stop))?;
            for (k, v) in sc
                .set
                .iter()
                .map(|(k, v)| (k.clone(), v.as_f64()))
                .chain(design)
            {
                let var = md.variable(&k)?;
                match var.var_type {
                    VarType::Integer => inst.set_integer(&[var.value_reference], &[v as i32])?,
                    _ => inst.set_real(&[var.value_reference], &[v])?,
                }
            }
            inst.enter_initialization_mode()?;
            inst.exit_initialization_mode()?;
            let mut series: Vec<Vec<(f64, f64)>> = vec![Vec::new(); names.len()];
            let h = 2e-3;
            let n = (sc.stop / h).round() as u64;
            for k in 0..=n {
                let t = k as f64 * h;
                if k > 0 {
                    inst.do_step((k - 1) as f64 * h, h)?;
                }
                let mut vals = vec![0.0; vrs.len()];
                inst.get_real(&vrs, &mut vals)?;
                for (q, v) in vals.iter().enumerate() {
                    series[q].push((t, *v));
                }
            }
            for (q, s) in series.into_iter().enumerate() {
                per_quantity[q].push(Series {
                    label: label.clone(),
                    points: s,
                });
            }
        }
        let mut all = Vec::new();
        for (q, (name, scale)) in [
            ("pitch [deg]", 180.0 / std::f64::consts::PI),
            ("seat a_z [g]", 1.0 / 9.81),
            ("rear stroke [m]", 1.0),
            ("front F_z [kN]", 1e-3),
        ]
        .iter()
        .enumerate()
        {
            let s: Vec<Series> = per_quantity[q]
                .iter()
                .map(|s| Series {
                    label: s.label.clone(),
                    points: s.points.iter().map(|(t, v)| (*t, v * scale)).collect(),
                })
                .collect();
            all.push((name.to_string(), s));
        }
        plot::panels(
            &out.join("responses"),
            &format!("{scenario}: set0, set1, set2 (Fig. 6)"),
            "time [s]",
            &all,
        )
        .map_err(out_err)
    }

    /// Fig. 8/11: backbone force-velocity curves of set0, set1 and set2 (per damper).
    fn damper_curves(src: &FmuSource, o: &OptimiseOutcome, out: &Path) -> Result<()> {
        let md = &src.fmu.description;
        let get = |name: &str| {
            md.variable(name)
                .ok()
                .and_then(|v| v.start)
                .unwrap_or(f64::NAN)
        };
        let vk_c = get("damper.v_knee_comp");
        let vk_r = get("damper.v_knee_reb");
        let mut panels = Vec::new();
        for axle in ["front", "rear"] {
            let mut series = Vec::new();
            for (label, design) in designs(o) {
                let d = |k: &str| {
                    design
                        .iter()
                        .find(|(n, _)| n == &format!("damper.{axle}.{k}"))
                        .map(|x| x.1)
                        .unwrap_or(1.0)
                };
                let c = |k: &str| get(&format!("damper.{axle}.{k}"));
                let branch = |c_ls: f64, c_hs: f64, vk: f64, v: f64| {
                    // Forward backbone F(v) of the inverse form v = F/c_hs + (1/c_ls - 1/c_hs) F / sqrt(1 + (F/F_k)^2).
                    let fk = c_ls * vk;
                    let g = |f: f64| {
                        f / c_hs + (1.0 / c_ls - 1.0 / c_hs) * f / (1.0 + (f / fk).powi(2)).sqrt()
                    };
                    let (mut lo, mut hi) = (0.0, c_ls.max(c_hs) * v.abs());
                    for _ in 0..100 {
                        let mid = 0.5 * (lo + hi);
                        if g(mid) < v.abs() {
                            lo = mid;
                        } else {
                            hi = mid;
                        }
                    }
                    0.5 * (lo + hi) * v.signum()
                };
                let pts: Vec<(f64, f64)> = (-60..=60)
                    .map(|k| {
                        let v = k as f64 * 0.05;
                        let f = if v >= 0.0 {
                            branch(c("c_ls_reb") * d("d3"), c("c_hs_reb") * d("d4"), vk_r, v)
                        } else {
                            branch(c("c_ls_comp") * d("d1"), c("c_hs_comp") * d("d2"), vk_c, v)
                        };
                        (v, f / 4.0 / 1000.0)
                    })
                    .collect();
                series.push(Series { label, points: pts });
            }
            panels.push((format!("{axle} damper force [kN]"), series));
        }
        plot::panels(
            &out.join("dampers"),
            "damper characteristics (Fig. 8)",
            "stroke velocity [m/s]",
            &panels,
        )
        .map_err(out_err)
    }
}

// ------------------------------------------------------------------------------ benchmark

#[derive(Args)]
pub struct BenchmarkArgs {
    #[arg(long, value_parser = ["zdt1", "zdt2", "zdt3", "dtlz2"])]
    problem: String,
    /// Number of variables (default 30 for ZDT, 12 for DTLZ2).
    #[arg(long)]
    vars: Option<usize>,
    #[arg(long, default_value_t = 6000)]
    evals: i64,
    #[arg(long, default_value_t = 100)]
    pop: i64,
    #[arg(long, default_value_t = 1)]
    seed: u64,
    #[arg(long, default_value = "nsga2", value_parser = ["nsga2", "gamultiobj"])]
    algorithm: String,
    #[arg(long, default_value_t = 1)]
    threads: usize,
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
    if a.evals <= 0 {
        return Err(usage(format!("--evals must be positive, got {}", a.evals)));
    }
    if a.threads == 0 {
        return Err(usage("--threads must be at least 1"));
    }
    create_dir(&a.out)?;
    let problem = Benchmark { kind, n_var };
    let settings = RunSettings {
        algorithm: a.algorithm.clone(),
        evaluations: a.evals as u64,
        population: a.pop.max(0) as usize,
        seed: a.seed,
        reference: [1.1, 1.1],
    };
    let mut state = RunState::new(&problem, settings).map_err(|e| usage(format!("{e:#}")))?;
    let mut evaluator = Evaluator::new(&problem, a.threads)?;
    let t0 = Instant::now();
    run::run(&problem, &mut state, &mut evaluator, None, &mut |_| {})?;
    let wall = t0.elapsed().as_secs_f64();
    let front: Vec<[f64; 2]> = state
        .archive
        .sorted()
        .iter()
        .map(|d| [d.f[0], d.f[1]])
        .collect();
    let hv = hypervolume_2d(&front, [1.1, 1.1]);
    let igd_v = igd(&front, &problem.true_front(1000));
    let rows: Vec<Vec<String>> = front.iter().map(|p| vec![num(p[0]), num(p[1])]).collect();
    report::write_csv(&a.out.join("front.csv"), &["f1".into(), "f2".into()], &rows)
        .map_err(out_err)?;
    let summary = json!({
        "problem": a.problem, "variables": n_var, "algorithm": a.algorithm, "evaluations": state.evaluations,
        "population": a.pop, "seed": a.seed, "hypervolume": hv, "hypervolume_reference": [1.1, 1.1], "igd": igd_v,
        "front_size": front.len(), "wall_time_s": wall,
    });
    run::write_atomic(
        &a.out.join("summary.json"),
        serde_json::to_string_pretty(&summary)?.as_bytes(),
    )
    .map_err(out_err)?;
    println!(
        "{} ({} vars), {}: hypervolume {hv:.6}, IGD {igd_v:.6}, {} points, {wall:.2} s",
        a.problem,
        n_var,
        a.algorithm,
        front.len()
    );
    Ok(())
}

// ------------------------------------------------------------------------------ export-fmu

pub fn export_fmu(out: &Path) -> Result<()> {
    embedded::write_fmu(out)
        .map_err(|e| e.context(OutputError(format!("cannot write {}", out.display()))))?;
    println!(
        "wrote {} (GUID {})",
        out.display(),
        embedded::guid().unwrap_or_default()
    );
    Ok(())
}

// ------------------------------------------------------------------------------ worker

/// The worker process of `--isolate`: loads the FMU, rebuilds the problem and serves
/// evaluations on stdin/stdout.
pub fn worker(fmu: &Path, spec: &Path) -> Result<()> {
    let problem = (|| -> Result<FmuProblem> {
        let fmu = Arc::new(Fmu::open(fmu)?);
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
    let spec = load_problem(a)?;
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

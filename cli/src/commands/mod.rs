//! The subcommands of orca-opt, one file each; this file holds what they share: opening
//! the FMU (a given file or the bundled one), output folders and error classes.

use anyhow::Result;
pub(crate) use orca_optimiser::designs::designs_runs;
pub(crate) use orca_optimiser::error::usage;
use orca_optimiser::orca::{embedded, paper};
use orca_optimiser::problem::Problem;
use orca_optimiser::run::RunSettings;
pub(crate) use orca_optimiser::source::{open_fmu, read_problem_file};
use std::path::{Path, PathBuf};

mod benchmark;
mod calibrate;
mod fit;
mod info;
mod optimise;
mod problem;
mod robustness;
mod sensitivity;
mod simulate;
pub(crate) mod ssp;
mod study;

pub use benchmark::{benchmark, BenchmarkArgs};
pub use calibrate::{study_calibrate, CalibrateArgs};
pub use fit::{fit, FitArgs};
pub use info::{info, InfoArgs};
pub use optimise::{optimise, optimise_with, worker, OptimiseArgs};
pub use orca_optimiser::results::OptimiseOutcome;
pub use problem::{problem, ProblemArgs};
pub use robustness::{robustness, RobustnessArgs};
pub use sensitivity::{sensitivity, SensitivityArgs};
pub use simulate::{simulate, SimulateArgs};
pub use ssp::{export_ssp, ExportSspArgs};
pub use study::{study_paper, StudyArgs};

/// The folder a new result goes to: `out` itself when `force` is given or `out` holds no
/// earlier result (`holds`); else the first free `out-2`, `out-3`, ..., said on stderr
/// (`hint` names any other way to treat the earlier result), so nothing is overwritten
/// silently.
pub(crate) fn free_folder(
    out: &Path,
    force: bool,
    holds: fn(&Path) -> bool,
    quiet: bool,
    hint: &str,
) -> PathBuf {
    if force || !holds(out) {
        return out.to_path_buf();
    }
    let name = out
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "out".into());
    let next = (2..)
        .map(|k| out.with_file_name(format!("{name}-{k}")))
        .find(|d| !holds(d))
        .expect("a free folder");
    if !quiet {
        eprintln!(
            "{} holds an earlier result; writing this run to {} ({hint}--force overwrites it)",
            out.display(),
            next.display()
        );
    }
    next
}

/// `--cost-ratio`: a positive number, or `measure`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum CostRatio {
    /// An evaluation's cost in model predictions, as given.
    Given(f64),
    /// Timed on the run's first batch.
    Measure,
}

pub(crate) fn parse_cost_ratio(s: &str) -> std::result::Result<CostRatio, String> {
    match s.trim() {
        "measure" => Ok(CostRatio::Measure),
        t => match t.parse::<f64>() {
            Ok(r) if r > 0.0 && r.is_finite() => Ok(CostRatio::Given(r)),
            _ => Err(format!(
                "must be a positive number or \"measure\", got {s:?}"
            )),
        },
    }
}

/// `--seed`: a whole number >= 0, with the reason when not.
pub(crate) fn parse_seed(s: &str) -> std::result::Result<u64, String> {
    s.trim()
        .parse::<u64>()
        .map_err(|_| format!("must be a whole number >= 0, got {s}"))
}

/// A duration or time in seconds that must be positive and finite (`--step`, `--stop`,
/// `--timeout`).
pub(crate) fn parse_seconds(s: &str) -> std::result::Result<f64, String> {
    match s.trim().parse::<f64>() {
        Ok(v) if v > 0.0 && v.is_finite() => Ok(v),
        Ok(v) => Err(format!("must be a positive number of seconds, got {v}")),
        Err(_) => Err(format!("must be a positive number of seconds, got {s:?}")),
    }
}

pub(crate) fn default_threads() -> usize {
    std::thread::available_parallelism()
        .map(|n| n.get())
        .unwrap_or(1)
}

/// Whether the command under way stops at its next checkpoint on Ctrl-C ([`stop_on_ctrl_c`]).
static GRACEFUL: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);

/// The process's private temporary folder, removed by the signal handler.
static TEMP_ROOT: std::sync::OnceLock<PathBuf> = std::sync::OnceLock::new();

/// Every temporary file of this process (unpacked FMUs, an `.ssp`'s FMU, scratch files of
/// the workers it starts) goes into one private folder (a random name, mode 0700), made the
/// process's `TMPDIR`, so that one removal cleans up after a signal. Must be called before
/// any other thread starts; the folder goes when the returned guard drops.
pub(crate) fn private_temp_folder() -> Option<tempfile::TempDir> {
    let root = tempfile::Builder::new()
        .prefix(&format!("orca-opt-{}-", std::process::id()))
        .tempdir()
        .ok()?;
    // SAFETY: called first in main, before any other thread starts; worker processes
    // inherit it and put their own folders inside it.
    unsafe { std::env::set_var("TMPDIR", root.path()) };
    let _ = TEMP_ROOT.set(root.path().to_path_buf());
    Some(root)
}

/// Ctrl-C, SIGTERM and SIGHUP: in a command that checkpoints ([`stop_on_ctrl_c`]) the
/// generation under way finishes, its checkpoint and the results so far are written, and
/// the command exits 130 (its temporary files removed as it unwinds); otherwise, and at a
/// second signal, the private temporary folder is removed and the process exits 130.
pub(crate) fn handle_signals() {
    let _ = ctrlc::set_handler(|| {
        use std::sync::atomic::Ordering;
        if GRACEFUL.load(Ordering::SeqCst) && !orca_optimiser::run::stop_requested() {
            orca_optimiser::run::request_stop();
            return;
        }
        if let Some(root) = TEMP_ROOT.get() {
            let _ = std::fs::remove_dir_all(root);
        }
        std::process::exit(130);
    });
}

/// Makes the signals of [`handle_signals`] stop the command at its next checkpoint.
pub(crate) fn stop_on_ctrl_c() {
    GRACEFUL.store(true, std::sync::atomic::Ordering::SeqCst);
}

pub(crate) fn check_scenario(name: &str) -> Result<()> {
    if paper::paper_scenario(name).is_none() {
        return Err(usage(format!(
            "unknown scenario \"{name}\" (choose one of: {})",
            paper::SCENARIOS.join(", ")
        )));
    }
    Ok(())
}

/// `orca-opt export-fmu`: the bundled FMU written as `out` (the engine's
/// [`orca_optimiser::orca::embedded::export`]), a line per archive.
pub fn export_fmu(out: &Path, fmi: &str, add_binaries: &[String]) -> Result<()> {
    for line in embedded::export(out, fmi, add_binaries)? {
        println!("{line}");
    }
    Ok(())
}

/// The flags of every command that runs a search of its own: the algorithm, its budget,
/// population and seed, and its operators.
#[derive(clap::Args, Clone, Debug)]
pub struct SearchArgs {
    #[arg(long, value_parser = algorithm_parser(), help = algorithm_help(), overrides_with = "algorithm")]
    pub algorithm: Option<String>,
    /// Evaluation budget: designs evaluated (one simulation each per scenario, and per
    /// sample in a robust problem; summary.json counts the simulations); may be raised on
    /// --resume.
    #[arg(long, default_value_t = 6000, allow_negative_numbers = true)]
    pub evals: i64,
    /// Population size.
    #[arg(long, default_value_t = 100, allow_negative_numbers = true)]
    pub pop: i64,
    /// Seed of the random numbers (a whole number >= 0): one seed, one result.
    #[arg(long, default_value_t = 1, value_parser = parse_seed, allow_negative_numbers = true)]
    pub seed: u64,
    /// `--algorithm auto`: an evaluation's cost in model predictions (default: the
    /// problem's own, 512 per simulation of an FMU, 1 for a test problem, so that a seed
    /// gives one result on any machine), or `measure` to time the first batch (the result
    /// then depends on the machine and its load).
    #[arg(long, value_parser = parse_cost_ratio)]
    pub cost_ratio: Option<CostRatio>,
    #[command(flatten)]
    pub operators: OperatorArgs,
}

impl SearchArgs {
    /// The algorithm asked for, or the command's `default`.
    pub fn algorithm_or(&self, default: &str) -> String {
        self.algorithm
            .clone()
            .unwrap_or_else(|| default.to_string())
    }

    /// `--cost-ratio` for a run of `algorithm` (only `auto` has a cost model): what the
    /// run driver is given, the problem's modelled ratio unless the flag says otherwise
    /// (`None`: time the first batch).
    pub fn cost_ratio_for<P: Problem>(&self, algorithm: &str, problem: &P) -> Result<Option<f64>> {
        match self.cost_ratio {
            Some(_) if algorithm != "auto" => Err(usage(format!(
                "--cost-ratio applies to --algorithm auto only, not to --algorithm {algorithm}"
            ))),
            Some(CostRatio::Given(r)) => Ok(Some(r)),
            Some(CostRatio::Measure) => Ok(None),
            None => Ok(Some(problem.cost_ratio())),
        }
    }

    /// The ratio `--cost-ratio` gives as a number, if it does.
    pub fn given_cost_ratio(&self) -> Option<f64> {
        match self.cost_ratio {
            Some(CostRatio::Given(r)) => Some(r),
            _ => None,
        }
    }

    /// The run settings for a problem of `objectives` objectives, with `default` the
    /// command's algorithm when none is asked for.
    pub fn settings(&self, objectives: usize, default: &str) -> Result<RunSettings> {
        let algorithm = self.algorithm_or(default);
        Ok(RunSettings {
            operators: self.operators.to_operators(&algorithm)?,
            algorithm,
            evaluations: self.evals.max(0) as u64,
            population: self.pop.max(0) as usize,
            seed: self.seed,
            reference: RunSettings::reference_for(objectives),
            partitions: self.operators.partitions,
        })
    }
}

/// The variation operators of NSGA-II and NSGA-III on the command line; unset, each takes
/// the algorithm's default (`algorithm::default_operators`).
#[derive(clap::Args, Clone, Debug)]
pub struct OperatorArgs {
    /// SBX distribution index [default: nsga2 5, nsga3 30].
    #[arg(long)]
    pub eta_c: Option<f64>,
    /// Polynomial-mutation distribution index [default: nsga2 10, nsga3 20].
    #[arg(long)]
    pub eta_m: Option<f64>,
    /// Crossover probability per pair [default: nsga2 0.9, nsga3 1].
    #[arg(long)]
    pub p_crossover: Option<f64>,
    /// Mutation probability per variable (nsga2, nsga3) [default: 1/number of variables].
    #[arg(long)]
    pub p_mutation: Option<f64>,
    /// Das-Dennis partitions of NSGA-III's reference directions (default: the most whose
    /// C(P + M - 1, M - 1) directions do not outnumber --pop).
    #[arg(long)]
    pub partitions: Option<usize>,
}

/// `--algorithm`'s help: the registered algorithms.
pub(crate) fn algorithm_help() -> String {
    let list: Vec<String> = orca_optimiser::algorithm::ALGORITHMS
        .iter()
        .map(|r| format!("{}: {}", r.name, r.summary))
        .collect();
    format!(
        "Algorithm [default: auto for optimise, nsga2 for study and benchmark]: {}",
        list.join("; ")
    )
}

/// Accepts the registered algorithm names.
pub(crate) fn algorithm_parser() -> clap::builder::PossibleValuesParser {
    clap::builder::PossibleValuesParser::new(orca_optimiser::algorithm::names())
}

impl OperatorArgs {
    /// The operators for `algorithm`: its defaults, overridden by the flags given.
    pub fn to_operators(&self, algorithm: &str) -> Result<orca_optimiser::run::Operators> {
        let d = orca_optimiser::algorithm::default_operators(algorithm);
        let o = orca_optimiser::run::Operators {
            eta_crossover: self.eta_c.unwrap_or(d.eta_crossover),
            eta_mutation: self.eta_m.unwrap_or(d.eta_mutation),
            prob_crossover: self.p_crossover.unwrap_or(d.prob_crossover),
            prob_mutation: self.p_mutation.or(d.prob_mutation),
        };
        for (name, v) in [("--eta-c", o.eta_crossover), ("--eta-m", o.eta_mutation)] {
            if !(v >= 0.0) || !v.is_finite() {
                return Err(usage(format!(
                    "{name} must be a finite number >= 0, got {v}"
                )));
            }
        }
        for (name, v) in [
            ("--p-crossover", Some(o.prob_crossover)),
            ("--p-mutation", o.prob_mutation),
        ] {
            if let Some(v) = v {
                if !(0.0..=1.0).contains(&v) {
                    return Err(usage(format!("{name} must lie in [0, 1], got {v}")));
                }
            }
        }
        Ok(o)
    }
}

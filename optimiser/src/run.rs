//! Runs an algorithm on a problem: parallel evaluation with one worker (FMU instance) per
//! thread, the archive of non-dominated designs, progress reporting, and an atomic
//! checkpoint each generation from which `--resume` continues bit for bit.

use crate::algorithm::{gamultiobj::GaMultiObj, nsga2::Nsga2, Algorithm};
use crate::pareto::{hypervolume_2d, Archive, Individual};
use crate::problem::Problem;
use anyhow::{bail, Context, Result};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};
use std::io::Write;
use std::path::Path;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RunSettings {
    pub algorithm: String,
    pub evaluations: u64,
    pub population: usize,
    pub seed: u64,
    /// Reference point of the reported hypervolume.
    pub reference: [f64; 2],
    /// Variation operators of NSGA-II (gamultiobj keeps the paper's).
    pub operators: Operators,
}

/// NSGA-II's SBX crossover and polynomial mutation settings.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Operators {
    pub eta_crossover: f64,
    pub eta_mutation: f64,
    pub prob_crossover: f64,
    /// Per-variable mutation probability; 1/n when absent.
    pub prob_mutation: Option<f64>,
}

impl Default for Operators {
    fn default() -> Self {
        Operators {
            eta_crossover: 5.0,
            eta_mutation: 10.0,
            prob_crossover: 0.9,
            prob_mutation: None,
        }
    }
}

/// Everything a run has done so far; this is what the checkpoint holds.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct RunState {
    pub format: u32,
    pub settings: RunSettings,
    /// Fingerprint of the problem (variable names and bounds, objective names).
    pub problem: String,
    pub algorithm: Algorithm,
    pub rng: ChaCha8Rng,
    pub archive: Archive,
    pub history: Vec<Individual>,
    pub evaluations: u64,
    pub failures: u64,
    pub generation: u64,
    pub hypervolume: Vec<f64>,
    /// Wall time spent in earlier sessions of this run (before a resume) [s].
    pub elapsed_before: f64,
}

const FORMAT: u32 = 1;

pub fn problem_fingerprint<P: Problem>(p: &P) -> String {
    format!(
        "{:?}|{:?}|{:?}",
        p.variable_names(),
        p.bounds(),
        p.objective_names()
    )
}

impl RunState {
    pub fn new<P: Problem>(problem: &P, settings: RunSettings) -> Result<RunState> {
        if settings.evaluations == 0 {
            bail!("the evaluation budget must be positive");
        }
        if settings.population < 4 {
            bail!(
                "the population must have at least 4 members, got {}",
                settings.population
            );
        }
        let bounds = problem.bounds();
        let algorithm = match settings.algorithm.as_str() {
            "nsga2" => {
                let mut a = Nsga2::new(settings.population, bounds);
                let o = settings.operators;
                a.eta_crossover = o.eta_crossover;
                a.eta_mutation = o.eta_mutation;
                a.prob_crossover = o.prob_crossover;
                if let Some(p) = o.prob_mutation {
                    a.prob_mutation = p;
                }
                Algorithm::Nsga2(a)
            }
            "gamultiobj" => Algorithm::GaMultiObj(GaMultiObj::new(settings.population, bounds)),
            other => bail!("unknown algorithm \"{other}\" (choose nsga2 or gamultiobj)"),
        };
        Ok(RunState {
            format: FORMAT,
            rng: ChaCha8Rng::seed_from_u64(settings.seed),
            settings,
            problem: problem_fingerprint(problem),
            algorithm,
            archive: Archive::default(),
            history: Vec::new(),
            evaluations: 0,
            failures: 0,
            generation: 0,
            hypervolume: Vec::new(),
            elapsed_before: 0.0,
        })
    }

    pub fn done(&self) -> bool {
        self.evaluations >= self.settings.evaluations
    }

    pub fn current_hypervolume(&self) -> f64 {
        let pts: Vec<[f64; 2]> = self
            .archive
            .members
            .iter()
            .filter(|m| m.f.len() == 2)
            .map(|m| [m.f[0], m.f[1]])
            .collect();
        hypervolume_2d(&pts, self.settings.reference)
    }
}

/// Writes `bytes` to `path` atomically: temporary file, fsync, rename, fsync of the folder.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    let dir = path
        .parent()
        .filter(|d| !d.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    let tmp = dir.join(format!(
        ".{}.tmp",
        path.file_name().and_then(|n| n.to_str()).unwrap_or("file")
    ));
    let mut f =
        std::fs::File::create(&tmp).with_context(|| format!("cannot write {}", tmp.display()))?;
    f.write_all(bytes)
        .with_context(|| format!("cannot write {} (disk full?)", tmp.display()))?;
    f.sync_all()
        .with_context(|| format!("cannot flush {}", tmp.display()))?;
    drop(f);
    std::fs::rename(&tmp, path).with_context(|| format!("cannot replace {}", path.display()))?;
    if let Ok(d) = std::fs::File::open(dir) {
        let _ = d.sync_all();
    }
    Ok(())
}

/// Checkpoints are postcard-encoded: binary, exact for every f64 (infinite crowding
/// distances and failed designs' objectives included), compact.
pub fn save_checkpoint(path: &Path, state: &RunState) -> Result<()> {
    let bytes = postcard::to_stdvec(state).context("encoding the checkpoint")?;
    write_atomic(path, &bytes)
}

pub fn load_checkpoint<P: Problem>(
    path: &Path,
    problem: &P,
    settings: &RunSettings,
) -> Result<RunState> {
    let bytes = std::fs::read(path)
        .with_context(|| format!("cannot read checkpoint {}", path.display()))?;
    let state: RunState = postcard::from_bytes(&bytes)
        .with_context(|| format!("checkpoint {} is corrupt", path.display()))?;
    if state.format != FORMAT {
        bail!(
            "checkpoint {} has format {}, expected {FORMAT}",
            path.display(),
            state.format
        );
    }
    if state.problem != problem_fingerprint(problem) {
        bail!("checkpoint {} belongs to a different problem (design variables, bounds or objectives differ)", path.display());
    }
    if state.settings != *settings {
        bail!("checkpoint {} was made with other settings ({:?}); resume with the same --algorithm, --evals, --pop and --seed", path.display(), state.settings);
    }
    Ok(state)
}

/// A pool of workers, one per thread, that evaluates batches of designs in parallel. The
/// result order is the design order, so results do not depend on the thread count.
pub struct Evaluator<'p, P: Problem> {
    problem: &'p P,
    workers: Vec<P::Worker>,
}

impl<'p, P: Problem> Evaluator<'p, P> {
    pub fn new(problem: &'p P, threads: usize) -> Result<Self> {
        let workers = (0..threads.max(1))
            .map(|_| problem.make_worker())
            .collect::<Result<Vec<_>>>()?;
        Ok(Evaluator { problem, workers })
    }

    pub fn threads(&self) -> usize {
        self.workers.len()
    }

    fn evaluate_batch(&mut self, designs: &[Vec<f64>]) -> Vec<crate::problem::Evaluation> {
        let next = AtomicUsize::new(0);
        let results: Mutex<Vec<Option<crate::problem::Evaluation>>> =
            Mutex::new(vec![None; designs.len()]);
        let problem = self.problem;
        std::thread::scope(|s| {
            for w in self.workers.iter_mut() {
                let (next, results) = (&next, &results);
                s.spawn(move || loop {
                    let k = next.fetch_add(1, Ordering::Relaxed);
                    if k >= designs.len() {
                        break;
                    }
                    let e = problem.evaluate(w, &designs[k]);
                    results.lock().expect("results lock")[k] = Some(e);
                });
            }
        });
        results
            .into_inner()
            .expect("results lock")
            .into_iter()
            .map(|e| e.expect("every design evaluated"))
            .collect()
    }
}

/// Evaluates a batch of designs, returning the results in design order.
pub trait Evaluate {
    fn evaluate(&mut self, designs: &[Vec<f64>]) -> Vec<crate::problem::Evaluation>;
}

impl<P: Problem> Evaluate for Evaluator<'_, P> {
    fn evaluate(&mut self, designs: &[Vec<f64>]) -> Vec<crate::problem::Evaluation> {
        self.evaluate_batch(designs)
    }
}

/// Progress callback: called after each generation.
pub type Progress<'a> = dyn FnMut(&RunState) + 'a;

/// Runs generations until the budget is spent, checkpointing after each.
pub fn run<P: Problem>(
    problem: &P,
    state: &mut RunState,
    evaluator: &mut dyn Evaluate,
    checkpoint: Option<&Path>,
    progress: &mut Progress,
) -> Result<()> {
    let seeds = problem.seed_designs();
    while !state.done() {
        let remaining = (state.settings.evaluations - state.evaluations) as usize;
        let designs = state.algorithm.ask(&mut state.rng, remaining, &seeds);
        let results = evaluator.evaluate(&designs);
        let mut evaluated = Vec::with_capacity(designs.len());
        for (x, e) in designs.into_iter().zip(results) {
            let violation = e.violation();
            if e.failure.is_some() {
                state.failures += 1;
            }
            let ind = Individual {
                x,
                f: e.objectives,
                raw: e.raw,
                violation,
                failure: e.failure,
                id: state.evaluations,
            };
            state.evaluations += 1;
            state.archive.insert(&ind);
            state.history.push(ind.clone());
            evaluated.push(ind);
        }
        state.algorithm.tell(evaluated);
        state.generation += 1;
        let hv = state.current_hypervolume();
        state.hypervolume.push(hv);
        if let Some(path) = checkpoint {
            save_checkpoint(path, state)?;
        }
        progress(state);
    }
    Ok(())
}

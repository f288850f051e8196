//! Runs an algorithm on a problem: parallel evaluation with one worker (FMU instance) per
//! thread, the archive of non-dominated designs, progress reporting, and an atomic
//! checkpoint each generation from which `--resume` continues bit for bit.

pub use crate::algorithm::Operators;
use crate::algorithm::{Algorithm, Config};
use crate::pareto::{hypervolume, Archive, Individual};
use crate::problem::Problem;
use anyhow::{bail, Context, Result};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RunSettings {
    /// A name from `algorithm::ALGORITHMS`.
    pub algorithm: String,
    pub evaluations: u64,
    pub population: usize,
    pub seed: u64,
    /// Reference point of the reported hypervolume, one value per objective.
    pub reference: Vec<f64>,
    /// Variation operators of NSGA-II and NSGA-III (gamultiobj keeps the paper's).
    pub operators: Operators,
    /// Das-Dennis partitions of NSGA-III's reference directions (None: from --pop).
    pub partitions: Option<usize>,
}

impl RunSettings {
    /// The usual reference point: 1.1 in each of `objectives` normalised objectives.
    pub fn reference_for(objectives: usize) -> Vec<f64> {
        vec![1.1; objectives]
    }
}

/// Everything a run has done so far; this is what the checkpoint holds.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct RunState {
    pub format: u32,
    pub settings: RunSettings,
    /// Fingerprint of the problem (variables and bounds, objectives, scenarios...).
    pub problem: Fingerprint,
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

/// The checkpoint file's version. A checkpoint is `MAGIC`, this version (u32 LE), the CRC-32
/// of the payload (u32 LE) and the postcard-encoded `RunState`. Version 1 had no header.
pub const FORMAT: u32 = 2;
const MAGIC: &[u8; 8] = b"ORCACKPT";
const HEADER: usize = MAGIC.len() + 8;

/// What identifies a problem, so that a checkpoint is resumed only on the problem it was
/// made for: its variables, bounds and objectives, and named sections of everything else
/// that changes the results (scenarios, fixed values, outputs, constraints).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Fingerprint {
    pub variables: Vec<String>,
    pub bounds: Vec<(f64, f64)>,
    pub objectives: Vec<String>,
    pub details: Vec<(String, String)>,
}

impl Fingerprint {
    pub fn of<P: Problem>(p: &P) -> Fingerprint {
        Fingerprint {
            variables: p.variable_names(),
            bounds: p.bounds(),
            objectives: p.objective_names(),
            details: p.fingerprint_details(),
        }
    }

    /// What differs between this (the checkpoint's) and `now`, in words; empty when equal.
    pub fn differences(&self, now: &Fingerprint) -> Vec<String> {
        let mut d = Vec::new();
        if self.variables != now.variables {
            d.push(format!(
                "design variables: checkpoint [{}], now [{}]",
                self.variables.join(", "),
                now.variables.join(", ")
            ));
        } else if self.bounds != now.bounds {
            for ((name, a), b) in self.variables.iter().zip(&self.bounds).zip(&now.bounds) {
                if a != b {
                    d.push(format!(
                        "bounds of {name}: checkpoint [{}, {}], now [{}, {}]",
                        a.0, a.1, b.0, b.1
                    ));
                }
            }
        }
        if self.objectives != now.objectives {
            d.push(format!(
                "objectives: checkpoint [{}], now [{}]",
                self.objectives.join(", "),
                now.objectives.join(", ")
            ));
        }
        for (name, value) in &self.details {
            match now.details.iter().find(|(n, _)| n == name) {
                Some((_, v)) if v == value => {}
                Some((_, v)) => d.push(format!("{name}: checkpoint {value}, now {v}")),
                None => d.push(format!("{name}: in the checkpoint only")),
            }
        }
        for (name, _) in &now.details {
            if !self.details.iter().any(|(n, _)| n == name) {
                d.push(format!("{name}: not in the checkpoint"));
            }
        }
        d
    }
}

impl RunSettings {
    /// The settings that differ between this (the checkpoint's) and `now`, named by their
    /// command-line flags; empty when equal. The budget (`--evals`) may differ.
    pub fn differences(&self, now: &RunSettings) -> Vec<String> {
        let mut d = Vec::new();
        let mut cmp = |flag: &str, a: String, b: String| {
            if a != b {
                d.push(format!("{flag} was {a}, now {b}"));
            }
        };
        cmp("--algorithm", self.algorithm.clone(), now.algorithm.clone());
        cmp(
            "--pop",
            self.population.to_string(),
            now.population.to_string(),
        );
        cmp("--seed", self.seed.to_string(), now.seed.to_string());
        cmp(
            "the hypervolume reference point",
            format!("{:?}", self.reference),
            format!("{:?}", now.reference),
        );
        let (a, b) = (self.operators, now.operators);
        cmp(
            "--eta-c",
            a.eta_crossover.to_string(),
            b.eta_crossover.to_string(),
        );
        cmp(
            "--eta-m",
            a.eta_mutation.to_string(),
            b.eta_mutation.to_string(),
        );
        cmp(
            "--p-crossover",
            a.prob_crossover.to_string(),
            b.prob_crossover.to_string(),
        );
        let pm = |p: Option<f64>| p.map_or("1/n".to_string(), |p| p.to_string());
        cmp("--p-mutation", pm(a.prob_mutation), pm(b.prob_mutation));
        let pp = |p: Option<usize>| p.map_or("automatic".to_string(), |p| p.to_string());
        cmp("--partitions", pp(self.partitions), pp(now.partitions));
        d
    }
}

impl RunState {
    pub fn new<P: Problem>(problem: &P, settings: RunSettings) -> Result<RunState> {
        RunState::with_batch(problem, settings, None)
    }

    /// A new run whose batch algorithm (EGO) asks for `batch` designs per iteration.
    pub fn with_batch<P: Problem>(
        problem: &P,
        settings: RunSettings,
        batch: Option<usize>,
    ) -> Result<RunState> {
        if settings.evaluations == 0 {
            bail!("the evaluation budget must be positive");
        }
        if settings.evaluations > MAX_EVALUATIONS {
            bail!(
                "the evaluation budget {} is more than the limit of {MAX_EVALUATIONS} (the archive keeps every evaluation in memory)",
                settings.evaluations
            );
        }
        if settings.population < 4 {
            bail!(
                "the population must have at least 4 members, got {}",
                settings.population
            );
        }
        if settings.population > MAX_POPULATION || batch.is_some_and(|b| b > MAX_POPULATION) {
            bail!(
                "a population or batch of {} is more than the limit of {MAX_POPULATION}",
                settings.population.max(batch.unwrap_or(0))
            );
        }
        let objectives = problem.objective_names().len();
        if settings.reference.len() != objectives {
            bail!(
                "the hypervolume reference point has {} values for {objectives} objectives",
                settings.reference.len()
            );
        }
        let algorithm = Algorithm::new(
            &settings.algorithm,
            &Config {
                population: settings.population,
                bounds: problem.bounds(),
                objectives,
                operators: settings.operators,
                partitions: settings.partitions,
                batch,
                reference: Some(settings.reference.clone()),
            },
        )?;
        Ok(RunState {
            format: FORMAT,
            rng: ChaCha8Rng::seed_from_u64(settings.seed),
            settings,
            problem: Fingerprint::of(problem),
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

    /// How many evaluations were taken from the run-wide cache rather than simulated: the
    /// designs of the history evaluated successfully before, exactly.
    pub fn cache_hits(&self) -> u64 {
        let mut seen = std::collections::HashSet::new();
        let mut hits = 0;
        for d in &self.history {
            let key = design_key(&d.x);
            if seen.contains(&key) {
                hits += 1;
            } else if d.failure.is_none() {
                seen.insert(key);
            }
        }
        hits
    }

    pub fn current_hypervolume(&self) -> f64 {
        let pts: Vec<Vec<f64>> = self.archive.members.iter().map(|m| m.f.clone()).collect();
        hypervolume(&pts, &self.settings.reference)
    }
}

/// Checkpoints are postcard-encoded (binary, exact for every f64: infinite crowding
/// distances and failed designs' objectives included, compact) behind a header with the
/// format version and a CRC-32, so that a corrupt file is refused, never half-read.
pub fn encode_checkpoint(state: &RunState) -> Result<Vec<u8>> {
    let payload = postcard::to_stdvec(state).context("encoding the checkpoint")?;
    let mut bytes = Vec::with_capacity(HEADER + payload.len());
    bytes.extend_from_slice(MAGIC);
    bytes.extend_from_slice(&FORMAT.to_le_bytes());
    bytes.extend_from_slice(&crc32fast::hash(&payload).to_le_bytes());
    bytes.extend_from_slice(&payload);
    Ok(bytes)
}

pub fn save_checkpoint(path: &Path, state: &RunState) -> Result<()> {
    crate::files::write_atomic(path, &encode_checkpoint(state)?)
}

/// Decodes a checkpoint file's bytes, checking the header, version and checksum.
pub fn decode_checkpoint(bytes: &[u8]) -> Result<RunState> {
    if !bytes.starts_with(MAGIC) {
        if bytes.first() == Some(&1) {
            bail!("it has format version 1 (an older orca-opt); this orca-opt reads version {FORMAT}: start the run again without --resume");
        }
        bail!("it is not an orca-opt checkpoint (no ORCACKPT header)");
    }
    if bytes.len() < HEADER {
        bail!("it is corrupt: truncated to {} bytes", bytes.len());
    }
    let word = |k: usize| u32::from_le_bytes(bytes[k..k + 4].try_into().expect("4 bytes"));
    let version = word(MAGIC.len());
    if version != FORMAT {
        bail!("it has format version {version}; this orca-opt reads version {FORMAT}: start the run again without --resume");
    }
    let payload = &bytes[HEADER..];
    let (stored, actual) = (word(MAGIC.len() + 4), crc32fast::hash(payload));
    if stored != actual {
        bail!("it is corrupt: checksum {actual:08x} does not match the stored {stored:08x}");
    }
    let (state, rest): (RunState, &[u8]) =
        postcard::take_from_bytes(payload).map_err(|e| anyhow::anyhow!("it is corrupt: {e}"))?;
    if !rest.is_empty() {
        bail!("it is corrupt: {} bytes follow the run state", rest.len());
    }
    if state.format != FORMAT {
        bail!("it is corrupt: the payload says format {}", state.format);
    }
    Ok(state)
}

/// Whether a decoded run state can be what a run of `problem` wrote: as many evaluations as
/// designs in its history, every design of the history and the archive of the problem's
/// size, finite and within its bounds, every objective vector of the problem's size. A
/// checkpoint that passes its CRC is still checked (an edited one whose CRC was recomputed
/// put designs of 2e303 into archive.csv).
fn check_designs<P: Problem>(state: &RunState, problem: &P) -> Result<(), String> {
    let bounds = problem.bounds();
    let names = problem.variable_names();
    let objectives = problem.objective_names().len();
    if state.evaluations != state.history.len() as u64 {
        return Err(format!(
            "it counts {} evaluations but holds {} designs",
            state.evaluations,
            state.history.len()
        ));
    }
    if state.failures > state.evaluations {
        return Err(format!(
            "it counts {} failures of {} evaluations",
            state.failures, state.evaluations
        ));
    }
    let members = state.archive.sorted();
    let all = state
        .history
        .iter()
        .map(|d| ("its history", d))
        .chain(members.iter().map(|d| ("its archive", d)));
    for (what, d) in all {
        if d.x.len() != bounds.len() || d.f.len() != objectives {
            return Err(format!(
                "a design of {what} has {} values and {} objectives, the problem {} and {objectives}",
                d.x.len(),
                d.f.len(),
                bounds.len()
            ));
        }
        for ((v, (lo, hi)), name) in d.x.iter().zip(&bounds).zip(&names) {
            if !(v.is_finite() && v >= lo && v <= hi) {
                return Err(format!(
                    "design {} of {what} has {name} = {}, outside its bounds [{}, {}]",
                    d.id,
                    crate::report::num(*v),
                    crate::report::num(*lo),
                    crate::report::num(*hi)
                ));
            }
        }
        if d.f.iter().any(|v| v.is_nan()) || d.violation.is_nan() {
            return Err(format!(
                "design {} of {what} has a NaN objective or violation",
                d.id
            ));
        }
    }
    Ok(())
}

/// The largest population or batch a run takes (sized before anything is allocated).
pub const MAX_POPULATION: usize = 100_000;

/// The largest evaluation budget a run takes: the archive keeps every evaluation.
pub const MAX_EVALUATIONS: u64 = 10_000_000;

/// Reads a checkpoint without checking what it belongs to (to inspect a run's progress).
pub fn read_checkpoint(path: &Path) -> Result<RunState> {
    let bytes = crate::input::read_bytes(
        path,
        &format!("checkpoint {}", path.display()),
        crate::input::max_input(),
    )
    .map_err(anyhow::Error::msg)?;
    decode_checkpoint(&bytes).with_context(|| format!("checkpoint {} refused", path.display()))
}

/// Reads the checkpoint of a run and checks that it belongs to `problem` and `settings`;
/// the budget may be changed (raised, or lowered to no less than what was spent).
pub fn load_checkpoint<P: Problem>(
    path: &Path,
    problem: &P,
    settings: &RunSettings,
) -> Result<RunState> {
    let mut state = read_checkpoint(path)?;
    let problem_diff = state.problem.differences(&Fingerprint::of(problem));
    if !problem_diff.is_empty() {
        bail!(
            "checkpoint {} belongs to a different problem: {}",
            path.display(),
            problem_diff.join("; ")
        );
    }
    let diff = state.settings.differences(settings);
    if !diff.is_empty() {
        bail!(
            "checkpoint {} was made with other settings: {}; resume with the checkpoint's settings",
            path.display(),
            diff.join("; ")
        );
    }
    check_designs(&state, problem)
        .map_err(|e| anyhow::anyhow!("checkpoint {} refused: {e}", path.display()))?;
    if settings.evaluations < state.evaluations {
        bail!(
            "checkpoint {} has already spent {} evaluations, more than --evals {}",
            path.display(),
            state.evaluations,
            settings.evaluations
        );
    }
    state.settings.evaluations = settings.evaluations;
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
        let parts = self.problem.parts().max(1);
        if parts == 1 {
            return self.share(designs.len(), |p, w, k| p.evaluate(w, &designs[k]));
        }
        // (design, part) pairs are the jobs, so a few designs of many samples still keep
        // every thread busy; each design is put together from its parts in part order.
        let mut raw = self
            .share(designs.len() * parts, |p, w, i| {
                p.evaluate_part(w, &designs[i / parts], i % parts)
            })
            .into_iter();
        (0..designs.len())
            .map(|_| self.problem.combine(raw.by_ref().take(parts).collect()))
            .collect()
    }

    /// Runs jobs 0..n on the workers, each taking the next job as it is free; the results
    /// in job order (what the batches are evaluated by, and other work spread over the
    /// workers, such as a robustness check's (design, sample) pairs).
    pub fn share<T: Send>(
        &mut self,
        n: usize,
        job: impl Fn(&P, &mut P::Worker, usize) -> T + Sync,
    ) -> Vec<T> {
        let problem = self.problem;
        share_out(&mut self.workers, n, |w, k| job(problem, w, k))
    }
}

/// Jobs 0..n shared among `workers`, one thread each, every worker taking the next job as
/// it is free; the results in job order, whatever the number of workers.
///
/// ```
/// let mut workers = vec![0u64; 3];
/// let squares = orca_optimiser::run::share_out(&mut workers, 10, |count, k| {
///     *count += 1;
///     k * k
/// });
/// assert_eq!(squares, (0..10).map(|k| k * k).collect::<Vec<_>>());
/// assert_eq!(workers.iter().sum::<u64>(), 10);
/// ```
pub fn share_out<W: Send, T: Send>(
    workers: &mut [W],
    n: usize,
    job: impl Fn(&mut W, usize) -> T + Sync,
) -> Vec<T> {
    let next = AtomicUsize::new(0);
    let results: Mutex<Vec<Option<T>>> = Mutex::new((0..n).map(|_| None).collect());
    std::thread::scope(|s| {
        for w in workers.iter_mut() {
            let (next, results, job) = (&next, &results, &job);
            s.spawn(move || loop {
                let k = next.fetch_add(1, Ordering::Relaxed);
                if k >= n {
                    break;
                }
                let e = job(w, k);
                results.lock().expect("results lock")[k] = Some(e);
            });
        }
    });
    results
        .into_inner()
        .expect("results lock")
        .into_iter()
        .map(|e| e.expect("every job done"))
        .collect()
}

/// Evaluates a batch of designs, returning the results in design order.
pub trait Evaluate {
    fn evaluate(&mut self, designs: &[Vec<f64>]) -> Vec<crate::problem::Evaluation>;
    /// How many designs it evaluates at once (threads, worker processes or ranks).
    fn parallelism(&self) -> usize {
        1
    }
}

impl<P: Problem> Evaluate for Evaluator<'_, P> {
    fn evaluate(&mut self, designs: &[Vec<f64>]) -> Vec<crate::problem::Evaluation> {
        self.evaluate_batch(designs)
    }
    fn parallelism(&self) -> usize {
        self.threads()
    }
}

static STOP: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);

/// Asks every running [`Driver`] to stop after the generation under way (its checkpoint is
/// written first): what a Ctrl-C handler calls.
pub fn request_stop() {
    STOP.store(true, Ordering::SeqCst);
}

/// Whether a stop was requested.
pub fn stop_requested() -> bool {
    STOP.load(Ordering::SeqCst)
}

/// Interruptions at a chosen generation, so that the tests of resuming do not depend on the
/// machine's speed. Each is read from an environment variable that normal use never sets:
/// - `ORCA_OPT_TEST_KILL_IN_GENERATION=G`: SIGKILL once generation G's designs are
///   evaluated, before they are recorded (the last checkpoint is generation G - 1's);
/// - `ORCA_OPT_TEST_SIGINT_AFTER_GENERATION=G`: SIGINT, as Ctrl-C sends it, once generation
///   G's checkpoint is written;
/// - `ORCA_OPT_TEST_KILL_IN_CHECKPOINT_WRITE=G`: SIGKILL halfway through writing generation
///   G's checkpoint: half its bytes are in the temporary file, not yet renamed over the last
///   checkpoint (generation G - 1's).
///
/// `G:K` instead of `G` picks the K-th run of the process that reaches generation G (a study
/// runs its cases one after another).
mod injected {
    use std::sync::atomic::{AtomicU64, Ordering};

    static SEEN: [AtomicU64; 4] = [
        AtomicU64::new(0),
        AtomicU64::new(0),
        AtomicU64::new(0),
        AtomicU64::new(0),
    ];

    fn at(which: usize, name: &str, generation: u64) -> bool {
        let Ok(v) = std::env::var(name) else {
            return false;
        };
        let (g, k) = v.trim().split_once(':').unwrap_or((v.trim(), "1"));
        let (Ok(g), Ok(k)) = (g.parse::<u64>(), k.parse::<u64>()) else {
            return false;
        };
        g == generation && SEEN[which].fetch_add(1, Ordering::SeqCst) + 1 == k
    }

    pub fn in_generation(generation: u64) {
        if at(0, "ORCA_OPT_TEST_KILL_IN_GENERATION", generation) {
            // SAFETY: kill(2) on this process with a valid signal number.
            unsafe { libc::kill(libc::getpid(), libc::SIGKILL) };
        }
    }

    pub fn in_checkpoint_write(generation: u64) {
        if at(3, "ORCA_OPT_TEST_KILL_IN_CHECKPOINT_WRITE", generation) {
            crate::files::kill_halfway_through_next_write();
        }
    }

    pub fn after_checkpoint(generation: u64) {
        if at(1, "ORCA_OPT_TEST_SIGINT_AFTER_GENERATION", generation) {
            // SAFETY: raise(3) with a valid signal number; the Ctrl-C handler takes it.
            unsafe { libc::raise(libc::SIGINT) };
            // The handler runs on its own thread: wait until it has asked for the stop, so
            // that the run stops after this very generation.
            for _ in 0..10_000 {
                if super::stop_requested() {
                    break;
                }
                std::thread::sleep(std::time::Duration::from_millis(1));
            }
        }
        if at(2, "ORCA_OPT_TEST_PAUSE_AFTER_GENERATION", generation) {
            // Holds the run after this generation's checkpoint (for ten minutes at most),
            // so that a test can kill a process of the job while it certainly runs.
            for _ in 0..6_000 {
                std::thread::sleep(std::time::Duration::from_millis(100));
            }
        }
    }
}

/// A design's identity for the run-wide cache: its values' bits.
fn design_key(x: &[f64]) -> Vec<u64> {
    x.iter().map(|v| v.to_bits()).collect()
}

/// A run from its settings to its end, the one driver of every command that searches: the
/// run state (new, or resumed from a checkpoint that must belong to the same problem and
/// settings), the evaluator (threads in this process unless another is given, such as an
/// MPI job's), the generations with a checkpoint after each, and the wall time.
///
/// ```
/// use orca_optimiser::problem::test_problems::{Benchmark, TestProblem};
/// use orca_optimiser::run::{Driver, RunSettings};
///
/// let problem = Benchmark::new(TestProblem::Zdt1);
/// let settings = RunSettings {
///     algorithm: "nsga2".into(),
///     evaluations: 200,
///     population: 20,
///     seed: 1,
///     reference: vec![1.1, 1.1],
///     operators: Default::default(),
///     partitions: None,
/// };
/// let done = Driver::new(&problem, settings, None, 2).unwrap().run(&mut |_| {}).unwrap();
/// assert_eq!(done.state.evaluations, 200);
/// assert!(done.state.done());
/// ```
pub struct Driver<'p, P: Problem> {
    problem: &'p P,
    state: RunState,
    threads: usize,
    checkpoint: Option<PathBuf>,
    evaluator: Option<Box<dyn Evaluate + 'p>>,
    cost_ratio: Option<f64>,
}

/// What a [`Driver`] leaves: the run's state and its wall time, that of the runs it
/// resumed included.
pub struct Finished {
    pub state: RunState,
    pub wall: f64,
}

impl Finished {
    /// Whether the run stopped before its budget was spent (a requested stop).
    pub fn interrupted(&self) -> bool {
        !self.state.done()
    }
}

impl<'p, P: Problem> Driver<'p, P> {
    /// A new run of `problem` (which must be [`Problem::ready`]) on `threads` threads; a
    /// batch algorithm asks for `batch` designs at a time (None: its own default).
    pub fn new(
        problem: &'p P,
        settings: RunSettings,
        batch: Option<usize>,
        threads: usize,
    ) -> Result<Self> {
        problem.ready()?;
        let state = RunState::with_batch(problem, settings, batch)?;
        Ok(Driver {
            problem,
            state,
            threads,
            checkpoint: None,
            evaluator: None,
            cost_ratio: None,
        })
    }

    /// The run whose checkpoint is at `checkpoint`, resumed: refused unless it belongs to
    /// `problem` and `settings` (the budget may change); it goes on checkpointing there.
    pub fn resume(
        problem: &'p P,
        settings: RunSettings,
        checkpoint: &Path,
        threads: usize,
    ) -> Result<Self> {
        problem.ready()?;
        let state = load_checkpoint(checkpoint, problem, &settings)?;
        Ok(Driver {
            problem,
            state,
            threads,
            checkpoint: Some(checkpoint.to_path_buf()),
            evaluator: None,
            cost_ratio: None,
        })
    }

    /// Writes a checkpoint to `path` after every generation and at the end; a run with one
    /// stops after the generation under way when a stop is requested.
    pub fn checkpointed(mut self, path: &Path) -> Self {
        self.checkpoint = Some(path.to_path_buf());
        self
    }

    /// Evaluates on `evaluator` (an MPI job's, say) instead of threads in this process.
    pub fn evaluating_on(mut self, evaluator: Box<dyn Evaluate + 'p>) -> Self {
        self.evaluator = Some(evaluator);
        self
    }

    /// Gives an algorithm that weighs evaluations against its own work (`auto`) the cost of
    /// an evaluation in model predictions, instead of timing the first batch; a resumed run
    /// keeps the ratio its checkpoint holds.
    pub fn with_cost_ratio(mut self, ratio: Option<f64>) -> Self {
        self.cost_ratio = ratio;
        self
    }

    /// The state the run starts from (after a resume, what the checkpoint held).
    pub fn state(&self) -> &RunState {
        &self.state
    }

    /// Runs until the budget is spent or a stop is requested, `progress` told after each
    /// generation.
    pub fn run(mut self, progress: &mut Progress) -> Result<Finished> {
        let mut evaluator = match self.evaluator.take() {
            Some(e) => e,
            None => Box::new(Evaluator::new(self.problem, self.threads)?),
        };
        self.state.algorithm.set_threads(self.threads);
        if let Some(r) = self
            .cost_ratio
            .filter(|_| self.state.algorithm.wants_costs())
        {
            self.state
                .algorithm
                .set_costs(crate::algorithm::Costs::Ratio(r));
        }
        let started = std::time::Instant::now();
        let checkpoint = self.checkpoint.as_deref();
        run(
            self.problem,
            &mut self.state,
            evaluator.as_mut(),
            checkpoint,
            progress,
        )?;
        let wall = self.state.elapsed_before + started.elapsed().as_secs_f64();
        self.state.elapsed_before = wall;
        if let Some(path) = checkpoint {
            save_checkpoint(path, &self.state)?;
        }
        Ok(Finished {
            state: self.state,
            wall,
        })
    }
}

/// Progress callback: called after each generation.
pub type Progress<'a> = dyn FnMut(&RunState) + 'a;

/// Runs generations until the budget is spent, checkpointing after each ([`Driver::run`]).
/// A run with a checkpoint stops after the generation under way when a stop is requested (Ctrl-C); one
/// without (an inner run, such as a calibration candidate's study) cannot be resumed and so
/// always runs to its end, lest a half-run result be recorded as a whole one.
fn run<P: Problem>(
    problem: &P,
    state: &mut RunState,
    evaluator: &mut dyn Evaluate,
    checkpoint: Option<&Path>,
    progress: &mut Progress,
) -> Result<()> {
    let seeds = problem.seed_designs();
    let steps = problem.steps();
    let bounds = problem.bounds();
    // The run-wide cache: a design evaluated before in this run (exactly, bit for bit) is not
    // simulated again; its successful evaluation is taken from the history.
    let mut seen: HashMap<Vec<u64>, usize> = HashMap::new();
    for (k, d) in state.history.iter().enumerate() {
        if d.failure.is_none() {
            seen.entry(design_key(&d.x)).or_insert(k);
        }
    }
    while !state.done() {
        let remaining = (state.settings.evaluations - state.evaluations) as usize;
        let mut designs = state.algorithm.ask(&mut state.rng, remaining, &seeds);
        // Discrete variables: every design asked for is moved onto their values before it
        // is evaluated, and the algorithm is told the design as evaluated.
        if !steps.is_empty() {
            for x in &mut designs {
                for ((v, (lo, hi)), h) in x.iter_mut().zip(&bounds).zip(&steps) {
                    *v = crate::problem::spec::snap(*v, *lo, *hi, *h);
                }
            }
        }
        // Only designs new to the run (and the first of repeats within the batch) are
        // simulated.
        let keys: Vec<Vec<u64>> = designs.iter().map(|x| design_key(x)).collect();
        let mut fresh: Vec<usize> = Vec::new();
        let mut first_in_batch: HashMap<&[u64], usize> = HashMap::new();
        for (k, key) in keys.iter().enumerate() {
            if !seen.contains_key(key) && !first_in_batch.contains_key(key.as_slice()) {
                first_in_batch.insert(key, fresh.len());
                fresh.push(k);
            }
        }
        let to_run: Vec<Vec<f64>> = fresh.iter().map(|&k| designs[k].clone()).collect();
        let timed = std::time::Instant::now();
        let results = evaluator.evaluate(&to_run);
        // An algorithm that weighs evaluations against its own work is told, once, what one
        // took on one thread (the batch's wall time times the designs run at once).
        if state.algorithm.wants_costs() && !to_run.is_empty() {
            let at_once = evaluator.parallelism().clamp(1, to_run.len());
            let seconds = timed.elapsed().as_secs_f64() * at_once as f64 / to_run.len() as f64;
            state
                .algorithm
                .set_costs(crate::algorithm::Costs::Measured {
                    evaluation_seconds: seconds,
                });
        }
        injected::in_generation(state.generation + 1);
        let mut evaluated = Vec::with_capacity(designs.len());
        for (x, key) in designs.into_iter().zip(&keys) {
            let (f, raw, violation, failure) =
                match (seen.get(key), first_in_batch.get(key.as_slice())) {
                    (Some(&h), _) => {
                        let d = &state.history[h];
                        (d.f.clone(), d.raw.clone(), d.violation, None)
                    }
                    // The design's first occurrence in this batch, or a repeat of it (its result).
                    (None, Some(&r)) => {
                        let e = &results[r];
                        (
                            e.objectives.clone(),
                            e.raw.clone(),
                            e.violation(),
                            e.failure.clone(),
                        )
                    }
                    (None, None) => unreachable!("every design is fresh or seen"),
                };
            if failure.is_some() {
                state.failures += 1;
            }
            let ind = Individual {
                x,
                f,
                raw,
                violation,
                failure,
                id: state.evaluations,
            };
            if ind.failure.is_none() {
                seen.entry(key.clone()).or_insert(state.history.len());
            }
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
            injected::in_checkpoint_write(state.generation);
            save_checkpoint(path, state)?;
            injected::after_checkpoint(state.generation);
        }
        progress(state);
        if checkpoint.is_some() && stop_requested() {
            break;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests;

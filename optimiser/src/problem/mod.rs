//! What an optimiser optimises: a problem is a struct implementing `Problem`, whether it is a
//! scenario run on an FMU or one of the ZDT/DTLZ test problems.

pub mod fmu_problem;
pub mod spec;
pub mod test_problems;

/// The result of evaluating one design.
#[derive(Clone, Debug, PartialEq)]
pub struct Evaluation {
    pub objectives: Vec<f64>,
    /// Constraint values g(x) <= 0 when satisfied.
    pub constraints: Vec<f64>,
    /// Extra values reported next to the objectives.
    pub raw: Vec<f64>,
    pub failure: Option<String>,
}

impl Evaluation {
    pub fn failed(n_obj: usize, n_raw: usize, why: String) -> Evaluation {
        Evaluation {
            objectives: vec![f64::INFINITY; n_obj],
            constraints: vec![],
            raw: vec![f64::NAN; n_raw],
            failure: Some(why),
        }
    }

    pub fn violation(&self) -> f64 {
        self.constraints.iter().map(|g| g.max(0.0)).sum()
    }
}

/// A multi-objective minimisation problem with box bounds: the one trait of whatever
/// evaluates designs. It says what the problem is (names, bounds, discrete steps, what its
/// checkpoints are compared by) and how one design is evaluated on a per-thread worker,
/// whole or in parts. Where the designs run (threads in this process, worker processes,
/// MPI ranks) is the business of the [`crate::run::Evaluate`] that drives it, and of
/// [`Wraps`] for a problem whose simulations happen elsewhere.
///
/// ```
/// use orca_optimiser::problem::{Evaluation, Problem};
///
/// /// min (x, 1 - x) on [0, 1].
/// struct Line;
/// impl Problem for Line {
///     type Worker = ();
///     fn variable_names(&self) -> Vec<String> { vec!["x".into()] }
///     fn bounds(&self) -> Vec<(f64, f64)> { vec![(0.0, 1.0)] }
///     fn objective_names(&self) -> Vec<String> { vec!["f1".into(), "f2".into()] }
///     fn make_worker(&self) -> anyhow::Result<()> { Ok(()) }
///     fn evaluate(&self, _: &mut (), x: &[f64]) -> Evaluation {
///         Evaluation { objectives: vec![x[0], 1.0 - x[0]], constraints: vec![], raw: vec![], failure: None }
///     }
/// }
/// let mut w = Line.make_worker().unwrap();
/// assert_eq!(Line.evaluate(&mut w, &[0.25]).objectives, vec![0.25, 0.75]);
/// assert!(Line.ready().is_ok());
/// ```
pub trait Problem: Sync {
    /// Per-thread evaluation context (an FMU instance, a worker process, or nothing).
    type Worker: Send;

    fn variable_names(&self) -> Vec<String>;
    fn bounds(&self) -> Vec<(f64, f64)>;
    fn objective_names(&self) -> Vec<String>;
    /// Names of the raw values.
    fn raw_names(&self) -> Vec<String> {
        Vec::new()
    }
    fn make_worker(&self) -> anyhow::Result<Self::Worker>;
    /// The evaluation of design `x`, whole.
    fn evaluate(&self, worker: &mut Self::Worker, x: &[f64]) -> Evaluation;
    /// Whether the problem can evaluate now: an error that names what is missing (an FMU
    /// problem whose objectives are relative to set0 before set0 was simulated). The run
    /// driver asks before the first evaluation.
    fn ready(&self) -> anyhow::Result<()> {
        Ok(())
    }
    /// Named descriptions of whatever else decides the results (scenarios, fixed values,
    /// outputs, constraints), compared when a checkpoint is resumed.
    fn fingerprint_details(&self) -> Vec<(String, String)> {
        Vec::new()
    }
    /// The spacing of each design variable's discrete values (None: continuous); empty when
    /// every variable is continuous. The run driver moves every design asked for onto them.
    fn steps(&self) -> Vec<Option<f64>> {
        Vec::new()
    }
    /// How many simulations one evaluation costs (a robust problem's samples times its
    /// scenarios); 1 unless the problem says otherwise.
    fn simulations_per_evaluation(&self) -> usize {
        1
    }
    /// An evaluation's modelled cost in model predictions: the cost ratio `--algorithm auto`
    /// decides by when `--cost-ratio` gives none. It follows from the problem alone (never
    /// from a clock), so that a seed gives one result on any machine, at any load and with
    /// any number of threads or ranks. 1 (an evaluation as cheap as a prediction) unless
    /// the problem says otherwise.
    fn cost_ratio(&self) -> f64 {
        1.0
    }
    /// Into how many parts one evaluation splits (a robust problem's samples), so that the
    /// evaluators share (design, part) pairs among threads, worker processes and ranks; 1
    /// unless the problem says otherwise.
    fn parts(&self) -> usize {
        1
    }
    /// The raw values of part `part` of design `x`; with one part, part 0 is the whole
    /// design's raw values. What an evaluator computes away from the arithmetic that follows
    /// ([`Problem::combine`]), so that results are bit-identical wherever it runs.
    fn evaluate_part(&self, worker: &mut Self::Worker, x: &[f64], part: usize) -> PartResult {
        let _ = (worker, x);
        Err(format!("part {part}: this problem is evaluated whole"))
    }
    /// The evaluation of a design from its parts' raw values, in part order.
    fn combine(&self, parts: Vec<PartResult>) -> Evaluation {
        let why = parts
            .into_iter()
            .find_map(Result::err)
            .unwrap_or_else(|| "this problem is evaluated whole".into());
        Evaluation::failed(self.objective_names().len(), self.raw_names().len(), why)
    }
    /// Designs to put into the initial population (e.g. the baseline setup).
    fn seed_designs(&self) -> Vec<Vec<f64>> {
        Vec::new()
    }
}

/// A problem that is another problem with its simulations done elsewhere (in worker
/// processes, say): everything but its workers and its raw values is the inner problem's,
/// and [`Problem`] comes with that, so no wrapper restates the inner problem.
pub trait Wraps: Sync {
    /// The problem wrapped.
    type Inner: Problem;
    /// Where this wrapper's raw values are computed.
    type Worker: Send;
    fn inner(&self) -> &Self::Inner;
    fn make_worker(&self) -> anyhow::Result<<Self as Wraps>::Worker>;
    /// The raw values of part `part` of design `x`, as the inner problem's
    /// [`Problem::evaluate_part`] gives them.
    fn raw_part(&self, worker: &mut <Self as Wraps>::Worker, x: &[f64], part: usize) -> PartResult;
}

impl<T: Wraps> Problem for T {
    type Worker = <T as Wraps>::Worker;

    fn variable_names(&self) -> Vec<String> {
        self.inner().variable_names()
    }
    fn bounds(&self) -> Vec<(f64, f64)> {
        self.inner().bounds()
    }
    fn objective_names(&self) -> Vec<String> {
        self.inner().objective_names()
    }
    fn raw_names(&self) -> Vec<String> {
        self.inner().raw_names()
    }
    fn make_worker(&self) -> anyhow::Result<<T as Wraps>::Worker> {
        Wraps::make_worker(self)
    }
    fn evaluate(&self, worker: &mut <T as Wraps>::Worker, x: &[f64]) -> Evaluation {
        let parts = (0..self.parts().max(1))
            .map(|j| self.raw_part(worker, x, j))
            .collect();
        self.combine(parts)
    }
    fn ready(&self) -> anyhow::Result<()> {
        self.inner().ready()
    }
    fn fingerprint_details(&self) -> Vec<(String, String)> {
        self.inner().fingerprint_details()
    }
    fn steps(&self) -> Vec<Option<f64>> {
        self.inner().steps()
    }
    fn simulations_per_evaluation(&self) -> usize {
        self.inner().simulations_per_evaluation()
    }
    fn cost_ratio(&self) -> f64 {
        self.inner().cost_ratio()
    }
    fn parts(&self) -> usize {
        self.inner().parts()
    }
    fn evaluate_part(
        &self,
        worker: &mut <T as Wraps>::Worker,
        x: &[f64],
        part: usize,
    ) -> PartResult {
        self.raw_part(worker, x, part)
    }
    fn combine(&self, parts: Vec<PartResult>) -> Evaluation {
        self.inner().combine(parts)
    }
    fn seed_designs(&self) -> Vec<Vec<f64>> {
        self.inner().seed_designs()
    }
}

/// The raw values of one part of an evaluation, or why it failed.
pub type PartResult = Result<Vec<f64>, String>;

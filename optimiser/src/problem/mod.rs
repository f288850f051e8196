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

/// A multi-objective minimisation problem with box bounds.
pub trait Problem: Sync {
    /// Per-thread evaluation context (an FMU instance, or nothing).
    type Worker: Send;

    fn variable_names(&self) -> Vec<String>;
    fn bounds(&self) -> Vec<(f64, f64)>;
    fn objective_names(&self) -> Vec<String>;
    /// Names of the raw values.
    fn raw_names(&self) -> Vec<String> {
        Vec::new()
    }
    fn make_worker(&self) -> anyhow::Result<Self::Worker>;
    fn evaluate(&self, worker: &mut Self::Worker, x: &[f64]) -> Evaluation;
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
    /// Into how many parts one evaluation splits (a robust problem's samples), so that the
    /// evaluators share (design, part) pairs among threads, worker processes and ranks; 1
    /// unless the problem says otherwise.
    fn parts(&self) -> usize {
        1
    }
    /// The raw values of part `part` of design `x` (only asked when `parts() > 1`).
    fn evaluate_part(&self, worker: &mut Self::Worker, x: &[f64], part: usize) -> PartResult {
        let _ = (worker, x);
        Err(format!("part {part}: this problem is evaluated whole"))
    }
    /// The evaluation of a design from its parts' raw values, in part order (only asked when
    /// `parts() > 1`).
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

/// The raw values of one part of an evaluation, or why it failed.
pub type PartResult = Result<Vec<f64>, String>;

/// Turns designs into raw values on per-thread workers, and raw values into evaluations.
/// Splitting the two lets the simulation happen elsewhere (a worker process, an MPI rank)
/// while the arithmetic that follows stays in one place, so results are bit-identical.
pub trait RawSource: Sync {
    type W: Send;
    fn new_worker(&self) -> anyhow::Result<Self::W>;
    fn raw(&self, w: &mut Self::W, x: &[f64]) -> Result<Vec<f64>, String>;
    fn finish_raw(&self, raw: Result<Vec<f64>, String>) -> Evaluation;
    /// Into how many parts one design's raw values split (see [`Problem::parts`]).
    fn raw_parts(&self) -> usize {
        1
    }
    /// The raw values of part `part` of design `x`.
    fn raw_part(&self, w: &mut Self::W, x: &[f64], part: usize) -> PartResult {
        if part == 0 {
            self.raw(w, x)
        } else {
            Err(format!("part {part}: this problem is evaluated whole"))
        }
    }
    /// The evaluation from the parts' raw values in part order: the first failure, or
    /// their values one after the other, finished.
    fn finish_parts(&self, parts: Vec<PartResult>) -> Evaluation {
        let mut all = Vec::new();
        for p in parts {
            match p {
                Ok(v) => all.extend(v),
                Err(e) => return self.finish_raw(Err(e)),
            }
        }
        self.finish_raw(Ok(all))
    }
}

//! Multi-objective algorithms in ask/tell form, so that evaluation (parallel, isolated,
//! distributed) and checkpointing stay outside them. An algorithm is one file: a type that
//! implements [`Optimiser`] and a [`Registration`] listed in [`ALGORITHMS`]; the command
//! line, checkpoints and reports find it there by name.

pub mod auto;
pub mod ego;
pub mod gamultiobj;

pub mod nsga2;
pub mod nsga3;
pub mod operators;
pub mod survival;

use crate::pareto::Individual;
use anyhow::{anyhow, Result};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Deserializer, Serialize, Serializer};

/// A population-based multi-objective optimiser, driven by ask and tell.
pub trait Optimiser: Send {
    /// The name it is registered under (`--algorithm`).
    fn name(&self) -> &'static str;
    /// Designs to evaluate next: at most `n`, starting from `seeds` when it has no
    /// population yet.
    fn ask(&mut self, rng: &mut ChaCha8Rng, n: usize, seeds: &[Vec<f64>]) -> Vec<Vec<f64>>;
    /// Takes the evaluated designs, in the order they were asked for.
    fn tell(&mut self, evaluated: Vec<Individual>);
    /// The current population.
    fn population(&self) -> Vec<Individual>;
    /// The whole state, encoded for a checkpoint; [`Registration::restore`] reads it back.
    fn save(&self) -> Result<Vec<u8>>;
    /// What it reports of its own work beside its population ([`Diagnostics`]; nothing by
    /// default).
    fn diagnostics(&self) -> Diagnostics {
        Diagnostics::default()
    }
    /// Designs per iteration, for an algorithm that takes `--batch`.
    fn batch(&self) -> Option<usize> {
        None
    }
    /// The threads its own computation (a surrogate's) may use; its results must not depend
    /// on them. Not part of the saved state: a resumed run may have other threads.
    fn set_threads(&mut self, _threads: usize) {}
    /// Whether it still needs to be told what an evaluation costs ([`Optimiser::set_costs`]):
    /// an algorithm that weighs evaluations against its own work, until it knows.
    fn wants_costs(&self) -> bool {
        false
    }
    /// What one evaluation costs, for an algorithm that weighs it against its own work.
    fn set_costs(&mut self, _costs: Costs) {}
}

/// Every section an algorithm's [`Diagnostics`] may hold; summary.json has each key, null
/// where the run's algorithm reports none, so that its keys do not depend on the algorithm.
pub const DIAGNOSTIC_SECTIONS: &[&str] = &["portfolio", "surrogate"];

/// What an algorithm reports of its own work beside its population, in a form the run's
/// writers and progress lines use without knowing the algorithm.
///
/// ```
/// use orca_optimiser::algorithm::{Algorithm, Config, Operators, DIAGNOSTIC_SECTIONS};
/// let config = Config {
///     population: 8,
///     bounds: vec![(0.0, 1.0); 2],
///     objectives: 2,
///     operators: Operators::default(),
///     partitions: None,
///     batch: Some(4),
///     reference: None,
/// };
/// let ego = Algorithm::new("ego", &config).unwrap().diagnostics();
/// assert_eq!(ego.summary["surrogate"]["batch"], 4);
/// assert!(ego.summary.keys().all(|k| DIAGNOSTIC_SECTIONS.contains(&k.as_str())));
/// assert!(Algorithm::new("nsga2", &config).unwrap().diagnostics().summary.is_empty());
/// ```
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Diagnostics {
    /// Sections of summary.json under their keys (one of [`DIAGNOSTIC_SECTIONS`]): what a
    /// surrogate spent on its models, how a portfolio shared the run out.
    pub summary: serde_json::Map<String, serde_json::Value>,
    /// An evaluation's cost in model predictions, once the algorithm fixed the ratio its
    /// decisions use: part of the run's result, so a resumed run must keep it.
    pub cost_ratio: Option<f64>,
    /// Its own work in the last iteration, for the progress line: brief (beside a bar) and
    /// in full (a line of its own).
    pub progress: Option<(String, String)>,
}

impl Diagnostics {
    /// Sets every key of [`DIAGNOSTIC_SECTIONS`] in `summary` (a JSON object): its section,
    /// or null.
    ///
    /// ```
    /// use orca_optimiser::algorithm::Diagnostics;
    /// let mut summary = serde_json::json!({"seed": 1});
    /// Diagnostics::default().write_sections(&mut summary);
    /// assert_eq!(summary, serde_json::json!({"seed": 1, "portfolio": null, "surrogate": null}));
    /// ```
    pub fn write_sections(&self, summary: &mut serde_json::Value) {
        for key in DIAGNOSTIC_SECTIONS {
            summary[*key] = self.summary.get(*key).cloned().unwrap_or_default();
        }
    }
}

/// What an evaluation costs, as the run driver tells an algorithm that asks
/// ([`Optimiser::wants_costs`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Costs {
    /// Seconds one evaluation takes on one thread, timed on the run's first batch.
    Measured { evaluation_seconds: f64 },
    /// An evaluation's cost in model predictions, given (`--cost-ratio`): the run then
    /// takes the same decisions on any machine.
    Ratio(f64),
}

/// SBX crossover and polynomial mutation settings (NSGA-II and NSGA-III; gamultiobj keeps
/// the paper's operators).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Operators {
    pub eta_crossover: f64,
    pub eta_mutation: f64,
    pub prob_crossover: f64,
    /// Per-variable mutation probability; 1/n when absent.
    pub prob_mutation: Option<f64>,
}

/// NSGA-II's operator defaults. The indices 5 and 10 are lower (more exploratory) than the
/// customary 15 and 20; with them the median hypervolume on ZDT1-3 and DTLZ2 at 6,000
/// evaluations beats pymoo's defaults (benches/quality/results.md).
pub const DEFAULT_OPERATORS: Operators = Operators {
    eta_crossover: 5.0,
    eta_mutation: 10.0,
    prob_crossover: 0.9,
    prob_mutation: None,
};

/// NSGA-III's operator defaults (Deb & Jain's and pymoo's: SBX index 30 with probability 1,
/// mutation index 20): on 3-objective DTLZ2 they give a 1.5 % larger median hypervolume
/// than NSGA-II's defaults (benches/quality/results.md).
pub const NSGA3_OPERATORS: Operators = Operators {
    eta_crossover: 30.0,
    eta_mutation: 20.0,
    prob_crossover: 1.0,
    prob_mutation: None,
};

impl Default for Operators {
    fn default() -> Self {
        DEFAULT_OPERATORS
    }
}

/// The operator defaults of the algorithm registered as `name` (NSGA-II's when it has
/// none of its own): the one place the command line and the library take them from.
///
/// ```
/// use orca_optimiser::algorithm::{default_operators, DEFAULT_OPERATORS, NSGA3_OPERATORS};
/// assert_eq!(default_operators("nsga2"), DEFAULT_OPERATORS);
/// assert_eq!(default_operators("nsga3"), NSGA3_OPERATORS);
/// ```
pub fn default_operators(name: &str) -> Operators {
    registration(name).map_or(DEFAULT_OPERATORS, |r| r.operators)
}

/// What an algorithm is built from.
#[derive(Clone, Debug)]
pub struct Config {
    pub population: usize,
    pub bounds: Vec<(f64, f64)>,
    pub objectives: usize,
    pub operators: Operators,
    /// Das-Dennis partitions of NSGA-III's reference directions (None: chosen from the
    /// population size).
    pub partitions: Option<usize>,
    /// Designs per iteration of a batch algorithm (EGO; None: 4). EGO's initial Latin
    /// hypercube has `population` designs.
    pub batch: Option<usize>,
    /// The run's hypervolume reference point: EGO's expected hypervolume improvement is
    /// measured against it (None: from the data).
    pub reference: Option<Vec<f64>>,
}

/// An algorithm's entry in the registry.
pub struct Registration {
    pub name: &'static str,
    /// One line for `--help`.
    pub summary: &'static str,
    /// Its variation-operator defaults.
    pub operators: Operators,
    pub build: fn(&Config) -> Result<Box<dyn Optimiser>>,
    pub restore: fn(&[u8]) -> Result<Box<dyn Optimiser>>,
}

/// Every algorithm on offer.
pub const ALGORITHMS: &[Registration] = &[
    auto::REGISTRATION,
    nsga2::REGISTRATION,
    nsga3::REGISTRATION,
    gamultiobj::REGISTRATION,
    ego::REGISTRATION,
];

/// The registered names, for the command line.
///
/// ```
/// assert_eq!(
///     orca_optimiser::algorithm::names(),
///     ["auto", "nsga2", "nsga3", "gamultiobj", "ego"]
/// );
/// ```
pub fn names() -> Vec<&'static str> {
    ALGORITHMS.iter().map(|r| r.name).collect()
}

fn registration(name: &str) -> Result<&'static Registration> {
    ALGORITHMS.iter().find(|r| r.name == name).ok_or_else(|| {
        anyhow!(
            "unknown algorithm \"{name}\" (choose one of: {})",
            names().join(", ")
        )
    })
}

/// Encodes an algorithm's state with postcard (exact f64s, compact).
pub fn encode<T: Serialize>(state: &T) -> Result<Vec<u8>> {
    postcard::to_stdvec(state).map_err(|e| anyhow!("encoding the algorithm's state: {e}"))
}

/// Decodes what [`encode`] wrote.
pub fn decode<T: for<'de> Deserialize<'de>>(bytes: &[u8]) -> Result<T> {
    postcard::from_bytes(bytes).map_err(|e| {
        anyhow!("decoding the algorithm's state: {e} (a state saved by another version of orca-opt reads so; start the run again without --resume)")
    })
}

/// A running algorithm, as the run and its checkpoints hold it (serialised as its name and
/// its encoded state).
pub struct Algorithm(Box<dyn Optimiser>);

impl Algorithm {
    /// Builds the algorithm registered as `name`.
    ///
    /// ```
    /// use orca_optimiser::algorithm::{Algorithm, Config, Operators};
    /// use rand::SeedableRng;
    /// let config = Config {
    ///     population: 8,
    ///     bounds: vec![(0.0, 1.0); 3],
    ///     objectives: 2,
    ///     operators: Operators::default(),
    ///     partitions: None,
    ///     batch: None,
    ///     reference: None,
    /// };
    /// let mut a = Algorithm::new("nsga2", &config).unwrap();
    /// let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
    /// assert_eq!(a.ask(&mut rng, 100, &[]).len(), 8);
    /// assert!(Algorithm::new("simplex", &config).is_err());
    /// ```
    pub fn new(name: &str, config: &Config) -> Result<Algorithm> {
        Ok(Algorithm((registration(name)?.build)(config)?))
    }

    pub fn ask(&mut self, rng: &mut ChaCha8Rng, n: usize, seeds: &[Vec<f64>]) -> Vec<Vec<f64>> {
        self.0.ask(rng, n, seeds)
    }

    pub fn tell(&mut self, evaluated: Vec<Individual>) {
        self.0.tell(evaluated)
    }

    pub fn population(&self) -> Vec<Individual> {
        self.0.population()
    }

    pub fn name(&self) -> &'static str {
        self.0.name()
    }

    /// What it reports of its own work ([`Optimiser::diagnostics`]).
    pub fn diagnostics(&self) -> Diagnostics {
        self.0.diagnostics()
    }

    /// Designs per iteration of a batch algorithm.
    pub fn batch(&self) -> Option<usize> {
        self.0.batch()
    }

    /// The threads the algorithm's own computation may use ([`Optimiser::set_threads`]).
    pub fn set_threads(&mut self, threads: usize) {
        self.0.set_threads(threads)
    }

    /// Whether it still needs its cost model ([`Optimiser::wants_costs`]).
    pub fn wants_costs(&self) -> bool {
        self.0.wants_costs()
    }

    /// Tells it what an evaluation costs ([`Optimiser::set_costs`]).
    pub fn set_costs(&mut self, costs: Costs) {
        self.0.set_costs(costs)
    }
}

impl std::fmt::Debug for Algorithm {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Algorithm({})", self.0.name())
    }
}

impl Clone for Algorithm {
    fn clone(&self) -> Self {
        let bytes = self.0.save().expect("an algorithm's state encodes");
        let r = registration(self.0.name()).expect("registered");
        Algorithm((r.restore)(&bytes).expect("an encoded state decodes"))
    }
}

#[derive(Serialize, Deserialize)]
struct Saved {
    name: String,
    state: Vec<u8>,
}

impl Serialize for Algorithm {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let state = self.0.save().map_err(serde::ser::Error::custom)?;
        Saved {
            name: self.0.name().to_string(),
            state,
        }
        .serialize(s)
    }
}

impl<'de> Deserialize<'de> for Algorithm {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let saved = Saved::deserialize(d)?;
        let r = registration(&saved.name).map_err(serde::de::Error::custom)?;
        (r.restore)(&saved.state)
            .map(Algorithm)
            .map_err(serde::de::Error::custom)
    }
}

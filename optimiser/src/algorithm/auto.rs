//! `--algorithm auto`: NSGA-II generations and EGO iterations over one set of evaluated
//! designs, each search given the run's time by the hypervolume it gained per unit of a
//! cost model, so that the surrogate is spent only where it pays (slow FMUs, problems the
//! models learn fast) and the run proceeds as an evolutionary search, seeded by everything
//! evaluated, where it does not (a 1 ms FMU on an easy problem). docs/auto.md gives the
//! rule and its measurements.
//!
//! Every decision follows from evaluation counts, the archive's hypervolume and the cost
//! model, never from a clock read on the fly: the cost model is one number, an
//! evaluation's cost in model predictions (timed once, on the run's first batch, rounded to
//! a power of two, kept in the checkpoint and written to `summary.json`; `--cost-ratio`
//! gives it instead), so a run is repeated by its seed and that ratio on any machine and
//! any number of threads.

use super::ego::{Ego, MAX_TRAIN, UNIT_POINTS};
use super::nsga2::Nsga2;
use super::{decode, encode, Config, Costs, Diagnostics, Optimiser, Registration};
use crate::pareto::{dominates, hypervolume, Individual};
use anyhow::Result;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

pub const REGISTRATION: Registration = Registration {
    name: "auto",
    operators: super::DEFAULT_OPERATORS,
    summary: "the default of `optimise`: NSGA-II generations and EGO iterations over one archive, each given the run's time by the hypervolume it gains per modelled second, so the surrogate runs only where it pays (see docs/auto.md)",
    build: |c: &Config| Ok(Box::new(Auto::new(c))),
    restore: |b: &[u8]| Ok(Box::new(decode::<Auto>(b)?)),
};

/// An evaluation faster than this [s] is never worth a model: the cheapest EGO iteration
/// (4 designs, about 4,000 predictions of two models at 5 us) costs about a hundred such
/// evaluations. The models are then not even timed.
pub const CHEAP_EVALUATION: f64 = 2e-4;
/// Below this cost ratio (an evaluation's cost in predictions) the surrogate is not tried.
pub const MIN_RATIO: f64 = 4.0;
/// The leading search's modelled cost, in generations of the evolutionary search, before
/// the other search is tried again; doubled each time the other loses.
const PROBE_EVERY: f64 = 6.0;
/// Rounds of a search its rate is measured over.
const WINDOW: usize = 3;

/// A cost ratio as a run keeps it: the nearest power of two on a log scale (1 for anything
/// not a positive number).
///
/// ```
/// use orca_optimiser::algorithm::auto::rounded_ratio;
/// assert_eq!(rounded_ratio(3000.0), 4096.0);
/// assert_eq!(rounded_ratio(40.0), 32.0);
/// assert_eq!(rounded_ratio(f64::NAN), 1.0);
/// ```
pub fn rounded_ratio(ratio: f64) -> f64 {
    if ratio.is_finite() && ratio > 0.0 {
        2f64.powi(ratio.log2().round().clamp(-60.0, 60.0) as i32)
    } else {
        1.0
    }
}

/// The two searches `auto` shares the run between.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Arm {
    /// NSGA-II, one generation of `--pop` designs a round.
    Evolution,
    /// EGO, iterations of `--batch` designs until a round costs a generation's worth.
    Surrogate,
}

impl Arm {
    fn other(self) -> Arm {
        match self {
            Arm::Evolution => Arm::Surrogate,
            Arm::Surrogate => Arm::Evolution,
        }
    }
}

/// One round of one search, as `summary.json` lists them.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Round {
    /// Evaluations before the round.
    pub evaluations: usize,
    pub arm: Arm,
    /// Whether it was a trial of the search that was not leading.
    pub probe: bool,
    pub designs: usize,
    /// Its modelled cost, in predictions (evaluations and the models' work).
    pub cost: f64,
    /// The hypervolume it added to the archive.
    pub gain: f64,
}

/// How `auto` shared the run out: its cost model and every round.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Portfolio {
    /// An evaluation's cost in predictions of a model of 128 training points (a power of
    /// two; what the decisions used). None until the first batch was timed.
    pub cost_ratio: Option<f64>,
    /// What the first batch measured [s per evaluation on one thread], and a prediction
    /// [s]; None when the ratio was given or a prediction was not timed.
    pub evaluation_seconds: Option<f64>,
    pub prediction_seconds: Option<f64>,
    /// Whether the surrogate may run at all (the ratio at least [`MIN_RATIO`]).
    pub surrogate_allowed: bool,
    /// Generations of EGO's acquisition search per batch design, from the ratio.
    pub search_generations: usize,
    /// Designs each search proposed, and its modelled cost [predictions].
    pub evolution_designs: usize,
    pub surrogate_designs: usize,
    pub evolution_cost: f64,
    pub surrogate_cost: f64,
    pub rounds: Vec<Round>,
}

/// A round under way.
#[derive(Clone, Debug, Serialize, Deserialize)]
struct Open {
    arm: Arm,
    probe: bool,
    evaluations: usize,
    designs: usize,
    cost: f64,
    gain: f64,
}

/// The `auto` state: both searches, told every evaluated design, and the portfolio's
/// book-keeping.
///
/// ```
/// use orca_optimiser::algorithm::{Algorithm, Config, Costs, Operators};
/// use orca_optimiser::pareto::Individual;
/// use rand::SeedableRng;
/// let config = Config {
///     population: 20,
///     bounds: vec![(0.0, 1.0); 3],
///     objectives: 2,
///     operators: Operators::default(),
///     partitions: None,
///     batch: None,
///     reference: Some(vec![1.1, 1.1]),
/// };
/// let mut auto = Algorithm::new("auto", &config).unwrap();
/// // An evaluation as cheap as a prediction: the surrogate cannot pay, so every round
/// // after the initial design is a generation of 20.
/// auto.set_costs(Costs::Ratio(1.0));
/// let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
/// for _ in 0..3 {
///     let asked = auto.ask(&mut rng, 1000, &[]);
///     assert_eq!(asked.len(), 20);
///     let told = asked.into_iter().enumerate().map(|(id, x)| Individual {
///         f: vec![x[0], 1.0 - x[0] + x[1]],
///         x,
///         raw: vec![],
///         violation: 0.0,
///         failure: None,
///         id: id as u64,
///     });
///     auto.tell(told.collect());
/// }
/// let p = &auto.diagnostics().summary["portfolio"];
/// assert_eq!(p["surrogate_allowed"], false);
/// assert_eq!((p["evolution_designs"].as_u64(), p["surrogate_designs"].as_u64()), (Some(40), Some(0)));
/// ```
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Auto {
    nsga: Nsga2,
    ego: Ego,
    population: usize,
    reference: Vec<f64>,
    /// The feasible non-dominated objective vectors so far, and their hypervolume.
    front: Vec<Vec<f64>>,
    hypervolume: f64,
    told: usize,
    /// What the last ask came from (None: the initial design) and its modelled cost.
    asked: Option<(Arm, f64)>,
    open: Option<Open>,
    /// The search that leads (None until each was tried once).
    leader: Option<Arm>,
    /// The leader's modelled cost since the other search was last tried, and the cost after
    /// which it is tried again [predictions].
    since_probe: f64,
    probe_after: f64,
    record: Portfolio,
}

impl Auto {
    pub fn new(c: &Config) -> Auto {
        let mut ego = Ego::new(c);
        ego.regrow = 2.0;
        ego.optimised_initial = false;
        let objectives = c.objectives;
        Auto {
            nsga: Nsga2::new(c.population, c.bounds.clone(), &c.operators),
            ego,
            population: c.population,
            reference: c
                .reference
                .clone()
                .filter(|r| r.len() == objectives)
                .unwrap_or_else(|| vec![1.1; objectives]),
            front: Vec::new(),
            hypervolume: 0.0,
            told: 0,
            asked: None,
            open: None,
            leader: None,
            since_probe: 0.0,
            probe_after: 0.0,
            record: Portfolio::default(),
        }
    }

    /// The ratio the decisions use: the given or measured one (the evolutionary search
    /// alone until there is one).
    fn ratio(&self) -> Option<f64> {
        self.record.cost_ratio
    }

    fn fix_ratio(&mut self, ratio: f64) {
        let ratio = rounded_ratio(ratio);
        self.record.cost_ratio = Some(ratio);
        self.record.surrogate_allowed = ratio >= MIN_RATIO;
        // The acquisition searches harder the more an evaluation costs: 10 generations per
        // batch design and one more per 64 of the ratio, the full 30 from a ratio of 1,280.
        let generations = (10.0 + ratio / 64.0).clamp(10.0, super::ego::SEARCH_GENERATIONS as f64);
        self.ego.generations = generations as usize;
        self.record.search_generations = self.ego.generations;
        self.probe_after = PROBE_EVERY * self.generation_cost();
        // The models lead first: they are cheapest, and gain most, while the data is small.
        self.leader = self.record.surrogate_allowed.then_some(Arm::Surrogate);
    }

    /// A generation's modelled cost [predictions].
    fn generation_cost(&self) -> f64 {
        self.population as f64 * self.ratio().unwrap_or(1.0)
    }

    /// An EGO iteration's modelled cost [predictions] for `b` designs: the evaluations,
    /// the acquisition's predictions (a prediction grows as the training points to the
    /// power 1.2), a hyperparameter search (as their square) and the fits with the
    /// hyperparameters as they are, the iteration's own and the believer's (as their
    /// power 2.4); the factors are docs/auto.md's measurements.
    fn iteration_cost(&self, b: usize, may_search: bool) -> f64 {
        let ratio = self.ratio().unwrap_or(1.0);
        let n = self.told.min(MAX_TRAIN) as f64 / UNIT_POINTS as f64;
        let models = self.ego.models() as f64;
        let predictions = self.ego.predictions_per_iteration(b) as f64 * models * n.powf(1.2);
        let search = if self.ego.will_search(may_search) {
            32_000.0 * models * n * n
        } else {
            0.0
        };
        let refits = (b + 1) as f64 * models * 145.0 * n.powf(2.4);
        b as f64 * ratio + predictions + search + refits
    }

    /// The rate of `arm` over its last [`WINDOW`] rounds: hypervolume per prediction.
    fn rate(&self, arm: Arm) -> Option<f64> {
        let rounds: Vec<&Round> = self
            .record
            .rounds
            .iter()
            .rev()
            .filter(|r| r.arm == arm)
            .take(WINDOW)
            .collect();
        if rounds.is_empty() {
            return None;
        }
        let cost: f64 = rounds.iter().map(|r| r.cost).sum();
        let gain: f64 = rounds.iter().map(|r| r.gain).sum();
        Some(gain / cost.max(1e-300))
    }

    /// Whether the round under way goes on: a surrogate round until it cost a generation.
    fn continues(&self) -> bool {
        matches!(&self.open, Some(o) if o.arm == Arm::Surrogate && o.cost < self.generation_cost())
    }

    /// The search of the next round, and whether it is a trial (the round before closed).
    fn choose(&self) -> (Arm, bool) {
        if self.ratio().is_none() || !self.record.surrogate_allowed {
            return (Arm::Evolution, false);
        }
        // The surrogate leads from the start; the other is tried after the leader spent
        // `probe_after`.
        match self.leader {
            None => (Arm::Evolution, false),
            Some(leader) if self.since_probe >= self.probe_after => (leader.other(), true),
            Some(leader) => (leader, false),
        }
    }

    /// Closes the round under way. A trial is compared with the leader's rate over its
    /// rounds before it (both measured at about the same point of the run, so that the
    /// falling gains of a converging run do not favour the search measured earlier): the
    /// faster becomes the leader, and the next trial comes after `PROBE_EVERY`
    /// generations' cost, or twice the last wait when the trial lost.
    fn close(&mut self) {
        let Some(o) = self.open.take() else {
            return;
        };
        let before = self.rate(o.arm.other());
        self.record.rounds.push(Round {
            evaluations: o.evaluations,
            arm: o.arm,
            probe: o.probe,
            designs: o.designs,
            cost: o.cost,
            gain: o.gain,
        });
        if !o.probe {
            self.since_probe += o.cost;
            return;
        }
        let Some(other) = before else {
            // Nothing to compare with (a trial before the leader ran cannot happen).
            return;
        };
        let rate = o.gain / o.cost.max(1e-300);
        let won = rate > other;
        let base = PROBE_EVERY * self.generation_cost();
        self.probe_after = if won || self.leader.is_none() {
            base
        } else {
            (2.0 * self.probe_after).max(base)
        };
        self.leader = Some(if won { o.arm } else { o.arm.other() });
        self.since_probe = 0.0;
    }

    fn update_front(&mut self, evaluated: &[Individual]) -> f64 {
        for i in evaluated.iter().filter(|i| i.feasible()) {
            if i.f.iter().any(|v| !v.is_finite())
                || self.front.iter().any(|p| dominates(p, &i.f) || *p == i.f)
            {
                continue;
            }
            self.front.retain(|p| !dominates(&i.f, p));
            self.front.push(i.f.clone());
        }
        let before = self.hypervolume;
        self.hypervolume = hypervolume(&self.front, &self.reference);
        self.hypervolume - before
    }
}

impl Optimiser for Auto {
    fn name(&self) -> &'static str {
        REGISTRATION.name
    }

    fn ask(&mut self, rng: &mut ChaCha8Rng, n: usize, seeds: &[Vec<f64>]) -> Vec<Vec<f64>> {
        if self.told == 0 {
            // The initial design, EGO's size: a Latin hypercube of --pop designs, at most 10
            // per variable, seeds first, that both searches start from (a classic one: the
            // optimised one costs more than a whole run of a cheap problem).
            self.asked = None;
            return self.ego.initial(rng, self.ego.initial.min(n), seeds);
        }
        if let Some(ratio) = self.ratio().filter(|_| !self.record.surrogate_allowed) {
            let designs = self.nsga.ask(rng, n, seeds);
            self.asked = Some((Arm::Evolution, designs.len() as f64 * ratio));
            return designs;
        }
        if !self.continues() {
            self.close();
            let (arm, probe) = self.choose();
            self.open = Some(Open {
                arm,
                probe,
                evaluations: self.told,
                designs: 0,
                cost: 0.0,
                gain: 0.0,
            });
        }
        let (arm, probe) = self
            .open
            .as_ref()
            .map_or((Arm::Evolution, false), |o| (o.arm, o.probe));
        let (designs, cost) = match arm {
            Arm::Evolution => {
                let d = self.nsga.ask(rng, n, seeds);
                let cost = d.len() as f64 * self.ratio().unwrap_or(1.0);
                (d, cost)
            }
            Arm::Surrogate => {
                let b = self.ego.batch.min(n);
                // A trial, and the leader's first round after the other's, reuse the
                // hyperparameters: they measure what the models give, not what searching
                // them again costs; a leading surrogate searches them as EGO does.
                let last = self.record.rounds.last().map(|r| r.arm);
                let may_search = !probe && last == Some(Arm::Surrogate);
                let cost = self.iteration_cost(b, may_search);
                (self.ego.next_batch(rng, b, may_search), cost)
            }
        };
        self.asked = Some((arm, cost));
        designs
    }

    fn tell(&mut self, evaluated: Vec<Individual>) {
        self.told += evaluated.len();
        if self.ratio().is_some() && !self.record.surrogate_allowed {
            // NSGA-II alone, to the end: nothing to weigh, and no models to feed.
            if let Some((_, cost)) = self.asked.take() {
                self.record.evolution_designs += evaluated.len();
                self.record.evolution_cost += cost;
            }
            self.nsga.tell(evaluated);
            return;
        }
        let gain = self.update_front(&evaluated);
        self.nsga.tell(evaluated.clone());
        Optimiser::tell(&mut self.ego, evaluated.clone());
        // The models see at most MAX_TRAIN designs; the rest need not be kept.
        if self.ego.evaluated.len() > 2 * MAX_TRAIN {
            self.ego.keep_at_most(MAX_TRAIN * 3 / 2);
        }
        let Some((arm, cost)) = self.asked.take() else {
            return;
        };
        match arm {
            Arm::Evolution => {
                self.record.evolution_designs += evaluated.len();
                self.record.evolution_cost += cost;
            }
            Arm::Surrogate => {
                self.record.surrogate_designs += evaluated.len();
                self.record.surrogate_cost += cost;
            }
        }
        if let Some(o) = &mut self.open {
            o.designs += evaluated.len();
            o.cost += cost;
            o.gain += gain;
            if o.arm == Arm::Evolution {
                self.close();
            }
        }
    }

    fn population(&self) -> Vec<Individual> {
        self.nsga.population.clone()
    }

    fn save(&self) -> Result<Vec<u8>> {
        encode(self)
    }

    fn diagnostics(&self) -> Diagnostics {
        let mut d = Optimiser::diagnostics(&self.ego);
        d.summary.insert(
            "portfolio".into(),
            serde_json::to_value(&self.record).unwrap_or_default(),
        );
        d.cost_ratio = self.record.cost_ratio;
        d
    }

    fn batch(&self) -> Option<usize> {
        Some(self.ego.batch)
    }

    fn set_threads(&mut self, threads: usize) {
        Optimiser::set_threads(&mut self.ego, threads)
    }

    fn wants_costs(&self) -> bool {
        self.record.cost_ratio.is_none()
    }

    fn set_costs(&mut self, costs: Costs) {
        match costs {
            Costs::Ratio(r) => self.fix_ratio(r),
            Costs::Measured { evaluation_seconds } => {
                let e = evaluation_seconds.max(1e-9);
                self.record.evaluation_seconds = Some(e);
                if e < CHEAP_EVALUATION {
                    // Not worth timing the models: the ratio is taken against a typical
                    // prediction of 6 us, and below MIN_RATIO whatever it is.
                    self.fix_ratio((e / 6e-6).min(MIN_RATIO / 2.0));
                } else {
                    let p = super::ego::prediction_seconds(self.ego.bounds.len());
                    self.record.prediction_seconds = Some(p);
                    self.fix_ratio(e / p);
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn config() -> Config {
        Config {
            population: 10,
            bounds: vec![(0.0, 1.0); 2],
            objectives: 2,
            operators: super::super::DEFAULT_OPERATORS,
            partitions: None,
            batch: Some(2),
            reference: Some(vec![1.1, 1.1]),
        }
    }

    #[test]
    fn the_ratio_is_a_power_of_two_and_sets_the_search_effort() {
        let mut a = Auto::new(&config());
        // The nearest power of two on a log scale: 2^11.55 -> 2^12.
        a.set_costs(Costs::Ratio(3000.0));
        assert_eq!(a.record.cost_ratio, Some(4096.0));
        assert_eq!(a.ego.generations, 30);
        a.set_costs(Costs::Ratio(40.0));
        assert_eq!(a.record.cost_ratio, Some(32.0));
        assert_eq!(a.ego.generations, 10);
        assert!(a.record.surrogate_allowed);
        a.set_costs(Costs::Ratio(2.0));
        assert!(!a.record.surrogate_allowed);
    }
}

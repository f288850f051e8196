//! Multi-objective genetic algorithms in ask/tell form, so that evaluation (parallel,
//! isolated, distributed) and checkpointing stay outside them.

pub mod gamultiobj;
pub mod nsga2;
pub mod operators;

use crate::pareto::Individual;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

/// The algorithms on offer, with all their state (serialisable for checkpoints).
#[derive(Clone, Debug, Serialize, Deserialize)]
pub enum Algorithm {
    Nsga2(nsga2::Nsga2),
    GaMultiObj(gamultiobj::GaMultiObj),
}

impl Algorithm {
    /// Designs to evaluate next (at most `n`).
    pub fn ask(&mut self, rng: &mut ChaCha8Rng, n: usize, seeds: &[Vec<f64>]) -> Vec<Vec<f64>> {
        match self {
            Algorithm::Nsga2(a) => a.ask(rng, n, seeds),
            Algorithm::GaMultiObj(a) => a.ask(rng, n, seeds),
        }
    }

    /// Takes the evaluated designs, in the order they were asked for.
    pub fn tell(&mut self, evaluated: Vec<Individual>) {
        match self {
            Algorithm::Nsga2(a) => a.tell(evaluated),
            Algorithm::GaMultiObj(a) => a.tell(evaluated),
        }
    }

    pub fn population(&self) -> Vec<Individual> {
        match self {
            Algorithm::Nsga2(a) => a.population.clone(),
            Algorithm::GaMultiObj(a) => a.subpopulations.concat(),
        }
    }

    pub fn name(&self) -> &'static str {
        match self {
            Algorithm::Nsga2(_) => "nsga2",
            Algorithm::GaMultiObj(_) => "gamultiobj",
        }
    }
}

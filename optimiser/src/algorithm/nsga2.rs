//! NSGA-II (Deb et al. 2002): fast non-dominated sorting, crowding distance, binary
//! tournament, bounded SBX crossover and polynomial mutation, feasibility-first constraint
//! handling, elitist (mu + lambda) survival.

use super::operators::{offspring, random_design, rank_and_crowd, TournamentPool};
use super::{decode, encode, Config, Operators, Optimiser, Registration};
use crate::pareto::Individual;
use anyhow::Result;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

pub const REGISTRATION: Registration = Registration {
    name: "nsga2",
    operators: super::DEFAULT_OPERATORS,
    summary: "NSGA-II (Deb et al. 2002): SBX, polynomial mutation, crowding distance",
    build: |c: &Config| {
        Ok(Box::new(Nsga2::new(
            c.population,
            c.bounds.clone(),
            &c.operators,
        )))
    },
    restore: |b: &[u8]| Ok(Box::new(decode::<Nsga2>(b)?)),
};

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Nsga2 {
    pub pop_size: usize,
    pub bounds: Vec<(f64, f64)>,
    pub eta_crossover: f64,
    pub prob_crossover: f64,
    pub eta_mutation: f64,
    /// Per-variable mutation probability (1/n by default).
    pub prob_mutation: f64,
    pub population: Vec<Individual>,
    rank: Vec<usize>,
    crowd: Vec<f64>,
}

impl Nsga2 {
    /// With the operators given (defaults: `DEFAULT_OPERATORS`; mutation probability 1/n
    /// per variable unless set).
    pub fn new(pop_size: usize, bounds: Vec<(f64, f64)>, o: &Operators) -> Nsga2 {
        let n = bounds.len().max(1) as f64;
        Nsga2 {
            pop_size,
            bounds,
            eta_crossover: o.eta_crossover,
            prob_crossover: o.prob_crossover,
            eta_mutation: o.eta_mutation,
            prob_mutation: o.prob_mutation.unwrap_or(1.0 / n),
            population: vec![],
            rank: vec![],
            crowd: vec![],
        }
    }

    pub fn ask(&mut self, rng: &mut ChaCha8Rng, n: usize, seeds: &[Vec<f64>]) -> Vec<Vec<f64>> {
        let want = n.min(self.pop_size);
        if self.population.is_empty() {
            let mut out: Vec<Vec<f64>> = seeds.iter().take(want).cloned().collect();
            while out.len() < want {
                out.push(random_design(rng, &self.bounds));
            }
            return out;
        }
        let mut pool = TournamentPool::default();
        let ops = Operators {
            eta_crossover: self.eta_crossover,
            eta_mutation: self.eta_mutation,
            prob_crossover: self.prob_crossover,
            prob_mutation: Some(self.prob_mutation),
        };
        let (rank, crowd) = (&self.rank, &self.crowd);
        offspring(rng, &self.population, &self.bounds, &ops, want, |r| {
            pool.pick(r, rank, crowd)
        })
    }

    pub fn tell(&mut self, evaluated: Vec<Individual>) {
        let mut combined = std::mem::take(&mut self.population);
        combined.extend(evaluated);
        self.population = super::survival::truncate(combined, self.pop_size, None);
        let (rank, crowd) = rank_and_crowd(&self.population);
        self.rank = rank;
        self.crowd = crowd;
    }
}

impl Optimiser for Nsga2 {
    fn name(&self) -> &'static str {
        REGISTRATION.name
    }
    fn ask(&mut self, rng: &mut ChaCha8Rng, n: usize, seeds: &[Vec<f64>]) -> Vec<Vec<f64>> {
        Nsga2::ask(self, rng, n, seeds)
    }
    fn tell(&mut self, evaluated: Vec<Individual>) {
        Nsga2::tell(self, evaluated)
    }
    fn population(&self) -> Vec<Individual> {
        self.population.clone()
    }
    fn save(&self) -> Result<Vec<u8>> {
        encode(self)
    }
}

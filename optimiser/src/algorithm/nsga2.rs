//! NSGA-II (Deb et al. 2002): fast non-dominated sorting, crowding distance, binary
//! tournament, bounded SBX crossover and polynomial mutation, feasibility-first constraint
//! handling, elitist (mu + lambda) survival.

use super::operators::{polynomial_mutation, random_design, rank_and_crowd, sbx, TournamentPool};
use crate::pareto::Individual;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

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
    /// Defaults: SBX with distribution index 5 and probability 0.9, polynomial mutation with
    /// index 10 and probability 1/n per variable. The indices are lower (more exploratory)
    /// than the customary 15 and 20; with them the median hypervolume on ZDT1-3 and DTLZ2 at
    /// 6,000 evaluations beats pymoo's defaults (benches/quality/results.md).
    pub fn new(pop_size: usize, bounds: Vec<(f64, f64)>) -> Nsga2 {
        let n = bounds.len().max(1) as f64;
        Nsga2 {
            pop_size,
            bounds,
            eta_crossover: 5.0,
            prob_crossover: 0.9,
            eta_mutation: 10.0,
            prob_mutation: 1.0 / n,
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
        let mut out: Vec<Vec<f64>> = Vec::with_capacity(want);
        let mut pool = TournamentPool::default();
        let mut attempts = 0;
        while out.len() < want {
            let a = pool.pick(rng, &self.rank, &self.crowd);
            let b = pool.pick(rng, &self.rank, &self.crowd);
            let (mut c1, mut c2) = sbx(
                rng,
                &self.population[a].x,
                &self.population[b].x,
                &self.bounds,
                self.eta_crossover,
                self.prob_crossover,
            );
            polynomial_mutation(
                rng,
                &mut c1,
                &self.bounds,
                self.eta_mutation,
                self.prob_mutation,
            );
            polynomial_mutation(
                rng,
                &mut c2,
                &self.bounds,
                self.eta_mutation,
                self.prob_mutation,
            );
            for c in [c1, c2] {
                // Duplicates of parents or of earlier children waste evaluations: retry them
                // (a bounded number of times, so tiny search spaces still terminate).
                let duplicate = self.population.iter().any(|p| p.x == c) || out.contains(&c);
                attempts += 1;
                if out.len() < want && (!duplicate || attempts > 20 * want) {
                    out.push(c);
                }
            }
        }
        out
    }

    pub fn tell(&mut self, evaluated: Vec<Individual>) {
        let mut combined = std::mem::take(&mut self.population);
        combined.extend(evaluated);
        self.population = survive(combined, self.pop_size);
        let (rank, crowd) = rank_and_crowd(&self.population);
        self.rank = rank;
        self.crowd = crowd;
    }
}

/// Elitist survival: whole fronts in order, the last partial front by crowding distance.
pub fn survive(combined: Vec<Individual>, n: usize) -> Vec<Individual> {
    if combined.len() <= n {
        return combined;
    }
    let fronts = crate::pareto::non_dominated_sort(&combined);
    let mut chosen: Vec<usize> = Vec::with_capacity(n);
    for front in fronts {
        if chosen.len() + front.len() <= n {
            chosen.extend(&front);
            continue;
        }
        let cd = crate::pareto::crowding_distance(&combined, &front);
        let mut order: Vec<usize> = (0..front.len()).collect();
        order.sort_by(|&a, &b| {
            cd[b]
                .total_cmp(&cd[a])
                .then(combined[front[a]].id.cmp(&combined[front[b]].id))
        });
        for k in order.into_iter().take(n - chosen.len()) {
            chosen.push(front[k]);
        }
        break;
    }
    let mut slots: Vec<Option<Individual>> = combined.into_iter().map(Some).collect();
    chosen
        .into_iter()
        .map(|i| slots[i].take().expect("chosen once"))
        .collect()
}

//! The settings the paper used (MATLAB's gamultiobj, a controlled-elitist NSGA-II variant):
//! Pareto fraction 0.35, crossover fraction 0.8 with intermediate crossover, adaptive feasible
//! mutation for the other children, binary tournament, and forward migration of a fraction
//! 0.2 between subpopulations every 20 generations.

use super::operators::{
    adaptive_feasible, intermediate, random_design, rank_and_crowd, tournament,
};
use crate::pareto::{crowding_distance, hypervolume_2d, non_dominated_sort, Individual};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct GaMultiObj {
    pub sub_size: usize,
    pub bounds: Vec<(f64, f64)>,
    pub pareto_fraction: f64,
    pub crossover_fraction: f64,
    pub migration_fraction: f64,
    pub migration_interval: u64,
    pub crossover_ratio: f64,
    pub subpopulations: Vec<Vec<Individual>>,
    /// Mutation step (fraction of the bound range) and last front quality, per subpopulation.
    pub step: Vec<f64>,
    pub quality: Vec<f64>,
    pub generation: u64,
    /// How many of the last asked designs belong to each subpopulation.
    pending: Vec<usize>,
}

impl GaMultiObj {
    pub fn new(pop_size: usize, bounds: Vec<(f64, f64)>) -> GaMultiObj {
        let subs = if pop_size >= 20 { 2 } else { 1 };
        GaMultiObj {
            sub_size: pop_size / subs,
            bounds,
            pareto_fraction: 0.35,
            crossover_fraction: 0.8,
            migration_fraction: 0.2,
            migration_interval: 20,
            crossover_ratio: 1.0,
            subpopulations: vec![Vec::new(); subs],
            step: vec![1.0; subs],
            quality: vec![f64::NEG_INFINITY; subs],
            generation: 0,
            pending: vec![],
        }
    }

    fn children(&self, rng: &mut ChaCha8Rng, sub: usize, n: usize) -> Vec<Vec<f64>> {
        let pop = &self.subpopulations[sub];
        let (rank, crowd) = rank_and_crowd(pop);
        let n_cross = (self.crossover_fraction * n as f64).round() as usize;
        let mut out = Vec::with_capacity(n);
        for k in 0..n {
            let a = tournament(rng, &rank, &crowd);
            if k < n_cross {
                let b = tournament(rng, &rank, &crowd);
                out.push(intermediate(
                    rng,
                    &pop[a].x,
                    &pop[b].x,
                    self.crossover_ratio,
                ));
            } else {
                out.push(adaptive_feasible(
                    rng,
                    &pop[a].x,
                    &self.bounds,
                    self.step[sub],
                ));
            }
        }
        out
    }

    pub fn ask(&mut self, rng: &mut ChaCha8Rng, n: usize, seeds: &[Vec<f64>]) -> Vec<Vec<f64>> {
        let subs = self.subpopulations.len();
        let total = n.min(self.sub_size * subs);
        let mut counts = vec![total / subs; subs];
        for c in counts.iter_mut().take(total % subs) {
            *c += 1;
        }
        let mut out = Vec::with_capacity(total);
        let mut seeds = seeds.iter();
        for (s, &c) in counts.iter().enumerate() {
            if self.subpopulations[s].is_empty() {
                for _ in 0..c {
                    out.push(
                        seeds
                            .next()
                            .cloned()
                            .unwrap_or_else(|| random_design(rng, &self.bounds)),
                    );
                }
            } else {
                out.extend(self.children(rng, s, c));
            }
        }
        self.pending = counts;
        out
    }

    /// Controlled elitism: at most `pareto_fraction` of the places go to the first front.
    fn select(&self, combined: Vec<Individual>) -> Vec<Individual> {
        let n = self.sub_size;
        if combined.len() <= n {
            return combined;
        }
        let fronts = non_dominated_sort(&combined);
        let by_crowding = |front: &[usize]| {
            let cd = crowding_distance(&combined, front);
            let mut order: Vec<usize> = (0..front.len()).collect();
            order.sort_by(|&a, &b| {
                cd[b]
                    .total_cmp(&cd[a])
                    .then(combined[front[a]].id.cmp(&combined[front[b]].id))
            });
            order.into_iter().map(|k| front[k]).collect::<Vec<usize>>()
        };
        let limit = ((self.pareto_fraction * n as f64).ceil() as usize).max(1);
        let first = by_crowding(&fronts[0]);
        let mut chosen: Vec<usize> = first.iter().copied().take(limit).collect();
        for front in fronts.iter().skip(1) {
            if chosen.len() >= n {
                break;
            }
            for i in by_crowding(front).into_iter().take(n - chosen.len()) {
                chosen.push(i);
            }
        }
        // Too few dominated designs: top up with the rest of the first front.
        for &i in first.iter().skip(limit) {
            if chosen.len() >= n {
                break;
            }
            chosen.push(i);
        }
        let mut slots: Vec<Option<Individual>> = combined.into_iter().map(Some).collect();
        chosen
            .into_iter()
            .map(|i| slots[i].take().expect("chosen once"))
            .collect()
    }

    fn front_quality(pop: &[Individual]) -> f64 {
        let pts: Vec<[f64; 2]> = pop
            .iter()
            .filter(|i| i.feasible() && i.f.len() == 2)
            .map(|i| [i.f[0], i.f[1]])
            .collect();
        if pts.is_empty() {
            return f64::NEG_INFINITY;
        }
        let worst = pts.iter().fold([f64::NEG_INFINITY; 2], |m, p| {
            [m[0].max(p[0]), m[1].max(p[1])]
        });
        hypervolume_2d(&pts, [worst[0] + 1.0, worst[1] + 1.0])
    }

    pub fn tell(&mut self, evaluated: Vec<Individual>) {
        let mut it = evaluated.into_iter();
        for s in 0..self.subpopulations.len() {
            let take: Vec<Individual> = it
                .by_ref()
                .take(self.pending.get(s).copied().unwrap_or(0))
                .collect();
            let newest = take.iter().map(|i| i.id).max();
            let mut combined = std::mem::take(&mut self.subpopulations[s]);
            combined.extend(take);
            self.subpopulations[s] = self.select(combined);
            // Adaptive step: grow it while this generation's children reach the first front,
            // shrink it when none does.
            let (rank, _) = rank_and_crowd(&self.subpopulations[s]);
            let oldest_new = newest.map(|n| n + 1 - self.pending[s] as u64);
            let success = self.subpopulations[s]
                .iter()
                .zip(&rank)
                .any(|(i, &r)| r == 0 && oldest_new.is_some_and(|o| i.id >= o));
            self.step[s] = if success {
                (self.step[s] * 2.0).min(1.0)
            } else {
                (self.step[s] * 0.5).max(1e-3)
            };
            self.quality[s] = Self::front_quality(&self.subpopulations[s]);
        }
        self.generation += 1;
        if self.subpopulations.len() > 1 && self.generation % self.migration_interval == 0 {
            self.migrate();
        }
    }

    /// Forward migration: the best of subpopulation k replace the worst of k + 1.
    fn migrate(&mut self) {
        let subs = self.subpopulations.len();
        let n_mig = ((self.migration_fraction * self.sub_size as f64).round() as usize).max(1);
        let mut emigrants = Vec::new();
        for s in 0..subs {
            let pop = &self.subpopulations[s];
            let (rank, crowd) = rank_and_crowd(pop);
            let mut order: Vec<usize> = (0..pop.len()).collect();
            order.sort_by(|&a, &b| {
                rank[a]
                    .cmp(&rank[b])
                    .then(crowd[b].total_cmp(&crowd[a]))
                    .then(a.cmp(&b))
            });
            emigrants.push(
                order
                    .iter()
                    .take(n_mig)
                    .map(|&i| pop[i].clone())
                    .collect::<Vec<_>>(),
            );
        }
        for s in 0..subs {
            let to = (s + 1) % subs;
            let pop = &mut self.subpopulations[to];
            let (rank, crowd) = rank_and_crowd(pop);
            let mut order: Vec<usize> = (0..pop.len()).collect();
            order.sort_by(|&a, &b| {
                rank[b]
                    .cmp(&rank[a])
                    .then(crowd[a].total_cmp(&crowd[b]))
                    .then(a.cmp(&b))
            });
            for (slot, ind) in order.into_iter().zip(emigrants[s].iter()) {
                pop[slot] = ind.clone();
            }
        }
    }
}

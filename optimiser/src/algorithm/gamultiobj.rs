//! The settings the paper used (MATLAB's gamultiobj, a controlled-elitist NSGA-II variant):
//! Pareto fraction 0.35, crossover fraction 0.8 with intermediate crossover, adaptive feasible
//! mutation for the other children, binary tournament, and forward migration of a fraction
//! 0.2 between subpopulations every 20 generations.

use super::operators::{
    adaptive_feasible, intermediate, random_design, rank_and_crowd, tournament,
};
use super::{decode, encode, Config, Optimiser, Registration};
use crate::pareto::{hypervolume, Individual};
use anyhow::Result;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

pub const REGISTRATION: Registration = Registration {
    name: "gamultiobj",
    operators: super::DEFAULT_OPERATORS,
    summary: "the paper's MATLAB gamultiobj settings (controlled elitism, migration)",
    build: |c: &Config| Ok(Box::new(GaMultiObj::new(c.population, c.bounds.clone()))),
    restore: |b: &[u8]| Ok(Box::new(decode::<GaMultiObj>(b)?)),
};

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
        let limit = ((self.pareto_fraction * self.sub_size as f64).ceil() as usize).max(1);
        super::survival::truncate(combined, self.sub_size, Some(limit))
    }

    fn front_quality(pop: &[Individual]) -> f64 {
        let pts: Vec<Vec<f64>> = pop
            .iter()
            .filter(|i| i.feasible())
            .map(|i| i.f.clone())
            .collect();
        let Some(m) = pts.first().map(Vec::len) else {
            return f64::NEG_INFINITY;
        };
        let worst: Vec<f64> = (0..m)
            .map(|k| pts.iter().map(|p| p[k]).fold(f64::NEG_INFINITY, f64::max) + 1.0)
            .collect();
        hypervolume(&pts, &worst)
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
            let order = by_rank_and_crowding(pop, false);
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
            let order = by_rank_and_crowding(pop, true);
            for (slot, ind) in order.into_iter().zip(emigrants[s].iter()) {
                pop[slot] = ind.clone();
            }
        }
    }
}

/// The members' indices best first (lower rank, then the larger crowding distance), or
/// worst first; ties go to the lower index either way.
fn by_rank_and_crowding(pop: &[Individual], worst_first: bool) -> Vec<usize> {
    let (rank, crowd) = rank_and_crowd(pop);
    let mut order: Vec<usize> = (0..pop.len()).collect();
    order.sort_by(|&a, &b| {
        let better = rank[a].cmp(&rank[b]).then(crowd[b].total_cmp(&crowd[a]));
        let key = if worst_first {
            better.reverse()
        } else {
            better
        };
        key.then(a.cmp(&b))
    });
    order
}

impl Optimiser for GaMultiObj {
    fn name(&self) -> &'static str {
        REGISTRATION.name
    }
    fn ask(&mut self, rng: &mut ChaCha8Rng, n: usize, seeds: &[Vec<f64>]) -> Vec<Vec<f64>> {
        GaMultiObj::ask(self, rng, n, seeds)
    }
    fn tell(&mut self, evaluated: Vec<Individual>) {
        GaMultiObj::tell(self, evaluated)
    }
    fn population(&self) -> Vec<Individual> {
        self.subpopulations.concat()
    }
    fn save(&self) -> Result<Vec<u8>> {
        encode(self)
    }
}

/// gamultiobj's documented behaviour (MATLAB's "gamultiobj Algorithm" and option pages),
/// checked on hand-built populations.
#[cfg(test)]
mod tests {
    use super::*;
    use crate::algorithm::operators::intermediate;
    use rand::SeedableRng;

    fn ind(id: u64, x: Vec<f64>, f: [f64; 2]) -> Individual {
        Individual {
            x,
            f: f.to_vec(),
            raw: vec![],
            violation: 0.0,
            failure: None,
            id,
        }
    }

    fn first_front_count(pop: &[Individual]) -> usize {
        let (rank, _) = rank_and_crowd(pop);
        rank.iter().filter(|&&r| r == 0).count()
    }

    #[test]
    fn the_pareto_fraction_caps_the_first_front() {
        // sub_size 10: at most ceil(0.35 * 10) = 4 places for the first front while the
        // higher fronts can fill the rest.
        let g = GaMultiObj::new(10, vec![(0.0, 1.0)]);
        assert_eq!(g.subpopulations.len(), 1);
        let mut combined: Vec<Individual> = (0..10)
            .map(|i| ind(i, vec![0.5], [i as f64, 9.0 - i as f64]))
            .collect();
        combined.extend((10..20).map(|i| ind(i, vec![0.5], [20.0 + i as f64, 20.0 + i as f64])));
        let chosen = g.select(combined.clone());
        assert_eq!(chosen.len(), 10);
        let first = chosen.iter().filter(|i| i.id < 10).count();
        assert_eq!(first, 4, "first-front members kept");
        // The front's extremes (infinite crowding distance) are among the kept four.
        assert!(chosen.iter().any(|i| i.id == 0) && chosen.iter().any(|i| i.id == 9));
        // With too few dominated designs the first front tops the population up.
        let few: Vec<Individual> = combined[..13].to_vec();
        let chosen = g.select(few);
        assert_eq!(chosen.len(), 10);
        assert_eq!(chosen.iter().filter(|i| i.id < 10).count(), 7);
        // A fraction of 1 is plain NSGA-II elitism: the first front alone.
        let mut all = g.clone();
        all.pareto_fraction = 1.0;
        assert_eq!(first_front_count(&all.select(combined)), 10);
    }

    #[test]
    fn the_crossover_fraction_makes_eight_of_ten_children_by_crossover() {
        // Identical parents: intermediate crossover reproduces them exactly, mutation
        // moves away; so the children equal to the parent are the crossover children.
        let mut g = GaMultiObj::new(10, vec![(0.0, 1.0), (0.0, 1.0)]);
        g.subpopulations[0] = (0..10)
            .map(|i| ind(i, vec![0.5, 0.5], [i as f64, 9.0 - i as f64]))
            .collect();
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        for n in [10usize, 5, 20] {
            let kids = g.children(&mut rng, 0, n);
            let same: Vec<bool> = kids.iter().map(|k| k == &vec![0.5, 0.5]).collect();
            let expect = (0.8 * n as f64).round() as usize;
            assert_eq!(same.iter().filter(|&&s| s).count(), expect, "n = {n}");
            assert!(
                same[..expect].iter().all(|&s| s),
                "crossover children come first"
            );
        }
    }

    #[test]
    fn intermediate_crossover_follows_matlabs_formula() {
        // child = parent1 + rand * Ratio * (parent2 - parent1), a random number per variable.
        let (p1, p2) = ([0.2, 0.9, 0.5], [0.6, 0.1, 0.5]);
        let mut rng = ChaCha8Rng::seed_from_u64(9);
        for ratio in [1.0, 0.5] {
            let n = 20_000;
            let mut mean = [0.0; 3];
            let mut lo = [f64::INFINITY; 3];
            let mut hi = [f64::NEG_INFINITY; 3];
            let mut independent = 0;
            for _ in 0..n {
                let c = intermediate(&mut rng, &p1, &p2, ratio);
                let r: Vec<f64> = (0..2)
                    .map(|k| (c[k] - p1[k]) / (ratio * (p2[k] - p1[k])))
                    .collect();
                if (r[0] - r[1]).abs() > 1e-9 {
                    independent += 1;
                }
                for k in 0..3 {
                    mean[k] += c[k] / n as f64;
                    lo[k] = lo[k].min(c[k]);
                    hi[k] = hi[k].max(c[k]);
                }
                assert_eq!(c[2], 0.5, "equal parents give the parent");
            }
            for k in 0..2 {
                let end = p1[k] + ratio * (p2[k] - p1[k]);
                let (a, b) = (p1[k].min(end), p1[k].max(end));
                assert!(
                    lo[k] >= a - 1e-12 && hi[k] <= b + 1e-12,
                    "inside the segment"
                );
                assert!(
                    (lo[k] - a).abs() < 1e-3 && (hi[k] - b).abs() < 1e-3,
                    "fills it"
                );
                let m = p1[k] + 0.5 * ratio * (p2[k] - p1[k]);
                assert!(
                    (mean[k] - m).abs() < 0.01,
                    "uniform rand: mean {} vs {m}",
                    mean[k]
                );
            }
            assert!(independent > n * 9 / 10, "one random number per variable");
        }
    }

    /// Two subpopulations of 10 with ids 0..10 and 100..110, each a front (i, 9 - i) in
    /// its own objective range plus dominated members.
    fn two_islands() -> GaMultiObj {
        let mut g = GaMultiObj::new(20, vec![(0.0, 1.0)]);
        assert_eq!(g.subpopulations.len(), 2);
        assert_eq!(g.sub_size, 10);
        for (s, base) in [(0usize, 0u64), (1, 100)] {
            g.subpopulations[s] = (0..10)
                .map(|i| {
                    let f = if i < 5 {
                        [i as f64, 4.0 - i as f64]
                    } else {
                        [10.0 + i as f64, 10.0 + i as f64]
                    };
                    ind(base + i, vec![(base + i) as f64 / 1000.0], f)
                })
                .collect();
        }
        g
    }

    fn ids(pop: &[Individual]) -> Vec<u64> {
        let mut v: Vec<u64> = pop.iter().map(|i| i.id).collect();
        v.sort();
        v
    }

    #[test]
    fn migration_moves_the_best_fifth_forward_and_replaces_the_worst() {
        let mut g = two_islands();
        g.migrate();
        // round(0.2 * 10) = 2 migrants: the front's two extremes (infinite crowding) of
        // each island replace the two worst (highest rank, then least crowded) of the next;
        // with two islands "forward" wraps, so island 1 also sends to island 0.
        assert_eq!(
            ids(&g.subpopulations[1]),
            vec![0, 4, 100, 101, 102, 103, 104, 105, 106, 107]
        );
        assert_eq!(
            ids(&g.subpopulations[0]),
            vec![0, 1, 2, 3, 4, 5, 6, 7, 100, 104]
        );
    }

    #[test]
    fn migration_happens_every_twentieth_generation_only() {
        let mut g = two_islands();
        let mut rng = ChaCha8Rng::seed_from_u64(4);
        let dominated = |asked: &[Vec<f64>], first: u64| -> Vec<Individual> {
            asked
                .iter()
                .enumerate()
                .map(|(k, x)| ind(first + k as u64, x.clone(), [1e3, 1e3]))
                .collect()
        };
        for generation in 1..=25u64 {
            let asked = g.ask(&mut rng, 20, &[]);
            assert_eq!(asked.len(), 20);
            g.tell(dominated(&asked, 1000 + 20 * generation));
            // Island 0's members (ids < 100) reach island 1 at generation 20, not before.
            let crossed = g.subpopulations[1].iter().any(|i| i.id < 100);
            assert_eq!(crossed, generation >= 20, "generation {generation}");
            let back = g.subpopulations[0]
                .iter()
                .any(|i| (100..1000).contains(&i.id));
            assert_eq!(back, generation >= 20, "generation {generation}");
        }
    }
}

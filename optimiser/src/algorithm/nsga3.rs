//! NSGA-III (Deb & Jain, IEEE TEVC 18(4), 2014): NSGA-II's elitist non-dominated sorting,
//! with the front that does not fit filled by niching around Das-Dennis reference
//! directions on the normalised objectives (ideal point, extreme points by the achievement
//! scalarising function, hyperplane intercepts) instead of by crowding distance. For three
//! or more objectives, where crowding distance loses its meaning.

use super::operators::{offspring, random_design};
use super::survival::{take, whole_fronts};
use super::{decode, encode, Config, Operators, Optimiser, Registration};
use crate::pareto::Individual;
use anyhow::{bail, Result};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

pub const REGISTRATION: Registration = Registration {
    name: "nsga3",
    operators: super::NSGA3_OPERATORS,
    summary: "NSGA-III (Deb & Jain 2014): reference directions (--partitions), niching",
    build: |c: &Config| Ok(Box::new(Nsga3::new(c)?)),
    restore: |b: &[u8]| Ok(Box::new(decode::<Nsga3>(b)?)),
};

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Nsga3 {
    pub pop_size: usize,
    pub bounds: Vec<(f64, f64)>,
    pub operators: Operators,
    /// Das-Dennis reference directions on the unit simplex.
    pub directions: Vec<Vec<f64>>,
    pub population: Vec<Individual>,
    /// The best value of each objective seen so far.
    ideal: Vec<f64>,
    /// The extreme points of the last normalisation (reused, as pymoo does).
    extremes: Vec<Vec<f64>>,
    /// The worst value of each objective seen so far (caps the estimated nadir point).
    worst: Vec<f64>,
    /// The niching draws; seeded from the run's stream at the first ask.
    rng: Option<ChaCha8Rng>,
}

/// The number of Das-Dennis directions with `p` partitions in `m` objectives, C(p+m-1, m-1).
pub fn direction_count(m: usize, p: usize) -> usize {
    let mut c: u128 = 1;
    for k in 1..m as u128 {
        c = c * (p as u128 + k) / k;
    }
    c.min(usize::MAX as u128) as usize
}

/// Das-Dennis (1998) reference directions: every point of the unit simplex in `m`
/// dimensions whose coordinates are multiples of 1/p.
///
/// ```
/// use orca_optimiser::algorithm::nsga3::das_dennis;
/// let d = das_dennis(3, 12);
/// assert_eq!(d.len(), 91);
/// assert!(d.iter().all(|w| (w.iter().sum::<f64>() - 1.0).abs() < 1e-12));
/// ```
pub fn das_dennis(m: usize, p: usize) -> Vec<Vec<f64>> {
    fn rec(m: usize, left: usize, p: usize, cur: &mut Vec<usize>, out: &mut Vec<Vec<f64>>) {
        if cur.len() == m - 1 {
            cur.push(left);
            out.push(cur.iter().map(|&k| k as f64 / p as f64).collect());
            cur.pop();
            return;
        }
        for k in 0..=left {
            cur.push(k);
            rec(m, left - k, p, cur, out);
            cur.pop();
        }
    }
    let mut out = Vec::new();
    if m == 0 || p == 0 {
        return out;
    }
    rec(m, p, p, &mut Vec::new(), &mut out);
    out
}

impl Nsga3 {
    pub fn new(c: &Config) -> Result<Nsga3> {
        let m = c.objectives;
        if m < 2 {
            bail!("NSGA-III needs at least 2 objectives, got {m}");
        }
        let p = match c.partitions {
            Some(0) => bail!("--partitions must be at least 1"),
            Some(p) => p,
            // The most partitions whose directions do not outnumber the population.
            None => (1..)
                .take_while(|&p| direction_count(m, p) <= c.population.max(m))
                .last()
                .unwrap_or(1),
        };
        if direction_count(m, p) > 100_000 {
            bail!(
                "--partitions {p} gives {} reference directions in {m} objectives; at most 100000",
                direction_count(m, p)
            );
        }
        Ok(Nsga3 {
            pop_size: c.population,
            bounds: c.bounds.clone(),
            operators: c.operators,
            directions: das_dennis(m, p),
            population: vec![],
            ideal: vec![f64::INFINITY; m],
            extremes: vec![],
            worst: vec![f64::NEG_INFINITY; m],
            rng: None,
        })
    }

    fn ask_designs(&mut self, rng: &mut ChaCha8Rng, n: usize, seeds: &[Vec<f64>]) -> Vec<Vec<f64>> {
        if self.rng.is_none() {
            self.rng = Some(ChaCha8Rng::seed_from_u64(rng.random()));
        }
        let want = n.min(self.pop_size);
        if self.population.is_empty() {
            let mut out: Vec<Vec<f64>> = seeds.iter().take(want).cloned().collect();
            while out.len() < want {
                out.push(random_design(rng, &self.bounds));
            }
            return out;
        }
        // Mating selection as pymoo's NSGA-III: a binary tournament decided by feasibility
        // and constraint violation, otherwise by a coin flip.
        let this = &*self;
        offspring(
            rng,
            &self.population,
            &self.bounds,
            &self.operators,
            want,
            |r| this.tournament(r),
        )
    }

    fn tournament(&self, rng: &mut ChaCha8Rng) -> usize {
        let n = self.population.len();
        let (a, b) = (rng.random_range(0..n), rng.random_range(0..n));
        let key = |i: usize| {
            let p = &self.population[i];
            if p.failure.is_some() {
                f64::INFINITY
            } else {
                p.violation.max(0.0)
            }
        };
        match key(a).total_cmp(&key(b)) {
            std::cmp::Ordering::Less => a,
            std::cmp::Ordering::Greater => b,
            _ if rng.random_bool(0.5) => a,
            _ => b,
        }
    }

    /// Survival of `combined` into `pop_size` places.
    fn survive(&mut self, combined: Vec<Individual>) -> Vec<Individual> {
        let n = self.pop_size;
        if combined.len() <= n {
            self.update_ideal(&combined);
            return combined;
        }
        let (mut chosen, last) = whole_fronts(&combined, n);
        let Some(last) = last else {
            self.update_ideal(&combined);
            return take(combined, chosen);
        };
        let room = n - chosen.len();
        // An infeasible front (failed or violating designs): the least violation first.
        if last.iter().any(|&i| !combined[i].feasible()) {
            let mut l = last.clone();
            l.sort_by(|&a, &b| {
                let v = |i: usize| {
                    if combined[i].failure.is_some() {
                        f64::INFINITY
                    } else {
                        combined[i].violation
                    }
                };
                v(a).total_cmp(&v(b))
                    .then(combined[a].id.cmp(&combined[b].id))
            });
            chosen.extend(l.into_iter().take(room));
            return take(combined, chosen);
        }
        self.update_ideal(&combined);
        let candidates: Vec<usize> = chosen.iter().chain(&last).copied().collect();
        let normalised = self.normalise(&combined, &candidates);
        // Association: the nearest reference line (perpendicular distance) of each member.
        let assoc: Vec<(usize, f64)> = normalised.iter().map(|f| self.associate(f)).collect();
        let k_of = |i: usize| candidates.iter().position(|&c| c == i).expect("candidate");
        let mut niche = vec![0usize; self.directions.len()];
        for &i in &chosen {
            niche[assoc[k_of(i)].0] += 1;
        }
        let mut pool: Vec<usize> = last.clone();
        let rng = self.rng.get_or_insert_with(|| ChaCha8Rng::seed_from_u64(0));
        let mut picked = Vec::with_capacity(room);
        while picked.len() < room {
            // The least crowded directions that still have a candidate on the last front.
            let open: Vec<usize> = (0..niche.len())
                .filter(|&j| pool.iter().any(|&i| assoc[k_of(i)].0 == j))
                .collect();
            let least = open
                .iter()
                .map(|&j| niche[j])
                .min()
                .expect("candidates left");
            let ties: Vec<usize> = open.into_iter().filter(|&j| niche[j] == least).collect();
            let j = ties[rng.random_range(0..ties.len())];
            let members: Vec<usize> = pool
                .iter()
                .copied()
                .filter(|&i| assoc[k_of(i)].0 == j)
                .collect();
            let pick = if niche[j] == 0 {
                *members
                    .iter()
                    .min_by(|&&a, &&b| {
                        assoc[k_of(a)]
                            .1
                            .total_cmp(&assoc[k_of(b)].1)
                            .then(combined[a].id.cmp(&combined[b].id))
                    })
                    .expect("a member")
            } else {
                members[rng.random_range(0..members.len())]
            };
            niche[j] += 1;
            pool.retain(|&i| i != pick);
            picked.push(pick);
        }
        chosen.extend(picked);
        take(combined, chosen)
    }

    /// The ideal and worst points over everything seen (feasible, finite).
    fn update_ideal(&mut self, pop: &[Individual]) {
        for p in pop.iter().filter(|p| p.feasible()) {
            for k in 0..self.ideal.len() {
                let f = p.f[k];
                if f.is_finite() {
                    self.ideal[k] = self.ideal[k].min(f);
                    self.worst[k] = self.worst[k].max(f);
                }
            }
        }
    }

    /// Objectives of `candidates` translated by the ideal point and divided by the
    /// intercepts of the hyperplane through the extreme points (Deb & Jain, section IV-C),
    /// with pymoo's safeguards: the nadir estimate is capped at the worst point seen, and a
    /// degenerate plane falls back to the worst of the first front, then of the population.
    fn normalise(&mut self, pop: &[Individual], candidates: &[usize]) -> Vec<Vec<f64>> {
        let m = self.ideal.len();
        let ideal = self.ideal.clone();
        let shift = |f: &[f64]| -> Vec<f64> { f.iter().zip(&ideal).map(|(a, z)| a - z).collect() };
        let shifted: Vec<Vec<f64>> = candidates.iter().map(|&i| shift(&pop[i].f)).collect();
        // Extreme points: for each axis, the member (or previous extreme) minimising the
        // achievement scalarising function with weights 1 on that axis and 1e-6 elsewhere.
        let mut pool: Vec<Vec<f64>> = shifted.clone();
        pool.extend(self.extremes.iter().map(|e| shift(e)));
        let extremes: Vec<Vec<f64>> = (0..m)
            .map(|axis| {
                pool.iter()
                    .min_by(|a, b| asf(a, axis).total_cmp(&asf(b, axis)))
                    .cloned()
                    .expect("candidates")
            })
            .collect();
        // Kept in absolute terms: the ideal point moves between generations.
        self.extremes = extremes
            .iter()
            .map(|e| e.iter().zip(&ideal).map(|(a, z)| a + z).collect())
            .collect();
        let worst_of = |rows: &[&Vec<f64>]| -> Vec<f64> {
            let mut w = vec![f64::NEG_INFINITY; m];
            for f in rows {
                for k in 0..m {
                    w[k] = w[k].max(f[k]);
                }
            }
            w
        };
        let worst_population = worst_of(&shifted.iter().collect::<Vec<_>>());
        let members: Vec<Individual> = candidates.iter().map(|&i| pop[i].clone()).collect();
        let first: Vec<&Vec<f64>> = crate::pareto::non_dominated_sort(&members)[0]
            .iter()
            .map(|&k| &shifted[k])
            .collect();
        let worst_front = worst_of(&first);
        let worst_seen: Vec<f64> = self.worst.iter().zip(&ideal).map(|(w, z)| w - z).collect();
        let mut scale = match solve_ones(&extremes) {
            Some(a) => {
                let b: Vec<f64> = a.iter().map(|x| 1.0 / x).collect();
                if b.iter().all(|&x| x > 1e-6 && x.is_finite()) {
                    b.iter().zip(&worst_seen).map(|(&x, &w)| x.min(w)).collect()
                } else {
                    worst_front.clone()
                }
            }
            None => worst_front.clone(),
        };
        for k in 0..m {
            if !(scale[k] > 1e-6) {
                scale[k] = worst_population[k];
            }
            if !(scale[k] > 1e-12) {
                scale[k] = 1e-12;
            }
        }
        shifted
            .into_iter()
            .map(|f| f.iter().zip(&scale).map(|(a, s)| a / s).collect())
            .collect()
    }

    /// The nearest reference direction to `f` and the perpendicular distance to it.
    fn associate(&self, f: &[f64]) -> (usize, f64) {
        let mut best = (0, f64::INFINITY);
        for (j, w) in self.directions.iter().enumerate() {
            let ww: f64 = w.iter().map(|x| x * x).sum();
            let t = w.iter().zip(f).map(|(a, b)| a * b).sum::<f64>() / ww;
            let d = f
                .iter()
                .zip(w)
                .map(|(a, b)| (a - t * b).powi(2))
                .sum::<f64>()
                .sqrt();
            if d < best.1 {
                best = (j, d);
            }
        }
        best
    }
}

/// The achievement scalarising function max_i f_i / w_i with w = e_axis (1e-6 elsewhere).
fn asf(f: &[f64], axis: usize) -> f64 {
    f.iter()
        .enumerate()
        .map(|(i, v)| v / if i == axis { 1.0 } else { 1e-6 })
        .fold(f64::NEG_INFINITY, f64::max)
}

/// Solves E a = 1 by Gaussian elimination with partial pivoting; None when singular.
fn solve_ones(e: &[Vec<f64>]) -> Option<Vec<f64>> {
    let m = e.len();
    let mut a: Vec<Vec<f64>> = e
        .iter()
        .map(|r| {
            let mut r = r.clone();
            r.push(1.0);
            r
        })
        .collect();
    for c in 0..m {
        let p = (c..m).max_by(|&x, &y| a[x][c].abs().total_cmp(&a[y][c].abs()))?;
        if a[p][c].abs() < 1e-12 {
            return None;
        }
        a.swap(c, p);
        for r in 0..m {
            if r != c {
                let f = a[r][c] / a[c][c];
                for k in c..=m {
                    a[r][k] -= f * a[c][k];
                }
            }
        }
    }
    let x: Vec<f64> = (0..m).map(|i| a[i][m] / a[i][i]).collect();
    x.iter().all(|v| v.is_finite()).then_some(x)
}

impl Optimiser for Nsga3 {
    fn name(&self) -> &'static str {
        REGISTRATION.name
    }
    fn ask(&mut self, rng: &mut ChaCha8Rng, n: usize, seeds: &[Vec<f64>]) -> Vec<Vec<f64>> {
        self.ask_designs(rng, n, seeds)
    }
    fn tell(&mut self, evaluated: Vec<Individual>) {
        let mut combined = std::mem::take(&mut self.population);
        combined.extend(evaluated);
        self.population = self.survive(combined);
    }
    fn population(&self) -> Vec<Individual> {
        self.population.clone()
    }
    fn save(&self) -> Result<Vec<u8>> {
        encode(self)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn config(m: usize, pop: usize, partitions: Option<usize>) -> Config {
        Config {
            population: pop,
            bounds: vec![(0.0, 1.0); 4],
            objectives: m,
            operators: Operators::default(),
            partitions,
            batch: None,
            reference: None,
        }
    }

    fn ind(id: u64, f: Vec<f64>) -> Individual {
        Individual {
            x: vec![0.5; 4],
            f,
            raw: vec![],
            violation: 0.0,
            failure: None,
            id,
        }
    }

    #[test]
    fn das_dennis_counts_and_covers_the_simplex() {
        for (m, p) in [(2, 5), (3, 12), (4, 6), (5, 3)] {
            let d = das_dennis(m, p);
            assert_eq!(d.len(), direction_count(m, p), "m {m} p {p}");
            let mut unique = d.clone();
            unique.sort_by(|a, b| a.partial_cmp(b).unwrap());
            unique.dedup();
            assert_eq!(unique.len(), d.len());
            assert!(d
                .iter()
                .all(|w| w.len() == m && w.iter().all(|&x| x >= 0.0)));
        }
        assert_eq!(direction_count(3, 12), 91);
        assert_eq!(direction_count(2, 99), 100);
        // The default partitions fill but do not exceed the population.
        assert_eq!(
            Nsga3::new(&config(3, 92, None)).unwrap().directions.len(),
            91
        );
        assert!(Nsga3::new(&config(3, 92, Some(0))).is_err());
        assert!(Nsga3::new(&config(1, 92, None)).is_err());
    }

    #[test]
    fn niching_keeps_one_member_per_direction() {
        // Three objectives, p = 2: six directions. A last front of twelve points, two on
        // each direction (one near, one farther off the line): survival into six places
        // must take one per direction, the nearer one, since every niche starts empty.
        let mut a = Nsga3::new(&config(3, 6, Some(2))).unwrap();
        assert_eq!(a.directions.len(), 6);
        let dirs = a.directions.clone();
        let mut pop = Vec::new();
        for (k, w) in dirs.iter().enumerate() {
            let norm: f64 = w.iter().map(|x| x * x).sum::<f64>().sqrt();
            let on: Vec<f64> = w.iter().map(|x| x / norm).collect();
            // A point on the unit sphere along w, and one nudged sideways (still on the
            // same front: all points lie on the sphere, mutually non-dominated).
            pop.push(ind(2 * k as u64, on.clone()));
            let mut off: Vec<f64> = on.iter().map(|x| x + 0.04).collect();
            off[k % 3] -= 0.12;
            let n: f64 = off
                .iter()
                .map(|x: &f64| x.max(0.0).powi(2))
                .sum::<f64>()
                .sqrt();
            pop.push(ind(
                2 * k as u64 + 1,
                off.iter().map(|x| x.max(0.0) / n).collect(),
            ));
        }
        let fronts = crate::pareto::non_dominated_sort(&pop);
        assert_eq!(fronts[0].len(), 12, "one front");
        let kept = a.survive(pop);
        let mut ids: Vec<u64> = kept.iter().map(|i| i.id).collect();
        ids.sort();
        assert_eq!(ids, [0, 2, 4, 6, 8, 10]);
    }

    #[test]
    fn state_round_trips_through_a_checkpoint() {
        let mut a = Nsga3::new(&config(3, 8, None)).unwrap();
        let mut rng = ChaCha8Rng::seed_from_u64(5);
        let x = a.ask_designs(&mut rng, 8, &[]);
        let told: Vec<Individual> = x
            .iter()
            .enumerate()
            .map(|(k, x)| {
                let mut i = ind(k as u64, vec![x[0], x[1], 1.0 - x[0] - x[1]]);
                i.x = x.clone();
                i
            })
            .collect();
        Optimiser::tell(&mut a, told);
        let b: Nsga3 = decode(&a.save().unwrap()).unwrap();
        let (mut r1, mut r2) = (rng.clone(), rng);
        let mut a2 = a.clone();
        let mut b2 = b;
        assert_eq!(
            a2.ask_designs(&mut r1, 8, &[]),
            b2.ask_designs(&mut r2, 8, &[])
        );
    }
}

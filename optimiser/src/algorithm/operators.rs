//! Variation and selection operators: bounded SBX crossover and polynomial mutation (Deb),
//! intermediate crossover and adaptive feasible mutation (as MATLAB's gamultiobj), binary
//! tournament on rank and crowding, and ranking of a population.

use crate::pareto::{crowding_distance, non_dominated_sort, Individual};
use rand::Rng;
use rand_chacha::ChaCha8Rng;

/// Rank (0 = first front) and crowding distance of every member.
pub fn rank_and_crowd(pop: &[Individual]) -> (Vec<usize>, Vec<f64>) {
    let mut rank = vec![0; pop.len()];
    let mut crowd = vec![0.0; pop.len()];
    for (r, front) in non_dominated_sort(pop).iter().enumerate() {
        let cd = crowding_distance(pop, front);
        for (k, &i) in front.iter().enumerate() {
            rank[i] = r;
            crowd[i] = cd[k];
        }
    }
    (rank, crowd)
}

/// Binary tournament: lower rank wins, then larger crowding distance, then a coin flip.
pub fn tournament(rng: &mut ChaCha8Rng, rank: &[usize], crowd: &[f64]) -> usize {
    let a = rng.random_range(0..rank.len());
    let b = rng.random_range(0..rank.len());
    winner(rng, a, b, rank, crowd)
}

/// The better of two members by rank, then crowding distance, then a coin flip.
fn winner(rng: &mut ChaCha8Rng, a: usize, b: usize, rank: &[usize], crowd: &[f64]) -> usize {
    if rank[a] != rank[b] {
        return if rank[a] < rank[b] { a } else { b };
    }
    if crowd[a] != crowd[b] {
        return if crowd[a] > crowd[b] { a } else { b };
    }
    if rng.random_bool(0.5) {
        a
    } else {
        b
    }
}

/// Binary tournaments drawn from random permutations of the population (as pymoo does):
/// every member takes part in the same number of tournaments, up to one.
#[derive(Default)]
pub struct TournamentPool {
    order: Vec<usize>,
}

impl TournamentPool {
    fn next(&mut self, rng: &mut ChaCha8Rng, n: usize) -> usize {
        if self.order.is_empty() {
            self.order = (0..n).collect();
            for i in (1..n).rev() {
                let j = rng.random_range(0..=i);
                self.order.swap(i, j);
            }
        }
        self.order.pop().expect("refilled")
    }

    pub fn pick(&mut self, rng: &mut ChaCha8Rng, rank: &[usize], crowd: &[f64]) -> usize {
        let a = self.next(rng, rank.len());
        let b = self.next(rng, rank.len());
        winner(rng, a, b, rank, crowd)
    }
}

/// Bounded simulated binary crossover (Deb & Agrawal 1995, as in NSGA-II's reference code).
pub fn sbx(
    rng: &mut ChaCha8Rng,
    p1: &[f64],
    p2: &[f64],
    bounds: &[(f64, f64)],
    eta: f64,
    prob: f64,
) -> (Vec<f64>, Vec<f64>) {
    let mut c1 = p1.to_vec();
    let mut c2 = p2.to_vec();
    if !rng.random_bool(prob) {
        return (c1, c2);
    }
    for i in 0..p1.len() {
        let (lo, hi) = bounds[i];
        if !rng.random_bool(0.5) || (p1[i] - p2[i]).abs() <= 1e-14 {
            continue;
        }
        let (y1, y2) = if p1[i] < p2[i] {
            (p1[i], p2[i])
        } else {
            (p2[i], p1[i])
        };
        let u: f64 = rng.random();
        let betaq = |beta: f64| {
            let alpha = 2.0 - beta.powf(-(eta + 1.0));
            if u <= 1.0 / alpha {
                (u * alpha).powf(1.0 / (eta + 1.0))
            } else {
                (1.0 / (2.0 - u * alpha)).powf(1.0 / (eta + 1.0))
            }
        };
        let b1 = betaq(1.0 + 2.0 * (y1 - lo) / (y2 - y1));
        let b2 = betaq(1.0 + 2.0 * (hi - y2) / (y2 - y1));
        let mut a = (0.5 * ((y1 + y2) - b1 * (y2 - y1))).clamp(lo, hi);
        let mut b = (0.5 * ((y1 + y2) + b2 * (y2 - y1))).clamp(lo, hi);
        if rng.random_bool(0.5) {
            std::mem::swap(&mut a, &mut b);
        }
        c1[i] = a;
        c2[i] = b;
    }
    (c1, c2)
}

/// Bounded polynomial mutation (Deb & Goyal 1996), each variable with probability `prob`.
pub fn polynomial_mutation(
    rng: &mut ChaCha8Rng,
    x: &mut [f64],
    bounds: &[(f64, f64)],
    eta: f64,
    prob: f64,
) {
    for i in 0..x.len() {
        if !rng.random_bool(prob) {
            continue;
        }
        let (lo, hi) = bounds[i];
        let y = x[i];
        let d1 = (y - lo) / (hi - lo);
        let d2 = (hi - y) / (hi - lo);
        let u: f64 = rng.random();
        let pow = 1.0 / (eta + 1.0);
        let dq = if u < 0.5 {
            let v = 2.0 * u + (1.0 - 2.0 * u) * (1.0 - d1).powf(eta + 1.0);
            v.powf(pow) - 1.0
        } else {
            let v = 2.0 * (1.0 - u) + 2.0 * (u - 0.5) * (1.0 - d2).powf(eta + 1.0);
            1.0 - v.powf(pow)
        };
        x[i] = (y + dq * (hi - lo)).clamp(lo, hi);
    }
}

/// Intermediate crossover: child = p1 + r * ratio * (p2 - p1), r uniform per variable.
pub fn intermediate(rng: &mut ChaCha8Rng, p1: &[f64], p2: &[f64], ratio: f64) -> Vec<f64> {
    p1.iter()
        .zip(p2)
        .map(|(a, b)| a + rng.random::<f64>() * ratio * (b - a))
        .collect()
}

/// Adaptive feasible mutation: a random direction (uniform in [-1, 1] per variable), a step
/// of `scale` times the bound range, shortened until the child stays inside the bounds.
pub fn adaptive_feasible(
    rng: &mut ChaCha8Rng,
    x: &[f64],
    bounds: &[(f64, f64)],
    scale: f64,
) -> Vec<f64> {
    let dir: Vec<f64> = (0..x.len())
        .map(|_| rng.random::<f64>() * 2.0 - 1.0)
        .collect();
    let mut step = scale;
    for _ in 0..60 {
        let child: Vec<f64> = x
            .iter()
            .zip(&dir)
            .zip(bounds)
            .map(|((xi, d), (lo, hi))| xi + step * (hi - lo) * d)
            .collect();
        if child
            .iter()
            .zip(bounds)
            .all(|(c, (lo, hi))| c >= lo && c <= hi)
        {
            return child;
        }
        step *= 0.5;
    }
    x.to_vec()
}

/// `want` children by bounded SBX and polynomial mutation of parents drawn by `pick` (two
/// draws per pair), skipping duplicates of the population or of earlier children, which
/// would waste evaluations (retried a bounded number of times, so that tiny search spaces
/// still terminate). Shared by NSGA-II and NSGA-III; `o.prob_mutation` unset means 1/n.
pub fn offspring(
    rng: &mut ChaCha8Rng,
    population: &[Individual],
    bounds: &[(f64, f64)],
    o: &crate::algorithm::Operators,
    want: usize,
    mut pick: impl FnMut(&mut ChaCha8Rng) -> usize,
) -> Vec<Vec<f64>> {
    let pm = o.prob_mutation.unwrap_or(1.0 / bounds.len().max(1) as f64);
    let mut out: Vec<Vec<f64>> = Vec::with_capacity(want);
    let mut attempts = 0;
    while out.len() < want {
        let a = pick(rng);
        let b = pick(rng);
        let (mut c1, mut c2) = sbx(
            rng,
            &population[a].x,
            &population[b].x,
            bounds,
            o.eta_crossover,
            o.prob_crossover,
        );
        polynomial_mutation(rng, &mut c1, bounds, o.eta_mutation, pm);
        polynomial_mutation(rng, &mut c2, bounds, o.eta_mutation, pm);
        for c in [c1, c2] {
            let duplicate = population.iter().any(|p| p.x == c) || out.contains(&c);
            attempts += 1;
            if out.len() < want && (!duplicate || attempts > 20 * want) {
                out.push(c);
            }
        }
    }
    out
}

/// Uniform random design within the bounds.
pub fn random_design(rng: &mut ChaCha8Rng, bounds: &[(f64, f64)]) -> Vec<f64> {
    bounds
        .iter()
        .map(|(lo, hi)| lo + rng.random::<f64>() * (hi - lo))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    #[test]
    fn operators_respect_bounds_and_are_seeded() {
        let bounds = vec![(0.5, 1.5); 8];
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        for _ in 0..2000 {
            let p1 = random_design(&mut rng, &bounds);
            let p2 = random_design(&mut rng, &bounds);
            let (mut c1, c2) = sbx(&mut rng, &p1, &p2, &bounds, 15.0, 0.9);
            polynomial_mutation(&mut rng, &mut c1, &bounds, 20.0, 1.0);
            let c3 = intermediate(&mut rng, &p1, &p2, 1.0);
            let c4 = adaptive_feasible(&mut rng, &p1, &bounds, 1.0);
            for c in [&c1, &c2, &c3, &c4] {
                assert!(c.iter().all(|v| (0.5..=1.5).contains(v)));
            }
        }
        // Seeded: the same seed replays the same sequence of operator results, another seed
        // gives another, and each operator consumes the stream (so results depend on order).
        let sequence = |seed: u64| {
            let mut rng = ChaCha8Rng::seed_from_u64(seed);
            let mut out = Vec::new();
            for _ in 0..50 {
                let p1 = random_design(&mut rng, &bounds);
                let p2 = random_design(&mut rng, &bounds);
                let (mut c1, c2) = sbx(&mut rng, &p1, &p2, &bounds, 15.0, 0.9);
                polynomial_mutation(&mut rng, &mut c1, &bounds, 20.0, 1.0);
                out.extend([c1, c2, intermediate(&mut rng, &p1, &p2, 1.0)]);
                out.push(adaptive_feasible(&mut rng, &p1, &bounds, 1.0));
            }
            out
        };
        let a = sequence(3);
        assert_eq!(a, sequence(3));
        assert_ne!(a, sequence(4));
        assert_ne!(a[..4], a[4..8], "successive draws differ");
        let mut r = ChaCha8Rng::seed_from_u64(3);
        let first = random_design(&mut r, &bounds);
        assert_ne!(first, random_design(&mut r, &bounds));
    }

    #[test]
    fn sbx_children_centre_on_parents() {
        let bounds = vec![(0.0, 1.0)];
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        let mut mean = 0.0;
        let n = 20000;
        for _ in 0..n {
            let (a, b) = sbx(&mut rng, &[0.4], &[0.6], &bounds, 15.0, 1.0);
            mean += a[0] + b[0];
        }
        assert!((mean / (2 * n) as f64 - 0.5).abs() < 0.01);
    }
}

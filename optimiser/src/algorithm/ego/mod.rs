//! EGO for several objectives, for FMUs whose runs are expensive: a Latin-hypercube initial
//! design, a Kriging model of each objective (and of the constraint violation, where there
//! is one) from egobox-gp, and per iteration a batch of `--batch` designs chosen on the
//! models: by the expected hypervolume improvement (exact, two objectives) or ParEGO's
//! expected improvement of a randomly weighted augmented Tchebycheff scalarisation (three or
//! more), times the probability of feasibility, each maximised by an evolutionary search on
//! the models, the batch filled by the Kriging believer. Failed evaluations are known-bad
//! points (their objectives the worst seen, their violation above every other), never a
//! crash. The model's own cost is bounded: at most [`MAX_TRAIN`] training points, and the
//! hyperparameters re-optimised only when the data grew by a quarter (else reused).

mod cost;
mod improvement;
pub mod kriging;

pub use cost::{prediction_seconds, IterationCost, SurrogateCost};
pub use improvement::ehvi_2d;

use super::{decode, encode, Config, Diagnostics, Optimiser, Registration};
use crate::pareto::{dominates, Individual};
use anyhow::Result;
use egobox_doe::{Lhs, LhsKind, SamplingMethod};
use egobox_gp::correlation_models::Matern52Corr;
use egobox_gp::mean_models::ConstantMean;
use egobox_gp::GaussianProcess;
use improvement::{big_phi, ehvi_strips, gauss, strips, tchebycheff};
use kriging::Kriging;
use linfa::prelude::*;
use ndarray::{Array1, Array2};
use rand::{Rng, RngCore};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::Instant;

pub const REGISTRATION: Registration = Registration {
    name: "ego",
    operators: super::DEFAULT_OPERATORS,
    summary: "surrogate-assisted EGO (Kriging models from egobox, expected hypervolume improvement / ParEGO, batches by the Kriging believer) for expensive FMUs",
    build: |c: &Config| Ok(Box::new(Ego::new(c))),
    restore: |b: &[u8]| Ok(Box::new(decode::<Ego>(b)?)),
};

/// Most training points a model is fitted on; beyond it the best-ranked three quarters and
/// a seeded random choice of the rest are used.
pub const MAX_TRAIN: usize = 250;
/// Candidate designs per generation and generations of the search on the models.
pub const SEARCH_POPULATION: usize = 48;
pub const SEARCH_GENERATIONS: usize = 30;
/// Candidates per share of the acquisition's work (fixed, so that the values are the same
/// on any number of threads).
const ACQUISITION_CHUNK: usize = 12;
/// The share of the models' standard deviation the exploiting half of a batch uses.
const EXPLOIT_SD: f64 = 0.1;
/// Standard-normal draws of the Monte Carlo ParEGO criterion.
const DRAWS: usize = 32;

type Gp = GaussianProcess<f64, ConstantMean, Matern52Corr>;

/// The EGO state: the settings and every evaluated design (the models are refitted from it
/// each iteration, with the hyperparameters kept here).
///
/// ```
/// use orca_optimiser::algorithm::{Algorithm, Config, Operators};
/// use rand::SeedableRng;
/// let config = Config {
///     population: 100,
///     bounds: vec![(0.0, 1.0); 3],
///     objectives: 2,
///     operators: Operators::default(),
///     partitions: None,
///     batch: Some(6),
///     reference: None,
/// };
/// let mut ego = Algorithm::new("ego", &config).unwrap();
/// let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
/// // The initial Latin hypercube: 10 designs per variable, one in each of 30 strata per axis.
/// let lhs = ego.ask(&mut rng, 1000, &[]);
/// assert_eq!(lhs.len(), 30);
/// let mut strata: Vec<usize> = lhs.iter().map(|x| (x[0] * 30.0) as usize).collect();
/// strata.sort();
/// assert_eq!(strata, (0..30).collect::<Vec<_>>());
/// assert_eq!(ego.batch(), Some(6));
/// ```
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Ego {
    pub bounds: Vec<(f64, f64)>,
    pub objectives: usize,
    /// Size of the initial Latin hypercube: `--pop`, at most 10 per variable (Jones et al.
    /// 1998).
    pub initial: usize,
    pub batch: usize,
    /// The run's hypervolume reference point, when it has one.
    pub reference: Option<Vec<f64>>,
    pub evaluated: Vec<Individual>,
    /// Hyperparameters per model (objectives, then the violation), from the last search.
    theta: Vec<Vec<f64>>,
    /// Designs told at the last hyperparameter search.
    searched_at: usize,
    /// Designs told so far (all of `evaluated` unless [`Ego::keep_at_most`] dropped some).
    told: usize,
    /// Whether the initial Latin hypercube is optimised (ESE; 0.3 s for 80 designs in 8
    /// variables) or classic (`auto`, which cannot know yet whether that would pay).
    pub optimised_initial: bool,
    /// The factor the data grows by before the hyperparameters are searched again (1.25;
    /// `auto`, whose evolutionary search adds a generation at a time, 2).
    pub regrow: f64,
    pub cost: SurrogateCost,
    /// Generations of the acquisition's search on the models per batch design
    /// ([`SEARCH_GENERATIONS`] unless `--algorithm auto` set fewer).
    pub generations: usize,
    /// Threads the acquisition may use (not saved; the result does not depend on them).
    #[serde(skip)]
    threads: usize,
}

/// What the models predict at a set of designs.
struct Prediction {
    /// Per objective, per design.
    mean: Vec<Vec<f64>>,
    sd: Vec<Vec<f64>>,
    /// Probability of feasibility per design.
    feasible: Vec<f64>,
}

/// ParEGO's criterion for one batch design: normalised weights, the best scalarised value
/// so far and the common standard-normal draws.
#[derive(Clone, Copy)]
struct Parego<'a> {
    weights: &'a [f64],
    best: f64,
    draws: &'a [Vec<f64>],
}

/// What the acquisition scores a design by: its expected hypervolume improvement over
/// `front` (normalised objectives) up to `reference` or, with `parego`, ParEGO's
/// criterion, with `sd_scale` of the models' uncertainty.
#[derive(Clone, Copy)]
struct Criterion<'a> {
    /// The front's [`strips`] (two objectives).
    strips: &'a [[f64; 2]],
    reference: &'a [f64],
    parego: Option<Parego<'a>>,
    sd_scale: f64,
}

/// The models of one iteration.
struct Models {
    objectives: Vec<Kriging>,
    violation: Option<Kriging>,
    /// Designs predicted at so far (carried over when the believer refits).
    predicted: AtomicU64,
}

impl Models {
    /// Means and standard deviations of every objective, then the probability of
    /// feasibility, at each row of `x`.
    fn predict(&self, x: &Array2<f64>) -> Option<Prediction> {
        self.predicted
            .fetch_add(x.nrows() as u64, Ordering::Relaxed);
        let x = x.view();
        let mut mus = Vec::new();
        let mut sds = Vec::new();
        for gp in &self.objectives {
            let (m, v) = gp.predict(&x);
            mus.push(m.to_vec());
            sds.push(v.iter().map(|v| v.max(0.0).sqrt()).collect());
        }
        let pof = match &self.violation {
            None => vec![1.0; x.nrows()],
            Some(gp) => {
                let (m, v) = gp.predict(&x);
                m.iter()
                    .zip(v.iter())
                    .map(|(m, v)| {
                        let s = v.max(0.0).sqrt();
                        if s <= 1e-12 {
                            f64::from(u8::from(*m <= 1e-9))
                        } else {
                            big_phi((1e-9 - m) / s)
                        }
                    })
                    .collect()
            }
        };
        Some(Prediction {
            mean: mus,
            sd: sds,
            feasible: pof,
        })
    }
}

/// The correlation matrix's nugget, egobox's fits and ours.
const NUGGET: f64 = 1e-8;

/// egobox-gp's fit, for its hyperparameter search (from `theta`, or from its default with
/// none).
fn search_fit(x: &Array2<f64>, y: &Array1<f64>, theta: Option<&[f64]>) -> Option<Gp> {
    let params = Gp::params(ConstantMean::default(), Matern52Corr::default())
        .n_start(2)
        .nugget(NUGGET);
    let params = match theta {
        Some(t) => params.theta_init(Array1::from_vec(t.to_vec())),
        None => params,
    };
    params.fit(&Dataset::new(x.clone(), y.clone())).ok()
}

/// The model of `y`: with the hyperparameters `theta` as they are unless `search`, else
/// searched from them by egobox (from its default where that fails).
fn fit(x: &Array2<f64>, y: &Array1<f64>, theta: Option<&[f64]>, search: bool) -> Option<Kriging> {
    let kriging = |gp: Gp| Kriging::fit(x, y, gp.theta().as_slice()?, NUGGET);
    match (theta, search) {
        (Some(t), false) => Kriging::fit(x, y, t, NUGGET),
        (t, _) => search_fit(x, y, t).and_then(kriging),
    }
    .or_else(|| search_fit(x, y, None).and_then(kriging))
}

impl Ego {
    pub fn new(c: &Config) -> Ego {
        Ego {
            bounds: c.bounds.clone(),
            objectives: c.objectives,
            initial: c.population.min(10 * c.bounds.len()).max(2),
            batch: c.batch.unwrap_or(4).max(1),
            reference: c.reference.clone().filter(|r| r.len() == c.objectives),
            evaluated: Vec::new(),
            theta: Vec::new(),
            searched_at: 0,
            told: 0,
            regrow: 1.25,
            optimised_initial: true,
            cost: SurrogateCost::default(),
            generations: SEARCH_GENERATIONS,
            threads: 1,
        }
    }

    fn unit_of(&self, x: &[f64]) -> Vec<f64> {
        x.iter()
            .zip(&self.bounds)
            .map(|(v, (lo, hi))| if hi > lo { (v - lo) / (hi - lo) } else { 0.5 })
            .collect()
    }

    fn design_of(&self, u: &[f64]) -> Vec<f64> {
        u.iter()
            .zip(&self.bounds)
            .map(|(v, (lo, hi))| lo + v.clamp(0.0, 1.0) * (hi - lo))
            .collect()
    }

    /// The Latin-hypercube initial design (seeds first), seeded from `rng`.
    fn initial_design(&self, rng: &mut ChaCha8Rng, k: usize, seeds: &[Vec<f64>]) -> Vec<Vec<f64>> {
        let d = self.bounds.len();
        let limits = Array2::from_shape_fn((d, 2), |(_, j)| j as f64);
        let kind = if self.optimised_initial {
            LhsKind::Optimized
        } else {
            LhsKind::Classic
        };
        let lhs = Lhs::new(&limits)
            .kind(kind)
            .with_rng(<rand_xoshiro::Xoshiro256Plus as rand_xoshiro::rand_core::SeedableRng>::seed_from_u64(rng.next_u64()))
            .sample(k);
        let mut out: Vec<Vec<f64>> = seeds.iter().take(k).cloned().collect();
        for row in lhs.rows() {
            if out.len() >= k {
                break;
            }
            out.push(self.design_of(&row.to_vec()));
        }
        out
    }

    /// Training data: unit-cube designs, objectives (failures at the worst seen) and the
    /// violation (failures above every other); at most MAX_TRAIN points.
    fn training(&self, rng: &mut ChaCha8Rng) -> (Vec<Vec<f64>>, Vec<Vec<f64>>, Vec<f64>) {
        let ok: Vec<&Individual> = self
            .evaluated
            .iter()
            .filter(|i| i.failure.is_none() && i.f.iter().all(|v| v.is_finite()))
            .collect();
        let worst: Vec<f64> = (0..self.objectives)
            .map(|k| ok.iter().map(|i| i.f[k]).fold(f64::NEG_INFINITY, f64::max))
            .map(|w| if w.is_finite() { w } else { 1.0 })
            .collect();
        let max_violation = ok.iter().map(|i| i.violation).fold(0.0, f64::max);
        let bad_violation = (2.0 * max_violation).max(1.0);
        let mut rows: Vec<(Vec<f64>, Vec<f64>, f64)> = self
            .evaluated
            .iter()
            .map(|i| {
                let failed = i.failure.is_some() || i.f.iter().any(|v| !v.is_finite());
                let f = if failed { worst.clone() } else { i.f.clone() };
                let v = if failed {
                    bad_violation
                } else {
                    i.violation.max(0.0)
                };
                (self.unit_of(&i.x), f, v)
            })
            .collect();
        if rows.len() > MAX_TRAIN {
            // The best half by feasibility-first non-domination depth, then a seeded random
            // choice of the others.
            let n = rows.len();
            let keys: Vec<f64> = rows.iter().map(|r| r.2).collect();
            let fs: Vec<&[f64]> = rows.iter().map(|r| r.1.as_slice()).collect();
            let depth = depths(&keys, &fs, |_| true);
            let mut order: Vec<usize> = (0..n).collect();
            order.sort_by_key(|&k| (depth[k], k));
            let best = MAX_TRAIN * 3 / 4;
            let mut chosen: Vec<usize> = order[..best].to_vec();
            let mut rest: Vec<usize> = order[best..].to_vec();
            while chosen.len() < MAX_TRAIN {
                let k = rng.random_range(0..rest.len());
                chosen.push(rest.swap_remove(k));
            }
            chosen.sort_unstable();
            rows = chosen.into_iter().map(|k| rows[k].clone()).collect();
        }
        let mut xs = Vec::new();
        let mut fs = Vec::new();
        let mut vs = Vec::new();
        for (x, f, v) in rows {
            xs.push(x);
            fs.push(f);
            vs.push(v);
        }
        (xs, fs, vs)
    }

    fn fit_models(
        &mut self,
        xs: &[Vec<f64>],
        fs: &[Vec<f64>],
        vs: &[f64],
        search: bool,
    ) -> Option<Models> {
        let d = self.bounds.len();
        let x = Array2::from_shape_fn((xs.len(), d), |(i, j)| xs[i][j]);
        let constrained = vs.iter().any(|v| *v > 0.0);
        let mut ys: Vec<Array1<f64>> = (0..self.objectives)
            .map(|k| Array1::from_iter(fs.iter().map(|f| f[k])))
            .collect();
        if constrained {
            ys.push(Array1::from_vec(vs.to_vec()));
        }
        let mut gps = Vec::new();
        let mut theta = Vec::new();
        for (k, y) in ys.iter().enumerate() {
            let previous = self.theta.get(k).map(|t| t.as_slice());
            let gp = fit(&x, y, previous, search || previous.is_none())?;
            theta.push(gp.theta().to_vec());
            gps.push(gp);
        }
        if search || self.theta.len() != theta.len() {
            self.theta = theta;
        }
        let violation = if constrained { gps.pop() } else { None };
        Some(Models {
            objectives: gps,
            violation,
            predicted: AtomicU64::new(0),
        })
    }

    /// The acquisition value of each row of `x` against the criterion.
    fn acquisition(&self, models: &Models, x: &Array2<f64>, criterion: Criterion) -> Vec<f64> {
        // Rows in chunks of a fixed size, so that the values do not depend on the threads
        // the chunks are shared out to.
        let n = x.nrows();
        let chunks: Vec<(usize, usize)> = (0..n)
            .step_by(ACQUISITION_CHUNK)
            .map(|a| (a, (a + ACQUISITION_CHUNK).min(n)))
            .collect();
        let value_of = |&(a, b): &(usize, usize)| {
            let rows = x.slice(ndarray::s![a..b, ..]).to_owned();
            self.chunk_acquisition(models, &rows, criterion)
        };
        let threads = self.threads.clamp(1, chunks.len().max(1));
        if threads == 1 {
            return chunks.iter().flat_map(value_of).collect();
        }
        let parts = std::thread::scope(|scope| {
            let handles: Vec<_> = (0..threads)
                .map(|t| {
                    let (chunks, value_of) = (&chunks, &value_of);
                    scope.spawn(move || {
                        let mine = chunks.iter().enumerate().filter(|(k, _)| k % threads == t);
                        mine.map(|(k, c)| (k, value_of(c))).collect::<Vec<_>>()
                    })
                })
                .collect();
            let mut parts = vec![Vec::new(); chunks.len()];
            for h in handles {
                let done = h.join().unwrap_or_else(|e| std::panic::resume_unwind(e));
                for (k, values) in done {
                    parts[k] = values;
                }
            }
            parts
        });
        parts.concat()
    }

    /// [`Ego::acquisition`] of one chunk of rows.
    fn chunk_acquisition(&self, models: &Models, x: &Array2<f64>, c: Criterion) -> Vec<f64> {
        let Criterion {
            strips,
            reference,
            parego,
            sd_scale,
        } = c;
        let Some(Prediction {
            mean: mus,
            sd: sds,
            feasible: pof,
        }) = models.predict(x)
        else {
            return vec![0.0; x.nrows()];
        };
        (0..x.nrows())
            .map(|i| {
                let mu: Vec<f64> = mus.iter().map(|m| m[i]).collect();
                let sd: Vec<f64> = sds.iter().map(|s| sd_scale * s[i]).collect();
                let value = match parego {
                    None => ehvi_strips(
                        strips,
                        [reference[0], reference[1]],
                        [mu[0], mu[1]],
                        [sd[0], sd[1]],
                    ),
                    Some(p) => {
                        let mut ei = 0.0;
                        for z in p.draws {
                            let f: Vec<f64> = (0..mu.len()).map(|k| mu[k] + sd[k] * z[k]).collect();
                            ei += (p.best - tchebycheff(p.weights, &f)).max(0.0);
                        }
                        ei / p.draws.len() as f64
                    }
                };
                value * pof[i]
            })
            .collect()
    }

    /// Maximises the acquisition on the models by a (mu + lambda) evolutionary search from
    /// random designs and perturbed front members; returns the best unit-cube design.
    #[allow(clippy::too_many_arguments)]
    fn search(
        &self,
        rng: &mut ChaCha8Rng,
        models: &Models,
        front: &[Vec<f64>],
        front_x: &[Vec<f64>],
        reference: &[f64],
        parego: Option<Parego>,
        taken: &[Vec<f64>],
        sd_scale: f64,
    ) -> Vec<f64> {
        let d = self.bounds.len();
        let mut pop: Vec<Vec<f64>> = (0..SEARCH_POPULATION)
            .map(|i| {
                if i % 3 != 0 && !front_x.is_empty() {
                    // Front members perturbed widely and closely.
                    let sigma = if i % 3 == 1 { 0.1 } else { 0.02 };
                    let p = &front_x[rng.random_range(0..front_x.len())];
                    p.iter()
                        .map(|v| (v + sigma * gauss(rng)).clamp(0.0, 1.0))
                        .collect()
                } else {
                    (0..d).map(|_| rng.random::<f64>()).collect()
                }
            })
            .collect();
        // The strips are cut once a search, not once a design (ParEGO's criterion, for
        // three objectives and more, needs none).
        let front_strips = if parego.is_none() {
            strips(
                front.iter().map(|p| [p[0], p[1]]),
                [reference[0], reference[1]],
            )
        } else {
            Vec::new()
        };
        let criterion = Criterion {
            strips: &front_strips,
            reference,
            parego,
            sd_scale,
        };
        let eval = |pop: &[Vec<f64>]| {
            let x = Array2::from_shape_fn((pop.len(), d), |(i, j)| pop[i][j]);
            self.acquisition(models, &x, criterion)
        };
        let mut fit = eval(&pop);
        let generations = self.generations.max(1);
        for g in 0..generations {
            let sigma = 0.2 * (0.05f64).powf(g as f64 / generations as f64);
            let children: Vec<Vec<f64>> = (0..SEARCH_POPULATION)
                .map(|_| {
                    let pick = |rng: &mut ChaCha8Rng| {
                        let (a, b) = (
                            rng.random_range(0..pop.len()),
                            rng.random_range(0..pop.len()),
                        );
                        if fit[a] >= fit[b] {
                            a
                        } else {
                            b
                        }
                    };
                    let (p, q) = (pick(rng), pick(rng));
                    (0..d)
                        .map(|j| {
                            let base = if rng.random::<f64>() < 0.5 {
                                pop[p][j]
                            } else {
                                pop[q][j]
                            };
                            (base + sigma * gauss(rng)).clamp(0.0, 1.0)
                        })
                        .collect()
                })
                .collect();
            let child_fit = eval(&children);
            let mut all: Vec<(f64, Vec<f64>)> = fit
                .iter()
                .copied()
                .zip(pop.drain(..))
                .chain(child_fit.into_iter().zip(children))
                .collect();
            all.sort_by(|a, b| b.0.total_cmp(&a.0));
            all.truncate(SEARCH_POPULATION);
            fit = all.iter().map(|a| a.0).collect();
            pop = all.into_iter().map(|a| a.1).collect();
        }
        let far = |x: &Vec<f64>| {
            taken
                .iter()
                .all(|t| t.iter().zip(x).map(|(a, b)| (a - b).powi(2)).sum::<f64>() > 1e-12)
        };
        pop.iter()
            .find(|x| far(x))
            .cloned()
            .unwrap_or_else(|| (0..d).map(|_| rng.random::<f64>()).collect())
    }

    /// Whether the next iteration searches the hyperparameters (none yet, or the data grew
    /// by [`Ego::regrow`] since the last search and `may_search`).
    pub fn will_search(&self, may_search: bool) -> bool {
        self.theta.is_empty()
            || (may_search && self.told as f64 >= self.searched_at as f64 * self.regrow + 1.0)
    }

    /// The models this iteration fits: one per objective, and the violation's when a
    /// design evaluated so far violates a constraint.
    pub fn models(&self) -> usize {
        self.objectives + usize::from(self.evaluated.iter().any(|i| i.violation > 0.0))
    }

    /// Designs predicted at per iteration of `b` designs: per batch design the search's
    /// initial population and each generation's children, and the believer's one.
    pub fn predictions_per_iteration(&self, b: usize) -> u64 {
        (b * (SEARCH_POPULATION * (self.generations.max(1) + 1) + 1)) as u64
    }

    /// Keeps at most `limit` evaluated designs: the three quarters best by
    /// feasibility-first non-domination depth and the most recent of the others (for a
    /// caller that tells it more designs than its models could use).
    pub fn keep_at_most(&mut self, limit: usize) {
        let n = self.evaluated.len();
        if n <= limit {
            return;
        }
        let bad = |i: &Individual| i.failure.is_some() || i.f.iter().any(|v| !v.is_finite());
        let key = |i: &Individual| {
            if bad(i) {
                f64::INFINITY
            } else {
                i.violation.max(0.0)
            }
        };
        let e = &self.evaluated;
        let keys: Vec<f64> = e.iter().map(key).collect();
        let fs: Vec<&[f64]> = e.iter().map(|i| i.f.as_slice()).collect();
        let depth = depths(&keys, &fs, |a| !bad(&e[a]));
        let mut order: Vec<usize> = (0..n).collect();
        order.sort_by_key(|&k| (depth[k], k));
        let best = limit * 3 / 4;
        let mut keep: Vec<usize> = order[..best].to_vec();
        let mut rest: Vec<usize> = order[best..].to_vec();
        rest.sort_unstable_by(|a, b| b.cmp(a));
        keep.extend(rest.into_iter().take(limit - best));
        keep.sort_unstable();
        self.evaluated = keep.into_iter().map(|k| e[k].clone()).collect();
    }

    /// The Latin-hypercube initial design of `k` designs (seeds first).
    pub fn initial(&self, rng: &mut ChaCha8Rng, k: usize, seeds: &[Vec<f64>]) -> Vec<Vec<f64>> {
        self.initial_design(rng, k, seeds)
    }

    /// The next batch of `b` designs chosen on the models; the hyperparameters are searched
    /// again only if `may_search` (else reused, unless there are none yet).
    pub fn next_batch(
        &mut self,
        rng: &mut ChaCha8Rng,
        b: usize,
        may_search: bool,
    ) -> Vec<Vec<f64>> {
        let t0 = Instant::now();
        let (mut xs, mut fs, mut vs) = self.training(rng);
        let search = self.will_search(may_search);
        let models = self.fit_models(&xs, &fs, &vs, search);
        if search {
            self.searched_at = self.told;
            self.cost.hyperparameter_searches += 1;
        }
        let t_fit = t0.elapsed().as_secs_f64();
        let t1 = Instant::now();
        let Some(mut models) = models else {
            // No model could be fitted: a random batch keeps the run going.
            let d = self.bounds.len();
            let out = (0..b)
                .map(|_| self.design_of(&(0..d).map(|_| rng.random::<f64>()).collect::<Vec<_>>()))
                .collect();
            self.record(t_fit, t1.elapsed().as_secs_f64(), xs.len(), search, 0);
            return out;
        };
        // Objectives normalised by the feasible data's ideal and nadir points.
        let feasible: Vec<usize> = (0..fs.len()).filter(|&i| vs[i] <= 0.0).collect();
        let m = self.objectives;
        let (mut ideal, mut nadir) = (vec![f64::INFINITY; m], vec![f64::NEG_INFINITY; m]);
        for &i in &feasible {
            for k in 0..m {
                ideal[k] = ideal[k].min(fs[i][k]);
                nadir[k] = nadir[k].max(fs[i][k]);
            }
        }
        let mut front_idx: Vec<usize> = feasible
            .iter()
            .copied()
            .filter(|&i| !feasible.iter().any(|&j| dominates(&fs[j], &fs[i])))
            .collect();
        front_idx.dedup();
        let mut front: Vec<Vec<f64>> = front_idx.iter().map(|&i| fs[i].clone()).collect();
        let mut front_x: Vec<Vec<f64>> = front_idx.iter().map(|&i| xs[i].clone()).collect();
        // The run's reference point where the front reaches inside it, else the front's
        // worst values and a tenth of its range.
        let own: Vec<f64> = (0..m)
            .map(|k| {
                let worst = front.iter().map(|f| f[k]).fold(f64::NEG_INFINITY, f64::max);
                let range = (nadir[k] - ideal[k]).abs().max(1e-9);
                if worst.is_finite() {
                    worst + 0.1 * range
                } else {
                    1.0
                }
            })
            .collect();
        let reference = match &self.reference {
            Some(r) if front.iter().any(|f| f.iter().zip(r).all(|(v, r)| v < r)) => r.clone(),
            _ => own,
        };
        let mut taken: Vec<Vec<f64>> = xs.clone();
        let mut out = Vec::with_capacity(b);
        for j in 0..b {
            // One design in four explores (the criterion as it is); the others exploit, with
            // a tenth of the models' uncertainty, so that the search refines the front.
            let sd_scale = if j % 4 == 0 { 1.0 } else { EXPLOIT_SD };
            let parego_state = (m != 2).then(|| {
                let mut w: Vec<f64> = (0..m)
                    .map(|_| -rng.random::<f64>().max(1e-12).ln())
                    .collect();
                let s: f64 = w.iter().sum();
                w.iter_mut().for_each(|v| *v /= s);
                let span: Vec<f64> = (0..m)
                    .map(|k| (nadir[k] - ideal[k]).abs().max(1e-9))
                    .collect();
                let wn: Vec<f64> = (0..m).map(|k| w[k] / span[k]).collect();
                let best = front
                    .iter()
                    .map(|f| tchebycheff(&wn, f))
                    .fold(f64::INFINITY, f64::min);
                let draws: Vec<Vec<f64>> = (0..DRAWS)
                    .map(|_| (0..m).map(|_| gauss(rng)).collect())
                    .collect();
                (wn, best, draws)
            });
            let parego = parego_state.as_ref().map(|(w, best, draws)| Parego {
                weights: w.as_slice(),
                best: *best,
                draws: draws.as_slice(),
            });
            let u = self.search(
                rng, &models, &front, &front_x, &reference, parego, &taken, sd_scale,
            );
            // The Kriging believer: the model's mean stands in for the result.
            let x = Array2::from_shape_fn((1, u.len()), |(_, j)| u[j]);
            if let Some(Prediction {
                mean: mu,
                feasible: pof,
                ..
            }) = models.predict(&x)
            {
                let f: Vec<f64> = mu.iter().map(|m| m[0]).collect();
                if pof[0] >= 0.5 && !front.iter().any(|p| dominates(p, &f)) {
                    let keep: Vec<bool> = front.iter().map(|p| !dominates(&f, p)).collect();
                    let mut k = 0;
                    front.retain(|_| {
                        k += 1;
                        keep[k - 1]
                    });
                    let mut k = 0;
                    front_x.retain(|_| {
                        k += 1;
                        keep[k - 1]
                    });
                    front.push(f.clone());
                    front_x.push(u.clone());
                }
                xs.push(u.clone());
                fs.push(f);
                vs.push(if pof[0] >= 0.5 {
                    0.0
                } else {
                    vs.iter().copied().fold(0.0, f64::max)
                });
                if let Some(refit) = self.fit_models(&xs, &fs, &vs, false) {
                    let so_far = models.predicted.load(Ordering::Relaxed);
                    refit.predicted.store(so_far, Ordering::Relaxed);
                    models = refit;
                }
            }
            taken.push(u.clone());
            out.push(self.design_of(&u));
        }
        let predicted = models.predicted.load(Ordering::Relaxed);
        self.record(
            t_fit,
            t1.elapsed().as_secs_f64(),
            xs.len() - b,
            search,
            predicted,
        );
        out
    }

    fn record(&mut self, fit: f64, acquisition: f64, points: usize, search: bool, predicted: u64) {
        let evaluations = self.told;
        let c = &mut self.cost;
        c.iterations += 1;
        c.fit_seconds += fit;
        c.last_fit_seconds = fit;
        c.acquisition_seconds += acquisition;
        c.last_acquisition_seconds = acquisition;
        c.training_points = points;
        c.predictions += predicted;
        c.per_iteration.push(IterationCost {
            evaluations,
            training_points: points,
            hyperparameter_search: search,
            fit_seconds: fit,
            acquisition_seconds: acquisition,
            predictions: predicted,
        });
    }
}

/// Feasibility-first non-domination depth: for each design, how many others are better,
/// by a lower `keys` (violation) or, at an equal one, by dominating `fs` where `ranked(a)`.
fn depths(keys: &[f64], fs: &[&[f64]], ranked: impl Fn(usize) -> bool) -> Vec<usize> {
    let n = keys.len();
    (0..n)
        .map(|a| {
            (0..n)
                .filter(|&b| {
                    keys[b] < keys[a]
                        || (keys[b] == keys[a] && ranked(a) && dominates(fs[b], fs[a]))
                })
                .count()
        })
        .collect()
}

/// Training points of the model [`prediction_seconds`] times.
pub const UNIT_POINTS: usize = 128;

impl Optimiser for Ego {
    fn name(&self) -> &'static str {
        "ego"
    }

    fn ask(&mut self, rng: &mut ChaCha8Rng, n: usize, seeds: &[Vec<f64>]) -> Vec<Vec<f64>> {
        if self.evaluated.is_empty() {
            return self.initial_design(rng, self.initial.min(n), seeds);
        }
        let b = self.batch.min(n);
        self.next_batch(rng, b, true)
    }

    fn tell(&mut self, evaluated: Vec<Individual>) {
        self.told += evaluated.len();
        self.evaluated.extend(evaluated);
    }

    fn population(&self) -> Vec<Individual> {
        let ok: Vec<&Individual> = self.evaluated.iter().filter(|i| i.feasible()).collect();
        ok.iter()
            .filter(|i| !ok.iter().any(|j| dominates(&j.f, &i.f)))
            .map(|i| (*i).clone())
            .collect()
    }

    fn save(&self) -> Result<Vec<u8>> {
        encode(self)
    }

    fn diagnostics(&self) -> Diagnostics {
        cost::diagnostics(&self.cost, self.batch)
    }

    fn batch(&self) -> Option<usize> {
        Some(self.batch)
    }

    fn set_threads(&mut self, threads: usize) {
        self.threads = threads;
    }
}

//! The fit's simulations: the traces of every log at a parameter vector, run in parallel
//! and kept in a cache (a Jacobian's columns and the line search revisit points), and the
//! residuals they give against the logs.

use super::{interpolate, Log};
use crate::problem::fmu_problem::FmuProblem;
use std::collections::{BTreeMap, HashMap};
use std::sync::Arc;

/// The fit's simulations with a cache: the traces of every log at a parameter vector.
pub(super) struct Simulator<'a> {
    pub(super) problem: &'a FmuProblem,
    pub(super) logs: &'a [Log],
    pub(super) dt: f64,
    pub(super) threads: usize,
    pub(super) cache: HashMap<Vec<u64>, Arc<Vec<Trace>>>,
    pub(super) order: Vec<Vec<u64>>,
    pub(super) simulations: usize,
}

pub(super) type Trace = crate::problem::fmu_problem::Trace;

impl Simulator<'_> {
    pub(super) fn traces(&mut self, points: &[Vec<f64>]) -> Result<Vec<Arc<Vec<Trace>>>, String> {
        let keys: Vec<Vec<u64>> = points
            .iter()
            .map(|x| x.iter().map(|v| v.to_bits()).collect())
            .collect();
        let mut todo: Vec<(usize, usize)> = Vec::new();
        let mut seen = Vec::new();
        for (i, k) in keys.iter().enumerate() {
            if !self.cache.contains_key(k) && !seen.contains(k) {
                seen.push(k.clone());
                for l in 0..self.logs.len() {
                    todo.push((i, l));
                }
            }
        }
        let outputs: Vec<Vec<&str>> = self
            .logs
            .iter()
            .map(|l| l.channels.iter().map(|c| c.spec.output.as_str()).collect())
            .collect();
        let problem = self.problem;
        let dt = self.dt;
        let results: Vec<std::result::Result<Trace, String>> = std::thread::scope(|s| {
            let chunks: Vec<Vec<(usize, usize)>> = (0..self.threads.max(1))
                .map(|w| {
                    todo.iter()
                        .copied()
                        .skip(w)
                        .step_by(self.threads.max(1))
                        .collect()
                })
                .collect();
            let handles: Vec<_> = chunks
                .into_iter()
                .map(|chunk| {
                    let outputs = &outputs;
                    s.spawn(move || {
                        chunk
                            .into_iter()
                            .map(|(i, l)| {
                                let r = problem
                                    .trace(&points[i], l, &outputs[l], dt)
                                    .map_err(|e| format!("{e:#}"));
                                ((i, l), r)
                            })
                            .collect::<Vec<_>>()
                    })
                })
                .collect();
            let mut all: Vec<((usize, usize), std::result::Result<Trace, String>)> = handles
                .into_iter()
                .flat_map(|h| h.join().unwrap_or_default())
                .collect();
            all.sort_by_key(|(k, _)| *k);
            all.into_iter().map(|(_, r)| r).collect()
        });
        self.simulations += results.len();
        let mut by_point: BTreeMap<usize, Vec<Trace>> = BTreeMap::new();
        for ((i, _), r) in todo.iter().zip(results) {
            by_point.entry(*i).or_default().push(r?);
        }
        let fresh: BTreeMap<Vec<u64>, Arc<Vec<Trace>>> = by_point
            .into_iter()
            .map(|(i, traces)| (keys[i].clone(), Arc::new(traces)))
            .collect();
        let out = keys
            .iter()
            .map(|k| {
                fresh
                    .get(k)
                    .or_else(|| self.cache.get(k))
                    .cloned()
                    .ok_or("a trace went missing")
            })
            .collect::<std::result::Result<Vec<_>, _>>()?;
        // Kept for the next batches (the Jacobian's base point, the report), the oldest
        // dropped beyond 64 parameter vectors.
        for (k, v) in fresh {
            self.order.push(k.clone());
            self.cache.insert(k, v);
        }
        while self.order.len() > 64 {
            let old = self.order.remove(0);
            self.cache.remove(&old);
        }
        Ok(out)
    }

    /// Residuals at estimated values `z` (the parameters, then the logs' shifts) from traces.
    fn residuals(&self, traces: &[Trace], z: &[f64], p: usize) -> Vec<f64> {
        let mut r = Vec::new();
        for (l, log) in self.logs.iter().enumerate() {
            let shift = log.shift.map_or(0.0, |k| z[p + k]);
            let (t, series) = &traces[l];
            for c in &log.channels {
                let y = &series
                    .iter()
                    .find(|(n, _)| *n == c.spec.output)
                    .expect("output traced")
                    .1;
                for (k, tk) in log.times.iter().enumerate() {
                    r.push(c.factor * (interpolate(t, y, tk + shift) - c.values[k]));
                }
            }
        }
        r
    }

    pub(super) fn eval(&mut self, zs: &[Vec<f64>], p: usize) -> Result<Vec<Vec<f64>>, String> {
        let points: Vec<Vec<f64>> = zs.iter().map(|z| z[..p].to_vec()).collect();
        let traces = self.traces(&points)?;
        Ok(zs
            .iter()
            .zip(traces)
            .map(|(z, t)| self.residuals(&t, z, p))
            .collect())
    }
}

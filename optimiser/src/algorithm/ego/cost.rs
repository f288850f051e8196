//! What EGO's models cost it: per iteration and in all, reported as the run's
//! [`Diagnostics`] (summary.json's "surrogate" section and the progress line's text), and
//! the timed cost of one prediction that `auto`'s measured cost ratio divides by.

use super::{fit, Diagnostics, ACQUISITION_CHUNK, MAX_TRAIN, UNIT_POINTS};
use ndarray::{Array1, Array2};
use rand::Rng;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};
use std::time::Instant;

/// The surrogate's own cost, for the summary and the progress line.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct SurrogateCost {
    pub iterations: u64,
    /// Model fitting (hyperparameter search or reuse) [s], in total and in the last iteration.
    pub fit_seconds: f64,
    pub last_fit_seconds: f64,
    /// Acquisition (search on the models, believer refits) [s].
    pub acquisition_seconds: f64,
    pub last_acquisition_seconds: f64,
    /// Training points of the last iteration's models.
    pub training_points: usize,
    /// Hyperparameter searches so far (the other iterations reused them).
    pub hyperparameter_searches: u64,
    /// Designs the models were asked to predict at (each prediction is every objective's
    /// mean and variance, and the violation's), over all iterations.
    pub predictions: u64,
    /// Each iteration's cost, in order.
    pub per_iteration: Vec<IterationCost>,
}

/// What one EGO iteration spent on its models.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct IterationCost {
    /// Evaluations before the iteration asked for its batch.
    pub evaluations: usize,
    /// Training points of its models.
    pub training_points: usize,
    /// Whether it searched the hyperparameters (else it reused them).
    pub hyperparameter_search: bool,
    pub fit_seconds: f64,
    pub acquisition_seconds: f64,
    /// Designs predicted at: the acquisition search's candidates and the believer's.
    pub predictions: u64,
}

/// EGO's report of its own work: the "surrogate" section and the progress text.
pub(super) fn diagnostics(c: &SurrogateCost, batch: usize) -> Diagnostics {
    let mut summary = serde_json::Map::new();
    summary.insert(
        "surrogate".into(),
        serde_json::json!({
            "batch": batch,
            "iterations": c.iterations,
            "fit_seconds": c.fit_seconds,
            "acquisition_seconds": c.acquisition_seconds,
            "last_fit_seconds": c.last_fit_seconds,
            "last_acquisition_seconds": c.last_acquisition_seconds,
            "training_points": c.training_points,
            "max_training_points": MAX_TRAIN,
            "hyperparameter_searches": c.hyperparameter_searches,
            "predictions": c.predictions,
            "per_iteration": c.per_iteration,
        }),
    );
    let brief = format!(
        ", models {:.2} s + {:.2} s",
        c.last_fit_seconds, c.last_acquisition_seconds
    );
    let full = format!(
        ", models {:.2} s + acquisition {:.2} s this iteration ({:.1} s + {:.1} s in all, {} training points)",
        c.last_fit_seconds, c.last_acquisition_seconds, c.fit_seconds, c.acquisition_seconds, c.training_points
    );
    Diagnostics {
        summary,
        cost_ratio: None,
        progress: Some((brief, full)),
    }
}

/// Seconds one model of [`UNIT_POINTS`] training points in `d` variables takes to predict
/// the mean and variance at one design, on this thread: the unit of `--algorithm auto`'s
/// cost model. Timed on a fixed data set (the best of three passes over 128 designs, in the
/// acquisition's blocks).
///
/// ```
/// let s = orca_optimiser::algorithm::ego::prediction_seconds(8);
/// assert!(s > 0.0 && s < 0.1);
/// ```
pub fn prediction_seconds(d: usize) -> f64 {
    let d = d.max(1);
    let mut rng = <ChaCha8Rng as rand::SeedableRng>::seed_from_u64(7);
    let n = UNIT_POINTS;
    let x = Array2::from_shape_fn((n, d), |_| rng.random::<f64>());
    let y = Array1::from_iter(
        x.rows()
            .into_iter()
            .map(|r| r.iter().map(|v| (3.0 * v).sin()).sum::<f64>()),
    );
    let at = Array2::from_shape_fn((n, d), |_| rng.random::<f64>());
    let Some(gp) = fit(&x, &y, Some(&vec![1.0; d]), false) else {
        return 1e-4;
    };
    (0..3)
        .map(|_| {
            let t = Instant::now();
            for a in (0..n).step_by(ACQUISITION_CHUNK) {
                let rows = at.slice(ndarray::s![a..(a + ACQUISITION_CHUNK).min(n), ..]);
                std::hint::black_box(gp.predict(&rows));
            }
            t.elapsed().as_secs_f64() / n as f64
        })
        .fold(f64::INFINITY, f64::min)
        .max(1e-9)
}

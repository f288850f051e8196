//! The acquisition's predictor against egobox-gp's, side by side in one run (docs/ego.md):
//! a fit with fixed hyperparameters and a prediction of the mean and variance in the
//! acquisition's blocks of 12 designs, at 128, 250 and 375 training points in 8 variables.
//! Run: cargo bench -p orca-optimiser --bench kriging

use egobox_gp::correlation_models::Matern52Corr;
use egobox_gp::mean_models::ConstantMean;
use egobox_gp::{GaussianProcess, ThetaTuning};
use linfa::prelude::*;
use ndarray::{s, Array1, Array2};
use orca_optimiser::algorithm::ego::kriging::Kriging;
use rand::{Rng, SeedableRng};
use std::hint::black_box;
use std::time::Instant;

/// The best of `passes` timings of `f` [s].
fn best(passes: usize, mut f: impl FnMut()) -> f64 {
    (0..passes)
        .map(|_| {
            let t = Instant::now();
            f();
            t.elapsed().as_secs_f64()
        })
        .fold(f64::INFINITY, f64::min)
}

fn main() {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
    let d = 8;
    println!("| training points | fit: egobox [ms] | fit: ours [ms] | ratio | prediction: egobox [us] | prediction: ours [us] | ratio |");
    println!("|---|---|---|---|---|---|---|");
    for n in [128usize, 250, 375] {
        let x = Array2::from_shape_fn((n, d), |_| rng.random::<f64>());
        let y = Array1::from_iter(
            x.rows()
                .into_iter()
                .map(|r| r.iter().map(|v| (3.0 * v).sin()).sum::<f64>()),
        );
        let theta = vec![1.0; d];
        let egobox = || {
            GaussianProcess::<f64, ConstantMean, Matern52Corr>::params(
                ConstantMean::default(),
                Matern52Corr::default(),
            )
            .theta_tuning(ThetaTuning::Fixed(Array1::from_vec(theta.clone())))
            .nugget(1e-8)
            .fit(&Dataset::new(x.clone(), y.clone()))
            .expect("egobox fit")
        };
        let ours = || Kriging::fit(&x, &y, &theta, 1e-8).expect("fit");
        let fit_e = best(5, || {
            black_box(egobox());
        });
        let fit_o = best(5, || {
            black_box(ours());
        });
        let (gp, k) = (egobox(), ours());
        let at = Array2::from_shape_fn((1200, d), |_| rng.random::<f64>());
        let pred_e = best(5, || {
            for c in 0..100 {
                black_box(
                    gp.predict_valvar(&at.slice(s![c * 12..c * 12 + 12, ..]))
                        .ok(),
                );
            }
        }) / 1200.0;
        let pred_o = best(5, || {
            for c in 0..100 {
                black_box(k.predict(&at.slice(s![c * 12..c * 12 + 12, ..])));
            }
        }) / 1200.0;
        println!(
            "| {n} | {:.2} | {:.2} | {:.1} | {:.1} | {:.1} | {:.1} |",
            fit_e * 1e3,
            fit_o * 1e3,
            fit_e / fit_o,
            pred_e * 1e6,
            pred_o * 1e6,
            pred_e / pred_o
        );
    }
}

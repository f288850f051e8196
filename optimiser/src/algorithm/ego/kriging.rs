//! The Kriging predictor EGO's acquisition calls thousands of times an iteration, built
//! from the hyperparameters egobox-gp found: the same model (ordinary Kriging, Matérn 5/2,
//! inputs and outputs normalised as egobox does), with the correlation matrix factorised
//! once a fit and its inverse factor kept, so that the variance of a block of designs is one
//! matrix product instead of a triangular solve per design (docs/ego.md gives the
//! measured cost). Refits with fixed hyperparameters (the Kriging believer) need no egobox
//! call at all.

use nalgebra::DMatrix;
use ndarray::{Array1, Array2, ArrayView2, Axis};

/// sqrt(5), the Matérn 5/2 correlation's scale.
const SQRT5: f64 = 2.236_067_977_499_79;

/// A fitted ordinary Kriging model of one output.
#[derive(Clone, Debug)]
pub struct Kriging {
    x_mean: Vec<f64>,
    y_mean: f64,
    y_std: f64,
    /// sqrt(5) theta_j times the normalised training inputs, row after row (n x d).
    scaled: Vec<f64>,
    d: usize,
    /// sqrt(5) theta_j / x_std_j: a design's scale on the way in.
    scale: Vec<f64>,
    theta: Vec<f64>,
    beta: f64,
    /// R^-1 (y - beta), normalised.
    gamma: Array1<f64>,
    /// R^-1 1.
    ones: Array1<f64>,
    /// 1' R^-1 1.
    ones_norm: f64,
    /// The transposed inverse of R's Cholesky factor, n x n.
    inverse_factor_t: Array2<f64>,
    /// The process variance, in the output's units squared.
    sigma2: f64,
}

/// Column means and standard deviations (one degree of freedom; a constant column's
/// deviation is 1), as egobox-gp normalises.
fn normalisation(columns: impl Iterator<Item = Vec<f64>>) -> (Vec<f64>, Vec<f64>) {
    columns
        .map(|c| {
            let n = c.len() as f64;
            let mean = c.iter().sum::<f64>() / n;
            let var = c.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1.0);
            let sd = var.sqrt();
            (mean, if sd == 0.0 { 1.0 } else { sd })
        })
        .unzip()
}

/// The Matérn 5/2 correlation of two scaled points.
#[inline]
fn correlation(a: &[f64], b: &[f64]) -> f64 {
    let mut product = 1.0;
    let mut sum = 0.0;
    for (p, q) in a.iter().zip(b) {
        let u = (p - q).abs();
        product *= 1.0 + u + u * u / 3.0;
        sum += u;
    }
    product * super::improvement::exp_or_zero(-sum)
}

impl Kriging {
    /// Fits the model of `y` at the rows of `x` with the correlation lengths' inverses
    /// `theta` (egobox-gp's, for inputs normalised by their mean and deviation) and the
    /// correlation matrix's diagonal raised by `nugget`; `None` where the matrix is not
    /// positive definite or there are fewer than two points.
    ///
    /// ```
    /// use ndarray::{array, Array1};
    /// use orca_optimiser::algorithm::ego::kriging::Kriging;
    /// let x = array![[0.0], [0.5], [1.0]];
    /// let y: Array1<f64> = array![0.0, 0.25, 1.0];
    /// let k = Kriging::fit(&x, &y, &[1.0], 1e-10).unwrap();
    /// let (mean, var) = k.predict(&array![[0.5], [0.75]].view());
    /// assert!((mean[0] - 0.25).abs() < 1e-6 && var[0] < 1e-6 && var[1] > 0.0);
    /// ```
    pub fn fit(x: &Array2<f64>, y: &Array1<f64>, theta: &[f64], nugget: f64) -> Option<Kriging> {
        let (n, d) = x.dim();
        if n < 2 || theta.len() != d || y.len() != n {
            return None;
        }
        let (x_mean, x_std) = normalisation(x.columns().into_iter().map(|c| c.to_vec()));
        let (y_mean, y_std) = normalisation(std::iter::once(y.to_vec()));
        let (y_mean, y_std) = (y_mean[0], y_std[0]);
        let scale: Vec<f64> = (0..d).map(|j| SQRT5 * theta[j] / x_std[j]).collect();
        let scaled: Vec<f64> = (0..n * d)
            .map(|k| (x[[k / d, k % d]] - x_mean[k % d]) * scale[k % d])
            .collect();
        let rows: Vec<&[f64]> = scaled.chunks_exact(d).collect();
        let mut r = DMatrix::<f64>::zeros(n, n);
        for i in 0..n {
            r[(i, i)] = 1.0 + nugget;
            for k in 0..i {
                let c = correlation(rows[i], rows[k]);
                r[(i, k)] = c;
                r[(k, i)] = c;
            }
        }
        let l = r.cholesky()?.unpack();
        let inverse = l.solve_lower_triangular(&DMatrix::identity(n, n))?;
        if inverse.iter().any(|v| !v.is_finite()) {
            return None;
        }
        let yn = nalgebra::DVector::from_iterator(n, y.iter().map(|v| (v - y_mean) / y_std));
        let ft = inverse.column_sum();
        let yt = &inverse * &yn;
        let ones_norm = ft.dot(&ft);
        let beta = ft.dot(&yt) / ones_norm;
        let rho = &yt - &ft * beta;
        let sigma2 = rho.dot(&rho) / n as f64 * y_std * y_std;
        let gamma = inverse.tr_mul(&rho);
        let ones = inverse.tr_mul(&ft);
        // Row-major (L^-1)', so that a block of correlations times it is L^-1 c' per row.
        let inverse_factor_t = Array2::from_shape_fn((n, n), |(i, k)| inverse[(k, i)]);
        Some(Kriging {
            x_mean,
            y_mean,
            y_std,
            scaled,
            d,
            scale,
            theta: theta.to_vec(),
            beta,
            gamma: Array1::from_iter(gamma.iter().copied()),
            ones: Array1::from_iter(ones.iter().copied()),
            ones_norm,
            inverse_factor_t,
            sigma2,
        })
    }

    /// The hyperparameters the model was fitted with.
    pub fn theta(&self) -> &[f64] {
        &self.theta
    }

    /// Training points.
    pub fn points(&self) -> usize {
        self.scaled.len() / self.d
    }

    /// Correlations of each row of `x` (design units) with the training points, m x n.
    fn correlations(&self, x: &ArrayView2<f64>) -> Array2<f64> {
        let d = self.d;
        let mut c = Array2::zeros((x.nrows(), self.points()));
        let mut point = vec![0.0; d];
        for (i, mut row) in c.axis_iter_mut(Axis(0)).enumerate() {
            for j in 0..d {
                point[j] = (x[[i, j]] - self.x_mean[j]) * self.scale[j];
            }
            for (v, t) in row.iter_mut().zip(self.scaled.chunks_exact(d)) {
                *v = correlation(&point, t);
            }
        }
        c
    }

    /// The mean at each row of `x`.
    ///
    /// # Panics
    /// If `x` has fewer columns than the training inputs, as a matrix product of the wrong
    /// shape does.
    pub fn predict_mean(&self, x: &ArrayView2<f64>) -> Array1<f64> {
        let c = self.correlations(x);
        c.dot(&self.gamma)
            .mapv(|v| self.y_mean + self.y_std * (self.beta + v))
    }

    /// The mean and the variance (at least zero) at each row of `x`: egobox-gp's
    /// `predict_valvar` of the same model.
    ///
    /// # Panics
    /// If `x` has fewer columns than the training inputs.
    pub fn predict(&self, x: &ArrayView2<f64>) -> (Array1<f64>, Array1<f64>) {
        let c = self.correlations(x);
        let mean = c
            .dot(&self.gamma)
            .mapv(|v| self.y_mean + self.y_std * (self.beta + v));
        let solved = c.dot(&self.inverse_factor_t);
        let explained = solved.map_axis(Axis(1), |r| r.dot(&r));
        let trend = c.dot(&self.ones).mapv(|v| v - 1.0);
        let var = ndarray::Zip::from(&explained)
            .and(&trend)
            .map_collect(|q, t| (self.sigma2 * (1.0 - q + t * t / self.ones_norm)).max(0.0));
        (mean, var)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use egobox_gp::correlation_models::Matern52Corr;
    use egobox_gp::mean_models::ConstantMean;
    use egobox_gp::{GaussianProcess, ThetaTuning};
    use linfa::prelude::*;
    use rand::{Rng, SeedableRng};

    /// The same model as egobox-gp's: its searched hyperparameters, then predictions at
    /// random designs, means and variances to 1e-7 of the output's scale.
    #[test]
    fn predicts_as_egobox_does() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
        for (n, d) in [(20, 2), (90, 5), (250, 8)] {
            let x = Array2::from_shape_fn((n, d), |_| rng.random::<f64>());
            let y = Array1::from_iter(x.rows().into_iter().map(|r| {
                r.iter()
                    .enumerate()
                    .map(|(j, v)| ((j + 2) as f64 * v).sin())
                    .sum::<f64>()
                    + 3.0
            }));
            let gp = GaussianProcess::<f64, ConstantMean, Matern52Corr>::params(
                ConstantMean::default(),
                Matern52Corr::default(),
            )
            .n_start(1)
            .nugget(1e-8)
            .fit(&Dataset::new(x.clone(), y.clone()))
            .unwrap();
            let theta = gp.theta().to_vec();
            let k = Kriging::fit(&x, &y, &theta, 1e-8).unwrap();
            let at = Array2::from_shape_fn((37, d), |_| rng.random::<f64>() * 1.2 - 0.1);
            let (m0, v0) = gp.predict_valvar(&at).unwrap();
            let (m1, v1) = k.predict(&at.view());
            let m2 = k.predict_mean(&at.view());
            let scale = gp.variance().sqrt().max(1e-3);
            for i in 0..at.nrows() {
                assert!(
                    (m0[i] - m1[i]).abs() < 1e-7 * scale,
                    "{n}: mean {} against {}",
                    m1[i],
                    m0[i]
                );
                assert_eq!(m1[i], m2[i]);
                assert!(
                    (v0[i] - v1[i]).abs() < 1e-7 * scale * scale,
                    "{n}: variance {} against {}",
                    v1[i],
                    v0[i]
                );
            }
            assert!((k.sigma2 - gp.variance()).abs() < 1e-9 * gp.variance());
            // And a fixed-hyperparameter egobox fit (the believer's) is the same model.
            let fixed = GaussianProcess::<f64, ConstantMean, Matern52Corr>::params(
                ConstantMean::default(),
                Matern52Corr::default(),
            )
            .theta_tuning(ThetaTuning::Fixed(Array1::from_vec(theta.clone())))
            .nugget(1e-8)
            .fit(&Dataset::new(x.clone(), y.clone()))
            .unwrap();
            let (m3, _) = fixed.predict_valvar(&at).unwrap();
            assert!((m3[0] - m1[0]).abs() < 1e-7 * scale);
        }
    }

    #[test]
    fn a_training_point_is_reproduced_with_no_variance() {
        // Eleven distinct designs.
        let x = Array2::from_shape_fn((11, 3), |(i, j)| ((i * 7 + j * 3) % 11) as f64 / 10.0);
        let y = Array1::from_iter((0..11).map(|i| (i as f64).cos()));
        let k = Kriging::fit(&x, &y, &[2.0, 1.0, 0.5], 1e-10).unwrap();
        let (m, v) = k.predict(&x.view());
        for i in 0..11 {
            assert!((m[i] - y[i]).abs() < 1e-5, "{} against {}", m[i], y[i]);
            assert!(v[i] < 1e-6);
        }
        // Two points, duplicated with no nugget: not positive definite.
        let dup = Array2::from_shape_fn((2, 1), |_| 0.5);
        assert!(Kriging::fit(&dup, &Array1::from_vec(vec![0.0, 1.0]), &[1.0], 0.0).is_none());
        assert!(Kriging::fit(
            &dup.slice(ndarray::s![..1, ..]).to_owned(),
            &Array1::zeros(1),
            &[1.0],
            0.0
        )
        .is_none());
    }
}

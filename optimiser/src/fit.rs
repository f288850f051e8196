//! Parameter estimation: a bounded Levenberg-Marquardt least-squares search with
//! finite-difference Jacobians evaluated in batches (so that the simulations of one
//! Jacobian run in parallel), resumable between iterations, and the statistics an engineer
//! reads off the optimum: approximate 95 % confidence intervals from the Jacobian and the
//! residual variance, the correlation matrix, and which parameters the data do not
//! determine. `orca-opt fit` (the `fitting` module) feeds it the residuals of logged runs.
//!
//! Jacobians are central differences of 1 % of each parameter's range: large enough to step
//! over the roughness an adaptive solver leaves in a model's outputs, small enough that the
//! truncation error stays near 0.1 %.
//!
//! The search works in scaled coordinates u = (x - lower) / (upper - lower) in [0, 1]: a
//! step solves (J'J + lambda diag(J'J)) du = -J'r and is projected onto the bounds; it is
//! taken when the sum of squares falls, lambda shrinking by 3, and otherwise tried again
//! with lambda four times larger.

use nalgebra::{DMatrix, DVector};
use serde::{Deserialize, Serialize};

/// Settings of the search.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct LmSettings {
    /// Iterations (Jacobians) at most per start.
    pub max_iterations: usize,
    /// Finite-difference step as a fraction of each parameter's range (central differences).
    pub fd_step: f64,
    /// Stop when an accepted step lowers the sum of squares by less than this fraction.
    pub ftol: f64,
    /// Stop when the step in scaled coordinates is shorter than this.
    pub xtol: f64,
}

impl Default for LmSettings {
    fn default() -> Self {
        LmSettings {
            max_iterations: 40,
            fd_step: 1e-2,
            ftol: 1e-9,
            xtol: 1e-7,
        }
    }
}

/// Where a search stands: enough to resume it (it is written to the checkpoint).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct LmState {
    /// The current parameters (physical units).
    pub x: Vec<f64>,
    /// Sum of squared residuals at `x` (`None` until evaluated).
    pub ssr: Option<f64>,
    pub lambda: f64,
    pub iterations: usize,
    /// Residual vectors evaluated (simulations, before any caching by the caller).
    pub evaluations: usize,
    /// Why it stopped, once it has.
    pub stopped: Option<String>,
}

impl LmState {
    pub fn new(x: Vec<f64>) -> LmState {
        LmState {
            x,
            ssr: None,
            lambda: 1e-3,
            iterations: 0,
            evaluations: 0,
            stopped: None,
        }
    }
}

/// Evaluates residual vectors at a batch of points (physical units); one error fails all.
pub type Residuals<'a> = dyn FnMut(&[Vec<f64>]) -> Result<Vec<Vec<f64>>, String> + 'a;

fn ssr(r: &[f64]) -> f64 {
    r.iter().map(|v| v * v).sum()
}

/// The Jacobian dr/dx at `x` (physical units) by central differences, one-sided next to a
/// bound, with the residuals `r0` at `x`. Central differences keep the truncation error
/// at the step's square (docs/fit.md compares them with fmpy's), at two residual vectors per
/// parameter.
pub fn jacobian(
    eval: &mut Residuals,
    x: &[f64],
    r0: &[f64],
    bounds: &[(f64, f64)],
    fd_step: f64,
) -> Result<DMatrix<f64>, String> {
    let p = x.len();
    let mut points = Vec::with_capacity(2 * p);
    // Per parameter: the indices of its points in the batch (None: x itself) and the span.
    let mut plan = Vec::with_capacity(p);
    for k in 0..p {
        let (lo, hi) = bounds[k];
        let h = fd_step * (hi - lo);
        let (up, down) = (x[k] + h <= hi, x[k] - h >= lo);
        let mut at = |v: f64| {
            let mut y = x.to_vec();
            y[k] = v;
            points.push(y);
            Some(points.len() - 1)
        };
        plan.push(match (up, down) {
            (true, true) => (at(x[k] + h), at(x[k] - h), 2.0 * h),
            (true, false) => (at(x[k] + h), None, h),
            _ => (None, at(x[k] - h), h),
        });
    }
    let rs = eval(&points)?;
    if rs.iter().any(|r| r.len() != r0.len()) {
        return Err("the residual vector changed length".into());
    }
    let mut j = DMatrix::zeros(r0.len(), p);
    for (k, (a, b, span)) in plan.into_iter().enumerate() {
        let ra = a.map_or(r0, |i| &rs[i][..]);
        let rb = b.map_or(r0, |i| &rs[i][..]);
        for i in 0..r0.len() {
            j[(i, k)] = (ra[i] - rb[i]) / span;
        }
    }
    Ok(j)
}

/// Runs (or continues) the search from `state` until it stops; `after_iteration` is called
/// with the state after every iteration and returns false to pause the search there (for a
/// checkpoint and an interruption), leaving `stopped` empty.
///
/// ```
/// use orca_optimiser::fit::{levenberg_marquardt, LmSettings, LmState};
/// // Fit y = a exp(-b t) to exact data: a = 2, b = 0.7.
/// let t: Vec<f64> = (0..20).map(|k| k as f64 * 0.25).collect();
/// let mut eval = |xs: &[Vec<f64>]| -> Result<Vec<Vec<f64>>, String> {
///     Ok(xs.iter().map(|x| t.iter().map(|t| x[0] * (-x[1] * t).exp() - 2.0 * (-0.7 * t).exp()).collect()).collect())
/// };
/// let mut state = LmState::new(vec![1.0, 0.2]);
/// levenberg_marquardt(&mut eval, &[(0.1, 5.0), (0.01, 3.0)], &LmSettings::default(), &mut state, &mut |_| true).unwrap();
/// assert!((state.x[0] - 2.0).abs() < 1e-4 && (state.x[1] - 0.7).abs() < 1e-4, "{:?}", state.x);
/// assert!(state.stopped.is_some());
/// ```
pub fn levenberg_marquardt(
    eval: &mut Residuals,
    bounds: &[(f64, f64)],
    settings: &LmSettings,
    state: &mut LmState,
    after_iteration: &mut dyn FnMut(&LmState) -> bool,
) -> Result<(), String> {
    let p = state.x.len();
    let range: Vec<f64> = bounds.iter().map(|(lo, hi)| hi - lo).collect();
    let mut r = eval(std::slice::from_ref(&state.x))?.remove(0);
    state.evaluations += 1;
    state.ssr = Some(ssr(&r));
    while state.stopped.is_none() {
        if state.iterations >= settings.max_iterations {
            state.stopped = Some(format!("{} iterations", settings.max_iterations));
            break;
        }
        let j = jacobian(eval, &state.x, &r, bounds, settings.fd_step)?;
        state.evaluations += 2 * p;
        // Scaled coordinates: dr/du = dr/dx * range.
        let mut ju = j.clone();
        for k in 0..p {
            ju.column_mut(k).scale_mut(range[k]);
        }
        let jtj = ju.transpose() * &ju;
        let g = ju.transpose() * DVector::from_column_slice(&r);
        let current = state.ssr.unwrap_or(f64::INFINITY);
        let mut accepted = false;
        let mut last_step = f64::INFINITY;
        for _ in 0..12 {
            let mut a = jtj.clone();
            for k in 0..p {
                a[(k, k)] += state.lambda * jtj[(k, k)].max(1e-12);
            }
            let Some(chol) = a.clone().cholesky() else {
                state.lambda *= 4.0;
                continue;
            };
            let du = chol.solve(&(-&g));
            let x_new: Vec<f64> = (0..p)
                .map(|k| (state.x[k] + du[k] * range[k]).clamp(bounds[k].0, bounds[k].1))
                .collect();
            last_step = (0..p)
                .map(|k| ((x_new[k] - state.x[k]) / range[k]).powi(2))
                .sum::<f64>()
                .sqrt();
            if last_step == 0.0 {
                break;
            }
            let r_new = eval(std::slice::from_ref(&x_new))?.remove(0);
            state.evaluations += 1;
            let s_new = ssr(&r_new);
            if s_new < current {
                state.x = x_new;
                r = r_new;
                state.ssr = Some(s_new);
                state.lambda = (state.lambda / 3.0).max(1e-12);
                accepted = true;
                if current - s_new <= settings.ftol * current {
                    state.stopped = Some("the sum of squares no longer falls".into());
                }
                break;
            }
            state.lambda *= 4.0;
        }
        state.iterations += 1;
        if !accepted && state.stopped.is_none() {
            state.stopped = Some("no step lowers the sum of squares".into());
        }
        if accepted && last_step < settings.xtol && state.stopped.is_none() {
            state.stopped = Some("the step is below the tolerance".into());
        }
        if !after_iteration(state) && state.stopped.is_none() {
            return Ok(());
        }
    }
    Ok(())
}

/// What the Jacobian at the optimum says of the estimate.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FitStatistics {
    /// Residual variance s^2 = SSR / (n - p).
    pub variance: f64,
    /// Degrees of freedom n - p.
    pub dof: usize,
    /// Standard errors (infinite where the data do not constrain a parameter).
    pub std_error: Vec<f64>,
    /// Approximate 95 % intervals: value -+ t(0.975, dof) std_error.
    pub ci95: Vec<(f64, f64)>,
    /// The correlation matrix of the estimates.
    pub correlation: Vec<Vec<f64>>,
}

/// The 0.975 quantile of Student's t with `dof` degrees of freedom (Cornish-Fisher
/// expansion about the normal quantile; within 0.1 % for dof >= 5).
///
/// ```
/// let t = orca_optimiser::fit::t975(10);
/// assert!((t - 2.228).abs() < 2e-3, "{t}");
/// assert!((orca_optimiser::fit::t975(100_000) - 1.95996).abs() < 1e-4);
/// ```
pub fn t975(dof: usize) -> f64 {
    let z: f64 = 1.959_963_984_540_054;
    let n = dof.max(1) as f64;
    let (z3, z5, z7) = (z.powi(3), z.powi(5), z.powi(7));
    z + (z3 + z) / (4.0 * n)
        + (5.0 * z5 + 16.0 * z3 + 3.0 * z) / (96.0 * n * n)
        + (3.0 * z7 + 19.0 * z5 + 17.0 * z3 - 15.0 * z) / (384.0 * n * n * n)
}

/// Covariance s^2 (J'J)^-1 at the optimum (through an SVD: directions the data do not see,
/// singular values below 1e-10 of the largest, give infinite variances to the parameters
/// they involve), its intervals and correlations.
///
/// ```
/// use nalgebra::DMatrix;
/// use orca_optimiser::fit::statistics;
/// // A straight line y = a + b t through four points with residuals +-0.1.
/// let j = DMatrix::from_row_slice(4, 2, &[1.0, 0.0, 1.0, 1.0, 1.0, 2.0, 1.0, 3.0]);
/// let r = [0.1, -0.1, -0.1, 0.1];
/// let s = statistics(&j, &r, &[1.0, 2.0]);
/// assert_eq!(s.dof, 2);
/// assert!((s.variance - 0.02).abs() < 1e-12);
/// // var(b) = s^2 / sum (t - mean t)^2 = 0.02 / 5.
/// assert!((s.std_error[1] - (0.02f64 / 5.0).sqrt()).abs() < 1e-12);
/// // Two identical columns: neither is determined.
/// let j2 = DMatrix::from_row_slice(3, 2, &[1.0, 1.0, 2.0, 2.0, 3.0, 3.0]);
/// let s2 = statistics(&j2, &[0.1, 0.0, -0.1], &[1.0, 1.0]);
/// assert!(s2.std_error.iter().all(|e| e.is_infinite()));
/// ```
pub fn statistics(j: &DMatrix<f64>, r: &[f64], x: &[f64]) -> FitStatistics {
    let (n, p) = (j.nrows(), j.ncols());
    let dof = n.saturating_sub(p).max(1);
    let variance = ssr(r) / dof as f64;
    // Columns scaled to unit length, for a well-conditioned decomposition.
    let norms: Vec<f64> = (0..p).map(|k| j.column(k).norm().max(1e-300)).collect();
    let mut js = j.clone();
    for k in 0..p {
        js.column_mut(k).scale_mut(1.0 / norms[k]);
    }
    let svd = (js.transpose() * &js).svd(true, true);
    let smax = svd.singular_values.max();
    let v = svd
        .v_t
        .as_ref()
        .map(|vt| vt.transpose())
        .unwrap_or_else(|| DMatrix::identity(p, p));
    let mut cov = DMatrix::zeros(p, p);
    let mut unseen = vec![false; p];
    for (i, &s) in svd.singular_values.iter().enumerate() {
        let col = v.column(i);
        if s <= 1e-10 * smax || s == 0.0 {
            for k in 0..p {
                if col[k].abs() > 1e-3 {
                    unseen[k] = true;
                }
            }
            continue;
        }
        cov += (col * col.transpose()) / s;
    }
    for a in 0..p {
        for b in 0..p {
            cov[(a, b)] *= variance / (norms[a] * norms[b]);
        }
    }
    let std_error: Vec<f64> = (0..p)
        .map(|k| {
            if unseen[k] {
                f64::INFINITY
            } else {
                cov[(k, k)].max(0.0).sqrt()
            }
        })
        .collect();
    let t = t975(dof);
    let ci95 = (0..p)
        .map(|k| (x[k] - t * std_error[k], x[k] + t * std_error[k]))
        .collect();
    let correlation = (0..p)
        .map(|a| {
            (0..p)
                .map(|b| {
                    if a == b {
                        1.0
                    } else if unseen[a] || unseen[b] {
                        f64::NAN
                    } else {
                        cov[(a, b)] / (std_error[a] * std_error[b])
                    }
                })
                .collect()
        })
        .collect();
    FitStatistics {
        variance,
        dof,
        std_error,
        ci95,
        correlation,
    }
}

/// Correlations above this (in magnitude) mark both parameters as not determined.
pub const CORRELATION_LIMIT: f64 = 0.95;

/// Whether each parameter is determined by the data: its interval no wider than its bounds
/// and no correlation above [`CORRELATION_LIMIT`] with another, with the reason when not.
///
/// ```
/// use orca_optimiser::fit::{determined, FitStatistics};
/// let s = FitStatistics { variance: 1.0, dof: 10, std_error: vec![0.1, 0.1, 5.0],
///     ci95: vec![(0.8, 1.2), (1.8, 2.2), (-7.0, 13.0)],
///     correlation: vec![vec![1.0, 0.2, 0.0], vec![0.2, 1.0, 0.0], vec![0.0, 0.0, 1.0]] };
/// let d = determined(&s, &[(0.0, 2.0), (0.0, 4.0), (0.0, 10.0)], &["a", "b", "c"]);
/// assert_eq!(d[0], None);
/// assert!(d[2].as_deref().unwrap().contains("wider than its bounds"));
/// ```
pub fn determined(s: &FitStatistics, bounds: &[(f64, f64)], names: &[&str]) -> Vec<Option<String>> {
    let p = bounds.len();
    (0..p)
        .map(|k| {
            let (lo, hi) = s.ci95[k];
            let mut why = Vec::new();
            if !(hi - lo).is_finite() {
                why.push("the data do not constrain it (the Jacobian has a direction of no change through it)".to_string());
            } else if hi - lo > bounds[k].1 - bounds[k].0 {
                why.push(format!(
                    "its 95 % interval ({:.4}) is wider than its bounds ({:.4})",
                    hi - lo,
                    bounds[k].1 - bounds[k].0
                ));
            }
            for j in 0..p {
                let c = s.correlation[k][j];
                if j != k && c.abs() > CORRELATION_LIMIT {
                    why.push(format!("correlation {c:.3} with {}", names[j]));
                }
            }
            (!why.is_empty()).then(|| why.join("; "))
        })
        .collect()
}

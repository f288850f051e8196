//! Screening which design variables move which criteria, and which criteria move together:
//! Morris's elementary effects (Morris 1991, with Campolongo et al. 2007's mu*) on random
//! one-at-a-time trajectories through a p-level grid, and Pearson correlations between the
//! criteria over the sampled designs. The paper kept two of its ten jump criteria after such
//! a preliminary analysis; this reproduces and questions that step.

pub mod analysis;

use rand::Rng;
use rand_chacha::ChaCha8Rng;

/// Number of grid levels of the Morris design; the step is p / (2 (p - 1)) = 2/3.
pub const LEVELS: usize = 4;

/// The Morris step in the unit cube.
pub fn delta() -> f64 {
    LEVELS as f64 / (2.0 * (LEVELS as f64 - 1.0))
}

/// One trajectory: k + 1 points in the unit cube, each differing from the previous in one
/// coordinate by +-delta; `order[j]` is the coordinate changed between points j and j + 1.
#[derive(Clone, Debug, PartialEq)]
pub struct Trajectory {
    pub points: Vec<Vec<f64>>,
    pub order: Vec<usize>,
}

/// `r` random Morris trajectories in `k` dimensions (Morris 1991, section 3): a random base
/// point on the grid {0, 1/(p-1), ..., 1} from which every coordinate can move by delta, a
/// random order of the coordinates and random directions.
///
/// ```
/// use orca_optimiser::sensitivity::{delta, trajectories};
/// use rand::SeedableRng;
/// let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
/// let t = trajectories(&mut rng, 3, 5);
/// assert_eq!(t.len(), 5);
/// for tr in &t {
///     assert_eq!(tr.points.len(), 4);
///     for (j, &i) in tr.order.iter().enumerate() {
///         let step = tr.points[j + 1][i] - tr.points[j][i];
///         assert!((step.abs() - delta()).abs() < 1e-12);
///     }
/// }
/// ```
pub fn trajectories(rng: &mut ChaCha8Rng, k: usize, r: usize) -> Vec<Trajectory> {
    let d = delta();
    let grid = LEVELS - 1;
    (0..r)
        .map(|_| {
            // Base levels from which +delta stays inside: 0 .. p/2 - 1 (of p - 1 steps).
            let mut x: Vec<f64> = (0..k)
                .map(|_| rng.random_range(0..LEVELS / 2) as f64 / grid as f64)
                .collect();
            let up: Vec<bool> = (0..k).map(|_| rng.random_bool(0.5)).collect();
            // Start at the lower or upper end of each coordinate's step.
            for i in 0..k {
                if !up[i] {
                    x[i] += d;
                }
            }
            let mut order: Vec<usize> = (0..k).collect();
            for i in (1..k).rev() {
                order.swap(i, rng.random_range(0..=i));
            }
            let mut points = vec![x.clone()];
            for &i in &order {
                x[i] += if up[i] { d } else { -d };
                points.push(x.clone());
            }
            Trajectory { points, order }
        })
        .collect()
}

/// Morris statistics of one criterion with respect to one variable.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Effect {
    /// Mean of the elementary effects.
    pub mu: f64,
    /// Mean of their absolute values (Campolongo's mu*), the usual importance measure.
    pub mu_star: f64,
    /// Their standard deviation (non-linearity or interactions).
    pub sigma: f64,
    /// How many elementary effects went in (trajectories whose two runs both succeeded).
    pub n: usize,
}

/// Elementary effects from the trajectories and each point's criteria (`None` where the run
/// failed): `result[c][i]` is criterion c against variable i. An effect is the change of the
/// criterion per unit of the variable's normalised range: (y(x + delta e_i) - y(x)) / delta.
pub fn effects(
    trajectories: &[Trajectory],
    values: &[Vec<Option<Vec<f64>>>],
    criteria: usize,
) -> Vec<Vec<Effect>> {
    let k = trajectories.first().map_or(0, |t| t.order.len());
    let d = delta();
    let mut ee: Vec<Vec<Vec<f64>>> = vec![vec![Vec::new(); k]; criteria];
    for (t, vals) in trajectories.iter().zip(values) {
        for (j, &i) in t.order.iter().enumerate() {
            let step = t.points[j + 1][i] - t.points[j][i];
            if let (Some(a), Some(b)) = (&vals[j], &vals[j + 1]) {
                for c in 0..criteria {
                    ee[c][i].push((b[c] - a[c]) / step.signum() / d);
                }
            }
        }
    }
    ee.into_iter()
        .map(|per_var| {
            per_var
                .into_iter()
                .map(|e| {
                    let n = e.len();
                    if n == 0 {
                        return Effect {
                            mu: f64::NAN,
                            mu_star: f64::NAN,
                            sigma: f64::NAN,
                            n,
                        };
                    }
                    let mu = e.iter().sum::<f64>() / n as f64;
                    let mu_star = e.iter().map(|v| v.abs()).sum::<f64>() / n as f64;
                    let sigma = if n > 1 {
                        (e.iter().map(|v| (v - mu).powi(2)).sum::<f64>() / (n - 1) as f64).sqrt()
                    } else {
                        0.0
                    };
                    Effect {
                        mu,
                        mu_star,
                        sigma,
                        n,
                    }
                })
                .collect()
        })
        .collect()
}

/// Pearson correlation matrix of the columns of `rows` (NaN for a constant column).
///
/// ```
/// use orca_optimiser::sensitivity::correlation;
/// let rows = vec![vec![1.0, 2.0, 5.0], vec![2.0, 4.0, 3.0], vec![3.0, 6.0, 4.0]];
/// let c = correlation(&rows);
/// assert!((c[0][1] - 1.0).abs() < 1e-12);
/// assert!((c[0][2] + 0.5).abs() < 1e-12);
/// ```
pub fn correlation(rows: &[Vec<f64>]) -> Vec<Vec<f64>> {
    let m = rows.first().map_or(0, Vec::len);
    let n = rows.len() as f64;
    let mean: Vec<f64> = (0..m)
        .map(|j| rows.iter().map(|r| r[j]).sum::<f64>() / n)
        .collect();
    let cov = |a: usize, b: usize| {
        rows.iter()
            .map(|r| (r[a] - mean[a]) * (r[b] - mean[b]))
            .sum::<f64>()
    };
    (0..m)
        .map(|a| {
            (0..m)
                .map(|b| {
                    let s = (cov(a, a) * cov(b, b)).sqrt();
                    if s > 0.0 {
                        (cov(a, b) / s).clamp(-1.0, 1.0)
                    } else {
                        f64::NAN
                    }
                })
                .collect()
        })
        .collect()
}

/// What a strong correlation between two criteria means for the choice of objectives, one
/// sentence per pair with |r| of at least 0.9, from a correlation matrix such as
/// [`correlation`]'s. Positive: minimising one minimises the other, so one of them is enough
/// as an objective. Negative: minimising one worsens the other, a trade-off, so both belong
/// among the objectives.
///
/// ```
/// use orca_optimiser::sensitivity::correlation_findings;
/// let names = ["a".to_string(), "b".to_string(), "c".to_string()];
/// let corr = vec![
///     vec![1.0, 0.95, -0.92],
///     vec![0.95, 1.0, 0.1],
///     vec![-0.92, 0.1, 1.0],
/// ];
/// let f = correlation_findings(&names, &corr, |r| format!("{r}"));
/// assert_eq!(f.len(), 2);
/// assert!(f[0].starts_with("a and b move together (r = 0.95)"));
/// assert!(f[1].starts_with("a and c trade off against each other (r = -0.92)"));
/// ```
pub fn correlation_findings(
    names: &[String],
    corr: &[Vec<f64>],
    show: impl Fn(f64) -> String,
) -> Vec<String> {
    let mut out = Vec::new();
    for i in 0..names.len() {
        for j in i + 1..names.len() {
            let r = corr[i][j];
            if r >= 0.9 {
                out.push(format!(
                    "{} and {} move together (r = {}): one of them is enough as an objective",
                    names[i],
                    names[j],
                    show(r)
                ));
            } else if r <= -0.9 {
                out.push(format!(
                    "{} and {} trade off against each other (r = {}): minimising one worsens the other, so both belong among the objectives",
                    names[i],
                    names[j],
                    show(r)
                ));
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    #[test]
    fn effects_of_known_functions() {
        // y0 = 3 x0 - x1 (linear: every effect equals the slope, sigma 0); y1 = x1^2 + x0 x2
        // (x1: non-linear; x0 and x2 interact); x3 moves nothing.
        let mut rng = ChaCha8Rng::seed_from_u64(7);
        let t = trajectories(&mut rng, 4, 40);
        let f = |x: &[f64]| vec![3.0 * x[0] - x[1], x[1] * x[1] + x[0] * x[2]];
        let values: Vec<Vec<Option<Vec<f64>>>> = t
            .iter()
            .map(|tr| tr.points.iter().map(|p| Some(f(p))).collect())
            .collect();
        let e = effects(&t, &values, 2);
        assert!((e[0][0].mu - 3.0).abs() < 1e-12 && e[0][0].sigma < 1e-12);
        assert!((e[0][1].mu + 1.0).abs() < 1e-12 && (e[0][1].mu_star - 1.0).abs() < 1e-12);
        assert_eq!(e[0][2].mu_star, 0.0);
        assert_eq!(e[0][3].mu_star, 0.0);
        assert_eq!(e[1][3].mu_star, 0.0);
        assert!(e[1][1].sigma > 0.1, "x1^2 is non-linear");
        assert!(e[1][2].sigma > 0.1, "x0 x2 interact");
        assert!(e[1][1].mu_star > 0.3);
        assert!(e.iter().flatten().all(|x| x.n == 40));
        // All points stay in the unit cube and on the grid.
        for tr in &t {
            for p in &tr.points {
                for v in p {
                    assert!((0.0..=1.0).contains(v));
                    let level = v * (LEVELS - 1) as f64;
                    assert!((level - level.round()).abs() < 1e-12);
                }
            }
        }
        // A failed run drops the effects it takes part in, and only those.
        let mut broken = values.clone();
        broken[0][1] = None;
        let e2 = effects(&t, &broken, 2);
        let lost: usize = e2[0].iter().map(|x| 40 - x.n).sum();
        assert_eq!(lost, 2);
    }

    #[test]
    fn correlation_of_known_columns() {
        let rows: Vec<Vec<f64>> = (0..50)
            .map(|k| {
                let x = k as f64;
                vec![x, -2.0 * x + 1.0, (x * 0.7).sin(), 4.0]
            })
            .collect();
        let c = correlation(&rows);
        assert!((c[0][1] + 1.0).abs() < 1e-12);
        assert!((c[1][1] - 1.0).abs() < 1e-12);
        assert!(c[0][2].abs() < 0.3);
        assert!(c[0][3].is_nan());
    }
}

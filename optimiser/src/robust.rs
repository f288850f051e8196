//! The sample sets of robust problems: distributions of uncertain settings and the sampling
//! plans (Latin hypercube, Sobol, full grid) that draw one sample set from a run's seed, to
//! be used for every design alike (common random numbers), and how a design's values are
//! summed up over them.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

/// How an uncertain setting varies; in a problem file, e.g.
/// `{ distribution = "uniform", lower = 20.0, upper = 30.0 }`.
///
/// ```
/// use orca_optimiser::robust::Distribution;
/// let d: Distribution = toml::from_str("distribution = \"normal\"\nmean = 25.0\nsd = 2.0\n").unwrap();
/// assert_eq!(d, Distribution::Normal { mean: 25.0, sd: 2.0, lower: None, upper: None });
/// ```
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "distribution", rename_all = "snake_case")]
pub enum Distribution {
    /// Every value in `lower ..= upper` alike.
    Uniform { lower: f64, upper: f64 },
    /// A normal distribution, optionally truncated to `lower ..= upper`.
    Normal {
        mean: f64,
        sd: f64,
        #[serde(default)]
        lower: Option<f64>,
        #[serde(default)]
        upper: Option<f64>,
    },
    /// `points` evenly spaced values from `lower` to `upper`, alike.
    Grid {
        lower: f64,
        upper: f64,
        points: usize,
    },
    /// One of the listed values, alike (road seeds, ISO classes).
    Choice { values: Vec<f64> },
}

impl Distribution {
    /// Refuses what cannot be sampled, naming the reason.
    ///
    /// ```
    /// use orca_optimiser::robust::Distribution;
    /// assert!(Distribution::Uniform { lower: 20.0, upper: 30.0 }.check().is_ok());
    /// let e = Distribution::Normal { mean: 1.0, sd: 0.0, lower: None, upper: None }.check();
    /// assert_eq!(e.unwrap_err(), "sd = 0 must be positive");
    /// ```
    pub fn check(&self) -> Result<(), String> {
        let finite = |v: f64, what: &str| {
            if v.is_finite() {
                Ok(())
            } else {
                Err(format!("{what} = {v} is not a finite number"))
            }
        };
        let ordered = |lo: f64, hi: f64| {
            finite(lo, "lower")?;
            finite(hi, "upper")?;
            if lo > hi {
                Err(format!("lower = {lo} is above upper = {hi}"))
            } else {
                Ok(())
            }
        };
        match self {
            Distribution::Uniform { lower, upper } => ordered(*lower, *upper),
            Distribution::Normal { mean, sd, .. } if !(*sd > 0.0) || !sd.is_finite() => {
                finite(*mean, "mean")?;
                Err(format!("sd = {sd} must be positive"))
            }
            Distribution::Normal {
                mean, lower, upper, ..
            } => {
                finite(*mean, "mean")?;
                ordered(lower.unwrap_or(f64::MIN), upper.unwrap_or(f64::MAX))
            }
            Distribution::Grid {
                lower,
                upper,
                points,
            } => {
                ordered(*lower, *upper)?;
                if *points == 0 {
                    return Err("points = 0: a grid needs at least one point".into());
                }
                Ok(())
            }
            Distribution::Choice { values } => {
                if values.is_empty() {
                    return Err("values = []: a choice needs at least one value".into());
                }
                values.iter().try_for_each(|v| finite(*v, "a value"))
            }
        }
    }

    /// The value at probability `u` in [0, 1): the inverse of the distribution function
    /// (for a grid or a choice, the value whose equal share of [0, 1) holds `u`).
    ///
    /// ```
    /// use orca_optimiser::robust::Distribution;
    /// let speed = Distribution::Uniform { lower: 20.0, upper: 30.0 };
    /// assert_eq!(speed.quantile(0.25), 22.5);
    /// let n = Distribution::Normal { mean: 0.0, sd: 1.0, lower: None, upper: None };
    /// assert!((n.quantile(0.975) - 1.959963984540054).abs() < 1e-12);
    /// let classes = Distribution::Choice { values: vec![3.0, 4.0] };
    /// assert_eq!((classes.quantile(0.49), classes.quantile(0.5)), (3.0, 4.0));
    /// ```
    pub fn quantile(&self, u: f64) -> f64 {
        let u = u.clamp(0.0, 1.0);
        let pick = |n: usize| ((u * n as f64) as usize).min(n - 1);
        match self {
            Distribution::Uniform { lower, upper } => lower + u * (upper - lower),
            Distribution::Normal {
                mean,
                sd,
                lower,
                upper,
            } => {
                let cdf = |x: Option<f64>, default: f64| {
                    x.map_or(default, |x| normal_cdf((x - mean) / sd))
                };
                let (a, b) = (cdf(*lower, 0.0), cdf(*upper, 1.0));
                let p = (a + u * (b - a)).clamp(f64::MIN_POSITIVE, 1.0 - f64::EPSILON / 2.0);
                let x = mean + sd * normal_quantile(p);
                x.clamp(lower.unwrap_or(f64::MIN), upper.unwrap_or(f64::MAX))
            }
            Distribution::Grid {
                lower,
                upper,
                points,
            } => grid_value(*lower, *upper, *points, pick(*points)),
            Distribution::Choice { values } => values[pick(values.len())],
        }
    }

    /// The distinct values of a grid or a choice (for the full-grid plan); `None` for a
    /// continuous distribution.
    ///
    /// ```
    /// use orca_optimiser::robust::Distribution;
    /// let g = Distribution::Grid { lower: 20.0, upper: 30.0, points: 5 };
    /// assert_eq!(g.levels().unwrap(), [20.0, 22.5, 25.0, 27.5, 30.0]);
    /// assert!(Distribution::Uniform { lower: 0.0, upper: 1.0 }.levels().is_none());
    /// ```
    pub fn levels(&self) -> Option<Vec<f64>> {
        match self {
            Distribution::Grid {
                lower,
                upper,
                points,
            } => Some(
                (0..*points)
                    .map(|k| grid_value(*lower, *upper, *points, k))
                    .collect(),
            ),
            Distribution::Choice { values } => Some(values.clone()),
            _ => None,
        }
    }
}

fn grid_value(lower: f64, upper: f64, points: usize, k: usize) -> f64 {
    if points <= 1 {
        lower
    } else {
        lower + (upper - lower) * k as f64 / (points - 1) as f64
    }
}

/// The standard normal distribution function.
fn normal_cdf(z: f64) -> f64 {
    0.5 * libm::erfc(-z / std::f64::consts::SQRT_2)
}

/// The standard normal quantile: Acklam's rational approximation (relative error 1.2e-9),
/// refined by one Halley step on the distribution function to machine precision.
fn normal_quantile(p: f64) -> f64 {
    const A: [f64; 6] = [
        -3.969683028665376e1,
        2.209460984245205e2,
        -2.759285104469687e2,
        1.383_577_518_672_69e2,
        -3.066479806614716e1,
        2.506628277459239,
    ];
    const B: [f64; 5] = [
        -5.447609879822406e1,
        1.615858368580409e2,
        -1.556989798598866e2,
        6.680131188771972e1,
        -1.328068155288572e1,
    ];
    const C: [f64; 6] = [
        -7.784894002430293e-3,
        -3.223964580411365e-1,
        -2.400758277161838,
        -2.549732539343734,
        4.374664141464968,
        2.938163982698783,
    ];
    const D: [f64; 4] = [
        7.784695709041462e-3,
        3.224671290700398e-1,
        2.445134137142996,
        3.754408661907416,
    ];
    let tail = |q: f64| {
        (((((C[0] * q + C[1]) * q + C[2]) * q + C[3]) * q + C[4]) * q + C[5])
            / ((((D[0] * q + D[1]) * q + D[2]) * q + D[3]) * q + 1.0)
    };
    let x = if p < 0.02425 {
        tail((-2.0 * p.ln()).sqrt())
    } else if p > 1.0 - 0.02425 {
        -tail((-2.0 * (1.0 - p).ln()).sqrt())
    } else {
        let q = p - 0.5;
        let r = q * q;
        (((((A[0] * r + A[1]) * r + A[2]) * r + A[3]) * r + A[4]) * r + A[5]) * q
            / (((((B[0] * r + B[1]) * r + B[2]) * r + B[3]) * r + B[4]) * r + 1.0)
    };
    // One Halley step: e = Phi(x) - p, u = e sqrt(2 pi) exp(x^2 / 2).
    let e = normal_cdf(x) - p;
    let u = e * (2.0 * std::f64::consts::PI).sqrt() * (x * x / 2.0).exp();
    x - u / (1.0 + x * u / 2.0)
}

/// How the samples are placed.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Plan {
    /// One sample in each of `samples` equal-probability strata of every setting, the
    /// strata paired at random (from the run's seed).
    LatinHypercube,
    /// The unscrambled Sobol sequence (Joe and Kuo's direction numbers), its points 1 ..=
    /// `samples` (the origin, point 0, is skipped: it would put a normal setting at
    /// minus infinity); at most [`SOBOL_DIMENSIONS`] settings.
    Sobol,
    /// Every combination of the settings' levels (all must be grids or choices); the
    /// first setting varies slowest.
    Grid,
}

/// The most settings a Sobol plan takes (the direction numbers carried here).
pub const SOBOL_DIMENSIONS: usize = 10;

/// Joe and Kuo's primitive polynomials and initial direction numbers of dimensions 2 to 10
/// (s, a, m_1 .. m_s); dimension 1 is van der Corput's sequence.
const SOBOL: [(u32, u32, &[u32]); SOBOL_DIMENSIONS - 1] = [
    (1, 0, &[1]),
    (2, 1, &[1, 3]),
    (3, 1, &[1, 3, 1]),
    (3, 2, &[1, 1, 1]),
    (4, 1, &[1, 1, 3, 3]),
    (4, 4, &[1, 3, 5, 13]),
    (5, 2, &[1, 1, 5, 5, 17]),
    (5, 4, &[1, 1, 5, 5, 5]),
    (5, 7, &[1, 1, 7, 11, 19]),
];

/// Points 0 .. n of the unscrambled Sobol sequence in `dims` dimensions, in Gray-code
/// order (as scipy's `qmc.Sobol(scramble=False)` gives them).
fn sobol_points(dims: usize, n: usize) -> Vec<Vec<f64>> {
    const BITS: usize = 32;
    let directions: Vec<[u32; BITS]> = (0..dims)
        .map(|j| {
            let mut v = [0u32; BITS];
            if j == 0 {
                for (k, vk) in v.iter_mut().enumerate() {
                    *vk = 1 << (BITS - 1 - k);
                }
                return v;
            }
            let (s, a, m) = SOBOL[j - 1];
            let s = s as usize;
            for k in 0..BITS {
                v[k] = if k < s {
                    m[k] << (BITS - 1 - k)
                } else {
                    let mut x = v[k - s] ^ (v[k - s] >> s);
                    for i in 1..s {
                        if (a >> (s - 1 - i)) & 1 == 1 {
                            x ^= v[k - i];
                        }
                    }
                    x
                };
            }
            v
        })
        .collect();
    let mut x = vec![0u32; dims];
    let mut out = Vec::with_capacity(n);
    for i in 0..n {
        if i > 0 {
            let c = (i - 1).trailing_ones() as usize;
            for (xj, v) in x.iter_mut().zip(&directions) {
                *xj ^= v[c.min(BITS - 1)];
            }
        }
        out.push(x.iter().map(|&b| f64::from(b) / 4_294_967_296.0).collect());
    }
    out
}

/// The most samples a sample set may have (a grid's product of points included).
pub const MAX_SAMPLES: usize = 100_000;

/// Draws the sample set of `settings`: `samples` points (for [`Plan::Grid`], every
/// combination; `samples` is then ignored), each one value per setting, from `seed`. The
/// same seed gives the same set.
///
/// ```
/// use orca_optimiser::robust::{draw, Distribution, Plan};
/// let speed = Distribution::Uniform { lower: 20.0, upper: 30.0 };
/// let set = draw(Plan::LatinHypercube, &[speed.clone()], 8, 1).unwrap();
/// // One sample in each 1.25 m/s band.
/// let mut bands: Vec<usize> = set.iter().map(|s| ((s[0] - 20.0) / 1.25) as usize).collect();
/// bands.sort();
/// assert_eq!(bands, (0..8).collect::<Vec<_>>());
/// assert_eq!(set, draw(Plan::LatinHypercube, &[speed], 8, 1).unwrap());
/// ```
pub fn draw(
    plan: Plan,
    settings: &[Distribution],
    samples: usize,
    seed: u64,
) -> Result<Vec<Vec<f64>>, String> {
    for (k, d) in settings.iter().enumerate() {
        d.check()
            .map_err(|e| format!("uncertain setting {}: {e}", k + 1))?;
    }
    if plan != Plan::Grid && samples == 0 {
        return Err("samples = 0: a robust problem needs at least one sample".into());
    }
    // Sizes are checked before anything is allocated: each sample is a simulation of every
    // design, so a set past MAX_SAMPLES is a mistake, not a plan.
    if plan != Plan::Grid && samples > MAX_SAMPLES {
        return Err(format!(
            "samples = {samples}: at most {MAX_SAMPLES} samples (each one a simulation of every design)"
        ));
    }
    if plan == Plan::Grid {
        let mut product: usize = 1;
        for (k, d) in settings.iter().enumerate() {
            let n = match d {
                Distribution::Grid { points, .. } => *points,
                Distribution::Choice { values } => values.len(),
                _ => 1,
            };
            product = product.checked_mul(n).filter(|&p| p <= MAX_SAMPLES).ok_or_else(|| {
                format!(
                    "uncertain setting {}: the full grid would have more than {MAX_SAMPLES} samples (each one a simulation of every design)",
                    k + 1
                )
            })?;
        }
    }
    let unit: Vec<Vec<f64>> = match plan {
        Plan::LatinHypercube => {
            let mut rng = ChaCha8Rng::seed_from_u64(seed);
            let mut columns = Vec::with_capacity(settings.len());
            for _ in settings {
                let mut strata: Vec<usize> = (0..samples).collect();
                // Fisher-Yates, from the seed.
                for i in (1..samples).rev() {
                    let j = rng.random_range(0..=i);
                    strata.swap(i, j);
                }
                let column: Vec<f64> = strata
                    .iter()
                    .map(|&k| (k as f64 + rng.random::<f64>()) / samples as f64)
                    .collect();
                columns.push(column);
            }
            (0..samples)
                .map(|i| columns.iter().map(|c| c[i]).collect())
                .collect()
        }
        Plan::Sobol => {
            if settings.len() > SOBOL_DIMENSIONS {
                return Err(format!(
                    "a Sobol plan takes at most {SOBOL_DIMENSIONS} uncertain settings, not {}: use the Latin hypercube",
                    settings.len()
                ));
            }
            sobol_points(settings.len(), samples + 1).split_off(1)
        }
        Plan::Grid => {
            let levels: Vec<Vec<f64>> = settings
                .iter()
                .enumerate()
                .map(|(k, d)| {
                    d.levels().ok_or_else(|| {
                        format!("uncertain setting {}: the full grid takes grids and choices only, not a continuous distribution", k + 1)
                    })
                })
                .collect::<Result<_, _>>()?;
            let mut out = vec![Vec::new()];
            for l in &levels {
                out = out
                    .into_iter()
                    .flat_map(|prefix| {
                        l.iter().map(move |v| {
                            let mut p = prefix.clone();
                            p.push(*v);
                            p
                        })
                    })
                    .collect();
            }
            return Ok(out);
        }
    };
    Ok(unit
        .iter()
        .map(|u| {
            settings
                .iter()
                .zip(u)
                .map(|(d, u)| d.quantile(*u))
                .collect()
        })
        .collect())
}

/// How a robust objective or constraint sums up a design's values over the samples.
///
/// ```
/// use orca_optimiser::robust::OverSamples;
/// let v = [3.0, 1.0, 4.0, 1.5];
/// assert_eq!(OverSamples::Worst.apply(&v), 4.0);
/// assert_eq!(OverSamples::Mean.apply(&v), 2.375);
/// assert_eq!(OverSamples::Quantile { q: 0.5 }.apply(&v), 2.25);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "over_samples", rename_all = "snake_case")]
pub enum OverSamples {
    /// The mean.
    Mean,
    /// The largest value (objectives are minimised).
    Worst,
    /// The `q` quantile, linearly interpolated between order statistics (numpy's default).
    Quantile { q: f64 },
    /// The mean plus `k` population standard deviations.
    MeanPlusStd { k: f64 },
}

impl OverSamples {
    /// Refuses a quantile outside (0, 1) or a non-finite k, naming it.
    ///
    /// ```
    /// use orca_optimiser::robust::OverSamples;
    /// assert_eq!(OverSamples::Quantile { q: 1.5 }.check().unwrap_err(), "q = 1.5 must lie in (0, 1)");
    /// ```
    pub fn check(&self) -> Result<(), String> {
        match self {
            OverSamples::Quantile { q } if !(*q > 0.0 && *q < 1.0) => {
                Err(format!("q = {q} must lie in (0, 1)"))
            }
            OverSamples::MeanPlusStd { k } if !k.is_finite() => {
                Err(format!("k = {k} is not a finite number"))
            }
            _ => Ok(()),
        }
    }

    /// The summary of `values` (NaN if any value is NaN, or none is given).
    pub fn apply(&self, values: &[f64]) -> f64 {
        if values.is_empty() || values.iter().any(|v| v.is_nan()) {
            return f64::NAN;
        }
        let n = values.len() as f64;
        let mean = values.iter().sum::<f64>() / n;
        match self {
            OverSamples::Mean => mean,
            OverSamples::Worst => values.iter().copied().fold(f64::NEG_INFINITY, f64::max),
            OverSamples::Quantile { q } => {
                let mut v = values.to_vec();
                v.sort_by(f64::total_cmp);
                let h = q * (n - 1.0);
                let (lo, frac) = (h.floor() as usize, h - h.floor());
                let hi = (lo + 1).min(v.len() - 1);
                v[lo] + frac * (v[hi] - v[lo])
            }
            OverSamples::MeanPlusStd { k } => {
                let var = values.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n;
                mean + k * var.sqrt()
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Sizes no machine can hold are refused before anything is allocated (issue 43: a
    /// capacity-overflow panic, an abort at 8 GB, a minute's silence).
    #[test]
    fn sample_sets_too_large_are_refused_before_allocation() {
        let speed = Distribution::Uniform {
            lower: 20.0,
            upper: 30.0,
        };
        for n in [usize::MAX, 1_000_000_000, MAX_SAMPLES + 1] {
            for plan in [Plan::LatinHypercube, Plan::Sobol] {
                let e = draw(plan, std::slice::from_ref(&speed), n, 1).unwrap_err();
                assert!(e.contains(&format!("samples = {n}: at most 100000")), "{e}");
            }
        }
        let grid = |points| Distribution::Grid {
            lower: 0.0,
            upper: 1.0,
            points,
        };
        let e = draw(Plan::Grid, &[grid(usize::MAX)], 0, 1).unwrap_err();
        assert!(e.contains("more than 100000 samples"), "{e}");
        let e = draw(Plan::Grid, &[grid(1000), grid(1000)], 0, 1).unwrap_err();
        assert!(e.starts_with("uncertain setting 2: the full grid"), "{e}");
        // At the limit, the set is drawn.
        assert_eq!(
            draw(Plan::Grid, &[grid(1000), grid(100)], 0, 1)
                .unwrap()
                .len(),
            MAX_SAMPLES
        );
        assert_eq!(
            draw(Plan::LatinHypercube, &[speed], MAX_SAMPLES, 1)
                .unwrap()
                .len(),
            MAX_SAMPLES
        );
    }

    #[test]
    fn summaries_over_samples_equal_numpys() {
        // numpy 2: quantile (linear), mean, mean + 1.5 std (ddof = 0).
        let v = [3.0, 1.0, 4.0, 1.5, 9.0, 2.6, 5.0, 3.5];
        let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 * b.abs();
        assert!(close(
            OverSamples::Quantile { q: 0.9 }.apply(&v),
            6.199999999999999
        ));
        assert!(close(OverSamples::Quantile { q: 0.5 }.apply(&v), 3.25));
        assert!(close(OverSamples::Quantile { q: 0.25 }.apply(&v), 2.325));
        assert!(close(OverSamples::Mean.apply(&v), 3.7));
        assert!(close(
            OverSamples::MeanPlusStd { k: 1.5 }.apply(&v),
            7.207402885326977
        ));
        assert_eq!(OverSamples::Worst.apply(&v), 9.0);
        assert!(OverSamples::Mean.apply(&[1.0, f64::NAN]).is_nan());
        assert!(OverSamples::Quantile { q: 0.0 }.check().is_err());
        assert!(OverSamples::Quantile { q: 0.9 }.check().is_ok());
    }

    #[test]
    fn sobol_points_equal_the_published_sequence() {
        // scipy.stats.qmc.Sobol(d=6, scramble=False).random(8) (Joe and Kuo's numbers).
        let published = [
            [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
            [0.5, 0.5, 0.5, 0.5, 0.5, 0.5],
            [0.75, 0.25, 0.25, 0.25, 0.75, 0.75],
            [0.25, 0.75, 0.75, 0.75, 0.25, 0.25],
            [0.375, 0.375, 0.625, 0.875, 0.375, 0.125],
            [0.875, 0.875, 0.125, 0.375, 0.875, 0.625],
            [0.625, 0.125, 0.875, 0.625, 0.625, 0.875],
            [0.125, 0.625, 0.375, 0.125, 0.125, 0.375],
        ];
        let ours = sobol_points(6, 8);
        for (a, b) in ours.iter().zip(&published) {
            assert_eq!(a[..], b[..]);
        }
        // The plan skips the origin.
        let u = Distribution::Uniform {
            lower: 0.0,
            upper: 1.0,
        };
        let plan = draw(Plan::Sobol, &vec![u; 6], 7, 0).unwrap();
        assert_eq!(plan[0], published[1]);
        assert_eq!(plan[6], published[7]);
    }

    #[test]
    fn a_latin_hypercube_has_one_sample_per_stratum_in_every_setting() {
        let d = vec![
            Distribution::Uniform {
                lower: 0.0,
                upper: 1.0,
            };
            4
        ];
        for (n, seed) in [(8, 1), (13, 2), (100, 3)] {
            let set = draw(Plan::LatinHypercube, &d, n, seed).unwrap();
            assert_eq!(set.len(), n);
            for k in 0..4 {
                let mut strata: Vec<usize> =
                    set.iter().map(|s| (s[k] * n as f64) as usize).collect();
                strata.sort();
                assert_eq!(strata, (0..n).collect::<Vec<_>>(), "setting {k}");
            }
            assert_ne!(set, draw(Plan::LatinHypercube, &d, n, seed + 10).unwrap());
        }
    }

    #[test]
    fn a_full_grid_is_every_combination() {
        let set = draw(
            Plan::Grid,
            &[
                Distribution::Grid {
                    lower: 20.0,
                    upper: 30.0,
                    points: 3,
                },
                Distribution::Choice {
                    values: vec![1.0, 7.0],
                },
            ],
            0,
            0,
        )
        .unwrap();
        assert_eq!(
            set,
            [
                [20.0, 1.0],
                [20.0, 7.0],
                [25.0, 1.0],
                [25.0, 7.0],
                [30.0, 1.0],
                [30.0, 7.0]
            ]
        );
        let e = draw(
            Plan::Grid,
            &[Distribution::Uniform {
                lower: 0.0,
                upper: 1.0,
            }],
            4,
            0,
        );
        assert!(e.unwrap_err().contains("grids and choices only"));
    }

    #[test]
    fn normal_quantiles_match_the_published_values_and_truncation_holds() {
        let n = Distribution::Normal {
            mean: 0.0,
            sd: 1.0,
            lower: None,
            upper: None,
        };
        // scipy.stats.norm.ppf.
        for (p, z) in [
            (0.975, 1.959963984540054),
            (0.1, -1.2815515655446004),
            (1e-6, -4.753424308822899),
            (0.5, 0.0),
        ] {
            assert!((n.quantile(p) - z).abs() <= 1e-12 * (1.0 + z.abs()), "{p}");
        }
        let t = Distribution::Normal {
            mean: 25.0,
            sd: 3.0,
            lower: Some(22.0),
            upper: Some(30.0),
        };
        let (lo, hi) = (t.quantile(0.0), t.quantile(1.0 - 1e-12));
        assert!(
            (lo - 22.0).abs() < 1e-9 && hi <= 30.0 && hi > 29.99,
            "{lo} {hi}"
        );
        // The median of the truncated distribution: Phi(z) halfway between the bounds'.
        let (a, b) = (normal_cdf(-1.0), normal_cdf(5.0 / 3.0));
        let m = 25.0 + 3.0 * normal_quantile(0.5 * (a + b));
        assert!((t.quantile(0.5) - m).abs() < 1e-12);
    }

    #[test]
    fn bad_distributions_are_refused_with_the_reason() {
        let cases = [
            (
                Distribution::Uniform {
                    lower: 2.0,
                    upper: 1.0,
                },
                "lower = 2 is above upper = 1",
            ),
            (
                Distribution::Normal {
                    mean: 0.0,
                    sd: -1.0,
                    lower: None,
                    upper: None,
                },
                "sd = -1 must be positive",
            ),
            (
                Distribution::Grid {
                    lower: 0.0,
                    upper: 1.0,
                    points: 0,
                },
                "points = 0",
            ),
            (Distribution::Choice { values: vec![] }, "values = []"),
        ];
        for (d, why) in cases {
            let e = draw(Plan::LatinHypercube, &[d], 4, 0).unwrap_err();
            assert!(
                e.starts_with("uncertain setting 1: ") && e.contains(why),
                "{e}"
            );
        }
        assert!(draw(Plan::Sobol, &[], 0, 0)
            .unwrap_err()
            .contains("samples = 0"));
    }
}

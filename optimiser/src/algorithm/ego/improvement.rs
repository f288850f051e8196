//! The expectations EGO's acquisition scores designs by: the standard normal's density and
//! distribution, the exact two-objective expected hypervolume improvement over a front's
//! strips, ParEGO's augmented Tchebycheff scalarisation, and the normal draws of its
//! Monte Carlo criterion.

use rand::Rng;
use rand_chacha::ChaCha8Rng;

/// Standard normal density and distribution.
pub(super) fn phi(z: f64) -> f64 {
    exp_or_zero(-0.5 * z * z) / (2.0 * std::f64::consts::PI).sqrt()
}

/// `a.exp()`, with the zero it rounds to below -745.2 given without calling it, so that
/// the library's slow underflow path (it sets errno) is not taken where most EHVI strips lie
/// many deviations away (docs/ego.md gives its cost). The same value either way (tested).
#[inline]
pub(super) fn exp_or_zero(a: f64) -> f64 {
    if a < -745.2 {
        0.0
    } else {
        a.exp()
    }
}

pub(super) fn big_phi(z: f64) -> f64 {
    0.5 * libm_erfc(-z / std::f64::consts::SQRT_2)
}

/// erfc with a relative error below 1.2e-7 (Numerical Recipes' Chebyshev fit).
fn libm_erfc(x: f64) -> f64 {
    let z = x.abs();
    let t = 1.0 / (1.0 + 0.5 * z);
    let r = t * exp_or_zero(
        -z * z - 1.265_512_23
            + t * (1.000_023_68
                + t * (0.374_091_96
                    + t * (0.096_784_18
                        + t * (-0.186_288_06
                            + t * (0.278_868_07
                                + t * (-1.135_203_98
                                    + t * (1.488_515_87
                                        + t * (-0.822_152_23 + t * 0.170_872_77)))))))),
    );
    if x >= 0.0 {
        r
    } else {
        2.0 - r
    }
}

/// E[(a - Y)^+] for Y ~ N(mu, s^2).
fn expected_shortfall(a: f64, mu: f64, s: f64) -> f64 {
    if a == f64::NEG_INFINITY {
        return 0.0;
    }
    if s <= 1e-300 {
        return (a - mu).max(0.0);
    }
    let z = (a - mu) / s;
    (a - mu) * big_phi(z) + s * phi(z)
}

/// Exact expected hypervolume improvement of Y ~ N(mu, diag(s^2)) over the 2-objective
/// front `front` (mutually non-dominated, any order) with reference point `r`: the
/// non-dominated region is cut into vertical strips, in each of which the improvement
/// factorises into two independent one-dimensional expectations.
///
/// ```
/// use orca_optimiser::algorithm::ego::ehvi_2d;
/// // A certain point: the EHVI is its hypervolume improvement.
/// let front = [[0.5, 0.5]];
/// let e = ehvi_2d(&front, [1.0, 1.0], [0.25, 0.25], [0.0, 0.0]);
/// assert!((e - (0.75 * 0.75 - 0.5 * 0.5)).abs() < 1e-12);
/// ```
pub fn ehvi_2d(front: &[[f64; 2]], r: [f64; 2], mu: [f64; 2], s: [f64; 2]) -> f64 {
    ehvi_strips(&strips(front.iter().copied(), r), r, mu, s)
}

/// The front's points below the reference point in `r`'s strips' order (by the first
/// objective), the reference's corner last: what [`ehvi_2d`] cuts the region by, the same
/// for every design an acquisition's search scores.
pub(super) fn strips(front: impl Iterator<Item = [f64; 2]>, r: [f64; 2]) -> Vec<[f64; 2]> {
    let mut pts: Vec<[f64; 2]> = front.filter(|p| p[0] < r[0] && p[1] < r[1]).collect();
    pts.sort_by(|a, b| a[0].total_cmp(&b[0]));
    pts.push([r[0], f64::NEG_INFINITY]);
    pts
}

/// [`ehvi_2d`] over the [`strips`] of a front; each strip's left edge is the last one's
/// right, so its shortfall is carried over rather than computed again.
pub(super) fn ehvi_strips(pts: &[[f64; 2]], r: [f64; 2], mu: [f64; 2], s: [f64; 2]) -> f64 {
    let mut total = 0.0;
    let mut lower = f64::NEG_INFINITY;
    let mut at_lower = expected_shortfall(lower, mu[0], s[0]);
    let mut height = r[1];
    for p in pts {
        let upper = p[0];
        if upper > lower {
            let at_upper = expected_shortfall(upper, mu[0], s[0]);
            let width = at_upper - at_lower;
            total += width.max(0.0) * expected_shortfall(height, mu[1], s[1]);
            at_lower = at_upper;
        }
        lower = upper;
        height = height.min(p[1]);
    }
    total
}

/// Augmented Tchebycheff scalarisation (ParEGO, rho = 0.05) of normalised-weight `w`.
pub(super) fn tchebycheff(w: &[f64], f: &[f64]) -> f64 {
    let terms = w.iter().zip(f).map(|(w, f)| w * f);
    let max = terms.clone().fold(f64::NEG_INFINITY, f64::max);
    max + 0.05 * terms.sum::<f64>()
}

/// A standard normal draw (Box-Muller).
pub(super) fn gauss(rng: &mut ChaCha8Rng) -> f64 {
    let u1 = rng.random::<f64>().max(1e-300);
    let u2 = rng.random::<f64>();
    (-2.0 * u1.ln()).sqrt() * (2.0 * std::f64::consts::PI * u2).cos()
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    /// EHVI by Monte Carlo against the exact strips.
    #[test]
    fn exact_ehvi_matches_monte_carlo() {
        let front = [[0.2, 0.8], [0.5, 0.5], [0.8, 0.2]];
        let r = [1.0, 1.0];
        let (mu, s) = ([0.45, 0.4], [0.15, 0.2]);
        let mut rng = ChaCha8Rng::seed_from_u64(5);
        let n = 400_000;
        let hv = |pts: &[[f64; 2]]| crate::pareto::hypervolume_2d(pts, r);
        let base = hv(&front);
        let mut sum = 0.0;
        for _ in 0..n {
            let y = [
                mu[0] + s[0] * gauss(&mut rng),
                mu[1] + s[1] * gauss(&mut rng),
            ];
            let mut pts = front.to_vec();
            pts.push(y);
            sum += hv(&pts) - base;
        }
        let mc = sum / n as f64;
        let exact = ehvi_2d(&front, r, mu, s);
        assert!((mc - exact).abs() < 3e-4, "{mc} against {exact}");
    }

    #[test]
    fn the_exponential_shortcut_gives_the_exponential() {
        // Every argument from -800 to -700 in steps of 0.01, and the edges themselves.
        let args = (0..=10_000).map(|k| -800.0 + 0.01 * k as f64).chain([
            -745.2,
            -745.133_219_101_941_2,
            -745.13,
            -f64::MAX,
            0.0,
            1.0,
        ]);
        for a in args {
            assert_eq!(exp_or_zero(a).to_bits(), a.exp().to_bits(), "at {a}");
        }
    }

    #[test]
    fn normal_distribution_is_accurate() {
        assert!((big_phi(0.0) - 0.5).abs() < 1e-7);
        assert!((big_phi(1.959_963_985) - 0.975).abs() < 1e-7);
        assert!((big_phi(-3.0) - 0.001_349_898).abs() < 1e-8);
    }
}

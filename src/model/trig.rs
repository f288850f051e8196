//! Sine and cosine without a library call where the argument is small: the model's pitch
//! angle and the contact search's steps along the road's phase. A short chain of
//! multiply-adds (the series' coefficients are reciprocals, so no division) is on the
//! evaluation's dependency chain instead of a call to `sin_cos`.

/// The Taylor coefficients 1 / ((2k)(2k + 1)) (sine) and 1 / ((2k - 1)(2k)) (cosine), k = 1..9.
const SIN: [f64; 9] = reciprocals(1.0);
const COS: [f64; 9] = reciprocals(-1.0);

const fn reciprocals(shift: f64) -> [f64; 9] {
    let mut t = [0.0; 9];
    let mut k = 0;
    while k < 9 {
        let n = 2.0 * (k as f64 + 1.0);
        t[k] = 1.0 / (n * (n + shift));
        k += 1;
    }
    t
}

/// The series to `terms` terms in Horner form: sin x = x (1 - x^2/(2 3) (1 - x^2/(4 5) (...))).
#[inline]
fn series(x: f64, terms: usize) -> (f64, f64) {
    let x2 = x * x;
    let (mut s, mut c) = (1.0, 1.0);
    for k in (0..terms).rev() {
        s = 1.0 - x2 * SIN[k] * s;
        c = 1.0 - x2 * COS[k] * c;
    }
    (x * s, c)
}

/// sin(x) and cos(x): by their series for |x| <= 0.5 (sine to degree 19, cosine to 18;
/// within 2.3e-16 of `sin_cos`), by `sin_cos` beyond. The model's pitch angle stays far
/// inside that range.
///
/// ```
/// let (s, c) = orca_rally_car::model::trig::sin_cos(0.3);
/// assert!((s - 0.3f64.sin()).abs() < 1e-16 && (c - 0.3f64.cos()).abs() < 1e-16);
/// assert_eq!(orca_rally_car::model::trig::sin_cos(2.0), 2f64.sin_cos());
/// ```
#[inline]
pub fn sin_cos(x: f64) -> (f64, f64) {
    if !(x.abs() <= 0.5) {
        return x.sin_cos();
    }
    series(x, 9)
}

/// sin(d) and cos(d) of a small angle, |d| <= 0.1 rad (sine to degree 11, cosine to 10:
/// within 1e-17 there); the caller keeps to that range.
///
/// ```
/// let (s, c) = orca_rally_car::model::trig::small_sin_cos(-0.07);
/// assert!((s - (-0.07f64).sin()).abs() < 1e-17 && (c - 0.07f64.cos()).abs() < 1e-16);
/// ```
#[inline]
pub fn small_sin_cos(d: f64) -> (f64, f64) {
    series(d, 5)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn series_sin_cos_is_sin_cos() {
        let mut worst: f64 = 0.0;
        for k in -2000..=2000 {
            let x = k as f64 * 3e-4 + 1e-7;
            let (s, c) = sin_cos(x);
            let (s0, c0) = x.sin_cos();
            worst = worst.max((s - s0).abs()).max((c - c0).abs());
        }
        assert!(worst <= 2.3e-16, "{worst}");
        assert_eq!(sin_cos(2.0), 2f64.sin_cos());
        assert!(sin_cos(f64::NAN).0.is_nan());
    }

    #[test]
    fn small_series_is_sin_cos() {
        let mut worst: f64 = 0.0;
        for k in -1000..=1000 {
            let d = k as f64 * 1e-4;
            let (s, c) = small_sin_cos(d);
            let (s0, c0) = d.sin_cos();
            worst = worst.max((s - s0).abs()).max((c - c0).abs());
        }
        assert!(worst <= 1.2e-16, "{worst}");
    }
}

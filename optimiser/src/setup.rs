//! What an engineer puts on the car: a setup's damper force-velocity backbone per axle (the
//! model's inverse-form branches, MODEL_SPEC §9.3), its dyno table, and which adjusters sit
//! on a bound of the search.

/// Stroke velocities of the setup pages' dyno table [m/s] (compression and rebound).
pub const DYNO_VELOCITIES: [f64; 7] = [0.05, 0.1, 0.3, 0.5, 1.0, 2.0, 3.0];

/// The axles the model has, as its variable names spell them.
pub const AXLES: [&str; 2] = ["front", "rear"];

/// A variable within this fraction of its range from a bound counts as on the bound (the
/// search approaches a bound it is pressed against without landing on it exactly).
pub const BOUND_TOLERANCE: f64 = 0.01;

/// One axle's damper backbone: low- and high-speed slopes [N s/m] of each branch (already
/// multiplied by the adjusters d1..d4) and the knee velocities [m/s]. Forces are the axle's
/// total (all its dampers), rebound positive.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DamperAxle {
    pub c_ls_comp: f64,
    pub c_hs_comp: f64,
    pub c_ls_reb: f64,
    pub c_hs_reb: f64,
    pub v_knee_comp: f64,
    pub v_knee_reb: f64,
}

impl DamperAxle {
    /// The backbone of `axle` ("front" or "rear") from a lookup of the model's parameter
    /// values (`damper.front.c_ls_comp`, the multipliers `damper.front.d1` .. `d4`,
    /// `damper.v_knee_comp`, `damper.v_knee_reb`); `None` when a value is missing, so an FMU
    /// without these dampers simply has no damper table.
    ///
    /// ```
    /// use orca_optimiser::setup::DamperAxle;
    /// let get = |n: &str| match n {
    ///     "damper.front.c_ls_comp" => Some(15400.0),
    ///     "damper.front.c_hs_comp" => Some(2440.0),
    ///     "damper.front.c_ls_reb" => Some(90000.0),
    ///     "damper.front.c_hs_reb" => Some(8400.0),
    ///     "damper.v_knee_comp" => Some(0.12),
    ///     "damper.v_knee_reb" => Some(0.10),
    ///     "damper.front.d3" => Some(0.5),
    ///     n if n.starts_with("damper.front.d") => Some(1.0),
    ///     _ => None,
    /// };
    /// let axle = DamperAxle::from_lookup("front", get).unwrap();
    /// assert_eq!(axle.c_ls_reb, 45000.0);
    /// assert!(DamperAxle::from_lookup("rear", get).is_none());
    /// ```
    pub fn from_lookup(axle: &str, get: impl Fn(&str) -> Option<f64>) -> Option<DamperAxle> {
        let p = |k: &str| get(&format!("damper.{axle}.{k}"));
        Some(DamperAxle {
            c_ls_comp: p("c_ls_comp")? * p("d1")?,
            c_hs_comp: p("c_hs_comp")? * p("d2")?,
            c_ls_reb: p("c_ls_reb")? * p("d3")?,
            c_hs_reb: p("c_hs_reb")? * p("d4")?,
            v_knee_comp: get("damper.v_knee_comp")?,
            v_knee_reb: get("damper.v_knee_reb")?,
        })
    }

    /// The backbone force [N] at stroke velocity `v` [m/s]: the root F of
    /// g(F) = F/c_hs + (1/c_ls - 1/c_hs) F / sqrt(1 + (F/F_k)^2) = v, F_k = c_ls v_k, on the
    /// branch of v's sign (bisection to machine precision; g is strictly monotone).
    ///
    /// The spec's set0 dyno table (per damper, the axle's total divided by 4):
    /// ```
    /// use orca_optimiser::setup::DamperAxle;
    /// let front = DamperAxle { c_ls_comp: 15400.0, c_hs_comp: 2440.0, c_ls_reb: 90000.0,
    ///     c_hs_reb: 8400.0, v_knee_comp: 0.12, v_knee_reb: 0.10 };
    /// assert_eq!((front.force(1.0) / 4.0).round(), 3863.0);
    /// assert_eq!((front.force(-0.05) / 4.0).round(), -152.0);
    /// assert_eq!(front.force(0.0), 0.0);
    /// ```
    pub fn force(&self, v: f64) -> f64 {
        let (c_ls, c_hs, vk) = if v >= 0.0 {
            (self.c_ls_reb, self.c_hs_reb, self.v_knee_reb)
        } else {
            (self.c_ls_comp, self.c_hs_comp, self.v_knee_comp)
        };
        let target = v.abs();
        if target == 0.0 || !(c_ls > 0.0 && c_hs > 0.0 && vk > 0.0) {
            return 0.0;
        }
        let fk = c_ls * vk;
        let g = |f: f64| f / c_hs + (1.0 / c_ls - 1.0 / c_hs) * f / (1.0 + (f / fk).powi(2)).sqrt();
        // g(F) >= F / max(c_ls, c_hs), so F = max(c_ls, c_hs) * |v| brackets the root.
        let (mut lo, mut hi) = (0.0_f64, c_ls.max(c_hs) * target);
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if mid <= lo || mid >= hi {
                break;
            }
            if g(mid) < target {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        0.5 * (lo + hi) * v.signum()
    }
}

/// The variables of a design that sit on a bound of the search, within [`BOUND_TOLERANCE`]
/// of the variable's range: `(index, "lower" | "upper")`.
///
/// ```
/// use orca_optimiser::setup::on_bounds;
/// let bounds = [(0.5, 1.5), (0.5, 1.5), (0.5, 1.5), (0.5, 1.5)];
/// assert_eq!(on_bounds(&[0.5017, 1.0, 1.5, 0.52], &bounds), [(0, "lower"), (2, "upper")]);
/// ```
pub fn on_bounds(x: &[f64], bounds: &[(f64, f64)]) -> Vec<(usize, &'static str)> {
    x.iter()
        .zip(bounds)
        .enumerate()
        .filter_map(|(k, (&v, &(lo, hi)))| {
            let tol = BOUND_TOLERANCE * (hi - lo).abs();
            if (v - lo).abs() <= tol {
                Some((k, "lower"))
            } else if (v - hi).abs() <= tol {
                Some((k, "upper"))
            } else {
                None
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// MODEL_SPEC §14: set0 backbone forces per damper at the dyno velocities.
    #[test]
    fn set0_reproduces_the_spec_dyno_table() {
        let front = DamperAxle {
            c_ls_comp: 15400.0,
            c_hs_comp: 2440.0,
            c_ls_reb: 90000.0,
            c_hs_reb: 8400.0,
            v_knee_comp: 0.12,
            v_knee_reb: 0.10,
        };
        let rear = DamperAxle {
            c_ls_comp: 10800.0,
            c_hs_comp: 4700.0,
            c_ls_reb: 45000.0,
            c_hs_reb: 10400.0,
            ..front
        };
        let v = [0.05, 0.1, 0.25, 0.5, 1.0, 2.0, 3.0];
        let table = [
            (front, 1.0, [750, 1117, 1799, 2590, 3863, 6114, 8268]),
            (front, -1.0, [152, 241, 411, 616, 960, 1593, 2211]),
            (rear, 1.0, [453, 732, 1305, 2059, 3422, 6050, 8658]),
            (rear, -1.0, [124, 220, 441, 756, 1353, 2532, 3707]),
        ];
        for (axle, sign, expected) in table {
            for (v, e) in v.iter().zip(expected) {
                let f = axle.force(sign * v) / 4.0;
                assert!(
                    (f.abs() - f64::from(e)).abs() <= 1.0,
                    "{sign} {v}: {f} against {e}"
                );
                assert_eq!(f.signum(), sign);
            }
        }
        // Monotone on both branches.
        let mut last = f64::NEG_INFINITY;
        for k in -300..=300 {
            let f = front.force(k as f64 * 0.01);
            assert!(f > last || k == -300);
            last = f;
        }
    }
}

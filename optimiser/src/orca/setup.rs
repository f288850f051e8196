//! What an engineer puts on the car: a setup's damper force-velocity backbone per axle (the
//! model's inverse-form branches, docs/MODEL.md §9.3), its dyno table, and which adjusters sit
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
    /// use orca_optimiser::orca::setup::DamperAxle;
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
    /// use orca_optimiser::orca::setup::DamperAxle;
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

/// One axle's dampers as the model has them: its parametric backbone, or a measured curve
/// (`damper.AXLE.table`) with the four adjusters applied around the knee velocities, as the
/// model scales it (docs/own-car.md). Forces are the axle's total, rebound positive.
#[derive(Clone, Debug, PartialEq)]
pub enum AxleDampers {
    Parametric(DamperAxle),
    Measured {
        curve: orca_car_data::DamperCurve,
        /// d1 .. d4.
        d: [f64; 4],
        /// Knee velocities, compression and rebound [m/s].
        v_knee: [f64; 2],
    },
    /// The curve a click map (`damper.AXLE.clicks`) gives at a click setting, scaled by the
    /// multipliers as a measured curve is.
    Clicked {
        curve: orca_car_data::DamperCurve,
        d: [f64; 4],
        v_knee: [f64; 2],
        /// lsc, hsc, lsr, hsr (clicks from closed).
        setting: [i32; 4],
        /// The map's reference setting.
        reference: [i32; 4],
    },
}

/// An axle's click setting read from the model's parameters (`damper.AXLE.lsc` ..; -1 or
/// missing: the map's reference).
pub fn click_setting(
    axle: &str,
    get: impl Fn(&str) -> Option<f64>,
    map: &orca_car_data::clicks::ClickMap,
) -> [i32; 4] {
    let mut s = map.reference;
    for (k, a) in orca_car_data::clicks::ADJUSTERS.iter().enumerate() {
        if let Some(c) = get(&format!("damper.{axle}.{a}")).filter(|c| *c >= 0.0) {
            s[k] = c.round() as i32;
        }
    }
    s
}

impl AxleDampers {
    /// The dampers of `axle` from a lookup of the model's parameter values and the axle's
    /// measured curve file, if it has one; `None` when a value is missing or the file cannot
    /// be read as a damper curve.
    ///
    /// ```
    /// use orca_optimiser::orca::setup::AxleDampers;
    /// let dir = std::env::temp_dir().join(format!("axle-dampers-{}", std::process::id()));
    /// std::fs::create_dir_all(&dir).unwrap();
    /// let file = dir.join("front.csv");
    /// std::fs::write(&file, "v,F\n-1,-900\n-0.5,-400\n-0.1,-50\n0.1,60\n0.5,500\n1,1000\n").unwrap();
    /// let get = |n: &str| match n {
    ///     "damper.v_knee_comp" | "damper.v_knee_reb" => Some(0.1),
    ///     "damper.front.d4" => Some(0.5),
    ///     n if n.starts_with("damper.front.d") => Some(1.0),
    ///     _ => None,
    /// };
    /// let d = AxleDampers::from_lookup("front", get, Some(file.to_str().unwrap())).unwrap();
    /// // d4 = 0.5 halves the rebound force beyond the knee: 60 + 0.5 (1000 - 60) N at 1 m/s.
    /// assert!((d.force(1.0) - 530.0).abs() < 1e-6);
    /// assert!(AxleDampers::from_lookup("front", get, Some("/no/such.csv")).is_none());
    /// ```
    pub fn from_lookup(
        axle: &str,
        get: impl Fn(&str) -> Option<f64>,
        table: Option<&str>,
    ) -> Option<AxleDampers> {
        AxleDampers::with_clicks(axle, get, table, None)
    }

    /// As [`AxleDampers::from_lookup`], with the axle's click map (`damper.AXLE.clicks`)
    /// when it has one: the curve the map gives at the axle's click setting
    /// (`damper.AXLE.lsc` .. `hsr`), as the FMU makes it.
    ///
    /// ```
    /// use orca_optimiser::orca::setup::AxleDampers;
    /// let map = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/data/front-clicks.csv");
    /// let get = |n: &str| match n {
    ///     "damper.v_knee_comp" => Some(0.12),
    ///     "damper.v_knee_reb" => Some(0.10),
    ///     "damper.front.lsr" => Some(24.0),
    ///     n if n.starts_with("damper.front.d") => Some(1.0),
    ///     _ => None,
    /// };
    /// let d = AxleDampers::with_clicks("front", get, None, Some(map)).unwrap();
    /// assert_eq!(d.clicks(), Some(([12, 12, 24, 12], [12, 12, 12, 12])));
    /// // 24 clicks open on low-speed rebound: less force at 0.05 m/s than the reference.
    /// let reference = AxleDampers::with_clicks("front", |n| get(n).filter(|_| n != "damper.front.lsr"), None, Some(map)).unwrap();
    /// assert!(d.force(0.05) < 0.7 * reference.force(0.05));
    /// ```
    pub fn with_clicks(
        axle: &str,
        get: impl Fn(&str) -> Option<f64>,
        table: Option<&str>,
        clicks: Option<&str>,
    ) -> Option<AxleDampers> {
        let p = |k: &str| get(&format!("damper.{axle}.{k}"));
        if let Some(file) = clicks.filter(|t| !t.is_empty()) {
            let map = orca_car_data::clicks::ClickMap::read(file, None).ok()?;
            let setting = click_setting(axle, &get, &map);
            let t = map.table(&setting).ok()?;
            return Some(AxleDampers::Clicked {
                curve: orca_car_data::DamperCurve::new(&t).ok()?,
                d: [p("d1")?, p("d2")?, p("d3")?, p("d4")?],
                v_knee: [get("damper.v_knee_comp")?, get("damper.v_knee_reb")?],
                setting,
                reference: map.reference,
            });
        }
        let Some(file) = table.filter(|t| !t.is_empty()) else {
            return DamperAxle::from_lookup(axle, get).map(AxleDampers::Parametric);
        };
        let t = orca_car_data::read_table(file, None).ok()?;
        Some(AxleDampers::Measured {
            curve: orca_car_data::DamperCurve::new(&t).ok()?,
            d: [p("d1")?, p("d2")?, p("d3")?, p("d4")?],
            v_knee: [get("damper.v_knee_comp")?, get("damper.v_knee_reb")?],
        })
    }

    /// The force [N] at stroke velocity `v` [m/s].
    pub fn force(&self, v: f64) -> f64 {
        match self {
            AxleDampers::Parametric(p) => p.force(v),
            AxleDampers::Measured { curve, d, v_knee }
            | AxleDampers::Clicked {
                curve, d, v_knee, ..
            } => curve.scaled_force(v, *d, *v_knee),
        }
    }

    /// The click setting and the map's reference, for dampers from a click map.
    pub fn clicks(&self) -> Option<([i32; 4], [i32; 4])> {
        match self {
            AxleDampers::Clicked {
                setting, reference, ..
            } => Some((*setting, *reference)),
            _ => None,
        }
    }
}

/// The variables of a design that sit on a bound of the search, within [`BOUND_TOLERANCE`]
/// of the variable's range: `(index, "lower" | "upper")`.
///
/// ```
/// use orca_optimiser::orca::setup::on_bounds;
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

/// The axle's force over one damper's on the dyno: the model's damper force is that of the
/// axle's dampers together (the spec's dyno table is the set0 axle force divided by 4).
pub const AXLE_OVER_DAMPER: f64 = 4.0;

/// A measured damper table's forces at -1 and +1 m/s (linear between its points), when it
/// spans them: rows of velocity [m/s] and force [N], header and comment lines skipped.
///
/// ```
/// use orca_optimiser::orca::setup::table_forces_at_1;
/// let t = "v,F\n-2,-1800\n-0.5,-500\n0,0\n0.5,1500\n2,4000\n";
/// assert_eq!(table_forces_at_1(t), Some((-1800.0 + 1300.0 / 1.5, 1500.0 + 2500.0 / 3.0)));
/// assert_eq!(table_forces_at_1("v,F\n0,0\n0.5,100\n"), None);
/// ```
pub fn table_forces_at_1(text: &str) -> Option<(f64, f64)> {
    let pts: Vec<(f64, f64)> = text
        .lines()
        .filter_map(|l| {
            let mut c = l.split([',', ';', ' ', '\t']).filter(|c| !c.is_empty());
            Some((
                c.next()?.trim().parse().ok()?,
                c.next()?.trim().parse().ok()?,
            ))
        })
        .collect();
    let at = |v: f64| -> Option<f64> {
        pts.windows(2).find_map(|w| {
            let ((v0, f0), (v1, f1)) = (w[0], w[1]);
            (v0 <= v && v <= v1 && v1 > v0).then(|| f0 + (f1 - f0) * (v - v0) / (v1 - v0))
        })
    };
    Some((at(-1.0)?, at(1.0)?))
}

/// A warning when a measured table's force at 1 m/s (rebound, or compression) is a factor of
/// 2 or more away from set0's parametric backbone: most often one damper's dyno forces given
/// where the model expects the axle's dampers together, or other units.
pub fn table_scale_warning(
    name: &str,
    file: &str,
    table: (f64, f64),
    set0: &DamperAxle,
) -> Option<String> {
    let (comp, reb) = table;
    let (c0, r0) = (set0.force(-1.0), set0.force(1.0));
    let worst = [(comp / c0, "compression"), (reb / r0, "rebound")]
        .into_iter()
        .filter(|(r, _)| r.is_finite() && *r > 0.0)
        .max_by(|a, b| a.0.max(1.0 / a.0).total_cmp(&b.0.max(1.0 / b.0)))?;
    let (ratio, branch) = worst;
    if ratio.max(1.0 / ratio) < 2.0 {
        return None;
    }
    let cause = if (ratio * AXLE_OVER_DAMPER - 1.0).abs() < 0.5 {
        format!("about 1/{AXLE_OVER_DAMPER} of set0's: one damper's dyno forces? The model expects the axle's dampers together ({AXLE_OVER_DAMPER} x one damper's force)")
    } else {
        "check that the table holds the axle's dampers together, in N and m/s".to_string()
    };
    Some(format!(
        "{name} ({file}) gives {:.0} N at 1 m/s in {branch}, {ratio:.2} times set0's parametric {:.0} N: {cause}",
        if branch == "rebound" { reb } else { comp },
        if branch == "rebound" { r0 } else { c0 },
    ))
}

/// Warnings for measured damper tables far from set0's parametric forces (a factor of 2 or
/// more at 1 m/s), per table file named in the problem.
pub fn table_warnings(problem: &crate::problem::fmu_problem::FmuProblem) -> Vec<String> {
    let mut out = Vec::new();
    let base = problem.baseline_design();
    for (k, _) in problem.spec.scenario.iter().enumerate() {
        for axle in AXLES {
            let name = format!("damper.{axle}.table");
            let Some(file) = problem.text_value(k, &name).filter(|f| !f.is_empty()) else {
                continue;
            };
            let Some(set0) =
                DamperAxle::from_lookup(axle, |n| problem.parameter_value(&base, k, n))
            else {
                continue;
            };
            let Some(forces) = crate::input::read_text(
                std::path::Path::new(&file),
                &name,
                crate::input::max_input(),
            )
            .ok()
            .and_then(|t| table_forces_at_1(&t)) else {
                continue;
            };
            if let Some(w) = table_scale_warning(&name, &file, forces, &set0) {
                if !out.contains(&w) {
                    out.push(w);
                }
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// docs/MODEL.md §14: set0 backbone forces per damper at the dyno velocities.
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

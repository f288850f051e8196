//! The gas-charged damper's hydraulic part: a digressive backbone in inverse form v = g(F),
//! scaled by the four adjusters d1..d4, in series with the hysteresis stiffness k_h
//! (a nonlinear Maxwell element whose force is a state of the model).

use super::params::DamperAxleParams;
use super::tables::DamperCurve;
use std::sync::Arc;

/// A measured curve with the adjusters: each branch's low-speed part (|v| up to the knee
/// velocity) is scaled by d1 (compression) or d3 (rebound), the part beyond the knee by d2 or
/// d4: F(v) = d_ls F_t(v) within the knee, d_ls F_t(v_k) + d_hs (F_t(v) - F_t(v_k)) beyond
/// it, so the curve stays continuous and monotone and d = 1 gives the table itself.
#[derive(Clone, Debug, PartialEq)]
pub struct ScaledCurve {
    pub curve: Arc<DamperCurve>,
    /// d1, d2 (compression low, high) and d3, d4 (rebound low, high).
    pub d: [f64; 4],
    /// The table's force at the compression knee (-v_k,c) and the rebound knee (+v_k,r).
    pub knee: [f64; 2],
}

impl ScaledCurve {
    /// (low-speed multiplier, high-speed multiplier, table knee force) of F's branch.
    #[inline]
    fn branch(&self, f: f64) -> (f64, f64, f64) {
        if f >= 0.0 {
            (self.d[2], self.d[3], self.knee[1])
        } else {
            (self.d[0], self.d[1], self.knee[0])
        }
    }

    /// The table force the scaled force `f` corresponds to, and d(table force)/d(f).
    #[inline]
    fn unscale(&self, f: f64) -> (f64, f64) {
        let (d_ls, d_hs, fk) = self.branch(f);
        let fk_scaled = d_ls * fk;
        if f.abs() <= fk_scaled.abs() {
            (f / d_ls, 1.0 / d_ls)
        } else {
            (fk + (f - fk_scaled) / d_hs, 1.0 / d_hs)
        }
    }
}

/// Backbone of one axle's dampers with the adjusters applied.
#[derive(Clone, Debug, PartialEq)]
pub struct Backbone {
    /// Compression (F < 0) and rebound (F >= 0) branches: (1/c_hs, 1/c_ls - 1/c_hs, 1/F_k).
    comp: [f64; 3],
    reb: [f64; 3],
    pub c_ls_comp: f64,
    pub c_hs_comp: f64,
    pub c_ls_reb: f64,
    pub c_hs_reb: f64,
    /// A measured curve replacing the parametric branches.
    pub table: Option<ScaledCurve>,
}

impl Backbone {
    /// The backbone of a measured curve, scaled by the adjusters around the knee velocities.
    pub fn with_table(
        p: &DamperAxleParams,
        curve: Arc<DamperCurve>,
        v_knee_comp: f64,
        v_knee_reb: f64,
    ) -> Self {
        let knee = [curve.force(-v_knee_comp), curve.force(v_knee_reb)];
        let mut b = Backbone::new(p, v_knee_comp, v_knee_reb);
        b.table = Some(ScaledCurve {
            curve,
            d: [p.d1, p.d2, p.d3, p.d4],
            knee,
        });
        b
    }

    pub fn new(p: &DamperAxleParams, v_knee_comp: f64, v_knee_reb: f64) -> Self {
        let c_ls_comp = p.c_ls_comp * p.d1;
        let c_hs_comp = p.c_hs_comp * p.d2;
        let c_ls_reb = p.c_ls_reb * p.d3;
        let c_hs_reb = p.c_hs_reb * p.d4;
        let branch = |c_ls: f64, c_hs: f64, v_k: f64| {
            [1.0 / c_hs, 1.0 / c_ls - 1.0 / c_hs, 1.0 / (c_ls * v_k)]
        };
        Backbone {
            comp: branch(c_ls_comp, c_hs_comp, v_knee_comp),
            reb: branch(c_ls_reb, c_hs_reb, v_knee_reb),
            c_ls_comp,
            c_hs_comp,
            c_ls_reb,
            c_hs_reb,
            table: None,
        }
    }

    /// Velocity at which the backbone produces force `f`: g(F) (F > 0 in rebound).
    #[inline]
    pub fn velocity(&self, f: f64) -> f64 {
        if let Some(t) = &self.table {
            return t.curve.velocity(t.unscale(f).0).0;
        }
        let [inv_hs, d_inv, inv_fk] = if f >= 0.0 { self.reb } else { self.comp };
        let x = f * inv_fk;
        f * inv_hs + d_inv * f / (1.0 + x * x).sqrt()
    }

    /// dg/dF, always >= 1/c_ls > 0.
    #[inline]
    pub fn velocity_slope(&self, f: f64) -> f64 {
        if let Some(t) = &self.table {
            let (ft, dft) = t.unscale(f);
            return t.curve.velocity(ft).1 * dft;
        }
        let [inv_hs, d_inv, inv_fk] = if f >= 0.0 { self.reb } else { self.comp };
        let x = f * inv_fk;
        let r = 1.0 + x * x;
        inv_hs + d_inv / (r * r.sqrt())
    }

    /// Forward backbone F_b(v): the root of g(F) = v, by safeguarded Newton iteration.
    pub fn force(&self, v: f64) -> f64 {
        if v == 0.0 {
            return 0.0;
        }
        // g is monotone and |g(F)| >= |F|/c_hs_max, so the root lies in [0, c_max |v|] (signed).
        let c_max = self
            .c_ls_comp
            .max(self.c_hs_comp)
            .max(self.c_ls_reb)
            .max(self.c_hs_reb);
        let (mut lo, mut hi) = if v > 0.0 {
            (0.0, c_max * v)
        } else {
            (c_max * v, 0.0)
        };
        // A measured curve: widen the bracket until it holds the root.
        while self.table.is_some() && self.velocity(hi) < v && hi.is_finite() {
            hi = 2.0 * hi.max(1.0);
        }
        while self.table.is_some() && self.velocity(lo) > v && lo.is_finite() {
            lo = 2.0 * lo.min(-1.0);
        }
        let mut f = if v > 0.0 {
            self.c_ls_reb * v
        } else {
            self.c_ls_comp * v
        }
        .clamp(lo, hi);
        for _ in 0..100 {
            let r = self.velocity(f) - v;
            if r > 0.0 {
                hi = f;
            } else {
                lo = f;
            }
            let mut next = f - r / self.velocity_slope(f);
            if !(next > lo && next < hi) {
                next = 0.5 * (lo + hi);
            }
            if (next - f).abs() <= 1e-12 * (1.0 + f.abs()) {
                return next;
            }
            f = next;
        }
        f
    }
}

/// Rate of the Maxwell damper-force state: k_h (s_dot - g(F_d)).
#[inline]
pub fn maxwell_rate(backbone: &Backbone, k_h: f64, stroke_rate: f64, force: f64) -> f64 {
    k_h * (stroke_rate - backbone.velocity(force))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The set0 backbone of an axle of slopes `c` (low- and high-speed compression, then
    /// rebound), every multiplier 1.
    fn set0([c_ls_comp, c_hs_comp, c_ls_reb, c_hs_reb]: [f64; 4]) -> Backbone {
        let p = DamperAxleParams {
            c_ls_comp,
            c_hs_comp,
            c_ls_reb,
            c_hs_reb,
            d1: 1.0,
            d2: 1.0,
            d3: 1.0,
            d4: 1.0,
            ..Default::default()
        };
        Backbone::new(&p, 0.12, 0.10)
    }

    fn front() -> Backbone {
        set0([15400.0, 2440.0, 90000.0, 8400.0])
    }

    fn rear() -> Backbone {
        set0([10800.0, 4700.0, 45000.0, 10400.0])
    }

    #[test]
    fn backbone_reproduces_the_spec_dyno_table() {
        // Spec section 14: set0 backbone per damper (per-axle force / 4).
        let v = [0.05, 0.1, 0.25, 0.5, 1.0, 2.0, 3.0];
        let front_reb = [750.0, 1117.0, 1799.0, 2590.0, 3863.0, 6114.0, 8268.0];
        let front_comp = [152.0, 241.0, 411.0, 616.0, 960.0, 1593.0, 2211.0];
        let rear_reb = [453.0, 732.0, 1305.0, 2059.0, 3422.0, 6050.0, 8658.0];
        let rear_comp = [124.0, 220.0, 441.0, 756.0, 1353.0, 2532.0, 3707.0];
        for (k, &vk) in v.iter().enumerate() {
            for (bb, reb, comp) in [
                (front(), front_reb[k], front_comp[k]),
                (rear(), rear_reb[k], rear_comp[k]),
            ] {
                let fr = bb.force(vk) / 4.0;
                let fc = -bb.force(-vk) / 4.0;
                assert!((fr - reb).abs() < 1.0, "rebound at {vk}: {fr} vs {reb}");
                assert!(
                    (fc - comp).abs() < 1.0,
                    "compression at {vk}: {fc} vs {comp}"
                );
            }
        }
    }

    #[test]
    fn inverse_and_forward_agree_and_slopes_hold() {
        let bb = front();
        for v in [-4.0, -1.0, -0.01, 0.003, 0.4, 2.5] {
            let f = bb.force(v);
            assert!((bb.velocity(f) - v).abs() < 1e-10);
        }
        // Slope at the origin is c_ls on each side.
        let e = 1e-7;
        assert!(((bb.force(e) / e) - 90000.0).abs() / 90000.0 < 1e-4);
        assert!(((bb.force(-e) / -e) - 15400.0).abs() / 15400.0 < 1e-4);
        // Adjusters scale the slopes.
        let p = DamperAxleParams {
            c_ls_comp: 15400.0,
            c_hs_comp: 2440.0,
            c_ls_reb: 90000.0,
            c_hs_reb: 8400.0,
            d1: 0.5,
            d2: 1.5,
            d3: 1.2,
            d4: 0.7,
            ..Default::default()
        };
        let b2 = Backbone::new(&p, 0.12, 0.10);
        assert_eq!(b2.c_ls_comp, 7700.0);
        assert_eq!(b2.c_hs_reb, 8400.0 * 0.7);
    }

    #[test]
    fn a_measured_curve_with_adjusters_is_the_forward_curve_the_setup_pages_draw() {
        // The model integrates the scaled curve's inverse; the setup pages draw its forward
        // form (orca_car_data::DamperCurve::scaled_force): both must give one force.
        let text = "v,F\n-3,-9000\n-1,-4000\n-0.3,-1500\n-0.1,-600\n0,0\n0.05,900\n0.1,1600\n0.5,4200\n1,7000\n3,16000\n";
        let (x, y, lines) = super::super::tables::parse_table(text).unwrap();
        let curve = Arc::new(
            DamperCurve::new(&super::super::tables::Table {
                source: "t.csv".into(),
                x,
                y,
                lines,
            })
            .unwrap(),
        );
        for d in [[1.0; 4], [0.5, 1.5, 1.3, 0.7], [1.4, 0.6, 0.55, 1.45]] {
            let p = DamperAxleParams {
                c_ls_comp: 15400.0,
                c_hs_comp: 2440.0,
                c_ls_reb: 90000.0,
                c_hs_reb: 8400.0,
                d1: d[0],
                d2: d[1],
                d3: d[2],
                d4: d[3],
                table: "t.csv".into(),
                ..Default::default()
            };
            let b = Backbone::with_table(&p, curve.clone(), 0.12, 0.10);
            for v in [-2.5, -1.0, -0.12, -0.05, 0.02, 0.1, 0.3, 1.0, 2.0] {
                let (model, page) = (b.force(v), curve.scaled_force(v, d, [0.12, 0.10]));
                assert!(
                    (model - page).abs() <= 1e-6 * model.abs(),
                    "d {d:?}, v {v}: model {model}, page {page}"
                );
            }
        }
    }
}

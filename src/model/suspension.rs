//! The coilover of one axle: two springs in series with the tender going solid, the
//! polytropic gas force, the hydraulic bump stop, the metal stop and the rebound stop.
//! The damper itself is in `damper.rs`.

use super::params::{GasParams, SpringParams, StopParams};

/// Spring stack of one axle with its derived constants.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpringStack {
    pub k_main: f64,
    /// Series rate k1 k2 / (k1 + k2) while the tender is active.
    pub k_series: f64,
    pub crossover: f64,
    /// Preload at s = 0, chosen so that s = 0 is the static position.
    pub preload: f64,
}

impl SpringStack {
    pub fn new(p: &SpringParams, crossover: f64, preload: f64) -> Self {
        let k_series = p.k_main * p.k_tender / (p.k_main + p.k_tender);
        SpringStack {
            k_main: p.k_main,
            k_series,
            crossover,
            preload,
        }
    }

    /// Spring force pushing body and axle apart [N]; the stack cannot pull.
    #[inline]
    pub fn force(&self, s: f64) -> f64 {
        self.force_unclipped(s).max(0.0)
    }

    /// The stack's force before the stack lifts off its seat (negative: it would pull).
    #[inline]
    pub fn force_unclipped(&self, s: f64) -> f64 {
        if s >= self.crossover {
            self.preload - self.k_series * s
        } else {
            self.preload - self.k_series * self.crossover - self.k_main * (s - self.crossover)
        }
    }

    /// Stored energy relative to s = 0 (for the energy-conservation check): -integral of force ds.
    pub fn energy(&self, s: f64) -> f64 {
        integrate(|x| -self.force(x), 0.0, s)
    }
}

/// Gas force of all dampers of one axle [N], positive (extending).
#[inline]
pub fn gas_force(p: &GasParams, s: f64) -> f64 {
    let n_d = p.dampers_per_axle as f64;
    let ratio = p.volume / (p.volume + p.rod_area * s);
    n_d * p.rod_area * (p.p0 * ratio.powf(p.n) - p.p_atm)
}

/// Pieces and polynomial degree of [`GasCurve`].
const GAS_PIECES: usize = 128;
const GAS_DEGREE: usize = 6;

/// The gas force as piecewise Taylor polynomials over the strokes the stops allow (from
/// 5 cm beyond the metal stop to 5 cm beyond the rebound stop): the same function as
/// [`gas_force`] to within about 1e-15 of its value, without a `powf` per call. Each piece
/// is the exact Taylor expansion of (V / (V + A s))^n about its centre, truncated where the
/// remainder is below 1e-15; outside the range, or for a gas volume too small for that,
/// it is [`gas_force`] itself.
#[derive(Clone, Debug, PartialEq)]
pub struct GasCurve {
    lo: f64,
    inv_width: f64,
    /// Per piece, the polynomial in tau = (s - centre) / width, tau in [-1/2, 1/2).
    pieces: Option<std::sync::Arc<[[f64; GAS_DEGREE + 1]]>>,
    p: GasParams,
}

impl GasCurve {
    pub fn new(p: &GasParams, stops: &StopParams) -> GasCurve {
        let (lo, hi) = (stops.metal_s - 0.05, stops.rebound_s + 0.05);
        let width = (hi - lo) / GAS_PIECES as f64;
        let n_d = p.dampers_per_axle as f64;
        let (v, a) = (p.volume, p.rod_area);
        // Remainder of each expansion: sum over k > degree of [n]_k / k! q^k with
        // q = A (width / 2) / (V + A s), largest at the low end.
        let q = a * 0.5 * width / (v + a * lo);
        let series = lo < hi && q > 0.0 && q <= 0.005 && p.n <= 2.0;
        let pieces = series.then(|| {
            (0..GAS_PIECES)
                .map(|i| {
                    let centre = lo + (i as f64 + 0.5) * width;
                    let w = v + a * centre;
                    let base = n_d * a * p.p0 * (v / w).powf(p.n);
                    let mut c = [0.0; GAS_DEGREE + 1];
                    // d^k/ds^k (V / w)^n = (-1)^k [n]_k (A / w)^k (V / w)^n, times width^k / k!.
                    let mut term = base;
                    for (k, ck) in c.iter_mut().enumerate() {
                        if k > 0 {
                            term *= -(p.n + (k - 1) as f64) * a * width / (w * k as f64);
                        }
                        *ck = term;
                    }
                    c[0] -= n_d * a * p.p_atm;
                    c
                })
                .collect()
        });
        GasCurve {
            lo,
            inv_width: 1.0 / width,
            pieces,
            p: *p,
        }
    }

    /// Gas force of all dampers of the axle at stroke `s` [N].
    #[inline]
    pub fn force(&self, s: f64) -> f64 {
        if let Some(pieces) = &self.pieces {
            let x = (s - self.lo) * self.inv_width;
            if x >= 0.0 && x < GAS_PIECES as f64 {
                let i = x as usize;
                let tau = x - i as f64 - 0.5;
                let c = &pieces[i];
                let mut acc = c[GAS_DEGREE];
                for k in (0..GAS_DEGREE).rev() {
                    acc = acc * tau + c[k];
                }
                return acc;
            }
        }
        gas_force(&self.p, s)
    }

    /// Whether the piecewise polynomials are in use (false: every call evaluates `powf`).
    pub fn uses_series(&self) -> bool {
        self.pieces.is_some()
    }
}

/// Sum of the bump-stop, metal-stop and rebound-stop forces [N] (positive extends).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct StopForces {
    pub bump: f64,
    pub metal: f64,
    pub rebound: f64,
}

#[inline]
pub fn stop_forces(p: &StopParams, s: f64, s_dot: f64) -> StopForces {
    let mut out = StopForces::default();
    let e = p.bump_s - s;
    if e > 0.0 {
        out.bump = (p.bump_k * e
            + p.bump_k3 * e * e * e
            + p.bump_c * (e / p.bump_ramp).min(1.0) * (-s_dot).max(0.0))
        .max(0.0);
    }
    let e = p.metal_s - s;
    if e > 0.0 {
        out.metal = (p.metal_k * e - p.metal_c * s_dot).max(0.0);
    }
    let e = s - p.rebound_s;
    if e > 0.0 {
        out.rebound = -(p.rebound_k * e
            + p.rebound_c * (e / p.rebound_ramp).min(1.0) * s_dot.max(0.0))
        .max(0.0);
    }
    out
}

/// Elastic energy of the stops (their spring parts only) relative to s = 0.
pub fn stop_energy(p: &StopParams, s: f64) -> f64 {
    let mut e_tot = 0.0;
    let e = p.bump_s - s;
    if e > 0.0 {
        e_tot += 0.5 * p.bump_k * e * e + 0.25 * p.bump_k3 * e.powi(4);
    }
    let e = p.metal_s - s;
    if e > 0.0 {
        e_tot += 0.5 * p.metal_k * e * e;
    }
    let e = s - p.rebound_s;
    if e > 0.0 {
        e_tot += 0.5 * p.rebound_k * e * e;
    }
    e_tot
}

/// Gas energy relative to s = 0.
pub fn gas_energy(p: &GasParams, s: f64) -> f64 {
    integrate(|x| -gas_force(p, x), 0.0, s)
}

/// Composite Simpson rule with enough panels for the smooth-by-pieces integrands here.
fn integrate(f: impl Fn(f64) -> f64, a: f64, b: f64) -> f64 {
    let n = 2000;
    let h = (b - a) / n as f64;
    if h == 0.0 {
        return 0.0;
    }
    let mut sum = f(a) + f(b);
    for k in 1..n {
        let w = if k % 2 == 1 { 4.0 } else { 2.0 };
        sum += w * f(a + k as f64 * h);
    }
    sum * h / 3.0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gas_series_matches_the_closed_form() {
        let p = crate::model::params::Params::set0();
        let curve = GasCurve::new(&p.gas, &p.stop);
        assert!(curve.uses_series());
        let (lo, hi) = (p.stop.metal_s - 0.05, p.stop.rebound_s + 0.05);
        for k in 0..=10_000 {
            let s = lo - 0.1 + (hi - lo + 0.2) * k as f64 / 10_000.0;
            let exact = gas_force(&p.gas, s);
            assert!((curve.force(s) - exact).abs() <= 2e-15 * exact.abs(), "{s}");
        }
        // A gas volume the rod nearly fills at the metal stop: the series would not
        // converge, so the closed form is used throughout.
        let mut g = p.gas;
        g.volume = g.rod_area * (0.05 - p.stop.metal_s) * 1.0001;
        let tight = GasCurve::new(&g, &p.stop);
        assert!(!tight.uses_series());
        assert_eq!(tight.force(-0.1), gas_force(&g, -0.1));
    }

    fn gas() -> GasParams {
        GasParams {
            rod_area: std::f64::consts::PI / 4.0 * 0.02 * 0.02,
            p0: 13e5,
            volume: 2e-4,
            n: 1.3,
            p_atm: 1e5,
            dampers_per_axle: 4,
        }
    }

    #[test]
    fn gas_force_matches_spec_figures() {
        // Spec 9.2: 1508 N at s = 0, 2191 N at -0.15, 1275 N at +0.08 (per axle).
        assert!((gas_force(&gas(), 0.0) - 1508.0).abs() < 1.0);
        assert!((gas_force(&gas(), -0.15) - 2191.0).abs() < 2.0);
        assert!((gas_force(&gas(), 0.08) - 1275.0).abs() < 2.0);
    }

    #[test]
    fn springs_in_series_then_tender_solid() {
        let st = SpringStack::new(
            &SpringParams {
                k_main: 52e3,
                k_tender: 104e3,
            },
            -0.05,
            4182.0,
        );
        assert!((st.k_series - 34666.67).abs() < 0.01);
        let f1 = st.force(-0.04);
        assert!((f1 - (4182.0 + 34_666.666_666_7 * 0.04)).abs() < 1e-3);
        // Continuous at the crossover, main rate after.
        assert!((st.force(-0.05 - 1e-12) - st.force(-0.05)).abs() < 1e-6);
        let slope = (st.force(-0.10) - st.force(-0.09)) / 0.01;
        assert!((slope - 52e3).abs() < 1e-6);
        // Cannot pull.
        assert_eq!(st.force(0.5), 0.0);
    }

    #[test]
    fn stops_engage_only_beyond_their_points() {
        let p = StopParams {
            bump_s: -0.13,
            bump_k: 1e5,
            bump_k3: 2e7,
            bump_c: 4400.0,
            bump_ramp: 0.01,
            metal_s: -0.17,
            metal_k: 5e6,
            metal_c: 2e4,
            rebound_s: 0.08,
            rebound_k: 5e5,
            rebound_c: 5e3,
            rebound_ramp: 0.005,
        };
        assert_eq!(stop_forces(&p, -0.1, -3.0), StopForces::default());
        let f = stop_forces(&p, -0.14, -2.0);
        assert!((f.bump - (1e5 * 0.01 + 2e7 * 1e-6 + 4400.0 * 2.0)).abs() < 1e-6);
        assert!(stop_forces(&p, 0.09, 1.0).rebound < 0.0);
        assert!(stop_forces(&p, -0.18, 0.0).metal > 0.0);
    }
}

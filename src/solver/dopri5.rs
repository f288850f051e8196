//! Adaptive Dormand–Prince 5(4) with FSAL and 4th-order dense output, written here (not
//! taken from a crate) because its whole state — step size, last derivative, the stages of
//! the last step — must be a plain value that goes into FMU snapshots, and because it must
//! keep running across communication points. Step control follows MATLAB ode45 / scipy
//! RK45 (RMS error norm, safety 0.9, factors 0.2..10, no growth right after a rejection),
//! so step counts are comparable with the reference prototype.

/// A first-order ODE system of fixed size N.
pub trait OdeSystem<const N: usize> {
    type Error;
    fn rhs(&self, t: f64, y: &[f64; N], dy: &mut [f64; N]) -> Result<(), Self::Error>;
}

/// Butcher tableau of Dormand–Prince 5(4).
const C: [f64; 7] = [0.0, 1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0, 1.0, 1.0];
const A: [[f64; 6]; 7] = [
    [0.0; 6],
    [1.0 / 5.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0],
    [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0],
    [
        19372.0 / 6561.0,
        -25360.0 / 2187.0,
        64448.0 / 6561.0,
        -212.0 / 729.0,
        0.0,
        0.0,
    ],
    [
        9017.0 / 3168.0,
        -355.0 / 33.0,
        46732.0 / 5247.0,
        49.0 / 176.0,
        -5103.0 / 18656.0,
        0.0,
    ],
    [
        35.0 / 384.0,
        0.0,
        500.0 / 1113.0,
        125.0 / 192.0,
        -2187.0 / 6784.0,
        11.0 / 84.0,
    ],
];
/// Difference between the 5th- and 4th-order weights (the error estimator), incl. the FSAL stage.
const E: [f64; 7] = [
    -71.0 / 57600.0,
    0.0,
    71.0 / 16695.0,
    -71.0 / 1920.0,
    17253.0 / 339200.0,
    -22.0 / 525.0,
    1.0 / 40.0,
];
/// Dense-output polynomial coefficients (Shampine's 4th-order interpolant, as scipy RK45).
const P: [[f64; 4]; 7] = [
    [
        1.0,
        -8048581381.0 / 2820520608.0,
        8663915743.0 / 2820520608.0,
        -12715105075.0 / 11282082432.0,
    ],
    [0.0, 0.0, 0.0, 0.0],
    [
        0.0,
        131558114200.0 / 32700410799.0,
        -68118460800.0 / 10900136933.0,
        87487479700.0 / 32700410799.0,
    ],
    [
        0.0,
        -1754552775.0 / 470086768.0,
        14199869525.0 / 1410260304.0,
        -10690763975.0 / 1880347072.0,
    ],
    [
        0.0,
        127303824393.0 / 49829197408.0,
        -318862633887.0 / 49829197408.0,
        701980252875.0 / 199316789632.0,
    ],
    [
        0.0,
        -282668133.0 / 205662961.0,
        2019193451.0 / 616988883.0,
        -1453857185.0 / 822651844.0,
    ],
    [
        0.0,
        40617522.0 / 29380423.0,
        -110615467.0 / 29380423.0,
        69997945.0 / 29380423.0,
    ],
];

const SAFETY: f64 = 0.9;
const MIN_FACTOR: f64 = 0.2;
const MAX_FACTOR: f64 = 10.0;

/// Why a step could not be taken.
#[derive(Clone, Debug, PartialEq)]
pub enum StepError<E> {
    /// The step size fell below the floor at time `t` (the last accepted time).
    StepTooSmall { t: f64, h: f64 },
    /// The right-hand side itself failed at an accepted time.
    Rhs { t: f64, error: E },
}

/// Tolerances and step limits.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tolerances<const N: usize> {
    pub rtol: f64,
    pub atol: [f64; N],
    pub h_max: f64,
    pub h_min: f64,
}

/// Integrator state: everything needed to continue, as plain numbers.
#[derive(Clone, Debug, PartialEq)]
pub struct Dopri5<const N: usize> {
    pub tol: Tolerances<N>,
    /// Time and state at the end of the last accepted step.
    pub t: f64,
    pub y: [f64; N],
    /// f(t, y), reused as the first stage of the next step (FSAL).
    pub f: [f64; N],
    /// Proposed size of the next step (0 before the first step: chosen automatically).
    pub h_abs: f64,
    /// Start time, state and stages of the last accepted step, for dense output.
    pub t_old: f64,
    pub y_old: [f64; N],
    pub k: [[f64; N]; 7],
    /// Counters.
    pub rhs_evals: u64,
    pub accepted: u64,
    pub rejected: u64,
}

fn rms_norm<const N: usize>(v: &[f64; N], scale: &[f64; N]) -> f64 {
    let mut s = 0.0;
    for i in 0..N {
        let x = v[i] / scale[i];
        s += x * x;
    }
    (s / N as f64).sqrt()
}

impl<const N: usize> Dopri5<N> {
    /// Starts at (t0, y0); evaluates f(t0, y0) once.
    pub fn new<S: OdeSystem<N>>(
        sys: &S,
        t0: f64,
        y0: [f64; N],
        tol: Tolerances<N>,
    ) -> Result<Self, S::Error> {
        let mut f = [0.0; N];
        sys.rhs(t0, &y0, &mut f)?;
        Ok(Dopri5 {
            tol,
            t: t0,
            y: y0,
            f,
            h_abs: 0.0,
            t_old: t0,
            y_old: y0,
            k: [[0.0; N]; 7],
            rhs_evals: 1,
            accepted: 0,
            rejected: 0,
        })
    }

    /// Restarts the solution at (t, y) keeping the step-size memory, e.g. after an input
    /// changed at a communication point the last step had already passed.
    pub fn reseat<S: OdeSystem<N>>(
        &mut self,
        sys: &S,
        t: f64,
        y: [f64; N],
    ) -> Result<(), S::Error> {
        sys.rhs(t, &y, &mut self.f)?;
        self.rhs_evals += 1;
        self.t = t;
        self.y = y;
        self.t_old = t;
        self.y_old = y;
        self.k = [[0.0; N]; 7];
        Ok(())
    }

    /// Hairer's initial step heuristic, as scipy's `select_initial_step`.
    fn initial_step<S: OdeSystem<N>>(&mut self, sys: &S, t_bound: f64) -> Result<f64, S::Error> {
        let interval = t_bound - self.t;
        let mut scale = [0.0; N];
        for i in 0..N {
            scale[i] = self.tol.atol[i] + self.y[i].abs() * self.tol.rtol;
        }
        let d0 = rms_norm(&self.y, &scale);
        let d1 = rms_norm(&self.f, &scale);
        let mut h0 = if d0 < 1e-5 || d1 < 1e-5 {
            1e-6
        } else {
            0.01 * d0 / d1
        };
        h0 = h0.min(interval);
        let mut y1 = [0.0; N];
        for i in 0..N {
            y1[i] = self.y[i] + h0 * self.f[i];
        }
        let mut f1 = [0.0; N];
        sys.rhs(self.t + h0, &y1, &mut f1)?;
        self.rhs_evals += 1;
        let mut df = [0.0; N];
        for i in 0..N {
            df[i] = f1[i] - self.f[i];
        }
        let d2 = rms_norm(&df, &scale) / h0;
        let h1 = if d1 <= 1e-15 && d2 <= 1e-15 {
            (h0 * 1e-3).max(1e-6)
        } else {
            (0.01 / d1.max(d2)).powf(1.0 / 5.0)
        };
        Ok((100.0 * h0).min(h1).min(interval))
    }

    /// Takes one accepted step towards `t_bound` (never past it). Rejected attempts are
    /// retried with a smaller step; a step below `h_min`, or a non-finite solution that
    /// cannot be cured by shrinking, is an error.
    pub fn step<S: OdeSystem<N>>(
        &mut self,
        sys: &S,
        t_bound: f64,
    ) -> Result<(), StepError<S::Error>> {
        if self.h_abs == 0.0 {
            self.h_abs = self
                .initial_step(sys, t_bound)
                .map_err(|error| StepError::Rhs { t: self.t, error })?;
        }
        let mut h_abs = self.h_abs.min(self.tol.h_max);
        let mut rejected = false;
        let min_step = self.tol.h_min.max(10.0 * (next_up(self.t) - self.t));
        loop {
            if h_abs < min_step {
                return Err(StepError::StepTooSmall {
                    t: self.t,
                    h: h_abs,
                });
            }
            let mut h = h_abs;
            let mut t_new = self.t + h;
            if t_new > t_bound {
                t_new = t_bound;
                h = t_new - self.t;
                h_abs = h;
            }
            let mut k = [[0.0; N]; 7];
            k[0] = self.f;
            let mut y_new = [0.0; N];
            let mut ok = true;
            for s in 1..7 {
                // Summed stage by stage over whole vectors (the same order per component
                // as a per-component loop, so the same rounding, but vectorised).
                let mut acc = [0.0; N];
                for (j, kj) in k.iter().enumerate().take(s) {
                    let a = A[s][j];
                    for i in 0..N {
                        acc[i] += a * kj[i];
                    }
                }
                let mut ys = [0.0; N];
                for i in 0..N {
                    ys[i] = self.y[i] + h * acc[i];
                }
                if s == 6 {
                    y_new = ys;
                }
                self.rhs_evals += 1;
                if sys.rhs(self.t + C[s] * h, &ys, &mut k[s]).is_err() {
                    ok = false;
                    break;
                }
            }
            let error_norm = if ok {
                let mut err = [0.0; N];
                let mut scale = [0.0; N];
                let mut e = [0.0; N];
                for (j, kj) in k.iter().enumerate() {
                    for i in 0..N {
                        e[i] += E[j] * kj[i];
                    }
                }
                for i in 0..N {
                    err[i] = h * e[i];
                    scale[i] =
                        self.tol.atol[i] + self.y[i].abs().max(y_new[i].abs()) * self.tol.rtol;
                }
                let n = rms_norm(&err, &scale);
                if n.is_finite() {
                    n
                } else {
                    f64::INFINITY
                }
            } else {
                f64::INFINITY
            };
            if error_norm < 1.0 {
                let mut factor = if error_norm == 0.0 {
                    MAX_FACTOR
                } else {
                    MAX_FACTOR.min(SAFETY * error_norm.powf(-0.2))
                };
                if rejected {
                    factor = factor.min(1.0);
                }
                self.t_old = self.t;
                self.y_old = self.y;
                self.k = k;
                self.t = t_new;
                self.y = y_new;
                self.f = k[6];
                self.h_abs = h_abs * factor;
                self.accepted += 1;
                return Ok(());
            }
            let shrink = if error_norm.is_finite() {
                MIN_FACTOR.max(SAFETY * error_norm.powf(-0.2))
            } else {
                MIN_FACTOR
            };
            h_abs *= shrink;
            rejected = true;
            self.rejected += 1;
        }
    }

    /// 4th-order interpolant of the last accepted step at t in [t_old, t].
    pub fn dense(&self, t: f64) -> [f64; N] {
        let h = self.t - self.t_old;
        if h == 0.0 || t == self.t {
            return self.y;
        }
        let x = (t - self.t_old) / h;
        let pw = [x, x * x, x * x * x, x * x * x * x];
        let mut acc = [0.0; N];
        for (j, kj) in self.k.iter().enumerate() {
            let q = P[j][0] * pw[0] + P[j][1] * pw[1] + P[j][2] * pw[2] + P[j][3] * pw[3];
            for i in 0..N {
                acc[i] += kj[i] * q;
            }
        }
        let mut out = self.y_old;
        for i in 0..N {
            out[i] += h * acc[i];
        }
        out
    }
}

/// The next representable f64 above x (for the scipy-style minimum step).
fn next_up(x: f64) -> f64 {
    if x.is_nan() || x == f64::INFINITY {
        return x;
    }
    if x == 0.0 {
        return f64::from_bits(1);
    }
    let bits = x.to_bits();
    f64::from_bits(if x > 0.0 { bits + 1 } else { bits - 1 })
}

#[cfg(test)]
mod tests {
    use super::*;

    struct Oscillator;
    impl OdeSystem<2> for Oscillator {
        type Error = ();
        fn rhs(&self, _t: f64, y: &[f64; 2], dy: &mut [f64; 2]) -> Result<(), ()> {
            dy[0] = y[1];
            dy[1] = -y[0];
            Ok(())
        }
    }

    fn tol(rtol: f64) -> Tolerances<2> {
        Tolerances {
            rtol,
            atol: [rtol * 1e-3; 2],
            h_max: 1.0,
            h_min: 1e-12,
        }
    }

    #[test]
    fn harmonic_oscillator_is_accurate() {
        let mut s = Dopri5::new(&Oscillator, 0.0, [1.0, 0.0], tol(1e-9)).unwrap();
        while s.t < 10.0 {
            s.step(&Oscillator, 10.0).unwrap();
        }
        assert_eq!(s.t, 10.0);
        assert!((s.y[0] - 10f64.cos()).abs() < 1e-7);
        assert!((s.y[1] + 10f64.sin()).abs() < 1e-7);
    }

    #[test]
    fn dense_output_is_fourth_order_accurate() {
        let mut s = Dopri5::new(&Oscillator, 0.0, [1.0, 0.0], tol(1e-8)).unwrap();
        let mut worst: f64 = 0.0;
        while s.t < 5.0 {
            s.step(&Oscillator, 5.0).unwrap();
            for k in 1..10 {
                let t = s.t_old + (s.t - s.t_old) * k as f64 / 10.0;
                worst = worst.max((s.dense(t)[0] - t.cos()).abs());
            }
            assert_eq!(s.dense(s.t_old), s.y_old);
        }
        assert!(worst < 1e-6, "{worst}");
    }

    #[test]
    fn step_count_matches_fifth_order_scaling() {
        let count = |rtol| {
            let mut s = Dopri5::new(&Oscillator, 0.0, [1.0, 0.0], tol(rtol)).unwrap();
            while s.t < 20.0 {
                s.step(&Oscillator, 20.0).unwrap();
            }
            s.accepted as f64
        };
        // Steps grow like tol^(-1/5): 100x tighter means about 2.5x more steps.
        let ratio = count(1e-10) / count(1e-8);
        assert!(ratio > 2.0 && ratio < 3.2, "{ratio}");
    }

    struct Blowup;
    impl OdeSystem<1> for Blowup {
        type Error = ();
        fn rhs(&self, t: f64, _y: &[f64; 1], dy: &mut [f64; 1]) -> Result<(), ()> {
            dy[0] = if t > 0.5 { f64::NAN } else { 1.0 };
            Ok(())
        }
    }

    #[test]
    fn non_finite_rhs_ends_in_step_too_small() {
        let tol = Tolerances {
            rtol: 1e-6,
            atol: [1e-6],
            h_max: 0.1,
            h_min: 1e-8,
        };
        let mut s = Dopri5::new(&Blowup, 0.0, [0.0], tol).unwrap();
        let mut res = Ok(());
        for _ in 0..1000 {
            res = s.step(&Blowup, 1.0);
            if res.is_err() {
                break;
            }
        }
        match res {
            Err(StepError::StepTooSmall { t, .. }) => assert!(t <= 0.5 && t > 0.49),
            other => panic!("expected StepTooSmall, got {other:?}"),
        }
        assert!(s.y[0].is_finite());
    }
}

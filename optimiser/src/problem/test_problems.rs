//! The ZDT1, ZDT2, ZDT3 (two objectives) and DTLZ2 (any number of objectives) test problems
//! with their exact Pareto fronts, for measuring the quality of the search against known
//! answers; and a mixed-integer one (ZDT1's front with whole-number variables whose optimum
//! lies inside their range), for the search over discrete values.

use super::{Evaluation, Problem};
use std::f64::consts::PI;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TestProblem {
    Zdt1,
    Zdt2,
    Zdt3,
    Dtlz2,
    /// x1 in [0, 1] continuous, x2..xn whole numbers in 0..10; f1 = x1,
    /// g = 1 + 9 sum |x_i - 3| / (10 (n - 1)), f2 = g (1 - sqrt(f1 / g)): the optimum has every
    /// whole number at 3 and the front is ZDT1's.
    Mixed,
}

/// The whole-number variables' range and optimum of [`TestProblem::Mixed`].
pub const MIXED_UPPER: f64 = 10.0;
pub const MIXED_OPTIMUM: f64 = 3.0;

pub struct Benchmark {
    pub kind: TestProblem,
    pub n_var: usize,
    /// Number of objectives (2 for ZDT; DTLZ2 takes any M >= 2 with n_var >= M).
    pub n_obj: usize,
}

impl TestProblem {
    pub fn parse(s: &str) -> Option<TestProblem> {
        match s {
            "zdt1" => Some(TestProblem::Zdt1),
            "zdt2" => Some(TestProblem::Zdt2),
            "zdt3" => Some(TestProblem::Zdt3),
            "dtlz2" => Some(TestProblem::Dtlz2),
            "mixed" => Some(TestProblem::Mixed),
            _ => None,
        }
    }

    pub fn default_vars(self) -> usize {
        match self {
            TestProblem::Dtlz2 => 12,
            TestProblem::Mixed => 10,
            _ => 30,
        }
    }
}

impl Benchmark {
    /// The two-objective problem with its default number of variables.
    pub fn new(kind: TestProblem) -> Benchmark {
        Benchmark {
            kind,
            n_var: kind.default_vars(),
            n_obj: 2,
        }
    }

    pub fn f(&self, x: &[f64]) -> Vec<f64> {
        let n = x.len() as f64;
        match self.kind {
            TestProblem::Zdt1 | TestProblem::Zdt2 | TestProblem::Zdt3 => {
                let g = 1.0 + 9.0 * x[1..].iter().sum::<f64>() / (n - 1.0);
                let f1 = x[0];
                let r = f1 / g;
                let h = match self.kind {
                    TestProblem::Zdt1 => 1.0 - r.sqrt(),
                    TestProblem::Zdt2 => 1.0 - r * r,
                    _ => 1.0 - r.sqrt() - r * (10.0 * PI * f1).sin(),
                };
                vec![f1, g * h]
            }
            TestProblem::Mixed => {
                let g = 1.0
                    + 9.0
                        * x[1..]
                            .iter()
                            .map(|v| (v - MIXED_OPTIMUM).abs() / MIXED_UPPER)
                            .sum::<f64>()
                        / (n - 1.0);
                vec![x[0], g * (1.0 - (x[0] / g).sqrt())]
            }
            TestProblem::Dtlz2 => {
                // Deb, Thiele, Laumanns & Zitzler (2002): the first M - 1 variables place the
                // point on the sphere, the rest (g) push it outwards.
                let m = self.n_obj;
                let g: f64 = x[m - 1..].iter().map(|v| (v - 0.5).powi(2)).sum();
                (0..m)
                    .map(|i| {
                        let mut f = 1.0 + g;
                        for v in &x[..m - 1 - i] {
                            f *= (v * PI / 2.0).cos();
                        }
                        if i > 0 {
                            f *= (x[m - 1 - i] * PI / 2.0).sin();
                        }
                        f
                    })
                    .collect()
            }
        }
    }

    /// The exact Pareto front sampled at about `n` points (ZDT3: its five disconnected
    /// pieces; DTLZ2 with M > 2: Das-Dennis directions projected onto the unit sphere).
    pub fn true_front(&self, n: usize) -> Vec<Vec<f64>> {
        if self.kind == TestProblem::Dtlz2 && self.n_obj > 2 {
            let m = self.n_obj;
            let p = (1..)
                .take_while(|&p| crate::algorithm::nsga3::direction_count(m, p) <= n.max(m))
                .last()
                .unwrap_or(1);
            return crate::algorithm::nsga3::das_dennis(m, p)
                .into_iter()
                .map(|w| {
                    let r = w.iter().map(|v| v * v).sum::<f64>().sqrt();
                    w.iter().map(|v| v / r).collect()
                })
                .collect();
        }
        let pts: Vec<Vec<f64>> = (0..n)
            .map(|k| {
                let t = k as f64 / (n - 1) as f64;
                match self.kind {
                    TestProblem::Zdt1 | TestProblem::Mixed => vec![t, 1.0 - t.sqrt()],
                    TestProblem::Zdt2 => vec![t, 1.0 - t * t],
                    TestProblem::Zdt3 => vec![t, 1.0 - t.sqrt() - t * (10.0 * PI * t).sin()],
                    TestProblem::Dtlz2 => vec![(t * PI / 2.0).cos(), (t * PI / 2.0).sin()],
                }
            })
            .collect();
        if self.kind != TestProblem::Zdt3 {
            return pts;
        }
        pts.iter()
            .filter(|p| !pts.iter().any(|q| crate::pareto::dominates(q, p)))
            .cloned()
            .collect()
    }
}

impl Problem for Benchmark {
    type Worker = ();

    fn variable_names(&self) -> Vec<String> {
        (1..=self.n_var).map(|k| format!("x{k}")).collect()
    }
    fn bounds(&self) -> Vec<(f64, f64)> {
        let mut b = vec![(0.0, 1.0); self.n_var];
        if self.kind == TestProblem::Mixed {
            b[1..].fill((0.0, MIXED_UPPER));
        }
        b
    }
    fn steps(&self) -> Vec<Option<f64>> {
        if self.kind != TestProblem::Mixed {
            return Vec::new();
        }
        let mut s = vec![Some(1.0); self.n_var];
        s[0] = None;
        s
    }
    fn objective_names(&self) -> Vec<String> {
        (1..=self.n_obj).map(|k| format!("f{k}")).collect()
    }
    fn make_worker(&self) -> anyhow::Result<()> {
        Ok(())
    }
    fn evaluate(&self, _w: &mut (), x: &[f64]) -> Evaluation {
        Evaluation {
            objectives: self.f(x),
            constraints: vec![],
            raw: vec![],
            failure: None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_mixed_problem_has_its_optimum_at_the_whole_number_three() {
        let b = Benchmark {
            kind: TestProblem::Mixed,
            n_var: 10,
            n_obj: 2,
        };
        let mut x = vec![3.0; 10];
        x[0] = 0.36;
        assert!((b.f(&x)[1] - 0.4).abs() < 1e-12);
        x[4] = 4.0;
        assert!(b.f(&x)[1] > 0.4 + 0.05);
        assert_eq!(b.steps()[..2], [None, Some(1.0)]);
        assert_eq!(b.bounds()[1], (0.0, 10.0));
    }

    #[test]
    fn optimal_designs_lie_on_the_true_front() {
        for kind in [TestProblem::Zdt1, TestProblem::Zdt2, TestProblem::Zdt3] {
            let b = Benchmark {
                kind,
                n_var: 30,
                n_obj: 2,
            };
            let mut x = vec![0.0; 30];
            x[0] = 0.3;
            let f = b.f(&x);
            let expect = match kind {
                TestProblem::Zdt1 => 1.0 - 0.3f64.sqrt(),
                TestProblem::Zdt2 => 1.0 - 0.09,
                _ => 1.0 - 0.3f64.sqrt() - 0.3 * (3.0 * PI).sin(),
            };
            assert!((f[1] - expect).abs() < 1e-12);
        }
        let d = Benchmark::new(TestProblem::Dtlz2);
        let mut x = vec![0.5; 12];
        x[0] = 0.37;
        let f = d.f(&x);
        assert!((f[0].hypot(f[1]) - 1.0).abs() < 1e-12);
        // Three and four objectives: optimal designs (x_M.. = 0.5) lie on the unit sphere,
        // others outside it; f1 = cos(x1 pi/2) cos(x2 pi/2) for M = 3.
        for m in [3, 4] {
            let d = Benchmark {
                kind: TestProblem::Dtlz2,
                n_var: 12,
                n_obj: m,
            };
            let mut x = vec![0.5; 12];
            x[0] = 0.2;
            x[1] = 0.7;
            let f = d.f(&x);
            assert_eq!(f.len(), m);
            assert!((f.iter().map(|v| v * v).sum::<f64>() - 1.0).abs() < 1e-12);
            x[m] = 0.9;
            assert!(d.f(&x).iter().map(|v| v * v).sum::<f64>() > 1.0);
            let front = d.true_front(100);
            assert!(front
                .iter()
                .all(|p| (p.iter().map(|v| v * v).sum::<f64>() - 1.0).abs() < 1e-12));
        }
        let x = [0.2, 0.7, 0.5, 0.5];
        let three = Benchmark {
            kind: TestProblem::Dtlz2,
            n_var: 4,
            n_obj: 3,
        }
        .f(&x);
        let c = |v: f64| (v * PI / 2.0).cos();
        let sn = |v: f64| (v * PI / 2.0).sin();
        assert!((three[0] - c(0.2) * c(0.7)).abs() < 1e-15);
        assert!((three[1] - c(0.2) * sn(0.7)).abs() < 1e-15);
        assert!((three[2] - sn(0.2)).abs() < 1e-15);
        let zdt3 = Benchmark::new(TestProblem::Zdt3).true_front(2000);
        assert!(zdt3.len() < 2000 && zdt3.len() > 200);
    }
}

//! The ZDT1, ZDT2, ZDT3 and DTLZ2 (two objectives) test problems with their exact Pareto
//! fronts, for measuring the quality of the search against known answers.

use super::{Evaluation, Problem};
use std::f64::consts::PI;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TestProblem {
    Zdt1,
    Zdt2,
    Zdt3,
    Dtlz2,
}

pub struct Benchmark {
    pub kind: TestProblem,
    pub n_var: usize,
}

impl TestProblem {
    pub fn parse(s: &str) -> Option<TestProblem> {
        match s {
            "zdt1" => Some(TestProblem::Zdt1),
            "zdt2" => Some(TestProblem::Zdt2),
            "zdt3" => Some(TestProblem::Zdt3),
            "dtlz2" => Some(TestProblem::Dtlz2),
            _ => None,
        }
    }

    pub fn default_vars(self) -> usize {
        match self {
            TestProblem::Dtlz2 => 12,
            _ => 30,
        }
    }
}

impl Benchmark {
    pub fn f(&self, x: &[f64]) -> [f64; 2] {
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
                [f1, g * h]
            }
            TestProblem::Dtlz2 => {
                let g: f64 = x[1..].iter().map(|v| (v - 0.5).powi(2)).sum();
                let a = x[0] * PI / 2.0;
                [(1.0 + g) * a.cos(), (1.0 + g) * a.sin()]
            }
        }
    }

    /// The exact Pareto front sampled at `n` points (ZDT3: its five disconnected pieces).
    pub fn true_front(&self, n: usize) -> Vec<[f64; 2]> {
        let pts: Vec<[f64; 2]> = (0..n)
            .map(|k| {
                let t = k as f64 / (n - 1) as f64;
                match self.kind {
                    TestProblem::Zdt1 => [t, 1.0 - t.sqrt()],
                    TestProblem::Zdt2 => [t, 1.0 - t * t],
                    TestProblem::Zdt3 => [t, 1.0 - t.sqrt() - t * (10.0 * PI * t).sin()],
                    TestProblem::Dtlz2 => [(t * PI / 2.0).cos(), (t * PI / 2.0).sin()],
                }
            })
            .collect();
        if self.kind != TestProblem::Zdt3 {
            return pts;
        }
        pts.iter()
            .copied()
            .filter(|p| !pts.iter().any(|q| crate::pareto::dominates(q, p)))
            .collect()
    }
}

impl Problem for Benchmark {
    type Worker = ();

    fn variable_names(&self) -> Vec<String> {
        (1..=self.n_var).map(|k| format!("x{k}")).collect()
    }
    fn bounds(&self) -> Vec<(f64, f64)> {
        vec![(0.0, 1.0); self.n_var]
    }
    fn objective_names(&self) -> Vec<String> {
        vec!["f1".into(), "f2".into()]
    }
    fn make_worker(&self) -> anyhow::Result<()> {
        Ok(())
    }
    fn evaluate(&self, _w: &mut (), x: &[f64]) -> Evaluation {
        Evaluation {
            objectives: self.f(x).to_vec(),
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
    fn optimal_designs_lie_on_the_true_front() {
        for kind in [TestProblem::Zdt1, TestProblem::Zdt2, TestProblem::Zdt3] {
            let b = Benchmark { kind, n_var: 30 };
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
        let d = Benchmark {
            kind: TestProblem::Dtlz2,
            n_var: 12,
        };
        let mut x = vec![0.5; 12];
        x[0] = 0.37;
        let f = d.f(&x);
        assert!((f[0].hypot(f[1]) - 1.0).abs() < 1e-12);
        let zdt3 = Benchmark {
            kind: TestProblem::Zdt3,
            n_var: 30,
        }
        .true_front(2000);
        assert!(zdt3.len() < 2000 && zdt3.len() > 200);
    }
}

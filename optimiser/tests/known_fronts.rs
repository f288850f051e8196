//! The search against problems whose Pareto fronts are known exactly: the reported front
//! must come close to the analytical one (hypervolume and IGD), and one seed must give one
//! result whatever the thread count.

use orca_optimiser::pareto::{hypervolume_2d, igd};
use orca_optimiser::problem::test_problems::{Benchmark, TestProblem};
use orca_optimiser::run::{run, Evaluator, RunSettings, RunState};

fn solve(kind: TestProblem, algorithm: &str, seed: u64, threads: usize) -> Vec<[f64; 2]> {
    let problem = Benchmark {
        kind,
        n_var: kind.default_vars(),
    };
    let settings = RunSettings {
        algorithm: algorithm.into(),
        evaluations: 6000,
        population: 100,
        seed,
        reference: [1.1, 1.1],
        operators: Default::default(),
    };
    let mut state = RunState::new(&problem, settings).unwrap();
    let mut ev = Evaluator::new(&problem, threads).unwrap();
    run(&problem, &mut state, &mut ev, None, &mut |_| {}).unwrap();
    assert_eq!(state.evaluations, 6000);
    state
        .archive
        .sorted()
        .iter()
        .map(|d| [d.f[0], d.f[1]])
        .collect()
}

#[test]
fn nsga2_approaches_the_analytical_fronts() {
    // Exact hypervolumes w.r.t. (1.1, 1.1): ZDT1 1.21 - 1/3 = 0.8767, DTLZ2 1.21 - pi/4 = 0.4246.
    for (kind, min_hv, max_igd) in [
        (TestProblem::Zdt1, 0.77, 0.06),
        (TestProblem::Dtlz2, 0.418, 0.005),
        (TestProblem::Zdt3, 1.15, 0.08),
    ] {
        let front = solve(kind, "nsga2", 1, 2);
        let hv = hypervolume_2d(&front, [1.1, 1.1]);
        let exact = Benchmark {
            kind,
            n_var: kind.default_vars(),
        }
        .true_front(2000);
        let d = igd(&front, &exact);
        assert!(hv >= min_hv, "{kind:?}: hypervolume {hv}");
        assert!(d <= max_igd, "{kind:?}: IGD {d}");
        assert!(
            hv <= hypervolume_2d(&exact, [1.1, 1.1]) + 1e-9,
            "cannot beat the exact front"
        );
    }
}

#[test]
fn gamultiobj_converges_too() {
    let front = solve(TestProblem::Dtlz2, "gamultiobj", 1, 1);
    assert!(hypervolume_2d(&front, [1.1, 1.1]) > 0.39);
}

#[test]
fn one_seed_one_result_whatever_the_threads() {
    for alg in ["nsga2", "gamultiobj"] {
        let a = solve(TestProblem::Zdt2, alg, 9, 1);
        let b = solve(TestProblem::Zdt2, alg, 9, 3);
        assert_eq!(a, b, "{alg}");
        assert_ne!(
            a,
            solve(TestProblem::Zdt2, alg, 10, 1),
            "{alg}: seeds must matter"
        );
    }
}

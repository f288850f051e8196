//! The search against problems whose Pareto fronts are known exactly: the reported front
//! must come close to the analytical one (hypervolume and IGD), and one seed must give one
//! result whatever the thread count.

use orca_optimiser::pareto::{hypervolume, igd_n};
use orca_optimiser::problem::test_problems::{Benchmark, TestProblem};
use orca_optimiser::run::{Driver, RunSettings};

fn solve(kind: TestProblem, algorithm: &str, seed: u64, threads: usize) -> Vec<Vec<f64>> {
    let problem = Benchmark::new(kind);
    let settings = RunSettings {
        algorithm: algorithm.into(),
        evaluations: 6000,
        population: 100,
        seed,
        reference: vec![1.1, 1.1],
        operators: Default::default(),
        partitions: None,
    };
    let state = Driver::new(&problem, settings, None, threads)
        .unwrap()
        .run(&mut |_| {})
        .unwrap()
        .state;
    assert_eq!(state.evaluations, 6000);
    state.archive.sorted().iter().map(|d| d.f.clone()).collect()
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// Length of a sampled front (a polyline; the gaps between ZDT3's pieces left out).
fn length(front: &[Vec<f64>]) -> f64 {
    front
        .windows(2)
        .map(|w| ((w[1][0] - w[0][0]).powi(2) + (w[1][1] - w[0][1]).powi(2)).sqrt())
        .filter(|d| *d < 0.05)
        .sum()
}

#[test]
fn nsga2_approaches_the_analytical_fronts() {
    // Thresholds from benches/quality/results.md (pymoo 0.6.2's NSGA-II, same budget, seeds
    // 1-5): the median hypervolume over seeds 1-5 must reach pymoo's median, the claim
    // of docs/benchmarks.md; every seed must reach the low end of pymoo's range; and the median IGD
    // must not exceed the mean distance at which a front would lose pymoo's median
    // hypervolume gap (HV gap / front length).
    for (kind, pymoo_median, pymoo_low) in [
        (TestProblem::Zdt1, 0.7661, 0.7124),
        (TestProblem::Zdt3, 1.2014, 1.0993),
        (TestProblem::Dtlz2, 0.4180, 0.4169),
    ] {
        let exact = Benchmark::new(kind).true_front(2000);
        let exact_hv = hypervolume(&exact, &[1.1, 1.1]);
        let max_igd = (exact_hv - pymoo_median) / length(&exact);
        let (mut hvs, mut igds) = (Vec::new(), Vec::new());
        for seed in 1..=5 {
            let front = solve(kind, "nsga2", seed, 2);
            let hv = hypervolume(&front, &[1.1, 1.1]);
            assert!(
                hv <= exact_hv + 1e-9,
                "{kind:?}: cannot beat the exact front"
            );
            assert!(hv >= pymoo_low, "{kind:?} seed {seed}: hypervolume {hv}");
            hvs.push(hv);
            igds.push(igd_n(&front, &exact));
        }
        println!("{kind:?}: hypervolumes {hvs:?}, IGD {igds:?} (bound {max_igd:.4})");
        let (hv, d) = (median(hvs), median(igds));
        assert!(hv >= pymoo_median, "{kind:?}: median hypervolume {hv}");
        assert!(d <= max_igd, "{kind:?}: median IGD {d} above {max_igd}");
    }
}

#[test]
fn gamultiobj_converges_too() {
    // No outside reference for gamultiobj: its median over seeds 1-3 must come within 8 %
    // of DTLZ2's exact hypervolume 1.21 - pi/4 = 0.4246 (MATLAB's own documentation shows it
    // covering such a front; the paper's figures use it).
    let hvs: Vec<f64> = (1..=3)
        .map(|seed| {
            hypervolume(
                &solve(TestProblem::Dtlz2, "gamultiobj", seed, 1),
                &[1.1, 1.1],
            )
        })
        .collect();
    let exact = 1.21 - std::f64::consts::FRAC_PI_4;
    assert!(median(hvs.clone()) >= 0.92 * exact, "{hvs:?}");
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

/// NSGA-III on 3-objective DTLZ2 (12 variables) at pymoo's benchmark budget (9,200
/// evaluations, population 92, 12 Das-Dennis partitions = 91 directions), seeds 1-5, against
/// the known front, the unit sphere's octant: the final population lies on it (median
/// |‖f‖ - 1| within 1e-2), spreads over the directions as the niching should (each of the
/// 91 directions has a member within 0.1 of it in angle, median of seeds), and its
/// hypervolume reaches pymoo 0.6.2's NSGA3 on the same budget to 1 % (median 0.7370,
/// benches/quality/results.md; the exact front's is 1.331 - pi/6 = 0.8074).
#[test]
fn nsga3_reaches_and_covers_the_three_objective_dtlz2_front() {
    let problem = Benchmark {
        kind: TestProblem::Dtlz2,
        n_var: 12,
        n_obj: 3,
    };
    let reference = vec![1.1; 3];
    let directions = orca_optimiser::algorithm::nsga3::das_dennis(3, 12);
    assert_eq!(directions.len(), 91);
    let (mut hvs, mut radii, mut covered) = (Vec::new(), Vec::new(), Vec::new());
    for seed in 1..=5 {
        let settings = RunSettings {
            algorithm: "nsga3".into(),
            evaluations: 9200,
            population: 92,
            seed,
            reference: reference.clone(),
            operators: orca_optimiser::algorithm::default_operators("nsga3"),
            partitions: Some(12),
        };
        let state = Driver::new(&problem, settings, None, 2)
            .unwrap()
            .run(&mut |_| {})
            .unwrap()
            .state;
        let pop: Vec<Vec<f64>> = state
            .algorithm
            .population()
            .into_iter()
            .map(|d| d.f)
            .collect();
        assert_eq!(pop.len(), 92);
        let hv = hypervolume(&pop, &reference);
        assert!(hv <= 1.331 - std::f64::consts::PI / 6.0 + 1e-9);
        hvs.push(hv);
        radii.push(median(
            pop.iter()
                .map(|f| (f.iter().map(|v| v * v).sum::<f64>().sqrt() - 1.0).abs())
                .collect(),
        ));
        // The angle between a direction and a point of the population.
        let angle = |w: &[f64], f: &[f64]| {
            let dot: f64 = w.iter().zip(f).map(|(a, b)| a * b).sum();
            let nw = w.iter().map(|v| v * v).sum::<f64>().sqrt();
            let nf = f.iter().map(|v| v * v).sum::<f64>().sqrt();
            (dot / (nw * nf)).clamp(-1.0, 1.0).acos()
        };
        let hit = directions
            .iter()
            .filter(|w| pop.iter().any(|f| angle(w, f) < 0.1))
            .count();
        covered.push(hit as f64);
    }
    println!("nsga3 dtlz2-3: population hypervolumes {hvs:?}, radius errors {radii:?}, directions covered {covered:?}");
    let (hv, radius, cover) = (median(hvs), median(radii), median(covered));
    assert!(hv >= 0.99 * 0.7370, "median population hypervolume {hv}");
    assert!(radius <= 1e-2, "median distance from the sphere {radius}");
    assert!(cover >= 91.0, "median directions covered {cover} of 91");
}

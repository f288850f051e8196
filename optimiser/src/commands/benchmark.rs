//! `orca-opt benchmark`: the algorithms on ZDT/DTLZ test problems with known fronts.

use super::*;

#[derive(Args)]
pub struct BenchmarkArgs {
    #[arg(long, value_parser = ["zdt1", "zdt2", "zdt3", "dtlz2"])]
    problem: String,
    /// Number of variables (default 30 for ZDT, 12 for DTLZ2).
    #[arg(long)]
    vars: Option<usize>,
    #[arg(long, default_value_t = 6000)]
    evals: i64,
    #[arg(long, default_value_t = 100)]
    pop: i64,
    #[arg(long, default_value_t = 1)]
    seed: u64,
    #[command(flatten)]
    pub operators: OperatorArgs,
    #[arg(long, default_value = "nsga2", value_parser = ["nsga2", "gamultiobj"])]
    algorithm: String,
    #[arg(long, default_value_t = 1)]
    threads: usize,
    #[arg(long)]
    out: PathBuf,
}

pub fn benchmark(a: BenchmarkArgs) -> Result<()> {
    let kind = TestProblem::parse(&a.problem)
        .ok_or_else(|| usage(format!("unknown problem {}", a.problem)))?;
    let n_var = a.vars.unwrap_or(kind.default_vars());
    if n_var < 2 {
        return Err(usage("--vars must be at least 2"));
    }
    if a.evals <= 0 {
        return Err(usage(format!("--evals must be positive, got {}", a.evals)));
    }
    if a.threads == 0 {
        return Err(usage("--threads must be at least 1"));
    }
    create_dir(&a.out)?;
    let problem = Benchmark { kind, n_var };
    let settings = RunSettings {
        algorithm: a.algorithm.clone(),
        evaluations: a.evals as u64,
        population: a.pop.max(0) as usize,
        seed: a.seed,
        reference: [1.1, 1.1],
        operators: a.operators.to_operators()?,
    };
    let mut state = RunState::new(&problem, settings).map_err(|e| usage(format!("{e:#}")))?;
    let mut evaluator = Evaluator::new(&problem, a.threads)?;
    let t0 = Instant::now();
    run::run(&problem, &mut state, &mut evaluator, None, &mut |_| {})?;
    let wall = t0.elapsed().as_secs_f64();
    let front: Vec<[f64; 2]> = state
        .archive
        .sorted()
        .iter()
        .map(|d| [d.f[0], d.f[1]])
        .collect();
    let hv = hypervolume_2d(&front, [1.1, 1.1]);
    let igd_v = igd(&front, &problem.true_front(1000));
    let rows: Vec<Vec<String>> = front.iter().map(|p| vec![num(p[0]), num(p[1])]).collect();
    report::write_csv(&a.out.join("front.csv"), &["f1".into(), "f2".into()], &rows)
        .map_err(out_err)?;
    let summary = json!({
        "problem": a.problem, "variables": n_var, "algorithm": a.algorithm, "evaluations": state.evaluations,
        "population": a.pop, "seed": a.seed, "hypervolume": hv, "hypervolume_reference": [1.1, 1.1], "igd": igd_v,
        "front_size": front.len(), "wall_time_s": wall,
    });
    run::write_atomic(
        &a.out.join("summary.json"),
        serde_json::to_string_pretty(&summary)?.as_bytes(),
    )
    .map_err(out_err)?;
    println!(
        "{} ({} vars), {}: hypervolume {hv:.6}, IGD {igd_v:.6}, {} points, {wall:.2} s",
        a.problem,
        n_var,
        a.algorithm,
        front.len()
    );
    Ok(())
}

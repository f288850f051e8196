//! `orca-opt sensitivity`: Morris elementary effects of every chosen criterion with respect
//! to the design variables, and the correlations between the criteria over the sample, so
//! that the paper's choice of two primary criteria can be reproduced and questioned.

use super::{check_scenario, default_threads, parse_seed};
use anyhow::Result;
use clap::Args;
use orca_optimiser::error::{out_err, usage};
use orca_optimiser::files::create_dir;
use orca_optimiser::orca::paper;
use orca_optimiser::plot::{self};
use orca_optimiser::problem::fmu_problem::FmuProblem;
use orca_optimiser::problem::spec::ProblemSpec;
use orca_optimiser::problem::spec::{Aggregate, ObjectiveSpec, Reduction};
use orca_optimiser::problem::Problem;
use orca_optimiser::report::{self, num};
use orca_optimiser::run::{Evaluate, Evaluator};
use orca_optimiser::sensitivity::{
    correlation, correlation_findings, effects, trajectories, Effect,
};
use orca_optimiser::source::{open_fmu, read_problem_file};
use rand::SeedableRng;
use std::path::PathBuf;
use std::time::Instant;

/// The paper's jump criteria as FMU outputs, with the wavy road's two criteria and the ISO
/// 2631-1 comfort measures (W_k-weighted r.m.s. seat acceleration, vibration dose value).
pub const PAPER_CRITERIA: [&str; 15] = [
    "objective.peak_pitch",
    "objective.peak_az",
    "objective.peak_ax",
    "objective.max_compression_front",
    "objective.max_compression_rear",
    "objective.max_coil_force_front",
    "objective.max_coil_force_rear",
    "objective.speed_loss",
    "objective.settling_time",
    "objective.jump_length",
    "objective.jump_height",
    "objective.std_az",
    "objective.max_std_Fz",
    "objective.az_wk_rms",
    "objective.vdv",
];

#[derive(Args)]
pub struct SensitivityArgs {
    /// Paper scenario: hopa | wavy (ignored with --problem).
    #[arg(long, default_value = "hopa")]
    scenario: String,
    /// Valve system of the design variables: 1, 2, 3 or 4-way (ignored with --problem).
    #[arg(long, default_value_t = 4)]
    valves: u8,
    /// TOML problem file: its design variables, and its objectives and constraints as the
    /// criteria (raw values, not normalised).
    #[arg(long)]
    problem: Option<PathBuf>,
    /// Number of Morris trajectories (each costs variables + 1 simulations).
    #[arg(long, default_value_t = 20, allow_negative_numbers = true)]
    samples: i64,
    /// Seed of the random numbers (a whole number >= 0).
    #[arg(long, default_value_t = 1, value_parser = parse_seed, allow_negative_numbers = true)]
    seed: u64,
    /// Worker threads (default: all cores).
    #[arg(long)]
    threads: Option<usize>,
    /// Output folder.
    #[arg(long, default_value = "out/sensitivity")]
    out: PathBuf,
}

/// The problem whose "objectives" are the criteria, raw.
fn criteria_problem(
    a: &SensitivityArgs,
    md: &orca_optimiser::fmu::ModelDescription,
) -> Result<ProblemSpec> {
    let raw = |name: String, output: String, reduce, aggregate, scenarios| ObjectiveSpec {
        name,
        output,
        reduce,
        aggregate,
        normalise: false,
        scenarios,
        over_samples: None,
        q: None,
        k: None,
    };
    match &a.problem {
        Some(path) => {
            let mut spec = read_problem_file(path, md)?;
            let mut criteria: Vec<ObjectiveSpec> = spec
                .objective
                .iter()
                .map(|o| {
                    raw(
                        o.name.clone(),
                        o.output.clone(),
                        o.reduce,
                        o.aggregate,
                        o.scenarios.clone(),
                    )
                })
                .collect();
            for c in &spec.constraint {
                criteria.push(raw(
                    format!("constraint {}", c.output),
                    c.output.clone(),
                    c.reduce,
                    c.aggregate,
                    c.scenarios.clone(),
                ));
            }
            spec.objective = criteria;
            spec.constraint.clear();
            Ok(spec)
        }
        None => {
            check_scenario(&a.scenario)?;
            let mut spec = paper::paper_problem(&a.scenario, a.valves)
                .ok_or_else(|| usage(format!("--valves must be 1, 2, 3 or 4, got {}", a.valves)))?;
            spec.objective = PAPER_CRITERIA
                .iter()
                .map(|o| {
                    raw(
                        o.to_string(),
                        o.to_string(),
                        Reduction::Final,
                        Aggregate::Worst,
                        None,
                    )
                })
                .collect();
            Ok(spec)
        }
    }
}

pub fn sensitivity(a: SensitivityArgs) -> Result<()> {
    if a.samples < 2 {
        return Err(usage(format!(
            "--samples must be at least 2, got {}",
            a.samples
        )));
    }
    if a.threads == Some(0) {
        return Err(usage("--threads must be at least 1"));
    }
    let src = open_fmu(None)?;
    let spec = criteria_problem(&a, &src.fmu.description)?;
    let problem =
        FmuProblem::new(src.fmu.clone(), spec.clone()).map_err(|e| usage(format!("{e:#}")))?;
    create_dir(&a.out)?;
    let names = problem.objective_names();
    let vars = problem.variable_names();
    let bounds = problem.bounds();
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(a.seed);
    let trajs = trajectories(&mut rng, vars.len(), a.samples as usize);
    let scale = |u: &[f64]| -> Vec<f64> {
        u.iter()
            .zip(&bounds)
            .map(|(v, (lo, hi))| lo + v * (hi - lo))
            .collect()
    };
    let designs: Vec<Vec<f64>> = trajs
        .iter()
        .flat_map(|t| t.points.iter().map(|p| scale(p)))
        .collect();
    let t0 = Instant::now();
    let mut evaluator = Evaluator::new(&problem, a.threads.unwrap_or_else(default_threads))?;
    let results = evaluator.evaluate(&designs);
    let wall = t0.elapsed().as_secs_f64();
    let per = vars.len() + 1;
    let values: Vec<Vec<Option<Vec<f64>>>> = results
        .chunks(per)
        .map(|c| {
            c.iter()
                .map(|e| e.failure.is_none().then(|| e.raw.clone()))
                .collect()
        })
        .collect();
    let failures = results.iter().filter(|e| e.failure.is_some()).count();
    let ok_rows: Vec<Vec<f64>> = results
        .iter()
        .filter(|e| e.failure.is_none())
        .map(|e| e.raw.clone())
        .collect();
    if ok_rows.len() < 3 {
        bail_failed(failures, designs.len())?;
    }
    let ee = effects(&trajs, &values, names.len());
    // mu* per unit of the criterion's spread over the sample, comparable across criteria.
    let spread: Vec<f64> = (0..names.len())
        .map(|c| {
            let n = ok_rows.len() as f64;
            let m = ok_rows.iter().map(|r| r[c]).sum::<f64>() / n;
            (ok_rows.iter().map(|r| (r[c] - m).powi(2)).sum::<f64>() / n).sqrt()
        })
        .collect();
    let normalised = |c: usize, e: &Effect| {
        if spread[c] > 0.0 {
            e.mu_star / spread[c]
        } else {
            f64::NAN
        }
    };
    let mut rows = Vec::new();
    for (c, name) in names.iter().enumerate() {
        for (i, var) in vars.iter().enumerate() {
            let e = &ee[c][i];
            rows.push(vec![
                name.clone(),
                var.clone(),
                num(e.mu),
                num(e.mu_star),
                num(e.sigma),
                e.n.to_string(),
                num(normalised(c, e)),
            ]);
        }
    }
    let header: Vec<String> =
        report::columns("criterion,variable,mu,mu_star,sigma,effects,mu_star_per_std");
    report::write_csv(&a.out.join("sensitivity.csv"), &header, &rows).map_err(out_err)?;
    let corr = correlation(&ok_rows);
    let mut corr_header = vec!["criterion".to_string()];
    corr_header.extend(names.iter().cloned());
    let corr_rows: Vec<Vec<String>> = names
        .iter()
        .zip(&corr)
        .map(|(n, r)| {
            std::iter::once(n.clone())
                .chain(r.iter().map(|v| num(*v)))
                .collect()
        })
        .collect();
    report::write_csv(&a.out.join("correlation.csv"), &corr_header, &corr_rows).map_err(out_err)?;
    let mut sample_header = vars.clone();
    sample_header.extend(names.iter().cloned());
    sample_header.push("failure".into());
    let sample_rows: Vec<Vec<String>> = designs
        .iter()
        .zip(&results)
        .map(|(x, e)| {
            x.iter()
                .chain(&e.raw)
                .map(|v| num(*v))
                .chain(std::iter::once(e.failure.clone().unwrap_or_default()))
                .collect()
        })
        .collect();
    report::write_csv(&a.out.join("samples.csv"), &sample_header, &sample_rows).map_err(out_err)?;
    // Report: the two matrices as heatmaps and tables.
    let short = |n: &String| n.strip_prefix("objective.").unwrap_or(n).to_string();
    let row_names: Vec<String> = names.iter().map(short).collect();
    let mu_matrix: Vec<Vec<f64>> = (0..names.len())
        .map(|c| (0..vars.len()).map(|i| normalised(c, &ee[c][i])).collect())
        .collect();
    let top = mu_matrix
        .iter()
        .flatten()
        .copied()
        .filter(|v| v.is_finite())
        .fold(0.0, f64::max);
    plot::heatmap(
        &a.out.join("effects"),
        "Morris mu* per criterion spread (which variable moves which criterion)",
        &row_names,
        &vars,
        &mu_matrix,
        (-top.max(1e-12), top.max(1e-12)),
    )
    .map_err(out_err)?;
    plot::heatmap(
        &a.out.join("correlation"),
        "Pearson correlation between the criteria over the sample",
        &row_names,
        &row_names,
        &corr,
        (-1.0, 1.0),
    )
    .map_err(out_err)?;
    let title = spec.title.clone().unwrap_or_else(|| "sensitivity".into());
    let mut html = orca_optimiser::web::Page::new(&format!("Sensitivity: {title}"));
    html.heading("Method");
    html.paragraph(&format!(
        "Morris elementary effects: {} trajectories of {} one-at-a-time steps on a {}-level grid (step {:.3} of each variable's range), {} simulations ({failures} failed) in {wall:.2} s. An effect is the change of a criterion when one variable moves across its whole range; mu* is the mean of their absolute values, sigma their spread (non-linearity or interaction). mu* divided by the criterion's standard deviation over the sample makes criteria of different units comparable.",
        trajs.len(),
        vars.len(),
        orca_optimiser::sensitivity::LEVELS,
        orca_optimiser::sensitivity::delta(),
        designs.len()
    ));
    // The page shows four significant digits, and zero for what is zero to rounding (the CSV
    // files keep every digit).
    let shown = |rows: &[Vec<String>], from: usize| -> Vec<Vec<String>> {
        rows.iter()
            .map(|r| {
                r.iter()
                    .enumerate()
                    .map(|(k, c)| match c.parse::<f64>() {
                        // A count (the effects column) stays the whole number it is.
                        Ok(_) if c.parse::<u64>().is_ok() => c.clone(),
                        Ok(v) if k >= from && v.abs() < 1e-9 * (1.0 + v.abs()) => "0".into(),
                        Ok(v) if k >= from => orca_optimiser::web::sig4(v),
                        _ => c.clone(),
                    })
                    .collect()
            })
            .collect()
    };
    html.heading("Which variable moves which criterion");
    html.svg(&a.out.join("effects.svg"));
    html.table(&header, &shown(&rows, 2));
    html.heading("Which criteria move together");
    html.paragraph("Criteria with r near +1 carry the same information: one of each such group is enough as an objective, the others can become constraints. Criteria with r near -1 trade off against each other: minimising one worsens the other, so both belong among the objectives.");
    html.svg(&a.out.join("correlation.svg"));
    html.table(&corr_header, &shown(&corr_rows, 1));
    html.write(&a.out, "report.html").map_err(out_err)?;
    // The findings in the terminal: what moves each criterion most, and criteria that move
    // together.
    for (c, name) in names.iter().enumerate() {
        if let Some((i, v)) = (0..vars.len())
            .map(|i| (i, normalised(c, &ee[c][i])))
            .filter(|(_, v)| v.is_finite())
            .max_by(|a, b| a.1.total_cmp(&b.1))
        {
            println!(
                "{name}: moved most by {} (mu* / std {})",
                vars[i],
                orca_optimiser::web::sig4(v)
            );
        }
    }
    for line in correlation_findings(&names, &corr, orca_optimiser::web::sig4) {
        println!("{line}");
    }
    println!(
        "{} simulations ({failures} failed) in {wall:.2} s; {} criteria, {} variables; results in {}",
        designs.len(),
        names.len(),
        vars.len(),
        a.out.display()
    );
    Ok(())
}

fn bail_failed(failures: usize, total: usize) -> Result<()> {
    Err(anyhow::anyhow!(
        "only {} of {total} simulations succeeded: too few for a sensitivity analysis",
        total - failures
    ))
}

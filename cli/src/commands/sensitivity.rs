//! `orca-opt sensitivity`: Morris elementary effects of every chosen criterion with respect
//! to the design variables, and the correlations between the criteria over the sample, so
//! that the paper's choice of two primary criteria can be reproduced and questioned.

use super::{check_scenario, default_threads, parse_seed};
use anyhow::Result;
use clap::Args;
use orca_optimiser::error::usage;
use orca_optimiser::files::create_dir;
use orca_optimiser::orca::paper;
use orca_optimiser::problem::fmu_problem::FmuProblem;
use orca_optimiser::problem::spec::ProblemSpec;
use orca_optimiser::problem::spec::{Aggregate, ObjectiveSpec, Reduction};
use orca_optimiser::sensitivity::analysis;
use orca_optimiser::source::{open_fmu, read_problem_file};
use std::path::PathBuf;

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
    let threads = a.threads.unwrap_or_else(default_threads);
    let analysis = analysis::evaluate(&problem, a.samples as usize, a.seed, threads)?;
    let title = spec.title.clone().unwrap_or_else(|| "sensitivity".into());
    for line in analysis.write(&a.out, &title)? {
        println!("{line}");
    }
    println!(
        "{} simulations ({} failed) in {:.2} s; {} criteria, {} variables; results in {}",
        analysis.designs.len(),
        analysis.failures,
        analysis.wall,
        analysis.names.len(),
        analysis.vars.len(),
        a.out.display()
    );
    Ok(())
}

//! `orca-opt fit`: make the model match the car from logged runs (the engine's
//! [`orca_optimiser::fitting`]); prints each estimate with its interval.

use super::{default_threads, free_folder, open_fmu, parse_seed, stop_on_ctrl_c};
use anyhow::Result;
use clap::Args;
use orca_optimiser::fitting::{self, FitSettings};
use orca_optimiser::web::sig4;
use std::path::PathBuf;

#[derive(Args, Clone, Debug)]
pub struct FitArgs {
    /// The fit file: [[parameter]] entries to estimate and [[log]] entries with their
    /// [[log.channel]] comparisons (docs/fit.md).
    #[arg(long)]
    problem: PathBuf,
    /// Output folder: fit.json, parameters.csv, fitted.toml, jacobian.csv, report.html.
    #[arg(long, default_value = "out/fit")]
    out: PathBuf,
    /// The FMU (default: the bundled car).
    #[arg(long)]
    fmu: Option<PathBuf>,
    /// Space-filling (Latin hypercube) starts besides the start values, so that a local
    /// minimum is not reported as the answer.
    #[arg(long, default_value_t = 4)]
    starts: usize,
    /// Seed of the space-filling starts.
    #[arg(long, default_value_t = 1, value_parser = parse_seed)]
    seed: u64,
    /// Iterations (Jacobians) at most per start.
    #[arg(long, default_value_t = 40)]
    max_iterations: usize,
    /// Worker threads for the simulations of a Jacobian (default: the cores).
    #[arg(long)]
    threads: Option<usize>,
    /// Continue an interrupted fit from the checkpoint in --out.
    #[arg(long)]
    resume: bool,
    /// Overwrite an earlier fit in --out.
    #[arg(long)]
    force: bool,
}

pub fn fit(a: &FitArgs) -> Result<()> {
    let src = open_fmu(a.fmu.as_deref())?;
    let settings = FitSettings {
        starts: a.starts,
        seed: a.seed,
        max_iterations: a.max_iterations,
        threads: a.threads.unwrap_or_else(default_threads).max(1),
    };
    let job = fitting::read(&a.problem, &src, &settings)?;
    let out = if a.resume {
        a.out.clone()
    } else {
        free_folder(
            &a.out,
            a.force,
            |d| d.join("fit.json").exists() || d.join("checkpoint.json").exists(),
            false,
            "--resume continues an interrupted fit; ",
        )
    };
    stop_on_ctrl_c();
    let found = fitting::run(&job, &out, a.resume, &mut |line| eprintln!("{line}"))?;
    // Each estimate in its variable's unit (as the model description gives it), then each
    // log's estimated time shift.
    for e in &found.estimates {
        let (lo, hi) = e.ci95;
        match e.start {
            Some(start) => {
                let unit = if e.unit.is_empty() {
                    String::new()
                } else {
                    format!(" {}", e.unit)
                };
                println!(
                    "{} = {}{unit} (95 % {} .. {}{unit}; start {}){}",
                    e.name,
                    sig4(e.value),
                    sig4(lo),
                    sig4(hi),
                    sig4(start),
                    e.not_determined
                        .as_ref()
                        .map(|w| format!(": NOT DETERMINED, {w}"))
                        .unwrap_or_default()
                );
            }
            None => println!(
                "time shift of log {} = {} s (95 % {} .. {} s)",
                e.name.trim_start_matches("shift "),
                sig4(e.value),
                sig4(lo),
                sig4(hi)
            ),
        }
    }
    println!(
        "{} simulations; results in {}",
        found.simulations,
        out.display()
    );
    Ok(())
}

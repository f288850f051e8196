//! `orca-opt robustness`: designs off their design point (the engine's
//! [`orca_optimiser::robustness`]): parses the sweeps and tolerances, prints the summary.

use super::{default_threads, designs_runs, free_folder, open_fmu, read_problem_file, usage};
use anyhow::Result;
use clap::Args;
use orca_optimiser::files::create_dir;
use orca_optimiser::problem::spec::{self, DistKind, UncertainSpec};
use orca_optimiser::robustness::{self, Sampling};
use orca_optimiser::web::sig4;
use std::path::PathBuf;

#[derive(Args, Clone, Debug)]
pub struct RobustnessArgs {
    /// A design to evaluate, FILE:SET (summary.json) or FILE:ROW (pareto.csv, archive.csv);
    /// repeatable. Without --problem, the designs' run record gives the problem and the car.
    #[arg(long, required = true)]
    design: Vec<String>,
    /// A problem file to evaluate the designs in, instead of their run's problem.
    #[arg(long)]
    problem: Option<PathBuf>,
    /// Only this scenario of the problem.
    #[arg(long)]
    scenario: Option<String>,
    /// A swept setting, NAME=LO..HI:POINTS (repeatable; every combination is simulated).
    #[arg(long, value_name = "NAME=LO..HI:POINTS")]
    vary: Vec<String>,
    /// Monte Carlo samples (Latin hypercube) of the tolerances and of the run's own
    /// uncertain settings (those no --vary names).
    #[arg(long)]
    samples: Option<usize>,
    /// A tolerance on design variables, PATTERN=PCT: each matching variable (`*` stands for
    /// any text, e.g. damper.*) varies uniformly within +-PCT % of the design's value, on its
    /// own (repeatable; needs --samples).
    #[arg(long, value_name = "PATTERN=PCT")]
    tolerance: Vec<String>,
    /// Seed of the Monte Carlo samples.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// The FMU (default: the one the designs' run simulated, or the bundled one).
    #[arg(long)]
    fmu: Option<PathBuf>,
    #[arg(long)]
    threads: Option<usize>,
    /// Output folder.
    #[arg(long, default_value = "out/robustness")]
    out: PathBuf,
    /// Overwrite an earlier result in --out.
    #[arg(long)]
    force: bool,
}

/// `--vary NAME=LO..HI:POINTS` as an uncertain grid entry.
fn parse_vary(item: &str) -> Result<UncertainSpec> {
    let bad = |why: &str| {
        usage(format!(
            "--vary {item}: {why} (expected NAME=LO..HI:POINTS, e.g. vehicle.v0=20..30:21)"
        ))
    };
    let (name, range) = item.split_once('=').ok_or_else(|| bad("no ="))?;
    let (range, points) = range
        .rsplit_once(':')
        .ok_or_else(|| bad("no :POINTS, the number of values"))?;
    let (lo, hi) = range.split_once("..").ok_or_else(|| bad("no LO..HI"))?;
    let num = |s: &str, what: &str| {
        s.trim()
            .parse::<f64>()
            .ok()
            .filter(|v| v.is_finite())
            .ok_or_else(|| bad(&format!("{what} \"{s}\" is not a number")))
    };
    let points: usize = points
        .trim()
        .parse()
        .ok()
        .filter(|&p| p >= 1)
        .ok_or_else(|| bad(&format!("POINTS \"{points}\" is not a whole number >= 1")))?;
    let u = UncertainSpec {
        name: name.trim().to_string(),
        distribution: DistKind::Grid,
        lower: Some(num(lo, "LO")?),
        upper: Some(num(hi, "HI")?),
        mean: None,
        sd: None,
        points: Some(points),
        values: None,
        relative: false,
        scenarios: None,
    };
    u.distribution().map_err(|e| bad(&e))?;
    Ok(u)
}

/// `--tolerance PATTERN=PCT` as a relative uniform entry.
fn parse_tolerance(item: &str) -> Result<UncertainSpec> {
    let (pattern, pct) = item.split_once('=').ok_or_else(|| {
        usage(format!(
            "--tolerance {item}: expected PATTERN=PCT, e.g. damper.*=5"
        ))
    })?;
    let pct: f64 = pct
        .trim()
        .trim_end_matches('%')
        .parse()
        .ok()
        .filter(|p: &f64| *p > 0.0 && *p < 100.0)
        .ok_or_else(|| {
            usage(format!(
                "--tolerance {item}: PCT must be a number between 0 and 100"
            ))
        })?;
    Ok(UncertainSpec {
        name: pattern.trim().to_string(),
        distribution: DistKind::Uniform,
        lower: Some(-pct / 100.0),
        upper: Some(pct / 100.0),
        mean: None,
        sd: None,
        points: None,
        values: None,
        relative: true,
        scenarios: None,
    })
}

pub fn robustness(a: &RobustnessArgs) -> Result<()> {
    if !a.tolerance.is_empty() && a.samples.is_none() {
        return Err(usage(
            "--tolerance needs --samples N: tolerances are sampled",
        ));
    }
    if a.vary.is_empty() && a.samples.is_none() {
        return Err(usage(
            "give --vary NAME=LO..HI:POINTS (a sweep) and/or --samples N (Monte Carlo)",
        ));
    }
    if a.samples == Some(0) {
        return Err(usage("--samples must be at least 1"));
    }
    if a.threads == Some(0) {
        return Err(usage("--threads must be at least 1"));
    }
    let vary: Vec<UncertainSpec> = a
        .vary
        .iter()
        .map(|v| parse_vary(v))
        .collect::<Result<_>>()?;
    let tolerances: Vec<UncertainSpec> = a
        .tolerance
        .iter()
        .map(|t| parse_tolerance(t))
        .collect::<Result<_>>()?;
    // The problem: the designs' run's, or a given file's.
    let (src, base) = match &a.problem {
        None => {
            // Designs of several runs are compared on one car and one nominal problem (a
            // robust run's samples are not part of it).
            let (src, rec) = designs_runs(&a.design, a.fmu.as_deref(), |a, b| {
                a.fmu == b.fmu && spec::without_samples(&a.problem) == spec::without_samples(&b.problem)
            })
            .map_err(|e| {
                let msg = format!("{e:#}");
                if msg.contains("comes from another run") {
                    usage(format!("{msg}; robustness compares designs of runs on the same FMU with the same scenarios, fixed values, objectives and constraints (or give --problem)"))
                } else {
                    e
                }
            })?;
            (src, rec.problem)
        }
        Some(path) => {
            let src = open_fmu(a.fmu.as_deref())?;
            let spec = read_problem_file(path, &src.fmu.description)?;
            (src, spec)
        }
    };
    let sampling = Sampling {
        vary,
        tolerances,
        samples: a.samples,
        seed: a.seed,
        scenario: a.scenario.clone(),
    };
    let mut study = robustness::prepare(src.fmu.clone(), base, &a.design, &sampling)?;
    let out = free_folder(
        &a.out,
        a.force,
        |d| d.join("robustness.csv").exists(),
        false,
        "",
    );
    create_dir(&out)?;
    let threads = a.threads.unwrap_or_else(default_threads);
    eprintln!(
        "robustness: {} design(s) and set0 at {} sample(s): {} simulations on {threads} thread(s)",
        study.designs.len() - 1,
        study.set.len(),
        study.simulations()
    );
    let evaluated = study.evaluate(threads)?;
    let summary = study.write(&evaluated, &out, &mut |w| eprintln!("{w}"))?;
    println!(
        "relative to set0 at the same sample, over {} sample(s):",
        study.set.len()
    );
    for r in &summary {
        println!(
            "  {} {}: mean {}, worst {} (at {}), <= 1 at {} of {}",
            r.design,
            r.objective,
            sig4(r.mean),
            sig4(r.worst),
            r.worst_at,
            r.within,
            r.samples
        );
    }
    println!("results in {}", out.display());
    Ok(())
}

//! `orca-opt study calibrate`: the nested calibration of the car's uncertain parameters
//! against the paper's figures, its verification with the paper's own study
//! settings, and its report.

use super::{algorithm_help, algorithm_parser, default_threads, parse_seed, stop_on_ctrl_c};
use anyhow::Result;
use clap::Args;
use orca_optimiser::error::{out_err, usage};
use orca_optimiser::files::create_dir;
use orca_optimiser::orca::calibrate::{
    self, figures, first_calibration, CalibrationProblem, Figures, Goal, Inner, Part, FIGURES,
    KNOBS, TARGETS,
};
use orca_optimiser::pareto::Individual;
use orca_optimiser::report::{self, num};
use orca_optimiser::run::{self, Driver, RunSettings, RunState};
use orca_optimiser::source::open_fmu;
use serde_json::json;
use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::Instant;

#[derive(Args)]
pub struct CalibrateArgs {
    /// Candidates the outer search evaluates (each runs four inner optimisations).
    #[arg(long, default_value_t = 240, allow_negative_numbers = true)]
    evals: i64,
    /// Outer population (EGO: the initial Latin hypercube).
    #[arg(long, default_value_t = 40, allow_negative_numbers = true)]
    pop: i64,
    #[arg(long, default_value = "ego", value_parser = algorithm_parser(), help = algorithm_help())]
    algorithm: String,
    /// Candidates per outer iteration of EGO (default: 2 × threads).
    #[arg(long)]
    batch: Option<usize>,
    /// Evaluations of each inner 4-way optimisation during the search (1-way: a quarter).
    #[arg(long, default_value_t = 2400)]
    inner_evals: u64,
    /// Population of the inner 4-way optimisations during the search (1-way: half).
    #[arg(long, default_value_t = 60)]
    inner_pop: usize,
    /// Seed of the outer search and of the inner optimisations during the search.
    #[arg(long, default_value_t = 1, value_parser = parse_seed)]
    seed: u64,
    /// The verification's inner seeds: the chosen candidate is rerun with the paper's
    /// settings for each, and the median is reported (comma-separated; empty: none).
    #[arg(long, default_value = "1,2,3")]
    verify_seeds: String,
    /// Evaluations of each verification optimisation (the paper's 6,000).
    #[arg(long, default_value_t = 6000)]
    verify_evals: u64,
    /// Population of each verification optimisation (the paper's 100).
    #[arg(long, default_value_t = 100)]
    verify_pop: usize,
    #[arg(long, help = candidate_help())]
    candidate: Option<String>,
    /// How many of the search's best candidates (lowest total miss on its front) are
    /// rerun with the verification's settings and first seed to choose the compromise
    /// (1: take the search's best as it is).
    #[arg(long, default_value_t = 6)]
    rerank: usize,
    /// Start the search from the feasible front of an earlier calibration's
    /// candidates.csv in this folder (knobs it lacks start at 1).
    #[arg(long, value_name = "FOLDER")]
    from: Option<PathBuf>,
    /// Worker threads (default: all cores).
    #[arg(long)]
    threads: Option<usize>,
    /// Output folder.
    #[arg(long, default_value = "out/calibration")]
    out: PathBuf,
    /// Continue an interrupted search from its checkpoint.
    #[arg(long)]
    resume: bool,
}

/// `--candidate`'s help, naming the knobs in their order with their ranges.
fn candidate_help() -> String {
    format!(
        "Skip the search: verify these multipliers, comma-separated, one per knob in this order: {}; or `first` for the first calibration",
        KNOBS
            .iter()
            .map(|k| format!("{} [{}, {}]", k.name, k.lower, k.upper))
            .collect::<Vec<_>>()
            .join(", ")
    )
}

fn parse_list(s: &str, what: &str) -> Result<Vec<f64>> {
    s.split(',')
        .filter(|t| !t.trim().is_empty())
        .map(|t| {
            t.trim()
                .parse::<f64>()
                .map_err(|_| usage(format!("{what}: \"{t}\" is not a number")))
        })
        .collect()
}

pub fn study_calibrate(a: CalibrateArgs) -> Result<()> {
    stop_on_ctrl_c();
    if a.evals <= 0 || a.pop < 4 {
        return Err(usage(format!(
            "--evals must be positive and --pop at least 4, got {} and {}",
            a.evals, a.pop
        )));
    }
    if a.inner_evals < 100 || a.inner_pop < 8 || a.verify_evals < 100 || a.verify_pop < 8 {
        return Err(usage(
            "--inner-evals and --verify-evals must be at least 100, --inner-pop and --verify-pop at least 8",
        ));
    }
    if a.threads == Some(0) {
        return Err(usage("--threads must be at least 1"));
    }
    let seeds: Vec<u64> = parse_list(&a.verify_seeds, "--verify-seeds")?
        .into_iter()
        .map(|v| {
            if v >= 0.0 && v.fract() == 0.0 {
                Ok(v as u64)
            } else {
                Err(usage(format!(
                    "--verify-seeds: {v} is not a whole number >= 0"
                )))
            }
        })
        .collect::<Result<_>>()?;
    create_dir(&a.out)?;
    let src = open_fmu(None)?;
    let threads = a.threads.unwrap_or_else(default_threads);
    let starts = match &a.from {
        Some(dir) => earlier_front(&dir.join("candidates.csv"))?,
        None => Vec::new(),
    };
    let problem = CalibrationProblem {
        starts,
        fmu: src.fmu.clone(),
        inner: Inner {
            evaluations: a.inner_evals,
            population: a.inner_pop,
            seed: a.seed,
        },
    };
    let started = Instant::now();
    let (chosen, front, searched) = match &a.candidate {
        Some(c) => {
            let x = if c.trim() == "first" {
                vec![1.0; KNOBS.len()]
            } else {
                parse_list(c, "--candidate")?
            };
            if x.len() != KNOBS.len() {
                return Err(usage(format!(
                    "--candidate needs {} multipliers ({}), got {}",
                    KNOBS.len(),
                    KNOBS.iter().map(|k| k.name).collect::<Vec<_>>().join(", "),
                    x.len()
                )));
            }
            for (k, v) in KNOBS.iter().zip(&x) {
                if !(k.lower..=k.upper).contains(v) {
                    return Err(usage(format!(
                        "--candidate: {} = {v} is outside its range [{}, {}] ({})",
                        k.name, k.lower, k.upper, k.reason
                    )));
                }
            }
            (x, Vec::new(), 0)
        }
        None => {
            let (front, n) = search(&a, &problem, threads)?;
            let best = rerank(&a, &problem, &front, seeds.first().copied(), threads)?;
            (best, front, n)
        }
    };
    let search_time = started.elapsed().as_secs_f64();
    let values = problem.values(&chosen)?;
    eprintln!(
        "calibrate: verifying the chosen candidate with {} evaluations, population {}, seeds {:?}",
        a.verify_evals, a.verify_pop, seeds
    );
    let verified = verify(&src.fmu, &values, &a, &seeds, threads)?;
    let verify_time = started.elapsed().as_secs_f64() - search_time;
    write_report(
        &a,
        &problem,
        &chosen,
        &values,
        &front,
        searched,
        &verified,
        &seeds,
        search_time,
        verify_time,
    )
    .map_err(out_err)?;
    println!("calibration written to {}", a.out.display());
    Ok(())
}

/// The non-dominated feasible candidates of an earlier search (its candidates.csv), each
/// knob read by name and clamped into today's range (1 where the file lacks it).
fn earlier_front(path: &Path) -> Result<Vec<Vec<f64>>> {
    let text = orca_optimiser::input::read_text(
        path,
        &format!("--from {}", path.display()),
        orca_optimiser::input::max_input(),
    )
    .map_err(usage)?;
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap_or("").split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name);
    let (Some(j), Some(w)) = (col("jump_miss"), col("wave_miss")) else {
        return Err(usage(format!(
            "--from: {} has no jump_miss and wave_miss columns",
            path.display()
        )));
    };
    let mut rows: Vec<(Vec<f64>, [f64; 2])> = Vec::new();
    for (n, line) in lines.enumerate() {
        let cells: Vec<&str> = line.split(',').collect();
        let num = |k: usize| -> Result<f64> {
            cells.get(k).and_then(|c| c.parse().ok()).ok_or_else(|| {
                usage(format!(
                    "--from: {} row {}: bad number in column {}",
                    path.display(),
                    n + 2,
                    k + 1
                ))
            })
        };
        if cells.last().is_some_and(|c| !c.is_empty()) {
            continue; // a failed candidate
        }
        let x = KNOBS
            .iter()
            .map(|k| match col(k.name) {
                Some(c) => num(c).map(|v| v.clamp(k.lower, k.upper)),
                None => Ok(1.0),
            })
            .collect::<Result<Vec<f64>>>()?;
        rows.push((x, [num(j)?, num(w)?]));
    }
    let front = rows
        .iter()
        .filter(|(_, f)| {
            !rows
                .iter()
                .any(|(_, g)| orca_optimiser::pareto::dominates(g, f))
        })
        .map(|(x, _)| x.clone())
        .collect();
    Ok(front)
}

/// The outer search, with a checkpoint each iteration: its front (jump miss, wave miss).
fn search(
    a: &CalibrateArgs,
    problem: &CalibrationProblem,
    threads: usize,
) -> Result<(Vec<Individual>, u64)> {
    let settings = RunSettings {
        algorithm: a.algorithm.clone(),
        evaluations: a.evals as u64,
        population: a.pop as usize,
        seed: a.seed,
        reference: vec![100.0, 100.0],
        operators: orca_optimiser::algorithm::default_operators(&a.algorithm),
        partitions: None,
    };
    let checkpoint = a.out.join("checkpoint.bin");
    let driver = if a.resume && checkpoint.exists() {
        Driver::resume(problem, settings, &checkpoint, threads)
    } else {
        Driver::new(
            problem,
            settings,
            Some(a.batch.unwrap_or(2 * threads)),
            threads,
        )
        .map(|d| d.checkpointed(&checkpoint))
    }
    .map_err(|e| usage(format!("{e:#}")))?;
    let t0 = Instant::now();
    let mut progress = |s: &RunState| {
        let best = s
            .history
            .iter()
            .filter(|d| d.feasible())
            .map(|d| (d.f[0] + d.f[1], d.f[0], d.f[1]))
            .fold(
                (f64::INFINITY, 0.0, 0.0),
                |a, b| if b.0 < a.0 { b } else { a },
            );
        eprintln!(
            "calibrate: {}/{} candidates, {:.0} s; best total miss {:.2} (jump {:.2}, waves {:.2})",
            s.evaluations,
            s.settings.evaluations,
            t0.elapsed().as_secs_f64(),
            best.0,
            best.1,
            best.2
        );
    };
    let state = driver.run(&mut progress)?.state;
    if !state.done() && run::stop_requested() {
        return Err(crate::InterruptedError(format!(
            "interrupted after {} candidates; continue with --resume",
            state.evaluations
        ))
        .into());
    }
    let rows: Vec<Vec<String>> = report::design_rows(&state.history)
        .into_iter()
        .zip(&state.history)
        .map(|(mut r, d)| {
            r.push(d.failure.clone().unwrap_or_default());
            r
        })
        .collect();
    let header: Vec<String> = KNOBS
        .iter()
        .map(|k| k.name.to_string())
        .chain(["jump_miss".into(), "wave_miss".into()])
        .chain(FIGURES.iter().map(|f| f.to_string()))
        .chain(["failure".into()])
        .collect();
    report::write_csv(&a.out.join("candidates.csv"), &header, &rows).map_err(out_err)?;
    Ok((state.archive.sorted(), state.evaluations))
}

/// The compromise: the front's `--rerank` candidates of the lowest total miss, rerun with
/// the verification's settings and its first seed (the search's shorter inner runs find
/// less of each front than the paper's 6,000 evaluations), and the lowest total miss of
/// those reruns; without verification seeds, the search's own lowest total.
fn rerank(
    a: &CalibrateArgs,
    problem: &CalibrationProblem,
    front: &[Individual],
    seed: Option<u64>,
    threads: usize,
) -> Result<Vec<f64>> {
    let mut feasible: Vec<&Individual> = front.iter().filter(|d| d.feasible()).collect();
    feasible.sort_by(|p, q| (p.f[0] + p.f[1]).total_cmp(&(q.f[0] + q.f[1])));
    let Some(first) = feasible.first() else {
        return Err(anyhow::anyhow!("the search found no feasible candidate"));
    };
    let Some(seed) = seed.filter(|_| a.rerank > 1) else {
        return Ok(first.x.clone());
    };
    let shortlist: Vec<&Individual> = feasible.into_iter().take(a.rerank).collect();
    eprintln!(
        "calibrate: reranking the {} front candidates of the lowest total miss with {} evaluations, population {}, seed {seed}",
        shortlist.len(),
        a.verify_evals,
        a.verify_pop
    );
    let mut rows = Vec::new();
    let mut best: Option<(f64, Vec<f64>)> = None;
    let values: Vec<BTreeMap<String, f64>> = shortlist
        .iter()
        .map(|d| problem.values(&d.x))
        .collect::<Result<_>>()?;
    let figs = in_parallel(threads, values.len(), |k| {
        figures(
            &problem.fmu,
            &values[k],
            &Inner {
                evaluations: a.verify_evals,
                population: a.verify_pop,
                seed,
            },
        )
        .map_err(|e| format!("{e:#}"))
    });
    for (d, f) in shortlist.iter().zip(figs) {
        let m = match &f {
            Ok(f) => f.misses(),
            Err(_) => [f64::INFINITY; 2],
        };
        rows.push(
            d.x.iter()
                .chain(&d.f)
                .chain(&m)
                .map(|v| num(*v))
                .collect::<Vec<_>>(),
        );
        if best.as_ref().is_none_or(|b| m[0] + m[1] < b.0) {
            best = Some((m[0] + m[1], d.x.clone()));
        }
    }
    let header: Vec<String> = KNOBS
        .iter()
        .map(|k| k.name.to_string())
        .chain(
            [
                "search jump_miss",
                "search wave_miss",
                "rerun jump_miss",
                "rerun wave_miss",
            ]
            .map(String::from),
        )
        .collect();
    report::write_csv(&a.out.join("rerank.csv"), &header, &rows).map_err(out_err)?;
    best.map(|b| b.1)
        .ok_or_else(|| anyhow::anyhow!("no shortlisted candidate could be rerun"))
}

/// `f(0..n)` on `threads` threads, results in order.
fn in_parallel<T: Send>(threads: usize, n: usize, f: impl Fn(usize) -> T + Sync) -> Vec<T> {
    let mut workers = vec![(); threads.max(1).min(n.max(1))];
    run::share_out(&mut workers, n, |_, k| f(k))
}

/// The chosen candidate rerun with the paper's study settings, one inner seed per thread:
/// the figures of every seed.
fn verify(
    fmu: &Arc<orca_optimiser::fmu::Fmu>,
    values: &BTreeMap<String, f64>,
    a: &CalibrateArgs,
    seeds: &[u64],
    threads: usize,
) -> Result<Vec<Figures>> {
    in_parallel(threads, seeds.len(), |k| {
        let inner = Inner {
            evaluations: a.verify_evals,
            population: a.verify_pop,
            seed: seeds[k],
        };
        figures(fmu, values, &inner)
            .map_err(|e| anyhow::anyhow!("verification with seed {}: {e:#}", seeds[k]))
    })
    .into_iter()
    .collect()
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    match v.len() {
        0 => f64::NAN,
        n if n % 2 == 1 => v[n / 2],
        n => 0.5 * (v[n / 2 - 1] + v[n / 2]),
    }
}

fn goal_text(g: Goal) -> String {
    match g {
        Goal::Near(v) => format!("{v}"),
        Goal::AtMost(v) => format!("<= {v}"),
        Goal::AtLeast(v) => format!(">= {v}"),
    }
}

#[allow(clippy::too_many_arguments)]
fn write_report(
    a: &CalibrateArgs,
    problem: &CalibrationProblem,
    chosen: &[f64],
    values: &BTreeMap<String, f64>,
    front: &[Individual],
    searched: u64,
    verified: &[Figures],
    seeds: &[u64],
    search_time: f64,
    verify_time: f64,
) -> Result<()> {
    let med: Vec<f64> = (0..FIGURES.len())
        .map(|k| median(verified.iter().map(|f| f.values[k]).collect()))
        .collect();
    let med_fig = Figures {
        values: med.clone(),
    };
    let mut md = String::new();
    let _ = writeln!(
        md,
        "# Calibration against the paper (`orca-opt study calibrate`)\n"
    );
    let _ = writeln!(
        md,
        "Search: {searched} candidates ({} outer, inner nsga2 {} evaluations, population {}, seed {}), {search_time:.0} s. Verification: the chosen candidate with nsga2 {} evaluations, population {}, seeds {:?}, median; {verify_time:.0} s.\n",
        a.algorithm, a.inner_evals, a.inner_pop, a.seed, a.verify_evals, a.verify_pop, seeds
    );
    let _ = writeln!(md, "## Knobs\n");
    let _ = writeln!(
        md,
        "| knob | range | chosen multiplier | reason |\n|---|---|---|---|"
    );
    for (k, m) in KNOBS.iter().zip(chosen) {
        let _ = writeln!(
            md,
            "| {} | {} .. {} | {:.4} | {} |",
            k.name, k.lower, k.upper, m, k.reason
        );
    }
    let _ = writeln!(md, "\n## Parameters before and after\n");
    let _ = writeln!(
        md,
        "| parameter | first calibration (§14) | calibrated |\n|---|---|---|"
    );
    let mut rows = Vec::new();
    for (name, v) in values {
        let before = first_calibration(name).unwrap_or(f64::NAN);
        let _ = writeln!(md, "| {name} | {} | {} |", num(before), num(sig(*v)));
        rows.push(vec![name.clone(), num(before), num(sig(*v))]);
    }
    report::write_csv(
        &a.out.join("parameters.csv"),
        &[
            "parameter".into(),
            "first_calibration".into(),
            "calibrated".into(),
        ],
        &rows,
    )?;
    let forces = calibrate::forces_at_1ms(values, first_calibration);
    let _ = writeln!(
        md,
        "\nPer-damper backbone force at 1 m/s: compression {:.0} N front, {:.0} N rear (range 600 to 2000); rebound {:.0} N front, {:.0} N rear (range 1500 to 4000).\n",
        forces[0], forces[1], forces[2], forces[3]
    );
    let _ = writeln!(md, "## Targets\n");
    let _ = writeln!(
        md,
        "| figure | paper | tolerance | ours (median of seeds) | seeds | verdict | source |\n|---|---|---|---|---|---|---|"
    );
    let mut trows = Vec::new();
    for t in TARGETS {
        let k = FIGURES.iter().position(|f| *f == t.figure).unwrap_or(0);
        let per: Vec<String> = verified
            .iter()
            .map(|f| format!("{:.4}", f.values[k]))
            .collect();
        let v = med[k];
        let verdict = if t.met(v) {
            "met".to_string()
        } else {
            format!(
                "missed by {:+.3} ({:.1} tolerances)",
                t.miss(v) * t.tolerance,
                t.miss(v)
            )
        };
        let _ = writeln!(
            md,
            "| {} | {} | ±{} | {:.4} | {} | {} | {} |",
            t.figure,
            goal_text(t.goal),
            t.tolerance,
            v,
            per.join(", "),
            verdict,
            t.source
        );
        trows.push(vec![
            t.figure.to_string(),
            goal_text(t.goal),
            num(t.tolerance),
            num(v),
            per.join(" "),
            verdict,
            if t.part == Part::Jump {
                "jump"
            } else {
                "waves"
            }
            .into(),
        ]);
    }
    report::write_csv(
        &a.out.join("targets.csv"),
        &[
            "figure".into(),
            "paper".into(),
            "tolerance".into(),
            "ours".into(),
            "per_seed".into(),
            "verdict".into(),
            "part".into(),
        ],
        &trows,
    )?;
    let _ = writeln!(md, "\nOther figures (median):\n");
    for (k, f) in FIGURES.iter().enumerate() {
        if !TARGETS.iter().any(|t| t.figure == *f) {
            let _ = writeln!(md, "- {f}: {:.4}", med[k]);
        }
    }
    let m = med_fig.misses();
    let _ = writeln!(
        md,
        "\nMisses of the verified candidate: jump {:.2}, waves {:.2} (Σ (deviation/tolerance)²).\n",
        m[0], m[1]
    );
    if !front.is_empty() {
        let _ = writeln!(
            md,
            "## The trade-off the search found (jump miss against wave miss)\n"
        );
        let _ = writeln!(
            md,
            "| jump miss | wave miss | {} |\n|---|---|{}",
            KNOBS.iter().map(|k| k.name).collect::<Vec<_>>().join(" | "),
            "---|".repeat(KNOBS.len())
        );
        for d in front.iter().filter(|d| d.feasible()) {
            let _ = writeln!(
                md,
                "| {:.2} | {:.2} | {} |",
                d.f[0],
                d.f[1],
                d.x.iter()
                    .map(|v| format!("{v:.3}"))
                    .collect::<Vec<_>>()
                    .join(" | ")
            );
        }
    }
    std::fs::write(a.out.join("report.md"), &md)?;
    let summary = json!({
        "knobs": KNOBS.iter().zip(chosen).map(|(k, m)| (k.name.to_string(), json!(m))).collect::<serde_json::Map<_, _>>(),
        "parameters": values,
        "figures": FIGURES.iter().zip(&med).map(|(f, v)| (f.to_string(), json!(v))).collect::<serde_json::Map<_, _>>(),
        "per_seed": verified.iter().map(|f| f.values.clone()).collect::<Vec<_>>(),
        "seeds": seeds,
        "misses": m,
        "inner": { "evaluations": problem.inner.evaluations, "population": problem.inner.population, "seed": problem.inner.seed },
        "searched": searched,
        "search_seconds": search_time,
        "verify_seconds": verify_time,
    });
    orca_optimiser::files::write_atomic(
        &a.out.join("summary.json"),
        serde_json::to_string_pretty(&summary)?.as_bytes(),
    )?;
    print!("{md}");
    Ok(())
}

/// Six significant digits: the calibrated values as the variable table takes them.
fn sig(v: f64) -> f64 {
    if v == 0.0 || !v.is_finite() {
        return v;
    }
    let p = 10f64.powi(5 - v.abs().log10().floor() as i32);
    (v * p).round() / p
}

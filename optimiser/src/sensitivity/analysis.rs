//! A sensitivity study of a problem's criteria (`orca-opt sensitivity`): the designs of
//! Morris trajectories simulated ([`evaluate`]), then the effects, correlations, samples and
//! report written with the findings ([`Analysis::write`]).

use super::{correlation, correlation_findings, effects, trajectories, Effect, Trajectory};
use crate::error::out_err;
use crate::plot;
use crate::problem::fmu_problem::FmuProblem;
use crate::problem::Evaluation;
use crate::problem::Problem;
use crate::report::{self, num};
use crate::run::{Evaluate, Evaluator};
use anyhow::Result;
use rand::SeedableRng;
use std::path::Path;
use std::time::Instant;

/// The simulated trajectories of a sensitivity study.
pub struct Analysis {
    /// The criteria (the problem's objectives) and the design variables.
    pub names: Vec<String>,
    pub vars: Vec<String>,
    /// Every simulated design, in trajectory order, and its evaluation.
    pub designs: Vec<Vec<f64>>,
    results: Vec<Evaluation>,
    trajs: Vec<Trajectory>,
    ee: Vec<Vec<Effect>>,
    /// Each criterion's standard deviation over the designs that simulated.
    spread: Vec<f64>,
    ok_rows: Vec<Vec<f64>>,
    pub failures: usize,
    /// Wall time of the simulations [s].
    pub wall: f64,
}

/// The most trajectories [`evaluate`] takes (sized before anything is allocated).
pub const MAX_TRAJECTORIES: usize = 100_000;

/// Simulates `samples` Morris trajectories (drawn with `seed`) through the design space of
/// `problem` on `threads` workers; fails when fewer than three designs simulate.
///
/// ```
/// let src = orca_optimiser::source::open_fmu(None).unwrap();
/// let spec = orca_optimiser::orca::paper::paper_problem("hopa", 1).unwrap();
/// let problem = orca_optimiser::problem::fmu_problem::FmuProblem::new(src.fmu.clone(), spec).unwrap();
/// let analysis = orca_optimiser::sensitivity::analysis::evaluate(&problem, 2, 1, 2).unwrap();
/// // Two trajectories of (2 variables + 1) designs each.
/// assert_eq!((analysis.designs.len(), analysis.failures), (6, 0));
/// let out = tempfile::tempdir().unwrap();
/// let findings = analysis.write(out.path(), "hopa").unwrap();
/// assert!(findings[0].contains("moved most by damper."), "{findings:?}");
/// assert!(out.path().join("sensitivity.csv").is_file() && out.path().join("report.html").is_file());
/// ```
pub fn evaluate(
    problem: &FmuProblem,
    samples: usize,
    seed: u64,
    threads: usize,
) -> Result<Analysis> {
    if samples > MAX_TRAJECTORIES {
        return Err(crate::error::usage(format!(
            "--samples {samples}: at most {MAX_TRAJECTORIES} trajectories (each one a simulation per design variable and one more)"
        )));
    }
    let names = problem.objective_names();
    let vars = problem.variable_names();
    let bounds = problem.bounds();
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let trajs = trajectories(&mut rng, vars.len(), samples);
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
    let mut evaluator = Evaluator::new(problem, threads)?;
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
    Ok(Analysis {
        names,
        vars,
        designs,
        results,
        trajs,
        ee,
        spread,
        ok_rows,
        failures,
        wall,
    })
}

impl Analysis {
    /// Writes sensitivity.csv, correlation.csv, samples.csv, the heat maps and report.html
    /// into `out` (an existing folder); the findings, a line each: what moves each criterion
    /// most, and the criteria that move together or trade off.
    pub fn write(&self, out: &Path, title: &str) -> Result<Vec<String>> {
        let Analysis {
            names,
            vars,
            designs,
            results,
            trajs,
            ee,
            spread,
            ok_rows,
            failures,
            wall,
        } = self;
        let (failures, wall) = (*failures, *wall);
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
        report::write_csv(&out.join("sensitivity.csv"), &header, &rows).map_err(out_err)?;
        let corr = correlation(ok_rows);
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
        report::write_csv(&out.join("correlation.csv"), &corr_header, &corr_rows)
            .map_err(out_err)?;
        let mut sample_header = vars.clone();
        sample_header.extend(names.iter().cloned());
        sample_header.push("failure".into());
        let sample_rows: Vec<Vec<String>> = designs
            .iter()
            .zip(results.iter())
            .map(|(x, e)| {
                x.iter()
                    .chain(&e.raw)
                    .map(|v| num(*v))
                    .chain(std::iter::once(e.failure.clone().unwrap_or_default()))
                    .collect()
            })
            .collect();
        report::write_csv(&out.join("samples.csv"), &sample_header, &sample_rows)
            .map_err(out_err)?;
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
            &out.join("effects"),
            "Morris mu* per criterion spread (which variable moves which criterion)",
            &row_names,
            vars,
            &mu_matrix,
            (-top.max(1e-12), top.max(1e-12)),
        )
        .map_err(out_err)?;
        plot::heatmap(
            &out.join("correlation"),
            "Pearson correlation between the criteria over the sample",
            &row_names,
            &row_names,
            &corr,
            (-1.0, 1.0),
        )
        .map_err(out_err)?;
        let mut html = crate::web::Page::new(&format!("Sensitivity: {title}"));
        html.heading("Method");
        html.paragraph(&format!(
        "Morris elementary effects: {} trajectories of {} one-at-a-time steps on a {}-level grid (step {:.3} of each variable's range), {} simulations ({failures} failed) in {wall:.2} s. An effect is the change of a criterion when one variable moves across its whole range; mu* is the mean of their absolute values, sigma their spread (non-linearity or interaction). mu* divided by the criterion's standard deviation over the sample makes criteria of different units comparable.",
        trajs.len(),
        vars.len(),
        crate::sensitivity::LEVELS,
        crate::sensitivity::delta(),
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
                            Ok(v) if k >= from => crate::web::sig4(v),
                            _ => c.clone(),
                        })
                        .collect()
                })
                .collect()
        };
        html.heading("Which variable moves which criterion");
        html.svg(&out.join("effects.svg"));
        html.table(&header, &shown(&rows, 2));
        html.heading("Which criteria move together");
        html.paragraph("Criteria with r near +1 carry the same information: one of each such group is enough as an objective, the others can become constraints. Criteria with r near -1 trade off against each other: minimising one worsens the other, so both belong among the objectives.");
        html.svg(&out.join("correlation.svg"));
        html.table(&corr_header, &shown(&corr_rows, 1));
        html.write(out, "report.html").map_err(out_err)?;
        // The findings: what moves each criterion most, and criteria that move together.
        let mut lines = Vec::new();
        for (c, name) in names.iter().enumerate() {
            if let Some((i, v)) = (0..vars.len())
                .map(|i| (i, normalised(c, &ee[c][i])))
                .filter(|(_, v)| v.is_finite())
                .max_by(|a, b| a.1.total_cmp(&b.1))
            {
                lines.push(format!(
                    "{name}: moved most by {} (mu* / std {})",
                    vars[i],
                    crate::web::sig4(v)
                ));
            }
        }
        lines.extend(correlation_findings(names, &corr, crate::web::sig4));
        Ok(lines)
    }
}

fn bail_failed(failures: usize, total: usize) -> Result<()> {
    Err(anyhow::anyhow!(
        "only {} of {total} simulations succeeded: too few for a sensitivity analysis",
        total - failures
    ))
}

//! `orca-opt robustness`: given designs off their design point. A sweep (`--vary`) gives
//! every objective against the varied settings, Monte Carlo (`--samples`, `--tolerance`)
//! their distributions; each design against set0 at the same sample, in `robustness.csv`
//! and an offline `report.html`.

use super::*;
use orca_optimiser::problem::spec::{DistKind, RobustSpec, SampleNormalise, UncertainSpec};
use orca_optimiser::robust::{draw, Distribution, OverSamples, Plan};
use orca_optimiser::web::{sig4, Page};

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

/// What follows the last colon of a --design (the set or row).
fn read_label(d: &str) -> &str {
    d.rsplit_once(':').map_or(d, |(_, w)| w)
}

/// A heading-safe label of a dimension.
fn dim_label(d: &spec::Dimension) -> String {
    if d.relative {
        format!("{} (relative)", d.name)
    } else {
        d.name.clone()
    }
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
    let (src, mut base) = match &a.problem {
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
    if let Some(name) = &a.scenario {
        let names: Vec<String> = base.scenario.iter().map(|s| s.name.clone()).collect();
        if !names.contains(name) {
            return Err(usage(format!(
                "--scenario {name}: the problem's scenarios are {}",
                names.join(", ")
            )));
        }
        base.scenario.retain(|s| &s.name == name);
        let keep = |l: &mut Option<Vec<String>>| {
            if let Some(l) = l {
                l.retain(|s| s == name);
            }
        };
        base.objective
            .iter_mut()
            .for_each(|o| keep(&mut o.scenarios));
        base.constraint
            .iter_mut()
            .for_each(|c| keep(&mut c.scenarios));
        base.uncertain
            .iter_mut()
            .for_each(|u| keep(&mut u.scenarios));
    }
    // Off the design point: the run's own uncertain settings are sampled only by Monte
    // Carlo, and only those no sweep names.
    let own: Vec<UncertainSpec> = std::mem::take(&mut base.uncertain)
        .into_iter()
        .filter(|u| !vary.iter().any(|v| v.name == u.name))
        .collect();
    let title = base.title.clone();
    base = spec::without_samples(&base);
    base.title = title;
    let mut monte_carlo: Vec<UncertainSpec> = tolerances;
    if a.samples.is_some() {
        monte_carlo.extend(own);
    }
    if a.samples.is_some() && monte_carlo.is_empty() && !a.vary.is_empty() {
        return Err(usage(
            "--samples: nothing to sample (give --tolerance PATTERN=PCT, or designs of a robust run)",
        ));
    }
    if a.samples.is_some() && monte_carlo.is_empty() {
        return Err(usage(
            "--samples: nothing to sample: give --tolerance PATTERN=PCT, or --vary, or designs of a robust run",
        ));
    }
    // The sample set: every sweep point, each with every Monte Carlo sample.
    let mut spec = base.clone();
    spec.uncertain = vary.iter().chain(&monte_carlo).cloned().collect();
    let dims = spec::uncertain_dimensions(&spec).map_err(usage)?;
    let (n_vary, n_mc) = (
        dims.iter().filter(|d| d.entry < vary.len()).count(),
        dims.iter().filter(|d| d.entry >= vary.len()).count(),
    );
    let grid: Vec<Vec<f64>> = if n_vary > 0 {
        let d: Vec<Distribution> = dims[..n_vary]
            .iter()
            .map(|d| d.distribution.clone())
            .collect();
        draw(Plan::Grid, &d, 0, 0).map_err(usage)?
    } else {
        vec![Vec::new()]
    };
    let mc: Vec<Vec<f64>> = match a.samples {
        Some(n) if n_mc > 0 => {
            let d: Vec<Distribution> = dims[n_vary..]
                .iter()
                .map(|d| d.distribution.clone())
                .collect();
            draw(Plan::LatinHypercube, &d, n, a.seed).map_err(usage)?
        }
        _ => vec![Vec::new()],
    };
    let set: Vec<Vec<f64>> = grid
        .iter()
        .flat_map(|g| mc.iter().map(move |m| g.iter().chain(m).copied().collect()))
        .collect();
    const MAX_SAMPLES: usize = 100_000;
    if set.len() > MAX_SAMPLES {
        return Err(usage(format!(
            "{} samples per design, more than the limit of {MAX_SAMPLES}: give fewer points or samples",
            set.len()
        )));
    }
    spec.robust = Some(RobustSpec {
        samples: set.len(),
        plan: Plan::Grid,
        normalise: SampleNormalise::PerSample,
        seed: Some(a.seed),
        sample_set: Some(set.clone()),
    });
    let mut problem =
        FmuProblem::new(src.fmu.clone(), spec.clone()).map_err(|e| usage(format!("{e:#}")))?;
    // The designs, by their variables' names.
    let objectives: Vec<String> = spec.objective.iter().map(|o| o.name.clone()).collect();
    let raw_names = problem.raw_names();
    let mut designs: Vec<(String, Vec<f64>)> = vec![("set0".into(), problem.baseline_design())];
    for d in &a.design {
        let sd = read_design(d, &objectives, &raw_names)?;
        let x = spec
            .design
            .iter()
            .map(|v| {
                sd.values.get(&v.name).copied().ok_or_else(|| {
                    usage(format!(
                        "--design {d}: the file gives no value of {}, a design variable of the problem",
                        v.name
                    ))
                })
            })
            .collect::<Result<Vec<f64>>>()?;
        // Designs of several runs are told apart by their run folders (set1 of one run and
        // set1 of another).
        let folder = Path::new(d.rsplit_once(':').map_or(d.as_str(), |(f, _)| f))
            .parent()
            .and_then(|p| p.file_name())
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default();
        let label = if a
            .design
            .iter()
            .filter(|o| read_label(o) == read_label(d))
            .count()
            > 1
            && !folder.is_empty()
        {
            format!("{folder}/{}", sd.label)
        } else {
            sd.label.clone()
        };
        if designs.iter().any(|(l, _)| *l == label) {
            return Err(usage(format!("--design: {d} is given twice")));
        }
        designs.push((label, x));
    }
    let out = free_folder(
        &a.out,
        a.force,
        |d| d.join("robustness.csv").exists(),
        false,
        "",
    );
    create_dir(&out)?;
    // Every (design, sample) pair is one job, shared among the threads.
    let threads = a.threads.unwrap_or_else(default_threads);
    let jobs: Vec<(usize, usize)> = (0..designs.len())
        .flat_map(|d| (0..set.len()).map(move |j| (d, j)))
        .collect();
    eprintln!(
        "robustness: {} design(s) and set0 at {} sample(s): {} simulations on {threads} thread(s)",
        designs.len() - 1,
        set.len(),
        // Each (design, sample) pair simulates every scenario.
        jobs.len() * problem.scenario_count()
    );
    let results = run_jobs(&problem, &designs, &jobs, threads)?;
    // Per design: the raw values of every sample (NaN where a sample failed) and why.
    let width = raw_names.len();
    let per_design: Vec<(Vec<f64>, Vec<String>)> = (0..designs.len())
        .map(|d| {
            let mut all = Vec::with_capacity(width * set.len());
            let mut why = Vec::with_capacity(set.len());
            for j in 0..set.len() {
                match &results[d * set.len() + j] {
                    Ok(v) => {
                        all.extend(v);
                        why.push(String::new());
                    }
                    Err(e) => {
                        all.extend(std::iter::repeat_n(f64::NAN, width));
                        why.push(e.clone());
                    }
                }
            }
            (all, why)
        })
        .collect();
    if let Some((j, why)) = per_design[0]
        .1
        .iter()
        .enumerate()
        .find(|(_, w)| !w.is_empty())
    {
        return Err(anyhow::anyhow!(
            "set0 failed to simulate at sample {}: {why}",
            j + 1
        ));
    }
    problem.set_normalisers(&per_design[0].0)?;
    // robustness.csv: one row per design and sample.
    let mut header = vec!["design".to_string(), "sample".to_string()];
    header.extend(dims.iter().map(dim_label));
    header.extend(objectives.iter().cloned());
    header.extend(raw_names.iter().cloned());
    header.push("failure".into());
    let mut rows = Vec::new();
    let mut w_of: Vec<Vec<Vec<f64>>> = Vec::new();
    for ((label, _), (raw, why)) in designs.iter().zip(&per_design) {
        let w = problem.sample_objectives(raw);
        let per = problem.per_sample(raw);
        let failed = why.iter().filter(|w| !w.is_empty()).count();
        if failed > 0 {
            eprintln!(
                "warning: {label}: {failed} of {} samples failed to simulate",
                set.len()
            );
        }
        for j in 0..set.len() {
            let mut r = vec![label.clone(), (j + 1).to_string()];
            r.extend(set[j].iter().map(|v| num(*v)));
            r.extend(w[j].iter().chain(per[j]).map(|v| num(*v)));
            r.push(why[j].clone());
            rows.push(r);
        }
        w_of.push(w);
    }
    report::write_csv(&out.join("robustness.csv"), &header, &rows).map_err(out_err)?;
    report::write_units(&out, &src.fmu.description, &header).map_err(out_err)?;
    // The summary: per design and objective, over the samples.
    let quantile = |q: f64| OverSamples::Quantile { q };
    let mut summary_rows = Vec::new();
    println!(
        "relative to set0 at the same sample, over {} sample(s):",
        set.len()
    );
    for ((label, _), w) in designs.iter().zip(&w_of).skip(1) {
        for (k, name) in objectives.iter().enumerate() {
            let v: Vec<f64> = w.iter().map(|s| s[k]).collect();
            let worst_at = (0..v.len()).fold(0, |b, j| if v[j] > v[b] { j } else { b });
            // Where: the settings (a few), or the sample's number (its row in the CSV).
            let at = if dims.len() <= 3 {
                set[worst_at]
                    .iter()
                    .zip(&dims)
                    .map(|(x, d)| format!("{} = {}", dim_label(d), sig4(*x)))
                    .collect::<Vec<_>>()
                    .join(", ")
            } else {
                format!("sample {}", worst_at + 1)
            };
            let within = v.iter().filter(|x| **x <= 1.0).count();
            let row = vec![
                label.clone(),
                name.clone(),
                sig4(OverSamples::Mean.apply(&v)),
                sig4(quantile(0.1).apply(&v)),
                sig4(quantile(0.9).apply(&v)),
                sig4(OverSamples::Worst.apply(&v)),
                at.clone(),
                format!("{within} of {}", v.len()),
            ];
            println!(
                "  {label} {name}: mean {}, worst {} (at {at}), <= 1 at {within} of {}",
                row[2],
                row[5],
                v.len()
            );
            summary_rows.push(row);
        }
    }
    write_report(
        &out,
        &spec,
        &dims,
        n_vary,
        &set,
        &designs,
        &objectives,
        &w_of,
        &summary_rows,
    )
    .map_err(out_err)?;
    println!("results in {}", out.display());
    Ok(())
}

/// Simulates the (design, sample) pairs `jobs` on `threads` workers; the results in job order.
fn run_jobs(
    problem: &FmuProblem,
    designs: &[(String, Vec<f64>)],
    jobs: &[(usize, usize)],
    threads: usize,
) -> Result<Vec<Result<Vec<f64>, String>>> {
    let mut pool = Evaluator::new(problem, threads.max(1).min(jobs.len().max(1)))?;
    Ok(pool.share(jobs.len(), |p, w, i| {
        let (d, j) = jobs[i];
        p.raw_sample(w, &designs[d].1, j)
    }))
}

#[allow(clippy::too_many_arguments)]
fn write_report(
    out: &Path,
    spec: &ProblemSpec,
    dims: &[spec::Dimension],
    n_vary: usize,
    set: &[Vec<f64>],
    designs: &[(String, Vec<f64>)],
    objectives: &[String],
    w_of: &[Vec<Vec<f64>>],
    summary_rows: &[Vec<String>],
) -> Result<()> {
    let title = format!(
        "Robustness: {}",
        spec.title
            .clone()
            .unwrap_or_else(|| "designs off their design point".into())
    );
    let mut page = Page::new(&title);
    let varied: Vec<String> = dims.iter().map(dim_label).collect();
    page.paragraph(&format!(
        "{} design(s) against set0 at {} sample(s) of {}. Every value is relative to set0 at the same sample (1 = as set0, below 1 better). The samples, values and objectives are in robustness.csv.",
        designs.len() - 1,
        set.len(),
        varied.join(", ")
    ));
    page.heading("Summary");
    page.table(
        &[
            "design",
            "objective",
            "mean",
            "10 %",
            "90 %",
            "worst",
            "worst at",
            "<= 1 (as good as set0)",
        ]
        .map(String::from),
        summary_rows,
    );
    let colour = |label: &str, k: usize| report::css_colour(label, k);
    let sweep_only = n_vary > 0 && n_vary == dims.len();
    if n_vary > 0 {
        page.heading(&format!("Against {}", varied[0]));
        if !sweep_only {
            page.paragraph(
                "Each point is the mean over the Monte Carlo samples at that sweep value.",
            );
        }
        // Points of the first swept setting; other sweeps and the Monte Carlo samples are
        // averaged over (a line per design).
        let mut xs: Vec<f64> = set.iter().map(|s| s[0]).collect();
        xs.sort_by(f64::total_cmp);
        xs.dedup();
        for (k, name) in objectives.iter().enumerate() {
            let mut traces = Vec::new();
            for (d, (label, _)) in designs.iter().enumerate() {
                let ys: Vec<f64> = xs
                    .iter()
                    .map(|x| {
                        let v: Vec<f64> = set
                            .iter()
                            .zip(&w_of[d])
                            .filter(|(s, _)| s[0] == *x)
                            .map(|(_, w)| w[k])
                            .collect();
                        OverSamples::Mean.apply(&v)
                    })
                    .collect();
                traces.push(json!({
                    "type": "scatter", "mode": "lines+markers", "name": label,
                    "x": xs, "y": ys.iter().map(|y| if y.is_finite() { json!(y) } else { json!(null) }).collect::<Vec<_>>(),
                    "line": { "color": colour(label, d), "dash": if label == "set0" { "dash" } else { "solid" } },
                }));
            }
            page.subheading(&format!("{name} relative to set0"));
            page.figure(
                &json!(traces),
                &json!({
                    "xaxis": { "title": { "text": varied[0] } },
                    "yaxis": { "title": { "text": format!("{name} / set0's") } },
                    "margin": { "t": 30 }, "height": 380,
                }),
            );
        }
    }
    if !sweep_only {
        page.heading("Distributions over the samples");
        for (k, name) in objectives.iter().enumerate() {
            // Each design's finite values of this objective, with its label and colour.
            let per_design: Vec<(&String, Vec<f64>, Value)> = designs
                .iter()
                .enumerate()
                .skip(1)
                .map(|(d, (label, _))| {
                    let values = w_of[d].iter().map(|w| w[k]).filter(|v| v.is_finite());
                    (
                        label,
                        values.collect(),
                        json!({ "color": colour(label, d) }),
                    )
                })
                .collect();
            let boxes: Vec<Value> = per_design
                .iter()
                .map(|(label, y, marker)| {
                    json!({ "type": "box", "name": label, "boxpoints": "all", "jitter": 0.4, "y": y, "marker": marker })
                })
                .collect();
            page.subheading(&format!("{name} relative to set0"));
            // set0's level (1) as a dotted line, where it lies near the values: a line far
            // from them would stretch the axis and squash the boxes into a line.
            let (lo, hi) = per_design
                .iter()
                .flat_map(|(_, y, _)| y.iter().copied())
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
                    (a.min(v), b.max(v))
                });
            let spread = (hi - lo).max(1e-12);
            let near = lo.is_finite() && 1.0 >= lo - spread && 1.0 <= hi + spread;
            let shapes = if near {
                json!([{ "type": "line", "xref": "paper", "x0": 0, "x1": 1, "y0": 1, "y1": 1, "line": { "dash": "dot", "color": "#888" } }])
            } else {
                json!([])
            };
            let axis = if near {
                format!("{name} / set0's")
            } else {
                format!(
                    "{name} / set0's (set0's 1 is {} the values)",
                    if 1.0 > hi { "above" } else { "below" }
                )
            };
            page.figure(
                &json!(boxes),
                &json!({
                    "yaxis": { "title": { "text": axis } },
                    "shapes": shapes,
                    "margin": { "t": 30 }, "height": 360, "showlegend": false,
                }),
            );
            let hists: Vec<Value> = per_design
                .iter()
                .map(|(label, x, marker)| {
                    json!({ "type": "histogram", "name": label, "opacity": 0.6, "x": x, "marker": marker })
                })
                .collect();
            page.figure(
                &json!(hists),
                &json!({
                    "barmode": "overlay",
                    "xaxis": { "title": { "text": format!("{name} / set0's") } },
                    "yaxis": { "title": { "text": "samples" } },
                    "margin": { "t": 30 }, "height": 320,
                }),
            );
        }
    }
    page.write(out, "report.html")
}

use serde_json::Value;

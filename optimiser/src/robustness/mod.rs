//! Designs off their design point (`orca-opt robustness`). A sweep gives every objective
//! against the varied settings, Monte Carlo (tolerances, a robust run's own uncertain
//! settings) their distributions; each design against set0 at the same sample. In phases:
//! [`prepare`] the sample set and the designs, [`Study::evaluate`] every (design, sample)
//! pair, [`Study::write`] robustness.csv, units.csv and report.html.

mod report;

use crate::designs::read_design;
use crate::error::{out_err, usage};
use crate::fmu::Fmu;
use crate::problem::fmu_problem::FmuProblem;
use crate::problem::spec::{self, ProblemSpec, RobustSpec, SampleNormalise, UncertainSpec};
use crate::problem::Problem;
use crate::report::{self as tables, num};
use crate::robust::{draw, Distribution, OverSamples, Plan};
use crate::run::Evaluator;
use crate::web::sig4;
use anyhow::Result;
use std::path::Path;
use std::sync::Arc;

/// What is varied: swept settings (every combination), tolerances and (with `samples`) a
/// Latin hypercube of them and of the problem's own uncertain settings, drawn with `seed`;
/// `scenario` keeps one scenario of the problem.
#[derive(Clone, Debug, Default)]
pub struct Sampling {
    pub vary: Vec<UncertainSpec>,
    pub tolerances: Vec<UncertainSpec>,
    pub samples: Option<usize>,
    pub seed: u64,
    pub scenario: Option<String>,
}

/// Most samples a design is simulated at.
pub const MAX_SAMPLES: usize = 100_000;

/// The designs (set0 first) and the sample set they are simulated at.
///
/// ```
/// use orca_optimiser::problem::spec::{DistKind, UncertainSpec};
/// use orca_optimiser::robustness::{prepare, Sampling};
/// let src = orca_optimiser::source::open_fmu(None).unwrap();
/// let base = orca_optimiser::orca::paper::paper_problem("hopa", 2).unwrap();
/// // The take-off speed within +-5 %, at 3 samples; set0 alone.
/// let speed = UncertainSpec {
///     name: "vehicle.v0".into(),
///     distribution: DistKind::Uniform,
///     lower: Some(-0.05),
///     upper: Some(0.05),
///     mean: None,
///     sd: None,
///     points: None,
///     values: None,
///     relative: true,
///     scenarios: None,
/// };
/// let sampling = Sampling { tolerances: vec![speed], samples: Some(3), seed: 1, ..Sampling::default() };
/// let mut study = prepare(src.fmu.clone(), base, &[], &sampling).unwrap();
/// assert_eq!((study.designs.len(), study.set.len(), study.simulations()), (1, 3, 3));
/// let evaluated = study.evaluate(2).unwrap();
/// let out = tempfile::tempdir().unwrap();
/// let summary = study.write(&evaluated, out.path(), &mut |w| panic!("{w}")).unwrap();
/// assert!(summary.is_empty(), "no design besides set0");
/// let csv = std::fs::read_to_string(out.path().join("robustness.csv")).unwrap();
/// assert_eq!(csv.lines().count(), 1 + 3);
/// ```
pub struct Study {
    problem: FmuProblem,
    pub spec: ProblemSpec,
    pub dims: Vec<spec::Dimension>,
    /// Dimensions that are swept (the first ones); the others are sampled.
    pub n_vary: usize,
    /// The samples: each sweep point with every Monte Carlo sample.
    pub set: Vec<Vec<f64>>,
    /// (label, design) pairs, set0 first.
    pub designs: Vec<(String, Vec<f64>)>,
    pub objectives: Vec<String>,
    raw_names: Vec<String>,
}

/// Every design's raw values at every sample (NaN where a sample failed) and why it failed.
pub struct Evaluated {
    per_design: Vec<(Vec<f64>, Vec<String>)>,
}

/// One line of the summary: a design's objective over the samples, relative to set0 at the
/// same sample: mean, 10 % and 90 % quantiles, worst and where, and how often within 1.
#[derive(Clone, Debug, PartialEq)]
pub struct SummaryRow {
    pub design: String,
    pub objective: String,
    pub mean: f64,
    pub q10: f64,
    pub q90: f64,
    pub worst: f64,
    pub worst_at: String,
    pub within: usize,
    pub samples: usize,
}

/// What follows the last colon of a design (the set or row).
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

/// The study of `designs_given` (FILE:ROW or FILE:SET each) in the problem `base` on `fmu`,
/// at the samples `sampling` describes.
///
/// ```
/// use orca_optimiser::robustness::{prepare, Sampling};
/// let src = orca_optimiser::source::open_fmu(None).unwrap();
/// let base = orca_optimiser::orca::paper::paper_problem("hopa", 2).unwrap();
/// let sampling = Sampling { samples: Some(4), ..Sampling::default() };
/// // Nothing to sample: no tolerance, and the problem has no uncertain settings.
/// let e = prepare(src.fmu.clone(), base, &[], &sampling).err().unwrap();
/// assert!(e.to_string().contains("nothing to sample"), "{e}");
/// ```
pub fn prepare(
    fmu: Arc<Fmu>,
    mut base: ProblemSpec,
    designs_given: &[String],
    sampling: &Sampling,
) -> Result<Study> {
    let vary = &sampling.vary;
    if let Some(name) = &sampling.scenario {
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
    let mut monte_carlo: Vec<UncertainSpec> = sampling.tolerances.clone();
    if sampling.samples.is_some() {
        monte_carlo.extend(own);
    }
    if sampling.samples.is_some() && monte_carlo.is_empty() && !vary.is_empty() {
        return Err(usage(
            "--samples: nothing to sample (give --tolerance PATTERN=PCT, or designs of a robust run)",
        ));
    }
    if sampling.samples.is_some() && monte_carlo.is_empty() {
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
    let mc: Vec<Vec<f64>> = match sampling.samples {
        Some(n) if n_mc > 0 => {
            let d: Vec<Distribution> = dims[n_vary..]
                .iter()
                .map(|d| d.distribution.clone())
                .collect();
            draw(Plan::LatinHypercube, &d, n, sampling.seed).map_err(usage)?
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
        seed: Some(sampling.seed),
        sample_set: Some(set.clone()),
    });
    let problem = FmuProblem::new(fmu, spec.clone()).map_err(|e| usage(format!("{e:#}")))?;
    // The designs, by their variables' names.
    let objectives: Vec<String> = spec.objective.iter().map(|o| o.name.clone()).collect();
    let raw_names = problem.raw_names();
    let mut designs: Vec<(String, Vec<f64>)> = vec![("set0".into(), problem.baseline_design())];
    for d in designs_given {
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
        let label = if designs_given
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
    Ok(Study {
        problem,
        spec,
        dims,
        n_vary,
        set,
        designs,
        objectives,
        raw_names,
    })
}

impl Study {
    /// Simulations [`Study::evaluate`] runs: every design at every sample, in every scenario.
    pub fn simulations(&self) -> usize {
        self.designs.len() * self.set.len() * self.problem.scenario_count()
    }

    /// Simulates every (design, sample) pair on `threads` workers; fails when set0 fails at
    /// a sample (the designs are measured against it), and normalises by set0 per sample.
    pub fn evaluate(&mut self, threads: usize) -> Result<Evaluated> {
        let (problem, designs, set) = (&mut self.problem, &self.designs, &self.set);
        let raw_names = &self.raw_names;
        let jobs: Vec<(usize, usize)> = (0..designs.len())
            .flat_map(|d| (0..set.len()).map(move |j| (d, j)))
            .collect();
        let results = run_jobs(problem, designs, &jobs, threads)?;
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
        Ok(Evaluated { per_design })
    }

    /// Writes robustness.csv, units.csv and report.html into `out`; `warn` hears of designs
    /// that failed at some samples. The summary rows, design by design.
    pub fn write(
        &self,
        ev: &Evaluated,
        out: &Path,
        warn: &mut dyn FnMut(&str),
    ) -> Result<Vec<SummaryRow>> {
        let (problem, designs, set, dims) = (&self.problem, &self.designs, &self.set, &self.dims);
        let (objectives, raw_names, per_design) =
            (&self.objectives, &self.raw_names, &ev.per_design);
        // robustness.csv: one row per design and sample.
        let mut header = vec!["design".to_string(), "sample".to_string()];
        header.extend(dims.iter().map(dim_label));
        header.extend(objectives.iter().cloned());
        header.extend(raw_names.iter().cloned());
        header.push("failure".into());
        let mut rows = Vec::new();
        let mut w_of: Vec<Vec<Vec<f64>>> = Vec::new();
        for ((label, _), (raw, why)) in designs.iter().zip(per_design.iter()) {
            let w = problem.sample_objectives(raw);
            let per = problem.per_sample(raw);
            let failed = why.iter().filter(|w| !w.is_empty()).count();
            if failed > 0 {
                warn(&format!(
                    "warning: {label}: {failed} of {} samples failed to simulate",
                    set.len()
                ));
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
        tables::write_csv(&out.join("robustness.csv"), &header, &rows).map_err(out_err)?;
        tables::write_units(out, &problem.fmu.description, &header).map_err(out_err)?;
        // The summary: per design and objective, over the samples.
        let quantile = |q: f64| OverSamples::Quantile { q };
        let mut summary = Vec::new();
        let mut summary_rows = Vec::new();
        for ((label, _), w) in designs.iter().zip(&w_of).skip(1) {
            for (k, name) in objectives.iter().enumerate() {
                let v: Vec<f64> = w.iter().map(|s| s[k]).collect();
                let worst_at = (0..v.len()).fold(0, |b, j| if v[j] > v[b] { j } else { b });
                // Where: the settings (a few), or the sample's number (its row in the CSV).
                let at = if dims.len() <= 3 {
                    set[worst_at]
                        .iter()
                        .zip(dims)
                        .map(|(x, d)| format!("{} = {}", dim_label(d), sig4(*x)))
                        .collect::<Vec<_>>()
                        .join(", ")
                } else {
                    format!("sample {}", worst_at + 1)
                };
                let row = SummaryRow {
                    design: label.clone(),
                    objective: name.clone(),
                    mean: OverSamples::Mean.apply(&v),
                    q10: quantile(0.1).apply(&v),
                    q90: quantile(0.9).apply(&v),
                    worst: OverSamples::Worst.apply(&v),
                    worst_at: at,
                    within: v.iter().filter(|x| **x <= 1.0).count(),
                    samples: v.len(),
                };
                summary_rows.push(vec![
                    row.design.clone(),
                    row.objective.clone(),
                    sig4(row.mean),
                    sig4(row.q10),
                    sig4(row.q90),
                    sig4(row.worst),
                    row.worst_at.clone(),
                    format!("{} of {}", row.within, row.samples),
                ]);
                summary.push(row);
            }
        }
        report::write_report(
            out,
            &self.spec,
            dims,
            self.n_vary,
            set,
            designs,
            objectives,
            &w_of,
            &summary_rows,
        )
        .map_err(out_err)?;
        Ok(summary)
    }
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

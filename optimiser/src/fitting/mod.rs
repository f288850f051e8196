//! Making the model match the car (`orca-opt fit`): the parameters a fit file names are
//! estimated from logged runs (CSV channels compared with FMU outputs, optionally with a
//! time shift per log) by bounded Levenberg-Marquardt from the start values and from
//! space-filling starts; the result has 95 % intervals, correlations, a flag for what the
//! logs do not determine, the residual per channel before and after, a problem-file
//! fragment for `optimise` and an offline report. In phases: [`read`] the fit file and its
//! logs, [`run`] the searches and write the results.

use crate::error::{out_err, usage, InterruptedError};
use crate::files::create_dir;
use crate::fit::{self, determined, levenberg_marquardt, statistics, LmSettings, LmState};
use crate::fmu::VarType;
use crate::pages::{line_plot, LineSeries};
use crate::problem::fmu_problem::FmuProblem;
use crate::problem::spec::{
    self, Aggregate, DesignVar, ObjectiveSpec, ProblemSpec, Reduction, ScenarioSpec, SetValue,
};
use crate::report::{self, num};
use crate::robust::{draw, Distribution, Plan};
use crate::source::{file_parameters, FmuSource};
use crate::web::{esc, sig4, Page};
use anyhow::{anyhow, Result};
use serde::Deserialize;
use serde_json::json;
use std::collections::{BTreeMap, HashMap};
use std::path::{Path, PathBuf};
use std::sync::Arc;

mod page;
use page::*;

mod logs;
use logs::*;

mod checkpoint;
use checkpoint::Checkpoint;

mod simulator;
use simulator::{Simulator, Trace};

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct FitFile {
    #[serde(default)]
    title: Option<String>,
    /// Values set in every simulation.
    #[serde(default)]
    fixed: BTreeMap<String, SetValue>,
    /// Communication step of the simulations [s].
    #[serde(default)]
    step: Option<f64>,
    parameter: Vec<ParameterSpec>,
    log: Vec<LogSpec>,
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct ParameterSpec {
    name: String,
    lower: f64,
    upper: f64,
    start: f64,
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct LogSpec {
    file: String,
    #[serde(default = "default_time")]
    time: String,
    stop: f64,
    #[serde(default)]
    set: BTreeMap<String, SetValue>,
    #[serde(default)]
    shift: Option<[f64; 2]>,
    channel: Vec<ChannelSpec>,
}

fn default_time() -> String {
    "time".into()
}

fn one() -> f64 {
    1.0
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct ChannelSpec {
    column: String,
    output: String,
    #[serde(default = "one")]
    weight: f64,
    #[serde(default = "one")]
    scale: f64,
    #[serde(default)]
    offset: f64,
}

/// One channel of a log, ready to compare: the logged values in the FMU's unit at the
/// samples used, their standard deviation and the residual weight sqrt(w / n) / sd.
struct Channel {
    spec: ChannelSpec,
    values: Vec<f64>,
    sd: f64,
    factor: f64,
}

struct Log {
    name: String,
    spec: LogSpec,
    /// The log's sample times used (every shift within the bounds stays inside the run).
    times: Vec<f64>,
    channels: Vec<Channel>,
    /// Index of its shift among the estimated values, when it has one.
    shift: Option<usize>,
}

/// Per channel: (log, column, output, samples, rms, normalised rms) at some values.
fn channel_rms(logs: &[Log], r: &[f64]) -> Vec<(f64, f64)> {
    let mut out = Vec::new();
    let mut i = 0;
    for log in logs {
        for c in &log.channels {
            let n = log.times.len();
            let ss: f64 = r[i..i + n].iter().map(|v| (v / c.factor).powi(2)).sum();
            let rms = (ss / n as f64).sqrt();
            out.push((rms, rms / c.sd));
            i += n;
        }
    }
    out
}

/// The "; did you mean: ...?" of an unknown name, or nothing.
fn near_hint(e: crate::fmu::FmuError) -> String {
    match e {
        crate::fmu::FmuError::UnknownVariable { hint, .. } => hint,
        _ => String::new(),
    }
}

/// The largest weight a channel may have (weights are relative; the loss sums squares of
/// weighted residuals and must stay finite).
const MAX_WEIGHT: f64 = 1e6;

/// How a fit searches: besides the start values, `starts` space-filling starts drawn with
/// `seed`; at most `max_iterations` Jacobians per start; `threads` for the simulations of a
/// Jacobian (the result does not depend on them).
#[derive(Clone, Copy, Debug)]
pub struct FitSettings {
    pub starts: usize,
    pub seed: u64,
    pub max_iterations: usize,
    pub threads: usize,
}

/// A fit file read and checked with its logs against the FMU, ready to [`run`].
pub struct FitJob {
    file: FitFile,
    problem: FmuProblem,
    logs: Vec<Log>,
    /// The estimated values' names: the parameters, then each shifted log's time shift.
    names: Vec<String>,
    /// Parameters (the values after them are time shifts).
    p: usize,
    bounds: Vec<(f64, f64)>,
    start: Vec<f64>,
    dt: f64,
    /// What decides the result (fit file, logs, FMU, settings), which a resumed fit's
    /// checkpoint must match.
    fingerprint: String,
    settings: FitSettings,
    /// The fit file.
    path: PathBuf,
}

/// One estimated value: its name, the estimate and its 95 % interval (in the variable's
/// unit), the start (None for a time shift) and why the logs do not determine it.
#[derive(Clone, Debug, PartialEq)]
pub struct Estimate {
    pub name: String,
    pub value: f64,
    pub ci95: (f64, f64),
    pub unit: String,
    pub start: Option<f64>,
    pub not_determined: Option<String>,
}

/// What a finished fit found (its files are in the output folder).
#[derive(Clone, Debug)]
pub struct FitOutcome {
    /// The parameters, then each shifted log's time shift (unit s, named "shift LOG").
    pub estimates: Vec<Estimate>,
    pub simulations: usize,
}

/// Reads the fit file `path` and the logs it names, each checked against the FMU of
/// `src`: the phase in which every input error is found, before anything is written.
///
/// ```
/// use orca_optimiser::fitting::{read, FitSettings};
/// let src = orca_optimiser::source::open_fmu(None).unwrap();
/// let settings = FitSettings { starts: 0, seed: 1, max_iterations: 4, threads: 1 };
/// let dir = tempfile::tempdir().unwrap();
/// let bad = dir.path().join("fit.toml");
/// std::fs::write(&bad, "parameter = []\nlog = []\n").unwrap();
/// let e = read(&bad, &src, &settings).err().unwrap();
/// assert!(e.to_string().contains("at least one [[parameter]] and one [[log]]"), "{e}");
/// ```
pub fn read(path: &Path, src: &FmuSource, settings: &FitSettings) -> Result<FitJob> {
    let md = &src.fmu.description;
    let at = |e: String| usage(format!("fit file {}: {e}", path.display()));
    let text = crate::input::read_text(
        path,
        &format!("fit file {}", path.display()),
        crate::input::max_input(),
    )
    .map_err(usage)?;
    let file: FitFile =
        toml::from_str(&text).map_err(|e| at(crate::input::clip(&e.to_string())))?;
    let folder = path.parent().unwrap_or(Path::new(".")).to_path_buf();
    if file.parameter.is_empty() || file.log.is_empty() {
        return Err(at(
            "a fit needs at least one [[parameter]] and one [[log]]".into()
        ));
    }
    for (k, p) in file.parameter.iter().enumerate() {
        if file.parameter[..k].iter().any(|q| q.name == p.name) {
            return Err(at(format!(
                "parameter {} is given twice ([[parameter]] {} and an earlier one)",
                p.name,
                k + 1
            )));
        }
        if !(p.lower < p.upper) || !p.lower.is_finite() || !p.upper.is_finite() {
            return Err(at(format!(
                "parameter {}: lower {} must be below upper {}",
                p.name, p.lower, p.upper
            )));
        }
        if !(p.start >= p.lower && p.start <= p.upper) {
            return Err(at(format!(
                "parameter {}: start {} lies outside its bounds [{}, {}]",
                p.name, p.start, p.lower, p.upper
            )));
        }
        let v = md.variable(&p.name).map_err(|e| {
            at(format!(
                "parameter {}: not a variable of the FMU{}",
                p.name,
                near_hint(e)
            ))
        })?;
        if v.var_type != VarType::Real {
            return Err(at(format!(
                "parameter {}: a Real parameter is needed, the FMU's is {:?}",
                p.name, v.var_type
            )));
        }
    }
    let dt = file.step.unwrap_or(0.001);
    // The problem the simulations run in: the parameters as design variables, one scenario
    // per log.
    let mut logs = Vec::new();
    let mut shift_bounds = Vec::new();
    let mut residuals = 0usize;
    for (k, l) in file.log.iter().enumerate() {
        let name = format!("log {} ({})", k + 1, l.file);
        if l.channel.is_empty() {
            return Err(at(format!("{name}: no [[log.channel]]")));
        }
        if !(l.stop > 0.0) {
            return Err(at(format!("{name}: stop must be positive, got {}", l.stop)));
        }
        for c in &l.channel {
            let v = md.variable(&c.output).map_err(|e| {
                at(format!(
                    "{name}, channel \"{}\": output \"{}\" is not a variable of the FMU{}",
                    c.column,
                    c.output,
                    near_hint(e)
                ))
            })?;
            if !matches!(v.var_type, VarType::Real | VarType::Integer) {
                return Err(at(format!(
                    "{name}, channel \"{}\": output \"{}\" is not numeric",
                    c.column, c.output
                )));
            }
            // A weight is a channel's relative importance: positive, and at most
            // MAX_WEIGHT so that the loss stays finite (weights of 1e308 made it inf).
            if !(c.weight > 0.0 && c.weight <= MAX_WEIGHT) {
                return Err(at(format!(
                    "{name}, channel \"{}\": weight {} must be a positive number of at most {}",
                    c.column,
                    report::num(c.weight),
                    report::num(MAX_WEIGHT)
                )));
            }
            if !(c.scale.is_finite() && c.scale != 0.0 && c.offset.is_finite()) {
                return Err(at(format!(
                    "{name}, channel \"{}\": scale {} and offset {} must be finite, the scale not 0",
                    c.column,
                    report::num(c.scale),
                    report::num(c.offset)
                )));
            }
        }
        let shift = match l.shift {
            Some([lo, hi]) => {
                if !(lo < hi) || lo < -l.stop || hi > l.stop {
                    return Err(at(format!(
                        "{name}: shift = [{lo}, {hi}] must be an interval within the run"
                    )));
                }
                shift_bounds.push((lo, hi));
                Some(shift_bounds.len() - 1)
            }
            None => None,
        };
        let log_path = folder.join(&l.file);
        let (times, data) = read_log(&log_path, l)?;
        let (lo_shift, hi_shift) = l.shift.map_or((0.0, 0.0), |[a, b]| (a, b));
        let (t_lo, t_hi) = ((-lo_shift).max(0.0), l.stop - hi_shift.max(0.0));
        let used: Vec<usize> = (0..times.len())
            .filter(|&i| times[i] >= t_lo && times[i] <= t_hi)
            .collect();
        if used.len() < 2 * file.parameter.len() + 2 {
            return Err(usage(format!(
                "log {}: only {} samples between {t_lo} and {t_hi} s, where the run is compared (the log covers t = {} .. {} s; at least {} are needed)",
                log_path.display(),
                used.len(),
                report::num(times[0]),
                report::num(times[times.len() - 1]),
                2 * file.parameter.len() + 2
            )));
        }
        residuals += used.len() * l.channel.len();
        if residuals > MAX_RESIDUALS {
            return Err(usage(format!(
                "log {}: the logs give more than the limit of {MAX_RESIDUALS} residuals (samples compared times channels), which the fit's Jacobian holds in memory; resample the logs to a lower rate",
                log_path.display()
            )));
        }
        let n = used.len() as f64;
        let total_weight: f64 = l.channel.iter().map(|c| c.weight).sum();
        let channels = l
            .channel
            .iter()
            .zip(&data)
            .map(|(c, d)| {
                let values: Vec<f64> = used.iter().map(|&i| c.scale * d[i] + c.offset).collect();
                let mean = values.iter().sum::<f64>() / n;
                let sd = (values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / n).sqrt();
                let sd = if sd > 0.0 { sd } else { 1.0 };
                let w = if total_weight > 0.0 { c.weight } else { 1.0 };
                Channel {
                    spec: c.clone(),
                    values,
                    sd,
                    factor: (w / n).sqrt() / sd,
                }
            })
            .collect();
        logs.push(Log {
            name: l.file.clone(),
            spec: l.clone(),
            times: used.iter().map(|&i| times[i]).collect(),
            channels,
            shift,
        });
    }
    let mut spec = ProblemSpec {
        title: file.title.clone(),
        design: file
            .parameter
            .iter()
            .map(|p| DesignVar {
                name: p.name.clone(),
                lower: p.lower,
                upper: p.upper,
                baseline: Some(p.start),
                integer: false,
                step: None,
            })
            .collect(),
        scenario: logs
            .iter()
            .enumerate()
            .map(|(k, l)| ScenarioSpec {
                name: format!("log {}", k + 1),
                start: 0.0,
                stop: l.spec.stop,
                step: Some(dt),
                set: l.spec.set.clone(),
            })
            .collect(),
        // The problem's machinery needs objectives; a fit reads traces only.
        objective: [("unused 1", Reduction::Final), ("unused 2", Reduction::Max)]
            .map(|(n, reduce)| ObjectiveSpec {
                name: n.into(),
                output: logs[0].channels[0].spec.output.clone(),
                reduce,
                aggregate: Aggregate::Worst,
                normalise: false,
                scenarios: None,
                over_samples: None,
                q: None,
                k: None,
            })
            .to_vec(),
        constraint: vec![],
        fixed: file.fixed.clone(),
        uncertain: vec![],
        robust: None,
    };
    spec::resolve_files(&mut spec, &folder, &file_parameters(md)).map_err(at)?;
    let problem = FmuProblem::new(src.fmu.clone(), spec).map_err(|e| usage(format!("{e:#}")))?;
    let names: Vec<String> = file
        .parameter
        .iter()
        .map(|p| p.name.clone())
        .chain(
            logs.iter()
                .filter(|l| l.shift.is_some())
                .map(|l| format!("shift {}", l.name)),
        )
        .collect();
    let p = file.parameter.len();
    let bounds: Vec<(f64, f64)> = file
        .parameter
        .iter()
        .map(|q| (q.lower, q.upper))
        .chain(shift_bounds.iter().copied())
        .collect();
    let start: Vec<f64> = file
        .parameter
        .iter()
        .map(|q| q.start)
        .chain(shift_bounds.iter().map(|(lo, hi)| {
            if *lo <= 0.0 && *hi >= 0.0 {
                0.0
            } else {
                0.5 * (lo + hi)
            }
        }))
        .collect();
    // What decides the result: the fit file, the logs and the FMU.
    let mut crc = crc32fast::Hasher::new();
    crc.update(text.as_bytes());
    for l in &file.log {
        crc.update(
            &crate::input::read_bytes(&folder.join(&l.file), &l.file, crate::input::max_input())
                .unwrap_or_default(),
        );
    }
    crc.update(md.guid.as_bytes());
    let fingerprint = format!(
        "{:08x} starts {} seed {} iterations {}",
        crc.finalize(),
        settings.starts,
        settings.seed,
        settings.max_iterations
    );
    Ok(FitJob {
        file,
        problem,
        logs,
        names,
        p,
        bounds,
        start,
        dt,
        fingerprint,
        settings: *settings,
        path: path.to_path_buf(),
    })
}

/// The most space-filling starts a fit takes.
pub const MAX_STARTS: usize = 10_000;

/// The most residuals (compared samples times channels, over all logs) a fit takes: its
/// Jacobian holds them times the estimated values in memory.
pub const MAX_RESIDUALS: usize = 1_000_000;

/// Runs the fit `job` (or resumes it from the checkpoint in `out` with `resume`) and writes
/// its results into `out`: fit.json, parameters.csv, fitted.toml, jacobian.csv and
/// report.html. `on_start` hears of each finished start. Stops after the iteration under way
/// when [`crate::run::request_stop`] was called, with an [`InterruptedError`] and the
/// checkpoint saved.
///
/// ```
/// use orca_optimiser::fitting::{read, run, FitSettings};
/// let src = orca_optimiser::source::open_fmu(None).unwrap();
/// let settings = FitSettings { starts: 0, seed: 1, max_iterations: 2, threads: 2 };
/// let job = read(std::path::Path::new("examples/fit/fit.toml"), &src, &settings).unwrap();
/// let out = tempfile::tempdir().unwrap();
/// let mut starts = Vec::new();
/// let found = run(&job, out.path(), false, &mut |line| starts.push(line.to_string())).unwrap();
/// assert_eq!(starts.len(), 1, "the start values alone");
/// assert_eq!(found.estimates[0].name, "tyre.Ct");
/// assert_eq!(found.estimates[0].unit, "N.s/m");
/// assert!(out.path().join("fit.json").is_file() && out.path().join("report.html").is_file());
/// ```
pub fn run(
    job: &FitJob,
    out: &Path,
    resume: bool,
    on_start: &mut dyn FnMut(&str),
) -> Result<FitOutcome> {
    let FitJob {
        file,
        problem,
        logs,
        names,
        p,
        bounds,
        start,
        dt,
        fingerprint,
        settings: search,
        path,
    } = job;
    let (p, dt) = (*p, *dt);
    let md = &problem.fmu.description;
    let out = out.to_path_buf();
    create_dir(&out)?;
    let checkpoint_path = out.join("checkpoint.json");
    let mut cp = if resume {
        if !checkpoint_path.exists() {
            return Err(usage(format!(
                "--resume: no checkpoint in {}",
                out.display()
            )));
        }
        let text = crate::input::read_text(
            &checkpoint_path,
            &format!("--resume: {}", checkpoint_path.display()),
            crate::input::max_input(),
        )
        .map_err(usage)?;
        let cp = Checkpoint::decode(&text).map_err(|e| {
            usage(format!(
                "--resume: {}: {e}; the checkpoint is left as it is",
                checkpoint_path.display()
            ))
        })?;
        if cp.fingerprint != *fingerprint {
            return Err(usage(format!(
                "--resume: the checkpoint in {} is of another fit (its fit file, logs, FMU or --starts, --seed, --max-iterations differ)",
                out.display()
            )));
        }
        cp.check(bounds).map_err(|e| {
            usage(format!(
                "--resume: {}: {e}; the checkpoint is left as it is",
                checkpoint_path.display()
            ))
        })?;
        cp
    } else {
        let mut starts = vec![start.clone()];
        if search.starts > MAX_STARTS {
            return Err(usage(format!(
                "--starts {}: at most {MAX_STARTS} starts (each one a search of its own)",
                search.starts
            )));
        }
        if search.starts > 0 {
            let d: Vec<Distribution> = bounds
                .iter()
                .map(|(lo, hi)| Distribution::Uniform {
                    lower: *lo,
                    upper: *hi,
                })
                .collect();
            starts
                .extend(draw(Plan::LatinHypercube, &d, search.starts, search.seed).map_err(usage)?);
        }
        Checkpoint {
            fingerprint: fingerprint.clone(),
            starts,
            done: vec![],
            current: None,
            simulations: 0,
        }
    };
    let threads = search.threads.max(1);
    let mut sim = Simulator {
        problem,
        logs,
        dt,
        threads,
        cache: HashMap::new(),
        order: Vec::new(),
        simulations: 0,
    };
    let settings = LmSettings {
        max_iterations: search.max_iterations,
        ..LmSettings::default()
    };
    let stop_after: Option<usize> = std::env::var("ORCA_OPT_TEST_STOP_AFTER_ITERATION")
        .ok()
        .and_then(|v| v.parse().ok());
    let write_checkpoint = |cp: &Checkpoint| -> Result<()> {
        crate::files::write_atomic(&checkpoint_path, cp.encode()?.as_bytes()).map_err(out_err)
    };
    let mut iterations_total: usize = cp.done.iter().map(|s| s.iterations).sum::<usize>()
        + cp.current.as_ref().map_or(0, |s| s.iterations);
    while cp.done.len() < cp.starts.len() {
        let mut state = cp
            .current
            .take()
            .unwrap_or_else(|| LmState::new(cp.starts[cp.done.len()].clone()));
        let base_simulations = cp.simulations;
        let mut paused = false;
        {
            let mut eval = |zs: &[Vec<f64>]| sim.eval(zs, p);
            let mut after = |s: &LmState| -> bool {
                iterations_total += 1;
                let mut c = cp.clone();
                c.current = Some(s.clone());
                let _ = write_checkpoint(&c);
                let stop = crate::run::stop_requested() || stop_after == Some(iterations_total);
                paused = stop;
                !stop
            };
            levenberg_marquardt(&mut eval, bounds, &settings, &mut state, &mut after)
                .map_err(|e| anyhow!("start {}: {e}", cp.done.len() + 1))?;
        }
        cp.simulations = base_simulations + sim.simulations;
        sim.simulations = 0;
        if paused && state.stopped.is_none() {
            cp.current = Some(state);
            write_checkpoint(&cp)?;
            return Err(InterruptedError(format!(
                "interrupted in start {} of {} after {iterations_total} iterations; continue with --resume --out {}",
                cp.done.len() + 1,
                cp.starts.len(),
                out.display()
            ))
            .into());
        }
        on_start(&format!(
            "start {} of {}: sum of squares {:.6e} after {} iterations ({})",
            cp.done.len() + 1,
            cp.starts.len(),
            state.ssr.unwrap_or(f64::NAN),
            state.iterations,
            state.stopped.clone().unwrap_or_default()
        ));
        cp.done.push(state);
        write_checkpoint(&cp)?;
    }
    // The best start, its Jacobian and statistics.
    let best = cp
        .done
        .iter()
        .min_by(|x, y| {
            x.ssr
                .unwrap_or(f64::INFINITY)
                .total_cmp(&y.ssr.unwrap_or(f64::INFINITY))
        })
        .cloned()
        .ok_or_else(|| anyhow!("no start finished"))?;
    let x = best.x.clone();
    let r = sim
        .eval(std::slice::from_ref(&x), p)
        .map_err(|e| anyhow!("{e}"))?
        .remove(0);
    let r_start = sim
        .eval(std::slice::from_ref(start), p)
        .map_err(|e| anyhow!("{e}"))?
        .remove(0);
    let mut eval = |zs: &[Vec<f64>]| sim.eval(zs, p);
    let j =
        fit::jacobian(&mut eval, &x, &r, bounds, settings.fd_step).map_err(|e| anyhow!("{e}"))?;
    let stats = statistics(&j, &r, &x);
    let name_refs: Vec<&str> = names.iter().map(String::as_str).collect();
    let flags = determined(&stats, bounds, &name_refs);
    let simulations = cp.simulations + sim.simulations;
    let loss = |r: &[f64]| r.iter().map(|v| v * v).sum::<f64>();
    let (before, after) = (channel_rms(logs, &r_start), channel_rms(logs, &r));
    // fit.json
    let mut parameters = serde_json::Map::new();
    for (k, q) in file.parameter.iter().enumerate() {
        parameters.insert(
            q.name.clone(),
            json!({
                "value": x[k], "ci95": [stats.ci95[k].0, stats.ci95[k].1], "std_error": stats.std_error[k],
                "start": q.start, "lower": q.lower, "upper": q.upper,
                "determined": flags[k].is_none(), "why_not": flags[k],
            }),
        );
    }
    let mut shifts = serde_json::Map::new();
    for l in logs.iter() {
        if let Some(s) = l.shift {
            let k = p + s;
            shifts.insert(
                l.name.clone(),
                json!({"value": x[k], "ci95": [stats.ci95[k].0, stats.ci95[k].1], "lower": bounds[k].0, "upper": bounds[k].1}),
            );
        }
    }
    let mut channels = Vec::new();
    let mut c = 0;
    for l in logs.iter() {
        for ch in &l.channels {
            channels.push(json!({
                "log": l.name, "column": ch.spec.column, "output": ch.spec.output, "weight": ch.spec.weight,
                "samples": l.times.len(), "sd": ch.sd,
                "rms_start": before[c].0, "rms_fitted": after[c].0,
                "nrms_start": before[c].1, "nrms_fitted": after[c].1,
            }));
            c += 1;
        }
    }
    let summary = json!({
        "title": file.title,
        "parameters": parameters,
        "shift": if shifts.is_empty() { serde_json::Value::Null } else { serde_json::Value::Object(shifts) },
        "channels": channels,
        "evaluations": simulations,
        "loss": {"start": loss(&r_start), "fitted": loss(&r),
                 "definition": "sum over logs and channels of weight * (r.m.s. residual / logged standard deviation)^2, on the log's own samples"},
        "names": names,
        "correlation": stats.correlation,
        "residual_variance": stats.variance,
        "dof": stats.dof,
        "starts": cp.done.iter().zip(&cp.starts).map(|(s, z)| json!({"from": z, "to": s.x, "loss": s.ssr, "iterations": s.iterations, "stopped": s.stopped})).collect::<Vec<_>>(),
        "seed": search.seed,
    });
    crate::files::write_atomic(
        &out.join("fit.json"),
        serde_json::to_string_pretty(&summary)?.as_bytes(),
    )
    .map_err(out_err)?;
    // parameters.csv
    let mut rows = Vec::new();
    for (k, n) in names.iter().enumerate() {
        rows.push(vec![
            n.clone(),
            num(x[k]),
            num(stats.ci95[k].0),
            num(stats.ci95[k].1),
            num(start[k]),
            num(bounds[k].0),
            num(bounds[k].1),
            if k < p {
                flags[k].is_none().to_string()
            } else {
                String::new()
            },
        ]);
    }
    report::write_csv(
        &out.join("parameters.csv"),
        &[
            "name",
            "value",
            "ci95_low",
            "ci95_high",
            "start",
            "lower",
            "upper",
            "determined",
        ]
        .map(String::from),
        &rows,
    )
    .map_err(out_err)?;
    // fitted.toml
    let mut toml_text = format!(
        "# Fitted by orca-opt fit from {}: put these in a problem file's fixed values (or merge\n# them into its fixed = {{ ... }}) to optimise the car as the logs show it.\n",
        path.display()
    );
    for (k, q) in file.parameter.iter().enumerate() {
        if let Some(why) = &flags[k] {
            toml_text += &format!("# {} is not determined by the logs: {why}\n", q.name);
        }
    }
    toml_text += &format!(
        "fixed = {{ {} }}\n",
        file.parameter
            .iter()
            .enumerate()
            .map(|(k, q)| format!("\"{}\" = {}", q.name, num(x[k])))
            .collect::<Vec<_>>()
            .join(", ")
    );
    crate::files::write_atomic(&out.join("fitted.toml"), toml_text.as_bytes()).map_err(out_err)?;
    // jacobian.csv: every residual with its derivatives, for checking.
    let mut rows = Vec::new();
    let mut i = 0;
    for l in logs.iter() {
        for ch in &l.channels {
            for t in &l.times {
                let mut row = vec![l.name.clone(), ch.spec.column.clone(), num(*t), num(r[i])];
                row.extend((0..names.len()).map(|k| num(j[(i, k)])));
                rows.push(row);
                i += 1;
            }
        }
    }
    let mut header = vec![
        "log".to_string(),
        "column".into(),
        "time".into(),
        "residual".into(),
    ];
    header.extend(names.iter().map(|n| format!("d/d {n}")));
    report::write_csv(&out.join("jacobian.csv"), &header, &rows).map_err(out_err)?;
    let traces = sim
        .traces(&[start[..p].to_vec(), x[..p].to_vec()])
        .map_err(|e| anyhow!("{e}"))?;
    write_report(
        &out, file, logs, names, &x, start, &stats, &flags, &traces, p,
    )?;
    let _ = std::fs::remove_file(&checkpoint_path);
    let mut estimates = Vec::new();
    for (k, q) in file.parameter.iter().enumerate() {
        let unit = md
            .variable(&q.name)
            .ok()
            .and_then(|v| v.unit.clone())
            .filter(|u| !u.is_empty() && u != "1")
            .unwrap_or_default();
        estimates.push(Estimate {
            name: q.name.clone(),
            value: x[k],
            ci95: stats.ci95[k],
            unit,
            start: Some(q.start),
            not_determined: flags[k].clone(),
        });
    }
    for l in logs {
        if let Some(s) = l.shift {
            let k = p + s;
            estimates.push(Estimate {
                name: format!("shift {}", l.name),
                value: x[k],
                ci95: stats.ci95[k],
                unit: "s".into(),
                start: None,
                not_determined: flags[k].clone(),
            });
        }
    }
    Ok(FitOutcome {
        estimates,
        simulations,
    })
}

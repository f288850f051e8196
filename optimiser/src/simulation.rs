//! Simulating an FMU as `orca-opt simulate` does: values set by name (checked against the
//! variable's type and range), one run per set of values from start to stop on a fixed
//! communication step with every scalar output sampled, and the time series, figures and
//! report of the runs overlaid.

use crate::error::{out_err, usage};
use crate::files::create_dir;
use crate::fmu::{Causality, FmiVersion, Fmu, StepOutcome, VarType};
use crate::pages;
use crate::plot::{self, Chart, Series};
use crate::problem::spec;
use crate::report::{self, num};
use crate::source::file_parameters;
use crate::web::{sig4, Page};
use anyhow::Result;
use std::path::Path;

/// Values of `--set`: numbers, and the texts of String variables (file names).
pub type Assignments = (Vec<(String, f64)>, Vec<(String, String)>);

/// Reads `NAME=VALUE` items against `fmu`: the variable must exist and be settable, a
/// number within its range (a String variable takes any text, a file name resolved later).
///
/// ```
/// use orca_optimiser::simulation::parse_assignments;
/// let src = orca_optimiser::source::open_fmu(None).unwrap();
/// let (numbers, _) = parse_assignments(&src.fmu, &["damper.rear.d4=1.2".into()]).unwrap();
/// assert_eq!(numbers, [("damper.rear.d4".to_string(), 1.2)]);
/// assert!(parse_assignments(&src.fmu, &["no.such=1".into()]).is_err());
/// ```
pub fn parse_assignments(fmu: &Fmu, list: &[String]) -> Result<Assignments> {
    let mut out = Vec::new();
    let mut texts = Vec::new();
    for item in list {
        let Some((name, value)) = item.split_once('=') else {
            return Err(usage(format!("--set {item}: expected NAME=VALUE")));
        };
        let name = name.trim();
        let v = fmu.description.variable(name)?;
        if !matches!(v.causality, Causality::Parameter | Causality::Input) {
            return Err(usage(format!(
                "--set {name}: the variable has causality {} and cannot be set",
                v.causality
            )));
        }
        let value = value.trim();
        if v.var_type == VarType::String {
            // A file name is read from the current folder (and must be there for the car).
            let must = file_parameters(&fmu.description)(name);
            let file = spec::resolve_file(value, Path::new("."), must)
                .map_err(|e| usage(format!("--set {name}={e}")))?;
            if must && !file.is_empty() {
                orca_car_data::check_file(name, &file)
                    .map_err(|e| usage(format!("--set {name}: {e}")))?;
            }
            texts.push((name.to_string(), file));
            continue;
        }
        let x = match (v.var_type, value) {
            (VarType::Boolean, "true") => 1.0,
            (VarType::Boolean, "false") => 0.0,
            _ => value
                .parse::<f64>()
                .map_err(|_| usage(format!("--set {name}={value}: not a number")))?,
        };
        let (lo, hi) = (
            v.min.unwrap_or(f64::NEG_INFINITY),
            v.max.unwrap_or(f64::INFINITY),
        );
        if !x.is_finite() || x < lo || x > hi {
            return Err(usage(format!(
                "--set {name}={value}: outside the variable's range [{}, {}]{}",
                crate::report::num(lo),
                crate::report::num(hi),
                v.unit.as_ref().map(|u| format!(" {u}")).unwrap_or_default()
            )));
        }
        out.push((name.to_string(), x));
    }
    Ok((out, texts))
}

/// How a simulation ended.
pub enum End {
    /// At the stop time.
    Stop,
    /// The FMU ended it (FMI 2.0: a Discarded step with fmi2Terminated; FMI 3.0:
    /// terminateSimulation), after the last sample.
    Terminated(f64),
    /// A failed step.
    Failed(anyhow::Error),
}

/// One run of `simulate`: its label in plots and file names, and what it sets.
pub struct RunSpec {
    pub label: Option<String>,
    pub assignments: Vec<(String, f64)>,
    /// String variables set with --set.
    pub texts: Vec<(String, String)>,
}

/// A file-name form of a label: "row 3" -> "row-3".
pub fn slug(label: &str) -> String {
    label
        .chars()
        .map(|c| if c.is_ascii_alphanumeric() { c } else { '-' })
        .collect()
}

fn text_rows(rows: &[Vec<f64>]) -> Vec<Vec<String>> {
    rows.iter()
        .map(|r| r.iter().map(|v| num(*v)).collect())
        .collect()
}

/// The most memory the time series of one run may take [bytes].
pub const MAX_SERIES_BYTES: u64 = 1 << 30;

/// Refuses, before anything runs, a run whose samples would be too many or too large, and
/// outputs orca-opt cannot read (arrays).
pub fn check_size(
    md: &crate::fmu::ModelDescription,
    (start, stop, step): (f64, f64, f64),
) -> Result<()> {
    let outputs: Vec<_> = md
        .outputs()
        .filter(|v| matches!(v.var_type, VarType::Real | VarType::Integer))
        .collect();
    if let Some(a) = outputs.iter().find(|v| v.dimensions > 0) {
        return Err(usage(format!(
            "output {} is an array ({} dimensions): orca-opt simulate reads scalar outputs only",
            a.name, a.dimensions
        )));
    }
    let n = crate::problem::fmu_problem::point_count(start, stop, step);
    let bytes = (n + 1)
        .saturating_mul(outputs.len() as u64 + 1)
        .saturating_mul(8);
    if n > crate::problem::fmu_problem::MAX_COMMUNICATION_POINTS || bytes > MAX_SERIES_BYTES {
        return Err(usage(format!(
            "--step {step} from {start} to --stop {stop} gives {n} samples of {} outputs ({:.1} GB), more than the limit of {} samples and {} GB: give a larger --step or an earlier --stop",
            outputs.len(),
            bytes as f64 / 1e9,
            crate::problem::fmu_problem::MAX_COMMUNICATION_POINTS,
            MAX_SERIES_BYTES as f64 / 1e9
        )));
    }
    Ok(())
}

/// What a page of `simulate` says besides its runs.
pub struct Shown {
    /// The bundled car model (its five figures, its objectives).
    pub car: bool,
    pub title: String,
    /// Paragraphs under the title.
    pub notes: Vec<String>,
}

/// Simulates `runs` from `start` to `stop` sampled every `step` and writes their time
/// series, figures and report into `out`; `more` adds to the report's page, `say` hears
/// what the run wrote and what it warns of.
///
/// ```
/// use orca_optimiser::simulation::{write_runs, RunSpec, Shown};
/// let src = orca_optimiser::source::open_fmu(None).unwrap();
/// let runs = [RunSpec { label: None, assignments: vec![], texts: vec![] }];
/// let shown = Shown { car: true, title: "set0".into(), notes: vec![] };
/// let out = tempfile::tempdir().unwrap();
/// let mut said = Vec::new();
/// write_runs(&src.fmu, &shown, out.path(), &runs, (0.0, 0.2, 1e-3), &mut |_| {}, &mut |l| said.push(l.to_string())).unwrap();
/// assert!(out.path().join("timeseries.csv").is_file() && out.path().join("report.html").is_file());
/// assert!(said[0].starts_with("wrote 201 rows"), "{said:?}");
/// ```
pub fn write_runs(
    fmu: &Fmu,
    shown: &Shown,
    out: &Path,
    runs: &[RunSpec],
    (start, stop, step): (f64, f64, f64),
    more: &mut dyn FnMut(&mut Page),
    say: &mut dyn FnMut(&str),
) -> Result<()> {
    let md = &fmu.description;
    let version = md.version;
    let car = shown.car;
    check_size(md, (start, stop, step))?;
    create_dir(out)?;
    let outputs: Vec<_> = md
        .outputs()
        .filter(|v| matches!(v.var_type, VarType::Real | VarType::Integer))
        .cloned()
        .collect();
    let mut header = vec!["time".to_string()];
    header.extend(outputs.iter().map(|v| v.name.clone()));
    let files: Vec<String> = runs
        .iter()
        .enumerate()
        .map(|(k, r)| match &r.label {
            _ if k == 0 => "timeseries.csv".to_string(),
            Some(l) => format!("timeseries-{}.csv", slug(l)),
            None => format!("timeseries-{k}.csv"),
        })
        .collect();
    for (k, r) in runs.iter().enumerate() {
        if runs[..k].iter().any(|o| o.label == r.label) {
            return Err(usage(format!(
                "--design: {} is given twice",
                r.label.clone().unwrap_or_default()
            )));
        }
    }
    report::write_units(out, md, &header).map_err(out_err)?;
    let mut results = Vec::new();
    for (r, file) in runs.iter().zip(&files) {
        let (rows, end) = run_once(fmu, &outputs, (start, stop, step), r)?;
        report::write_csv(&out.join(file), &header, &text_rows(&rows)).map_err(out_err)?;
        results.push((r.label.clone(), rows, end));
    }
    // Outputs that became NaN or infinite: said, per run, with the first time.
    let mut warnings = Vec::new();
    for (label, rows, _) in &results {
        for (k, v) in outputs.iter().enumerate() {
            if let Some(r) = rows.iter().find(|r| !r[k + 1].is_finite()) {
                warnings.push(format!(
                    "{}output {} is {} from t = {}",
                    label.as_ref().map(|l| format!("{l}: ")).unwrap_or_default(),
                    v.name,
                    r[k + 1],
                    r[0]
                ));
            }
        }
    }
    let mut page = Page::new(&shown.title);
    for n in &shown.notes {
        page.paragraph(n);
    }
    let col = |name: &str| header.iter().position(|h| h == name);
    // The car's five figures; every output of any other FMU.
    let groups: Vec<(String, String, String, Vec<String>)> = if car {
        plot::TIME_PLOTS
            .iter()
            .map(|(stem, title, _, names, _)| {
                let unit = md.display_of(names[0]).unit;
                let q = title.split(" (").next().unwrap_or(title);
                (
                    stem.to_string(),
                    title.to_string(),
                    format!("{q} [{unit}]"),
                    names.iter().map(|n| n.to_string()).collect(),
                )
            })
            .collect()
    } else {
        outputs
            .iter()
            .map(|v| {
                (
                    slug(&v.name),
                    v.name.clone(),
                    format!("{}{}", v.name, md.display(v).bracket()),
                    vec![v.name.clone()],
                )
            })
            .collect()
    };
    for warning in &warnings {
        page.paragraph(&format!("Warning: {warning}."));
    }
    if let Some((_, _, End::Terminated(t))) = results.first() {
        page.paragraph(&format!(
            "The FMU ended the simulation itself at t = {t} s."
        ));
    }
    let mut figures = Vec::new();
    for (stem, title, ylabel, names) in &groups {
        let mut series: Vec<Series> = Vec::new();
        for (label, data, _) in &results {
            for n in names {
                if let Some(c) = col(n) {
                    let d = md.display_of(n);
                    series.push(Series {
                        label: match label {
                            Some(l) => format!("{n} ({l})"),
                            None => n.to_string(),
                        },
                        points: data.iter().map(|r| (r[0], d.apply(r[c]))).collect(),
                    });
                }
            }
        }
        if series.is_empty() {
            continue;
        }
        let stem_path = out.join(stem);
        plot::chart(
            &stem_path,
            Chart::Lines,
            (title, "time [s]", ylabel),
            &series,
        )
        .map_err(out_err)?;
        figures.push(stem_path.with_extension("svg"));
        page.plot(&pages::series_plot(title, "time [s]", ylabel, &series));
    }
    let last = results[0].1.last().cloned().unwrap_or_default();
    let mut obj_rows = Vec::new();
    for (k, v) in outputs.iter().enumerate() {
        if v.name.starts_with("objective.") || !car {
            let val = last[k + 1];
            let unit = v.unit.clone().unwrap_or_default();
            let d = md.display(v);
            let shown = if d.unit != unit {
                format!("  ({} {})", sig4(d.apply(val)), d.unit)
            } else {
                String::new()
            };
            println!("{:<24} {:>14} {unit}{shown}", v.name, num(val));
            obj_rows.push(vec![
                v.name.clone(),
                num(val),
                unit,
                sig4(d.apply(val)),
                d.unit.clone(),
            ]);
        }
    }
    page.heading(if car {
        "Objectives at the stop time"
    } else {
        "Outputs at the stop time"
    });
    page.table(
        &[
            "output".into(),
            "value".into(),
            "unit".into(),
            "shown".into(),
            "display unit".into(),
        ],
        &obj_rows,
    );
    page.heading("What was simulated");
    page.table(
        &["run".into(), "settings, in the order set".into()],
        &runs
            .iter()
            .map(|r| {
                let mut set: Vec<String> = r
                    .texts
                    .iter()
                    .map(|(n, t)| format!("{n} = \"{t}\""))
                    .collect();
                set.extend(
                    r.assignments
                        .iter()
                        .map(|(n, x)| format!("{n} = {}", num(*x))),
                );
                vec![
                    r.label.clone().unwrap_or_else(|| "the run".into()),
                    if set.is_empty() {
                        "the FMU's start values".into()
                    } else {
                        set.join("; ")
                    },
                ]
            })
            .collect::<Vec<_>>(),
    );
    more(&mut page);
    page.heading("Static figures");
    for f in &figures {
        page.svg(f);
    }
    page.write(out, "report.html").map_err(out_err)?;
    say(&format!(
        "wrote {} rows to {}",
        results[0].1.len(),
        out.join("timeseries.csv").display()
    ));
    for w in &warnings {
        say(&format!("warning: {w}"));
    }
    for (label, _, end) in results {
        match end {
            End::Stop => {}
            End::Terminated(t) => say(&format!(
                "{}the FMU ended the simulation at t = {t} ({}); the last sample is kept",
                label.map(|l| format!("{l}: ")).unwrap_or_default(),
                match version {
                    FmiVersion::V2 => "fmi2Terminated",
                    FmiVersion::V3 => "terminateSimulation",
                }
            )),
            End::Failed(e) => return Err(e),
        }
    }
    Ok(())
}

/// One simulation: the rows (time, then every output) up to the stop time or the failure.
pub type Run = (Vec<Vec<f64>>, End);

/// Simulates one run of `spec` on `fmu` from `start` to `stop`, sampling `outputs` every
/// `step`.
///
/// ```
/// use orca_optimiser::simulation::{parse_assignments, run_once, End, RunSpec};
/// let src = orca_optimiser::source::open_fmu(None).unwrap();
/// let (assignments, texts) = parse_assignments(&src.fmu, &["vehicle.v0=20".into()]).unwrap();
/// let spec = RunSpec { label: None, assignments, texts };
/// let outputs: Vec<_> = src.fmu.description.outputs().cloned().collect();
/// let (rows, end) = run_once(&src.fmu, &outputs, (0.0, 0.1, 1e-3), &spec).unwrap();
/// assert!(matches!(end, End::Stop));
/// assert_eq!(rows.len(), 101, "t = 0, 0.001, ..., 0.1");
/// assert_eq!(rows[0].len(), 1 + outputs.len());
/// ```
pub fn run_once(
    fmu: &Fmu,
    outputs: &[crate::fmu::ScalarVariable],
    (start, stop, step): (f64, f64, f64),
    spec: &RunSpec,
) -> Result<Run> {
    let md = &fmu.description;
    let mut inst = fmu.instantiate("orca-opt simulate", false)?;
    inst.setup_experiment(None, start, Some(stop))?;
    for (name, text) in &spec.texts {
        let v = md.variable(name)?;
        inst.set_string(&[v.value_reference], &[text.as_str()])?;
    }
    for (name, x) in &spec.assignments {
        let v = md.variable(name)?;
        match v.var_type {
            VarType::Real => inst.set_real(&[v.value_reference], &[*x])?,
            VarType::Integer => inst.set_integer(&[v.value_reference], &[*x as i32])?,
            VarType::Int64 => inst.set_int64(&[v.value_reference], &[*x as i64])?,
            _ => inst.set_boolean(&[v.value_reference], &[*x != 0.0])?,
        }
    }
    inst.enter_initialization_mode()?;
    inst.exit_initialization_mode()?;
    let real_vrs: Vec<u32> = outputs
        .iter()
        .filter(|v| v.var_type == VarType::Real)
        .map(|v| v.value_reference)
        .collect();
    let int_vrs: Vec<u32> = outputs
        .iter()
        .filter(|v| v.var_type == VarType::Integer)
        .map(|v| v.value_reference)
        .collect();
    let mut rows: Vec<Vec<f64>> = Vec::new();
    let mut sample = |inst: &mut crate::fmu::FmuInstance, t: f64| -> Result<()> {
        let mut r = vec![0.0; real_vrs.len()];
        let mut i = vec![0; int_vrs.len()];
        inst.get_real(&real_vrs, &mut r)?;
        inst.get_integer(&int_vrs, &mut i)?;
        let (mut ri, mut ii) = (r.into_iter(), i.into_iter());
        let mut row = vec![t];
        for v in outputs {
            row.push(if v.var_type == VarType::Real {
                ri.next().unwrap_or(f64::NAN)
            } else {
                f64::from(ii.next().unwrap_or(0))
            });
        }
        rows.push(row);
        Ok(())
    };
    sample(&mut inst, start)?;
    let mut t = start;
    let mut end = End::Stop;
    for next in crate::problem::fmu_problem::communication_points(start, stop, step) {
        match inst.do_step(t, next - t) {
            Ok(StepOutcome::Completed) => {}
            Ok(StepOutcome::Terminated(t_end)) => {
                // The FMU ended the simulation (FMI 2.0 §4.2.3, FMI 3.0 terminateSimulation):
                // keep what it reached.
                if t_end > t {
                    sample(&mut inst, t_end)?;
                }
                end = End::Terminated(t_end);
                break;
            }
            Err(e) => {
                let at = inst.last_successful_time();
                end = End::Failed(
                    anyhow::Error::new(e)
                        .context(format!("the simulation stopped at t = {}", at.unwrap_or(t))),
                );
                break;
            }
        }
        t = next;
        sample(&mut inst, t)?;
    }
    Ok((rows, end))
}

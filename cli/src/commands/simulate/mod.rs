//! `orca-opt simulate`: one scenario, its time series, plots and objectives.

use super::{check_scenario, free_folder, parse_seconds};
use anyhow::Result;
use clap::Args;
use orca_optimiser::error::{out_err, usage};
use orca_optimiser::files::create_dir;
use orca_optimiser::fmu::FmiVersion;
use orca_optimiser::fmu::{Causality, Fmu, StepOutcome, VarType};
use orca_optimiser::orca::paper;
use orca_optimiser::pages;
use orca_optimiser::plot::{self, Chart, Series};
use orca_optimiser::problem::spec::{self};
use orca_optimiser::report::{self, num};
use orca_optimiser::source::{file_parameters, open_fmu};
use orca_optimiser::ssp::sets::{assignments, is_parameter_set, read_parameter_set};
use orca_optimiser::web::{sig4, Page};
use std::path::{Path, PathBuf};

mod designs;
use designs::reproduce;

#[derive(Args)]
pub struct SimulateArgs {
    /// FMU to simulate (default: the bundled OrcaRallyCar).
    #[arg(long)]
    fmu: Option<PathBuf>,
    /// Paper scenario whose road and speed are set: hopa (the jump, 25 m/s) or wavy (waves,
    /// 15 m/s) [default: hopa]; only for the bundled car model.
    #[arg(long, value_name = "hopa|wavy")]
    scenario: Option<String>,
    /// Set a parameter or input by name, in the variable's own unit, e.g. --set
    /// damper.front.d4=1.2 or --set damper.front.table=front.csv (repeatable; applied after
    /// --design; numbers checked against min/max).
    #[arg(long = "set", value_name = "NAME=VALUE")]
    set: Vec<String>,
    /// A design found by `optimise`: out/pareto.csv:ROW (1 = the first data row) or
    /// out/summary.json:set0|set1|set2|...|knee. Repeatable: the designs are overlaid in
    /// every plot (the first one's series go to timeseries.csv, the others' to
    /// timeseries-LABEL.csv). With the bundled FMU, set0 is simulated too and overlaid.
    #[arg(long, value_name = "FILE:ROW|FILE:SET")]
    design: Vec<String>,
    /// Communication step [s] [default: 0.001 for the car model; the FMU's DefaultExperiment
    /// stepSize (else 0.001) for other FMUs].
    #[arg(long, value_parser = parse_seconds, allow_negative_numbers = true)]
    step: Option<f64>,
    /// Stop time [s] [default: the scenario's 1.6 s, or the FMU's DefaultExperiment stopTime,
    /// else 1].
    #[arg(long, value_parser = parse_seconds, allow_negative_numbers = true)]
    stop: Option<f64>,
    /// Output folder (timeseries.csv, plots, report.html). If it holds an earlier
    /// simulation, the results go to the next free DIR-2, DIR-3, ... unless --force.
    #[arg(long)]
    out: PathBuf,
    /// Overwrite an earlier simulation in the output folder.
    #[arg(long)]
    force: bool,
}

/// An earlier simulation in `dir`: its report, series or reproduction table.
fn holds_simulation(dir: &Path) -> bool {
    ["report.html", "timeseries.csv", "reproduction.csv"]
        .iter()
        .any(|f| dir.join(f).exists())
}

/// Values of `--set`: numbers, and the texts of String variables (file names).
type Assignments = (Vec<(String, f64)>, Vec<(String, String)>);

fn parse_assignments(fmu: &Fmu, list: &[String]) -> Result<Assignments> {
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
                "--set {name}={value}: outside the variable's range [{lo}, {hi}]{}",
                v.unit.as_ref().map(|u| format!(" {u}")).unwrap_or_default()
            )));
        }
        out.push((name.to_string(), x));
    }
    Ok((out, texts))
}

/// How a simulation ended.
enum End {
    /// At the stop time.
    Stop,
    /// The FMU ended it (FMI 2.0: a Discarded step with fmi2Terminated; FMI 3.0:
    /// terminateSimulation), after the last sample.
    Terminated(f64),
    /// A failed step.
    Failed(anyhow::Error),
}

/// One run of `simulate`: its label in plots and file names, and what it sets.
struct RunSpec {
    label: Option<String>,
    assignments: Vec<(String, f64)>,
    /// String variables set with --set.
    texts: Vec<(String, String)>,
}

/// A file-name form of a label: "row 3" -> "row-3".
fn slug(label: &str) -> String {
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

pub fn simulate(mut a: SimulateArgs) -> Result<()> {
    // Another folder when --out holds an earlier result: said once the run is written, so a
    // run that fails never names a folder it did not write.
    let asked = a.out.clone();
    a.out = free_folder(&a.out, a.force, holds_simulation, true, "");
    let out = a.out.clone();
    simulate_into(a)?;
    if out != asked {
        eprintln!(
            "{} holds an earlier result; writing this run to {} (--force overwrites it)",
            asked.display(),
            out.display()
        );
    }
    Ok(())
}

fn simulate_into(mut a: SimulateArgs) -> Result<()> {
    // A parameter set (.ssv, or a set of an .ssp archive with its FMU): its values are set
    // as --set items before the command line's own.
    let mut _ssp_fmu = None;
    // The parameter set's name, for the page and the set0 overlay.
    let mut set_name: Option<String> = None;
    if a.design.len() == 1 && is_parameter_set(&a.design[0]) {
        let design = a.design.remove(0);
        let (set, temp) = read_parameter_set(&design)?;
        set_name = Some(if set.name.is_empty() {
            Path::new(design.rsplit_once(':').map_or(design.as_str(), |(f, _)| f))
                .file_stem()
                .map(|n| n.to_string_lossy().into_owned())
                .unwrap_or_else(|| "set".into())
        } else {
            set.name.clone()
        });
        if a.fmu.is_none() {
            a.fmu = temp.as_ref().map(|t| t.path.clone());
        }
        _ssp_fmu = temp;
        let src = open_fmu(a.fmu.as_deref())?;
        let mut sets = assignments(&set, &src.fmu.description, &design)?;
        sets.append(&mut a.set);
        a.set = sets;
    } else if a.design.iter().any(|d| is_parameter_set(d)) {
        return Err(usage("--design: a parameter set (.ssv, .ssp) is simulated on its own, not with other designs"));
    }
    if !a.design.is_empty() {
        return reproduce(&a);
    }
    let src = open_fmu(a.fmu.as_deref())?;
    let fmu = &src.fmu;
    let md = &fmu.description;
    let car = src.bundled || md.variable("road.profile").is_ok();
    let step = match a.step {
        Some(h) => h,
        None if car => 1e-3,
        None => md.default_experiment.step_size.unwrap_or(1e-3),
    };
    if !(step > 0.0) || !step.is_finite() {
        return Err(usage(format!("--step must be positive, got {step}")));
    }
    let mut scenario_assignments = Vec::new();
    let mut stop = md.default_experiment.stop_time.unwrap_or(1.0);
    let scenario = if car {
        let name = a.scenario.clone().unwrap_or_else(|| "hopa".into());
        check_scenario(&name)?;
        let sc = paper::paper_scenario(&name).expect("checked");
        stop = sc.stop;
        scenario_assignments.extend(sc.set.iter().map(|(k, v)| (k.clone(), v.as_f64())));
        Some(name)
    } else {
        if let Some(s) = &a.scenario {
            return Err(usage(format!(
                "--scenario {s}: scenarios set the road and speed of the bundled car model; {} has none (set its parameters with --set, its stop time with --stop)",
                md.model_name
            )));
        }
        None
    };
    let (extra, texts) = parse_assignments(fmu, &a.set)?;
    let mut assignments = scenario_assignments.clone();
    assignments.extend(extra.iter().cloned());
    let mut runs = vec![RunSpec {
        label: None,
        assignments,
        texts,
    }];
    // A parameter set on the car: set0 (the FMU's start values in the same scenario) is
    // simulated too and overlaid, as for a run's designs.
    let mut notes = Vec::new();
    if let (Some(name), true) = (&set_name, car) {
        if name != "set0" {
            runs[0].label = Some(name.clone());
            runs.push(RunSpec {
                label: Some("set0".into()),
                assignments: scenario_assignments.clone(),
                texts: Vec::new(),
            });
            notes.push(format!("Parameter set {name}, overlaid on set0: the FMU's start values in the same scenario. The objectives are {name}'s."));
        }
    }
    let stop = a.stop.unwrap_or(stop);
    let start = md.default_experiment.start_time.unwrap_or(0.0);
    if !(stop > start) {
        return Err(usage(format!(
            "--stop {stop} must be after the start time {start}"
        )));
    }
    let title = match (&scenario, &set_name) {
        (Some(s), Some(n)) => format!("{} — {n}, {s} scenario", md.model_name),
        (Some(s), None) => format!("{} — {s} scenario", md.model_name),
        (None, Some(n)) => format!("{} — {n}", md.model_name),
        (None, None) => md.model_name.clone(),
    };
    let shown = Shown { car, title, notes };
    write_runs(fmu, &shown, &a.out, &runs, (start, stop, step), &mut |_| {})
}

/// The most memory the time series of one run may take [bytes].
const MAX_SERIES_BYTES: u64 = 1 << 30;

/// Refuses, before anything runs, a run whose samples would be too many or too large, and
/// outputs orca-opt cannot read (arrays).
fn check_size(
    md: &orca_optimiser::fmu::ModelDescription,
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
    let n = orca_optimiser::problem::fmu_problem::point_count(start, stop, step);
    let bytes = (n + 1)
        .saturating_mul(outputs.len() as u64 + 1)
        .saturating_mul(8);
    if n > orca_optimiser::problem::fmu_problem::MAX_COMMUNICATION_POINTS
        || bytes > MAX_SERIES_BYTES
    {
        return Err(usage(format!(
            "--step {step} from {start} to --stop {stop} gives {n} samples of {} outputs ({:.1} GB), more than the limit of {} samples and {} GB: give a larger --step or an earlier --stop",
            outputs.len(),
            bytes as f64 / 1e9,
            orca_optimiser::problem::fmu_problem::MAX_COMMUNICATION_POINTS,
            MAX_SERIES_BYTES as f64 / 1e9
        )));
    }
    Ok(())
}

/// What a page of `simulate` says besides its runs.
struct Shown {
    /// The bundled car model (its five figures, its objectives).
    car: bool,
    title: String,
    /// Paragraphs under the title.
    notes: Vec<String>,
}

/// Simulates `runs` from `start` to `stop` sampled every `step` and writes their time
/// series, figures and report into `out`; `more` adds to the report's page.
fn write_runs(
    fmu: &Fmu,
    shown: &Shown,
    out: &Path,
    runs: &[RunSpec],
    (start, stop, step): (f64, f64, f64),
    more: &mut dyn FnMut(&mut Page),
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
    eprintln!(
        "wrote {} rows to {}",
        results[0].1.len(),
        out.join("timeseries.csv").display()
    );
    for w in &warnings {
        eprintln!("warning: {w}");
    }
    for (label, _, end) in results {
        match end {
            End::Stop => {}
            End::Terminated(t) => eprintln!(
                "{}the FMU ended the simulation at t = {t} ({}); the last sample is kept",
                label.map(|l| format!("{l}: ")).unwrap_or_default(),
                match version {
                    FmiVersion::V2 => "fmi2Terminated",
                    FmiVersion::V3 => "terminateSimulation",
                }
            ),
            End::Failed(e) => return Err(e),
        }
    }
    Ok(())
}

/// One simulation: the rows (time, then every output) up to the stop time or the failure.
type Run = (Vec<Vec<f64>>, End);

fn run_once(
    fmu: &Fmu,
    outputs: &[orca_optimiser::fmu::ScalarVariable],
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
    let mut sample = |inst: &mut orca_optimiser::fmu::FmuInstance, t: f64| -> Result<()> {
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
    for next in orca_optimiser::problem::fmu_problem::communication_points(start, stop, step) {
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

//! `orca-opt simulate`: one scenario, its time series, plots and objectives.

use super::*;

#[derive(Args)]
pub struct SimulateArgs {
    /// FMU to simulate (default: the bundled OrcaRallyCar).
    #[arg(long)]
    fmu: Option<PathBuf>,
    /// Paper scenario whose road and speed are set: hopa or wavy (bundled FMU only).
    #[arg(long, default_value = "hopa")]
    scenario: String,
    /// Set a parameter, e.g. --set damper.front.d4=1.2 (repeatable; applied after --design).
    #[arg(long = "set", value_name = "NAME=VALUE")]
    set: Vec<String>,
    /// A design found by `optimise`: out/pareto.csv:ROW (1 = the first data row) or
    /// out/summary.json:set0|set1|set2|...|knee. With the bundled FMU, set0 is simulated
    /// too and overlaid in every plot.
    #[arg(long, value_name = "FILE:ROW|FILE:SET")]
    design: Option<String>,
    /// Communication step [s].
    #[arg(long, default_value_t = 1e-3, value_parser = parse_seconds, allow_negative_numbers = true)]
    step: f64,
    /// Stop time [s] (default: the scenario's 1.6 s, or the FMU's DefaultExperiment).
    #[arg(long, value_parser = parse_seconds, allow_negative_numbers = true)]
    stop: Option<f64>,
    /// Output folder.
    #[arg(long)]
    out: PathBuf,
}

fn parse_assignments(fmu: &Fmu, list: &[String]) -> Result<Vec<(String, f64)>> {
    let mut out = Vec::new();
    for item in list {
        let Some((name, value)) = item.split_once('=') else {
            return Err(usage(format!("--set {item}: expected NAME=VALUE")));
        };
        let name = name.trim();
        let v = fmu.description.variable(name)?;
        if !matches!(v.causality.as_str(), "parameter" | "input") {
            return Err(usage(format!(
                "--set {name}: the variable has causality {} and cannot be set",
                v.causality
            )));
        }
        let value = value.trim();
        let x = match (v.var_type, value) {
            (VarType::Boolean, "true") => 1.0,
            (VarType::Boolean, "false") => 0.0,
            _ => value
                .parse::<f64>()
                .map_err(|_| usage(format!("--set {name}={value}: not a number")))?,
        };
        if v.var_type == VarType::String {
            return Err(usage(format!(
                "--set {name}: String variables are not supported"
            )));
        }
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
    Ok(out)
}

/// The parameter values of `--design FILE:ROW` or `FILE:SET` (only names the FMU has as
/// parameters), and a label for the plots.
fn parse_design(fmu: &Fmu, spec: &str) -> Result<(String, Vec<(String, f64)>)> {
    let Some((file, which)) = spec.rsplit_once(':') else {
        return Err(usage(format!(
            "--design {spec}: expected FILE:ROW (pareto.csv) or FILE:SET (summary.json)"
        )));
    };
    let text = std::fs::read_to_string(file)
        .map_err(|e| usage(format!("--design: cannot read {file}: {e}")))?;
    let is_param = |n: &str| {
        fmu.description
            .variable(n)
            .map(|v| v.causality == "parameter")
            .unwrap_or(false)
    };
    let values: Vec<(String, f64)> = if file.ends_with(".json") {
        let doc: serde_json::Value = serde_json::from_str(&text)
            .map_err(|e| usage(format!("--design: {file} is not JSON: {e}")))?;
        let design = doc[which]["design"].as_object().ok_or_else(|| {
            let named: Vec<&str> = doc
                .as_object()
                .map(|o| {
                    o.iter()
                        .filter(|(_, v)| v["design"].is_object())
                        .map(|(k, _)| k.as_str())
                        .collect()
                })
                .unwrap_or_default();
            usage(format!(
                "--design {spec}: {file} has no design \"{which}\" (it has: {})",
                named.join(", ")
            ))
        })?;
        design
            .iter()
            .filter_map(|(k, v)| v.as_f64().map(|x| (k.clone(), x)))
            .collect()
    } else {
        let row: usize = which.parse().ok().filter(|&r| r >= 1).ok_or_else(|| {
            usage(format!(
                "--design {spec}: ROW must be a row number from 1, got {which}"
            ))
        })?;
        let mut lines = text.lines();
        let header: Vec<&str> = lines.next().unwrap_or_default().split(',').collect();
        let rows: Vec<&str> = lines.collect();
        let line = rows.get(row - 1).ok_or_else(|| {
            usage(format!(
                "--design {spec}: {file} has {} data rows",
                rows.len()
            ))
        })?;
        header
            .iter()
            .zip(line.split(','))
            .filter_map(|(h, c)| c.parse::<f64>().ok().map(|x| (h.to_string(), x)))
            .collect()
    };
    let values: Vec<(String, f64)> = values.into_iter().filter(|(n, _)| is_param(n)).collect();
    if values.is_empty() {
        return Err(usage(format!(
            "--design {spec}: no parameter of this FMU is named in {file}"
        )));
    }
    let label = if file.ends_with(".json") {
        which.to_string()
    } else {
        format!("row {which}")
    };
    Ok((label, values))
}

pub fn simulate(a: SimulateArgs) -> Result<()> {
    if !(a.step > 0.0) || !a.step.is_finite() {
        return Err(usage(format!("--step must be positive, got {}", a.step)));
    }
    let src = open_fmu(a.fmu.as_deref())?;
    let fmu = &src.fmu;
    let md = &fmu.description;
    let mut assignments = Vec::new();
    let mut stop = md.default_experiment.stop_time.unwrap_or(1.0);
    if src.bundled || md.variable("road.profile").is_ok() {
        check_scenario(&a.scenario)?;
        let sc = spec::paper_scenario(&a.scenario).expect("checked");
        stop = sc.stop;
        assignments.extend(sc.set.iter().map(|(k, v)| (k.clone(), v.as_f64())));
    }
    let scenario_assignments = assignments.clone();
    let design = a
        .design
        .as_deref()
        .map(|d| parse_design(fmu, d))
        .transpose()?;
    if let Some((_, values)) = &design {
        let as_set: Vec<String> = values.iter().map(|(n, v)| format!("{n}={v}")).collect();
        assignments.extend(parse_assignments(fmu, &as_set)?);
    }
    assignments.extend(parse_assignments(fmu, &a.set)?);
    let stop = a.stop.unwrap_or(stop);
    let start = md.default_experiment.start_time.unwrap_or(0.0);
    if !(stop > start) {
        return Err(usage(format!(
            "--stop {stop} must be after the start time {start}"
        )));
    }
    create_dir(&a.out)?;
    let outputs: Vec<_> = md
        .outputs()
        .filter(|v| matches!(v.var_type, VarType::Real | VarType::Integer))
        .cloned()
        .collect();
    let (rows, failure) = run_once(fmu, &outputs, start, stop, a.step, &assignments)?;
    // With a design on the bundled FMU, set0 runs too, for the overlay.
    let overlay = match (&design, src.bundled) {
        (Some(_), true) => {
            Some(run_once(fmu, &outputs, start, stop, a.step, &scenario_assignments)?.0)
        }
        _ => None,
    };
    let mut header = vec!["time".to_string()];
    header.extend(outputs.iter().map(|v| v.name.clone()));
    let text_rows: Vec<Vec<String>> = rows
        .iter()
        .map(|r| r.iter().map(|v| num(*v)).collect())
        .collect();
    report::write_csv(&a.out.join("timeseries.csv"), &header, &text_rows).map_err(out_err)?;
    let col = |name: &str| header.iter().position(|h| h == name);
    let mut html = Html::new(&format!("{} — {} scenario", md.model_name, a.scenario));
    let primary = design.as_ref().map(|(l, _)| l.clone());
    if let Some(set0) = &overlay {
        let text: Vec<Vec<String>> = set0
            .iter()
            .map(|r| r.iter().map(|v| num(*v)).collect())
            .collect();
        report::write_csv(&a.out.join("timeseries-set0.csv"), &header, &text).map_err(out_err)?;
    }
    for (stem, title, ylabel, names, scale) in plot::TIME_PLOTS {
        let mut series: Vec<Series> = Vec::new();
        for (label, data) in std::iter::once((primary.clone(), &rows))
            .chain(overlay.iter().map(|o| (Some("set0".to_string()), o)))
        {
            for n in names.iter() {
                if let Some(c) = col(n) {
                    series.push(Series {
                        label: match &label {
                            Some(l) => format!("{n} ({l})"),
                            None => n.to_string(),
                        },
                        points: data.iter().map(|r| (r[0], r[c] * scale)).collect(),
                    });
                }
            }
        }
        if series.is_empty() {
            continue;
        }
        let stem_path = a.out.join(stem);
        plot::lines(&stem_path, title, "time [s]", ylabel, &series).map_err(out_err)?;
        html.svg(&stem_path.with_extension("svg"));
    }
    let last = rows.last().cloned().unwrap_or_default();
    let mut obj_rows = Vec::new();
    for (k, v) in outputs.iter().enumerate() {
        if v.name.starts_with("objective.") {
            let val = last[k + 1];
            println!(
                "{:<24} {:>14} {}",
                v.name,
                num(val),
                v.unit.clone().unwrap_or_default()
            );
            obj_rows.push(vec![
                v.name.clone(),
                num(val),
                v.unit.clone().unwrap_or_default(),
            ]);
        }
    }
    html.heading("Objectives at the stop time");
    html.table(&["output".into(), "value".into(), "unit".into()], &obj_rows);
    html.write(&a.out.join("report.html")).map_err(out_err)?;
    eprintln!(
        "wrote {} rows to {}",
        rows.len(),
        a.out.join("timeseries.csv").display()
    );
    match failure {
        Some(e) => Err(e),
        None => Ok(()),
    }
}

/// One simulation: the rows (time, then every output) up to the stop time or the failure.
type Run = (Vec<Vec<f64>>, Option<anyhow::Error>);

fn run_once(
    fmu: &Fmu,
    outputs: &[orca_optimiser::fmu::ScalarVariable],
    start: f64,
    stop: f64,
    step: f64,
    assignments: &[(String, f64)],
) -> Result<Run> {
    let md = &fmu.description;
    let mut inst = fmu.instantiate("orca-opt simulate", false)?;
    inst.setup_experiment(None, start, Some(stop))?;
    for (name, x) in assignments {
        let v = md.variable(name)?;
        match v.var_type {
            VarType::Real => inst.set_real(&[v.value_reference], &[*x])?,
            VarType::Integer => inst.set_integer(&[v.value_reference], &[*x as i32])?,
            _ => inst.set_boolean(&[v.value_reference], &[i32::from(*x != 0.0)])?,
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
    let n = ((stop - start) / step - 1e-9).ceil().max(1.0) as u64;
    let mut t = start;
    let mut failure = None;
    for k in 1..=n {
        let next = if k == n {
            stop
        } else {
            start + k as f64 * step
        };
        if let Err(e) = inst.do_step(t, next - t) {
            let at = inst.last_successful_time();
            failure = Some(
                anyhow::Error::new(e)
                    .context(format!("the simulation stopped at t = {}", at.unwrap_or(t))),
            );
            break;
        }
        t = next;
        sample(&mut inst, t)?;
    }
    Ok((rows, failure))
}

//! `orca-opt simulate`: one scenario, its time series, plots and objectives.

use super::{check_scenario, free_folder, parse_seconds};
use anyhow::Result;
use clap::Args;
use orca_optimiser::error::usage;
use orca_optimiser::orca::paper;
use orca_optimiser::source::open_fmu;
use orca_optimiser::ssp::sets::{assignments, is_parameter_set, read_parameter_set};
use std::path::{Path, PathBuf};

mod designs;
use designs::reproduce;
use orca_optimiser::simulation::{parse_assignments, write_runs, RunSpec, Shown};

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
        let from_archive = match (&a.fmu, &temp) {
            (None, Some(t)) => Some(t.shown.clone()),
            _ => None,
        };
        if a.fmu.is_none() {
            a.fmu = temp.as_ref().map(|t| t.path.clone());
        }
        _ssp_fmu = temp;
        // A bad FMU inside the archive is the archive's fault, not the temporary copy's.
        let src = open_fmu(a.fmu.as_deref()).map_err(|e| match &from_archive {
            Some(shown) => e.context(format!("{shown}: the archive's FMU cannot be used")),
            None => e,
        })?;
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
    write_runs(
        fmu,
        &shown,
        &a.out,
        &runs,
        (start, stop, step),
        &mut |_| {},
        &mut |line| eprintln!("{line}"),
    )
}

//! Designs from earlier results for `simulate`: a row of a CSV, a named setup, an SSP
//! parameter set, or a whole run reproduced against what it stored, bit for bit.

use super::SimulateArgs;
use anyhow::Result;
use orca_optimiser::designs::{designs_run, read_design, same_bits, StoredDesign};
use orca_optimiser::error::{out_err, usage};
use orca_optimiser::files::create_dir;
use orca_optimiser::problem::fmu_problem::FmuProblem;
use orca_optimiser::problem::spec::{self};
use orca_optimiser::problem::Problem;
use orca_optimiser::report::{self, num};
use orca_optimiser::simulation::{parse_assignments, slug, write_runs, RunSpec, Shown};

/// `simulate --design`: the designs on the car of the run that found them (its run record:
/// FMU, fixed values, scenarios, step), the stored objectives reproduced as the run computed
/// them, and each scenario's time series against set0.
pub(super) fn reproduce(a: &SimulateArgs) -> Result<()> {
    let (src, rec) = designs_run(&a.design, a.fmu.as_deref())?;
    let fmu = &src.fmu;
    let md = &fmu.description;
    let car = src.bundled || md.variable("road.profile").is_ok();
    let mut problem_spec = rec.problem.clone();
    let objectives: Vec<String> = problem_spec
        .objective
        .iter()
        .map(|o| o.name.clone())
        .collect();
    let chosen: Vec<usize> = match &a.scenario {
        None => (0..problem_spec.scenario.len()).collect(),
        Some(name) => match problem_spec.scenario.iter().position(|s| &s.name == name) {
            Some(k) => vec![k],
            None => {
                let names: Vec<&str> = problem_spec
                    .scenario
                    .iter()
                    .map(|s| s.name.as_str())
                    .collect();
                return Err(usage(format!(
                    "--scenario {name}: the run's scenarios are {}",
                    names.join(", ")
                )));
            }
        },
    };
    // --set changes the car: a design variable's value, or a setting in every scenario.
    let (extra, texts) = parse_assignments(fmu, &a.set)?;
    let mut overrides: Vec<(usize, f64)> = Vec::new();
    for (name, x) in &extra {
        match problem_spec.design.iter().position(|d| &d.name == name) {
            Some(k) => overrides.push((k, *x)),
            None => problem_spec
                .scenario
                .iter_mut()
                .for_each(|s| drop(s.set.insert(name.clone(), spec::SetValue::Real(*x)))),
        }
    }
    for (name, t) in &texts {
        problem_spec
            .scenario
            .iter_mut()
            .for_each(|s| drop(s.set.insert(name.clone(), spec::SetValue::Text(t.clone()))));
    }
    let mut problem = FmuProblem::new(fmu.clone(), problem_spec.clone())
        .map_err(|e| usage(format!("the run record's problem: {e:#}")))?;
    let raw_names = problem.raw_names();
    let mut designs = Vec::new();
    for d in &a.design {
        let sd = read_design(d, &objectives, &raw_names)?;
        let mut x = Vec::new();
        for v in &problem_spec.design {
            x.push(*sd.values.get(&v.name).ok_or_else(|| {
                usage(format!(
                    "--design {d}: the file gives no value of {}, a design variable of its run",
                    v.name
                ))
            })?);
        }
        for (k, v) in &overrides {
            x[*k] = *v;
        }
        if designs
            .iter()
            .any(|(o, _): &(StoredDesign, _)| o.label == sd.label)
        {
            return Err(usage(format!("--design: {} is given twice", sd.label)));
        }
        designs.push((sd, x));
    }
    // The objectives as the run computed them: set0 first (the normaliser), then each design.
    problem
        .normalise_by_baseline()
        .map_err(|e| anyhow::anyhow!("set0 on the run's car: {e:#}"))?;
    let mut worker = problem.make_worker()?;
    let changed = !a.set.is_empty();
    let mut rows = Vec::new();
    let mut differ = Vec::new();
    println!(
        "reproducing on the run's car: {} (GUID {}), {} scenario(s), {} fixed value(s){}",
        md.model_name,
        md.guid,
        problem_spec.scenario.len(),
        problem_spec.fixed.len(),
        if changed { ", changed by --set" } else { "" }
    );
    for (sd, x) in &designs {
        let ev = problem.evaluate(&mut worker, x);
        if let Some(why) = &ev.failure {
            eprintln!("warning: {}: the simulation failed: {why}", sd.label);
        }
        let names = objectives.iter().chain(&raw_names);
        let stored = sd.stored_w.iter().chain(&sd.stored_raw);
        let got = ev.objectives.iter().chain(&ev.raw);
        for ((n, s), g) in names.zip(stored).zip(got) {
            let equal = same_bits(*s, *g);
            println!(
                "  {:<8} {:<24} {:>22}  stored {:>22}  {}",
                sd.label,
                n,
                num(*g),
                num(*s),
                if changed {
                    "(changed car)"
                } else if equal {
                    "equal"
                } else {
                    "DIFFERS"
                }
            );
            if !equal && !changed {
                differ.push(format!(
                    "{} {n}: {} against the stored {}",
                    sd.label,
                    num(*g),
                    num(*s)
                ));
            }
            rows.push(vec![
                sd.label.clone(),
                n.clone(),
                num(*s),
                num(*g),
                equal.to_string(),
            ]);
        }
    }
    if changed {
        println!("  --set changed the car: the stored values are shown for reference only");
    } else if differ.is_empty() {
        println!("  every stored objective and raw value is reproduced bit for bit");
    } else {
        for d in &differ {
            eprintln!(
                "warning: not reproduced: {d} (has the FMU or orca-opt changed since the run?)"
            );
        }
    }
    create_dir(&a.out)?;
    let table_header: Vec<String> = ["design", "quantity", "stored", "reproduced", "equal"]
        .iter()
        .map(|s| s.to_string())
        .collect();
    report::write_csv(&a.out.join("reproduction.csv"), &table_header, &rows).map_err(out_err)?;
    // Each scenario's time series: the designs and set0 with the run's settings.
    let number = |v: &spec::SetValue| v.as_text().is_none().then(|| v.as_f64());
    for &k in &chosen {
        let sc = &problem_spec.scenario[k];
        let mut base_set: Vec<(String, f64)> = Vec::new();
        let mut base_texts: Vec<(String, String)> = Vec::new();
        for (n, v) in problem_spec.fixed.iter().chain(&sc.set) {
            match v.as_text() {
                Some(t) => base_texts.push((n.clone(), t.to_string())),
                None => base_set.push((n.clone(), number(v).unwrap_or(f64::NAN))),
            }
        }
        let with_design = |x: &[f64]| -> Vec<(String, f64)> {
            let mut s = base_set.clone();
            s.extend(
                problem_spec
                    .design
                    .iter()
                    .map(|d| d.name.clone())
                    .zip(x.iter().copied()),
            );
            s
        };
        let mut runs: Vec<RunSpec> = designs
            .iter()
            .map(|(sd, x)| RunSpec {
                label: Some(sd.label.clone()),
                assignments: with_design(x),
                texts: base_texts.clone(),
            })
            .collect();
        if car && !designs.iter().any(|(sd, _)| sd.label == "set0") {
            runs.push(RunSpec {
                label: Some("set0".into()),
                assignments: with_design(&problem.baseline_design()),
                texts: base_texts.clone(),
            });
        }
        let step = a.step.or(sc.step).unwrap_or(if car {
            1e-3
        } else {
            md.default_experiment.step_size.unwrap_or(1e-3)
        });
        let stop = a.stop.unwrap_or(sc.stop);
        if !(stop > sc.start) {
            return Err(usage(format!(
                "--stop {stop} must be after scenario {}'s start time {}",
                sc.name, sc.start
            )));
        }
        let out = if chosen.len() == 1 {
            a.out.clone()
        } else {
            a.out.join(slug(&sc.name))
        };
        let list: Vec<&str> = designs.iter().map(|(sd, _)| sd.spec.as_str()).collect();
        let shown = Shown {
            car,
            title: format!("{} — scenario {} of the run", md.model_name, sc.name),
            notes: vec![format!(
                "{} on the car of the run that found {} (its run record: {}, GUID {}, {} fixed value(s), scenario {}{}). The objectives in 'Reproduction' are computed as the run computed them; the time series are sampled every {} s.",
                if designs.len() == 1 { "The design" } else { "The designs" },
                if list.len() == 1 { "it" } else { "them" },
                md.model_name,
                md.guid,
                problem_spec.fixed.len(),
                sc.name,
                if changed { ", changed by --set" } else { "" },
                num(step)
            ), format!("Designs: {}.", list.join(", "))],
        };
        let table_rows = rows.clone();
        let th = table_header.clone();
        write_runs(
            fmu,
            &shown,
            &out,
            &runs,
            (sc.start, stop, step),
            &mut |page| {
                page.heading("Reproduction of the stored objectives");
                page.table(&th, &table_rows);
            },
            &mut |line| eprintln!("{line}"),
        )?;
    }
    Ok(())
}

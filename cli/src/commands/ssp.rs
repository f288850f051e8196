//! `orca-opt export-ssp` and SSV in: a run's designs as an SSP 1.0 archive that other tools
//! load (libcosim, OMSimulator, Dymola...), and parameter sets from `.ssv` files or `.ssp`
//! archives as designs for `simulate`.

use anyhow::Result;
use clap::Args;
use orca_optimiser::designs::{designs_run, read_design};
use orca_optimiser::error::{out_err, usage};
use orca_optimiser::files::create_dir;
use orca_optimiser::problem::fmu_problem::FmuProblem;
use orca_optimiser::problem::Problem;
use orca_optimiser::ssp;
use orca_optimiser::ssp::archive::build_ssp;
use orca_optimiser::ssp::sets::file_label;
use std::path::PathBuf;

#[derive(Args, Clone, Debug)]
pub struct ExportSspArgs {
    /// A design, FILE:SET (summary.json) or FILE:ROW (pareto.csv, archive.csv); repeatable.
    /// The first is bound as the default parameter set; set0 is always included.
    #[arg(long, required = true)]
    design: Vec<String>,
    /// The FMU (default: the one the designs' run simulated).
    #[arg(long)]
    fmu: Option<PathBuf>,
    /// The archive to write.
    #[arg(long, default_value = "out/setups.ssp")]
    out: PathBuf,
    /// Overwrite an existing archive (without it, one is never overwritten).
    #[arg(long)]
    force: bool,
}

pub fn export_ssp(a: &ExportSspArgs) -> Result<()> {
    if !a.force && std::fs::symlink_metadata(&a.out).is_ok() {
        return Err(usage(format!(
            "--out {}: it exists; give --force to overwrite it, or another --out",
            a.out.display()
        )));
    }
    let (src, rec) = designs_run(&a.design, a.fmu.as_deref())?;
    let spec = rec.problem.clone();
    let problem =
        FmuProblem::new(src.fmu.clone(), spec.clone()).map_err(|e| usage(format!("{e:#}")))?;
    let objectives: Vec<String> = spec.objective.iter().map(|o| o.name.clone()).collect();
    let raw_names = problem.raw_names();
    let mut sets: Vec<(String, Vec<f64>)> = Vec::new();
    for d in &a.design {
        let sd = read_design(d, &objectives, &raw_names)?;
        let x: Vec<f64> = spec
            .design
            .iter()
            .map(|v| {
                sd.values.get(&v.name).copied().ok_or_else(|| {
                    usage(format!(
                        "--design {d}: no value of the design variable {}",
                        v.name
                    ))
                })
            })
            .collect::<Result<_>>()?;
        let label = file_label(&sd.label);
        if sets.iter().any(|(l, _)| *l == label) {
            return Err(usage(format!(
                "--design {d}: a design labelled {label} is given twice"
            )));
        }
        sets.push((label, x));
    }
    if !sets.iter().any(|(l, _)| l == "set0") {
        sets.push(("set0".into(), problem.baseline_design()));
    }
    let (ssd, files) = build_ssp(&src.fmu, &src.path, &spec, &sets)?;
    if let Some(parent) = a.out.parent().filter(|p| !p.as_os_str().is_empty()) {
        create_dir(parent)?;
    }
    ssp::write_ssp(&a.out, &ssd, &files).map_err(out_err)?;
    println!(
        "wrote {} ({} parameter sets: {}; the default is {}; the FMU {})",
        a.out.display(),
        sets.len(),
        sets.iter()
            .map(|(l, _)| l.as_str())
            .collect::<Vec<_>>()
            .join(", "),
        sets[0].0,
        files[0].0
    );
    Ok(())
}

//! `orca-opt info`: what an FMU offers, as a user needs it before writing a problem file:
//! model, FMI version, GUID, platforms, default experiment, and every variable with its
//! causality, variability, type, start, bounds, units and description.

use anyhow::Result;
use clap::Args;
use orca_optimiser::fmu::VarType;
use orca_optimiser::report::num;
use orca_optimiser::source::open_fmu;
use serde_json::json;
use std::path::{Path, PathBuf};

#[derive(Args)]
pub struct InfoArgs {
    /// FMU to describe (default: the bundled OrcaRallyCar).
    #[arg(long)]
    fmu: Option<PathBuf>,
    /// Print JSON instead of a table.
    #[arg(long)]
    json: bool,
}

fn platforms(dir: &Path) -> Vec<String> {
    let mut out: Vec<String> = std::fs::read_dir(dir.join("binaries"))
        .map(|rd| {
            rd.filter_map(|e| e.ok())
                .filter(|e| e.path().is_dir())
                .map(|e| e.file_name().to_string_lossy().into_owned())
                .collect()
        })
        .unwrap_or_default();
    out.sort();
    out
}

pub fn info(a: InfoArgs) -> Result<()> {
    let src = open_fmu(a.fmu.as_deref())?;
    let md = &src.fmu.description;
    let de = &md.default_experiment;
    let opt = |v: Option<f64>| v.map(num).unwrap_or_else(|| "-".into());
    let ty = |t: VarType| t.name(md.version);
    let mut interfaces = vec!["CoSimulation"];
    if md.model_exchange.is_some() {
        interfaces.push("ModelExchange");
    }
    let platforms = platforms(&src.fmu.unpacked.dir);
    if a.json {
        let vars: Vec<serde_json::Value> = md
            .variables
            .iter()
            .map(|v| {
                json!({
                    "name": v.name, "value_reference": v.value_reference, "type": ty(v.var_type),
                    "causality": v.causality.as_str(), "variability": v.variability.as_str(), "start": v.start,
                    "min": v.min, "max": v.max, "unit": v.unit, "display_unit": v.display_unit,
                    "description": v.description,
                })
            })
            .collect();
        let doc = json!({
            "model_name": md.model_name, "description": md.description, "fmi_version": md.fmi_version,
            "guid": md.guid, "model_identifier": md.model_identifier, "generation_tool": md.generation_tool,
            "interfaces": interfaces, "platforms": platforms,
            "default_experiment": { "start_time": de.start_time, "stop_time": de.stop_time, "tolerance": de.tolerance, "step_size": de.step_size },
            "variables": vars,
        });
        println!("{}", serde_json::to_string_pretty(&doc)?);
        return Ok(());
    }
    println!(
        "model            {} ({})",
        md.model_name, md.model_identifier
    );
    if !md.description.is_empty() {
        println!("description      {}", md.description);
    }
    println!(
        "FMI version      {} ({})",
        md.fmi_version,
        interfaces.join(", ")
    );
    println!("GUID             {}", md.guid);
    println!("platforms        {}", platforms.join(", "));
    println!(
        "default run      start {} s, stop {} s, tolerance {}, step {} s",
        opt(de.start_time),
        opt(de.stop_time),
        opt(de.tolerance),
        opt(de.step_size)
    );
    println!("variables        {}", md.variables.len());
    println!();
    println!(
        "{:<34} {:<20} {:<11} {:<8} {:>12} {:>10} {:>10} {:<7} {:<7} description",
        "name", "causality", "variability", "type", "start", "min", "max", "unit", "display"
    );
    for v in &md.variables {
        println!(
            "{:<34} {:<20} {:<11} {:<8} {:>12} {:>10} {:>10} {:<7} {:<7} {}",
            v.name,
            v.causality,
            v.variability,
            ty(v.var_type),
            opt(v.start),
            opt(v.min),
            opt(v.max),
            v.unit.as_deref().unwrap_or("-"),
            v.display_unit.as_deref().unwrap_or("-"),
            v.description
        );
    }
    Ok(())
}

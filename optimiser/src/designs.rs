//! Designs from earlier results: a row of pareto.csv or archive.csv, or a named setup of
//! summary.json, with the objectives stored for it; and the run they come from (its run
//! record and its FMU, refused when the FMU is another build).

use crate::error::usage;
use crate::record::RunRecord;
use crate::source::{open_fmu, FmuSource};
use anyhow::Result;
use std::collections::BTreeMap;
use std::path::Path;

/// One design from an earlier result, `FILE:ROW|FILE:SET`: its label, every numeric value the file gives it by
/// column (or key) name, and the objectives and raw values stored for it.
pub struct StoredDesign {
    pub spec: String,
    pub label: String,
    pub values: BTreeMap<String, f64>,
    pub stored_w: Vec<f64>,
    pub stored_raw: Vec<f64>,
}

/// Reads `--design SPEC` against the objective and raw names of its run.
pub fn read_design(
    spec: &str,
    objectives: &[String],
    raw_names: &[String],
) -> Result<StoredDesign> {
    let Some((file, which)) = spec.rsplit_once(':') else {
        return Err(usage(format!(
            "--design {spec}: expected FILE:ROW (pareto.csv, archive.csv) or FILE:SET (summary.json)"
        )));
    };
    let text = crate::input::read_text(
        Path::new(file),
        &format!("--design {file}"),
        crate::input::max_input(),
    )
    .map_err(usage)?;
    let name = Path::new(file)
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    if file.ends_with(".json") {
        let doc: serde_json::Value = serde_json::from_str(&text)
            .map_err(|e| usage(format!("--design: {file} is not JSON: {e}")))?;
        let entry = &doc[which];
        let design = entry["design"].as_object().ok_or_else(|| {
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
        let list = |key: &str| -> Vec<f64> {
            entry[key]
                .as_array()
                .map(|a| a.iter().map(|v| v.as_f64().unwrap_or(f64::NAN)).collect())
                .unwrap_or_default()
        };
        return Ok(StoredDesign {
            spec: spec.to_string(),
            label: which.to_string(),
            values: design
                .iter()
                .filter_map(|(k, v)| v.as_f64().map(|x| (k.clone(), x)))
                .collect(),
            stored_w: list("w"),
            stored_raw: list("raw"),
        });
    }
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
    let values: BTreeMap<String, f64> = header
        .iter()
        .zip(line.split(','))
        .filter_map(|(h, c)| c.parse::<f64>().ok().map(|x| (h.to_string(), x)))
        .collect();
    let pick = |names: &[String]| -> Vec<f64> {
        names
            .iter()
            .map(|n| values.get(n).copied().unwrap_or(f64::NAN))
            .collect()
    };
    Ok(StoredDesign {
        spec: spec.to_string(),
        label: if name == "pareto.csv" {
            format!("row {which}")
        } else {
            format!("{} row {which}", name.trim_end_matches(".csv"))
        },
        stored_w: pick(objectives),
        stored_raw: pick(raw_names),
        values,
    })
}

/// Two values are the same result: equal bits, or both NaN.
pub fn same_bits(a: f64, b: f64) -> bool {
    a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan())
}

/// The run the designs `designs` (FILE:ROW or FILE:SET) come from, and its FMU: the run
/// record beside their files (one run for all), the FMU it names (or `fmu`), refused when
/// its GUID is not the run's.
pub fn designs_run(designs: &[String], fmu: Option<&Path>) -> Result<(FmuSource, RunRecord)> {
    designs_runs(designs, fmu, |a, b| a == b)
}

/// As [`designs_run`], with `same` telling which run records count as one run.
pub fn designs_runs(
    designs: &[String],
    fmu: Option<&Path>,
    same: fn(&RunRecord, &RunRecord) -> bool,
) -> Result<(FmuSource, RunRecord)> {
    // The run record beside every design file: one run, one car.
    let mut record: Option<(String, RunRecord)> = None;
    for d in designs {
        let file = d.rsplit_once(':').map(|(f, _)| f).ok_or_else(|| {
            usage(format!(
                "--design {d}: expected FILE:ROW (pareto.csv, archive.csv) or FILE:SET (summary.json)"
            ))
        })?;
        match std::fs::metadata(file) {
            Err(_) => {
                return Err(usage(format!("--design: cannot read {file}: no such file")));
            }
            Ok(m) if !m.is_file() => {
                crate::input::open_regular(Path::new(file), &format!("--design {file}"))
                    .map_err(usage)?;
            }
            Ok(_) => {}
        }
        let rec =
            RunRecord::beside(Path::new(file)).map_err(|e| usage(format!("--design {d}: {e}")))?;
        match &record {
            Some((first, r)) if !same(r, &rec) => {
                return Err(usage(format!(
                    "--design {d} comes from another run than --design {first} (their run records differ): simulate the designs of different runs separately"
                )))
            }
            Some(_) => {}
            None => record = Some((d.clone(), rec)),
        }
    }
    let (_, rec) = record.expect("at least one --design");
    let src = match (fmu, &rec.fmu.path) {
        (Some(p), _) => open_fmu(Some(p))?,
        (None, _) if rec.fmu.bundled => open_fmu(None)?,
        (None, Some(p)) => {
            if !Path::new(p).is_file() {
                return Err(usage(format!(
                    "the run simulated the FMU {p}, which does not exist any more: give it with --fmu"
                )));
            }
            open_fmu(Some(Path::new(p)))?
        }
        (None, None) => {
            return Err(usage(
                "the run record names neither the bundled FMU nor an FMU file",
            ))
        }
    };
    let fmu = &src.fmu;
    let md = &fmu.description;
    if md.guid != rec.fmu.guid {
        return Err(usage(format!(
            "the run simulated {} with GUID {}; this FMU ({}) has GUID {}: it is another model or another build, so the run's designs would be simulated on another car",
            rec.fmu.model_name,
            rec.fmu.guid,
            if src.bundled { "the bundled one".to_string() } else { src.path.display().to_string() },
            md.guid
        )));
    }
    Ok((src, rec))
}

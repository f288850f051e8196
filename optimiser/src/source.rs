//! Where a run's inputs come from: the FMU (a file, or the bundled car) and the problem
//! file, read, checked and resolved with the data files it names before anything runs.

use crate::error::usage;
use crate::fmu::{Causality, Fmu, VarType};
use crate::orca::embedded;
use crate::problem::spec::{self, ProblemSpec};
use crate::record::{FmuRef, RunRecord};
use anyhow::{Context, Result};
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// The FMU to drive: a file given with --fmu, or the bundled one.
pub struct FmuSource {
    _temp: Option<embedded::tempfile_path::TempFmu>,
    /// Where the .fmu file is (worker processes open it themselves).
    pub path: PathBuf,
    pub fmu: Arc<Fmu>,
    pub bundled: bool,
}

impl FmuSource {
    /// The record of a run of `spec` on `src`'s FMU (`run.json`).
    pub fn record(&self, spec: &ProblemSpec) -> RunRecord {
        let src = self;
        let md = &src.fmu.description;
        RunRecord::new(
            FmuRef {
                bundled: src.bundled,
                path: (!src.bundled).then(|| {
                    std::fs::canonicalize(&src.path)
                        .unwrap_or_else(|_| src.path.clone())
                        .display()
                        .to_string()
                }),
                guid: md.guid.clone(),
                model_name: md.model_name.clone(),
                fmi_version: md.fmi_version.clone(),
            },
            spec.clone(),
        )
    }
}

/// Opens the FMU file `path`, or the bundled car without one (unpacked into a private
/// temporary folder that lives as long as the source).
///
/// ```
/// let car = orca_optimiser::source::open_fmu(None).unwrap();
/// assert!(car.bundled && car.path.is_file());
/// assert_eq!(car.fmu.description.model_name, "OrcaRallyCar");
/// let again = orca_optimiser::source::open_fmu(Some(&car.path)).unwrap();
/// assert!(!again.bundled);
/// let spec = orca_optimiser::orca::paper::paper_problem("hopa", 1).unwrap();
/// assert_eq!(again.record(&spec).fmu.guid, car.fmu.description.guid);
/// assert!(orca_optimiser::source::open_fmu(Some(std::path::Path::new("no.fmu"))).is_err());
/// ```
pub fn open_fmu(path: Option<&Path>) -> Result<FmuSource> {
    match path {
        Some(p) => {
            if !p.exists() {
                return Err(usage(format!("FMU file {} does not exist", p.display())));
            }
            // The importer's errors name the file and the cause in one line.
            let fmu = crate::fmu::open(p)?;
            Ok(FmuSource {
                _temp: None,
                path: p.to_path_buf(),
                fmu: Arc::new(fmu),
                bundled: false,
            })
        }
        None => {
            let temp = embedded::temporary_fmu().context("unpacking the bundled FMU")?;
            let fmu = crate::fmu::open(temp.path()).context("opening the bundled FMU")?;
            Ok(FmuSource {
                path: temp.path().to_path_buf(),
                _temp: Some(temp),
                fmu: Arc::new(fmu),
                bundled: true,
            })
        }
    }
}

/// The String parameters of `md` that name data files which must exist: every String
/// parameter of the car model (its damper tables and road file).
///
/// ```
/// let car = orca_optimiser::source::open_fmu(None).unwrap();
/// let is_file = orca_optimiser::source::file_parameters(&car.fmu.description);
/// assert!(is_file("damper.front.table") && !is_file("damper.front.d1"));
/// ```
pub fn file_parameters(md: &crate::fmu::ModelDescription) -> impl Fn(&str) -> bool + '_ {
    let car = md.variable("road.profile").is_ok() && md.model_name == "OrcaRallyCar";
    move |name: &str| {
        car && md
            .variable(name)
            .is_ok_and(|v| v.var_type == VarType::String && v.causality == Causality::Parameter)
    }
}

/// Reads, checks and resolves a problem file: its TOML, its structure, and the data files it
/// names (read from the problem file's folder, each checked now). Errors name the file.
///
/// ```
/// let car = orca_optimiser::source::open_fmu(None).unwrap();
/// let md = &car.fmu.description;
/// let spec = orca_optimiser::source::read_problem_file(std::path::Path::new("examples/two-bumps.toml"), md).unwrap();
/// assert_eq!(spec.scenario.len(), 2);
/// let e = orca_optimiser::source::read_problem_file(std::path::Path::new("examples/none.toml"), md).unwrap_err();
/// assert!(e.to_string().contains("examples/none.toml"), "{e}");
/// ```
pub fn read_problem_file(path: &Path, md: &crate::fmu::ModelDescription) -> Result<ProblemSpec> {
    let at = |e: String| usage(format!("problem file {}: {e}", path.display()));
    let text = crate::input::read_text(
        path,
        &format!("cannot read problem file {}", path.display()),
        crate::input::max_input(),
    )
    .map_err(usage)?;
    // `baseline_from` and `fixed_from` name .ssv parameter sets (SSP): the design
    // variables' baselines, and fixed values for what the set holds besides them.
    let mut table: toml::Table =
        toml::from_str(&text).map_err(|e| at(crate::input::clip(&e.to_string())))?;
    let folder = path.parent().unwrap_or(Path::new("."));
    let mut take = |key: &str| -> Result<Option<(String, crate::ssp::ParameterSet)>> {
        let Some(v) = table.remove(key) else {
            return Ok(None);
        };
        let file = v
            .as_str()
            .ok_or_else(|| at(format!("{key} must be the name of an .ssv file")))?
            .to_string();
        let full =
            spec::resolve_file(&file, folder, true).map_err(|e| at(format!("{key} = {e}")))?;
        let text = crate::input::read_text(
            Path::new(&full),
            &format!("{key} = \"{file}\""),
            crate::input::max_input(),
        )
        .map_err(at)?;
        let set = crate::ssp::parse_ssv(&text, &file).map_err(at)?;
        crate::ssp::sets::assignments(&set, md, &file).map_err(|e| at(format!("{key}: {e:#}")))?;
        Ok(Some((file, set)))
    };
    let baseline_from = take("baseline_from")?;
    let fixed_from = take("fixed_from")?;
    let mut spec: ProblemSpec = toml::Value::Table(table)
        .try_into()
        .map_err(|e: toml::de::Error| at(e.to_string()))?;
    if let Some((_, set)) = &baseline_from {
        for d in spec.design.iter_mut() {
            if let Some(p) = set.parameters.iter().find(|p| p.name == d.name) {
                d.baseline = Some(match &p.value {
                    crate::ssp::Value::Real(x) => *x,
                    crate::ssp::Value::Integer(i) => *i as f64,
                    crate::ssp::Value::Boolean(b) => f64::from(u8::from(*b)),
                    crate::ssp::Value::String(_) => {
                        return Err(at(format!(
                            "baseline_from: design variable {} is a String in the set",
                            d.name
                        )))
                    }
                });
            }
        }
    }
    if let Some((_, set)) = &fixed_from {
        for p in &set.parameters {
            if spec.design.iter().any(|d| d.name == p.name) || spec.fixed.contains_key(&p.name) {
                continue;
            }
            let v = match &p.value {
                crate::ssp::Value::Real(x) => spec::SetValue::Real(*x),
                crate::ssp::Value::Integer(i) => spec::SetValue::Int(*i),
                crate::ssp::Value::Boolean(b) => spec::SetValue::Bool(*b),
                crate::ssp::Value::String(t) => spec::SetValue::Text(t.clone()),
            };
            spec.fixed.insert(p.name.clone(), v);
        }
    }
    spec::validate(&spec).map_err(at)?;
    spec::resolve_files(
        &mut spec,
        path.parent().unwrap_or(Path::new(".")),
        &file_parameters(md),
    )
    .map_err(at)?;
    Ok(spec)
}

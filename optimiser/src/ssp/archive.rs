//! A run's designs as an SSP 1.0 archive: the FMU, one typed parameter set per design
//! (design variables, the run's fixed values, its first scenario's settings, with units from
//! the model description) and the SSD that binds them, the first set the default.

use super::{ssd, ssv, unit_definitions, Parameter, ParameterSet, Value};
use crate::fmu::{Fmu, VarType};
use crate::problem::spec::{ProblemSpec, SetValue};
use crate::ssp::sets::file_label;
use anyhow::{Context, Result};
use std::path::Path;

/// The parameter set of a design: its design variables, the run's fixed values and its
/// first scenario's settings, typed and with units from the model description.
pub fn parameter_set(
    md: &crate::fmu::ModelDescription,
    name: &str,
    values: &[(String, SetValue)],
) -> Result<ParameterSet> {
    let mut parameters = Vec::new();
    for (n, v) in values {
        let var = md.variable(n)?;
        let value = match (var.var_type, v) {
            (VarType::String, SetValue::Text(t)) => Value::String(t.clone()),
            (VarType::Boolean, v) => Value::Boolean(v.as_f64() != 0.0),
            (VarType::Integer, v) => Value::Integer(v.as_f64().round() as i64),
            (_, v) => Value::Real(v.as_f64()),
        };
        let unit = matches!(value, Value::Real(_))
            .then(|| var.unit.clone())
            .flatten();
        parameters.push(Parameter {
            name: n.clone(),
            value,
            unit,
        });
    }
    Ok(ParameterSet {
        name: name.to_string(),
        parameters,
    })
}

/// The files of an archive besides its SSD: (path in the archive, bytes).
pub type ArchiveFiles = Vec<(String, Vec<u8>)>;

/// The SSD and the files of an archive holding `fmu` (read from `fmu_path`) and one
/// parameter set per `(label, design)`: the design variables of `spec`, its fixed values and
/// its first scenario's settings. The first set is the default binding.
pub fn build_ssp(
    fmu: &Fmu,
    fmu_path: &Path,
    spec: &ProblemSpec,
    sets: &[(String, Vec<f64>)],
) -> Result<(String, ArchiveFiles)> {
    let md = &fmu.description;
    let mut common: Vec<(String, SetValue)> = spec
        .fixed
        .iter()
        .map(|(k, v)| (k.clone(), v.clone()))
        .collect();
    if let Some(sc) = spec.scenario.first() {
        for (k, v) in &sc.set {
            common.retain(|(n, _)| n != k);
            common.push((k.clone(), v.clone()));
        }
    }
    let md_xml =
        std::fs::read_to_string(fmu.unpacked.dir.join("modelDescription.xml")).unwrap_or_default();
    let units = unit_definitions(&md_xml);
    let fmu_name = format!("resources/{}.fmu", md.model_identifier);
    let mut files = vec![(
        fmu_name.clone(),
        std::fs::read(fmu_path).with_context(|| format!("reading {}", fmu_path.display()))?,
    )];
    let mut bindings = Vec::new();
    for (label, x) in sets {
        let mut values: Vec<(String, SetValue)> = spec
            .design
            .iter()
            .zip(x)
            .map(|(d, x)| {
                (
                    d.name.clone(),
                    if d.integer {
                        SetValue::Int(x.round() as i64)
                    } else {
                        SetValue::Real(*x)
                    },
                )
            })
            .collect();
        values.extend(
            common
                .iter()
                .filter(|(n, _)| !spec.design.iter().any(|d| &d.name == n))
                .cloned(),
        );
        let set = parameter_set(md, label, &values)?;
        let file = format!("resources/{}.ssv", file_label(label));
        files.push((file.clone(), ssv(&set, &units).into_bytes()));
        bindings.push(file);
    }
    let experiment = spec
        .scenario
        .first()
        .map_or((0.0, 1.0), |s| (s.start, s.stop));
    let ssd = ssd(
        md,
        &md.model_identifier,
        &fmu_name,
        &bindings,
        &units,
        experiment,
    );
    Ok((ssd, files))
}

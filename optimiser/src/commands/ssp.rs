//! `orca-opt export-ssp` and SSV in: a run's designs as an SSP 1.0 archive that other tools
//! load (libcosim, OMSimulator, Dymola...), and parameter sets from `.ssv` files or `.ssp`
//! archives as designs for `simulate`.

use super::simulate::{designs_run, read_design};
use super::*;
use orca_optimiser::problem::spec::SetValue;
use orca_optimiser::ssp::{self, Parameter, ParameterSet, Value};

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

/// A label as a file name: letters, digits, '-', '_' and '.' kept, anything else '-'.
pub(crate) fn file_label(label: &str) -> String {
    label
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || "-_.".contains(c) {
                c
            } else {
                '-'
            }
        })
        .collect()
}

/// The parameter set of a design: its design variables, the run's fixed values and its
/// first scenario's settings, typed and with units from the model description.
fn parameter_set(
    md: &orca_optimiser::fmu::ModelDescription,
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
pub(crate) type ArchiveFiles = Vec<(String, Vec<u8>)>;

/// The SSD and the files of an archive holding `fmu` (read from `fmu_path`) and one
/// parameter set per `(label, design)`: the design variables of `spec`, its fixed values and
/// its first scenario's settings. The first set is the default binding.
pub(crate) fn build_ssp(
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
    let units = ssp::unit_definitions(&md_xml);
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
        files.push((file.clone(), ssp::ssv(&set, &units).into_bytes()));
        bindings.push(file);
    }
    let experiment = spec
        .scenario
        .first()
        .map_or((0.0, 1.0), |s| (s.start, s.stop));
    let ssd = ssp::ssd(
        md,
        &md.model_identifier,
        &fmu_name,
        &bindings,
        &units,
        experiment,
    );
    Ok((ssd, files))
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

/// Whether `--design` names a parameter set (`FILE.ssv`, `FILE.ssp`, `FILE.ssp:SET`).
pub(crate) fn is_parameter_set(design: &str) -> bool {
    let file = match design.rsplit_once(':') {
        Some((f, _)) if f.ends_with(".ssp") => f,
        _ => design,
    };
    file.ends_with(".ssv") || file.ends_with(".ssp")
}

/// An FMU taken out of an `.ssp` archive into a temporary file, removed when dropped.
/// The FMU of an `.ssp` archive, unpacked into a private temporary folder (a random name,
/// created exclusively, mode 0700, so another user cannot plant a file or a link there),
/// removed with the folder when dropped.
pub(crate) struct TempFmu {
    _dir: tempfile::TempDir,
    pub path: PathBuf,
}

/// Reads the parameter set `design` names: an `.ssv` file, or a set of an `.ssp` archive
/// (`car.ssp:set1` by its name or file name; `car.ssp` alone: the default, the first bound),
/// with the archive's FMU when it is an `.ssp`.
pub(crate) fn read_parameter_set(design: &str) -> Result<(ParameterSet, Option<TempFmu>)> {
    let (file, which) = match design.rsplit_once(':') {
        Some((f, w)) if f.ends_with(".ssp") => (f, Some(w)),
        _ => (design, None),
    };
    if file.ends_with(".ssv") {
        let text = orca_optimiser::input::read_text(
            Path::new(file),
            &format!("--design {file}"),
            orca_optimiser::input::max_input(),
        )
        .map_err(usage)?;
        return Ok((ssp::parse_ssv(&text, file).map_err(usage)?, None));
    }
    let files = ssp::read_ssp(Path::new(file)).map_err(usage)?;
    let ssd_text = String::from_utf8_lossy(&files["SystemStructure.ssd"]).into_owned();
    let components =
        ssp::parse_ssd(&ssd_text, &format!("{file}: SystemStructure.ssd")).map_err(usage)?;
    let c = &components[0];
    let fmu_bytes = files.get(&c.source).ok_or_else(|| {
        usage(format!(
            "{file}: the SSD's component {} names the FMU {}, which the archive does not hold",
            c.name, c.source
        ))
    })?;
    let mut sets = Vec::new();
    for b in &c.bindings {
        let bytes = files.get(b).ok_or_else(|| {
            usage(format!(
                "{file}: the SSD binds the parameter set {b}, which the archive does not hold"
            ))
        })?;
        sets.push((
            b.clone(),
            ssp::parse_ssv(&String::from_utf8_lossy(bytes), &format!("{file}: {b}"))
                .map_err(usage)?,
        ));
    }
    let set = match which {
        None => sets.into_iter().next().map(|(_, s)| s),
        Some(w) => {
            let names: Vec<String> = sets.iter().map(|(_, s)| s.name.clone()).collect();
            let found = sets
                .into_iter()
                .find(|(b, s)| {
                    s.name == w
                        || b.rsplit('/').next().map(|n| n.trim_end_matches(".ssv")) == Some(w)
                })
                .map(|(_, s)| s);
            if found.is_none() {
                return Err(usage(format!(
                    "--design {design}: the archive has no parameter set {w} (it has {})",
                    names.join(", ")
                )));
            }
            found
        }
    }
    .ok_or_else(|| {
        usage(format!(
            "--design {design}: the archive has no parameter set"
        ))
    })?;
    let dir = tempfile::Builder::new()
        .prefix("orca-ssp-")
        .tempdir()
        .map_err(|e| out_err(e.into()))?;
    let name = file_label(c.source.rsplit('/').next().unwrap_or("model.fmu"));
    let path = dir.path().join(if name.trim_matches('.').is_empty() {
        "model.fmu".to_string()
    } else {
        name
    });
    std::fs::OpenOptions::new()
        .write(true)
        .create_new(true)
        .open(&path)
        .and_then(|mut f| std::io::Write::write_all(&mut f, fmu_bytes))
        .map_err(|e| out_err(e.into()))?;
    Ok((set, Some(TempFmu { _dir: dir, path })))
}

/// A Real parameter's value in the FMU variable's own unit: as given when the set names no
/// unit or that unit, converted when it names one of the FMU's display units of it
/// (display = factor x value + offset), refused otherwise, so that 50 km/h is never run as
/// 50 m/s.
fn in_variable_unit(
    x: f64,
    unit: Option<&str>,
    v: &orca_optimiser::fmu::ScalarVariable,
    md: &orca_optimiser::fmu::ModelDescription,
) -> std::result::Result<f64, String> {
    let own = v.unit.as_deref().unwrap_or("");
    match unit {
        None => Ok(x),
        Some(u) if u == own || (own.is_empty() && u == "1") => Ok(x),
        Some(u) => match md.display_units.get(&(own.to_string(), u.to_string())) {
            Some(&(factor, offset)) if factor != 0.0 => {
                let value = (x - offset) / factor;
                if value.is_finite() {
                    Ok(value)
                } else {
                    Err(format!("{x} {u} is not a finite value in {own}"))
                }
            }
            _ => Err(if own.is_empty() {
                format!("the set gives unit \"{u}\", but the variable has none")
            } else {
                format!(
                    "the set gives unit \"{u}\", which is neither the variable's unit {own} nor one of the FMU's display units of it; give the value in {own}"
                )
            }),
        },
    }
}

/// The parameter set as `--set NAME=VALUE` items, each checked against the FMU: the
/// variable must exist and be settable, of the set's type, within its min and max.
pub(crate) fn assignments(
    set: &ParameterSet,
    md: &orca_optimiser::fmu::ModelDescription,
    source: &str,
) -> Result<Vec<String>> {
    let mut out = Vec::new();
    for p in &set.parameters {
        let at = |why: String| usage(format!("{source}: parameter {}: {why}", p.name));
        let v = md
            .variable(&p.name)
            .map_err(|_| at(format!("{} has no such variable", md.model_name)))?;
        if !matches!(v.causality, Causality::Parameter | Causality::Input) {
            return Err(at(format!(
                "the variable has causality {} and cannot be set",
                v.causality
            )));
        }
        let (text, x) = match (&p.value, v.var_type) {
            (Value::Real(x), VarType::Real) => {
                let x = in_variable_unit(*x, p.unit.as_deref(), v, md).map_err(at)?;
                (format!("{x:?}"), Some(x))
            }
            (Value::Integer(i), VarType::Integer) => (i.to_string(), Some(*i as f64)),
            (Value::Boolean(b), VarType::Boolean) => (b.to_string(), None),
            (Value::String(t), VarType::String) => (t.clone(), None),
            (given, ty) => {
                let g = match given {
                    Value::Real(_) => "Real",
                    Value::Integer(_) => "Integer",
                    Value::Boolean(_) => "Boolean",
                    Value::String(_) => "String",
                };
                return Err(at(format!(
                    "the set gives a {g}, the FMU's variable is {ty:?}"
                )));
            }
        };
        if let Some(x) = x {
            let (lo, hi) = (
                v.min.unwrap_or(f64::NEG_INFINITY),
                v.max.unwrap_or(f64::INFINITY),
            );
            if !(x >= lo && x <= hi) {
                return Err(at(format!(
                    "{text} lies outside the variable's range [{lo}, {hi}]"
                )));
            }
        }
        out.push(format!("{}={text}", p.name));
    }
    Ok(out)
}

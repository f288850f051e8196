//! Parameter sets a user brings: an `.ssv` file or a set of an `.ssp` archive (with the
//! archive's FMU), read within the input limits and checked against the FMU they are for,
//! variable by variable (settable, of the set's type, in its unit, within its range).

use super::{parse_ssd, parse_ssv, read_ssp, ParameterSet, Value};
use crate::error::{out_err, usage};
use crate::fmu::{Causality, VarType};
use anyhow::Result;
use std::path::{Path, PathBuf};

/// A label as a file name: letters, digits, '-', '_' and '.' kept, anything else '-'.
pub fn file_label(label: &str) -> String {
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

/// Whether `--design` names a parameter set (`FILE.ssv`, `FILE.ssp`, `FILE.ssp:SET`).
pub fn is_parameter_set(design: &str) -> bool {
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
pub struct TempFmu {
    _dir: tempfile::TempDir,
    pub path: PathBuf,
    /// Where it came from, for messages: `car.ssp: resources/OrcaRallyCar.fmu`.
    pub shown: String,
}

/// Reads the parameter set `design` names: an `.ssv` file, or a set of an `.ssp` archive
/// (`car.ssp:set1` by its name or file name; `car.ssp` alone: the default, the first bound),
/// with the archive's FMU when it is an `.ssp`.
pub fn read_parameter_set(design: &str) -> Result<(ParameterSet, Option<TempFmu>)> {
    let (file, which) = match design.rsplit_once(':') {
        Some((f, w)) if f.ends_with(".ssp") => (f, Some(w)),
        _ => (design, None),
    };
    if file.ends_with(".ssv") {
        let text = crate::input::read_text(
            Path::new(file),
            &format!("--design {file}"),
            crate::input::max_input(),
        )
        .map_err(usage)?;
        return Ok((parse_ssv(&text, file).map_err(usage)?, None));
    }
    let files = read_ssp(Path::new(file)).map_err(usage)?;
    let utf8 = |name: &str, bytes: &[u8]| -> Result<String> {
        String::from_utf8(bytes.to_vec())
            .map(|t| t.trim_start_matches('\u{feff}').to_string())
            .map_err(|e| {
                usage(format!(
                    "{file}: {name}: not UTF-8 text (invalid byte at offset {})",
                    e.utf8_error().valid_up_to()
                ))
            })
    };
    let ssd_text = utf8("SystemStructure.ssd", &files["SystemStructure.ssd"])?;
    let components =
        parse_ssd(&ssd_text, &format!("{file}: SystemStructure.ssd")).map_err(usage)?;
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
            parse_ssv(&utf8(b, bytes)?, &format!("{file}: {b}")).map_err(usage)?,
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
    let shown = format!("{file}: {}", c.source);
    Ok((
        set,
        Some(TempFmu {
            _dir: dir,
            path,
            shown,
        }),
    ))
}

/// A Real parameter's value in the FMU variable's own unit: as given when the set names no
/// unit or that unit, converted when it names one of the FMU's display units of it
/// (display = factor x value + offset), refused otherwise, so that 50 km/h is never run as
/// 50 m/s.
fn in_variable_unit(
    x: f64,
    unit: Option<&str>,
    v: &crate::fmu::ScalarVariable,
    md: &crate::fmu::ModelDescription,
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
pub fn assignments(
    set: &ParameterSet,
    md: &crate::fmu::ModelDescription,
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
        if let Some(x) = x.filter(|x| !x.is_finite()) {
            let what = if x.is_nan() {
                "NaN, not a number"
            } else {
                "infinite"
            };
            return Err(at(format!("the value is {what}")));
        }
        if let Some(x) = x {
            let (lo, hi) = (
                v.min.unwrap_or(f64::NEG_INFINITY),
                v.max.unwrap_or(f64::INFINITY),
            );
            if !(x >= lo && x <= hi) {
                return Err(at(format!(
                    "{text} lies outside the variable's range [{}, {}]",
                    crate::report::num(lo),
                    crate::report::num(hi)
                )));
            }
        }
        out.push(format!("{}={text}", p.name));
    }
    Ok(out)
}

//! SSP 1.0 (the Modelica Association's System Structure and Parameterization): setups that
//! travel between tools. Writes an `.ssp` archive (a `SystemStructure.ssd` with the FMU as
//! its one component, the FMU under `resources/`, one `.ssv` parameter set per design, the
//! first bound as the default) and reads `.ssv` parameter sets and `.ssp` archives back.

pub mod archive;
pub mod sets;

use crate::fmu::{Causality, ModelDescription, VarType};
use quick_xml::events::Event;
use quick_xml::Reader;
use std::collections::{BTreeMap, BTreeSet};
use std::io::{Read, Write};
use std::path::Path;

const SSD_NS: &str = "http://ssp-standard.org/SSP1/SystemStructureDescription";
const SSC_NS: &str = "http://ssp-standard.org/SSP1/SystemStructureCommon";
const SSV_NS: &str = "http://ssp-standard.org/SSP1/SystemStructureParameterValues";

/// A parameter's value, by the SSV element it is written as.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i64),
    Boolean(bool),
    String(String),
}

/// One parameter of a set: the FMU variable's name, its value and (for a Real) its unit.
#[derive(Clone, Debug, PartialEq)]
pub struct Parameter {
    pub name: String,
    pub value: Value,
    pub unit: Option<String>,
}

/// An SSV parameter set.
#[derive(Clone, Debug, PartialEq)]
pub struct ParameterSet {
    pub name: String,
    pub parameters: Vec<Parameter>,
}

/// A unit of the FMU's `UnitDefinitions`: its name and SI base-unit exponents, factor and
/// offset, as SSP's `ssc:Unit` takes them.
#[derive(Clone, Debug, PartialEq)]
pub struct UnitDef {
    pub name: String,
    pub base: Vec<(String, String)>,
}

fn esc(s: &str) -> String {
    crate::web::esc(s).replace('\'', "&apos;")
}

/// A Real as XML writes it so that it reads back bit for bit (Rust's shortest round-trip
/// form, which is a valid `xs:double`).
fn real(x: f64) -> String {
    if x.is_finite() {
        format!("{x:?}")
    } else if x.is_nan() {
        "NaN".into()
    } else if x > 0.0 {
        "INF".into()
    } else {
        "-INF".into()
    }
}

/// The unit definitions of an FMI model description's XML.
pub fn unit_definitions(model_description_xml: &str) -> Vec<UnitDef> {
    let mut r = Reader::from_str(model_description_xml);
    let mut out = Vec::new();
    let mut current: Option<String> = None;
    loop {
        match r.read_event() {
            Ok(Event::Start(e)) | Ok(Event::Empty(e)) => {
                let tag = e.local_name();
                let attrs = || {
                    e.attributes()
                        .filter_map(|a| a.ok())
                        .map(|a| {
                            (
                                a.key.local_name().as_ref().to_string(),
                                a.normalized_value(quick_xml::XmlVersion::Implicit1_0)
                                    .map(|v| v.into_owned())
                                    .unwrap_or_default(),
                            )
                        })
                        .collect::<Vec<_>>()
                };
                match tag.as_ref() {
                    "Unit" => {
                        current = attrs()
                            .into_iter()
                            .find(|(k, _)| k == "name")
                            .map(|(_, v)| v);
                        if let Some(n) = &current {
                            out.push(UnitDef {
                                name: n.clone(),
                                base: Vec::new(),
                            });
                        }
                    }
                    "BaseUnit" if current.is_some() => {
                        if let Some(u) = out.last_mut() {
                            u.base = attrs();
                        }
                    }
                    _ => {}
                }
            }
            Ok(Event::End(e)) if e.local_name().as_ref() == "Unit" => current = None,
            Ok(Event::Eof) | Err(_) => break,
            _ => {}
        }
    }
    out
}

/// `<prefix:Units>` with the definitions of the units used (those the FMU defines).
fn units_xml(prefix: &str, units: &[UnitDef], used: &BTreeSet<String>, indent: &str) -> String {
    let defs: Vec<&UnitDef> = units.iter().filter(|u| used.contains(&u.name)).collect();
    if defs.is_empty() {
        return String::new();
    }
    let mut s = format!("{indent}<{prefix}:Units>\n");
    for u in defs {
        let attrs: String = u
            .base
            .iter()
            .map(|(k, v)| format!(" {k}=\"{}\"", esc(v)))
            .collect();
        s += &format!(
            "{indent}  <ssc:Unit name=\"{}\">\n{indent}    <ssc:BaseUnit{attrs}/>\n{indent}  </ssc:Unit>\n",
            esc(&u.name)
        );
    }
    s + &format!("{indent}</{prefix}:Units>\n")
}

/// The text of an `.ssv` parameter set.
///
/// ```
/// use orca_optimiser::ssp::{parse_ssv, ssv, Parameter, ParameterSet, Value};
/// let set = ParameterSet { name: "set1".into(), parameters: vec![
///     Parameter { name: "damper.front.d1".into(), value: Value::Real(0.7312), unit: None },
///     Parameter { name: "road.profile".into(), value: Value::Integer(1), unit: None },
///     Parameter { name: "damper.front.table".into(), value: Value::String("a & b.csv".into()), unit: None },
/// ]};
/// let text = ssv(&set, &[]);
/// assert!(text.contains("<ssv:Real value=\"0.7312\"/>"));
/// assert_eq!(parse_ssv(&text, "set1.ssv").unwrap(), set);
/// ```
pub fn ssv(set: &ParameterSet, units: &[UnitDef]) -> String {
    let used: BTreeSet<String> = set
        .parameters
        .iter()
        .filter_map(|p| p.unit.clone())
        .collect();
    let mut s = format!(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<ssv:ParameterSet xmlns:ssv=\"{SSV_NS}\" xmlns:ssc=\"{SSC_NS}\" version=\"1.0\" name=\"{}\">\n  <ssv:Parameters>\n",
        esc(&set.name)
    );
    for p in &set.parameters {
        let v = match &p.value {
            Value::Real(x) => format!(
                "<ssv:Real value=\"{}\"{}/>",
                real(*x),
                p.unit
                    .as_ref()
                    .map(|u| format!(" unit=\"{}\"", esc(u)))
                    .unwrap_or_default()
            ),
            Value::Integer(i) => format!("<ssv:Integer value=\"{i}\"/>"),
            Value::Boolean(b) => format!("<ssv:Boolean value=\"{b}\"/>"),
            Value::String(t) => format!("<ssv:String value=\"{}\"/>", esc(t)),
        };
        s += &format!(
            "    <ssv:Parameter name=\"{}\">\n      {v}\n    </ssv:Parameter>\n",
            esc(&p.name)
        );
    }
    s += "  </ssv:Parameters>\n";
    s += &units_xml("ssv", units, &used, "  ");
    s + "</ssv:ParameterSet>\n"
}

fn attr(e: &quick_xml::events::BytesStart, name: &str) -> Result<Option<String>, String> {
    for a in e.attributes() {
        let a = a.map_err(|e| format!("a malformed attribute: {e}"))?;
        if a.key.local_name().as_ref() == name {
            return a
                .normalized_value(quick_xml::XmlVersion::Implicit1_0)
                .map(|v| Some(v.into_owned()))
                .map_err(|e| format!("attribute {name}: {e}"));
        }
    }
    Ok(None)
}

/// The longest parameter name a parameter set may hold [characters].
pub const MAX_NAME: usize = 1024;

/// The most parameters one parameter set may hold.
pub const MAX_PARAMETERS: usize = 100_000;

/// Reads an `.ssv` parameter set; errors name `source` and the parameter. Strict in
/// meaning: one ParameterSet, each parameter once and with exactly one typed value,
/// attributes well-formed (an undefined entity is named as such, not read as a missing
/// value).
///
/// ```
/// use orca_optimiser::ssp::{parse_ssv, Value};
/// let ssv = |body: &str| format!(
///     "<ssv:ParameterSet xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\" \
///      version=\"1.0\" name=\"s\"><ssv:Parameters>{body}</ssv:Parameters></ssv:ParameterSet>");
/// let one = "<ssv:Parameter name=\"a\"><ssv:Real value=\"2.5\"/></ssv:Parameter>";
/// let set = parse_ssv(&ssv(one), "s.ssv").unwrap();
/// assert_eq!(set.parameters[0].value, Value::Real(2.5));
/// let twice = parse_ssv(&ssv(&format!("{one}{one}")), "s.ssv").unwrap_err();
/// assert!(twice.contains("parameter a is given twice"), "{twice}");
/// let none = parse_ssv(&ssv("<ssv:Parameter name=\"a\"/>"), "s.ssv").unwrap_err();
/// assert!(none.contains("parameter a has no value"), "{none}");
/// ```
pub fn parse_ssv(text: &str, source: &str) -> Result<ParameterSet, String> {
    let mut r = Reader::from_str(text);
    let mut set: Option<ParameterSet> = None;
    // The parameter being read, and whether it has had its value.
    let mut current: Option<(String, bool)> = None;
    let mut seen: BTreeSet<String> = BTreeSet::new();
    let mut closed = false;
    let at = |e: String| crate::input::clip(&format!("{source}: {e}"));
    loop {
        let ev = r
            .read_event()
            .map_err(|e| at(crate::input::clip(&format!("not well-formed XML: {e}"))))?;
        let (e, empty) = match ev {
            Event::Start(e) => (e, false),
            Event::Empty(e) => (e, true),
            Event::End(e) if e.local_name().as_ref() == "Parameter" => {
                if let Some((name, false)) = current.take() {
                    return Err(at(format!("parameter {name} has no value")));
                }
                continue;
            }
            Event::End(e) if e.local_name().as_ref() == "ParameterSet" => {
                closed = true;
                continue;
            }
            Event::Eof => break,
            _ => continue,
        };
        let tag = e.local_name().as_ref().to_string();
        match tag.as_str() {
            "ParameterSet" => {
                if set.is_some() {
                    return Err(at(
                        "a second ParameterSet: an .ssv file holds one parameter set".into(),
                    ));
                }
                set = Some(ParameterSet {
                    name: attr(&e, "name")
                        .map_err(|e| at(format!("the ParameterSet's {e}")))?
                        .ok_or(at("the ParameterSet has no name".into()))?,
                    parameters: Vec::new(),
                })
            }
            "Parameter" => {
                if let Some((name, _)) = &current {
                    return Err(at(format!("parameter {name}: a Parameter inside it")));
                }
                let name = attr(&e, "name")
                    .map_err(|e| at(format!("a Parameter's {e}")))?
                    .ok_or(at("a Parameter has no name".into()))?;
                // Names are echoed in messages and looked up: a hostile file's megabyte
                // name is refused by its length, not printed.
                if name.chars().count() > MAX_NAME {
                    return Err(at(format!(
                        "a Parameter's name has {} characters, more than the limit of {MAX_NAME}",
                        name.chars().count()
                    )));
                }
                if !seen.insert(name.clone()) {
                    return Err(at(format!(
                        "parameter {name} is given twice; which value is meant is unclear"
                    )));
                }
                if seen.len() > MAX_PARAMETERS {
                    return Err(at(format!(
                        "more than the limit of {MAX_PARAMETERS} parameters"
                    )));
                }
                if empty {
                    return Err(at(format!("parameter {name} has no value")));
                }
                current = Some((name, false));
            }
            "Real" | "Integer" | "Boolean" | "String" | "Enumeration" | "Binary"
                if current.is_some() =>
            {
                let Some((name, had)) = current.as_mut() else {
                    continue;
                };
                if *had {
                    return Err(at(format!(
                        "parameter {name} has a second value; which one is meant is unclear"
                    )));
                }
                *had = true;
                let name = name.clone();
                let raw = attr(&e, "value")
                    .map_err(|e| at(format!("parameter {name}: {e}")))?
                    .ok_or(at(format!("parameter {name} has no value")))?;
                let bad = |what: &str| {
                    at(format!(
                        "parameter {name}: \"{}\" is not {what}",
                        shown(&raw)
                    ))
                };
                let value = match tag.as_str() {
                    "Real" => Value::Real(match raw.trim() {
                        "INF" => f64::INFINITY,
                        "-INF" => f64::NEG_INFINITY,
                        t if t.contains(',') => return Err(bad("a number (a decimal comma? XML numbers take a point)")),
                        t => t.parse().map_err(|_| bad("a number"))?,
                    }),
                    "Integer" => {
                        Value::Integer(raw.trim().parse().map_err(|_| bad("a whole number"))?)
                    }
                    "Boolean" => Value::Boolean(match raw.trim() {
                        "true" | "1" => true,
                        "false" | "0" => false,
                        _ => return Err(bad("true or false")),
                    }),
                    "String" => Value::String(raw.clone()),
                    other => {
                        return Err(at(format!(
                            "parameter {name}: {other} values are not supported (Real, Integer, Boolean, String)"
                        )))
                    }
                };
                let unit = attr(&e, "unit").map_err(|e| at(format!("parameter {name}: {e}")))?;
                let s = set
                    .as_mut()
                    .ok_or(at("a Parameter outside a ParameterSet".into()))?;
                s.parameters.push(Parameter { name, value, unit });
            }
            _ => {}
        }
    }
    if set.is_some() && !closed {
        return Err(at("the file ends before its ParameterSet closes".into()));
    }
    set.ok_or_else(|| at("no ssv:ParameterSet".into()))
}

/// A value for a message: at most 40 characters of it.
fn shown(raw: &str) -> String {
    if raw.chars().count() <= 40 {
        raw.to_string()
    } else {
        format!("{}...", raw.chars().take(40).collect::<String>())
    }
}

/// The connector kind of a variable, when it is one (inputs, outputs, parameters).
fn kind(c: &Causality) -> Option<&'static str> {
    match c {
        Causality::Input => Some("input"),
        Causality::Output => Some("output"),
        Causality::Parameter => Some("parameter"),
        _ => None,
    }
}

/// The `SystemStructure.ssd` of one system holding the FMU `fmu_source` as component
/// `component`, its connectors from the model description (with units), parameter
/// bindings to `bindings` (the first the default) and a default experiment.
pub fn ssd(
    md: &ModelDescription,
    component: &str,
    fmu_source: &str,
    bindings: &[String],
    units: &[UnitDef],
    experiment: (f64, f64),
) -> String {
    let mut used = BTreeSet::new();
    let mut connectors = String::new();
    for v in &md.variables {
        let (Some(k), true) = (kind(&v.causality), v.dimensions == 0) else {
            continue;
        };
        let ty = match v.var_type {
            VarType::Real => match &v.unit {
                Some(u) if units.iter().any(|d| &d.name == u) => {
                    used.insert(u.clone());
                    format!("<ssc:Real unit=\"{}\"/>", esc(u))
                }
                _ => "<ssc:Real/>".into(),
            },
            VarType::Integer => "<ssc:Integer/>".into(),
            VarType::Boolean => "<ssc:Boolean/>".into(),
            VarType::String => "<ssc:String/>".into(),
            _ => continue,
        };
        connectors += &format!(
            "          <ssd:Connector name=\"{}\" kind=\"{k}\">{ty}</ssd:Connector>\n",
            esc(&v.name)
        );
    }
    let mut s = format!(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<ssd:SystemStructureDescription xmlns:ssd=\"{SSD_NS}\" xmlns:ssc=\"{SSC_NS}\" version=\"1.0\" name=\"{name}\" generationTool=\"orca-opt\">\n  <ssd:System name=\"{name}\">\n    <ssd:Elements>\n      <ssd:Component name=\"{c}\" type=\"application/x-fmu-sharedlibrary\" source=\"{src}\">\n        <ssd:Connectors>\n{connectors}        </ssd:Connectors>\n",
        name = esc(&md.model_name),
        c = esc(component),
        src = esc(fmu_source),
    );
    if !bindings.is_empty() {
        s += "        <ssd:ParameterBindings>\n";
        for b in bindings {
            s += &format!("          <ssd:ParameterBinding type=\"application/x-ssp-parameter-set\" source=\"{}\"/>\n", esc(b));
        }
        s += "        </ssd:ParameterBindings>\n";
    }
    s += "      </ssd:Component>\n    </ssd:Elements>\n  </ssd:System>\n";
    s += &units_xml("ssd", units, &used, "  ");
    s += &format!(
        "  <ssd:DefaultExperiment startTime=\"{}\" stopTime=\"{}\"/>\n</ssd:SystemStructureDescription>\n",
        real(experiment.0),
        real(experiment.1)
    );
    s
}

/// What `parse_ssd` reads of an SSD: the components' FMU sources and their bindings.
#[derive(Clone, Debug, PartialEq)]
pub struct SsdComponent {
    pub name: String,
    pub source: String,
    pub bindings: Vec<String>,
}

/// Reads the components of an SSD (their sources and parameter-set bindings).
pub fn parse_ssd(text: &str, source: &str) -> Result<Vec<SsdComponent>, String> {
    let mut r = Reader::from_str(text);
    let mut out: Vec<SsdComponent> = Vec::new();
    let mut depth_in_component = false;
    loop {
        let ev = r
            .read_event()
            .map_err(|e| crate::input::clip(&format!("{source}: not well-formed XML: {e}")))?;
        match ev {
            Event::Start(e) | Event::Empty(e) => match e.local_name().as_ref() {
                "Component" => {
                    let name = attr(&e, "name")
                        .map_err(|e| format!("{source}: a Component's {e}"))?
                        .unwrap_or_default();
                    out.push(SsdComponent {
                        source: attr(&e, "source")
                            .map_err(|e| format!("{source}: Component {name}: {e}"))?
                            .ok_or(format!("{source}: Component {name} has no source"))?,
                        name,
                        bindings: Vec::new(),
                    });
                    depth_in_component = true;
                }
                "ParameterBinding" if depth_in_component => {
                    let bound = attr(&e, "source")
                        .map_err(|e| format!("{source}: a ParameterBinding's {e}"))?;
                    if let (Some(c), Some(s)) = (out.last_mut(), bound) {
                        c.bindings.push(s);
                    }
                }
                _ => {}
            },
            Event::End(e) if e.local_name().as_ref() == "Component" => depth_in_component = false,
            Event::Eof => break,
            _ => {}
        }
    }
    if out.is_empty() {
        return Err(format!("{source}: the SSD has no component"));
    }
    Ok(out)
}

/// Writes an `.ssp` archive: `SystemStructure.ssd` at the top, the other files by their
/// archive paths.
pub fn write_ssp(path: &Path, ssd: &str, files: &[(String, Vec<u8>)]) -> anyhow::Result<()> {
    let mut buf = std::io::Cursor::new(Vec::new());
    {
        let mut zip = zip::ZipWriter::new(&mut buf);
        let opts = zip::write::SimpleFileOptions::default()
            .compression_method(zip::CompressionMethod::Deflated);
        zip.start_file("SystemStructure.ssd", opts)?;
        zip.write_all(ssd.as_bytes())?;
        for (name, bytes) in files {
            zip.start_file(name.as_str(), opts)?;
            zip.write_all(bytes)?;
        }
        zip.finish()?;
    }
    crate::files::write_atomic(path, buf.get_ref())
}

/// The files of an `.ssp` archive by their paths (at most 2 GiB in all).
pub fn read_ssp(path: &Path) -> Result<BTreeMap<String, Vec<u8>>, String> {
    read_ssp_within(
        path,
        &crate::fmu::Limits::from_env(crate::fmu::MAX_UNPACKED_VAR),
    )
}

/// [`read_ssp`] within `limits`: the entry count, the total unpacked size and each large
/// entry's compression ratio are checked on the archive's directory before any entry is
/// read (an archive of 4 MB unpacking to 2 GB is refused, not read), and each entry is read
/// through its declared size. An entry name given twice is accepted when both hold the same
/// bytes and refused, naming it, when they differ.
pub fn read_ssp_within(
    path: &Path,
    limits: &crate::fmu::Limits,
) -> Result<BTreeMap<String, Vec<u8>>, String> {
    let at = |what: String| format!("{}: {what}", path.display());
    let (mut file, _) = crate::input::open_regular(path, &path.display().to_string())?;
    if let Some((name, first, second)) =
        fmi_import::archive::differing_duplicate(&mut file, limits.max_total)
    {
        return Err(at(format!(
            "archive entry {name:?} is given twice with different contents (entries {first} and {second} of the archive); which one is meant is unclear"
        )));
    }
    let mut zip =
        zip::ZipArchive::new(file).map_err(|e| at(format!("not an SSP archive (zip): {e}")))?;
    if zip.len() > limits.max_entries {
        return Err(at(format!(
            "{} archive entries, more than the limit of {}",
            zip.len(),
            limits.max_entries
        )));
    }
    let mut total: u64 = 0;
    for i in 0..zip.len() {
        let f = zip.by_index_raw(i).map_err(|e| at(e.to_string()))?;
        let (size, packed) = (f.size(), f.compressed_size());
        total = total.saturating_add(size);
        if total > limits.max_total {
            return Err(at(format!(
                "the archive unpacks to more than the limit of {} bytes (raise it with --max-unpacked BYTES)",
                limits.max_total
            )));
        }
        if size > 64 << 10 && size as f64 > limits.max_ratio * packed.max(1) as f64 {
            return Err(at(format!(
                "archive entry {:?} expands {:.0}-fold ({packed} to {size} bytes), more than the limit of {:.0}",
                f.name().map(|n| n.into_owned()).unwrap_or_default(),
                size as f64 / packed.max(1) as f64,
                limits.max_ratio
            )));
        }
    }
    let mut out: BTreeMap<String, Vec<u8>> = BTreeMap::new();
    for i in 0..zip.len() {
        let f = zip.by_index(i).map_err(|e| at(e.to_string()))?;
        if f.is_dir() {
            continue;
        }
        let name = f.name().map_err(|e| at(e.to_string()))?.into_owned();
        let size = f.size();
        let mut bytes = Vec::with_capacity(size.min(limits.max_total) as usize);
        f.take(size.saturating_add(1))
            .read_to_end(&mut bytes)
            .map_err(|e| at(format!("archive entry {name:?}: {e}")))?;
        if bytes.len() as u64 != size {
            return Err(at(format!(
                "archive entry {name:?} holds {} bytes where the archive's directory says {size}",
                bytes.len()
            )));
        }
        match out.get(&name) {
            Some(earlier) if *earlier == bytes => {}
            Some(_) => {
                return Err(at(format!(
                    "archive entry {name:?} is given twice with different contents; which one is meant is unclear"
                )))
            }
            None => {
                out.insert(name, bytes);
            }
        }
    }
    if !out.contains_key("SystemStructure.ssd") {
        return Err(at("no SystemStructure.ssd at the top of the archive".into()));
    }
    Ok(out)
}

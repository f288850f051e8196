//! Turns the one variable table (`modelDescription/variables.toml`) into everything that
//! must agree with it: `modelDescription.xml` (with Outputs and InitialUnknowns computed by
//! the FMI 2.0 rules), the Rust get/set dispatch and start values, the GUID (a v5 UUID of the
//! description's content) and the variable table of `documentation/index.html`. All output
//! goes to OUT_DIR; a test compares it with the checked-in copies.

#[path = "build/documentation.rs"]
mod documentation;
#[path = "build/fmi2.rs"]
mod fmi2;
#[path = "build/fmi3.rs"]
mod fmi3;
#[path = "build/rust_glue.rs"]
mod rust_glue;

use documentation::documentation;
use fmi2::model_description;
use fmi3::model_description3;
use rust_glue::rust_glue;
use serde::Deserialize;
use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::Path;

#[derive(Deserialize)]
struct Table {
    model: Model,
    variables: Vec<Var>,
}

#[derive(Deserialize)]
struct Model {
    name: String,
    model_identifier: String,
    description: String,
    author: String,
    version: String,
    copyright: String,
    license: String,
    generation_tool: String,
    generation_date: String,
    start_time: f64,
    stop_time: f64,
    tolerance: f64,
    step_size: f64,
    /// Number of event indicators of Model Exchange (the model's switching functions).
    event_indicators: usize,
    /// What the initial values depend on by default (name patterns over the knowns).
    initial_depends: Vec<String>,
    /// What the outputs depend on by default (patterns over the states and inputs).
    output_depends: Vec<String>,
    /// The event indicators of one axle, by name (FMI 3.0 declares each as a variable).
    event_indicator_names: Vec<String>,
    log_categories: Vec<Category>,
    units: Vec<Unit>,
}

#[derive(Deserialize)]
struct Category {
    name: String,
    desc: String,
}

#[derive(Deserialize)]
struct Unit {
    name: String,
    #[serde(default)]
    kg: i32,
    #[serde(default)]
    m: i32,
    #[serde(default)]
    s: i32,
    #[serde(default)]
    rad: i32,
    #[serde(default)]
    display: Vec<DisplayUnit>,
}

#[derive(Deserialize)]
struct DisplayUnit {
    name: String,
    factor: f64,
}

#[derive(Deserialize)]
struct Var {
    name: String,
    #[serde(rename = "type")]
    base: String,
    causality: String,
    variability: String,
    initial: Option<String>,
    start: Option<toml::Value>,
    min: Option<toml::Value>,
    max: Option<toml::Value>,
    unit: Option<String>,
    display: Option<String>,
    field: String,
    desc: String,
    src: Option<String>,
    /// A continuous state of Model Exchange (in state-vector order).
    #[serde(default)]
    state: bool,
    /// The state whose time derivative this variable is.
    derivative: Option<String>,
    /// What its initial value depends on (name patterns); default `initial_depends`.
    depends: Option<Vec<String>>,
    /// For an output: the states and inputs it depends on; default `output_depends`.
    output_depends: Option<Vec<String>>,
}

fn num(v: &toml::Value) -> f64 {
    match v {
        toml::Value::Float(f) => *f,
        toml::Value::Integer(i) => *i as f64,
        toml::Value::Boolean(b) => f64::from(u8::from(*b)),
        other => panic!("not a number: {other}"),
    }
}

/// Shortest round-trip text of a real, valid both in XML (xs:double) and in Rust.
fn real(x: f64) -> String {
    let s = format!("{x:?}");
    if s.contains('.') || s.contains('e') || s.contains("inf") || s.contains("NaN") {
        s
    } else {
        format!("{s}.0")
    }
}

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The `initial` that applies (explicit, or the default of the causality/variability pair).
fn initial_of(v: &Var) -> &str {
    if let Some(i) = &v.initial {
        return i;
    }
    match (v.causality.as_str(), v.variability.as_str()) {
        ("parameter", _) => "exact",
        ("calculatedParameter", _) => "calculated",
        ("output", "constant") | ("local", "constant") => "exact",
        ("output", _) | ("local", _) => "calculated",
        _ => "none",
    }
}

/// The first String value reference.
const STRING_VR_BASE: u32 = 1000;

fn text(v: &toml::Value) -> String {
    match v {
        toml::Value::String(s) => s.clone(),
        other => panic!("not a string: {other}"),
    }
}

struct Assigned<'a> {
    var: &'a Var,
    vr: u32,
    index: usize,
}

fn main() {
    let table_path = Path::new("modelDescription/variables.toml");
    let template_path = Path::new("modelDescription/index.html.in");
    println!("cargo:rerun-if-changed={}", table_path.display());
    println!("cargo:rerun-if-changed={}", template_path.display());
    println!("cargo:rerun-if-changed=build.rs");
    println!("cargo:rerun-if-changed=build");
    let text = std::fs::read_to_string(table_path).expect("read modelDescription/variables.toml");
    let table: Table =
        toml::from_str(&text).unwrap_or_else(|e| panic!("modelDescription/variables.toml: {e}"));

    let mut counters: BTreeMap<&str, u32> = BTreeMap::new();
    let mut vars = Vec::new();
    let mut names = std::collections::HashSet::new();
    for (k, var) in table.variables.iter().enumerate() {
        assert!(
            names.insert(var.name.as_str()),
            "duplicate variable name {}",
            var.name
        );
        let key = match var.base.as_str() {
            "Real" => "Real",
            "Integer" => "Integer",
            "Boolean" => "Boolean",
            "String" => "String",
            other => panic!("{}: unsupported type {other}", var.name),
        };
        if var.base != "Real" {
            assert!(
                var.variability != "continuous",
                "{}: a non-Real variable cannot be continuous",
                var.name
            );
        }
        // String value references start at STRING_VR_BASE, so no String shares a number
        // with a variable of another type (an importer's type mix-up is then an error).
        let c = counters
            .entry(key)
            .or_insert(if key == "String" { STRING_VR_BASE } else { 0 });
        vars.push(Assigned {
            var,
            vr: *c,
            index: k + 1,
        });
        *c += 1;
    }

    let xml_without_guid = model_description(&table, &vars, "@GUID@");
    let guid = format!(
        "{{{}}}",
        uuid::Uuid::new_v5(&uuid::Uuid::NAMESPACE_OID, xml_without_guid.as_bytes())
    );
    let xml = xml_without_guid.replace("@GUID@", &guid);
    let out = std::env::var("OUT_DIR").expect("OUT_DIR");
    let out = Path::new(&out);
    std::fs::write(out.join("modelDescription.xml"), &xml).unwrap();
    std::fs::write(
        out.join("modelDescription3.xml"),
        model_description3(&table, &vars, &guid),
    )
    .unwrap();
    std::fs::write(out.join("variables.rs"), rust_glue(&table, &vars, &guid)).unwrap();
    let template =
        std::fs::read_to_string(template_path).expect("read modelDescription/index.html.in");
    std::fs::write(
        out.join("index.html"),
        documentation(&template, &table, &vars, &guid),
    )
    .unwrap();
}

/// Whether a dependency pattern ("prefix.*" or a name) covers a variable name.
/// The attributes of `<fmiModelDescription>` both standards write, from `fmiVersion` to
/// `variableNamingConvention`; `identity` is FMI 2.0's `guid` or FMI 3.0's
/// `instantiationToken`.
fn root_attributes(m: &Model, version: &str, identity: &str, guid: &str) -> String {
    format!(
        r#"fmiVersion="{version}" modelName="{}" {identity}="{guid}" description="{}" author="{}" version="{}" copyright="{}" license="{}" generationTool="{}" generationDateAndTime="{}" variableNamingConvention="structured""#,
        esc(&m.name),
        esc(&m.description),
        esc(&m.author),
        esc(&m.version),
        esc(&m.copyright),
        esc(&m.license),
        esc(&m.generation_tool),
        m.generation_date
    )
}

/// One `<Unknown>` of FMI 2.0's model structure with its dependencies (by index).
fn unknown_with_dependencies<'a>(
    x: &mut String,
    index: usize,
    dependencies: impl Iterator<Item = &'a Assigned<'a>>,
) {
    let deps: Vec<String> = dependencies.map(|k| k.index.to_string()).collect();
    writeln!(
        x,
        r#"      <Unknown index="{index}" dependencies="{}"/>"#,
        deps.join(" ")
    )
    .unwrap();
}

fn pattern_matches(pattern: &str, name: &str) -> bool {
    match pattern.strip_suffix(".*") {
        Some(prefix) => name.starts_with(prefix) && name[prefix.len()..].starts_with('.'),
        None => name == pattern,
    }
}

/// The knowns an output depends on (continuous states and inputs, as declared), in table
/// order.
fn output_dependencies<'a>(
    m: &Model,
    vars: &'a [Assigned<'a>],
    a: &Assigned,
) -> Vec<&'a Assigned<'a>> {
    let patterns = a.var.output_depends.as_ref().unwrap_or(&m.output_depends);
    let knowns: Vec<&Assigned> = vars
        .iter()
        .filter(|k| k.var.state || k.var.causality == "input")
        .collect();
    for p in patterns {
        assert!(
            knowns.iter().any(|k| pattern_matches(p, &k.var.name)),
            "{}: the output dependency {p} is no state or input",
            a.var.name
        );
    }
    knowns
        .into_iter()
        .filter(|k| patterns.iter().any(|p| pattern_matches(p, &k.var.name)))
        .collect()
}

/// UnitDefinitions (the units the variables use), LogCategories and DefaultExperiment, which
/// FMI 2.0 and 3.0 write alike, and the opening of ModelVariables.
fn write_units_categories_experiment(x: &mut String, m: &Model, vars: &[Assigned]) {
    let used: std::collections::HashSet<&str> =
        vars.iter().filter_map(|a| a.var.unit.as_deref()).collect();
    writeln!(x, "  <UnitDefinitions>").unwrap();
    for u in m.units.iter().filter(|u| used.contains(u.name.as_str())) {
        let mut base = String::new();
        for (k, e) in [("kg", u.kg), ("m", u.m), ("s", u.s), ("rad", u.rad)] {
            if e != 0 {
                write!(base, r#" {k}="{e}""#).unwrap();
            }
        }
        writeln!(x, r#"    <Unit name="{}">"#, esc(&u.name)).unwrap();
        // A unit with non-integer SI exponents (m/s^1.75) has no BaseUnit in FMI 2.0.
        if !base.is_empty() {
            writeln!(x, "      <BaseUnit{base}/>").unwrap();
        }
        for d in &u.display {
            writeln!(
                x,
                r#"      <DisplayUnit name="{}" factor="{}"/>"#,
                esc(&d.name),
                real(d.factor)
            )
            .unwrap();
        }
        writeln!(x, "    </Unit>").unwrap();
    }
    writeln!(x, "  </UnitDefinitions>").unwrap();
    writeln!(x, "  <LogCategories>").unwrap();
    for c in &m.log_categories {
        writeln!(
            x,
            r#"    <Category name="{}" description="{}"/>"#,
            c.name,
            esc(&c.desc)
        )
        .unwrap();
    }
    writeln!(x, "  </LogCategories>").unwrap();
    writeln!(
        x,
        r#"  <DefaultExperiment startTime="{}" stopTime="{}" tolerance="{}" stepSize="{}"/>"#,
        real(m.start_time),
        real(m.stop_time),
        real(m.tolerance),
        real(m.step_size)
    )
    .unwrap();
    writeln!(x, "  <ModelVariables>").unwrap();
}

/// A value of the variable's type as the descriptions write it.
fn value_text(v: &Var, val: &toml::Value) -> String {
    match v.base.as_str() {
        "Real" => real(num(val)),
        "Integer" => format!("{}", num(val) as i64),
        "String" => esc(&text(val)),
        _ => (if num(val) != 0.0 { "true" } else { "false" }).to_string(),
    }
}

/// The value attributes both versions write, in this order: `derivative` (the state's
/// reference in the version's numbering), `unit`, `displayUnit`, `min`, `max` (of Real and
/// Integer variables).
fn value_attributes(v: &Var, derivative: Option<usize>) -> String {
    let mut a = String::new();
    if let Some(d) = derivative {
        write!(a, r#" derivative="{d}""#).unwrap();
    }
    if let Some(u) = &v.unit {
        write!(a, r#" unit="{}""#, esc(u)).unwrap();
    }
    if let Some(d) = &v.display {
        write!(a, r#" displayUnit="{}""#, esc(d)).unwrap();
    }
    if v.base == "Real" || v.base == "Integer" {
        if let Some(mn) = &v.min {
            write!(a, r#" min="{}""#, value_text(v, mn)).unwrap();
        }
        if let Some(mx) = &v.max {
            write!(a, r#" max="{}""#, value_text(v, mx)).unwrap();
        }
    }
    a
}

/// The start value, which the variable has exactly when its `initial` (exact or approx) or
/// its causality (input) requires one; the table is refused otherwise.
fn start_value(v: &Var) -> Option<String> {
    let init = initial_of(v);
    let needs_start = init == "exact" || init == "approx" || v.causality == "input";
    match (&v.start, needs_start) {
        (Some(s), true) => Some(value_text(v, s)),
        (None, true) => panic!("{}: a start value is required", v.name),
        (Some(_), false) => panic!(
            "{}: a start value is not allowed (initial = {init})",
            v.name
        ),
        (None, false) => None,
    }
}

/// The state derivatives, in the order of the states.
fn derivatives<'a>(vars: &'a [Assigned<'a>]) -> Vec<&'a Assigned<'a>> {
    vars.iter()
        .filter(|a| a.var.state)
        .map(|st| {
            vars.iter()
                .find(|a| a.var.derivative.as_deref() == Some(st.var.name.as_str()))
                .unwrap_or_else(|| panic!("state {} has no derivative variable", st.var.name))
        })
        .collect()
}

/// InitialUnknowns (FMI 2.0, 3.2.2; FMI 3.0 alike): outputs, states and state derivatives
/// with initial = approx or calculated, and every calculated parameter.
fn is_initial_unknown(a: &Assigned, derivatives: &[&Assigned]) -> bool {
    let init = initial_of(a.var);
    let continuous_state = a.var.state || derivatives.iter().any(|d| d.index == a.index);
    ((a.var.causality == "output" || continuous_state)
        && (init == "approx" || init == "calculated"))
        || a.var.causality == "calculatedParameter"
}

//! Turns the one variable table (`modelDescription/variables.toml`) into everything that
//! must agree with it: `modelDescription.xml` (with Outputs and InitialUnknowns computed by
//! the FMI 2.0 rules), the Rust get/set dispatch and start values, the GUID (a v5 UUID of the
//! description's content) and the variable table of `documentation/index.html`. All output
//! goes to OUT_DIR; a test compares it with the checked-in copies.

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
/// FMI 2.0 and 3.0 write alike.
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
}

fn model_description(t: &Table, vars: &[Assigned], guid: &str) -> String {
    let m = &t.model;
    let mut x = String::new();
    writeln!(x, r#"<?xml version="1.0" encoding="UTF-8"?>"#).unwrap();
    writeln!(
        x,
        r#"<fmiModelDescription fmiVersion="2.0" modelName="{}" guid="{}" description="{}" author="{}" version="{}" copyright="{}" license="{}" generationTool="{}" generationDateAndTime="{}" variableNamingConvention="structured" numberOfEventIndicators="{}">"#,
        esc(&m.name),
        guid,
        esc(&m.description),
        esc(&m.author),
        esc(&m.version),
        esc(&m.copyright),
        esc(&m.license),
        esc(&m.generation_tool),
        m.generation_date,
        m.event_indicators
    )
    .unwrap();
    writeln!(
        x,
        r#"  <ModelExchange modelIdentifier="{}" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>"#,
        m.model_identifier
    )
    .unwrap();
    writeln!(
        x,
        r#"  <CoSimulation modelIdentifier="{}" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>"#,
        m.model_identifier
    )
    .unwrap();
    write_units_categories_experiment(&mut x, m, vars);
    writeln!(x, "  <ModelVariables>").unwrap();
    for a in vars {
        let v = a.var;
        writeln!(x, "    <!-- index {} -->", a.index).unwrap();
        let mut attrs = format!(
            r#"name="{}" valueReference="{}" description="{}" causality="{}" variability="{}""#,
            esc(&v.name),
            a.vr,
            esc(&v.desc),
            v.causality,
            v.variability
        );
        if let Some(i) = &v.initial {
            write!(attrs, r#" initial="{i}""#).unwrap();
        }
        let mut inner = String::new();
        if let Some(of) = &v.derivative {
            let state = vars
                .iter()
                .find(|b| &b.var.name == of && b.var.state)
                .unwrap_or_else(|| panic!("{}: {of} is not a state", v.name));
            write!(inner, r#" derivative="{}""#, state.index).unwrap();
        }
        if let Some(u) = &v.unit {
            write!(inner, r#" unit="{}""#, esc(u)).unwrap();
        }
        if let Some(d) = &v.display {
            write!(inner, r#" displayUnit="{}""#, esc(d)).unwrap();
        }
        let fmt_val = |val: &toml::Value| match v.base.as_str() {
            "Real" => real(num(val)),
            "Integer" => format!("{}", num(val) as i64),
            "String" => esc(&text(val)),
            _ => (if num(val) != 0.0 { "true" } else { "false" }).to_string(),
        };
        if v.base != "Boolean" && v.base != "String" {
            if let Some(mn) = &v.min {
                write!(inner, r#" min="{}""#, fmt_val(mn)).unwrap();
            }
            if let Some(mx) = &v.max {
                write!(inner, r#" max="{}""#, fmt_val(mx)).unwrap();
            }
        }
        let init = initial_of(v);
        let needs_start = init == "exact" || init == "approx" || v.causality == "input";
        match (&v.start, needs_start) {
            (Some(s), true) => write!(inner, r#" start="{}""#, fmt_val(s)).unwrap(),
            (None, true) => panic!("{}: a start value is required", v.name),
            (Some(_), false) => panic!(
                "{}: a start value is not allowed (initial = {init})",
                v.name
            ),
            (None, false) => {}
        }
        writeln!(x, "    <ScalarVariable {attrs}>").unwrap();
        writeln!(x, "      <{}{inner}/>", v.base).unwrap();
        writeln!(x, "    </ScalarVariable>").unwrap();
    }
    writeln!(x, "  </ModelVariables>").unwrap();
    writeln!(x, "  <ModelStructure>").unwrap();
    // Outputs list the states and inputs they depend on (declared in the table); the
    // dependencies of Derivatives are not declared (the attribute is absent: every known;
    // the accelerations depend on nearly every state); InitialUnknowns declare theirs
    // (below).
    writeln!(x, "    <Outputs>").unwrap();
    for a in vars.iter().filter(|a| a.var.causality == "output") {
        let deps: Vec<String> = output_dependencies(m, vars, a)
            .iter()
            .map(|k| k.index.to_string())
            .collect();
        writeln!(
            x,
            r#"      <Unknown index="{}" dependencies="{}"/>"#,
            a.index,
            deps.join(" ")
        )
        .unwrap();
    }
    writeln!(x, "    </Outputs>").unwrap();
    let states: Vec<&Assigned> = vars.iter().filter(|a| a.var.state).collect();
    let derivatives: Vec<&Assigned> = states
        .iter()
        .map(|st| {
            vars.iter()
                .find(|a| a.var.derivative.as_deref() == Some(st.var.name.as_str()))
                .unwrap_or_else(|| panic!("state {} has no derivative variable", st.var.name))
        })
        .collect();
    if !derivatives.is_empty() {
        writeln!(x, "    <Derivatives>").unwrap();
        for a in &derivatives {
            writeln!(x, r#"      <Unknown index="{}"/>"#, a.index).unwrap();
        }
        writeln!(x, "    </Derivatives>").unwrap();
    }
    // InitialUnknowns (FMI 2.0, 3.2.2): outputs and states and state derivatives with
    // initial = approx or calculated, and every calculated parameter; in index order.
    let initial_unknowns: Vec<&Assigned> = vars
        .iter()
        .filter(|a| {
            let init = initial_of(a.var);
            let continuous_state = a.var.state || derivatives.iter().any(|d| d.index == a.index);
            ((a.var.causality == "output" || continuous_state)
                && (init == "approx" || init == "calculated"))
                || a.var.causality == "calculatedParameter"
        })
        .collect();
    // Their dependencies: the knowns of Initialization Mode (parameters and inputs, all with
    // initial = exact here) that match the declared patterns.
    let knowns: Vec<&Assigned> = vars
        .iter()
        .filter(|a| {
            matches!(a.var.causality.as_str(), "parameter" | "input")
                && initial_of(a.var) == "exact"
                || a.var.causality == "input"
        })
        .collect();
    let matches = |pattern: &str, name: &str| match pattern.strip_suffix(".*") {
        Some(prefix) => name.starts_with(prefix) && name[prefix.len()..].starts_with('.'),
        None => name == pattern,
    };
    if !initial_unknowns.is_empty() {
        writeln!(x, "    <InitialUnknowns>").unwrap();
        for a in initial_unknowns {
            let patterns = a.var.depends.as_ref().unwrap_or(&m.initial_depends);
            for p in patterns {
                assert!(
                    knowns.iter().any(|k| matches(p, &k.var.name)),
                    "{}: the dependency pattern {p} matches no parameter or input",
                    a.var.name
                );
            }
            let deps: Vec<String> = knowns
                .iter()
                .filter(|k| patterns.iter().any(|p| matches(p, &k.var.name)))
                .map(|k| k.index.to_string())
                .collect();
            writeln!(
                x,
                r#"      <Unknown index="{}" dependencies="{}"/>"#,
                a.index,
                deps.join(" ")
            )
            .unwrap();
        }
        writeln!(x, "    </InitialUnknowns>").unwrap();
    }
    writeln!(x, "  </ModelStructure>").unwrap();
    writeln!(x, "</fmiModelDescription>").unwrap();
    x
}

/// The FMI 3.0 description of the same model from the same table: value references are the
/// variables' positions (unique across types, as FMI 3.0 requires), the instantiation token
/// is the FMI 2.0 GUID, and the event indicators are declared as Float64 variables after the
/// table's own.
fn model_description3(t: &Table, vars: &[Assigned], guid: &str) -> String {
    let m = &t.model;
    assert_eq!(
        2 * m.event_indicator_names.len(),
        m.event_indicators,
        "event_indicator_names must name the event indicators of one axle"
    );
    let vr3 = |a: &Assigned| a.index - 1;
    let mut x = String::new();
    writeln!(x, r#"<?xml version="1.0" encoding="UTF-8"?>"#).unwrap();
    writeln!(
        x,
        r#"<fmiModelDescription fmiVersion="3.0" modelName="{}" instantiationToken="{}" description="{}" author="{}" version="{}" copyright="{}" license="{}" generationTool="{}" generationDateAndTime="{}" variableNamingConvention="structured">"#,
        esc(&m.name),
        guid,
        esc(&m.description),
        esc(&m.author),
        esc(&m.version),
        esc(&m.copyright),
        esc(&m.license),
        esc(&m.generation_tool),
        m.generation_date
    )
    .unwrap();
    writeln!(
        x,
        r#"  <ModelExchange modelIdentifier="{}" needsCompletedIntegratorStep="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false"/>"#,
        m.model_identifier
    )
    .unwrap();
    writeln!(
        x,
        r#"  <CoSimulation modelIdentifier="{}" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" hasEventMode="false" maxOutputDerivativeOrder="0"/>"#,
        m.model_identifier
    )
    .unwrap();
    write_units_categories_experiment(&mut x, m, vars);
    writeln!(x, "  <ModelVariables>").unwrap();
    for a in vars {
        let v = a.var;
        let element = match v.base.as_str() {
            "Real" => "Float64",
            "Integer" => "Int32",
            other => other,
        };
        let mut attrs = format!(
            r#"name="{}" valueReference="{}" description="{}" causality="{}" variability="{}""#,
            esc(&v.name),
            vr3(a),
            esc(&v.desc),
            v.causality,
            v.variability
        );
        if let Some(i) = &v.initial {
            write!(attrs, r#" initial="{i}""#).unwrap();
        }
        if let Some(of) = &v.derivative {
            let state = vars.iter().find(|b| &b.var.name == of).expect("state");
            write!(attrs, r#" derivative="{}""#, vr3(state)).unwrap();
        }
        if let Some(u) = &v.unit {
            write!(attrs, r#" unit="{}""#, esc(u)).unwrap();
        }
        if let Some(d) = &v.display {
            write!(attrs, r#" displayUnit="{}""#, esc(d)).unwrap();
        }
        let fmt_val = |val: &toml::Value| match v.base.as_str() {
            "Real" => real(num(val)),
            "Integer" => format!("{}", num(val) as i64),
            "String" => esc(&text(val)),
            _ => (if num(val) != 0.0 { "true" } else { "false" }).to_string(),
        };
        if v.base == "Real" || v.base == "Integer" {
            if let Some(mn) = &v.min {
                write!(attrs, r#" min="{}""#, fmt_val(mn)).unwrap();
            }
            if let Some(mx) = &v.max {
                write!(attrs, r#" max="{}""#, fmt_val(mx)).unwrap();
            }
        }
        let init = initial_of(v);
        let needs_start = init == "exact" || init == "approx" || v.causality == "input";
        match (&v.start, needs_start, v.base.as_str()) {
            (Some(s), true, "String") => writeln!(
                x,
                r#"    <String {attrs}><Start value="{}"/></String>"#,
                fmt_val(s)
            )
            .unwrap(),
            (Some(s), true, _) => {
                writeln!(x, r#"    <{element} {attrs} start="{}"/>"#, fmt_val(s)).unwrap()
            }
            _ => writeln!(x, "    <{element} {attrs}/>").unwrap(),
        }
    }
    let first_indicator = vars.len();
    for (k, (axle, name)) in ["front", "rear"]
        .iter()
        .flat_map(|a| m.event_indicator_names.iter().map(move |n| (a, n)))
        .enumerate()
    {
        writeln!(
            x,
            r#"    <Float64 name="event_indicator.{axle}.{name}" valueReference="{}" description="Event indicator {} of {}: a switch of the right-hand side at its zero crossings" causality="local" variability="continuous"/>"#,
            first_indicator + k,
            k + 1,
            m.event_indicators
        )
        .unwrap();
    }
    writeln!(x, "  </ModelVariables>").unwrap();
    writeln!(x, "  <ModelStructure>").unwrap();
    for a in vars.iter().filter(|a| a.var.causality == "output") {
        let deps: Vec<String> = output_dependencies(m, vars, a)
            .iter()
            .map(|k| vr3(k).to_string())
            .collect();
        writeln!(
            x,
            r#"    <Output valueReference="{}" dependencies="{}"/>"#,
            vr3(a),
            deps.join(" ")
        )
        .unwrap();
    }
    let states: Vec<&Assigned> = vars.iter().filter(|a| a.var.state).collect();
    let derivatives: Vec<&Assigned> = states
        .iter()
        .map(|st| {
            vars.iter()
                .find(|a| a.var.derivative.as_deref() == Some(st.var.name.as_str()))
                .expect("derivative")
        })
        .collect();
    for d in &derivatives {
        writeln!(
            x,
            r#"    <ContinuousStateDerivative valueReference="{}"/>"#,
            vr3(d)
        )
        .unwrap();
    }
    let knowns: Vec<&Assigned> = vars
        .iter()
        .filter(|a| matches!(a.var.causality.as_str(), "parameter" | "input"))
        .collect();
    let matches = |pattern: &str, name: &str| match pattern.strip_suffix(".*") {
        Some(prefix) => name.starts_with(prefix) && name[prefix.len()..].starts_with('.'),
        None => name == pattern,
    };
    for a in vars.iter().filter(|a| {
        let init = initial_of(a.var);
        let continuous_state = a.var.state || derivatives.iter().any(|d| d.index == a.index);
        ((a.var.causality == "output" || continuous_state)
            && (init == "approx" || init == "calculated"))
            || a.var.causality == "calculatedParameter"
    }) {
        let patterns = a.var.depends.as_ref().unwrap_or(&m.initial_depends);
        let deps: Vec<String> = knowns
            .iter()
            .filter(|k| patterns.iter().any(|p| matches(p, &k.var.name)))
            .map(|k| vr3(k).to_string())
            .collect();
        writeln!(
            x,
            r#"    <InitialUnknown valueReference="{}" dependencies="{}"/>"#,
            vr3(a),
            deps.join(" ")
        )
        .unwrap();
    }
    for k in 0..m.event_indicators {
        writeln!(
            x,
            r#"    <EventIndicator valueReference="{}"/>"#,
            first_indicator + k
        )
        .unwrap();
    }
    writeln!(x, "  </ModelStructure>").unwrap();
    writeln!(x, "</fmiModelDescription>").unwrap();
    x
}

fn rust_glue(t: &Table, vars: &[Assigned], guid: &str) -> String {
    let mut r = String::new();
    writeln!(
        r,
        "// Generated by build.rs from modelDescription/variables.toml. Do not edit."
    )
    .unwrap();
    writeln!(r, "pub const GUID: &str = {guid:?};").unwrap();
    writeln!(
        r,
        "/// Number of event indicators of Model Exchange.\npub const N_EVENT_INDICATORS: usize = {};",
        t.model.event_indicators
    )
    .unwrap();
    writeln!(
        r,
        "/// Number of continuous states of Model Exchange.\npub const N_CONTINUOUS_STATES: usize = {};",
        vars.iter().filter(|a| a.var.state).count()
    )
    .unwrap();
    writeln!(
        r,
        "pub const MODEL_IDENTIFIER: &str = {:?};",
        t.model.model_identifier
    )
    .unwrap();
    writeln!(
        r,
        "pub const DEFAULT_STOP_TIME: f64 = {};",
        real(t.model.stop_time)
    )
    .unwrap();
    let cats: Vec<String> = t
        .model
        .log_categories
        .iter()
        .map(|c| format!("{:?}", c.name))
        .collect();
    writeln!(
        r,
        "pub const LOG_CATEGORIES: &[&str] = &[{}];",
        cats.join(", ")
    )
    .unwrap();
    writeln!(r, "pub static VARIABLES: &[VarInfo] = &[").unwrap();
    for a in vars {
        let v = a.var;
        let base = &v.base;
        let caus = match v.causality.as_str() {
            "parameter" => "Parameter",
            "calculatedParameter" => "CalculatedParameter",
            "input" => "Input",
            "output" => "Output",
            "local" => "Local",
            "independent" => "Independent",
            o => panic!("{}: unknown causality {o}", v.name),
        };
        let vari = match v.variability.as_str() {
            "constant" => "Constant",
            "fixed" => "Fixed",
            "tunable" => "Tunable",
            "discrete" => "Discrete",
            "continuous" => "Continuous",
            o => panic!("{}: unknown variability {o}", v.name),
        };
        let init = match initial_of(v) {
            "exact" => "Exact",
            "approx" => "Approx",
            "calculated" => "Calculated",
            _ => "None",
        };
        let min = v
            .min
            .as_ref()
            .map(|x| real(num(x)))
            .unwrap_or_else(|| "f64::NEG_INFINITY".into());
        let max = v
            .max
            .as_ref()
            .map(|x| real(num(x)))
            .unwrap_or_else(|| "f64::INFINITY".into());
        let start = v
            .start
            .as_ref()
            .filter(|_| v.base != "String")
            .map(|x| real(num(x)))
            .unwrap_or_else(|| "0.0".into());
        writeln!(
            r,
            "    VarInfo {{ name: {:?}, vr: {}, index: {}, base: BaseType::{base}, causality: Causality::{caus}, variability: Variability::{vari}, initial: Initial::{init}, min: {min}, max: {max}, start: {start}, unit: {:?} }},",
            v.name,
            a.vr,
            a.index,
            v.unit.clone().unwrap_or_default()
        )
        .unwrap();
    }
    writeln!(r, "];").unwrap();
    writeln!(r, "pub const STRING_VR_BASE: u32 = {STRING_VR_BASE};").unwrap();
    for base in ["Real", "Integer", "Boolean", "String"] {
        let idx: Vec<String> = vars
            .iter()
            .filter(|a| a.var.base == base)
            .map(|a| (a.index - 1).to_string())
            .collect();
        writeln!(
            r,
            "pub static {}_BY_VR: &[usize] = &[{}];",
            base.to_uppercase(),
            idx.join(", ")
        )
        .unwrap();
    }
    // Getters and setters.
    for (base, ty, conv_get, conv_set) in [
        ("Real", "f64", "", ""),
        ("Integer", "i32", "", ""),
        ("Boolean", "bool", "", ""),
    ] {
        let lower = base.to_lowercase();
        writeln!(r, "#[allow(clippy::match_single_binding)]\npub fn get_{lower}(v: &Variables, vr: u32) -> Option<{ty}> {{\n    match vr {{").unwrap();
        for a in vars.iter().filter(|a| a.var.base == base) {
            writeln!(r, "        {} => Some({conv_get}v.{}),", a.vr, a.var.field).unwrap();
        }
        writeln!(r, "        _ => None,\n    }}\n}}").unwrap();
        writeln!(r, "#[allow(clippy::match_single_binding, unused_variables)]\npub fn set_{lower}(v: &mut Variables, vr: u32, x: {ty}) -> bool {{\n    match vr {{").unwrap();
        for a in vars.iter().filter(|a| {
            a.var.base == base && (a.var.causality == "parameter" || a.var.causality == "input")
        }) {
            writeln!(
                r,
                "        {} => {{ v.{} = {conv_set}x; true }}",
                a.vr, a.var.field
            )
            .unwrap();
        }
        writeln!(r, "        _ => false,\n    }}\n}}").unwrap();
    }
    writeln!(r, "/// The first Real output that is not finite (checked field by field, cheaply).\npub fn first_non_finite_output(v: &Variables) -> Option<&'static str> {{").unwrap();
    for a in vars
        .iter()
        .filter(|a| a.var.base == "Real" && a.var.causality == "output")
    {
        writeln!(
            r,
            "    if !v.{}.is_finite() {{ return Some({:?}); }}",
            a.var.field, a.var.name
        )
        .unwrap();
    }
    writeln!(r, "    None\n}}").unwrap();
    writeln!(r, "#[allow(clippy::match_single_binding)]\npub fn get_string(v: &Variables, vr: u32) -> Option<&str> {{\n    match vr {{").unwrap();
    for a in vars.iter().filter(|a| a.var.base == "String") {
        writeln!(r, "        {} => Some(v.{}.as_str()),", a.vr, a.var.field).unwrap();
    }
    writeln!(r, "        _ => None,\n    }}\n}}").unwrap();
    writeln!(r, "#[allow(clippy::match_single_binding, unused_variables)]\npub fn set_string(v: &mut Variables, vr: u32, x: &str) -> bool {{\n    match vr {{").unwrap();
    for a in vars.iter().filter(|a| {
        a.var.base == "String" && (a.var.causality == "parameter" || a.var.causality == "input")
    }) {
        writeln!(
            r,
            "        {} => {{ v.{} = x.to_string(); true }}",
            a.vr, a.var.field
        )
        .unwrap();
    }
    writeln!(r, "        _ => false,\n    }}\n}}").unwrap();
    writeln!(
        r,
        "/// Sets every parameter and input to its start value (set0 and the hopa scenario)."
    )
    .unwrap();
    writeln!(r, "pub fn apply_start_values(v: &mut Variables) {{").unwrap();
    for a in vars
        .iter()
        .filter(|a| a.var.causality == "parameter" || a.var.causality == "input")
    {
        let s = a.var.start.as_ref().expect("start");
        let lit = match a.var.base.as_str() {
            "Real" => real(num(s)),
            "Integer" => format!("{}", num(s) as i64),
            "String" => format!("{:?}.to_string()", text(s)),
            _ => format!("{}", num(s) != 0.0),
        };
        writeln!(r, "    v.{} = {lit};", a.var.field).unwrap();
    }
    writeln!(r, "}}").unwrap();
    r
}

fn documentation(template: &str, t: &Table, vars: &[Assigned], guid: &str) -> String {
    let mut rows = String::new();
    for a in vars {
        let v = a.var;
        let val = |x: &Option<toml::Value>| {
            x.as_ref()
                .map(|x| {
                    if v.base == "Real" {
                        real(num(x))
                    } else if v.base == "String" {
                        format!("\"{}\"", text(x))
                    } else {
                        format!("{}", x)
                    }
                })
                .unwrap_or_default()
        };
        writeln!(
            rows,
            "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
            esc(&v.name),
            v.base,
            a.vr,
            v.causality,
            v.variability,
            esc(v.unit.as_deref().unwrap_or("")),
            esc(&val(&v.start)),
            esc(&val(&v.min)),
            esc(&val(&v.max)),
            esc(&v.desc),
            esc(v.src.as_deref().unwrap_or(""))
        )
        .unwrap();
    }
    template
        .replace("{{VARIABLE_ROWS}}", &rows)
        .replace("{{GUID}}", guid)
        .replace("{{MODEL_NAME}}", &esc(&t.model.name))
        .replace("{{VERSION}}", &esc(&t.model.version))
}

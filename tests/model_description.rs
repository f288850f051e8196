//! The checked-in modelDescription.xml (FMI 2.0 and 3.0) and documentation/index.html must be exactly what
//! build.rs generates from the variable table, and the XML must follow the FMI 2.0 rules
//! (checked here independently of the generator). Run with ORCA_BLESS=1 to refresh the copies.

use quick_xml::events::Event;
use quick_xml::Reader;
use std::collections::{BTreeMap, BTreeSet};

const GENERATED_XML: &str = include_str!(concat!(env!("OUT_DIR"), "/modelDescription.xml"));
const GENERATED_HTML: &str = include_str!(concat!(env!("OUT_DIR"), "/index.html"));
const GENERATED_XML3: &str = include_str!(concat!(env!("OUT_DIR"), "/modelDescription3.xml"));

fn check_copy(generated: &str, rel: &str) {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(rel);
    if std::env::var("ORCA_BLESS").as_deref() == Ok("1") {
        std::fs::write(&path, generated).unwrap();
    }
    let checked_in = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(checked_in == generated, "{rel} is stale: it differs from what build.rs generates from modelDescription/variables.toml. Run `ORCA_BLESS=1 cargo test --test model_description` and commit the result.");
}

#[test]
fn checked_in_model_description_is_fresh() {
    check_copy(GENERATED_XML, "modelDescription/modelDescription.xml");
}

/// The FMI 3.0 description, generated from the same table (validated by fmpy in
/// tests/python/test_fmi3_fmu_fmpy.py).
#[test]
fn checked_in_fmi3_model_description_is_fresh() {
    check_copy(GENERATED_XML3, "modelDescription/modelDescription3.xml");
}

#[test]
fn checked_in_documentation_is_fresh() {
    check_copy(GENERATED_HTML, "fmu/documentation/index.html");
}

#[derive(Debug, Default, Clone)]
struct Var {
    name: String,
    causality: String,
    variability: String,
    initial: Option<String>,
    base: String,
    attrs: BTreeMap<String, String>,
    /// The ScalarVariable's valueReference attribute.
    vr: Option<String>,
}

struct Parsed {
    vars: Vec<Var>,
    units: BTreeMap<String, BTreeSet<String>>,
    outputs: Vec<usize>,
    initial_unknowns: Vec<usize>,
    derivatives: Vec<usize>,
    initial_dependencies: Vec<Vec<usize>>,
    output_dependencies: Vec<Vec<usize>>,
    root: BTreeMap<String, String>,
    cosim: BTreeMap<String, String>,
    me: BTreeMap<String, String>,
}

fn attrs(e: &quick_xml::events::BytesStart) -> BTreeMap<String, String> {
    e.attributes()
        .map(|a| {
            let a = a.unwrap();
            (
                a.key.into_inner().to_string(),
                quick_xml::escape::unescape(&a.value).unwrap().into_owned(),
            )
        })
        .collect()
}

fn parse() -> Parsed {
    let mut r = Reader::from_str(GENERATED_XML);
    let mut p = Parsed {
        vars: vec![],
        units: BTreeMap::new(),
        outputs: vec![],
        initial_unknowns: vec![],
        derivatives: vec![],
        initial_dependencies: vec![],
        output_dependencies: vec![],
        root: BTreeMap::new(),
        cosim: BTreeMap::new(),
        me: BTreeMap::new(),
    };
    let mut section = String::new();
    let mut unit = String::new();
    loop {
        match r.read_event().unwrap() {
            Event::Eof => break,
            Event::Start(e) | Event::Empty(e) => {
                let name = e.name().into_inner().to_string();
                let a = attrs(&e);
                match name.as_str() {
                    "fmiModelDescription" => p.root = a,
                    "CoSimulation" => p.cosim = a,
                    "ModelExchange" => p.me = a,
                    "Unit" => {
                        unit = a["name"].clone();
                        p.units.insert(unit.clone(), BTreeSet::new());
                    }
                    "DisplayUnit" => {
                        p.units.get_mut(&unit).unwrap().insert(a["name"].clone());
                    }
                    "ScalarVariable" => p.vars.push(Var {
                        name: a["name"].clone(),
                        causality: a.get("causality").cloned().unwrap_or("local".into()),
                        variability: a.get("variability").cloned().unwrap_or("continuous".into()),
                        initial: a.get("initial").cloned(),
                        vr: a.get("valueReference").cloned(),
                        ..Default::default()
                    }),
                    "Real" | "Integer" | "Boolean" | "String"
                        if !p.vars.is_empty() && section.is_empty() =>
                    {
                        let v = p.vars.last_mut().unwrap();
                        v.base = name.clone();
                        v.attrs = a;
                    }
                    "Outputs" | "InitialUnknowns" | "Derivatives" => section = name.clone(),
                    "Unknown" => {
                        let idx: usize = a["index"].parse().unwrap();
                        // No unknown claims to depend on no known wrongly (`dependencies=""`
                        // everywhere was false: the initial values depend on the parameters,
                        // the Model Exchange outputs on the states and inputs). Outputs and
                        // Derivatives omit the attribute (every known); InitialUnknowns list
                        // their declared knowns (checked against perturbations in
                        // tests/dependencies.rs).
                        let deps = a.get("dependencies");
                        match section.as_str() {
                            "InitialUnknowns" => p.initial_dependencies.push(
                                deps.expect("InitialUnknowns list their dependencies")
                                    .split_whitespace()
                                    .map(|d| d.parse().unwrap())
                                    .collect(),
                            ),
                            "Outputs" => p.output_dependencies.push(
                                deps.expect("Outputs list their dependencies")
                                    .split_whitespace()
                                    .map(|d| d.parse().unwrap())
                                    .collect(),
                            ),
                            _ => assert_eq!(deps, None, "{section}: no false independence"),
                        }
                        match section.as_str() {
                            "Outputs" => p.outputs.push(idx),
                            "Derivatives" => p.derivatives.push(idx),
                            _ => p.initial_unknowns.push(idx),
                        }
                    }
                    _ => {}
                }
            }
            Event::End(e) => {
                if matches!(
                    e.name().into_inner(),
                    "Outputs" | "InitialUnknowns" | "Derivatives"
                ) {
                    section.clear();
                }
            }
            _ => {}
        }
    }
    p
}

#[test]
fn xml_follows_the_fmi2_rules() {
    let p = parse();
    assert_eq!(p.root["fmiVersion"], "2.0");
    assert_eq!(p.root["variableNamingConvention"], "structured");
    assert!(p.root["generationDateAndTime"].ends_with('Z'));
    assert_eq!(p.root["guid"], orca_rally_car::variables::GUID);
    assert_eq!(p.cosim["modelIdentifier"], "OrcaRallyCar");
    for flag in [
        "canHandleVariableCommunicationStepSize",
        "canGetAndSetFMUstate",
        "canSerializeFMUstate",
        "canNotUseMemoryManagementFunctions",
    ] {
        assert_eq!(p.cosim[flag], "true", "{flag}");
    }
    // Outputs: exactly the causality=output variables, in index order.
    let expect_outputs: Vec<usize> = p
        .vars
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == "output")
        .map(|(k, _)| k + 1)
        .collect();
    assert_eq!(p.outputs, expect_outputs);
    // Model Exchange: 16 states, each with its derivative variable; Derivatives lists the
    // derivative variables in state order.
    assert_eq!(p.me["modelIdentifier"], "OrcaRallyCar");
    assert_eq!(p.root["numberOfEventIndicators"], "36");
    let states: Vec<usize> = p
        .derivatives
        .iter()
        .map(|&d| p.vars[d - 1].attrs["derivative"].parse().unwrap())
        .collect();
    assert_eq!(states.len(), 16);
    for (&d, &st) in p.derivatives.iter().zip(&states) {
        let (dv, sv) = (&p.vars[d - 1], &p.vars[st - 1]);
        assert_eq!(dv.name, format!("der({})", sv.name));
        assert_eq!(
            (dv.variability.as_str(), sv.variability.as_str()),
            ("continuous", "continuous")
        );
    }
    // InitialUnknowns: outputs with initial approx/calculated (the default for non-constant
    // outputs), every calculatedParameter, and (FMI 2.0 3.2.2, for Model Exchange) the
    // continuous states and their derivatives with initial approx/calculated; sorted, no
    // duplicates.
    let expect_iu: Vec<usize> = p
        .vars
        .iter()
        .enumerate()
        .filter(|(k, v)| {
            let init = v.initial.clone().unwrap_or_else(|| {
                if v.variability == "constant" {
                    "exact".into()
                } else {
                    "calculated".into()
                }
            });
            (v.causality == "output" && init != "exact")
                || v.causality == "calculatedParameter"
                || ((states.contains(&(k + 1)) || p.derivatives.contains(&(k + 1)))
                    && init != "exact")
        })
        .map(|(k, _)| k + 1)
        .collect();
    assert_eq!(p.initial_unknowns, expect_iu);
    // Dependencies of outputs are knowns of Model Exchange and communication points: inputs
    // and continuous states.
    for deps in &p.output_dependencies {
        for &d in deps {
            let v = &p.vars[d - 1];
            assert!(
                v.causality == "input" || states.contains(&d),
                "{} is not a known of an output",
                v.name
            );
        }
    }
    // Dependencies of initial values are knowns of Initialization Mode: parameters and inputs.
    for deps in &p.initial_dependencies {
        for &d in deps {
            let c = p.vars[d - 1].causality.as_str();
            assert!(
                c == "parameter" || c == "input",
                "{} is not a known",
                p.vars[d - 1].name
            );
        }
    }
    assert!(expect_iu
        .iter()
        .any(|&k| p.vars[k - 1].causality == "calculatedParameter"));
    let mut names = BTreeSet::new();
    let mut vrs = BTreeSet::new();
    for v in &p.vars {
        assert!(names.insert(v.name.clone()), "duplicate name {}", v.name);
        // FMI 2.0: a value reference identifies a variable within its base type (the FMU
        // declares no aliases, so no two variables share one).
        let vr = v.vr.clone();
        assert!(vr.is_some(), "{} has no valueReference", v.name);
        assert!(
            vrs.insert((v.base.clone(), vr.clone())),
            "{} reuses the {} value reference {:?}",
            v.name,
            v.base,
            vr
        );
        if v.base != "Real" {
            assert_ne!(
                v.variability, "continuous",
                "{} is not Real and cannot be continuous",
                v.name
            );
        }
        if let Some(u) = v.attrs.get("unit") {
            assert!(
                p.units.contains_key(u),
                "{}: unit {u} is not defined",
                v.name
            );
            if let Some(d) = v.attrs.get("displayUnit") {
                assert!(
                    p.units[u].contains(d),
                    "{}: display unit {d} is not defined for {u}",
                    v.name
                );
            }
        }
        let needs_start = matches!(v.causality.as_str(), "parameter" | "input");
        assert_eq!(
            v.attrs.contains_key("start"),
            needs_start,
            "{}: start attribute",
            v.name
        );
        if let (Some(s), Some(mn), Some(mx)) =
            (v.attrs.get("start"), v.attrs.get("min"), v.attrs.get("max"))
        {
            let (s, mn, mx): (f64, f64, f64) =
                (s.parse().unwrap(), mn.parse().unwrap(), mx.parse().unwrap());
            assert!(mn <= s && s <= mx, "{}: start outside [min, max]", v.name);
        }
        assert!(!GENERATED_XML.contains("NaN") && !GENERATED_XML.contains("inf\""));
    }
    let find = |n: &str| {
        p.vars
            .iter()
            .find(|v| v.name == n)
            .unwrap_or_else(|| panic!("variable {n} missing"))
    };
    assert_eq!(find("body.pitch").attrs["unit"], "rad");
    assert_eq!(find("body.pitch").attrs["displayUnit"], "deg");
    assert_eq!(find("seat.az").attrs["unit"], "m/s2");
    assert_eq!(find("seat.az").attrs["displayUnit"], "g");
    assert_eq!(find("time").causality, "independent");
    assert!(!find("time").attrs.contains_key("start"));
    assert_eq!(find("road.profile").base, "Integer");
    assert_eq!(find("driver.torque_front").causality, "input");
    for required in [
        "road.height",
        "road.length",
        "road.start",
        "vehicle.v0",
        "damper.front.d1",
        "damper.rear.d4",
        "solver.rtol",
        "tyre.Ct",
        "seat.x",
        "driver.torque_rear",
        "body.x",
        "body.z",
        "body.vx",
        "suspension.front.stroke",
        "suspension.rear.velocity",
        "tyre.front.Fz",
        "damper.rear.force",
        "objective.peak_pitch",
        "objective.peak_az",
        "objective.std_az",
        "objective.std_Fz_front",
        "objective.std_Fz_rear",
        "objective.max_std_Fz",
    ] {
        find(required);
    }
}

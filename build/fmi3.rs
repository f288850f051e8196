//! The FMI 3.0 model description (`modelDescription3.xml`) from the same table: value
//! references are the variables' positions (unique across types, as FMI 3.0 requires), the
//! instantiation token is the FMI 2.0 GUID, and the event indicators are declared as
//! Float64 variables after the table's own.

use super::*;

pub(crate) fn model_description3(t: &Table, vars: &[Assigned], guid: &str) -> String {
    let m = &t.model;
    assert_eq!(
        2 * m.event_indicator_names.len(),
        m.event_indicators,
        "event_indicator_names must name the event indicators of one axle"
    );
    let mut x = String::new();
    writeln!(x, r#"<?xml version="1.0" encoding="UTF-8"?>"#).unwrap();
    writeln!(
        x,
        r#"<fmiModelDescription {}>"#,
        root_attributes(m, "3.0", "instantiationToken", guid)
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
        let derivative = v
            .derivative
            .as_ref()
            .map(|of| vr3(vars.iter().find(|b| &b.var.name == of).expect("state")));
        attrs.push_str(&value_attributes(v, derivative));
        match (start_value(v), v.base.as_str()) {
            (Some(s), "String") => {
                writeln!(x, r#"    <String {attrs}><Start value="{s}"/></String>"#).unwrap()
            }
            (Some(s), _) => writeln!(x, r#"    <{element} {attrs} start="{s}"/>"#).unwrap(),
            (None, _) => writeln!(x, "    <{element} {attrs}/>").unwrap(),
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
        unknown3(&mut x, "Output", a, &output_dependencies(m, vars, a));
    }
    let derivatives = derivatives(vars);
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
    for a in vars.iter().filter(|a| is_initial_unknown(a, &derivatives)) {
        let patterns = a.var.depends.as_ref().unwrap_or(&m.initial_depends);
        let deps: Vec<&Assigned> = knowns
            .iter()
            .copied()
            .filter(|k| patterns.iter().any(|p| pattern_matches(p, &k.var.name)))
            .collect();
        unknown3(&mut x, "InitialUnknown", a, &deps);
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

/// One ModelStructure entry of FMI 3.0 (`Output` or `InitialUnknown`) with its
/// dependencies by value reference.
fn unknown3(x: &mut String, element: &str, a: &Assigned, deps: &[&Assigned]) {
    let deps: Vec<String> = deps.iter().map(|k| vr3(k).to_string()).collect();
    writeln!(
        x,
        r#"    <{element} valueReference="{}" dependencies="{}"/>"#,
        vr3(a),
        deps.join(" ")
    )
    .unwrap();
}

/// A variable's FMI 3.0 value reference: its 0-based index (unique across types).
fn vr3(a: &Assigned) -> usize {
    a.index - 1
}

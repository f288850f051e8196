//! The FMI 2.0 model description (`modelDescription.xml`) from the variable table: the
//! capability flags of both interfaces, `ScalarVariable` elements with FMI 2.0's value
//! references (numbered per type), and the model structure by index.

use super::*;

pub(crate) fn model_description(t: &Table, vars: &[Assigned], guid: &str) -> String {
    let m = &t.model;
    let mut x = String::new();
    writeln!(x, r#"<?xml version="1.0" encoding="UTF-8"?>"#).unwrap();
    writeln!(
        x,
        r#"<fmiModelDescription {} numberOfEventIndicators="{}">"#,
        root_attributes(m, "2.0", "guid", guid),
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
        let derivative = v.derivative.as_ref().map(|of| {
            vars.iter()
                .find(|b| &b.var.name == of && b.var.state)
                .unwrap_or_else(|| panic!("{}: {of} is not a state", v.name))
                .index
        });
        let mut inner = value_attributes(v, derivative);
        if let Some(s) = start_value(v) {
            write!(inner, r#" start="{s}""#).unwrap();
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
        unknown_with_dependencies(&mut x, a.index, output_dependencies(m, vars, a).into_iter());
    }
    writeln!(x, "    </Outputs>").unwrap();
    let derivatives = derivatives(vars);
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
        .filter(|a| is_initial_unknown(a, &derivatives))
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
    if !initial_unknowns.is_empty() {
        writeln!(x, "    <InitialUnknowns>").unwrap();
        for a in initial_unknowns {
            let patterns = a.var.depends.as_ref().unwrap_or(&m.initial_depends);
            for p in patterns {
                assert!(
                    knowns.iter().any(|k| pattern_matches(p, &k.var.name)),
                    "{}: the dependency pattern {p} matches no parameter or input",
                    a.var.name
                );
            }
            let deps = knowns
                .iter()
                .filter(|k| patterns.iter().any(|p| pattern_matches(p, &k.var.name)));
            unknown_with_dependencies(&mut x, a.index, deps.copied());
        }
        writeln!(x, "    </InitialUnknowns>").unwrap();
    }
    writeln!(x, "  </ModelStructure>").unwrap();
    writeln!(x, "</fmiModelDescription>").unwrap();
    x
}

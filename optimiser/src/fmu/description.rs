//! The parts of an FMI 2.0 `modelDescription.xml` an importer needs, read with quick-xml and
//! serde, and checked for what the standard requires of them.

use super::{near_matches, FmuError};
use serde::Deserialize;
use std::collections::HashMap;

#[derive(Debug, Deserialize)]
struct Root {
    #[serde(rename = "@fmiVersion")]
    fmi_version: String,
    #[serde(rename = "@modelName")]
    model_name: String,
    #[serde(rename = "@guid")]
    guid: String,
    #[serde(rename = "@description")]
    description: Option<String>,
    #[serde(rename = "@generationTool")]
    generation_tool: Option<String>,
    #[serde(rename = "CoSimulation")]
    co_simulation: Option<CoSim>,
    #[serde(rename = "ModelExchange")]
    model_exchange: Option<serde::de::IgnoredAny>,
    #[serde(rename = "DefaultExperiment")]
    default_experiment: Option<DefaultExperiment>,
    #[serde(rename = "ModelVariables")]
    model_variables: ModelVariables,
    #[serde(rename = "UnitDefinitions")]
    unit_definitions: Option<UnitDefinitions>,
}

#[derive(Debug, Deserialize)]
struct UnitDefinitions {
    #[serde(rename = "Unit", default)]
    units: Vec<RawUnit>,
}

#[derive(Debug, Deserialize)]
struct RawUnit {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "DisplayUnit", default)]
    display: Vec<RawDisplayUnit>,
}

#[derive(Debug, Deserialize)]
struct RawDisplayUnit {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "@factor")]
    factor: Option<f64>,
    #[serde(rename = "@offset")]
    offset: Option<f64>,
}

/// How a value is shown: in `unit`, as `factor * value + offset` (FMI 2.0 §2.2.2).
#[derive(Debug, Clone, PartialEq)]
pub struct Display {
    /// The unit shown (the display unit, or the variable's own unit, or "" for none).
    pub unit: String,
    pub factor: f64,
    pub offset: f64,
}

impl Display {
    /// The value in the display unit.
    pub fn apply(&self, value: f64) -> f64 {
        self.factor * value + self.offset
    }

    /// `" [unit]"`, or nothing for a dimensionless value.
    pub fn bracket(&self) -> String {
        if self.unit.is_empty() || self.unit == "1" {
            String::new()
        } else {
            format!(" [{}]", self.unit)
        }
    }
}

#[derive(Debug, Deserialize)]
struct CoSim {
    #[serde(rename = "@modelIdentifier")]
    model_identifier: String,
    #[serde(rename = "@canHandleVariableCommunicationStepSize", default)]
    can_handle_variable_step: Option<String>,
    #[serde(rename = "@canGetAndSetFMUstate", default)]
    can_get_and_set_state: Option<String>,
}

/// DefaultExperiment of the model description.
#[derive(Debug, Clone, Copy, Default, Deserialize, PartialEq)]
pub struct DefaultExperiment {
    #[serde(rename = "@startTime")]
    pub start_time: Option<f64>,
    #[serde(rename = "@stopTime")]
    pub stop_time: Option<f64>,
    #[serde(rename = "@tolerance")]
    pub tolerance: Option<f64>,
    #[serde(rename = "@stepSize")]
    pub step_size: Option<f64>,
}

#[derive(Debug, Deserialize)]
struct ModelVariables {
    #[serde(rename = "ScalarVariable", default)]
    variables: Vec<RawVariable>,
}

#[derive(Debug, Deserialize)]
struct TypeAttrs {
    #[serde(rename = "@start")]
    start: Option<String>,
    #[serde(rename = "@min")]
    min: Option<String>,
    #[serde(rename = "@max")]
    max: Option<String>,
    #[serde(rename = "@unit")]
    unit: Option<String>,
    #[serde(rename = "@displayUnit")]
    display_unit: Option<String>,
}

#[derive(Debug, Deserialize)]
struct RawVariable {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "@valueReference")]
    value_reference: u32,
    #[serde(rename = "@causality", default)]
    causality: Option<String>,
    #[serde(rename = "@variability", default)]
    variability: Option<String>,
    #[serde(rename = "@description", default)]
    description: Option<String>,
    #[serde(rename = "Real")]
    real: Option<TypeAttrs>,
    #[serde(rename = "Integer")]
    integer: Option<TypeAttrs>,
    #[serde(rename = "Boolean")]
    boolean: Option<TypeAttrs>,
    #[serde(rename = "String")]
    string: Option<TypeAttrs>,
    #[serde(rename = "Enumeration")]
    enumeration: Option<TypeAttrs>,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
    String,
}

#[derive(Debug, Clone, PartialEq)]
pub struct ScalarVariable {
    pub name: String,
    pub value_reference: u32,
    pub var_type: VarType,
    pub causality: String,
    pub variability: String,
    pub description: String,
    pub start: Option<f64>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub unit: Option<String>,
    /// The unit to show values in (`displayUnit`), when declared.
    pub display_unit: Option<String>,
}

#[derive(Debug, Clone)]
pub struct ModelDescription {
    pub fmi_version: String,
    pub model_name: String,
    /// The model's own description and the tool that generated it, when given.
    pub description: String,
    pub generation_tool: String,
    pub guid: String,
    pub model_identifier: String,
    pub can_handle_variable_step: bool,
    pub can_get_and_set_state: bool,
    pub default_experiment: DefaultExperiment,
    pub variables: Vec<ScalarVariable>,
    /// Display units by (unit, display unit): factor and offset.
    pub display_units: HashMap<(String, String), (f64, f64)>,
    by_name: HashMap<String, usize>,
}

/// Largest model description read [bytes].
pub const MAX_DESCRIPTION_BYTES: usize = 64 << 20;
/// Deepest element nesting accepted (FMI's own structure is 4 deep; vendor annotations may
/// add some).
pub const MAX_DEPTH: usize = 64;

/// Refuses what no FMI model description holds and what could exhaust the reader: a huge
/// file, a DOCTYPE (entity definitions and their expansion), deep nesting.
fn screen(xml: &str) -> Result<(), FmuError> {
    if xml.len() > MAX_DESCRIPTION_BYTES {
        return Err(FmuError::InvalidDescription(format!(
            "modelDescription.xml is {} bytes, over the limit of {MAX_DESCRIPTION_BYTES}",
            xml.len()
        )));
    }
    let mut reader = quick_xml::Reader::from_str(xml);
    let mut depth = 0usize;
    loop {
        match reader.read_event() {
            Ok(quick_xml::events::Event::Start(_)) => {
                depth += 1;
                if depth > MAX_DEPTH {
                    return Err(FmuError::InvalidDescription(format!(
                        "elements nest deeper than {MAX_DEPTH} levels"
                    )));
                }
            }
            Ok(quick_xml::events::Event::End(_)) => depth = depth.saturating_sub(1),
            Ok(quick_xml::events::Event::DocType(_)) => {
                return Err(FmuError::InvalidDescription(
                    "a DOCTYPE declaration (entity definitions) is not allowed in an FMI model description".into(),
                ))
            }
            Ok(quick_xml::events::Event::Eof) => return Ok(()),
            Ok(_) => {}
            Err(e) => return Err(FmuError::MalformedXml(e.to_string())),
        }
    }
}

fn parse_num(v: &Option<String>, what: &str, var: &str) -> Result<Option<f64>, FmuError> {
    match v {
        None => Ok(None),
        Some(s) => match s.trim() {
            "true" => Ok(Some(1.0)),
            "false" => Ok(Some(0.0)),
            t => t.parse::<f64>().map(Some).map_err(|_| {
                FmuError::InvalidDescription(format!(
                    "variable {var}: {what}=\"{s}\" is not a number"
                ))
            }),
        },
    }
}

impl ModelDescription {
    pub fn parse(xml: &str) -> Result<ModelDescription, FmuError> {
        screen(xml)?;
        let root: Root =
            quick_xml::de::from_str(xml).map_err(|e| FmuError::MalformedXml(e.to_string()))?;
        if root.fmi_version.trim() != "2.0" {
            return Err(FmuError::InvalidDescription(format!(
                "fmiVersion is \"{}\"; only FMI 2.0 is supported",
                root.fmi_version
            )));
        }
        let Some(cs) = root.co_simulation else {
            let _ = root.model_exchange;
            return Err(FmuError::NotCoSimulation);
        };
        if cs.model_identifier.is_empty()
            || !cs
                .model_identifier
                .chars()
                .all(|c| c.is_ascii_alphanumeric() || c == '_')
        {
            return Err(FmuError::InvalidDescription(format!(
                "modelIdentifier \"{}\" is not a C identifier",
                cs.model_identifier
            )));
        }
        let mut variables = Vec::new();
        let mut by_name = HashMap::new();
        for raw in root.model_variables.variables {
            let (var_type, attrs) = match (
                &raw.real,
                &raw.integer,
                &raw.boolean,
                &raw.string,
                &raw.enumeration,
            ) {
                (Some(a), None, None, None, None) => (VarType::Real, a),
                (None, Some(a), None, None, None) => (VarType::Integer, a),
                (None, None, Some(a), None, None) => (VarType::Boolean, a),
                (None, None, None, Some(a), None) => (VarType::String, a),
                (None, None, None, None, Some(a)) => (VarType::Integer, a),
                _ => {
                    return Err(FmuError::InvalidDescription(format!(
                        "variable {} must have exactly one type element",
                        raw.name
                    )))
                }
            };
            if raw.name.is_empty() {
                return Err(FmuError::InvalidDescription(
                    "a variable has an empty name".into(),
                ));
            }
            let (start, min, max) = if var_type == VarType::String {
                (None, None, None)
            } else {
                (
                    parse_num(&attrs.start, "start", &raw.name)?,
                    parse_num(&attrs.min, "min", &raw.name)?,
                    parse_num(&attrs.max, "max", &raw.name)?,
                )
            };
            let v = ScalarVariable {
                name: raw.name.clone(),
                value_reference: raw.value_reference,
                var_type,
                causality: raw.causality.unwrap_or_else(|| "local".into()),
                variability: raw.variability.unwrap_or_else(|| "continuous".into()),
                description: raw.description.unwrap_or_default(),
                start,
                min,
                max,
                unit: attrs.unit.clone(),
                display_unit: attrs.display_unit.clone(),
            };
            if by_name.insert(v.name.clone(), variables.len()).is_some() {
                return Err(FmuError::InvalidDescription(format!(
                    "variable name {} is not unique",
                    v.name
                )));
            }
            variables.push(v);
        }
        let mut display_units = HashMap::new();
        for u in root.unit_definitions.map(|d| d.units).unwrap_or_default() {
            for d in u.display {
                let (factor, offset) = (d.factor.unwrap_or(1.0), d.offset.unwrap_or(0.0));
                if !factor.is_finite() || factor == 0.0 || !offset.is_finite() {
                    return Err(FmuError::InvalidDescription(format!(
                        "display unit {} of {}: factor {factor} and offset {offset} must be finite, the factor non-zero",
                        d.name, u.name
                    )));
                }
                display_units.insert((u.name.clone(), d.name), (factor, offset));
            }
        }
        Ok(ModelDescription {
            display_units,
            fmi_version: root.fmi_version.trim().to_string(),
            description: root.description.unwrap_or_default(),
            generation_tool: root.generation_tool.unwrap_or_default(),
            model_name: root.model_name,
            guid: root.guid,
            model_identifier: cs.model_identifier,
            can_handle_variable_step: cs.can_handle_variable_step.as_deref() == Some("true"),
            can_get_and_set_state: cs.can_get_and_set_state.as_deref() == Some("true"),
            default_experiment: root.default_experiment.unwrap_or_default(),
            variables,
            by_name,
        })
    }

    /// Looks a variable up by name; the error lists near matches.
    pub fn variable(&self, name: &str) -> Result<&ScalarVariable, FmuError> {
        match self.by_name.get(name) {
            Some(&k) => Ok(&self.variables[k]),
            None => {
                let near = near_matches(name, self.variables.iter().map(|v| v.name.as_str()));
                let hint = if near.is_empty() {
                    String::new()
                } else {
                    format!("; did you mean: {}?", near.join(", "))
                };
                Err(FmuError::UnknownVariable {
                    name: name.to_string(),
                    hint,
                })
            }
        }
    }

    /// How `v`'s values are shown: in its declared display unit when the unit definitions
    /// give its factor, else in its own unit.
    ///
    /// ```
    /// use orca_optimiser::fmu::ModelDescription;
    /// let md = ModelDescription::parse(orca_optimiser::embedded::MODEL_DESCRIPTION).unwrap();
    /// let pitch = md.display(md.variable("body.pitch").unwrap());
    /// assert_eq!(pitch.unit, "deg");
    /// assert!((pitch.apply(std::f64::consts::PI) - 180.0).abs() < 1e-12);
    /// assert_eq!(md.display(md.variable("suspension.rear.stroke").unwrap()).unit, "m");
    /// ```
    pub fn display(&self, v: &ScalarVariable) -> Display {
        let unit = v.unit.clone().unwrap_or_default();
        if let Some(d) = &v.display_unit {
            if let Some(&(factor, offset)) = self.display_units.get(&(unit.clone(), d.clone())) {
                return Display {
                    unit: d.clone(),
                    factor,
                    offset,
                };
            }
        }
        Display {
            unit,
            factor: 1.0,
            offset: 0.0,
        }
    }

    /// [`ModelDescription::display`] by name; a name the FMU lacks shows as is, unitless.
    pub fn display_of(&self, name: &str) -> Display {
        self.variable(name).map_or(
            Display {
                unit: String::new(),
                factor: 1.0,
                offset: 0.0,
            },
            |v| self.display(v),
        )
    }

    pub fn outputs(&self) -> impl Iterator<Item = &ScalarVariable> {
        self.variables.iter().filter(|v| v.causality == "output")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const XML: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="M" guid="{1}">
  <CoSimulation modelIdentifier="M_1" canHandleVariableCommunicationStepSize="true"/>
  <DefaultExperiment startTime="0" stopTime="2" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="k" valueReference="1" causality="parameter" variability="fixed"><Real start="2.5" min="0" max="10" unit="N/m"/></ScalarVariable>
    <ScalarVariable name="n" valueReference="0" causality="parameter" variability="fixed"><Integer start="3"/></ScalarVariable>
    <ScalarVariable name="y" valueReference="2" causality="output"><Real/></ScalarVariable>
  </ModelVariables>
  <ModelStructure><Outputs><Unknown index="3"/></Outputs></ModelStructure>
</fmiModelDescription>"#;

    #[test]
    fn parses_variables_and_experiment() {
        let md = ModelDescription::parse(XML).unwrap();
        assert_eq!(md.model_identifier, "M_1");
        assert!(md.can_handle_variable_step);
        assert_eq!(md.default_experiment.stop_time, Some(2.0));
        let k = md.variable("k").unwrap();
        assert_eq!(
            (k.value_reference, k.start, k.max),
            (1, Some(2.5), Some(10.0))
        );
        assert_eq!(md.variable("n").unwrap().var_type, VarType::Integer);
        assert_eq!(md.outputs().count(), 1);
        let err = md.variable("kk").unwrap_err().to_string();
        assert!(err.contains("did you mean: k"), "{err}");
    }

    #[test]
    fn rejects_model_exchange_only_and_garbage() {
        let me = XML.replace(r#"<CoSimulation modelIdentifier="M_1" canHandleVariableCommunicationStepSize="true"/>"#, r#"<ModelExchange modelIdentifier="M_1"/>"#);
        assert!(matches!(
            ModelDescription::parse(&me),
            Err(FmuError::NotCoSimulation)
        ));
        assert!(matches!(
            ModelDescription::parse("<fmiModelDescription"),
            Err(FmuError::MalformedXml(_))
        ));
        let no_guid = XML.replace(r#" guid="{1}""#, "");
        assert!(matches!(
            ModelDescription::parse(&no_guid),
            Err(FmuError::MalformedXml(_))
        ));
        let v1 = XML.replace(r#"fmiVersion="2.0""#, r#"fmiVersion="1.0""#);
        assert!(matches!(
            ModelDescription::parse(&v1),
            Err(FmuError::InvalidDescription(_))
        ));
    }
}

//! The model description of an FMI 2.0 or FMI 3.0 FMU as typed Rust: variables with typed
//! causality, variability and initial, units and display units, start/min/max (taking what
//! a declared type gives), the model structure and the default experiment. Read with
//! quick-xml and serde after a screening pass that refuses what could exhaust the reader, and
//! checked for what the standards require.

use crate::{near_matches, FmuError};
use serde::de::IgnoredAny;
use serde::Deserialize;
use std::collections::HashMap;
use std::fmt;

mod common;
mod fmi2;
mod fmi3;
mod validation;

use common::invalid;
use fmi2::parse2;
use fmi2::Root2;
use fmi3::parse3;
use validation::screen;
pub use validation::{MAX_DEPTH, MAX_DESCRIPTION_BYTES};

/// The FMI version of a model description.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum FmiVersion {
    V2,
    V3,
}

impl fmt::Display for FmiVersion {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            FmiVersion::V2 => "2.0",
            FmiVersion::V3 => "3.0",
        })
    }
}

macro_rules! fmi_enum {
    ($(#[$doc:meta])* $name:ident { $($variant:ident = $text:literal),+ $(,)? }) => {
        $(#[$doc])*
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
        pub enum $name {
            $($variant),+
        }

        impl $name {
            /// The attribute value as the model description spells it.
            pub fn as_str(&self) -> &'static str {
                match self {
                    $($name::$variant => $text),+
                }
            }

            /// Reads the attribute value; `None` for a value the standards do not define.
            pub fn parse(text: &str) -> Option<$name> {
                match text {
                    $($text => Some($name::$variant),)+
                    _ => None,
                }
            }
        }

        impl fmt::Display for $name {
            fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.pad(self.as_str())
            }
        }
    };
}

fmi_enum!(
    /// `causality` (FMI 2.0 §2.2.7, FMI 3.0 §2.4.7.4); `structuralParameter` is FMI 3.0's.
    ///
    /// ```
    /// use fmi_import::Causality;
    /// assert_eq!(Causality::parse("calculatedParameter"), Some(Causality::CalculatedParameter));
    /// assert_eq!(Causality::Output.to_string(), "output");
    /// assert_eq!(Causality::parse("outptu"), None);
    /// ```
    Causality {
        Parameter = "parameter",
        CalculatedParameter = "calculatedParameter",
        StructuralParameter = "structuralParameter",
        Input = "input",
        Output = "output",
        Local = "local",
        Independent = "independent",
    }
);

fmi_enum!(
    /// `variability`.
    ///
    /// ```
    /// assert_eq!(fmi_import::Variability::parse("tunable"), Some(fmi_import::Variability::Tunable));
    /// ```
    Variability {
        Constant = "constant",
        Fixed = "fixed",
        Tunable = "tunable",
        Discrete = "discrete",
        Continuous = "continuous",
    }
);

fmi_enum!(
    /// `initial`.
    ///
    /// ```
    /// assert_eq!(fmi_import::Initial::Exact.as_str(), "exact");
    /// ```
    Initial {
        Exact = "exact",
        Approx = "approx",
        Calculated = "calculated",
    }
);

/// A variable's type. `Real` is FMI 2.0's Real and FMI 3.0's Float64; `Integer` is FMI 2.0's
/// Integer and Enumeration and FMI 3.0's Int32; FMI 3.0's Enumeration is accessed as `Int64`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
    String,
    Float32,
    Int8,
    UInt8,
    Int16,
    UInt16,
    UInt32,
    Int64,
    UInt64,
    Binary,
    Clock,
}

impl VarType {
    /// The type's name in the model description of `version`.
    ///
    /// ```
    /// use fmi_import::{FmiVersion, VarType};
    /// assert_eq!(VarType::Real.name(FmiVersion::V2), "Real");
    /// assert_eq!(VarType::Real.name(FmiVersion::V3), "Float64");
    /// ```
    pub fn name(&self, version: FmiVersion) -> &'static str {
        match (self, version) {
            (VarType::Real, FmiVersion::V2) => "Real",
            (VarType::Real, FmiVersion::V3) => "Float64",
            (VarType::Integer, FmiVersion::V2) => "Integer",
            (VarType::Integer, FmiVersion::V3) => "Int32",
            (VarType::Boolean, _) => "Boolean",
            (VarType::String, _) => "String",
            (VarType::Float32, _) => "Float32",
            (VarType::Int8, _) => "Int8",
            (VarType::UInt8, _) => "UInt8",
            (VarType::Int16, _) => "Int16",
            (VarType::UInt16, _) => "UInt16",
            (VarType::UInt32, _) => "UInt32",
            (VarType::Int64, _) => "Int64",
            (VarType::UInt64, _) => "UInt64",
            (VarType::Binary, _) => "Binary",
            (VarType::Clock, _) => "Clock",
        }
    }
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
    ///
    /// ```
    /// let mm = fmi_import::Display { unit: "mm".into(), factor: 1000.0, offset: 0.0 };
    /// assert_eq!(mm.apply(0.25), 250.0);
    /// assert_eq!(mm.bracket(), " [mm]");
    /// ```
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

/// One variable of the model description.
#[derive(Debug, Clone, PartialEq)]
pub struct ScalarVariable {
    pub name: String,
    pub value_reference: u32,
    pub var_type: VarType,
    pub causality: Causality,
    pub variability: Variability,
    /// `initial`, when the description gives it.
    pub initial: Option<Initial>,
    pub description: String,
    /// Numeric start value (Booleans as 0/1); `None` for strings, binaries and arrays.
    pub start: Option<f64>,
    /// A String variable's start value.
    pub start_text: Option<String>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub unit: Option<String>,
    /// The unit to show values in (`displayUnit`), when declared.
    pub display_unit: Option<String>,
    /// The declared type's name, when the variable names one.
    pub declared_type: Option<String>,
    /// FMI 3.0 array dimensions (0 for a scalar).
    pub dimensions: usize,
}

/// An entry of the model structure: a variable (index into
/// [`ModelDescription::variables`]) and the variables it depends on (`None`: on all).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Unknown {
    pub variable: usize,
    pub dependencies: Option<Vec<usize>>,
}

/// ModelStructure: outputs, state derivatives, initial unknowns and (FMI 3.0) event
/// indicators.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct ModelStructure {
    pub outputs: Vec<Unknown>,
    pub derivatives: Vec<Unknown>,
    pub initial_unknowns: Vec<Unknown>,
    pub event_indicators: Vec<Unknown>,
}

/// A parsed and checked model description.
#[derive(Debug, Clone)]
pub struct ModelDescription {
    /// `fmiVersion` as written ("2.0", "3.0").
    pub fmi_version: String,
    pub version: FmiVersion,
    pub model_name: String,
    /// The model's own description and the tool that generated it, when given.
    pub description: String,
    pub generation_tool: String,
    /// FMI 2.0's `guid` or FMI 3.0's `instantiationToken`.
    pub guid: String,
    /// The Co-Simulation model identifier (the library's file name).
    pub model_identifier: String,
    /// The Model Exchange model identifier, when the FMU also offers Model Exchange.
    pub model_exchange: Option<String>,
    pub can_handle_variable_step: bool,
    pub can_get_and_set_state: bool,
    pub default_experiment: DefaultExperiment,
    pub variables: Vec<ScalarVariable>,
    pub model_structure: ModelStructure,
    /// Display units by (unit, display unit): factor and offset.
    pub display_units: HashMap<(String, String), (f64, f64)>,
    by_name: HashMap<String, usize>,
}

impl ModelDescription {
    /// Parses and checks a model description of FMI 2.0 or FMI 3.0 (chosen by its
    /// `fmiVersion`); the FMU must offer Co-Simulation.
    ///
    /// ```
    /// use fmi_import::{Causality, FmiVersion, ModelDescription, VarType};
    /// let xml = r#"<fmiModelDescription fmiVersion="3.0" modelName="M" instantiationToken="{1}">
    ///   <CoSimulation modelIdentifier="m"/>
    ///   <ModelVariables>
    ///     <Float64 name="time" valueReference="0" causality="independent"/>
    ///     <Float64 name="k" valueReference="1" causality="parameter" variability="fixed" start="2.5" unit="N/m"/>
    ///     <Int32 name="n" valueReference="2" causality="parameter" variability="fixed" start="3"/>
    ///     <Float64 name="y" valueReference="3" causality="output"/>
    ///   </ModelVariables>
    ///   <ModelStructure><Output valueReference="3" dependencies="1"/></ModelStructure>
    /// </fmiModelDescription>"#;
    /// let md = ModelDescription::parse(xml).unwrap();
    /// assert_eq!(md.version, FmiVersion::V3);
    /// let k = md.variable("k").unwrap();
    /// assert_eq!((k.var_type, k.causality, k.start), (VarType::Real, Causality::Parameter, Some(2.5)));
    /// assert_eq!(md.variable("n").unwrap().var_type, VarType::Integer);
    /// assert_eq!(md.model_structure.outputs[0].dependencies, Some(vec![1]));
    /// ```
    pub fn parse(xml: &str) -> Result<ModelDescription, FmuError> {
        let version = screen(xml)?;
        match version.as_deref().map(str::trim) {
            Some("2.0") => parse2(xml, "2.0".into()),
            Some(v) if v.starts_with("3.") => parse3(xml, v.to_string()),
            Some(v) => Err(invalid(format!(
                "fmiVersion is \"{v}\"; FMI 2.0 and 3.0 are supported"
            ))),
            None => {
                // No root attribute: let the deserializer name what is missing.
                quick_xml::de::from_str::<Root2>(xml)
                    .map_err(|e| FmuError::MalformedXml(e.to_string()))?;
                Err(invalid("fmiModelDescription has no fmiVersion".into()))
            }
        }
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
    /// let path = fmi_import::testing::oscillator_fmu(fmi_import::FmiVersion::V3).unwrap();
    /// let fmu = fmi_import::Fmu::open(&path).unwrap();
    /// let md = &fmu.description;
    /// let x = md.display(md.variable("x").unwrap()); // declaredType Position: m shown in mm
    /// assert_eq!(x.unit, "mm");
    /// assert_eq!(x.apply(0.5), 500.0);
    /// assert_eq!(md.display(md.variable("v").unwrap()).unit, "m/s");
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

    /// The variables with causality output.
    pub fn outputs(&self) -> impl Iterator<Item = &ScalarVariable> {
        self.variables
            .iter()
            .filter(|v| v.causality == Causality::Output)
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

    #[test]
    fn a_value_reference_that_is_not_a_number_or_is_missing_is_named() {
        let text = XML.replace(
            r#"name="k" valueReference="1""#,
            r#"name="k" valueReference="one""#,
        );
        let err = ModelDescription::parse(&text).unwrap_err().to_string();
        assert!(err.contains("\"one\" is not a valid number"), "{err}");
        let none = XML.replace(r#"name="k" valueReference="1""#, r#"name="k""#);
        let err = ModelDescription::parse(&none).unwrap_err().to_string();
        assert!(err.contains("valueReference"), "{err}");
        let three = r#"<fmiModelDescription fmiVersion="3.0" modelName="M" instantiationToken="{1}">
  <CoSimulation modelIdentifier="M_1"/>
  <ModelVariables><Float64 name="k" valueReference="-1" causality="parameter" variability="fixed" start="1" unit="N"/></ModelVariables>
</fmiModelDescription>"#;
        let err = ModelDescription::parse(three).unwrap_err().to_string();
        assert!(err.contains("\"-1\" is not a valid number"), "{err}");
        let fine = ModelDescription::parse(&three.replace("\"-1\"", "\"4\"")).unwrap();
        let k = fine.variable("k").unwrap();
        assert_eq!(
            (k.value_reference, k.start, k.unit.as_deref()),
            (4, Some(1.0), Some("N"))
        );
    }
}

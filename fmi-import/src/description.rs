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

/// Largest model description read [bytes].
pub const MAX_DESCRIPTION_BYTES: usize = 64 << 20;
/// Deepest element nesting accepted (FMI's own structure is 4 deep; vendor annotations may
/// add some).
pub const MAX_DEPTH: usize = 64;

/// Refuses what no FMI model description holds and what could exhaust the reader: a huge
/// file, a DOCTYPE (entity definitions and their expansion), deep nesting. Returns the root
/// element's `fmiVersion`.
fn screen(xml: &str) -> Result<Option<String>, FmuError> {
    if xml.len() > MAX_DESCRIPTION_BYTES {
        return Err(FmuError::InvalidDescription(format!(
            "modelDescription.xml is {} bytes, over the limit of {MAX_DESCRIPTION_BYTES}",
            xml.len()
        )));
    }
    let mut reader = quick_xml::Reader::from_str(xml);
    let mut depth = 0usize;
    let mut version = None;
    loop {
        let root = |e: &quick_xml::events::BytesStart, version: &mut Option<String>| {
            if e.name().as_ref() == "fmiModelDescription" {
                for a in e.attributes().flatten() {
                    if a.key.as_ref() == "fmiVersion" {
                        *version = Some(a.value.to_string());
                    }
                }
            }
        };
        match reader.read_event() {
            Ok(quick_xml::events::Event::Start(e)) => {
                depth += 1;
                if depth == 1 {
                    root(&e, &mut version);
                }
                if depth > MAX_DEPTH {
                    return Err(FmuError::InvalidDescription(format!(
                        "elements nest deeper than {MAX_DEPTH} levels"
                    )));
                }
            }
            Ok(quick_xml::events::Event::Empty(e)) if depth == 0 => root(&e, &mut version),
            Ok(quick_xml::events::Event::End(_)) => depth = depth.saturating_sub(1),
            Ok(quick_xml::events::Event::DocType(_)) => {
                return Err(FmuError::InvalidDescription(
                    "a DOCTYPE declaration (entity definitions) is not allowed in an FMI model description".into(),
                ))
            }
            Ok(quick_xml::events::Event::Eof) => return Ok(version),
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

fn invalid(msg: String) -> FmuError {
    FmuError::InvalidDescription(msg)
}

fn is_c_identifier(s: &str) -> bool {
    !s.is_empty() && s.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
}

/// The CoSimulation element, which must be there and name a C identifier.
fn co_simulation(cs: Option<CoSim>) -> Result<CoSim, FmuError> {
    let Some(cs) = cs else {
        return Err(FmuError::NotCoSimulation);
    };
    if !is_c_identifier(&cs.model_identifier) {
        return Err(invalid(format!(
            "modelIdentifier \"{}\" is not a C identifier",
            cs.model_identifier
        )));
    }
    Ok(cs)
}

// ---------------------------------------------------------------- shared raw parts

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

#[derive(Debug, Deserialize)]
struct CoSim {
    #[serde(rename = "@modelIdentifier")]
    model_identifier: String,
    #[serde(rename = "@canHandleVariableCommunicationStepSize", default)]
    can_handle_variable_step: Option<String>,
    #[serde(rename = "@canGetAndSetFMUstate", default)]
    can_get_and_set_state: Option<String>,
    #[serde(rename = "@canGetAndSetFMUState", default)]
    can_get_and_set_state3: Option<String>,
}

#[derive(Debug, Deserialize)]
struct MeAttrs {
    #[serde(rename = "@modelIdentifier")]
    model_identifier: String,
}

/// Type attributes, in FMI 2.0's type element or FMI 3.0's variable element, and in the
/// type definitions of both.
#[derive(Debug, Default, Clone, Deserialize)]
struct TypeAttrs {
    #[serde(rename = "@declaredType")]
    declared_type: Option<String>,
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

impl TypeAttrs {
    /// Fills what the variable leaves out from its declared type.
    fn inherit(mut self, declared: Option<&TypeAttrs>) -> TypeAttrs {
        if let Some(d) = declared {
            self.min = self.min.or_else(|| d.min.clone());
            self.max = self.max.or_else(|| d.max.clone());
            self.unit = self.unit.or_else(|| d.unit.clone());
            self.display_unit = self.display_unit.or_else(|| d.display_unit.clone());
        }
        self
    }
}

/// The variable attributes common to both versions, before typing.
struct Common {
    name: String,
    value_reference: u32,
    causality: Option<String>,
    variability: Option<String>,
    initial: Option<String>,
    description: Option<String>,
}

fn build_variable(
    c: Common,
    var_type: VarType,
    attrs: TypeAttrs,
    start_text: Option<String>,
    dimensions: usize,
) -> Result<ScalarVariable, FmuError> {
    if c.name.is_empty() {
        return Err(invalid("a variable has an empty name".into()));
    }
    let causality = match c.causality.as_deref() {
        None => Causality::Local,
        Some(t) => Causality::parse(t).ok_or_else(|| {
            invalid(format!(
                "variable {}: causality=\"{t}\" is not defined by FMI",
                c.name
            ))
        })?,
    };
    let variability = match c.variability.as_deref() {
        None => Variability::Continuous,
        Some(t) => Variability::parse(t).ok_or_else(|| {
            invalid(format!(
                "variable {}: variability=\"{t}\" is not defined by FMI",
                c.name
            ))
        })?,
    };
    let initial = match c.initial.as_deref() {
        None => None,
        Some(t) => Some(Initial::parse(t).ok_or_else(|| {
            invalid(format!(
                "variable {}: initial=\"{t}\" is not defined by FMI",
                c.name
            ))
        })?),
    };
    let numeric = !matches!(var_type, VarType::String | VarType::Binary) && dimensions == 0;
    let (start, min, max) = if numeric {
        (
            parse_num(&attrs.start, "start", &c.name)?,
            parse_num(&attrs.min, "min", &c.name)?,
            parse_num(&attrs.max, "max", &c.name)?,
        )
    } else {
        (None, None, None)
    };
    Ok(ScalarVariable {
        name: c.name,
        value_reference: c.value_reference,
        var_type,
        causality,
        variability,
        initial,
        description: c.description.unwrap_or_default(),
        start,
        start_text,
        min,
        max,
        unit: attrs.unit,
        display_unit: attrs.display_unit,
        declared_type: attrs.declared_type,
        dimensions,
    })
}

fn parse_dependencies(
    text: &Option<String>,
    what: &str,
    resolve: &dyn Fn(u64) -> Option<usize>,
) -> Result<Option<Vec<usize>>, FmuError> {
    let Some(t) = text else { return Ok(None) };
    t.split_whitespace()
        .map(|w| {
            w.parse::<u64>().ok().and_then(resolve).ok_or_else(|| {
                invalid(format!("ModelStructure: {what} names no variable: \"{w}\""))
            })
        })
        .collect::<Result<Vec<_>, _>>()
        .map(Some)
}

/// Display units by (unit, display unit): factor and offset.
pub type DisplayUnits = HashMap<(String, String), (f64, f64)>;

fn display_units(defs: Option<UnitDefinitions>) -> Result<DisplayUnits, FmuError> {
    let mut out = HashMap::new();
    for u in defs.map(|d| d.units).unwrap_or_default() {
        for d in u.display {
            let (factor, offset) = (d.factor.unwrap_or(1.0), d.offset.unwrap_or(0.0));
            if !factor.is_finite() || factor == 0.0 || !offset.is_finite() {
                return Err(invalid(format!(
                    "display unit {} of {}: factor {factor} and offset {offset} must be finite, the factor non-zero",
                    d.name, u.name
                )));
            }
            out.insert((u.name.clone(), d.name), (factor, offset));
        }
    }
    Ok(out)
}

// ---------------------------------------------------------------- FMI 2.0

#[derive(Debug, Deserialize)]
struct Root2 {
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
    model_exchange: Option<MeAttrs>,
    #[serde(rename = "DefaultExperiment")]
    default_experiment: Option<DefaultExperiment>,
    #[serde(rename = "ModelVariables")]
    model_variables: ModelVariables2,
    #[serde(rename = "UnitDefinitions")]
    unit_definitions: Option<UnitDefinitions>,
    #[serde(rename = "TypeDefinitions")]
    type_definitions: Option<TypeDefinitions2>,
    #[serde(rename = "ModelStructure")]
    model_structure: Option<ModelStructure2>,
}

#[derive(Debug, Deserialize)]
struct TypeDefinitions2 {
    #[serde(rename = "SimpleType", default)]
    types: Vec<SimpleType2>,
}

#[derive(Debug, Deserialize)]
struct SimpleType2 {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "Real")]
    real: Option<TypeAttrs>,
    #[serde(rename = "Integer")]
    integer: Option<TypeAttrs>,
    #[serde(rename = "Enumeration")]
    enumeration: Option<TypeAttrs>,
}

#[derive(Debug, Deserialize)]
struct ModelVariables2 {
    #[serde(rename = "ScalarVariable", default)]
    variables: Vec<RawVariable2>,
}

#[derive(Debug, Deserialize)]
struct RawVariable2 {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "@valueReference")]
    value_reference: u32,
    #[serde(rename = "@causality", default)]
    causality: Option<String>,
    #[serde(rename = "@variability", default)]
    variability: Option<String>,
    #[serde(rename = "@initial", default)]
    initial: Option<String>,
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

#[derive(Debug, Deserialize, Default)]
struct ModelStructure2 {
    #[serde(rename = "Outputs")]
    outputs: Option<Unknowns2>,
    #[serde(rename = "Derivatives")]
    derivatives: Option<Unknowns2>,
    #[serde(rename = "InitialUnknowns")]
    initial_unknowns: Option<Unknowns2>,
}

#[derive(Debug, Deserialize, Default)]
struct Unknowns2 {
    #[serde(rename = "Unknown", default)]
    unknowns: Vec<Unknown2>,
}

#[derive(Debug, Deserialize)]
struct Unknown2 {
    #[serde(rename = "@index")]
    index: u64,
    #[serde(rename = "@dependencies")]
    dependencies: Option<String>,
}

fn parse2(xml: &str, fmi_version: String) -> Result<ModelDescription, FmuError> {
    let root: Root2 =
        quick_xml::de::from_str(xml).map_err(|e| FmuError::MalformedXml(e.to_string()))?;
    let cs = co_simulation(root.co_simulation)?;
    let declared: HashMap<String, TypeAttrs> = root
        .type_definitions
        .map(|t| t.types)
        .unwrap_or_default()
        .into_iter()
        .filter_map(|t| {
            let a = t.real.or(t.integer).or(t.enumeration)?;
            Some((t.name, a))
        })
        .collect();
    let mut variables = Vec::new();
    for raw in root.model_variables.variables {
        let (var_type, attrs) = match (
            raw.real,
            raw.integer,
            raw.boolean,
            raw.string,
            raw.enumeration,
        ) {
            (Some(a), None, None, None, None) => (VarType::Real, a),
            (None, Some(a), None, None, None) => (VarType::Integer, a),
            (None, None, Some(a), None, None) => (VarType::Boolean, a),
            (None, None, None, Some(a), None) => (VarType::String, a),
            (None, None, None, None, Some(a)) => (VarType::Integer, a),
            _ => {
                return Err(invalid(format!(
                    "variable {} must have exactly one type element",
                    raw.name
                )))
            }
        };
        let inherited = attrs.declared_type.as_ref().and_then(|d| declared.get(d));
        let attrs = attrs.clone().inherit(inherited);
        let start_text = (var_type == VarType::String)
            .then(|| attrs.start.clone())
            .flatten();
        variables.push(build_variable(
            Common {
                name: raw.name,
                value_reference: raw.value_reference,
                causality: raw.causality,
                variability: raw.variability,
                initial: raw.initial,
                description: raw.description,
            },
            var_type,
            attrs,
            start_text,
            0,
        )?);
    }
    let n = variables.len();
    // FMI 2.0 names variables by their 1-based index in ModelVariables.
    let resolve = |i: u64| (i >= 1 && i as usize <= n).then(|| i as usize - 1);
    let unknowns = |u: Option<Unknowns2>, what: &str| -> Result<Vec<Unknown>, FmuError> {
        u.unwrap_or_default()
            .unknowns
            .into_iter()
            .map(|k| {
                Ok(Unknown {
                    variable: resolve(k.index).ok_or_else(|| {
                        invalid(format!(
                            "ModelStructure/{what}: index {} names no variable",
                            k.index
                        ))
                    })?,
                    dependencies: parse_dependencies(&k.dependencies, what, &resolve)?,
                })
            })
            .collect()
    };
    let ms = root.model_structure.unwrap_or_default();
    let model_structure = ModelStructure {
        outputs: unknowns(ms.outputs, "Outputs")?,
        derivatives: unknowns(ms.derivatives, "Derivatives")?,
        initial_unknowns: unknowns(ms.initial_unknowns, "InitialUnknowns")?,
        event_indicators: Vec::new(),
    };
    ModelDescription::assemble(Assembly {
        fmi_version,
        version: FmiVersion::V2,
        model_name: root.model_name,
        description: root.description,
        generation_tool: root.generation_tool,
        guid: root.guid,
        cs,
        model_exchange: root.model_exchange.map(|m| m.model_identifier),
        default_experiment: root.default_experiment,
        variables,
        model_structure,
        display_units: display_units(root.unit_definitions)?,
    })
}

// ---------------------------------------------------------------- FMI 3.0

#[derive(Debug, Deserialize)]
struct Root3 {
    #[serde(rename = "@modelName")]
    model_name: String,
    #[serde(rename = "@instantiationToken")]
    instantiation_token: String,
    #[serde(rename = "@description")]
    description: Option<String>,
    #[serde(rename = "@generationTool")]
    generation_tool: Option<String>,
    #[serde(rename = "CoSimulation")]
    co_simulation: Option<CoSim>,
    #[serde(rename = "ModelExchange")]
    model_exchange: Option<MeAttrs>,
    #[serde(rename = "DefaultExperiment")]
    default_experiment: Option<DefaultExperiment>,
    #[serde(rename = "ModelVariables")]
    model_variables: ModelVariables3,
    #[serde(rename = "UnitDefinitions")]
    unit_definitions: Option<UnitDefinitions>,
    #[serde(rename = "TypeDefinitions")]
    type_definitions: Option<TypeDefinitions3>,
    #[serde(rename = "ModelStructure")]
    model_structure: Option<ModelStructure3>,
}

#[derive(Debug, Deserialize, Default)]
struct TypeDefinitions3 {
    #[serde(rename = "$value", default)]
    types: Vec<TypeDef3>,
}

#[derive(Debug, Deserialize)]
struct NamedType3 {
    #[serde(rename = "@name")]
    name: String,
    #[serde(flatten)]
    attrs: TypeAttrs,
}

/// The type definitions of FMI 3.0, named by their element.
#[derive(Debug, Deserialize)]
#[allow(clippy::enum_variant_names)]
enum TypeDef3 {
    Float32Type(NamedType3),
    Float64Type(NamedType3),
    Int8Type(NamedType3),
    UInt8Type(NamedType3),
    Int16Type(NamedType3),
    UInt16Type(NamedType3),
    Int32Type(NamedType3),
    UInt32Type(NamedType3),
    Int64Type(NamedType3),
    UInt64Type(NamedType3),
    BooleanType(NamedType3),
    StringType(NamedType3),
    BinaryType(NamedType3),
    EnumerationType(NamedType3),
    ClockType(NamedType3),
}

#[derive(Debug, Deserialize, Default)]
struct ModelVariables3 {
    #[serde(rename = "$value", default)]
    variables: Vec<Var3>,
}

#[derive(Debug, Deserialize)]
struct StartValue3 {
    #[serde(rename = "@value")]
    value: String,
}

#[derive(Debug, Deserialize)]
struct RawVariable3 {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "@valueReference")]
    value_reference: u32,
    #[serde(rename = "@causality", default)]
    causality: Option<String>,
    #[serde(rename = "@variability", default)]
    variability: Option<String>,
    #[serde(rename = "@initial", default)]
    initial: Option<String>,
    #[serde(rename = "@description", default)]
    description: Option<String>,
    #[serde(rename = "@declaredType")]
    declared_type: Option<String>,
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
    #[serde(rename = "Dimension", default)]
    dimensions: Vec<IgnoredAny>,
    #[serde(rename = "Start", default)]
    start_elements: Vec<StartValue3>,
}

#[derive(Debug, Deserialize)]
enum Var3 {
    Float32(RawVariable3),
    Float64(RawVariable3),
    Int8(RawVariable3),
    UInt8(RawVariable3),
    Int16(RawVariable3),
    UInt16(RawVariable3),
    Int32(RawVariable3),
    UInt32(RawVariable3),
    Int64(RawVariable3),
    UInt64(RawVariable3),
    Boolean(RawVariable3),
    String(RawVariable3),
    Binary(RawVariable3),
    Enumeration(RawVariable3),
    Clock(RawVariable3),
}

#[derive(Debug, Deserialize, Default)]
struct ModelStructure3 {
    #[serde(rename = "$value", default)]
    entries: Vec<Structure3>,
}

#[derive(Debug, Deserialize)]
struct Unknown3 {
    #[serde(rename = "@valueReference")]
    value_reference: u64,
    #[serde(rename = "@dependencies")]
    dependencies: Option<String>,
}

#[derive(Debug, Deserialize)]
enum Structure3 {
    Output(Unknown3),
    ContinuousStateDerivative(Unknown3),
    ClockedState(IgnoredAny),
    InitialUnknown(Unknown3),
    EventIndicator(Unknown3),
}

fn parse3(xml: &str, fmi_version: String) -> Result<ModelDescription, FmuError> {
    let root: Root3 =
        quick_xml::de::from_str(xml).map_err(|e| FmuError::MalformedXml(e.to_string()))?;
    let cs = co_simulation(root.co_simulation)?;
    let declared: HashMap<String, TypeAttrs> = root
        .type_definitions
        .unwrap_or_default()
        .types
        .into_iter()
        .map(|t| match t {
            TypeDef3::Float32Type(n)
            | TypeDef3::Float64Type(n)
            | TypeDef3::Int8Type(n)
            | TypeDef3::UInt8Type(n)
            | TypeDef3::Int16Type(n)
            | TypeDef3::UInt16Type(n)
            | TypeDef3::Int32Type(n)
            | TypeDef3::UInt32Type(n)
            | TypeDef3::Int64Type(n)
            | TypeDef3::UInt64Type(n)
            | TypeDef3::BooleanType(n)
            | TypeDef3::StringType(n)
            | TypeDef3::BinaryType(n)
            | TypeDef3::EnumerationType(n)
            | TypeDef3::ClockType(n) => (n.name, n.attrs),
        })
        .collect();
    let mut variables = Vec::new();
    for v in root.model_variables.variables {
        let (var_type, raw) = match v {
            Var3::Float32(r) => (VarType::Float32, r),
            Var3::Float64(r) => (VarType::Real, r),
            Var3::Int8(r) => (VarType::Int8, r),
            Var3::UInt8(r) => (VarType::UInt8, r),
            Var3::Int16(r) => (VarType::Int16, r),
            Var3::UInt16(r) => (VarType::UInt16, r),
            Var3::Int32(r) => (VarType::Integer, r),
            Var3::UInt32(r) => (VarType::UInt32, r),
            Var3::Int64(r) => (VarType::Int64, r),
            Var3::UInt64(r) => (VarType::UInt64, r),
            Var3::Boolean(r) => (VarType::Boolean, r),
            Var3::String(r) => (VarType::String, r),
            Var3::Binary(r) => (VarType::Binary, r),
            Var3::Enumeration(r) => (VarType::Int64, r),
            Var3::Clock(r) => (VarType::Clock, r),
        };
        let attrs = TypeAttrs {
            declared_type: raw.declared_type,
            start: raw.start,
            min: raw.min,
            max: raw.max,
            unit: raw.unit,
            display_unit: raw.display_unit,
        };
        let inherited = attrs.declared_type.as_ref().and_then(|d| declared.get(d));
        let attrs = attrs.inherit(inherited);
        let start_text = (var_type == VarType::String)
            .then(|| raw.start_elements.first().map(|s| s.value.clone()))
            .flatten();
        variables.push(build_variable(
            Common {
                name: raw.name,
                value_reference: raw.value_reference,
                causality: raw.causality,
                variability: raw.variability.or_else(|| {
                    (!matches!(var_type, VarType::Real | VarType::Float32))
                        .then(|| "discrete".to_string())
                }),
                initial: raw.initial,
                description: raw.description,
            },
            var_type,
            attrs,
            start_text,
            raw.dimensions.len(),
        )?);
    }
    let mut by_vr = HashMap::new();
    for (i, v) in variables.iter().enumerate() {
        if by_vr.insert(v.value_reference, i).is_some() {
            return Err(invalid(format!(
                "valueReference {} is used by more than one variable (FMI 3.0 requires unique value references)",
                v.value_reference
            )));
        }
    }
    let resolve = |vr: u64| {
        u32::try_from(vr)
            .ok()
            .and_then(|vr| by_vr.get(&vr).copied())
    };
    let mut ms = ModelStructure::default();
    for e in root.model_structure.unwrap_or_default().entries {
        let (list, what, u) = match e {
            Structure3::Output(u) => (&mut ms.outputs, "Output", u),
            Structure3::ContinuousStateDerivative(u) => {
                (&mut ms.derivatives, "ContinuousStateDerivative", u)
            }
            Structure3::InitialUnknown(u) => (&mut ms.initial_unknowns, "InitialUnknown", u),
            Structure3::EventIndicator(u) => (&mut ms.event_indicators, "EventIndicator", u),
            Structure3::ClockedState(_) => continue,
        };
        list.push(Unknown {
            variable: resolve(u.value_reference).ok_or_else(|| {
                invalid(format!(
                    "ModelStructure/{what}: valueReference {} names no variable",
                    u.value_reference
                ))
            })?,
            dependencies: parse_dependencies(&u.dependencies, what, &resolve)?,
        });
    }
    ModelDescription::assemble(Assembly {
        fmi_version,
        version: FmiVersion::V3,
        model_name: root.model_name,
        description: root.description,
        generation_tool: root.generation_tool,
        guid: root.instantiation_token,
        cs,
        model_exchange: root.model_exchange.map(|m| m.model_identifier),
        default_experiment: root.default_experiment,
        variables,
        model_structure: ms,
        display_units: display_units(root.unit_definitions)?,
    })
}

struct Assembly {
    fmi_version: String,
    version: FmiVersion,
    model_name: String,
    description: Option<String>,
    generation_tool: Option<String>,
    guid: String,
    cs: CoSim,
    model_exchange: Option<String>,
    default_experiment: Option<DefaultExperiment>,
    variables: Vec<ScalarVariable>,
    model_structure: ModelStructure,
    display_units: HashMap<(String, String), (f64, f64)>,
}

impl ModelDescription {
    fn assemble(a: Assembly) -> Result<ModelDescription, FmuError> {
        let mut by_name = HashMap::new();
        for (i, v) in a.variables.iter().enumerate() {
            if by_name.insert(v.name.clone(), i).is_some() {
                return Err(invalid(format!("variable name {} is not unique", v.name)));
            }
        }
        let flag = |v: &Option<String>| v.as_deref() == Some("true");
        Ok(ModelDescription {
            fmi_version: a.fmi_version,
            version: a.version,
            model_name: a.model_name,
            description: a.description.unwrap_or_default(),
            generation_tool: a.generation_tool.unwrap_or_default(),
            guid: a.guid,
            can_handle_variable_step: flag(&a.cs.can_handle_variable_step),
            can_get_and_set_state: flag(&a.cs.can_get_and_set_state)
                || flag(&a.cs.can_get_and_set_state3),
            model_identifier: a.cs.model_identifier,
            model_exchange: a.model_exchange,
            default_experiment: a.default_experiment.unwrap_or_default(),
            variables: a.variables,
            model_structure: a.model_structure,
            display_units: a.display_units,
            by_name,
        })
    }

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
}

//! The raw parts both versions' model descriptions share, as serde reads them: unit
//! definitions, the CoSimulation and ModelExchange elements, type attributes, and the
//! typing of one variable from its common attributes.

use super::*;

#[derive(Debug, Deserialize)]
pub(super) struct UnitDefinitions {
    #[serde(rename = "Unit", default)]
    pub(super) units: Vec<RawUnit>,
}

#[derive(Debug, Deserialize)]
pub(super) struct RawUnit {
    #[serde(rename = "@name")]
    pub(super) name: String,
    #[serde(rename = "DisplayUnit", default)]
    pub(super) display: Vec<RawDisplayUnit>,
}

#[derive(Debug, Deserialize)]
pub(super) struct RawDisplayUnit {
    #[serde(rename = "@name")]
    pub(super) name: String,
    #[serde(rename = "@factor")]
    pub(super) factor: Option<f64>,
    #[serde(rename = "@offset")]
    pub(super) offset: Option<f64>,
}

#[derive(Debug, Deserialize)]
pub(super) struct CoSim {
    #[serde(rename = "@modelIdentifier")]
    pub(super) model_identifier: String,
    #[serde(rename = "@canHandleVariableCommunicationStepSize", default)]
    pub(super) can_handle_variable_step: Option<String>,
    #[serde(rename = "@canGetAndSetFMUstate", default)]
    pub(super) can_get_and_set_state: Option<String>,
    #[serde(rename = "@canGetAndSetFMUState", default)]
    pub(super) can_get_and_set_state3: Option<String>,
}

/// The root element of either standard, over its own variables, type definitions and
/// model structure; the instance's identity is FMI 2.0's `guid` or FMI 3.0's
/// `instantiationToken`, the one its version requires.
#[derive(Debug, Deserialize)]
pub(super) struct Root<V, T, S> {
    #[serde(rename = "@modelName")]
    pub(super) model_name: String,
    #[serde(rename = "@guid")]
    pub(super) guid: Option<String>,
    #[serde(rename = "@instantiationToken")]
    pub(super) instantiation_token: Option<String>,
    #[serde(rename = "@description")]
    pub(super) description: Option<String>,
    #[serde(rename = "@generationTool")]
    pub(super) generation_tool: Option<String>,
    #[serde(rename = "CoSimulation")]
    pub(super) co_simulation: Option<CoSim>,
    #[serde(rename = "ModelExchange")]
    pub(super) model_exchange: Option<MeAttrs>,
    #[serde(rename = "DefaultExperiment")]
    pub(super) default_experiment: Option<DefaultExperiment>,
    #[serde(rename = "ModelVariables")]
    pub(super) model_variables: V,
    #[serde(rename = "UnitDefinitions")]
    pub(super) unit_definitions: Option<UnitDefinitions>,
    #[serde(rename = "TypeDefinitions")]
    pub(super) type_definitions: Option<T>,
    #[serde(rename = "ModelStructure")]
    pub(super) model_structure: Option<S>,
}

/// The value of the attribute `name`, which the standard requires.
pub(super) fn required(name: &str, value: Option<String>) -> Result<String, FmuError> {
    value.ok_or_else(|| FmuError::MalformedXml(format!("missing field `{name}`")))
}

#[derive(Debug, Deserialize)]
pub(super) struct MeAttrs {
    #[serde(rename = "@modelIdentifier")]
    pub(super) model_identifier: String,
}

/// Type attributes, in FMI 2.0's type element or FMI 3.0's variable element, and in the
/// type definitions of both.
#[derive(Debug, Default, Clone, Deserialize)]
pub(super) struct TypeAttrs {
    #[serde(rename = "@declaredType")]
    pub(super) declared_type: Option<String>,
    #[serde(rename = "@start")]
    pub(super) start: Option<String>,
    #[serde(rename = "@min")]
    pub(super) min: Option<String>,
    #[serde(rename = "@max")]
    pub(super) max: Option<String>,
    #[serde(rename = "@unit")]
    pub(super) unit: Option<String>,
    #[serde(rename = "@displayUnit")]
    pub(super) display_unit: Option<String>,
}

impl TypeAttrs {
    /// Fills what the variable leaves out from its declared type.
    pub(super) fn inherit(mut self, declared: Option<&TypeAttrs>) -> TypeAttrs {
        if let Some(d) = declared {
            self.min = self.min.or_else(|| d.min.clone());
            self.max = self.max.or_else(|| d.max.clone());
            self.unit = self.unit.or_else(|| d.unit.clone());
            self.display_unit = self.display_unit.or_else(|| d.display_unit.clone());
        }
        self
    }
}

/// The variable attributes common to both versions, before typing; read flattened into
/// each version's variable element.
#[derive(Debug, Deserialize)]
pub(super) struct Common {
    #[serde(rename = "@name")]
    pub(super) name: String,
    #[serde(rename = "@valueReference", deserialize_with = "from_text")]
    pub(super) value_reference: u32,
    #[serde(rename = "@causality", default)]
    pub(super) causality: Option<String>,
    #[serde(rename = "@variability", default)]
    pub(super) variability: Option<String>,
    #[serde(rename = "@initial", default)]
    pub(super) initial: Option<String>,
    #[serde(rename = "@description", default)]
    pub(super) description: Option<String>,
}

/// A number read from an attribute's text: a flattened struct sees its attributes as
/// text, so the number is parsed here rather than by the XML reader.
fn from_text<'de, D: serde::Deserializer<'de>, N: std::str::FromStr>(d: D) -> Result<N, D::Error>
where
    N::Err: std::fmt::Display,
{
    let text = String::deserialize(d)?;
    text.trim()
        .parse()
        .map_err(|e| serde::de::Error::custom(format!("\"{text}\" is not a valid number: {e}")))
}

pub(super) fn build_variable(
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

pub(super) fn parse_dependencies(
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

pub(super) fn display_units(defs: Option<UnitDefinitions>) -> Result<DisplayUnits, FmuError> {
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

pub(super) fn parse_num(
    v: &Option<String>,
    what: &str,
    var: &str,
) -> Result<Option<f64>, FmuError> {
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

pub(super) fn invalid(msg: String) -> FmuError {
    FmuError::InvalidDescription(msg)
}

pub(super) fn is_c_identifier(s: &str) -> bool {
    !s.is_empty() && s.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
}

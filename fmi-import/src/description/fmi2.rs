//! The FMI 2.0 model description as serde reads it (typed `ScalarVariable` elements,
//! `ModelStructure` by index) and its translation into a [`ModelDescription`].

use super::common::*;
use super::validation::*;
use super::*;

/// The FMI 2.0 root element.
pub(super) type Root2 = Root<ModelVariables2, TypeDefinitions2, ModelStructure2>;

#[derive(Debug, Deserialize)]
pub(super) struct TypeDefinitions2 {
    #[serde(rename = "SimpleType", default)]
    pub(super) types: Vec<SimpleType2>,
}

#[derive(Debug, Deserialize)]
pub(super) struct SimpleType2 {
    #[serde(rename = "@name")]
    pub(super) name: String,
    #[serde(rename = "Real")]
    pub(super) real: Option<TypeAttrs>,
    #[serde(rename = "Integer")]
    pub(super) integer: Option<TypeAttrs>,
    #[serde(rename = "Enumeration")]
    pub(super) enumeration: Option<TypeAttrs>,
}

#[derive(Debug, Deserialize)]
pub(super) struct ModelVariables2 {
    #[serde(rename = "ScalarVariable", default)]
    pub(super) variables: Vec<RawVariable2>,
}

#[derive(Debug, Deserialize)]
pub(super) struct RawVariable2 {
    #[serde(flatten)]
    pub(super) common: Common,
    #[serde(rename = "Real")]
    pub(super) real: Option<TypeAttrs>,
    #[serde(rename = "Integer")]
    pub(super) integer: Option<TypeAttrs>,
    #[serde(rename = "Boolean")]
    pub(super) boolean: Option<TypeAttrs>,
    #[serde(rename = "String")]
    pub(super) string: Option<TypeAttrs>,
    #[serde(rename = "Enumeration")]
    pub(super) enumeration: Option<TypeAttrs>,
}

#[derive(Debug, Deserialize, Default)]
pub(super) struct ModelStructure2 {
    #[serde(rename = "Outputs")]
    pub(super) outputs: Option<Unknowns2>,
    #[serde(rename = "Derivatives")]
    pub(super) derivatives: Option<Unknowns2>,
    #[serde(rename = "InitialUnknowns")]
    pub(super) initial_unknowns: Option<Unknowns2>,
}

#[derive(Debug, Deserialize, Default)]
pub(super) struct Unknowns2 {
    #[serde(rename = "Unknown", default)]
    pub(super) unknowns: Vec<Unknown2>,
}

#[derive(Debug, Deserialize)]
pub(super) struct Unknown2 {
    #[serde(rename = "@index")]
    pub(super) index: u64,
    #[serde(rename = "@dependencies")]
    pub(super) dependencies: Option<String>,
}

pub(super) fn parse2(xml: &str, fmi_version: String) -> Result<ModelDescription, FmuError> {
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
                    raw.common.name
                )))
            }
        };
        let inherited = attrs.declared_type.as_ref().and_then(|d| declared.get(d));
        let attrs = attrs.clone().inherit(inherited);
        let start_text = (var_type == VarType::String)
            .then(|| attrs.start.clone())
            .flatten();
        variables.push(build_variable(raw.common, var_type, attrs, start_text, 0)?);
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
        guid: required("@guid", root.guid)?,
        cs,
        model_exchange: root.model_exchange.map(|m| m.model_identifier),
        default_experiment: root.default_experiment,
        variables,
        model_structure,
        display_units: display_units(root.unit_definitions)?,
    })
}

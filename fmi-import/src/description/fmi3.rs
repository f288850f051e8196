//! The FMI 3.0 model description as serde reads it (one element per variable type, value
//! references unique across types, event indicators, dimensions) and its translation into
//! a [`ModelDescription`].

use super::common::*;
use super::validation::*;
use super::*;

/// The FMI 3.0 root element.
pub(super) type Root3 = Root<ModelVariables3, TypeDefinitions3, ModelStructure3>;

#[derive(Debug, Deserialize, Default)]
pub(super) struct TypeDefinitions3 {
    #[serde(rename = "$value", default)]
    pub(super) types: Vec<TypeDef3>,
}

#[derive(Debug, Deserialize)]
pub(super) struct NamedType3 {
    #[serde(rename = "@name")]
    pub(super) name: String,
    #[serde(flatten)]
    pub(super) attrs: TypeAttrs,
}

/// The type definitions of FMI 3.0, named by their element.
#[derive(Debug, Deserialize)]
#[allow(clippy::enum_variant_names)]
pub(super) enum TypeDef3 {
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
pub(super) struct ModelVariables3 {
    #[serde(rename = "$value", default)]
    pub(super) variables: Vec<Var3>,
}

#[derive(Debug, Deserialize)]
pub(super) struct StartValue3 {
    #[serde(rename = "@value")]
    pub(super) value: String,
}

#[derive(Debug, Deserialize)]
pub(super) struct RawVariable3 {
    #[serde(flatten)]
    pub(super) common: Common,
    #[serde(flatten)]
    pub(super) attrs: TypeAttrs,
    #[serde(rename = "Dimension", default)]
    pub(super) dimensions: Vec<IgnoredAny>,
    #[serde(rename = "Start", default)]
    pub(super) start_elements: Vec<StartValue3>,
}

#[derive(Debug, Deserialize)]
pub(super) enum Var3 {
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
pub(super) struct ModelStructure3 {
    #[serde(rename = "$value", default)]
    pub(super) entries: Vec<Structure3>,
}

#[derive(Debug, Deserialize)]
pub(super) struct Unknown3 {
    #[serde(rename = "@valueReference")]
    pub(super) value_reference: u64,
    #[serde(rename = "@dependencies")]
    pub(super) dependencies: Option<String>,
}

#[derive(Debug, Deserialize)]
pub(super) enum Structure3 {
    Output(Unknown3),
    ContinuousStateDerivative(Unknown3),
    ClockedState(IgnoredAny),
    InitialUnknown(Unknown3),
    EventIndicator(Unknown3),
}

pub(super) fn parse3(xml: &str, fmi_version: String) -> Result<ModelDescription, FmuError> {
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
        let RawVariable3 {
            common,
            attrs,
            dimensions,
            start_elements,
        } = raw;
        let inherited = attrs.declared_type.as_ref().and_then(|d| declared.get(d));
        let attrs = attrs.inherit(inherited);
        let start_text = (var_type == VarType::String)
            .then(|| start_elements.first().map(|s| s.value.clone()))
            .flatten();
        variables.push(build_variable(
            Common {
                variability: common.variability.or_else(|| {
                    (!matches!(var_type, VarType::Real | VarType::Float32))
                        .then(|| "discrete".to_string())
                }),
                ..common
            },
            var_type,
            attrs,
            start_text,
            dimensions.len(),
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
        guid: required("@instantiationToken", root.instantiation_token)?,
        cs,
        model_exchange: root.model_exchange.map(|m| m.model_identifier),
        default_experiment: root.default_experiment,
        variables,
        model_structure: ms,
        display_units: display_units(root.unit_definitions)?,
    })
}

//! What makes a model description acceptable before and after it is read: the screening
//! pass that refuses what could exhaust the reader, number and identifier checks, and the
//! assembly that refuses duplicate names and dangling references.

use super::common::{invalid, is_c_identifier, CoSim};
use super::*;

/// Largest model description read [bytes].
pub const MAX_DESCRIPTION_BYTES: usize = 64 << 20;
/// Deepest element nesting accepted (FMI's own structure is 4 deep; vendor annotations may
/// add some).
pub const MAX_DEPTH: usize = 64;

/// Refuses what no FMI model description holds and what could exhaust the reader: a huge
/// file, a DOCTYPE (entity definitions and their expansion), deep nesting. Returns the root
/// element's `fmiVersion`.
pub(super) fn screen(xml: &str) -> Result<Option<String>, FmuError> {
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

/// The CoSimulation element, which must be there and name a C identifier.
pub(super) fn co_simulation(cs: Option<CoSim>) -> Result<CoSim, FmuError> {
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

pub(super) struct Assembly {
    pub(super) fmi_version: String,
    pub(super) version: FmiVersion,
    pub(super) model_name: String,
    pub(super) description: Option<String>,
    pub(super) generation_tool: Option<String>,
    pub(super) guid: String,
    pub(super) cs: CoSim,
    pub(super) model_exchange: Option<String>,
    pub(super) default_experiment: Option<DefaultExperiment>,
    pub(super) variables: Vec<ScalarVariable>,
    pub(super) model_structure: ModelStructure,
    pub(super) display_units: HashMap<(String, String), (f64, f64)>,
}

impl ModelDescription {
    pub(super) fn assemble(a: Assembly) -> Result<ModelDescription, FmuError> {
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
}

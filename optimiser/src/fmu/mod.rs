//! Import of any FMI 2.0 Co-Simulation FMU, as an outside tool would: unpack the archive
//! safely, read its model description, load its shared library and drive instances through
//! the C ABI behind a safe RAII type.

pub mod archive;
pub mod binary;
pub mod description;
pub mod instance;

pub use archive::{unpack, unpack_with, Limits, UnpackedFmu};
pub use binary::FmuLibrary;
pub use description::{Display, ModelDescription, ScalarVariable, VarType};
pub use instance::{FmiStatus, FmuInstance};

use thiserror::Error;

/// Everything that can go wrong while importing or driving an FMU.
#[derive(Debug, Error)]
pub enum FmuError {
    #[error("{path}: not a zip archive ({source})")]
    NotZip {
        path: String,
        source: zip::result::ZipError,
    },
    #[error("{path}: archive entry {entry:?} would be extracted outside the target folder")]
    UnsafeEntry { path: String, entry: String },
    #[error("{path}: refused, {what}")]
    TooLarge { path: String, what: String },
    #[error("{path}: no modelDescription.xml at the archive root")]
    NoModelDescription { path: String },
    #[error("malformed modelDescription.xml: {0}")]
    MalformedXml(String),
    #[error("modelDescription.xml: {0}")]
    InvalidDescription(String),
    #[error("the FMU is not for Co-Simulation (it declares no <CoSimulation> element)")]
    NotCoSimulation,
    #[error("missing binary {0} (this tool runs linux64 binaries)")]
    MissingBinary(String),
    #[error("cannot load {path}: {source}")]
    Load {
        path: String,
        source: libloading::Error,
    },
    #[error("{path}: required function {name} is missing")]
    MissingFunction { path: String, name: String },
    #[error("GUID mismatch: the model description says {expected}, the binary refused it{log}")]
    GuidMismatch { expected: String, log: String },
    #[error("fmi2Instantiate failed{0}")]
    Instantiate(String),
    #[error("unknown variable \"{name}\"{hint}")]
    UnknownVariable { name: String, hint: String },
    #[error("{call} returned {status:?}{log}")]
    Call {
        call: &'static str,
        status: FmiStatus,
        log: String,
    },
    #[error("{0}")]
    Worker(String),
    #[error("I/O error on {path}: {source}")]
    Io {
        path: String,
        source: std::io::Error,
    },
}

/// Names closest to `name` among `candidates`, for "did you mean" hints.
pub fn near_matches<'a>(name: &str, candidates: impl Iterator<Item = &'a str>) -> Vec<String> {
    let mut scored: Vec<(usize, &str)> = candidates
        .map(|c| (levenshtein(&name.to_lowercase(), &c.to_lowercase()), c))
        .collect();
    scored.sort();
    let limit = (name.len() / 3).max(3);
    scored
        .into_iter()
        .filter(|(d, _)| *d <= limit)
        .take(5)
        .map(|(_, c)| c.to_string())
        .collect()
}

fn levenshtein(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut prev: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut cur = vec![i + 1; b.len() + 1];
        for (j, cb) in b.iter().enumerate() {
            cur[j + 1] = (prev[j] + usize::from(ca != *cb))
                .min(prev[j + 1] + 1)
                .min(cur[j] + 1);
        }
        prev = cur;
    }
    prev[b.len()]
}

use std::path::Path;
use std::sync::Arc;

/// An FMU ready to instantiate: unpacked, described and loaded.
pub struct Fmu {
    pub unpacked: UnpackedFmu,
    pub description: ModelDescription,
    pub library: Arc<FmuLibrary>,
}

impl Fmu {
    /// Opens an `.fmu` file: unzip, parse the description, load the linux64 binary.
    pub fn open(path: &Path) -> Result<Fmu, FmuError> {
        let unpacked = unpack(path)?;
        let md_path = unpacked.model_description_path();
        let bytes = std::fs::read(&md_path).map_err(|source| FmuError::Io {
            path: md_path.display().to_string(),
            source,
        })?;
        let xml = String::from_utf8(bytes).map_err(|e| {
            FmuError::InvalidDescription(format!(
                "modelDescription.xml is not valid UTF-8 (byte {})",
                e.utf8_error().valid_up_to()
            ))
        })?;
        let description = ModelDescription::parse(&xml)?;
        let library = Arc::new(FmuLibrary::load(
            &unpacked.binary_path(&description.model_identifier),
        )?);
        Ok(Fmu {
            unpacked,
            description,
            library,
        })
    }

    /// A new instance (freed when dropped).
    pub fn instantiate(&self, name: &str, echo_log: bool) -> Result<FmuInstance, FmuError> {
        FmuInstance::new(
            self.library.clone(),
            &self.description,
            name,
            &self.unpacked.resource_uri(),
            echo_log,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn near_matches_rank_by_edit_distance() {
        let names = [
            "damper.front.d1",
            "damper.front.d2",
            "damper.rear.d1",
            "seat.az",
            "body.pitch",
        ];
        let m = near_matches("damper.frnt.d1", names.iter().copied());
        assert_eq!(m[0], "damper.front.d1");
        assert!(!m.contains(&"seat.az".to_string()));
        assert_eq!(levenshtein("kitten", "sitting"), 3);
    }
}

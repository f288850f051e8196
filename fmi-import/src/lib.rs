//! fmi-import: imports FMI 2.0 and FMI 3.0 Co-Simulation FMUs as an outside tool would,
//! without linking any model code. It unpacks the archive within limits, reads the model
//! description as typed Rust, loads the platform library with every function resolved up
//! front, and drives instances through RAII types that free themselves and may move between
//! threads.
//!
//! ```
//! use fmi_import::{Fmu, FmiVersion, StepOutcome};
//! // A small FMI 3.0 test FMU (a mass-spring-damper) written to a temporary file.
//! let path = fmi_import::testing::oscillator_fmu(FmiVersion::V3).unwrap();
//! let fmu = Fmu::open(&path).unwrap();
//! assert_eq!(fmu.description.version, FmiVersion::V3);
//! let k = fmu.description.variable("k").unwrap().value_reference;
//! let x = fmu.description.variable("x").unwrap().value_reference;
//! let mut inst = fmu.instantiate("example", false).unwrap();
//! inst.setup_experiment(None, 0.0, Some(1.0)).unwrap();
//! inst.set_real(&[k], &[9.0]).unwrap();
//! inst.enter_initialization_mode().unwrap();
//! inst.exit_initialization_mode().unwrap();
//! for i in 0..100 {
//!     assert_eq!(inst.do_step(i as f64 * 0.01, 0.01).unwrap(), StepOutcome::Completed);
//! }
//! let mut out = [0.0];
//! inst.get_real(&[x], &mut out).unwrap();
//! // k = 9, c = 0.8: near its first overshoot (at pi / 2.97 s = 1.06 s) x is well past 1.
//! assert!(out[0] > 1.5 && out[0] < 1.7, "{}", out[0]);
//! ```

pub mod archive;
pub mod description;
mod error;
pub mod fmi2;
pub mod fmi3;
pub mod instance;
mod library;
pub mod testing;

pub use archive::{unpack, unpack_with, Limits, UnpackedFmu};
pub use description::{
    Causality, DefaultExperiment, Display, FmiVersion, Initial, ModelDescription, ModelStructure,
    ScalarVariable, Unknown, VarType, Variability,
};
pub use error::{FmiStatus, FmuError};
pub use fmi_sys;
pub use instance::{Instance, Library, StepOutcome};

/// The old name of [`Instance`].
pub type FmuInstance = Instance;

use std::path::Path;
use std::sync::Arc;

/// Names closest to `name` among `candidates`, for "did you mean" hints.
///
/// ```
/// let near = fmi_import::near_matches("damper.frnt", ["damper.front", "seat.az"].into_iter());
/// assert_eq!(near, vec!["damper.front".to_string()]);
/// ```
pub fn near_matches<'a>(name: &str, candidates: impl Iterator<Item = &'a str>) -> Vec<String> {
    // A distance costs the product of the two lengths: a name far longer than any candidate
    // (a hostile file's megabyte name) is near none of them, and is not compared.
    let lowered = name.to_lowercase();
    let candidates: Vec<&str> = candidates.collect();
    let longest = candidates.iter().map(|c| c.len()).max().unwrap_or(0);
    if name.len() > 2 * longest + 16 {
        return Vec::new();
    }
    let mut scored: Vec<(usize, &str)> = candidates
        .into_iter()
        .map(|c| (levenshtein(&lowered, &c.to_lowercase()), c))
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

/// How to open an FMU.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Options {
    /// What unpacking may write.
    pub limits: Limits,
}

/// An FMU ready to instantiate: unpacked, described and loaded.
pub struct Fmu {
    pub unpacked: UnpackedFmu,
    pub description: ModelDescription,
    pub library: Arc<Library>,
}

impl Fmu {
    /// Opens an `.fmu` file with the default [`Options`]: unpack, parse the description,
    /// load this platform's binary.
    ///
    /// ```
    /// let path = fmi_import::testing::oscillator_fmu(fmi_import::FmiVersion::V2).unwrap();
    /// let fmu = fmi_import::Fmu::open(&path).unwrap();
    /// assert_eq!(fmu.description.model_identifier, "oscillator");
    /// assert!(fmi_import::Fmu::open(std::path::Path::new("/nonexistent.fmu")).is_err());
    /// ```
    pub fn open(path: &Path) -> Result<Fmu, FmuError> {
        Fmu::open_with(path, &Options::default())
    }

    /// Opens an `.fmu` file within `options`.
    ///
    /// ```
    /// use fmi_import::{Fmu, FmuError, Limits, Options};
    /// let path = fmi_import::testing::oscillator_fmu(fmi_import::FmiVersion::V3).unwrap();
    /// let tight = Options { limits: Limits { max_total: 1000, ..Limits::default() } };
    /// assert!(matches!(Fmu::open_with(&path, &tight), Err(FmuError::TooLarge { .. })));
    /// ```
    pub fn open_with(path: &Path, options: &Options) -> Result<Fmu, FmuError> {
        let unpacked = unpack_with(path, &options.limits)?;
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
        let binary = unpacked.binary_path(description.version, &description.model_identifier);
        let library = Arc::new(Library::load(description.version, &binary)?);
        Ok(Fmu {
            unpacked,
            description,
            library,
        })
    }

    /// A new Co-Simulation instance (freed when dropped); `echo_log` also prints the FMU's
    /// log messages to standard error.
    pub fn instantiate(&self, name: &str, echo_log: bool) -> Result<Instance, FmuError> {
        Instance::new(
            self.library.clone(),
            &self.description,
            name,
            &self.unpacked,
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

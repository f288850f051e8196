//! The run record: what a run of `optimise` simulated (the FMU and its GUID, the resolved
//! problem with its fixed values, scenarios and communication steps), written as `run.json`
//! beside `pareto.csv`, `archive.csv` and `summary.json`, so that any design of the run can
//! be simulated again on the same car, with the same objectives bit for bit.

use crate::problem::spec::ProblemSpec;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// The record's file name, in a run's output folder.
pub const FILE: &str = "run.json";
/// The `format` field of every record.
pub const FORMAT: &str = "orca-opt run record";
/// The record layout this build writes and reads.
pub const VERSION: u32 = 1;

/// The FMU a run simulated.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FmuRef {
    /// The FMU bundled with orca-opt (then `path` is absent).
    pub bundled: bool,
    /// The absolute path of a third-party FMU as the run opened it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub path: Option<String>,
    /// FMI 2.0's `guid` or FMI 3.0's `instantiationToken`.
    pub guid: String,
    pub model_name: String,
    pub fmi_version: String,
}

/// What a run ran.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RunRecord {
    pub format: String,
    pub version: u32,
    pub fmu: FmuRef,
    /// The problem as it was simulated: file names absolute, `--step` applied.
    pub problem: ProblemSpec,
}

/// Why a record cannot be used.
#[derive(Debug, thiserror::Error)]
pub enum RecordError {
    #[error("{0} is missing: the run that wrote the design file left no record of the car it simulated (FMU, fixed values, scenarios, step), so its designs cannot be reproduced; run the optimisation again with this version of orca-opt")]
    Missing(PathBuf),
    #[error("{1}")]
    Unreadable(PathBuf, String),
    #[error("{0}: not a run record of this version of orca-opt: {1}")]
    Invalid(PathBuf, String),
}

impl RunRecord {
    /// A record of `problem` run on the FMU described by `fmu`.
    pub fn new(fmu: FmuRef, problem: ProblemSpec) -> RunRecord {
        RunRecord {
            format: FORMAT.to_string(),
            version: VERSION,
            fmu,
            problem,
        }
    }

    /// The record as JSON text.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).expect("a record serialises")
    }

    /// Reads a record from JSON text; `path` names it in errors.
    ///
    /// ```
    /// use orca_optimiser::orca::paper::paper_problem;
    /// use orca_optimiser::record::{FmuRef, RunRecord};
    /// let fmu = FmuRef {
    ///     bundled: true,
    ///     path: None,
    ///     guid: "{x}".into(),
    ///     model_name: "OrcaRallyCar".into(),
    ///     fmi_version: "2.0".into(),
    /// };
    /// let rec = RunRecord::new(fmu, paper_problem("hopa", 4).unwrap());
    /// let back = RunRecord::from_json(&rec.to_json(), "run.json".as_ref()).unwrap();
    /// assert_eq!(back, rec);
    /// assert!(RunRecord::from_json("{}", "run.json".as_ref()).is_err());
    /// ```
    pub fn from_json(text: &str, path: &Path) -> Result<RunRecord, RecordError> {
        let rec: RunRecord = serde_json::from_str(text)
            .map_err(|e| RecordError::Invalid(path.to_path_buf(), e.to_string()))?;
        if rec.format != FORMAT || rec.version != VERSION {
            return Err(RecordError::Invalid(
                path.to_path_buf(),
                format!(
                    "format \"{}\" version {}, expected \"{FORMAT}\" version {VERSION}",
                    rec.format, rec.version
                ),
            ));
        }
        Ok(rec)
    }

    /// The record of the run whose output folder holds `file` (a `pareto.csv`,
    /// `archive.csv` or `summary.json`).
    pub fn beside(file: &Path) -> Result<RunRecord, RecordError> {
        let dir = file
            .parent()
            .filter(|d| !d.as_os_str().is_empty())
            .unwrap_or(Path::new("."));
        let path = dir.join(FILE);
        if !path.exists() {
            return Err(RecordError::Missing(path));
        }
        let text = crate::input::read_text(
            &path,
            &path.display().to_string(),
            crate::input::max_input(),
        )
        .map_err(|e| RecordError::Unreadable(path.clone(), e))?;
        RunRecord::from_json(&text, &path)
    }
}

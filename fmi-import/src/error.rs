//! The typed errors of importing and driving an FMU, and the FMI status as the importer
//! sees it (shared by FMI 2.0 and FMI 3.0, whose status codes agree).

use thiserror::Error;

/// fmi2Status / fmi3Status as seen by the importer.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum FmiStatus {
    Ok,
    Warning,
    Discard,
    Error,
    Fatal,
    /// FMI 2.0 only (asynchronous steps).
    Pending,
    /// A value no FMI standard defines.
    Unknown(i32),
}

impl FmiStatus {
    /// The status from the integer C returned.
    ///
    /// ```
    /// use fmi_import::FmiStatus;
    /// assert_eq!(FmiStatus::from_raw(2), FmiStatus::Discard);
    /// assert_eq!(FmiStatus::from_raw(17), FmiStatus::Unknown(17));
    /// ```
    pub fn from_raw(s: i32) -> FmiStatus {
        match s {
            0 => FmiStatus::Ok,
            1 => FmiStatus::Warning,
            2 => FmiStatus::Discard,
            3 => FmiStatus::Error,
            4 => FmiStatus::Fatal,
            5 => FmiStatus::Pending,
            x => FmiStatus::Unknown(x),
        }
    }
}

/// Everything that can go wrong while importing or driving an FMU.
#[derive(Debug, Error)]
pub enum FmuError {
    #[error("{path}: not a zip archive")]
    NotZip {
        path: String,
        source: zip::result::ZipError,
    },
    #[error("{path}: archive entry {entry:?} would be extracted outside the target folder")]
    UnsafeEntry { path: String, entry: String },
    /// An entry that is not extracted for another reason than its path: a link or special
    /// file, or a second entry of a name with other contents.
    #[error("{path}: archive entry {entry} ({why}){detail}")]
    RefusedEntry {
        path: String,
        entry: String,
        why: String,
        detail: String,
    },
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
    #[error("missing binary {0} (this importer runs the binaries for this platform)")]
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
    #[error("{call} failed{log}")]
    Instantiate { call: &'static str, log: String },
    #[error("unknown variable \"{name}\"{hint}")]
    UnknownVariable { name: String, hint: String },
    #[error("variable \"{name}\" is {what}; {why}")]
    Unsupported {
        name: String,
        what: String,
        why: &'static str,
    },
    #[error("{call} returned {status:?}{log}")]
    Call {
        call: &'static str,
        status: FmiStatus,
        log: String,
    },
    #[error("I/O error on {path}: {source}")]
    Io {
        path: String,
        source: std::io::Error,
    },
}

//! The kinds of failure the engine tells apart, so that a face (the command line, another
//! program) can answer each as it should: bad input, output that cannot be written, a run
//! interrupted after saving what it had. An unusable FMU is fmi-import's `FmuError`; any
//! other error is a failed run.

/// Bad input: an argument, a problem or fit file, a log, a parameter set (the command line
/// exits 2).
#[derive(Debug, thiserror::Error)]
#[error("{0}")]
pub struct UsageError(pub String);

/// The run was interrupted (Ctrl-C) after writing what it had (the command line exits 130).
#[derive(Debug, thiserror::Error)]
#[error("{0}")]
pub struct InterruptedError(pub String);

/// Output could not be written: a read-only folder, a full disk (the command line exits 4).
#[derive(Debug, thiserror::Error)]
#[error("{0}")]
pub struct OutputError(pub String);

/// A [`UsageError`] as an `anyhow::Error`.
///
/// ```
/// use orca_optimiser::error::{usage, UsageError};
/// let e = usage("unknown scenario \"x\"");
/// assert!(e.downcast_ref::<UsageError>().is_some());
/// ```
pub fn usage(msg: impl Into<String>) -> anyhow::Error {
    // Clipped: a message that quotes a hostile file (a name, a unit, a parser's snippet)
    // never carries a megabyte line.
    UsageError(crate::input::clip(&msg.into())).into()
}

/// `e`, marked as failed output ([`OutputError`]) with its causes in one line.
///
/// ```
/// use orca_optimiser::error::{out_err, OutputError};
/// let e = out_err(anyhow::anyhow!("disk full"));
/// assert!(e.downcast_ref::<OutputError>().is_some());
/// assert_eq!(e.to_string(), "writing results failed: disk full");
/// ```
pub fn out_err(e: anyhow::Error) -> anyhow::Error {
    let msg = format!("{e:#}");
    e.context(OutputError(format!("writing results failed: {msg}")))
}

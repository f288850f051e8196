//! The status every FMI call returns: the numbers of fmi2OK ... fmi2Pending are those of
//! fmi3OK ... fmi3Fatal, so one type serves both standards.

use fmi_sys::fmi2;

/// fmi2Status and fmi3Status values, as the C functions return them.
///
/// ```
/// use orca_rally_car::fmi::status::Status;
/// assert!(Status::Discard > Status::Warning);
/// assert_eq!(Status::Error as i32, 3);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
#[repr(i32)]
pub enum Status {
    Ok = fmi2::OK,
    Warning = fmi2::WARNING,
    Discard = fmi2::DISCARD,
    Error = fmi2::ERROR,
    Fatal = fmi2::FATAL,
    Pending = fmi2::PENDING,
}

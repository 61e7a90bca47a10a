//! The status every FMI function returns, the same C enum in FMI 2.0 (`fmi2Status`) and 3.0
//! (`fmi3Status`): OK = 0, Warning = 1, Discard = 2, Error = 3, Fatal = 4 (and 2.0's Pending = 5,
//! which this FMU never returns).

/// `fmi2Status` / `fmi3Status`.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Status {
    Ok = 0,
    Warning = 1,
    Discard = 2,
    Error = 3,
    Fatal = 4,
    Pending = 5,
}

impl Status {
    /// The name without its prefix: `OK`, `Warning`, …
    pub fn suffix(self) -> &'static str {
        match self {
            Status::Ok => "OK",
            Status::Warning => "Warning",
            Status::Discard => "Discard",
            Status::Error => "Error",
            Status::Fatal => "Fatal",
            Status::Pending => "Pending",
        }
    }

    /// The status of a C value, if it is one.
    pub fn from_c(value: i32) -> Option<Status> {
        [
            Status::Ok,
            Status::Warning,
            Status::Discard,
            Status::Error,
            Status::Fatal,
            Status::Pending,
        ]
        .into_iter()
        .find(|s| *s as i32 == value)
    }
}

//! Errors that name what failed: the component, the FMI call and the
//! simulation time where an FMU was involved.

use std::fmt;

/// A failure of the master.
#[derive(Clone, Debug, PartialEq)]
pub struct MasterError {
    /// The component (instance) concerned.
    pub component: Option<String>,
    /// The FMI function that failed.
    pub call: Option<String>,
    /// The simulation time of the failure.
    pub time: Option<f64>,
    /// What went wrong, including what the FMU logged.
    pub message: String,
}

impl MasterError {
    /// A problem with the system description or the command line.
    pub fn system(message: impl Into<String>) -> MasterError {
        MasterError {
            component: None,
            call: None,
            time: None,
            message: message.into(),
        }
    }

    /// A problem with one component, outside any FMI call.
    pub fn component(component: &str, message: impl Into<String>) -> MasterError {
        MasterError {
            component: Some(component.to_owned()),
            call: None,
            time: None,
            message: message.into(),
        }
    }

    /// An FMI call that failed.
    pub fn fmi(component: &str, call: &str, time: f64, message: impl Into<String>) -> MasterError {
        MasterError {
            component: Some(component.to_owned()),
            call: Some(call.to_owned()),
            time: Some(time),
            message: message.into(),
        }
    }
}

impl fmt::Display for MasterError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if let Some(c) = &self.component {
            write!(f, "component '{c}'")?;
            if let Some(call) = &self.call {
                write!(f, ", {call}")?;
            }
            if let Some(t) = self.time {
                write!(f, " at t = {t} s")?;
            }
            write!(f, ": ")?;
        }
        f.write_str(&self.message)
    }
}

impl std::error::Error for MasterError {}

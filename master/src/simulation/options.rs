//! How to run: [`RunOptions`] and the `component.variable=value`
//! [`Assignment`]s they carry.

use std::path::PathBuf;
use std::time::Duration;

use crate::error::MasterError;
use crate::plan::Mode;
use crate::results::Format;

/// `component.variable=value`.
#[derive(Clone, Debug, PartialEq)]
pub struct Assignment {
    /// Component name.
    pub component: String,
    /// Variable name.
    pub variable: String,
    /// Value as text.
    pub value: String,
}

impl Assignment {
    /// Parses `component.variable=value`.
    pub fn parse(s: &str) -> Result<Assignment, MasterError> {
        let (target, value) = s
            .split_once('=')
            .ok_or_else(|| MasterError::system(format!("'{s}' is not component.variable=value")))?;
        let (component, variable) = target
            .split_once('.')
            .ok_or_else(|| MasterError::system(format!("'{target}' is not component.variable")))?;
        Ok(Assignment {
            component: component.to_owned(),
            variable: variable.to_owned(),
            value: value.to_owned(),
        })
    }
}

/// How to run.
#[derive(Clone, Debug)]
pub struct RunOptions {
    /// Overrides the system's start time.
    pub start_time: Option<f64>,
    /// Overrides the system's stop time.
    pub stop_time: Option<f64>,
    /// The relative tolerance given to each FMU's `fmi2SetupExperiment`
    /// (none by default: the FMUs' own).
    pub tolerance: Option<f64>,
    /// Overrides the system's base step.
    pub step: Option<f64>,
    /// Parameter and start values, applied after the system's bindings.
    pub sets: Vec<Assignment>,
    /// File-driven inputs: `component.variable=PATH[#COL][,hold|,linear]`.
    pub inputs: Vec<Assignment>,
    /// Where results.csv and summary.json go.
    pub out_dir: PathBuf,
    /// Record every this many seconds (a multiple of the base step); default:
    /// every base step.
    pub output_interval: Option<f64>,
    /// Signals to record (`component.variable`); default: every output.
    pub record: Option<Vec<String>>,
    /// The results file's format.
    pub format: Format,
    /// The coupling scheme.
    pub mode: Mode,
    /// Time each component's FMI calls.
    pub profile: bool,
    /// Show a progress bar on a terminal for runs longer than a second.
    pub progress: bool,
    /// Appended to component names to make instance names unique (sweeps).
    pub instance_suffix: String,
    /// Stop the run when one FMI call lasts longer than this (a hung FMU);
    /// the run then steps on a thread of its own (see [`crate::watchdog`]).
    pub call_time_limit: Option<Duration>,
    /// Pace the run to the wall clock (see [`crate::pacing`]); unpaced by
    /// default.
    pub real_time: Option<crate::pacing::RealTime>,
    /// Host each FMU instance in a child process of this program (`armc`,
    /// whose `host-fmu` serves it; see [`crate::isolate`]); in-process by
    /// default. `call_time_limit` then bounds each forwarded call.
    pub isolate: Option<PathBuf>,
}

impl RunOptions {
    /// Defaults: the system's own times, Gauss-Seidel, everything recorded.
    pub fn new(out_dir: impl Into<PathBuf>) -> RunOptions {
        RunOptions {
            start_time: None,
            stop_time: None,
            tolerance: None,
            step: None,
            sets: Vec::new(),
            inputs: Vec::new(),
            out_dir: out_dir.into(),
            output_interval: None,
            record: None,
            format: Format::Csv,
            mode: Mode::GaussSeidel,
            profile: false,
            progress: false,
            instance_suffix: String::new(),
            call_time_limit: None,
            real_time: None,
            isolate: None,
        }
    }
}

//! What a run reports: `summary.json` ([`Summary`], one [`ComponentSummary`]
//! per component) and the run's [`Outcome`].

use std::collections::BTreeMap;
use std::path::Path;
use std::time::Instant;

use armc_fmi2_xml::ModelDescription;
use serde::Serialize;

use super::RunOptions;
use crate::error::MasterError;
use crate::results::SignalStats;
use crate::ssp::{ComponentSpec, SystemSpec};

/// Per component in the summary.
#[derive(Clone, Debug, Serialize)]
pub struct ComponentSummary {
    /// Component name.
    pub name: String,
    /// The FMU file.
    pub fmu: String,
    /// The FMU's `modelName` (None where its description could not be read).
    pub model_name: Option<String>,
    /// The FMU's `guid`.
    pub guid: Option<String>,
    /// The FMU's `version` attribute, where it has one.
    pub version: Option<String>,
    /// Step factor.
    pub step_factor: u64,
    /// Seconds inside its FMI calls (with --profile).
    pub fmi_time_s: Option<f64>,
    /// Number of its FMI calls (with --profile).
    pub fmi_calls: Option<u64>,
    /// A device's exchanges: requests, replies, timeouts, late, lost,
    /// out-of-order, duplicate and foreign datagrams, round trips.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub device: Option<crate::device::DeviceReport>,
}

/// `summary.json`.
#[derive(Clone, Debug, Serialize)]
pub struct Summary {
    /// The version of the master that ran ([`crate::build_info::VERSION`]).
    pub armc_version: String,
    /// The source revision it was built from
    /// ([`crate::build_info::SOURCE_REVISION`]).
    pub source_revision: String,
    /// The system's name.
    pub system: String,
    /// Coupling scheme.
    pub mode: String,
    /// Start time (s).
    pub start_time: f64,
    /// Stop time (s).
    pub stop_time: f64,
    /// Base step (s).
    pub step: f64,
    /// Base steps completed.
    pub steps: u64,
    /// Simulated time reached (s).
    pub simulated_time_s: f64,
    /// Wall-clock time of the run, loading and initialization included (s).
    pub wall_time_s: f64,
    /// Simulated seconds per wall-clock second.
    pub real_time_factor: f64,
    /// Wall time outside FMI calls (with --profile).
    pub master_time_s: Option<f64>,
    /// Components.
    pub components: Vec<ComponentSummary>,
    /// Statistics of the recorded signals.
    pub signals: BTreeMap<String, SignalStats>,
    /// The unit of each recorded signal that declares one (its model
    /// description's `unit`), for plots and readers of the results.
    pub units: BTreeMap<String, String>,
    /// The results file.
    pub results: String,
    /// Why the run stopped early, if it did.
    pub error: Option<String>,
    /// How well a paced run (`--real-time`) kept its deadlines; its steps'
    /// lateness is in `lateness.csv` beside.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub real_time: Option<crate::pacing::RealTimeReport>,
}

/// A run's summary and, if it failed, why.
#[derive(Debug)]
pub struct Outcome {
    /// Always written to summary.json.
    pub summary: Summary,
    /// The failure, if any; results up to it are on disk.
    pub error: Option<MasterError>,
}

/// The summary before anything ran.
pub(super) fn base_summary(system: &SystemSpec, opts: &RunOptions) -> Summary {
    Summary {
        armc_version: crate::build_info::VERSION.to_owned(),
        source_revision: crate::build_info::SOURCE_REVISION.to_owned(),
        system: system.name.clone(),
        mode: opts.mode.name().to_owned(),
        start_time: opts.start_time.unwrap_or(system.start_time),
        stop_time: opts.stop_time.or(system.stop_time).unwrap_or(f64::NAN),
        step: opts.step.or(system.step).unwrap_or(f64::NAN),
        steps: 0,
        simulated_time_s: 0.0,
        wall_time_s: 0.0,
        real_time_factor: 0.0,
        master_time_s: None,
        components: Vec::new(),
        signals: BTreeMap::new(),
        units: BTreeMap::new(),
        results: opts
            .out_dir
            .join(opts.format.file_name())
            .display()
            .to_string(),
        error: None,
        real_time: None,
    }
}

/// Completes `summary` after the run and writes summary.json.
pub(super) fn finish(
    mut summary: Summary,
    error: Option<MasterError>,
    started: Instant,
    (signals, steps): (BTreeMap<String, SignalStats>, u64),
    opts: &RunOptions,
) -> Outcome {
    summary.signals = signals;
    summary.steps = steps;
    let wall = started.elapsed().as_secs_f64();
    summary.wall_time_s = wall;
    summary.simulated_time_s = summary.steps as f64 * summary.step;
    summary.real_time_factor = if wall > 0.0 {
        summary.simulated_time_s / wall
    } else {
        0.0
    };
    if opts.profile {
        let fmi: f64 = summary.components.iter().filter_map(|c| c.fmi_time_s).sum();
        summary.master_time_s = Some((wall - fmi).max(0.0));
    }
    summary.error = error.as_ref().map(ToString::to_string);
    if let Err(e) = write_summary(&opts.out_dir.join("summary.json"), &summary) {
        return Outcome {
            summary,
            error: Some(error.unwrap_or(e)),
        };
    }
    Outcome { summary, error }
}

/// `md`: the FMU's description, where it was read.
pub(super) fn component_summary(
    spec: &ComponentSpec,
    md: Option<&ModelDescription>,
) -> ComponentSummary {
    ComponentSummary {
        name: spec.name.clone(),
        fmu: spec.source.display().to_string(),
        model_name: md.map(|m| m.model_name.clone()),
        guid: md.map(|m| m.guid.clone()),
        version: md.and_then(|m| m.version.clone()),
        step_factor: spec.step_factor,
        fmi_time_s: None,
        fmi_calls: None,
        device: None,
    }
}

fn write_summary(path: &Path, s: &Summary) -> Result<(), MasterError> {
    let text = serde_json::to_string_pretty(s).map_err(|e| MasterError::system(e.to_string()))?;
    std::fs::write(path, text + "\n")
        .map_err(|e| MasterError::system(format!("{}: {e}", path.display())))
}

//! # armc-experiments
//!
//! Experiments that know our models, run through the `armc` master as a
//! library (the master itself knows only FMI and SSP): the ECG detector
//! benchmark ([`ecg_bench`]), the ReferenceEstimator's prediction benchmark
//! ([`prediction`]) and the closed-loop experiments ([`closed_loop`]).

pub mod case_systems;
pub mod closed_loop;
pub mod ecg_bench;
pub mod fig_5_1;
pub mod folds;
pub mod heatmap;
pub mod noise_stress;
pub mod prediction;
pub mod replay;

use std::path::{Path, PathBuf};

use armc_master::simulation::Assignment;
use armc_master::{RunOptions, Summary, SystemSpec};

/// The ReferenceEstimator's assignments for the thesis's equations as
/// printed, (4.1)-(4.4): no delay compensation, no carried drift (both ours).
pub const THESIS_ESTIMATOR: [&str; 2] = ["est.delayCompensation=false", "est.offsetCutoff=0"];

/// The workspace root (for the default system and data paths).
pub fn workspace_root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// Runs `system` into `out` with the `component.variable=value` assignments
/// `sets`, instances named after `out` (so parallel runs' logs stay apart),
/// and the options `opts` adds; the run's summary, or its error naming `out`.
pub fn run_into(
    system: &SystemSpec,
    out: &Path,
    sets: &[&String],
    opts: impl FnOnce(&mut RunOptions),
) -> Result<Summary, String> {
    let mut o = RunOptions::new(out);
    o.instance_suffix = out
        .file_name()
        .map(|s| format!("-{}", s.to_string_lossy()))
        .unwrap_or_default();
    o.sets = sets
        .iter()
        .map(|s| Assignment::parse(s))
        .collect::<Result<_, _>>()
        .map_err(|e| e.to_string())?;
    opts(&mut o);
    let outcome = armc_master::run(system, &o);
    match outcome.error {
        Some(e) => Err(format!("{}: {e}", out.display())),
        None => Ok(outcome.summary),
    }
}

//! # armc-experiments
//!
//! Experiments that know our models, run through the `armc` master as a
//! library (the master itself knows only FMI and SSP): the ECG detector
//! benchmark ([`ecg_bench`]), the ReferenceEstimator's prediction benchmark
//! ([`prediction`]) and the closed-loop experiments ([`closed_loop`]).

pub mod case_systems;
pub mod closed_loop;
pub mod ecg_bench;
pub mod heatmap;
pub mod prediction;
pub mod replay;

use std::path::PathBuf;

/// The workspace root (for the default system and data paths).
pub fn workspace_root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..")
}

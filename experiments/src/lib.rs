//! # armc-experiments
//!
//! Experiments that know our models, run through the `armc` master as a
//! library (the master itself knows only FMI and SSP): the ECG detector
//! benchmark ([`ecg_bench`]), the ReferenceEstimator's prediction benchmark
//! ([`prediction`]) and the closed-loop experiments ([`closed_loop`]).

pub mod case_systems;
pub mod charts;
pub mod closed_loop;
pub mod ecg_bench;
pub mod ecg_report;
pub mod fig_5_1;
pub mod folds;
pub mod heatmap;
pub mod noise_stress;
pub mod prediction;
pub mod replay;
pub mod report;

use std::path::{Path, PathBuf};

use armc_master::simulation::Assignment;
use armc_master::{RunOptions, Summary, SystemSpec};

/// The ReferenceEstimator's assignments for the thesis's equations as
/// printed, (4.1)-(4.4): no delay compensation, no carried drift (both ours).
pub const THESIS_ESTIMATOR: [&str; 2] = ["est.delayCompensation=false", "est.offsetCutoff=0"];

/// Where the default systems are (`systems/armc_loop.ssd` and its siblings)
/// and, above it, the default data directory: the unpacked release bundle or
/// installed wheel when the running program is its `bin/armc-experiments`
/// (the directory above `bin/` holds `systems/armc_loop.ssd`), else the
/// workspace it was built in.
pub fn install_root() -> PathBuf {
    std::env::current_exe()
        .ok()
        .and_then(|exe| installed_root(&exe))
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(".."))
}

/// `ROOT` for `ROOT/bin/<program>` where `ROOT/systems/armc_loop.ssd` exists.
fn installed_root(exe: &Path) -> Option<PathBuf> {
    let bin = exe.parent()?;
    let root = bin.parent()?;
    (bin.file_name()? == "bin" && root.join("systems").join("armc_loop.ssd").is_file())
        .then(|| root.to_path_buf())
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_unpacked_bundle_is_found_from_its_bin_directory() {
        let d = tempfile::tempdir().unwrap();
        let exe = d.path().join("bin").join("armc-experiments");
        std::fs::create_dir_all(exe.parent().unwrap()).unwrap();
        // No systems/armc_loop.ssd beside bin/: not a bundle.
        assert_eq!(installed_root(&exe), None);
        std::fs::create_dir_all(d.path().join("systems")).unwrap();
        std::fs::write(d.path().join("systems").join("armc_loop.ssd"), "").unwrap();
        assert_eq!(installed_root(&exe).as_deref(), Some(d.path()));
        // A program outside a bin/ directory (target/release) is not one.
        let elsewhere = d.path().join("release").join("armc-experiments");
        assert_eq!(installed_root(&elsewhere), None);
        // Built in the workspace, the tests fall back to it.
        assert!(
            install_root()
                .join("systems")
                .join("armc_loop.ssd")
                .is_file()
        );
    }
}

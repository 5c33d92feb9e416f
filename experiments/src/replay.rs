//! MIT-BIH records replayed through HeartMotion's WFDB mode: where they are
//! and the settings a replay run takes.

use std::path::{Path, PathBuf};

/// The header of MIT-BIH record `record` in the data directory (`data`, or
/// `$ARMC_DATA_DIR`, or `../shared/data`), or `None` after saying on stderr
/// that `who` skips it.
pub fn mitdb_header(data: Option<&Path>, record: &str, who: &str) -> Option<PathBuf> {
    let data = data
        .map(Path::to_path_buf)
        .unwrap_or_else(|| armc_wfdb::data_dir(&crate::install_root()));
    let hea = data.join("mitdb-ds1").join(format!("{record}.hea"));
    if hea.is_file() {
        Some(hea)
    } else {
        eprintln!(
            "{who}: SKIPPED MIT-BIH {record}: no {} (set ARMC_DATA_DIR or --data)",
            hea.display()
        );
        None
    }
}

/// The settings of a run whose heart is driven by the record `hea`: the WFDB
/// replay on lead MLII, and for the estimator a 2 s buffer and heart periods
/// to 1.9 s (slower hearts and ectopic pauses).
pub fn replay_sets(hea: &Path) -> Vec<String> {
    vec![
        format!("heart.replayFile={}", hea.display()),
        "heart.ecgChannel=MLII".into(),
        "est.bufferLength=4000".into(),
        "est.periodMax=1.9".into(),
    ]
}

//! # armc-wfdb
//!
//! PhysioNet WFDB records as the test data of this project ships them
//! (`../shared/data`): the header (`.hea`), signal files in format 212
//! (MIT-BIH: two 12-bit samples packed in three bytes) and format 16 (LUDB:
//! 16-bit little-endian), and annotation files in MIT format (`.atr`, and
//! LUDB's per-lead `.i`, `.ii`, …); and [`score`], the beat-by-beat comparison
//! of detections with annotations that ANSI/AAMI EC57 and WFDB `bxb` make. Formats as documented for the WFDB library
//! (Moody, *WFDB Applications Guide*, "header(5)", "signal(5)", "annot(5)").

mod annotations;
mod header;
pub mod score;
mod signals;

pub use annotations::{Annotation, is_beat, read_annotations, symbol};
pub use header::{Header, SignalSpec};
pub use signals::Record;

use std::fmt;
use std::path::{Path, PathBuf};

/// Why a record could not be read: the file and what is wrong with it.
#[derive(Debug, Clone, PartialEq)]
pub struct WfdbError {
    /// The file concerned.
    pub path: PathBuf,
    /// What is wrong.
    pub message: String,
}

impl WfdbError {
    pub(crate) fn new(path: &Path, message: impl Into<String>) -> WfdbError {
        WfdbError {
            path: path.to_owned(),
            message: message.into(),
        }
    }
}

impl fmt::Display for WfdbError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.path.display(), self.message)
    }
}

impl std::error::Error for WfdbError {}

/// The directory of the shared test recordings: `$ARMC_DATA_DIR`, or
/// `../shared/data` beside the workspace (given as `workspace_root`).
pub fn data_dir(workspace_root: &Path) -> PathBuf {
    std::env::var_os("ARMC_DATA_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| workspace_root.join("..").join("shared").join("data"))
}

/// For tests: `relative` (a file or directory) under [`data_dir`] if it is
/// there; otherwise None, after printing that the test is skipped and why.
pub fn test_data(workspace_root: &Path, relative: &str) -> Option<PathBuf> {
    let path = data_dir(workspace_root).join(relative);
    if path.exists() {
        Some(path)
    } else {
        eprintln!(
            "SKIPPED: no test data at {} (set ARMC_DATA_DIR)",
            path.display()
        );
        None
    }
}

//! What the overhead benches share: one timed run of the master.

use std::path::Path;
use std::time::{Duration, Instant};

use armc_master::results::Format;
use armc_master::{RunOptions, load, run};

/// Runs the system at `ssd` (until `stop`, else its own stop time), recording
/// nothing (`None`) or every output in `format`; returns the time of the run
/// (the system file read before it) and its steps.
pub fn master_run(ssd: &Path, stop: Option<f64>, record: Option<Format>) -> (Duration, u64) {
    let system = load(ssd).unwrap();
    let out = std::env::temp_dir().join(format!("armc-bench-{}", std::process::id()));
    let mut o = RunOptions::new(&out);
    o.stop_time = stop;
    match record {
        None => o.record = Some(Vec::new()),
        Some(f) => o.format = f,
    }
    let start = Instant::now();
    let outcome = run(&system, &o);
    let t = start.elapsed();
    assert!(outcome.error.is_none(), "{:?}", outcome.error);
    let _ = std::fs::remove_dir_all(&out);
    (t, outcome.summary.steps)
}

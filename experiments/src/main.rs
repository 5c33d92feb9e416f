//! `armc-experiments`: experiments that know our models, run through the
//! `armc` master as a library (the master itself knows only FMI and SSP).
//!
//! - `predict-bench`: the ReferenceEstimator's prediction benchmark (issue
//!   10): HeartMotion → EcgDetector → ReferenceEstimator
//!   (`systems/heart_prediction.ssd`) per mode, on the default synthetic
//!   data and on MIT-BIH-driven replays, scored against HeartMotion's
//!   noise-free preview; with `--sweep`, the Fig 5.1 grid of p against T for
//!   the constant mode, as a CSV and a heat map.

mod heatmap;
mod prediction;

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Parser, Subcommand};

#[derive(Parser)]
#[command(name = "armc-experiments", about = "Experiments on the ARMC loop")]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// The ReferenceEstimator's prediction benchmark.
    PredictBench(prediction::Options),
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::PredictBench(o) => prediction::bench(&o),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("armc-experiments: {e}");
            ExitCode::FAILURE
        }
    }
}

/// The workspace root (for the default system and data paths).
pub fn workspace_root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..")
}

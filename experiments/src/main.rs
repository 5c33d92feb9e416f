//! `armc-experiments`: experiments that know our models, run through the
//! `armc` master as a library (the master itself knows only FMI and SSP).
//!
//! - `predict-bench`: the ReferenceEstimator's prediction benchmark (issue
//!   10): HeartMotion → EcgDetector → ReferenceEstimator
//!   (`systems/heart_prediction.ssd`) per mode, on the default synthetic
//!   data and on MIT-BIH-driven replays, scored against HeartMotion's
//!   noise-free preview; with `--sweep`, the Fig 5.1 grid of p against T for
//!   the constant mode, as a CSV and a heat map.
//! - `ecg-bench`: an ECG detector FMU on each record of a WFDB database,
//!   scored beat by beat (EC57).
//! - `closed-loop`: the whole loop per case (Tables 5.4, A.1, A.2 and the
//!   MIT-BIH arrhythmia runs), `tables.md` with the thesis's figures beside
//!   ours, and the RHMPC-ECG run's figures.

use std::path::PathBuf;
use std::process::ExitCode;

use armc_experiments::{closed_loop, ecg_bench, prediction};

use clap::{CommandFactory, Parser, Subcommand};

#[derive(Parser)]
#[command(
    name = "armc-experiments",
    version = armc_master::build_info::LONG_VERSION,
    about = "Experiments on the ARMC loop"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// The ReferenceEstimator's prediction benchmark.
    PredictBench(prediction::Options),
    /// The closed-loop experiments and their tables.
    ClosedLoop(closed_loop::Options),
    /// Run an ECG detector FMU on each record of a WFDB database and score it beat by beat (EC57)
    EcgBench(EcgBenchArgs),
    /// Write noise stress test records: baseline wander, muscle artefact and electrode motion at
    /// 24 to -6 dB SNR (build-scripts/noise-stress scores them)
    NoiseRecords(NoiseArgs),
    /// Print the command-line reference as Markdown (the guide's cli.md)
    #[command(hide = true)]
    CliReference,
}

#[derive(clap::Args)]
struct NoiseArgs {
    /// The clean database
    #[arg(long)]
    db: PathBuf,
    /// Records (EC57's noise stress test uses 118 and 119)
    #[arg(long, num_args = 1.., default_values_t = ["118".to_string(), "119".to_string()])]
    records: Vec<String>,
    /// Output directory: one subdirectory per kind and SNR
    #[arg(long, default_value = "out/noise-stress")]
    out: PathBuf,
    /// Seed of the noise
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Kinds of noise: bw (baseline wander), ma (muscle artefact), em
    /// (electrode motion)
    #[arg(long, num_args = 1.., default_values_t = armc_experiments::noise_stress::KINDS.map(String::from))]
    kinds: Vec<String>,
    /// Signal-to-noise ratios (dB)
    #[arg(long, num_args = 1.., allow_negative_numbers = true,
          default_values_t = armc_experiments::noise_stress::SNRS_DB)]
    snrs: Vec<f64>,
}

#[derive(clap::Args)]
struct EcgBenchArgs {
    /// The database directory (.hea, .dat and annotation files)
    #[arg(long)]
    db: PathBuf,
    /// Records to run (default: every .hea in --db)
    #[arg(long, num_args = 1..)]
    records: Vec<String>,
    /// Output directory: <record>.txt, score.json
    #[arg(long, default_value = "out/ecg-bench")]
    out: PathBuf,
    /// The detector system: a component `ecg` with the EcgDetector interface
    /// (default: systems/ecg_bench.ssd of the workspace or the installed bundle)
    #[arg(long)]
    system: Option<PathBuf>,
    /// Score QRS, T and P peaks against a delineation (LUDB): channel and annotator `ii`
    #[arg(long)]
    waves: bool,
    /// Input channel, by index or description (default 0, with --waves ii)
    #[arg(long)]
    channel: Option<String>,
    /// Annotation file extension (default atr, with --waves the channel)
    #[arg(long)]
    annotator: Option<String>,
    /// A second lead: this channel into the detector's ecg2, with leads = 2
    #[arg(long)]
    channel2: Option<String>,
    /// Records run in parallel
    #[arg(long, default_value_t = 2)]
    jobs: usize,
    /// Score DIR/<record>.txt (`<peak sample> <decision sample>` lines) instead of running the system
    #[arg(long, value_name = "DIR")]
    detections: Option<PathBuf>,
    /// Held-out evaluation: split the records into K folds, tune on K-1 by the grid, score the
    /// held-out fold; writes OUT/folds.md
    #[arg(long, value_name = "K")]
    folds: Option<usize>,
    /// With --folds: a parameter and its values to search, NAME=v1,v2,... (repeatable; default:
    /// around each shipped default)
    #[arg(long, value_name = "NAME=V1,V2,...")]
    grid: Vec<String>,
}

fn ecg_bench(a: EcgBenchArgs) -> Result<(), String> {
    let system = a
        .system
        .clone()
        .unwrap_or_else(|| armc_experiments::install_root().join("systems/ecg_bench.ssd"));
    let spec = armc_master::load(&system).map_err(|e| e.to_string())?;
    let o = ecg_bench::BenchOptions {
        db: a.db,
        records: a.records,
        out: a.out.clone(),
        waves: a.waves,
        channel: a.channel,
        channel2: a.channel2,
        annotator: a.annotator,
        jobs: a.jobs,
        detections: a.detections,
    };
    if let Some(k) = a.folds {
        let grid = if a.grid.is_empty() {
            armc_experiments::folds::default_grid(o.waves)
        } else {
            a.grid
                .iter()
                .map(|g| armc_experiments::folds::parse_grid(g))
                .collect::<Result<_, _>>()?
        };
        print!(
            "{}",
            armc_experiments::folds::cross_validate(&o, k, &grid)
                .map_err(|e| e.to_string())?
                .table
        );
        println!("{}", o.out.join("folds.md").display());
        return Ok(());
    }
    if !a.grid.is_empty() {
        return Err("--grid needs --folds".into());
    }
    let report = ecg_bench::bench(&spec, &o).map_err(|e| e.to_string())?;
    print!("{}", ecg_bench::tables(&report, a.waves));
    println!("{}", a.out.join("score.json").display());
    let command: Vec<String> = std::env::args().collect();
    let page = armc_experiments::ecg_report::write(&o, &report, &command.join(" "))
        .map_err(|e| e.to_string())?;
    println!("report: {}", page.display());
    Ok(())
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::PredictBench(o) => prediction::bench(&o),
        Command::ClosedLoop(o) => closed_loop::experiments(&o),
        Command::EcgBench(a) => ecg_bench(a),
        Command::NoiseRecords(a) => armc_experiments::noise_stress::write_all(
            &a.db,
            &a.records,
            &a.out,
            a.seed,
            (&a.kinds, &a.snrs),
        )
        .map(|dirs| {
            for d in dirs {
                println!("{}", d.display());
            }
        }),
        Command::CliReference => {
            print!("{}", armc_master::cli_reference::markdown(&Cli::command()));
            Ok(())
        }
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("armc-experiments: {e}");
            ExitCode::FAILURE
        }
    }
}

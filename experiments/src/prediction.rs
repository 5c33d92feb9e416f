//! The ReferenceEstimator's prediction benchmark.
//!
//! The system `systems/heart_prediction.ssd` runs HeartMotion → EcgDetector →
//! ReferenceEstimator at the 2 kHz control rate. After each step the
//! estimator's output m predicts the position m samples after the output time
//! (`estimate + breathing`), and HeartMotion's `preview<m>` at the same time
//! is the true (noise-free) position m samples ahead. The score is the 3-D
//! RMS of their difference over m = 1..T and over every recorded step after
//! a warm-up:
//!
//! ```text
//! e = sqrt( mean_{k, m=1..T} Σ_axes (estimate_m[k] + breathing[k] − preview_m[k])² )
//! ```
//!
//! Steps are recorded every 19 samples (9.5 ms, prime to the 0.5 s heart
//! period so the recorded steps cover every phase of the cycle).

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use armc_master::{SystemSpec, parallel, plot};

use crate::{THESIS_ESTIMATOR, replay};

const AXES: [&str; 3] = ["X", "Y", "Z"];
/// Recording interval in samples.
const RECORD_EVERY: usize = 19;
/// The control step (s).
const STEP: f64 = 0.0005;

/// `armc-experiments predict-bench` options.
#[derive(clap::Args, Clone, Debug)]
pub struct Options {
    /// The system (default: systems/heart_prediction.ssd).
    #[arg(long)]
    system: Option<PathBuf>,
    /// Output directory.
    #[arg(long, default_value = "out/prediction")]
    out: PathBuf,
    /// Simulated time per run (s).
    #[arg(long, default_value_t = 60.0)]
    stop_time: f64,
    /// Time before scoring starts (s).
    #[arg(long, default_value_t = 5.0)]
    warmup: f64,
    /// Horizon T (samples).
    #[arg(long, default_value_t = 50)]
    horizon: usize,
    /// HeartMotion's seed for the synthetic data.
    #[arg(long, default_value_t = 1)]
    seed: i32,
    /// MIT-BIH records replayed (from DATA/mitdb-ds1); none with --no-replay.
    #[arg(long, value_delimiter = ',', default_value = "119,208")]
    records: Vec<String>,
    /// Skip the MIT-BIH-driven replays.
    #[arg(long)]
    no_replay: bool,
    /// The data directory (default: $ARMC_DATA_DIR or ../shared/data).
    #[arg(long)]
    data: Option<PathBuf>,
    /// Parallel runs.
    #[arg(long, default_value_t = 2)]
    jobs: usize,
    /// Extra `component.variable=value` for every run.
    #[arg(long = "set")]
    sets: Vec<String>,
    /// Also run the Fig 5.1 sweep of the constant mode (p = 2..9, T = 10..90).
    #[arg(long)]
    sweep: bool,
}

/// One estimator configuration of the table.
struct Estimator {
    name: &'static str,
    sets: &'static [&'static str],
}

const ESTIMATORS: [Estimator; 6] = [
    Estimator {
        name: "constant (4.1)-(4.3), thesis",
        sets: &["est.mode=0", THESIS_ESTIMATOR[0], THESIS_ESTIMATOR[1]],
    },
    Estimator {
        name: "constant, delay-compensated",
        sets: &["est.mode=0"],
    },
    Estimator {
        name: "ecg (4.4), thesis",
        sets: &["est.mode=1", THESIS_ESTIMATOR[0], THESIS_ESTIMATOR[1]],
    },
    Estimator {
        name: "ecg, delay-compensated (default)",
        sets: &["est.mode=1"],
    },
    Estimator {
        name: "adaptive (ours)",
        sets: &["est.mode=2"],
    },
    Estimator {
        name: "exact (preview)",
        sets: &["est.mode=3"],
    },
];

/// A data set: name and the settings that make it.
struct DataSet {
    name: String,
    sets: Vec<String>,
}

/// The score of one run.
#[derive(Clone, Debug, PartialEq)]
pub struct Score {
    /// RMS over m = 1..T (mm).
    pub rms: f64,
    /// RMS at m = 1, T/2 and T (mm).
    pub at: [f64; 3],
    /// Steps scored.
    pub steps: usize,
}

fn err(e: impl std::fmt::Display) -> String {
    e.to_string()
}

/// The columns a run records for horizon `t`.
pub fn recorded(t: usize) -> Vec<String> {
    let mut v = Vec::new();
    for a in AXES {
        v.push(format!("est.breathing{a}"));
        for m in 1..=t {
            v.push(format!("est.estimate{a}{m}"));
            v.push(format!("heart.preview{a}{m}"));
        }
    }
    v
}

/// Scores a results file of a run with horizon `t` from `warmup` seconds.
pub fn score(results: &Path, t: usize, warmup: f64) -> Result<Score, String> {
    let vars = recorded(t);
    let (time, cols) = plot::read_columns(results, &vars).map_err(err)?;
    let stride = 1 + 2 * t;
    let (mut sum, mut at, mut n) = (0.0, [0.0; 3], 0usize);
    let probes = [1, t.div_ceil(2), t];
    for (row, &tk) in time.iter().enumerate() {
        if tk < warmup {
            continue;
        }
        n += 1;
        for a in 0..3 {
            let b = cols[a * stride][row];
            for m in 1..=t {
                let est = cols[a * stride + 1 + 2 * (m - 1)][row];
                let truth = cols[a * stride + 2 + 2 * (m - 1)][row];
                let e = est + b - truth;
                sum += e * e;
                for (p, acc) in probes.iter().zip(at.iter_mut()) {
                    if *p == m {
                        *acc += e * e;
                    }
                }
            }
        }
    }
    if n == 0 {
        return Err(format!(
            "{}: no step after the {warmup} s warm-up",
            results.display()
        ));
    }
    Ok(Score {
        rms: (sum / (n * t) as f64).sqrt(),
        at: at.map(|s| (s / n as f64).sqrt()),
        steps: n,
    })
}

/// Runs `system` with `sets` into `out` and scores it.
pub fn run_scored(
    system: &SystemSpec,
    sets: &[String],
    out: &Path,
    stop_time: f64,
    t: usize,
    warmup: f64,
) -> Result<Score, String> {
    crate::run_into(system, out, &sets.iter().collect::<Vec<_>>(), |o| {
        o.stop_time = Some(stop_time);
        o.output_interval = Some(RECORD_EVERY as f64 * STEP);
        o.record = Some(recorded(t));
    })?;
    score(&out.join("results.csv"), t, warmup)
}

/// The mean R-R interval of a record's annotated beats (s).
fn mean_rr(hea: &Path, fs: f64) -> Result<f64, String> {
    let atr = hea.with_extension("atr");
    let beats: Vec<u64> = armc_wfdb::read_annotations(&atr)
        .map_err(err)?
        .iter()
        .filter(|a| armc_wfdb::is_beat(a.symbol()))
        .map(|a| a.sample)
        .collect();
    if beats.len() < 2 {
        return Err(format!("{}: fewer than two beats", atr.display()));
    }
    Ok((beats[beats.len() - 1] - beats[0]) as f64 / (beats.len() - 1) as f64 / fs)
}

fn data_sets(o: &Options) -> Result<Vec<DataSet>, String> {
    let mut v = vec![DataSet {
        name: format!("synthetic, seed {}", o.seed),
        sets: vec![format!("heart.seed={}", o.seed)],
    }];
    if o.no_replay {
        return Ok(v);
    }
    for r in &o.records {
        let Some(hea) = replay::mitdb_header(o.data.as_deref(), r, "predict-bench") else {
            continue;
        };
        let rr = mean_rr(&hea, 360.0)?;
        let mut sets = replay::replay_sets(&hea);
        // The constant mode at the record's mean R-R interval.
        sets.push(format!("est.constantPeriod={rr:.4}"));
        v.push(DataSet {
            name: format!("MIT-BIH {r} replay (mean RR {rr:.3} s)"),
            sets,
        });
    }
    Ok(v)
}

/// `predict-bench`: the table, and with `--sweep` the Fig 5.1 grid.
pub fn bench(o: &Options) -> Result<(), String> {
    let root = crate::install_root();
    let system_path = o
        .system
        .clone()
        .unwrap_or_else(|| root.join("systems/heart_prediction.ssd"));
    let system = armc_master::load(&system_path).map_err(err)?;
    std::fs::create_dir_all(&o.out).map_err(|e| format!("{}: {e}", o.out.display()))?;
    let sets_all = |extra: &[String]| {
        let mut s = vec![
            format!("est.horizon={}", o.horizon),
            // The exact mode reads one preview sample beyond T.
            format!("heart.previewLength={}", (o.horizon + 1).min(200)),
        ];
        s.extend(extra.iter().cloned());
        s.extend(o.sets.iter().cloned());
        s
    };
    let data = data_sets(o)?;
    let mut jobs = Vec::new();
    for (di, d) in data.iter().enumerate() {
        for (ei, e) in ESTIMATORS.iter().enumerate() {
            let mut extra = d.sets.clone();
            extra.extend(e.sets.iter().map(|s| s.to_string()));
            jobs.push((di, ei, sets_all(&extra)));
        }
    }
    let scores = parallel::map(jobs.len(), o.jobs, |i| {
        let (di, ei, sets) = &jobs[i];
        let out = o.out.join(format!("run-{di}-{ei}"));
        let r = run_scored(&system, sets, &out, o.stop_time, o.horizon, o.warmup);
        eprintln!(
            "predict-bench: {} / {}: {}",
            data[*di].name,
            ESTIMATORS[*ei].name,
            match &r {
                Ok(s) => format!("{:.4} mm", s.rms),
                Err(e) => e.clone(),
            }
        );
        r
    });
    let mut table = String::new();
    let _ = writeln!(
        table,
        "Prediction RMS error (3-D, mm) over m = 1..T = {} ({} ms), {} s runs scored from {} s, \
         against HeartMotion's noise-free future position\n",
        o.horizon,
        o.horizon as f64 * STEP * 1e3,
        o.stop_time,
        o.warmup
    );
    let _ = writeln!(
        table,
        "| data | estimator | RMS, m = 1..T | m = 1 | m = T/2 | m = T | ratio to ecg |"
    );
    let _ = writeln!(table, "|---|---|---|---|---|---|---|");
    for (di, d) in data.iter().enumerate() {
        let ecg = scores[di * ESTIMATORS.len() + 3]
            .as_ref()
            .ok()
            .map(|s| s.rms);
        for (ei, e) in ESTIMATORS.iter().enumerate() {
            match &scores[di * ESTIMATORS.len() + ei] {
                Ok(s) => {
                    let ratio = ecg.map_or("".into(), |r| format!("{:.3}", s.rms / r));
                    let _ = writeln!(
                        table,
                        "| {} | {} | {:.4} | {:.4} | {:.4} | {:.4} | {ratio} |",
                        d.name, e.name, s.rms, s.at[0], s.at[1], s.at[2]
                    );
                }
                Err(er) => {
                    let _ = writeln!(table, "| {} | {} | failed: {er} | | | | |", d.name, e.name);
                }
            }
        }
    }
    print!("{table}");
    let path = o.out.join("table.md");
    std::fs::write(&path, &table).map_err(|e| format!("{}: {e}", path.display()))?;
    let failed = scores.iter().filter(|s| s.is_err()).count();
    if o.sweep {
        sweep(o, &system, &data[0])?;
    }
    if failed > 0 {
        return Err(format!("{failed} runs failed (see the table)"));
    }
    Ok(())
}

/// The Fig 5.1 grid for the constant mode (as in the thesis, without delay
/// compensation): p = 2..9 against T = 10..90.
fn sweep(o: &Options, system: &SystemSpec, d: &DataSet) -> Result<(), String> {
    crate::fig_5_1::sweep(
        &o.out,
        o.jobs,
        "Constant-period estimator: RMS error (mm) against p and T (Fig 5.1)",
        &format!(
            "cell: 3-D RMS prediction error (mm) over m = 1..T, scored from {} s of {} s; heart seed {}",
            o.warmup, o.stop_time, o.seed
        ),
        &[],
        "",
        |p, t| {
            let mut sets = d.sets.clone();
            sets.extend([
                "est.mode=0".to_string(),
                THESIS_ESTIMATOR[0].into(),
                THESIS_ESTIMATOR[1].into(),
                format!("est.correctionOrder={p}"),
                format!("est.horizon={t}"),
                format!("heart.previewLength={}", (t + 1).min(200)),
            ]);
            sets.extend(o.sets.iter().cloned());
            let out = o.out.join(format!("sweep-p{p}-T{t}"));
            run_scored(system, &sets, &out, o.stop_time, t, o.warmup).map(|s| vec![s.rms])
        },
    )?;
    Ok(())
}

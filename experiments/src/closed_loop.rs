//! The closed-loop experiments: the whole ARMC loop (`systems/armc_loop.ssd`:
//! HeartMotion → EcgDetector → ReferenceEstimator → RhmpcController →
//! PhantomPlant at 2 kHz) per case, scored as the dissertation scores them,
//! with its simulation figures beside ours (Tables 5.4, A.1, A.2); and,
//! beyond the thesis, the loop closed on the WhiskerSensor's measurement
//! (`systems/armc_loop_whisker.ssd`) and on MIT-BIH arrhythmias.
//!
//! Each run lasts the warm-up plus 56 s. The loop starts in the safe mode and
//! hands over to the feedforward once the ECG's confidence is established (a
//! few beats), so scoring starts after the warm-up: the "10 s" columns score
//! the first 10 s after it, the "56 s" columns all 56 s (the thesis's first
//! 10 s segment and its 56 s record). `--quick` runs only the 10 s.
//!
//! Metrics (5.2): the 3-D end-effector-minus-heart RMS and maximum error (mm),
//! the heart being HeartMotion's noise-free breathing + heartbeat, and the RMS
//! control effort sqrt(mean Σ_axes u²) (N·mm). For the arrhythmia runs also
//! the RMS error while the rhythm is flagged or the safe mode holds, the
//! largest |torque| against its limit, and the longest time from a rising
//! irregularity flag to the safe mode.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use armc_master::{SystemSpec, parallel, plot, results};

use crate::case_systems::{self, Connection};
use crate::replay;

const AXES: [&str; 3] = ["X", "Y", "Z"];
/// The controller's default torque limits (N·mm).
const TORQUE_LIMIT: [f64; 3] = [1700.0, 1400.0, 1400.0];

/// `armc-experiments closed-loop` options.
#[derive(clap::Args, Clone, Debug)]
pub struct Options {
    /// The system (default: systems/armc_loop.ssd).
    #[arg(long)]
    system: Option<PathBuf>,
    /// Output directory.
    #[arg(long, default_value = "out/experiments")]
    out: PathBuf,
    /// The 10 s cases only (for CI).
    #[arg(long)]
    quick: bool,
    /// Only the case of this name, or the cases whose name contains it
    /// (repeatable).
    #[arg(long)]
    only: Vec<String>,
    /// Warm-up before scoring (s).
    #[arg(long, default_value_t = 5.0)]
    warmup: f64,
    /// Parallel runs.
    #[arg(long, default_value_t = 2)]
    jobs: usize,
    /// The data directory (default: $ARMC_DATA_DIR or ../shared/data).
    #[arg(long)]
    data: Option<PathBuf>,
    /// Keep every run's results file, results.parquet (default: only the
    /// figure case's).
    #[arg(long)]
    keep: bool,
    /// Extra `component.variable=value` for every run.
    #[arg(long = "set")]
    sets: Vec<String>,
    /// Only write one SSP system per case into this directory (FMU sources
    /// relative to it), then stop; `experiments/systems` holds them.
    #[arg(long, value_name = "DIR")]
    write_systems: Option<PathBuf>,
    /// Instead of the cases, the Fig 5.1 grid: RHMPC-ECG's closed-loop RMS
    /// error (first 10 s) for p = 2..9 against T = 10..90.
    #[arg(long)]
    sweep: bool,
}

/// The tuned case's name.
pub const TUNED_CASE: &str =
    "RHMPC, ECG period (4.4), Q2, R, T and p tuned (armc_dask; tuned on seed 1's first 10 s)";

/// RHMPC-ECG's weights and horizons as `python -m armc_dask tune` found them
/// (issue 17; README "Sweeps and tuning"): 80 TPE trials (seed 1, 16 random
/// first) over Q2 ∈ [1, 1000] and R ∈ [1e-4, 1] per axis (log), T ∈ 10..90
/// (estimator and controller alike) and p ∈ 2..9, minimising the 3-D RMS
/// error over the first 10 s after the warm-up of data set (c), seed 1; the
/// best, rounded to 3 digits. Table 5.1 has Q2 = 50, 30, 30, R = 0.003, 0.05,
/// 0.05, T = 50, p = 6.
pub const TUNED_RHMPC_ECG: [&str; 10] = [
    "est.mode=1",
    "ctrl.q2_1=231",
    "ctrl.q2_2=466",
    "ctrl.q2_3=19.8",
    "ctrl.r_1=0.000476",
    "ctrl.r_2=0.418",
    "ctrl.r_3=0.00256",
    "est.horizon=76",
    "ctrl.horizon=76",
    "est.correctionOrder=9",
];

/// The dissertation's simulation figures for a case (those its tables show
/// legibly): RMS and maximum error at 10 s and 56 s (mm), RMS effort at 10 s
/// and 56 s (N·mm).
#[derive(Clone, Copy, Debug, Default)]
struct Thesis {
    rms10: Option<f64>,
    max10: Option<f64>,
    rms56: Option<f64>,
    max56: Option<f64>,
    effort10: Option<f64>,
    effort56: Option<f64>,
}

/// One case.
#[derive(Clone, Debug)]
struct Case {
    /// The system: 0 `armc_loop.ssd`, 1 `armc_loop_whisker.ssd`.
    system: usize,
    table: &'static str,
    name: String,
    sets: Vec<String>,
    thesis: Thesis,
    /// Scored with the safety metrics (arrhythmia and fault cases).
    arrhythmia: bool,
    /// When the case's injected fault begins (s), for the fault-to-safe-mode time.
    fault_at: Option<f64>,
    /// A base step other than the system's (s).
    step: Option<f64>,
    /// Scored over the first 10 s only, also in a full run.
    short: bool,
}

/// What a run measured over one scoring window.
#[derive(Clone, Copy, Debug, Default)]
pub struct Metrics {
    /// 3-D RMS error (mm).
    pub rms: f64,
    /// 3-D maximum error (mm).
    pub max: f64,
    /// 3-D RMS error against the measured data (mm): the end effector minus
    /// HeartMotion's measured position (noise and outliers included) as the
    /// loop's data set delivers it, the thesis's scoring.
    pub measured_rms: f64,
    /// 3-D maximum error against the measured data (mm).
    pub measured_max: f64,
    /// 3-D RMS error against the measured data at HeartMotion's samples
    /// only (mm): at the first loop tick at or after each sample instant
    /// j / fs (within one loop step), where the data as any data set
    /// delivers it is the sample itself, not its interpolation or
    /// extrapolation.
    pub sample_rms: f64,
    /// 3-D RMS of the measured position minus the truth (mm): the data's
    /// noise, outliers and (data set (b)) extrapolation error.
    pub measured_noise: f64,
    /// 3-D RMS error against the data as the estimator filtered it (mm):
    /// zero phase for data set (a), online (with its group delay) otherwise.
    pub filtered_rms: f64,
    /// RMS control effort (N·mm).
    pub effort: f64,
    /// The axes' RMS efforts summed, Σ_i sqrt(mean u_i²) (N·mm): the other
    /// reading of "RMS control effort" in 3-D.
    pub effort_sum: f64,
    /// RMS error while flagged or in the safe mode (mm), if any such sample.
    pub flagged_rms: Option<f64>,
    /// Largest |torque| over its limit.
    pub torque_ratio: f64,
    /// Longest time from a rising irregularity flag to the safe mode (s).
    pub safe_latency: Option<f64>,
    /// Time from the injected fault's onset to the safe mode (s).
    pub fault_latency: Option<f64>,
    /// Fraction of the window in the safe mode.
    pub safe_fraction: f64,
}

fn err(e: impl std::fmt::Display) -> String {
    e.to_string()
}

fn s(v: &[&str]) -> Vec<String> {
    v.iter().map(|x| x.to_string()).collect()
}

/// Thesis figures: RMS (max) at 10 s, RMS (max) at 56 s, effort at 10 s and
/// 56 s where legible.
fn thesis(
    (rms10, max10): (f64, Option<f64>),
    (rms56, max56): (f64, f64),
    (effort10, effort56): (Option<f64>, Option<f64>),
) -> Thesis {
    Thesis {
        rms10: Some(rms10),
        max10,
        rms56: Some(rms56),
        max56: Some(max56),
        effort10,
        effort56,
    }
}

/// The thesis's three data sets (5.1) as HeartMotion and the estimator make
/// them: the table, its title, what each sets, and the simulation figures of
/// exact / constant / ECG (only those the text of its tables shows legibly:
/// Table 5.2's ECG maximum at 10 s and several efforts are garbled; Table
/// 5.3's 56 s effort of the exact reference reads "315" beside a PHANToM
/// "679", both with the decimal point lost).
fn data_sets(zero_phase: &Path) -> [(&'static str, &'static str, Vec<String>, [Thesis; 3]); 3] {
    [
        (
            "5.2",
            "Table 5.2: data set (a), filtered offline with zero group delay (forward-backward), cubic to 2 kHz",
            vec![
                "heart.interpolation=2".into(),
                format!("est.zeroPhaseFile={}", zero_phase.display()),
            ],
            [
                thesis(
                    (0.302, Some(1.539)),
                    (0.295, 1.732),
                    (Some(14.4), Some(14.8)),
                ),
                thesis((0.718, Some(2.828)), (0.726, 3.826), (None, Some(17.6))),
                thesis((0.524, None), (0.533, 3.066), (None, Some(16.2))),
            ],
        ),
        (
            "5.3",
            "Table 5.3: data set (b), raw 256.94 Hz samples extrapolated online to 2 kHz (HeartMotion `interpolation = 3`), filtered online",
            vec!["heart.interpolation=3".into()],
            [
                thesis(
                    (0.282, Some(1.448)),
                    (0.280, 1.801),
                    (Some(31.8), Some(31.5)),
                ),
                thesis((0.644, Some(2.966)), (0.660, 4.290), (None, Some(36.6))),
                thesis((0.502, Some(2.930)), (0.520, 3.833), (None, None)),
            ],
        ),
        (
            "5.4",
            "Table 5.4: data set (c), cubic (Catmull-Rom) to 2055.5 Hz, read at the 2 kHz loop's own times, filtered online",
            Vec::new(),
            [
                thesis(
                    (0.276, Some(1.267)),
                    (0.275, 1.610),
                    (Some(17.1), Some(17.1)),
                ),
                thesis(
                    (0.640, Some(2.811)),
                    (0.656, 3.208),
                    (Some(22.5), Some(21.6)),
                ),
                thesis((0.491, Some(2.748)), (0.503, 2.896), (Some(19.4), None)),
            ],
        ),
    ]
}

/// Data set (a)'s recording number `i`: HeartMotion's raw samples, which the
/// estimator filters forward and backward (one recording per heart the data
/// set (a) cases ask for; 0 is the default heart's).
fn zero_phase_file(o: &Options, i: usize) -> PathBuf {
    let dir = if i == 0 {
        "data-set-a".to_string()
    } else {
        format!("data-set-a-{i}")
    };
    let path = o.out.join(dir).join("results.csv");
    std::path::absolute(&path).unwrap_or(path)
}

/// HeartMotion parameters that do not change its samples (only how they are
/// delivered, or the preview).
const SAMPLE_FREE: [&str; 2] = ["heart.interpolation=", "heart.preview"];

/// Points each data set (a) case at the recording of its own heart (its
/// `heart.*` assignments that change the samples) and returns the
/// recordings to make: path and those assignments.
fn zero_phase_recordings(o: &Options, cases: &mut [Case]) -> Vec<(PathBuf, Vec<String>)> {
    let mut hearts: Vec<Vec<String>> = Vec::new();
    for c in cases.iter_mut().filter(|c| c.table == "5.2") {
        let heart: Vec<String> = c
            .sets
            .iter()
            .filter(|s| s.starts_with("heart.") && !SAMPLE_FREE.iter().any(|p| s.starts_with(p)))
            .cloned()
            .collect();
        let i = hearts.iter().position(|h| *h == heart).unwrap_or_else(|| {
            hearts.push(heart);
            hearts.len() - 1
        });
        let file = format!("est.zeroPhaseFile={}", zero_phase_file(o, i).display());
        for s in c
            .sets
            .iter_mut()
            .filter(|s| s.starts_with("est.zeroPhaseFile="))
        {
            s.clone_from(&file);
        }
    }
    hearts
        .into_iter()
        .enumerate()
        .map(|(i, h)| (zero_phase_file(o, i), h))
        .collect()
}

/// The suffix that names a case of data set `table` (none for Table 5.4's,
/// the default data).
fn data_set_suffix(table: &str) -> &'static str {
    match table {
        "5.2" => ", data set (a)",
        "5.3" => ", data set (b)",
        _ => "",
    }
}

/// The heart-rate standard deviations (bpm) of the variability cases, beside
/// HeartMotion's default 1.5 (RR standard deviation 60 σ / 120² s: 9.4 and
/// 12.5 ms).
const HRV_STDS: [f64; 2] = [2.25, 3.0];

fn cases(o: &Options) -> Vec<Case> {
    let rigid = ["plant.model=rigid_body", "ctrl.rigidBodyCompensation=true"];
    // Both past-cycle estimators read the past cycle ahead by the noise
    // filter's delay (the estimator's default); the thesis's own form, without
    // it, follows on data set (c).
    let estimators = [
        ("RHMPC, exact reference", "est.mode=3"),
        ("RHMPC, constant period (4.1)-(4.3)", "est.mode=0"),
        ("RHMPC, ECG period (4.4)", "est.mode=1"),
        ("RHMPC, adaptive template (ours)", "est.mode=2"),
    ];
    let mut v = Vec::new();
    for (table, _, data, figures) in data_sets(&zero_phase_file(o, 0)) {
        for (k, (name, mode)) in estimators.iter().enumerate() {
            let mut sets = data.clone();
            sets.push(mode.to_string());
            v.push(Case {
                system: 0,
                table,
                name: format!("{name}{}", data_set_suffix(table)),
                sets,
                thesis: figures.get(k).copied().unwrap_or_default(),
                arrhythmia: false,
                fault_at: None,
                step: None,
                short: false,
            });
            if k == 0 {
                // The thesis's exact reference can only have been the future
                // of its measured data, noise and outliers included.
                let mut sets = data.clone();
                sets.extend(s(&EXACT_FROM_DATA));
                v.push(Case {
                    system: 0,
                    table,
                    name: format!("{MEASURED_EXACT}{}", data_set_suffix(table)),
                    sets,
                    thesis: figures[0],
                    arrhythmia: false,
                    fault_at: None,
                    step: None,
                    short: false,
                });
            }
        }
        // The same without the sonomicrometer's outliers, which the thesis
        // removed in part (2.2): what sets the maxima.
        let with: Vec<Case> = v
            .iter()
            .filter(|c| c.table == table && k_of(&c.name).is_some())
            .cloned()
            .collect();
        for c in with {
            let mut sets = c.sets.clone();
            sets.push("heart.outlierRate=0".into());
            // And, on data sets (a) and (b) (the variability rows below are
            // (c)'s), the estimators with more heart-rate variability.
            if table != "5.4" && k_of(&c.name).is_some_and(|k| k > 0) {
                let mut sets = c.sets.clone();
                sets.push(format!("heart.heartRateStd={}", HRV_STDS[1]));
                v.push(Case {
                    name: more_variability(&c.name),
                    sets,
                    thesis: Thesis::default(),
                    ..c.clone()
                });
            }
            v.push(Case {
                name: without_outliers(&c.name),
                sets,
                thesis: Thesis::default(),
                ..c
            });
        }
    }
    for (name, mode) in [&estimators[1], &estimators[2]] {
        v.push(Case {
            system: 0,
            table: "5.4",
            name: format!("{name}, thesis form (no delay compensation, no drift)"),
            sets: std::iter::once(mode.to_string())
                .chain(crate::THESIS_ESTIMATOR.map(String::from))
                .collect(),
            thesis: Thesis::default(),
            arrhythmia: false,
            fault_at: None,
            step: None,
            short: false,
        });
    }
    // Beyond Table 5.1: RHMPC-ECG with Q2, R, T and p tuned by Optuna on a
    // Dask cluster (issue 17; TUNED_RHMPC_ECG), on seed 1's first 10 s only.
    v.push(Case {
        system: 0,
        table: "5.4",
        name: TUNED_CASE.into(),
        sets: TUNED_RHMPC_ECG.iter().map(|x| x.to_string()).collect(),
        thesis: Thesis::default(),
        arrhythmia: false,
        fault_at: None,
        step: None,
        short: false,
    });
    // How 2055.5 Hz data met a 2 kHz controller, the other reading: one
    // sample per 0.5 ms tick, so the recording plays 2.7 % slow.
    for (name, mode) in [&estimators[1], &estimators[2]] {
        let sets = vec![
            mode.to_string(),
            format!("heart.playbackRate={}", 2000.0 / 2055.5),
        ];
        v.push(Case {
            system: 0,
            table: "tick",
            name: format!("{name}, one 2055.5 Hz sample per tick"),
            sets,
            thesis: Thesis::default(),
            arrhythmia: false,
            fault_at: None,
            step: None,
            short: false,
        });
    }
    // The ECG-measured period helps as much as the period varies: the
    // thesis's data set does not say how much its animal's did, so data set
    // (c) again with the synthetic heart's RR variability raised (its default
    // heartRateStd of 1.5 bpm is an RR standard deviation of 6.25 ms at
    // 120 bpm). None of the estimators was tuned on these runs.
    for hr_std in HRV_STDS {
        for (name, mode) in &estimators[..3] {
            v.push(Case {
                system: 0,
                table: "hrv",
                name: format!("{name}, heartRateStd {hr_std} bpm"),
                sets: vec![mode.to_string(), format!("heart.heartRateStd={hr_std}")],
                thesis: Thesis::default(),
                arrhythmia: false,
                fault_at: None,
                step: None,
                short: false,
            });
        }
    }
    // Table A.1's baselines (first 10 s only), each with the noise-free and
    // the measured future as the reference.
    for (law, mode, rms10, effort10) in [
        ("PD", "ctrl.mode=1", 0.443, 104.8),
        ("pole placement", "ctrl.mode=2", 0.656, 312.3),
    ] {
        let thesis = Thesis {
            rms10: Some(rms10),
            effort10: Some(effort10),
            ..Thesis::default()
        };
        for (reference, sets) in [
            ("exact reference", vec!["est.mode=3"]),
            (
                "exact reference from the measured data",
                EXACT_FROM_DATA.to_vec(),
            ),
        ] {
            let mut sets = s(&sets);
            sets.push(mode.into());
            v.push(Case {
                system: 0,
                table: "A.1",
                name: format!("{law}, {reference}"),
                sets,
                thesis,
                arrhythmia: false,
                fault_at: None,
                step: None,
                short: false,
            });
        }
    }
    for (law, mode, est) in [("PD", "1", "3"), ("RHMPC-ECG", "0", "1")] {
        for (label, payload) in [("bare", "0"), ("6.519 g payload", "0.006519")] {
            let mut sets = s(&rigid);
            sets.extend([
                format!("ctrl.mode={mode}"),
                format!("est.mode={est}"),
                format!("plant.payloadMass={payload}"),
            ]);
            v.push(Case {
                system: 0,
                table: "A.2",
                name: format!("{law}, rigid-body plant, {label}"),
                sets,
                thesis: Thesis::default(),
                arrhythmia: false,
                fault_at: None,
                step: None,
                short: false,
            });
        }
    }
    for (label, sets) in [
        (
            "flat dynamics",
            s(&[
                "whisker.resonanceFrequency=1000",
                "whisker.dampingRatio=0.7",
            ]),
        ),
        ("with the 25 Hz resonance of its defaults", Vec::new()),
    ] {
        let mut sets = sets;
        sets.push("est.mode=1".into());
        v.push(Case {
            system: 1,
            table: "whisker",
            name: format!("RHMPC-ECG, heart measured by the WhiskerSensor, {label}"),
            sets,
            thesis: Thesis::default(),
            arrhythmia: false,
            fault_at: None,
            step: None,
            short: false,
        });
    }
    for r in ["119", "208"] {
        let Some(hea) = replay::mitdb_header(o.data.as_deref(), r, "closed-loop") else {
            continue;
        };
        let mut sets = vec!["est.mode=1".to_string()];
        sets.extend(replay::replay_sets(&hea));
        v.push(Case {
            system: 0,
            table: "arrhythmia",
            name: format!("RHMPC-ECG, MIT-BIH {r} replay"),
            sets,
            thesis: Thesis::default(),
            arrhythmia: true,
            fault_at: None,
            step: None,
            short: false,
        });
    }
    // The safety path under the worst inputs we can make (issue 15): the ECG
    // lost mid-run (lead off: a flat line; or only noise), a burst of four
    // premature ventricular beats, and the WhiskerSensor driven out of its
    // range by 10 mm measurement jumps. Each fault starts 3 s into the scored
    // window.
    let at = o.warmup + 3.0;
    for (label, set, system) in [
        (
            "ECG lost (flat line) for 3 s",
            format!("heart.ecgFaults={at}:{}:flat", at + 3.0),
            0,
        ),
        (
            "ECG noise only for 3 s",
            format!("heart.ecgFaults={at}:{}:noise", at + 3.0),
            0,
        ),
        (
            "a burst of 4 ectopic beats",
            format!(
                "heart.ectopicTimes={at},{},{},{}",
                at + 0.4,
                at + 0.8,
                at + 1.2
            ),
            0,
        ),
        (
            "whisker out of range (10 mm jumps)",
            "heart.outlierMagnitude=10".to_string(),
            1,
        ),
    ] {
        let mut sets = vec!["est.mode=1".to_string(), set];
        if system == 1 {
            // Flat sensor dynamics, as the whisker case above: the jumps, not
            // the resonance, drive it out of range.
            sets.extend(s(&[
                "heart.outlierRate=1",
                "whisker.resonanceFrequency=1000",
                "whisker.dampingRatio=0.7",
            ]));
        }
        v.push(Case {
            system,
            table: "safety",
            name: format!("RHMPC-ECG, safety: {label}"),
            sets,
            thesis: Thesis::default(),
            arrhythmia: true,
            fault_at: (system == 0).then_some(at),
            step: None,
            short: false,
        });
    }
    // What keeps PD and pole placement from the thesis's effort: each law at
    // rising bandwidth, on the loop as shipped and with one candidate
    // changed at a time (first 10 s only).
    for (law, law_sets, frequencies) in BASELINE_BANDWIDTHS {
        for &f in frequencies {
            for (candidate, candidate_sets, step) in BANDWIDTH_CANDIDATES {
                let mut sets = s(law_sets);
                sets.push(if law == "PD" {
                    format!("ctrl.pdFrequency={f}")
                } else {
                    format!("ctrl.ppFrequency={f}")
                });
                sets.extend(s(candidate_sets));
                v.push(Case {
                    system: 0,
                    table: "bandwidth",
                    name: bandwidth_case(law, f, candidate),
                    sets,
                    thesis: Thesis::default(),
                    arrhythmia: false,
                    fault_at: None,
                    step,
                    short: true,
                });
            }
        }
    }
    // The thesis's simulations have no safety switch: outside the arrhythmia
    // runs the feedforward stays on whatever the confidence.
    for c in v.iter_mut().filter(|c| !c.arrhythmia) {
        c.sets.push("ctrl.confidenceThreshold=0".into());
    }
    // Only the exact reference reads HeartMotion's preview of the future;
    // elsewhere computing it (600 values a step) is a third of the loop's time.
    // Every case binds its horizon (Table 5.1's unless it says otherwise): its
    // system connects the estimate over that horizon only.
    for c in v.iter_mut() {
        if horizon(&c.sets).is_none() {
            c.sets.push(format!("est.horizon={THESIS_HORIZON}"));
            c.sets.push(format!("ctrl.horizon={THESIS_HORIZON}"));
        }
        // The exact reference reads the preview up to T + 1 samples ahead.
        let preview = if c.sets.iter().any(|x| x == "est.mode=3") {
            horizon(&c.sets).map_or(0, |t| (t + 2).min(200))
        } else {
            0
        };
        c.sets.push(format!("heart.previewLength={preview}"));
    }
    if !o.only.is_empty() {
        // A pattern that names a case exactly selects that case alone.
        let picks = |c: &Case, p: &String| {
            if v.iter().any(|d| &d.name == p) {
                &c.name == p
            } else {
                c.name.contains(p.as_str())
            }
        };
        let keep: Vec<bool> = v
            .iter()
            .map(|c| o.only.iter().any(|p| picks(c, p)))
            .collect();
        let mut keep = keep.into_iter();
        v.retain(|_| keep.next().unwrap_or(false));
    }
    v
}

/// The baselines of Table A.1 at rising bandwidth: the law, what selects it
/// (with the exact reference), and the closed-loop natural frequencies of
/// its rigid-body pole pair (Hz; PD with the damping of its defaults, 0.35,
/// pole placement with its 0.3). The first of each is the shipped default.
const BASELINE_BANDWIDTHS: [(&str, &[&str], &[f64]); 2] = [
    (
        "PD",
        &["ctrl.mode=1", "est.mode=3", "ctrl.pdDamping=0.35"],
        &[22.0, 24.0, 26.0, 30.0, 40.0, 60.0],
    ),
    (
        "pole placement",
        &["ctrl.mode=2", "est.mode=3"],
        &[24.0, 28.0, 32.0, 40.0, 60.0],
    ),
];

/// The bandwidth candidates the explanations name.
const SHIPPED: &str = "as shipped";
const RIGID_BODY: &str = "rigid-body plant (no structural modes)";
const LOOP_4KHZ: &str = "4 kHz loop (half the hold and the one-sample delay)";
const LOOP_8KHZ: &str =
    "8 kHz loop, reference from the measured data (near the thesis's continuous PD, A.2)";

/// The loop as shipped, and the candidates for what keeps the baselines from
/// the thesis's gains, one changed at a time: the name, what it sets, and a
/// base step other than 0.5 ms.
const BANDWIDTH_CANDIDATES: [(&str, &[&str], Option<f64>); 7] = [
    (SHIPPED, &[], None),
    (
        "reference from the measured data",
        &["heart.previewMeasured=true"],
        None,
    ),
    (
        "encoder quantisation",
        &["plant.encoderQuantization=true"],
        None,
    ),
    (
        "observer 4× faster (poles 0.8-0.9 to 0.41-0.66)",
        &[
            "ctrl.observerPole1=0.41",
            "ctrl.observerPole2=0.52",
            "ctrl.observerPole3=0.66",
            "ctrl.observerPole4=0.656",
        ],
        None,
    ),
    (
        RIGID_BODY,
        &["plant.model=rigid_body", "ctrl.rigidBodyCompensation=true"],
        None,
    ),
    (
        LOOP_4KHZ,
        &[
            "est.sampleRate=4000",
            "est.bufferLength=2600",
            "ctrl.sampleRate=4000",
            "heart.previewStep=0.00025",
        ],
        Some(0.00025),
    ),
    (
        LOOP_8KHZ,
        &[
            "est.sampleRate=8000",
            "est.bufferLength=5200",
            "ctrl.sampleRate=8000",
            "heart.previewStep=0.000125",
            "heart.previewMeasured=true",
        ],
        Some(0.000125),
    ),
];

/// The data-set cases that also run without outliers: the exact references,
/// constant and ECG (by their names' beginnings).
fn k_of(name: &str) -> Option<usize> {
    [
        "RHMPC, exact reference",
        "RHMPC, constant period (4.1)-(4.3)",
        "RHMPC, ECG period (4.4)",
    ]
    .iter()
    .position(|p| name.starts_with(p))
}

/// The name of a case's run on data without outliers.
fn without_outliers(name: &str) -> String {
    format!("{name}, data without outliers")
}

/// The name of a case's run with the larger heart-rate variability.
fn more_variability(name: &str) -> String {
    format!("{name}, heartRateStd {} bpm", HRV_STDS[1])
}

/// A run that only explains a figure of another case (not written with
/// `--write-systems`).
fn explanatory(c: &Case) -> bool {
    c.table == "bandwidth"
        || c.name.ends_with(&without_outliers(""))
        || (matches!(c.table, "5.2" | "5.3") && c.name.ends_with(&more_variability("")))
}

/// The name of a bandwidth case.
fn bandwidth_case(law: &str, f: f64, candidate: &str) -> String {
    format!("{law} at {f} Hz, {candidate}")
}

/// A loop whose 10 s RMS error exceeds this (mm) no longer tracks: the
/// heart moves 5.1 mm RMS (2.2).
const DIVERGED: f64 = 5.0;

/// The name of the exact-reference case whose reference is the measured data.
const MEASURED_EXACT: &str = "RHMPC, exact reference from the measured data";

/// The exact reference from the measured data: HeartMotion's preview of its
/// measured position (noise and outliers included) instead of the truth.
const EXACT_FROM_DATA: [&str; 2] = ["est.mode=3", "heart.previewMeasured=true"];

/// Table 5.1's horizon T (samples).
pub const THESIS_HORIZON: usize = 50;

/// The horizon T a case's sets bind (the controller's).
fn horizon(sets: &[String]) -> Option<usize> {
    sets.iter()
        .find_map(|s| s.strip_prefix("ctrl.horizon="))
        .and_then(|v| v.parse().ok())
}

/// The connections a loop with horizon `t` needs: the estimate m = 0..=T
/// (what the estimator makes and the controller reads of its 201 inputs per
/// axis), and HeartMotion's preview, m = 1..=T + 2, only where it computes
/// one. Each connection left out is two values a step the master no longer
/// moves.
fn needed(t: usize, preview: bool) -> impl Fn(&Connection<'_>) -> bool {
    move |c| {
        let index = |prefix: &str| {
            c.start_connector
                .strip_prefix(prefix)
                .and_then(|rest| rest.get(1..))
                .and_then(|m| m.parse::<usize>().ok())
        };
        match (index("estimate"), index("preview")) {
            (Some(m), _) => m <= t,
            (_, Some(m)) => preview && m <= t + 2,
            _ => true,
        }
    }
}

/// The columns a run of `system` records (the whisker loop also its
/// out-of-range flag).
fn recorded(system: usize) -> Vec<String> {
    let mut v = Vec::new();
    for (i, a) in AXES.iter().enumerate() {
        v.push(format!("heart.heartbeat{a}"));
        v.push(format!("heart.breathing{a}"));
        v.push(format!("plant.position{}", i + 1));
        v.push(format!("ctrl.torque{}", i + 1));
    }
    v.push("ecg.irregular".into());
    v.push("ctrl.safeMode".into());
    v.extend(AXES.map(|a| format!("est.filtered{a}")));
    v.extend(AXES.map(|a| format!("heart.position{a}")));
    if system == 1 {
        v.push("whisker.outOfRange".into());
    }
    v
}

/// Column 14 + i of [`recorded`]: the estimator's noise-filtered position,
/// axis i.
const FILTERED: usize = 14;
/// Column 17 + i of [`recorded`]: HeartMotion's measured position, axis i.
const MEASURED: usize = 17;

/// The squared 3-D error at row `k` of the [`recorded`] columns `c`: against
/// the noise-free heart (breathing + heartbeat) and against the measured
/// position.
fn squared_errors(c: &[Vec<f64>], k: usize) -> (f64, f64) {
    let (mut e, mut d) = (0.0, 0.0);
    for i in 0..3 {
        let heart = c[4 * i][k] + c[4 * i + 1][k];
        e += (c[4 * i + 2][k] - heart).powi(2);
        d += (c[4 * i + 2][k] - c[MEASURED + i][k]).powi(2);
    }
    (e, d)
}

/// The metrics of `results`, a run of `system`, over [t0, t1]; `fault_at`
/// (s) is when an injected fault begins. Flagged: the rhythm irregular or
/// the whisker sensor out of range.
pub fn metrics(
    results: &Path,
    system: usize,
    (t0, t1): (f64, f64),
    fault_at: Option<f64>,
    sample_rate: f64,
) -> Result<Metrics, String> {
    let (time, c) = plot::read_columns(results, &recorded(system)).map_err(err)?;
    let (mut s2, mut ns, mut last_sample) = (0.0, 0usize, None);
    let mut fault_latency = None;
    let (mut e2, mut u2, mut max, mut n) = (0.0, 0.0, 0.0_f64, 0usize);
    let (mut d2, mut dmax, mut filt2) = (0.0, 0.0_f64, 0.0);
    let mut u2_axes = [0.0; 3];
    let mut noise2 = 0.0;
    let (mut f2, mut nf, mut ratio, mut nsafe) = (0.0, 0usize, 0.0_f64, 0usize);
    let (mut latency, mut flag_at): (Option<f64>, Option<f64>) = (None, None);
    let mut was_flagged = false;
    for (k, &t) in time.iter().enumerate() {
        if t < t0 || t > t1 + 1e-9 {
            continue;
        }
        let (e, d) = squared_errors(&c, k);
        // The sample a tick reads is the latest at or before it (up to the
        // generator's rounding of times on the grid).
        let sample = (t * sample_rate + 1e-9).floor();
        if last_sample != Some(sample) {
            last_sample = Some(sample);
            s2 += d;
            ns += 1;
        }
        let (mut ef, mut u) = (0.0, 0.0);
        for i in 0..3 {
            let heart = c[4 * i][k] + c[4 * i + 1][k];
            ef += (c[4 * i + 2][k] - c[FILTERED + i][k]).powi(2);
            noise2 += (c[MEASURED + i][k] - heart).powi(2);
            u += c[4 * i + 3][k].powi(2);
            u2_axes[i] += c[4 * i + 3][k].powi(2);
            ratio = ratio.max(c[4 * i + 3][k].abs() / TORQUE_LIMIT[i]);
        }
        let out_of_range = c.get(MEASURED + 3).is_some_and(|f| f[k] != 0.0);
        let (flagged, safe) = (c[12][k] != 0.0 || out_of_range, c[13][k] != 0.0);
        if let Some(f) = fault_at
            && safe
            && t >= f
            && fault_latency.is_none()
        {
            fault_latency = Some(t - f);
        }
        if flagged && !was_flagged && flag_at.is_none() {
            flag_at = Some(t);
        }
        if safe {
            nsafe += 1;
            if let Some(t_flag) = flag_at.take() {
                latency = Some(latency.map_or(t - t_flag, |l: f64| l.max(t - t_flag)));
            }
        }
        was_flagged = flagged;
        if flagged || safe {
            f2 += e;
            nf += 1;
        }
        e2 += e;
        d2 += d;
        filt2 += ef;
        u2 += u;
        max = max.max(e.sqrt());
        dmax = dmax.max(d.sqrt());
        n += 1;
    }
    if n == 0 {
        return Err(format!(
            "{}: no sample in [{t0}, {t1}] s",
            results.display()
        ));
    }
    Ok(Metrics {
        rms: (e2 / n as f64).sqrt(),
        max,
        measured_rms: (d2 / n as f64).sqrt(),
        measured_max: dmax,
        sample_rms: (s2 / ns.max(1) as f64).sqrt(),
        filtered_rms: (filt2 / n as f64).sqrt(),
        measured_noise: (noise2 / n as f64).sqrt(),
        effort: (u2 / n as f64).sqrt(),
        effort_sum: u2_axes.iter().map(|u| (u / n as f64).sqrt()).sum(),
        flagged_rms: (nf > 0).then(|| (f2 / nf as f64).sqrt()),
        torque_ratio: ratio,
        safe_latency: latency,
        fault_latency,
        safe_fraction: nsafe as f64 / n as f64,
    })
}

/// HeartMotion's data sample rate (Hz) in a run with the assignments
/// `sets`: the last `heart.sampleRate`, else the start value of
/// `sampleRate` in HeartMotion's model description (its one source).
fn heart_sample_rate(sets: &[&String]) -> Result<f64, String> {
    const NAME: &str = "sampleRate";
    let parse = |v: &str| {
        v.parse::<f64>()
            .ok()
            .filter(|f| f.is_finite() && *f > 0.0)
            .ok_or_else(|| format!("HeartMotion's {NAME} '{v}' is not a positive number"))
    };
    if let Some(v) = sets
        .iter()
        .rev()
        .find_map(|s| s.strip_prefix("heart.sampleRate="))
    {
        return parse(v);
    }
    // Read from the description once, not per case.
    static START: std::sync::OnceLock<Result<String, String>> = std::sync::OnceLock::new();
    let start = START.get_or_init(|| {
        let md = armc_fmi2_xml::ModelDescription::parse(include_str!(
            "../../modeldescriptions/HeartMotion.xml"
        ))?;
        md.variables
            .iter()
            .find(|v| v.name == NAME)
            .and_then(|v| v.start.clone())
            .ok_or_else(|| format!("HeartMotion's model description has no start value of {NAME}"))
    });
    parse(start.as_ref().map_err(Clone::clone)?)
}

/// A run's metrics over the 10 s and (unless quick) 56 s windows.
#[derive(Clone, Copy, Debug)]
struct Scored {
    ten: Metrics,
    all: Option<Metrics>,
    wall: f64,
    real_time_factor: f64,
}

/// Runs the case's own system (its parameters bound in the SSD) or, for a
/// `system` given with its sets, that.
fn run_case(system: &SystemSpec, case: &Case, o: &Options, out: &Path) -> Result<Scored, String> {
    let quick = o.quick || case.short;
    let stop = o.warmup + if quick { 10.0 } else { 56.0 };
    let sets: Vec<&String> = case.sets.iter().chain(&o.sets).collect();
    let summary = crate::run_into(system, out, &sets, |r| {
        r.stop_time = Some(stop);
        r.step = case.step;
        r.record = Some(recorded(case.system));
        // Parquet: no float formatting on a loop that runs at 70 times real
        // time (`armc plot` and pandas read it; the figures' CSVs are beside).
        r.format = RESULTS;
    })?;
    let results = out.join(RESULTS.file_name());
    let fs = heart_sample_rate(&sets)?;
    let ten = metrics(
        &results,
        case.system,
        (o.warmup, o.warmup + 10.0),
        case.fault_at,
        fs,
    )?;
    let all = if quick {
        None
    } else {
        Some(metrics(
            &results,
            case.system,
            (o.warmup, stop),
            case.fault_at,
            fs,
        )?)
    };
    Ok(Scored {
        ten,
        all,
        wall: summary.wall_time_s,
        real_time_factor: summary.real_time_factor,
    })
}

fn ms(v: Option<f64>) -> String {
    v.map_or("–".into(), |l| format!("{:.0} ms", l * 1e3))
}

fn opt(v: Option<f64>, digits: usize) -> String {
    v.map_or("–".into(), |x| format!("{x:.digits$}"))
}

/// A case's own figures in `out/figures/` (its run directory), the kinds of
/// the thesis's chapter 5: end effector against heart per axis with the
/// error and torque (Figs 5.3-5.5), the 3-D error over the first 10 s
/// scored, and the histogram of that error. The CSVs they are drawn from are
/// not kept (`--keep` keeps the run's results).
fn case_figures(out: &Path, case: &Case, o: &Options) -> Result<Vec<PathBuf>, String> {
    let results = out.join(RESULTS.file_name());
    let dir = out.join("figures");
    let mut written = figures(&results, &dir, &case.name, o)?;
    for i in 1..=3 {
        let _ = std::fs::remove_file(dir.join(format!("axis{i}.csv")));
    }
    let (time, c) = plot::read_columns(&results, &recorded(case.system)).map_err(err)?;
    let (t0, t1) = (o.warmup, o.warmup + 10.0);
    let mut csv = String::from("time,truth (mm),measured (mm)\n");
    let mut errors = Vec::new();
    for (k, &t) in time.iter().enumerate() {
        if t < t0 || t > t1 + 1e-9 {
            continue;
        }
        let (e, d) = squared_errors(&c, k);
        errors.push(e.sqrt());
        let _ = writeln!(csv, "{t},{},{}", e.sqrt(), d.sqrt());
    }
    let data = dir.join("error-3d.csv");
    std::fs::write(&data, csv).map_err(|e| format!("{}: {e}", data.display()))?;
    let seed = heart_seed(o);
    let png = dir.join("error-3d.png");
    let fig = plot::Figure {
        title: format!("{}: 3-D end-effector error, heart seed {seed}", case.name),
        x_label: "time (s)".into(),
        y_label: "3-D error (mm)".into(),
        legend: vec![
            "against the noise-free heart (truth, mm)".into(),
            "against the measured position the loop was given (mm)".into(),
        ],
        caption: format!(
            "armc-experiments closed-loop; the first 10 s scored, after the {} s warm-up",
            o.warmup
        ),
    };
    let vars = ["truth (mm)".to_string(), "measured (mm)".to_string()];
    plot::plot_figure(&data, &vars, None, &fig, &png).map_err(err)?;
    let _ = std::fs::remove_file(&data);
    written.push(png);
    let png = dir.join("error-histogram.png");
    let fig = plot::Figure {
        title: format!(
            "{}: histogram of the 3-D error against the truth, heart seed {seed}",
            case.name
        ),
        x_label: "3-D error against the noise-free heart (mm)".into(),
        y_label: "fraction of the 0.5 ms samples".into(),
        legend: vec![],
        caption: format!(
            "{} samples of the first 10 s scored, after the {} s warm-up; 40 bins",
            errors.len(),
            o.warmup
        ),
    };
    crate::charts::histogram(&png, &fig, &errors, 40)?;
    written.push(png);
    Ok(written)
}

/// For each table of the thesis's simulations, a chart per figure kind (RMS
/// and maximum over 10 s and, in a full run, 56 s): ours against the truth
/// and against the measured data beside the thesis's figure, one group of
/// bars per case that has the thesis's figure. Written into `OUT/charts/`.
fn comparison_charts(
    cases: &[Case],
    scores: &[Result<Scored, String>],
    o: &Options,
) -> Result<Vec<PathBuf>, String> {
    let dir = o.out.join("charts");
    std::fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    type Pick = fn(&Thesis) -> Option<f64>;
    type Ours = fn(&Metrics) -> (f64, f64);
    let kinds: [(&str, &str, bool, Pick, Ours); 4] = [
        (
            "rms-10s",
            "3-D RMS error, first 10 s (mm)",
            false,
            |t| t.rms10,
            |m| (m.rms, m.measured_rms),
        ),
        (
            "max-10s",
            "3-D maximum error, first 10 s (mm)",
            false,
            |t| t.max10,
            |m| (m.max, m.measured_max),
        ),
        (
            "rms-56s",
            "3-D RMS error, 56 s (mm)",
            true,
            |t| t.rms56,
            |m| (m.rms, m.measured_rms),
        ),
        (
            "max-56s",
            "3-D maximum error, 56 s (mm)",
            true,
            |t| t.max56,
            |m| (m.max, m.measured_max),
        ),
    ];
    let mut written = Vec::new();
    for table in ["5.2", "5.3", "5.4", "A.1"] {
        for (file, label, long, thesis, ours) in kinds {
            let (mut groups, mut values) = (Vec::new(), Vec::new());
            for (c, s) in cases.iter().zip(scores) {
                let (Some(th), Ok(s)) = (thesis(&c.thesis), s) else {
                    continue;
                };
                if c.table != table {
                    continue;
                }
                let m = if long { s.all } else { Some(s.ten) };
                let Some(m) = m else { continue };
                let (truth, measured) = ours(&m);
                groups.push(c.name.clone());
                values.push(vec![Some(truth), Some(measured), Some(th)]);
            }
            if groups.is_empty() {
                continue;
            }
            let png = dir.join(format!("table-{table}-{file}.png"));
            let fig = plot::Figure {
                title: format!(
                    "Table {table}: {label}, ours beside the thesis's simulation, heart seed {}",
                    heart_seed(o)
                ),
                x_label: label.into(),
                y_label: "case".into(),
                legend: vec![
                    "ours, against the noise-free heart".into(),
                    "ours, against the measured data (the thesis's scoring)".into(),
                    format!("thesis, Table {table} (simulation)"),
                ],
                caption: "armc-experiments closed-loop; the thesis's figures as printed".into(),
            };
            crate::charts::grouped_bars(&png, &fig, &groups, &values)?;
            written.push(png);
        }
    }
    Ok(written)
}

/// `OUT/index.html`: the tables, the comparison charts, and each case's
/// figures with its system.
fn report_page(
    cases: &[Case],
    scores: &[Result<Scored, String>],
    systems: &[PathBuf],
    charts: &[PathBuf],
    tables_md: &str,
    o: &Options,
) -> Result<PathBuf, String> {
    use crate::report::{Section, figure_title, relative};
    let base = &o.out;
    let abs = |p: &Path| std::path::absolute(p).unwrap_or_else(|_| p.to_path_buf());
    let base_abs = abs(base);
    let rel = |p: &Path| relative(&abs(p), &base_abs);
    let mut sections = vec![Section {
        title: "Beside the thesis: one chart per table and figure".into(),
        system: None,
        figures: charts.iter().map(|p| (rel(p), figure_title(p))).collect(),
    }];
    for (i, (c, s)) in cases.iter().zip(scores).enumerate() {
        let dir = base.join(format!("case-{i:02}")).join("figures");
        let mut figs: Vec<PathBuf> = std::fs::read_dir(&dir)
            .map(|d| {
                d.filter_map(|e| e.ok().map(|e| e.path()))
                    .filter(|p| p.extension().is_some_and(|x| x == "png"))
                    .collect()
            })
            .unwrap_or_default();
        figs.sort();
        let title = match s {
            Ok(s) => format!("{} ({:.3} mm RMS over 10 s)", c.name, s.ten.rms),
            Err(e) => format!("{}: failed: {e}", c.name),
        };
        sections.push(Section {
            title,
            system: systems.get(i).map(|p| rel(p)),
            figures: figs.iter().map(|p| (rel(p), figure_title(p))).collect(),
        });
    }
    let command: Vec<String> = std::env::args().collect();
    let html = crate::report::index_html(
        "armc-experiments closed-loop",
        &command.join(" "),
        tables_md,
        &sections,
    );
    crate::report::write_index(base, &html)
}

/// The synthetic heart's seed of the runs: `heart.seed` of `--set`, else
/// the system's (1).
fn heart_seed(o: &Options) -> String {
    o.sets
        .iter()
        .rev()
        .find_map(|s| s.strip_prefix("heart.seed=").map(str::to_string))
        .unwrap_or_else(|| "1".to_string())
}

/// Writes `figures/<axis>.png` for the run of `case`: heart and end
/// effector, error, torque, over the first 2 s scored, from a derived CSV,
/// each with its title, labels, legend and caption (and their description
/// beside it, `figures/<axis>.json`).
fn figures(results: &Path, dir: &Path, case: &str, o: &Options) -> Result<Vec<PathBuf>, String> {
    let t0 = o.warmup;
    let (time, c) = plot::read_columns(results, &recorded(0)).map_err(err)?;
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let mut written = Vec::new();
    for (i, a) in AXES.iter().enumerate() {
        let mut csv =
            String::from("time,heart (mm),end effector (mm),error (mm),torque / 10 (N.mm)\n");
        for (k, &t) in time.iter().enumerate() {
            if t < t0 || t > t0 + 2.0 {
                continue;
            }
            let heart = c[4 * i][k] + c[4 * i + 1][k];
            let y = c[4 * i + 2][k];
            let _ = writeln!(
                csv,
                "{t},{heart},{y},{},{}",
                y - heart,
                c[4 * i + 3][k] / 10.0
            );
        }
        let data = dir.join(format!("axis{}.csv", i + 1));
        std::fs::write(&data, csv).map_err(|e| format!("{}: {e}", data.display()))?;
        let png = dir.join(format!("axis{}-{a}.png", i + 1));
        let vars: Vec<String> = [
            "heart (mm)",
            "end effector (mm)",
            "error (mm)",
            "torque / 10 (N.mm)",
        ]
        .iter()
        .map(|s| s.to_string())
        .collect();
        let fig = plot::Figure {
            title: format!("{case}: axis {} ({a}), heart seed {}", i + 1, heart_seed(o)),
            x_label: "time (s)".into(),
            y_label: "position, error (mm); torque / 10 (N·mm)".into(),
            legend: vec![
                "heart (noise-free breathing + heartbeat, mm)".into(),
                "end effector (mm)".into(),
                "error: end effector − heart (mm)".into(),
                "torque / 10 (N·mm)".into(),
            ],
            caption: format!(
                "armc-experiments closed-loop; the first 2 s scored, after the {} s warm-up",
                o.warmup
            ),
        };
        plot::plot_figure(&data, &vars, None, &fig, &png).map_err(err)?;
        written.push(png);
    }
    Ok(written)
}

/// Records data set (a)'s raw samples into `path`: HeartMotion alone at its
/// data rate (`systems/heart_samples.ssd`, hold: the samples themselves),
/// with the case's `heart` assignments and those of `--set`, for `stop` s
/// and one more.
fn record_zero_phase_file(
    o: &Options,
    stop: f64,
    path: &Path,
    heart: &[String],
) -> Result<(), String> {
    let dir = path.parent().unwrap_or(&o.out).to_path_buf();
    let system_path = crate::install_root().join("systems/heart_samples.ssd");
    let system = armc_master::load(&system_path).map_err(err)?;
    let sets: Vec<&String> = heart
        .iter()
        .chain(o.sets.iter().filter(|s| s.starts_with("heart.")))
        .collect();
    if sets.iter().any(|s| s.starts_with("heart.sampleRate=")) {
        return Err(
            "data set (a) is recorded one step per sample at systems/heart_samples.ssd's step \
             (HeartMotion's default rate); with --set heart.sampleRate, leave out the data set (a) \
             cases (--only)"
                .into(),
        );
    }
    // A whole number of the system's steps (the data rate), one second past `stop`.
    let h = system
        .step
        .ok_or("systems/heart_motion.ssd names no step size")?;
    let end = ((stop + 1.0) / h).ceil() * h;
    crate::run_into(&system, &dir, &sets, |r| {
        r.stop_time = Some(end);
        r.record = Some(AXES.iter().map(|a| format!("heart.position{a}")).collect());
    })
    .map_err(|e| format!("recording data set (a): {e}"))?;
    Ok(())
}

/// The name of the case the default run shows and draws.
pub const FIGURE_CASE: &str = "RHMPC, ECG period (4.4)";

/// The format of the cases' results files.
const RESULTS: results::Format = results::Format::Parquet;

/// The Fig 5.1 grid: the correction order p of (4.2) against the horizon T
/// (estimator and controller), RHMPC-ECG, closed-loop RMS error over the
/// first 10 s after the warm-up; `sweep.csv` and the heat map `sweep.png`.
fn sweep(o: &Options, base: &SystemSpec) -> Result<(), String> {
    let quick = Options {
        quick: true,
        ..o.clone()
    };
    // One system for the grid: no preview, the estimate up to the longest T.
    let sets = vec!["heart.previewLength=0".to_string()];
    let types = case_systems::parameter_types(base, &sets)?;
    let path = case_systems::write(
        base,
        "Fig 5.1 sweep",
        &sets,
        &types,
        needed(crate::fig_5_1::LONGEST_HORIZON, false),
        &o.out.join("systems"),
    )?;
    let system = &armc_master::load(&path).map_err(err)?;
    let done = std::sync::atomic::AtomicUsize::new(0);
    let failed = crate::fig_5_1::sweep(
        &o.out,
        o.jobs,
        "RHMPC-ECG closed loop: RMS error (mm) against p and T (Fig 5.1)",
        &format!(
            "cell: 3-D RMS error (mm) over the first 10 s after the {} s warm-up; heart seed {}",
            o.warmup,
            heart_seed(o)
        ),
        &["effort_nmm"],
        "; the thesis chose p = 6, T = 50",
        |p, t| {
            let case = Case {
                system: 0,
                table: "sweep",
                name: format!("p = {p}, T = {t}"),
                sets: vec![
                    "est.mode=1".into(),
                    "ctrl.confidenceThreshold=0".into(),
                    format!("est.correctionOrder={p}"),
                    format!("est.horizon={t}"),
                    format!("ctrl.horizon={t}"),
                ],
                thesis: Thesis::default(),
                arrhythmia: false,
                fault_at: None,
                step: None,
                short: false,
            };
            let out = o.out.join(format!("sweep-p{p}-T{t}"));
            let r = run_case(system, &case, &quick, &out);
            let _ = std::fs::remove_file(out.join(RESULTS.file_name()));
            let k = done.fetch_add(1, std::sync::atomic::Ordering::SeqCst) + 1;
            eprintln!(
                "closed-loop sweep [{k}/72] p = {p}, T = {t}: {}",
                match &r {
                    Ok(s) => format!("{:.4} mm", s.ten.rms),
                    Err(e) => e.clone(),
                }
            );
            r.map(|s| vec![s.ten.rms, s.ten.effort])
        },
    )?;
    // The run's page: the heat map (Fig 5.1) and the grid.
    let png = o.out.join("sweep.png");
    let grid = std::fs::read_to_string(o.out.join("sweep.csv")).unwrap_or_default();
    let mut md = String::from("## The grid (sweep.csv)\n\n");
    for (k, line) in grid.lines().enumerate() {
        let _ = writeln!(md, "| {} |", line.trim_end_matches(',').replace(',', " | "));
        if k == 0 {
            let _ = writeln!(md, "|---|");
        }
    }
    let command: Vec<String> = std::env::args().collect();
    let html = crate::report::index_html(
        "armc-experiments closed-loop --sweep",
        &command.join(" "),
        &md,
        &[crate::report::Section {
            title: "Fig 5.1: the RMS error against p and T".into(),
            system: Some("systems/fig-5-1-sweep.ssd".into()).filter(|s| o.out.join(s).is_file()),
            figures: vec![("sweep.png".into(), crate::report::figure_title(&png))],
        }],
    );
    let index = crate::report::write_index(&o.out, &html)?;
    println!("report: {}", index.display());
    if failed > 0 {
        return Err(format!("{failed} sweep runs failed (see sweep.csv)"));
    }
    Ok(())
}

/// `closed-loop`: every case, tables.md and the figures of the RHMPC-ECG run
/// (or, with `--sweep`, the Fig 5.1 grid).
pub fn experiments(o: &Options) -> Result<(), String> {
    let root = crate::install_root();
    if o.sweep {
        let path = o
            .system
            .clone()
            .unwrap_or_else(|| root.join("systems/armc_loop.ssd"));
        return sweep(o, &armc_master::load(&path).map_err(err)?);
    }
    let system_path = o
        .system
        .clone()
        .unwrap_or_else(|| root.join("systems/armc_loop.ssd"));
    let mut cases = cases(o);
    let recordings = zero_phase_recordings(o, &mut cases);
    let mut systems = vec![armc_master::load(&system_path).map_err(err)?];
    if cases.iter().any(|c| c.system == 1) {
        let p = root.join("systems/armc_loop_whisker.ssd");
        systems.push(armc_master::load(&p).map_err(err)?);
    }
    std::fs::create_dir_all(&o.out).map_err(|e| format!("{}: {e}", o.out.display()))?;
    if o.write_systems.is_none() {
        let stop = o.warmup + if o.quick { 10.0 } else { 56.0 };
        for (path, heart) in &recordings {
            record_zero_phase_file(o, stop, path, heart)?;
        }
    }
    // One SSP system per case, the case's parameters bound in it: what runs
    // is what opens elsewhere.
    let dir = o
        .write_systems
        .clone()
        .unwrap_or_else(|| o.out.join("systems"));
    let mut case_systems = Vec::new();
    // The arrhythmia and data set (a) cases name a data file of this
    // machine: run, not written for elsewhere; nor are the runs that only
    // explain a figure (without outliers, the bandwidth candidates).
    let written: Vec<&Case> = cases
        .iter()
        .filter(|c| {
            o.write_systems.is_none()
                || !(c.table == "arrhythmia" || c.table == "5.2" || explanatory(c))
        })
        .collect();
    for c in written {
        let base = &systems[c.system];
        let types = case_systems::parameter_types(base, &c.sets)?;
        let t = horizon(&c.sets).ok_or_else(|| format!("{}: no horizon bound", c.name))?;
        let preview = !c.sets.iter().any(|x| x == "heart.previewLength=0");
        case_systems.push(case_systems::write(
            base,
            &c.name,
            &c.sets,
            &types,
            needed(t, preview),
            &dir,
        )?);
    }
    if o.write_systems.is_some() {
        for p in &case_systems {
            println!("{}", p.display());
        }
        return Ok(());
    }
    let case_systems_paths = case_systems.clone();
    let case_systems: Vec<SystemSpec> = case_systems
        .iter()
        .map(|p| armc_master::load(p).map_err(err))
        .collect::<Result<_, _>>()?;
    let total = cases.len();
    let done = std::sync::atomic::AtomicUsize::new(0);
    let scores = parallel::map(total, o.jobs, |i| {
        let out = o.out.join(format!("case-{i:02}"));
        let bound = Case {
            sets: Vec::new(),
            ..cases[i].clone()
        };
        let r = run_case(&case_systems[i], &bound, o, &out);
        let k = done.fetch_add(1, std::sync::atomic::Ordering::SeqCst) + 1;
        eprintln!(
            "closed-loop [{k}/{total}] {}: {}",
            cases[i].name,
            match &r {
                Ok(s) => format!(
                    "{:.3} mm RMS, {:.1} N·mm ({:.1} s, {:.1}× real time)",
                    s.ten.rms, s.ten.effort, s.wall, s.real_time_factor
                ),
                Err(e) => e.clone(),
            }
        );
        // Each case of the thesis's kinds gets its figures; the runs that only
        // explain a figure (bandwidth, without outliers) do not.
        let r = r.and_then(|s| {
            if !explanatory(&cases[i]) {
                case_figures(&out, &cases[i], o)?;
            }
            Ok(s)
        });
        if cases[i].name != FIGURE_CASE && !o.keep {
            let _ = std::fs::remove_file(out.join(RESULTS.file_name()));
        }
        r
    });
    let tables = tables(&cases, &scores, o);
    print!("{tables}");
    let path = o.out.join("tables.md");
    std::fs::write(&path, &tables).map_err(|e| format!("{}: {e}", path.display()))?;
    if let Some(i) = cases.iter().position(|c| c.name == FIGURE_CASE)
        && scores[i].is_ok()
    {
        let run = o.out.join(format!("case-{i:02}"));
        let pngs = figures(
            &run.join(RESULTS.file_name()),
            &o.out.join("figures"),
            &cases[i].name,
            o,
        )?;
        for p in pngs {
            println!("figure: {}", p.display());
        }
    }
    println!("tables: {}", path.display());
    let charts = comparison_charts(&cases, &scores, o)?;
    let index = report_page(&cases, &scores, &case_systems_paths, &charts, &tables, o)?;
    println!("report: {}", index.display());
    let failed = scores.iter().filter(|s| s.is_err()).count();
    if failed > 0 {
        return Err(format!("{failed} of {total} runs failed (see tables.md)"));
    }
    Ok(())
}

/// The line under the variability table: RHMPC-ECG / RHMPC-constant RMS
/// (56 s, or 10 s in a quick run) at each heart-rate standard deviation, the
/// default's from Table 5.4's rows.
fn hrv_ratios(t: &mut String, cases: &[Case], scores: &[Result<Scored, String>]) {
    let rms = |name: &str| {
        cases
            .iter()
            .zip(scores)
            .find(|(c, _)| c.name == name)
            .and_then(|(_, r)| r.as_ref().ok())
            .map(|s| s.all.unwrap_or(s.ten).rms)
    };
    let (constant, ecg) = (
        "RHMPC, constant period (4.1)-(4.3)",
        "RHMPC, ECG period (4.4)",
    );
    let mut parts = Vec::new();
    let with = |sd: f64| format!(", heartRateStd {sd} bpm");
    for (label, suffix) in std::iter::once(("1.5 bpm (the default)".to_string(), String::new()))
        .chain(HRV_STDS.iter().map(|sd| (format!("{sd} bpm"), with(*sd))))
    {
        if let (Some(c), Some(e)) = (
            rms(&format!("{constant}{suffix}")),
            rms(&format!("{ecg}{suffix}")),
        ) {
            parts.push(format!("{:.2} at {label}", e / c));
        }
    }
    if !parts.is_empty() {
        let _ = writeln!(
            t,
            "\nRHMPC-ECG / RHMPC-constant RMS error: {} (thesis 0.77 at 56 s).",
            parts.join(", ")
        );
    }
}

fn tables(cases: &[Case], scores: &[Result<Scored, String>], o: &Options) -> String {
    let mut t = String::new();
    let _ = writeln!(
        t,
        "# Closed-loop experiments (systems/armc_loop.ssd, 2 kHz, T = 50, p = 6, Table 5.1 weights)\n\n\
         Synthetic HeartMotion (seed 1) unless said; scored after a {} s warm-up (the loop starts in the \
         safe mode; outside the arrhythmia runs its switch is off, as in the thesis's simulations); \"10 s\" is the first 10 s after it, \"56 s\" all 56 s. 3-D RMS and maximum of end \
         effector minus heart (noise-free breathing + heartbeat), RMS control effort sqrt(mean Σ u²); \
         \"vs measured\": the thesis's scoring, end effector minus the measured position the loop \
         was given (HeartMotion's, noise and outliers included, as the data set delivers it); \
         \"vs filtered\": minus that position noise-filtered as the data set is (zero phase in (a), \
         online in (b) and (c), where the filter's group delay alone leaves about 1 mm). \
         Thesis: its simulation figures. The adaptive template's parameters were set on seed 1: its rows here are in-sample.\n",
        o.warmup
    );
    let mut titles: Vec<(&str, &str)> = data_sets(Path::new(""))
        .iter()
        .map(|(table, title, _, _)| (*table, *title))
        .collect();
    titles.push(("A.1", "Table A.1: PD and pole placement, data set (c)"));
    titles.push((
        "tick",
        "Data set (c) played one 2055.5 Hz sample per 0.5 ms tick (heart and breathing 2.7 % slower: the other reading of Table 5.4)",
    ));
    titles.push((
        "hrv",
        "Beyond the thesis: data set (c) with more heart-rate variability (HeartMotion `heartRateStd`; the default 1.5 bpm, an RR standard deviation of 6.25 ms, is Table 5.4's)",
    ));
    for (table, title) in titles {
        if !cases.iter().any(|c| c.table == table) {
            continue;
        }
        let _ = writeln!(t, "## {title}\n");
        let _ = writeln!(
            t,
            "| case | RMS 10 s | thesis | max 10 s | effort 10 s | thesis | RMS 56 s | thesis | max 56 s \
             | RMS 10 s vs measured | max 10 s vs measured | RMS 10 s vs filtered | RMS 56 s vs measured \
             | max 56 s vs measured |"
        );
        let _ = writeln!(
            t,
            "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"
        );
        for (c, r) in cases.iter().zip(scores).filter(|(c, _)| c.table == table) {
            match r {
                Ok(s) => {
                    let _ = writeln!(
                        t,
                        "| {} | {:.3} | {} | {:.3} | {:.1} | {} | {} | {} | {} | {:.3} | {:.3} | {:.3} | {} | {} |",
                        c.name,
                        s.ten.rms,
                        opt(c.thesis.rms10, 3),
                        s.ten.max,
                        s.ten.effort,
                        opt(c.thesis.effort10, 1),
                        opt(s.all.map(|m| m.rms), 3),
                        opt(c.thesis.rms56, 3),
                        opt(s.all.map(|m| m.max), 3),
                        s.ten.measured_rms,
                        s.ten.measured_max,
                        s.ten.filtered_rms,
                        opt(s.all.map(|m| m.measured_rms), 3),
                        opt(s.all.map(|m| m.measured_max), 3),
                    );
                }
                Err(e) => {
                    let _ = writeln!(t, "| {} | failed: {e} ||||||||||||| ", c.name);
                }
            }
        }
        if table == "hrv" {
            hrv_ratios(&mut t, cases, scores);
        }
        let _ = writeln!(t);
    }
    bandwidth_table(&mut t, cases, scores);
    against_thesis(&mut t, cases, scores);
    if cases.iter().any(|c| c.table == "A.2") {
        payload_table(&mut t, cases, scores, o);
    }
    if cases.iter().any(|c| c.table == "whisker") {
        let window = if o.quick { "10 s" } else { "56 s" };
        let _ = writeln!(
            t,
            "\n## Beyond the thesis: the heart position measured by the WhiskerSensor (design 1) on the tool \
             (systems/armc_loop_whisker.ssd)\n\n\
             Given the same position, RHMPC-ECG scores as in Table 5.4 above.\n"
        );
        let _ = writeln!(t, "| case | RMS ({window}) | max | effort |");
        let _ = writeln!(t, "|---|---|---|---|");
        for (c, r) in cases
            .iter()
            .zip(scores)
            .filter(|(c, _)| c.table == "whisker")
        {
            match r {
                Ok(sc) => {
                    let m = sc.all.unwrap_or(sc.ten);
                    let _ = writeln!(
                        t,
                        "| {} | {:.3} | {:.3} | {:.1} |",
                        c.name, m.rms, m.max, m.effort
                    );
                }
                Err(e) => {
                    let _ = writeln!(t, "| {} | failed: {e} ||| ", c.name);
                }
            }
        }
    }
    if cases.iter().any(|c| c.arrhythmia) {
        arrhythmia_table(&mut t, cases, scores, o);
    }
    let rtf: Vec<f64> = scores
        .iter()
        .filter_map(|s| s.as_ref().ok())
        .map(|s| s.real_time_factor)
        .collect();
    if !rtf.is_empty() {
        let _ = writeln!(
            t,
            "\nReal-time factor of the runs (one core each, {} in parallel): {:.1} to {:.1}.",
            o.jobs,
            rtf.iter().cloned().fold(f64::INFINITY, f64::min),
            rtf.iter().cloned().fold(0.0, f64::max)
        );
    }
    t
}

fn payload_table(t: &mut String, cases: &[Case], scores: &[Result<Scored, String>], o: &Options) {
    let find = |name: &str| cases.iter().position(|c| c.name == name);
    let _ = writeln!(
        t,
        "## Table A.2: the 6.519 g payload on the rigid-body plant (with the controller's rigid-body compensation)\n\n\
         Thesis (PHANToM experiments, 56 s): PD 0.849 → 0.994 mm (+17 %), RHMPC-ECG 0.681 → 0.767 mm (+12 %).\n"
    );
    let window = if o.quick { "10 s" } else { "56 s" };
    let _ = writeln!(
        t,
        "| law | RMS bare ({window}) | RMS payload | increase | effort bare | effort payload |"
    );
    let _ = writeln!(t, "|---|---|---|---|---|---|");
    for law in ["PD", "RHMPC-ECG"] {
        let pick = |label: &str| {
            find(&format!("{law}, rigid-body plant, {label}"))
                .and_then(|i| scores[i].as_ref().ok())
                .map(|s| s.all.unwrap_or(s.ten))
        };
        if let (Some(a), Some(b)) = (pick("bare"), pick("6.519 g payload")) {
            let _ = writeln!(
                t,
                "| {law} | {:.3} | {:.3} | {:+.0} % | {:.1} | {:.1} |",
                a.rms,
                b.rms,
                100.0 * (b.rms / a.rms - 1.0),
                a.effort,
                b.effort
            );
        }
    }
}

fn arrhythmia_table(
    t: &mut String,
    cases: &[Case],
    scores: &[Result<Scored, String>],
    o: &Options,
) {
    let window = if o.quick { "10 s" } else { "56 s" };
    let _ = writeln!(
        t,
        "\n## Arrhythmias and faults: HeartMotion driven by MIT-BIH records (WFDB replay), and the safety path under injected faults, RHMPC-ECG\n"
    );
    let _ = writeln!(
        t,
        "| case | RMS ({window}) | max | effort | RMS while flagged / safe | safe-mode share | flag → safe mode (max) | fault → safe mode | max torque / limit |"
    );
    let _ = writeln!(t, "|---|---|---|---|---|---|---|---|---|");
    for (c, r) in cases.iter().zip(scores).filter(|(c, _)| c.arrhythmia) {
        if let Ok(s) = r {
            let m = s.all.unwrap_or(s.ten);
            let _ = writeln!(
                t,
                "| {} | {:.3} | {:.3} | {:.1} | {} | {:.0} % | {} | {} | {:.2} |",
                c.name,
                m.rms,
                m.max,
                m.effort,
                opt(m.flagged_rms, 3),
                100.0 * m.safe_fraction,
                ms(m.safe_latency),
                ms(m.fault_latency),
                m.torque_ratio
            );
        } else if let Err(e) = r {
            let _ = writeln!(t, "| {} | failed: {e} |||||||| ", c.name);
        }
    }
}

/// One of the thesis's simulation figures beside ours.
struct Figure {
    /// What it is: "RMS 10 s", "max 56 s", "effort 10 s", ...
    label: &'static str,
    thesis: f64,
    /// Ours scored against the noise-free heart (for efforts, the effort).
    truth: f64,
    /// Ours scored against the measured data (the thesis's way).
    data: f64,
}

impl Figure {
    /// A value of this figure as the tables print it: efforts (N·mm) to 0.1,
    /// errors (mm) to 0.001.
    fn show(&self, v: f64) -> String {
        if self.label.starts_with("effort") {
            format!("{v:.1}")
        } else {
            format!("{v:.3}")
        }
    }
}

/// The thesis's figures of case `c` beside our run's (56 s ones only where
/// the run lasted 56 s).
fn figures_of(c: &Case, s: &Scored) -> Vec<Figure> {
    let th = &c.thesis;
    let mut v = Vec::new();
    let mut push =
        |label, thesis: Option<f64>, m: Option<&Metrics>, f: fn(&Metrics) -> (f64, f64)| {
            if let (Some(thesis), Some(m)) = (thesis, m) {
                let (truth, data) = f(m);
                v.push(Figure {
                    label,
                    thesis,
                    truth,
                    data,
                });
            }
        };
    let (ten, all) = (Some(&s.ten), s.all.as_ref());
    push("RMS 10 s", th.rms10, ten, |m| (m.rms, m.measured_rms));
    push("max 10 s", th.max10, ten, |m| (m.max, m.measured_max));
    push("RMS 56 s", th.rms56, all, |m| (m.rms, m.measured_rms));
    push("max 56 s", th.max56, all, |m| (m.max, m.measured_max));
    push("effort 10 s", th.effort10, ten, |m| (m.effort, m.effort));
    push("effort 56 s", th.effort56, all, |m| (m.effort, m.effort));
    v
}

/// Ratios within this factor of the thesis's count as reproduced.
const WITHIN: f64 = 1.5;

/// The section "against the thesis": every simulation figure of Tables 5.2,
/// 5.3, 5.4 and A.1 that the runs cover, ours scored both ways, the ratio of
/// the thesis's scoring to the thesis's figure, and, outside 1/1.5..1.5, what
/// the runs of this table show about it.
fn against_thesis(t: &mut String, cases: &[Case], scores: &[Result<Scored, String>]) {
    let all: Vec<(&Case, &Scored)> = cases
        .iter()
        .zip(scores)
        .filter_map(|(c, r)| Some((c, r.as_ref().ok()?)))
        .collect();
    let rows: Vec<(&Case, &Scored)> = all
        .iter()
        .filter(|(c, _)| c.thesis.rms10.is_some())
        .copied()
        .collect();
    if rows.is_empty() {
        return;
    }
    let _ = writeln!(
        t,
        "## Against the thesis: its simulation figures beside ours\n\n\
         Every legible simulation figure of Tables 5.2, 5.3, 5.4 and A.1 (Table A.2 has PHANToM \
         experiments only: see the payload table), ours scored against the noise-free heart (truth) \
         and as the thesis scored (against the data the loop was given), and the ratio of the \
         latter to the thesis's figure. Outside 1/{WITHIN}..{WITHIN} the last column says what the \
         runs above measure about it.\n"
    );
    let _ = writeln!(
        t,
        "| table | case | figure | thesis | ours, truth | ours, vs data | ratio | explanation |"
    );
    let _ = writeln!(t, "|---|---|---|---|---|---|---|---|");
    for (c, s) in &rows {
        for f in figures_of(c, s) {
            let ratio = f.data / f.thesis;
            let why = if (1.0 / WITHIN..=WITHIN).contains(&ratio) {
                format!("within {WITHIN}×")
            } else {
                explain(c, s, &f, &all)
            };
            let _ = writeln!(
                t,
                "| {} | {} | {} | {} | {} | {} | {:.2} | {} |",
                c.table,
                c.name,
                f.label,
                f.thesis,
                f.show(f.truth),
                f.show(f.data),
                ratio,
                why
            );
        }
    }
    let _ = writeln!(t);
}

/// The window of a figure ("… 10 s" or "… 56 s") in a run.
fn window<'a>(s: &'a Scored, label: &str) -> Option<&'a Metrics> {
    if label.ends_with("10 s") {
        Some(&s.ten)
    } else {
        s.all.as_ref()
    }
}

/// A loop whose 10 s RMS error against the truth stays below this (mm)
/// tracks (the thesis's worst RMS error, PHANToM experiments included, is
/// 0.909 mm).
const TRACKS: f64 = 1.0;

/// The highest bandwidth at which `law` still tracks with `candidate`.
fn edge(law: &str, candidate: &str, runs: &[(&Case, &Scored)]) -> Option<f64> {
    let (_, _, frequencies) = BASELINE_BANDWIDTHS.iter().find(|(l, _, _)| *l == law)?;
    frequencies
        .iter()
        .copied()
        .filter(|&f| {
            runs.iter()
                .any(|(c, s)| c.name == bandwidth_case(law, f, candidate) && s.ten.rms < TRACKS)
        })
        .reduce(f64::max)
}

fn hz(f: Option<f64>) -> String {
    f.map_or("none of the runs".into(), |f| format!("{f} Hz"))
}

/// Whether `v` is within 1.5× of `thesis`.
fn within_of(v: f64, thesis: f64) -> bool {
    (1.0 / WITHIN..=WITHIN).contains(&(v / thesis))
}

/// The error against the data (mm) a buzz of `effort` N·mm would leave on
/// top of the tracking `base` (the case's own 10 s figures), from each
/// bounded buzzing bandwidth run of `law` (a 10 s error against the truth
/// between [`TRACKS`] and [`DIVERGED`]): its buzz, sqrt(e² − e₀²) mm per
/// sqrt(u² − u₀²) N·mm, scaled to sqrt(effort² − u₀²), added in quadrature
/// to e₀. The least and most of them, and how many runs.
fn buzz_error(
    law: &str,
    base: &Metrics,
    effort: f64,
    runs: &[(&Case, &Scored)],
) -> Option<(f64, f64, usize)> {
    let (e0, u0) = (base.measured_rms, base.effort);
    let v: Vec<f64> = runs
        .iter()
        .filter(|(c, s)| {
            c.table == "bandwidth"
                && c.name.starts_with(law)
                && (TRACKS..=DIVERGED).contains(&s.ten.rms)
                && s.ten.effort > u0
        })
        .map(|(_, s)| {
            let per = (s.ten.measured_rms.powi(2) - e0 * e0).max(0.0).sqrt()
                / (s.ten.effort.powi(2) - u0 * u0).sqrt();
            (e0 * e0 + (per * per) * (effort * effort - u0 * u0).max(0.0)).sqrt()
        })
        .collect();
    let lo = v.iter().copied().reduce(f64::min)?;
    let hi = v.iter().copied().reduce(f64::max)?;
    Some((lo, hi, v.len()))
}

/// What the runs measure about a figure of ours that is outside 1.5× of the
/// thesis's: "measured" where a run shows the cause and comes within 1.5×,
/// otherwise "unexplained" with what was measured.
fn explain(c: &Case, s: &Scored, f: &Figure, runs: &[(&Case, &Scored)]) -> String {
    let find = |name: &str| runs.iter().find(|(c, _)| c.name == name).map(|(_, s)| *s);
    let within = |v: f64| within_of(v, f.thesis);
    let verdict = |v: &[f64]| {
        if v.iter().any(|&v| within(v)) {
            "explained"
        } else {
            "unexplained"
        }
    };
    if f.label.starts_with("max") {
        let mut found = Vec::new();
        let mut parts = Vec::new();
        let mut bracket = None;
        if let Some(m) = find(&without_outliers(&c.name)).and_then(|s| window(s, f.label)) {
            found.push(m.measured_max);
            bracket = Some(m.measured_max);
            parts.push(format!(
                "an outlier of the measured data sets it: on the same data without outliers \
                 (the thesis removed some, 2.2) {:.3} ({:.2}×)",
                m.measured_max,
                m.measured_max / f.thesis
            ));
        }
        let from_data = c.name.replacen("RHMPC, exact reference", MEASURED_EXACT, 1);
        if c.name.starts_with(MEASURED_EXACT) {
            if let Some(m) = window(s, f.label) {
                found.push(m.max);
                parts.push(format!(
                    "it follows an outlier of its reference: against the truth {:.3} ({:.2}×)",
                    m.max,
                    m.max / f.thesis
                ));
            }
        } else if c.name.starts_with("RHMPC, exact reference")
            && let Some(m) = find(&from_data).and_then(|s| window(s, f.label))
        {
            found.push(m.max);
            parts.push(format!(
                "with the reference from the measured data, an outlier in the reference \
                     leaves {:.3} against the truth ({:.2}×)",
                m.max,
                m.max / f.thesis
            ));
        }
        if parts.is_empty() {
            return "unexplained".into();
        }
        // The thesis removed some of its outliers, not all (2.2): a figure
        // between ours with all of them and ours with none is what that leaves.
        if verdict(&found) == "unexplained"
            && let Some(w) = bracket
            && (w..=f.data).contains(&f.thesis)
        {
            parts.push(format!(
                "the thesis's figure lies between ours with the outliers ({:.3}) and without \
                 them ({w:.3}), as its data, with some of them removed, would leave",
                f.data
            ));
            return format!("explained: {}", parts.join("; "));
        }
        return format!("{}: {}", verdict(&found), parts.join("; "));
    }
    if f.label.starts_with("RMS") {
        let mut found = Vec::new();
        let mut parts = Vec::new();
        let hrv = find(&more_variability(&c.name)).or_else(|| {
            find(&more_variability(
                c.name.trim_end_matches(data_set_suffix("5.4")),
            ))
        });
        if let Some(m) = hrv.and_then(|s| window(s, f.label)) {
            found.push(m.measured_rms);
            parts.push(format!(
                "our synthetic heart is more regular than the animal's: with heartRateStd {} bpm \
                 (RR standard deviation 12.5 ms) {:.3} ({:.2}×)",
                HRV_STDS[1],
                m.measured_rms,
                m.measured_rms / f.thesis
            ));
        }
        if c.table == "5.3"
            && let Some(m) = window(s, f.label)
        {
            found.push(m.sample_rms);
            parts.push(format!(
                "data set (b)'s measured position between samples is their online \
                 extrapolation, {:.3} mm RMS from the heart (against the truth ours is {:.3}); \
                 scored at the samples only (each one's first loop tick), as low as Table 5.4's \
                 figures suggest the thesis scored, ours is {:.3} ({:.2}×)",
                m.measured_noise,
                m.rms,
                m.sample_rms,
                m.sample_rms / f.thesis
            ));
        }
        // Data set (a) beside (c): the thesis's estimators did no better on
        // its offline-filtered data than on its online-filtered data, ours do
        // (the zero-phase filter hands them a past cycle without the online
        // filter's group delay): the same estimator on (c).
        if c.table == "5.2"
            && k_of(&c.name).is_some_and(|k| k > 0)
            && let Some((oc, os)) = runs
                .iter()
                .find(|(o, _)| o.name == c.name.trim_end_matches(data_set_suffix("5.2")))
            && let Some(g) = figures_of(oc, os).into_iter().find(|g| g.label == f.label)
            && f.thesis >= g.thesis
        {
            found.push(g.data);
            parts.push(format!(
                "the thesis's offline filtering did not help its estimator (its figure here is no \
                 lower than its online-filtered Table 5.4's, {:.3}), ours gains from it ({:.2}× \
                 of ours on Table 5.4's data); ours as the thesis's did, online-filtered as in \
                 Table 5.4: {:.3} ({:.2}×)",
                g.thesis,
                f.data / g.data,
                g.data,
                g.data / f.thesis
            ));
        }
        if !parts.is_empty() {
            return format!("{}: {}", verdict(&found), parts.join("; "));
        }
    }
    if f.label.starts_with("effort") && c.table == "A.1" {
        let law = if c.name.starts_with("PD") {
            "PD"
        } else {
            "pole placement"
        };
        let tracking: Vec<(&Case, &Scored)> = runs
            .iter()
            .filter(|(c, s)| c.table == "bandwidth" && s.ten.rms < TRACKS)
            .copied()
            .collect();
        let clean: Vec<f64> = tracking
            .iter()
            .filter(|(c, _)| !c.sets.iter().any(|s| s == "heart.previewMeasured=true"))
            .map(|(_, s)| s.ten.effort)
            .collect();
        let most = tracking
            .iter()
            .filter(|(c, _)| c.name.starts_with(law))
            .max_by(|a, b| a.1.ten.effort.total_cmp(&b.1.ten.effort));
        let (Some(lo), Some(hi), Some((mc, ms))) = (
            clean.iter().copied().reduce(f64::min),
            clean.iter().copied().reduce(f64::max),
            most,
        ) else {
            return "unexplained (run the bandwidth cases: --only ' Hz, ')".into();
        };
        let [shipped, rigid, k4, k8] =
            [SHIPPED, RIGID_BODY, LOOP_4KHZ, LOOP_8KHZ].map(|name| edge(law, name, runs));
        let mut verdict = verdict(&[ms.ten.effort]).to_string();
        // A.4: the thesis's pole placement, tuned, buzzed; its PD's buzzing
        // "was reduced to an insignificant noise".
        let buzz = if verdict == "unexplained"
            && law == "pole placement"
            && let Some(rms10) = c.thesis.rms10
            && let Some((lo, hi, n)) = buzz_error(law, &s.ten, f.thesis, runs)
        {
            if within_of(lo, rms10) && within_of(hi, rms10) {
                verdict = "explained".into();
            }
            format!(
                " The thesis's pole placement, tuned, had \"a high disturbing buzzing in the motors\" \
                 (A.4); ours buzzes only past its edge: scaled to the thesis's {:.1} N·mm, the \
                 buzz of each of our {n} bounded buzzing runs (10 s error {TRACKS}-{DIVERGED} mm), \
                 added to our tracking, would leave {lo:.3}-{hi:.3} mm against the data, the \
                 thesis's {rms10:.3} ({:.2}-{:.2}×)",
                f.thesis,
                lo / rms10,
                hi / rms10
            )
        } else {
            String::new()
        };
        return format!(
            "{verdict}: a loop that tracks the noise-free reference well spends {lo:.1} N·mm or a little \
             more whatever its law (what following the heart through B.1-B.3 costs; {hi:.1} at \
             most, near a stability edge); more is buzzing on the data's noise at the edge: at \
             most {:.1} N·mm ({}), with {:.3} mm of error ({:.2}× the thesis's). {law} tracks up \
             to {} as shipped, {} on the rigid-body plant, {} at 4 kHz, {} at 8 kHz: {}.{}",
            ms.ten.effort,
            mc.name,
            ms.ten.rms,
            ms.ten.rms / c.thesis.rms10.unwrap_or(f64::NAN),
            hz(shipped),
            hz(rigid),
            hz(k4),
            hz(k8),
            if law == "PD" {
                "the digital loop's hold and one-sample delay bound it (the thesis ran PD in \
                 continuous time, A.2)"
            } else {
                "the structural modes of B.1-B.3 bound it, and our design does not hold at the \
                 faster rates"
            },
            buzz
        );
    }
    if f.label.starts_with("effort")
        && let Some(sum) = window(s, f.label).map(|m| m.effort_sum)
    {
        let mut found = vec![sum];
        let mut text = format!(
            "if the thesis added the axes' RMS efforts (its tables do not say how the three \
             combine): summed, ours is {sum:.1} ({:.2}×); axis 1 carries most of it",
            sum / f.thesis
        );
        // The thesis's exact reference was the future of its measured data (5.2).
        if c.name.starts_with("RHMPC, exact reference") && !c.name.starts_with(MEASURED_EXACT) {
            let from_data = c.name.replacen("RHMPC, exact reference", MEASURED_EXACT, 1);
            if let Some(m) = find(&from_data).and_then(|s| window(s, f.label)) {
                found.push(m.effort_sum);
                let _ = write!(
                    text,
                    "; with the reference from the measured data, as the thesis's was, ours \
                     spends {:.1} ({:.1} summed, {:.2}×)",
                    m.effort,
                    m.effort_sum,
                    m.effort_sum / f.thesis
                );
            }
        }
        return format!("{}, {text}", verdict(&found));
    }
    "unexplained".into()
}

/// The bandwidth section: per baseline law, its 10 s RMS error and effort at
/// each bandwidth, as shipped and with each candidate changed.
fn bandwidth_table(t: &mut String, cases: &[Case], scores: &[Result<Scored, String>]) {
    if !cases.iter().any(|c| c.table == "bandwidth") {
        return;
    }
    let find = |name: &str| {
        cases
            .iter()
            .position(|c| c.name == name)
            .map(|i| &scores[i])
    };
    let _ = writeln!(
        t,
        "## What keeps PD and pole placement from the thesis's effort (Table A.1: PD 0.443 mm with \
         104.8 N·mm, pole placement 0.656 mm with 312.3 N·mm)\n\n\
         Each law with the exact reference at rising closed-loop bandwidth (the natural frequency of \
         its rigid-body pole pair; the first row is the shipped default), on the loop as shipped \
         and with one candidate changed at a time. Each cell: 10 s RMS error against the truth / \
         against the measured data (mm) / RMS effort (N·mm); \"diverged\" where the error \
         exceeds {DIVERGED} mm; a loop tracks while the first stays below {TRACKS} mm.\n"
    );
    for (law, _, frequencies) in BASELINE_BANDWIDTHS {
        let _ = write!(t, "| {law} |");
        for (candidate, _, _) in BANDWIDTH_CANDIDATES {
            let _ = write!(t, " {candidate} |");
        }
        let _ = writeln!(t);
        let _ = writeln!(t, "|---|{}", "---|".repeat(BANDWIDTH_CANDIDATES.len()));
        for &f in frequencies {
            let _ = write!(t, "| {f} Hz |");
            for (candidate, _, _) in BANDWIDTH_CANDIDATES {
                let cell = match find(&bandwidth_case(law, f, candidate)) {
                    None => "–".to_string(),
                    Some(Err(e)) => format!("failed: {e}"),
                    Some(Ok(s)) if s.ten.rms.is_nan() || s.ten.rms > DIVERGED => {
                        "diverged".to_string()
                    }
                    Some(Ok(s)) => format!(
                        "{:.3} / {:.3} / {:.1}",
                        s.ten.rms, s.ten.measured_rms, s.ten.effort
                    ),
                };
                let _ = write!(t, " {cell} |");
            }
            let _ = writeln!(t);
        }
        let _ = writeln!(t);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::Parser;

    #[derive(Parser)]
    struct Cli {
        #[command(flatten)]
        o: Options,
    }

    #[test]
    fn each_data_set_a_case_is_filtered_from_a_recording_of_its_own_heart() {
        let o = Cli::parse_from(["closed-loop", "--out", "/tmp/armc-zero-phase"]).o;
        let mut v = cases(&o);
        let recordings = zero_phase_recordings(&o, &mut v);
        // The default heart's (also the exact reference from the measured
        // data's: the preview does not change the samples), one without
        // outliers, one with more heart-rate variability.
        let hearts: Vec<&[String]> = recordings.iter().map(|(_, h)| h.as_slice()).collect();
        assert_eq!(
            hearts,
            [
                &[][..],
                &["heart.outlierRate=0".to_string()][..],
                &["heart.heartRateStd=3".to_string()][..],
            ],
            "{recordings:?}"
        );
        for c in v.iter().filter(|c| c.table == "5.2") {
            let file = c
                .sets
                .iter()
                .find_map(|s| s.strip_prefix("est.zeroPhaseFile="))
                .unwrap();
            let (path, heart) = recordings
                .iter()
                .find(|(p, _)| p.display().to_string() == file)
                .unwrap_or_else(|| panic!("{}: {file} is no recording", c.name));
            for s in heart {
                assert!(c.sets.contains(s), "{}: runs on {path:?}", c.name);
            }
        }
        // Elsewhere no case names a recording.
        assert!(
            v.iter()
                .filter(|c| c.table != "5.2")
                .all(|c| !c.sets.iter().any(|s| s.starts_with("est.zeroPhaseFile=")))
        );
    }

    #[test]
    fn scored_at_the_samples_the_extrapolation_between_them_drops_out() {
        // Analytic: samples ±a alternating at fs = 250 Hz on axis x, read by
        // a 2 kHz loop as data set (b) delivers them, extrapolated from the
        // latest two, p1 + u (p1 − p0) = ±a (1 + 2u) at u = k/8, with the
        // heart and the end effector at rest. At the samples the error is a;
        // over every tick a · sqrt(mean_k (1 + k/4)²).
        let (a, fs) = (0.3, 250.0);
        let d = tempfile::tempdir().unwrap();
        let results = d.path().join("results.csv");
        let names = recorded(0);
        let mut csv = format!("time,{}\n", names.join(","));
        for k in 0..=2000 {
            let t = k as f64 / 2000.0;
            let (j, u) = (k / 8, (k % 8) as f64 / 8.0);
            let p1 = if j % 2 == 0 { a } else { -a };
            let m = p1 + u * 2.0 * p1;
            let row: Vec<String> = names
                .iter()
                .map(|n| {
                    if n == "heart.positionX" {
                        m.to_string()
                    } else {
                        "0".into()
                    }
                })
                .collect();
            csv += &format!("{t},{}\n", row.join(","));
        }
        std::fs::write(&results, csv).unwrap();
        let m = metrics(&results, 0, (0.0, 1.0), None, fs).unwrap();
        assert!((m.sample_rms - a).abs() < 1e-12, "{}", m.sample_rms);
        let mean: f64 = (0..8).map(|k| (1.0 + k as f64 / 4.0).powi(2)).sum::<f64>() / 8.0;
        // 2001 ticks: the last (t = 1 s) is a sample's first tick too.
        let all = ((mean * 2000.0 + 1.0) / 2001.0).sqrt() * a;
        assert!(
            (m.measured_rms - all).abs() < 1e-12,
            "{} {all}",
            m.measured_rms
        );
    }

    #[test]
    fn a_maximum_between_the_runs_with_and_without_outliers_is_explained_by_them() {
        // Table 5.4's ECG-period maximum at 56 s, 2.896 mm, beside ours with
        // the outliers (5.2) and without them (1.8): the thesis removed some
        // of its outliers (2.2), so a figure between the two is explained;
        // both above 1.5× the thesis's, it is not.
        let o = Cli::parse_from(["closed-loop", "--out", "/tmp/armc-explain"]).o;
        let base = cases(&o)
            .into_iter()
            .find(|c| c.name == "RHMPC, ECG period (4.4)")
            .unwrap();
        let mut clean = base.clone();
        clean.name = without_outliers(&base.name);
        let f = Figure {
            label: "max 56 s",
            thesis: 2.896,
            truth: 1.4,
            data: 5.2,
        };
        let score = |max: f64| Scored {
            ten: Metrics::default(),
            all: Some(Metrics {
                measured_max: max,
                ..Metrics::default()
            }),
            wall: 0.0,
            real_time_factor: 0.0,
        };
        let s = score(5.2);
        for (without, verdict) in [(1.8, "explained: "), (4.9, "unexplained: ")] {
            let w = score(without);
            let why = explain(&base, &s, &f, &[(&base, &s), (&clean, &w)]);
            assert!(why.starts_with(verdict), "{without}: {why}");
            assert_eq!(why.contains("lies between"), without < f.thesis, "{why}");
        }
    }

    #[test]
    fn a_buzz_scaled_to_the_thesiss_effort_leaves_the_error_of_its_runs() {
        // Analytic: tracking e₀ = 0.3 mm at u₀ = 10 N·mm; a buzzing run at
        // 0.5 mm and sqrt(10² + 100²) N·mm carries 0.4 mm per 100 N·mm of
        // buzz, so 300 N·mm of it on top of the tracking (sqrt(300² − 10²) of
        // buzz) leaves sqrt(0.3² + (0.004·sqrt(300² − 10²))²) mm.
        let o = Cli::parse_from(["closed-loop", "--out", "/tmp/armc-explain"]).o;
        let run = cases(&o)
            .into_iter()
            .find(|c| c.table == "bandwidth" && c.name.starts_with("pole placement"))
            .unwrap();
        let ten = |rms: f64, measured_rms: f64, effort: f64| Scored {
            ten: Metrics {
                rms,
                measured_rms,
                effort,
                ..Metrics::default()
            },
            all: None,
            wall: 0.0,
            real_time_factor: 0.0,
        };
        let base = ten(0.25, 0.3, 10.0).ten;
        let buzzing = ten(1.5, 0.5, (10.0f64.powi(2) + 100.0f64.powi(2)).sqrt());
        let (lo, hi, n) = buzz_error("pole placement", &base, 300.0, &[(&run, &buzzing)]).unwrap();
        let expected = (0.09 + (0.004f64 * (300.0f64.powi(2) - 100.0).sqrt()).powi(2)).sqrt();
        assert_eq!(n, 1);
        assert!(
            (lo - expected).abs() < 1e-12 && lo == hi,
            "{lo} {hi} {expected}"
        );
        // A run that tracks (below 1 mm against the truth) or diverges (above
        // 5 mm) is no bounded buzz, and another law's runs do not count.
        for other in [ten(0.9, 0.5, 100.0), ten(6.0, 0.5, 100.0)] {
            assert!(buzz_error("pole placement", &base, 300.0, &[(&run, &other)]).is_none());
        }
        assert!(buzz_error("PD", &base, 300.0, &[(&run, &buzzing)]).is_none());
    }

    #[test]
    fn data_set_a_is_beside_data_set_c_where_the_thesiss_offline_filter_did_not_help() {
        // Table 5.2's constant-period RMS at 56 s (0.726) is no lower than
        // Table 5.4's (0.656): ours on (c)'s data explains the row when it is
        // within 1.5× of 0.726, and is not used when the thesis's (a) figure
        // is the lower one.
        let o = Cli::parse_from(["closed-loop", "--out", "/tmp/armc-explain"]).o;
        let all = cases(&o);
        let pick = |name: &str| all.iter().find(|c| c.name == name).unwrap().clone();
        let a = pick("RHMPC, constant period (4.1)-(4.3), data set (a)");
        let mut c = pick("RHMPC, constant period (4.1)-(4.3)");
        let score = |measured_rms: f64| Scored {
            ten: Metrics::default(),
            all: Some(Metrics {
                measured_rms,
                ..Metrics::default()
            }),
            wall: 0.0,
            real_time_factor: 0.0,
        };
        let f = Figure {
            label: "RMS 56 s",
            thesis: 0.726,
            truth: 0.24,
            data: 0.338,
        };
        let (sa, sc) = (score(0.338), score(0.6));
        let why = explain(&a, &sa, &f, &[(&a, &sa), (&c, &sc)]);
        assert!(why.starts_with("explained: "), "{why}");
        assert!(why.contains("0.600 (0.83×)"), "{why}");
        let far = score(0.3);
        let why = explain(&a, &sa, &f, &[(&a, &sa), (&c, &far)]);
        assert!(why.starts_with("unexplained"), "{why}");
        c.thesis.rms56 = Some(0.8);
        let why = explain(&a, &sa, &f, &[(&a, &sa), (&c, &sc)]);
        assert!(!why.contains("online-filtered"), "{why}");
    }
}

//! `armc ecg-bench`: runs an ECG detector FMU through the master on each
//! record of a WFDB database and scores its detections beat by beat, as
//! ANSI/AAMI EC57 and WFDB `bxb` do (150 ms window, one-to-one matching,
//! ventricular flutter excluded; [`armc_wfdb::score`]).
//!
//! The detector is the system `systems/ecg_bench.ssd` (or any other with a
//! component `ecg` of the same interface): for each record its `ecg` input is
//! bound to the record's channel, the base step and the `sampleRate`
//! parameter are the record's sampling interval and rate, and the stop time
//! is its length. The outputs read back are, per wave type w ∈ {r, t, p},
//! a counter (`qrsCount`, `tCount`, `pCount`), `<w>PeakTime` and
//! `<w>DecisionTime`: each step whose counter went up holds one detection.
//!
//! Written to the output directory: `<record>.txt` with one detected beat per
//! line, `<R-peak sample> <decision sample>` (0-based, at the record's rate),
//! for `--waves` also `<record>.waves.txt` (`<wave> <peak sample> <decision
//! sample>`), and `score.json`.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use armc_wfdb::score::{self, Detection, Score};
use serde::Serialize;

use armc_master::MasterError;
use armc_master::parallel;
use armc_master::simulation::{self, Assignment, RunOptions};
use armc_master::ssp::SystemSpec;

/// The component the bench drives.
pub const COMPONENT: &str = "ecg";

/// EC57 scores from 5 minutes into each record.
pub const EC57_START_S: f64 = 300.0;
/// EC57 excludes the paced records of the MIT-BIH Arrhythmia Database.
pub const PACED_RECORDS: [&str; 4] = ["102", "104", "107", "217"];
/// The matching window (s).
pub const WINDOW_S: f64 = 0.15;

/// A wave type: its name, the detector's output prefix, its counter, and
/// the annotation symbol of its peak in a delineated database (LUDB).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct WaveType {
    /// Name in tables and files.
    pub name: &'static str,
    /// `<prefix>PeakTime`, `<prefix>DecisionTime`.
    pub prefix: &'static str,
    /// The counter output.
    pub counter: &'static str,
    /// LUDB's peak symbol.
    pub symbol: &'static str,
}

/// QRS, T and P.
pub const WAVES: [WaveType; 3] = [
    WaveType {
        name: "QRS",
        prefix: "r",
        counter: "qrsCount",
        symbol: "N",
    },
    WaveType {
        name: "T",
        prefix: "t",
        counter: "tCount",
        symbol: "t",
    },
    WaveType {
        name: "P",
        prefix: "p",
        counter: "pCount",
        symbol: "p",
    },
];

/// What to run.
#[derive(Clone, Debug)]
pub struct BenchOptions {
    /// The database directory.
    pub db: PathBuf,
    /// Records; empty: every `.hea` in `db`, sorted.
    pub records: Vec<String>,
    /// Output directory.
    pub out: PathBuf,
    /// Score P and T peaks too, against a delineation (LUDB).
    pub waves: bool,
    /// The input channel (index or description); default `0`, with
    /// `waves` `ii`.
    pub channel: Option<String>,
    /// A second lead's channel (the detector's `ecg2`, with `leads` = 2).
    pub channel2: Option<String>,
    /// The annotation file's extension; default `atr`, with `waves` the channel.
    pub annotator: Option<String>,
    /// Parallel records.
    pub jobs: usize,
    /// Score the detections in `<dir>/<record>.txt` (the format this bench
    /// writes) instead of running the system: the same scoring for other
    /// detectors.
    pub detections: Option<PathBuf>,
}

impl BenchOptions {
    /// The input channel: as given, or `0` (`ii` with `waves`).
    pub fn channel(&self) -> String {
        self.channel
            .clone()
            .unwrap_or_else(|| if self.waves { "ii" } else { "0" }.to_owned())
    }

    /// The annotation file's extension: as given, or `atr` (the channel with `waves`).
    pub fn annotator(&self) -> String {
        self.annotator.clone().unwrap_or_else(|| {
            if self.waves {
                self.channel()
            } else {
                "atr".to_owned()
            }
        })
    }
}

/// One record's detections and scores.
#[derive(Clone, Debug, Serialize)]
pub struct RecordResult {
    /// The record.
    pub record: String,
    /// Its sampling rate (Hz).
    pub fs: f64,
    /// Its length (samples).
    pub samples: usize,
    /// Detections per wave type (QRS, T, P), in order of decision.
    #[serde(skip)]
    pub detections: [Vec<Detection>; 3],
    /// QRS over the whole record.
    pub whole: ScoreRow,
    /// QRS by the EC57 convention (from 5 min; None for a paced record or
    /// one shorter than 5 min).
    pub ec57: Option<ScoreRow>,
    /// T and P (with `waves`).
    pub waves: Vec<ScoreRow>,
    /// The raw scores, for the totals.
    #[serde(skip)]
    pub scores: Vec<Score>,
}

/// A table row, as written to `score.json`.
#[derive(Clone, Debug, Serialize)]
pub struct ScoreRow {
    /// Record or `total`; wave name for wave rows.
    pub name: String,
    /// Reference beats (waves).
    pub beats: u64,
    /// Matched.
    pub tp: u64,
    /// False detections.
    pub fp: u64,
    /// Missed.
    pub fn_: u64,
    /// Sensitivity (%).
    pub se_percent: f64,
    /// Positive predictivity (%).
    pub ppv_percent: f64,
    /// Detection error rate (%).
    pub der_percent: f64,
    /// Median decision latency (ms).
    pub latency_median_ms: f64,
    /// 95th-percentile decision latency (ms).
    pub latency_p95_ms: f64,
    /// Mean peak-time error (ms).
    pub error_mean_ms: f64,
    /// SD of the peak-time error (ms).
    pub error_sd_ms: f64,
    /// Median peak-time error (ms).
    pub error_median_ms: f64,
}

impl ScoreRow {
    fn new(name: &str, s: &Score) -> ScoreRow {
        let (mean, sd) = s.error_mean_sd();
        ScoreRow {
            name: name.to_owned(),
            beats: s.beats,
            tp: s.tp,
            fp: s.fp,
            fn_: s.fn_,
            se_percent: 100.0 * s.se(),
            ppv_percent: 100.0 * s.ppv(),
            der_percent: 100.0 * s.der(),
            latency_median_ms: 1000.0 * s.latency_quantile(0.5),
            latency_p95_ms: 1000.0 * s.latency_quantile(0.95),
            error_mean_ms: 1000.0 * mean,
            error_sd_ms: 1000.0 * sd,
            error_median_ms: 1000.0 * s.error_quantile(0.5),
        }
    }
}

/// Everything `score.json` holds.
#[derive(Clone, Debug, Serialize)]
pub struct Report {
    /// The database directory.
    pub db: String,
    /// The system run.
    pub system: String,
    /// The input channel.
    pub channel: String,
    /// The annotator.
    pub annotator: String,
    /// Matching window (s).
    pub window_s: f64,
    /// Per record.
    pub records: Vec<RecordResult>,
    /// QRS totals over whole records.
    pub total_whole: ScoreRow,
    /// QRS totals by the EC57 convention.
    pub total_ec57: Option<ScoreRow>,
    /// T and P totals (with `waves`).
    pub total_waves: Vec<ScoreRow>,
    /// The total scores: whole and EC57, or with `waves` QRS, T and P.
    #[serde(skip)]
    pub total_scores: Vec<Score>,
}

/// The records of `db`: every `.hea`, sorted numerically where they are numbers.
pub fn list_records(db: &Path) -> Result<Vec<String>, MasterError> {
    let entries =
        std::fs::read_dir(db).map_err(|e| MasterError::system(format!("{}: {e}", db.display())))?;
    let mut names: Vec<String> = entries
        .flatten()
        .filter_map(|e| {
            let p = e.path();
            (p.extension()? == "hea").then(|| p.file_stem()?.to_str().map(str::to_owned))?
        })
        .collect();
    names.sort_by(|a, b| match (a.parse::<u64>(), b.parse::<u64>()) {
        (Ok(x), Ok(y)) => x.cmp(&y),
        _ => a.cmp(b),
    });
    if names.is_empty() {
        return Err(MasterError::system(format!(
            "{}: no WFDB records (.hea files)",
            db.display()
        )));
    }
    Ok(names)
}

/// Runs the detector system on one record and returns its detections per
/// wave type (QRS, T, P), read from the recorded outputs.
fn detect(
    system: &SystemSpec,
    o: &BenchOptions,
    record: &str,
) -> Result<(f64, usize, [Vec<Detection>; 3]), MasterError> {
    let hea = o.db.join(format!("{record}.hea"));
    let rec = armc_wfdb::Record::read(&hea).map_err(|e| MasterError::system(e.to_string()))?;
    let fs = rec.header.fs;
    let n = rec.len();
    let work = tempfile::tempdir().map_err(|e| MasterError::system(e.to_string()))?;
    let mut opts = RunOptions::new(work.path());
    opts.step = Some(1.0 / fs);
    opts.stop_time = Some(system.start_time + n as f64 / fs);
    opts.sets.push(Assignment {
        component: COMPONENT.into(),
        variable: "sampleRate".into(),
        value: fs.to_string(),
    });
    opts.inputs.push(Assignment {
        component: COMPONENT.into(),
        variable: "ecg".into(),
        value: format!("{}#{},hold", hea.display(), o.channel()),
    });
    if let Some(ch2) = &o.channel2 {
        opts.sets.push(Assignment {
            component: COMPONENT.into(),
            variable: "leads".into(),
            value: "2".into(),
        });
        opts.inputs.push(Assignment {
            component: COMPONENT.into(),
            variable: "ecg2".into(),
            value: format!("{}#{ch2},hold", hea.display()),
        });
    }
    let kinds = if o.waves { &WAVES[..] } else { &WAVES[..1] };
    let mut record_vars = Vec::new();
    for w in kinds {
        for v in [
            w.counter.to_owned(),
            format!("{}PeakTime", w.prefix),
            format!("{}DecisionTime", w.prefix),
        ] {
            record_vars.push(format!("{COMPONENT}.{v}"));
        }
    }
    opts.record = Some(record_vars.clone());
    opts.instance_suffix = format!("#{record}");
    let outcome = simulation::run(system, &opts);
    if let Some(e) = outcome.error {
        return Err(MasterError::system(format!("record {record}: {e}")));
    }
    let results = work.path().join("results.csv");
    let text = std::fs::read_to_string(&results)
        .map_err(|e| MasterError::system(format!("{}: {e}", results.display())))?;
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap_or("").split(',').collect();
    let col = |name: &str| -> Result<usize, MasterError> {
        header.iter().position(|h| *h == name).ok_or_else(|| {
            MasterError::system(format!("record {record}: results.csv has no column {name}"))
        })
    };
    let cols: Vec<[usize; 3]> = (0..kinds.len())
        .map(|k| -> Result<[usize; 3], MasterError> {
            Ok([
                col(&record_vars[3 * k])?,
                col(&record_vars[3 * k + 1])?,
                col(&record_vars[3 * k + 2])?,
            ])
        })
        .collect::<Result<_, _>>()?;
    let mut found: [Vec<Detection>; 3] = Default::default();
    let mut counts = vec![0.0; kinds.len()];
    let t0 = system.start_time;
    let sample = |t: f64| ((t - t0) * fs).round().max(0.0) as u64;
    for (row, line) in lines.enumerate() {
        let v: Vec<f64> = line
            .split(',')
            .map(|x| x.parse::<f64>().unwrap_or(f64::NAN))
            .collect();
        for (k, [c, p, d]) in cols.iter().enumerate() {
            let count = v[*c];
            if count > counts[k] {
                if count - counts[k] > 1.0 {
                    return Err(MasterError::system(format!(
                        "record {record}: {} {} detections in one step (row {})",
                        count - counts[k],
                        kinds[k].name,
                        row + 1
                    )));
                }
                found[k].push(Detection {
                    peak: sample(v[*p]),
                    decided: sample(v[*d]),
                });
                counts[k] = count;
            }
        }
    }
    Ok((fs, n, found))
}

/// Reads `<dir>/<record>.txt`: `<peak sample> <decision sample>` per line
/// (QRS only), with the record's rate and length from its header.
fn read_detections(
    o: &BenchOptions,
    dir: &Path,
    record: &str,
) -> Result<(f64, usize, [Vec<Detection>; 3]), MasterError> {
    let hea = o.db.join(format!("{record}.hea"));
    let text = std::fs::read_to_string(&hea)
        .map_err(|e| MasterError::system(format!("{}: {e}", hea.display())))?;
    let header =
        armc_wfdb::Header::parse(&text, &hea).map_err(|e| MasterError::system(e.to_string()))?;
    let path = dir.join(format!("{record}.txt"));
    let text = std::fs::read_to_string(&path)
        .map_err(|e| MasterError::system(format!("{}: {e}", path.display())))?;
    let mut found: [Vec<Detection>; 3] = Default::default();
    for (i, line) in text.lines().enumerate() {
        let f: Vec<&str> = line.split_whitespace().collect();
        let parse = |k: usize| -> Result<u64, MasterError> {
            f.get(k).and_then(|x| x.parse().ok()).ok_or_else(|| {
                MasterError::system(format!(
                    "{}:{}: expected '<peak sample> <decision sample>', got '{line}'",
                    path.display(),
                    i + 1
                ))
            })
        };
        found[0].push(Detection {
            peak: parse(0)?,
            decided: parse(1)?,
        });
    }
    Ok((header.fs, header.n_samples.unwrap_or(0), found))
}

/// Scores one record's detections against its annotations.
/// Scores one record's detections against its annotations.
pub(crate) fn score_record(
    o: &BenchOptions,
    record: &str,
    fs: f64,
    samples: usize,
    detections: [Vec<Detection>; 3],
) -> Result<RecordResult, MasterError> {
    let atr = o.db.join(format!("{record}.{}", o.annotator()));
    let ann = armc_wfdb::read_annotations(&atr).map_err(|e| MasterError::system(e.to_string()))?;
    let sorted = |d: &[Detection]| {
        let mut v = d.to_vec();
        v.sort_by_key(|x| x.peak);
        v
    };
    let mut scores = Vec::new();
    let (whole, ec57, waves);
    if o.waves {
        // A delineation: outside the annotated stretch only matches count, for every wave.
        let span = score::annotated_span(&ann);
        let mut rows = Vec::new();
        for (k, w) in WAVES.iter().enumerate() {
            let s = score::score_in_span(
                &score::annotated(&ann, w.symbol),
                &sorted(&detections[k]),
                fs,
                WINDOW_S,
                span,
            );
            rows.push(ScoreRow::new(w.name, &s));
            scores.push(s);
        }
        whole = rows.remove(0);
        ec57 = None;
        waves = rows;
    } else {
        let marks: Vec<(u64, &str)> = ann.iter().map(|a| (a.sample, a.symbol())).collect();
        let flutter = score::flutter_episodes(&marks);
        let reference = score::reference_beats(&ann);
        let dets = sorted(&detections[0]);
        let s = score::score(&reference, &dets, fs, WINDOW_S, 0, &flutter);
        whole = ScoreRow::new(record, &s);
        scores.push(s);
        let from = (EC57_START_S * fs).round() as u64;
        ec57 = if PACED_RECORDS.contains(&record) || (samples as u64) <= from {
            None
        } else {
            let s = score::score(&reference, &dets, fs, WINDOW_S, from, &flutter);
            let row = ScoreRow::new(record, &s);
            scores.push(s);
            Some(row)
        };
        waves = Vec::new();
    }
    Ok(RecordResult {
        record: record.to_owned(),
        fs,
        samples,
        detections,
        whole,
        ec57,
        waves,
        scores,
    })
}

fn write(path: &Path, text: &str) -> Result<(), MasterError> {
    std::fs::write(path, text).map_err(|e| MasterError::system(format!("{}: {e}", path.display())))
}

/// Writes `<record>.txt` (and `<record>.waves.txt`).
fn write_detections(o: &BenchOptions, r: &RecordResult) -> Result<(), MasterError> {
    let mut text = String::new();
    for d in &r.detections[0] {
        let _ = writeln!(text, "{} {}", d.peak, d.decided);
    }
    write(&o.out.join(format!("{}.txt", r.record)), &text)?;
    if o.waves {
        let mut text = String::new();
        for (k, w) in WAVES.iter().enumerate() {
            for d in &r.detections[k] {
                let _ = writeln!(text, "{} {} {}", w.name, d.peak, d.decided);
            }
        }
        write(&o.out.join(format!("{}.waves.txt", r.record)), &text)?;
    }
    Ok(())
}

/// Runs the bench; writes the files and returns the report. Records that
/// completed keep their files when a later one fails; the error names the
/// record.
pub fn bench(system: &SystemSpec, o: &BenchOptions) -> Result<Report, MasterError> {
    let records = if o.records.is_empty() {
        list_records(&o.db)?
    } else {
        o.records.clone()
    };
    std::fs::create_dir_all(&o.out)
        .map_err(|e| MasterError::system(format!("{}: {e}", o.out.display())))?;
    let results = parallel::map(records.len(), o.jobs, |i| {
        let r = &records[i];
        let (fs, n, found) = match &o.detections {
            Some(dir) => read_detections(o, dir, r)?,
            None => detect(system, o, r)?,
        };
        let result = score_record(o, r, fs, n, found)?;
        if o.detections.is_none() {
            write_detections(o, &result)?;
        }
        Ok::<RecordResult, MasterError>(result)
    });
    let mut done = Vec::new();
    let mut first_error = None;
    for r in results {
        match r {
            Ok(r) => done.push(r),
            Err(e) => {
                first_error.get_or_insert(e);
            }
        }
    }
    if let Some(e) = first_error {
        return Err(e);
    }
    let mut whole = Score::default();
    let mut ec57 = Score::default();
    let mut ec57_any = false;
    let mut waves = vec![Score::default(); 2];
    for r in &done {
        whole.add(&r.scores[0]);
        if o.waves {
            waves[0].add(&r.scores[1]);
            waves[1].add(&r.scores[2]);
        } else if r.ec57.is_some() {
            ec57.add(&r.scores[1]);
            ec57_any = true;
        }
    }
    let report = Report {
        db: o.db.display().to_string(),
        system: system.path.display().to_string(),
        channel: o.channel(),
        annotator: o.annotator(),
        window_s: WINDOW_S,
        total_whole: ScoreRow::new(if o.waves { "QRS" } else { "total" }, &whole),
        total_ec57: ec57_any.then(|| ScoreRow::new("total", &ec57)),
        total_waves: if o.waves {
            vec![ScoreRow::new("T", &waves[0]), ScoreRow::new("P", &waves[1])]
        } else {
            Vec::new()
        },
        records: done,
        total_scores: if o.waves {
            vec![whole, waves[0].clone(), waves[1].clone()]
        } else if ec57_any {
            vec![whole, ec57]
        } else {
            vec![whole]
        },
    };
    let json =
        serde_json::to_string_pretty(&report).map_err(|e| MasterError::system(e.to_string()))?;
    write(&o.out.join("score.json"), &(json + "\n"))?;
    Ok(report)
}

/// The tables `armc ecg-bench` prints.
pub fn tables(report: &Report, waves: bool) -> String {
    let mut s = String::new();
    let t = &report.total_scores;
    if waves {
        let _ = writeln!(
            s,
            "QRS, T and P peaks against the {} annotations ({} records):",
            report.annotator,
            report.records.len()
        );
        let _ = writeln!(s, "{}", score::wave_header());
        for (w, total) in WAVES.iter().zip(t) {
            let _ = writeln!(s, "{}", score::wave_row(w.name, total));
        }
        return s;
    }
    let _ = writeln!(s, "Whole records:");
    let _ = writeln!(s, "{}", score::beat_header());
    for r in &report.records {
        let _ = writeln!(s, "{}", score::beat_row(&r.record, &r.scores[0]));
    }
    let _ = writeln!(s, "{}", score::beat_row("total", &t[0]));
    if let Some(total) = t.get(1) {
        let _ = writeln!(
            s,
            "\nEC57 convention (from 5 min, paced records {} excluded):",
            PACED_RECORDS.join(" ")
        );
        let _ = writeln!(s, "{}", score::beat_header());
        for r in report.records.iter().filter(|r| r.ec57.is_some()) {
            let _ = writeln!(s, "{}", score::beat_row(&r.record, &r.scores[1]));
        }
        let _ = writeln!(s, "{}", score::beat_row("total", total));
    }
    s
}

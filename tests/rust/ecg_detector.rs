//! The EcgDetector FMU (dist/fmus, built by build-scripts/build-fmus) through
//! `armc-experiments ecg-bench` on real recordings (../shared/data, or
//! $ARMC_DATA_DIR): the FMU gives the plain-Rust detector's decisions sample
//! for sample, its scores are counted against the databases' reference
//! annotations, and the scorer itself is checked on edited references. And
//! the plain detector on HeartMotion's synthetic ECG (the FMU run by the
//! master), whose generator knows the true R, T and P peak times: accuracy,
//! causality and the declared latencies.

use std::path::{Path, PathBuf};

use armc_experiments::ecg_bench::{self, BenchOptions};
use armc_wfdb::score::Detection;
use ecg_detector::detector::{DetectorSettings, EcgDetector};
use ecg_detector::waves::Kind;

/// HeartMotion's ECG and its true R, T and P peak samples, `seconds` long at
/// its 257 Hz, from systems/heart_motion.ssd run by the master.
struct Synthetic {
    fs: f64,
    ecg: Vec<f64>,
    truth: [Vec<u64>; 3],
}

fn synthetic(seed: u64, seconds: f64, heart_rate_std: f64) -> Synthetic {
    let out = out_dir(&format!("synthetic-{seed}-{heart_rate_std}"));
    let mut o = armc_master::RunOptions::new(&out);
    o.stop_time = Some(seconds);
    for (v, x) in [
        ("seed", seed.to_string()),
        ("heartRateStd", heart_rate_std.to_string()),
    ] {
        o.sets.push(armc_master::Assignment {
            component: "heart".into(),
            variable: v.into(),
            value: x,
        });
    }
    let names = ["ecg", "lastRTime", "lastTTime", "lastPTime"];
    o.record = Some(names.iter().map(|n| format!("heart.{n}")).collect());
    let system = armc_master::load(&root().join("systems/heart_motion.ssd")).unwrap();
    let outcome = armc_master::run(&system, &o);
    assert!(outcome.error.is_none(), "{:?}", outcome.error);
    let text = std::fs::read_to_string(out.join("results.csv")).unwrap();
    let rows: Vec<Vec<f64>> = text
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    let fs = 1.0 / system.step.unwrap();
    let mut truth: [Vec<u64>; 3] = Default::default();
    for row in &rows {
        for (k, time) in row[2..5].iter().enumerate() {
            let s = (time * fs).round() as u64;
            if *time >= 0.0 && truth[k].last() != Some(&s) {
                truth[k].push(s);
            }
        }
    }
    Synthetic {
        fs,
        ecg: rows.iter().map(|r| r[1]).collect(),
        truth,
    }
}

/// The plain detector's decisions on `x`: (input sample index, wave).
fn decisions(x: &[f64], fs: f64) -> Vec<(usize, ecg_detector::waves::Wave)> {
    let mut d = EcgDetector::new(fs, DetectorSettings::default());
    let mut out = Vec::new();
    for (i, v) in x.iter().enumerate() {
        out.extend(d.push(*v).into_iter().map(|w| (i, w)));
    }
    out
}

/// 60 s of HeartMotion's ECG (RR std 3 bpm): every R, T and P peak found
/// within 150 ms of the generator's truth (Se and +P at least 99.5 % for QRS,
/// 98 % for T, 95 % for P), scored from 2 s (learning) to 59 s.
#[test]
fn synthetic_ecg_waves_are_found_at_their_true_times() {
    let s = synthetic(1, 60.0, 3.0);
    let mut found: [Vec<Detection>; 3] = Default::default();
    for (i, w) in decisions(&s.ecg, s.fs) {
        let k = match w.kind {
            Kind::Qrs => 0,
            Kind::T => 1,
            Kind::P => 2,
        };
        found[k].push(Detection {
            peak: (w.peak * s.fs).round() as u64,
            decided: i as u64,
        });
    }
    let excluded = [(0, (2.0 * s.fs) as u64), ((59.0 * s.fs) as u64, u64::MAX)];
    for (k, name, floor) in [(0, "QRS", 0.995), (1, "T", 0.98), (2, "P", 0.95)] {
        found[k].sort_by_key(|d| d.peak);
        let r = armc_wfdb::score::score(&s.truth[k], &found[k], s.fs, 0.15, 0, &excluded);
        assert!(
            r.beats > 100 && r.se() >= floor && r.ppv() >= floor,
            "{name}: Se {} +P {} ({} beats)",
            r.se(),
            r.ppv(),
            r.beats
        );
    }
}

/// Causality: replacing every sample after index m by noise changes no
/// decision made at or before m.
#[test]
fn no_decision_depends_on_a_later_sample() {
    let s = synthetic(3, 30.0, 1.5);
    let all = decisions(&s.ecg, s.fs);
    assert!(all.len() > 150, "{} decisions", all.len());
    for m in [1000usize, 2345, 4000, 6001] {
        let mut y = s.ecg.clone();
        let mut state = 12345u64;
        for v in y.iter_mut().skip(m + 1) {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            *v = (state >> 11) as f64 / (1u64 << 53) as f64 - 0.5;
        }
        let changed = decisions(&y, s.fs);
        let upto =
            |d: &[(usize, ecg_detector::waves::Wave)]| -> Vec<(usize, ecg_detector::waves::Wave)> {
                d.iter().filter(|(i, _)| *i <= m).copied().collect()
            };
        assert_eq!(upto(&all), upto(&changed), "cut at sample {m}");
        assert_ne!(all, changed, "the noise changed nothing");
    }
}

/// Every decision comes at or after its wave's peak and within the wave
/// type's declared latency (QRS 0.4 s, T 0.45 s, P 0.7 s), on the synthetic
/// ECG and on MIT-BIH 119 and 203 (multiform PVCs).
#[test]
fn every_decision_is_within_its_declared_latency() {
    let mut inputs = vec![synthetic(2, 40.0, 3.0)]
        .into_iter()
        .map(|s| (s.ecg, s.fs))
        .collect::<Vec<_>>();
    if let Some(db) = database("mitdb-ds1") {
        for r in ["119", "203"] {
            let rec = armc_wfdb::Record::read(&db.join(format!("{r}.hea"))).unwrap();
            inputs.push((rec.physical(0), rec.header.fs));
        }
    }
    for (x, fs) in &inputs {
        for (i, w) in decisions(x, *fs) {
            assert_eq!(i as f64 / fs, w.decided);
            let lat = w.decided - w.peak;
            assert!(
                lat >= 0.0 && lat <= w.kind.max_latency(),
                "{:?} at {} s decided {lat} s later",
                w.kind,
                w.peak
            );
        }
    }
}

/// On the regular synthetic rhythm (120 bpm, RR std 1.5 bpm) the cycle
/// model stays regular after the first 10 s but for under 1 s in all, the
/// confidence ends above 0.9, and each wave's period is the generator's mean
/// RR of 0.5 s within 5 %.
#[test]
fn the_synthetic_rhythm_is_regular() {
    let s = synthetic(7, 40.0, 1.5);
    let mut d = EcgDetector::new(s.fs, DetectorSettings::default());
    let mut irregular = 0usize;
    for (i, v) in s.ecg.iter().enumerate() {
        d.push(*v);
        if i as f64 / s.fs > 10.0 && d.cycle().irregular() {
            irregular += 1;
        }
    }
    assert!(
        (irregular as f64) < s.fs,
        "irregular for {} s",
        irregular as f64 / s.fs
    );
    assert!(d.cycle().confidence() > 0.9, "{}", d.cycle().confidence());
    for kind in [Kind::Qrs, Kind::T, Kind::P] {
        let p = d.status(kind).period.period().expect("a period");
        assert!((p - 0.5).abs() < 0.025, "{kind:?} period {p}");
    }
    assert!((d.heart_period().unwrap() - 0.5).abs() < 0.025);
}

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("..")
        .canonicalize()
        .unwrap()
}

fn system() -> armc_master::SystemSpec {
    let fmu = root().join("dist/fmus/EcgDetector.fmu");
    assert!(
        fmu.is_file(),
        "{} is missing: run build-scripts/build-fmus first",
        fmu.display()
    );
    armc_master::load(&root().join("systems/ecg_bench.ssd")).unwrap()
}

/// The database directory, or None (with a message) when the data is absent.
fn database(name: &str) -> Option<PathBuf> {
    armc_wfdb::test_data(&root(), name)
}

fn out_dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("armc-ecg-test-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

fn options(db: &Path, records: &[&str], out: &Path) -> BenchOptions {
    BenchOptions {
        db: db.to_owned(),
        records: records.iter().map(|s| s.to_string()).collect(),
        out: out.to_owned(),
        waves: false,
        channel: None,
        channel2: None,
        annotator: None,
        jobs: 2,
        detections: None,
    }
}

/// The plain detector on a record's channel: (kind, peak sample, decision sample).
fn direct(hea: &Path, channel: &str) -> Vec<(Kind, u64, u64)> {
    let rec = armc_wfdb::Record::read(hea).unwrap();
    let fs = rec.header.fs;
    let mut d = EcgDetector::new(fs, DetectorSettings::default());
    let mut out = Vec::new();
    for (i, x) in rec
        .physical(rec.signal(channel).unwrap())
        .iter()
        .enumerate()
    {
        for w in d.push(*x) {
            out.push((w.kind, (w.peak * fs).round() as u64, i as u64));
        }
    }
    out
}

fn read_pairs(path: &Path) -> Vec<(u64, u64)> {
    std::fs::read_to_string(path)
        .unwrap()
        .lines()
        .map(|l| {
            let (a, b) = l.split_once(' ').unwrap();
            (a.parse().unwrap(), b.parse().unwrap())
        })
        .collect()
}

/// MIT-BIH 119 (1987 reference beats, 444 of them PVCs): through the master,
/// the FMU's QRS decisions are the plain detector's, sample for sample; each
/// comes within the declared 0.4 s; every reference beat is found once (the
/// score is counted against 119.atr: Se = +P = 100 %); the EC57 row scores
/// the reference beats from 5 min on.
#[test]
fn mitdb_119_through_the_master_equals_the_plain_detector() {
    let Some(db) = database("mitdb-ds1") else {
        return;
    };
    let out = out_dir("119");
    let report = ecg_bench::bench(&system(), &options(&db, &["119"], &out)).unwrap();
    let through_fmu = read_pairs(&out.join("119.txt"));
    let plain: Vec<(u64, u64)> = direct(&db.join("119.hea"), "0")
        .into_iter()
        .filter(|(k, _, _)| *k == Kind::Qrs)
        .map(|(_, p, d)| (p, d))
        .collect();
    assert_eq!(through_fmu, plain);
    for (p, d) in &through_fmu {
        assert!(
            *d >= *p && (d - p) as f64 <= 0.4 * 360.0,
            "{p} decided at {d}"
        );
    }
    let ann = armc_wfdb::read_annotations(&db.join("119.atr")).unwrap();
    let beats = armc_wfdb::score::reference_beats(&ann);
    assert_eq!(beats.len(), 1987);
    let r = &report.records[0];
    assert_eq!(
        (r.whole.beats, r.whole.tp, r.whole.fp, r.whole.fn_),
        (1987, 1987, 0, 0)
    );
    let after_5_min = beats.iter().filter(|b| **b >= 300 * 360).count() as u64;
    assert_eq!(r.ec57.as_ref().unwrap().beats, after_5_min);
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("score.json")).unwrap()).unwrap();
    assert_eq!(json["total_whole"]["tp"], 1987);
}

/// LUDB 1-5, lead ii, QRS, T and P: the FMU's decisions through the master
/// are the plain detector's, and the scores count the lead-ii annotations
/// (`N`, `t`, `p` peaks in the annotated stretch).
#[test]
fn ludb_waves_through_the_master_equal_the_plain_detector() {
    let Some(db) = database("ludb-1-100") else {
        return;
    };
    let out = out_dir("ludb");
    let records = ["1", "2", "3", "4", "5"];
    let mut o = options(&db, &records, &out);
    o.waves = true;
    let report = ecg_bench::bench(&system(), &o).unwrap();
    for r in &records {
        let text = std::fs::read_to_string(out.join(format!("{r}.waves.txt"))).unwrap();
        let mut through_fmu: Vec<(String, u64, u64)> = text
            .lines()
            .map(|l| {
                let f: Vec<&str> = l.split(' ').collect();
                (
                    f[0].to_owned(),
                    f[1].parse().unwrap(),
                    f[2].parse().unwrap(),
                )
            })
            .collect();
        let name = |k: Kind| match k {
            Kind::Qrs => "QRS",
            Kind::T => "T",
            Kind::P => "P",
        };
        let mut plain: Vec<(String, u64, u64)> = direct(&db.join(format!("{r}.hea")), "ii")
            .into_iter()
            .map(|(k, p, d)| (name(k).to_owned(), p, d))
            .collect();
        through_fmu.sort();
        plain.sort();
        assert_eq!(through_fmu, plain, "record {r}");
    }
    let mut refs = [0u64; 3];
    for r in &records {
        let ann = armc_wfdb::read_annotations(&db.join(format!("{r}.ii"))).unwrap();
        for (k, sym) in ["N", "t", "p"].iter().enumerate() {
            refs[k] += armc_wfdb::score::annotated(&ann, sym).len() as u64;
        }
    }
    assert_eq!(report.total_whole.beats, refs[0]);
    assert_eq!(report.total_waves[0].beats, refs[1]);
    assert_eq!(report.total_waves[1].beats, refs[2]);
}

/// The scorer on edited references of 119: every beat moved 10 samples late,
/// one removed, one spurious detection added 1 s after the last beat gives
/// TP = 1986, FP = 1, FN = 1, a median peak error of 10 / 360 s, and the
/// decision column's latency.
#[test]
fn the_scorer_counts_an_edited_reference_exactly() {
    let Some(db) = database("mitdb-ds1") else {
        return;
    };
    let ann = armc_wfdb::read_annotations(&db.join("119.atr")).unwrap();
    let beats = armc_wfdb::score::reference_beats(&ann);
    let dir = out_dir("edited");
    std::fs::create_dir_all(&dir).unwrap();
    let mut dets: Vec<Detection> = beats
        .iter()
        .map(|b| Detection {
            peak: b + 10,
            decided: b + 36,
        })
        .collect();
    dets.remove(1000);
    let last = *beats.last().unwrap();
    dets.push(Detection {
        peak: last + 360,
        decided: last + 400,
    });
    let text: String = dets
        .iter()
        .map(|d| format!("{} {}\n", d.peak, d.decided))
        .collect();
    std::fs::write(dir.join("119.txt"), text).unwrap();
    let mut o = options(&db, &["119"], &dir.join("score"));
    o.detections = Some(dir.clone());
    let report = ecg_bench::bench(&system(), &o).unwrap();
    let t = &report.total_whole;
    assert_eq!((t.beats, t.tp, t.fp, t.fn_), (1987, 1986, 1, 1));
    assert!((t.error_median_ms - 10_000.0 / 360.0).abs() < 1e-9);
    assert!((t.latency_median_ms - 36_000.0 / 360.0).abs() < 1e-9);
    assert!((t.der_percent - 200.0 / 1987.0).abs() < 1e-9);
}

/// A record that does not exist: the error names its header file.
#[test]
fn a_missing_record_is_named() {
    let Some(db) = database("mitdb-ds1") else {
        return;
    };
    let err = ecg_bench::bench(&system(), &options(&db, &["999"], &out_dir("missing")))
        .unwrap_err()
        .to_string();
    assert!(err.contains("999.hea"), "{err}");
}

/// Inconsistent period bounds: the FMU refuses them in initialisation and
/// the master reports the component, the call and the FMU's reason.
#[test]
fn inconsistent_period_bounds_are_refused() {
    let out = out_dir("bounds");
    let mut o = armc_master::RunOptions::new(&out);
    o.stop_time = Some(0.1);
    for (v, x) in [("periodMin", "1.5"), ("periodMax", "1.0")] {
        o.sets.push(armc_master::Assignment {
            component: "ecg".into(),
            variable: v.into(),
            value: x.into(),
        });
    }
    let outcome = armc_master::run(&system(), &o);
    let err = outcome.error.expect("refused").to_string();
    assert!(err.contains("ecg") && err.contains("periodMin"), "{err}");
}

/// Held-out evaluation (issue 16), 3-fold by record on LUDB 1-6 with
/// tThreshold ∈ {0.01, 0.5}: 0.5 of the QRS pair misses most T waves, so
/// every fold must choose 0.01 on its other folds, and the held-out totals
/// are then the shipped defaults'. Those equal the FMU's through the master
/// (`ecg-bench` without `--folds`): the search's plain detector scores what
/// the FMU detects.
#[test]
fn folds_choose_on_the_other_folds_and_score_what_the_fmu_detects() {
    let Some(db) = database("ludb-1-100") else {
        return;
    };
    let records = ["1", "2", "3", "4", "5", "6"];
    let out = out_dir("folds");
    let mut o = options(&db, &records, &out);
    o.waves = true;
    let grid = vec![armc_experiments::folds::parse_grid("tThreshold=0.01,0.5").unwrap()];
    let f = armc_experiments::folds::cross_validate(&o, 3, &grid).unwrap();
    assert_eq!(f.chosen, vec!["tThreshold=0.01"; 3], "{}", f.table);
    let fmu = ecg_bench::bench(&system(), &o).unwrap();
    for (k, (held, bench)) in f.held_out.iter().zip(&fmu.total_scores).enumerate() {
        assert_eq!(
            (held.beats, held.tp, held.fp, held.fn_),
            (bench.beats, bench.tp, bench.fp, bench.fn_),
            "wave {k}"
        );
    }
    // The absurd point is worse, so the search had something to choose.
    let bad = armc_experiments::folds::cross_validate(
        &o,
        3,
        &[armc_experiments::folds::parse_grid("tThreshold=0.5").unwrap()],
    )
    .unwrap();
    assert!(
        bad.held_out[1].fn_ > f.held_out[1].fn_ + 10,
        "{}",
        bad.table
    );
    assert!(std::fs::read_to_string(out.join("folds.md")).is_ok());
    assert!(armc_experiments::folds::cross_validate(&o, 7, &grid).is_err());
}

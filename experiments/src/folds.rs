//! `ecg-bench --folds K`: held-out accuracy of the EcgDetector (issue 16).
//!
//! The records of the database are split by record into K folds, record j
//! (in the bench's sorted order) into fold j mod K. The detector's free
//! parameters are searched over a grid (the Cartesian product of `--grid
//! NAME=v1,v2,...`; by default [`default_grid`], whose first point is the
//! shipped defaults): for each fold, the grid point with the fewest errors on
//! the other K − 1 folds is chosen (QRS: false plus missed beats; with
//! `--waves`: false plus missed T and P peaks; ties to the earlier point),
//! and that point is scored on the held-out fold. The held-out totals are
//! the sums over the K held-out folds; the in-sample rows score the shipped
//! defaults and the best grid point on every record.
//!
//! The search runs the detector itself (`ecg_detector::detector`, the code the
//! FMU steps, one sample per call; the `ecg_detector` tests hold the FMU's
//! detections to it), not the FMU through the master: every grid point costs
//! one pass over the database, so each record's scores are computed once per
//! point and reused by every fold.

use std::fmt::Write as _;

use armc_master::MasterError;
use armc_master::parallel;
use armc_wfdb::score::{Detection, Score};
use ecg_detector::detector::{DetectorSettings, EcgDetector};
use ecg_detector::waves::Kind;

use crate::ecg_bench::{self, BenchOptions};

/// The grid searched when none is given: around each shipped default (first).
pub fn default_grid(waves: bool) -> Vec<(String, Vec<f64>)> {
    let g: &[(&str, &[f64])] = if waves {
        &[
            ("tThreshold", &[0.01, 0.005, 0.02, 0.04]),
            ("pThreshold", &[0.015, 0.008, 0.03, 0.06]),
            ("prTolerance", &[0.05, 0.03, 0.08]),
        ]
    } else {
        &[
            ("qrsThreshold", &[0.12, 0.08, 0.16, 0.2]),
            ("adaptation", &[0.3, 0.15, 0.5]),
            ("refractoryPeriod", &[0.22, 0.2, 0.25]),
        ]
    };
    g.iter().map(|(n, v)| (n.to_string(), v.to_vec())).collect()
}

/// Parses `NAME=v1,v2,...`.
pub fn parse_grid(text: &str) -> Result<(String, Vec<f64>), String> {
    let (name, values) = text
        .split_once('=')
        .ok_or_else(|| format!("--grid {text}: not NAME=v1,v2,..."))?;
    let v = values
        .split(',')
        .map(|x| {
            x.trim()
                .parse::<f64>()
                .map_err(|_| format!("--grid {text}: '{x}' is not a number"))
        })
        .collect::<Result<Vec<f64>, String>>()?;
    DetectorSettings::default().set(name, v[0])?;
    Ok((name.to_owned(), v))
}

/// Every point of the grid, as settings and a label.
fn points(grid: &[(String, Vec<f64>)]) -> Result<Vec<(DetectorSettings, String)>, String> {
    let mut out = vec![(DetectorSettings::default(), String::new())];
    for (name, values) in grid {
        let mut next = Vec::new();
        for (s, label) in &out {
            for &v in values {
                let mut s2 = *s;
                s2.set(name, v)?;
                let sep = if label.is_empty() { "" } else { " " };
                next.push((s2, format!("{label}{sep}{name}={v}")));
            }
        }
        out = next;
    }
    Ok(out)
}

/// One record in memory.
struct Loaded {
    name: String,
    fs: f64,
    samples: Vec<f64>,
    /// The second lead's, with `--channel2`.
    second: Option<Vec<f64>>,
}

fn load(o: &BenchOptions, record: &str) -> Result<Loaded, MasterError> {
    let hea = o.db.join(format!("{record}.hea"));
    let rec = armc_wfdb::Record::read(&hea).map_err(|e| MasterError::system(e.to_string()))?;
    let read = |ch: &str| -> Result<Vec<f64>, MasterError> {
        let signal = rec
            .signal(ch)
            .map_err(|e| MasterError::system(format!("record {record}: {e}")))?;
        Ok(rec.physical(signal))
    };
    Ok(Loaded {
        name: record.to_owned(),
        fs: rec.header.fs,
        samples: read(&o.channel())?,
        second: o.channel2.as_deref().map(read).transpose()?,
    })
}

/// The detector over a record: detections per wave type, in samples.
fn detect(r: &Loaded, s: DetectorSettings) -> [Vec<Detection>; 3] {
    let s = DetectorSettings {
        two_leads: r.second.is_some(),
        ..s
    };
    let mut d = EcgDetector::new(r.fs, s);
    let mut found: [Vec<Detection>; 3] = Default::default();
    let sample = |t: f64| (t * r.fs).round().max(0.0) as u64;
    for (i, x) in r.samples.iter().enumerate() {
        let x2 = r.second.as_ref().map_or(0.0, |v| v[i]);
        for w in d.push_two(*x, x2) {
            let k = match w.kind {
                Kind::Qrs => 0,
                Kind::T => 1,
                Kind::P => 2,
            };
            found[k].push(Detection {
                peak: sample(w.peak),
                decided: sample(w.decided),
            });
        }
    }
    found
}

/// The scores that count for the objective and the tables: QRS over whole
/// records, or with waves QRS, T and P.
fn counted(o: &BenchOptions, scores: &[Score]) -> Vec<Score> {
    if o.waves {
        scores[..3].to_vec()
    } else {
        scores[..1].to_vec()
    }
}

/// Errors (false plus missed) of the scored waves: QRS, or T and P.
fn errors(o: &BenchOptions, s: &[Score]) -> u64 {
    let used = if o.waves { &s[1..3] } else { &s[..1] };
    used.iter().map(|x| x.fp + x.fn_).sum()
}

fn total(o: &BenchOptions, per_record: &[Vec<Score>], records: &[usize]) -> Vec<Score> {
    let n = if o.waves { 3 } else { 1 };
    let mut t = vec![Score::default(); n];
    for &r in records {
        for (acc, s) in t.iter_mut().zip(&per_record[r]) {
            acc.add(s);
        }
    }
    t
}

/// A table row's cells: counts, Se, +P, DER, peak error mean ± SD, median latency.
fn cells(s: &Score) -> String {
    let (mean, sd) = s.error_mean_sd();
    format!(
        "{} | {} | {} | {} | {:.2} | {:.2} | {:.2} | {:.1} ± {:.1} | {:.0}",
        s.beats,
        s.tp,
        s.fp,
        s.fn_,
        100.0 * s.se(),
        100.0 * s.ppv(),
        100.0 * s.der(),
        1000.0 * mean,
        1000.0 * sd,
        1000.0 * s.latency_quantile(0.5)
    )
}

/// What a cross-validation found.
#[derive(Clone, Debug)]
pub struct Folds {
    /// The tables, as written to `OUT/folds.md`.
    pub table: String,
    /// The grid point chosen for each fold (its label).
    pub chosen: Vec<String>,
    /// Held-out totals: QRS, or with waves QRS, T and P.
    pub held_out: Vec<Score>,
    /// In-sample totals of the shipped defaults.
    pub defaults: Vec<Score>,
}

/// Runs the cross-validation; writes its tables to `OUT/folds.md`.
pub fn cross_validate(
    o: &BenchOptions,
    k: usize,
    grid: &[(String, Vec<f64>)],
) -> Result<Folds, MasterError> {
    let sys = |e: String| MasterError::system(e);
    let records = if o.records.is_empty() {
        ecg_bench::list_records(&o.db)?
    } else {
        o.records.clone()
    };
    if k < 2 || k > records.len() {
        return Err(sys(format!(
            "--folds {k}: need 2 to {} folds for {} records",
            records.len(),
            records.len()
        )));
    }
    let pts = points(grid).map_err(sys)?;
    let loaded = parallel::map(records.len(), o.jobs, |i| load(o, &records[i]))
        .into_iter()
        .collect::<Result<Vec<Loaded>, MasterError>>()?;
    // scores[p][r]: grid point p on record r.
    let mut scores: Vec<Vec<Vec<Score>>> = Vec::with_capacity(pts.len());
    for (p, (settings, label)) in pts.iter().enumerate() {
        let per = parallel::map(loaded.len(), o.jobs, |r| {
            let rec = &loaded[r];
            let found = detect(rec, *settings);
            let result = ecg_bench::score_record(o, &rec.name, rec.fs, rec.samples.len(), found)?;
            Ok::<Vec<Score>, MasterError>(counted(o, &result.scores))
        })
        .into_iter()
        .collect::<Result<Vec<_>, _>>()?;
        scores.push(per);
        eprintln!(
            "ecg-bench --folds: grid point {}/{}: {label}",
            p + 1,
            pts.len()
        );
    }
    let fold_of = |r: usize| r % k;
    let mut out = String::new();
    let _ = writeln!(
        out,
        "{k}-fold cross-validation by record on {} ({} records, record j in fold j mod {k}); \
         grid of {} points: {}\n",
        o.db.display(),
        records.len(),
        pts.len(),
        grid.iter()
            .map(|(n, v)| format!(
                "{n} ∈ {{{}}}",
                v.iter().map(f64::to_string).collect::<Vec<_>>().join(", ")
            ))
            .collect::<Vec<_>>()
            .join(", ")
    );
    let _ = writeln!(
        out,
        "| fold | held-out records | chosen on the other folds | training errors | held-out errors |"
    );
    let _ = writeln!(out, "|---|---|---|---|---|");
    let mut held_out_per_record: Vec<Vec<Score>> = vec![Vec::new(); records.len()];
    let mut chosen = Vec::new();
    for f in 0..k {
        let train: Vec<usize> = (0..records.len()).filter(|r| fold_of(*r) != f).collect();
        let test: Vec<usize> = (0..records.len()).filter(|r| fold_of(*r) == f).collect();
        let best = (0..pts.len())
            .min_by_key(|&p| (errors(o, &total(o, &scores[p], &train)), p))
            .expect("a grid point");
        for &r in &test {
            held_out_per_record[r] = scores[best][r].clone();
        }
        chosen.push(pts[best].1.clone());
        let names: Vec<&str> = test.iter().map(|r| records[*r].as_str()).collect();
        let _ = writeln!(
            out,
            "| {} | {} | {} | {} | {} |",
            f + 1,
            names.join(" "),
            pts[best].1,
            errors(o, &total(o, &scores[best], &train)),
            errors(o, &total(o, &scores[best], &test)),
        );
    }
    let all: Vec<usize> = (0..records.len()).collect();
    let held_out = total(o, &held_out_per_record, &all);
    let defaults = total(o, &scores[0], &all);
    let best_all = (0..pts.len())
        .min_by_key(|&p| (errors(o, &total(o, &scores[p], &all)), p))
        .expect("a grid point");
    let in_sample_best = total(o, &scores[best_all], &all);
    let names = if o.waves {
        vec!["QRS", "T", "P"]
    } else {
        vec!["QRS"]
    };
    let _ = writeln!(out);
    let _ = writeln!(
        out,
        "| evaluation | wave | refs | TP | FP | FN | Se % | +P % | DER % | peak error (ms) | median latency (ms) |"
    );
    let _ = writeln!(out, "|---|---|---|---|---|---|---|---|---|---|---|");
    for (what, t) in [
        (
            "held-out (each fold tuned on the others)".to_string(),
            &held_out,
        ),
        ("in-sample: the shipped defaults".to_string(), &defaults),
        (
            format!(
                "in-sample: the best grid point on all records ({})",
                pts[best_all].1
            ),
            &in_sample_best,
        ),
    ] {
        for (n, s) in names.iter().zip(t.iter()) {
            let _ = writeln!(out, "| {what} | {n} | {} |", cells(s));
        }
    }
    std::fs::create_dir_all(&o.out)
        .map_err(|e| MasterError::system(format!("{}: {e}", o.out.display())))?;
    let path = o.out.join("folds.md");
    std::fs::write(&path, &out)
        .map_err(|e| MasterError::system(format!("{}: {e}", path.display())))?;
    Ok(Folds {
        table: out,
        chosen,
        held_out,
        defaults,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_grid_is_the_cartesian_product_with_the_defaults_first() {
        let g = vec![
            ("qrsThreshold".to_string(), vec![0.12, 0.2]),
            ("adaptation".to_string(), vec![0.3, 0.1, 0.5]),
        ];
        let p = points(&g).unwrap();
        assert_eq!(p.len(), 6);
        assert_eq!(p[0].0, DetectorSettings::default());
        assert_eq!(p[0].1, "qrsThreshold=0.12 adaptation=0.3");
        assert_eq!(p[5].1, "qrsThreshold=0.2 adaptation=0.5");
        assert_eq!(p[5].0.qrs.threshold, 0.2);
        assert_eq!(p[5].0.qrs.adapt, 0.5);
        for (_, v) in default_grid(false).iter().chain(&default_grid(true)) {
            assert!(!v.is_empty());
        }
        assert_eq!(
            points(&default_grid(false)).unwrap()[0].0,
            DetectorSettings::default()
        );
        assert_eq!(
            points(&default_grid(true)).unwrap()[0].0,
            DetectorSettings::default()
        );
        assert!(parse_grid("nope=1").unwrap_err().contains("not a tunable"));
        assert!(
            parse_grid("qrsThreshold=0.1,x")
                .unwrap_err()
                .contains("'x'")
        );
    }
}

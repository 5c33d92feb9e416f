//! `OUT/index.html` of `ecg-bench`: the tables, and for the records with the
//! most false and missed beats, ten seconds of the ECG around the first
//! error with the reference beats and the detections marked.

use std::path::PathBuf;

use armc_master::MasterError;
use armc_master::plot::Figure;

use crate::ecg_bench::{BenchOptions, Report, tables};
use crate::report::{Section, figure_title, index_html, relative, write_index};

/// How many of the worst records are drawn.
const WORST: usize = 3;

/// The first sample where `reference` and `detections` (both sorted) do not
/// match one to one within `window` samples: a missed or a false beat.
fn first_error(reference: &[u64], detections: &[u64], window: u64) -> Option<u64> {
    let (mut i, mut j) = (0, 0);
    while i < reference.len() && j < detections.len() {
        let (r, d) = (reference[i], detections[j]);
        if r.abs_diff(d) <= window {
            i += 1;
            j += 1;
        } else {
            return Some(r.min(d));
        }
    }
    reference.get(i).or(detections.get(j)).copied()
}

/// Draws the worst records and writes the page; returns its path.
pub fn write(o: &BenchOptions, report: &Report, command: &str) -> Result<PathBuf, MasterError> {
    let fail = |e: String| MasterError::system(e);
    let mut worst: Vec<_> = report
        .records
        .iter()
        .filter(|r| r.whole.fp + r.whole.fn_ > 0)
        .collect();
    worst.sort_by_key(|r| std::cmp::Reverse(r.whole.fp + r.whole.fn_));
    let dir = o.out.join("figures");
    std::fs::create_dir_all(&dir).map_err(|e| fail(format!("{}: {e}", dir.display())))?;
    let mut sections = Vec::new();
    for r in worst.into_iter().take(WORST) {
        let rec = armc_wfdb::Record::read(&o.db.join(format!("{}.hea", r.record)))
            .map_err(|e| fail(e.to_string()))?;
        let ch = rec.signal(&o.channel()).map_err(|e| fail(e.to_string()))?;
        let ecg = rec.physical(ch);
        let ann =
            armc_wfdb::read_annotations(&o.db.join(format!("{}.{}", r.record, o.annotator())))
                .map_err(|e| fail(e.to_string()))?;
        let reference = armc_wfdb::score::reference_beats(&ann);
        let mut found: Vec<u64> = r.detections[0].iter().map(|d| d.peak).collect();
        found.sort_unstable();
        let fs = r.fs;
        let window = (crate::ecg_bench::WINDOW_S * fs).round() as u64;
        // After the detector's first 10 s, in which it learns the record.
        let learnt = (10.0 * fs) as u64;
        let after = |v: &[u64]| {
            v.iter()
                .copied()
                .filter(|k| *k >= learnt)
                .collect::<Vec<_>>()
        };
        let at = first_error(&after(&reference), &after(&found), window).unwrap_or(learnt);
        let from = at.saturating_sub((5.0 * fs) as u64);
        let to = (from + (10.0 * fs) as u64).min(ecg.len() as u64);
        let t = |k: u64| k as f64 / fs;
        let line: Vec<(f64, f64)> = (from..to).map(|k| (t(k), ecg[k as usize])).collect();
        let marks = |v: &[u64]| -> Vec<(f64, f64)> {
            v.iter()
                .filter(|k| (from..to).contains(k))
                .map(|&k| (t(k), ecg[k as usize]))
                .collect()
        };
        let fig = Figure {
            title: format!(
                "record {}: ECG (channel {}) with the reference beats and our detections, {:.1}-{:.1} s",
                r.record,
                o.channel(),
                t(from),
                t(to)
            ),
            x_label: "time (s)".into(),
            y_label: "ECG (mV)".into(),
            legend: vec![
                "ECG (mV)".into(),
                "reference beat (annotation)".into(),
                "our detection (estimated R peak)".into(),
            ],
            caption: format!(
                "ecg-bench, {}; around the first false or missed beat after 10 s, at {:.2} s; the record has {} false and {} missed",
                o.db.display(),
                t(at),
                r.whole.fp,
                r.whole.fn_
            ),
        };
        let png = dir.join(format!("{}.png", r.record));
        crate::charts::signal_with_marks(&png, &fig, &line, &[marks(&reference), marks(&found)])
            .map_err(fail)?;
        let rel = relative(&png, &o.out);
        sections.push(Section {
            title: format!(
                "record {}: {} false, {} missed (DER {:.2} %)",
                r.record, r.whole.fp, r.whole.fn_, r.whole.der_percent
            ),
            system: None,
            figures: vec![(rel, figure_title(&png))],
        });
    }
    let html = index_html(
        "armc-experiments ecg-bench",
        command,
        &tables(report, o.waves),
        &sections,
    );
    write_index(&o.out, &html).map_err(fail)
}

#[cfg(test)]
mod tests {
    use super::first_error;

    /// One to one within the window; the first unmatched beat either way.
    #[test]
    fn the_first_error_is_the_first_unmatched_beat() {
        assert_eq!(first_error(&[100, 200, 300], &[102, 199, 301], 5), None);
        assert_eq!(first_error(&[100, 200, 300], &[102, 301], 5), Some(200));
        assert_eq!(first_error(&[100, 300], &[102, 250, 301], 5), Some(250));
        assert_eq!(first_error(&[100], &[101, 400], 5), Some(400));
    }
}

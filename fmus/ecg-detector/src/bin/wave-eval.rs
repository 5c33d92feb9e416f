//! `wave-eval DIR [RECORD...]`: runs the QRS, T and P detection directly (no
//! FMU) on lead ii of LUDB records (default 1…100) and scores each wave type
//! against the lead-ii annotations (peaks `N`, `t`, `p`; 150 ms window, one
//! to one, outside the annotated stretch nothing counts): Se, +P, and the mean
//! and SD of the peak-time error. A development tool for the detector.

use std::path::PathBuf;
use std::process::ExitCode;

use ecg_detector::qrs::Settings;
use ecg_detector::score::{Detection, Score, score};
use ecg_detector::waves::{Kind, WaveDetector, WaveSettings};

fn run() -> Result<(), String> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let dir = PathBuf::from(args.first().ok_or("usage: wave-eval DIR [RECORD...]")?);
    let records: Vec<String> = if args.len() > 1 {
        args[1..].to_vec()
    } else {
        (1..=100).map(|k| k.to_string()).collect()
    };
    let kinds = [
        (Kind::Qrs, "N", "QRS"),
        (Kind::T, "t", "T"),
        (Kind::P, "p", "P"),
    ];
    let mut totals = vec![Score::default(); 3];
    for r in &records {
        let rec =
            armc_wfdb::Record::read(&dir.join(format!("{r}.hea"))).map_err(|e| e.to_string())?;
        let fs = rec.header.fs;
        let lead = rec.signal("ii").map_err(|e| e.to_string())?;
        let ann =
            armc_wfdb::read_annotations(&dir.join(format!("{r}.ii"))).map_err(|e| e.to_string())?;
        let mut det = WaveDetector::new(fs, Settings::default(), WaveSettings::default());
        let mut found: Vec<Vec<Detection>> = vec![Vec::new(); 3];
        for (i, x) in rec.physical(lead).iter().enumerate() {
            for w in det.push(*x) {
                let k = kinds
                    .iter()
                    .position(|(kind, _, _)| *kind == w.kind)
                    .expect("three kinds");
                found[k].push(Detection {
                    peak: (w.peak * fs).round().max(0.0) as u64,
                    decided: i as u64,
                });
            }
        }
        // Only the annotated stretch is scored.
        let (first, last) = (
            ann.first().map_or(0, |a| a.sample),
            ann.last().map_or(0, |a| a.sample),
        );
        let margin = (0.15 * fs) as u64;
        let excluded = [
            (0, first.saturating_sub(margin + 1)),
            (last + margin + 1, u64::MAX),
        ];
        for (k, (_, symbol, _)) in kinds.iter().enumerate() {
            let reference: Vec<u64> = ann
                .iter()
                .filter(|a| a.symbol() == *symbol)
                .map(|a| a.sample)
                .collect();
            found[k].sort_by_key(|d| d.peak);
            totals[k].add(&score(&reference, &found[k], fs, 0.15, 0, &excluded));
        }
    }
    println!(
        "{:>5} {:>6} {:>6} {:>5} {:>5} {:>8} {:>8} {:>11} {:>9}",
        "wave", "refs", "TP", "FP", "FN", "Se %", "+P %", "error ms", "SD ms"
    );
    for ((_, _, name), s) in kinds.iter().zip(&totals) {
        let (mean, sd) = s.error_mean_sd();
        println!(
            "{:>5} {:>6} {:>6} {:>5} {:>5} {:>8.2} {:>8.2} {:>11.1} {:>9.1}",
            name,
            s.beats,
            s.tp,
            s.fp,
            s.fn_,
            100.0 * s.se(),
            100.0 * s.ppv(),
            1000.0 * mean,
            1000.0 * sd
        );
    }
    Ok(())
}

fn main() -> ExitCode {
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("wave-eval: {e}");
            ExitCode::FAILURE
        }
    }
}

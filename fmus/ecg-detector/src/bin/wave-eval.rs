//! `wave-eval [--per-record] DIR [RECORD...]`: runs the QRS, T and P detection directly (no
//! FMU) on lead ii of LUDB records (default 1…100) and scores each wave type
//! against the lead-ii annotations (peaks `N`, `t`, `p`; 150 ms window, one
//! to one; outside the annotated stretch only a match counts): Se, +P, and the mean
//! and SD of the peak-time error. A development tool for the detector.

use std::path::PathBuf;
use std::process::ExitCode;

use armc_wfdb::score::{self, Detection, Score};
use ecg_detector::qrs::Settings;
use ecg_detector::waves::{Kind, WaveDetector, WaveSettings};

fn run() -> Result<(), String> {
    let mut args: Vec<String> = std::env::args().skip(1).collect();
    let per_record = args.first().is_some_and(|a| a == "--per-record");
    if per_record {
        args.remove(0);
    }
    let dir = PathBuf::from(
        args.first()
            .ok_or("usage: wave-eval [--per-record] DIR [RECORD...]")?,
    );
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
        // Outside the annotated stretch only matches count.
        let span = score::annotated_span(&ann);
        for (k, (_, symbol, _)) in kinds.iter().enumerate() {
            let reference = score::annotated(&ann, symbol);
            found[k].sort_by_key(|d| d.peak);
            let s = score::score_in_span(&reference, &found[k], fs, 0.15, span);
            if per_record && k > 0 {
                println!("{}", score::wave_row(&format!("{r}:{}", kinds[k].2), &s));
            }
            totals[k].add(&s);
        }
    }
    println!("{}", score::wave_header());
    for ((_, _, name), s) in kinds.iter().zip(&totals) {
        println!("{}", score::wave_row(name, s));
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

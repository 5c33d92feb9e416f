//! `wave-eval DIR [RECORD...]`: runs the QRS, T and P detection directly (no
//! FMU) on lead ii of LUDB records (default 1…100) and scores each wave type
//! against the lead-ii annotations (peaks `N`, `t`, `p`; 150 ms window, one
//! to one, outside the annotated stretch nothing counts): Se, +P, and the mean
//! and SD of the peak-time error. A development tool for the detector.

use std::path::PathBuf;
use std::process::ExitCode;

use armc_wfdb::score::{self, Detection, Score};
use ecg_detector::qrs::Settings;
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
        let excluded = score::outside_annotations(&ann, fs, 0.15);
        for (k, (_, symbol, _)) in kinds.iter().enumerate() {
            let reference = score::annotated(&ann, symbol);
            found[k].sort_by_key(|d| d.peak);
            totals[k].add(&score::score(&reference, &found[k], fs, 0.15, 0, &excluded));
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

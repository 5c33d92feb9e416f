//! `qrs-eval DIR [RECORD...]`: runs the QRS detector directly (no FMU) on
//! channel 0 of each record of DIR (default: the 22 DS1 records) and prints
//! the beat-by-beat score of whole records (150 ms window, ventricular
//! flutter episodes excluded as bxb does); with QRS_EVAL_OUT=DIR it also
//! writes DIR/<record>.txt as `armc ecg-bench` does. A development
//! tool for the detector; the benchmark of issue 5 runs the FMU through the
//! master.

use std::path::PathBuf;
use std::process::ExitCode;

use armc_wfdb::score::{self, Detection, Score};
use ecg_detector::qrs::{QrsDetector, Settings};

const DS1: [&str; 22] = [
    "101", "106", "108", "109", "112", "114", "115", "116", "118", "119", "122", "124", "201",
    "203", "205", "207", "208", "209", "215", "220", "223", "230",
];

fn run() -> Result<(), String> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let dir = PathBuf::from(args.first().ok_or("usage: qrs-eval DIR [RECORD...]")?);
    let records: Vec<String> = if args.len() > 1 {
        args[1..].to_vec()
    } else {
        DS1.iter().map(|s| s.to_string()).collect()
    };
    let mut total = Score::default();
    println!("{}", score::beat_header());
    for r in &records {
        let rec =
            armc_wfdb::Record::read(&dir.join(format!("{r}.hea"))).map_err(|e| e.to_string())?;
        let fs = rec.header.fs;
        let ann = armc_wfdb::read_annotations(&dir.join(format!("{r}.atr")))
            .map_err(|e| e.to_string())?;
        let reference = score::reference_beats(&ann);
        let mut det = QrsDetector::new(fs, Settings::default());
        let mut found = Vec::new();
        for (i, x) in rec.physical(0).iter().enumerate() {
            if let Some(q) = det.push(*x) {
                found.push(Detection {
                    peak: (q.peak * fs).round().max(0.0) as u64,
                    decided: i as u64,
                });
            }
        }
        if let Some(dir) = std::env::var_os("QRS_EVAL_OUT") {
            // The detections as `armc ecg-bench` writes them, for inspection.
            let text: String = found
                .iter()
                .map(|d| format!("{} {}\n", d.peak, d.decided))
                .collect();
            let path = PathBuf::from(dir).join(format!("{r}.txt"));
            std::fs::write(&path, text).map_err(|e| format!("{}: {e}", path.display()))?;
        }
        let marks: Vec<(u64, &str)> = ann.iter().map(|a| (a.sample, a.symbol())).collect();
        let s = score::score(
            &reference,
            &found,
            fs,
            0.15,
            0,
            &score::flutter_episodes(&marks),
        );
        println!("{}", score::beat_row(r, &s));
        total.add(&s);
    }
    println!("{}", score::beat_row("total", &total));
    Ok(())
}

fn main() -> ExitCode {
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("qrs-eval: {e}");
            ExitCode::FAILURE
        }
    }
}

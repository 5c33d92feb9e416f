//! `fmu-cycles [--cycles N] [MODEL ...]`: N instance life cycles of each
//! packaged FMU (default: all of dist/fmus, 10,000 each) through the raw C
//! ABI, for leak checks under valgrind or LeakSanitizer (`armc_tests::cycles`),
//! with the process's resident memory after the first tenth and at the end.

use std::process::ExitCode;
use std::time::Instant;

fn main() -> ExitCode {
    let mut args = std::env::args().skip(1);
    let (mut n, mut models) = (10_000u64, Vec::new());
    while let Some(a) = args.next() {
        match a.as_str() {
            "--cycles" => match args.next().and_then(|v| v.parse().ok()) {
                Some(v) => n = v,
                None => {
                    eprintln!("fmu-cycles: --cycles needs a whole number");
                    return ExitCode::from(2);
                }
            },
            m if !m.starts_with("--") => models.push(m.to_owned()),
            m => {
                eprintln!("fmu-cycles: unknown option {m}");
                return ExitCode::from(2);
            }
        }
    }
    if models.is_empty() {
        models = armc_tests::fuzz::packaged_models();
    }
    for m in &models {
        let start = Instant::now();
        // Resident memory after the first tenth (the allocator's pools and
        // lazy tables in place) and at the end: a leak grows with the cycles.
        let warm = (n / 10).max(1).min(n);
        let run = |k: u64| armc_tests::cycles::cycles(m, k);
        let rss = armc_tests::cycles::resident_kib;
        let result = run(warm).and_then(|()| {
            let before = rss();
            run(n - warm).map(|()| (before, rss()))
        });
        match result {
            Ok((Some(before), Some(after))) => println!(
                "{m}: {n} cycles in {:.2} s; resident memory {before} KiB after {warm}, {after} KiB at the end ({:+.1} B a cycle)",
                start.elapsed().as_secs_f64(),
                (after as f64 - before as f64) * 1024.0 / (n - warm).max(1) as f64
            ),
            Ok(_) => println!("{m}: {n} cycles in {:.2} s", start.elapsed().as_secs_f64()),
            Err(e) => {
                eprintln!("fmu-cycles: {e}");
                return ExitCode::FAILURE;
            }
        }
    }
    ExitCode::SUCCESS
}

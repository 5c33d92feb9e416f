//! `heart-stats RESULTS.csv [--component NAME]`: the statistics table of
//! Bebek (2008) section 2.2 (target, measured, ratio) for a HeartMotion run
//! recorded by `armc run` (columns NAME.positionX…, NAME.breathingX…,
//! NAME.heartbeatX…, NAME.lastRTime; NAME defaults to `heart`). Exit code 1 if
//! a row is off its target by more than 10 %.

use std::process::ExitCode;

use heart_motion::stats;

fn run() -> Result<bool, String> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let (mut path, mut comp) = (None, "heart".to_owned());
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--component" => comp = it.next().ok_or("--component needs a name")?.clone(),
            s if !s.starts_with("--") => path = Some(s.to_owned()),
            s => return Err(format!("unknown option {s}")),
        }
    }
    let path = path.ok_or("usage: heart-stats RESULTS.csv [--component NAME]")?;
    let text = std::fs::read_to_string(&path).map_err(|e| format!("{path}: {e}"))?;
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap_or("").split(',').collect();
    let col = |n: &str| {
        let name = if n == "time" {
            n.to_owned()
        } else {
            format!("{comp}.{n}")
        };
        header
            .iter()
            .position(|h| *h == name)
            .ok_or_else(|| format!("{path}: no column {name}"))
    };
    let names = [
        "time",
        "positionX",
        "positionY",
        "positionZ",
        "breathingX",
        "breathingY",
        "breathingZ",
        "heartbeatX",
        "heartbeatY",
        "heartbeatZ",
        "lastRTime",
    ];
    let idx: Vec<usize> = names.iter().map(|n| col(n)).collect::<Result<_, _>>()?;
    let mut rows: Vec<Vec<f64>> = Vec::new();
    for (n, l) in lines.enumerate() {
        let f: Vec<&str> = l.split(',').collect();
        rows.push(
            idx.iter()
                .map(|i| {
                    f.get(*i)
                        .and_then(|s| s.parse::<f64>().ok())
                        .ok_or_else(|| format!("{path}: line {}: not a number", n + 2))
                })
                .collect::<Result<_, _>>()?,
        );
    }
    if rows.len() < 3 {
        return Err(format!("{path}: too few rows"));
    }
    let fs = 1.0 / (rows[1][0] - rows[0][0]);
    let v3 =
        |o: usize| -> Vec<[f64; 3]> { rows.iter().map(|r| [r[o], r[o + 1], r[o + 2]]).collect() };
    let mut r_times: Vec<f64> = rows.iter().map(|r| r[10]).filter(|t| *t >= 0.0).collect();
    r_times.dedup();
    let table = stats::table(fs, &v3(1), &v3(4), &v3(7), &r_times);
    print!("{}", stats::format(&table));
    Ok(table.iter().all(|r| (r.ratio() - 1.0).abs() <= 0.10))
}

fn main() -> ExitCode {
    match run() {
        Ok(true) => ExitCode::SUCCESS,
        Ok(false) => {
            eprintln!("heart-stats: a statistic is more than 10 % off its target");
            ExitCode::FAILURE
        }
        Err(e) => {
            eprintln!("heart-stats: {e}");
            ExitCode::from(2)
        }
    }
}

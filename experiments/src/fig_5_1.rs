//! The Fig 5.1 grid: the error correction order p of (4.2), 2..9, against the
//! horizon T, 10..90 samples; one run per cell, `sweep.csv` and the heat map
//! `sweep.png`. Shared by `predict-bench --sweep` and `closed-loop --sweep`.

use std::fmt::Write as _;
use std::path::Path;

use armc_master::parallel;

use crate::heatmap;

/// The grid's longest horizon T (samples).
pub const LONGEST_HORIZON: usize = 90;

/// Runs `run(p, T)` for every cell (`jobs` in parallel); it returns the RMS
/// error (mm) followed by one value per `extra` column. Writes
/// `out/sweep.csv` (`p,T,rms_mm,<extra>,error`) and `out/sweep.png` titled
/// `title` and captioned `caption` (with its description, `sweep.json`),
/// prints the best cell (with `note` after its error) and returns how many
/// runs failed.
#[allow(clippy::too_many_arguments)]
pub fn sweep(
    out: &Path,
    jobs: usize,
    title: &str,
    caption: &str,
    extra: &[&str],
    note: &str,
    run: impl Fn(usize, usize) -> Result<Vec<f64>, String> + Sync,
) -> Result<usize, String> {
    let ps: Vec<usize> = (2..=9).collect();
    let ts: Vec<usize> = (10..=LONGEST_HORIZON).step_by(10).collect();
    let grid: Vec<(usize, usize)> = ps
        .iter()
        .flat_map(|&p| ts.iter().map(move |&t| (p, t)))
        .collect();
    let scores = parallel::map(grid.len(), jobs, |i| run(grid[i].0, grid[i].1));
    let mut csv = String::from("p,T,rms_mm,");
    for c in extra {
        let _ = write!(csv, "{c},");
    }
    csv.push_str("error\n");
    let mut z = vec![vec![f64::NAN; ts.len()]; ps.len()];
    let mut best: Option<(f64, usize, usize)> = None;
    for (i, &(p, t)) in grid.iter().enumerate() {
        match &scores[i] {
            Ok(v) => {
                let _ = write!(csv, "{p},{t},");
                for x in v {
                    let _ = write!(csv, "{x},");
                }
                csv.push('\n');
                z[p - 2][t / 10 - 1] = v[0];
                if best.is_none_or(|b| v[0] < b.0) {
                    best = Some((v[0], p, t));
                }
            }
            Err(e) => {
                let _ = write!(csv, "{p},{t},");
                for _ in 0..=extra.len() {
                    csv.push(',');
                }
                let _ = writeln!(csv, "\"{}\"", e.replace('"', "'"));
            }
        }
    }
    std::fs::create_dir_all(out).map_err(|e| format!("{}: {e}", out.display()))?;
    let path = out.join("sweep.csv");
    std::fs::write(&path, csv).map_err(|e| format!("{}: {e}", path.display()))?;
    let png = out.join("sweep.png");
    let fig = heatmap::Figure {
        title: title.to_string(),
        x_label: "horizon T (samples ahead, 0.5 ms each)".into(),
        y_label: "error correction order p of (4.2)".into(),
        legend: vec![],
        caption: caption.to_string(),
    };
    heatmap::draw(&png, &fig, &ps, &ts, &z)?;
    if let Some((rms, p, t)) = best {
        println!(
            "sweep: best p = {p}, T = {t} ({rms:.4} mm{note}); {} and {}",
            path.display(),
            png.display()
        );
    }
    Ok(scores.iter().filter(|s| s.is_err()).count())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The grid is Fig 5.1's (p = 2..9 against T = 10..90 by 10): every cell
    /// is run once, a failed cell keeps its row with the reason, and the best
    /// cell is the least error. The error here is a bowl with its minimum at
    /// the thesis's p = 6, T = 50, so the best cell is known beforehand.
    #[test]
    fn every_cell_of_fig_5_1_is_run_and_the_least_error_is_the_best() {
        let out = std::env::temp_dir().join(format!("armc-fig-5-1-{}", std::process::id()));
        let failed = sweep(&out, 2, "test", "a bowl", &["effort"], "", |p, t| {
            if (p, t) == (9, 90) {
                return Err("made to fail".into());
            }
            let e = (p as f64 - 6.0).powi(2) + (t as f64 - 50.0).powi(2) / 100.0;
            Ok(vec![e, 1.0])
        })
        .unwrap();
        assert_eq!(failed, 1);
        let csv = std::fs::read_to_string(out.join("sweep.csv")).unwrap();
        let rows: Vec<&str> = csv.lines().skip(1).collect();
        assert_eq!(rows.len(), 8 * 9);
        assert!(rows.contains(&"6,50,0,1,"), "{csv}");
        assert!(
            rows.iter()
                .any(|r| r.starts_with("9,90,") && r.contains("made to fail"))
        );
        assert!(out.join("sweep.png").is_file());
        // The figure's texts, as drawn, beside it.
        let fig: heatmap::Figure =
            serde_json::from_str(&std::fs::read_to_string(out.join("sweep.json")).unwrap())
                .unwrap();
        assert_eq!(
            (fig.title.as_str(), fig.caption.as_str()),
            ("test", "a bowl")
        );
        assert!(fig.x_label.contains("horizon T") && fig.y_label.contains("order p"));
        let _ = std::fs::remove_dir_all(&out);
    }
}

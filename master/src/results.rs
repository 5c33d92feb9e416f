//! `results.csv` (written row by row, so a failed run keeps what it computed)
//! and the statistics of each recorded signal for `summary.json` and sweeps.

use std::collections::BTreeMap;
use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

use serde::Serialize;

use crate::error::MasterError;

/// Statistics of one recorded signal over the recorded rows.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct SignalStats {
    /// The last recorded value.
    pub final_value: f64,
    /// Root mean square.
    pub rms: f64,
    /// Largest absolute value.
    pub max_abs: f64,
}

/// Writes recorded rows.
pub struct Recorder {
    path: PathBuf,
    out: BufWriter<File>,
    names: Vec<String>,
    sum_sq: Vec<f64>,
    max_abs: Vec<f64>,
    last: Vec<f64>,
    rows: u64,
    line: String,
}

/// Formats a value so that it reads back to the same f64.
pub fn format_value(v: f64, s: &mut String) {
    use std::fmt::Write as _;
    let a = v.abs();
    if v == 0.0 || (1e-4..1e15).contains(&a) {
        let _ = write!(s, "{v}");
    } else {
        let _ = write!(s, "{v:e}");
    }
}

impl Recorder {
    /// Creates `path` with the header `time,<names>`.
    pub fn create(path: &Path, names: Vec<String>) -> Result<Recorder, MasterError> {
        let file = File::create(path)
            .map_err(|e| MasterError::system(format!("{}: {e}", path.display())))?;
        let mut out = BufWriter::new(file);
        let header = std::iter::once("time")
            .chain(names.iter().map(String::as_str))
            .collect::<Vec<_>>()
            .join(",");
        writeln!(out, "{header}")
            .map_err(|e| MasterError::system(format!("{}: {e}", path.display())))?;
        let n = names.len();
        Ok(Recorder {
            path: path.to_owned(),
            out,
            names,
            sum_sq: vec![0.0; n],
            max_abs: vec![0.0; n],
            last: vec![f64::NAN; n],
            rows: 0,
            line: String::new(),
        })
    }

    /// Appends the row of time `t`.
    pub fn row(&mut self, t: f64, values: impl Iterator<Item = f64>) -> Result<(), MasterError> {
        self.line.clear();
        format_value(t, &mut self.line);
        for (i, v) in values.enumerate() {
            self.line.push(',');
            format_value(v, &mut self.line);
            self.sum_sq[i] += v * v;
            self.max_abs[i] = self.max_abs[i].max(v.abs());
            self.last[i] = v;
        }
        self.line.push('\n');
        self.rows += 1;
        self.out
            .write_all(self.line.as_bytes())
            .map_err(|e| MasterError::system(format!("{}: {e}", self.path.display())))?;
        if self.rows.is_multiple_of(4096) {
            self.flush()?;
        }
        Ok(())
    }

    /// Writes everything buffered to disk.
    pub fn flush(&mut self) -> Result<(), MasterError> {
        self.out
            .flush()
            .map_err(|e| MasterError::system(format!("{}: {e}", self.path.display())))
    }

    /// Statistics per signal name.
    pub fn stats(&self) -> BTreeMap<String, SignalStats> {
        let n = self.rows.max(1) as f64;
        self.names
            .iter()
            .enumerate()
            .map(|(i, name)| {
                (
                    name.clone(),
                    SignalStats {
                        final_value: self.last[i],
                        rms: (self.sum_sq[i] / n).sqrt(),
                        max_abs: self.max_abs[i],
                    },
                )
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn values_round_trip_through_text() {
        for v in [
            0.0,
            -0.0,
            0.1,
            1.0 / 3.0,
            1e-300,
            -2.5e20,
            123456.789,
            f64::MIN_POSITIVE,
        ] {
            let mut s = String::new();
            format_value(v, &mut s);
            assert_eq!(s.parse::<f64>().unwrap().to_bits(), v.to_bits(), "{s}");
        }
    }

    #[test]
    fn rows_and_stats() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("r.csv");
        let mut r = Recorder::create(&p, vec!["a.y".into()]).unwrap();
        for (t, v) in [(0.0, 3.0), (0.5, -4.0)] {
            r.row(t, [v].into_iter()).unwrap();
        }
        r.flush().unwrap();
        assert_eq!(
            std::fs::read_to_string(&p).unwrap(),
            "time,a.y\n0,3\n0.5,-4\n"
        );
        let s = r.stats()["a.y"];
        // RMS of (3, -4) = sqrt(25/2)
        assert_eq!(
            (s.final_value, s.max_abs, s.rms),
            (-4.0, 4.0, 12.5f64.sqrt())
        );
    }
}

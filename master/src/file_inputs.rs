//! Inputs driven by files: a column of a CSV file (with a `time` column) or a
//! channel of a WFDB record (formats 212 and 16), held or linearly interpolated
//! at each communication point.
//!
//! CSV files are read as the FMI Cross-Check writes its `_in.csv`: names in
//! the first row quoted (`"time","u"`) or not, and a time given twice marks a
//! step of the input: the second row's value holds from that time on.

use std::path::Path;

use crate::error::MasterError;

/// How a file signal is read between its samples.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Interpolation {
    /// The latest sample at or before t (zero-order hold).
    Hold,
    /// Linear between the samples around t.
    Linear,
}

/// A sampled signal: non-decreasing times (a time twice is a step) and values.
#[derive(Clone, Debug, PartialEq)]
pub struct FileSignal {
    /// Sample times (s).
    pub times: Vec<f64>,
    /// Sample values.
    pub values: Vec<f64>,
    /// Reading between samples.
    pub interpolation: Interpolation,
    /// Where it came from, for messages.
    pub origin: String,
}

impl FileSignal {
    /// The value at `t`; before the first sample the first value, after the
    /// last the last. At a time given twice, the later sample's value (the
    /// value after the step).
    pub fn at(&self, t: f64) -> f64 {
        let n = self.times.len();
        // Index of the last sample with time <= t, allowing for t = n·h and
        // sample times k/fs rounding differently.
        let tol = t + 1e-12 * t.abs().max(1.0);
        let k = self.times.partition_point(|x| *x <= tol);
        if k == 0 {
            return self.values[0];
        }
        let i = k - 1;
        if i + 1 >= n || self.interpolation == Interpolation::Hold {
            return self.values[i];
        }
        let (t0, t1) = (self.times[i], self.times[i + 1]);
        let w = (t - t0) / (t1 - t0);
        self.values[i] + w * (self.values[i + 1] - self.values[i])
    }
}

fn err(path: &Path, m: impl Into<String>) -> MasterError {
    MasterError::system(format!("{}: {}", path.display(), m.into()))
}

/// The column names of a CSV header row, each unquoted: `"a ""b"""` is
/// `a "b"` (RFC 4180's doubled quote), `a` is `a`.
fn csv_names(header: &str) -> Vec<String> {
    header
        .split(',')
        .map(|n| {
            let n = n.trim();
            match n.strip_prefix('"').and_then(|m| m.strip_suffix('"')) {
                Some(inner) => inner.replace("\"\"", "\""),
                None => n.to_owned(),
            }
        })
        .collect()
}

/// The data rows of a CSV file: its lines but blank ones and `#` comments,
/// numbered from 1.
fn csv_lines(text: &str) -> impl Iterator<Item = (usize, &str)> {
    text.lines()
        .enumerate()
        .map(|(n, l)| (n + 1, l))
        .filter(|(_, l)| !l.trim().is_empty() && !l.starts_with('#'))
}

/// The names of the columns of the CSV file at `path` but `time`, in order.
pub fn csv_columns(path: &Path) -> Result<Vec<String>, MasterError> {
    let text = std::fs::read_to_string(path).map_err(|e| err(path, e.to_string()))?;
    let (_, header) = csv_lines(&text)
        .next()
        .ok_or_else(|| err(path, "the file is empty"))?;
    let names = csv_names(header);
    if !names.iter().any(|n| n == "time") {
        return Err(err(path, "no 'time' column in the first row"));
    }
    Ok(names.into_iter().filter(|n| n != "time").collect())
}

/// Reads `column` of a CSV file whose first row names the columns, one of
/// them `time`.
pub fn read_csv(
    path: &Path,
    column: &str,
    interpolation: Interpolation,
) -> Result<FileSignal, MasterError> {
    let text = std::fs::read_to_string(path).map_err(|e| err(path, e.to_string()))?;
    let mut lines = csv_lines(&text);
    let (_, header) = lines.next().ok_or_else(|| err(path, "the file is empty"))?;
    let names = csv_names(header);
    let ti = names
        .iter()
        .position(|n| n == "time")
        .ok_or_else(|| err(path, "no 'time' column in the first row"))?;
    let ci = names.iter().position(|n| n == column).ok_or_else(|| {
        err(
            path,
            format!("no column '{column}' (columns: {})", names.join(", ")),
        )
    })?;
    let (mut times, mut values) = (Vec::new(), Vec::new());
    for (n, line) in lines {
        let f: Vec<&str> = line.split(',').map(str::trim).collect();
        let num = |i: usize| -> Result<f64, MasterError> {
            f.get(i)
                .and_then(|s| s.parse::<f64>().ok())
                .filter(|v| v.is_finite())
                .ok_or_else(|| {
                    err(
                        path,
                        format!(
                            "line {n}: column {} is not a finite number ('{}')",
                            names[i],
                            f.get(i).copied().unwrap_or("")
                        ),
                    )
                })
        };
        let t = num(ti)?;
        if let Some(p) = times.last()
            && t < *p
        {
            return Err(err(
                path,
                format!("line {n}: time {t} is before the row above's {p}"),
            ));
        }
        times.push(t);
        values.push(num(ci)?);
    }
    if times.is_empty() {
        return Err(err(path, "no data rows"));
    }
    Ok(FileSignal {
        times,
        values,
        interpolation,
        origin: format!("{}#{column}", path.display()),
    })
}

/// Reads channel `channel` (index or description) of the WFDB record whose
/// header is `path`, in physical units; sample i is at t = i / fs.
pub fn read_wfdb(
    path: &Path,
    channel: &str,
    interpolation: Interpolation,
) -> Result<FileSignal, MasterError> {
    let record = armc_wfdb::Record::read(path).map_err(|e| MasterError::system(e.to_string()))?;
    let i = record
        .signal(channel)
        .map_err(|e| MasterError::system(e.to_string()))?;
    let values = record.physical(i);
    if values.is_empty() {
        return Err(err(path, "the record has no samples"));
    }
    let fs = record.header.fs;
    Ok(FileSignal {
        times: (0..values.len()).map(|k| k as f64 / fs).collect(),
        values,
        interpolation,
        origin: format!("{}#{channel}", path.display()),
    })
}

/// Reads the signal named by `spec`: `PATH[#COLUMN_OR_CHANNEL][,hold|,linear]`.
/// `.hea` files are WFDB records (channel 0 by default), others CSV (the first
/// column after `time` by default).
pub fn read_spec(spec: &str) -> Result<FileSignal, MasterError> {
    let (rest, interpolation) = match spec.rsplit_once(',') {
        Some((r, "hold")) => (r, Interpolation::Hold),
        Some((r, "linear")) => (r, Interpolation::Linear),
        Some((_, other)) => {
            return Err(MasterError::system(format!(
                "input '{spec}': interpolation '{other}' is neither hold nor linear"
            )));
        }
        None => (spec, Interpolation::Hold),
    };
    let (path, column) = match rest.split_once('#') {
        Some((p, c)) => (Path::new(p), Some(c)),
        None => (Path::new(rest), None),
    };
    if path.extension().is_some_and(|e| e == "hea") {
        read_wfdb(path, column.unwrap_or("0"), interpolation)
    } else {
        let column = match column {
            Some(c) => c.to_owned(),
            None => csv_columns(path)?
                .into_iter()
                .next()
                .ok_or_else(|| err(path, "no data column besides 'time'"))?,
        };
        read_csv(path, &column, interpolation)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn signal(i: Interpolation) -> FileSignal {
        FileSignal {
            times: vec![0.0, 1.0, 3.0],
            values: vec![10.0, 20.0, 0.0],
            interpolation: i,
            origin: "test".into(),
        }
    }

    #[test]
    fn hold_and_linear() {
        let (h, l) = (signal(Interpolation::Hold), signal(Interpolation::Linear));
        assert_eq!(
            [h.at(-1.0), h.at(0.5), h.at(1.0), h.at(2.9), h.at(9.0)],
            [10.0, 10.0, 20.0, 20.0, 0.0]
        );
        assert_eq!(
            [l.at(-1.0), l.at(0.5), l.at(2.0), l.at(9.0)],
            [10.0, 15.0, 10.0, 0.0]
        );
    }

    /// The FMI Cross-Check's `_in.csv` form: quoted names, and a time given
    /// twice for a step of the input (the vendors' files mark steps so): u is
    /// 0 until 0.9 s and 1 from 0.9 s on, linear or held.
    #[test]
    fn cross_check_inputs_quoted_names_and_a_repeated_time_as_a_step() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("m_in.csv");
        std::fs::write(
            &p,
            "\"time\",\"u\",\"a \"\"b\"\"\"\n0,0,5\n0.9,0,5\n0.9,1,6\n2,1,7\n",
        )
        .unwrap();
        assert_eq!(csv_columns(&p).unwrap(), ["u", "a \"b\""]);
        for i in [Interpolation::Hold, Interpolation::Linear] {
            let s = read_csv(&p, "u", i).unwrap();
            assert_eq!(
                [
                    s.at(0.0),
                    s.at(0.5),
                    s.at(0.9 - 1e-9),
                    s.at(0.9),
                    s.at(1.5),
                    s.at(3.0)
                ],
                [0.0, 0.0, 0.0, 1.0, 1.0, 1.0],
                "{i:?}"
            );
        }
        let b = read_csv(&p, "a \"b\"", Interpolation::Linear).unwrap();
        assert_eq!([b.at(0.9), b.at(1.45), b.at(2.0)], [6.0, 6.5, 7.0]);
        assert_eq!(
            read_spec(p.to_str().unwrap()).unwrap().origin,
            format!("{}#u", p.display())
        );
    }

    #[test]
    fn csv_columns_and_errors() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("u.csv");
        std::fs::write(&p, "time,a,b\n0,1,2\n0.5,3,4\n").unwrap();
        let s = read_spec(&format!("{}#b,linear", p.display())).unwrap();
        assert_eq!((s.values.clone(), s.at(0.25)), (vec![2.0, 4.0], 3.0));
        assert_eq!(
            read_spec(p.to_str().unwrap()).unwrap().values,
            vec![1.0, 3.0]
        );
        assert!(
            read_spec(&format!("{}#c", p.display()))
                .unwrap_err()
                .to_string()
                .contains("no column 'c'")
        );
        std::fs::write(&p, "time,a\n0,1\n1,2\n0.5,2\n").unwrap();
        let e = read_spec(p.to_str().unwrap()).unwrap_err().to_string();
        assert!(
            e.contains("line 4: time 0.5 is before the row above's 1"),
            "{e}"
        );
        std::fs::write(&p, "time,a\n0,1\nx,2\n").unwrap();
        let e = read_spec(p.to_str().unwrap()).unwrap_err().to_string();
        assert!(
            e.contains("line 3: column time is not a finite number ('x')"),
            "{e}"
        );
        assert!(
            read_spec("x.csv,cubic")
                .unwrap_err()
                .to_string()
                .contains("neither hold nor linear")
        );
    }
}

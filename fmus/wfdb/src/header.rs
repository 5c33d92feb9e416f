//! The `.hea` header: record line and one line per signal.

use std::path::Path;

use crate::WfdbError;

/// One signal line of a header.
#[derive(Clone, Debug, PartialEq)]
pub struct SignalSpec {
    /// The signal file, relative to the header's directory.
    pub file: String,
    /// The storage format (212 and 16 are read).
    pub format: u32,
    /// ADC units per physical unit.
    pub gain: f64,
    /// The ADC value of physical zero.
    pub baseline: i32,
    /// Physical units (e.g. `mV`).
    pub units: String,
    /// ADC resolution in bits.
    pub adc_resolution: u32,
    /// ADC zero.
    pub adc_zero: i32,
    /// The first sample's value, where given (checked when reading).
    pub initial_value: Option<i32>,
    /// The 16-bit checksum of all samples, where given (checked when reading).
    pub checksum: Option<i32>,
    /// The signal's description (e.g. `MLII`, `ii`).
    pub description: String,
}

/// A parsed header.
#[derive(Clone, Debug, PartialEq)]
pub struct Header {
    /// The record name.
    pub record: String,
    /// Sampling frequency (Hz), per signal.
    pub fs: f64,
    /// Samples per signal, where given.
    pub n_samples: Option<usize>,
    /// The signals, in file order.
    pub signals: Vec<SignalSpec>,
}

fn field<'a>(fields: &[&'a str], i: usize) -> Option<&'a str> {
    fields.get(i).copied()
}

impl Header {
    /// Parses header text; `path` names it in errors.
    pub fn parse(text: &str, path: &Path) -> Result<Header, WfdbError> {
        let err = |line: usize, m: String| WfdbError::new(path, format!("line {line}: {m}"));
        let mut lines = text
            .lines()
            .enumerate()
            .map(|(i, l)| (i + 1, l.trim()))
            .filter(|(_, l)| !l.is_empty() && !l.starts_with('#'));
        let (n, record_line) = lines
            .next()
            .ok_or_else(|| WfdbError::new(path, "empty header"))?;
        let f: Vec<&str> = record_line.split_whitespace().collect();
        let record = f[0].split('/').next().unwrap_or(f[0]).to_owned();
        let n_signals: usize = field(&f, 1)
            .ok_or_else(|| err(n, "the record line lacks the number of signals".into()))?
            .parse()
            .map_err(|_| err(n, format!("number of signals '{}' is not an integer", f[1])))?;
        let fs = match field(&f, 2) {
            Some(s) => {
                let s = s.split(['/', '(']).next().unwrap_or(s);
                s.parse::<f64>()
                    .ok()
                    .filter(|v| *v > 0.0 && v.is_finite())
                    .ok_or_else(|| {
                        err(
                            n,
                            format!("sampling frequency '{s}' is not a positive number"),
                        )
                    })?
            }
            None => 250.0,
        };
        let n_samples = field(&f, 3)
            .map(|s| {
                s.parse::<usize>()
                    .map_err(|_| err(n, format!("number of samples '{s}' is not an integer")))
            })
            .transpose()?;
        // Reserved for the lines the text has, not the count it declares (a
        // forged count of 10^18 was an allocation failure: the fuzz target).
        let mut signals = Vec::with_capacity(n_signals.min(text.lines().count()));
        for _ in 0..n_signals {
            let (n, line) = lines.next().ok_or_else(|| {
                WfdbError::new(
                    path,
                    format!("the header declares {n_signals} signals but has fewer signal lines"),
                )
            })?;
            signals.push(parse_signal(line).map_err(|m| err(n, m))?);
        }
        Ok(Header {
            record,
            fs,
            n_samples,
            signals,
        })
    }
}

fn parse_signal(line: &str) -> Result<SignalSpec, String> {
    let f: Vec<&str> = line.split_whitespace().collect();
    let file = field(&f, 0).ok_or("empty signal line")?.to_owned();
    let fmt_field = field(&f, 1).ok_or("the signal line lacks the format")?;
    let format: u32 = fmt_field
        .split(['x', ':', '+'])
        .next()
        .unwrap_or(fmt_field)
        .parse()
        .map_err(|_| format!("format '{fmt_field}' is not a number"))?;
    let adc_resolution = field(&f, 3).map(|s| s.parse().unwrap_or(12)).unwrap_or(12);
    let adc_zero: i32 = field(&f, 4).map(|s| s.parse().unwrap_or(0)).unwrap_or(0);
    // gain[(baseline)][/units]; gain 0 means 200 (the WFDB default)
    let (mut gain, mut baseline, mut units) = (200.0, adc_zero, "mV".to_owned());
    if let Some(g) = field(&f, 2) {
        let (g, u) = g.split_once('/').unwrap_or((g, ""));
        if !u.is_empty() {
            units = u.to_owned();
        }
        let (g, b) = match g.split_once('(') {
            Some((g, b)) => (g, Some(b.trim_end_matches(')'))),
            None => (g, None),
        };
        let gv: f64 = g
            .parse()
            .map_err(|_| format!("gain '{g}' is not a number"))?;
        if gv != 0.0 {
            gain = gv;
        }
        if let Some(b) = b {
            baseline = b
                .parse()
                .map_err(|_| format!("baseline '{b}' is not an integer"))?;
        }
    }
    Ok(SignalSpec {
        file,
        format,
        gain,
        baseline,
        units,
        adc_resolution,
        adc_zero,
        initial_value: field(&f, 5).and_then(|s| s.parse().ok()),
        checksum: field(&f, 6).and_then(|s| s.parse().ok()),
        description: f.get(8..).map(|d| d.join(" ")).unwrap_or_default(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mitdb_and_ludb_headers() {
        // The headers of MIT-BIH record 119 and LUDB record 1 (../shared/data).
        let h = Header::parse(
            "119 2 360 650000\n119.dat 212 200.0(1024)/mV 11 1024 825 2943 0 MLII\n119.dat 212 200.0(1024)/mV 11 1024 930 39148 0 V1\n# note\n",
            Path::new("119.hea"),
        )
        .unwrap();
        assert_eq!(
            (h.fs, h.n_samples, h.signals.len()),
            (360.0, Some(650000), 2)
        );
        let s = &h.signals[0];
        assert_eq!(
            (
                s.format,
                s.gain,
                s.baseline,
                s.initial_value,
                s.description.as_str()
            ),
            (212, 200.0, 1024, Some(825), "MLII")
        );
        let h = Header::parse(
            "1 1 500 5000\n1.dat 16 1206(2)/mV 0 0 25 12402 0 ii\n",
            Path::new("1.hea"),
        )
        .unwrap();
        assert_eq!((h.signals[0].gain, h.signals[0].baseline), (1206.0, 2));
    }

    #[test]
    fn a_forged_signal_count_is_an_error_not_an_allocation() {
        // 10^18 signals declared (the fuzz target's find: reserving them
        // aborted the process) and one signal line given.
        let e = Header::parse(
            "r 1000000000000000000 360\nr.dat 212 200 11 1024 0 0 0 MLII\n",
            Path::new("r.hea"),
        )
        .unwrap_err();
        assert!(
            e.to_string().ends_with(
                "the header declares 1000000000000000000 signals but has fewer signal lines"
            ),
            "{e}"
        );
    }

    #[test]
    fn malformed_headers_say_where() {
        let e =
            Header::parse("119 2 360\n119.dat 212 200 11 1024\n", Path::new("x.hea")).unwrap_err();
        assert!(e.message.contains("fewer signal lines"), "{e}");
        let e = Header::parse("119 two 360\n", Path::new("x.hea")).unwrap_err();
        assert!(e.message.contains("line 1"), "{e}");
    }
}

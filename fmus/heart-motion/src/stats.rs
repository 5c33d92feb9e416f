//! The statistics of Bebek (2008) section 2.2 and their targets, for a
//! recorded or generated motion: mean heart rate, peak displacement from the
//! mean location, RMS of the motion and of its breathing and heartbeat parts,
//! the spectral peaks of breathing, heartbeat and its first harmonic, and the
//! RMS of what lies above 26 Hz.

use std::fmt::Write;

use crate::spectrum::{low_pass, peak_in, periodogram};

/// One row of the table.
#[derive(Clone, Debug, PartialEq)]
pub struct Row {
    /// What is measured.
    pub name: &'static str,
    /// Unit.
    pub unit: &'static str,
    /// The dissertation's value.
    pub target: f64,
    /// The value measured here.
    pub measured: f64,
}

impl Row {
    /// measured / target.
    pub fn ratio(&self) -> f64 {
        self.measured / self.target
    }
}

/// Targets (section 2.2; NOTES section 1).
pub const TARGETS: [(&str, &str, f64); 10] = [
    ("mean heart rate", "bpm", 120.0),
    ("peak displacement from the mean", "mm", 12.1),
    ("RMS displacement", "mm", 5.1),
    ("breathing component RMS", "mm", 2.86),
    ("heartbeat component RMS", "mm", 4.18),
    ("breathing spectral peak", "Hz", 0.37),
    ("heartbeat spectral peak", "Hz", 2.0),
    ("heartbeat harmonic peak", "Hz", 4.0),
    ("RMS of the motion above 26 Hz", "mm", 0.273),
    // 6.1: the whisker sensor's range was set to this data's 12 mm peak to
    // peak [50]; per axis, the largest of the three, of the motion
    // (breathing + heartbeat: no noise, no outliers).
    ("largest per-axis peak to peak of the motion", "mm", 12.0),
];

fn rms_about_mean(v: &[[f64; 3]]) -> (f64, f64) {
    let n = v.len() as f64;
    let mut mean = [0.0; 3];
    for p in v {
        (0..3).for_each(|i| mean[i] += p[i] / n);
    }
    let (mut ss, mut peak) = (0.0, 0.0f64);
    for p in v {
        let d2: f64 = (0..3).map(|i| (p[i] - mean[i]).powi(2)).sum();
        ss += d2;
        peak = peak.max(d2.sqrt());
    }
    ((ss / n).sqrt(), peak)
}

/// The table for samples at `fs`: measured positions, the breathing and
/// heartbeat parts, and the R-peak times.
pub fn table(
    fs: f64,
    position: &[[f64; 3]],
    breathing: &[[f64; 3]],
    heartbeat: &[[f64; 3]],
    r_times: &[f64],
) -> Vec<Row> {
    let hr = if r_times.len() >= 2 {
        60.0 * (r_times.len() - 1) as f64 / (r_times[r_times.len() - 1] - r_times[0])
    } else {
        f64::NAN
    };
    let (rms, peak) = rms_about_mean(position);
    let (b_rms, _) = rms_about_mean(breathing);
    let (h_rms, _) = rms_about_mean(heartbeat);
    // The periodogram summed over the three axes.
    let axis = |i: usize| -> Vec<f64> { position.iter().map(|p| p[i]).collect() };
    let mut psd: Option<(Vec<f64>, Vec<f64>)> = None;
    let mut residual = 0.0;
    for i in 0..3 {
        let x = axis(i);
        let (f, p) = periodogram(&x, fs);
        psd = Some(match psd {
            None => (f, p),
            Some((f0, p0)) => (f0, p0.iter().zip(&p).map(|(a, b)| a + b).collect()),
        });
        let lp = low_pass(&x, fs, 26.0);
        residual += x.iter().zip(&lp).map(|(a, b)| (a - b).powi(2)).sum::<f64>() / x.len() as f64;
    }
    let (f, p) = psd.expect("three axes");
    let peak_to_peak = (0..3)
        .map(|i| {
            let (lo, hi) = breathing
                .iter()
                .zip(heartbeat)
                .map(|(b, h)| b[i] + h[i])
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
                    (a.min(v), b.max(v))
                });
            hi - lo
        })
        .fold(0.0, f64::max);
    let measured = [
        hr,
        peak,
        rms,
        b_rms,
        h_rms,
        peak_in(&f, &p, 0.1, 1.0),
        peak_in(&f, &p, 1.5, 2.5),
        peak_in(&f, &p, 3.5, 4.5),
        residual.sqrt(),
        peak_to_peak,
    ];
    TARGETS
        .iter()
        .zip(measured)
        .map(|((name, unit, target), m)| Row {
            name,
            unit,
            target: *target,
            measured: m,
        })
        .collect()
}

/// The table as text: quantity, target, measured, ratio.
pub fn format(rows: &[Row]) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "{:<34} {:>9} {:>10} {:>7}",
        "section 2.2 statistic", "target", "measured", "ratio"
    );
    for r in rows {
        let _ = writeln!(
            s,
            "{:<34} {:>9} {:>10.4} {:>7.3}",
            format!("{} ({})", r.name, r.unit),
            r.target,
            r.measured,
            r.ratio()
        );
    }
    s
}

//! `armc-experiments noise-records`: ECG records with calibrated, seeded
//! noise for a noise stress test in the spirit of ANSI/AAMI EC57 and WFDB
//! `nst` (issue 16, item 3). The MIT-BIH Noise Stress Test Database's noise
//! recordings are not here, so the three standard kinds are synthesised by
//! the documented models below; `build-scripts/noise-stress` then scores our
//! detector and the peers on every output record alike.
//!
//! Noise models (unit RMS over the record before scaling; `fs` the record's
//! rate; one-pole filters y += a (x − y), a = 1 − exp(−2π f_c / fs)):
//! - **bw, baseline wander**: sin(2π f₁ t + φ₁) + ½ sin(2π f₂ t + φ₂) with f₁
//!   uniform in [0.1, 0.3] Hz (breathing), f₂ in [0.3, 0.6] Hz, plus white
//!   noise low-passed twice at 0.5 Hz (drift), as strong as the sines;
//! - **ma, muscle artefact**: white noise high-passed twice at 10 Hz and
//!   low-passed at 100 Hz, times a burst envelope: per 0.5 s a level uniform
//!   in [0.2, 1], low-passed at 2 Hz;
//! - **em, electrode motion**: white noise band-passed 1-15 Hz (two one-pole
//!   high-passes at 1 Hz, one low-pass at 15 Hz) plus electrode "pops": at
//!   0.3 per second (Poisson) a step of N(0, 3²) decaying with τ = 0.2 s.
//!
//! Calibration and protocol as `nst` describes them: S = A²/8, A the mean
//! peak-to-peak amplitude of the annotated beats (within ±70 ms of each R,
//! the top and bottom 5 % of the amplitudes dropped); N the mean over 1 s
//! windows of the noise's variance (top and bottom 5 % dropped); the gain
//! makes 10 log₁₀(S / N) the requested SNR. No noise in the first 5 min
//! (learning), then 2 min noisy and 2 min clean in turn; an offset, reset at
//! each switch and held through the clean stretches, keeps the added signal
//! free of steps (as `nst` recalculates its offsets).
//! The scores (EC57 from 5 min) therefore cover half clean, half noisy time.
//!
//! Output: `OUT/<kind>_<snr>dB/<record>.{hea,dat,atr}`, channel 0 only, WFDB
//! format 16 with the record's own gain and baseline, the reference
//! annotations copied.

use std::f64::consts::PI;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use armc_fmi2::rng::Rng;

/// The kinds of noise, by their NSTDB names.
pub const KINDS: [&str; 3] = ["bw", "ma", "em"];
/// The SNRs (dB) of EC57's noise stress test.
pub const SNRS_DB: [f64; 6] = [24.0, 18.0, 12.0, 6.0, 0.0, -6.0];
/// No noise before this (s): the learning period.
pub const LEARNING_S: f64 = 300.0;
/// Noisy and clean stretches alternate with this length (s).
pub const STRETCH_S: f64 = 120.0;

struct OnePole {
    a: f64,
    y: f64,
}

impl OnePole {
    fn new(fc: f64, fs: f64) -> OnePole {
        OnePole {
            a: 1.0 - (-2.0 * PI * fc / fs).exp(),
            y: 0.0,
        }
    }
    fn low(&mut self, x: f64) -> f64 {
        self.y += self.a * (x - self.y);
        self.y
    }
    fn high(&mut self, x: f64) -> f64 {
        x - self.low(x)
    }
}

fn unit_rms(mut v: Vec<f64>) -> Vec<f64> {
    let mean = v.iter().sum::<f64>() / v.len().max(1) as f64;
    let rms = (v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / v.len().max(1) as f64).sqrt();
    let k = if rms > 0.0 { 1.0 / rms } else { 0.0 };
    v.iter_mut().for_each(|x| *x = (*x - mean) * k);
    v
}

/// `n` samples of noise `kind` at `fs`, unit RMS, from `seed`.
pub fn noise(kind: &str, n: usize, fs: f64, seed: u64) -> Result<Vec<f64>, String> {
    let mut r = Rng::new(seed);
    let v: Vec<f64> = match kind {
        "bw" => {
            let f1 = 0.1 + 0.2 * r.uniform();
            let f2 = 0.3 + 0.3 * r.uniform();
            let (p1, p2) = (2.0 * PI * r.uniform(), 2.0 * PI * r.uniform());
            let (mut l1, mut l2) = (OnePole::new(0.5, fs), OnePole::new(0.5, fs));
            let drift: Vec<f64> = unit_rms((0..n).map(|_| l2.low(l1.low(r.normal()))).collect());
            (0..n)
                .map(|k| {
                    let t = k as f64 / fs;
                    (2.0 * PI * f1 * t + p1).sin()
                        + 0.5 * (2.0 * PI * f2 * t + p2).sin()
                        + 0.79 * drift[k] // RMS of the two sines: sqrt(1/2 + 1/8)
                })
                .collect()
        }
        "ma" => {
            let (mut h1, mut h2, mut l) = (
                OnePole::new(10.0, fs),
                OnePole::new(10.0, fs),
                OnePole::new(100.0_f64.min(0.45 * fs), fs),
            );
            let mut env = OnePole::new(2.0, fs);
            let seg = (0.5 * fs).round().max(1.0) as usize;
            let mut level = 0.0;
            (0..n)
                .map(|k| {
                    if k % seg == 0 {
                        level = 0.2 + 0.8 * r.uniform();
                    }
                    let x = l.low(h2.high(h1.high(r.normal())));
                    x * env.low(level)
                })
                .collect()
        }
        "em" => {
            let (mut h1, mut h2, mut l) = (
                OnePole::new(1.0, fs),
                OnePole::new(1.0, fs),
                OnePole::new(15.0, fs),
            );
            let decay = (-1.0 / (0.2 * fs)).exp();
            let p_pop = 0.3 / fs;
            let mut pop = 0.0;
            (0..n)
                .map(|_| {
                    pop *= decay;
                    if r.uniform() < p_pop {
                        pop += 3.0 * r.normal();
                    }
                    l.low(h2.high(h1.high(r.normal()))) * 4.0 + pop
                })
                .collect()
        }
        _ => {
            return Err(format!(
                "noise kind '{kind}': not one of {}",
                KINDS.join(", ")
            ));
        }
    };
    Ok(unit_rms(v))
}

/// The mean of `v` without its top and bottom 5 %.
fn trimmed_mean(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    let cut = v.len() / 20;
    let kept = &v[cut..v.len() - cut];
    kept.iter().sum::<f64>() / kept.len().max(1) as f64
}

/// S = A²/8 from the beats at `beats` (samples) of `x`.
pub fn signal_power(x: &[f64], beats: &[u64], fs: f64) -> f64 {
    let w = (0.07 * fs).round() as usize;
    let pp: Vec<f64> = beats
        .iter()
        .filter_map(|&b| {
            let b = b as usize;
            let (lo, hi) = (b.checked_sub(w)?, (b + w + 1).min(x.len()));
            if lo >= hi {
                return None;
            }
            let s = &x[lo..hi];
            let max = s.iter().copied().fold(f64::MIN, f64::max);
            let min = s.iter().copied().fold(f64::MAX, f64::min);
            Some(max - min)
        })
        .collect();
    let a = trimmed_mean(pp);
    a * a / 8.0
}

/// N: the trimmed mean over 1 s windows of the variance of `noise`.
pub fn noise_power(noise: &[f64], fs: f64) -> f64 {
    let w = fs.round().max(1.0) as usize;
    let vars: Vec<f64> = noise
        .chunks(w)
        .filter(|c| c.len() == w)
        .map(|c| {
            let m = c.iter().sum::<f64>() / w as f64;
            c.iter().map(|x| (x - m).powi(2)).sum::<f64>() / w as f64
        })
        .collect();
    trimmed_mean(vars)
}

/// Whether sample k (at `fs`) is in a noisy stretch.
pub fn noisy(k: usize, fs: f64) -> bool {
    let t = k as f64 / fs - LEARNING_S;
    t >= 0.0 && (t / STRETCH_S).floor() as i64 % 2 == 0
}

/// `x` with `unit` noise scaled to `snr_db` against S = `s`, by the protocol:
/// the added signal is g·unit + b, with the offset b reset at every switch
/// so that it never steps (as `nst` recalculates its offsets), and held
/// through each clean stretch.
pub fn add(x: &[f64], unit: &[f64], s: f64, snr_db: f64, fs: f64) -> Vec<f64> {
    let g = (s / (noise_power(unit, fs) * 10f64.powf(snr_db / 10.0))).sqrt();
    let (mut b, mut added) = (0.0, 0.0);
    (0..x.len())
        .map(|k| {
            if noisy(k, fs) {
                if k == 0 || !noisy(k - 1, fs) {
                    b = added - g * unit[k];
                }
                added = g * unit[k] + b;
            }
            x[k] + added
        })
        .collect()
}

/// Writes channel 0 of `x` (physical units) as WFDB format 16 with `gain`
/// (adu per unit) and `baseline`, plus `ann` copied, into `dir`.
fn write_record(
    dir: &Path,
    record: &str,
    fs: f64,
    spec: &armc_wfdb::SignalSpec,
    x: &[f64],
    ann: &Path,
) -> Result<(), String> {
    let io = |p: &Path, e: std::io::Error| format!("{}: {e}", p.display());
    std::fs::create_dir_all(dir).map_err(|e| io(dir, e))?;
    let adu: Vec<i16> = x
        .iter()
        .map(|v| {
            (v * spec.gain + f64::from(spec.baseline))
                .round()
                .clamp(-32768.0, 32767.0) as i16
        })
        .collect();
    let mut bytes = Vec::with_capacity(2 * adu.len());
    for a in &adu {
        bytes.extend_from_slice(&a.to_le_bytes());
    }
    let dat = dir.join(format!("{record}.dat"));
    std::fs::write(&dat, bytes).map_err(|e| io(&dat, e))?;
    let checksum = adu.iter().fold(0i16, |c, a| c.wrapping_add(*a));
    let mut hea = String::new();
    let _ = writeln!(hea, "{record} 1 {fs} {}", adu.len());
    let _ = writeln!(
        hea,
        "{record}.dat 16 {}({})/{} 16 0 {} {checksum} 0 {}",
        spec.gain,
        spec.baseline,
        spec.units,
        adu.first().copied().unwrap_or(0),
        spec.description
    );
    let h = dir.join(format!("{record}.hea"));
    std::fs::write(&h, hea).map_err(|e| io(&h, e))?;
    // Read and written, not copied: the copy would keep a read-only mode.
    let atr = dir.join(format!("{record}.atr"));
    let bytes = std::fs::read(ann).map_err(|e| io(ann, e))?;
    std::fs::write(&atr, bytes).map_err(|e| io(&atr, e))?;
    Ok(())
}

/// Writes each of `kinds` (of [`KINDS`]) × `snrs` (dB) of `records` from
/// `db` into `out`; returns the condition directories in order (kind, then
/// SNR). A kind's noise is seeded by `seed`, the kind's place in [`KINDS`]
/// and the record's in `records`, so a slice of the kinds or SNRs gives the
/// full test's records.
pub fn write_all(
    db: &Path,
    records: &[String],
    out: &Path,
    seed: u64,
    (kinds, snrs): (&[String], &[f64]),
) -> Result<Vec<PathBuf>, String> {
    if let Some(bad) = snrs.iter().find(|s| !s.is_finite()) {
        return Err(format!("SNR {bad} dB is not a finite number"));
    }
    let mut dirs = Vec::new();
    for kind in kinds {
        let ki = KINDS
            .iter()
            .position(|k| k == kind)
            .ok_or_else(|| format!("noise kind '{kind}' is none of {}", KINDS.join(", ")))?;
        for snr in snrs {
            dirs.push(out.join(format!("{kind}_{snr}dB")));
        }
        for (ri, record) in records.iter().enumerate() {
            let hea = db.join(format!("{record}.hea"));
            let rec = armc_wfdb::Record::read(&hea).map_err(|e| e.to_string())?;
            let fs = rec.header.fs;
            let x = rec.physical(0);
            let atr = db.join(format!("{record}.atr"));
            let ann = armc_wfdb::read_annotations(&atr).map_err(|e| e.to_string())?;
            let beats = armc_wfdb::score::reference_beats(&ann);
            let s = signal_power(&x, &beats, fs);
            let unit = noise(kind, x.len(), fs, seed ^ ((ki as u64) << 32) ^ ri as u64)?;
            for &snr in snrs {
                let noisy = add(&x, &unit, s, snr, fs);
                let dir = out.join(format!("{kind}_{snr}dB"));
                write_record(&dir, record, fs, &rec.header.signals[0], &noisy, &atr)?;
            }
        }
    }
    Ok(dirs)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The scaling gives the asked SNR by the definitions above: a 1 mV
    /// peak-to-peak "QRS" every second has S = 1/8 mV²; after adding noise at
    /// 6 dB the noisy stretches' noise power is S / 10^0.6.
    #[test]
    fn the_noise_has_the_requested_snr_and_the_protocol_timing() {
        let fs = 360.0;
        let n = (800.0 * fs) as usize;
        let mut x = vec![0.0; n];
        let beats: Vec<u64> = (1..800).map(|s| (s as f64 * fs) as u64).collect();
        for &b in &beats {
            x[b as usize] = 1.0;
        }
        let s = signal_power(&x, &beats, fs);
        assert!((s - 0.125).abs() < 1e-12, "{s}");
        for kind in KINDS {
            let unit = noise(kind, n, fs, 7).unwrap();
            let rms = (unit.iter().map(|v| v * v).sum::<f64>() / n as f64).sqrt();
            assert!((rms - 1.0).abs() < 1e-9, "{kind}: {rms}");
            assert_eq!(unit, noise(kind, n, fs, 7).unwrap(), "{kind}: seeded");
            let y = add(&x, &unit, s, 6.0, fs);
            // Nothing added during learning; a constant in the clean stretches;
            // no step at any switch (the largest change is one noise step's).
            assert!((0..(300.0 * fs) as usize).all(|k| y[k] == x[k]));
            let d = |k: usize| y[k] - x[k];
            let clean = (420.0 * fs) as usize..(540.0 * fs) as usize;
            assert!(clean.clone().all(|k| (d(k) - d(clean.start)).abs() < 1e-12));
            let gain = (s / (noise_power(&unit, fs) * 10f64.powf(0.6))).sqrt();
            let max_jump = (1..n)
                .map(|k| (unit[k] - unit[k - 1]).abs())
                .fold(0.0, f64::max);
            for at in [300.0, 420.0, 540.0, 660.0] {
                let k = (at * fs) as usize;
                assert!(
                    (d(k) - d(k - 1)).abs() <= gain * max_jump + 1e-12,
                    "{kind} at {at} s"
                );
            }
            let added: Vec<f64> = ((300.0 * fs) as usize..(420.0 * fs) as usize)
                .map(|k| y[k] - x[k])
                .collect();
            assert_eq!(added[0], 0.0);
            let ratio = noise_power(&added, fs) / (s / 10f64.powf(0.6));
            // Over one 2 min stretch, not the whole record the gain was set
            // on: within 25 % (the envelope and the pops vary).
            assert!((0.75..1.33).contains(&ratio), "{kind}: {ratio}");
        }
        assert!(noise("hum", 10, fs, 1).is_err());
    }
}

//! Causal QRS detection on the dyadic wavelet transform (after Bahoura et al.
//! 1997 and Bebek 2008 section 4.3, with the decision rules of Pan and
//! Tompkins 1985).
//!
//! The signal is resampled causally (linear interpolation) to the working rate
//! of 250 Hz, for which the scales were chosen. At that rate the QRS complex
//! holds its energy at scales 2^2 and 2^3 (about 25 and 12 Hz), P and T waves
//! at 2^4 and 2^5: the feature `W_2^2² + W_2^3²`, integrated over 100 ms, rises
//! for each QRS and hardly for P or T. Its peaks are classified against a
//! threshold between the running signal and noise peak levels; a refractory
//! period stops double detections, and a peak soon after a QRS with less than
//! half its slope is taken for a T wave. A peak is decided when the feature has
//! fallen to half of it: the latency is the integration window plus the
//! fall, bounded by [`MAX_LATENCY`]. The R peak is the largest deviation of the
//! signal from its local mean in the 150 ms before the feature's peak.

use std::collections::VecDeque;

use crate::resample::Resampler;
use crate::wavelet::{Dyadic, LEVELS};

/// The working rate (Hz).
pub const WORKING_RATE: f64 = 250.0;
/// No decision comes later than this after its R peak (s).
pub const MAX_LATENCY: f64 = 0.4;

/// Tunable settings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Settings {
    /// Integration window of the feature (s).
    pub window: f64,
    /// Threshold between the noise (0) and signal (1) peak levels.
    pub threshold: f64,
    /// No second QRS within this time (s).
    pub refractory: f64,
    /// Peaks within this time after a QRS (s) ...
    pub t_window: f64,
    /// ... with a slope below this fraction of that QRS are T waves.
    pub t_ratio: f64,
    /// Weight of each new peak in the level averages.
    pub adapt: f64,
    /// The R peak is searched this long before the feature's peak (s).
    pub r_search: f64,
    /// The first this many seconds set the levels; nothing is detected in them.
    pub learning: f64,
}

impl Default for Settings {
    fn default() -> Settings {
        Settings {
            window: 0.1,
            threshold: 0.18,
            refractory: 0.2,
            t_window: 0.36,
            t_ratio: 0.5,
            adapt: 0.125,
            r_search: 0.15,
            learning: 0.7,
        }
    }
}

/// A detected QRS complex (times in seconds of the input signal).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Qrs {
    /// Where the R peak is.
    pub peak: f64,
    /// When it was decided (the time of the input sample that decided it).
    pub decided: f64,
}

/// The streaming detector.
#[derive(Clone, Debug, PartialEq)]
pub struct QrsDetector {
    s: Settings,
    resampler: Resampler,
    wt: Dyadic,
    n: u64,
    /// Recent working-rate samples, feature terms and slopes, for the window
    /// and the R search.
    x: VecDeque<f64>,
    terms: VecDeque<f64>,
    slopes: VecDeque<f64>,
    integral: f64,
    /// The running maximum of the feature since the last decision: (n, value, slope).
    candidate: Option<(u64, f64, f64)>,
    spk: f64,
    npk: f64,
    learning: (f64, f64),
    last_qrs: Option<(f64, f64)>,
}

impl QrsDetector {
    /// A detector for an input sampled at `fs` Hz.
    pub fn new(fs: f64, s: Settings) -> QrsDetector {
        QrsDetector {
            s,
            resampler: Resampler::new(fs),
            wt: Dyadic::new(),
            n: 0,
            x: VecDeque::new(),
            terms: VecDeque::new(),
            slopes: VecDeque::new(),
            integral: 0.0,
            candidate: None,
            spk: 0.0,
            npk: 0.0,
            learning: (0.0, 0.0),
            last_qrs: None,
        }
    }

    /// Pushes one input sample (mV); returns the QRS decided at it, if any.
    pub fn push(&mut self, x: f64) -> Option<Qrs> {
        let (t_in, due) = self.resampler.push(x);
        let mut found = None;
        for v in due {
            if let Some(q) = self.work(v) {
                found = Some(Qrs { decided: t_in, ..q });
            }
        }
        found
    }

    fn work(&mut self, v: f64) -> Option<Qrs> {
        let w: [f64; LEVELS] = self.wt.push(v);
        let n = self.n;
        self.n += 1;
        let keep = ((self.s.r_search + 0.3) * WORKING_RATE) as usize;
        let win = (self.s.window * WORKING_RATE).round() as usize;
        let term = w[1] * w[1] + w[2] * w[2];
        self.x.push_back(v);
        self.slopes.push_back(w[2].abs());
        self.terms.push_back(term);
        self.integral += term;
        if self.terms.len() > win {
            self.integral -= self.terms.pop_front().unwrap_or(0.0);
        }
        while self.x.len() > keep {
            self.x.pop_front();
            self.slopes.pop_front();
        }
        let f = self.integral.max(0.0);
        // Learning: the first seconds set the levels.
        let learn = (self.s.learning * WORKING_RATE).round().max(1.0);
        if (n as f64) < learn {
            self.learning = (self.learning.0.max(f), self.learning.1 + f / learn);
            if n + 1 == learn as u64 {
                self.spk = self.learning.0 / 3.0;
                self.npk = self.learning.1 / 2.0;
            }
            return None;
        }
        let slope_now = self
            .slopes
            .iter()
            .rev()
            .take(win)
            .fold(0.0f64, |m, s| m.max(*s));
        match self.candidate {
            Some((_, peak, _)) if f > peak => self.candidate = Some((n, f, slope_now)),
            None => self.candidate = Some((n, f, slope_now)),
            _ => {}
        }
        let (pn, peak, slope) = self.candidate.expect("set above");
        // The R peak lies at most `r_search` before the feature's peak: forcing
        // the decision `MAX_LATENCY − r_search` after that peak bounds the latency.
        let force =
            (((MAX_LATENCY - self.s.r_search) * WORKING_RATE).floor() - 1.0).max(1.0) as u64;
        if f > 0.5 * peak && n - pn < force {
            return None;
        }
        // The feature has fallen to half of its peak: decide on that peak.
        self.candidate = None;
        let thr = self.npk + self.s.threshold * (self.spk - self.npk);
        let r = self.s.adapt;
        // The R peak: the largest deviation from the local mean before the feature peak.
        let back = (n - pn) as usize;
        let span = (self.s.r_search * WORKING_RATE) as usize;
        let len = self.x.len();
        let lo = len.saturating_sub(back + span + 1);
        let hi = len.saturating_sub(back);
        let mean = self.x.range(lo..hi).sum::<f64>() / (hi - lo).max(1) as f64;
        let (mut best, mut best_i) = (-1.0, hi.saturating_sub(1));
        for i in lo..hi {
            let d = (self.x[i] - mean).abs();
            if d > best {
                best = d;
                best_i = i;
            }
        }
        let r_n = n as f64 - (len - 1 - best_i) as f64;
        let r_time = r_n / WORKING_RATE;
        let is_qrs = peak > thr
            && match self.last_qrs {
                Some((t_last, s_last)) => {
                    let dt = r_time - t_last;
                    dt >= self.s.refractory
                        && !(dt < self.s.t_window && slope < self.s.t_ratio * s_last)
                }
                None => true,
            };
        if is_qrs {
            self.spk = (1.0 - r) * self.spk + r * peak;
            self.last_qrs = Some((r_time, slope));
            Some(Qrs {
                peak: r_time,
                decided: 0.0,
            })
        } else {
            self.npk = (1.0 - r) * self.npk + r * peak;
            None
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A train of Gaussian QRS-like spikes (width 10 ms) at 1 Hz with small T
    /// waves: every spike found once, placed within 10 ms, decided in time.
    #[test]
    fn finds_each_spike_once_in_time() {
        let fs = 360.0;
        let beats: Vec<f64> = (0..20).map(|k| 1.3 + k as f64 * 0.83).collect();
        let x = |t: f64| -> f64 {
            beats
                .iter()
                .map(|b| {
                    let d = t - b;
                    1.2 * (-d * d / (2.0 * 0.01f64.powi(2))).exp()
                        + 0.25 * (-(d - 0.25).powi(2) / (2.0 * 0.04f64.powi(2))).exp()
                })
                .sum()
        };
        let mut det = QrsDetector::new(fs, Settings::default());
        let mut found = Vec::new();
        for i in 0..(18.5 * fs) as usize {
            if let Some(q) = det.push(x(i as f64 / fs)) {
                found.push(q);
            }
        }
        assert_eq!(found.len(), 20, "{found:?}");
        for (q, b) in found.iter().zip(&beats) {
            assert!((q.peak - b).abs() < 0.01, "peak {} vs {b}", q.peak);
            assert!(
                q.decided >= q.peak && q.decided - q.peak <= MAX_LATENCY,
                "latency {}",
                q.decided - q.peak
            );
        }
    }
}

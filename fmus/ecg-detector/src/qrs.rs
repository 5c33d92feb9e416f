//! Causal QRS detection on the dyadic wavelet transform (after Bahoura et al.
//! 1997 and Bebek 2008 section 4.3): a QRS complex makes a pair of modulus
//! maxima of opposite sign at scale 2^4 (and 2^3) within a QRS width; the R
//! peak is the zero crossing between them, the maximum of the smoothed signal.
//!
//! The signal is resampled causally (linear interpolation) to the working rate
//! of 250 Hz, for which the scales were chosen. Thresholds follow the QRS
//! amplitudes seen (an exponential average), a refractory period stops double
//! detections, and a candidate soon after a QRS with much smaller slopes is
//! taken for a T wave. A decision is made when the second maximum of the pair
//! is confirmed, one working sample after it: the latency is the scale's delay
//! plus the half-width of the pair, never more than [`MAX_LATENCY`].

use crate::wavelet::{Dyadic, LEVELS};

/// The working rate (Hz).
pub const WORKING_RATE: f64 = 250.0;
/// No decision comes later than this after its R peak (s).
pub const MAX_LATENCY: f64 = 0.3;

/// Tunable settings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Settings {
    /// A maximum counts at scale 2^4 if above this fraction of the QRS level.
    pub threshold: f64,
    /// The pair must also show at 2^3 above this fraction of its QRS level.
    pub threshold_3: f64,
    /// Longest pair separation (s): the QRS width.
    pub pair_width: f64,
    /// No second QRS within this time (s).
    pub refractory: f64,
    /// Candidates within this time after a QRS (s) ...
    pub t_window: f64,
    /// ... with slopes below this fraction of that QRS are T waves.
    pub t_ratio: f64,
    /// Weight of each new QRS in the level averages.
    pub adapt: f64,
}

impl Default for Settings {
    fn default() -> Settings {
        Settings {
            threshold: 0.3,
            threshold_3: 0.25,
            pair_width: 0.12,
            refractory: 0.2,
            t_window: 0.36,
            t_ratio: 0.5,
            adapt: 0.125,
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

#[derive(Clone, Copy, Debug, PartialEq)]
struct Extremum {
    n: u64,
    value: f64,
}

/// The streaming detector.
#[derive(Clone, Debug, PartialEq)]
pub struct QrsDetector {
    s: Settings,
    fs: f64,
    input_n: u64,
    prev_input: f64,
    next_work: u64,
    wt: Dyadic,
    w: [[f64; 3]; LEVELS],
    n: u64,
    last: Option<Extremum>,
    /// Largest |W_2^3| since the last significant extremum.
    w3_since: f64,
    level4: f64,
    level3: f64,
    learning_max: (f64, f64),
    last_qrs: Option<(f64, f64)>,
}

impl QrsDetector {
    /// A detector for an input sampled at `fs` Hz.
    pub fn new(fs: f64, s: Settings) -> QrsDetector {
        QrsDetector {
            s,
            fs,
            input_n: 0,
            prev_input: 0.0,
            next_work: 0,
            wt: Dyadic::new(),
            w: [[0.0; 3]; LEVELS],
            n: 0,
            last: None,
            w3_since: 0.0,
            level4: 0.0,
            level3: 0.0,
            learning_max: (0.0, 0.0),
            last_qrs: None,
        }
    }

    /// Pushes one input sample (mV); returns the QRS decided at it, if any.
    pub fn push(&mut self, x: f64) -> Option<Qrs> {
        let t_in = self.input_n as f64 / self.fs;
        let prev = if self.input_n == 0 {
            x
        } else {
            self.prev_input
        };
        let mut found = None;
        // Working samples up to this input time, linearly interpolated.
        while self.next_work as f64 / WORKING_RATE <= t_in + 1e-12 {
            let tw = self.next_work as f64 / WORKING_RATE;
            let u = if self.input_n == 0 {
                1.0
            } else {
                1.0 - (t_in - tw) * self.fs
            };
            let v = prev + u.clamp(0.0, 1.0) * (x - prev);
            self.next_work += 1;
            if let Some(q) = self.work(v) {
                found = Some(Qrs { decided: t_in, ..q });
            }
        }
        self.prev_input = x;
        self.input_n += 1;
        found
    }

    fn work(&mut self, v: f64) -> Option<Qrs> {
        let w = self.wt.push(v);
        for (k, wk) in w.iter().enumerate() {
            self.w[k] = [self.w[k][1], self.w[k][2], *wk];
        }
        let n = self.n;
        self.n += 1;
        let (w3, w4) = (self.w[2], self.w[3]);
        self.w3_since = self.w3_since.max(w3[2].abs());
        let learning = (n as f64) < WORKING_RATE;
        if learning {
            self.learning_max = (
                self.learning_max.0.max(w4[2].abs()),
                self.learning_max.1.max(w3[2].abs()),
            );
            if n + 1 == WORKING_RATE as u64 {
                self.level4 = 0.6 * self.learning_max.0;
                self.level3 = 0.6 * self.learning_max.1;
            }
        }
        // A local extremum of W_2^4 at n − 1.
        let (a, b, c) = (w4[0], w4[1], w4[2]);
        if !((b > a && b >= c) || (b < a && b <= c)) || n < 2 {
            return None;
        }
        if learning || b.abs() < self.s.threshold * self.level4 {
            return None;
        }
        let e = Extremum { n: n - 1, value: b };
        let width = (self.s.pair_width * WORKING_RATE) as u64;
        let pair = match self.last {
            Some(l) if l.value.signum() != e.value.signum() && e.n - l.n <= width => Some(l),
            Some(l)
                if l.value.signum() == e.value.signum()
                    && e.n - l.n <= width
                    && l.value.abs() >= e.value.abs() =>
            {
                // Keep the larger maximum of the same sign.
                return None;
            }
            _ => None,
        };
        let Some(first) = pair else {
            self.last = Some(e);
            self.w3_since = w3[2].abs();
            return None;
        };
        self.last = None;
        let slope3 = self.w3_since;
        self.w3_since = 0.0;
        if slope3 < self.s.threshold_3 * self.level3 {
            return None;
        }
        // The zero crossing between the pair, at scale 2^4, less its delay.
        let zc = first.n as f64
            + (e.n - first.n) as f64 * first.value.abs() / (first.value.abs() + e.value.abs());
        let peak = (zc - Dyadic::delay(4)) / WORKING_RATE;
        let amp = first.value.abs().min(e.value.abs());
        if let Some((t_last, amp_last)) = self.last_qrs {
            if peak - t_last < self.s.refractory {
                return None;
            }
            if peak - t_last < self.s.t_window && amp < self.s.t_ratio * amp_last {
                return None;
            }
        }
        let r = self.s.adapt;
        self.level4 = (1.0 - r) * self.level4 + r * amp;
        self.level3 = (1.0 - r) * self.level3 + r * slope3;
        self.last_qrs = Some((peak, amp));
        Some(Qrs { peak, decided: 0.0 })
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

//! T and P waves after the QRS complexes (Bebek 2008 section 4.3: T at scales
//! 2^4/2^5, P at 2^4, each a pair of modulus maxima of opposite sign whose
//! zero crossing is the wave's peak; Martinez et al. 2004 use the same rule).
//!
//! After each QRS at R_k the T wave is searched in
//! [R_k + 100 ms, R_k + min(450 ms, 0.6 RR)], and decided as soon as that
//! window has passed through the transform; the P wave of beat k + 1 is
//! searched in [R_{k+1} − 300 ms, R_{k+1} − 70 ms], and decided when that QRS
//! is. A wave counts if its pair is at least a fraction of the QRS's size at
//! the same scale.

use std::collections::VecDeque;

use crate::qrs::{Qrs, QrsDetector, Settings, WORKING_RATE};
use crate::resample::Resampler;
use crate::state::{Persist, get_deque, get_opt, put_deque, put_opt};
use crate::wavelet::Dyadic;
use armc_fmi2::{StateError, StateReader, StateWriter};

/// What a detection is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// A QRS complex (its R peak).
    Qrs,
    /// A T wave (its peak).
    T,
    /// A P wave (its peak).
    P,
}

impl Kind {
    /// The declared maximum decision latency (s): no decision on a wave comes
    /// later than this after its peak. QRS: [`crate::qrs::MAX_LATENCY`]. T:
    /// its window ends at most 450 ms after R and is decided once W_2^4 has
    /// passed it (58 ms of filter delay, 2 samples of extremum test), at the
    /// earliest 100 ms after R. P: decided with the next QRS, at least 50 ms
    /// before which it lies.
    pub fn max_latency(self) -> f64 {
        match self {
            Kind::Qrs => crate::qrs::MAX_LATENCY,
            Kind::T => 0.45,
            Kind::P => crate::qrs::MAX_LATENCY + 0.3,
        }
    }
}

/// One detected wave (times in seconds of the input).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Wave {
    /// What it is.
    pub kind: Kind,
    /// Where its peak is.
    pub peak: f64,
    /// When it was decided.
    pub decided: f64,
}

/// Wave windows and thresholds.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WaveSettings {
    /// T window after R (s): start, and end at most.
    pub t_window: (f64, f64),
    /// T window end at most this fraction of the mean RR.
    pub t_rr: f64,
    /// P window before R (s): from, to.
    pub p_window: (f64, f64),
    /// A T pair counts if at least this fraction of the QRS pair at 2^4.
    pub t_threshold: f64,
    /// A P pair counts if at least this fraction of the QRS pair at 2^4.
    pub p_threshold: f64,
    /// Once a few P waves are known, a P counts only if its PR interval is
    /// within this of their median (s): a real P leads its QRS steadily.
    pub pr_tolerance: f64,
}

impl Default for WaveSettings {
    fn default() -> WaveSettings {
        WaveSettings {
            t_window: (0.1, 0.45),
            t_rr: 0.6,
            p_window: (0.3, 0.05),
            t_threshold: 0.01,
            p_threshold: 0.04,
            pr_tolerance: 0.06,
        }
    }
}

/// QRS, T and P detection on one signal.
#[derive(Clone, Debug, PartialEq)]
pub struct WaveDetector {
    qrs: QrsDetector,
    s: WaveSettings,
    resampler: Resampler,
    /// Working-rate W_2^4 (index = working sample), the last few seconds.
    w4: VecDeque<f64>,
    /// Working-rate signal samples, aligned with `w4`'s indices minus the delay.
    xs: VecDeque<f64>,
    w4_start: u64,
    wt: Dyadic,
    /// The last QRS (R time), its pair size at 2^4, and the T search pending.
    last_r: Option<f64>,
    qrs_size: f64,
    t_pending: Option<(f64, f64)>,
    rr_mean: f64,
    /// PR intervals of the recent P waves (s).
    pr: VecDeque<f64>,
}

const KEEP: usize = 3 * WORKING_RATE as usize;

impl WaveDetector {
    /// A detector for an input sampled at `fs` Hz.
    pub fn new(fs: f64, qrs: Settings, s: WaveSettings) -> WaveDetector {
        WaveDetector {
            qrs: QrsDetector::new(fs, qrs),
            s,
            resampler: Resampler::new(fs),
            w4: VecDeque::new(),
            xs: VecDeque::new(),
            w4_start: 0,
            wt: Dyadic::new(),
            last_r: None,
            qrs_size: 0.0,
            t_pending: None,
            rr_mean: 0.0,
            pr: VecDeque::new(),
        }
    }

    /// W_2^4 at the signal's working sample `m` (delay removed), if kept.
    fn w4_at(&self, m: f64) -> Option<f64> {
        let i = (m + Dyadic::delay(4)).round() as i64 - self.w4_start as i64;
        (i >= 0).then(|| self.w4.get(i as usize).copied()).flatten()
    }

    /// The signal at working sample `m` (integer), if kept.
    fn x_at(&self, m: i64) -> Option<f64> {
        let i = m - self.w4_start as i64;
        (i >= 0).then(|| self.xs.get(i as usize).copied()).flatten()
    }

    /// The wave's peak between the pair's extrema at working samples m1 < m2:
    /// the signal's largest deviation from the chord between them.
    fn peak_between(&self, m1: f64, m2: f64) -> Option<f64> {
        let (a, b) = (m1.round() as i64, m2.round() as i64);
        let (xa, xb) = (self.x_at(a)?, self.x_at(b)?);
        let mut best = (a, -1.0);
        for m in a..=b {
            let chord = xa + (xb - xa) * (m - a) as f64 / (b - a).max(1) as f64;
            let d = (self.x_at(m)? - chord).abs();
            if d > best.1 {
                best = (m, d);
            }
        }
        Some(best.0 as f64 / WORKING_RATE)
    }

    /// The largest opposite-sign pair of W_2^4 extrema in the signal-time
    /// window [a, b] (s): (zero-crossing time, pair size).
    fn pair_in(&self, a: f64, b: f64) -> Option<(f64, f64)> {
        let (ma, mb) = ((a * WORKING_RATE).ceil(), (b * WORKING_RATE).floor());
        let mut ext: Vec<(f64, f64)> = Vec::new();
        let mut m = ma + 1.0;
        while m < mb {
            let (p, c, n) = (self.w4_at(m - 1.0)?, self.w4_at(m)?, self.w4_at(m + 1.0)?);
            if (c > p && c >= n) || (c < p && c <= n) {
                ext.push((m, c));
            }
            m += 1.0;
        }
        let mut best: Option<(f64, f64)> = None;
        for (i, (m1, v1)) in ext.iter().enumerate() {
            for (m2, v2) in ext.iter().skip(i + 1) {
                if v1.signum() == v2.signum() {
                    continue;
                }
                let size = v1.abs().min(v2.abs());
                if best.is_none_or(|(_, s)| size > s) {
                    // The peak between them; the zero crossing where the signal is short.
                    let zc = m1 + (m2 - m1) * v1.abs() / (v1.abs() + v2.abs());
                    let peak = self.peak_between(*m1, *m2).unwrap_or(zc / WORKING_RATE);
                    best = Some((peak, size));
                }
            }
        }
        best
    }

    /// Pushes one input sample; returns what was decided at it.
    pub fn push(&mut self, x: f64) -> Vec<Wave> {
        let (t_in, due) = self.resampler.push(x);
        for v in due {
            let w = self.wt.push(v);
            self.w4.push_back(w[3]);
            self.xs.push_back(v);
            if self.w4.len() > KEEP {
                self.w4.pop_front();
                self.xs.pop_front();
                self.w4_start += 1;
            }
        }
        let mut out = Vec::new();
        // The transform has reached signal time `now_signal`.
        let now_signal =
            (self.resampler.working_samples() as f64 - 1.0 - Dyadic::delay(4) - 1.0) / WORKING_RATE;
        if let Some((a, b)) = self.t_pending
            && now_signal >= b
        {
            self.t_pending = None;
            if let Some((peak, size)) = self.pair_in(a, b)
                && size >= self.s.t_threshold * self.qrs_size
            {
                out.push(Wave {
                    kind: Kind::T,
                    peak,
                    decided: t_in,
                });
            }
        }
        if let Some(Qrs { peak: r, .. }) = self.qrs.push(x) {
            // This QRS's size at 2^4, its pair around R: the scale P and T
            // waves are measured against.
            if let Some((_, size)) = self.pair_in(r - 0.06, r + 0.06) {
                self.qrs_size = if self.qrs_size == 0.0 {
                    size
                } else {
                    0.875 * self.qrs_size + 0.125 * size
                };
            }
            if let Some(prev_r) = self.last_r {
                let rr = r - prev_r;
                self.rr_mean = if self.rr_mean == 0.0 {
                    rr
                } else {
                    0.875 * self.rr_mean + 0.125 * rr
                };
                // P of this beat, not overlapping the previous T window.
                let t_end = prev_r + self.t_end();
                let a = (r - self.s.p_window.0).max(t_end);
                let b = r - self.s.p_window.1;
                if b > a
                    && let Some((peak, size)) = self.pair_in(a, b)
                    && size >= self.s.p_threshold * self.qrs_size
                {
                    let pr = r - peak;
                    if self.steady_pr(pr) {
                        out.push(Wave {
                            kind: Kind::P,
                            peak,
                            decided: t_in,
                        });
                    }
                    self.pr.push_back(pr);
                    if self.pr.len() > 8 {
                        self.pr.pop_front();
                    }
                }
            }
            out.push(Wave {
                kind: Kind::Qrs,
                peak: r,
                decided: t_in,
            });
            self.last_r = Some(r);
            self.t_pending = Some((r + self.s.t_window.0, r + self.t_end()));
        }
        out
    }

    /// Whether `pr` agrees with the median of the recent PR intervals (true
    /// while fewer than three are known).
    fn steady_pr(&self, pr: f64) -> bool {
        if self.pr.len() < 3 {
            return true;
        }
        let mut v: Vec<f64> = self.pr.iter().copied().collect();
        v.sort_by(f64::total_cmp);
        (pr - v[v.len() / 2]).abs() <= self.s.pr_tolerance
    }

    fn t_end(&self) -> f64 {
        let rr = if self.rr_mean > 0.0 {
            self.rr_mean
        } else {
            0.8
        };
        self.s.t_window.1.min(self.s.t_rr * rr)
    }
}
impl Persist for WaveDetector {
    fn save(&self, w: &mut StateWriter) {
        self.qrs.save(w);
        self.resampler.save(w);
        self.wt.save(w);
        for q in [&self.w4, &self.xs, &self.pr] {
            put_deque(w, q);
        }
        w.put_u64(self.w4_start);
        put_opt(w, self.last_r.map(|t| [t]));
        w.put_f64(self.qrs_size);
        put_opt(w, self.t_pending.map(|(a, b)| [a, b]));
        w.put_f64(self.rr_mean);
    }

    fn load(&mut self, r: &mut StateReader<'_>) -> Result<(), StateError> {
        self.qrs.load(r)?;
        self.resampler.load(r)?;
        self.wt.load(r)?;
        self.w4 = get_deque(r, KEEP, "W_2^4 window")?;
        self.xs = get_deque(r, KEEP, "wave signal window")?;
        self.pr = get_deque(r, 8, "PR intervals")?;
        self.w4_start = r.u64("wave window start")?;
        self.last_r = get_opt::<1>(r, "last R")?.map(|[t]| t);
        self.qrs_size = r.f64("QRS size at 2^4")?;
        self.t_pending = get_opt::<2>(r, "T window")?.map(|[a, b]| (a, b));
        self.rr_mean = r.f64("wave mean RR")?;
        Ok(())
    }
}

//! T and P waves after the QRS complexes (Bebek 2008 section 4.3: T at scales
//! 2^4/2^5, P at 2^4, each a pair of modulus maxima of opposite sign whose
//! zero crossing is the wave's peak; Martinez et al. 2004 use the same rule).
//!
//! After each QRS at R_k the T wave is searched in
//! [max(R_k + 100 ms, QRS offset + 40 ms), R_k + min(450 ms, 0.6 RR)], and
//! decided as soon as that window has passed through the transform; the P
//! wave of beat k + 1 is searched in [R_{k+1} − 300 ms, min(R_{k+1} − 50 ms,
//! QRS onset − 10 ms)] (never before the previous T window's end), and
//! decided when that QRS is. The QRS onset and offset come from W_2^2, as in
//! Martinez et al. 2004: the first and last modulus maxima of the complex
//! (at least a quarter of its largest), then the sample before (onset) or
//! after (offset) where |W_2^2| falls below 15 % of that maximum's. For a
//! normal QRS the fixed bounds hold; a wide one (bundle branch block, a
//! ventricular beat) moves them, so that its tail is not taken for a T wave
//! nor its start for a P. A wave counts if its pair is at least a fraction
//! of the QRS's size at the same scale.
//!
//! A P wave leads its QRS by a steady PR interval, so after the first beat a
//! P pair counts only within [`WaveSettings::pr_tolerance`] of the median PR
//! of the last [`PR_HISTORY`] beats (the largest pair of each); the first
//! counts only with a PR in the normal range [`PR_RANGE`]. With an irregularly
//! irregular ventricular rhythm ([`irregular_rr`]: atrial fibrillation, where
//! the atria have no P wave) no P is reported.

use std::collections::VecDeque;

use crate::qrs::{Qrs, QrsDetector, Settings, WORKING_RATE};
use crate::resample::Resampler;
use crate::state::{Persist, expect_count, get_deque, get_opt, push_bounded, put_deque, put_opt};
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
    /// After the first beat a P counts only if its PR interval (P peak to R
    /// peak) is within this of the median of the recent beats' (s): a real P
    /// leads its QRS steadily.
    pub pr_tolerance: f64,
    /// The T window starts at least this long after the QRS offset (s).
    pub t_after_qrs: f64,
    /// The P window ends at least this long before the QRS onset (s).
    pub p_before_qrs: f64,
}

impl Default for WaveSettings {
    fn default() -> WaveSettings {
        WaveSettings {
            t_window: (0.1, 0.45),
            t_rr: 0.6,
            p_window: (0.3, 0.05),
            t_threshold: 0.01,
            p_threshold: 0.015,
            pr_tolerance: 0.05,
            t_after_qrs: 0.04,
            p_before_qrs: 0.01,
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
    /// Working-rate W_2^2, the same samples (the QRS onset and offset).
    w2: VecDeque<f64>,
    /// Working-rate signal samples, aligned with `w4`'s indices minus the delay.
    xs: VecDeque<f64>,
    w4_start: u64,
    wt: Dyadic,
    /// The last QRS (R time), its pair size at 2^4, and the T search pending.
    last_r: Option<f64>,
    qrs_size: f64,
    t_pending: Option<(f64, f64)>,
    rr_mean: f64,
    /// The recent beats' PR intervals (s), [`PR_HISTORY`] at most.
    pr: VecDeque<f64>,
    /// The recent RR intervals (s), [`RR_HISTORY`] at most.
    rr: VecDeque<f64>,
}

const KEEP: usize = 3 * WORKING_RATE as usize;

/// The PR intervals (P peak to R peak, s) of the recent beats whose median a
/// P wave must agree with: the largest pair in the P window of each.
pub const PR_HISTORY: usize = 3;

/// The PR interval (P peak to R peak, s) a P wave must have while there is
/// no history: P onset to QRS onset is normally 120–200 ms, and the P peak
/// and the R peak each lie some 20–50 ms after their onsets.
pub const PR_RANGE: (f64, f64) = (0.11, 0.21);

/// A modulus maximum of W_2^2 belongs to the QRS complex if at least this
/// fraction of the complex's largest.
pub const QRS_MAXIMUM: f64 = 0.25;

/// The QRS onset and offset: where |W_2^2| falls below this fraction of the
/// complex's first or last maximum.
pub const QRS_EDGE: f64 = 0.15;

/// RR intervals kept for [`irregular_rr`]: eight successive changes.
const RR_HISTORY: usize = 9;

/// Whether the ventricular rhythm is irregularly irregular, as in atrial
/// fibrillation: at least three of the last eight successive RR changes
/// exceed 20 % of the pair's mean. A sinus arrhythmia changes by a few per
/// cent per beat; a premature beat makes two changes (short, then back), or
/// three with a compensatory pause, and then its P waves are not reported
/// for as many beats as it takes to leave the history (on LUDB 1-100 this
/// costs a few P waves and removes some 30 false ones in atrial
/// fibrillation).
pub fn irregular_rr(rr: &VecDeque<f64>) -> bool {
    let changes = rr
        .iter()
        .zip(rr.iter().skip(1))
        .filter(|(a, b)| (*b - *a).abs() > 0.2 * 0.5 * (*a + *b))
        .count();
    changes >= 3
}

impl WaveDetector {
    /// A detector for an input sampled at `fs` Hz.
    pub fn new(fs: f64, qrs: Settings, s: WaveSettings) -> WaveDetector {
        WaveDetector {
            qrs: QrsDetector::new(fs, qrs),
            s,
            resampler: Resampler::new(fs),
            w4: VecDeque::new(),
            w2: VecDeque::new(),
            xs: VecDeque::new(),
            w4_start: 0,
            wt: Dyadic::new(),
            last_r: None,
            qrs_size: 0.0,
            t_pending: None,
            rr_mean: 0.0,
            pr: VecDeque::new(),
            rr: VecDeque::new(),
        }
    }

    /// W_2^4 at the signal's working sample `m` (delay removed), if kept.
    fn w4_at(&self, m: f64) -> Option<f64> {
        let i = (m + Dyadic::delay(4)).round() as i64 - self.w4_start as i64;
        (i >= 0).then(|| self.w4.get(i as usize).copied()).flatten()
    }

    /// W_2^2 at the signal's working sample `m` (integer, delay removed), if kept.
    fn w2_at(&self, m: i64) -> Option<f64> {
        let i = m + Dyadic::delay(2).round() as i64 - self.w4_start as i64;
        (i >= 0).then(|| self.w2.get(i as usize).copied()).flatten()
    }

    /// The QRS onset (`after` false) or offset (true) of the complex whose
    /// R peak is at `r` (s), from W_2^2: the first (last) modulus maximum of
    /// at least [`QRS_MAXIMUM`] of the largest in [R − 120 ms, R + 120 ms],
    /// then the first sample before (after) it, within 80 ms, where |W_2^2|
    /// falls below [`QRS_EDGE`] of that maximum's. None where the window is
    /// not kept or no edge is found.
    fn qrs_edge(&self, r: f64, after: bool) -> Option<f64> {
        let rm = (r * WORKING_RATE).round() as i64;
        let span = (0.12 * WORKING_RATE).round() as i64;
        let reach = (0.08 * WORKING_RATE).round() as i64;
        let a = |m: i64| self.w2_at(m).map(f64::abs);
        let mut largest = 0.0f64;
        for m in rm - span..=rm + span {
            largest = largest.max(a(m)?);
        }
        if largest == 0.0 {
            return None;
        }
        // The outermost significant maximum on the requested side.
        let mut maxima = (rm - span + 1..rm + span).filter(|&m| {
            let (p, c, n) = (a(m - 1), a(m), a(m + 1));
            matches!((p, c, n), (Some(p), Some(c), Some(n)) if c >= p && c > n && c >= QRS_MAXIMUM * largest)
        });
        let edge_of = if after {
            maxima.next_back()
        } else {
            maxima.next()
        }?;
        let level = QRS_EDGE * a(edge_of)?;
        let dir = if after { 1 } else { -1 };
        (1..=reach)
            .map(|j| edge_of + dir * j)
            .find(|&m| a(m).is_some_and(|v| v < level))
            .map(|m| m as f64 / WORKING_RATE)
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
    /// window [a, b] (s): (peak time, pair size).
    fn pair_in(&self, a: f64, b: f64) -> Option<(f64, f64)> {
        let pairs = self.pairs_in(a, b)?;
        let best = largest(pairs.iter().map(|p| (p, p.size)))?.0;
        Some((self.peak_of(best), best.size))
    }

    /// The wave's peak for a pair: the signal's largest deviation from the
    /// chord between its extrema, or the zero crossing where the signal is
    /// not kept.
    fn peak_of(&self, p: &Pair) -> f64 {
        self.peak_between(p.m1, p.m2)
            .unwrap_or(p.zero_crossing / WORKING_RATE)
    }

    /// Every opposite-sign pair of W_2^4 extrema in the signal-time window
    /// [a, b] (s); None if the window is not kept.
    fn pairs_in(&self, a: f64, b: f64) -> Option<Vec<Pair>> {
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
        let mut pairs = Vec::new();
        for (i, (m1, v1)) in ext.iter().enumerate() {
            for (m2, v2) in ext.iter().skip(i + 1) {
                if v1.signum() == v2.signum() {
                    continue;
                }
                pairs.push(Pair {
                    m1: *m1,
                    m2: *m2,
                    zero_crossing: m1 + (m2 - m1) * v1.abs() / (v1.abs() + v2.abs()),
                    size: v1.abs().min(v2.abs()),
                });
            }
        }
        Some(pairs)
    }

    /// The QRS detector's noise ratio ([`QrsDetector::noise_ratio`]).
    pub fn noise_ratio(&self) -> f64 {
        self.qrs.noise_ratio()
    }

    /// Checks a restored detector's counts against the `inputs` samples
    /// taken (its QRS detector's too): the resampler's, the transform's
    /// position, and the windows' start, which with their length makes the
    /// working count.
    pub fn check_counts(&self, inputs: u64) -> Result<(), StateError> {
        self.qrs.check_counts(inputs)?;
        self.resampler.check_counts(inputs)?;
        let n = self.resampler.working_samples();
        expect_count("wave wavelet position", self.wt.position(), n)?;
        let len = self.w4.len() as u64;
        if self.w2.len() as u64 != len || self.xs.len() as u64 != len {
            return Err(StateError(format!(
                "wave windows of {len}, {} and {} samples: they are one window",
                self.w2.len(),
                self.xs.len()
            )));
        }
        expect_count("wave window start", self.w4_start, n.saturating_sub(len))
    }

    /// Pushes one input sample; returns what was decided at it.
    pub fn push(&mut self, x: f64) -> Vec<Wave> {
        let (t_in, due) = self.resampler.push(x);
        for v in due {
            let w = self.wt.push(v);
            self.w4.push_back(w[3]);
            self.w2.push_back(w[1]);
            self.xs.push_back(v);
            if self.w4.len() > KEEP {
                self.w4.pop_front();
                self.w2.pop_front();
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
            // The window starts after the QRS's offset (its tail is no T).
            let r = a - self.s.t_window.0;
            let a = match self.qrs_edge(r, true) {
                Some(off) => a.max(off + self.s.t_after_qrs),
                None => a,
            };
            if a < b
                && let Some((peak, size)) = self.pair_in(a, b)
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
                push_bounded(&mut self.rr, rr, RR_HISTORY);
                // P of this beat, not overlapping the previous T window.
                let t_end = prev_r + self.t_end();
                let a = (r - self.s.p_window.0).max(t_end);
                // The window ends before the QRS's onset (its start is no P).
                let b = match self.qrs_edge(r, false) {
                    Some(on) => (r - self.s.p_window.1).min(on - self.s.p_before_qrs),
                    None => r - self.s.p_window.1,
                };
                if b > a
                    && let Some(pairs) = self.pairs_in(a, b)
                    && let Some((largest, _)) = largest(pairs.iter().map(|p| (p, p.size)))
                {
                    let largest_peak = self.peak_of(largest);
                    if let Some(peak) = self.p_wave(r, &pairs) {
                        out.push(Wave {
                            kind: Kind::P,
                            peak,
                            decided: t_in,
                        });
                    }
                    push_bounded(&mut self.pr, r - largest_peak, PR_HISTORY);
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

    /// The P wave of the QRS at `r` among the `pairs` of its window, if any:
    /// the largest pair at least `p_threshold` of the QRS's size whose PR
    /// interval agrees with the recent beats' median, or with [`PR_RANGE`]
    /// at the first beat; none in an irregular rhythm.
    fn p_wave(&self, r: f64, pairs: &[Pair]) -> Option<f64> {
        if irregular_rr(&self.rr) {
            return None;
        }
        let expected = |pr: f64| match median(&self.pr) {
            Some(m) => (pr - m).abs() <= self.s.pr_tolerance,
            None => (PR_RANGE.0..=PR_RANGE.1).contains(&pr),
        };
        let min_size = self.s.p_threshold * self.qrs_size;
        let fitting = pairs
            .iter()
            .filter(|p| p.size >= min_size)
            .map(|p| (self.peak_of(p), p.size))
            .filter(|(peak, _)| expected(r - peak));
        largest(fitting).map(|(peak, _)| peak)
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
/// An opposite-sign pair of W_2^4 modulus maxima at working samples m1 < m2.
#[derive(Clone, Copy, Debug)]
struct Pair {
    m1: f64,
    m2: f64,
    /// Where W_2^4 crosses zero between them, interpolated (working samples).
    zero_crossing: f64,
    /// The smaller of the two moduli.
    size: f64,
}

/// The item of largest size in (item, size) pairs (the first of equals).
fn largest<T>(pairs: impl IntoIterator<Item = (T, f64)>) -> Option<(T, f64)> {
    pairs.into_iter().fold(None, |best, p| match best {
        Some((_, s)) if p.1 <= s => best,
        _ => Some(p),
    })
}

/// The median of `v` (the upper one of an even count), None when empty.
fn median(v: &VecDeque<f64>) -> Option<f64> {
    let mut s: Vec<f64> = v.iter().copied().collect();
    s.sort_by(f64::total_cmp);
    s.get(s.len() / 2).copied()
}

impl Persist for WaveDetector {
    fn save(&self, w: &mut StateWriter) {
        self.qrs.save(w);
        self.resampler.save(w);
        self.wt.save(w);
        for q in [&self.w4, &self.w2, &self.xs, &self.pr, &self.rr] {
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
        self.w2 = get_deque(r, KEEP, "W_2^2 window")?;
        self.xs = get_deque(r, KEEP, "wave signal window")?;
        self.pr = get_deque(r, PR_HISTORY, "PR intervals")?;
        self.rr = get_deque(r, RR_HISTORY, "wave RR intervals")?;
        self.w4_start = r.u64("wave window start")?;
        self.last_r = get_opt::<1>(r, "last R")?.map(|[t]| t);
        self.qrs_size = r.f64("QRS size at 2^4")?;
        self.t_pending = get_opt::<2>(r, "T window")?.map(|[a, b]| (a, b));
        self.rr_mean = r.f64("wave mean RR")?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_signal::{beat_train, beats_at};

    fn waves(fs: f64, x: &[f64]) -> Vec<Wave> {
        let mut d = WaveDetector::new(fs, Settings::default(), WaveSettings::default());
        x.iter().flat_map(|v| d.push(*v)).collect()
    }

    #[test]
    fn every_p_of_a_regular_train_is_found_where_it_is() {
        // beat_train: a P wave 160 ms before each R (inside PR_RANGE).
        let fs = 500.0;
        let (x, beats) = beat_train(fs, 20.0, 0.83);
        let found = waves(fs, &x);
        let of = |k: Kind| -> Vec<f64> {
            found
                .iter()
                .filter(|w| w.kind == k)
                .map(|w| w.peak)
                .collect()
        };
        let (qrs, p) = (of(Kind::Qrs), of(Kind::P));
        // Every QRS after the detector's first has its P, 160 ms before the true R.
        assert!(qrs.len() >= beats.len() - 4, "{} QRS", qrs.len());
        assert_eq!(p.len(), qrs.len() - 1, "{p:?}");
        for (f, r) in p.iter().zip(&qrs[1..]) {
            let b = beats
                .iter()
                .copied()
                .min_by(|a, b| (a - r).abs().total_cmp(&(b - r).abs()))
                .unwrap();
            assert!(
                (f - (b - 0.16)).abs() <= 0.008,
                "P at {f}, true {}",
                b - 0.16
            );
        }
    }

    /// The regular train's beats, or with a wide QRS: an S wave of −0.8 mV
    /// (σ 18 ms) 90 ms after each R, as in a bundle branch block, so that
    /// the complex lasts to about R + 145 ms.
    fn train(fs: f64, wide: bool) -> (Vec<f64>, Vec<f64>) {
        let (mut x, beats) = beat_train(fs, 12.0, 0.83);
        if wide {
            for (i, v) in x.iter_mut().enumerate() {
                let t = i as f64 / fs;
                for b in &beats {
                    let d = t - b - 0.09;
                    *v -= 0.8 * (-d * d / (2.0 * 0.018 * 0.018)).exp();
                }
            }
        }
        (x, beats)
    }

    #[test]
    fn qrs_onset_and_offset_bound_the_complex() {
        // The Gaussian R of σ 10 ms: |W_2^2| (a smoothed derivative) falls
        // to 15 % of its outer maxima some 20-40 ms either side of R; the
        // wide complex's offset follows its S wave.
        let fs = 500.0;
        for (wide, off_range) in [(false, (0.015, 0.06)), (true, (0.11, 0.19))] {
            let (x, beats) = train(fs, wide);
            let mut d = WaveDetector::new(fs, Settings::default(), WaveSettings::default());
            let b = beats[8];
            for v in &x[..((b + 0.6) * fs) as usize] {
                d.push(*v);
            }
            let on = d.qrs_edge(b, false).expect("onset") - b;
            let off = d.qrs_edge(b, true).expect("offset") - b;
            assert!((-0.06..=-0.015).contains(&on), "wide {wide}: onset {on}");
            assert!(
                (off_range.0..=off_range.1).contains(&off),
                "wide {wide}: offset {off}"
            );
        }
    }

    #[test]
    fn a_wide_qrs_tail_is_not_taken_for_its_t_wave() {
        // Every T found is the train's, 250 ms after its R (within 12 ms),
        // and one is found for nearly every beat. With the T window at
        // R + 100 ms whatever the offset (t_after_qrs = −1 s), the S wave's
        // return to the baseline is taken for the T: the second beat's T at
        // 2.064 s, 234 ms after its R at 1.83 s, where it is at 2.08 s.
        let fs = 500.0;
        let (x, beats) = train(fs, true);
        let found = waves(fs, &x);
        // After the first beat: while learning, the detector takes the first
        // beat's P wave for its QRS (and so its R for a T).
        let ts: Vec<f64> = found
            .iter()
            .filter(|w| w.kind == Kind::T && w.peak > beats[1])
            .map(|w| w.peak)
            .collect();
        assert!(
            ts.len() + 3 >= beats.len(),
            "{} T for {} beats",
            ts.len(),
            beats.len()
        );
        for t in &ts {
            let b = beats
                .iter()
                .copied()
                .min_by(|a, b| (t - 0.25 - a).abs().total_cmp(&(t - 0.25 - b).abs()))
                .unwrap();
            assert!((t - b - 0.25).abs() <= 0.012, "T at {t}, R at {b}");
        }
    }

    #[test]
    fn the_rr_changes_that_make_a_rhythm_irregular() {
        let q = |v: &[f64]| v.iter().copied().collect::<VecDeque<f64>>();
        assert!(!irregular_rr(&q(&[1.0; 9])));
        // A sinus arrhythmia: 5 % per beat.
        assert!(!irregular_rr(&q(&[
            1.0, 1.05, 1.1, 1.05, 1.0, 0.95, 0.9, 0.95, 1.0
        ])));
        // A premature beat without a pause: 1 → 0.7 (35 %) → 1 (35 %), two changes.
        assert!(!irregular_rr(&q(&[
            1.0, 1.0, 1.0, 1.0, 0.7, 1.0, 1.0, 1.0, 1.0
        ])));
        // With a compensatory pause 1.3: three changes.
        assert!(irregular_rr(&q(&[
            1.0, 1.0, 1.0, 1.0, 0.7, 1.3, 1.0, 1.0, 1.0
        ])));
        // Atrial fibrillation.
        assert!(irregular_rr(&q(&[
            0.8, 1.1, 0.7, 0.75, 1.2, 0.9, 0.6, 0.62, 1.0
        ])));
    }

    #[test]
    fn no_p_wave_is_reported_in_an_irregularly_irregular_rhythm() {
        // The same beats (each with its P) at fibrillation-like intervals.
        let fs = 500.0;
        let rr = [0.8, 1.1, 0.7, 1.05, 0.75, 1.2, 0.9, 0.6, 1.0, 0.7, 1.1, 0.8];
        let beats: Vec<f64> = rr
            .iter()
            .scan(1.0, |t, r| {
                let b = *t;
                *t += r;
                Some(b)
            })
            .collect();
        let x = beats_at(fs, beats.last().unwrap() + 1.0, &beats);
        let found = waves(fs, &x);
        let qrs = found.iter().filter(|w| w.kind == Kind::Qrs).count();
        assert!(qrs >= beats.len() - 1, "{qrs} QRS of {}", beats.len());
        // Once four RR changes are known (the fifth beat on), at least three
        // exceed 20 %: no P after that.
        let late_p: Vec<f64> = found
            .iter()
            .filter(|w| w.kind == Kind::P && w.peak > beats[4])
            .map(|w| w.peak)
            .collect();
        assert!(late_p.is_empty(), "{late_p:?}");
        // Before it, P waves are found.
        assert!(found.iter().any(|w| w.kind == Kind::P && w.peak < beats[4]));
    }
}

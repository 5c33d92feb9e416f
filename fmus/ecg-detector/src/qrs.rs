//! Causal QRS detection on the dyadic wavelet transform (after Bahoura et al.
//! 1997 and Bebek 2008 section 4.3, with the decision rules of Pan and
//! Tompkins 1985).
//!
//! The signal is resampled causally (linear interpolation) to the working rate
//! of 250 Hz, for which the scales were chosen. At that rate the QRS complex
//! holds its energy at scales 2^2 and 2^3 (about 25 and 12 Hz), P and T waves
//! at 2^4 and 2^5: the feature `W_2^2² + 2 W_2^3²`, integrated over 110 ms,
//! rises for each QRS and hardly for P or T. Its peaks are classified against
//! a threshold between the running signal and noise peak levels (halved once
//! a QRS is 1.9 mean RR overdue: Pan-Tompkins' second threshold, forward
//! only); a refractory period stops double detections, and a peak soon after
//! a QRS with less than 0.55 of its slope is taken for a T wave, unless it
//! comes late in the RR interval and steep enough ([`EARLY_BEAT`]). The
//! learning time sets the levels, and its largest peak is a QRS if it can
//! still be decided in time. A peak is
//! decided when the feature has fallen to half of it; a falling tail that
//! never rose is no peak. The signal level is capped at twice the largest
//! feature of the last 2.5 mean RR intervals, so that the threshold follows
//! a shrinking signal. A small QRS (below [`Settings::doubt`] of the
//! recent largest) waits for a much larger candidate close behind it, which
//! displaces it (a tall P wave before its QRS). Every wait ends by
//! [`MAX_LATENCY`] after the R peak. The R peak is the largest deviation of
//! the signal from its local mean in the 180 ms before the feature's peak.

use std::collections::VecDeque;

use crate::resample::Resampler;
use crate::state::{
    Persist, count_of, expect_at_most, expect_count, get_deque, get_opt, push_bounded, put_deque,
    put_opt,
};
use crate::wavelet::{Dyadic, LEVELS};
use armc_fmi2::{StateError, StateReader, StateWriter};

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
    /// The first this many seconds set the levels; at their end, their
    /// largest peak is a QRS if it can still be decided in time.
    pub learning: f64,
    /// A QRS whose feature peak is below this fraction of the largest of the
    /// recent QRS peaks is doubtful: it waits (within the latency bound) for
    /// a larger one.
    pub doubt: f64,
    /// A doubtful QRS gives way to a candidate this many times larger within
    /// [`DISPLACE_WINDOW`] (a tall P wave before its QRS, record 108).
    pub displace: f64,
    /// In noise the threshold's fraction rises by this times the noise ratio
    /// above [`NOISE_FLOOR`] ([`QrsDetector::noise_ratio`]): noise peaks near
    /// the QRS peaks raise the bar instead of passing as beats. Off (0) by
    /// default: it trades missed beats for false ones (see the FMU's
    /// `noiseGain`).
    pub noise_gain: f64,
    /// In noise the T window, where a peak flatter than the last QRS is a T
    /// wave, reaches further into the R-R interval: at zero signal quality
    /// ([`quality`]) to this fraction of the mean RR (0: it stays
    /// [`Settings::t_window`]). A noise peak between beats passes the
    /// threshold more often than a real beat comes early, and an early beat
    /// is steep.
    pub noise_t_reach: f64,
    /// An early small candidate ([`SPIKE`]) whose finest scale (2^1) is more
    /// than this times the recent QRS complexes' ratio of the finest to the
    /// QRS scale (2^3) is noise, not a beat (0: off). Muscle and electrode
    /// noise between beats is steep but narrow; a small early beat (the
    /// aberrant beats of record 201) keeps its QRS's spectrum. Chosen with
    /// SPIKE on synthesised noise over MIT-BIH 101, 106, 112, 115 and 122
    /// (muscle and electrode, 18/12/6 dB, seed 2; not 118 or 119) from the
    /// grid 0.7-0.9 / 0.2-0.4 / 1.5-3.0, as the most false beats removed less
    /// beats lost there, without a net loss on MIT-BIH DS1's clean records.
    pub noise_spike: f64,
    /// In noise an early small candidate ([`SPIKE`]) must clear the threshold
    /// by a margin that grows with the noise: it is a QRS only above
    /// thr · (1 + noise_margin · (noise ratio − [`NOISE_FLOOR`])⁺) (0: off).
    /// In clean ECG the noise ratio stays under the floor and nothing changes;
    /// noise peaks between beats clear the threshold narrowly (by 1.0-1.6
    /// times on the noise set below, where the small early beats of clean
    /// MIT-BIH DS1 clear it by 1.3-3.1 times at noise ratios under 0.05).
    /// Chosen on the same noise set as `noise_spike` (MIT-BIH 101, 106, 112,
    /// 115, 122; muscle and electrode, 18/12/6 dB, seed 2; not 118 or 119)
    /// from the grid 2, 3, 4, 6, 8, 12, 16, 24, as the most false beats
    /// removed less beats lost there, without a net loss on DS1's clean
    /// records.
    pub noise_margin: f64,
}

/// Noise ratios up to this are clean ECG (MIT-BIH DS1's clean stretches stay
/// below 0.07 at the 95th percentile).
pub const NOISE_FLOOR: f64 = 0.07;
/// At this noise ratio the signal quality is 0 (muscle noise at 6 dB SNR
/// reaches 0.1-0.3, electrode motion 0.2-0.5).
pub const NOISE_CEILING: f64 = 0.3;

/// The signal quality in [0, 1] of a noise ratio: 1 up to [`NOISE_FLOOR`],
/// falling linearly to 0 at [`NOISE_CEILING`].
pub fn quality(noise_ratio: f64) -> f64 {
    ((NOISE_CEILING - noise_ratio) / (NOISE_CEILING - NOISE_FLOOR)).clamp(0.0, 1.0)
}

/// A peak in the T window is nevertheless a QRS (an early ventricular or
/// aberrant beat, record 203) if it comes at least EARLY_BEAT.0 mean RR after
/// the last QRS, with at least EARLY_BEAT.1 of its slope and EARLY_BEAT.2
/// times the threshold: a T wave peaks at a fixed delay after its QRS, well
/// before that at the rates where the window matters, and is flatter.
const EARLY_BEAT: (f64, f64, f64) = (0.55, 0.35, 1.3);

/// A candidate may be a burst of noise ([`Settings::noise_spike`]) if it
/// comes before SPIKE.0 mean RR after the last QRS and its feature peak is
/// below SPIKE.1 of the recent QRS peaks' mean.
const SPIKE: (f64, f64) = (0.8, 0.4);

/// The largest of the last `n` entries of a window (0 if empty).
fn max_of_last(q: &VecDeque<f64>, n: usize) -> f64 {
    q.iter().rev().take(n).fold(0.0f64, |m, s| m.max(*s))
}

/// The mean of a history, if it has any entries.
fn mean(q: &VecDeque<f64>) -> Option<f64> {
    (!q.is_empty()).then(|| q.iter().sum::<f64>() / q.len() as f64)
}

/// A QRS is overdue this many mean RR intervals after the last one.
const OVERDUE: f64 = 1.9;

/// The signal level is capped at LEVEL_CAP times the largest feature of the
/// last LEVEL_SPAN mean RR intervals.
const LEVEL_CAP: f64 = 2.0;
/// See [`LEVEL_CAP`].
const LEVEL_SPAN: f64 = 2.5;

/// How many recent QRS peaks set the level doubtful ones are judged by.
const RECENT: usize = 8;

/// A peak of the learning time is a QRS if at least this fraction of the
/// learning maximum ([`QrsDetector::look_back`]).
const LOOK_BACK: f64 = 0.5;

/// How close a larger candidate must come to displace a doubtful QRS (s).
pub const DISPLACE_WINDOW: f64 = 0.3;

impl Default for Settings {
    fn default() -> Settings {
        Settings {
            window: 0.11,
            threshold: 0.12,
            refractory: 0.22,
            t_window: 0.42,
            t_ratio: 0.55,
            adapt: 0.3,
            r_search: 0.18,
            learning: 0.6,
            doubt: 0.7,
            displace: 1.1,
            noise_gain: 0.0,
            noise_t_reach: 0.9,
            noise_spike: 1.8,
            noise_margin: 16.0,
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
    /// |W_2^1 x| per working sample, beside `slopes` (|W_2^3 x|).
    fine: VecDeque<f64>,
    integral: f64,
    /// The running maximum of the feature since the last decision: (n, value, slope).
    candidate: Option<(u64, f64, f64)>,
    /// Where the running candidate started.
    candidate_start: u64,
    /// The running candidate's ratio of its finest to its QRS scale.
    candidate_fine: f64,
    spk: f64,
    npk: f64,
    learning: (f64, f64),
    last_qrs: Option<(f64, f64)>,
    /// A doubtful QRS waiting: (feature-peak sample, R time, peak, slope).
    pending: Option<(u64, f64, f64, f64)>,
    /// The waiting QRS's ratio of its finest to its QRS scale.
    pending_fine: f64,
    /// The feature peaks of the last accepted QRS complexes.
    recent: VecDeque<f64>,
    /// Their ratios of the finest to the QRS scale.
    recent_fine: VecDeque<f64>,
    /// The running mean RR interval (s).
    rr_mean: Option<f64>,
    /// The running maximum of the feature over the last LEVEL_SPAN mean RR.
    fmax: VecDeque<(u64, f64)>,
    /// The feature during the learning time, for [`QrsDetector::look_back`].
    learned: VecDeque<f64>,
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
            fine: VecDeque::new(),
            integral: 0.0,
            candidate: None,
            candidate_start: 0,
            candidate_fine: 0.0,
            spk: 0.0,
            npk: 0.0,
            learning: (0.0, 0.0),
            last_qrs: None,
            pending: None,
            pending_fine: 0.0,
            recent: VecDeque::new(),
            recent_fine: VecDeque::new(),
            rr_mean: None,
            fmax: VecDeque::new(),
            learned: VecDeque::new(),
        }
    }

    /// The running noise peak level over the signal peak level, in [0, 1]
    /// (1 before the levels are learnt): near 0 for clean beats, rising as
    /// noise peaks approach the QRS peaks.
    pub fn noise_ratio(&self) -> f64 {
        if self.spk > 0.0 {
            (self.npk / self.spk).clamp(0.0, 1.0)
        } else {
            1.0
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

    /// Checks a restored detector's counts against the `inputs` samples
    /// taken: the resampler's, the working count, the transform's position,
    /// and every sample index it holds (none after the working count).
    pub fn check_counts(&self, inputs: u64) -> Result<(), StateError> {
        self.resampler.check_counts(inputs)?;
        let n = self.resampler.working_samples();
        expect_count("QRS working count", self.n, n)?;
        expect_count("QRS wavelet position", self.wt.position(), n)?;
        expect_at_most("QRS candidate start", self.candidate_start, n)?;
        if let Some((m, ..)) = self.candidate {
            expect_at_most("QRS candidate", m, n)?;
        }
        if let Some((m, ..)) = self.pending {
            expect_at_most("waiting QRS", m, n)?;
        }
        for (m, _) in &self.fmax {
            expect_at_most("feature maximum", *m, n)?;
        }
        Ok(())
    }

    fn work(&mut self, v: f64) -> Option<Qrs> {
        let w: [f64; LEVELS] = self.wt.push(v);
        let n = self.n;
        self.n += 1;
        let keep = ((self.s.r_search + MAX_LATENCY) * WORKING_RATE) as usize + 2;
        let win = (self.s.window * WORKING_RATE).round() as usize;
        let term = w[1] * w[1] + 2.0 * w[2] * w[2];
        self.x.push_back(v);
        self.slopes.push_back(w[2].abs());
        self.fine.push_back(w[0].abs());
        self.terms.push_back(term);
        self.integral += term;
        if self.terms.len() > win {
            self.integral -= self.terms.pop_front().unwrap_or(0.0);
        }
        while self.x.len() > keep {
            self.x.pop_front();
            self.slopes.pop_front();
            self.fine.pop_front();
        }
        let f = self.integral.max(0.0);
        // The largest feature value of the last LEVEL_SPAN mean RR intervals
        // (a monotonic queue of (sample, value), largest first).
        let span = (LEVEL_SPAN * self.rr_mean.unwrap_or(1.0).max(0.3) * WORKING_RATE) as u64;
        while self.fmax.back().is_some_and(|(_, v)| *v <= f) {
            self.fmax.pop_back();
        }
        self.fmax.push_back((n, f));
        while self.fmax.front().is_some_and(|(m, _)| m + span < n) {
            self.fmax.pop_front();
        }
        // Learning: the first seconds set the levels.
        let learn = (self.s.learning * WORKING_RATE).round().max(1.0);
        if (n as f64) < learn {
            self.learning = (self.learning.0.max(f), self.learning.1 + f / learn);
            self.learned.push_back(f);
            if n + 1 == learn as u64 {
                self.spk = self.learning.0 / 3.0;
                self.npk = self.learning.1 / 2.0;
                let mut learned = std::mem::take(&mut self.learned);
                return self.look_back(n, learned.make_contiguous());
            }
            return None;
        }
        let slope_now = max_of_last(&self.slopes, win);
        let fine_now = || max_of_last(&self.fine, win) / slope_now.max(f64::MIN_POSITIVE);
        match self.candidate {
            Some((_, peak, _)) if f > peak => {
                self.candidate_fine = fine_now();
                self.candidate = Some((n, f, slope_now));
            }
            None => {
                self.candidate_fine = fine_now();
                self.candidate = Some((n, f, slope_now));
                self.candidate_start = n;
            }
            _ => {}
        }
        let (pn, peak, slope) = self.candidate.expect("set above");
        // The R peak lies at most `r_search` before the feature's peak: forcing
        // the decision `MAX_LATENCY − r_search` after that peak bounds the latency.
        let force =
            (((MAX_LATENCY - self.s.r_search) * WORKING_RATE).floor() - 1.0).max(1.0) as u64;
        let mut out = None;
        // A doubtful QRS whose wait is over: accepted, unless a much larger
        // candidate has come up meanwhile.
        if let Some((wn, wr, wpeak, wslope)) = self.pending
            && n - wn >= force
        {
            self.pending = None;
            let displaced = peak > self.s.displace * wpeak
                && (pn as f64 / WORKING_RATE - wr) < DISPLACE_WINDOW + self.s.r_search;
            if !displaced {
                out = Some(self.accept(wr, wpeak, wslope, self.pending_fine));
            }
        }
        if f > 0.5 * peak && n - pn < force {
            return out;
        }
        // The feature has fallen to half of its peak: decide on that peak.
        self.candidate = None;
        if pn == self.candidate_start {
            // It never rose: the falling tail of the last peak, not a peak.
            return out;
        }
        let r_time = self.r_peak(n, pn);
        // The signal level is at most LEVEL_CAP times the largest feature seen
        // lately: after the signal shrinks (a loose electrode, record 116)
        // the threshold follows within a few beats.
        let spk = self
            .spk
            .min(LEVEL_CAP * self.fmax.front().map_or(f64::MAX, |x| x.1));
        // How far the noise ratio is above clean ECG's.
        let excess = (self.noise_ratio() - NOISE_FLOOR).max(0.0);
        let noise = self.s.noise_gain * excess;
        let mut thr = self.npk + (self.s.threshold + noise).min(0.9) * (spk - self.npk);
        // Overdue: a beat was probably missed, the level may have dropped
        // (Pan-Tompkins' second threshold, applied forward only).
        if let (Some((t_last, _)), Some(rr)) = (self.last_qrs, self.rr_mean) {
            let late = r_time - t_last - OVERDUE * rr;
            if late > 0.0 {
                thr *= 0.5;
            }
        }
        // A candidate over the threshold resolves a waiting QRS: it displaces
        // it if much larger and close, or else lets it go first.
        if let Some((_, wr, wpeak, wslope)) = self.pending
            && peak > thr
        {
            self.pending = None;
            if !(peak > self.s.displace * wpeak && r_time - wr < DISPLACE_WINDOW) {
                out = Some(self.accept(wr, wpeak, wslope, self.pending_fine));
            }
        }
        let is_qrs = peak > thr
            && match self.last_qrs {
                Some((t_last, s_last)) => {
                    let dt = r_time - t_last;
                    let t_window = match self.rr_mean {
                        Some(rr) if self.s.noise_t_reach > 0.0 => {
                            let reach = self.s.noise_t_reach * rr;
                            let q = quality(self.noise_ratio());
                            self.s.t_window.max(reach - q * (reach - self.s.t_window))
                        }
                        _ => self.s.t_window,
                    };
                    let t_wave = dt < t_window && slope < self.s.t_ratio * s_last;
                    let early_beat = self.rr_mean.is_some_and(|rr| dt >= EARLY_BEAT.0 * rr)
                        && slope >= EARLY_BEAT.1 * s_last
                        && peak >= EARLY_BEAT.2 * thr;
                    let small_early = self.rr_mean.is_some_and(|rr| dt < SPIKE.0 * rr)
                        && mean(&self.recent).is_some_and(|m| peak < SPIKE.1 * m);
                    let spike = small_early
                        && self.s.noise_spike > 0.0
                        && mean(&self.recent_fine)
                            .is_some_and(|m| self.candidate_fine > self.s.noise_spike * m);
                    // thr · (1 + noise_margin · (noise ratio − NOISE_FLOOR)⁺)
                    let in_noise = small_early && peak < thr * (1.0 + self.s.noise_margin * excess);
                    dt >= self.s.refractory && (!t_wave || early_beat) && !spike && !in_noise
                }
                None => true,
            };
        if !is_qrs {
            let r = self.s.adapt;
            self.npk = (1.0 - r) * self.npk + r * peak;
        } else if out.is_some() || peak < self.s.doubt * self.recent_max() {
            self.pending = Some((pn, r_time, peak, slope));
            self.pending_fine = self.candidate_fine;
        } else {
            out = Some(self.accept(r_time, peak, slope, self.candidate_fine));
        }
        out
    }

    /// At the end of the learning time (working sample `n`), the QRS inside
    /// it that can still be decided: the largest peak of the `learned`
    /// feature, if it was at least [`LOOK_BACK`] of the learning maximum
    /// (no P or T wave comes near that), has fallen to half since, and its R
    /// peak lies within [`MAX_LATENCY`] of now.
    fn look_back(&mut self, n: u64, learned: &[f64]) -> Option<Qrs> {
        let now = n as f64 / WORKING_RATE;
        let start = (n + 1).saturating_sub(learned.len() as u64);
        let mut best: Option<(u64, f64)> = None;
        for (i, f) in learned.iter().enumerate() {
            let fallen = learned[i..].iter().any(|g| *g < 0.5 * f);
            let rose = i > 0 && learned[i - 1] < *f;
            if fallen && rose && *f >= LOOK_BACK * self.learning.0 && best.is_none_or(|b| *f > b.1)
            {
                best = Some((start + i as u64, *f));
            }
        }
        let (pn, peak) = best?;
        let r_time = self.r_peak(n, pn);
        if now - r_time > MAX_LATENCY - 1.0 / WORKING_RATE {
            return None;
        }
        let slope = self
            .slopes
            .iter()
            .rev()
            .skip((n - pn) as usize)
            .take((self.s.window * WORKING_RATE).round() as usize)
            .fold(0.0f64, |m, s| m.max(*s));
        // No finest-scale ratio from the learning time: the template starts
        // with the next QRS.
        Some(self.accept(r_time, peak, slope, f64::NAN))
    }

    /// The largest feature peak of the recent QRS complexes (the signal
    /// level before there are any).
    fn recent_max(&self) -> f64 {
        self.recent
            .iter()
            .fold(0.0f64, |m, p| m.max(*p))
            .max(if self.recent.is_empty() {
                self.spk
            } else {
                0.0
            })
    }

    /// Takes a QRS: the signal level follows its peak, the template of the
    /// finest-scale ratio its `fine` ratio.
    fn accept(&mut self, r_time: f64, peak: f64, slope: f64, fine: f64) -> Qrs {
        push_bounded(&mut self.recent, peak, RECENT);
        if fine.is_finite() {
            push_bounded(&mut self.recent_fine, fine, RECENT);
        }
        let r = self.s.adapt;
        self.spk = (1.0 - r) * self.spk + r * peak;
        if let Some((t_last, _)) = self.last_qrs {
            let rr = r_time - t_last;
            self.rr_mean = Some(match self.rr_mean {
                None => rr,
                Some(m) if rr < OVERDUE * m => 0.875 * m + 0.125 * rr,
                Some(m) => m,
            });
        }
        self.last_qrs = Some((r_time, slope));
        Qrs {
            peak: r_time,
            decided: 0.0,
        }
    }

    /// The R peak of the feature peak at working sample `pn`, seen at `n`:
    /// the largest deviation of the signal from its mean in the `r_search`
    /// before the feature peak (s).
    fn r_peak(&self, n: u64, pn: u64) -> f64 {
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
        (n as f64 - (len - 1 - best_i) as f64) / WORKING_RATE
    }
}

/// The most samples any of the detector's queues holds.
const QUEUE_MAX: usize = 4 * WORKING_RATE as usize;
/// The most learning-time feature samples (learningTime at most 10 s).
const LEARNED_MAX: usize = 10 * WORKING_RATE as usize + 1;

impl Persist for QrsDetector {
    fn save(&self, w: &mut StateWriter) {
        self.resampler.save(w);
        self.wt.save(w);
        w.put_u64(self.n);
        for q in [&self.x, &self.terms, &self.slopes, &self.recent] {
            put_deque(w, q);
        }
        w.put_f64(self.integral);
        put_opt(w, self.candidate.map(|(n, f, s)| [n as f64, f, s]));
        w.put_u64(self.candidate_start);
        for v in [self.spk, self.npk, self.learning.0, self.learning.1] {
            w.put_f64(v);
        }
        put_opt(w, self.last_qrs.map(|(t, s)| [t, s]));
        put_opt(w, self.pending.map(|(n, t, p, s)| [n as f64, t, p, s]));
        put_deque(w, &self.fine);
        put_deque(w, &self.recent_fine);
        w.put_f64(self.candidate_fine);
        w.put_f64(self.pending_fine);
        put_opt(w, self.rr_mean.map(|m| [m]));
        put_deque(w, &self.learned);
        w.put_u64(self.fmax.len() as u64);
        for (m, v) in &self.fmax {
            w.put_u64(*m);
            w.put_f64(*v);
        }
    }

    fn load(&mut self, r: &mut StateReader<'_>) -> Result<(), StateError> {
        self.resampler.load(r)?;
        self.wt.load(r)?;
        self.n = r.u64("QRS working count")?;
        self.x = get_deque(r, QUEUE_MAX, "QRS signal window")?;
        self.terms = get_deque(r, QUEUE_MAX, "QRS feature window")?;
        self.slopes = get_deque(r, QUEUE_MAX, "QRS slope window")?;
        self.recent = get_deque(r, RECENT, "recent QRS peaks")?;
        self.integral = r.f64("QRS feature")?;
        self.candidate = match get_opt::<3>(r, "QRS candidate")? {
            Some([n, f, s]) => Some((count_of(n, "QRS candidate")?, f, s)),
            None => None,
        };
        self.candidate_start = r.u64("QRS candidate start")?;
        self.spk = r.f64("signal level")?;
        self.npk = r.f64("noise level")?;
        self.learning = (r.f64("learning maximum")?, r.f64("learning mean")?);
        self.last_qrs = get_opt::<2>(r, "last QRS")?.map(|[t, s]| (t, s));
        self.pending = match get_opt::<4>(r, "waiting QRS")? {
            Some([n, t, p, s]) => Some((count_of(n, "waiting QRS")?, t, p, s)),
            None => None,
        };
        self.fine = get_deque(r, QUEUE_MAX, "QRS finest-scale window")?;
        self.recent_fine = get_deque(r, RECENT, "recent QRS finest-scale ratios")?;
        self.candidate_fine = r.f64("QRS candidate finest-scale ratio")?;
        self.pending_fine = r.f64("waiting QRS finest-scale ratio")?;
        self.rr_mean = get_opt::<1>(r, "mean RR")?.map(|[m]| m);
        self.learned = get_deque(r, LEARNED_MAX, "learning feature")?;
        let k = r.u64("feature maxima")?;
        if k > 64 * QUEUE_MAX as u64 {
            return Err(StateError(format!(
                "feature maxima: {k} entries is not plausible"
            )));
        }
        self.fmax = (0..k)
            .map(|_| Ok((r.u64("feature maximum")?, r.f64("feature maximum")?)))
            .collect::<Result<_, StateError>>()?;
        Ok(())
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

    fn detect(fs: f64, x: &[f64]) -> Vec<Qrs> {
        detect_with(fs, Settings::default(), x)
    }

    fn detect_with(fs: f64, s: Settings, x: &[f64]) -> Vec<Qrs> {
        let mut det = QrsDetector::new(fs, s);
        x.iter().filter_map(|v| det.push(*v)).collect()
    }

    /// The R peak times found in `x` with the settings `s`.
    fn peaks(fs: f64, s: Settings, x: &[f64]) -> Vec<f64> {
        detect_with(fs, s, x).iter().map(|q| q.peak).collect()
    }

    /// The largest QRS of the learning time (0.6 s) is reported at its end
    /// when its R peak lies within MAX_LATENCY of it (0.35 s), and not when
    /// it would be too late (0.15 s).
    #[test]
    fn a_qrs_of_the_learning_time_is_reported_while_in_time() {
        let fs = 360.0;
        for (first, reported) in [(0.35, true), (0.15, false)] {
            let beats: Vec<f64> = (0..8).map(|k| first + 0.8 * k as f64).collect();
            let found = detect(fs, &crate::test_signal::beats_at(fs, 6.5, &beats));
            let learning = Settings::default().learning;
            assert_eq!(
                found.iter().any(|q| (q.peak - first).abs() < 0.01),
                reported,
                "first beat at {first}: {found:?}"
            );
            assert_eq!(found.len(), beats.len() - usize::from(!reported));
            for q in &found {
                assert!(q.decided - q.peak <= MAX_LATENCY, "{q:?}");
                if q.peak < learning {
                    assert!((q.decided - learning).abs() < 0.01, "{q:?}");
                }
            }
        }
    }

    /// Beats every 0.7 s from 0.5 s (T wave 0.3 mV, σ 40 ms, 250 ms after
    /// R) and, after the fifth, a wide ectopic beat (1 mV, σ 30 ms): its slope
    /// at 2^3 is 0.47 of the QRS's, a T wave's by slope alone. 0.4 s after
    /// the QRS (0.57 RR, over EARLY_BEAT's 0.55) it is a QRS; 0.3 s after
    /// (0.43 RR) it is taken for a T wave. No T wave is taken for a QRS.
    #[test]
    fn an_early_wide_beat_in_the_t_window_is_a_qrs_late_enough() {
        let fs = 360.0;
        let beats: Vec<f64> = (0..12).map(|k| 0.5 + 0.7 * k as f64).collect();
        for (delay, is_qrs) in [(0.4, true), (0.3, false)] {
            let ectopic = beats[5] + delay;
            let mut x = crate::test_signal::beats_at(fs, 9.0, &beats);
            for (i, v) in x.iter_mut().enumerate() {
                let d = i as f64 / fs - ectopic;
                *v += (-d * d / (2.0 * 0.03f64.powi(2))).exp();
            }
            let found = detect(fs, &x);
            assert_eq!(
                found.iter().any(|q| (q.peak - ectopic).abs() < 0.03),
                is_qrs,
                "ectopic beat {delay} s after a QRS: {found:?}"
            );
            let normal = found
                .iter()
                .filter(|q| beats.iter().any(|b| (q.peak - b).abs() < 0.01))
                .count();
            assert_eq!(normal + usize::from(is_qrs), found.len(), "{found:?}");
            assert!(normal >= beats.len() - 2, "{found:?}");
        }
    }

    /// The regular test train in seeded noise from 5 s on, white noise
    /// low-passed at about 30 Hz (muscle-like) of `level` mV RMS: (false,
    /// missed) detections after 6 s, with the settings `s`.
    fn in_noise(s: Settings, level: f64) -> (usize, usize) {
        let fs = 360.0;
        let (x, beats) = crate::test_signal::beat_train(fs, 60.0, 0.83);
        let mut rng = armc_fmi2::rng::Rng::new(11);
        let a = (-2.0 * std::f64::consts::PI * 30.0 / fs).exp();
        let mut lp = 0.0;
        let scale = level * ((1.0 + a) / (1.0 - a)).sqrt();
        let noisy: Vec<f64> = x
            .iter()
            .enumerate()
            .map(|(i, v)| {
                lp = a * lp + (1.0 - a) * rng.normal();
                v + if i as f64 / fs >= 5.0 {
                    scale * lp
                } else {
                    0.0
                }
            })
            .collect();
        let found = peaks(fs, s, &noisy);
        let near = |t: f64, set: &[f64]| set.iter().any(|b| (b - t).abs() <= 0.15);
        let after = |t: &&f64| **t >= 6.0 && **t <= 59.0;
        let false_ = found
            .iter()
            .filter(after)
            .filter(|f| !near(**f, &beats))
            .count();
        let missed = beats
            .iter()
            .filter(after)
            .filter(|b| !near(**b, &found))
            .count();
        (false_, missed)
    }

    #[test]
    fn in_noise_the_t_window_reaching_further_takes_fewer_noise_peaks() {
        // Flatter than the last QRS and between beats, a peak in noise is
        // taken for a T wave up to 0.9 RR: fewer false beats, none missed
        // more (the train's beats come at 1 RR and are steep). Measured at
        // 0.3 mV: 25 false, 3 missed without; 22 and 3 with.
        let level = 0.3;
        let reach = |noise_t_reach| Settings {
            noise_t_reach,
            noise_margin: 0.0,
            ..Settings::default()
        };
        let (f0, m0) = in_noise(reach(0.0), level);
        let (f9, m9) = in_noise(reach(0.9), level);
        assert!(f0 > 0, "no false beats to remove at this level: {f0}");
        assert!(f9 < f0, "false beats {f0} without, {f9} with the reach");
        assert!(m9 <= m0 + 1, "missed {m0} without, {m9} with the reach");
    }

    /// The regular test train (QRS 1.2 mV, σ 10 ms) with, 0.45 s after every
    /// other R (0.54 RR, out of the T window), either a narrow spike
    /// (Gaussian, σ 3 ms, 0.8 mV) or a small early beat of the QRS's shape
    /// (σ 10 ms, 0.5 mV), both under SPIKE.1 of the QRS's feature: how many
    /// of the 20 extra peaks are reported as beats, with `noise_spike`.
    fn extras_found(narrow: bool, noise_spike: f64) -> usize {
        let (a, sd) = if narrow { (0.8, 0.003) } else { (0.5, 0.01) };
        let fs = 360.0;
        let (mut x, beats) = crate::test_signal::beat_train(fs, 50.0, 0.83);
        let extras: Vec<f64> = beats[10..]
            .iter()
            .step_by(2)
            .take(20)
            .map(|b| b + 0.45)
            .collect();
        for (i, v) in x.iter_mut().enumerate() {
            let t = i as f64 / fs;
            for e in &extras {
                let d = t - e;
                *v += a * (-d * d / (2.0 * sd * sd)).exp();
            }
        }
        let s = Settings {
            noise_spike,
            ..Settings::default()
        };
        let found = peaks(fs, s, &x);
        extras
            .iter()
            .filter(|e| found.iter().any(|f| (f - *e).abs() < 0.03))
            .count()
    }

    #[test]
    fn a_narrow_spike_between_beats_is_not_a_beat_a_small_early_beat_is() {
        // Without the check every narrow spike passes as a beat; with it
        // none does, and the small early beats of QRS shape all still do.
        assert_eq!(extras_found(true, 0.0), 20);
        assert_eq!(extras_found(true, Settings::default().noise_spike), 0);
        assert_eq!(extras_found(false, 0.0), 20);
        assert_eq!(extras_found(false, Settings::default().noise_spike), 20);
    }

    #[test]
    fn in_noise_a_small_early_candidate_needs_a_margin_over_the_threshold() {
        // Noise peaks between beats clear the threshold narrowly; with the
        // margin fewer of them pass, and no beat of the train (all at 1 RR,
        // none small or early) is lost. Measured at 0.2 mV: 5 false, 0
        // missed without; 1 and 0 with (at 0.25 mV 14 / 1 and 11 / 1).
        let level = 0.2;
        let margin = |noise_margin| Settings {
            noise_margin,
            ..Settings::default()
        };
        let (f0, m0) = in_noise(margin(0.0), level);
        let (f1, m1) = in_noise(Settings::default(), level);
        assert!(f0 > 0, "no false beats to remove at this level: {f0}");
        assert!(f1 < f0, "false beats {f0} without, {f1} with the margin");
        assert!(m1 <= m0, "missed {m0} without, {m1} with the margin");
    }
}

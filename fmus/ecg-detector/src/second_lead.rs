//! A second ECG lead (an option: records such as MIT-BIH's have two). Its
//! own QRS detector runs beside the first lead's, and the beats come from
//! the lead whose signal quality is the better one, decided as they come
//! (no wait, so the latency bounds hold):
//!
//! - the second lead takes over while the first lead's quality is below its
//!   own by at least [`QUALITY_MARGIN`], or while the first lead has decided
//!   no QRS for [`SILENT_RR`] mean R-R intervals (a lead lost, flat or
//!   unplugged, has no noise to lower its quality); otherwise the first
//!   lead's beats are reported;
//! - a beat within [`COINCIDENCE`] of one already reported is the same
//!   beat, and is not reported again (the leads decide one beat at
//!   slightly different times).
//!
//! T and P waves, the cycle model's input, stay the first lead's: a beat
//! only the second lead found has no T or P.

use crate::qrs::{Qrs, QrsDetector, Settings, quality};
use crate::state::{Persist, get_opt, put_opt};
use armc_fmi2::{StateError, StateReader, StateWriter};

/// Two detections of one beat lie at most this far apart (s).
pub const COINCIDENCE: f64 = 0.1;
/// The second lead leads while the first lead's quality is lower by at
/// least this. Chosen on MIT-BIH DS1 (in-sample: 0.2 / 0.4 / 0.6 gave 169 /
/// 157 / 160 false plus missed beats of 51,021 with channel 1 as the second
/// lead, against 160 with channel 0 alone: DS1's first leads are its
/// cleaner ones).
pub const QUALITY_MARGIN: f64 = 0.4;
/// The first lead is silent after this many mean R-R intervals without a
/// QRS decision (Pan and Tompkins's search-back waits 1.66).
pub const SILENT_RR: f64 = 1.66;

/// The second lead and the fusion's memory.
#[derive(Clone, Debug, PartialEq)]
pub struct SecondLead {
    qrs: QrsDetector,
    /// The last beat reported (R time, s), by either lead.
    last: Option<f64>,
    /// Mean R-R interval of the reported beats (s; 0 before two).
    rr_mean: f64,
    /// When the first lead last decided a QRS (s), reported or not.
    first_decided: Option<f64>,
    /// Beats the second lead added.
    added: u64,
}

impl SecondLead {
    /// Checks a restored second lead's counts against the `inputs` samples
    /// taken (see [`QrsDetector::check_counts`]).
    pub fn check_counts(&self, inputs: u64) -> Result<(), StateError> {
        self.qrs.check_counts(inputs)
    }

    /// A second lead sampled at `fs` Hz with the first's QRS settings.
    pub fn new(fs: f64, s: Settings) -> SecondLead {
        SecondLead {
            qrs: QrsDetector::new(fs, s),
            last: None,
            rr_mean: 0.0,
            first_decided: None,
            added: 0,
        }
    }

    /// Beats the second lead added.
    pub fn added(&self) -> u64 {
        self.added
    }

    fn near_last(&self, r: f64) -> bool {
        self.last.is_some_and(|l| (r - l).abs() <= COINCIDENCE)
    }

    fn report(&mut self, r: f64) {
        if let Some(l) = self.last
            && r > l
        {
            let rr = r - l;
            self.rr_mean = if self.rr_mean == 0.0 {
                rr
            } else {
                0.875 * self.rr_mean + 0.125 * rr
            };
        }
        self.last = Some(self.last.map_or(r, |l| l.max(r)));
    }

    /// Whether the second lead leads, the first's quality being `q1`.
    fn leads(&self, q1: f64) -> bool {
        quality(self.qrs.noise_ratio()) - q1 >= QUALITY_MARGIN
    }

    /// Whether the first lead has been silent at time `now` (s).
    fn first_silent(&self, now: f64) -> bool {
        let rr = if self.rr_mean > 0.0 {
            self.rr_mean
        } else {
            1.0
        };
        now - self.first_decided.unwrap_or(0.0) >= SILENT_RR * rr
    }

    /// Whether the first lead's QRS at `r`, decided at `decided`, is
    /// reported (and records it), its quality being `q1`.
    pub fn first_lead(&mut self, r: f64, decided: f64, q1: f64) -> bool {
        self.first_decided = Some(decided);
        if self.near_last(r) || self.leads(q1) {
            return false;
        }
        self.report(r);
        true
    }

    /// Takes the second lead's sample `x`; returns its QRS if the fusion
    /// reports it, given the first lead's quality `q1` now.
    pub fn push(&mut self, x: f64, q1: f64) -> Option<Qrs> {
        let q = self.qrs.push(x)?;
        let takes_over = self.leads(q1) || self.first_silent(q.decided);
        if self.near_last(q.peak) || !takes_over {
            return None;
        }
        self.report(q.peak);
        self.added += 1;
        Some(q)
    }
}

impl Persist for SecondLead {
    fn save(&self, w: &mut StateWriter) {
        self.qrs.save(w);
        put_opt(w, self.last.map(|t| [t]));
        w.put_f64(self.rr_mean);
        put_opt(w, self.first_decided.map(|t| [t]));
        w.put_u64(self.added);
    }

    fn load(&mut self, r: &mut StateReader<'_>) -> Result<(), StateError> {
        // Its QRS detector's counts are checked by the detector (`check_counts`).
        self.qrs.load(r)?;
        self.last = get_opt::<1>(r, "last reported beat")?.map(|[t]| t);
        self.rr_mean = r.f64("reported mean RR")?;
        self.first_decided = get_opt::<1>(r, "first lead's last QRS decision")?.map(|[t]| t);
        self.added = r.u64("beats added by the second lead")?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use crate::detector::{DetectorSettings, EcgDetector};
    use crate::test_signal::beat_train;
    use crate::waves::Kind;

    /// The beats found (R times) by a detector over the two leads.
    fn beats(two: bool, x1: &[f64], x2: &[f64], fs: f64) -> Vec<f64> {
        let s = DetectorSettings {
            two_leads: two,
            ..DetectorSettings::default()
        };
        let mut d = EcgDetector::new(fs, s);
        let mut r = Vec::new();
        for (a, b) in x1.iter().zip(x2) {
            r.extend(
                d.push_two(*a, *b)
                    .iter()
                    .filter(|w| w.kind == Kind::Qrs)
                    .map(|w| w.peak),
            );
        }
        r
    }

    /// (matched, false) detections against the true beats in [t0, t1].
    fn score(found: &[f64], truth: &[f64], (t0, t1): (f64, f64)) -> (usize, usize) {
        let inside = |t: &f64| (t0..=t1).contains(t);
        let near = |t: f64, set: &[f64]| set.iter().any(|b| (b - t).abs() <= 0.1);
        let matched = truth
            .iter()
            .filter(|b| inside(b) && near(**b, found))
            .count();
        let false_ = found
            .iter()
            .filter(|f| inside(f) && !near(**f, truth))
            .count();
        (matched, false_)
    }

    #[test]
    fn a_clean_second_lead_fills_in_what_noise_hides_on_the_first() {
        // The regular train on both leads (the second at 0.6 of the first's
        // amplitude); from 10 to 20 s the first lead drowns in seeded white
        // noise of the QRS's amplitude. One lead misses beats and reports
        // noise there (measured 4 of 11 found, 12 false). With the second,
        // once the first lead's quality has followed the noise (its noise
        // level adapts peak by peak: measured 1.3 s, 3 false beats of the
        // first lead before), every beat is found once and none is false;
        // outside the noise both find every beat.
        let fs = 360.0;
        let (x, truth) = beat_train(fs, 30.0, 0.83);
        let mut rng = armc_fmi2::rng::Rng::new(5);
        let x1: Vec<f64> = x
            .iter()
            .enumerate()
            .map(|(i, v)| {
                let t = i as f64 / fs;
                v + if (10.0..20.0).contains(&t) {
                    1.2 * rng.normal()
                } else {
                    0.0
                }
            })
            .collect();
        let x2: Vec<f64> = x.iter().map(|v| 0.6 * v).collect();
        let noisy = (10.5, 19.5);
        let in_noise = truth
            .iter()
            .filter(|b| (noisy.0..=noisy.1).contains(*b))
            .count();
        let (m1, f1) = score(&beats(false, &x1, &x2, fs), &truth, noisy);
        let two = beats(true, &x1, &x2, fs);
        let (m2, f2) = score(&two, &truth, noisy);
        assert!(
            m1 < in_noise && f1 > 0,
            "one lead: {m1}/{in_noise}, {f1} false"
        );
        assert!(
            m2 >= m1 && f2 < f1,
            "two leads: {m2}/{in_noise}, {f2} false (one lead {m1}, {f1})"
        );
        let followed = (12.0, 19.5);
        let n_followed = truth
            .iter()
            .filter(|b| (followed.0..=followed.1).contains(*b))
            .count();
        assert_eq!(score(&two, &truth, followed), (n_followed, 0), "{two:?}");
        // No beat twice: successive detections at least 0.3 s apart.
        assert!(two.windows(2).all(|w| w[1] - w[0] > 0.3), "{two:?}");
        let clean = (22.0, 29.0);
        let n_clean = truth
            .iter()
            .filter(|b| (clean.0..=clean.1).contains(*b))
            .count();
        assert_eq!(score(&two, &truth, clean), (n_clean, 0));
    }
}

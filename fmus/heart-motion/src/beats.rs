//! Beat times: from the ECGSYN RR process (synthetic) or from annotated beats
//! of a WFDB record (replay), with premature ventricular beats.
//!
//! RR process (McSharry et al. 2003; NOTES section 6): a spectrum of two
//! Gaussians, at 0.1 Hz (Mayer waves) and at the respiratory frequency
//! (respiratory sinus arrhythmia), standard deviation 0.01 Hz each, power
//! ratio LF/HF; synthesised as a sum of cosines with seeded random phases and
//! scaled to the requested mean and standard deviation of RR.

use std::f64::consts::PI;

use armc_fmi2::{StateError, StateReader, StateWriter};

use crate::rng::Rng;

/// One heartbeat: its R-peak time and whether it is ectopic (a premature
/// ventricular beat).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Beat {
    /// R-peak time (s).
    pub r_time: f64,
    /// A premature ventricular beat.
    pub ectopic: bool,
}

/// The synthetic RR process.
#[derive(Clone, Debug, PartialEq)]
pub struct RrProcess {
    rr_mean: f64,
    rr_std: f64,
    freqs: Vec<f64>,
    amps: Vec<f64>,
    phases: Vec<f64>,
}

impl RrProcess {
    /// RR for a mean heart rate and its standard deviation (bpm), with the HF
    /// peak at `respiration` Hz.
    pub fn new(
        heart_rate: f64,
        heart_rate_std: f64,
        respiration: f64,
        lf_hf: f64,
        rng: &mut Rng,
    ) -> RrProcess {
        let rr_mean = 60.0 / heart_rate;
        // ECGSYN: rrstd = 60 hrstd / hrmean²
        let rr_std = 60.0 * heart_rate_std / (heart_rate * heart_rate);
        let (c1, c2, f1, f2) = (0.01, 0.01, 0.1, respiration);
        let (s1, s2) = (lf_hf, 1.0);
        let df = 1.0 / 1024.0;
        let n = (0.5 / df) as usize;
        let mut freqs = Vec::with_capacity(n);
        let mut amps = Vec::with_capacity(n);
        let mut phases = Vec::with_capacity(n);
        for k in 1..=n {
            let f = k as f64 * df;
            let g = |s: f64, c: f64, fc: f64| {
                s / (2.0 * PI * c * c).sqrt() * (-(f - fc).powi(2) / (2.0 * c * c)).exp()
            };
            let s = g(s1, c1, f1) + g(s2, c2, f2);
            freqs.push(f);
            amps.push((2.0 * s * df).sqrt());
            phases.push(2.0 * PI * rng.uniform());
        }
        // Normalise the sum of cosines to unit standard deviation.
        let sd = (amps.iter().map(|a| a * a / 2.0).sum::<f64>()).sqrt();
        amps.iter_mut().for_each(|a| *a /= sd);
        RrProcess {
            rr_mean,
            rr_std,
            freqs,
            amps,
            phases,
        }
    }

    /// RR (s) of the beat starting at `t`.
    pub fn rr(&self, t: f64) -> f64 {
        let x: f64 = self
            .freqs
            .iter()
            .zip(&self.amps)
            .zip(&self.phases)
            .map(|((f, a), p)| a * (2.0 * PI * f * t + p).cos())
            .sum();
        self.rr_mean + self.rr_std * x
    }

    /// The mean RR (s).
    pub fn rr_mean(&self) -> f64 {
        self.rr_mean
    }
}

/// Coupling interval of a premature ventricular beat, as a fraction of RR.
pub const PVC_COUPLING: f64 = 0.6;

/// Where beats come from.
#[derive(Clone, Debug, PartialEq)]
pub enum BeatSource {
    /// The synthetic RR process with ectopic beats at a rate per beat and at
    /// given times.
    Synthetic {
        /// The RR process.
        rr: RrProcess,
        /// Probability of a beat being a premature ventricular beat.
        ectopic_rate: f64,
        /// Times (s) near which a premature ventricular beat occurs, ascending.
        ectopic_times: Vec<f64>,
        /// Decides ectopy.
        rng: Rng,
    },
    /// Annotated beats (replay); beyond them the first and last RR repeat.
    Annotated,
}

/// Beats generated on demand, in order.
#[derive(Clone, Debug, PartialEq)]
pub struct Beats {
    source: BeatSource,
    beats: Vec<Beat>,
    /// The next entry of the synthetic source's ectopic times to consider.
    next_ectopic_time: usize,
}

impl Beats {
    /// Synthetic beats; the first R peak is at `first` (s).
    pub fn synthetic(
        rr: RrProcess,
        ectopic_rate: f64,
        mut ectopic_times: Vec<f64>,
        rng: Rng,
        first: f64,
    ) -> Beats {
        ectopic_times.sort_by(f64::total_cmp);
        Beats {
            source: BeatSource::Synthetic {
                rr,
                ectopic_rate,
                ectopic_times,
                rng,
            },
            beats: vec![Beat {
                r_time: first,
                ectopic: false,
            }],
            next_ectopic_time: 0,
        }
    }

    /// Annotated beats (at least two), extended before and after.
    pub fn annotated(mut beats: Vec<Beat>) -> Result<Beats, String> {
        if beats.len() < 2 {
            return Err(format!(
                "{} annotated beats; at least two are needed",
                beats.len()
            ));
        }
        beats.sort_by(|a, b| a.r_time.total_cmp(&b.r_time));
        // Virtual beats before the record, one first-RR apart, to t < 0.
        let first_rr = beats[1].r_time - beats[0].r_time;
        let mut before = Vec::new();
        let mut t = beats[0].r_time;
        while t > -2.0 {
            t -= first_rr;
            before.push(Beat {
                r_time: t,
                ectopic: false,
            });
        }
        before.reverse();
        before.extend(beats);
        Ok(Beats {
            source: BeatSource::Annotated,
            beats: before,
            next_ectopic_time: 0,
        })
    }

    fn extend(&mut self) {
        let n = self.beats.len();
        let last = self.beats[n - 1];
        let next = match &mut self.source {
            BeatSource::Annotated => {
                let rr = last.r_time - self.beats[n - 2].r_time;
                Beat {
                    r_time: last.r_time + rr,
                    ectopic: false,
                }
            }
            BeatSource::Synthetic {
                rr,
                ectopic_rate,
                ectopic_times,
                rng,
            } => {
                let interval = rr.rr(last.r_time);
                // A premature beat after an ectopic one is not allowed: the
                // compensatory pause puts the next normal beat two normal
                // intervals after the last normal one.
                if last.ectopic {
                    let normal = self.beats[n - 2];
                    let full = rr.rr(normal.r_time);
                    Beat {
                        r_time: normal.r_time + 2.0 * full,
                        ectopic: false,
                    }
                } else {
                    let u = rng.uniform();
                    let mut ectopic = u < *ectopic_rate;
                    while let Some(t) = ectopic_times.get(self.next_ectopic_time) {
                        if *t <= last.r_time {
                            self.next_ectopic_time += 1;
                        } else if *t <= last.r_time + interval {
                            ectopic = true;
                            self.next_ectopic_time += 1;
                            break;
                        } else {
                            break;
                        }
                    }
                    let dt = if ectopic {
                        PVC_COUPLING * interval
                    } else {
                        interval
                    };
                    Beat {
                        r_time: last.r_time + dt,
                        ectopic,
                    }
                }
            }
        };
        self.beats.push(next);
    }

    /// Generates beats until one lies after `t`.
    pub fn cover(&mut self, t: f64) {
        while self.beats.last().is_some_and(|b| b.r_time <= t) {
            self.extend();
        }
    }

    /// The index of the last beat at or before `t` (`t` must not precede the
    /// first beat), generating as needed; beat `k + 1` exists afterwards.
    pub fn index_at(&mut self, t: f64) -> Option<usize> {
        self.cover(t);
        // Beats are made on demand, so `t` is mostly in the last interval
        // (the last beat is after `t` once covered): the search's answer
        // without the search.
        let n = self.beats.len();
        if n >= 2 && self.beats[n - 2].r_time <= t {
            return Some(n - 2);
        }
        let k = self.beats.partition_point(|b| b.r_time <= t);
        k.checked_sub(1)
    }

    /// Beat `k` (generated already).
    pub fn get(&self, k: usize) -> Beat {
        self.beats[k]
    }

    /// Beats generated so far.
    pub fn generated(&self) -> usize {
        self.beats.len()
    }

    /// Writes what generating beats changes: the beats, the cursor into the
    /// ectopic times and the random state (the RR process is a function of
    /// the configuration).
    pub fn save(&self, w: &mut StateWriter) {
        w.put_len(self.beats.len());
        for b in &self.beats {
            w.put_f64(b.r_time);
            w.put_bool(b.ectopic);
        }
        w.put_u64(self.next_ectopic_time as u64);
        if let BeatSource::Synthetic { rng, .. } = &self.source {
            rng.state().iter().for_each(|s| w.put_u64(*s));
        }
    }

    /// Reads what [`Beats::save`] wrote into beats of the same configuration:
    /// at least one beat, R times finite and increasing, the cursor within
    /// the ectopic times.
    pub fn load(&mut self, r: &mut StateReader<'_>) -> Result<(), StateError> {
        let n = r.u32("beat count")? as usize;
        // 9 bytes a beat: never allocate more than the state holds.
        if n == 0 || n > r.remaining() / 9 {
            return Err(StateError(format!(
                "serialized FMU state: {n} beats do not fit in its {} remaining bytes",
                r.remaining()
            )));
        }
        let mut beats = Vec::with_capacity(n);
        for _ in 0..n {
            let r_time = r.f64("R time")?;
            let ectopic = r.bool("ectopic flag")?;
            if !r_time.is_finite() || beats.last().is_some_and(|b: &Beat| b.r_time >= r_time) {
                return Err(StateError(format!(
                    "serialized FMU state: R time {r_time} s is not finite or not after the one before"
                )));
            }
            beats.push(Beat { r_time, ectopic });
        }
        let next = r.u64("ectopic-time cursor")? as usize;
        if let BeatSource::Synthetic {
            rng, ectopic_times, ..
        } = &mut self.source
        {
            if next > ectopic_times.len() {
                return Err(StateError(format!(
                    "serialized FMU state: ectopic-time cursor {next} past the {} ectopic times",
                    ectopic_times.len()
                )));
            }
            let mut st = [0u64; 4];
            for v in st.iter_mut() {
                *v = r.u64("beat random state")?;
            }
            *rng = Rng::from_state(st);
        }
        self.beats = beats;
        self.next_ectopic_time = next;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rr_process_has_the_requested_mean_and_spread() {
        let rr = RrProcess::new(120.0, 3.0, 0.37, 0.5, &mut Rng::new(3));
        let xs: Vec<f64> = (0..20000).map(|k| rr.rr(k as f64 * 0.05)).collect();
        let mean = xs.iter().sum::<f64>() / xs.len() as f64;
        let sd = (xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / xs.len() as f64).sqrt();
        // 60/120 = 0.5 s; 60·3/120² = 12.5 ms
        assert!((mean - 0.5).abs() < 0.002, "{mean}");
        assert!((sd / 0.0125 - 1.0).abs() < 0.15, "{sd}");
    }

    #[test]
    fn pvc_is_premature_with_a_compensatory_pause() {
        let rr = RrProcess::new(120.0, 0.0, 0.37, 0.5, &mut Rng::new(1));
        let mut b = Beats::synthetic(rr, 0.0, vec![2.3], Rng::new(2), 0.0);
        b.cover(5.0);
        let k = (0..b.generated())
            .find(|k| b.get(*k).ectopic)
            .expect("one PVC");
        let (prev, pvc, next) = (b.get(k - 1).r_time, b.get(k).r_time, b.get(k + 1).r_time);
        assert!((pvc - prev - 0.3).abs() < 1e-12, "coupling 0.6 RR");
        assert!(
            (next - prev - 1.0).abs() < 1e-12,
            "full compensatory pause: two RR"
        );
        assert_eq!((0..b.generated()).filter(|k| b.get(*k).ectopic).count(), 1);
    }

    #[test]
    fn the_beat_at_a_time_is_the_last_at_or_before_it() {
        // Against the definition (a search over every beat), at times both
        // in the last interval (the shortcut) and behind it.
        let rr = RrProcess::new(72.0, 4.0, 0.37, 0.5, &mut Rng::new(5));
        let mut b = Beats::synthetic(rr, 0.05, vec![], Rng::new(6), 0.2);
        let mut times: Vec<f64> = (0..4000).map(|k| 0.2 + k as f64 * 0.0025).collect();
        times.extend((0..400).map(|k| 0.2 + k as f64 * 0.02));
        for t in times {
            let k = b.index_at(t).expect("after the first beat");
            let last = (0..b.generated()).rfind(|j| b.get(*j).r_time <= t);
            assert_eq!(Some(k), last, "t = {t}");
        }
    }
}

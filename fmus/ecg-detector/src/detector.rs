//! The whole EcgDetector: QRS, T and P detection ([`WaveDetector`]), the
//! cardiac-cycle model ([`Cycle`], Fig 4.7 / Fig 3.2) and the heart period
//! from each wave type ([`WavePeriod`], section 4.4), one input sample at a time.

use crate::cycle::{Cycle, CycleSettings, CycleState};
use crate::period::{WavePeriod, heart_period};
use crate::qrs::{Settings, quality};
use crate::second_lead::SecondLead;
use crate::state::{Persist, get_opt, put_opt};
use crate::waves::{Kind, Wave, WaveDetector, WaveSettings};
use armc_fmi2::{StateError, StateReader, StateWriter};

/// Every setting of the detector.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct DetectorSettings {
    /// QRS detection.
    pub qrs: Settings,
    /// T and P detection.
    pub waves: WaveSettings,
    /// The cycle model.
    pub cycle: CycleSettings,
    /// Period estimates outside these bounds (s) are discarded (section 4.4).
    pub period_bounds: PeriodBounds,
    /// A second lead fills in beats ([`crate::second_lead`]).
    pub two_leads: bool,
}

/// Bounds of a plausible heart period (s).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PeriodBounds {
    /// The shortest (default 0.25 s, 240 bpm).
    pub min: f64,
    /// The longest (default 2 s, 30 bpm).
    pub max: f64,
}

impl Default for PeriodBounds {
    fn default() -> PeriodBounds {
        PeriodBounds {
            min: 0.25,
            max: 2.0,
        }
    }
}

/// The free parameters a search may tune, by their FMU names.
pub const TUNABLE: [&str; 10] = [
    "qrsThreshold",
    "noiseGain",
    "adaptation",
    "refractoryPeriod",
    "learningTime",
    "tThreshold",
    "pThreshold",
    "prTolerance",
    "rrTolerance",
    "overdueFactor",
];

impl DetectorSettings {
    /// Sets the free parameter `name` (one of [`TUNABLE`]) to `value`.
    pub fn set(&mut self, name: &str, value: f64) -> Result<(), String> {
        if !(value.is_finite() && value >= 0.0) {
            return Err(format!(
                "{name} = {value}: not a finite, non-negative number"
            ));
        }
        let field = match name {
            "qrsThreshold" => &mut self.qrs.threshold,
            "noiseGain" => &mut self.qrs.noise_gain,
            "adaptation" => &mut self.qrs.adapt,
            "refractoryPeriod" => &mut self.qrs.refractory,
            "learningTime" => &mut self.qrs.learning,
            "tThreshold" => &mut self.waves.t_threshold,
            "pThreshold" => &mut self.waves.p_threshold,
            "prTolerance" => &mut self.waves.pr_tolerance,
            "rrTolerance" => &mut self.cycle.rr_tolerance,
            "overdueFactor" => &mut self.cycle.overdue,
            _ => {
                return Err(format!(
                    "{name}: not a tunable parameter (they are: {})",
                    TUNABLE.join(", ")
                ));
            }
        };
        *field = value;
        Ok(())
    }
}

/// What is known about one wave type.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct WaveStatus {
    /// Detections so far.
    pub count: u64,
    /// The latest detection.
    pub latest: Option<Wave>,
    /// The period from this wave type.
    pub period: WavePeriod,
}

/// The streaming detector.
#[derive(Clone, Debug, PartialEq)]
pub struct EcgDetector {
    s: DetectorSettings,
    waves: WaveDetector,
    cycle: Cycle,
    status: [WaveStatus; 3],
    fs: f64,
    n: u64,
    second: Option<SecondLead>,
}

fn index(kind: Kind) -> usize {
    match kind {
        Kind::Qrs => 0,
        Kind::T => 1,
        Kind::P => 2,
    }
}

impl EcgDetector {
    /// A detector for an input sampled at `fs` Hz whose first sample is at t = 0.
    pub fn new(fs: f64, s: DetectorSettings) -> EcgDetector {
        EcgDetector {
            s,
            waves: WaveDetector::new(fs, s.qrs, s.waves),
            cycle: Cycle::new(s.cycle),
            status: Default::default(),
            fs,
            n: 0,
            second: s.two_leads.then(|| SecondLead::new(fs, s.qrs)),
        }
    }

    /// The input sample rate (Hz).
    pub fn fs(&self) -> f64 {
        self.fs
    }

    /// Input samples taken so far.
    pub fn samples(&self) -> u64 {
        self.n
    }

    /// The QRS detector's noise ratio (noise over signal peak level).
    pub fn noise_ratio(&self) -> f64 {
        self.waves.noise_ratio()
    }

    /// The signal quality in [0, 1]: 1 up to a noise ratio of
    /// [`crate::qrs::NOISE_FLOOR`], falling linearly to 0 at
    /// [`crate::qrs::NOISE_CEILING`].
    pub fn quality(&self) -> f64 {
        quality(self.noise_ratio())
    }

    /// The second lead, where there is one.
    pub fn second_lead(&self) -> Option<&SecondLead> {
        self.second.as_ref()
    }

    /// The confidence the FMU reports: the cycle model's times the quality,
    /// so that noise lowers it instead of passing as beats.
    pub fn confidence(&self) -> f64 {
        self.cycle.confidence() * self.quality()
    }

    /// Pushes the next input sample (mV); returns the waves decided at it.
    /// With two leads the second is taken as 0 (use [`EcgDetector::push_two`]).
    pub fn push(&mut self, x: f64) -> Vec<Wave> {
        self.push_two(x, 0.0)
    }

    /// Pushes the next sample of each lead (mV; `x2` is ignored with one
    /// lead); returns the waves decided at it.
    pub fn push_two(&mut self, x: f64, x2: f64) -> Vec<Wave> {
        let now = self.n as f64 / self.fs;
        self.n += 1;
        let mut found = self.waves.push(x);
        let q1 = self.quality();
        if let Some(second) = &mut self.second {
            found.retain(|w| w.kind != Kind::Qrs || second.first_lead(w.peak, w.decided, q1));
            if let Some(q) = second.push(x2, q1) {
                found.push(Wave {
                    kind: Kind::Qrs,
                    peak: q.peak,
                    decided: q.decided,
                });
            }
        }
        let bounds = (self.s.period_bounds.min, self.s.period_bounds.max);
        for w in &found {
            let st = &mut self.status[index(w.kind)];
            st.count += 1;
            st.latest = Some(*w);
            self.cycle.wave(w.kind, w.peak);
            let cycle = self.status[0].count;
            self.status[index(w.kind)]
                .period
                .detected(w.peak, cycle, bounds);
        }
        self.cycle.tick(now);
        found
    }

    /// What is known about `kind`.
    pub fn status(&self, kind: Kind) -> &WaveStatus {
        &self.status[index(kind)]
    }

    /// The heart period: the mean of the three waves' periods (section 4.4).
    pub fn heart_period(&self) -> Option<f64> {
        heart_period(&self.status.each_ref().map(|s| s.period.period()))
    }

    /// The cycle model's state.
    pub fn cycle_state(&self) -> CycleState {
        self.cycle.state()
    }

    /// The cycle model.
    pub fn cycle(&self) -> &Cycle {
        &self.cycle
    }
}

impl Persist for EcgDetector {
    fn save(&self, w: &mut StateWriter) {
        self.waves.save(w);
        if let Some(s) = &self.second {
            s.save(w);
        }
        self.cycle.save(w);
        w.put_u64(self.n);
        for st in &self.status {
            w.put_u64(st.count);
            put_opt(w, st.latest.map(|x| [x.peak, x.decided]));
            st.period.save(w);
        }
    }

    fn load(&mut self, r: &mut StateReader<'_>) -> Result<(), StateError> {
        self.waves.load(r)?;
        if let Some(s) = &mut self.second {
            s.load(r)?;
        }
        self.cycle.load(r)?;
        self.n = r.u64("input samples")?;
        // 2^53 samples are 800 000 years at 360 Hz: more is a forged state
        // (and would leave the sample times' f64 arithmetic inexact).
        if self.n > 1 << 53 {
            return Err(StateError(format!(
                "input samples: {} is not a sample count",
                self.n
            )));
        }
        for (st, kind) in self.status.iter_mut().zip([Kind::Qrs, Kind::T, Kind::P]) {
            st.count = r.u64("wave count")?;
            st.latest = get_opt::<2>(r, "latest wave")?.map(|[peak, decided]| Wave {
                kind,
                peak,
                decided,
            });
            st.period.load(r)?;
        }
        // Every count the next step's loops run on must be what the input
        // count implies (a state with one changed would step for hours).
        self.waves.check_counts(self.n)?;
        if let Some(s) = &self.second {
            s.check_counts(self.n)?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::qrs::{NOISE_CEILING, NOISE_FLOOR};

    /// The test train of [`crate::test_signal`] at RR = 0.83 s (72 bpm),
    /// 360 Hz. The synthetic ECG of HeartMotion is tested in
    /// tests/rust/ecg_detector.rs.
    fn train(seconds: f64) -> (Vec<f64>, f64, Vec<f64>) {
        let fs = 360.0;
        let (x, beats) = crate::test_signal::beat_train(fs, seconds, 0.83);
        (x, fs, beats)
    }

    /// Every wave of every beat after the learning time is found once, the
    /// three periods and the heart period are the train's 0.83 s, the cycle
    /// goes QRS → T → P and stays regular, and the confidence rises to within
    /// 0.75^k of 1 (k cycles closed, weight 0.25).
    #[test]
    fn a_regular_train_gives_its_period_and_a_regular_cycle() {
        let (x, fs, beats) = train(20.0);
        let mut d = EcgDetector::new(fs, DetectorSettings::default());
        let mut states = Vec::new();
        for v in &x {
            let found = d.push(*v);
            if !found.is_empty() {
                let kinds: Vec<Kind> = found.iter().map(|w| w.kind).collect();
                states.push((kinds, d.cycle_state()));
            }
        }
        let in_record = beats.iter().filter(|b| **b < 20.0 - 0.7).count() as u64;
        assert_eq!(d.status(Kind::Qrs).count, in_record, "{states:?}");
        for kind in [Kind::Qrs, Kind::T, Kind::P] {
            let p = d.status(kind).period.period().expect("a period");
            assert!((p - 0.83).abs() < 0.005, "{kind:?} period {p}");
        }
        assert!((d.heart_period().unwrap() - 0.83).abs() < 0.005);
        assert_eq!(d.cycle().irregular_events(), 0, "{states:?}");
        let k = (in_record - 2) as i32;
        assert!(d.cycle().confidence() >= 1.0 - 0.75f64.powi(k) - 1e-9);
        // The states follow the waves: T alone, then P decided with its QRS.
        for (i, (kinds, state)) in states.iter().enumerate() {
            let (want_kinds, want_state) = match i {
                0 => (vec![Kind::Qrs], CycleState::Systole),
                _ if i % 2 == 1 => (vec![Kind::T], CycleState::Diastole),
                _ => (vec![Kind::P, Kind::Qrs], CycleState::Systole),
            };
            assert_eq!((kinds, *state), (&want_kinds, want_state), "decision {i}");
        }
    }

    /// Noise lowers the confidence: on the clean train the quality is 1 (the
    /// noise ratio under [`NOISE_FLOOR`]), so the confidence is the cycle
    /// model's; with seeded white noise of the train's peak amplitude added
    /// from 10 s the noise ratio passes [`NOISE_CEILING`] and the reported
    /// confidence falls to 0 within the following 10 s, while the clean
    /// train's stays high.
    #[test]
    fn noise_lowers_the_confidence() {
        let (x, fs, _) = train(20.0);
        let peak = x.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let mut rng = armc_fmi2::rng::Rng::new(3);
        let noisy: Vec<f64> = x
            .iter()
            .enumerate()
            .map(|(k, v)| {
                v + if k as f64 / fs >= 10.0 {
                    0.5 * peak * rng.normal()
                } else {
                    0.0
                }
            })
            .collect();
        let mut clean = EcgDetector::new(fs, DetectorSettings::default());
        let mut dirty = EcgDetector::new(fs, DetectorSettings::default());
        for (a, b) in x.iter().zip(&noisy) {
            clean.push(*a);
            dirty.push(*b);
        }
        assert!(clean.noise_ratio() < NOISE_FLOOR, "{}", clean.noise_ratio());
        assert_eq!(clean.quality(), 1.0);
        assert_eq!(clean.confidence(), clean.cycle().confidence());
        assert!(clean.confidence() > 0.9);
        assert!(
            dirty.noise_ratio() > NOISE_CEILING,
            "{}",
            dirty.noise_ratio()
        );
        assert_eq!(dirty.confidence(), 0.0);
    }

    /// Beat 12 removed from the train: the cycle model flags the overdue QRS
    /// once and the confidence falls; afterwards the periods are 0.83 s again.
    #[test]
    fn a_dropped_beat_is_flagged() {
        let (mut x, fs, beats) = train(20.0);
        let gone = beats[12];
        for (i, v) in x.iter_mut().enumerate() {
            let t = i as f64 / fs;
            if (t - gone).abs() < 0.45 {
                *v = 0.0;
            }
        }
        let mut d = EcgDetector::new(fs, DetectorSettings::default());
        let (mut flagged, mut before, mut lowest) = (false, 0.0, 1.0f64);
        for (i, v) in x.iter().enumerate() {
            d.push(*v);
            let t = i as f64 / fs;
            flagged |= d.cycle().irregular();
            if t < gone {
                before = d.cycle().confidence();
            } else {
                lowest = lowest.min(d.cycle().confidence());
            }
        }
        assert!(flagged);
        assert_eq!(d.cycle().irregular_events(), 1);
        // Overdue from last R + 1.5 RR, the confidence decays with time
        // constant RR until the next QRS (at last R + 2 RR): by exp(−0.5) at
        // least, and then the irregular cycle lowers it by the weight 0.25.
        assert!(
            lowest <= before * (-0.5f64).exp() + 1e-9,
            "{before} -> {lowest}"
        );
        let p = d.status(Kind::T).period.period().unwrap();
        assert!((p - 0.83).abs() < 0.005, "T period {p}");
    }
}

//! The whole EcgDetector: QRS, T and P detection ([`WaveDetector`]), the
//! cardiac-cycle model ([`Cycle`], Fig 4.7 / Fig 3.2) and the heart period
//! from each wave type ([`WavePeriod`], section 4.4), one input sample at a time.

use crate::cycle::{Cycle, CycleSettings, CycleState};
use crate::period::{WavePeriod, heart_period};
use crate::qrs::Settings;
use crate::waves::{Kind, Wave, WaveDetector, WaveSettings};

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

    /// Pushes the next input sample (mV); returns the waves decided at it.
    pub fn push(&mut self, x: f64) -> Vec<Wave> {
        let now = self.n as f64 / self.fs;
        self.n += 1;
        let found = self.waves.push(x);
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

#[cfg(test)]
mod tests {
    use super::*;
    use heart_motion::generator::{Config, Generator};

    /// The synthetic ECG of HeartMotion's defaults (120 bpm, 257 Hz).
    fn synthetic(seed: u64, seconds: f64) -> (Vec<f64>, f64) {
        let cfg = Config {
            seed,
            ..Config::default()
        };
        let mut g = Generator::synthetic(&cfg).expect("default config");
        let fs = g.sample_rate();
        let n = (seconds * fs) as usize;
        ((0..n).map(|j| g.sample(j).ecg).collect(), fs)
    }

    fn decisions(x: &[f64], fs: f64) -> Vec<(usize, Wave)> {
        let mut d = EcgDetector::new(fs, DetectorSettings::default());
        let mut out = Vec::new();
        for (i, v) in x.iter().enumerate() {
            out.extend(d.push(*v).into_iter().map(|w| (i, w)));
        }
        out
    }

    /// Causality: replacing every sample after index m with something else
    /// (here noise of 1 mV) changes no decision made at or before m.
    #[test]
    fn no_decision_depends_on_a_later_sample() {
        let (x, fs) = synthetic(3, 30.0);
        let all = decisions(&x, fs);
        assert!(all.len() > 150, "{} decisions", all.len());
        for m in [1000usize, 2345, 4000, 6001] {
            let mut y = x.clone();
            let mut s = 12345u64;
            for v in y.iter_mut().skip(m + 1) {
                s = s
                    .wrapping_mul(6364136223846793005)
                    .wrapping_add(1442695040888963407);
                *v = (s >> 11) as f64 / (1u64 << 53) as f64 - 0.5;
            }
            let changed = decisions(&y, fs);
            let before = |d: &[(usize, Wave)]| -> Vec<(usize, Wave)> {
                d.iter().filter(|(i, _)| *i <= m).copied().collect()
            };
            assert_eq!(before(&all), before(&changed), "cut at sample {m}");
            assert!(
                changed.len() != all.len() || changed != all,
                "the noise changed nothing"
            );
        }
    }

    /// Every decision comes within its wave type's declared latency of the
    /// wave's peak, and never before it.
    #[test]
    fn every_decision_is_within_its_declared_latency() {
        for seed in [1, 2] {
            let (x, fs) = synthetic(seed, 40.0);
            let all = decisions(&x, fs);
            for (i, w) in &all {
                let decided = *i as f64 / fs;
                assert_eq!(decided, w.decided);
                let lat = w.decided - w.peak;
                assert!(
                    lat >= 0.0 && lat <= w.kind.max_latency(),
                    "{:?} at {} decided {lat} s later",
                    w.kind,
                    w.peak
                );
            }
        }
    }

    /// On the regular synthetic rhythm (120 bpm, RR std 1.5 bpm) the cycle
    /// model stays regular once learnt, the confidence ends near 1, and each
    /// wave's period is the generator's mean RR of 0.5 s within 5 %.
    #[test]
    fn a_regular_rhythm_is_regular() {
        let (x, fs) = synthetic(7, 40.0);
        let mut d = EcgDetector::new(fs, DetectorSettings::default());
        let mut irregular_after_10s = 0;
        for (i, v) in x.iter().enumerate() {
            d.push(*v);
            if i as f64 / fs > 10.0 && d.cycle().irregular() {
                irregular_after_10s += 1;
            }
        }
        assert!(
            irregular_after_10s as f64 / fs < 1.0,
            "irregular for {} s",
            irregular_after_10s as f64 / fs
        );
        assert!(d.cycle().confidence() > 0.9, "{}", d.cycle().confidence());
        for kind in [Kind::Qrs, Kind::T, Kind::P] {
            let p = d.status(kind).period.period().expect("a period");
            assert!((p - 0.5).abs() < 0.025, "{kind:?} period {p}");
        }
        let hp = d.heart_period().expect("a heart period");
        assert!((hp - 0.5).abs() < 0.025, "{hp}");
    }
}

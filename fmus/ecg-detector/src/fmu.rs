//! The FMU declaration: variables come from `modeldescriptions/EcgDetector.xml`
//! (generated), the model is [`EcgDetector`].
//!
//! The input is sampled at `sampleRate`: a communication step from t to t + h
//! takes the samples n with t ≤ t₀ + n / sampleRate < t + h, each with the
//! input value held over the step. With h = 1 / sampleRate (the usual set-up,
//! and `armc-experiments ecg-bench`'s) every step takes exactly one sample. Times are in
//! the master's time, t₀ being the start time.

use armc_fmi2::{
    BooleanRef, Environment, IntegerRef, Model, ModelDescription, Phase, RealRef, StateError,
    StateReader, StateWriter, StepError, Values,
};

use armc_fmi2::sampling::samples_in_step;

use crate::cycle::CycleSettings;
use crate::detector::{DetectorSettings, EcgDetector, PeriodBounds};
use crate::qrs::Settings;
use crate::state::Persist;
use crate::waves::{Kind, WaveSettings};

include!(concat!(env!("OUT_DIR"), "/model_description.rs"));

const KINDS: [Kind; 3] = [Kind::Qrs, Kind::T, Kind::P];
const PEAK_TIMES: [RealRef; 3] = [vr::RPEAKTIME, vr::TPEAKTIME, vr::PPEAKTIME];
const DECISION_TIMES: [RealRef; 3] = [vr::RDECISIONTIME, vr::TDECISIONTIME, vr::PDECISIONTIME];
const PERIODS: [RealRef; 3] = [vr::RRPERIOD, vr::TTPERIOD, vr::PPPERIOD];
const COUNTS: [IntegerRef; 3] = [vr::QRSCOUNT, vr::TCOUNT, vr::PCOUNT];
const PULSES: [BooleanRef; 3] = [vr::QRSPULSE, vr::TPULSE, vr::PPULSE];

/// The EcgDetector FMU model.
#[derive(Clone, Debug, Default)]
pub struct EcgDetectorFmu {
    detector: Option<EcgDetector>,
    start_time: f64,
    /// Which wave types were decided in the last step.
    pulses: [bool; 3],
}

/// The detector's settings from the parameter values.
fn settings(v: &Values) -> Result<DetectorSettings, String> {
    let s = DetectorSettings {
        qrs: Settings {
            threshold: v[vr::QRSTHRESHOLD],
            adapt: v[vr::ADAPTATION],
            refractory: v[vr::REFRACTORYPERIOD],
            learning: v[vr::LEARNINGTIME],
            noise_gain: v[vr::NOISEGAIN],
            noise_t_reach: v[vr::NOISETREACH],
            ..Settings::default()
        },
        waves: WaveSettings {
            t_threshold: v[vr::TTHRESHOLD],
            p_threshold: v[vr::PTHRESHOLD],
            pr_tolerance: v[vr::PRTOLERANCE],
            ..WaveSettings::default()
        },
        cycle: CycleSettings {
            rr_tolerance: v[vr::RRTOLERANCE],
            overdue: v[vr::OVERDUEFACTOR],
            confidence_rate: v[vr::CONFIDENCERATE],
        },
        period_bounds: PeriodBounds {
            min: v[vr::PERIODMIN],
            max: v[vr::PERIODMAX],
        },
        two_leads: v[vr::LEADS] == 2,
    };
    if s.period_bounds.min >= s.period_bounds.max {
        return Err(format!(
            "periodMin ({} s) must be below periodMax ({} s)",
            s.period_bounds.min, s.period_bounds.max
        ));
    }
    Ok(s)
}

fn or_unknown(x: Option<f64>) -> f64 {
    x.unwrap_or(-1.0)
}

impl Model for EcgDetectorFmu {
    const STATE_VERSION: u32 = 4;

    fn description() -> &'static ModelDescription {
        &MODEL_DESCRIPTION
    }

    fn instantiate(_env: &Environment) -> Result<Self, String> {
        Ok(EcgDetectorFmu::default())
    }

    fn configure(&mut self, v: &Values, phase: Phase, time: f64) -> Result<(), String> {
        // All parameters are fixed: they act in Initialization only.
        if phase == Phase::Initialization {
            self.detector = Some(EcgDetector::new(v[vr::SAMPLERATE], settings(v)?));
            self.start_time = time;
            self.pulses = [false; 3];
        }
        Ok(())
    }

    fn calculate_values(&self, v: &mut Values) {
        let Some(d) = &self.detector else { return };
        let t0 = self.start_time;
        for (i, kind) in KINDS.iter().enumerate() {
            let st = d.status(*kind);
            v[PEAK_TIMES[i]] = or_unknown(st.latest.map(|w| t0 + w.peak));
            v[DECISION_TIMES[i]] = or_unknown(st.latest.map(|w| t0 + w.decided));
            v[PERIODS[i]] = or_unknown(st.period.period());
            v[COUNTS[i]] = i32::try_from(st.count).unwrap_or(i32::MAX);
            v[PULSES[i]] = self.pulses[i];
        }
        v[vr::HEARTPERIOD] = or_unknown(d.heart_period());
        v[vr::CONFIDENCE] = d.confidence();
        v[vr::CYCLESTATE] = d.cycle_state() as i32;
        v[vr::IRREGULAREVENTS] = i32::try_from(d.cycle().irregular_events()).unwrap_or(i32::MAX);
        v[vr::IRREGULAR] = d.cycle().irregular();
    }

    fn do_step(&mut self, v: &mut Values, t: f64, h: f64) -> Result<(), StepError> {
        let d = self
            .detector
            .as_mut()
            .ok_or_else(|| StepError::Failed("the detector was never initialised".into()))?;
        // The layer refuses non-finite values when they are set.
        let (x, x2) = (v[vr::ECG], v[vr::ECG2]);
        let n = samples_in_step(t, h, self.start_time, d.fs(), d.samples())?;
        self.pulses = [false; 3];
        for _ in 0..n {
            for w in d.push_two(x, x2) {
                let i = KINDS.iter().position(|k| *k == w.kind).unwrap_or(0);
                self.pulses[i] = true;
            }
        }
        self.calculate_values(v);
        Ok(())
    }

    fn save(&self, w: &mut StateWriter) {
        w.put_f64(self.start_time);
        for p in self.pulses {
            w.put_bool(p);
        }
        w.put_bool(self.detector.is_some());
        if let Some(d) = &self.detector {
            d.save(w);
        }
    }

    fn load(&mut self, v: &Values, r: &mut StateReader<'_>) -> Result<(), StateError> {
        self.start_time = r.f64("start time")?;
        for p in self.pulses.iter_mut() {
            *p = r.bool("pulse")?;
        }
        self.detector = if r.bool("detector initialised")? {
            // Built from the saved parameters, then filled with the saved state.
            let mut d = EcgDetector::new(v[vr::SAMPLERATE], settings(v).map_err(StateError)?);
            d.load(r)?;
            Some(d)
        } else {
            None
        };
        Ok(())
    }
}

armc_fmi2::export_fmu!(EcgDetectorFmu);

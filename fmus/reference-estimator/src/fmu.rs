//! The FMU declaration: variables come from
//! `modeldescriptions/ReferenceEstimator.xml` (generated), the model is
//! [`Estimator`].
//!
//! The input is sampled at `sampleRate`: a communication step from t to t + h
//! takes the samples n with t ≤ t₀ + n / sampleRate < t + h, each with the
//! inputs held over the step (so with h = 1 / sampleRate, the usual set-up,
//! every step takes one sample). The outputs are not direct feedthrough:
//! after a step, `estimate<A><m>` is the prediction of the first sample not
//! yet taken plus m samples, which is the output time plus m / sampleRate
//! whenever the steps are whole samples.

use std::cell::Cell;

use armc_fmi2::sampling::samples_in_step;
use armc_fmi2::{
    Environment, Model, ModelDescription, Phase, RealRef, StateError, StateReader, StateWriter,
    StepError, Values,
};
use armc_iir::Cheby2;

use crate::adaptive::AdaptiveSettings;
use crate::complementary::FilterSettings;
use crate::estimator::{EcgInputs, Estimator, MAX_HORIZON, Mode, Settings};
use crate::period::Rhythm;
use crate::zero_phase::ZeroPhase;

include!(concat!(env!("OUT_DIR"), "/model_description.rs"));

const POSITION: [RealRef; 3] = [vr::POSITIONX, vr::POSITIONY, vr::POSITIONZ];
/// The first preview input and the first estimate output of each axis; the
/// 200 (201) of an axis are consecutive.
const PREVIEW: [RealRef; 3] = [vr::PREVIEWX1, vr::PREVIEWY1, vr::PREVIEWZ1];
const ESTIMATE: [RealRef; 3] = [vr::ESTIMATEX0, vr::ESTIMATEY0, vr::ESTIMATEZ0];
const BREATHING: [RealRef; 3] = [vr::BREATHINGX, vr::BREATHINGY, vr::BREATHINGZ];
const HEARTBEAT: [RealRef; 3] = [vr::HEARTBEATX, vr::HEARTBEATY, vr::HEARTBEATZ];
const FILTERED: [RealRef; 3] = [vr::FILTEREDX, vr::FILTEREDY, vr::FILTEREDZ];
/// Preview inputs per axis.
const PREVIEW_LENGTH: usize = 200;

/// The ReferenceEstimator FMU model.
#[derive(Clone, Debug, Default)]
pub struct ReferenceEstimatorFmu {
    env: Environment,
    estimator: Option<Estimator>,
    start_time: f64,
    /// Per axis, the estimates at and beyond this index are 0 in the values
    /// (so a step writes m = 0..=T and clears only what a longer horizon
    /// of an earlier configuration left).
    written: Cell<usize>,
}

fn non_negative(v: &Values, r: armc_fmi2::IntegerRef, name: &str) -> Result<usize, String> {
    usize::try_from(v[r]).map_err(|_| format!("{name} = {} must not be negative", v[r]))
}

/// The estimator's settings from the parameter values.
fn settings(v: &Values) -> Result<Settings, String> {
    let mode = Mode::from_code(v[vr::MODE]).ok_or_else(|| {
        format!(
            "mode = {} is none of 0 constant, 1 ecg, 2 adaptive, 3 exact",
            v[vr::MODE]
        )
    })?;
    let fs = v[vr::SAMPLERATE];
    Ok(Settings {
        mode,
        fs,
        horizon: non_negative(v, vr::HORIZON, "horizon")?,
        order: v[vr::CORRECTIONORDER],
        buffer: non_negative(v, vr::BUFFERLENGTH, "bufferLength")?,
        constant_period: v[vr::CONSTANTPERIOD],
        period_min: v[vr::PERIODMIN],
        period_max: v[vr::PERIODMAX],
        delay_compensation: v[vr::DELAYCOMPENSATION],
        offset_cutoff: v[vr::OFFSETCUTOFF],
        filters: FilterSettings {
            noise: Cheby2 {
                order: non_negative(v, vr::NOISEORDER, "noiseOrder")?,
                attenuation_db: v[vr::NOISEATTENUATION],
                edge_hz: v[vr::NOISEEDGE],
                fs,
            },
            breathing: Cheby2 {
                order: non_negative(v, vr::BREATHINGORDER, "breathingOrder")?,
                attenuation_db: v[vr::BREATHINGATTENUATION],
                edge_hz: v[vr::BREATHINGEDGE],
                fs,
            },
        },
        adaptive: AdaptiveSettings {
            template_gain: v[vr::TEMPLATEGAIN],
            level_noise: v[vr::LEVELNOISE],
            rate_noise: v[vr::RATENOISE],
            gain_noise: v[vr::GAINNOISE],
            measurement_noise: v[vr::MEASUREMENTNOISE],
            gate: v[vr::OUTLIERGATE],
            correction_smoothing: v[vr::CORRECTIONSMOOTHING],
        },
        confidence_scale: v[vr::CONFIDENCESCALE],
    })
}

impl ReferenceEstimatorFmu {
    fn build(&self, v: &Values) -> Result<Estimator, String> {
        let s = settings(v)?;
        let file = v.string(vr::ZEROPHASEFILE).to_owned();
        let zero_phase = if file.is_empty() {
            None
        } else {
            let path = self.env.resolve_file("zeroPhaseFile", &file)?;
            Some(ZeroPhase::from_csv(&path, &s.filters)?)
        };
        Estimator::new(s, zero_phase)
    }
}

impl Model for ReferenceEstimatorFmu {
    const STATE_VERSION: u32 = 2;

    fn description() -> &'static ModelDescription {
        &MODEL_DESCRIPTION
    }

    fn instantiate(env: &Environment) -> Result<Self, String> {
        Ok(ReferenceEstimatorFmu {
            env: env.clone(),
            ..Default::default()
        })
    }

    fn configure(&mut self, v: &Values, phase: Phase, time: f64) -> Result<(), String> {
        // All parameters are fixed: they act in Initialization only.
        if phase == Phase::Initialization {
            self.estimator = Some(self.build(v)?);
            self.start_time = time;
        }
        Ok(())
    }

    fn calculate_values(&self, v: &mut Values) {
        let Some(e) = &self.estimator else { return };
        let t = e.settings().horizon;
        let written = self.written.replace(t + 1);
        for i in 0..3 {
            // estimate m for m = 0..=T, 0 beyond.
            if e.settings().mode == Mode::Exact {
                let mut out = [0.0; MAX_HORIZON + 1];
                let previews = v.reals(PREVIEW[i], PREVIEW_LENGTH);
                let preview = |j: usize| previews[j.clamp(1, PREVIEW_LENGTH) - 1];
                e.predict_axis(i, Some(&preview), &mut out[..=t]);
                v.reals_mut(ESTIMATE[i], t + 1).copy_from_slice(&out[..=t]);
            } else {
                e.predict_axis(i, None, v.reals_mut(ESTIMATE[i], t + 1));
            }
            if written > t + 1 {
                v.reals_mut(ESTIMATE[i], written)[t + 1..].fill(0.0);
            }
            let s = e.split(i);
            v[BREATHING[i]] = s.breathing;
            v[HEARTBEAT[i]] = s.heartbeat;
            v[FILTERED[i]] = s.filtered;
        }
        let n = e.period();
        v[vr::PERIOD] = n as f64 / e.settings().fs;
        v[vr::PERIODSAMPLES] = i32::try_from(n).unwrap_or(i32::MAX);
        v[vr::CONFIDENCE] = e.confidence();
        v[vr::PREDICTIONERROR] = e.prediction_error();
        v[vr::TEMPLATEINUSE] = e.template_in_use();
        let (noise, breathing) = e.filter_delays();
        v[vr::NOISEFILTERDELAY] = noise;
        v[vr::BREATHINGFILTERDELAY] = breathing;
    }

    fn do_step(&mut self, v: &mut Values, t: f64, h: f64) -> Result<(), StepError> {
        let t0 = self.start_time;
        let e = self
            .estimator
            .as_mut()
            .ok_or_else(|| StepError::Failed("the estimator was never initialised".into()))?;
        // The layer refuses non-finite values when they are set.
        let position = POSITION.map(|r| v[r]);
        let fs = e.settings().fs;
        let ecg = EcgInputs {
            rhythm: Rhythm {
                heart_period: v[vr::HEARTPERIOD],
                irregular: v[vr::IRREGULAR],
            },
            confidence: v[vr::ECGCONFIDENCE],
            qrs_count: v[vr::QRSCOUNT],
            r_peak_time: if v[vr::RPEAKTIME] >= 0.0 {
                v[vr::RPEAKTIME] - t0
            } else {
                -1.0
            },
        };
        for _ in 0..samples_in_step(t, h, t0, fs, e.samples())? {
            e.push(position, &ecg);
        }
        self.calculate_values(v);
        Ok(())
    }

    fn save(&self, w: &mut StateWriter) {
        w.put_f64(self.start_time);
        w.put_bool(self.estimator.is_some());
        if let Some(e) = &self.estimator {
            e.save(w);
        }
    }

    fn load(&mut self, v: &Values, r: &mut StateReader<'_>) -> Result<(), StateError> {
        self.start_time = r.f64("start time")?;
        // The values came with the state: clear beyond the horizon once.
        self.written.set(MAX_HORIZON + 1);
        self.estimator = if r.bool("estimator initialised")? {
            // Built from the saved parameters, then filled with the saved state.
            let mut e = self.build(v).map_err(StateError)?;
            e.load(r)?;
            Some(e)
        } else {
            None
        };
        Ok(())
    }
}

armc_fmi2::export_fmu!(ReferenceEstimatorFmu);

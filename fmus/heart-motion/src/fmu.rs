//! The FMU declaration: variables from `modeldescriptions/HeartMotion.xml`
//! (generated), the model is [`Generator`]. No inputs: every output depends on
//! the parameters and the time only.

use std::cell::{Cell, RefCell};

use armc_fmi2::{
    Environment, Model, ModelDescription, Phase, RealRef, StateError, StateReader, StateWriter,
    StepError, Values,
};

use crate::ecg_faults::{self, EcgFault};
use crate::generator::{Config, Generator};
use crate::interpolate::Interpolation;
use crate::replay;

include!(concat!(env!("OUT_DIR"), "/model_description.rs"));

/// Preview samples at most.
pub const MAX_PREVIEW: usize = 200;

/// Data samples one `fmi2DoStep` may generate (about an hour at 257 Hz, a
/// few seconds of computing); a longer step is refused with its size, so no
/// call's time depends on what a master asks for.
pub const MAX_STEP_SAMPLES: f64 = 1e6;

/// The HeartMotion model.
#[derive(Clone, Debug)]
pub struct HeartMotion {
    env: Environment,
    /// Generated lazily while outputs are computed, hence the cell.
    generator: RefCell<Option<Generator>>,
    time: f64,
    interpolation: Interpolation,
    preview_length: usize,
    /// Per axis, the preview values at and beyond this index are 0 in the
    /// values (a step clears only what a longer preview left).
    preview_written: Cell<usize>,
    preview_step: f64,
    /// The preview shows the measured position instead of the noise-free
    /// truth (`previewMeasured`).
    preview_measured: bool,
    /// Data seconds per simulated second.
    rate: f64,
    /// The simulated time at which the data start (the experiment's start
    /// time, so that any start time costs what 0 does).
    origin: f64,
    /// Faults injected into the ECG output (`ecgFaults`).
    ecg_faults: Vec<EcgFault>,
    /// The seed, for the faults' noise.
    seed: u64,
}

/// A ground-truth data time `td` (s) in simulated time (negative: none).
fn sim_time(td: f64, rate: f64, origin: f64) -> f64 {
    if td < 0.0 { td } else { origin + td / rate }
}

const POSITION: [RealRef; 3] = [vr::POSITIONX, vr::POSITIONY, vr::POSITIONZ];
const BREATHING: [RealRef; 3] = [vr::BREATHINGX, vr::BREATHINGY, vr::BREATHINGZ];
const HEARTBEAT: [RealRef; 3] = [vr::HEARTBEATX, vr::HEARTBEATY, vr::HEARTBEATZ];
/// The first preview variable of each axis; the 200 of an axis are consecutive.
const PREVIEW: [RealRef; 3] = [vr::PREVIEWX1, vr::PREVIEWY1, vr::PREVIEWZ1];

fn config(v: &Values) -> Result<Config, String> {
    let ectopic_times = v
        .string(vr::ECTOPICTIMES)
        .split(',')
        .map(str::trim)
        .filter(|s| !s.is_empty())
        .map(|s| {
            s.parse::<f64>()
                .ok()
                .filter(|t| t.is_finite())
                .ok_or_else(|| format!("ectopicTimes: '{s}' is not a time in seconds"))
        })
        .collect::<Result<Vec<f64>, String>>()?;
    Ok(Config {
        seed: v[vr::SEED] as u32 as u64,
        heart_rate: v[vr::HEARTRATE],
        heart_rate_std: v[vr::HEARTRATESTD],
        respiration_rate: v[vr::RESPIRATIONRATE],
        lf_hf_ratio: v[vr::LFHFRATIO],
        electromechanical_delay: v[vr::ELECTROMECHANICALDELAY],
        breathing_rms: v[vr::BREATHINGRMS],
        heartbeat_rms: v[vr::HEARTBEATRMS],
        amplitude_modulation: v[vr::AMPLITUDEMODULATION],
        noise_std: v[vr::NOISESTD],
        outlier_rate: v[vr::OUTLIERRATE],
        outlier_magnitude: v[vr::OUTLIERMAGNITUDE],
        ectopic_rate: v[vr::ECTOPICRATE],
        ectopic_times,
        sample_rate: v[vr::SAMPLERATE],
    })
}

fn playback_rate(v: &Values) -> Result<f64, String> {
    let r = v[vr::PLAYBACKRATE];
    if r.is_finite() && r > 0.0 {
        Ok(r)
    } else {
        Err(format!("playbackRate = {r} must be positive"))
    }
}

impl HeartMotion {
    fn build(&self, v: &Values) -> Result<Generator, String> {
        let c = config(v)?;
        let file = v.string(vr::REPLAYFILE).trim().to_owned();
        if file.is_empty() {
            return Generator::synthetic(&c);
        }
        let path = self.env.resolve_file("replayFile", &file)?;
        if path.extension().is_some_and(|e| e == "hea") {
            replay::wfdb(&c, &path, v.string(vr::ECGCHANNEL))
        } else {
            replay::csv(&c, &path)
        }
    }
}

impl Model for HeartMotion {
    const STATE_VERSION: u32 = 2;

    fn description() -> &'static ModelDescription {
        &MODEL_DESCRIPTION
    }

    fn instantiate(env: &Environment) -> Result<Self, String> {
        Ok(HeartMotion {
            env: env.clone(),
            generator: RefCell::new(None),
            time: 0.0,
            interpolation: Interpolation::Cubic,
            preview_length: 0,
            preview_written: Cell::new(0),
            preview_step: 0.0005,
            preview_measured: false,
            rate: 1.0,
            origin: 0.0,
            ecg_faults: Vec::new(),
            seed: 0,
        })
    }

    fn configure(&mut self, v: &Values, phase: Phase, time: f64) -> Result<(), String> {
        if phase != Phase::Initialization {
            return Ok(());
        }
        self.interpolation =
            Interpolation::from_code(v[vr::INTERPOLATION]).ok_or(Interpolation::CODES)?;
        self.preview_length = v[vr::PREVIEWLENGTH].clamp(0, MAX_PREVIEW as i32) as usize;
        self.preview_step = v[vr::PREVIEWSTEP];
        self.preview_measured = v[vr::PREVIEWMEASURED];
        self.rate = playback_rate(v)?;
        self.ecg_faults = ecg_faults::parse(v.string(vr::ECGFAULTS))?;
        self.seed = v[vr::SEED] as u32 as u64;
        self.time = time;
        self.origin = time;
        *self.generator.borrow_mut() = Some(self.build(v)?);
        Ok(())
    }

    fn calculate_values(&self, v: &mut Values) {
        let mut g = self.generator.borrow_mut();
        let Some(g) = g.as_mut() else { return };
        let (t, rate, origin) = (self.time, self.rate, self.origin);
        let data = |t: f64| (t - origin) * rate;
        let s = g.at(data(t), self.interpolation);
        for i in 0..3 {
            v[POSITION[i]] = s.position[i];
            v[BREATHING[i]] = s.breathing[i];
            v[HEARTBEAT[i]] = s.heartbeat[i];
        }
        let td = data(t);
        let sample = (td * g.sample_rate()).floor().max(0.0) as u64;
        v[vr::ECG] = ecg_faults::apply(&self.ecg_faults, td, s.ecg, sample, self.seed);
        let truth = g.truth(td);
        v[vr::LASTRTIME] = sim_time(truth.last_r, rate, origin);
        v[vr::LASTPTIME] = sim_time(truth.last_p, rate, origin);
        v[vr::LASTTTIME] = sim_time(truth.last_t, rate, origin);
        v[vr::CARDIACPHASE] = truth.phase;
        v[vr::BEATINDEX] = truth.beat_index.clamp(-1, i32::MAX as i64) as i32;
        v[vr::ECTOPIC] = truth.ectopic;
        for j in 0..self.preview_length.min(MAX_PREVIEW) {
            let tj = t + (j + 1) as f64 * self.preview_step;
            let f = g.at(data(tj), self.interpolation);
            for i in 0..3 {
                // The thesis's exact reference is the future of its measured
                // data (5.2); ours by default the noise-free truth.
                v[RealRef(PREVIEW[i].0 + j as u32)] = if self.preview_measured {
                    f.position[i]
                } else {
                    f.breathing[i] + f.heartbeat[i]
                };
            }
        }
        let length = self.preview_length.min(MAX_PREVIEW);
        let written = self.preview_written.replace(length);
        if written > length {
            for first in PREVIEW {
                v.reals_mut(first, written)[length..].fill(0.0);
            }
        }
    }

    fn do_step(&mut self, v: &mut Values, t: f64, h: f64) -> Result<(), StepError> {
        let end = t + h;
        if let Some(g) = self.generator.borrow_mut().as_mut() {
            let data_end = (end - self.origin) * self.rate;
            let preview = self.preview_length as f64 * self.preview_step * self.rate;
            let needed = ((data_end + preview) * g.sample_rate()).ceil() - g.generated() as f64;
            if needed > MAX_STEP_SAMPLES {
                return Err(StepError::Rejected(format!(
                    "communicationStepSize {h} s would generate {needed:.3e} data samples; \
                     more than {MAX_STEP_SAMPLES:.0e} per call are refused (split the step)"
                )));
            }
            // Cubic delivery at t needs the sample before the one at or
            // before t; older ones are dropped as they are made, so a long
            // step streams in constant memory.
            let j = (data_end * g.sample_rate()).floor();
            g.forget_before((j.max(0.0) as usize).saturating_sub(2));
        }
        self.time = end;
        self.calculate_values(v);
        Ok(())
    }

    fn save(&self, w: &mut StateWriter) {
        w.put_f64(self.time);
        w.put_f64(self.origin);
        let g = self.generator.borrow();
        w.put_bool(g.is_some());
        if let Some(g) = g.as_ref() {
            g.save(w);
        }
    }

    fn load(&mut self, v: &Values, r: &mut StateReader<'_>) -> Result<(), StateError> {
        self.interpolation = Interpolation::from_code(v[vr::INTERPOLATION])
            .ok_or_else(|| StateError(Interpolation::CODES.into()))?;
        self.preview_length = v[vr::PREVIEWLENGTH].clamp(0, MAX_PREVIEW as i32) as usize;
        // The values came with the state: clear beyond the preview once.
        self.preview_written.set(MAX_PREVIEW);
        self.preview_step = v[vr::PREVIEWSTEP];
        self.preview_measured = v[vr::PREVIEWMEASURED];
        self.rate = playback_rate(v).map_err(StateError)?;
        self.ecg_faults = ecg_faults::parse(v.string(vr::ECGFAULTS)).map_err(StateError)?;
        self.seed = v[vr::SEED] as u32 as u64;
        let (time, origin) = (r.f64("time")?, r.f64("start time")?);
        if !(time.is_finite() && origin.is_finite() && time >= origin) {
            return Err(StateError(format!(
                "serialized FMU state: time {time} s before its start {origin} s"
            )));
        }
        self.time = time;
        self.origin = origin;
        let generator = if r.bool("generator present")? {
            // Rebuilt from the parameters (O(record) for a replay, nothing
            // generated), then the saved samples and states put back.
            let mut g = self.build(v).map_err(StateError)?;
            let preview = self.preview_length as f64 * self.preview_step;
            g.load(r, (time - origin + preview) * self.rate)?;
            Some(g)
        } else {
            None
        };
        *self.generator.borrow_mut() = generator;
        Ok(())
    }
}

armc_fmi2::export_fmu!(HeartMotion);

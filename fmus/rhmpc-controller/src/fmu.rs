//! The FMU declaration: variables come from
//! `modeldescriptions/RhmpcController.xml` (generated), the model is
//! [`Controller`].
//!
//! One control step per sample at `sampleRate`: a communication step from
//! t to t + h takes the samples n with t ≤ t₀ + n / sampleRate < t + h
//! ([`armc_fmi2::sampling`]), the inputs held over the step. The outputs do
//! not depend directly on the inputs: the torque after a step is the one
//! for the next step, computed from the inputs of this one.

use armc_fmi2::sampling::samples_in_step;
use armc_fmi2::{
    BooleanRef, Environment, IntegerRef, Model, ModelDescription, Phase, RealRef, StateError,
    StateReader, StateWriter, StepError, Values,
};

use crate::compensation::CompensationSettings;
use crate::controller::{AxisSettings, Controller, Inputs, Law, Settings};
use crate::placement::PlacementSpec;
use crate::rhmpc::{Terminal, Weights};

include!(concat!(env!("OUT_DIR"), "/model_description.rs"));

/// Reference samples per axis (yEst<i>_0 … yEst<i>_200, consecutive).
const Y_EST: usize = 201;
const POSITION: [RealRef; 3] = [vr::POSITION1, vr::POSITION2, vr::POSITION3];
const YEST0: [RealRef; 3] = [vr::YEST1_0, vr::YEST2_0, vr::YEST3_0];
const BREATHING: [RealRef; 3] = [vr::BREATHING1, vr::BREATHING2, vr::BREATHING3];
const HEART: [RealRef; 3] = [vr::HEARTPOSITION1, vr::HEARTPOSITION2, vr::HEARTPOSITION3];
const TORQUE: [RealRef; 3] = [vr::TORQUE1, vr::TORQUE2, vr::TORQUE3];
const FEEDBACK: [RealRef; 3] = [
    vr::TORQUEFEEDBACK1,
    vr::TORQUEFEEDBACK2,
    vr::TORQUEFEEDBACK3,
];
const FEEDFORWARD: [RealRef; 3] = [
    vr::TORQUEFEEDFORWARD1,
    vr::TORQUEFEEDFORWARD2,
    vr::TORQUEFEEDFORWARD3,
];
const COMPENSATION: [RealRef; 3] = [
    vr::TORQUECOMPENSATION1,
    vr::TORQUECOMPENSATION2,
    vr::TORQUECOMPENSATION3,
];
const FRICTION: [RealRef; 3] = [
    vr::FRICTIONCOMPENSATION1,
    vr::FRICTIONCOMPENSATION2,
    vr::FRICTIONCOMPENSATION3,
];
const STATE: [RealRef; 3] = [
    vr::STATEESTIMATE1_1,
    vr::STATEESTIMATE2_1,
    vr::STATEESTIMATE3_1,
];
const Q2: [RealRef; 3] = [vr::Q2_1, vr::Q2_2, vr::Q2_3];
const R: [RealRef; 3] = [vr::R_1, vr::R_2, vr::R_3];
const KP: [RealRef; 3] = [vr::KP_1, vr::KP_2, vr::KP_3];
const KD: [RealRef; 3] = [vr::KD_1, vr::KD_2, vr::KD_3];
const LIMIT: [RealRef; 3] = [vr::TORQUELIMIT1, vr::TORQUELIMIT2, vr::TORQUELIMIT3];
const MODE_IN_FORCE: IntegerRef = vr::MODEINFORCE;
const SAFE: BooleanRef = vr::SAFEMODE;
/// `modeInForce` while the safe mode holds the measured position.
const SAFE_MODE_CODE: i32 = 3;

/// The RhmpcController FMU model.
#[derive(Clone, Debug, Default)]
pub struct RhmpcControllerFmu {
    controller: Option<Controller>,
    start_time: f64,
    samples: u64,
}

/// The controller's settings from the parameter values.
fn settings(v: &Values) -> Result<Settings, String> {
    let law = Law::from_code(v[vr::MODE]).ok_or_else(|| {
        format!(
            "mode = {} is none of 0 rhmpc, 1 pd, 2 pole_placement",
            v[vr::MODE]
        )
    })?;
    let horizon = usize::try_from(v[vr::HORIZON])
        .ok()
        .filter(|t| (1..Y_EST - 1).contains(t))
        .ok_or_else(|| format!("horizon = {} must be 1 to {}", v[vr::HORIZON], Y_EST - 2))?;
    let axes = [0, 1, 2].map(|i| AxisSettings {
        weights: Weights {
            q1: v[vr::Q1],
            q2: v[Q2[i]],
            r: v[R[i]],
        },
        pd: (v[KP[i]], v[KD[i]]),
        torque_limit: v[LIMIT[i]],
    });
    Ok(Settings {
        law,
        fs: v[vr::SAMPLERATE],
        horizon,
        terminal: if v[vr::THESISTERMINAL] {
            Terminal::Thesis
        } else {
            Terminal::Consistent
        },
        disturbance_pole: v[vr::DISTURBANCEOBSERVER].then(|| v[vr::DISTURBANCEPOLE]),
        observer_poles: [
            v[vr::OBSERVERPOLE1],
            v[vr::OBSERVERPOLE2],
            v[vr::OBSERVERPOLE3],
            v[vr::OBSERVERPOLE4],
        ],
        pd_placement: (v[vr::PDFREQUENCY] > 0.0).then(|| (v[vr::PDFREQUENCY], v[vr::PDDAMPING])),
        pp: PlacementSpec {
            frequency: v[vr::PPFREQUENCY],
            damping: v[vr::PPDAMPING],
            mode_damping: v[vr::PPMODEDAMPING],
            mode_frequency: v[vr::PPMODEFREQUENCY],
        },
        axes,
        confidence_threshold: v[vr::CONFIDENCETHRESHOLD],
        fade_time: v[vr::FADETIME],
        safe_follows_heart: v[vr::SAFEFOLLOWSHEART],
        compensation: v[vr::RIGIDBODYCOMPENSATION].then(|| CompensationSettings {
            friction: FRICTION.map(|r| v[r]),
            friction_velocity: v[vr::FRICTIONVELOCITY],
        }),
    })
}

impl Model for RhmpcControllerFmu {
    const STATE_VERSION: u32 = 3;

    fn description() -> &'static ModelDescription {
        &MODEL_DESCRIPTION
    }

    fn instantiate(_env: &Environment) -> Result<Self, String> {
        Ok(RhmpcControllerFmu::default())
    }

    fn configure(&mut self, v: &Values, phase: Phase, time: f64) -> Result<(), String> {
        // All parameters are fixed: they act in Initialization only.
        if phase == Phase::Initialization {
            self.controller = Some(Controller::new(settings(v)?)?);
            self.start_time = time;
            self.samples = 0;
        }
        Ok(())
    }

    fn calculate_values(&self, v: &mut Values) {
        let Some(c) = &self.controller else { return };
        for i in 0..3 {
            v[TORQUE[i]] = c.torque(i);
            let (fb, ff) = c.parts(i);
            v[FEEDBACK[i]] = fb;
            v[FEEDFORWARD[i]] = ff;
            v[COMPENSATION[i]] = c.compensation(i);
            let x = c.state(i).as_slice();
            v.reals_mut(STATE[i], x.len()).copy_from_slice(x);
        }
        let w = c.weight();
        v[vr::FEEDFORWARDWEIGHT] = w;
        v[SAFE] = w == 0.0;
        v[MODE_IN_FORCE] = if w == 0.0 {
            SAFE_MODE_CODE
        } else {
            c.settings().law as i32
        };
    }

    fn do_step(&mut self, v: &mut Values, t: f64, h: f64) -> Result<(), StepError> {
        let c = self
            .controller
            .as_mut()
            .ok_or_else(|| StepError::Failed("the controller was never initialised".into()))?;
        let n = samples_in_step(t, h, self.start_time, c.settings().fs, self.samples)?;
        // The layer refuses non-finite values when they are set.
        let position = POSITION.map(|r| v[r]);
        // The reference over k + 1 .. k + 1 + T reads y_est[1 ..= T + 1]; the
        // estimator of the same horizon gives y_est[0 ..= T], so the last
        // point holds y_est[T] (beyond the slice, see `reference`) rather
        // than reading the 0 of an estimate it never makes.
        let used = (c.settings().horizon + 1).min(Y_EST);
        let axis = |i: usize| v.reals(YEST0[i], used);
        let inputs = Inputs {
            position,
            y_est: [axis(0), axis(1), axis(2)],
            breathing: BREATHING.map(|r| v[r]),
            heart: HEART.map(|r| v[r]),
            irregular: v[vr::IRREGULAR],
            confidence: v[vr::CONFIDENCE],
            sensor_fault: v[vr::SENSORFAULT],
        };
        if self.samples == 0 && n > 0 {
            c.start(position);
        }
        for _ in 0..n {
            c.step(&inputs).map_err(StepError::Failed)?;
        }
        self.samples += n;
        self.calculate_values(v);
        Ok(())
    }

    fn save(&self, w: &mut StateWriter) {
        w.put_f64(self.start_time);
        w.put_u64(self.samples);
        w.put_bool(self.controller.is_some());
        if let Some(c) = &self.controller {
            w.put_f64s(&c.state_values());
        }
    }

    fn load(&mut self, v: &Values, r: &mut StateReader<'_>) -> Result<(), StateError> {
        self.start_time = r.f64("start time")?;
        self.samples = r.u64("samples")?;
        self.controller = if r.bool("controller initialised")? {
            // Built from the saved parameters, then filled with the saved state.
            let mut c = Controller::new(settings(v).map_err(StateError)?).map_err(StateError)?;
            let n = c.state_values().len();
            let values = r.f64s_exact(n, "controller state")?;
            c.restore(&values).map_err(StateError)?;
            Some(c)
        } else {
            None
        };
        Ok(())
    }
}

armc_fmi2::export_fmu!(RhmpcControllerFmu);

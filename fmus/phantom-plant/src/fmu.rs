//! The FMU declaration: variables come from `modeldescriptions/PhantomPlant.xml`
//! (generated), the model is [`Plant`].

use armc_fmi2::{
    Environment, Model, ModelDescription, Phase, StateError, StateReader, StateWriter, StepError,
    Values,
};

use crate::plant::Plant;

include!(concat!(env!("OUT_DIR"), "/model_description.rs"));

/// The PhantomPlant FMU model: the plant once the parameters are taken up.
#[derive(Clone, Debug, Default)]
pub struct PhantomPlant {
    plant: Option<Plant>,
}

const INITIAL_POSITIONS: [armc_fmi2::RealRef; 3] = [
    vr::INITIALPOSITION1,
    vr::INITIALPOSITION2,
    vr::INITIALPOSITION3,
];
const TORQUES: [armc_fmi2::RealRef; 3] = [vr::TORQUE1, vr::TORQUE2, vr::TORQUE3];
const POSITIONS: [armc_fmi2::RealRef; 3] = [vr::POSITION1, vr::POSITION2, vr::POSITION3];
const VELOCITIES: [armc_fmi2::RealRef; 3] = [vr::VELOCITY1, vr::VELOCITY2, vr::VELOCITY3];

impl Model for PhantomPlant {
    const STATE_VERSION: u32 = 1;

    fn description() -> &'static ModelDescription {
        &MODEL_DESCRIPTION
    }

    fn instantiate(_env: &Environment) -> Result<Self, String> {
        Ok(PhantomPlant::default())
    }

    fn configure(&mut self, values: &Values, phase: Phase, _time: f64) -> Result<(), String> {
        // All parameters are fixed: they only act in Initialization.
        if phase == Phase::Initialization {
            let y0 = INITIAL_POSITIONS.map(|r| values[r]);
            self.plant = Some(Plant::new(values[vr::INTERNALSTEP], y0));
        }
        Ok(())
    }

    fn calculate_values(&self, values: &mut Values) {
        if let Some(p) = &self.plant {
            for (r, y) in POSITIONS.iter().zip(p.positions()) {
                values[*r] = y;
            }
            for (r, v) in VELOCITIES.iter().zip(p.velocities()) {
                values[*r] = v;
            }
        }
    }

    fn do_step(&mut self, values: &mut Values, _t: f64, h: f64) -> Result<(), StepError> {
        let plant = self
            .plant
            .as_mut()
            .ok_or_else(|| StepError::Failed("the plant was never initialised".into()))?;
        let n = plant.steps_for(h).map_err(StepError::Rejected)?;
        plant.advance(TORQUES.map(|r| values[r]), n);
        if !plant.is_finite() {
            return Err(StepError::Failed(
                "the plant state overflowed to a non-finite value".into(),
            ));
        }
        self.calculate_values(values);
        Ok(())
    }

    fn save(&self, w: &mut StateWriter) {
        w.put_bool(self.plant.is_some());
        if let Some(p) = &self.plant {
            w.put_f64(p.internal_step());
            w.put_f64s(&p.state());
        }
    }

    fn load(&mut self, _values: &Values, r: &mut StateReader<'_>) -> Result<(), StateError> {
        self.plant = if r.bool("plant initialised")? {
            let h = r.f64("internal step")?;
            if !(h.is_finite() && h > 0.0) {
                return Err(StateError(format!(
                    "serialized internal step {h} is not positive"
                )));
            }
            // Rebuilding Φ, Γ from h is deterministic: the same bits as before.
            let mut p = Plant::new(h, [0.0; 3]);
            let x = r.f64s_exact(18, "plant states")?;
            p.set_state(&x).map_err(StateError)?;
            Some(p)
        } else {
            None
        };
        Ok(())
    }
}

armc_fmi2::export_fmu!(PhantomPlant);

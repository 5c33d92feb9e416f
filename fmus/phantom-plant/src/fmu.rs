//! The FMU declaration: variables come from `modeldescriptions/PhantomPlant.xml`
//! (generated), the model is [`Plant`].

use armc_fmi2::{
    Environment, Model, ModelDescription, Phase, RealRef, StateError, StateReader, StateWriter,
    StepError, Values,
};

use crate::plant::{ModelKind, Plant, PlantConfig};
use crate::rigid_body::{RigidBodyConfig, TorqueUnit};

include!(concat!(env!("OUT_DIR"), "/model_description.rs"));

/// The PhantomPlant FMU model: the plant once the parameters are taken up.
#[derive(Clone, Debug, Default)]
pub struct PhantomPlant {
    plant: Option<Plant>,
}

const INITIAL_POSITIONS: [RealRef; 3] = [
    vr::INITIALPOSITION1,
    vr::INITIALPOSITION2,
    vr::INITIALPOSITION3,
];
const TORQUES: [RealRef; 3] = [vr::TORQUE1, vr::TORQUE2, vr::TORQUE3];
const POSITIONS: [RealRef; 3] = [vr::POSITION1, vr::POSITION2, vr::POSITION3];
const VELOCITIES: [RealRef; 3] = [vr::VELOCITY1, vr::VELOCITY2, vr::VELOCITY3];
const JOINT_ANGLES: [RealRef; 3] = [vr::JOINTANGLE1, vr::JOINTANGLE2, vr::JOINTANGLE3];
const FRICTION: [RealRef; 3] = [
    vr::COULOMBFRICTION1,
    vr::COULOMBFRICTION2,
    vr::COULOMBFRICTION3,
];
const TORQUE_LIMITS: [RealRef; 3] = [vr::TORQUELIMIT1, vr::TORQUELIMIT2, vr::TORQUELIMIT3];

/// The plant's configuration from the parameter values, or what is wrong with them.
fn config(v: &Values) -> Result<PlantConfig, String> {
    let model = match v.string(vr::MODEL) {
        "linear" => ModelKind::Linear,
        "rigid_body" => ModelKind::RigidBody,
        other => {
            return Err(format!(
                "model = '{other}' (value reference {}): expected 'linear' or 'rigid_body'",
                vr::MODEL.0
            ));
        }
    };
    let torque_unit = match v.string(vr::TORQUEUNIT) {
        "identified" => TorqueUnit::Identified,
        "joint" => TorqueUnit::Joint,
        other => {
            return Err(format!(
                "torqueUnit = '{other}' (value reference {}): expected 'identified' or 'joint'",
                vr::TORQUEUNIT.0
            ));
        }
    };
    Ok(PlantConfig {
        model,
        internal_step: v[vr::INTERNALSTEP],
        initial_position: INITIAL_POSITIONS.map(|r| v[r]),
        rigid_body: RigidBodyConfig {
            payload: v[vr::PAYLOADMASS],
            friction: FRICTION.map(|r| v[r]),
            gravity: v[vr::GRAVITY],
            torque_unit,
        },
        torque_limit: v[vr::TORQUESATURATION].then(|| TORQUE_LIMITS.map(|r| v[r])),
        encoder: v[vr::ENCODERQUANTIZATION],
    })
}

impl Model for PhantomPlant {
    const STATE_VERSION: u32 = 2;

    fn description() -> &'static ModelDescription {
        &MODEL_DESCRIPTION
    }

    fn instantiate(_env: &Environment) -> Result<Self, String> {
        Ok(PhantomPlant::default())
    }

    fn configure(&mut self, values: &Values, phase: Phase, _time: f64) -> Result<(), String> {
        // All parameters are fixed: they only act in Initialization.
        if phase == Phase::Initialization {
            self.plant = Some(Plant::new(&config(values)?)?);
        }
        Ok(())
    }

    fn calculate_values(&self, values: &mut Values) {
        if let Some(p) = &self.plant {
            for (refs, ys) in [
                (POSITIONS, p.positions()),
                (VELOCITIES, p.velocities()),
                (JOINT_ANGLES, p.joint_angles()),
            ] {
                for (r, y) in refs.iter().zip(ys) {
                    values[*r] = y;
                }
            }
        }
    }

    fn do_step(&mut self, values: &mut Values, _t: f64, h: f64) -> Result<(), StepError> {
        let plant = self
            .plant
            .as_mut()
            .ok_or_else(|| StepError::Failed("the plant was never initialised".into()))?;
        plant
            .advance_by(TORQUES.map(|r| values[r]), h)
            .map_err(StepError::Rejected)?;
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
            w.put_f64s(&p.state());
        }
    }

    fn load(&mut self, values: &Values, r: &mut StateReader<'_>) -> Result<(), StateError> {
        self.plant = if r.bool("plant initialised")? {
            // The parameters were saved with the values: the same plant, rebuilt
            // deterministically, then its state.
            let mut p = Plant::new(&config(values).map_err(StateError)?).map_err(StateError)?;
            let n = p.state().len();
            let x = r.f64s_exact(n, "plant states")?;
            p.set_state(&x).map_err(StateError)?;
            Some(p)
        } else {
            None
        };
        Ok(())
    }
}

armc_fmi2::export_fmu!(PhantomPlant);

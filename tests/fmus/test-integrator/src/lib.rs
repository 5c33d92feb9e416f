//! TestIntegrator: x[k+1] = x[k] + h u[k], output x (no direct feedthrough).

use armc_fmi2::{
    Environment, Model, ModelDescription, Phase, StateError, StateReader, StateWriter, StepError,
    Values,
};

include!(concat!(env!("OUT_DIR"), "/model_description.rs"));

/// The integrator's state.
#[derive(Clone, Debug, Default)]
pub struct TestIntegrator {
    x: f64,
}

impl Model for TestIntegrator {
    const STATE_VERSION: u32 = 1;
    fn description() -> &'static ModelDescription {
        &MODEL_DESCRIPTION
    }
    fn instantiate(_env: &Environment) -> Result<Self, String> {
        Ok(TestIntegrator::default())
    }
    fn configure(&mut self, v: &Values, phase: Phase, _time: f64) -> Result<(), String> {
        if phase == Phase::Initialization {
            self.x = v[vr::X0];
        }
        Ok(())
    }
    fn calculate_values(&self, v: &mut Values) {
        v[vr::X] = self.x;
    }
    fn do_step(&mut self, v: &mut Values, _t: f64, h: f64) -> Result<(), StepError> {
        self.x += h * v[vr::U];
        self.calculate_values(v);
        Ok(())
    }
    fn save(&self, w: &mut StateWriter) {
        w.put_f64(self.x);
    }
    fn load(&mut self, _v: &Values, r: &mut StateReader<'_>) -> Result<(), StateError> {
        self.x = r.f64("x")?;
        Ok(())
    }
}

armc_fmi2::export_fmu!(TestIntegrator);

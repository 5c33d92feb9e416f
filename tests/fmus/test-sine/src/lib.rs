//! TestSine: y(t) = amplitude sin(2 π frequency t) at each communication point.

use armc_fmi2::{
    Environment, Model, ModelDescription, Phase, StateError, StateReader, StateWriter, StepError,
    Values,
};

include!(concat!(env!("OUT_DIR"), "/model_description.rs"));

/// The source's clock.
#[derive(Clone, Debug, Default)]
pub struct TestSine {
    t: f64,
}

impl Model for TestSine {
    const STATE_VERSION: u32 = 1;
    fn description() -> &'static ModelDescription {
        &MODEL_DESCRIPTION
    }
    fn instantiate(_env: &Environment) -> Result<Self, String> {
        Ok(TestSine::default())
    }
    fn configure(&mut self, _v: &Values, phase: Phase, time: f64) -> Result<(), String> {
        if phase == Phase::Initialization {
            self.t = time;
        }
        Ok(())
    }
    fn calculate_values(&self, v: &mut Values) {
        v[vr::Y] =
            v[vr::AMPLITUDE] * (2.0 * std::f64::consts::PI * v[vr::FREQUENCY] * self.t).sin();
    }
    fn do_step(&mut self, v: &mut Values, t: f64, h: f64) -> Result<(), StepError> {
        self.t = t + h;
        self.calculate_values(v);
        Ok(())
    }
    fn save(&self, w: &mut StateWriter) {
        w.put_f64(self.t);
    }
    fn load(&mut self, _v: &Values, r: &mut StateReader<'_>) -> Result<(), StateError> {
        self.t = r.f64("t")?;
        Ok(())
    }
}

armc_fmi2::export_fmu!(TestSine);

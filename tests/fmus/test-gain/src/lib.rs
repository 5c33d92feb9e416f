//! TestGain: y = k u, with direct feedthrough; from `failAt` on every step
//! fails in the way `failMode` selects (the master's fault tests).

use armc_fmi2::{
    Environment, Model, ModelDescription, Phase, StateError, StateReader, StateWriter, StepError,
    Values,
};

include!(concat!(env!("OUT_DIR"), "/model_description.rs"));

/// The gain block (stateless: everything is in the values).
#[derive(Clone, Debug, Default)]
pub struct TestGain;

impl Model for TestGain {
    const STATE_VERSION: u32 = 1;
    fn description() -> &'static ModelDescription {
        &MODEL_DESCRIPTION
    }
    fn instantiate(_env: &Environment) -> Result<Self, String> {
        Ok(TestGain)
    }
    fn configure(&mut self, _values: &Values, _phase: Phase, _time: f64) -> Result<(), String> {
        Ok(())
    }
    fn calculate_values(&self, v: &mut Values) {
        v[vr::Y] = v[vr::K] * v[vr::U];
    }
    fn do_step(&mut self, v: &mut Values, t: f64, _h: f64) -> Result<(), StepError> {
        let fail_at = v[vr::FAILAT];
        if fail_at >= 0.0 && t >= fail_at {
            let why = format!("failAt = {fail_at} s reached at t = {t} s");
            return Err(match v[vr::FAILMODE] {
                1 => StepError::Discarded(why),
                2 => StepError::Fatal(why),
                3 => loop {
                    // A hung model: the master's per-call time limit must act.
                    std::thread::sleep(std::time::Duration::from_secs(1));
                },
                // A model that takes its host down (`armc run --isolate`
                // must survive it).
                4 => {
                    // SAFETY: none, on purpose: a store through the null
                    // pointer, the crash of a faulty FMU (SIGSEGV).
                    unsafe { std::ptr::null_mut::<u8>().write_volatile(1) };
                    StepError::Failed(why)
                }
                5 => std::process::abort(),
                6 => std::process::exit(3),
                _ => StepError::Failed(why),
            });
        }
        self.calculate_values(v);
        Ok(())
    }
    fn save(&self, _w: &mut StateWriter) {}
    fn load(&mut self, _v: &Values, _r: &mut StateReader<'_>) -> Result<(), StateError> {
        Ok(())
    }
}

armc_fmi2::export_fmu!(TestGain);

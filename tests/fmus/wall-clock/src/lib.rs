//! WallClock: at each `fmi2DoStep`, how late the wall clock is against the
//! simulated time since the first step,
//! `lateness = (wall − wall₀) − (t − t₀) / realTimeFactor`: any master's
//! real-time mode measured the same way from outside (issue 38, item 4).

use std::time::Instant;

use armc_fmi2::{
    Environment, Model, ModelDescription, Phase, StateError, StateReader, StateWriter, StepError,
    Values,
};

include!(concat!(env!("OUT_DIR"), "/model_description.rs"));

/// The first step's wall-clock instant and communication point.
#[derive(Clone, Debug, Default)]
pub struct WallClock {
    first: Option<(Instant, f64)>,
}

impl Model for WallClock {
    const STATE_VERSION: u32 = 1;
    fn description() -> &'static ModelDescription {
        &MODEL_DESCRIPTION
    }
    fn instantiate(_env: &Environment) -> Result<Self, String> {
        Ok(WallClock::default())
    }
    fn configure(&mut self, _v: &Values, phase: Phase, _time: f64) -> Result<(), String> {
        if phase == Phase::Initialization {
            self.first = None;
        }
        Ok(())
    }
    fn calculate_values(&self, _v: &mut Values) {}
    fn do_step(&mut self, v: &mut Values, t: f64, _h: f64) -> Result<(), StepError> {
        let now = Instant::now();
        let (wall0, t0) = *self.first.get_or_insert((now, t));
        let wall = now.duration_since(wall0).as_secs_f64();
        v[vr::WALLTIME] = wall;
        v[vr::LATENESS] = wall - (t - t0) / v[vr::REALTIMEFACTOR];
        Ok(())
    }
    // The FMU declares no FMU-state capability (a wall-clock instant cannot
    // be restored); the layer refuses those calls before they come here.
    fn save(&self, _w: &mut StateWriter) {}
    fn load(&mut self, _v: &Values, _r: &mut StateReader<'_>) -> Result<(), StateError> {
        Err(StateError(
            "WallClock has no FMU state (canGetAndSetFMUstate is false)".into(),
        ))
    }
}

armc_fmi2::export_fmu!(WallClock);

//! # armc-fmi2: the FMI 2.0 Co-Simulation export layer
//!
//! One model-agnostic layer, used by every FMU of armc-fmi, in the manner of the
//! modelica Reference-FMUs: this crate owns every `extern "C"` function, the
//! state machine (bit masks, an allowed-state mask per function), logging,
//! argument checks, FMU-state save/restore and serialisation. An FMU crate is a
//! [`Model`] implementation, a description generated from its XML by
//! `armc-fmi2-xml`, and one line: `armc_fmi2::export_fmu!(MyModel);`.
//!
//! The safe core is [`Instance`]: it can be driven directly from Rust, which is
//! how the layer's own tests exercise it.
//!
//! ## Example: a minimal FMU on the layer
//!
//! An integrator, x(t + h) = x(t) + h u(t): two variables, a step function,
//! and the export. An FMU crate generates the description from its XML
//! (`armc_fmi2_xml::build_script`); here it is written out. The safe core
//! drives it as an importer drives the exports.
//!
//! ```
//! use armc_fmi2::{
//!     Capabilities, Causality, Environment, Initial, Instance, Model, ModelDescription, Phase,
//!     RealRef, StateError, StateReader, StateWriter, StepError, Values, Variability, Variable,
//! };
//!
//! const U: RealRef = RealRef(0);
//! const X: RealRef = RealRef(1);
//!
//! const fn real(name: &'static str, vr: u32, causality: Causality, initial: Initial) -> Variable<f64> {
//!     Variable {
//!         name,
//!         value_reference: vr,
//!         causality,
//!         variability: Variability::Continuous,
//!         initial,
//!         start: Some(0.0),
//!         min: None,
//!         max: None,
//!         unit: None,
//!     }
//! }
//!
//! static REALS: [Variable<f64>; 2] = [
//!     real("u", 0, Causality::Input, Initial::Exact),
//!     real("x", 1, Causality::Output, Initial::Exact),
//! ];
//!
//! static DESCRIPTION: ModelDescription = ModelDescription {
//!     model_name: "Integrator",
//!     model_identifier: "Integrator",
//!     guid: "{8c4e810f-3df3-4a00-8276-176fa3c9f000}",
//!     log_categories: &[],
//!     capabilities: Capabilities {
//!         can_handle_variable_communication_step_size: true,
//!         can_get_and_set_fmu_state: false,
//!         can_serialize_fmu_state: false,
//!     },
//!     reals: &REALS,
//!     integers: &[],
//!     booleans: &[],
//!     strings: &[],
//! };
//!
//! #[derive(Clone, Debug)]
//! struct Integrator;
//!
//! impl Model for Integrator {
//!     const STATE_VERSION: u32 = 1;
//!     fn description() -> &'static ModelDescription {
//!         &DESCRIPTION
//!     }
//!     fn instantiate(_: &Environment) -> Result<Self, String> {
//!         Ok(Integrator)
//!     }
//!     fn configure(&mut self, _: &Values, _: Phase, _: f64) -> Result<(), String> {
//!         Ok(())
//!     }
//!     fn calculate_values(&self, _: &mut Values) {}
//!     fn do_step(&mut self, v: &mut Values, _t: f64, h: f64) -> Result<(), StepError> {
//!         v[X] += h * v[U];
//!         Ok(())
//!     }
//!     // No FMU-state capability (see the description): nothing to save.
//!     fn save(&self, _: &mut StateWriter) {}
//!     fn load(&mut self, _: &Values, _: &mut StateReader<'_>) -> Result<(), StateError> {
//!         Ok(())
//!     }
//! }
//!
//! // In an FMU crate (a cdylib), this one line exports the 34 fmi2 functions:
//! // armc_fmi2::export_fmu!(Integrator);
//!
//! let mut fmu = Instance::<Integrator>::standalone("integrator").unwrap();
//! fmu.setup_experiment(0.0, None).unwrap();
//! fmu.enter_initialization_mode().unwrap();
//! fmu.exit_initialization_mode().unwrap();
//! fmu.set_real(&[0], &[2.0]).unwrap();
//! for k in 0..10 {
//!     fmu.do_step(k as f64 * 0.1, 0.1).unwrap();
//! }
//! let mut x = [0.0];
//! fmu.get_real(&[1], &mut x).unwrap();
//! // u = 2 for 1 s: x = 2, to rounding.
//! assert!((x[0] - 2.0).abs() < 1e-12);
//! // A NaN input is refused with an error, as fmi2SetReal would return fmi2Error.
//! assert!(fmu.set_real(&[0], &[f64::NAN]).is_err());
//! ```

pub mod description;
pub mod exclusive;
pub mod exports;
pub mod ffi;
pub mod files;
pub mod instance;
pub mod logging;
pub mod model;
pub mod registry;
pub mod rng;
pub mod run_cache;
pub mod sampling;
pub mod set_rules;
pub mod state_bytes;
pub mod state_machine;
pub mod uri;
pub mod values;

pub use description::{
    BooleanRef, Capabilities, Causality, Initial, IntegerRef, ModelDescription, RealRef, StringRef,
    Variability, Variable,
};
pub use instance::{CallError, CallResult, Instance};
pub use model::{Environment, Model, Phase, StepError};
pub use state_bytes::{StateError, StateReader, StateWriter};
pub use values::Values;

//! # armc-master
//!
//! A co-simulation master for FMI 2.0 Co-Simulation FMUs. It knows only FMI
//! and SSP, never the models: systems are SSP 1.0 (`.ssp`, `.ssd` or a
//! directory), FMUs are unpacked by [`unpack`] and loaded with the `fmi`
//! crate, stepping is fixed-step Gauss-Seidel in direct-feedthrough order
//! (or Jacobi), multi-rate by per-component step factors, and every failure
//! names the component, the FMI call and the simulation time, keeping the
//! results written so far. A component may also be a device, not an FMU:
//! just connectors, exchanged over UDP each step ([`device`]).

pub mod build_info;
pub mod cli_reference;
pub mod component;
pub mod cross_check;
pub mod device;
pub mod error;
pub mod file_inputs;
pub mod fmu_log;
pub mod info;
pub mod isolate;
pub mod pacing;
pub mod pack;
pub mod parallel;
pub mod parquet_results;
pub mod plan;
pub mod plot;
pub mod results;
pub mod simulation;
pub mod ssp;
pub mod sweep;
pub mod unpack;
pub mod watchdog;

pub use error::MasterError;
pub use plan::Mode;
pub use simulation::{Assignment, Outcome, RunOptions, Summary, run};
pub use ssp::{SystemSpec, load};

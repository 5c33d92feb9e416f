//! # PhantomPlant
//!
//! The PHANToM Premium 1.5A robot that Bebek (2008) used as test bed (section
//! 5.1): three decoupled axes, each the experimental transfer function of
//! Appendix B (B.1-B.3) from joint torque (N·mm) to axis position (mm),
//! realised in time-scaled controllable canonical form and discretised exactly
//! by zero-order hold at an internal step (default 0.5 ms, the dissertation's
//! sampling time).
//!
//! The axis models are [`armc_phantom`]'s (re-exported here); [`plant`] is
//! the three-axis model in plain Rust; [`fmu`] declares it as an FMU.

pub use armc_phantom::{discretisation, transfer_function};
pub mod fmu;
pub mod plant;

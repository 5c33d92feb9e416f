//! # PhantomPlant
//!
//! The PHANToM Premium 1.5A robot that Bebek (2008) used as test bed (section
//! 5.1), in two modes with the same inputs (joint torque per axis, N·mm) and
//! outputs (tip position per axis, mm, along the directions of the zero
//! configuration):
//!
//! - [`linear`]: the three decoupled experimental transfer functions of
//!   Appendix B (B.1-B.3), discretised exactly by zero-order hold for any
//!   step length;
//! - [`rigid_body`]: the arm of (5.1), `M(θ)θ̈ + C(θ, θ̇)θ̇ + N(θ) = τ − τ_f`,
//!   with the published link parameters, a tip payload and Coulomb friction.
//!
//! [`plant`] adds torque saturation and encoder quantisation to either; [`fmu`]
//! declares it as an FMU.

pub use armc_phantom::{discretisation, transfer_function};
pub mod fmu;
pub mod linear;
pub mod plant;
pub mod rigid_body;

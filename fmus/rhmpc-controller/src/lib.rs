//! # RhmpcController
//!
//! The model side of the receding-horizon model predictive controller of
//! Bebek (2008), sections 4.5-4.6 and 5.1: each PHANToM axis (transfer
//! functions B.1-B.3) is split into its rigid-body double integrator and a
//! stable part, the stable part is reduced by Schur balanced truncation
//! (Safonov and Chiang 1989), and the reduced 4-state model is what the
//! controller is designed on (Table 5.1's Q1 is 4 × 4). [`controller`] runs
//! RHMPC, PD or pole placement on it with the prediction observer, optionally
//! adding the gravity and Coriolis compensation of [`compensation`] for the
//! rigid-body plant.
//!
//! Plain Rust (nalgebra), no FFI. The `model-reduction` binary prints the
//! per-axis realisations, Gramians and Hankel singular values as JSON for the
//! tests that compare them with scipy.

pub mod baselines;
pub mod compensation;
pub mod controller;
pub mod fmu;
pub mod lyapunov;
pub mod observer;
pub mod placement;
pub mod reduction;
pub mod rhmpc;
pub mod state_space;

//! # ReferenceEstimator
//!
//! Predicts the heart's motion over the control horizon (chapter 4 of
//! Bebek 2008): online filtering into breathing and heartbeat (sections 3.2
//! and 5.1), then the heartbeat over the next T samples by one of four
//! modes: the past cycle at a constant period (4.1)-(4.3), the past cycle at
//! the ECG-measured period (4.4), an R-aligned beat template with a Kalman
//! update (ours), or the exact future (a baseline).
//!
//! Plain Rust modules, unit-tested directly; [`fmu`] wraps them.

pub mod adaptive;
pub mod complementary;
pub mod estimator;
pub mod fmu;
pub mod history;
pub mod past_cycle;
pub mod period;
pub mod selector;
pub mod zero_phase;

pub use estimator::{EcgInputs, Estimator, Mode, Settings};

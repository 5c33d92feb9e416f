//! # WhiskerSensor
//!
//! The 3-D whisker contact position sensor of Bebek (2008) chapter 6, both
//! designs, as plain Rust modules wrapped by one FMU:
//!
//! - [`mechanics`]: the flexures, tip displacement ↔ gauge strain and tip
//!   force (6.4)-(6.32);
//! - [`bridge`]: the half bridges (6.1)-(6.3) and the DAQ;
//! - [`calibration`]: the prototypes' calibration fits (Figs 6.17, 6.22);
//! - [`dynamics`]: the lateral resonance, the transducer's bandwidth and the
//!   hysteresis;
//! - [`design`]: the two designs, with the geometry fitted to Table 6.1;
//! - [`sensor`]: the whole chain and the covariance J Q Jᵀ of Appendix C (C.9);
//! - [`fmu`]: the FMU declaration.

pub mod bridge;
pub mod calibration;
pub mod design;
pub mod dynamics;
pub mod fmu;
pub mod mechanics;
pub mod sensor;

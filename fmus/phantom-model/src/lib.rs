//! # armc-phantom
//!
//! The PHANToM Premium 1.5A test-bed robot's axes as Bebek (2008) modelled
//! them (section 5.1, Appendix B): the experimental transfer functions
//! (B.1)-(B.3) from joint torque (N·mm) to axis position (mm), their exact
//! zero-order-hold discretisation, and their analytic step responses; and the
//! rigid-body arm of (5.1) with the published link parameters. Plain
//! Rust with no FFI, so that both the PhantomPlant FMU (the plant) and the
//! RhmpcController FMU (which designs on these models) can link it.

pub mod continuous;
pub mod discretisation;
pub mod rigid_body;
pub mod transfer_function;

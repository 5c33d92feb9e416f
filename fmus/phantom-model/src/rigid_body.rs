//! The PHANToM Premium 1.5 as a rigid-body arm (Bebek 2008, 5.1, eq. 5.1, with
//! the published parameters of NOTES §5): parameters, kinematics, dynamics and
//! a fixed-step integrator with Coulomb friction. Plain Rust, no FFI.

pub mod calibration;
pub mod dynamics;
pub mod integrator;
pub mod kinematics;
pub mod parameters;

#[cfg(test)]
mod tests;

//! How the identified transfer functions' torque relates to the rigid-body
//! arm's joint torque.
//!
//! Around the zero configuration the arm is a double integrator per axis:
//! tip acceleration (mm/s²) per joint torque (N·mm) `J_ii(0) / M_ii(0)` (J and
//! M diagonal there). With the published parameters that is 60.2, 88.6 and
//! 182 mm/s² per N·mm, where (B.1)-(B.3) give `b0/a2` = 262, 415 and 1045: the
//! identified models respond 4.3, 4.7 and 5.7 times more strongly to their
//! input than the published arm does to a joint torque of the same number of
//! N·mm. The thesis does not say how its input was scaled; the ratio
//! `κ_i = (b0/a2)_i M_ii(0) / J_ii(0)` carries one into the other, so that a
//! controller designed on (B.1)-(B.3) sees the same small-signal plant in both
//! modes while payload, gravity, Coriolis terms and friction act on the
//! physical arm.

use nalgebra::Vector3;

use super::dynamics::Dynamics;
use super::kinematics::jacobian;
use super::parameters::LinkParameters;
use crate::transfer_function::AXES;

/// The arm's small-signal gains at the zero configuration, tip acceleration
/// (mm/s²) per joint torque (N·mm): `J_ii(0) / M_ii(0)` of the bare arm.
pub fn rigid_body_gains(p: &LinkParameters) -> [f64; 3] {
    let q0 = Vector3::zeros();
    let m = Dynamics::new(p, 0.0, 0.0).mass_matrix(&q0);
    let j = jacobian(p, &q0);
    // (m per rad) / (kg·m²) = m/s² per N·m = mm/s² per N·mm
    [0, 1, 2].map(|i| j[(i, i)] / m[(i, i)])
}

/// κ_i: joint torque per unit of the identified models' input, so that
/// `κ_i J_ii(0) / M_ii(0) = (b0/a2)_i` of (B.1)-(B.3).
pub fn identified_torque_gains(p: &LinkParameters) -> [f64; 3] {
    let g = rigid_body_gains(p);
    [0, 1, 2].map(|i| AXES[i].rigid_body_gain() / g[i])
}

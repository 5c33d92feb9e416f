//! Forward kinematics, Jacobian and inverse kinematics of the PHANToM's first
//! three joints, with the tip at the origin in the zero configuration (NOTES §5):
//!
//! `r = l1 cos q2 + l2 sin q3`, `x = sin q1 r`,
//! `y = l2 − l2 cos q3 + l1 sin q2`, `z = −l1 + cos q1 r`.
//!
//! `y` points up (gravity acts along −y); at `q = 0` the Jacobian is
//! `diag(l1, l1, l2)`, so joint i moves the tip along axis i.

use nalgebra::{Matrix3, Vector3};

use super::parameters::LinkParameters;

/// The tip position (m) at joint angles `q` (rad).
pub fn forward(p: &LinkParameters, q: &Vector3<f64>) -> Vector3<f64> {
    let (s1, c1) = q[0].sin_cos();
    let r = p.l1 * q[1].cos() + p.l2 * q[2].sin();
    Vector3::new(
        s1 * r,
        p.l2 - p.l2 * q[2].cos() + p.l1 * q[1].sin(),
        -p.l1 + c1 * r,
    )
}

/// The Jacobian ∂(x, y, z)/∂q (m/rad) at `q`.
pub fn jacobian(p: &LinkParameters, q: &Vector3<f64>) -> Matrix3<f64> {
    let (s1, c1) = q[0].sin_cos();
    let (s2, c2) = q[1].sin_cos();
    let (s3, c3) = q[2].sin_cos();
    let r = p.l1 * c2 + p.l2 * s3;
    let (dr2, dr3) = (-p.l1 * s2, p.l2 * c3);
    Matrix3::new(
        c1 * r,
        s1 * dr2,
        s1 * dr3, //
        0.0,
        p.l1 * c2,
        p.l2 * s3, //
        -s1 * r,
        c1 * dr2,
        c1 * dr3,
    )
}

/// The joint angles that put the tip at `tip` (m), on the branch through the
/// zero configuration (Newton's method from q = 0), or why there are none.
pub fn inverse(p: &LinkParameters, tip: &Vector3<f64>) -> Result<Vector3<f64>, String> {
    let mut q = Vector3::zeros();
    for _ in 0..50 {
        let e = tip - forward(p, &q);
        if e.norm() < 1e-13 {
            return Ok(q);
        }
        let j = jacobian(p, &q);
        let dq = j.lu().solve(&e).ok_or_else(|| {
            format!(
                "tip position ({:.4}, {:.4}, {:.4}) m: the Jacobian is singular at q = ({:.3}, {:.3}, {:.3}) rad",
                tip[0], tip[1], tip[2], q[0], q[1], q[2]
            )
        })?;
        // Damped: no joint moves more than 0.2 rad per iteration.
        let scale = (0.2 / dq.amax()).min(1.0);
        q += dq * scale;
    }
    Err(format!(
        "tip position ({:.4}, {:.4}, {:.4}) m is out of the arm's reach from the zero configuration",
        tip[0], tip[1], tip[2]
    ))
}

//! Fixed-step integration of (5.1) with Coulomb friction at the joints.
//!
//! The smooth dynamics are integrated by the classical fourth-order Runge-Kutta
//! method. Coulomb friction is set-valued at zero velocity (it holds a joint
//! until the other torques exceed it), which no explicit method follows; it is
//! resolved once per step, implicitly, as in Moreau's time stepping: the
//! friction torques `f` are those for which the velocity one step ahead,
//! `θ̇⁺ = θ̇ + h M⁻¹ (τ − C θ̇ − N − f)`, satisfies `|f_j| ≤ F_j` and
//! `f_j = F_j sign(θ̇⁺_j)` wherever `θ̇⁺_j ≠ 0` (projected Gauss-Seidel on
//! the 3 joints). They are then held over the Runge-Kutta step, and a joint
//! that friction holds (`|f_j| < F_j`) ends the step at exactly zero velocity
//! (and, if it was at rest, exactly where it was).
//! A sliding joint's friction is constant over the step, so the method keeps
//! its fourth order between stick-slip transitions and is exact at rest.

use nalgebra::Vector3;

use super::dynamics::Dynamics;

/// The arm's joint angles θ (rad) and velocities θ̇ (rad/s).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ArmState {
    /// Joint angles θ.
    pub q: Vector3<f64>,
    /// Joint velocities θ̇.
    pub qd: Vector3<f64>,
}

impl ArmState {
    /// At rest at joint angles `q`.
    pub fn at_rest(q: Vector3<f64>) -> ArmState {
        ArmState {
            q,
            qd: Vector3::zeros(),
        }
    }
}

/// One classical Runge-Kutta step of `h` seconds under joint torques `tau`
/// (N·m), held.
pub fn rk4_step(d: &Dynamics, s: &ArmState, tau: &Vector3<f64>, h: f64) -> ArmState {
    let f = |q: &Vector3<f64>, qd: &Vector3<f64>| (*qd, d.acceleration(q, qd, tau));
    let (k1q, k1v) = f(&s.q, &s.qd);
    let (k2q, k2v) = f(&(s.q + k1q * (h / 2.0)), &(s.qd + k1v * (h / 2.0)));
    let (k3q, k3v) = f(&(s.q + k2q * (h / 2.0)), &(s.qd + k2v * (h / 2.0)));
    let (k4q, k4v) = f(&(s.q + k3q * h), &(s.qd + k3v * h));
    ArmState {
        q: s.q + (k1q + k2q * 2.0 + k3q * 2.0 + k4q) * (h / 6.0),
        qd: s.qd + (k1v + k2v * 2.0 + k3v * 2.0 + k4v) * (h / 6.0),
    }
}

/// The Coulomb friction torques (N·m) over the next step of `h` seconds, for
/// friction levels `limit` (N·m, ≥ 0), and which joints they hold.
pub fn coulomb_friction(
    d: &Dynamics,
    s: &ArmState,
    tau: &Vector3<f64>,
    limit: &Vector3<f64>,
    h: f64,
) -> (Vector3<f64>, [bool; 3]) {
    // θ̇* = θ̇ + h M⁻¹ (τ − C θ̇ − N): the velocity without friction.
    let v_free = s.qd + d.acceleration(&s.q, &s.qd, tau) * h;
    // W = M⁻¹ (the mass matrix evaluated once).
    let w = d.inverse_mass(&s.q);
    let mut f = Vector3::<f64>::zeros();
    let mut held = [false; 3];
    for _sweep in 0..60 {
        let mut change = 0.0_f64;
        for j in 0..3 {
            if limit[j] <= 0.0 {
                continue;
            }
            // θ̇⁺_j without joint j's own friction.
            let mut v = v_free[j];
            for k in 0..3 {
                if k != j {
                    v -= h * w[(j, k)] * f[k];
                }
            }
            let wjj = w[(j, j)];
            // The torque that stops joint j this step, clipped to the friction level.
            let stop = v / (h * wjj);
            let fj = stop.clamp(-limit[j], limit[j]);
            held[j] = stop.abs() < limit[j];
            change = change.max((fj - f[j]).abs() / limit[j]);
            f[j] = fj;
        }
        if change < 1e-14 {
            break;
        }
    }
    (f, held)
}

/// One step of `h` seconds under joint torques `tau` (N·m) with Coulomb friction
/// levels `limit` (N·m): friction resolved implicitly, then a Runge-Kutta step.
pub fn step(
    d: &Dynamics,
    s: &ArmState,
    tau: &Vector3<f64>,
    limit: &Vector3<f64>,
    h: f64,
) -> ArmState {
    if limit.iter().all(|l| *l <= 0.0) {
        return rk4_step(d, s, tau, h);
    }
    let (f, held) = coulomb_friction(d, s, tau, limit, h);
    let mut next = rk4_step(d, s, &(tau - f), h);
    for (j, h) in held.iter().enumerate() {
        if *h {
            // Held: a joint at rest stays exactly where it is; a moving one
            // stops within the step.
            if s.qd[j] == 0.0 {
                next.q[j] = s.q[j];
            }
            next.qd[j] = 0.0;
        }
    }
    next
}

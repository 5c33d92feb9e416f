//! Checks of the rigid-body model against independent routes: finite
//! differences of the kinematics and of M(θ), the payload as m_p JᵀJ, the
//! energy balance of a conservative system, and the order of the integrator.

use nalgebra::{Matrix3, Vector3};

use super::dynamics::Dynamics;
use super::integrator::{ArmState, coulomb_friction, rk4_step, step};
use super::kinematics::{forward, inverse, jacobian};
use super::parameters::{PHANTOM_PREMIUM_15 as P, STANDARD_GRAVITY as G};

/// Deterministic configurations spread over ±0.6 rad (a fixed LCG).
fn configurations(n: usize) -> Vec<Vector3<f64>> {
    let mut s: u64 = 0x2545_F491_4F6C_DD1D;
    let mut next = || {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((s >> 11) as f64 / (1u64 << 53) as f64 - 0.5) * 1.2
    };
    (0..n)
        .map(|_| Vector3::new(next(), next(), next()))
        .collect()
}

#[test]
fn jacobian_is_the_derivative_of_the_forward_kinematics() {
    for q in configurations(50) {
        let j = jacobian(&P, &q);
        for k in 0..3 {
            let mut dq = Vector3::zeros();
            dq[k] = 1e-6;
            let fd = (forward(&P, &(q + dq)) - forward(&P, &(q - dq))) / 2e-6;
            assert!((fd - j.column(k)).amax() < 1e-9, "q {q:?} column {k}");
        }
    }
    // Zero configuration: tip at the origin, J = diag(l1, l1, l2) (NOTES §5).
    assert_eq!(forward(&P, &Vector3::zeros()), Vector3::zeros());
    let j0 = jacobian(&P, &Vector3::zeros());
    assert_eq!(j0, Matrix3::from_diagonal(&Vector3::new(P.l1, P.l1, P.l2)));
}

#[test]
fn inverse_kinematics_round_trips_and_rejects_unreachable_points() {
    for q in configurations(50) {
        let q = q * 0.5;
        let back = inverse(&P, &forward(&P, &q)).unwrap();
        assert!((back - q).amax() < 1e-10, "{q:?} -> {back:?}");
    }
    let e = inverse(&P, &Vector3::new(0.0, 0.0, 1.0)).unwrap_err();
    assert!(
        e.contains("out of the arm's reach") || e.contains("singular"),
        "{e}"
    );
}

#[test]
fn mass_matrix_is_symmetric_positive_definite() {
    let d = Dynamics::new(&P, 0.0, G);
    for q in configurations(200) {
        let m = d.mass_matrix(&q);
        assert_eq!(m, m.transpose());
        assert!(m.cholesky().is_some(), "not positive definite at {q:?}");
        // solve_mass is M⁻¹.
        let b = Vector3::new(0.3, -1.0, 2.0);
        assert!((m * d.solve_mass(&q, &b) - b).amax() < 1e-12);
    }
}

/// A tip point mass adds exactly m_p Jᵀ J to M and m_p g ∂y/∂θ to N: computed
/// here from the kinematics, which share no code with the coefficients.
#[test]
fn payload_is_a_point_mass_at_the_tip() {
    let mp = 0.006519; // Table A.2's payload (kg)
    let (bare, loaded) = (Dynamics::new(&P, 0.0, G), Dynamics::new(&P, mp, G));
    for q in configurations(100) {
        let j = jacobian(&P, &q);
        let dm = loaded.mass_matrix(&q) - bare.mass_matrix(&q);
        assert!((dm - j.transpose() * j * mp).amax() < 1e-15, "{q:?}");
        let dn = loaded.gravity(&q) - bare.gravity(&q);
        let dy: Vector3<f64> = j.row(1).transpose();
        assert!((dn - dy * (mp * G)).amax() < 1e-15);
        let dv = loaded.potential(&q) - bare.potential(&q);
        assert!((dv - mp * G * forward(&P, &q)[1]).abs() < 1e-15);
    }
}

/// C θ̇ against the Lagrangian by central differences of M alone:
/// (C θ̇)_i = d/dt (M θ̇)_i |_(θ̈=0) − ∂T/∂θ_i, and N = ∂V/∂θ.
#[test]
fn coriolis_and_gravity_follow_from_the_energies() {
    let d = Dynamics::new(&P, 0.003, G);
    let eps = 1e-6;
    for (q, qd) in configurations(60)
        .iter()
        .zip(configurations(61).iter().skip(1))
    {
        let qd = qd * 5.0;
        let m_at = |q: &Vector3<f64>| d.mass_matrix(q);
        let m_dot = (m_at(&(q + qd * eps)) - m_at(&(q - qd * eps))) / (2.0 * eps);
        let mut want = m_dot * qd;
        let mut grad_v = Vector3::zeros();
        for i in 0..3 {
            let mut e = Vector3::zeros();
            e[i] = eps;
            let dt =
                (qd.dot(&(m_at(&(q + e)) * qd)) - qd.dot(&(m_at(&(q - e)) * qd))) / (4.0 * eps);
            want[i] -= dt;
            grad_v[i] = (d.potential(&(q + e)) - d.potential(&(q - e))) / (2.0 * eps);
        }
        assert!((d.coriolis(q, &qd) - want).amax() < 1e-9, "{q:?}");
        assert!((d.gravity(q) - grad_v).amax() < 1e-10);
    }
}

/// Integrates the frictionless, torque-free arm (gravity on) from a moving
/// start: returns the state after `t_end` and the largest energy deviation.
fn free_run(h: f64, t_end: f64) -> (ArmState, f64) {
    let d = Dynamics::new(&P, 0.0, G);
    let mut s = ArmState {
        q: Vector3::new(0.3, 0.2, -0.4),
        qd: Vector3::new(1.0, -2.0, 1.5),
    };
    let e0 = d.energy(&s.q, &s.qd);
    let mut drift = 0.0_f64;
    let n = (t_end / h).round() as usize;
    for _ in 0..n {
        s = rk4_step(&d, &s, &Vector3::zeros(), h);
        drift = drift.max((d.energy(&s.q, &s.qd) - e0).abs());
    }
    (s, drift / e0.abs())
}

/// Energy of the conservative arm (no friction, no torque: dE/dt = θ̇ᵀτ = 0) is
/// kept by the integrator to the bound below over 10 s at the plant's 0.5 ms
/// step; halving the step divides the drift by about 2⁴ (fourth order).
#[test]
fn energy_drift_of_the_free_arm() {
    let (_, d1) = free_run(0.0005, 10.0);
    let (_, d2) = free_run(0.00025, 10.0);
    eprintln!("relative energy drift over 10 s: {d1:e} at 0.5 ms, {d2:e} at 0.25 ms");
    assert!(
        d1 < 2e-8,
        "relative energy drift {d1:e} over 10 s at 0.5 ms"
    );
    let order = (d1 / d2).log2();
    assert!((3.5..4.5).contains(&order), "energy drift order {order}");
}

/// Global error after 1 s against a reference at h/64: RK4's error falls as h⁴.
#[test]
fn integrator_converges_with_order_four() {
    let (reference, _) = free_run(0.002 / 64.0, 1.0);
    let err = |h: f64| {
        let (s, _) = free_run(h, 1.0);
        (s.q - reference.q).amax()
    };
    let (e1, e2, e3) = (err(0.004), err(0.002), err(0.001));
    eprintln!("joint-angle error after 1 s: {e1:e} (4 ms), {e2:e} (2 ms), {e3:e} (1 ms) rad");
    for (a, b) in [(e1, e2), (e2, e3)] {
        let order = (a / b).log2();
        assert!(
            (3.7..4.3).contains(&order),
            "order {order} ({a:e} -> {b:e})"
        );
    }
}

/// Friction that exceeds every other torque holds the arm exactly.
#[test]
fn friction_holds_a_resting_arm() {
    let d = Dynamics::new(&P, 0.0, G);
    let s = ArmState::at_rest(Vector3::new(0.1, 0.0, 0.0));
    // |N2(0)| = 16.3 mN·m < 20 mN·m; N3(0) = 0.
    let limit = Vector3::new(0.02, 0.02, 0.02);
    let tau = Vector3::new(0.015, -0.003, 0.019);
    let mut t = s;
    for _ in 0..1000 {
        t = step(&d, &t, &tau, &limit, 0.0005);
    }
    assert_eq!(t, s);
    let (f, held) = coulomb_friction(&d, &s, &tau, &limit, 0.0005);
    assert_eq!(held, [true; 3]);
    assert!((f - (tau - d.gravity(&s.q))).amax() < 1e-15);
}

/// Joint 1 spun up and released slides to a stop under its Coulomb friction
/// F1 (joints 2 and 3 held by theirs): constant deceleration F1 / M11, so it
/// stops after v0 M11 / F1 having turned v0² M11 / (2 F1) (M11 is constant
/// while only θ1 moves).
#[test]
fn friction_stops_a_sliding_joint_where_physics_says() {
    let d = Dynamics::new(&P, 0.0, G);
    let m11 = d.mass_matrix(&Vector3::zeros())[(0, 0)];
    let (v0, f1, h) = (2.0, 0.01, 0.0005);
    let limit = Vector3::new(f1, 1.0, 1.0);
    let mut s = ArmState {
        q: Vector3::zeros(),
        qd: Vector3::new(v0, 0.0, 0.0),
    };
    let t_stop = v0 * m11 / f1;
    let mut t = 0.0;
    while s.qd[0] != 0.0 {
        s = step(&d, &s, &Vector3::zeros(), &limit, h);
        t += h;
        assert!(t < 2.0 * t_stop, "never stopped");
    }
    assert!(
        (t - t_stop).abs() <= h,
        "stopped at {t} s, physics {t_stop} s"
    );
    let want = v0 * v0 * m11 / (2.0 * f1);
    // The stopping step is resolved to first order: within v0 h of the distance.
    assert!((s.q[0] - want).abs() < v0 * h, "{} vs {want}", s.q[0]);
    // Held, joints 2 and 3 never moved.
    assert_eq!((s.q[1], s.q[2]), (0.0, 0.0));
    // And it stays stopped.
    assert_eq!(step(&d, &s, &Vector3::zeros(), &limit, h), s);
}

/// The numbers quoted in `calibration`'s documentation.
#[test]
fn identified_and_published_gains() {
    use super::calibration::{identified_torque_gains, rigid_body_gains};
    let g = rigid_body_gains(&P);
    let k = identified_torque_gains(&P);
    eprintln!("rigid-body gains {g:?} mm/s² per N·mm, κ {k:?}");
    for (got, want) in g.iter().zip([60.2, 88.6, 182.0]) {
        assert!((got / want - 1.0).abs() < 5e-3, "{got} vs {want}");
    }
    for (got, want) in k.iter().zip([4.35, 4.69, 5.73]) {
        assert!((got / want - 1.0).abs() < 5e-3, "{got} vs {want}");
    }
}

/// The inverse mass matrix is M⁻¹ and equals solve_mass column by column.
#[test]
fn inverse_mass_is_the_inverse() {
    let d = Dynamics::new(&P, 0.006519, G);
    for q in configurations(50) {
        let w = d.inverse_mass(&q);
        assert!((w * d.mass_matrix(&q) - Matrix3::identity()).amax() < 1e-12);
        for j in 0..3 {
            let mut e = Vector3::zeros();
            e[j] = 1.0;
            assert_eq!(d.solve_mass(&q, &e), w.column(j).into_owned());
        }
    }
}

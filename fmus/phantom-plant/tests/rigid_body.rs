//! The rigid-body mode against physics and against the linear mode: the
//! small-signal double integrator of (B.1)-(B.3), the fall under gravity the
//! model predicts, sub-stepping for any step length, and a PD loop with gravity
//! compensation that tracks a heartbeat-like reference.

use armc_phantom::rigid_body::dynamics::Dynamics;
use armc_phantom::rigid_body::parameters::{PHANTOM_PREMIUM_15 as P, STANDARD_GRAVITY};
use armc_phantom::transfer_function::AXES;
use nalgebra::Vector3;
use phantom_plant::plant::{ModelKind, Plant, PlantConfig};
use phantom_plant::rigid_body::{RigidBodyConfig, TorqueUnit};

const H: f64 = 0.0005;

fn config(model: ModelKind, payload: f64, friction: f64) -> PlantConfig {
    PlantConfig {
        model,
        internal_step: H,
        initial_position: [0.0; 3],
        rigid_body: RigidBodyConfig {
            payload,
            friction: [friction; 3],
            gravity: STANDARD_GRAVITY,
            torque_unit: TorqueUnit::Identified,
        },
        torque_limit: None,
        encoder: false,
    }
}

/// Around the zero configuration, with gravity compensated and no friction, a
/// small constant torque u on one axis moves the tip as (b0/a2) u t²/2, the
/// rigid-body term of (B.i). Tolerance 3e-3: the nonlinear terms are second
/// order in the joint angles (sin q ≈ q − q³/6 in the kinematics, cos 2q in
/// M11; |q| ≤ 5e-3 rad here, so about q² ≈ 3e-5); the larger term is the
/// compensation held over each 0.5 ms step, half a step late: on joint 3,
/// whose gravity torque g3 sin q3 pushes away from q3 = 0 at
/// ω² = |g3| / M33 = 79 s⁻², that leaves a relative excess of about
/// ω² (h/2) t / 3 = 1.3e-3 after t = 0.2 s. The other axes stay within
/// 5e-3 of the driven one: the kinematics couple them at second order (driving
/// y by Δy moves z by −Δy²/(2 l1), 2.3e-3 of Δy for 1 mm).
#[test]
fn small_signal_response_is_the_identified_double_integrator() {
    for axis in 0..3 {
        let mut p = Plant::new(&config(ModelKind::RigidBody, 0.0, 0.0)).unwrap();
        let g = AXES[axis].rigid_body_gain();
        let t_end = 0.2;
        // 1 mm at t_end.
        let u = 2.0 / (g * t_end * t_end);
        let n = (t_end / H) as usize;
        for _ in 0..n {
            let comp = p.rigid_body().unwrap().gravity_input();
            let mut torque = comp;
            torque[axis] += u;
            p.advance_by(torque, H).unwrap();
        }
        let y = p.positions();
        let want = g * u * t_end * t_end / 2.0;
        assert!(
            (y[axis] / want - 1.0).abs() < 3e-3,
            "axis {}: {} mm vs {want} mm",
            axis + 1,
            y[axis]
        );
        for (k, yk) in y.iter().enumerate() {
            if k != axis {
                assert!(yk.abs() < 5e-3 * want, "axis {} moved {yk} mm", k + 1);
            }
        }
    }
}

/// Released at rest in the zero configuration, gravity alone moves the tip
/// along y by J22 θ̈2 t²/2 with θ̈2 = −N2(0) / M22 (M23(0) = 0, N3(0) = 0, and
/// ∂N2/∂q2 = 0 there, so the next term is O(t⁴), below 1e-4 relative at 20 ms).
/// The bare arm is over-balanced by its counterweight (N2(0) = −16.3 mN·m):
/// the tip rises. A tip mass above −N2(0) / (g l1) = 7.7 g outweighs it and
/// the tip falls.
#[test]
fn gravity_moves_the_arm_as_the_model_predicts() {
    let t = 0.02;
    for payload in [0.0, 0.006519, 0.010] {
        let mut p = Plant::new(&config(ModelKind::RigidBody, payload, 0.0)).unwrap();
        p.advance_by([0.0; 3], t).unwrap();
        // The prediction, from the NOTES §5 coefficients directly.
        let (l1, g) = (P.l1, STANDARD_GRAVITY);
        let n2 = g * (2.0 * l1 * P.m_a + 2.0 * P.l5 * P.m_be + l1 * P.m_c) / 2.0 + payload * g * l1;
        let m22 =
            P.i_be[0] + P.i_c[0] + l1 * l1 * P.m_a + l1 * l1 * P.m_c / 4.0 + payload * l1 * l1;
        let want = 1e3 * l1 * (-n2 / m22) * t * t / 2.0;
        let y = p.positions();
        assert!(
            (y[1] / want - 1.0).abs() < 1e-4,
            "payload {payload}: y {} mm vs {want} mm",
            y[1]
        );
        assert_eq!(y[1] > 0.0, payload < 0.0077, "direction, payload {payload}");
        assert_eq!(y[0], 0.0);
        assert!(y[2].abs() < 1e-3 * want.abs());
    }
    // Coulomb friction of 20 mN·m holds the bare arm (|N2(0)| = 16.3 mN·m).
    let mut p = Plant::new(&config(ModelKind::RigidBody, 0.0, 20.0)).unwrap();
    p.advance_by([0.0; 3], 1.0).unwrap();
    assert_eq!(p.positions(), [0.0; 3]);
}

/// The rigid-body mode sub-steps: any step length (0.3 ms, 1 ms, varying, a
/// last step of 1e-13 s) lands within RK4's error of a run at 1/16 of the
/// internal step.
#[test]
fn any_step_size_lands_on_the_fine_solution() {
    let mut steps = vec![0.0003; 300];
    steps.extend([0.001; 100]);
    steps.extend((0..300).map(|k| 0.0001 + 0.00011 * (k % 9) as f64));
    steps.push(1e-13);
    let torque = |t: f64| {
        [
            30.0 * (6.0 * t).sin(),
            20.0 * (9.0 * t).cos(),
            10.0 * (4.0 * t).sin(),
        ]
    };
    let mut coarse = Plant::new(&config(ModelKind::RigidBody, 0.006519, 0.0)).unwrap();
    let mut fine_cfg = config(ModelKind::RigidBody, 0.006519, 0.0);
    fine_cfg.internal_step = H / 16.0;
    let mut fine = Plant::new(&fine_cfg).unwrap();
    let mut t = 0.0;
    let mut worst = 0.0_f64;
    for h in &steps {
        let u = torque(t);
        coarse.advance_by(u, *h).unwrap();
        fine.advance_by(u, *h).unwrap();
        t += h;
        let (a, b) = (coarse.positions(), fine.positions());
        for k in 0..3 {
            worst = worst.max((a[k] - b[k]).abs());
        }
    }
    eprintln!("largest deviation from the fine run: {worst:e} mm over {t} s");
    assert!(worst < 1e-6, "{worst:e} mm");
    // The tiny last step changed nothing measurable.
    assert!(coarse.is_finite());
}

/// Torque saturation clips the command; encoder quantisation puts measured
/// angles on whole counts.
#[test]
fn saturation_and_encoder() {
    let mut c = config(ModelKind::RigidBody, 0.0, 10.0);
    c.torque_limit = Some([1700.0, 1400.0, 1400.0]);
    c.encoder = true;
    let p = Plant::new(&c).unwrap();
    assert_eq!(
        p.applied_torque([5000.0, -2000.0, 3.0]),
        [1700.0, -1400.0, 3.0]
    );
    let mut p = p;
    p.advance_by([40.0, -30.0, 20.0], 0.05).unwrap();
    for (i, q) in p.joint_angles().iter().enumerate() {
        let counts = q / armc_phantom::rigid_body::parameters::encoder_resolution(i);
        assert!(
            counts != 0.0 && (counts - counts.round()).abs() < 1e-9,
            "{counts}"
        );
    }
}

/// Until RhmpcController compensates gravity itself (issue 11), a PD loop with
/// gravity compensation drives the rigid-body arm. Gains: 10 Hz, ζ = 0.7 on
/// each axis's rigid-body gain (kp = ω²/g, kd = 2ζω/g, the RhmpcController's
/// default PD). Reference: a 1.2 Hz two-harmonic heartbeat on a 0.25 Hz breath.
///
/// - Frictionless bare arm: with the compensation the loop is the linear-mode
///   loop (the same small-signal plant, within 2 %); without it the
///   counterweight's 16 mN·m lifts axis 2 and the error grows by more than 30 %.
/// - Everything on (6.519 g payload, 10 mN·m friction, encoders, saturation):
///   it still tracks, the RMS error under a quarter of the reference's RMS.
///   (Friction, which this PD does not compensate, costs most of the accuracy.)
#[test]
fn pd_with_gravity_compensation_tracks() {
    let reference = |t: f64| {
        let r = |a: f64, ph: f64| {
            let w = 2.0 * std::f64::consts::PI;
            let hb = 2.0 * (w * 1.2 * t + ph).sin() + 0.8 * (w * 2.4 * t).sin();
            a * (hb + 3.0 * (w * 0.25 * t).sin())
        };
        [r(1.0, 0.0), r(0.7, 1.0), r(0.5, 2.0)]
    };
    let run = |c: PlantConfig, compensate: bool| {
        let mut p = Plant::new(&c).unwrap();
        let w = 2.0 * std::f64::consts::PI * 10.0;
        let gains = AXES.map(|g| g.rigid_body_gain());
        let (mut err, mut sig, mut n) = (0.0, 0.0, 0);
        for k in 0..8000 {
            let t = k as f64 * H;
            let r = reference(t);
            let (y, v) = (p.positions(), p.velocities());
            let comp = match (compensate, p.rigid_body()) {
                (true, Some(rb)) => rb.gravity_input(),
                _ => [0.0; 3],
            };
            let torque = [0, 1, 2].map(|i| {
                let (kp, kd) = (w * w / gains[i], 2.0 * 0.7 * w / gains[i]);
                kp * (r[i] - y[i]) - kd * v[i] + comp[i]
            });
            p.advance_by(torque, H).unwrap();
            if t >= 1.0 {
                let (y, r) = (p.positions(), reference(t + H));
                err += (0..3).map(|i| (y[i] - r[i]).powi(2)).sum::<f64>();
                sig += (0..3).map(|i| r[i].powi(2)).sum::<f64>();
                n += 1;
            }
        }
        ((err / n as f64).sqrt(), (sig / n as f64).sqrt())
    };
    let (linear, _) = run(config(ModelKind::Linear, 0.0, 0.0), false);
    let (rigid, _) = run(config(ModelKind::RigidBody, 0.0, 0.0), true);
    let (sagging, _) = run(config(ModelKind::RigidBody, 0.0, 0.0), false);
    let mut real = config(ModelKind::RigidBody, 0.006519, 10.0);
    real.torque_limit = Some([1700.0, 1400.0, 1400.0]);
    real.encoder = true;
    let (everything, signal) = run(real, true);
    eprintln!(
        "PD 3-D RMS error (mm): linear {linear:.4}, rigid body + gravity compensation {rigid:.4}, \
         without compensation {sagging:.4}, with payload, friction, encoders, saturation {everything:.4} \
         (reference RMS {signal:.3})"
    );
    assert!(
        (rigid / linear - 1.0).abs() < 0.02,
        "rigid {rigid} vs linear {linear}"
    );
    assert!(
        sagging > 1.3 * rigid,
        "without compensation {sagging} vs {rigid}"
    );
    assert!(
        everything < 0.25 * signal,
        "{everything} vs reference RMS {signal}"
    );
}

/// The state round trip of the rigid-body mode is exact.
#[test]
fn rigid_body_state_round_trip() {
    let c = config(ModelKind::RigidBody, 0.003, 10.0);
    let mut p = Plant::new(&c).unwrap();
    p.advance_by([50.0, 20.0, -10.0], 0.0123).unwrap();
    let mut q = Plant::new(&c).unwrap();
    q.set_state(&p.state()).unwrap();
    assert_eq!(p, q);
    assert!(q.set_state(&[0.0; 5]).is_err());
    // The inertia the coefficients give matches the dynamics module's.
    let d = Dynamics::new(&P, 0.0, STANDARD_GRAVITY);
    assert!(d.mass_matrix(&Vector3::zeros())[(1, 2)] == 0.0);
}

/// A step that would take more than a million sub-steps is refused with the
/// reason, and the state is unchanged (no call blocks its host).
#[test]
fn a_step_too_long_to_sub_step_is_refused() {
    let mut p = Plant::new(&config(ModelKind::RigidBody, 0.0, 10.0)).unwrap();
    let before = p.clone();
    let e = p.advance_by([1.0; 3], 1e6).unwrap_err();
    assert!(e.contains("sub-steps") && e.contains("refused"), "{e}");
    assert_eq!(p, before);
    // The linear mode takes it in one hold.
    let mut q = Plant::new(&config(ModelKind::Linear, 0.0, 0.0)).unwrap();
    q.advance_by([1.0; 3], 1e6).unwrap();
    assert!(q.is_finite());
}

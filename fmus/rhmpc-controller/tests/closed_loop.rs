//! The RHMPC with the prediction observer, designed on the reduced 4-state
//! axes, driving the full 6-state axes (B.1)-(B.3) as PhantomPlant
//! discretises them, with the exact future of a 2 Hz reference with
//! harmonics (the heartbeat's fundamental and its 4 and 6 Hz harmonics,
//! section 2.2).

use armc_phantom::discretisation::{DiscreteAxis, N};
use armc_phantom::transfer_function::AXES;
use nalgebra::{DVector, SVector};
use rhmpc_controller::observer::Observer;
use rhmpc_controller::reduction::ReducedAxis;
use rhmpc_controller::rhmpc::{Rhmpc, Terminal, Weights};

const H: f64 = 0.0005;
const T: usize = 50;

fn reference(t: f64) -> f64 {
    let w = 2.0 * std::f64::consts::PI * 2.0;
    3.0 * (w * t).sin() + 1.0 * (2.0 * w * t + 0.5).sin() + 0.3 * (3.0 * w * t + 1.0).sin()
}

/// RMS tracking error over 1-4 s (mm), RMS torque (N·mm) and the
/// reference's RMS, for axis `i` with weights `w`.
fn track(i: usize, w: Weights, poles: [f64; 4]) -> (f64, f64, f64) {
    track_disturbed(i, w, poles, 0.0, None)
}

/// As [`track`], with a constant torque `d` (N·mm) added at the plant's
/// input that the controller does not know, and the observer estimating an
/// input disturbance with error pole `disturbance_pole` (the control then
/// applies u − d̂).
fn track_disturbed(
    i: usize,
    w: Weights,
    poles: [f64; 4],
    d: f64,
    disturbance_pole: Option<f64>,
) -> (f64, f64, f64) {
    let reduced = ReducedAxis::new(&AXES[i]).unwrap();
    let model = reduced.model().discretise(H);
    let ctrl = Rhmpc::new(&model, T, w, Terminal::Consistent).unwrap();
    let mut obs = match disturbance_pole {
        Some(p) => Observer::with_disturbance(&model, &poles, p).unwrap(),
        None => Observer::new(&model, &poles).unwrap(),
    };
    let plant = DiscreteAxis::new(&AXES[i], H);
    let mut x: SVector<f64, N> = plant.rest_state(0.0);
    let (mut e2, mut u2, mut r2, mut n) = (0.0, 0.0, 0.0, 0.0);
    let mut y_est = vec![0.0; T + 1];
    for k in 0..8000 {
        let t = k as f64 * H;
        let y = plant.position(&x);
        for (m, v) in y_est.iter_mut().enumerate() {
            *v = reference(t + m as f64 * H);
        }
        let u = ctrl.control(&obs.state, &y_est).total() - obs.disturbance;
        if t >= 1.0 {
            e2 += (y - reference(t)).powi(2);
            u2 += u * u;
            r2 += reference(t).powi(2);
            n += 1.0;
        }
        obs.step(&model, y, u);
        plant.step(&mut x, u + d);
        let _: &DVector<f64> = &obs.state;
    }
    ((e2 / n).sqrt(), (u2 / n).sqrt(), (r2 / n).sqrt())
}

#[test]
fn the_disturbance_observer_rejects_an_unknown_constant_torque() {
    // 10 N·mm at axis 2's input, about what a 6.519 g payload's weight makes
    // 150 mm out (Table A.2): the plain observer (A.3) leaves a tracking
    // offset; the observer that estimates it (pole 0.995, the default of
    // `disturbancePole`) brings the error back to within 10 % of the
    // undisturbed one.
    let (w, poles) = (Weights::table_5_1(1), [0.8, 0.85, 0.9, 0.9]);
    let (clean, _, _) = track_disturbed(1, w, poles, 0.0, None);
    let (plain, _, _) = track_disturbed(1, w, poles, 10.0, None);
    let (rejected, _, _) = track_disturbed(1, w, poles, 10.0, Some(0.995));
    let (clean_d, _, _) = track_disturbed(1, w, poles, 0.0, Some(0.995));
    eprintln!(
        "clean {clean:.5}, disturbed {plain:.5}, with d̂ {rejected:.5} (clean with d̂ {clean_d:.5}) mm"
    );
    assert!(plain > 2.0 * clean, "{plain} against {clean}");
    assert!(rejected < 1.1 * clean_d, "{rejected} against {clean_d}");
    assert!(clean_d < 1.1 * clean, "{clean_d} against {clean}");
}

#[test]
fn fast_observer_poles_destabilise_the_axes_with_high_modes() {
    let (e, _, _) = track(1, Weights::table_5_1(1), [0.5, 0.6, 0.7, 0.8]);
    assert!(
        e.is_nan() || e >= 1.0,
        "axis 2 with observer poles 0.5-0.8: {e} mm"
    );
}

#[test]
fn exact_reference_is_tracked_to_under_one_percent_of_its_rms() {
    // Observer poles 0.8-0.9 (A.1: "between 0.5 and 0.9"). Faster ones,
    // 0.5-0.8, make axes 2 and 3 unstable: the observer's gain then excites
    // the 124 and 230 Hz modes the reduced model leaves out.
    let poles = [0.8, 0.85, 0.9, 0.9];
    for i in 0..3 {
        let (table, effort_t, rms) = track(i, Weights::table_5_1(i), poles);
        // Tuned for this reference (so in-sample): Q2 swept ×1, 3, 10, 30,
        // 100 over Table 5.1's; ×3 is the largest that every axis takes with
        // margin (axis 2 diverges at ×10, axis 3 at ×30: the modes the
        // reduced model leaves out).
        let w0 = Weights::table_5_1(i);
        let tuned = Weights {
            q2: 3.0 * w0.q2,
            ..w0
        };
        let (e, effort, _) = track(i, tuned, poles);
        eprintln!(
            "axis {}: Table 5.1 weights {table:.5} mm ({:.2} % of {rms:.3} mm RMS, effort {effort_t:.1} N·mm); tuned {e:.5} mm ({:.2} %, effort {effort:.1} N·mm)",
            i + 1,
            100.0 * table / rms,
            100.0 * e / rms
        );
        assert!(
            e < 0.01 * rms,
            "axis {}: {e} mm against {rms} mm RMS",
            i + 1
        );
    }
}

/// The three-axis controller in the safe mode: the rhythm flagged irregular
/// from the start and the predictions wrong (10 mm ahead of the heart). With
/// `safe_follows_heart` the end effector tracks the measured heart by feedback
/// alone (the prediction ignored: 3.2, "turn off the feedforward"); without
/// it, the end effector holds where it started. The torque stays within its
/// limit either way; the same with the heart measurement flagged invalid
/// (`sensor_fault`), which only takes the feedforward off at once.
#[test]
fn the_safe_mode_follows_the_heart_or_holds_still() {
    use rhmpc_controller::controller::{AxisSettings, Controller, Inputs, Law, Settings};
    use rhmpc_controller::placement::PlacementSpec;
    let run = |follow: bool, sensor_fault: bool| {
        let s = Settings {
            law: Law::Rhmpc,
            fs: 1.0 / H,
            horizon: T,
            terminal: Terminal::Consistent,
            observer_poles: [0.8, 0.85, 0.9, 0.9],
            disturbance_pole: None,
            pd_placement: None,
            pp: PlacementSpec {
                frequency: 24.0,
                damping: 0.3,
                mode_damping: 0.05,
                mode_frequency: 1.0,
            },
            axes: [0, 1, 2].map(|i| AxisSettings {
                weights: Weights::table_5_1(i),
                pd: (0.0, 0.0),
                torque_limit: 1700.0,
            }),
            confidence_threshold: 0.5,
            fade_time: 0.05,
            compensation: None,
            safe_follows_heart: follow,
        };
        let mut c = Controller::new(s).unwrap();
        let plants: Vec<DiscreteAxis> = AXES.iter().map(|g| DiscreteAxis::new(g, H)).collect();
        let mut x: Vec<SVector<f64, N>> = plants.iter().map(|p| p.rest_state(0.0)).collect();
        c.start([0.0; 3]);
        let wrong = vec![10.0; T + 1];
        let (mut e2, mut y_max, mut u_max, mut n) = (0.0, 0.0f64, 0.0f64, 0.0);
        for k in 0..8000 {
            let t = k as f64 * H;
            let heart = reference(t);
            let position = [0, 1, 2].map(|i| plants[i].position(&x[i]));
            let inputs = Inputs {
                position,
                y_est: [&wrong, &wrong, &wrong],
                breathing: [0.0; 3],
                heart: [heart; 3],
                irregular: true,
                confidence: 0.0,
                sensor_fault,
            };
            c.step(&inputs).unwrap();
            for i in 0..3 {
                let u = c.torque(i);
                u_max = u_max.max(u.abs());
                plants[i].step(&mut x[i], u);
                if t >= 1.0 {
                    e2 += (position[i] - heart).powi(2);
                    y_max = y_max.max(position[i].abs());
                    n += 1.0;
                }
            }
        }
        ((e2 / n).sqrt(), y_max, u_max)
    };
    let rms_heart = (8.0f64 + 0.5 + 0.045) / 2.0; // (3² + 1² + 0.3²) / 2
    for fault in [false, true] {
        let (e, _, u) = run(true, fault);
        // Feedback alone lags a 2 Hz motion: well under its RMS, far from 0.
        assert!(e < 0.3 * rms_heart.sqrt(), "following ({fault}): {e} mm");
        assert!(u < 1700.0, "{u} N·mm");
    }
    for fault in [false, true] {
        let (_, y, u) = run(false, fault);
        assert!(y < 1e-6, "holding ({fault}): moved {y} mm");
        assert!(u < 1e-6, "{u} N·mm");
    }
}

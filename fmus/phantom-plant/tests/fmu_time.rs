//! The layer's time checks through PhantomPlant's instance: a communication
//! point is compared with the instance's time to a millionth of the step (or
//! a few ulps of t), so a run starting at t = 1e6 s behaves exactly as one
//! starting at 0 — a tolerance relative to t (1e-9 of 1e6 s = 1 ms) used to
//! accept a master one 0.5 ms step ahead and skip a step silently.

use armc_fmi2::Instance;
use phantom_plant::fmu::{PhantomPlant, vr};

const H: f64 = 0.0005;

fn started_at(t0: f64) -> Instance<PhantomPlant> {
    let mut i = Instance::<PhantomPlant>::standalone("time").unwrap();
    i.setup_experiment(t0, None).unwrap();
    i.enter_initialization_mode().unwrap();
    i.exit_initialization_mode().unwrap();
    i
}

fn run(t0: f64) -> Vec<u64> {
    let mut i = started_at(t0);
    let mut out = Vec::new();
    let mut t = t0;
    for k in 0..400 {
        i.set_real(&[vr::TORQUE1.0], &[(k as f64 * 0.05).sin()])
            .unwrap();
        i.do_step(t, H).unwrap();
        t += H; // accumulated, as most masters do
        let mut y = [0.0];
        i.get_real(&[vr::POSITION1.0], &mut y).unwrap();
        out.push(y[0].to_bits());
    }
    out
}

#[test]
fn a_step_ahead_is_refused_at_any_time() {
    for t0 in [0.0, 1e6] {
        let mut i = started_at(t0);
        assert!(i.do_step(t0 + H, H).is_err(), "t0 = {t0}");
        i.do_step(t0, H).unwrap();
        // A few ulps off (an accumulating master) is the same point.
        let t1 = t0 + H;
        i.do_step(t1 + 4.0 * f64::EPSILON * t1.max(1.0), H).unwrap();
    }
}

#[test]
fn a_run_at_1e6_s_is_the_run_at_0() {
    assert_eq!(run(1e6), run(0.0));
}

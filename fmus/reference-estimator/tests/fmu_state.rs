//! The ReferenceEstimator FMU through the FMI layer (the Instance API the
//! exported functions call): its state saved and restored, in the same
//! instance and serialized into a fresh one, continues bit for bit; steps of
//! any size a master sends are taken.

use armc_fmi2::Instance;
use armc_fmi2::state_machine::Function;
use reference_estimator::fmu::{ReferenceEstimatorFmu, vr};

const FS: f64 = 2000.0;
const H: f64 = 1.0 / FS;

fn instance(name: &str, mode: i32) -> Instance<ReferenceEstimatorFmu> {
    let mut i = Instance::<ReferenceEstimatorFmu>::standalone(name).unwrap();
    i.setup_experiment(0.0, None).unwrap();
    i.enter_initialization_mode().unwrap();
    i.set_integer(&[vr::MODE.0], &[mode]).unwrap();
    i.exit_initialization_mode().unwrap();
    i
}

/// A 2 Hz beat with R peaks every 0.5 s, decided 0.15 s late, as the
/// EcgDetector would report them at time t.
fn inputs(t: f64) -> ([f64; 3], f64, i32) {
    let ph = (t / 0.5).fract();
    let x =
        3.0 * (-(ph - 0.4).powi(2) / 0.005).exp() + (2.0 * std::f64::consts::PI * 0.37 * t).sin();
    let decided = ((t - 0.15) / 0.5).floor();
    let (r, count) = if decided >= 0.0 {
        (decided * 0.5, decided as i32 + 1)
    } else {
        (-1.0, 0)
    };
    ([x, -0.5 * x, 0.2 * x], r, count)
}

/// Steps k0..k1 of 0.5 ms; every estimate and the period after each, as bits.
fn run(i: &mut Instance<ReferenceEstimatorFmu>, k0: usize, k1: usize) -> Vec<Vec<u64>> {
    let outs: Vec<u32> = (0..=50)
        .map(|m| vr::ESTIMATEX0.0 + m)
        .chain([vr::BREATHINGZ.0, vr::PERIOD.0, vr::CONFIDENCE.0])
        .collect();
    (k0..k1)
        .map(|k| {
            let t = k as f64 * H;
            let (x, r, count) = inputs(t);
            i.set_real(&[vr::POSITIONX.0, vr::POSITIONY.0, vr::POSITIONZ.0], &x)
                .unwrap();
            i.set_real(&[vr::RPEAKTIME.0, vr::HEARTPERIOD.0], &[r, 0.5])
                .unwrap();
            i.set_integer(&[vr::QRSCOUNT.0], &[count]).unwrap();
            i.do_step(t, H).unwrap();
            let mut v = vec![0.0; outs.len()];
            i.get_real(&outs, &mut v).unwrap();
            v.iter().map(|x| x.to_bits()).collect()
        })
        .collect()
}

#[test]
fn the_state_round_trips_bitwise_in_every_mode() {
    for mode in 0..3 {
        let mut a = instance("a", mode);
        run(&mut a, 0, 6000);
        let s = a.get_fmu_state(None).unwrap();
        let bytes = a
            .serialize_fmu_state(Function::SerializeFmuState, s)
            .unwrap();
        let first = run(&mut a, 6000, 9000);
        a.set_fmu_state(s).unwrap();
        assert_eq!(run(&mut a, 6000, 9000), first, "mode {mode}");
        let mut b = instance("b", mode);
        let s2 = b.deserialize_fmu_state(&bytes, None).unwrap();
        b.set_fmu_state(s2).unwrap();
        assert_eq!(run(&mut b, 6000, 9000), first, "mode {mode}");
    }
}

#[test]
fn odd_varying_and_tiny_steps_are_taken() {
    // Steps of 0.3 ms, 1 ms and a varying step take the samples inside them
    // (samples_in_step); a last step of 1e-13 s takes none and changes nothing.
    let mut a = instance("odd", 2);
    let mut t = 0.0;
    for (k, h) in (0..3000).map(|k| (k, [0.0003, 0.001, 0.00017 + 1e-5 * (k % 7) as f64][k % 3])) {
        let (x, r, count) = inputs(t);
        a.set_real(&[vr::POSITIONX.0, vr::POSITIONY.0, vr::POSITIONZ.0], &x)
            .unwrap();
        a.set_real(&[vr::RPEAKTIME.0], &[r]).unwrap();
        a.set_integer(&[vr::QRSCOUNT.0], &[count]).unwrap();
        a.do_step(t, h)
            .unwrap_or_else(|e| panic!("step {k} of {h} s at {t}: {}", e.message));
        t += h;
    }
    let mut before = [0.0; 2];
    a.get_real(&[vr::ESTIMATEX10.0, vr::BREATHINGX.0], &mut before)
        .unwrap();
    a.do_step(t, 1e-13).unwrap();
    let mut after = [0.0; 2];
    a.get_real(&[vr::ESTIMATEX10.0, vr::BREATHINGX.0], &mut after)
        .unwrap();
    assert_eq!(before, after);
    assert!(before.iter().all(|v| v.is_finite()));
}

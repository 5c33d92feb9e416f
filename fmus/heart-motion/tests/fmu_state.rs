//! HeartMotion's cost per call does not grow with simulated time (issue 15):
//! a serialized state holds the generator's samples and random states, so
//! restoring it regenerates nothing; a long step streams in constant memory
//! or, beyond `MAX_STEP_SAMPLES`, is refused with its size and the instance
//! kept; the data start at the experiment's start time, so a run at
//! t0 = 1e6 s is the run at 0 (to rounding).

use armc_fmi2::Instance;
use armc_fmi2::state_machine::Function;
use heart_motion::fmu::{HeartMotion, vr};

const H: f64 = 0.0005;
const OUT: [u32; 4] = [
    vr::POSITIONX.0,
    vr::POSITIONY.0,
    vr::POSITIONZ.0,
    vr::LASTRTIME.0,
];

fn started_at(t0: f64) -> Instance<HeartMotion> {
    let mut i = Instance::<HeartMotion>::standalone("heart").unwrap();
    i.setup_experiment(t0, None).unwrap();
    i.enter_initialization_mode().unwrap();
    i.exit_initialization_mode().unwrap();
    i
}

/// `n` steps of H from `t`, the outputs' bits after each (R times relative to `t0`).
fn steps(i: &mut Instance<HeartMotion>, t: &mut f64, t0: f64, n: usize) -> Vec<u64> {
    let mut out = Vec::new();
    for _ in 0..n {
        i.do_step(*t, H).unwrap();
        *t += H;
        let mut y = [0.0; 4];
        i.get_real(&OUT, &mut y).unwrap();
        y[3] -= t0;
        out.extend(y.map(f64::to_bits));
    }
    out
}

/// An instance run for `n` steps from 0, its time, and its state serialized.
fn serialized_after(n: usize) -> (Instance<HeartMotion>, f64, Vec<u8>) {
    let mut a = started_at(0.0);
    let mut t = 0.0;
    steps(&mut a, &mut t, 0.0, n);
    let s = a.get_fmu_state(None).unwrap();
    let bytes = a
        .serialize_fmu_state(Function::SerializeFmuState, s)
        .unwrap();
    (a, t, bytes)
}

#[test]
fn a_restored_state_continues_bit_for_bit() {
    let (mut a, mut t, bytes) = serialized_after(20_000);
    // The state holds a few samples and the beats so far, not the history.
    assert!(bytes.len() < 20_000, "{} bytes", bytes.len());
    let mut b = started_at(0.0);
    let h = b.deserialize_fmu_state(&bytes, None).unwrap();
    b.set_fmu_state(h).unwrap();
    let mut tb = t;
    assert_eq!(
        steps(&mut a, &mut t, 0.0, 2000),
        steps(&mut b, &mut tb, 0.0, 2000)
    );
}

#[test]
fn truncated_states_are_refused() {
    let (mut a, _, bytes) = serialized_after(2000);
    for n in [0, 10, bytes.len() / 2, bytes.len() - 1] {
        assert!(a.deserialize_fmu_state(&bytes[..n], None).is_err(), "{n}");
    }
}

#[test]
fn a_step_beyond_the_limit_is_refused_and_the_instance_kept() {
    let mut i = started_at(0.0);
    let mut t = 0.0;
    steps(&mut i, &mut t, 0.0, 10);
    // 1e5 s at 256.94 Hz: 2.6e7 samples (it used to allocate 2.7 GB).
    let e = i.do_step(t, 1e5).unwrap_err();
    assert!(format!("{e:?}").contains("refused"), "{e:?}");
    steps(&mut i, &mut t, 0.0, 10);
}

#[test]
fn a_long_step_streams() {
    // 600 s in one step (1.5e5 samples): computed, then the next steps go on.
    let mut i = started_at(0.0);
    let mut t = 0.0;
    i.do_step(t, 600.0).unwrap();
    t += 600.0;
    let mut y = [0.0; 4];
    i.get_real(&OUT, &mut y).unwrap();
    assert!(y.iter().all(|v| v.is_finite()) && y[3] > 598.0, "{y:?}");
    steps(&mut i, &mut t, 0.0, 10);
}

#[test]
fn a_run_at_1e6_s_is_the_run_at_0() {
    let (mut a, mut b) = (started_at(0.0), started_at(1e6));
    let (mut ta, mut tb) = (0.0, 1e6);
    let ya = steps(&mut a, &mut ta, 0.0, 4000);
    let yb = steps(&mut b, &mut tb, 1e6, 4000);
    // Equal up to the rounding of the accumulated t at 1e6 s (ulp 1.2e-10 s
    // a step, so about 1e-8 s after a few hundred steps; the motion moves
    // under 1000 mm/s): the positions to 1e-4 mm, the R times to 1e-7 s.
    for (k, (x, y)) in ya.chunks(4).zip(yb.chunks(4)).enumerate() {
        for i in 0..3 {
            let (a, b) = (f64::from_bits(x[i]), f64::from_bits(y[i]));
            assert!((a - b).abs() < 1e-4, "step {k}: {a} against {b}");
        }
        let (rx, ry) = (f64::from_bits(x[3]), f64::from_bits(y[3]));
        assert!(rx < 0.0 && ry < -1e5 || (rx - ry).abs() < 1e-7, "{rx} {ry}");
    }
}

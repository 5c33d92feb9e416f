//! The EcgDetector FMU's state through the FMI layer (the Instance API the
//! exported functions call): a saved state restored in the same instance, and
//! a serialized state restored in a fresh one, continue bit for bit as the
//! original run; corrupted bytes are refused with the reason.

use armc_fmi2::Instance;
use armc_fmi2::state_machine::Function;
use ecg_detector::fmu::{EcgDetectorFmu, vr};
use ecg_detector::test_signal::beat_train;

const FS: f64 = 360.0;

fn instance(name: &str) -> Instance<EcgDetectorFmu> {
    Instance::standalone(name).unwrap()
}

/// An instance at 360 Hz with `leads` leads, initialised at t = 0.
fn initialised(name: &str, leads: i32) -> Instance<EcgDetectorFmu> {
    let mut a = instance(name);
    a.setup_experiment(0.0, None).unwrap();
    a.enter_initialization_mode().unwrap();
    a.set_real(&[vr::SAMPLERATE.0], &[FS]).unwrap();
    a.set_integer(&[vr::LEADS.0], &[leads]).unwrap();
    a.exit_initialization_mode().unwrap();
    a
}

/// The outputs after each step k0..k1, as bits.
fn run(i: &mut Instance<EcgDetectorFmu>, x: &[f64], k0: usize, k1: usize) -> Vec<Vec<u64>> {
    let reals: Vec<u32> = [
        vr::RPEAKTIME,
        vr::TPEAKTIME,
        vr::PPEAKTIME,
        vr::HEARTPERIOD,
        vr::CONFIDENCE,
    ]
    .iter()
    .map(|r| r.0)
    .collect();
    let ints: Vec<u32> = [vr::QRSCOUNT, vr::CYCLESTATE].iter().map(|r| r.0).collect();
    (k0..k1)
        .map(|k| {
            let t = k as f64 / FS;
            i.set_real(&[vr::ECG.0], &[x[k]]).unwrap();
            i.do_step(t, 1.0 / FS).unwrap();
            let mut r = vec![0.0; reals.len()];
            i.get_real(&reals, &mut r).unwrap();
            let mut n = vec![0; ints.len()];
            i.get_integer(&ints, &mut n).unwrap();
            r.iter()
                .map(|x| x.to_bits())
                .chain(n.iter().map(|x| *x as u64))
                .collect()
        })
        .collect()
}

#[test]
fn the_state_round_trips_bitwise() {
    let (x, _) = beat_train(FS, 20.0, 0.83);
    let mut a = initialised("a", 1);
    run(&mut a, &x, 0, 3000);
    let s = a.get_fmu_state(None).unwrap();
    let bytes = a
        .serialize_fmu_state(Function::SerializeFmuState, s)
        .unwrap();
    let first = run(&mut a, &x, 3000, 6000);
    // Beats were found before and after the save.
    assert!(first.last().unwrap()[5] > 8);
    a.set_fmu_state(s).unwrap();
    assert_eq!(run(&mut a, &x, 3000, 6000), first);
    let mut b = instance("b");
    let s2 = b.deserialize_fmu_state(&bytes, None).unwrap();
    b.set_fmu_state(s2).unwrap();
    assert_eq!(run(&mut b, &x, 3000, 6000), first);
    // One flipped byte: the checksum refuses it, naming the problem.
    let mut bad = bytes.clone();
    let mid = bad.len() / 2;
    bad[mid] ^= 0x40;
    let e = b.deserialize_fmu_state(&bad, None).unwrap_err();
    assert!(e.message.contains("checksum"), "{}", e.message);
}

/// A step far longer than any sensible communication step is refused with
/// the reason, and the instance goes on.
#[test]
fn an_enormous_step_is_refused() {
    let mut a = instance("big");
    a.setup_experiment(0.0, None).unwrap();
    a.enter_initialization_mode().unwrap();
    a.exit_initialization_mode().unwrap();
    let e = a.do_step(0.0, 1e9).unwrap_err();
    assert!(e.message.contains("input samples"), "{}", e.message);
    a.do_step(0.0, 1.0 / 257.0).unwrap();
}

/// `../shared/fixtures` (or `$ARMC_FIXTURES_DIR`): inputs that once broke the
/// project. `None`, with a message, where they are absent.
fn fixture(name: &str) -> Option<Vec<u8>> {
    let dir = std::env::var_os("ARMC_FIXTURES_DIR")
        .map(std::path::PathBuf::from)
        .unwrap_or_else(|| {
            std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../../shared/fixtures")
        });
    match std::fs::read(dir.join(name)) {
        Ok(b) => Some(b),
        Err(e) => {
            eprintln!(
                "SKIPPED: fixture {name} not readable in {}: {e}",
                dir.display()
            );
            None
        }
    }
}

/// Issue 37: a state (default parameters, 10 steps) with bytes 374 and 2152
/// changed and its check sum recomputed was accepted, and the next step did
/// not return within 20 s: byte 374 is in the QRS resampler's input count
/// (10 became 309,237,645,322), and the next sample's resampling loop would
/// have made some 3e11 working samples. Every count of a restored detector
/// is now checked against the input count, so the state is refused, naming
/// the count; the unchanged state is accepted and steps, and the instance
/// that refused the bad one goes on from the good one.
#[test]
fn a_state_whose_counts_disagree_is_refused_naming_the_count() {
    let (Some(good), Some(bad)) = (
        fixture("ecg-detector-state-original.bin"),
        fixture("ecg-detector-state-hang.bin"),
    ) else {
        return;
    };
    let mut b = instance("fixture");
    let e = b.deserialize_fmu_state(&bad, None).unwrap_err();
    assert!(
        e.message.contains("resampler input count: 309237645322"),
        "{}",
        e.message
    );
    // Each changed byte alone (check sum recomputed): 374 is refused as
    // above; 2152 lies in a value, not a count, and its state steps.
    for at in [374, 2152] {
        let mut one = good.clone();
        one[at] = bad[at];
        let body = one.len() - 8;
        let sum = armc_fmi2::state_bytes::fnv1a64(&one[..body]);
        one[body..].copy_from_slice(&sum.to_le_bytes());
        let mut c = instance("one byte");
        let restored = c.deserialize_fmu_state(&one, None);
        if at == 374 {
            let e = restored.unwrap_err();
            assert!(e.message.contains("resampler input count"), "{}", e.message);
        } else {
            c.set_fmu_state(restored.unwrap()).unwrap();
            let t = c.last_successful_time().unwrap();
            c.do_step(t, 1.0 / 257.0).unwrap();
        }
    }
    let s = b.deserialize_fmu_state(&good, None).unwrap();
    b.set_fmu_state(s).unwrap();
    let t = b.last_successful_time().unwrap();
    assert_eq!(t, 10.0 / 257.0);
    b.do_step(t, 1.0 / 257.0).unwrap();
}

/// With two leads the second lead's QRS detector is saved, restored and
/// checked as the first's: a round trip continues bit for bit.
#[test]
fn a_two_lead_state_round_trips_bitwise() {
    let (x, _) = beat_train(FS, 12.0, 0.83);
    let mut a = initialised("two", 2);
    run(&mut a, &x, 0, 2000);
    let s = a.get_fmu_state(None).unwrap();
    let bytes = a
        .serialize_fmu_state(Function::SerializeFmuState, s)
        .unwrap();
    let first = run(&mut a, &x, 2000, 4000);
    let mut b = instance("two-b");
    let s2 = b.deserialize_fmu_state(&bytes, None).unwrap();
    b.set_fmu_state(s2).unwrap();
    assert_eq!(run(&mut b, &x, 2000, 4000), first);
}

//! Determinism, ground truth, ectopic beats, interpolation, replay, and the
//! FMU's state save/restore, on the generator and through the FMI layer.

use std::path::PathBuf;

use armc_fmi2::Instance;
use heart_motion::fmu::{HeartMotion, vr};
use heart_motion::generator::{Config, Generator, Sample};
use heart_motion::interpolate::Interpolation;

fn ecg_at(g: &mut Generator, t0: f64, t1: f64) -> Vec<(f64, f64)> {
    let fs = g.sample_rate();
    ((t0 * fs).ceil() as usize..=(t1 * fs).floor() as usize)
        .map(|j| (j as f64 / fs, g.sample(j).ecg))
        .collect()
}

#[test]
fn same_seed_same_bits_other_seed_other_motion() {
    let c = Config::default();
    let (mut a, mut b) = (
        Generator::synthetic(&c).unwrap(),
        Generator::synthetic(&c).unwrap(),
    );
    let bits = |s: Sample| {
        [s.position, s.breathing, s.heartbeat]
            .concat()
            .into_iter()
            .chain([s.ecg])
            .map(f64::to_bits)
            .collect::<Vec<_>>()
    };
    for j in 0..5000 {
        assert_eq!(bits(a.sample(j)), bits(b.sample(j)), "sample {j}");
    }
    let mut other = Generator::synthetic(&Config { seed: 2, ..c }).unwrap();
    assert_ne!(bits(other.sample(4000)), bits(a.sample(4000)));
}

/// ECGSYN's z peaks where its phase reaches each wave's angle, so the truth
/// times are where the ECG has its maxima: the R peak is the largest sample
/// within ±100 ms of each true R time, within one sample at 1 kHz; P and T
/// are local maxima within 4 ms.
#[test]
fn wave_truth_is_where_the_ecg_peaks() {
    let c = Config {
        sample_rate: 1000.0,
        heart_rate_std: 3.0,
        ..Config::default()
    };
    let mut g = Generator::synthetic(&c).unwrap();
    let mut seen = std::collections::BTreeSet::new();
    for j in 200..10_000 {
        let truth = g.truth(j as f64 / 1000.0);
        for (kind, t) in [
            ("R", truth.last_r),
            ("P", truth.last_p),
            ("T", truth.last_t),
        ] {
            if t > 0.15 && seen.insert((kind, (t * 1e6) as i64)) {
                let w = if kind == "R" { 0.1 } else { 0.03 };
                let win = ecg_at(&mut g, t - w, t + w);
                let (tmax, _) = win
                    .iter()
                    .copied()
                    .fold(
                        (0.0, f64::NEG_INFINITY),
                        |m, (ti, v)| if v > m.1 { (ti, v) } else { m },
                    );
                let tol = if kind == "R" { 0.0011 } else { 0.004 };
                assert!(
                    (tmax - t).abs() <= tol,
                    "{kind} at {t}: ECG maximum at {tmax}"
                );
            }
        }
    }
    assert!(seen.len() > 50);
}

#[test]
fn ectopic_beats_are_premature_flagged_and_weaker() {
    let c = Config {
        ectopic_times: vec![5.2],
        noise_std: 0.0,
        ..Config::default()
    };
    let mut g = Generator::synthetic(&c).unwrap();
    let fs = g.sample_rate();
    let flagged: Vec<(f64, i64)> = (0..(8.0 * fs) as usize)
        .map(|j| g.truth(j as f64 / fs))
        .filter(|t| t.ectopic)
        .map(|t| (t.last_r, t.beat_index))
        .collect();
    assert!(!flagged.is_empty());
    let r_pvc = flagged[0].0;
    assert!(flagged.iter().all(|f| f.0 == r_pvc), "one premature beat");
    assert!((r_pvc - 5.2).abs() < 0.5);
    // The beat's R comes 0.6 RR after the previous one (coupling) and the next
    // after a compensatory pause: previous-to-next is two RR.
    let prev = g.truth(r_pvc - 1e-6).last_r;
    let next = g.truth(r_pvc + 0.9).last_r;
    let rr = 0.5;
    assert!(
        ((r_pvc - prev) / rr - 0.6).abs() < 0.05,
        "coupling {}",
        r_pvc - prev
    );
    assert!(
        ((next - prev) / rr - 2.0).abs() < 0.05,
        "pause {}",
        next - prev
    );
    // The contraction after it is weaker: the heartbeat excursion over its cycle.
    let excursion = |g: &mut Generator, t0: f64, t1: f64| {
        ((t0 * fs) as usize..(t1 * fs) as usize)
            .map(|j| {
                g.sample(j)
                    .heartbeat
                    .iter()
                    .map(|v| v * v)
                    .sum::<f64>()
                    .sqrt()
            })
            .fold(0.0, f64::max)
    };
    let d = c.electromechanical_delay;
    let weak = excursion(&mut g, r_pvc + d, next + d);
    let normal = excursion(&mut g, prev - rr + d, prev + d);
    assert!(weak < 0.75 * normal, "PVC {weak} vs normal {normal}");
}

#[test]
fn interpolation_hits_the_samples_and_lies_between() {
    let c = Config::default();
    let mut g = Generator::synthetic(&c).unwrap();
    let fs = g.sample_rate();
    let (s10, s11) = (g.sample(10), g.sample(11));
    for kind in [
        Interpolation::Hold,
        Interpolation::Linear,
        Interpolation::Cubic,
        Interpolation::Extrapolate,
    ] {
        assert_eq!(g.at(10.0 / fs, kind), s10, "{kind:?} at a sample instant");
    }
    let mid = g.at(10.5 / fs, Interpolation::Linear);
    assert!((mid.position[0] - 0.5 * (s10.position[0] + s11.position[0])).abs() < 1e-12);
    assert_eq!(g.at(10.5 / fs, Interpolation::Hold), s10);
}

/// Extrapolation is causal: between samples 10 and 11 it continues the line
/// through samples 9 and 10, and generates nothing after sample 10; cubic
/// reads two samples ahead.
#[test]
fn extrapolation_reads_no_sample_ahead() {
    let c = Config::default();
    let mut g = Generator::synthetic(&c).unwrap();
    let fs = g.sample_rate();
    let (s9, s10) = (g.sample(9), g.sample(10));
    assert_eq!(g.generated(), 11);
    let e = g.at(10.25 / fs, Interpolation::Extrapolate);
    assert_eq!(g.generated(), 11, "extrapolation generated a sample ahead");
    for i in 0..3 {
        let want = s10.position[i] + 0.25 * (s10.position[i] - s9.position[i]);
        assert!((e.position[i] - want).abs() < 1e-12);
    }
    g.at(10.25 / fs, Interpolation::Cubic);
    assert_eq!(g.generated(), 13);
}

fn temp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("hm-test-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Samples written to a CSV and replayed come back as written.
#[test]
fn csv_replay_round_trip() {
    let c = Config::default();
    let mut g = Generator::synthetic(&c).unwrap();
    let fs = g.sample_rate();
    let mut text = String::from("time,x,y,z,ecg\n");
    let samples: Vec<Sample> = (0..2000).map(|j| g.sample(j)).collect();
    for (j, s) in samples.iter().enumerate() {
        // {:?} prints the shortest text that reads back to the same f64.
        text += &format!(
            "{:?},{:?},{:?},{:?},{:?}\n",
            j as f64 / fs,
            s.position[0],
            s.position[1],
            s.position[2],
            s.ecg
        );
    }
    let p = temp("csv").join("motion.csv");
    std::fs::write(&p, text).unwrap();
    let mut r = heart_motion::replay::csv(&c, &p).unwrap();
    assert!((r.sample_rate() - fs).abs() < 1e-6);
    for (j, s) in samples.iter().enumerate() {
        let back = r.sample(j);
        assert_eq!((back.position, back.ecg), (s.position, s.ecg), "sample {j}");
        // The split adds up to the recording.
        assert!(
            (0..3).all(|i| (back.breathing[i] + back.heartbeat[i] - s.position[i]).abs() < 1e-12)
        );
    }
    // Breathing and heartbeat are told apart: the split's breathing is close to
    // the generator's (the Gaussian passes 84 % at 0.37 Hz).
    let err: f64 = (600..1400)
        .map(|j| (r.sample(j).breathing[2] - samples[j].breathing[2]).abs())
        .fold(0.0, f64::max);
    assert!(err < 1.2, "{err}");
}

/// MIT-BIH 119 (bigeminy): the replayed ECG is the record's, sample for sample,
/// and the beats are the annotated ones, PVCs flagged.
#[test]
fn mitdb_119_replay() {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..");
    let Some(hea) = armc_wfdb::test_data(&root, "mitdb-ds1/119.hea") else {
        return;
    };
    let c = Config::default();
    let mut g = heart_motion::replay::wfdb(&c, &hea, "MLII").unwrap();
    let record = armc_wfdb::Record::read(&hea).unwrap();
    let ecg = record.physical(0);
    for (j, want) in ecg.iter().enumerate().take(36_000) {
        assert_eq!(g.sample(j).ecg, *want, "sample {j}");
    }
    let ann = armc_wfdb::read_annotations(&hea.with_extension("atr")).unwrap();
    let beats: Vec<_> = ann
        .iter()
        .filter(|a| armc_wfdb::is_beat(a.symbol()))
        .take(150)
        .collect();
    for b in &beats[1..] {
        let t = b.sample as f64 / 360.0;
        let truth = g.truth(t + 1e-9);
        assert_eq!(truth.last_r, t);
        assert_eq!(truth.ectopic, b.symbol() == "V");
    }
    assert!(
        beats.iter().any(|b| b.symbol() == "V"),
        "119 has ventricular beats"
    );
}

fn instance() -> Instance<HeartMotion> {
    Instance::standalone("hm").unwrap()
}

fn outputs(inst: &mut Instance<HeartMotion>) -> Vec<u64> {
    let vrs: Vec<u32> = [
        vr::POSITIONX,
        vr::HEARTBEATZ,
        vr::ECG,
        vr::LASTRTIME,
        vr::CARDIACPHASE,
        vr::PREVIEWX1,
        vr::PREVIEWZ50,
    ]
    .iter()
    .map(|r| r.0)
    .collect();
    let mut v = vec![0.0; vrs.len()];
    inst.get_real(&vrs, &mut v).unwrap();
    v.into_iter().map(f64::to_bits).collect()
}

/// Through the FMI layer: restoring a saved state and a serialised state, in a
/// fresh instance too, reproduces the run bitwise.
#[test]
fn fmu_state_round_trips_bitwise() {
    let h = 0.0005;
    let mut a = instance();
    a.setup_experiment(0.0, None).unwrap();
    a.enter_initialization_mode().unwrap();
    a.set_integer(&[vr::PREVIEWLENGTH.0], &[50]).unwrap();
    a.exit_initialization_mode().unwrap();
    for k in 0..3000 {
        a.do_step(k as f64 * h, h).unwrap();
    }
    let s = a.get_fmu_state(None).unwrap();
    let bytes = a
        .serialize_fmu_state(armc_fmi2::state_machine::Function::SerializeFmuState, s)
        .unwrap();
    let run = |i: &mut Instance<HeartMotion>| -> Vec<Vec<u64>> {
        (3000..4000)
            .map(|k| {
                i.do_step(k as f64 * h, h).unwrap();
                outputs(i)
            })
            .collect()
    };
    let first = run(&mut a);
    a.set_fmu_state(s).unwrap();
    assert_eq!(run(&mut a), first);
    let mut b = instance();
    let s2 = b.deserialize_fmu_state(&bytes, None).unwrap();
    b.set_fmu_state(s2).unwrap();
    assert_eq!(run(&mut b), first);
}

#[test]
fn a_missing_replay_file_fails_initialisation_with_the_reason() {
    let mut a = instance();
    a.setup_experiment(0.0, None).unwrap();
    a.enter_initialization_mode().unwrap();
    let name = std::ffi::CString::new("/nonexistent/record.hea").unwrap();
    a.set_string(&[vr::REPLAYFILE.0], &[Some(name.as_c_str())])
        .unwrap();
    let e = a.exit_initialization_mode().unwrap_err();
    assert!(
        e.message.contains("not found") && e.message.contains("/nonexistent/record.hea"),
        "{}",
        e.message
    );
}

/// The generator's state round trip: what `save` wrote, loaded into a fresh
/// generator of the same configuration, is the same generator (nothing is
/// regenerated); the same bytes claimed for an earlier time are refused.
#[test]
fn saved_state_restores_the_generator_and_is_checked_against_time() {
    use armc_fmi2::{StateReader, StateWriter};
    let c = Config::default();
    let mut g = Generator::synthetic(&c).unwrap();
    let fs = g.sample_rate();
    for j in 0..5000 {
        g.sample(j);
        g.forget_before(j.saturating_sub(2));
    }
    let mut w = StateWriter::new();
    g.save(&mut w);
    let bytes = w.into_bytes();
    let mut fresh = Generator::synthetic(&c).unwrap();
    fresh
        .load(&mut StateReader::new(&bytes), 4999.0 / fs)
        .unwrap();
    assert_eq!(fresh, g);
    let mut early = Generator::synthetic(&c).unwrap();
    let e = early
        .load(&mut StateReader::new(&bytes), 100.0 / fs)
        .unwrap_err();
    assert!(e.0.contains("more than"), "{}", e.0);
}

//! The detector on HeartMotion's synthetic ECG (ECGSYN), whose generator
//! knows the exact R, T and P peak times: 60 s at 257 Hz, the dissertation's
//! recording rate, scored beat by beat (150 ms window).

use armc_wfdb::score::{Detection, score};
use ecg_detector::qrs::Settings;
use ecg_detector::waves::{Kind, WaveDetector, WaveSettings};
use heart_motion::generator::{Config, Generator};

#[test]
fn synthetic_ecg_waves_are_found_at_their_true_times() {
    let c = Config {
        heart_rate_std: 3.0,
        ..Config::default()
    };
    let mut g = Generator::synthetic(&c).unwrap();
    let fs = g.sample_rate();
    let n = (60.0 * fs) as usize;
    let mut det = WaveDetector::new(fs, Settings::default(), WaveSettings::default());
    let mut found = [Vec::new(), Vec::new(), Vec::new()];
    let mut truth = [Vec::new(), Vec::new(), Vec::new()];
    for j in 0..n {
        let t = j as f64 / fs;
        for w in det.push(g.sample(j).ecg) {
            let k = match w.kind {
                Kind::Qrs => 0,
                Kind::T => 1,
                Kind::P => 2,
            };
            // Every decision comes after its wave and within the declared latency.
            assert!(
                w.decided >= w.peak - 1e-9 && w.decided - w.peak <= w.kind.max_latency(),
                "{w:?}"
            );
            found[k].push(Detection {
                peak: (w.peak * fs).round() as u64,
                decided: j as u64,
            });
        }
        let tr = g.truth(t);
        for (k, time) in [tr.last_r, tr.last_t, tr.last_p].into_iter().enumerate() {
            let s = (time * fs).round();
            if time >= 0.0 && truth[k].last() != Some(&(s as u64)) {
                truth[k].push(s as u64);
            }
        }
    }
    // Scored from 2 s on (the detector learns its levels first) to 59 s.
    let excluded = [(0, (2.0 * fs) as u64), ((59.0 * fs) as u64, u64::MAX)];
    for (k, name, se, ppv) in [
        (0, "QRS", 0.995, 0.995),
        (1, "T", 0.98, 0.98),
        (2, "P", 0.95, 0.95),
    ] {
        found[k].sort_by_key(|d| d.peak);
        let s = score(&truth[k], &found[k], fs, 0.15, 0, &excluded);
        assert!(
            s.se() >= se && s.ppv() >= ppv,
            "{name}: Se {} +P {} ({s:?})",
            s.se(),
            s.ppv()
        );
        let (mean, sd) = s.error_mean_sd();
        assert!(
            mean.abs() < 0.03 && sd < 0.02,
            "{name}: peak error {mean} ± {sd} s"
        );
    }
}
